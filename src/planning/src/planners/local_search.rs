//! Insertion plus local search on the decay objective.
//!
//! Moving a block of consecutive jobs shifts the completion times of at most
//! three contiguous ranges of the order by a constant each. A job's reward
//! scales by beta^shift under a shift, so with prefix sums of the rewards
//! per distinct beta ("class"), the gain of any or-opt move is O(classes)
//! instead of O(n). Requests usually come in a few priority classes (Table
//! 5-5 has five), which makes a full neighbourhood sweep over hundreds of
//! pending instructions take well under a millisecond.
//!
//! The fast move evaluation assumes no job waits for its launch, which holds
//! for online planning (every known job is already launched). Clairvoyant
//! callers only use `construct`, which checks gaps with full evaluation then.

use super::jobs::Jobs;
use crate::rng::SplitMix64;

/// Beta classes of the jobs.
struct Classes {
    of_job: Vec<usize>,
    ln_beta: Vec<f64>,
}

impl Classes {
    fn new(jobs: &Jobs) -> Classes {
        let mut keys: Vec<u64> = Vec::new();
        let mut ln_beta = Vec::new();
        let of_job = jobs
            .beta
            .iter()
            .map(|b| {
                let k = b.to_bits();
                match keys.iter().position(|&x| x == k) {
                    Some(c) => c,
                    None => {
                        keys.push(k);
                        ln_beta.push(b.ln());
                        keys.len() - 1
                    }
                }
            })
            .collect();
        Classes { of_job, ln_beta }
    }
}

/// Completion times, rewards and per-class prefix sums of one order.
struct Eval<'a> {
    jobs: &'a Jobs,
    classes: &'a Classes,
    order: Vec<usize>,
    pos: Vec<usize>,
    c: Vec<f64>,
    r: Vec<f64>,
    /// prefix[class * (n + 1) + k] = sum of r[0..k] over jobs of that class.
    prefix: Vec<f64>,
    total: f64,
}

