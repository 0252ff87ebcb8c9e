//! Seeded Latin hypercube in coded units [−1, 1].

use crate::rng::SplitMix64;

/// `n` runs, `k` factors: each factor's range is cut into `n` equal strata and every stratum
/// holds exactly one run (McKay, Beckman & Conover 1979), at a random place inside it.
pub fn latin_hypercube(n: usize, k: usize, seed: u64) -> Vec<Vec<f64>> {
    // 2·(x/n) = (2x)/n exactly (a power-of-two scaling): the same numbers as before the
    // stratification was shared with the uncertainty sampling
    stratified(n, k, seed, SplitMix64::next_f64).into_iter().map(|row| row.into_iter().map(|x| -1.0 + 2.0 * x).collect()).collect()
}

/// `n` rows, `k` columns in [0, 1]: each column cut into `n` strata, each stratum holding
/// one row at `(stratum + draw(rng)) / n`; the strata are permuted per column.
pub(crate) fn stratified(n: usize, k: usize, seed: u64, mut draw: impl FnMut(&mut SplitMix64) -> f64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(seed);
    let mut pts = vec![vec![0.0; k]; n];
    let mut perm: Vec<usize> = (0..n).collect();
    for j in 0..k {
        rng.shuffle(&mut perm);
        for (i, p) in pts.iter_mut().enumerate() {
            let u = draw(&mut rng);
            p[j] = (perm[i] as f64 + u) / n as f64;
        }
    }
    pts
}
