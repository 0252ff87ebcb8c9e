//! The output-folder contract of the command line (docs/reliability.md, "Output folders"):
//! - a **lock** (`.ringlab-lock`, holding the process id) while a study writes, so two runs
//!   never mix their files in one folder; a lock whose process has ended is taken over;
//! - a **manifest** (`.ringlab-manifest.json`) of every file ringlab wrote there, so `--force`
//!   removes exactly those files (and the folders they leave empty) and nothing a user put
//!   beside them;
//! - an **`INCOMPLETE` marker** from the start of a study until it finishes, so a killed or
//!   failed run is recognisable;
//! - temporaries of atomic writes left by a process that died are removed when the folder
//!   is claimed again.
//!
//! Models and library users write through a plain [`crate::OutputDir::prepare`], which has no
//! contract; the CLI claims its folders with [`crate::OutputDir::claim`].

use std::collections::BTreeSet;
use std::fs;
use std::io::Write;
use std::path::{Component, Path, PathBuf};
use std::sync::Mutex;

use crate::atomic::{write_atomic, OutputError};

/// Name of the lock file.
pub const LOCK_FILE: &str = ".ringlab-lock";
/// Name of the manifest.
pub const MANIFEST_FILE: &str = ".ringlab-manifest.json";
/// Name of the marker a study's folder holds until the study finishes.
pub const INCOMPLETE_MARKER: &str = "INCOMPLETE";

/// The claim on one folder: held by every [`crate::OutputDir`] of it (sub-folders included);
/// the lock goes when the last one is dropped.
#[derive(Debug)]
pub(crate) struct Claim {
    root: PathBuf,
    written: Mutex<BTreeSet<String>>,
}

impl Drop for Claim {
    fn drop(&mut self) {
        let _ = fs::remove_file(self.root.join(LOCK_FILE));
    }
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io { path: path.to_path_buf(), source }
}

/// Whether a process with this id runs on this machine. Where that cannot be known (no
/// `/proc`), a lock is taken to be held.
fn process_alive(pid: u32) -> bool {
    let proc_root = Path::new("/proc");
    if !proc_root.is_dir() {
        return true;
    }
    proc_root.join(pid.to_string()).exists()
}

/// Take the lock of `root`, or say who holds it.
fn lock(root: &Path) -> Result<(), OutputError> {
    let path = root.join(LOCK_FILE);
    for _ in 0..2 {
        match fs::OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(mut f) => {
                f.write_all(format!("{}\n", std::process::id()).as_bytes()).map_err(io(&path))?;
                return Ok(());
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let text = fs::read_to_string(&path).unwrap_or_default();
                match text.trim().parse::<u32>() {
                    Ok(pid) if process_alive(pid) => return Err(OutputError::Locked { path: root.to_path_buf(), pid }),
                    // a dead holder (or a damaged lock file): take it over
                    _ => {
                        let _ = fs::remove_file(&path);
                    }
                }
            }
            Err(e) => return Err(io(&path)(e)),
        }
    }
    Err(OutputError::Locked { path: root.to_path_buf(), pid: 0 })
}

/// The relative paths of a manifest that stay inside the folder.
fn read_manifest(root: &Path) -> Result<BTreeSet<String>, OutputError> {
    let path = root.join(MANIFEST_FILE);
    let text = match fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(BTreeSet::new()),
        Err(e) => return Err(io(&path)(e)),
    };
    let names: Vec<String> = serde_json::from_str(&text).map_err(|e| OutputError::Manifest { path: path.clone(), message: e.to_string() })?;
    Ok(names.into_iter().filter(|n| inside(n)).collect())
}

/// A relative path with no `..`, root or prefix: it cannot leave the folder.
fn inside(rel: &str) -> bool {
    let p = Path::new(rel);
    !rel.is_empty() && p.components().all(|c| matches!(c, Component::Normal(_)))
}

/// A temporary of [`write_atomic`] (`.NAME.tmp-PID-N`) whose process has ended.
fn stale_temporary(name: &str) -> bool {
    let Some(rest) = name.strip_prefix('.') else { return false };
    let Some((_, tail)) = rest.rsplit_once(".tmp-") else { return false };
    let pid = tail.split('-').next().unwrap_or("");
    pid.parse::<u32>().is_ok_and(|p| p != std::process::id() && !process_alive(p))
}

fn remove_stale_temporaries(dir: &Path, depth: usize) {
    let Ok(entries) = fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let Ok(meta) = fs::symlink_metadata(e.path()) else { continue };
        if meta.is_dir() && depth < 4 {
            remove_stale_temporaries(&e.path(), depth + 1);
        } else if meta.is_file() && stale_temporary(&name) {
            let _ = fs::remove_file(e.path());
        }
    }
}

