//! Writing a study's folder: resolved configuration, summary, warnings; and what is printed.

use crate::error::CliError;
use ringlab_common::{Existing, OutputDir};
use ringlab_core::Config;
use serde_json::{Map, Value};
use std::path::Path;

/// The files every study folder holds besides its own tables and plots.
pub struct StudyFiles<'a> {
    pub config: &'a Config,
    pub summary: &'a Map<String, Value>,
    pub warnings: &'a [String],
}

impl StudyFiles<'_> {
    /// Claim the output folder (an existing non-empty one needs --force, which removes what
    /// ringlab wrote there before; see `ringlab_common::folder`) and write the resolved
    /// configuration first, so a failed run still says what it was given.
    pub fn prepare(&self, dir: &Path, force: bool) -> Result<OutputDir, CliError> {
        let out = OutputDir::claim(dir, if force { Existing::Overwrite } else { Existing::Refuse })?;
        let toml = self.config.to_toml_string()?;
        out.write_bytes("config.toml", format!("# resolved ringlab configuration (ringlab {})\n{toml}", env!("CARGO_PKG_VERSION")).as_bytes())?;
        Ok(out)
    }
}

/// Write summary.json and warnings.json, mark the folder complete, print warnings on stderr and the summary on stdout.
pub fn finish_study(out: &OutputDir, files: &StudyFiles, json: bool, study: &str) -> Result<(), CliError> {
    let mut summary = files.summary.clone();
    summary.insert("study".into(), Value::from(study));
    summary.insert("ringlab_version".into(), Value::from(env!("CARGO_PKG_VERSION")));
    out.write_json("summary.json", &summary)?;
    out.write_json("warnings.json", &files.warnings)?;
    out.complete()?;
    for w in files.warnings {
        crate::errln!("warning: {w}");
    }
    print_summary(&Value::Object(summary), json, out.path())
}

/// The end of a study that writes a report (`run`, `compare`): summary.json and
/// warnings.json, the warnings on stderr, report.html unless `no_report`, the folder marked
/// complete, then the summary printed.
pub fn finish_with_report(out: &OutputDir, summary: &Value, warnings: &[String], no_report: bool, json: bool) -> Result<(), CliError> {
    out.write_json("summary.json", summary)?;
    out.write_json("warnings.json", &warnings)?;
    for w in warnings {
        crate::errln!("warning: {w}");
    }
    if !no_report {
        crate::commands::report::build_report(out.path())?;
        out.record("report.html")?;
    }
    out.complete()?;
    print_summary(summary, json, out.path())
}

/// `--json`: the summary object on stdout; otherwise its tables and headline numbers
/// ([`crate::summary_table`]).
pub fn print_summary(summary: &Value, json: bool, folder: &Path) -> Result<(), CliError> {
    if json {
        crate::outln!("{}", serde_json::to_string_pretty(summary).unwrap_or_default())?;
        return Ok(());
    }
    crate::out!("{}", crate::summary_table::render(summary))?;
    crate::outln!("results in {}", folder.display())?;
    Ok(())
}
