//! Greenwood–Tripp asperity contact with the exact statistical functions, and boundary
//! friction τ₀A_a + ςW_a (docs/model/film.md#greenwood-tripp-asperity-contact, docs/model/film.md#friction).
//!
//! F_n(λ) = ∫_λ^∞ (s − λ)^n φ(s) ds with φ the standard normal density. docs/model/film.md#greenwood-tripp-asperity-contact gives
//! F₂ and F_{5/2} in closed form; the solver uses a table of ln F built once from them
//! (linear in ln F, error < 1e-5 relative), because the Bessel evaluation is too slow for
//! the inner loop.

use crate::error::{non_negative, FilmError};
use crate::special::{bessel_k_quarter_scaled, erfc, gamma};
use std::f64::consts::{PI, SQRT_2};
use std::sync::OnceLock;

/// F₂(λ) = ½(λ²+1) erfc(λ/√2) − λ e^{−λ²/2}/√(2π), exact for every λ.
pub fn gt_f2(lambda: f64) -> f64 {
    let l = lambda;
    let v = 0.5 * (l * l + 1.0) * erfc(l / SQRT_2) - l * (-0.5 * l * l).exp() / (2.0 * PI).sqrt();
    v.max(0.0)
}

/// F_{5/2}(λ) = e^{−λ²/4} λ^{3/2} [(2λ²+3) K_{3/4}(λ²/4) − (2λ²+5) K_{1/4}(λ²/4)] / (8√π)
/// for λ > 0; F_{5/2}(0) = 2^{3/4} Γ(7/4)/√(2π) (the limit). λ < 0 is clamped to 0: the
/// solver keeps the gap positive. Above λ = 38 the value underflows to 0.
pub fn gt_f52(lambda: f64) -> f64 {
    if lambda.is_nan() {
        return f64::NAN;
    }
    if lambda <= 0.0 {
        return 2f64.powf(0.75) * gamma(1.75) / (2.0 * PI).sqrt();
    }
    if lambda > 38.0 {
        return 0.0;
    }
    let l2 = lambda * lambda;
    let (k14, k34) = bessel_k_quarter_scaled(0.25 * l2);
    // both K are scaled by e^{λ²/4}; together with the prefactor e^{−λ²/4}: e^{−λ²/2}
    let v = (-0.5 * l2).exp() * lambda.powf(1.5) * ((2.0 * l2 + 3.0) * k34 - (2.0 * l2 + 5.0) * k14)
        / (8.0 * PI.sqrt());
    v.max(0.0)
}

const TABLE_MAX: f64 = 10.0;
const TABLE_PER_UNIT: f64 = 256.0;

/// One log-linear table: the value at each node and the step of ln F to the next, so
/// that an interpolation is F_i · exp(f Δ_i) with a small argument (|f Δ| < 0.05 over the
/// table, see [`exp_small`]) instead of a libm `exp` of the interpolated logarithm.
struct LogTable {
    value: Vec<f64>,
    dln: Vec<f64>,
}

impl LogTable {
    fn new(ln: &[f64]) -> Self {
        let dln: Vec<f64> = ln.windows(2).map(|w| w[1] - w[0]).chain(std::iter::once(0.0)).collect();
        LogTable { value: ln.iter().map(|v| v.exp()).collect(), dln }
    }
}

struct GtTable {
    ln_f52: LogTable,
    ln_f2: LogTable,
}

fn table() -> &'static GtTable {
    static T: OnceLock<GtTable> = OnceLock::new();
    T.get_or_init(|| {
        let n = (TABLE_MAX * TABLE_PER_UNIT) as usize + 2;
        let lam = |i: usize| i as f64 / TABLE_PER_UNIT;
        GtTable {
            ln_f52: LogTable::new(&(0..n).map(|i| gt_f52(lam(i)).ln()).collect::<Vec<_>>()),
            ln_f2: LogTable::new(&(0..n).map(|i| gt_f2(lam(i)).ln()).collect::<Vec<_>>()),
        }
    })
}

#[inline]
fn interp(tab: &LogTable, lambda: f64) -> f64 {
    let l = lambda.max(0.0);
    if l >= TABLE_MAX {
        return 0.0;
    }
    let s = l * TABLE_PER_UNIT;
    let i = s as usize;
    let f = s - i as f64;
    tab.value[i] * exp_small(f * tab.dln[i])
}

