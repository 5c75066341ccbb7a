//! The numeric proof is an independent implementation of the model: it
//! computes C(t), the error sources and the integrals from numbers, and
//! never from the symbolic engine's `Expr` or `Signal` (whose derivation it
//! exists to check). This reads the proof's own source, so a shortcut
//! through the symbolic side fails `cargo test`, not a review.

use std::path::{Path, PathBuf};

/// The files of the numeric proof, by name: found wherever they sit under
/// `src/numeric/` (so moving them into a sub-folder keeps the rule).
const PROOF_FILES: [&str; 18] = [
    "strapdown.rs",
    "orientation.rs",
    "gyro_rate.rs",
    "rate_plan.rs",
    "gyro_quadrature.rs",
    "segment_walk.rs",
    "cycle_sum.rs",
    "collocation.rs",
    "navigation_model.rs",
    "navigation_ode.rs",
    "navigation_strapdown.rs",
    "schedule_orientation.rs",
    "quadrature.rs",
    "schedule_quadrature.rs",
    "integrand.rs",
    "simulate.rs",
    "schedule_simulate.rs",
    "propagation.rs",
];

/// What the proof may not name: the symbolic types and their modules.
const SYMBOLIC: [&str; 4] = ["Expr", "Signal", "expr::", "signal::"];

fn files_named(dir: &Path, name: &str, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files_named(&path, name, out);
        } else if path.file_name().is_some_and(|n| n == name) {
            out.push(path);
        }
    }
}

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

#[test]
fn the_numeric_proof_uses_no_expr_or_signal() {
    let numeric = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/numeric");
    let mut found = 0;
    let mut bad = Vec::new();
    for name in PROOF_FILES {
        let mut paths = Vec::new();
        files_named(&numeric, name, &mut paths);
        assert!(paths.len() <= 1, "{name}: several files {paths:?}");
        for path in paths {
            found += 1;
            let text = std::fs::read_to_string(&path).unwrap();
            for hit in symbolic_uses(&text) {
                bad.push(format!("{}: {hit}", path.display()));
            }
        }
    }
    // The list must not go stale: most of the proof is there to be read.
    assert!(found >= 6, "only {found} of the proof files found");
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
