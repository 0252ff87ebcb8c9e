//! `ringlab compare DIR DIR… --out DIR`: finished `ringlab run` folders side by side. It
//! reads their `summary.json` and per-step `steps.csv` (docs/outputs.md), overlays every
//! variant of every run, plots each against the first, and writes `comparison.csv`,
//! `differences.csv`, `summary.json` and a report. Nothing is simulated again.

use crate::error::CliError;
use crate::input::OutArgs;
use crate::plots::runin;
use crate::runs::{read_run, RunFolder, VariantSteps};
use clap::Args;
use ringlab_common::{Cell, Existing, OutputDir, Table};
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// Finished `ringlab run` output folders (two or more); the first variant of the first is the reference of the differences
    #[arg(required = true, num_args = 2.., value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Output folder [default: ringlab-compare, or ringlab-compare-2, -3 … when that one holds results]
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Do not write report.html
    #[arg(long)]
    pub no_report: bool,
    #[command(flatten)]
    pub flags: OutArgs,
}

/// How a run folder is named in labels: as given on the command line, without a trailing
/// separator.
fn run_label(dir: &Path) -> String {
    let s = dir.display().to_string();
    let t = s.trim_end_matches(['/', '\\']);
    if t.is_empty() {
        s
    } else {
        t.to_string()
    }
}

/// Every variant of every run, labelled `RUN/VARIANT`.
fn labelled(runs: &[(String, RunFolder)]) -> Vec<VariantSteps> {
    runs.iter().flat_map(|(label, r)| r.variants.iter().map(move |v| VariantSteps { name: format!("{label}/{}", v.name), steps: v.steps.clone() })).collect()
}

/// `comparison.csv`: `run`, `variant`, then the `steps.csv` columns every input has (in the
/// first input's order), one row per run, variant and step, values as the inputs hold them.
pub fn comparison_table(runs: &[(String, RunFolder)]) -> Table {
    let all: Vec<&VariantSteps> = runs.iter().flat_map(|(_, r)| r.variants.iter()).collect();
    let cols: Vec<String> = all.first().map_or_else(Vec::new, |v| v.steps.columns.iter().filter(|c| all.iter().all(|w| w.steps.columns.contains(c))).cloned().collect());
    let mut header = vec!["run".to_string(), "variant".to_string()];
    header.extend(cols.iter().cloned());
    let mut t = Table::new(header);
    for (label, r) in runs {
        for v in &r.variants {
            let data: Vec<Vec<f64>> = cols.iter().map(|c| v.steps.column(c).unwrap_or_default()).collect();
            for i in 0..v.steps.rows.len() {
                let mut row = vec![Cell::from(label.as_str()), Cell::from(v.name.as_str())];
                row.extend(data.iter().map(|d| Cell::from(d[i])));
                t.push(row);
            }
        }
    }
    t
}

/// Runs whose schedules differ from the first run's (step count, rpm or throttle): their
/// step-by-step differences compare different operating points.
fn schedule_warnings(runs: &[(String, RunFolder)]) -> Vec<String> {
    let key = |r: &RunFolder| r.variants.first().map(|v| (v.steps.column("rpm").unwrap_or_default(), v.steps.column("throttle").unwrap_or_default()));
    let Some((first_label, first)) = runs.first() else { return Vec::new() };
    let base = key(first);
    runs[1..]
        .iter()
        .filter(|(_, r)| key(r) != base)
        .map(|(l, _)| format!("run `{l}` has another schedule than `{first_label}` (steps, rpm or throttle differ): its differences compare different operating points"))
        .collect()
}

pub fn run(a: &CompareArgs) -> Result<(), CliError> {
    let mut runs = Vec::new();
    for d in &a.dirs {
        runs.push((run_label(d), read_run(d)?));
    }
    let out_path = crate::out_folder::resolve(a.out.as_deref(), "ringlab-compare", a.flags.force, false);
    if let Ok(o) = out_path.canonicalize() {
        if let Some(d) = a.dirs.iter().find(|d| d.canonicalize().is_ok_and(|c| c == o)) {
            return Err(CliError::msg(format!("--out `{}` is one of the compared runs (`{}`): name another folder", out_path.display(), d.display())));
        }
    }
    let out = OutputDir::claim(&out_path, if a.flags.force { Existing::Overwrite } else { Existing::Refuse })?;
    let variants = labelled(&runs);
    let spread = runs.iter().find_map(|(_, r)| runin::measured_spread(&r.dir));
    runin::schedule_plots(&out, &variants, spread.as_ref(), a.flags.png)?;
    out.write_table("comparison.csv", &comparison_table(&runs))?;

    let mut per_variant = Map::new();
    for (label, r) in &runs {
        if let Some(Value::Object(m)) = r.summary.get("variants") {
            for v in &r.variants {
                if let Some(s) = m.get(&v.name) {
                    per_variant.insert(format!("{label}/{}", v.name), s.clone());
                }
            }
        }
    }
    let mut summary = Map::new();
    summary.insert("runs".into(), Value::from(runs.iter().map(|(l, _)| l.clone()).collect::<Vec<_>>()));
    summary.insert("reference".into(), Value::from(variants.first().map(|v| v.name.clone()).unwrap_or_default()));
    summary.insert("variants".into(), Value::Object(per_variant));
    summary.insert("study".into(), Value::from("compare"));
    summary.insert("ringlab_version".into(), Value::from(env!("CARGO_PKG_VERSION")));
    let warnings = schedule_warnings(&runs);
    crate::write::finish_with_report(&out, &Value::Object(summary), &warnings, a.no_report, a.flags.json)
}
