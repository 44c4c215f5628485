//! Study directories: the `--out` of a command that runs many cases (`delfin sweep`,
//! `delfin validate`, `delfin compare`), each case in a run directory of its own below it (a
//! member). A study directory keeps the rules of a run directory (README.md, "Run
//! directories"): it is locked while the study runs; a new study replaces the previous one,
//! its own files and its members' run files alike; and it never mixes with a run — a study is
//! refused in a directory that holds a run, and a run in one that holds a study. What a study
//! writes is recorded in `study.json` (its command, files, members and status) before it is
//! written, so that the next study clears whatever a killed one left.

use super::lock::RunLock;
use super::manifest;
use crate::case::error::CaseError;
use serde_json::{json, Value};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The record of a study directory.
pub const STUDY_FILE: &str = "study.json";

/// The files every study directory holds (the record, and the write probe of
/// [`super::prepare_output`]).
const OWN: [&str; 2] = [STUDY_FILE, ".delfin-write-test"];

/// A study directory, locked for as long as the value lives.
#[derive(Debug)]
pub struct StudyDir {
    out: PathBuf,
    command: String,
    files: Vec<String>,
    members: Vec<String>,
    _lock: RunLock,
}

fn refused(message: String) -> CaseError {
    CaseError::Refused(message)
}

/// The study recorded in `dir`'s `study.json`, as its command names it (`sweep cavity`);
/// `None` where there is none.
pub fn holder(dir: &Path) -> Option<String> {
    let path = dir.join(STUDY_FILE);
    if !path.exists() {
        return None;
    }
    let record = read(&path);
    Some(
        record["command"]
            .as_str()
            .map_or_else(|| "a study".to_string(), |c| format!("`{c}`")),
    )
}

/// Refuses a run into `dir` where a study is recorded.
pub(super) fn refuse_run_in_study(dir: &Path) -> Result<(), CaseError> {
    match holder(dir) {
        None => Ok(()),
        Some(study) => Err(refused(format!(
            "{} holds the study {study} (its {STUDY_FILE}): a run does not share a directory with a study; choose another --out",
            dir.display()
        ))),
    }
}

/// Refuses a study into `dir` where a run is recorded (its `run.json`).
fn refuse_study_in_run(dir: &Path) -> Result<(), CaseError> {
    if dir.join("run.json").exists() {
        return Err(refused(format!(
            "{} holds a run (its run.json): a study does not share a directory with a run; choose another --out",
            dir.display()
        )));
    }
    Ok(())
}

fn read(path: &Path) -> Value {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(Value::Null)
}

fn strings(record: &Value, key: &str) -> Vec<String> {
    record[key]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(Value::as_str)
                .map(String::from)
                .collect()
        })
        .unwrap_or_default()
}

/// A member's name: one or two folder names (`re=100`, `nx30/U=0.500000`) that a manifest may
/// hold, without a number pattern.
fn valid_member(name: &str) -> bool {
    manifest::valid(name) && !name.contains("{n}")
}

impl StudyDir {
    /// Takes `out` for the study `command` (`sweep cavity`): creates it and checks that it can
    /// be written, locks it (a busy one is refused), refuses one that holds a run, removes
    /// what the previous study recorded (its files, and its members' run files with their
    /// folders where nothing else is left in them; a member that is busy refuses the study
    /// before anything is removed) and records this study.
    pub fn open(out: &Path, command: &str) -> Result<StudyDir, CaseError> {
        // checked before the lock is taken (a refusal changes no file) and again under it
        refuse_study_in_run(out)?;
        super::prepare_output(out)?;
        let lock = RunLock::acquire(out)?;
        refuse_study_in_run(out)?;
        clear_previous(out)?;
        let mut dir = StudyDir {
            out: out.to_path_buf(),
            command: command.to_string(),
            files: OWN.iter().map(|s| s.to_string()).collect(),
            members: Vec::new(),
            _lock: lock,
        };
        dir.save("running")?;
        Ok(dir)
    }

