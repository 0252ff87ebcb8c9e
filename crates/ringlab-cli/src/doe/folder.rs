//! The folder of a DOE study: `study.json`, `design.csv` and `config.toml` before any run,
//! one record per finished run in `runs/` (written atomically as the run ends, so a study
//! can resume), then `runs.csv`, `failures.csv`, `warnings.json` and `summary.json`; and
//! joining the folders of a sharded study. What runs and how records combine is decided in
//! `ringlab_doe::study`; this module only reads and writes.

use crate::error::CliError;
use crate::files::{self, InputError};
use ringlab_common::{Existing, OutputDir};
use ringlab_doe::data::RunsData;
use ringlab_doe::study::records::{self, RunRecord};
use ringlab_doe::study::{self, ExecOptions, Plan, ResolvedStudy, RunStore, Shard, ShardRecords};
use ringlab_doe::{BoxError, DoeError, StudyRunner};
use std::path::{Path, PathBuf};

/// The folder of the run records.
pub const RUNS_DIR: &str = "runs";

/// `run-0001.json`.
pub fn record_name(run: usize) -> String {
    format!("run-{run:04}.json")
}

/// How `doe run` executes a study into a folder.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub out: PathBuf,
    /// Worker threads; `None` = rayon's default (all cores).
    pub jobs: Option<usize>,
    pub resume: bool,
    pub force: bool,
    pub shard: Option<Shard>,
    /// Show a progress bar on stderr (the command passes "stderr is a terminal").
    pub progress: bool,
    /// Where the study came from, for messages.
    pub study_file: PathBuf,
}

/// What happened.
#[derive(Debug, Clone)]
pub struct RunReport {
    pub out: PathBuf,
    pub planned: usize,
    pub selected: usize,
    pub skipped: usize,
    pub executed: usize,
    pub ok: usize,
    pub failed: Vec<(usize, String)>,
    pub summary: serde_json::Value,
}

/// A design table or other file named by a study file, for the planner.
fn read_for_plan(path: &Path) -> Result<String, DoeError> {
    files::read_text(path).map_err(|e| DoeError::Read { path: path.to_path_buf(), source: e.into_io() })
}

/// Read a study file and plan it (every run's configuration, checked).
pub fn plan_file(path: &Path, runner: &dyn StudyRunner) -> Result<Plan, CliError> {
    let text = files::read_text(path)?;
    Ok(study::plan(&text, path, runner, &read_for_plan)?)
}

/// Each record written as `runs/run-NNNN.json` the moment its run ends.
pub struct FolderStore {
    out: OutputDir,
}

impl RunStore for FolderStore {
    fn save(&self, rec: &RunRecord) -> Result<(), BoxError> {
        write_record(&self.out, rec)?;
        Ok(())
    }
}

/// Write one record atomically.
pub fn write_record(out: &OutputDir, rec: &RunRecord) -> Result<(), ringlab_common::OutputError> {
    let dir = out.subdir(RUNS_DIR)?;
    dir.write_json(&record_name(rec.run), rec)?;
    Ok(())
}

/// All records in `dir/runs` with their paths, sorted by run number. Records that cannot
/// be read (a file from another program, a truncated copy) are errors: silently dropping a
/// run would make a merged table differ from a single run's.
pub fn read_records(dir: &Path) -> Result<Vec<(PathBuf, RunRecord)>, CliError> {
    let runs = dir.join(RUNS_DIR);
    if !runs.is_dir() {
        return Ok(Vec::new());
    }
    let io = |source| CliError::Input(InputError::Io { path: runs.clone(), source });
    let mut recs = Vec::new();
    for e in std::fs::read_dir(&runs).map_err(io)? {
        let e = e.map_err(io)?;
        let name = e.file_name().to_string_lossy().to_string();
        if !(name.starts_with("run-") && name.ends_with(".json")) {
            continue; // temporary files of an interrupted write, notes
        }
        let p = e.path();
        let text = files::read_text(&p)?;
        let rec: RunRecord = serde_json::from_str(&text).map_err(|err| DoeError::RunsFile { path: p.clone(), message: format!("not a run record: {err}") })?;
        recs.push((p, rec));
    }
    recs.sort_by_key(|(_, r)| r.run);
    Ok(recs)
}

/// Create the output folder and write what defines the study before any run.
fn prepare_dir(plan: &Plan, opts: &RunOptions) -> Result<OutputDir, CliError> {
    let mode = if opts.resume {
        Existing::Resume
    } else if opts.force {
        Existing::Overwrite
    } else {
        Existing::Refuse
    };
    let out = OutputDir::claim(&opts.out, mode)?;
    let study_json = out.file("study.json");
    if opts.resume && study_json.exists() && !plan.study.same_as_stored(&files::read_text(&study_json)?) {
        return Err(DoeError::ResumeMismatch { dir: opts.out.clone(), study_file: opts.study_file.clone() }.into());
    }
    if opts.force && !opts.resume {
        // Starting over: results of an earlier study in this folder must not leak in. The
        // claim removed what its manifest lists; run records of a folder written without a
        // manifest go too, by their own names (anything else in runs/ is the user's).
        let runs = opts.out.join(RUNS_DIR);
        if let Ok(entries) = std::fs::read_dir(&runs) {
            for e in entries.flatten() {
                let name = e.file_name().to_string_lossy().to_string();
                if name.starts_with("run-") && name.ends_with(".json") && e.path().is_file() {
                    std::fs::remove_file(e.path()).map_err(|source| ringlab_common::OutputError::Io { path: e.path(), source })?;
                }
            }
        }
    }
    out.write_json("study.json", &plan.study)?;
    out.write_table("design.csv", &records::design_table(&plan.study))?;
    // The resolved base input, so the folder says exactly what was run (factors on top).
    if let Ok(text) = toml::to_string(&plan.base) {
        out.write_bytes("config.toml", text.as_bytes())?;
    }
    Ok(out)
}

