//! A flat-slide carburettor: the open area under a slide with a straight lower edge in a
//! round bore (a circular segment), plus a fixed idle/leak area, through which the air flows
//! as through an isentropic nozzle with a discharge coefficient (docs/model/intake.md).

use std::f64::consts::PI;

/// Geometry and flow coefficients of a flat-slide carburettor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Carburettor {
    /// Bore diameter D at the slide (m).
    pub bore: f64,
    /// Discharge coefficient C_d of the slide opening (–).
    pub discharge_coefficient: f64,
    /// Effective area (C_d included) open with the slide on its idle stop: idle circuit and
    /// running clearance of the slide (m²).
    pub idle_area: f64,
}

/// Area of the circular segment of height `h` cut from a circle of diameter `d`:
/// A = R² acos((R − h)/R) − (R − h) √(2Rh − h²), h clamped to [0, d].
pub fn segment_area(d: f64, h: f64) -> f64 {
    let r = 0.5 * d;
    let h = h.clamp(0.0, d);
    let c = ((r - h) / r).clamp(-1.0, 1.0);
    r * r * c.acos() - (r - h) * (2.0 * r * h - h * h).max(0.0).sqrt()
}

/// Isentropic nozzle flow function Ψ(p_down/p_up) of ṁ = C_d A p₀/√(R T₀) Ψ (Heywood 1988,
/// App. C): subsonic √(2γ/(γ−1) (r^(2/γ) − r^((γ+1)/γ))), constant below the critical ratio
/// (2/(γ+1))^(γ/(γ−1)) where the throat is choked.
pub fn flow_function(ratio: f64, gamma: f64) -> f64 {
    let crit = (2.0 / (gamma + 1.0)).powf(gamma / (gamma - 1.0));
    let r = ratio.clamp(crit, 1.0);
    (2.0 * gamma / (gamma - 1.0) * (r.powf(2.0 / gamma) - r.powf((gamma + 1.0) / gamma))).max(0.0).sqrt()
}

/// Mass flow (kg/s) through an effective area `a_eff` (C_d A) from stagnation state (p0, t0)
/// into pressure `p_down` (p_down ≥ p0 gives no flow: the engine does not blow back here).
pub fn orifice_mass_flow(a_eff: f64, p0: f64, t0: f64, p_down: f64, r_gas: f64, gamma: f64) -> f64 {
    if p_down >= p0 {
        return 0.0;
    }
    a_eff * p0 / (r_gas * t0).sqrt() * flow_function(p_down / p0, gamma)
}

impl Carburettor {
    /// Effective flow area C_d A_segment(x D) + A_idle at slide lift fraction `throttle` (0–1).
    pub fn effective_area(&self, throttle: f64) -> f64 {
        let x = throttle.clamp(0.0, 1.0);
        self.discharge_coefficient * segment_area(self.bore, x * self.bore) + self.idle_area
    }
    /// Full-bore geometric area πD²/4.
    pub fn bore_area(&self) -> f64 {
        0.25 * PI * self.bore * self.bore
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The segment against the integral of the chord width 2√(R² − y²) over the open height
    /// (midpoint rule, 20 000 strips: error ≈ 1e-7 relative away from the square-root ends),
    /// and the closed ends 0, ½ and full circle.
    #[test]
    fn segment_area_is_the_geometry() {
        let d = 0.039;
        let r = 0.5 * d;
        assert_eq!(segment_area(d, 0.0), 0.0);
        assert!((segment_area(d, r) - 0.5 * PI * r * r).abs() < 1e-15);
        assert!((segment_area(d, d) - PI * r * r).abs() < 1e-15);
        for h in [0.002, 0.0078, 0.0195, 0.03] {
            let n = 20_000;
            let dy = h / n as f64;
            let a: f64 = (0..n).map(|i| {
                let y = -r + (i as f64 + 0.5) * dy;
                2.0 * (r * r - y * y).max(0.0).sqrt() * dy
            }).sum();
            assert!((segment_area(d, h) / a - 1.0).abs() < 1e-5, "h {h}: {} vs {a}", segment_area(d, h));
        }
    }

    /// Choked flow against the closed form C_d A p₀/√(RT₀) √γ (2/(γ+1))^((γ+1)/(2(γ−1))) and the
    /// subsonic branch against Bernoulli with density at the throat, ρ₀ r^(1/γ), written as the
    /// energy equation: ṁ = A ρ₀ r^(1/γ) √(2 c_p T₀ (1 − r^((γ−1)/γ))). Both are algebraic
    /// rewrites of the nozzle relations, so round-off only: 1e-12.
    #[test]
    fn orifice_flow_matches_closed_forms() {
        let (p0, t0, r_gas, g, a): (f64, f64, f64, f64, f64) = (101_325.0, 293.15, 287.0, 1.4, 1e-4);
        let choked = a * p0 / (r_gas * t0).sqrt() * g.sqrt() * (2.0 / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0)));
        for r in [0.1_f64, 0.3, 0.5] {
            let m = orifice_mass_flow(a, p0, t0, r * p0, r_gas, g);
            assert!((m / choked - 1.0).abs() < 1e-12, "r {r}: {m} vs {choked}");
        }
        let cp = g * r_gas / (g - 1.0);
        for r in [0.6_f64, 0.8, 0.95, 0.999] {
            let rho_t = p0 / (r_gas * t0) * r.powf(1.0 / g);
            let u = (2.0 * cp * t0 * (1.0 - r.powf((g - 1.0) / g))).sqrt();
            let m = orifice_mass_flow(a, p0, t0, r * p0, r_gas, g);
            assert!((m / (a * rho_t * u) - 1.0).abs() < 1e-12, "r {r}");
            assert!(m < choked);
        }
        assert_eq!(orifice_mass_flow(a, p0, t0, p0, r_gas, g), 0.0);
        assert_eq!(orifice_mass_flow(a, p0, t0, 1.1 * p0, r_gas, g), 0.0);
    }

    #[test]
    fn area_grows_with_lift() {
        let c = Carburettor { bore: 0.039, discharge_coefficient: 0.8, idle_area: 8e-6 };
        assert!((c.effective_area(0.0) - 8e-6).abs() < 1e-18);
        let mut last = 0.0;
        for i in 0..=100 {
            let a = c.effective_area(i as f64 / 100.0);
            assert!(a > last);
            last = a;
        }
        assert!((last - (0.8 * c.bore_area() + 8e-6)).abs() < 1e-15);
    }
}
