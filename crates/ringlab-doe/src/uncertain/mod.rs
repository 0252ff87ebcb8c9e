//! Uncertainty bands by sampling (docs/calibrate.md, "Uncertainty bands"). Model-free: the
//! caller draws a Latin hypercube in [0, 1]ᵏ ([`unit_hypercube`]), maps each column through
//! the inverse CDF of its input's [`Distribution`], runs its model on the rows and asks for
//! per-output [`percentile`]s. No files are read or written here.

mod distribution;
mod percentile;

pub use distribution::Distribution;
pub use percentile::{percentile, Band};

use crate::rng::SplitMix64;

/// `n` rows, `k` columns in the open unit cube: each column's [0, 1] is cut into `n` equal
/// strata and each stratum holds exactly one row (McKay, Beckman & Conover 1979), at a
/// uniformly random place inside it. The same `seed` gives the same rows on every platform.
///
/// The place inside a stratum is `(m + 0.5) / 2⁵³` for a random 53-bit `m`, never 0 nor 1,
/// so the inverse CDF of an unbounded distribution stays finite.
pub fn unit_hypercube(n: usize, k: usize, seed: u64) -> Vec<Vec<f64>> {
    crate::design::lhs::stratified(n, k, seed, |rng: &mut SplitMix64| ((rng.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64)
}

/// The rows of [`unit_hypercube`] mapped through each column's distribution.
pub fn sample(dists: &[Distribution], n: usize, seed: u64) -> Vec<Vec<f64>> {
    unit_hypercube(n, dists.len(), seed).into_iter().map(|u| u.iter().zip(dists).map(|(u, d)| d.quantile(*u)).collect()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stratum_hit_once_per_column() {
        for &(n, k) in &[(1, 1), (7, 3), (50, 4)] {
            let pts = unit_hypercube(n, k, 11);
            for j in 0..k {
                let mut hit = vec![0; n];
                for p in &pts {
                    assert!(p[j] > 0.0 && p[j] < 1.0, "{}", p[j]);
                    hit[(p[j] * n as f64).floor() as usize] += 1;
                }
                assert!(hit.iter().all(|&h| h == 1), "n {n} column {j}: {hit:?}");
            }
        }
    }

    #[test]
    fn same_seed_same_samples_other_seed_other_samples() {
        let d = [Distribution::Uniform { lo: 1.0, hi: 2.0 }, Distribution::Normal { mean: 0.0, sd: 1.0, lo: None, hi: None }];
        assert_eq!(sample(&d, 20, 5), sample(&d, 20, 5));
        assert_ne!(sample(&d, 20, 5), sample(&d, 20, 6));
    }
}