/// Execute `plan` into `opts.out`.
pub fn execute(plan: &Plan, runner: &dyn StudyRunner, opts: &RunOptions) -> Result<RunReport, CliError> {
    ringlab_doe::study::exec::check_jobs(opts.jobs)?;
    let out = prepare_dir(plan, opts)?;
    let existing = read_records(out.path())?;
    let bar = if opts.progress {
        let b = indicatif::ProgressBar::new(0);
        // the running-in study's bar style (`ringlab run`): prefix, bar, count, elapsed, ETA
        let style = indicatif::ProgressStyle::with_template("{prefix:>16} [{bar:30}] run {pos}/{len}  {elapsed} (eta {eta})").unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
        b.set_style(style.progress_chars("=> "));
        b.set_prefix("doe");
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let selected = plan.study.runs.iter().filter(|r| study::in_shard(opts.shard, r.run)).count();
    let done = if opts.resume { existing.iter().filter(|(_, r)| r.ok() && study::in_shard(opts.shard, r.run)).count() } else { 0 };
    bar.set_length(selected.saturating_sub(done) as u64);
    let store = FolderStore { out: out.clone() };
    let exec_opts = ExecOptions { jobs: opts.jobs, resume: opts.resume, shard: opts.shard };
    let exec = study::execute(plan, runner, &existing, &store, &exec_opts, &|_| bar.inc(1))?;
    bar.finish_and_clear();
    let extra = serde_json::json!({ "shard": opts.shard.map(|s| format!("{}/{}", s.index, s.count)) });
    let summary = write_tables(&out, &plan.study, &exec.records, extra)?;
    Ok(RunReport {
        out: opts.out.clone(),
        planned: exec.planned,
        selected: exec.selected,
        skipped: exec.skipped,
        executed: exec.executed.len(),
        ok: exec.executed.iter().filter(|r| r.ok()).count(),
        failed: exec.failed(),
        summary,
    })
}

/// Write runs.csv, failures.csv, warnings.json and summary.json for the records present
/// (a resumed study whose failures ran again loses its failures.csv and warnings.json).
pub fn write_tables(out: &OutputDir, study: &ResolvedStudy, records: &[RunRecord], extra: serde_json::Value) -> Result<serde_json::Value, CliError> {
    out.write_table("runs.csv", &records::runs_table(study, records))?;
    if records.iter().any(|r| !r.ok()) {
        out.write_table("failures.csv", &records::failures_table(records))?;
    } else if out.file("failures.csv").exists() {
        let _ = std::fs::remove_file(out.file("failures.csv"));
    }
    let warnings = records::failure_warnings(records);
    if warnings.is_empty() {
        if out.file("warnings.json").exists() {
            let _ = std::fs::remove_file(out.file("warnings.json"));
        }
    } else {
        out.write_json("warnings.json", &warnings)?;
    }
    let mut summary = serde_json::to_value(records::summary(study, records))?;
    if let (Some(s), serde_json::Value::Object(e)) = (summary.as_object_mut(), extra) {
        s.extend(e);
    }
    out.write_json("summary.json", &summary)?;
    out.complete()?;
    Ok(summary)
}

/// `doe merge`: join shard folders of one study into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path, force: bool) -> Result<(ResolvedStudy, Vec<RunRecord>, serde_json::Value), CliError> {
    let mut shards = Vec::with_capacity(dirs.len());
    for d in dirs {
        let sj = d.join("study.json");
        let text = files::read_text(&sj)?;
        let study: ResolvedStudy = serde_json::from_str(&text).map_err(|e| DoeError::RunsFile { path: sj.clone(), message: format!("not a study.json: {e}") })?;
        shards.push(ShardRecords { origin: d.clone(), study, records: read_records(d)? });
    }
    let (study, recs) = study::merge(&shards)?;
    let o = OutputDir::claim(out, if force { Existing::Overwrite } else { Existing::Refuse })?;
    o.write_json("study.json", &study)?;
    o.write_table("design.csv", &records::design_table(&study))?;
    if let Ok(cfg) = files::read_bytes(&dirs[0].join("config.toml")) {
        o.write_bytes("config.toml", &cfg)?;
    }
    for r in &recs {
        write_record(&o, r)?;
    }
    let summary = write_tables(&o, &study, &recs, serde_json::json!({ "merged_from": dirs.len() }))?;
    Ok((study, recs, summary))
}

/// A runs table (a study's `runs.csv`, or any CSV of experimental data) and the study
/// beside it (`study.json`), if any.
pub fn read_runs(path: &Path) -> Result<RunsData, CliError> {
    let text = files::read_text(path)?;
    let sidecar = path.parent().unwrap_or(Path::new(".")).join("study.json");
    let study_json = files::read_text(&sidecar).ok();
    Ok(ringlab_doe::data::parse_runs(&text, path, study_json.as_deref())?)
}
