//! `ringlab run`: the main job — the running-in schedule on the engine, per variant, in
//! parallel, resumable step by step; plots and report.html.

use crate::error::CliError;
use crate::flags::FlagError;
use crate::input::{InputArgs, OutArgs};
use crate::runout;
use clap::Args;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use ringlab_common::{Existing, OutputDir};
use ringlab_core::schedule::Schedule;
use ringlab_core::study::runin::{MeasuredSteps, Progress, RunInState, RunObserver, RunOptions, RunStudy, Variant};
use ringlab_core::study::Study;
use ringlab_core::StudyError;
use std::collections::BTreeMap;
use std::ops::ControlFlow;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub input: InputArgs,
    /// Schedule: a built-in name (ktm520) or a .toml / .csv file
    #[arg(long, value_name = "FILE|NAME", default_value = "ktm520")]
    pub schedule: String,
    /// Comma-separated variants: an engine build of [builds] by name or alias (ktm = coated,
    /// omega = uncoated in the preset) and free|fixed, joined by '-', e.g.
    /// ktm-free,omega-fixed (a part left out means coated / free)
    #[arg(long, value_name = "LIST", default_value = "coated", value_delimiter = ',')]
    pub variants: Vec<String>,
    /// Dynamometer log (CSV with a step column and torque / coolant columns) to compare with
    #[arg(long, value_name = "FILE")]
    pub measured: Option<PathBuf>,
    /// Column of the measured log that names the step [default: step]
    #[arg(long, value_name = "NAME")]
    pub step_column: Option<String>,
    /// Output folder [default: ringlab-out, or ringlab-out-2, -3 … when that one holds results]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Continue an interrupted run from the last finished step of each variant
    #[arg(long, conflicts_with = "force")]
    pub resume: bool,
    /// Do not write report.html
    #[arg(long)]
    pub no_report: bool,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// Load a schedule by built-in name or file.
pub fn load_schedule(s: &str) -> Result<Schedule, CliError> {
    if ringlab_core::schedule::BUILTIN.contains(&s) {
        return Ok(Schedule::builtin(s)?);
    }
    let path = PathBuf::from(s);
    let text = crate::files::read_text(&path).map_err(|e| CliError::msg(format!("schedule: {e} (built-in schedules: {})", ringlab_core::schedule::BUILTIN.join(", "))))?;
    let origin = path.display().to_string();
    Ok(if s.ends_with(".csv") { Schedule::from_csv_str(&text, &origin)? } else { Schedule::from_toml_str(&text, &origin)? })
}

pub fn parse_variants(list: &[String]) -> Result<Vec<(String, Variant)>, CliError> {
    let mut out: Vec<(String, Variant)> = Vec::new();
    for name in list.iter().map(|s| s.trim()).filter(|s| !s.is_empty()) {
        let v = Variant::parse(name).map_err(|e| {
            let problem = match e {
                ringlab_core::ConfigError::Invalid { requirement, .. } => requirement,
                other => other.to_string(),
            };
            FlagError::new("--variants", name, problem)
        })?;
        if out.iter().any(|(n, _)| n == name) {
            return Err(FlagError::new("--variants", name, "listed twice").into());
        }
        out.push((name.to_string(), v));
    }
    if out.is_empty() {
        return Err(FlagError::new("--variants", "(empty)", "give e.g. coated,uncoated").into());
    }
    Ok(out)
}

/// Saves every finished step of every variant (state.json and its tables) and moves the
/// progress bars; the first failure to save stops the run and is kept for the report.
struct Observer {
    dirs: BTreeMap<String, OutputDir>,
    bars: BTreeMap<String, ProgressBar>,
    measured: Option<MeasuredSteps>,
    total_min: f64,
    failure: Mutex<Option<CliError>>,
}

impl Observer {
    fn save(&self, variant: &str, s: &RunInState) -> Result<(), CliError> {
        let dir = self.dirs.get(variant).ok_or_else(|| CliError::msg(format!("no output folder for variant `{variant}`")))?;
        // compact JSON: the state is read back only by --resume (docs/outputs.md); pretty
        // printing made it three times larger and its formatting a share of the run
        let text = serde_json::to_vec(s).map_err(|e| CliError::msg(format!("state of variant `{variant}` does not serialise: {e}")))?;
        dir.write_bytes("state.json", &text)?;
        // the rotation trace is recorded in the first step and never changes after it: its
        // table is written then (and again with the final tables), not at every step
        let trace = if s.next_step == 1 || !dir.file("rotation.csv").exists() { runout::Trace::Write } else { runout::Trace::Keep };
        runout::write_variant_tables(dir, s, self.measured.as_ref(), trace)
    }
}

impl RunObserver for Observer {
    fn step_done(&self, variant: &str, state: &RunInState) -> ControlFlow<()> {
        match self.save(variant, state) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                if let Ok(mut f) = self.failure.lock() {
                    f.get_or_insert(e);
                }
                ControlFlow::Break(())
            }
        }
    }

    fn progress(&self, variant: &str, p: Progress) {
        if let Some(bar) = self.bars.get(variant) {
            bar.set_position(p.step as u64);
            bar.set_message(format!("{:.0} of {:.0} simulated min", p.simulated_min, self.total_min));
        }
    }
}

