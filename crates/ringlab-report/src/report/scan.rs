//! Finding what a results folder holds: the folder itself and its sub-folders (one per
//! variant, step, …), each with its configuration, summary, warnings, figures and tables.
//! Everything is sorted by name so the report does not depend on directory order.

use std::fs;
use std::path::{Path, PathBuf};

use super::error::ReportError;

/// Deeper folders than this are not searched (guards against pathological trees).
const MAX_DEPTH: usize = 6;

/// The files of one folder that the report shows.
#[derive(Debug, Default)]
pub struct Folder {
    /// Path relative to the report's root ("" for the root itself).
    pub rel: PathBuf,
    pub config: Option<PathBuf>,
    pub summary: Option<PathBuf>,
    pub warnings: Option<PathBuf>,
    pub svgs: Vec<PathBuf>,
    /// PNGs without an SVG of the same stem (embedded as data URIs).
    pub lone_pngs: Vec<PathBuf>,
    pub csvs: Vec<PathBuf>,
    /// Anything else (listed by name with a relative link).
    pub others: Vec<PathBuf>,
}

impl Folder {
    pub fn is_empty(&self) -> bool {
        self.config.is_none()
            && self.summary.is_none()
            && self.warnings.is_none()
            && self.svgs.is_empty()
            && self.lone_pngs.is_empty()
            && self.csvs.is_empty()
            && self.others.is_empty()
    }
}

fn read_dir_sorted(dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let err = |source| ReportError::Read { path: dir.to_path_buf(), source };
    let mut v = Vec::new();
    for e in fs::read_dir(dir).map_err(err)? {
        let e = e.map_err(err)?;
        let name = e.file_name().to_string_lossy().to_string();
        // hidden files include the temporaries of atomic writes in progress and the folder
        // contract's lock and manifest; the INCOMPLETE marker is not a result either
        if name.starts_with('.') || name == ringlab_common::folder::INCOMPLETE_MARKER {
            continue;
        }
        v.push(e.path());
    }
    v.sort();
    Ok(v)
}

fn ext(p: &Path) -> String {
    p.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default()
}

/// All non-empty folders under `root` (the root first, then depth-first by name).
pub fn scan(root: &Path) -> Result<Vec<Folder>, ReportError> {
    let mut out = Vec::new();
    walk(root, Path::new(""), 0, &mut out)?;
    Ok(out)
}

fn walk(root: &Path, rel: &Path, depth: usize, out: &mut Vec<Folder>) -> Result<(), ReportError> {
    let dir = root.join(rel);
    let entries = read_dir_sorted(&dir)?;
    let mut f = Folder { rel: rel.to_path_buf(), ..Folder::default() };
    let mut subdirs = Vec::new();
    for p in &entries {
        // symlink_metadata: do not follow links (no loops, nothing outside the folder)
        let Ok(meta) = fs::symlink_metadata(p) else { continue };
        let name = p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
        if meta.is_dir() {
            subdirs.push(name);
            continue;
        }
        if !meta.is_file() {
            continue;
        }
        let relp = rel.join(&name);
        match (name.as_str(), ext(p).as_str()) {
            ("report.html", _) => {}
            ("config.toml", _) => f.config = Some(relp),
            ("summary.json", _) => f.summary = Some(relp),
            ("warnings.json", _) => f.warnings = Some(relp),
            (_, "svg") => f.svgs.push(relp),
            (_, "csv") => f.csvs.push(relp),
            (_, "png") if !p.with_extension("svg").exists() => f.lone_pngs.push(relp),
            (_, "png") => {}
            _ => f.others.push(relp),
        }
    }
    if !f.is_empty() {
        out.push(f);
    }
    if depth < MAX_DEPTH {
        for s in subdirs {
            walk(root, &rel.join(s), depth + 1, out)?;
        }
    }
    Ok(())
}
