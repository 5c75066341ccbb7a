//! The module tree is the architecture: each layer of `src/` imports only
//! from the layers below it, and no source file outgrows one concern.
//! These tests read the source itself, so a back-edge or a sprawling file
//! fails `cargo test`, not a review.

use std::path::{Path, PathBuf};

/// The layers, lowest first.
const LAYERS: [&str; 5] = ["algebra", "model", "numeric", "paper", "output"];

/// Lines a source file may have. Files are split by concern, not by this
/// cap (STYLE.md, habit 10); it only catches a file that has grown into
/// several jobs without anyone deciding so.
const MAX_LINES: usize = 600;

fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
    out
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// The layer a file of `src/` belongs to: its top folder's rank.
fn layer_of(path: &Path) -> Option<usize> {
    let top = path.strip_prefix(src()).ok()?.components().next()?;
    LAYERS.iter().position(|l| top.as_os_str() == *l)
}

/// Every `crate::…` path in `text`, with the line it is on, comments included
/// (a doc link to a higher layer is a dependency of the docs, and as wrong).
fn crate_paths(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            let after = &rest[i + "crate::".len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '{')
                .collect();
            out.push((n + 1, name));
            rest = after;
        }
    }
    out
}

/// The back-edges and unlayered imports of the files under `root`.
fn violations(files: &[(PathBuf, String)]) -> Vec<String> {
    let mut bad = Vec::new();
    for (path, text) in files {
        let Some(own) = layer_of(path) else { continue };
        for (line, name) in crate_paths(text) {
            let shown = format!("{}:{line}", path.display());
            match LAYERS.iter().position(|l| *l == name) {
                Some(used) if used > own => bad.push(format!(
                    "{shown}: layer `{}` imports the higher layer `{name}`",
                    LAYERS[own]
                )),
                Some(_) => {}
                // `crate::Expr` or `crate::{…}` goes through lib.rs's
                // re-exports and hides which layer it reaches.
                None => bad.push(format!(
                    "{shown}: `crate::{name}` does not name a layer; write the layer's path"
                )),
            }
        }
    }
    bad
}

fn read_all() -> Vec<(PathBuf, String)> {
    sources(&src())
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p, text)
        })
        .collect()
}

#[test]
fn no_layer_imports_a_higher_one() {
    let bad = violations(&read_all());
    assert!(bad.is_empty(), "layering broken:\n{}", bad.join("\n"));
}

#[test]
fn the_layer_check_rejects_a_back_edge() {
    let file = |layer: &str, text: &str| (src().join(layer).join("x.rs"), text.to_string());
    let files = [
        file("algebra", "use crate::model::signal::Signal;"),
        file(
            "numeric",
            "/// See [`x`](crate::output::reports::tex::escape).",
        ),
        file("model", "use crate::Expr;"),
        file(
            "output",
            "use crate::algebra::expr::Expr; use crate::paper::claims;",
        ),
    ];
    let bad = violations(&files);
    assert_eq!(bad.len(), 3, "{bad:#?}");
    assert!(bad[0].contains("layer `algebra` imports the higher layer `model`"));
    assert!(bad[1].contains("layer `numeric` imports the higher layer `output`"));
    assert!(bad[2].contains("`crate::Expr` does not name a layer"));
}

#[test]
fn no_source_file_exceeds_the_line_cap() {
    let long: Vec<String> = read_all()
        .iter()
        .map(|(p, t)| (p, t.lines().count()))
        .filter(|(_, n)| *n > MAX_LINES)
        .map(|(p, n)| format!("{}: {n} lines", p.display()))
        .collect();
    assert!(
        long.is_empty(),
        "files over {MAX_LINES} lines (split them by concern):\n{}",
        long.join("\n")
    );
}

#[test]
fn the_cli_uses_only_the_public_api() {
    // main.rs and src/cli/ are a separate crate: they reach the library
    // through `rotmod::`, never through its private modules.
    for (path, text) in read_all() {
        if layer_of(&path).is_none() && !path.ends_with("lib.rs") {
            assert!(
                !text.contains("rotmod::algebra") && !text.contains("rotmod::model::"),
                "{} reaches into a private module",
                path.display()
            );
        }
    }
}