pub fn run(a: &RunArgs) -> Result<(), CliError> {
    let cfg = a.input.load_for_models()?;
    let schedule = load_schedule(&a.schedule)?;
    let variants = parse_variants(&a.variants)?;
    // A variant that names no build of this configuration is a bad flag, said before any
    // folder is made.
    for (name, v) in &variants {
        v.configure(&cfg).map_err(|e| {
            let problem = match e {
                ringlab_core::ConfigError::Invalid { requirement, .. } => requirement,
                other => other.to_string(),
            };
            FlagError::new("--variants", name, problem)
        })?;
    }
    let measured = match &a.measured {
        Some(p) => Some(runout::read_measured(p, a.step_column.as_deref(), schedule.steps.len())?),
        None => None,
    };
    let existing = if a.resume { Existing::Resume } else if a.flags.force { Existing::Overwrite } else { Existing::Refuse };
    let out = OutputDir::claim(crate::out_folder::resolve(a.out.as_deref(), "ringlab-out", a.flags.force, a.resume), existing)?;
    let config_text = format!("# resolved ringlab configuration (ringlab {})\n{}", env!("CARGO_PKG_VERSION"), cfg.to_toml_string()?);
    let schedule_text = toml::to_string(&schedule).map_err(|e| CliError::msg(e.to_string()))?;
    if a.resume {
        for (name, text) in [("config.toml", &config_text), ("schedule.toml", &schedule_text)] {
            if let Ok(old) = crate::files::read_text(&out.file(name)) {
                if old != *text {
                    return Err(CliError::msg(format!("--resume: `{}` differs from this run's input; resume needs the same configuration and schedule (or start anew with --force)", out.file(name).display())));
                }
            }
        }
    }
    let inputs = crate::resume::RunInputs::new(&variants.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(), a.measured.as_deref(), a.step_column.as_deref())?;
    crate::resume::check_and_record(&out, &inputs, a.resume)?;
    out.write_bytes("config.toml", config_text.as_bytes())?;
    out.write_bytes("schedule.toml", schedule_text.as_bytes())?;

    let multi = MultiProgress::with_draw_target(ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template("{prefix:>16} [{bar:30}] step {pos}/{len}  {elapsed} (eta {eta}) {msg}").map_err(|e| CliError::msg(e.to_string()))?.progress_chars("=> ");
    let mut dirs = BTreeMap::new();
    let mut bars = BTreeMap::new();
    let mut resume = BTreeMap::new();
    for (name, _) in &variants {
        let dir = out.subdir(name)?;
        crate::resume::check_variant(&dir, name, &crate::resume::fingerprint(&config_text, &schedule_text, &inputs, name), a.resume)?;
        if let Some(s) = resume_state(&dir, a.resume)? {
            if s.next_step > schedule.steps.len() {
                return Err(CliError::msg(format!(
                    "--resume: `{}` is at step {} of a schedule of {} steps: it was saved by another run; start anew with --force",
                    dir.file("state.json").display(),
                    s.next_step,
                    schedule.steps.len()
                )));
            }
            resume.insert(name.clone(), s);
        }
        let bar = multi.add(ProgressBar::new(schedule.steps.len() as u64));
        bar.set_style(style.clone());
        bar.set_prefix(name.clone());
        bar.set_position(resume.get(name).map_or(0, |s: &RunInState| s.next_step as u64));
        dirs.insert(name.clone(), dir);
        bars.insert(name.clone(), bar);
    }
    let observer = Arc::new(Observer { dirs, bars, measured: measured.clone(), total_min: schedule.total_seconds() / 60.0, failure: Mutex::new(None) });
    let study = RunStudy;
    let opts = RunOptions { schedule, variants, measured, resume, observer: Some(observer.clone()) };
    let done = match study.run(&cfg, &opts) {
        Ok(d) => d,
        Err(StudyError::Stopped { .. }) => {
            let saved = observer.failure.lock().ok().and_then(|mut f| f.take());
            return Err(saved.unwrap_or_else(|| CliError::msg("the run was stopped")));
        }
        Err(e) => return Err(e.into()),
    };
    for r in &done {
        if let Some(bar) = observer.bars.get(&r.name) {
            bar.finish();
        }
        let dir = &observer.dirs[&r.name];
        runout::write_variant_tables(dir, &r.state, opts.measured.as_ref(), runout::Trace::Write)?;
        runout::variant_plots(dir, &r.state, a.flags.png)?;
    }
    let mut summary = serde_json::Value::Object(super::summary_map(&study.summary(&cfg, &opts, &done)));
    summary["study"] = serde_json::json!(study.name());
    summary["ringlab_version"] = serde_json::json!(env!("CARGO_PKG_VERSION"));
    runout::overlay_plots(&out, &done, opts.measured.as_ref(), a.flags.png)?;
    let warnings = study.warnings(&done);
    crate::write::finish_with_report(&out, &summary, &warnings, a.no_report, a.flags.json)
}

/// The saved state of a variant (with --resume), if there is one.
fn resume_state(dir: &OutputDir, resume: bool) -> Result<Option<RunInState>, CliError> {
    let p = dir.file("state.json");
    if resume && p.exists() {
        let text = crate::files::read_text(&p)?;
        return serde_json::from_str(&text).map(Some).map_err(|e| CliError::msg(format!("`{}` is not a ringlab run state ({e}); start anew with --force", p.display())));
    }
    Ok(None)
}
