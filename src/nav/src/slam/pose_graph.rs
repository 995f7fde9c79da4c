//! The SLAM back end: a graph of poses (one every half metre or so of the drive) joined by
//! the front end's relative motions and by loop closures (a scan matched against the map an
//! earlier visit left), optimised by Gauss-Newton (Grisetti et al., "A tutorial on
//! graph-based SLAM", 2010). The normal equations are sparse (a chain plus a few long
//! edges), so each step is solved by conjugate gradients with the 3x3 diagonal blocks as
//! preconditioner; the first pose is held fixed (the map frame).

use std::collections::BTreeMap;

use crate::geometry::{normalize_angle, Pose2D};

type M3 = [[f64; 3]; 3];
type V3 = [f64; 3];

const ZERO3: M3 = [[0.0; 3]; 3];

/// A relative-pose measurement between two nodes and how sure it is (standard deviations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    pub from: usize,
    pub to: usize,
    /// the pose of `to` seen from `from`
    pub measured: Pose2D,
    pub sigma_xy: f64,
    pub sigma_theta: f64,
}

#[derive(Debug, Clone, Default)]
pub struct PoseGraph {
    nodes: Vec<Pose2D>,
    edges: Vec<Edge>,
}

fn mul(a: &M3, b: &M3) -> M3 {
    let mut out = ZERO3;
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

fn transpose(a: &M3) -> M3 {
    let mut out = ZERO3;
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[j][i];
        }
    }
    out
}

fn mul_v(a: &M3, v: &V3) -> V3 {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

fn add_to(a: &mut M3, b: &M3) {
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] += b[i][j];
        }
    }
}

/// The inverse of a symmetric positive definite 3x3 matrix (by cofactors); None if singular.
fn inverse(a: &M3) -> Option<M3> {
    let c =
        |r0: usize, r1: usize, c0: usize, c1: usize| a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0];
    let cof = [
        [c(1, 2, 1, 2), -c(1, 2, 0, 2), c(1, 2, 0, 1)],
        [-c(0, 2, 1, 2), c(0, 2, 0, 2), -c(0, 2, 0, 1)],
        [c(0, 1, 1, 2), -c(0, 1, 0, 2), c(0, 1, 0, 1)],
    ];
    let det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
    if det.abs() < 1e-300 || !det.is_finite() {
        return None;
    }
    Some(transpose(&cof).map(|row| row.map(|v| v / det)))
}

fn dot(a: &[V3], b: &[V3]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x[0] * y[0] + x[1] * y[1] + x[2] * y[2]).sum()
}

/// The sparse normal equations: diagonal blocks and the blocks above the diagonal.
struct Normal {
    diag: Vec<M3>,
    upper: BTreeMap<(usize, usize), M3>,
}

impl Normal {
    fn times(&self, x: &[V3]) -> Vec<V3> {
        let mut out: Vec<V3> = self.diag.iter().zip(x).map(|(d, v)| mul_v(d, v)).collect();
        for (&(i, j), b) in &self.upper {
            let bj = mul_v(b, &x[j]);
            let bti = mul_v(&transpose(b), &x[i]);
            for k in 0..3 {
                out[i][k] += bj[k];
                out[j][k] += bti[k];
            }
        }
        out
    }
}

/// Solve `h x = rhs` by conjugate gradients preconditioned with the diagonal blocks.
fn solve(h: &Normal, rhs: &[V3]) -> Vec<V3> {
    let n = rhs.len();
    let pre: Vec<M3> = h.diag.iter().map(|d| inverse(d).unwrap_or(ZERO3)).collect();
    let precondition =
        |r: &[V3]| -> Vec<V3> { pre.iter().zip(r).map(|(p, v)| mul_v(p, v)).collect() };
    let mut x = vec![[0.0; 3]; n];
    let mut r = rhs.to_vec();
    let mut z = precondition(&r);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let target = 1e-20 * dot(rhs, rhs).max(1e-30);
    for _ in 0..(30 * n).max(100) {
        if dot(&r, &r) <= target {
            break;
        }
        let hp = h.times(&p);
        let php = dot(&p, &hp);
        if php <= 0.0 || !php.is_finite() {
            break;
        }
        let alpha = rz / php;
        for k in 0..n {
            for c in 0..3 {
                x[k][c] += alpha * p[k][c];
                r[k][c] -= alpha * hp[k][c];
            }
        }
        z = precondition(&r);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for k in 0..n {
            for c in 0..3 {
                p[k][c] = z[k][c] + beta * p[k][c];
            }
        }
    }
    x
}

