//! Writing results: output folders that are not silently overwritten, atomic file writes,
//! and CSV/JSON writers with deterministic number formatting.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use crate::atomic::{write_atomic, OutputError};
use crate::folder::Claim;

/// How to treat an existing output folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Existing {
    /// Refuse a non-empty existing folder.
    Refuse,
    /// Write into it, replacing files of the same name (`--force`).
    Overwrite,
    /// Keep what is there (`--resume`): the study skips finished parts.
    Resume,
}

/// A results folder. Created on [`OutputDir::prepare`] (or claimed, with the folder
/// contract of [`crate::folder`], on [`OutputDir::claim`]); all writes are atomic.
#[derive(Debug, Clone)]
pub struct OutputDir {
    root: PathBuf,
    claim: Option<Arc<Claim>>,
}

impl OutputDir {
    /// Create `root` (and parents). An existing non-empty folder is an error unless
    /// `existing` is `Overwrite` or `Resume`.
    pub fn prepare(root: impl AsRef<Path>, existing: Existing) -> Result<Self, OutputError> {
        let root = Self::create(root.as_ref(), existing)?;
        Ok(OutputDir { root, claim: None })
    }

    /// [`OutputDir::prepare`] under the folder contract ([`crate::folder`]): the folder is
    /// locked while this value (or a sub-folder of it) lives; `Overwrite` removes the files
    /// an earlier ringlab study wrote there (and only those); the folder carries the
    /// `INCOMPLETE` marker until [`OutputDir::complete`].
    pub fn claim(root: impl AsRef<Path>, existing: Existing) -> Result<Self, OutputError> {
        let root = Self::create(root.as_ref(), existing)?;
        let claim = Claim::take(&root, existing == Existing::Overwrite)?;
        Ok(OutputDir { root, claim: Some(Arc::new(claim)) })
    }

    /// The study finished: remove the `INCOMPLETE` marker (nothing without a claim).
    pub fn complete(&self) -> Result<(), OutputError> {
        match &self.claim {
            Some(c) => c.complete(),
            None => Ok(()),
        }
    }

    /// Note in the manifest that `name` (in this folder) was written by ringlab, for files
    /// written by other code from [`OutputDir::file`]'s path (nothing without a claim).
    pub fn record(&self, name: &str) -> Result<(), OutputError> {
        let Some(c) = &self.claim else { return Ok(()) };
        let full = self.root.join(name);
        let rel = full.strip_prefix(c.root()).unwrap_or(&full);
        let rel: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().to_string()).collect();
        c.record(&rel.join("/"))
    }

    fn create(root: &Path, existing: Existing) -> Result<PathBuf, OutputError> {
        let root = root.to_path_buf();
        if root.exists() {
            if !root.is_dir() {
                return Err(OutputError::NotADir(root));
            }
            let non_empty = fs::read_dir(&root)
                .map_err(|source| OutputError::Io { path: root.clone(), source })?
                .next()
                .is_some();
            if non_empty && existing == Existing::Refuse {
                return Err(OutputError::Exists(root));
            }
        } else {
            fs::create_dir_all(&root).map_err(|source| OutputError::Io { path: root.clone(), source })?;
        }
        Ok(root)
    }

    pub fn path(&self) -> &Path {
        &self.root
    }

    /// Path of a file inside the folder. Code that writes it directly (plots) gets it here,
    /// so a claimed folder's manifest lists it (best effort: a manifest that cannot be
    /// written shows up at the next write through this folder).
    pub fn file(&self, name: &str) -> PathBuf {
        let _ = self.record(name);
        self.root.join(name)
    }

    /// A sub-folder (created if missing), e.g. one per variant; under the same claim.
    pub fn subdir(&self, name: &str) -> Result<OutputDir, OutputError> {
        let p = self.root.join(name);
        fs::create_dir_all(&p).map_err(|source| OutputError::Io { path: p.clone(), source })?;
        Ok(OutputDir { root: p, claim: self.claim.clone() })
    }

    pub fn write_bytes(&self, name: &str, bytes: &[u8]) -> Result<PathBuf, OutputError> {
        self.record(name)?;
        let p = self.root.join(name);
        write_atomic(&p, bytes)?;
        Ok(p)
    }

    pub fn write_json<T: serde::Serialize>(&self, name: &str, value: &T) -> Result<PathBuf, OutputError> {
        self.record(name)?;
        let p = self.root.join(name);
        write_json(&p, value)?;
        Ok(p)
    }

    pub fn write_table(&self, name: &str, table: &Table) -> Result<PathBuf, OutputError> {
        self.record(name)?;
        let p = self.root.join(name);
        table.write(&p)?;
        Ok(p)
    }
}

