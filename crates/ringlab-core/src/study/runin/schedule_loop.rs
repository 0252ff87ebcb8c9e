//! The running-in study's loop (docs/architecture.md, "The running-in study"): a schedule
//! of steps, each simulated by a few wear updates. At each update a coupled periodic cycle
//! is solved at the current state (temperatures, worn faces, roughness, gap angles), wear
//! advances by as many cycles as keep the largest local wear change below a share of σ,
//! the thermal model advances by the same time, and the rings rotate.

use super::rotation_update::{gap_angles, rotate};
use super::rows::{coating_left, contact_metrics, HistoryRow, StepAccumulator, StepRow};
use super::state::{Progress, RunInState};
use super::thermal_columns::ThermalColumns;
use super::thermal_update;
use super::variant::Variant;
use super::wear_update::WearModel;
use crate::coupled::{solve_coupled, CoupledCycle, CoupledInputs};
use crate::engine_output::{torque_balance, TorqueBalance};
use crate::error::StudyError;
use crate::params::Config;
use crate::ringpack::{self, PackTemperatures};
use crate::schedule::Schedule;
use ringlab_rotation::Mode;
use std::ops::ControlFlow;

/// Brake, indicated and friction torque of one coupled cycle.
fn torque(cfg: &Config, c: &CoupledCycle, rpm: f64) -> TorqueBalance {
    let pmax = c.engine.gas.pressure.iter().cloned().fold(0.0, f64::max);
    let sp = 2.0 * cfg.engine.stroke_m() * rpm / 60.0;
    torque_balance(c.engine.gas.work_net, c.ring_friction_work_j(), cfg.engine_friction.to_model().rest_fmep(pmax, sp), cfg.engine.displacement_m3())
}

/// Angular separation of the first two ring gaps (deg, 0–180) in a state.
fn gap_separation_deg(cfg: &Config, state: &RunInState) -> f64 {
    let gap0: Vec<f64> = cfg.rings.iter().map(|r| r.gap_angle.si).collect();
    let rot = |j: usize| state.rotation.get(j).map_or(0.0, |s| s.angle_rad);
    ringlab_rotation::gap_separation_rad(gap0.first().copied().unwrap_or(0.0), rot(0), gap0.get(1).copied().unwrap_or(0.0), rot(1)).to_degrees()
}

