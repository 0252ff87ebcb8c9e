//! The manifold pressure from the quasi-steady balance of the carburettor's air flow against
//! the engine's demand (docs/model/intake.md): the plenum between carburettor and valve is
//! small, so over many cycles what comes in equals what the cylinder takes.

use super::carburettor::{orifice_mass_flow, Carburettor};

/// What the engine draws: ṁ = η_v ρ_im V_d N/120 with ρ_im = p_im/(R T_amb).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineDemand {
    /// Displaced volume V_d (m³).
    pub displacement: f64,
    pub rpm: f64,
    /// Volumetric efficiency relative to manifold density (–).
    pub volumetric_efficiency: f64,
}

impl EngineDemand {
    /// Air mass flow (kg/s) at manifold pressure `p_im` and temperature `t_im`.
    pub fn mass_flow(&self, p_im: f64, t_im: f64, r_gas: f64) -> f64 {
        self.volumetric_efficiency * p_im / (r_gas * t_im) * self.displacement * self.rpm / 120.0
    }
}

/// The balanced manifold state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManifoldState {
    /// p_im / p_amb (–).
    pub ratio: f64,
    /// Air mass flow through carburettor and engine (kg/s).
    pub mass_flow: f64,
    /// Whether the slide opening is choked (ratio below the critical).
    pub choked: bool,
}

/// Solve, at slide lift fraction `throttle`, ṁ_carb(r) = ṁ_engine(r) for r = p_im/p_amb by bisection on (0, 1). The residual
/// ṁ_carb − ṁ_engine is positive at r → 0 (choked inflow, no demand) and negative at r = 1
/// (no inflow), and strictly decreasing between (the inflow falls, the demand rises), so the
/// root exists, is unique, and bisection to 1e-13 in r (45 halvings) always converges.
pub fn manifold_balance(carb: &Carburettor, throttle: f64, demand: &EngineDemand, p_amb: f64, t_amb: f64, r_gas: f64, gamma: f64) -> ManifoldState {
    let a = carb.effective_area(throttle);
    let f = |r: f64| orifice_mass_flow(a, p_amb, t_amb, r * p_amb, r_gas, gamma) - demand.mass_flow(r * p_amb, t_amb, r_gas);
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    while hi - lo > 1e-13 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ratio = 0.5 * (lo + hi);
    let crit = (2.0 / (gamma + 1.0)).powf(gamma / (gamma - 1.0));
    ManifoldState { ratio, mass_flow: demand.mass_flow(ratio * p_amb, t_amb, r_gas), choked: ratio < crit }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn carb() -> Carburettor {
        Carburettor { bore: 0.039, discharge_coefficient: 0.8, idle_area: 10e-6 }
    }
    const P: f64 = 101_325.0;
    const T: f64 = 293.15;

    /// Mass in = mass out at the corners of the operating range (throttle 0/1 × 1000/13 000
    /// rpm) and inside; the bisection stops at 1e-13 in r, and the residual's slope is below
    /// 1 kg/s per unit r, so the flows agree to 1e-9 of the flow.
    #[test]
    fn balance_closes_at_the_corners() {
        for throttle in [0.0, 0.05, 0.5, 1.0] {
            for rpm in [1000.0, 3000.0, 7000.0, 13_000.0] {
                let d = EngineDemand { displacement: 510e-6, rpm, volumetric_efficiency: 0.9 };
                let s = manifold_balance(&carb(), throttle, &d, P, T, 287.0, 1.4);
                assert!(s.ratio > 0.0 && s.ratio < 1.0, "{throttle} {rpm}: {}", s.ratio);
                let inflow = orifice_mass_flow(carb().effective_area(throttle), P, T, s.ratio * P, 287.0, 1.4);
                assert!((inflow / s.mass_flow - 1.0).abs() < 1e-9, "{throttle} {rpm}: {inflow} vs {}", s.mass_flow);
            }
        }
    }

    /// Opening the slide raises the manifold pressure; more speed lowers it.
    #[test]
    fn manifold_pressure_monotonic() {
        for rpm in [1000.0, 5000.0, 13_000.0] {
            let d = EngineDemand { displacement: 510e-6, rpm, volumetric_efficiency: 0.9 };
            let mut last = 0.0;
            for i in 0..=50 {
                let r = manifold_balance(&carb(), i as f64 / 50.0, &d, P, T, 287.0, 1.4).ratio;
                assert!(r > last, "rpm {rpm} throttle {}: {r} after {last}", i as f64 / 50.0);
                last = r;
            }
        }
        let at = |rpm| manifold_balance(&carb(), 0.3, &EngineDemand { displacement: 510e-6, rpm, volumetric_efficiency: 0.9 }, P, T, 287.0, 1.4).ratio;
        assert!(at(3000.0) > at(9000.0));
    }

    /// Closed slide at high speed: the idle area chokes and the flow is the choked flow.
    #[test]
    fn closed_slide_chokes() {
        let d = EngineDemand { displacement: 510e-6, rpm: 13_000.0, volumetric_efficiency: 0.9 };
        let s = manifold_balance(&carb(), 0.0, &d, P, T, 287.0, 1.4);
        assert!(s.choked, "{}", s.ratio);
        let g: f64 = 1.4;
        let choked = 10e-6 * P / (287.0 * T).sqrt() * g.sqrt() * (2.0 / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0)));
        assert!((s.mass_flow / choked - 1.0).abs() < 1e-9);
    }
}
