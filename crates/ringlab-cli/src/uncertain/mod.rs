//! `ringlab uncertain`: uncertainty bands of the running-in schedule. The uncertain
//! configuration keys are sampled by Latin hypercube through their distributions, the
//! schedule is run once per sample (in parallel, resumable) and each step's brake torque,
//! top-ring wear and coolant temperature get their 5 / 50 / 95 % percentiles
//! (docs/calibrate.md, "Uncertainty bands"). Sampling and percentiles are
//! `ringlab_doe::uncertain` (model-free); the configuration and the runs are calibrate's.

mod model;
mod outputs;
pub mod spec;

use crate::calibrate::model::{DirStore, RunModel};
use crate::calibrate::{base_config, variant};
use crate::commands::run::load_schedule;
use crate::error::CliError;
use crate::input::{InputArgs, OutArgs};
use clap::Args;
use ringlab_common::{Existing, OutputDir};
use ringlab_doe::calibrate::{point_key, Cached, EvalStore, Model};
use std::path::PathBuf;
use std::sync::atomic::AtomicUsize;

#[derive(Debug, Clone, Args)]
pub struct UncertainArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// The uncertain keys: a TOML file of `[[uncertain]]` entries (key, distribution =
    /// uniform | normal | triangular, lo / hi / mode / mean / sd in the key's configured unit)
    #[arg(long, value_name = "FILE")]
    pub uncertain: PathBuf,
    /// Runs of the schedule (Latin-hypercube samples)
    #[arg(long, value_name = "N", value_parser = crate::flags::count_in(2, 100_000))]
    pub samples: usize,
    /// Seed of the Latin hypercube: the same seed draws the same samples
    #[arg(long, value_name = "S", default_value = "1")]
    pub seed: u64,
    /// Schedule: a built-in name (ktm520) or a .toml / .csv file
    #[arg(long, value_name = "FILE|NAME", default_value = "ktm520")]
    pub schedule: String,
    /// The build that is run (by name or alias, as `run --variants`)
    #[arg(long, value_name = "NAME", default_value = "coated")]
    pub variant: String,
    /// Set a configuration key before sampling, KEY=VALUE (repeatable), e.g.
    /// numerics.resolution_deg=4 for a coarse, fast study
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Output folder [default: ringlab-uncertain, or ringlab-uncertain-2, -3 …]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Continue an interrupted study in its folder: runs already saved there are not run again
    #[arg(long, conflicts_with = "force")]
    pub resume: bool,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// One sample: its drawn values and its per-step outputs (or why the run failed).
pub struct Sample {
    pub values: Vec<f64>,
    pub result: Result<Vec<f64>, String>,
}

pub fn run(a: &UncertainArgs) -> Result<(), CliError> {
    let base = base_config(&a.input, &a.set)?;
    let schedule = load_schedule(&a.schedule)?;
    let var = variant("--variant", &a.variant, &base)?;
    let entries = spec::read(&a.uncertain, &base)?;
    let dists: Vec<_> = entries.iter().map(|e| e.dist.clone()).collect();
    let points = ringlab_doe::uncertain::sample(&dists, a.samples, a.seed);

    let existing = if a.resume { Existing::Resume } else if a.flags.force { Existing::Overwrite } else { Existing::Refuse };
    let out = OutputDir::claim(crate::out_folder::resolve(a.out.as_deref(), "ringlab-uncertain", a.flags.force, a.resume), existing)?;
    let run = RunModel { base: base.clone(), keys: entries.iter().map(|e| e.key.clone()).collect(), schedule: schedule.clone(), variant: var, wanted: Vec::new() };
    let mut model = model::SampleModel { run, total: 0, done: AtomicUsize::new(0) };
    let fp = model.fingerprint().map_err(CliError::msg)?;
    let store = DirStore { dir: out.subdir("evaluations")?.subdir(&format!("{}-{fp:016x}", model.run.variant.0))? };
    let cached_before = points.iter().filter(|p| store.get(&point_key(p)).is_some()).count();
    model.total = points.len() - cached_before;
    crate::errln!(
        "uncertain: {} keys, {} Latin-hypercube samples (seed {}) of `{}` over {} steps; {} runs to do{}",
        entries.len(),
        points.len(),
        a.seed,
        model.run.variant.0,
        schedule.steps.len(),
        model.total,
        if cached_before > 0 { format!(", {cached_before} saved in the folder") } else { String::new() }
    );
    let results = Cached { model: &model, store: &store }.eval_batch(&points);
    let samples: Vec<Sample> = points.into_iter().zip(results).map(|(values, result)| Sample { values, result }).collect();
    let ok = samples.iter().filter(|s| s.result.is_ok()).count();
    if ok == 0 {
        let why = samples.iter().find_map(|s| s.result.as_ref().err()).cloned().unwrap_or_default();
        return Err(CliError::msg(format!("uncertain: every run failed; the first: {why}")));
    }
    let ctx = outputs::Context { args: a, entries: &entries, schedule: &schedule, variant: &model.run.variant.0 };
    let summary = outputs::write_all(&out, &ctx, &samples)?;
    out.complete()?;
    if a.flags.json {
        crate::outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        crate::out!("{}", outputs::text(&ctx, &samples))?;
        crate::outln!("results in {}", out.path().display())?;
    }
    Ok(())
}