/// Remove the files a manifest lists, then the folders that held them when they are left
/// empty. Files a user added are never touched.
fn remove_listed(root: &Path, names: &BTreeSet<String>) -> Result<(), OutputError> {
    let mut dirs = BTreeSet::new();
    for n in names {
        let p = root.join(n);
        match fs::symlink_metadata(&p) {
            Ok(m) if m.is_file() || m.file_type().is_symlink() => fs::remove_file(&p).map_err(io(&p))?,
            _ => {}
        }
        let mut parent = Path::new(n).parent();
        while let Some(d) = parent.filter(|d| !d.as_os_str().is_empty()) {
            dirs.insert(d.to_path_buf());
            parent = d.parent();
        }
    }
    // deepest first; a folder still holding something stays
    let mut dirs: Vec<_> = dirs.into_iter().collect();
    dirs.sort_by_key(|d| std::cmp::Reverse(d.components().count()));
    for d in dirs {
        let _ = fs::remove_dir(root.join(d));
    }
    Ok(())
}

impl Claim {
    /// Claim `root` (created and checked by the caller): lock, clean up after a dead run,
    /// with `start_over` remove what an earlier study wrote, and mark the folder incomplete.
    pub(crate) fn take(root: &Path, start_over: bool) -> Result<Self, OutputError> {
        lock(root)?;
        // from here on the lock is released on every error path (Drop)
        let claim = Claim { root: root.to_path_buf(), written: Mutex::new(BTreeSet::new()) };
        remove_stale_temporaries(root, 0);
        let earlier = read_manifest(root)?;
        if start_over {
            remove_listed(root, &earlier)?;
        } else {
            *claim.written.lock().unwrap_or_else(|e| e.into_inner()) = earlier;
        }
        let marker = root.join(INCOMPLETE_MARKER);
        write_atomic(&marker, format!("ringlab {} started a study here (process {}); this file is removed when it finishes\n", env!("CARGO_PKG_VERSION"), std::process::id()).as_bytes())?;
        claim.record(INCOMPLETE_MARKER)?;
        claim.save()?;
        Ok(claim)
    }

    /// Note that `rel` (relative to the claimed folder) was written.
    pub(crate) fn record(&self, rel: &str) -> Result<(), OutputError> {
        // the manifest is written under the lock: studies write from several threads
        let mut written = self.written.lock().unwrap_or_else(|e| e.into_inner());
        if written.insert(rel.to_string()) {
            self.save_locked(&written)?;
        }
        Ok(())
    }

    fn save(&self) -> Result<(), OutputError> {
        let written = self.written.lock().unwrap_or_else(|e| e.into_inner());
        self.save_locked(&written)
    }

    fn save_locked(&self, written: &BTreeSet<String>) -> Result<(), OutputError> {
        let names: Vec<&String> = written.iter().collect();
        let mut s = serde_json::to_string_pretty(&names).map_err(|source| OutputError::Json { path: self.root.join(MANIFEST_FILE), source })?;
        s.push('\n');
        write_atomic(&self.root.join(MANIFEST_FILE), s.as_bytes())
    }

    /// The study finished: remove the marker.
    pub(crate) fn complete(&self) -> Result<(), OutputError> {
        let marker = self.root.join(INCOMPLETE_MARKER);
        match fs::remove_file(&marker) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(io(&marker)(e)),
        }
        let mut written = self.written.lock().unwrap_or_else(|e| e.into_inner());
        written.remove(INCOMPLETE_MARKER);
        self.save_locked(&written)
    }

    pub(crate) fn root(&self) -> &Path {
        &self.root
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_that_leave_the_folder_are_not_inside() {
        for bad in ["", "../x", "/etc/passwd", "a/../../b", "./a"] {
            assert!(!inside(bad), "{bad}");
        }
        assert!(inside("a/b.csv") && inside("summary.json"));
    }

    #[test]
    fn only_temporaries_of_ended_processes_are_stale() {
        assert!(!stale_temporary(&format!(".a.csv.tmp-{}", std::process::id())));
        assert!(!stale_temporary("a.csv.tmp-1"));
        assert!(!stale_temporary(".a.csv"));
        // pid 4194305 is above Linux's pid_max limit, so never alive
        assert!(stale_temporary(".a.csv.tmp-4194305"));
        assert!(stale_temporary(".a.csv.tmp-4194305-17"));
    }
}
