//! `ringlab run` as a [`Study`]: the schedule on every variant, in parallel (each variant
//! is deterministic, so the thread count does not change the numbers), resumable from
//! saved states, with an observer that sees every finished step.

use super::measured::MeasuredSteps;
use super::schedule_loop::run_variant;
use super::state::{initial_state, Progress, RunInState};
use super::summary::{RunSummary, VariantSummary};
use super::variant::Variant;
use crate::error::StudyError;
use crate::params::Config;
use crate::schedule::Schedule;
use crate::study::api::Study;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::sync::Arc;
use std::time::Instant;

/// Sees the variants as they run: to save each finished step (and stop the run with
/// `Break`, e.g. when that fails) and to show progress.
pub trait RunObserver: Send + Sync {
    fn step_done(&self, variant: &str, state: &RunInState) -> ControlFlow<()>;
    fn progress(&self, variant: &str, p: Progress);
}

/// Options of the running-in study.
#[derive(Clone)]
pub struct RunOptions {
    pub schedule: Schedule,
    /// Variants by the name they are reported under.
    pub variants: Vec<(String, Variant)>,
    /// A dynamometer log to compare with.
    pub measured: Option<MeasuredSteps>,
    /// Saved states to continue from, by variant name (the others start anew).
    pub resume: BTreeMap<String, RunInState>,
    pub observer: Option<Arc<dyn RunObserver>>,
}

/// One variant run to the end of the schedule.
#[derive(Debug, Clone)]
pub struct VariantRun {
    pub name: String,
    pub variant: Variant,
    pub state: RunInState,
    pub wall_seconds: f64,
}

/// The running-in study.
pub struct RunStudy;

impl RunStudy {
    fn run_one(cfg: &Config, opts: &RunOptions, name: &str, v: Variant) -> Result<VariantRun, StudyError> {
        let start = Instant::now();
        let state = match opts.resume.get(name) {
            Some(s) => s.clone(),
            None => initial_state(&v.configure(cfg)?)?,
        };
        let observer = opts.observer.clone();
        let mut on_step = |s: &RunInState| observer.as_ref().map_or(ControlFlow::Continue(()), |o| o.step_done(name, s));
        let progress = |p: Progress| {
            if let Some(o) = &opts.observer {
                o.progress(name, p);
            }
        };
        let state = run_variant(cfg, &opts.schedule, v.clone(), state, &mut on_step, &progress).map_err(|e| match e {
            StudyError::Stopped { step, .. } => StudyError::Stopped { variant: name.to_string(), step },
            // with several variants running at once, say which one failed
            other => StudyError::InVariant { variant: name.to_string(), source: Box::new(other) },
        })?;
        Ok(VariantRun { name: name.to_string(), variant: v.clone(), state, wall_seconds: start.elapsed().as_secs_f64() })
    }
}

impl Study for RunStudy {
    type Options = RunOptions;
    type Output = Vec<VariantRun>;
    type Summary = RunSummary;

    fn name(&self) -> &'static str {
        "run"
    }

    fn about(&self) -> &'static str {
        "the running-in schedule on the engine: wear, roughness, temperatures, torque and ring rotation per step"
    }

    /// The built-in KTM 520 schedule on the coated variant, as `ringlab run` does by default.
    fn default_options(&self) -> RunOptions {
        RunOptions { schedule: Schedule::ktm520(), variants: vec![("coated".into(), Variant { build: "coated".into(), free: true })], measured: None, resume: BTreeMap::new(), observer: None }
    }

    fn run(&self, cfg: &Config, opts: &RunOptions) -> Result<Vec<VariantRun>, StudyError> {
        let runs: Vec<Result<VariantRun, StudyError>> = opts.variants.par_iter().map(|(name, v)| Self::run_one(cfg, opts, name, v.clone())).collect();
        runs.into_iter().collect()
    }

    fn summary(&self, _cfg: &Config, opts: &RunOptions, out: &Vec<VariantRun>) -> RunSummary {
        RunSummary::of(out.iter().map(|r| (r.name.as_str(), &r.state, r.wall_seconds)), &opts.schedule, opts.measured.as_ref())
    }

    fn warnings(&self, out: &Vec<VariantRun>) -> Vec<String> {
        out.iter().flat_map(|r| r.state.warnings.iter().map(move |w| format!("{}: {w}", r.name))).collect()
    }

    fn summary_template(&self, _cfg: &Config, opts: &RunOptions) -> RunSummary {
        RunSummary {
            schedule: opts.schedule.name.clone(),
            steps: opts.schedule.steps.len(),
            variants: opts.variants.iter().map(|(n, _)| (n.clone(), VariantSummary::default())).collect(),
            measured_file: opts.measured.as_ref().map(|m| m.file.clone()),
        }
    }
}