impl<'a> Eval<'a> {
    fn new(jobs: &'a Jobs, classes: &'a Classes, order: Vec<usize>) -> Eval<'a> {
        let mut e = Eval {
            jobs,
            classes,
            order,
            pos: vec![usize::MAX; jobs.n],
            c: vec![],
            r: vec![],
            prefix: vec![],
            total: 0.0,
        };
        e.recompute();
        e
    }

    fn recompute(&mut self) {
        let (jobs, n) = (self.jobs, self.order.len());
        let nc = self.classes.ln_beta.len();
        self.pos.iter_mut().for_each(|p| *p = usize::MAX);
        self.c.clear();
        self.r.clear();
        self.prefix.clear();
        self.prefix.resize(nc * (n + 1), 0.0);
        let mut t = jobs.t0;
        let mut prev = None;
        self.total = 0.0;
        for (k, &j) in self.order.iter().enumerate() {
            self.pos[j] = k;
            t = (t + jobs.travel(prev, j)).max(jobs.release[j]) + jobs.dur[j];
            let r = jobs.reward(j, t);
            self.c.push(t);
            self.r.push(r);
            self.total += r;
            prev = Some(j);
        }
        for cl in 0..nc {
            let base = cl * (n + 1);
            for k in 0..n {
                let add = if self.classes.of_job[self.order[k]] == cl { self.r[k] } else { 0.0 };
                self.prefix[base + k + 1] = self.prefix[base + k] + add;
            }
        }
    }

    fn completion_before(&self, k: usize) -> f64 {
        if k == 0 {
            self.jobs.t0
        } else {
            self.c[k - 1]
        }
    }
    fn job_before(&self, k: usize) -> Option<usize> {
        (k > 0).then(|| self.order[k - 1])
    }
    fn tt(&self, from: Option<usize>, to: usize) -> f64 {
        self.jobs.travel(from, to)
    }

    /// Reward change when positions lo..hi complete `delta` seconds later.
    fn shift(&self, lo: usize, hi: usize, delta: f64) -> f64 {
        if lo >= hi || delta == 0.0 {
            return 0.0;
        }
        let nc = self.classes.ln_beta.len();
        if hi - lo <= nc {
            (lo..hi)
                .map(|k| {
                    self.r[k]
                        * (delta * self.classes.ln_beta[self.classes.of_job[self.order[k]]])
                            .exp_m1()
                })
                .sum()
        } else {
            let n1 = self.order.len() + 1;
            (0..nc)
                .map(|cl| {
                    let s = self.prefix[cl * n1 + hi] - self.prefix[cl * n1 + lo];
                    if s == 0.0 {
                        0.0
                    } else {
                        s * (delta * self.classes.ln_beta[cl]).exp_m1()
                    }
                })
                .sum()
        }
    }

    /// Gain of moving the block at positions i..i+len to just before
    /// position g of the current order (g outside i..=i+len), and the
    /// change of the makespan (the tie-breaker once rewards have decayed
    /// to nothing: then the robot should at least finish sooner).
    fn move_gain(&self, i: usize, len: usize, g: usize) -> (f64, f64) {
        let n = self.order.len();
        let (s1, sl) = (self.order[i], self.order[i + len - 1]);
        let arrive_s1 = self.c[i] - self.jobs.dur[s1];
        let span = self.c[i + len - 1] - arrive_s1;
        let p = self.job_before(i);
        if g > i + len {
            let nx = self.order[i + len];
            let d1 = self.tt(p, nx) - self.tt(p, s1) - span - self.tt(Some(sl), nx);
            let a = self.order[g - 1];
            let ds = self.c[g - 1] + d1 + self.tt(Some(a), s1) - arrive_s1;
            let mut gain = self.shift(i + len, g, d1) + self.shift(i, i + len, ds);
            // Moved to the end: the block's last job finishes the plan.
            let mut last = self.c[i + len - 1] + ds - self.c[n - 1];
            if g < n {
                let b = self.order[g];
                let d2 =
                    d1 + self.tt(Some(a), s1) + span + self.tt(Some(sl), b) - self.tt(Some(a), b);
                gain += self.shift(g, n, d2);
                last = d2;
            }
            (gain, last)
        } else {
            let a = self.job_before(g);
            let b = self.order[g];
            let ds = self.completion_before(g) + self.tt(a, s1) - arrive_s1;
            let d1 = self.tt(a, s1) + span + self.tt(Some(sl), b) - self.tt(a, b);
            let mut gain = self.shift(i, i + len, ds) + self.shift(g, i, d1);
            // The block was last: the job before it now finishes the plan.
            let mut last = self.c[i - 1] + d1 - self.c[n - 1];
            if i + len < n {
                let pj = self.order[i - 1];
                let nx = self.order[i + len];
                let d2 = d1 + self.tt(Some(pj), nx)
                    - self.tt(Some(pj), s1)
                    - span
                    - self.tt(Some(sl), nx);
                gain += self.shift(i + len, n, d2);
                last = d2;
            }
            (gain, last)
        }
    }

    /// Gaps the block i..i+len may move to without breaking a chain:
    /// after every predecessor and before every successor outside the block.
    fn feasible_gaps(&self, i: usize, len: usize) -> (usize, usize) {
        let (mut lo, mut hi) = (0usize, self.order.len());
        for k in i..i + len {
            let j = self.order[k];
            if let Some(p) = self.jobs.pred[j] {
                let pp = self.pos[p];
                if pp != usize::MAX && !(i..i + len).contains(&pp) {
                    lo = lo.max(pp + 1);
                }
            }
            for &s in &self.jobs.succ[j] {
                let sp = self.pos[s];
                if sp != usize::MAX && !(i..i + len).contains(&sp) {
                    hi = hi.min(sp);
                }
            }
        }
        (lo, hi)
    }

    fn apply_move(&mut self, i: usize, len: usize, g: usize) {
        let block: Vec<usize> = self.order[i..i + len].to_vec();
        let mut rest: Vec<usize> = Vec::with_capacity(self.order.len());
        rest.extend_from_slice(&self.order[..i]);
        rest.extend_from_slice(&self.order[i + len..]);
        let at = if g > i { g - len } else { g };
        rest.splice(at..at, block);
        self.order = rest;
        self.recompute();
    }

    /// Gain of inserting job x just before position g, and the makespan change.
    fn insert_gain(&self, x: usize, g: usize) -> (f64, f64) {
        let a = self.job_before(g);
        let cx = self.completion_before(g) + self.tt(a, x) + self.jobs.dur[x];
        let gain = self.jobs.reward(x, cx);
        if g < self.order.len() {
            let b = self.order[g];
            let d = self.tt(a, x) + self.jobs.dur[x] + self.tt(Some(x), b) - self.tt(a, b);
            (gain + self.shift(g, self.order.len(), d), d)
        } else {
            (gain, cx - self.completion_before(g))
        }
    }

    /// Rewards below this are noise next to the plan's total.
    fn eps(&self) -> f64 {
        1e-12 * self.total.abs().max(1e-300)
    }

    fn insertion_gaps(&self, x: usize) -> (usize, usize) {
        let lo = self.jobs.pred[x].map_or(0, |p| {
            if self.pos[p] == usize::MAX {
                0
            } else {
                self.pos[p] + 1
            }
        });
        let hi = self.jobs.succ[x]
            .iter()
            .filter(|&&s| self.pos[s] != usize::MAX)
            .map(|&s| self.pos[s])
            .min()
            .unwrap_or(self.order.len());
        (lo, hi)
    }
}

