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

/// `text` with its comments blanked (line comments and block comments,
/// nested), the line breaks kept so that line numbers stay.
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    let (mut depth, mut line_comment, mut in_string) = (0usize, false, false);
    while let Some(c) = chars.next() {
        if c == '\n' {
            line_comment = false;
            out.push(c);
            continue;
        }
        if line_comment {
            continue;
        }
        if depth > 0 {
            if c == '*' && chars.peek() == Some(&'/') {
                chars.next();
                depth -= 1;
            } else if c == '/' && chars.peek() == Some(&'*') {
                chars.next();
                depth += 1;
            }
            continue;
        }
        if in_string {
            if c == '\\' {
                out.push(c);
                if let Some(n) = chars.next() {
                    out.push(n);
                }
                continue;
            }
            in_string = c != '"';
            out.push(c);
            continue;
        }
        match (c, chars.peek()) {
            ('/', Some('/')) => line_comment = true,
            ('/', Some('*')) => {
                chars.next();
                depth += 1;
            }
            ('"', _) => {
                in_string = true;
                out.push(c);
            }
            _ => out.push(c),
        }
    }
    out
}

/// A proof file's code before its unit tests: comments blanked first (a doc
/// line that says `#[cfg(test)]` turned the whole file's check off: hostile
/// try of issue 17), then cut at the first line that is `#[cfg(test)]`.
fn code_before_tests(text: &str) -> String {
    let code = without_comments(text);
    let mut kept = Vec::new();
    for line in code.lines() {
        if line.trim() == "#[cfg(test)]" {
            break;
        }
        kept.push(line);
    }
    kept.join("\n")
}