/// eˣ for |x| ≤ 0.05 (the largest step of ln F₂ or ln F_{5/2} between table nodes is
/// 0.04, at λ = 10): Taylor series to x⁹, truncation below 0.05¹⁰/10! ≈ 3e-20, so the
/// result equals libm's `exp` to round-off (checked in the tests).
#[inline]
fn exp_small(x: f64) -> f64 {
    const C: [f64; 10] = [1.0, 1.0, 1.0 / 2.0, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0, 1.0 / 5040.0, 1.0 / 40320.0, 1.0 / 362880.0];
    let mut r = C[9];
    for c in C[..9].iter().rev() {
        r = r * x + c;
    }
    r
}

/// The solver's tables of ln F₂ and ln F_{5/2}, fetched once per solve so the per-node
/// lookups have no synchronisation.
#[derive(Clone, Copy)]
pub struct GtTables(&'static GtTable);

impl GtTables {
    /// The tables (built on first use).
    #[inline]
    pub fn get() -> GtTables {
        GtTables(table())
    }
    /// F_{5/2}(λ), as [`gt_f52_fast`].
    #[inline]
    pub fn f52(self, lambda: f64) -> f64 {
        interp(&self.0.ln_f52, lambda)
    }
    /// F₂(λ), as [`gt_f2_fast`].
    #[inline]
    pub fn f2(self, lambda: f64) -> f64 {
        interp(&self.0.ln_f2, lambda)
    }
}

/// Fast tabulated F_{5/2}(λ) (relative error < 1e-5 for 0 ≤ λ < 10, 0 beyond; F_{5/2}(10) ≈ 1e-24).
#[inline]
pub fn gt_f52_fast(lambda: f64) -> f64 {
    interp(&table().ln_f52, lambda)
}

/// Fast tabulated F₂(λ), as [`gt_f52_fast`].
#[inline]
pub fn gt_f2_fast(lambda: f64) -> f64 {
    interp(&table().ln_f2, lambda)
}

/// Reduced modulus 1/E* = (1−ν₁²)/E₁ + (1−ν₂²)/E₂ (docs/model/film.md#greenwood-tripp-asperity-contact).
pub fn reduced_modulus(e1_pa: f64, nu1: f64, e2_pa: f64, nu2: f64) -> f64 {
    1.0 / ((1.0 - nu1 * nu1) / e1_pa + (1.0 - nu2 * nu2) / e2_pa)
}

/// Greenwood–Tripp rough-surface contact parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AsperityContact {
    /// Composite RMS roughness σ = √(σ_ring² + σ_liner²), m. 0 disables contact.
    pub sigma_m: f64,
    /// Roughness parameter ηβσ (summit density × summit radius × σ), dimensionless.
    pub eta_beta_sigma: f64,
    /// σ/β (roughness over summit radius), dimensionless.
    pub sigma_over_beta: f64,
    /// Reduced modulus E*, Pa.
    pub e_star_pa: f64,
}

impl AsperityContact {
    /// No asperity contact (smooth surfaces).
    pub fn smooth() -> Self {
        AsperityContact { sigma_m: 0.0, eta_beta_sigma: 0.0, sigma_over_beta: 0.0, e_star_pa: 0.0 }
    }

    /// Check the parameters (field names as in a config).
    pub fn validate(&self) -> Result<(), FilmError> {
        non_negative("contact.sigma", self.sigma_m, "m")?;
        non_negative("contact.eta_beta_sigma", self.eta_beta_sigma, "")?;
        non_negative("contact.sigma_over_beta", self.sigma_over_beta, "")?;
        non_negative("contact.e_star", self.e_star_pa, "Pa")?;
        Ok(())
    }

    /// Whether any contact can happen.
    pub fn is_active(&self) -> bool {
        self.sigma_m > 0.0 && self.eta_beta_sigma > 0.0 && self.e_star_pa > 0.0 && self.sigma_over_beta > 0.0
    }

    /// Pressure coefficient K in p_a = K F_{5/2}(h/σ), Pa.
    pub fn pressure_coefficient(&self) -> f64 {
        if !self.is_active() {
            return 0.0;
        }
        16.0 * SQRT_2 / 15.0 * PI * self.eta_beta_sigma.powi(2) * self.sigma_over_beta.sqrt() * self.e_star_pa
    }

    /// Local asperity pressure at gap h (exact F_{5/2}), Pa.
    pub fn pressure(&self, h_m: f64) -> f64 {
        if !self.is_active() {
            return 0.0;
        }
        self.pressure_coefficient() * gt_f52(h_m / self.sigma_m)
    }

