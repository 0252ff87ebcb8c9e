//! The input distributions of an uncertainty study and their inverse CDFs
//! (docs/calibrate.md, "Uncertainty bands").

use statrs::distribution::{ContinuousCDF, Normal};

/// One uncertain input, in the unit the configuration writes the key in.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "distribution", rename_all = "lowercase")]
pub enum Distribution {
    /// Uniform on [lo, hi].
    Uniform { lo: f64, hi: f64 },
    /// Normal with mean and standard deviation, truncated to [lo, hi] when given.
    Normal { mean: f64, sd: f64, lo: Option<f64>, hi: Option<f64> },
    /// Triangular on [lo, hi] with its peak at mode.
    Triangular { lo: f64, mode: f64, hi: f64 },
}

impl Distribution {
    /// Why the parameters do not make a distribution: the field, its value and what is allowed.
    pub fn check(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| if v.is_finite() { Ok(()) } else { Err(format!("`{name}` = {v} must be a finite number")) };
        match *self {
            Distribution::Uniform { lo, hi } => {
                finite("lo", lo)?;
                finite("hi", hi)?;
                if !(lo < hi) {
                    return Err(format!("`hi` = {hi} must be above `lo` = {lo}"));
                }
            }
            Distribution::Normal { mean, sd, lo, hi } => {
                finite("mean", mean)?;
                finite("sd", sd)?;
                if !(sd > 0.0) {
                    return Err(format!("`sd` = {sd} must be above 0"));
                }
                if let Some(l) = lo {
                    finite("lo", l)?;
                }
                if let Some(h) = hi {
                    finite("hi", h)?;
                }
                if let (Some(l), Some(h)) = (lo, hi) {
                    if !(l < h) {
                        return Err(format!("`hi` = {h} must be above `lo` = {l}"));
                    }
                }
                // a truncation far in a tail leaves no probability to sample from in f64
                let (a, b) = self.normal_cdf_range();
                if !(b - a > 1e-12) {
                    return Err(format!("the truncation [{}, {}] holds no probability of the normal with mean {mean} and sd {sd}: keep lo/hi within a few sd of the mean", lo.map_or("-inf".into(), |v| v.to_string()), hi.map_or("inf".into(), |v| v.to_string())));
                }
            }
            Distribution::Triangular { lo, mode, hi } => {
                finite("lo", lo)?;
                finite("mode", mode)?;
                finite("hi", hi)?;
                if !(lo < hi) {
                    return Err(format!("`hi` = {hi} must be above `lo` = {lo}"));
                }
                if !(lo..=hi).contains(&mode) {
                    return Err(format!("`mode` = {mode} must lie in [lo, hi] = [{lo}, {hi}]"));
                }
            }
        }
        Ok(())
    }

    fn std_normal() -> Normal {
        // mean 0, sd 1 are valid parameters
        Normal::new(0.0, 1.0).unwrap_or_else(|_| unreachable!())
    }

    /// Φ of the truncation bounds in standard units (0, 1 when not truncated).
    fn normal_cdf_range(&self) -> (f64, f64) {
        match *self {
            Distribution::Normal { mean, sd, lo, hi } => {
                let n = Self::std_normal();
                (lo.map_or(0.0, |l| n.cdf((l - mean) / sd)), hi.map_or(1.0, |h| n.cdf((h - mean) / sd)))
            }
            _ => (0.0, 1.0),
        }
    }

    /// The inverse CDF at `u` in (0, 1).
    pub fn quantile(&self, u: f64) -> f64 {
        match *self {
            Distribution::Uniform { lo, hi } => lo + u * (hi - lo),
            Distribution::Normal { mean, sd, lo, hi } => {
                // truncated normal: the untruncated quantile at Φ(a) + u (Φ(b) − Φ(a)),
                // clamped so rounding at the bounds cannot leave [lo, hi]
                let (a, b) = self.normal_cdf_range();
                let x = mean + sd * Self::std_normal().inverse_cdf(a + u * (b - a));
                x.clamp(lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY))
            }
            Distribution::Triangular { lo, mode, hi } => {
                let c = (mode - lo) / (hi - lo);
                if u < c {
                    lo + (u * (hi - lo) * (mode - lo)).sqrt()
                } else {
                    hi - ((1.0 - u) * (hi - lo) * (hi - mode)).sqrt()
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_quantiles() {
        let u = Distribution::Uniform { lo: 2.0, hi: 6.0 };
        assert!((u.quantile(0.25) - 3.0).abs() < 1e-15);
        // standard normal: z(0.975) = 1.959964, z(0.05) = −1.644854 (tables)
        let n = Distribution::Normal { mean: 10.0, sd: 2.0, lo: None, hi: None };
        assert!((n.quantile(0.975) - (10.0 + 2.0 * 1.959_963_985)).abs() < 1e-8);
        assert!((n.quantile(0.05) - (10.0 - 2.0 * 1.644_853_627)).abs() < 1e-8);
        assert!((n.quantile(0.5) - 10.0).abs() < 1e-12);
        // truncated to [mean, ∞): the half-normal, whose median is mean + sd·z(0.75) = 0.674490 sd
        let h = Distribution::Normal { mean: 0.0, sd: 1.0, lo: Some(0.0), hi: None };
        assert!((h.quantile(0.5) - 0.674_489_750).abs() < 1e-8);
        assert!(h.quantile(1e-9) >= 0.0);
        // triangular on [0, 1] with mode 0.5: F(x) = 2x² below the mode, so F⁻¹(1/8) = 1/4
        let t = Distribution::Triangular { lo: 0.0, mode: 0.5, hi: 1.0 };
        assert!((t.quantile(0.125) - 0.25).abs() < 1e-15);
        assert!((t.quantile(0.875) - 0.75).abs() < 1e-15);
        assert!((t.quantile(0.5) - 0.5).abs() < 1e-15);
        // mode at lo: F(x) = 1 − (1 − x)², F⁻¹(0.75) = 0.5
        let t = Distribution::Triangular { lo: 0.0, mode: 0.0, hi: 1.0 };
        assert!((t.quantile(0.75) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn bad_parameters_are_named() {
        assert!(Distribution::Uniform { lo: 1.0, hi: 1.0 }.check().unwrap_err().contains("`hi` = 1"));
        assert!(Distribution::Normal { mean: 0.0, sd: 0.0, lo: None, hi: None }.check().unwrap_err().contains("`sd` = 0"));
        assert!(Distribution::Normal { mean: 0.0, sd: 1.0, lo: Some(50.0), hi: Some(60.0) }.check().unwrap_err().contains("no probability"));
        assert!(Distribution::Triangular { lo: 0.0, mode: 2.0, hi: 1.0 }.check().unwrap_err().contains("`mode` = 2"));
        assert!(Distribution::Uniform { lo: f64::NAN, hi: 1.0 }.check().unwrap_err().contains("`lo`"));
        assert!(Distribution::Normal { mean: 0.0, sd: 1.0, lo: Some(-1.0), hi: Some(2.0) }.check().is_ok());
    }
}
