//! What the measurement commands (`rough`, `grr`, `dyno`) share: their output (a JSON
//! summary and a text listing), JSON numbers without NaN, and the output folder.

use crate::error::CliError;
use ringlab_common::{Existing, OutputDir};
use std::path::Path;

/// What a command produced: the JSON summary (printed with `--json`, and written to
/// `summary.json` when there is an output folder) and a human summary for stdout.
#[derive(Debug, Clone, PartialEq)]
pub struct CommandOutput {
    pub json: serde_json::Value,
    pub text: String,
}

impl CommandOutput {
    /// `--json`: the summary; otherwise the text listing.
    pub fn print(&self, json: bool) -> Result<(), CliError> {
        if json {
            crate::outln!("{}", serde_json::to_string_pretty(&self.json).unwrap_or_default())?;
        } else {
            crate::out!("{}", self.text)?;
        }
        Ok(())
    }
}

pub(crate) fn prepare_out(dir: &Path, force: bool) -> Result<OutputDir, CliError> {
    Ok(OutputDir::claim(dir, if force { Existing::Overwrite } else { Existing::Refuse })?)
}

/// A string usable as a file stem: letters, digits, `-` and `_`.
pub(crate) fn safe_stem(s: &str) -> String {
    let t: String = s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect();
    if t.is_empty() {
        "profile".into()
    } else {
        t
    }
}

/// A JSON number, or null for NaN/inf (JSON has no such values).
pub(crate) fn num(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, serde_json::Value::Number)
}

pub(crate) fn opt_num(v: Option<f64>) -> serde_json::Value {
    v.map_or(serde_json::Value::Null, num)
}
