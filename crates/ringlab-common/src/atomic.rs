//! Atomic file writes and the errors of writing results: the layer under the output
//! folders ([`crate::output`]) and their contract ([`crate::folder`]).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What can go wrong when writing results.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("output folder `{0}` already exists and is not empty: pass --force to overwrite it (or --resume where the command supports it)")]
    Exists(PathBuf),
    #[error("`{0}` exists and is not a folder")]
    NotADir(PathBuf),
    #[error("cannot write `{path}`: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    #[error("cannot encode JSON for `{path}`: {source}")]
    Json { path: PathBuf, source: serde_json::Error },
    #[error("table `{path}`: row {row} has {got} values but the header has {expected} columns")]
    RowLength { path: PathBuf, row: usize, got: usize, expected: usize },
    #[error("output folder `{path}` is in use by ringlab process {pid} (its lock file is `.ringlab-lock`; remove it if no ringlab runs there)")]
    Locked { path: PathBuf, pid: u32 },
    #[error("`{path}` is not a ringlab manifest ({message}); remove it to treat the folder as a new one")]
    Manifest { path: PathBuf, message: String },
}

/// Write `bytes` to `path` atomically: a temporary file in the same folder, flushed and
/// synced, then renamed over the target. A reader never sees a half-written file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let err = |source| OutputError::Io { path: path.to_path_buf(), source };
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if !dir.exists() {
        fs::create_dir_all(dir).map_err(err)?;
    }
    let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    // unique per process and write: threads of one study may write at the same time
    static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = WRITES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let tmp = dir.join(format!(".{name}.tmp-{}-{n}", std::process::id()));
    let written = fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    // no temporary stays behind on any error path (a full disk, a vanished folder)
    written.and_then(|()| fs::rename(&tmp, path)).map_err(|e| {
        let _ = fs::remove_file(&tmp);
        err(e)
    })
}