/// Whether some job would wait for its launch. Only the clairvoyant
/// `optimal` (at most 16 jobs) plans such jobs; online callers never pass
/// them, so the exact but O(n) per gap path is kept for small sets only.
fn has_waits(jobs: &Jobs) -> bool {
    jobs.n <= 64 && jobs.release.iter().any(|&r| r > jobs.t0)
}

/// Insert `new` jobs one by one into `order`, each at its best feasible gap
/// (predecessors first). Returns the new order.
pub fn insert_jobs(jobs: &Jobs, order: Vec<usize>, new: &[usize]) -> Vec<usize> {
    let classes = Classes::new(jobs);
    let waits = has_waits(jobs);
    let mut e = Eval::new(jobs, &classes, order);
    // Placed already, or queued in this call (O(1) checks: `new` may hold thousands).
    let mut taken: Vec<bool> = (0..jobs.n).map(|k| e.pos[k] != usize::MAX).collect();
    for &x in new {
        // Walk back to the first predecessor not yet placed.
        let mut chain = vec![x];
        let mut at = x;
        while let Some(p) = jobs.pred[at] {
            if taken[p] || chain.contains(&p) {
                break;
            }
            chain.push(p);
            at = p;
        }
        for &j in chain.iter().rev() {
            if taken[j] {
                continue;
            }
            taken[j] = true;
            let (lo, hi) = e.insertion_gaps(j);
            let gains: Vec<(f64, f64)> = (lo..=hi)
                .map(|g| {
                    if waits {
                        let mut o = e.order.clone();
                        o.insert(g, j);
                        (jobs.evaluate(&o) - e.total, 0.0)
                    } else {
                        e.insert_gain(j, g)
                    }
                })
                .collect();
            // Best reward; among (numerically) equal rewards, the shortest day.
            let top = gains.iter().map(|x| x.0).fold(f64::NEG_INFINITY, f64::max);
            let tie = e.eps().max(1e-12 * top.abs());
            let pick = (0..gains.len())
                .filter(|&k| gains[k].0 >= top - tie)
                .min_by(|&a, &b| gains[a].1.total_cmp(&gains[b].1))
                .expect("at least one gap");
            e.order.insert(lo + pick, j);
            e.recompute();
        }
    }
    e.order
}

