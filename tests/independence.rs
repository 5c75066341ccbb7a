//! The numeric proof is an independent implementation of the model: it
//! computes C(t), the error sources and the integrals from numbers, and
//! never from the symbolic engine's `Expr` or `Signal` (whose derivation it
//! exists to check). This reads the proof's own source, so a shortcut
//! through the symbolic side fails `cargo test`, not a review.

use std::path::{Path, PathBuf};

/// The folders of the numeric proof: every file in them is read, so a new
/// proof file is under the rule without being listed (a list went stale:
/// it named 11 of some 30 files, and a file that no longer existed).
const PROOF_FOLDERS: [&str; 2] = ["src/numeric/proof", "src/numeric/simulate"];

/// Proof files outside those folders, each of which must exist.
const PROOF_FILES: [&str; 2] = [
    "src/numeric/simulate.rs",
    "src/numeric/noise/propagation.rs",
];

/// What the proof may not name: the symbolic types and their modules.
const SYMBOLIC: [&str; 4] = ["Expr", "Signal", "expr::", "signal::"];

/// Where `text` (a proof file) names the symbolic engine: its code before
/// the unit tests (`#[cfg(test)]`, which may compare with the symbolic
/// side), comments left out (a doc may say what the file does not use).
fn symbolic_uses(text: &str) -> Vec<String> {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let line = line.split("//").next().unwrap_or("");
        for word in SYMBOLIC {
            let hit = line.match_indices(word).any(|(i, _)| {
                let before = line[..i].chars().next_back();
                let after = line[i + word.len()..].chars().next();
                let ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
                !ident(before) && (word.ends_with("::") || !ident(after))
            });
            if hit {
                out.push(format!("line {}: `{word}` in `{}`", n + 1, line.trim()));
            }
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every file of the proof: the folders' files and the listed ones.
fn proof_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths = Vec::new();
    for folder in PROOF_FOLDERS {
        rust_files(&root.join(folder), &mut paths);
    }
    for file in PROOF_FILES {
        let path = root.join(file);
        assert!(
            path.is_file(),
            "{file}: listed as a proof file, but not there"
        );
        paths.push(path);
    }
    paths.sort();
    paths
}

#[test]
fn the_numeric_proof_uses_no_expr_or_signal() {
    let paths = proof_files();
    // The folders hold most of the proof: a count this low means they moved.
    assert!(paths.len() >= 25, "only {} proof files found", paths.len());
    let mut bad = Vec::new();
    for path in paths {
        let text = std::fs::read_to_string(&path).unwrap();
        for hit in symbolic_uses(&text) {
            bad.push(format!("{}: {hit}", path.display()));
        }
    }
    assert!(
        bad.is_empty(),
        "the numeric proof names the symbolic engine:\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_independence_check_rejects_a_symbolic_shortcut() {
    let planted = "use crate::algebra::expr::Expr;\n\
        fn f(s: &Signal) {}\n\
        let x = crate::model::signal::Signal::default();\n";
    let hits = symbolic_uses(planted);
    assert_eq!(hits.len(), 5, "{hits:#?}");
    assert!(hits[0].starts_with("line 1: `Expr`"), "{hits:#?}");
    // What it must let through: docs that say what is not used, names that
    // merely contain the words, and the unit tests' comparisons.
    let allowed = "//! no `Expr`, no `Signal`\n\
        let expression = SignalPath::new(); // Expr here is a comment\n\
        #[cfg(test)]\nmod tests { use crate::model::signal::Signal; }\n";
    assert_eq!(symbolic_uses(allowed), Vec::<String>::new());
}
