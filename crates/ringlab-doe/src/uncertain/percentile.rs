//! Sample percentiles: linear interpolation between order statistics, Hyndman & Fan's
//! (1996) definition 7 (the default of R's `quantile` and NumPy's `percentile`).

/// The `p`-quantile (0 ≤ p ≤ 1) of `values`: sorted x₍₀₎ ≤ … ≤ x₍ₙ₋₁₎, h = (n − 1) p, the
/// result x₍⌊h⌋₎ + (h − ⌊h⌋)(x₍⌊h⌋+1₎ − x₍⌊h⌋₎). NaN for no values; non-finite values are
/// the caller's to leave out.
pub fn percentile(values: &[f64], p: f64) -> f64 {
    if values.is_empty() || !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let h = (v.len() - 1) as f64 * p;
    let i = h.floor() as usize;
    if i + 1 >= v.len() {
        return v[v.len() - 1];
    }
    v[i] + (h - i as f64) * (v[i + 1] - v[i])
}

/// The 5 %, 50 % and 95 % percentiles of one output.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Band {
    pub p05: f64,
    pub p50: f64,
    pub p95: f64,
}

impl Band {
    pub fn of(values: &[f64]) -> Band {
        Band { p05: percentile(values, 0.05), p50: percentile(values, 0.5), p95: percentile(values, 0.95) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn definition_7() {
        let v = [4.0, 1.0, 3.0, 2.0];
        assert_eq!(percentile(&v, 0.0), 1.0);
        assert_eq!(percentile(&v, 1.0), 4.0);
        assert_eq!(percentile(&v, 0.5), 2.5);
        // h = 3·0.05 = 0.15
        assert!((percentile(&v, 0.05) - 1.15).abs() < 1e-15);
        assert_eq!(percentile(&[7.0], 0.95), 7.0);
        assert!(percentile(&[], 0.5).is_nan());
    }
}