/// A cold-start order: jobs inserted from the most valuable down.
pub fn construct(jobs: &Jobs) -> Vec<usize> {
    let mut by_value: Vec<usize> = (0..jobs.n).collect();
    let value =
        |k: usize| jobs.reward(k, (jobs.t0 + jobs.start_tt[k]).max(jobs.release[k]) + jobs.dur[k]);
    by_value.sort_by(|&a, &b| value(b).total_cmp(&value(a)).then(a.cmp(&b)));
    insert_jobs(jobs, Vec::new(), &by_value)
}

/// Or-opt local search (blocks of 1 to 3 moved to their best gap) until no
/// move gains or `budget` move evaluations are used. Returns the improved
/// order and the evaluations used.
pub fn improve(jobs: &Jobs, order: Vec<usize>, budget: usize) -> (Vec<usize>, usize) {
    if has_waits(jobs) || order.len() < 2 {
        return (order, 0);
    }
    let classes = Classes::new(jobs);
    let mut e = Eval::new(jobs, &classes, order);
    let used = descend(&mut e, budget);
    (e.order, used)
}

fn descend(e: &mut Eval, budget: usize) -> usize {
    let n = e.order.len();
    let mut used = 0;
    loop {
        let mut improved = false;
        for len in 1..=3.min(n - 1) {
            let mut i = 0;
            while i + len <= n {
                let (lo, hi) = e.feasible_gaps(i, len);
                let eps = e.eps();
                // Lexicographic: a real reward gain first; failing that, a
                // move that costs no reward and finishes the plan sooner.
                let mut best: Option<(bool, f64, usize)> = None;
                for g in lo..=hi {
                    if (i..=i + len).contains(&g) {
                        continue;
                    }
                    used += 1;
                    let (gain, dm) = e.move_gain(i, len, g);
                    let key = if gain > eps {
                        (true, gain)
                    } else if gain >= -eps && dm < -1e-9 {
                        (false, -dm)
                    } else {
                        continue;
                    };
                    if best.is_none_or(|b| (key.0, key.1) > (b.0, b.1)) {
                        best = Some((key.0, key.1, g));
                    }
                }
                if let Some((_, _, g)) = best {
                    e.apply_move(i, len, g);
                    improved = true;
                }
                if used >= budget {
                    return used;
                }
                i += 1;
            }
        }
        if !improved {
            return used;
        }
    }
}

