//! Gas loads of the conform study's open-ring solve from the coupled cycle (docs/conform.md,
//! "Gas from the cycle"): the ring-pack gas state at a crank angle, or at the cycle's worst
//! crank angle for the ring's seal.

use rayon::prelude::*;
use serde::Serialize;

use crate::coupled::{solve_coupled, CoupledInputs};
use crate::error::StudyError;
use crate::open_conform::gas_loads_at;
use crate::params::{Config, ConfigError, DistortionOrder};
use crate::ringpack::PackTemperatures;
use ringlab_common::Qty;
use ringlab_ring::conform::{run_open_ring, GasLoads, GasPressure, OpenRingInput};

/// The gas state the open ring was solved in.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct CycleGasPoint {
    /// Crank angle of the cycle step (deg after firing TDC).
    pub crank_deg: f64,
    /// Absolute pressures at that step (bar): behind the ring, on the land above and below.
    pub p_behind_bar: f64,
    pub p_above_bar: f64,
    pub p_below_bar: f64,
    /// Whether the step was chosen as the worst of the cycle.
    pub worst: bool,
    /// Steps of the cycle searched for the worst one (0 for a given crank angle) and how many
    /// of them the open-ring solve did not settle on (left out of the search).
    pub steps_searched: usize,
    pub steps_failed: usize,
}

/// Step of a cycle of `n` steps nearest `crank_deg` (any real angle, taken modulo 720°).
pub fn step_at(crank_deg: f64, n: usize) -> usize {
    ((crank_deg.rem_euclid(720.0) / 720.0 * n as f64).round() as usize) % n.max(1)
}

fn pressures(cfg: &Config, k: usize, g: &ringlab_gas::GasStepResult) -> (f64, f64, f64) {
    let slot = crate::ringpack::network_slot(cfg, k);
    crate::ringpack::ring_pressures(g, k, slot, cfg.operating.crankcase_pressure_pa())
}

/// Gas loads on compression ring `k` at `crank_deg` of the coupled cycle at the configured
/// operating point, or (`crank_deg` None) at the crank angle where the open ring `base`
/// (its gas replaced step by step) leaks most: the largest light-gap leak area; among equal
/// areas (a ring sealing all round has none) the smallest contact fraction, then the
/// earliest angle. Every step of the cycle is searched, in parallel; the choice does not
/// depend on the thread count.
pub fn cycle_gas(cfg: &Config, k: usize, crank_deg: Option<f64>, base: &OpenRingInput, temps: &PackTemperatures) -> Result<(GasLoads, CycleGasPoint), StudyError> {
    if let Some(a) = crank_deg {
        if !a.is_finite() {
            return Err(ConfigError::Invalid { path: "conform crank_deg".into(), value: format!("{a} deg"), requirement: "must be a finite crank angle".into() }.into());
        }
    }
    // the cycle runs in the study's bore (a distortion file already read: its orders 1..=64,
    // as `conformability::inline_distortion_file` gives them)
    let mut cc = cfg.clone();
    if cc.liner.bore_distortion_file.take().is_some() {
        cc.liner.bore_distortion = base
            .distortion
            .decompose()
            .iter()
            .filter(|o| (1..=64).contains(&o.order) && o.amplitude_m >= 1e-9)
            .map(|o| DistortionOrder { order: o.order as u32, amplitude: Qty::new(o.amplitude_m), phase: Qty::new(o.phase_rad) })
            .collect();
    }
    let cfg = &cc;
    let mut inputs = CoupledInputs::from_config(cfg);
    inputs.temps = temps.clone();
    let cyc = solve_coupled(cfg, None, &inputs)?;
    let steps = &cyc.gas.steps;
    let n = steps.len();
    let theta = &cyc.engine.theta;
    let point = |i: usize, worst: bool, searched: usize, failed: usize| {
        let (above, below, behind) = pressures(cfg, k, &steps[i]);
        CycleGasPoint { crank_deg: theta[i].to_degrees(), p_behind_bar: behind * 1e-5, p_above_bar: above * 1e-5, p_below_bar: below * 1e-5, worst, steps_searched: searched, steps_failed: failed }
    };
    if let Some(a) = crank_deg {
        let i = step_at(a, n);
        return Ok((gas_loads_at(cfg, k, &steps[i]), point(i, false, 0, 0)));
    }
    let mut probe = base.clone();
    probe.order_verdicts = false;
    // (leak area, contact fraction) per step; None where the solve did not settle
    let scores: Vec<Option<(f64, f64)>> = (0..n)
        .into_par_iter()
        .map(|i| {
            let mut inp = probe.clone();
            inp.gas = gas_loads_at(cfg, k, &steps[i]);
            run_open_ring(&inp).ok().map(|r| (r.summary.light_gap_leak_area_m2, r.summary.contact_fraction))
        })
        .collect();
    let failed = scores.iter().filter(|s| s.is_none()).count();
    let mut best: Option<(usize, (f64, f64))> = None;
    for (i, s) in scores.iter().enumerate() {
        let Some(s) = *s else { continue };
        let better = match best {
            None => true,
            Some((_, b)) => s.0 > b.0 || (s.0 == b.0 && s.1 < b.1),
        };
        if better {
            best = Some((i, s));
        }
    }
    let Some((i, _)) = best else {
        return Err(ConfigError::Invalid {
            path: "liner.bore_distortion".into(),
            value: format!("(for rings.{})", cfg.rings.get(k).map(|r| r.name.as_str()).unwrap_or("?")),
            requirement: format!("the open-ring solve settled at none of the {n} steps of the cycle"),
        }
        .into());
    };
    Ok((gas_loads_at(cfg, k, &steps[i]), point(i, true, n, failed)))
}

/// The uniform gauge back pressure of a gas load (Pa), for the closed-ring solve beside it.
pub fn uniform_back(g: &GasLoads) -> f64 {
    match (&g.p_back, &g.p_face) {
        (GasPressure::Uniform(b), GasPressure::Uniform(f)) => b - f,
        _ => 0.0,
    }
}
