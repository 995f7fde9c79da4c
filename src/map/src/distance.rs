//! Exact Euclidean distance transform (Felzenszwalb & Huttenlocher's lower envelope of
//! parabolas, one pass per axis): for every cell, the distance between its centre and the
//! centre of the nearest obstacle cell. The likelihood-field laser model, the simulator's
//! collision check and the costmap's static inflation all read it.

/// Squared distances are stored in cells²; this stands for "no obstacle at all".
const FAR: f64 = 1e12;

/// Distances in metres for a `width` x `height` row-major grid with `obstacle` cells.
pub fn distance_field(obstacle: &[bool], width: usize, height: usize, resolution: f64) -> Vec<f32> {
    assert_eq!(obstacle.len(), width * height);
    let mut sq: Vec<f64> = obstacle.iter().map(|&o| if o { 0.0 } else { FAR }).collect();
    let n = width.max(height);
    let (mut f, mut d) = (vec![0.0; n], vec![0.0; n]);
    let (mut v, mut z) = (vec![0usize; n], vec![0.0; n + 1]);
    for y in 0..height {
        f[..width].copy_from_slice(&sq[y * width..(y + 1) * width]);
        envelope(&f[..width], &mut d[..width], &mut v, &mut z);
        sq[y * width..(y + 1) * width].copy_from_slice(&d[..width]);
    }
    for x in 0..width {
        for y in 0..height {
            f[y] = sq[y * width + x];
        }
        envelope(&f[..height], &mut d[..height], &mut v, &mut z);
        for y in 0..height {
            sq[y * width + x] = d[y];
        }
    }
    sq.iter()
        .map(|&s| if s >= FAR / 2.0 { f32::INFINITY } else { (s.sqrt() * resolution) as f32 })
        .collect()
}

/// 1-D squared distance transform of the sampled function `f` into `d`.
fn envelope(f: &[f64], d: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    if n == 0 {
        return;
    }
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        let qf = q as f64;
        let mut s;
        loop {
            let p = v[k] as f64;
            // where the parabola rooted at q overtakes the one rooted at v[k]
            s = ((f[q] + qf * qf) - (f[v[k]] + p * p)) / (2.0 * qf - 2.0 * p);
            if s > z[k] {
                break;
            }
            k -= 1; // z[0] is -inf, so this stops at 0
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, out) in d.iter_mut().enumerate().take(n) {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let dq = q as f64 - v[k] as f64;
        *out = dq * dq + f[v[k]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// a small deterministic generator (xorshift64*), uniform in [0, 1)
    struct Rng(u64);
    impl Rng {
        fn new(seed: u64) -> Rng {
            Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
        }
        fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn matches_brute_force() {
        let (w, h) = (37usize, 23usize);
        let mut rng = Rng::new(3);
        for density in [0.0, 0.01, 0.1, 0.5] {
            let obst: Vec<bool> = (0..w * h).map(|_| rng.uniform() < density).collect();
            let field = distance_field(&obst, w, h, 0.05);
            for y in 0..h {
                for x in 0..w {
                    let mut best = f64::INFINITY;
                    for (j, &o) in obst.iter().enumerate() {
                        if o {
                            let (ox, oy) = ((j % w) as f64, (j / w) as f64);
                            best = best.min(
                                ((x as f64 - ox).powi(2) + (y as f64 - oy).powi(2)).sqrt() * 0.05,
                            );
                        }
                    }
                    let got = field[y * w + x] as f64;
                    assert!(
                        (got - best).abs() < 1e-5 || (got.is_infinite() && best.is_infinite()),
                        "({x},{y}) {got} vs {best}"
                    );
                }
            }
        }
    }
}