    /// Real-contact area fraction A_a/A at gap h (exact F₂).
    pub fn area_fraction(&self, h_m: f64) -> f64 {
        if !self.is_active() {
            return 0.0;
        }
        PI * PI * self.eta_beta_sigma.powi(2) * gt_f2(h_m / self.sigma_m)
    }
}

/// Boundary friction of asperity contacts: τ₀ A_a + ς W_a.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BoundaryFriction {
    /// Limiting shear strength of the boundary film τ₀, Pa.
    pub tau0_pa: f64,
    /// Pressure coefficient ς of the boundary shear strength (dimensionless).
    pub coefficient: f64,
}

impl BoundaryFriction {
    /// Bare grey cast-iron ring on Nikasil: τ₀ = 2 MPa, ς = 0.17 — the values used for
    /// iron/steel ring-liner contacts with ZDDP-formulated oil (Teodorescu et al. 2003,
    /// Styles et al. 2014).
    pub fn iron_on_nikasil() -> Self {
        BoundaryFriction { tau0_pa: 2.0e6, coefficient: 0.17 }
    }

    /// MoS₂-coated ring on Nikasil: τ₀ = 1 MPa, ς = 0.08. MoS₂ is a lamellar solid lubricant
    /// with low interlayer shear strength; measured boundary coefficients in oil are about
    /// 0.05–0.1, hence lower than bare iron (docs/model/film.md#friction gives the pairs).
    pub fn mos2_on_nikasil() -> Self {
        BoundaryFriction { tau0_pa: 1.0e6, coefficient: 0.08 }
    }

    /// Check the parameters.
    pub fn validate(&self) -> Result<(), FilmError> {
        non_negative("boundary.tau0", self.tau0_pa, "Pa")?;
        non_negative("boundary.coefficient", self.coefficient, "")?;
        Ok(())
    }

    /// Friction magnitude per unit circumference from contact area (m per m) and asperity load (N/m).
    pub fn force(&self, area_m: f64, load_n_per_m: f64) -> f64 {
        self.tau0_pa * area_m + self.coefficient * load_n_per_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f52_limit_at_zero_matches_small_lambda() {
        let f0 = gt_f52(0.0);
        assert!((f0 - 0.616_634).abs() < 1e-5, "F5/2(0) = {f0}");
        assert!(((gt_f52(1e-6) - f0) / f0).abs() < 1e-4);
        assert!((gt_f2(0.0) - 0.5).abs() < 1e-14);
    }

    #[test]
    fn small_exp_equals_libm_exp_over_the_tables() {
        let t = table();
        for tab in [&t.ln_f52, &t.ln_f2] {
            let big = tab.dln.iter().fold(0.0f64, |m, d| m.max(d.abs()));
            assert!(big <= 0.05, "largest step of ln F {big} outside exp_small's range");
        }
        let mut x = -0.05;
        while x <= 0.05 {
            assert!((exp_small(x) - x.exp()).abs() <= 2.0 * f64::EPSILON * x.exp(), "x = {x}");
            x += 1e-4;
        }
        // and the interpolant is the log-linear one it replaces, to round-off
        let mut l = 0.0;
        while l < 9.99 {
            let s = l * TABLE_PER_UNIT;
            let (i, f) = (s as usize, s - (s as usize) as f64);
            let ln = |tab: &LogTable, i: usize| tab.value[i].ln();
            let old = (ln(&t.ln_f52, i) + f * (ln(&t.ln_f52, i + 1) - ln(&t.ln_f52, i))).exp();
            assert!((gt_f52_fast(l) - old).abs() <= 1e-13 * old, "λ = {l}");
            l += 0.0037;
        }
    }

    #[test]
    fn table_matches_exact() {
        let mut l = 0.0;
        while l < 9.9 {
            for (fast, exact) in [(gt_f52_fast(l), gt_f52(l)), (gt_f2_fast(l), gt_f2(l))] {
                assert!(((fast - exact) / exact).abs() < 1e-5, "λ = {l}: {fast} vs {exact}");
            }
            l += 0.0371;
        }
    }

    #[test]
    fn presets_order_and_modulus() {
        assert!(BoundaryFriction::mos2_on_nikasil().coefficient < BoundaryFriction::iron_on_nikasil().coefficient);
        // two like surfaces (illustrative): E* = E / (2 (1 − ν²)) = 200 GPa / 1.82
        let e = reduced_modulus(200e9, 0.3, 200e9, 0.3);
        assert!((e - 200e9 / 1.82).abs() < 1e-3 * 1e9, "E* = {e}");
    }
}