impl PoseGraph {
    pub fn add_node(&mut self, pose: Pose2D) -> usize {
        self.nodes.push(pose);
        self.nodes.len() - 1
    }

    pub fn add_edge(&mut self, edge: Edge) {
        debug_assert!(edge.from < self.nodes.len() && edge.to < self.nodes.len());
        self.edges.push(edge);
    }

    pub fn nodes(&self) -> &[Pose2D] {
        &self.nodes
    }

    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// The weighted squared error of every edge (what the optimisation lowers).
    pub fn chi2(&self) -> f64 {
        self.edges
            .iter()
            .map(|e| {
                let r = residual(&self.nodes[e.from], &self.nodes[e.to], &e.measured);
                (r[0] * r[0] + r[1] * r[1]) / (e.sigma_xy * e.sigma_xy)
                    + r[2] * r[2] / (e.sigma_theta * e.sigma_theta)
            })
            .sum()
    }

    /// Gauss-Newton, at most `iterations` steps, until a step moves no node by more than
    /// 0.1 mm / 0.01 mrad. Node 0 stays where it is.
    pub fn optimize(&mut self, iterations: usize) {
        let n = self.nodes.len();
        if n < 2 || self.edges.is_empty() {
            return;
        }
        for _ in 0..iterations {
            let mut h = Normal { diag: vec![ZERO3; n], upper: BTreeMap::new() };
            let mut b = vec![[0.0; 3]; n];
            for e in &self.edges {
                let (xi, xj) = (&self.nodes[e.from], &self.nodes[e.to]);
                let r = residual(xi, xj, &e.measured);
                let (a, bj) = jacobians(xi, xj, &e.measured);
                let w = [
                    1.0 / (e.sigma_xy * e.sigma_xy),
                    1.0 / (e.sigma_xy * e.sigma_xy),
                    1.0 / (e.sigma_theta * e.sigma_theta),
                ];
                let omega = [[w[0], 0.0, 0.0], [0.0, w[1], 0.0], [0.0, 0.0, w[2]]];
                let at_o = mul(&transpose(&a), &omega);
                let bt_o = mul(&transpose(&bj), &omega);
                add_to(&mut h.diag[e.from], &mul(&at_o, &a));
                add_to(&mut h.diag[e.to], &mul(&bt_o, &bj));
                let (i, j, block) = if e.from < e.to {
                    (e.from, e.to, mul(&at_o, &bj))
                } else {
                    (e.to, e.from, mul(&bt_o, &a))
                };
                add_to(h.upper.entry((i, j)).or_insert(ZERO3), &block);
                let gi = mul_v(&at_o, &r);
                let gj = mul_v(&bt_o, &r);
                for k in 0..3 {
                    b[e.from][k] -= gi[k];
                    b[e.to][k] -= gj[k];
                }
            }
            // hold node 0: a stiff prior on it
            for k in 0..3 {
                h.diag[0][k][k] += 1e12;
            }
            let dx = solve(&h, &b);
            let mut biggest: f64 = 0.0;
            for (node, d) in self.nodes.iter_mut().zip(&dx).skip(1) {
                node.x += d[0];
                node.y += d[1];
                node.theta = normalize_angle(node.theta + d[2]);
                biggest = biggest.max(d[0].abs()).max(d[1].abs()).max(d[2].abs());
            }
            if !biggest.is_finite() || biggest < 1e-5 {
                break;
            }
        }
    }
}

/// e = measured^-1 * (xi^-1 * xj), as (x, y, theta).
fn residual(xi: &Pose2D, xj: &Pose2D, measured: &Pose2D) -> V3 {
    let e = measured.relative(&xi.relative(xj));
    [e.x, e.y, e.theta]
}