/// Pretty JSON, atomically.
pub fn write_json<T: serde::Serialize>(path: &Path, value: &T) -> Result<(), OutputError> {
    let mut s = serde_json::to_string_pretty(value)
        .map_err(|source| OutputError::Json { path: path.to_path_buf(), source })?;
    s.push('\n');
    write_atomic(path, s.as_bytes())
}

/// One CSV cell.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    Num(f64),
    Int(i64),
    Text(String),
    Bool(bool),
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Cell::Num(v)
    }
}
impl From<usize> for Cell {
    fn from(v: usize) -> Self {
        Cell::Int(v as i64)
    }
}
impl From<i64> for Cell {
    fn from(v: i64) -> Self {
        Cell::Int(v)
    }
}
impl From<u32> for Cell {
    fn from(v: u32) -> Self {
        Cell::Int(v as i64)
    }
}
impl From<bool> for Cell {
    fn from(v: bool) -> Self {
        Cell::Bool(v)
    }
}
impl From<&str> for Cell {
    fn from(v: &str) -> Self {
        Cell::Text(v.to_string())
    }
}
impl From<String> for Cell {
    fn from(v: String) -> Self {
        Cell::Text(v)
    }
}

/// Format a number for CSV: up to 10 significant digits, so files are small, stable across
/// platforms, and harmless last-bit differences do not show. NaN is written as `NaN`.
pub fn fmt_num(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if v == 0.0 {
        return "0".into();
    }
    let r = crate::units::round_sig(v, 10);
    // plain notation where it is short; exponent notation for very small or large values
    if r.abs() < 1e-4 || r.abs() >= 1e15 {
        format!("{r:e}")
    } else {
        format!("{r}")
    }
}

/// A table with a header, written as CSV.
#[derive(Debug, Clone, Default)]
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    pub fn new<S: Into<String>>(columns: impl IntoIterator<Item = S>) -> Self {
        Table { columns: columns.into_iter().map(Into::into).collect(), rows: Vec::new() }
    }

    pub fn push(&mut self, row: Vec<Cell>) {
        self.rows.push(row);
    }

    /// A column by name as numbers (for plotting); non-numeric cells become NaN.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(
            self.rows
                .iter()
                .map(|r| match r.get(i) {
                    Some(Cell::Num(v)) => *v,
                    Some(Cell::Int(v)) => *v as f64,
                    Some(Cell::Bool(b)) => f64::from(u8::from(*b)),
                    _ => f64::NAN,
                })
                .collect(),
        )
    }

    pub fn to_csv_string(&self) -> String {
        let mut out = String::new();
        out.push_str(&self.columns.iter().map(|c| quote(c)).collect::<Vec<_>>().join(","));
        out.push('\n');
        for r in &self.rows {
            let line: Vec<String> = r
                .iter()
                .map(|c| match c {
                    Cell::Num(v) => fmt_num(*v),
                    Cell::Int(v) => v.to_string(),
                    Cell::Bool(b) => b.to_string(),
                    Cell::Text(s) => quote(s),
                })
                .collect();
            out.push_str(&line.join(","));
            out.push('\n');
        }
        out
    }

    pub fn write(&self, path: &Path) -> Result<(), OutputError> {
        for (i, r) in self.rows.iter().enumerate() {
            if r.len() != self.columns.len() {
                return Err(OutputError::RowLength {
                    path: path.to_path_buf(),
                    row: i + 1,
                    got: r.len(),
                    expected: self.columns.len(),
                });
            }
        }
        write_atomic(path, self.to_csv_string().as_bytes())
    }
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_existing_non_empty_folder() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("x"), "1").unwrap();
        assert!(matches!(OutputDir::prepare(d.path(), Existing::Refuse), Err(OutputError::Exists(_))));
        assert!(OutputDir::prepare(d.path(), Existing::Overwrite).is_ok());
    }

    #[test]
    fn atomic_write_leaves_no_temp_file() {
        let d = tempfile::tempdir().unwrap();
        let o = OutputDir::prepare(d.path().join("out"), Existing::Refuse).unwrap();
        let mut t = Table::new(["a", "b_mm"]);
        t.push(vec![1.0.into(), "x,y".into()]);
        o.write_table("t.csv", &t).unwrap();
        let names: Vec<_> = std::fs::read_dir(o.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 1);
        assert_eq!(std::fs::read_to_string(o.file("t.csv")).unwrap(), "a,b_mm\n1,\"x,y\"\n");
    }

    #[test]
    fn number_format_is_stable() {
        assert_eq!(fmt_num(0.1 + 0.2), "0.3");
        assert_eq!(fmt_num(-2.5e-12), "-2.5e-12");
        assert_eq!(fmt_num(f64::NAN), "NaN");
        assert_eq!(fmt_num(123456.0), "123456");
    }
}
