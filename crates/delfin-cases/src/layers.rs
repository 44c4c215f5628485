//! The layering rule of ARCHITECTURE.md ("Cases"), checked on the source: a module imports
//! only from its own layer or the layers below it, and a case family imports no other
//! family. Layers, bottom up: `case`, `numerics`, `driver`, `cases`, `studies`, `registry`.

use std::path::{Path, PathBuf};

const LAYERS: [&str; 6] = ["case", "numerics", "driver", "cases", "studies", "registry"];

/// The layer of a top-level module name (the crate root's re-exports are the case layer's
/// contract and the case families).
fn layer(module: &str) -> Option<usize> {
    match module {
        "Case" | "Monitor" | "Setup" | "Study" | "CaseError" | "ParameterError" | "number" => {
            Some(0)
        }
        "walls" | "swimmer" | "taylor_green" => Some(3),
        m => LAYERS.iter().position(|l| *l == m),
    }
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src readable") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every `crate::a::b` path in the code of `text` (comments left out), as (a, b).
fn crate_paths(text: &str) -> Vec<(String, String)> {
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut paths = Vec::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(k) = rest.find("crate::") {
            let after = &rest[k + 7..];
            let first = ident(after);
            let second = after[first.len()..]
                .strip_prefix("::")
                .map(ident)
                .unwrap_or_default();
            paths.push((first, second));
            rest = after;
        }
    }
    paths
}

#[test]
fn layers_go_one_way() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&root, &mut files);
    let mut wrong = Vec::new();
    for file in &files {
        let rel = file.strip_prefix(&root).expect("under src");
        let parts: Vec<String> = rel
            .components()
            .map(|c| {
                c.as_os_str()
                    .to_string_lossy()
                    .trim_end_matches(".rs")
                    .to_string()
            })
            .collect();
        let Some(own) = layer(&parts[0]) else {
            continue; // lib.rs and this file
        };
        let family = (parts[0] == "cases")
            .then(|| parts.get(1).cloned())
            .flatten();
        let text = std::fs::read_to_string(file).expect("readable");
        for (first, second) in crate_paths(&text) {
            let Some(theirs) = layer(&first) else {
                wrong.push(format!("{}: crate::{first} is no layer", rel.display()));
                continue;
            };
            if theirs > own {
                wrong.push(format!(
                    "{}: imports crate::{first} ({} above {})",
                    rel.display(),
                    LAYERS[theirs],
                    LAYERS[own]
                ));
            }
            if let (Some(f), "cases") = (&family, first.as_str()) {
                if !second.is_empty() && second != *f {
                    wrong.push(format!(
                        "{}: the {f} family imports crate::cases::{second}",
                        rel.display()
                    ));
                }
            }
        }
    }
    assert!(files.len() > 40, "found only {} sources", files.len());
    assert!(
        wrong.is_empty(),
        "imports against the layers:\n{}",
        wrong.join("\n")
    );
}
