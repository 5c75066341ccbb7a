//! The algebra knows nothing of the model (`src/algebra/mod.rs`): no file
//! of `src/algebra` names an item the model declares for its vocabulary
//! (a type, a constant, a function or an enum variant of
//! `src/model/sources.rs`, `src/model/symbols.rs` or
//! `src/model/noise/parameter.rs`). The names are read from those files,
//! so a new source family is checked without editing this test. Comments
//! and string literals are left out: docs and examples may use the
//! model's symbols through the public parser.

use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The files that declare the model's vocabulary.
const DECLARATIONS: [&str; 3] = [
    "src/model/sources.rs",
    "src/model/symbols.rs",
    "src/model/noise/parameter.rs",
];

/// `text` without its comments and string and char literals: the code.
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '"' => {
                while let Some(c) = chars.next() {
                    match c {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
                out.push(' ');
            }
            c => out.push(c),
        }
    }
    out
}

fn identifiers(code: &str) -> Vec<&str> {
    code.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty())
        .collect()
}

/// The names a declaration file makes public at its top level: its
/// `pub` types, constants, statics and functions, and the variants of
/// its `pub enum`s.
fn declared_names(text: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut in_enum = false;
    for line in code(text).lines() {
        let words = identifiers(line);
        if in_enum {
            let variant = words
                .first()
                .filter(|w| w.chars().next().is_some_and(char::is_uppercase));
            if line.starts_with('}') {
                in_enum = false;
            } else if let Some(first) = variant
                && line.starts_with("    ")
                && !line.starts_with("     ")
            {
                names.push(first.to_string());
            }
            continue;
        }
        if !line.starts_with("pub ") {
            continue;
        }
        if let ["pub", kind, name, ..] = words.as_slice()
            && ["enum", "struct", "const", "static", "fn", "trait", "type"].contains(kind)
        {
            names.push(name.to_string());
            in_enum = *kind == "enum";
        }
    }
    names
}

/// Each use of a declared name in a file of `files`, `path: name`.
fn model_vocabulary_in(files: &[(PathBuf, String)], names: &[String]) -> Vec<String> {
    let mut bad = Vec::new();
    for (path, text) in files {
        let code = code(text);
        for word in identifiers(&code) {
            if names.iter().any(|n| n == word) {
                bad.push(format!("{}: {word}", path.display()));
            }
        }
    }
    bad.sort();
    bad.dedup();
    bad
}

fn rust_files(dir: &Path) -> Vec<(PathBuf, String)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            out.push((path, text));
        }
    }
    out
}

fn model_names() -> Vec<String> {
    DECLARATIONS
        .iter()
        .flat_map(|f| declared_names(&std::fs::read_to_string(root().join(f)).unwrap()))
        .collect()
}

#[test]
fn the_declarations_name_the_model_vocabulary() {
    let names = model_names();
    for expected in [
        "Source",
        "Bias",
        "FAMILIES",
        "NoiseParameter",
        "Lorentz",
        "acceleration",
    ] {
        assert!(names.iter().any(|n| n == expected), "{expected}: {names:?}");
    }
}

#[test]
fn the_algebra_names_nothing_of_the_model() {
    let bad = model_vocabulary_in(&rust_files(&root().join("src/algebra")), &model_names());
    assert!(
        bad.is_empty(),
        "the algebra names the model's vocabulary (declare it in src/model):\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_vocabulary_check_rejects_a_model_symbol_in_the_algebra() {
    let planted = [(
        PathBuf::from("src/algebra/x.rs"),
        "/// Bias in a comment is fine.\npub enum Var { Bias(Axis), Time }\nconst N: &str = \"NoiseParameter\";\nfn f(p: NoiseParameter) {}\n"
            .to_string(),
    )];
    assert_eq!(
        model_vocabulary_in(&planted, &model_names()),
        ["src/algebra/x.rs: Bias", "src/algebra/x.rs: NoiseParameter"]
    );
}