/// d e / d xi and d e / d xj (Grisetti et al., Eq. 32-33, for the x, y, theta chart).
fn jacobians(xi: &Pose2D, xj: &Pose2D, z: &Pose2D) -> (M3, M3) {
    let (si, ci) = xi.theta.sin_cos();
    let (sz, cz) = z.theta.sin_cos();
    let rz_t = [[cz, sz], [-sz, cz]];
    let ri_t = [[ci, si], [-si, ci]];
    let dri_t = [[-si, ci], [-ci, -si]];
    let dt = [xj.x - xi.x, xj.y - xi.y];
    let m2 = |a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]| {
        [
            [a[0][0] * b[0][0] + a[0][1] * b[1][0], a[0][0] * b[0][1] + a[0][1] * b[1][1]],
            [a[1][0] * b[0][0] + a[1][1] * b[1][0], a[1][0] * b[0][1] + a[1][1] * b[1][1]],
        ]
    };
    let rr = m2(&rz_t, &ri_t);
    let drr = m2(&rz_t, &dri_t);
    let dtheta = [drr[0][0] * dt[0] + drr[0][1] * dt[1], drr[1][0] * dt[0] + drr[1][1] * dt[1]];
    let a =
        [[-rr[0][0], -rr[0][1], dtheta[0]], [-rr[1][0], -rr[1][1], dtheta[1]], [0.0, 0.0, -1.0]];
    let b = [[rr[0][0], rr[0][1], 0.0], [rr[1][0], rr[1][1], 0.0], [0.0, 0.0, 1.0]];
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(from: usize, to: usize, measured: Pose2D) -> Edge {
        Edge { from, to, measured, sigma_xy: 0.05, sigma_theta: 0.02 }
    }

    #[test]
    fn the_jacobians_match_finite_differences() {
        let (xi, xj, z) =
            (Pose2D::new(0.3, -0.2, 0.7), Pose2D::new(1.4, 0.9, -0.4), Pose2D::new(1.0, 0.5, -1.0));
        let (a, b) = jacobians(&xi, &xj, &z);
        let h = 1e-6;
        for k in 0..3 {
            let bump = |p: &Pose2D, s: f64| {
                let mut q = *p;
                match k {
                    0 => q.x += s,
                    1 => q.y += s,
                    _ => q.theta += s,
                }
                q
            };
            let di = [residual(&bump(&xi, h), &xj, &z), residual(&bump(&xi, -h), &xj, &z)];
            let dj = [residual(&xi, &bump(&xj, h), &z), residual(&xi, &bump(&xj, -h), &z)];
            for r in 0..3 {
                assert!(((di[0][r] - di[1][r]) / (2.0 * h) - a[r][k]).abs() < 1e-6, "A[{r}][{k}]");
                assert!(((dj[0][r] - dj[1][r]) / (2.0 * h) - b[r][k]).abs() < 1e-6, "B[{r}][{k}]");
            }
        }
    }

    #[test]
    fn a_loop_closure_pulls_a_drifted_square_back() {
        // a 2 m square driven with a drift of 0.05 rad per side; the loop edge says the end
        // is the start
        let truth: Vec<Pose2D> = (0..=8)
            .map(|k| {
                let side = k / 2;
                let f = (k % 2) as f64;
                match side {
                    0 => Pose2D::new(f, 0.0, 0.0),
                    1 => Pose2D::new(2.0, f, std::f64::consts::FRAC_PI_2),
                    2 => Pose2D::new(2.0 - f, 2.0, std::f64::consts::PI),
                    3 => Pose2D::new(0.0, 2.0 - f, -std::f64::consts::FRAC_PI_2),
                    _ => Pose2D::new(0.0, 0.0, 0.0),
                }
            })
            .collect();
        let mut g = PoseGraph::default();
        let mut estimate = truth[0];
        g.add_node(estimate);
        for k in 1..truth.len() {
            let step = truth[k - 1].relative(&truth[k]);
            let drifted = Pose2D::new(step.x, step.y, step.theta + 0.025);
            estimate = estimate.compose(&drifted);
            g.add_node(estimate);
            g.add_edge(edge(k - 1, k, step));
        }
        let before = g.nodes()[8].distance(&truth[8]);
        assert!(before > 0.1, "the drift shows: {before}");
        g.add_edge(edge(0, 8, Pose2D::default()));
        let chi_before = g.chi2();
        g.optimize(10);
        assert!(g.chi2() < chi_before * 1e-3, "{} -> {}", chi_before, g.chi2());
        for (n, t) in g.nodes().iter().zip(&truth) {
            assert!(n.distance(t) < 0.01, "{n:?} vs {t:?}");
        }
        assert_eq!(g.nodes()[0], truth[0], "the first node holds");
    }
}
