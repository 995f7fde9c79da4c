//! The outline of a region of grid cells as a simple polygon: the region's boundary traced
//! along cell edges (counter-clockwise, inside on the left), then simplified
//! (Douglas-Peucker) to a few corners.
use std::collections::HashMap;

type Corner = (i64, i64);

/// Directed boundary edges of the cells where `inside` is true, counter-clockwise around
/// each cell, so that edges shared by two inside cells cancel out.
fn boundary_edges(inside: &[bool], w: usize, h: usize) -> Vec<(Corner, Corner)> {
    let at = |x: i64, y: i64| {
        x >= 0 && y >= 0 && x < w as i64 && y < h as i64 && inside[y as usize * w + x as usize]
    };
    let mut edges = vec![];
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            if !at(x, y) {
                continue;
            }
            if !at(x, y - 1) {
                edges.push(((x, y), (x + 1, y)));
            }
            if !at(x + 1, y) {
                edges.push(((x + 1, y), (x + 1, y + 1)));
            }
            if !at(x, y + 1) {
                edges.push(((x + 1, y + 1), (x, y + 1)));
            }
            if !at(x - 1, y) {
                edges.push(((x, y + 1), (x, y)));
            }
        }
    }
    edges
}

fn cross(a: Corner, b: Corner, c: Corner) -> i64 {
    (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0)
}

/// Closed loops of corners; where two loops touch at a corner, the sharpest left turn is
/// taken so each loop stays simple.
fn loops(edges: &[(Corner, Corner)]) -> Vec<Vec<Corner>> {
    let mut from: HashMap<Corner, Vec<usize>> = HashMap::new();
    for (k, &(a, _)) in edges.iter().enumerate() {
        from.entry(a).or_default().push(k);
    }
    let mut used = vec![false; edges.len()];
    let mut out = vec![];
    for s in 0..edges.len() {
        if used[s] {
            continue;
        }
        let mut lp = vec![edges[s].0];
        let mut k = s;
        used[k] = true;
        loop {
            let (a, b) = edges[k];
            if b == edges[s].0 {
                break;
            }
            lp.push(b);
            let next = from[&b]
                .iter()
                .copied()
                .filter(|&n| !used[n])
                .max_by_key(|&n| cross(a, b, edges[n].1));
            let Some(n) = next else { break };
            used[n] = true;
            k = n;
        }
        out.push(lp);
    }
    out
}

fn area2(p: &[Corner]) -> i64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum()
}

fn point_line_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    if len < 1e-12 {
        return (p.0 - a.0).hypot(p.1 - a.1);
    }
    ((p.0 - a.0) * dy - (p.1 - a.1) * dx).abs() / len
}

fn douglas_peucker(pts: &[(f64, f64)], tolerance: f64, out: &mut Vec<(f64, f64)>) {
    if pts.len() < 3 {
        out.push(pts[0]);
        return;
    }
    let (a, b) = (pts[0], pts[pts.len() - 1]);
    let (k, d) = (1..pts.len() - 1)
        .map(|k| (k, point_line_distance(pts[k], a, b)))
        .fold((0, -1.0), |best, c| if c.1 > best.1 { c } else { best });
    if d > tolerance {
        douglas_peucker(&pts[..=k], tolerance, out);
        douglas_peucker(&pts[k..], tolerance, out);
    } else {
        out.push(a);
    }
}

/// The outline of the largest region of `inside` cells, in world coordinates (a cell
/// corner (x, y) is at `origin + (x, y) * resolution`), counter-clockwise, simplified to
/// within `tolerance` metres. Empty when no cell is inside.
pub fn outline(
    inside: &[bool],
    w: usize,
    h: usize,
    origin: (f64, f64),
    resolution: f64,
    tolerance: f64,
) -> Vec<(f64, f64)> {
    let Some(lp) = loops(&boundary_edges(inside, w, h)).into_iter().max_by_key(|l| area2(l)) else {
        return vec![];
    };
    let world: Vec<(f64, f64)> = lp
        .iter()
        .map(|&(x, y)| (origin.0 + x as f64 * resolution, origin.1 + y as f64 * resolution))
        .collect();
    // split the closed loop at its first corner and the corner farthest from it
    let far = (0..world.len())
        .max_by(|&i, &j| {
            let d = |k: usize| (world[k].0 - world[0].0).hypot(world[k].1 - world[0].1);
            d(i).total_cmp(&d(j))
        })
        .unwrap_or(0);
    if far == 0 {
        return world;
    }
    let mut out = vec![];
    douglas_peucker(&world[..=far], tolerance, &mut out);
    let mut second: Vec<(f64, f64)> = world[far..].to_vec();
    second.push(world[0]);
    douglas_peucker(&second, tolerance, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rectangle_is_four_corners() {
        let (w, h) = (10, 8);
        let mut inside = vec![false; w * h];
        for y in 2..6 {
            for x in 1..9 {
                inside[y * w + x] = true;
            }
        }
        let p = outline(&inside, w, h, (0.0, 0.0), 0.5, 0.01);
        assert_eq!(p.len(), 4, "{p:?}");
        for c in [(0.5, 1.0), (4.5, 1.0), (4.5, 3.0), (0.5, 3.0)] {
            assert!(p.contains(&c), "{p:?}");
        }
    }

    #[test]
    fn an_l_shape_keeps_its_notch_and_the_largest_region_wins() {
        let (w, h) = (12, 12);
        let mut inside = vec![false; w * h];
        for y in 0..6 {
            for x in 0..6 {
                inside[y * w + x] = x < 3 || y < 3;
            }
        }
        inside[10 * w + 10] = true; // a lone cell elsewhere
        let p = outline(&inside, w, h, (0.0, 0.0), 1.0, 0.1);
        assert_eq!(p.len(), 6, "{p:?}");
        assert!(p.contains(&(3.0, 3.0)), "{p:?}");
        assert!(area2(&p.iter().map(|&(x, y)| (x as i64, y as i64)).collect::<Vec<_>>()) > 0);
    }
}
