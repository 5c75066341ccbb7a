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

/// The symbolic side's modules, which the proof may not reach by any name:
/// a name check alone let `ClosedForms::new(&derive(v))` through (hostile
/// try of issue 17), the whole symbolic engine under two other names.
const SYMBOLIC_MODULES: [&str; 23] = [
    "algebra::cyclotomic",
    "algebra::expr",
    "algebra::limits",
    "algebra::ops",
    "algebra::parse",
    "algebra::parse_trig",
    "algebra::pi_field",
    "algebra::series",
    "algebra::trig",
    "model::derivation",
    "model::gyro",
    "model::noise::derivation",
    "model::schedule::derivation",
    "model::schedule::exact",
    "model::schedule::gyro",
    "model::schedule::shapes",
    "model::signal",
    "model::transforms",
    "numeric::evaluation",
    "numeric::forms",
    "numeric::gyro_evaluation",
    "numeric::navigation",
    "paper",
];

/// `model::frames` holds eq. (17) symbolically beside the model's settings,
/// and `model::gyro` the gyro channel beside the mount: the proof may take
/// the settings, not the matrices of signals.
const SETTINGS: [&str; 6] = [
    "model::frames::AngleTreatment",
    "model::frames::Convention",
    "model::frames::Model",
    "model::frames::Periods",
    "model::frames::Variant",
    "model::gyro::Mount",
];

/// The one proof file that is the comparison itself: it evaluates the
/// symbolic forms to hold the proof's numbers against them.
const COMPARISONS: [&str; 1] = ["crosscheck.rs"];

/// Every `crate::` path in `code` (comments left out), with `use` groups
/// `crate::a::{b, c::d}` expanded to `a::b` and `a::c::d`.
fn crate_paths(code: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let lines: Vec<&str> = code
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect();
    let text = lines.join("\n");
    for (at, _) in text.match_indices("crate::") {
        let line = text[..at].matches('\n').count() + 1;
        let rest = &text[at + "crate::".len()..];
        let end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .unwrap_or(rest.len());
        let head = rest[..end].trim_end_matches(':').to_string();
        if rest[end..].starts_with('{') && rest[..end].ends_with("::") {
            let close = rest[end..].find('}').map_or(rest.len(), |c| end + c);
            for item in rest[end + 1..close].split(',') {
                let item = item.trim().split(" as ").next().unwrap_or("").trim();
                if !item.is_empty() {
                    out.push((line, format!("{head}::{item}")));
                }
            }
        } else {
            out.push((line, head));
        }
    }
    out
}

/// Where a proof file's code reaches the symbolic side by a path.
fn symbolic_paths(text: &str) -> Vec<String> {
    let code = text.split("#[cfg(test)]").next().unwrap_or("");
    let mut out = Vec::new();
    for (line, path) in crate_paths(code) {
        let inside = |module: &str| path == module || path.starts_with(&format!("{module}::"));
        let symbolic = (SYMBOLIC_MODULES.iter().any(|m| inside(m)) || inside("model::frames"))
            && !SETTINGS.contains(&path.as_str());
        if symbolic {
            out.push(format!("line {line}: `crate::{path}`"));
        }
    }
    out
}

#[test]
fn the_numeric_proof_reaches_no_symbolic_module() {
    let mut bad = Vec::new();
    for path in proof_files() {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if COMPARISONS.contains(&name.as_str()) {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for hit in symbolic_paths(&text) {
            bad.push(format!("{}: {hit}", path.display()));
        }
    }
    assert!(
        bad.is_empty(),
        "the numeric proof reaches the symbolic side:\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_path_check_rejects_the_symbolic_engine_under_other_names() {
    // The hostile try's shortcut, in the two spellings a file can use.
    let planted = "use crate::model::derivation::derive;\n\
        use crate::numeric::forms::{evaluate::ClosedForms, maximum};\n\
        use crate::model::frames::{Model, resolved_acceleration_error};\n\
        fn f() { crate::numeric::evaluation::evaluate(); }\n\
        use crate::model::gyro::{Mount, derive_gyro};\n";
    let hits = symbolic_paths(planted);
    assert_eq!(
        hits,
        [
            "line 1: `crate::model::derivation::derive`",
            "line 2: `crate::numeric::forms::evaluate::ClosedForms`",
            "line 2: `crate::numeric::forms::maximum`",
            "line 3: `crate::model::frames::resolved_acceleration_error`",
            "line 4: `crate::numeric::evaluation::evaluate`",
            "line 5: `crate::model::gyro::derive_gyro`",
        ],
    );
    // What it must let through: the model's settings, the proof's own
    // modules, the declarations, and the unit tests' comparisons.
    let allowed = "use crate::model::frames::{AngleTreatment, Model};\n\
        use crate::numeric::proof::orientation::rotation_about;\n\
        use crate::model::sources::Source; // crate::numeric::forms in a comment\n\
        #[cfg(test)]\nmod tests { use crate::model::derivation::derive; }\n";
    assert_eq!(symbolic_paths(allowed), Vec::<String>::new());
}
