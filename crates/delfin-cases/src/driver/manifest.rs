//! What a run writes into its directory, as a list of name patterns (the manifest): the
//! driver's own files, one index and frame sequence per particle set, and the case's own
//! ([`Case::files`]). In a pattern `{n}` stands for a number of one or more digits, and a
//! name may sit one folder down (`frames/vorticity_{n}.png`). The manifest is recorded in
//! `run.json` (`files`), so that a fresh run into the directory removes exactly what the
//! previous run wrote — whatever its case — and nothing else; the temporary files
//! `.<name>.<pid>.<n>.tmp` that a killed atomic write of any of them leaves go too.

use crate::case::error::CaseError;
use crate::case::Case;
use std::path::Path;

/// The files the driver writes for every case (the case's series comes on top).
const DRIVER_FILES: [&str; 9] = [
    "case.toml",
    "run.json",
    "bodies.csv",
    "fluid.csv",
    "shift.csv",
    "checkpoint.bin",
    ".delfin-write-test",
    "fluid.pvd",
    "fluid_{n}.vtu",
];

/// The manifest of a run of `case` whose monitor writes `series` and whose bodies are
/// `bodies`.
pub(super) fn of_run(case: &dyn Case, series: &str, bodies: &[String]) -> Vec<String> {
    let mut files: Vec<String> = DRIVER_FILES.iter().map(|f| f.to_string()).collect();
    files.push(series.to_string());
    for b in bodies {
        files.push(format!("{b}.pvd"));
        files.push(format!("{b}_{{n}}.vtu"));
    }
    files.extend(case.files().iter().map(|f| f.to_string()));
    files
}

/// Whether `pattern` is one a manifest may hold: a plain name, or a folder and a name, of
/// letters, digits and `._-=+~` (the characters of a sweep's run names) with at most one `{n}`, and neither part `.` or `..` (a forged
/// `run.json` cannot make a run remove anything outside its directory).
pub(super) fn valid(pattern: &str) -> bool {
    let parts: Vec<&str> = pattern.split('/').collect();
    parts.len() <= 2
        && pattern.matches("{n}").count() <= 1
        && parts.iter().all(|p| {
            !p.is_empty()
                && *p != "."
                && *p != ".."
                && p.replace("{n}", "")
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "._-=+~".contains(c))
        })
        && (parts.len() == 1 || !parts[0].contains("{n}"))
}

/// Whether the file `name` matches `pattern` (a pattern of one part; `{n}`: one or more
/// digits).
pub(super) fn matches(pattern: &str, name: &str) -> bool {
    match pattern.split_once("{n}") {
        None => pattern == name,
        Some((head, tail)) => name
            .strip_prefix(head)
            .and_then(|r| r.strip_suffix(tail))
            .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit())),
    }
}

/// `.<name>.<pid>.<n>.tmp` of a file `name` matching `pattern`: what a killed atomic write
/// leaves.
pub(super) fn stale_temporary(pattern: &str, name: &str) -> bool {
    let Some(rest) = name.strip_prefix('.').and_then(|r| r.strip_suffix(".tmp")) else {
        return false;
    };
    let mut parts = rest.rsplitn(3, '.');
    let (Some(n), Some(pid), Some(file)) = (parts.next(), parts.next(), parts.next()) else {
        return false;
    };
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    digits(n) && digits(pid) && matches(pattern, file)
}

/// The manifest the previous run in `out` recorded in its `run.json` (its `files`, and the
/// index and frames of each of its `bodies`); none when there is no readable record.
/// Patterns that are not [`valid`] are left out.
pub(super) fn previous(out: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(out.join("run.json")) else {
        return Vec::new();
    };
    let Ok(record) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Vec::new();
    };
    let strings = |key: &str| -> Vec<String> {
        record[key]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|v| v.as_str())
                    .map(String::from)
                    .collect()
            })
            .unwrap_or_default()
    };
    let mut files = strings("files");
    for b in strings("bodies") {
        files.push(format!("{b}.pvd"));
        files.push(format!("{b}_{{n}}.vtu"));
    }
    files.retain(|f| valid(f));
    files
}