/// Where `text` (a proof file) names the symbolic engine: its code before
/// the unit tests (`#[cfg(test)]`, which may compare with the symbolic
/// side), comments left out (a doc may say what the file does not use).
fn symbolic_uses(text: &str) -> Vec<String> {
    let code = code_before_tests(text);
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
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

/// The paths of a use tree `rest` (what follows `prefix::`), nested groups
/// `{a, b::{c, d}}` expanded; the length of `rest` it spans.
fn use_tree(prefix: &str, rest: &str, out: &mut Vec<String>) -> usize {
    let ident = |c: char| c.is_alphanumeric() || c == '_' || c == ':';
    let rest_trim = rest.trim_start();
    let skipped = rest.len() - rest_trim.len();
    if let Some(inner) = rest_trim.strip_prefix('{') {
        let mut at = 0;
        loop {
            let item = &inner[at..];
            let item_trim = item.trim_start();
            at += item.len() - item_trim.len();
            if item_trim.starts_with('}') || item_trim.is_empty() {
                return skipped + 1 + at + 1;
            }
            at += use_tree(prefix, &inner[at..], out);
            let after = inner[at..].trim_start();
            at = inner.len() - after.len();
            if let Some(a) = after.strip_prefix(',') {
                at = inner.len() - a.len();
            }
        }
    }
    let end = rest_trim
        .find(|c: char| !ident(c))
        .unwrap_or(rest_trim.len());
    let head = &rest_trim[..end];
    let path = if prefix.is_empty() {
        head.trim_end_matches(':').to_string()
    } else if head.trim_end_matches(':').is_empty() {
        prefix.to_string()
    } else {
        format!("{prefix}::{}", head.trim_end_matches(':'))
    };
    if head.ends_with("::") && rest_trim[end..].starts_with('{') {
        return skipped + end + use_tree(&path, &rest_trim[end..], out);
    }
    // `x as y`: the path is x's.
    out.push(path);
    skipped + end
}

/// The module path of a source file: `src/numeric/proof/quadrature.rs` is
/// `numeric::proof::quadrature`, a `mod.rs` its folder's.
fn module_of(file: &Path) -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let relative = file.strip_prefix(&root).unwrap_or(file);
    let mut parts: Vec<String> = (relative.iter())
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// Every path into the crate in `code` (comments left out), as a path from
/// the crate's root: `crate::` paths, and `super::` and `self::` paths
/// resolved from `module` (a `super::super::forms` path got past a check of
/// `crate::` alone: hostile try of issue 17), with `use` groups
/// `crate::{a::b, c::{d, e}}` expanded.
fn crate_paths_in(code: &str, module: &[String]) -> Vec<(usize, String)> {
    let text = without_comments(code);
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut at = 0;
    while at < text.len() {
        let rest = &text[at..];
        let before_ok = at == 0 || {
            let c = bytes[at - 1] as char;
            !(c.is_alphanumeric() || c == '_' || c == ':')
        };
        let start = if !before_ok {
            None
        } else if rest.starts_with("crate::") {
            Some((Vec::new(), "crate::".len()))
        } else if rest.starts_with("super::") || rest.starts_with("self::") {
            let mut base = module.to_vec();
            let mut len = 0;
            loop {
                if rest[len..].starts_with("super::") {
                    base.pop();
                    len += "super::".len();
                } else if rest[len..].starts_with("self::") {
                    len += "self::".len();
                } else {
                    break;
                }
            }
            Some((base, len))
        } else {
            None
        };
        let Some((base, len)) = start else {
            at += rest.chars().next().map_or(1, char::len_utf8);
            continue;
        };
        let line = text[..at].matches('\n').count() + 1;
        let mut paths = Vec::new();
        let used = use_tree(&base.join("::"), &rest[len..], &mut paths);
        out.extend(paths.into_iter().map(|p| (line, p)));
        at += len + used.max(1);
    }
    out
}

/// The functions of the modules the proof may use (the declarations of
/// `model::sources`, the settings of `model::frames`), that give signals or
/// expressions: `Source::Bias.block_error(..)`, the symbolic term with its
/// type inferred, named neither `Signal` nor a path (hostile try of issue
/// 17). Read from their signatures.
fn symbolic_functions() -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut names = Vec::new();
    for file in ["src/model/sources.rs", "src/model/frames.rs"] {
        let text = code_before_tests(&std::fs::read_to_string(root.join(file)).unwrap());
        for (i, _) in text.match_indices("fn ") {
            let signature = &text[i..text[i..].find('{').map_or(text.len(), |e| i + e)];
            let name: String = signature[3..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if signature.contains("Signal") || signature.contains("Expr") {
                names.push(name);
            }
        }
    }
    names.sort();
    names.dedup();
    names
}

/// Where a proof file's code reaches the symbolic side by a path.
fn symbolic_paths(text: &str) -> Vec<String> {
    symbolic_paths_in(text, &[])
}

/// Where the code of the file of module `module` reaches the symbolic side
/// by a path, or calls a function of an allowed module that gives signals.
fn symbolic_paths_in(text: &str, module: &[String]) -> Vec<String> {
    let code = code_before_tests(text);
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        for name in symbolic_functions() {
            for (i, _) in line.match_indices(&format!("{name}(")) {
                let before = line[..i].chars().next_back();
                if matches!(before, Some('.') | Some(':')) {
                    out.push(format!("line {}: `{name}(` in `{}`", n + 1, line.trim()));
                }
            }
        }
    }
    for (line, path) in crate_paths_in(&code, module) {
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
        for hit in symbolic_paths_in(&text, &module_of(&path)) {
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

#[test]
fn the_path_check_rejects_the_hostile_tries_bypasses() {
    // hostile try of issue 17 (17b), item 5: four spellings that passed.
    let module = ["numeric", "proof", "quadrature"].map(String::from);
    let grouped =
        "use crate::{model::derivation::derive, numeric::forms::evaluate::ClosedForms};\n";
    assert_eq!(
        symbolic_paths_in(grouped, &module),
        [
            "line 1: `crate::model::derivation::derive`",
            "line 1: `crate::numeric::forms::evaluate::ClosedForms`",
        ]
    );
    let relative = "use super::super::forms::evaluate::ClosedForms;\nfn f() { self::super::super::evaluation::evaluate(); }\n";
    assert_eq!(
        symbolic_paths_in(relative, &module),
        [
            "line 1: `crate::numeric::forms::evaluate::ClosedForms`",
            "line 2: `crate::numeric::evaluation::evaluate`",
        ]
    );
    let inferred =
        "let e = Source::Bias.block_error(&Vector3::from_element(Default::default()));\n";
    let hits = symbolic_paths_in(inferred, &module);
    assert_eq!(hits.len(), 1, "{hits:#?}");
    assert!(hits[0].starts_with("line 1: `block_error(`"), "{hits:#?}");
    let hidden =
        "//! the tests, under #[cfg(test)], compare\nuse crate::model::derivation::derive;\n";
    assert_eq!(
        symbolic_paths_in(hidden, &module),
        ["line 2: `crate::model::derivation::derive`"]
    );
    assert_eq!(
        symbolic_uses("/* #[cfg(test)] */\nfn f(e: Expr) {}\n").len(),
        1
    );
    // Still allowed: the proof's own modules by a relative path, nested
    // groups of settings, and a function of the same name as a field.
    let allowed = "use super::orientation::{rotation_about, Turntable};\n\
        use crate::model::{frames::{Model, Periods}, sources::Source};\n\
        let block_error = 1.0;\n";
    assert_eq!(symbolic_paths_in(allowed, &module), Vec::<String>::new());
}
