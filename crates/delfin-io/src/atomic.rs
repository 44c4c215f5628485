//! Atomic whole-file writes (temporary file + rename).

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` atomically: readers see either the old file or the
/// complete new one, never a partial write.
///
/// The data go to a hidden temporary file in the same directory (so the final
/// rename never crosses a file system), are flushed to disk, and the temporary
/// file is then renamed over `path`. On error the temporary file is removed and
/// `path` is left untouched. The parent directory must exist.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let tmp = temp_path_for(path, "tmp")?;
    let result = (|| {
        let mut file = File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        drop(file);
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// A fresh temporary path next to `path`: `.<name>.<pid>.<n>.<ext>`.
///
/// The extension lets callers that pick a format from the file name (e.g. an
/// image encoder) work on the temporary file too.
pub(crate) fn temp_path_for(path: &Path, ext: &str) -> io::Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path.file_name().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("not a file path: {}", path.display()),
        )
    })?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp_name = format!(
        ".{}.{}.{}.{}",
        name.to_string_lossy(),
        std::process::id(),
        n,
        ext
    );
    Ok(match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir.join(tmp_name),
        _ => PathBuf::from(tmp_name),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_and_replaces_without_leftovers() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        atomic_write(&p, b"first").unwrap();
        atomic_write(&p, b"second").unwrap();
        assert_eq!(fs::read(&p).unwrap(), b"second");
        let names: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "temporary files left behind");
    }

    #[test]
    fn missing_directory_is_an_error_and_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("nope").join("a.txt");
        assert!(atomic_write(&p, b"x").is_err());
        assert!(!p.exists());
    }

    #[test]
    fn temp_path_is_in_same_directory() {
        let t = temp_path_for(Path::new("out/snap.vtu"), "tmp").unwrap();
        assert_eq!(t.parent().unwrap(), Path::new("out"));
        let t = temp_path_for(Path::new("snap.png"), "png").unwrap();
        assert!(t.to_string_lossy().ends_with(".png"));
        assert!(temp_path_for(Path::new("/"), "tmp").is_err());
    }
}
