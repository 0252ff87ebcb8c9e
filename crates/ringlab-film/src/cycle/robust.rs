//! The cycle driver's step: the exact mass-conserving solve first, then fallbacks that
//! never abort a cycle on finite inputs, each counted in [`StepCounts`].
//!
//! 1. The JFO load balance, saturating the gap at its search bound when no gap balances
//!    the load (counted as saturated). Inside it a cycling active set may end by the
//!    relaxed, still mass-conserving rule (counted as relaxed).
//! 2. If that fails: the same step as 2, then 4, then 8 equal substeps (a shorter step
//!    damps the squeeze term's change and usually lets the active set settle).
//! 3. Last resort: Swift–Stieber cavitation for this step only (film treated as full where
//!    cavitated: mass is not conserved in that step; counted as a fallback).
//!
//! Only an error of the last resort is returned (it reports step, quantity and residual).

use super::conjunction::{FilmStepInput, RingConjunction, StepCounts};
use super::step::{solve_load, store_state, FilmState, FilmWorkspace};
use crate::reynolds::Cavitation;
use crate::FilmError;

/// Solve step `k` of a cycle; on return `ws` holds the step's solution (state not yet
/// stored, as with `solve_load`).
pub(crate) fn robust_step(
    ring: &RingConjunction,
    ws: &mut FilmWorkspace,
    state: &mut FilmState,
    s: &FilmStepInput,
    k: usize,
    counts: &mut StepCounts,
) -> Result<(f64, f64, f64), FilmError> {
    ws.saturate = true;
    ws.cavitation_override = None;
    let first = solve_load(ring, ws, state, s, 1.0 / s.dt_s, k);
    let r = match first {
        Ok(r) => Ok(r),
        Err(FilmError::NotConverged { .. }) => substeps_or_fallback(ring, ws, state, s, k, counts),
        Err(e) => Err(e),
    };
    ws.saturate = false;
    let r = r?;
    if ws.rey.theta_excess > 0.0 {
        counts.relaxed_steps += 1;
        counts.max_theta_excess = counts.max_theta_excess.max(ws.rey.theta_excess);
    }
    if ws.saturated {
        counts.saturated_steps += 1;
        let q = s.load_n_per_m;
        let err = (q - r.1 - r.2).abs() / q.abs().max(1e-3);
        counts.max_load_error = counts.max_load_error.max(err);
    }
    Ok(r)
}

/// Substep counts tried, in order, before the Swift–Stieber fallback.
const SUBSTEPS: [usize; 3] = [2, 4, 8];

/// The step as 2, then 4, then 8 equal substeps; the last resort is Swift–Stieber.
fn substeps_or_fallback(
    ring: &RingConjunction,
    ws: &mut FilmWorkspace,
    state: &mut FilmState,
    s: &FilmStepInput,
    k: usize,
    counts: &mut StepCounts,
) -> Result<(f64, f64, f64), FilmError> {
    // allocation only on this rare path
    let saved = state.clone();
    let mut last = None;
    for n in SUBSTEPS {
        match substeps(ring, ws, state, s, k, n) {
            Ok(r) => {
                counts.substepped_steps += 1;
                return Ok(r);
            }
            Err(e @ FilmError::NotConverged { .. }) => {
                state.clone_from(&saved);
                last = Some(e);
            }
            Err(e) => return Err(e),
        }
    }
    if ring.cavitation != Cavitation::Jfo {
        if let Some(e) = last {
            return Err(e);
        }
    }
    ws.cavitation_override = Some(Cavitation::Reynolds);
    ws.rey.last_resort = true;
    ws.rey.loose_accepts = 0;
    ws.rey.max_loose_violation = 0.0;
    let r = solve_load(ring, ws, state, s, 1.0 / s.dt_s, k);
    ws.rey.last_resort = false;
    ws.cavitation_override = None;
    if r.is_ok() {
        counts.fallback_steps += 1;
        // any solve of the step's load balance accepted loosely counts the step
        if ws.rey.loose_accepts > 0 {
            counts.loose_fallback_steps += 1;
            counts.max_fallback_violation = counts.max_fallback_violation.max(ws.rey.max_loose_violation);
        }
    }
    r
}

/// The step as `n` equal substeps under the step's input; the step's flows are the mean
/// of the substeps' (the oil that crossed the edges over Δt). The last substep's state is
/// left in `ws`, not stored, as after `solve_load`.
fn substeps(ring: &RingConjunction, ws: &mut FilmWorkspace, state: &mut FilmState, s: &FilmStepInput, k: usize, n: usize) -> Result<(f64, f64, f64), FilmError> {
    let sub = FilmStepInput { dt_s: s.dt_s / n as f64, ..*s };
    let inv_dt = 1.0 / sub.dt_s;
    let mut sum = (0.0, 0.0, 0.0);
    for _ in 1..n {
        let (h, _, _) = solve_load(ring, ws, state, &sub, inv_dt, k)?;
        sum.0 += ws.rey.flow_in;
        sum.1 += ws.rey.flow_out;
        sum.2 += ws.rey.stored_rate;
        store_state(state, ws, h, s.u_m_s);
    }
    let r = solve_load(ring, ws, state, &sub, inv_dt, k)?;
    let inv_n = 1.0 / n as f64;
    ws.rey.flow_in = (sum.0 + ws.rey.flow_in) * inv_n;
    ws.rey.flow_out = (sum.1 + ws.rey.flow_out) * inv_n;
    ws.rey.stored_rate = (sum.2 + ws.rey.stored_rate) * inv_n;
    Ok(r)
}
