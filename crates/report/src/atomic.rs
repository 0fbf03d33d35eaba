//! Atomic file writes: a killed run never leaves a half-written report or baseline.
//!
//! [`write_atomic`] writes to a uniquely named temporary file in the target's directory,
//! flushes it to disk (`fsync`), renames it over the target (atomic on POSIX file systems
//! within one directory) and syncs the directory. Readers see the old file or the new one,
//! never a mixture. On any error the temporary file is removed and the target is untouched.
//!
//! [`write_files`] writes a whole report directory this way, one file at a time, in the order
//! given — put `summary.json` last, so its presence means the rest is complete.

use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The output directory does not exist and cannot be created.
    #[error("cannot create directory {}: {source}", path.display())]
    CreateDir {
        /// The directory.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The temporary file cannot be created or written (e.g. a read-only directory).
    #[error("cannot write {} (via temporary file {}): {source}", target.display(), temp.display())]
    Write {
        /// The file that was to be written.
        target: PathBuf,
        /// The temporary file in the same directory.
        temp: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The finished temporary file cannot be renamed over the target.
    #[error("cannot replace {}: {source}", target.display())]
    Rename {
        /// The file that was to be written.
        target: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The target path has no file name (e.g. `/` or `..`).
    #[error("not a file path: {}", path.display())]
    NotAFile {
        /// The path.
        path: PathBuf,
    },
}

impl WriteError {
    /// The path the error is about (the directory or the target file).
    pub fn path(&self) -> &Path {
        match self {
            WriteError::CreateDir { path, .. } | WriteError::NotAFile { path } => path,
            WriteError::Write { target, .. } | WriteError::Rename { target, .. } => target,
        }
    }
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// The temporary name used for `target`: `.<name>.tmp-<pid>-<n>` in the same directory.
fn temp_path(target: &Path, name: &std::ffi::OsStr) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut tmp = std::ffi::OsString::from(".");
    tmp.push(name);
    tmp.push(format!(".tmp-{}-{n}", std::process::id()));
    target.with_file_name(tmp)
}

/// Writes `bytes` to `target` atomically (see the module docs). The parent directory must
/// exist.
pub fn write_atomic(target: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let name = target.file_name().ok_or_else(|| WriteError::NotAFile {
        path: target.to_path_buf(),
    })?;
    let temp = temp_path(target, name);
    let result = write_and_sync(&temp, bytes).map_err(|source| WriteError::Write {
        target: target.to_path_buf(),
        temp: temp.clone(),
        source,
    });
    if let Err(e) = result {
        let _ = fs::remove_file(&temp);
        return Err(e);
    }
    if let Err(source) = fs::rename(&temp, target) {
        let _ = fs::remove_file(&temp);
        return Err(WriteError::Rename {
            target: target.to_path_buf(),
            source,
        });
    }
    sync_dir(target.parent());
    Ok(())
}

fn write_and_sync(temp: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = OpenOptions::new().write(true).create_new(true).open(temp)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// Makes the rename durable: sync the directory entry (best effort; not all platforms and
/// file systems allow opening a directory).
fn sync_dir(dir: Option<&Path>) {
    let dir = match dir {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Creates `dir` (and its parents) if needed.
pub fn ensure_dir(dir: &Path) -> Result<(), WriteError> {
    fs::create_dir_all(dir).map_err(|source| WriteError::CreateDir {
        path: dir.to_path_buf(),
        source,
    })
}

/// Writes every `(file name, contents)` pair into `dir`, each atomically, in order; creates
/// `dir` if needed. Stops at the first error (files already written stay complete).
pub fn write_files<N, B>(dir: &Path, files: &[(N, B)]) -> Result<(), WriteError>
where
    N: AsRef<Path>,
    B: AsRef<[u8]>,
{
    ensure_dir(dir)?;
    for (name, bytes) in files {
        write_atomic(&dir.join(name), bytes.as_ref())?;
    }
    Ok(())
}
