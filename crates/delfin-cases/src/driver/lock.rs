//! The run-directory lock: `.delfin.lock`, held with an OS advisory lock (`flock` on Unix,
//! `LockFileEx` on Windows) for as long as a run or resume writes into the directory, and
//! naming the process that holds it. The operating system releases the lock when the process
//! ends however it ends, so the file a killed run leaves behind is recognisably stale (it is
//! not locked) and the next run simply takes it over. The file itself is never removed from
//! a run directory: removing a lock file while another process opens it would let two
//! processes hold locks on two different files. A lock file that is a symbolic link, or
//! anything but a plain file, is refused before it is opened (it would write the holder's name
//! into whatever the link names), and the file opened must be the one looked at.

use crate::case::error::CaseError;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// Name of the lock file in a run directory.
pub const LOCK_FILE: &str = ".delfin.lock";

/// A held run-directory lock; dropping it releases the lock.
#[derive(Debug)]
pub struct RunLock {
    file: File,
    path: PathBuf,
}

impl RunLock {
    /// Takes the lock on the existing directory `dir`, or fails with [`CaseError::Busy`] when
    /// another process holds it (naming that process), or with [`CaseError::Output`] when the
    /// lock file cannot be created.
    pub fn acquire(dir: &Path) -> Result<RunLock, CaseError> {
        let path = dir.join(LOCK_FILE);
        let output = |source| CaseError::Output {
            path: dir.to_path_buf(),
            source,
        };
        let not_a_lock = |what: &str| {
            CaseError::Refused(format!(
                "{} is {what}, not a lock file of delfin's: remove it, or choose another --out",
                path.display()
            ))
        };
        let before = match std::fs::symlink_metadata(&path) {
            Ok(m) if m.file_type().is_symlink() => return Err(not_a_lock("a symbolic link")),
            Ok(m) if !m.is_file() => return Err(not_a_lock("not a plain file")),
            Ok(m) => Some(m),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(output(e)),
        };
        let mut file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(output)?;
        // the file opened is the one looked at (not a link put in its place meanwhile)
        let opened = file.metadata().map_err(output)?;
        let now = std::fs::symlink_metadata(&path).map_err(output)?;
        if !same_file(&opened, &now) || before.is_some_and(|b| !same_file(&b, &now)) {
            return Err(not_a_lock("replaced while it was opened"));
        }
        match fs4::FileExt::try_lock(&file) {
            Ok(()) => {}
            Err(fs4::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.lines().next().unwrap_or("").trim().to_string();
                return Err(CaseError::Busy {
                    dir: dir.to_path_buf(),
                    holder: if holder.is_empty() {
                        "another process".into()
                    } else {
                        holder
                    },
                });
            }
            Err(fs4::TryLockError::Error(e)) => return Err(output(e)),
        }
        let me = format!("delfin (pid {})\n", std::process::id());
        file.set_len(0)
            .and_then(|_| file.seek(SeekFrom::Start(0)))
            .and_then(|_| file.write_all(me.as_bytes()))
            .and_then(|_| file.flush())
            .map_err(output)?;
        Ok(RunLock { file, path })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// Whether two metadata describe the same file (Unix: device and inode; elsewhere: both plain
/// files).
fn same_file(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        a.dev() == b.dev() && a.ino() == b.ino() && b.file_type().is_file()
    }
    #[cfg(not(unix))]
    {
        a.is_file() && b.is_file() && !b.file_type().is_symlink()
    }
}

impl Drop for RunLock {
    fn drop(&mut self) {
        let _ = fs4::FileExt::unlock(&self.file);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_refuses_a_second_and_a_released_one_is_taken_over() {
        let dir = tempfile::tempdir().unwrap();
        let first = RunLock::acquire(dir.path()).unwrap();
        match RunLock::acquire(dir.path()) {
            Err(CaseError::Busy { holder, .. }) => {
                assert!(holder.contains(&std::process::id().to_string()), "{holder}")
            }
            other => panic!("expected busy, got {other:?}"),
        }
        drop(first);
        // a stale lock file (nobody holds the lock) is taken over
        std::fs::write(dir.path().join(LOCK_FILE), "delfin (pid 999999999)\n").unwrap();
        let again = RunLock::acquire(dir.path()).unwrap();
        assert!(again.path().is_file());
    }
}