/// Iterated local search: descend, then repeatedly kick (move a random
/// block to a random feasible place) and descend again, keeping the best.
pub fn iterated(jobs: &Jobs, order: Vec<usize>, budget: usize, rng: &mut SplitMix64) -> Vec<usize> {
    if has_waits(jobs) || order.len() < 3 {
        return order;
    }
    let classes = Classes::new(jobs);
    let mut e = Eval::new(jobs, &classes, order);
    let mut used = descend(&mut e, budget);
    let mut best = (e.total, e.order.clone());
    let n = e.order.len();
    let mut kicks = 0;
    while used < budget && kicks < 50 * n {
        kicks += 1;
        for _ in 0..2 {
            let len = 1 + rng.below(3.min(n - 1));
            let i = rng.below(n - len + 1);
            let (lo, hi) = e.feasible_gaps(i, len);
            let g = lo + rng.below(hi - lo + 1);
            if !(i..=i + len).contains(&g) {
                e.apply_move(i, len, g);
            }
        }
        used += descend(&mut e, budget - used.min(budget)) + 1;
        if e.total > best.0 * (1.0 + 1e-12) {
            best = (e.total, e.order.clone());
        } else {
            e.order = best.1.clone();
            e.recompute();
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::{random_graph, random_instructions, RandomSpec};
    use crate::graph::Graph;
    use crate::planners::State;
    use crate::position::Position;
    use crate::scenario::Scenario;

    fn jobs_for(seed: u64, n: usize) -> (Scenario, Vec<usize>) {
        let mut rng = SplitMix64::new(seed);
        let g = Graph::from_spec(&random_graph(8, &mut rng), "").unwrap();
        let mut spec = RandomSpec::thesis(n);
        spec.chain_probability = 0.3;
        let x = random_instructions(&g, &spec, &mut rng);
        let s = Scenario::new(g, 0, 0.7, x);
        (s, (0..n).collect())
    }

    /// The O(classes) gains equal full re-evaluation for every move.
    #[test]
    fn move_and_insert_gains_match_full_evaluation() {
        for seed in 0..60 {
            let n = 2 + (seed as usize % 12);
            let (s, pending) = jobs_for(seed, n);
            let (done, rel) = (vec![false; n], vec![true; n]);
            let st = State {
                scenario: &s,
                time: 3.0,
                position: Position::Node(1),
                done: &done,
                released: &rel,
                pending: &pending,
            };
            let jobs = Jobs::from_state(&st, &pending);
            let classes = Classes::new(&jobs);
            let e = Eval::new(&jobs, &classes, construct(&jobs));
            assert!(jobs.respects_chains(&e.order));
            assert!((e.total - jobs.evaluate(&e.order)).abs() < 1e-9);
            for len in 1..=3.min(n - 1) {
                for i in 0..=n - len {
                    for g in 0..=n {
                        if (i..=i + len).contains(&g) {
                            continue;
                        }
                        let mut moved = Eval::new(&jobs, &classes, e.order.clone());
                        moved.apply_move(i, len, g);
                        let want = jobs.evaluate(&moved.order) - e.total;
                        let (got, dm) = e.move_gain(i, len, g);
                        assert!(
                            (want - got).abs() < 1e-9 * e.total.max(1.0),
                            "seed {seed} i {i} len {len} g {g}: {got} vs {want}"
                        );
                        let want_dm = moved.c[n - 1] - e.c[n - 1];
                        assert!((want_dm - dm).abs() < 1e-9, "makespan change: {dm} vs {want_dm}");
                    }
                }
            }
            // Remove one job and re-insert it everywhere.
            let x = e.order[n / 2];
            let rest: Vec<usize> = e.order.iter().copied().filter(|&k| k != x).collect();
            let r = Eval::new(&jobs, &classes, rest.clone());
            for g in 0..=rest.len() {
                let mut o = rest.clone();
                o.insert(g, x);
                let want = jobs.evaluate(&o) - r.total;
                let (got, dm) = r.insert_gain(x, g);
                assert!((want - got).abs() < 1e-9 * e.total.max(1.0));
                let o_eval = Eval::new(&jobs, &classes, o);
                let before = r.c.last().copied().unwrap_or(jobs.t0);
                assert!((o_eval.c[n - 1] - before - dm).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn local_search_never_breaks_chains_or_loses_reward() {
        for seed in 0..200 {
            let n = 3 + (seed as usize % 30);
            let (s, pending) = jobs_for(1000 + seed, n);
            let (done, rel) = (vec![false; n], vec![true; n]);
            let st = State {
                scenario: &s,
                time: 0.0,
                position: Position::Node(0),
                done: &done,
                released: &rel,
                pending: &pending,
            };
            let jobs = Jobs::from_state(&st, &pending);
            let start = construct(&jobs);
            let (better, _) = improve(&jobs, start.clone(), 1_000_000);
            assert!(jobs.respects_chains(&better));
            assert_eq!(better.len(), n);
            assert!(jobs.evaluate(&better) >= jobs.evaluate(&start) - 1e-12);
            let ils = iterated(&jobs, better.clone(), 20_000, &mut SplitMix64::new(seed));
            assert!(jobs.respects_chains(&ils));
            assert!(jobs.evaluate(&ils) >= jobs.evaluate(&better) - 1e-12);
        }
    }
}