    /// The study directory.
    pub fn path(&self) -> &Path {
        &self.out
    }

    /// Records the study's file `name` (a name in the directory) before it is written, and
    /// returns its path.
    pub fn file(&mut self, name: &str) -> Result<PathBuf, CaseError> {
        if !self.files.iter().any(|f| f == name) {
            self.files.push(name.to_string());
            self.save("running")?;
        }
        Ok(self.out.join(name))
    }

    /// Records the files that appeared in the directory since `before` (a listing of
    /// [`Self::listing`]), for files drawn by code that names them itself (a case's figures).
    pub fn record_new(&mut self, before: &BTreeSet<String>) -> Result<(), CaseError> {
        let fresh: Vec<String> = self
            .listing()
            .into_iter()
            .filter(|n| !before.contains(n) && !self.files.contains(n))
            .filter(|n| manifest::valid(n))
            .collect();
        if !fresh.is_empty() {
            self.files.extend(fresh);
            self.save("running")?;
        }
        Ok(())
    }

    /// The names of the regular files in the directory now.
    pub fn listing(&self) -> BTreeSet<String> {
        std::fs::read_dir(&self.out)
            .map(|entries| {
                entries
                    .flatten()
                    .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Records the member directory `name` (one or two folder names of letters, digits and
    /// `._-=+~`) before anything is written there, creates it, and returns its path.
    pub fn member(&mut self, name: &str) -> Result<PathBuf, CaseError> {
        if !valid_member(name) {
            return Err(refused(format!(
                "the study's run directory `{}` is not a plain name (allowed: letters, digits and ._-=+~)",
                crate::case::file::shorten(name)
            )));
        }
        if !self.members.iter().any(|m| m == name) {
            self.members.push(name.to_string());
            self.save("running")?;
        }
        let dir = self.out.join(name);
        super::prepare_output(&dir)?;
        Ok(dir)
    }

    /// Records the study as ended with `status` (`completed`, `failed`).
    pub fn finish(mut self, status: &str) -> Result<(), CaseError> {
        self.save(status)
    }

    fn save(&mut self, status: &str) -> Result<(), CaseError> {
        let record = json!({
            "program": "delfin",
            "version": env!("CARGO_PKG_VERSION"),
            "command": self.command,
            "status": status,
            "files": self.files,
            "members": self.members,
        });
        let path = self.out.join(STUDY_FILE);
        let text = serde_json::to_string_pretty(&record).expect("json");
        delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
    }
}

/// Removes what the study recorded in `out` wrote: its members' run files (each member
/// locked while it is cleared: a busy one refuses before anything goes), the members' folders
/// where nothing else is left in them, and the study's files.
fn clear_previous(out: &Path) -> Result<(), CaseError> {
    let path = out.join(STUDY_FILE);
    if !path.exists() {
        return Ok(());
    }
    let record = read(&path);
    let members: Vec<String> = strings(&record, "members")
        .into_iter()
        .filter(|m| valid_member(m))
        .collect();
    let mut locks = Vec::new();
    for m in &members {
        let dir = out.join(m);
        if dir.is_dir() && !dir.is_symlink() {
            locks.push((dir.clone(), RunLock::acquire(&dir)?));
        }
    }
    for (dir, lock) in locks {
        let mut files = manifest::previous(&dir);
        files.push("stderr.txt".to_string());
        manifest::remove(&dir, &files, true)?;
        // the member's lock goes with it (held here, so that nobody else holds it)
        let lock_path = lock.path().to_path_buf();
        let _ = std::fs::remove_file(&lock_path);
        drop(lock);
        remove_if_empty(&dir);
        if let Some(parent) = dir.parent().filter(|p| *p != out) {
            remove_if_empty(parent);
        }
    }
    let mut files = strings(&record, "files");
    files.extend(OWN.iter().map(|s| s.to_string()));
    files.retain(|f| manifest::valid(f));
    manifest::remove(out, &files, true)
}

fn remove_if_empty(dir: &Path) {
    let _ = std::fs::remove_dir(dir);
}
