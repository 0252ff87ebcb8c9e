//! A ring conjunction over an engine cycle: implicit time stepping of the film state and
//! periodic-cycle convergence, plus steady solves and the face pressure for stress studies.

mod conjunction;
mod periodic;
mod robust;
mod run;
mod step;
mod steady;

pub use crate::reynolds::Cavitation;
pub use conjunction::{FilmStepInput, FilmStepResult, RingConjunction, StepCounts};
pub use periodic::{FilmCycle, PeriodicOptions, SolverWork};
pub use steady::{face_pressure, solve_steady, SteadyFilm, SteadyTarget};
pub use step::{FilmState, FilmWorkspace};

use crate::error::positive;
use crate::FilmError;
pub(crate) use run::RingRun;
use step::{solve_load, step_result, store_state};

/// Step-by-step driver of one conjunction (for coupled studies that advance the ring
/// dynamics together with the film, and for transient checks). Holds its own workspace.
#[derive(Debug, Clone)]
pub struct FilmStepper {
    ring: RingConjunction,
    ws: FilmWorkspace,
    state: FilmState,
    steps_done: usize,
}

impl FilmStepper {
    /// Start from a full film with minimum gap `h_min_m` on the untilted profile.
    pub fn new(ring: RingConjunction, h_min_m: f64) -> Result<Self, FilmError> {
        ring.validate()?;
        positive("h_min", h_min_m, "m")?;
        let ws = FilmWorkspace::new(&ring);
        let state = FilmState::full(&ring, h_min_m);
        Ok(FilmStepper { ring, ws, state, steps_done: 0 })
    }

    /// Start from a saved state (e.g. [`FilmCycle::final_state`]).
    pub fn from_state(ring: RingConjunction, state: FilmState) -> Result<Self, FilmError> {
        ring.validate()?;
        let ws = FilmWorkspace::new(&ring);
        let n = ws.grid().len();
        if state.h_m.len() != n || state.theta.len() != n {
            return Err(FilmError::invalid("state.h", state.h_m.len() as f64, "nodes", format!("must match the solver's {n} nodes (the profile's {} with the edge cells split)", ring.profile.len())));
        }
        Ok(FilmStepper { ring, ws, state, steps_done: 0 })
    }

    /// Advance by one implicit step.
    pub fn step(&mut self, s: &FilmStepInput) -> Result<FilmStepResult, FilmError> {
        s.validate(self.steps_done)?;
        let (h, wh, wa) = solve_load(&self.ring, &mut self.ws, &mut self.state, s, 1.0 / s.dt_s, self.steps_done)?;
        let r = step_result(&self.ring, &self.ws, s, h, wh, wa);
        store_state(&mut self.state, &mut self.ws, h, s.u_m_s);
        self.steps_done += 1;
        Ok(r)
    }

    /// Current film state.
    pub fn state(&self) -> &FilmState {
        &self.state
    }
    /// Workspace holding the last step's distributions.
    pub fn workspace(&self) -> &FilmWorkspace {
        &self.ws
    }
}

/// Several independent conjunctions (e.g. top, second and oil-control ring with given
/// supplies) in parallel on the rayon pool. Results come back in input order and are the
/// same as running [`solve_periodic`] on each, whatever the thread count.
pub fn solve_periodic_many(jobs: &[(&RingConjunction, &[FilmStepInput])], opts: &PeriodicOptions) -> Vec<Result<FilmCycle, FilmError>> {
    use rayon::prelude::*;
    jobs.par_iter().map(|(ring, steps)| solve_periodic(ring, steps, opts)).collect()
}

/// Step the conjunction through `steps` (one engine cycle, in order) until the minimum gap
/// repeats from cycle to cycle. Allocation happens once, before the time loop.
pub fn solve_periodic(ring: &RingConjunction, steps: &[FilmStepInput], opts: &PeriodicOptions) -> Result<FilmCycle, FilmError> {
    let mut run = RingRun::new(ring, steps, opts)?;
    run.warm_up(steps)?;
    periodic_cycles(run, steps, opts)
}

/// [`solve_periodic`] from a whole film state (the gap and fill at every node, e.g. the
/// [`FilmCycle::final_state`] of a cycle at nearly the same inputs): the first cycle starts
/// from it, without the quarter-cycle warm-up, as the pack's transport does with its warm
/// start (docs/film.md, "Warm start"). A state that does not fit the solver's grid falls
/// back to [`solve_periodic`] from its minimum gap.
pub fn solve_periodic_from(ring: &RingConjunction, steps: &[FilmStepInput], opts: &PeriodicOptions, state: &FilmState) -> Result<FilmCycle, FilmError> {
    let ws = FilmWorkspace::new(ring);
    let n = ws.grid().len();
    if state.h_m.len() != n || state.theta.len() != n {
        return solve_periodic(ring, steps, &PeriodicOptions { initial_h_min_m: Some(state.h_min_m), ..*opts });
    }
    ring.validate()?;
    if steps.is_empty() {
        return Err(FilmError::invalid("steps", 0.0, "", "need at least one step"));
    }
    for (i, s) in steps.iter().enumerate() {
        s.validate(i)?;
    }
    positive("periodic.tolerance", opts.tolerance, "")?;
    let run = RingRun::with_state(ring, ws, state.clone(), steps.len()).recording_pressure(opts.record_asperity_pressure);
    periodic_cycles(run, steps, opts)
}

/// Cycles from the run's current state until the film state repeats.
fn periodic_cycles(mut run: RingRun<'_>, steps: &[FilmStepInput], opts: &PeriodicOptions) -> Result<FilmCycle, FilmError> {
    let max_cycles = opts.max_cycles.max(1);
    let mut residual = f64::INFINITY;
    while run.cycles < max_cycles {
        run.begin_cycle();
        for (k, s) in steps.iter().enumerate() {
            run.step(k, s)?;
        }
        residual = run.end_cycle();
        if residual < opts.tolerance {
            break;
        }
    }
    Ok(run.finish(residual, opts.tolerance))
}
