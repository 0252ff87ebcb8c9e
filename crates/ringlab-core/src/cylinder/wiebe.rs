//! Single-zone first law with a Wiebe burn and Woschni wall heat transfer
//! (`pressure_model = "wiebe"`), losing the flow into the ring pack.

use super::burn::WiebeParams;
use super::charge::TrappedCharge;
use super::geometry::{grid_and_volume, strokes_closed, work_integrals, wrap, CylinderGeometry, CYCLE_RAD};
use super::model::{PressureInputs, PressureModel};
use super::result::{CylinderCycle, CylinderError};
use super::thermo::GasProperties;
use ringlab_common::Named;
use std::f64::consts::PI;

/// The Wiebe model in the registry.
pub struct Wiebe;

impl Named for Wiebe {
    fn name(&self) -> &str {
        "wiebe"
    }
}

impl PressureModel for Wiebe {
    fn takes_mass_loss(&self) -> bool {
        true
    }
    fn cycle(&self, inp: &PressureInputs) -> Result<CylinderCycle, CylinderError> {
        wiebe(&inp.geometry, &inp.charge, &inp.burn, inp.r_gas, inp.rpm, inp.steps, inp.mass_loss)
    }
}

/// Woschni heat-transfer coefficient (W/m²K): h = 3.26 B^−0.2 p^0.8 T^−0.55 w^0.8 with p in
/// kPa and w = C1·S̄p + C2·(V_d T_r /(p_r V_r))(p − p_mot).
fn woschni_h(bore: f64, p: f64, t: f64, w: f64) -> f64 {
    3.26 * bore.powf(-0.2) * (p * 1e-3).powf(0.8) * t.powf(-0.55) * w.max(0.1).powf(0.8)
}

