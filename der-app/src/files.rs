//! Files: the inputs this process has read, and the one atomic writer
//! every output goes through.
//!
//! - [`read_input`] reads a file and remembers it as an input of the run.
//! - [`write_atomic`] writes a temporary file in the target directory and
//!   renames it over the target, so a reader never sees a half-written
//!   file. It refuses to replace a file that is an input of the run (the
//!   same file by device and inode, so another spelling of the path or a
//!   symbolic link is caught too), and explains a missing or read-only
//!   target directory. Its errors ([`FileError`]) name the file.

use std::io::{Error, ErrorKind};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Identity of a file: (device, inode) on Unix, the canonical path elsewhere.
#[derive(Clone, Debug, PartialEq, Eq)]
enum FileId {
    #[cfg(unix)]
    Inode(u64, u64),
    #[cfg(not(unix))]
    Path(PathBuf),
}

fn file_id(path: &Path) -> Option<FileId> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let m = std::fs::metadata(path).ok()?;
        Some(FileId::Inode(m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        path.canonicalize().ok().map(FileId::Path)
    }
}

/// A file that could not be read or written, with its path.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {source}")]
pub struct FileError {
    /// The file.
    pub path: String,
    /// Cause.
    pub source: Error,
}

impl FileError {
    /// The error `source` on the file `path`.
    pub fn new(path: &Path, source: Error) -> Self {
        FileError {
            path: path.display().to_string(),
            source,
        }
    }
}

static INPUTS: Mutex<Vec<(FileId, PathBuf)>> = Mutex::new(Vec::new());

/// Remembers `path` as an input of this run (nothing happens if it does
/// not exist).
pub fn register_input(path: &Path) {
    if let Some(id) = file_id(path) {
        let mut inputs = INPUTS.lock().unwrap_or_else(|p| p.into_inner());
        if !inputs.iter().any(|(i, _)| *i == id) {
            inputs.push((id, path.to_path_buf()));
        }
    }
}

/// Reads a text file and remembers it as an input of this run.
pub fn read_input(path: &Path) -> std::io::Result<String> {
    let text = std::fs::read_to_string(path)?;
    register_input(path);
    Ok(text)
}

/// The input that `path` is, if it is one.
fn input_named_by(path: &Path) -> Option<PathBuf> {
    let id = file_id(path)?;
    let inputs = INPUTS.lock().unwrap_or_else(|p| p.into_inner());
    inputs
        .iter()
        .find(|(i, _)| *i == id)
        .map(|(_, p)| p.clone())
}

/// The directory an output file goes to (`.` for a bare file name).
fn target_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// A write error in terms of the target directory: missing, not a
/// directory, or not writable (read-only, permissions).
fn explain_write_error(path: &Path, e: Error) -> Error {
    let dir = target_dir(path);
    match e.kind() {
        ErrorKind::NotFound if !dir.exists() => Error::new(
            ErrorKind::NotFound,
            format!(
                "the directory {} does not exist (create it first)",
                dir.display()
            ),
        ),
        ErrorKind::NotFound | ErrorKind::NotADirectory if !dir.is_dir() => {
            Error::new(e.kind(), format!("{} is not a directory", dir.display()))
        }
        ErrorKind::PermissionDenied | ErrorKind::ReadOnlyFilesystem => Error::new(
            e.kind(),
            format!("cannot write in the directory {}: {e}", dir.display()),
        ),
        _ => e,
    }
}

/// Writes `bytes` to `path` atomically (temporary file, then rename);
/// never over an input of this run. Every output of der goes through here.
pub fn write_atomic(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), FileError> {
    write_atomic_io(path, bytes.as_ref()).map_err(|e| FileError::new(path, e))
}

fn write_atomic_io(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if let Some(input) = input_named_by(path) {
        return Err(Error::new(
            ErrorKind::AlreadyExists,
            format!(
                "refusing to overwrite {}: it is an input of this run ({}); choose another output path",
                path.display(),
                input.display()
            ),
        ));
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(|e| explain_write_error(path, e))?;
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_input_is_never_overwritten_under_any_name() {
        let dir = std::env::temp_dir().join(format!("der-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let input = dir.join("data.csv");
        std::fs::write(&input, "original").unwrap();
        assert_eq!(read_input(&input).unwrap(), "original");
        let other_spelling = dir.join(".").join("data.csv");
        for target in [&input, &other_spelling] {
            let e = write_atomic(target, b"new").unwrap_err();
            assert_eq!(e.source.kind(), ErrorKind::AlreadyExists);
            assert!(e.to_string().contains("is an input of this run"), "{e}");
        }
        #[cfg(unix)]
        {
            let link = dir.join("link.csv");
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink(&input, &link).unwrap();
            assert!(write_atomic(&link, b"new").is_err());
        }
        assert_eq!(std::fs::read_to_string(&input).unwrap(), "original");
        // Any other file is written.
        write_atomic(&dir.join("out.csv"), b"new").unwrap();
        assert_eq!(std::fs::read_to_string(dir.join("out.csv")).unwrap(), "new");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_missing_directory_is_named() {
        let e = write_atomic(Path::new("/nonexistent-der-dir/x.csv"), b"x").unwrap_err();
        assert!(
            e.to_string()
                .contains("/nonexistent-der-dir does not exist"),
            "{e}"
        );
    }
}