/// Removes from `out` the stale temporary files of every pattern of `patterns` and, with
/// `files`, the files matching them too.
pub(super) fn remove(out: &Path, patterns: &[String], files: bool) -> Result<(), CaseError> {
    let mut folders: Vec<(&str, Vec<&str>)> = Vec::new();
    for p in patterns.iter().filter(|p| valid(p)) {
        let (folder, name) = p.split_once('/').unwrap_or(("", p.as_str()));
        match folders.iter_mut().find(|(f, _)| *f == folder) {
            Some((_, names)) => names.push(name),
            None => folders.push((folder, vec![name])),
        }
    }
    for (folder, names) in folders {
        let dir = out.join(folder);
        if !dir.is_dir() {
            continue;
        }
        let entries = std::fs::read_dir(&dir).map_err(CaseError::io(&dir))?;
        for entry in entries.flatten() {
            let name = entry.file_name();
            let name = name.to_string_lossy();
            let is_file = entry.file_type().map(|t| t.is_file()).unwrap_or(false);
            let doomed = names
                .iter()
                .any(|p| (files && matches(p, &name)) || stale_temporary(p, &name));
            if is_file && doomed {
                std::fs::remove_file(entry.path()).map_err(CaseError::io(entry.path()))?;
            }
        }
    }
    Ok(())
}

/// Removes from `out` the files matching `pattern` (a pattern with `{n}`) numbered `from` or
/// more: the tail of a run past what a resume keeps.
pub(super) fn remove_numbered(out: &Path, pattern: &str, from: u64) -> Result<(), CaseError> {
    let (folder, name) = pattern.split_once('/').unwrap_or(("", pattern));
    let Some((head, tail)) = name.split_once("{n}") else {
        return Ok(());
    };
    if !valid(pattern) {
        return Ok(());
    }
    let dir = out.join(folder);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Ok(());
    };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let file = file.to_string_lossy();
        let number = file
            .strip_prefix(head)
            .and_then(|r| r.strip_suffix(tail))
            .filter(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        // a number too long for 64 bits is past any end
        if let (true, Some(n)) = (is_file, number) {
            if n.parse::<u64>().map_or(true, |n| n >= from) {
                std::fs::remove_file(entry.path()).map_err(CaseError::io(entry.path()))?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_match_only_what_a_run_writes() {
        assert!(matches("fluid_{n}.vtu", "fluid_00012.vtu"));
        assert!(matches("lid.pvd", "lid.pvd"));
        for name in [
            "fluid_mine.vtu",
            "fluid_.vtu",
            "fluid_12.vtu.bak",
            "xfluid_1.vtu",
        ] {
            assert!(!matches("fluid_{n}.vtu", name), "{name}");
        }
        assert!(stale_temporary(
            "fluid_{n}.vtu",
            ".fluid_00001.vtu.4242.7.tmp"
        ));
        assert!(stale_temporary("run.json", ".run.json.1.0.tmp"));
        assert!(!stale_temporary("run.json", ".notes.txt.1.0.tmp"));
        assert!(!stale_temporary("run.json", ".run.json.x.0.tmp"));
        assert!(!stale_temporary("run.json", "run.json.1.0.tmp"));
    }

    #[test]
    fn a_manifest_cannot_reach_outside_its_directory() {
        for ok in [
            "summary.json",
            "frames/vorticity_{n}.png",
            "fluid_{n}.vtu",
            "re=100",
            "re=1e+3_s=a~b",
        ] {
            assert!(valid(ok), "{ok}");
        }
        for bad in [
            "",
            "..",
            "../x",
            "/etc/passwd",
            "a/b/c",
            "frames/",
            "a\\b",
            "x/..",
            "{n}/x",
            "a{n}b{n}",
            "a b",
        ] {
            assert!(!valid(bad), "{bad}");
        }
    }
}