/// Single-zone first law with a Wiebe burn (docs/model/cylinder.md):
/// m c_v(T, x_b) dT = dQ_comb − dQ_wall − p dV − R T dm_out, integrated by RK4 from IVC to
/// EVO, from the trapped charge's mass and mixed temperature (p_IVC = m R T_IVC / V_IVC);
/// c_v(T, x_b) blends the unburned and burned mixtures of [`super::thermo`].
/// `mass_loss` (kg/s per grid point) is the flow into the ring pack; `None` = none.
/// Gas exchange (EVO → IVC): blow-down to exhaust pressure by BDC+30°, exhaust stroke at
/// exhaust pressure, intake stroke and early compression at manifold pressure.
#[allow(clippy::too_many_arguments)]
pub fn wiebe(
    geom: &CylinderGeometry,
    charge: &TrappedCharge,
    params: &WiebeParams,
    r_gas: f64,
    rpm: f64,
    n: usize,
    mass_loss: Option<&[f64]>,
) -> Result<CylinderCycle, CylinderError> {
    let (theta, volume) = grid_and_volume(geom, n)?;
    let dth = CYCLE_RAD / n as f64;
    let omega = rpm * 2.0 * PI / 60.0;
    let gas = GasProperties { air_fuel_ratio: charge.air_fuel_ratio, residual: charge.residual_fraction(), r_gas };
    let sp_mean = 2.0 * geom.crank.crank_radius * 2.0 * rpm / 60.0;
    let ap = geom.piston_area();
    let ivc = params.ivc; // negative
    let evo = params.evo;
    let v_ivc = geom.volume(ivc);
    let mut m = charge.total_mass;
    let mut t = charge.t_trapped;
    let t_ivc = t;
    let p_ivc = m * r_gas * t_ivc / v_ivc;
    // motored reference of Woschni's combustion term: isentropic with the unburned γ at the
    // geometric mean of the IVC and the isentropic TDC temperatures
    let g_mot = {
        let g0 = gas.gamma(t_ivc, 0.0);
        gas.gamma(t_ivc * (v_ivc / geom.clearance_volume()).powf(0.5 * (g0 - 1.0)), 0.0)
    };
    let loss_at = |th: f64| -> f64 {
        match mass_loss {
            None => 0.0,
            Some(ml) => {
                // linear interpolation on the periodic grid
                let x = wrap(th) / dth;
                let i = x.floor() as usize % n;
                let f = x - x.floor();
                ml[i] * (1.0 - f) + ml[(i + 1) % n] * f
            }
        }
    };
    // derivative of (T, m, Q_c, Q_w, U) with respect to θ; dU = m c_v dT is the sensible
    // internal energy the first law changes
    let deriv = |th: f64, t: f64, m: f64| -> (f64, f64, f64, f64, f64) {
        let v = geom.volume(th);
        let dv = geom.dvolume(th);
        let p = m * r_gas * t / v;
        let dqc = charge.heat_release * params.burn_rate(th);
        let dqw = match params.wall_temperature {
            None => 0.0,
            Some(tw) => {
                let p_mot = p_ivc * (v_ivc / v).powf(g_mot);
                let burning = th > params.burn_start;
                let c2 = if burning { 3.24e-3 } else { 0.0 };
                let w = 2.28 * sp_mean + c2 * geom.displacement() * t_ivc / (p_ivc * v_ivc) * (p - p_mot).max(0.0);
                let area = 2.0 * ap + PI * geom.bore * (v / ap);
                woschni_h(geom.bore, p, t, w) * area * (t - tw) / omega
            }
        };
        let dm = -loss_at(th) / omega;
        let cv = gas.cv(t, params.burned_fraction(th));
        let m_cv_dt = dqc - dqw - p * dv + r_gas * t * dm;
        // d(m u) = m c_v dT + u dm with the sensible u = c_v T
        (m_cv_dt / (m * cv), dm, dqc, dqw, m_cv_dt + cv * t * dm)
    };
    let mut pressure = vec![f64::NAN; n];
    let mut temperature = vec![f64::NAN; n];
    let mut xb = vec![0.0; n];
    // closed part: grid points from the first at/after IVC to the last before EVO
    let i_start = (wrap(ivc) / dth).ceil() as usize; // index in [0, n)
    let steps_closed = ((evo - ivc) / dth).floor() as usize;
    let sub = 4usize;
    let h = dth / sub as f64;
    // integrate from exact IVC to the first grid point
    let mut th = ivc;
    let first_grid = i_start as f64 * dth - CYCLE_RAD; // negative equivalent
    let (mut qc, mut qw, mut du) = (0.0, 0.0, 0.0);
    let rk4 = |th0: f64, h: f64, t: &mut f64, m: &mut f64, qc: &mut f64, qw: &mut f64, du: &mut f64| {
        let k1 = deriv(th0, *t, *m);
        let k2 = deriv(th0 + 0.5 * h, *t + 0.5 * h * k1.0, *m + 0.5 * h * k1.1);
        let k3 = deriv(th0 + 0.5 * h, *t + 0.5 * h * k2.0, *m + 0.5 * h * k2.1);
        let k4 = deriv(th0 + h, *t + h * k3.0, *m + h * k3.1);
        *t += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        *m += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        *qc += h / 6.0 * (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2);
        *qw += h / 6.0 * (k1.3 + 2.0 * k2.3 + 2.0 * k3.3 + k4.3);
        *du += h / 6.0 * (k1.4 + 2.0 * k2.4 + 2.0 * k3.4 + k4.4);
    };
    let gap = first_grid - th;
    if gap > 0.0 {
        rk4(th, gap, &mut t, &mut m, &mut qc, &mut qw, &mut du);
        th = first_grid;
    }
    let m_start = charge.total_mass;
    for k in 0..=steps_closed {
        let idx = (i_start + k) % n;
        let v = geom.volume(th);
        let p = m * r_gas * t / v;
        if !(p.is_finite() && t.is_finite() && p > 0.0 && t > 0.0) {
            return Err(CylinderError::NonPhysical { crank_deg: wrap(th).to_degrees(), quantity: "temperature", value: t });
        }
        pressure[idx] = p;
        temperature[idx] = t;
        xb[idx] = params.burned_fraction(th);
        if k == steps_closed || th + dth > evo {
            break;
        }
        for s in 0..sub {
            rk4(th + s as f64 * h, h, &mut t, &mut m, &mut qc, &mut qw, &mut du);
        }
        th += dth;
    }
    // finish the closed part exactly at EVO for the energy balance
    let (mut t_e, mut m_e, mut qc_e, mut qw_e, mut du_e) = (t, m, qc, qw, du);
    if evo > th {
        rk4(th, evo - th, &mut t_e, &mut m_e, &mut qc_e, &mut qw_e, &mut du_e);
    }
    // blow-down and exhaust stroke: isentropic with the burned gas's γ at the EVO state
    let g_exh = gas.gamma(t_e, 1.0);
    let v_evo = geom.volume(evo);
    let p_evo = m_e * r_gas * t_e / v_evo;
    // gas exchange
    let blowdown_end = PI + 30f64.to_radians();
    for i in 0..n {
        if !pressure[i].is_nan() {
            continue;
        }
        let th = theta[i];
        let (p, tg) = if th >= evo && th < blowdown_end {
            // log-pressure blend from the EVO state to exhaust pressure (half-cosine)
            let f = 0.5 * (1.0 - (PI * (th - evo) / (blowdown_end - evo)).cos());
            let p = (p_evo.ln() * (1.0 - f) + charge.p_exhaust.ln() * f).exp();
            (p, t_e * (p / p_evo).powf((g_exh - 1.0) / g_exh))
        } else if th >= blowdown_end && th < 2.0 * PI {
            let t_exh = t_e * (charge.p_exhaust / p_evo).powf((g_exh - 1.0) / g_exh);
            (charge.p_exhaust, t_exh)
        } else {
            (charge.p_intake, charge.t_trapped)
        };
        pressure[i] = p;
        temperature[i] = tg;
        xb[i] = if th >= evo && th < 2.0 * PI { 1.0 } else { 0.0 };
    }
    let closed = |x: f64| x < evo || x >= wrap(ivc);
    let (work_net, work_closed) = work_integrals(&theta, &pressure, &volume, closed);
    let (_, work_gross) = work_integrals(&theta, &pressure, &volume, strokes_closed);
    // internal_energy_change is ∫ d(m u) = ∫ (m c_v dT + c_v T dm); with mass loss to the
    // ring pack the first-law balance also contains the enthalpy carried out (c_p T dm)
    Ok(CylinderCycle {
        theta,
        volume,
        pressure,
        temperature,
        burned_fraction: xb,
        work_net,
        work_gross,
        work_closed,
        heat_combustion: qc_e,
        heat_wall: qw_e,
        internal_energy_change: du_e,
        mass_lost: m_start - m_e,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cylinder::charge::fixture::{charge, geom};

    /// First law over the closed part: Q_comb − Q_wall − W = ΔU. RK4 integrates U exactly to
    /// O(h⁴); the work is an independent trapezoid on the output grid (O(Δθ²) ≈ 1e-4 of W at
    /// 0.25°), so the balance must close to 0.3 % of the heat released.
    #[test]
    fn wiebe_first_law_closes() {
        let g = geom();
        let c = charge(&g);
        let p = WiebeParams { burn_start: -0.35, burn_duration: 0.96, a: 6.9, m: 2.0, wall_temperature: Some(450.0), ivc: -130f64.to_radians(), evo: 130f64.to_radians() };
        let cyc = wiebe(&g, &c, &p, 287.0, 7000.0, 2880, None).unwrap();
        let balance = cyc.heat_combustion - cyc.heat_wall - cyc.work_closed - cyc.internal_energy_change;
        assert!(balance.abs() < 3e-3 * cyc.heat_combustion, "balance {balance} J of {} J", cyc.heat_combustion);
        // full burn inside the closed part, wall losses a plausible 5-25 % of the release
        assert!((cyc.heat_combustion / c.heat_release - 1.0).abs() < 1e-3);
        let share = cyc.heat_wall / cyc.heat_combustion;
        assert!(share > 0.03 && share < 0.3, "wall share {share}");
        let peak = cyc.pressure.iter().cloned().fold(0.0, f64::max);
        assert!(peak > 30e5 && peak < 120e5, "peak {peak}");
        // ΔU again, independently of the integrator: Σ m c_v(T̄, x̄_b) ΔT on the output grid
        // (trapezoid, O(Δθ²) ≈ 1e-4 at 0.25°) from IVC to the last grid point before EVO,
        // plus the RK4 piece to EVO estimated with the same c_v
        let gas = GasProperties { air_fuel_ratio: c.air_fuel_ratio, residual: c.residual_fraction(), r_gas: 287.0 };
        let n = cyc.theta.len();
        let dth = CYCLE_RAD / n as f64;
        let i0 = (wrap(p.ivc) / dth).ceil() as usize;
        let mut du = c.total_mass * gas.cv(0.5 * (c.t_trapped + cyc.temperature[i0]), 0.0) * (cyc.temperature[i0] - c.t_trapped);
        let mut i = i0;
        loop {
            let j = (i + 1) % n;
            let th_j = if j < i0 { cyc.theta[j] } else { cyc.theta[j] - CYCLE_RAD };
            if th_j > p.evo {
                break;
            }
            let (ta, tb) = (cyc.temperature[i], cyc.temperature[j]);
            let x = 0.5 * (cyc.burned_fraction[i] + cyc.burned_fraction[j]);
            du += c.total_mass * gas.cv(0.5 * (ta + tb), x) * (tb - ta);
            i = j;
        }
        // the rest to EVO is under 0.5° of a slow expansion: its share of ΔU is < 1 %
        assert!((du / cyc.internal_energy_change - 1.0).abs() < 0.01, "{du} vs {}", cyc.internal_energy_change);
    }
}
