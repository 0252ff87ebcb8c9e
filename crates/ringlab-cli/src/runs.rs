//! Reading a finished `ringlab run` folder back: its `summary.json` and each variant's
//! `steps.csv` (docs/outputs.md). The run's own plots and `ringlab compare` are built from
//! these files, so a figure shows exactly what the tables hold.

use crate::error::CliError;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A CSV table read as numbers: `true`/`false` become 1/0, empty or other text NaN.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NumTable {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl NumTable {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r.get(i).copied().unwrap_or(f64::NAN)).collect())
    }

    pub fn parse(text: &str, origin: &Path) -> Result<NumTable, CliError> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or_else(|| CliError::msg(format!("`{}` is empty: expected a header line", origin.display())))?;
        let columns: Vec<String> = header.split(',').map(|c| c.trim().trim_matches('"').to_string()).collect();
        let mut rows = Vec::new();
        for (k, l) in lines.enumerate() {
            let cells: Vec<f64> = l
                .split(',')
                .map(|c| match c.trim() {
                    "true" => 1.0,
                    "false" => 0.0,
                    t => t.parse::<f64>().unwrap_or(f64::NAN),
                })
                .collect();
            if cells.len() != columns.len() {
                return Err(CliError::msg(format!(
                    "`{}` line {}: {} cells for {} columns",
                    origin.display(),
                    k + 2,
                    cells.len(),
                    columns.len()
                )));
            }
            rows.push(cells);
        }
        Ok(NumTable { columns, rows })
    }
}

/// One variant of a run: its name and its per-step table.
#[derive(Debug, Clone)]
pub struct VariantSteps {
    pub name: String,
    pub steps: NumTable,
}

/// A finished run folder.
#[derive(Debug, Clone)]
pub struct RunFolder {
    pub dir: PathBuf,
    pub summary: Value,
    pub variants: Vec<VariantSteps>,
}

fn need(p: &Path, what: &str) -> Result<String, CliError> {
    if !p.is_file() {
        return Err(CliError::msg(format!("`{}` is not a finished `ringlab run` folder: {what} `{}` is missing", p.parent().map_or(p, |d| d).display(), p.display())));
    }
    Ok(crate::files::read_text(p)?)
}

/// The variants' step tables of the folder `dir`, in the order of `names`.
pub fn read_variants(dir: &Path, names: &[String]) -> Result<Vec<VariantSteps>, CliError> {
    names
        .iter()
        .map(|n| {
            let p = dir.join(n).join("steps.csv");
            let text = need(&p, "the per-step table")?;
            Ok(VariantSteps { name: n.clone(), steps: NumTable::parse(&text, &p)? })
        })
        .collect()
}

/// Read a finished run: `summary.json` of study `run` and every variant's `steps.csv`.
pub fn read_run(dir: &Path) -> Result<RunFolder, CliError> {
    if !dir.is_dir() {
        return Err(CliError::msg(format!("`{}` is not a folder (expected the output folder of `ringlab run`)", dir.display())));
    }
    let sp = dir.join("summary.json");
    let text = need(&sp, "the summary").map_err(|e| CliError::msg(format!("{e} (the run did not finish, or this is another study's folder)")))?;
    let summary: Value = serde_json::from_str(&text).map_err(|e| CliError::msg(format!("`{}` is not valid JSON: {e}", sp.display())))?;
    let study = summary.get("study").and_then(Value::as_str).unwrap_or("");
    if study != "run" {
        return Err(CliError::msg(format!("`{}` holds study `{study}`, not `run`: `ringlab compare` compares `ringlab run` folders", sp.display())));
    }
    let names: Vec<String> = match summary.get("variants") {
        Some(Value::Object(m)) => m.keys().cloned().collect(),
        _ => return Err(CliError::msg(format!("`{}` has no `variants` object", sp.display()))),
    };
    let order = variant_order(dir, names);
    Ok(RunFolder { dir: dir.to_path_buf(), variants: read_variants(dir, &order)?, summary })
}

/// The variants in the order they were run (`inputs.json` records it), else by name.
fn variant_order(dir: &Path, names: Vec<String>) -> Vec<String> {
    let recorded: Option<Vec<String>> = crate::files::read_text(&dir.join("inputs.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<Value>(&t).ok())
        .and_then(|v| v.get("variants").and_then(Value::as_array).map(|a| a.iter().filter_map(|x| x.as_str().map(str::to_string)).collect()));
    match recorded {
        Some(r) if r.len() == names.len() && r.iter().all(|n| names.contains(n)) => r,
        _ => names,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_parse_numbers_flags_and_gaps() {
        let t = NumTable::parse("step,x,ok\n1,2.5,true\n2,,false\n", Path::new("t.csv")).unwrap();
        assert_eq!(t.column("x").unwrap()[0], 2.5);
        assert!(t.column("x").unwrap()[1].is_nan());
        assert_eq!(t.column("ok").unwrap(), vec![1.0, 0.0]);
        assert!(NumTable::parse("a,b\n1\n", Path::new("t.csv")).unwrap_err().to_string().contains("line 2"));
    }
}
