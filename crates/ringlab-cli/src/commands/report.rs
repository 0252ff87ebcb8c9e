//! `ringlab report DIR [--open]`: the self-contained HTML report of any study folder.

use crate::error::CliError;
use clap::Args;
use std::path::PathBuf;

/// `ringlab report DIR [--open]`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// Output folder of any ringlab study
    pub dir: PathBuf,
    /// Open the report in the default browser afterwards (xdg-open / open)
    #[arg(long)]
    pub open: bool,
}

pub fn run(a: &ReportArgs) -> Result<(), CliError> {
    use ringlab_common::folder::{INCOMPLETE_MARKER, MANIFEST_FILE};
    // a folder ringlab wrote is claimed while the page is written (not while its study
    // runs), and the page goes into its manifest; its completeness stays what it was
    let claimed = if a.dir.join(MANIFEST_FILE).is_file() {
        let was_incomplete = a.dir.join(INCOMPLETE_MARKER).exists();
        Some((ringlab_common::OutputDir::claim(&a.dir, ringlab_common::Existing::Resume)?, was_incomplete))
    } else {
        None
    };
    let path = build_report(&a.dir)?;
    if let Some((out, was_incomplete)) = &claimed {
        out.record("report.html")?;
        if !was_incomplete {
            out.complete()?;
        }
    }
    crate::outln!("{}", path.display())?;
    if a.open {
        let opener = if cfg!(target_os = "macos") { "open" } else { "xdg-open" };
        if let Err(e) = std::process::Command::new(opener).arg(&path).status() {
            crate::errln!("warning: could not open the report with {opener}: {e}");
        }
    }
    Ok(())
}

/// Build `report.html` in a study folder.
pub fn build_report(dir: &std::path::Path) -> Result<PathBuf, CliError> {
    let mut opts = ringlab_report::ReportOptions::new(env!("CARGO_PKG_VERSION"));
    let title = study_title(dir);
    opts.title = title.as_deref();
    lead(dir, &mut opts);
    Ok(ringlab_report::build_report(dir, &opts)?)
}

/// What the page of a running-in study (`run`, `compare`) opens with: its results tables
/// (the terminal's, from `summary.json`), its three key figures, and headings for the rest.
fn lead(dir: &std::path::Path, opts: &mut ringlab_report::ReportOptions) {
    let Some(summary) = crate::files::read_text(&dir.join("summary.json")).ok().and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok()) else { return };
    let study = summary.get("study").and_then(serde_json::Value::as_str).unwrap_or("");
    if study != "run" && study != "compare" {
        return;
    }
    opts.results = crate::summary_table::run_results(&summary);
    opts.headline = crate::plots::runin::HEADLINE.iter().map(|s| s.to_string()).collect();
    opts.groups = crate::plots::runin::GROUPS.iter().map(|(h, files)| (h.to_string(), files.iter().map(|f| f.to_string()).collect())).collect();
}

/// The page heading of a study's folder: the study named in its `summary.json`, described
/// by the study registry; `None` (the report's own heading) for any other folder.
fn study_title(dir: &std::path::Path) -> Option<String> {
    let text = crate::files::read_text(&dir.join("summary.json")).ok()?;
    let summary: serde_json::Value = serde_json::from_str(&text).ok()?;
    let name = summary.get("study")?.as_str()?;
    if name == "compare" {
        return Some("ringlab report — comparison of finished running-in runs".to_string());
    }
    let study = ringlab_core::study::study(name).ok()?;
    let folder = dir.canonicalize().ok().and_then(|p| p.file_name().map(|n| n.to_string_lossy().to_string())).unwrap_or_else(|| dir.display().to_string());
    Some(format!("ringlab report — {folder}: {name} ({})", study.about()))
}