/// Run (or continue) one variant over a schedule. `on_step` is called with the state after
/// each finished step (the CLI saves it) and stops the run with `Break`; `progress`
/// reports for a progress bar.
pub fn run_variant(
    base: &Config,
    schedule: &Schedule,
    variant: Variant,
    mut state: RunInState,
    on_step: &mut dyn FnMut(&RunInState) -> ControlFlow<()>,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<RunInState, StudyError> {
    let mut cfg = variant.configure(base)?;
    cfg.numerics.resolution_deg = cfg.runin.resolution_deg;
    let mode = if variant.free { Mode::Free } else { Mode::Fixed };
    let wear = WearModel::new(&cfg)?;
    let n_steps = schedule.steps.len();
    for (face, ring) in state.faces.iter_mut().zip(cfg.rings.iter()) {
        if ring.coating.is_none() {
            // a ring the build fits without a coating has none, whatever state it was handed
            face.coating_left.iter_mut().for_each(|c| *c = 0.0);
        }
    }
    while state.next_step < n_steps {
        let si = state.next_step;
        let step = &schedule.steps[si];
        let total_cycles = step.cycles();
        let duration = step.duration.si;
        let mut done = 0.0;
        let mut update = 0usize;
        let mut acc = StepAccumulator::default();
        while done < total_cycles - 1e-9 {
            // operating point at the middle of what remains of a ramped step
            let (rpm, thr) = step.at(((done + 0.5 * (total_cycles - done).min(total_cycles / cfg.runin.min_updates_per_step as f64)) / total_cycles).min(1.0));
            cfg.operating.rpm = rpm;
            cfg.operating.throttle = thr;
            let tentative = (total_cycles / cfg.runin.min_updates_per_step as f64).min(total_cycles - done);
            let mid = thermal_update::midpoint(&state, &cfg, tentative, rpm).map_err(|e| e.at_update(si + 1, update + 1))?;
            let temps = PackTemperatures::from_thermal(&cfg, &mid.state());
            // the liner as its local wear has left it (docs/model/wear.md, "Roughness")
            cfg.liner.roughness.si = wear.liner_sigma(&state);
            let inp = CoupledInputs {
                temps: temps.clone(),
                gap_angles: gap_angles(&cfg, &state),
                profiles: Some(wear.worn_profiles(&cfg, &state)?),
                ring_sigma: Some(state.faces.iter().map(|f| f.sigma).collect()),
                gas_state: state.gas_state,
                film_states: state.film_states.clone(),
                oil_state: state.oil_state.clone(),
                friction_warm: state.friction_warm.clone(),
                record_asperity_pressure: wear.record,
            };
            let c = solve_coupled(&cfg, None, &inp).map_err(|e| e.at_update(si + 1, update + 1))?;
            let n = wear.update_cycles(&cfg, &state, &c, total_cycles, done)?;
            wear.apply(&cfg, &mut state, &c, n)?;
            let rot = rotate(&cfg, &mut state, &c, &temps, mode, n, si == 0 && update == 0).map_err(|e| e.at_update(si + 1, update + 1))?;
            // torque and thermal over the update's time
            let dt = n * 120.0 / rpm;
            let tb = torque(&cfg, &c, rpm);
            thermal_update::advance(&mut state, &cfg, &c, dt).map_err(|e| e.at_update(si + 1, update + 1))?;
            state.gas_state = Some(c.gas.final_state);
            state.film_states = Some(c.films.iter().map(|f| f.cycle.final_state.clone()).collect());
            state.oil_state = c.oil.as_ref().map(|o| o.state.clone());
            state.friction_warm = c.friction_warm(&cfg);
            state.time_s += dt;
            state.cycles += n;
            done += n;
            update += 1;
            let blowby = c.blowby_l_per_min(&cfg);
            let th = state.thermal.state();
            let h = HistoryRow {
                step: si + 1,
                update,
                time_min: state.time_s / 60.0,
                cycles: n,
                rpm,
                throttle: thr,
                brake_torque_nm: tb.brake_torque_nm,
                ring_friction_power_w: c.ring_friction_power_w(),
                coolant_degc: th.coolant_k - 273.15,
                top_h_min_um: c.films[0].cycle.h_min_min_m() * 1e6,
                top_wear_um: state.faces[0].max_depth() * 1e6,
                liner_wear_um: state.liner_wear.iter().cloned().fold(0.0, f64::max) * 1e6,
                top_sigma_um: state.faces[0].sigma * 1e6,
                coating_left_um: coating_left(&state.faces[0]) * 1e6,
                blowby_l_per_min: blowby,
                top_rotation_rad: rot.first().map_or(0.0, |u| u.rotation_rad),
                top_angle_rad: state.rotation.first().map_or(0.0, |s| s.angle_rad),
                top_drift_rad_per_cycle: rot.first().map_or(0.0, |u| u.drift_rad_per_cycle),
                top_at_rest: rot.first().is_some_and(|u| u.at_rest),
                gap_separation_deg: gap_separation_deg(&cfg, &state),
                thermal: ThermalColumns::of(&state.thermal),
            };
            acc.add(n, &tb, &c, blowby, &rot, cfg.engine.displacement_m3());
            let (lambda_tdc, share) = contact_metrics(&c, inp.ring_sigma.as_ref().and_then(|s| s.first()).map_or(f64::NAN, |s| (s * s + cfg.liner.roughness.si.powi(2)).sqrt()));
            acc.add_contact(n, lambda_tdc, share);
            state.history.push(h);
            for w in &c.warnings {
                let w = format!("step {}: {w}", si + 1);
                if !state.warnings.contains(&w) {
                    state.warnings.push(w);
                }
            }
        }
        let th = state.thermal.state();
        let temps = PackTemperatures::from_thermal(&cfg, &th);
        let top = cfg.rings.get(0).ok_or_else(|| crate::params::ConfigError::Invalid { path: "rings".into(), value: "none".into(), requirement: "the pack needs a ring".into() })?;
        let hot_gap = ringpack::hot_end_gap(&cfg, top, temps.ring(0), &temps)?;
        if hot_gap <= 0.0 {
            let w = format!("step {}: the {} ring's end gap closes hot ({:.3} mm): the ring ends butt", si + 1, top.name, hot_gap * 1e3);
            state.warnings.push(w);
        }
        let rot = |j: usize| state.rotation.get(j).map_or(0.0, |s| s.angle_rad);
        let (rpm0, thr0) = step.at(0.0);
        state.steps.push(StepRow {
            step: si + 1,
            rpm: rpm0,
            throttle: thr0,
            duration_min: duration / 60.0,
            brake_torque_nm: acc.mean(acc.brake),
            indicated_torque_nm: acc.mean(acc.indicated),
            ring_friction_power_w: acc.mean(acc.power),
            ring_fmep_bar: acc.mean(acc.fmep),
            blowby_l_per_min: acc.mean(acc.blowby),
            coolant_degc: th.coolant_k - 273.15,
            liner_tdc_degc: th.liner_tdc_k - 273.15,
            top_ring_degc: th.top_ring_k - 273.15,
            top_h_min_um: acc.h_min * 1e6,
            top_wear_um: state.faces[0].max_depth() * 1e6,
            second_wear_um: state.faces.get(1).map_or(0.0, |f| f.max_depth()) * 1e6,
            liner_wear_um: state.liner_wear.iter().cloned().fold(0.0, f64::max) * 1e6,
            top_sigma_um: state.faces[0].sigma * 1e6,
            coating_left_um: coating_left(&state.faces[0]) * 1e6,
            top_hot_gap_mm: hot_gap * 1e3,
            top_rotation_rad: acc.rot[0],
            second_rotation_rad: acc.rot[1],
            top_angle_rad: rot(0),
            second_angle_rad: rot(1),
            top_drift_rad_per_cycle: acc.rot[0] / total_cycles.max(1e-300),
            second_drift_rad_per_cycle: acc.rot[1] / total_cycles.max(1e-300),
            top_at_rest: acc.at_rest[0],
            second_at_rest: acc.at_rest[1],
            gap_separation_deg: gap_separation_deg(&cfg, &state),
            wear_updates: update,
            cycles: total_cycles,
            liner_sigma_um: wear.liner_sigma(&state) * 1e6,
            top_lambda_firing_tdc: acc.mean(acc.lambda_tdc),
            boundary_share: [acc.mean(acc.boundary_share[0]), acc.mean(acc.boundary_share[1]), acc.mean(acc.boundary_share[2])],
            thermal: ThermalColumns::of(&state.thermal),
        });
        state.next_step += 1;
        if on_step(&state).is_break() {
            return Err(StudyError::Stopped { variant: variant.name(), step: state.next_step });
        }
        progress(Progress { step: state.next_step, steps: n_steps, simulated_min: state.time_s / 60.0 });
    }
    Ok(state)
}
