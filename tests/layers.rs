//! The module tree is the architecture: each layer of `src/` imports only
//! from the layers below it, no two files use each other, no source file
//! outgrows the line cap, and docs/design.md lists every file. These tests
//! read the source itself, so a back-edge, a circle of files or a sprawling
//! file fails `cargo test`, not a review.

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
            "/// See [`x`](crate::output::format::escape::escape).",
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

/// The names a user starts from, the only ones lib.rs re-exports at the
/// root; every other item is reached by the path of the file defining it.
const ROOT_NAMES: [&str; 10] = [
    "Derivation",
    "Evaluation",
    "EvaluationError",
    "Options",
    "Platform",
    "Scenario",
    "ScenarioError",
    "Variant",
    "derive",
    "evaluate",
];

/// What lib.rs's `pub use` lines do beyond re-exporting `ROOT_NAMES`
/// unchanged: a rename (a second name for an item) or any other name.
fn root_problems(lib: &str) -> Vec<String> {
    let mut problems = Vec::new();
    let uses = lib
        .split("pub use ")
        .skip(1)
        .map(|rest| rest.split(';').next().unwrap());
    for used in uses {
        let names = used
            .rsplit("::")
            .next()
            .unwrap()
            .trim_matches(|c| "{} \n".contains(c));
        for name in names.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            if name.contains(" as ") {
                problems.push(format!("renamed: {name}"));
            } else if !ROOT_NAMES.contains(&name) {
                problems.push(format!("not a root type: {name}"));
            }
        }
    }
    problems
}

#[test]
fn the_root_re_exports_only_the_root_types_unrenamed() {
    // The layer modules are public (`rotmod::model::signal::Signal`); the
    // root adds the few starting types, and no item gets a second name.
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    let problems = root_problems(&lib);
    assert!(
        problems.is_empty(),
        "lib.rs re-exports:\n{}",
        problems.join("\n")
    );
    for layer in LAYERS {
        assert!(
            lib.contains(&format!("pub mod {layer};")),
            "layer `{layer}` is not public"
        );
    }
}

#[test]
fn the_root_check_rejects_a_rename_and_a_flat_name() {
    let lib = "pub use model::scenario::{Scenario, ScenarioError};\n\
               pub use paper::claim::{Part, Source as ClaimSource};\n\
               pub use numeric::simulate::parallel::PROGRESS_TICK;";
    let problems = root_problems(lib);
    assert_eq!(
        problems,
        [
            "not a root type: Part",
            "renamed: Source as ClaimSource",
            "not a root type: PROGRESS_TICK"
        ],
    );
}

/// The module path of a library file: `numeric/proof/quadrature.rs` is
/// `numeric::proof::quadrature`, a `mod.rs` is its folder's module.
fn module_of(path: &Path) -> Vec<String> {
    let relative = path.strip_prefix(src()).unwrap().with_extension("");
    let mut module: Vec<String> = relative
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if module.last().is_some_and(|last| last == "mod") {
        module.pop();
    }
    module
}

/// The code of `text` as tokens: identifiers, `::` and single characters,
/// with `//` comments dropped (a doc link is not a use; the layer check
/// above holds doc links to the layering, this one holds the code).
fn tokens(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut chars = code.chars().peekable();
        while let Some(c) = chars.next() {
            if c.is_alphanumeric() || c == '_' {
                let mut word = c.to_string();
                while let Some(&next) = chars.peek() {
                    if !(next.is_alphanumeric() || next == '_') {
                        break;
                    }
                    word.push(next);
                    chars.next();
                }
                out.push(word);
            } else if c == ':' && chars.peek() == Some(&':') {
                chars.next();
                out.push("::".to_string());
            } else if !c.is_whitespace() {
                out.push(c.to_string());
            }
        }
    }
    out
}

/// The paths of the use tree that starts at `tokens[at]`, each prefixed by
/// `prefix`: `a::{b::C, d}` gives `a::b::C` and `a::d`. Returns the index
/// after the tree.
fn use_tree(
    tokens: &[String],
    mut at: usize,
    prefix: &[String],
    out: &mut Vec<Vec<String>>,
) -> usize {
    let mut path = prefix.to_vec();
    while let Some(token) = tokens.get(at) {
        if token == "{" {
            at += 1;
            while at < tokens.len() && tokens[at] != "}" {
                if tokens[at] == "," {
                    at += 1;
                } else {
                    at = use_tree(tokens, at, &path, out);
                }
            }
            return at + 1;
        }
        if !token.starts_with(|c: char| c.is_alphabetic() || c == '_') {
            break;
        }
        path.push(token.clone());
        at += 1;
        if tokens.get(at).is_some_and(|t| t == "::") {
            at += 1;
        } else {
            break;
        }
    }
    out.push(path);
    at
}

/// The library files each library file uses: every `crate::`, `super::`
/// and `self::` path, and every path through a child module the file
/// declares (`mod sampling;` … `sampling::Rows`), resolved to the file that
/// defines its longest module prefix. Paths inside an inline module
/// (`mod tests { use super::*; }`) are taken from that module.
fn file_edges(files: &[(PathBuf, String)]) -> Vec<(PathBuf, PathBuf)> {
    let library: Vec<(&PathBuf, Vec<String>, &String)> = files
        .iter()
        .filter(|(p, _)| layer_of(p).is_some())
        .map(|(p, t)| (p, module_of(p), t))
        .collect();
    let file_of = |path: &[String]| {
        (1..=path.len()).rev().find_map(|n| {
            library
                .iter()
                .find(|(_, module, _)| module.as_slice() == &path[..n])
                .map(|(p, _, _)| (*p).clone())
        })
    };
    let mut edges = Vec::new();
    for (path, module, text) in &library {
        let tokens = tokens(text);
        let children: Vec<&String> = tokens
            .windows(3)
            .filter(|w| w[0] == "mod" && w[2] == ";")
            .map(|w| &w[1])
            .collect();
        // The inline modules open at this point, with the brace depth each
        // opened at.
        let mut inline: Vec<(String, usize)> = Vec::new();
        let mut depth = 0;
        for at in 0..tokens.len() {
            let token = &tokens[at];
            match token.as_str() {
                "{" => {
                    if at >= 2 && tokens[at - 2] == "mod" {
                        inline.push((tokens[at - 1].clone(), depth));
                    }
                    depth += 1;
                    continue;
                }
                "}" => {
                    depth -= 1;
                    if inline.last().is_some_and(|(_, d)| *d == depth) {
                        inline.pop();
                    }
                    continue;
                }
                _ => {}
            }
            let starts_path = tokens.get(at + 1).is_some_and(|t| t == "::")
                && (at == 0 || tokens[at - 1] != "::");
            if !starts_path {
                continue;
            }
            let mut here = module.clone();
            here.extend(inline.iter().map(|(name, _)| name.clone()));
            let (base, from) = match token.as_str() {
                "crate" => (Vec::new(), at + 2),
                "self" => (here, at + 2),
                "super" => {
                    let mut base = here;
                    let mut from = at;
                    while tokens.get(from).is_some_and(|t| t == "super") {
                        base.pop();
                        from += 2;
                    }
                    (base, from)
                }
                name if inline.is_empty() && children.iter().any(|c| *c == name) => (here, at),
                _ => continue,
            };
            let mut used = Vec::new();
            use_tree(&tokens, from, &base, &mut used);
            for used in used {
                if let Some(target) = file_of(&used).filter(|t| t != *path) {
                    edges.push(((*path).clone(), target));
                }
            }
        }
    }
    edges.sort();
    edges.dedup();
    edges
}

/// The circles of files: each group of files that reach one another
/// through their uses, as `a.rs <-> b.rs` with the edges inside it.
fn cycles(files: &[(PathBuf, String)]) -> Vec<String> {
    let edges = file_edges(files);
    let mut nodes: Vec<&PathBuf> = edges.iter().flat_map(|(a, b)| [a, b]).collect();
    nodes.sort();
    nodes.dedup();
    let index = |p: &PathBuf| nodes.iter().position(|n| *n == p).unwrap();
    let mut reach = vec![vec![false; nodes.len()]; nodes.len()];
    for (a, b) in &edges {
        reach[index(a)][index(b)] = true;
    }
    // Transitive closure (Warshall): a few hundred files at most.
    for k in 0..nodes.len() {
        let through = reach[k].clone();
        for row in reach.iter_mut().filter(|row| row[k]) {
            for (cell, via) in row.iter_mut().zip(&through) {
                *cell |= *via;
            }
        }
    }
    let shown = |p: &PathBuf| p.strip_prefix(src()).unwrap().display().to_string();
    let mut seen = vec![false; nodes.len()];
    let mut out = Vec::new();
    for i in 0..nodes.len() {
        if seen[i] || !reach[i][i] {
            continue;
        }
        let group: Vec<usize> = (0..nodes.len())
            .filter(|&j| reach[i][j] && reach[j][i])
            .collect();
        let names: Vec<String> = group.iter().map(|&j| shown(nodes[j])).collect();
        let inside: Vec<String> = edges
            .iter()
            .filter(|(a, b)| group.contains(&index(a)) && group.contains(&index(b)))
            .map(|(a, b)| format!("  {} uses {}", shown(a), shown(b)))
            .collect();
        out.push(format!("{}\n{}", names.join(" <-> "), inside.join("\n")));
        for j in group {
            seen[j] = true;
        }
    }
    out
}

#[test]
fn no_two_files_use_each_other() {
    let found = cycles(&read_all());
    assert!(
        found.is_empty(),
        "circles of files (move the shared item to a file both can use):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_cycle_check_rejects_a_circle_of_files() {
    let file = |path: &str, text: &str| (src().join(path), text.to_string());
    let files = [
        // a and b use each other, one through a grouped use tree.
        file(
            "numeric/a.rs",
            "use crate::numeric::{b::Beta, missing::Gamma};\nfn f() {}",
        ),
        file(
            "numeric/b.rs",
            "pub struct Beta;\nfn g() { crate::numeric::a::f() }",
        ),
        // c uses a, and its tests use c itself: no circle.
        file(
            "numeric/c.rs",
            "use crate::numeric::a;\n// crate::numeric::b in a comment\n#[cfg(test)]\nmod tests { use super::*; }",
        ),
        // A parent that re-exports its child, which uses the parent.
        file("model/p.rs", "mod q;\npub use q::Q;\npub struct P;"),
        file("model/p/q.rs", "use super::P;\npub struct Q;"),
    ];
    let found = cycles(&files);
    assert_eq!(found.len(), 2, "{found:#?}");
    // Files sort by path components: model/p/q.rs before model/p.rs.
    assert!(
        found[0].starts_with("model/p/q.rs <-> model/p.rs\n"),
        "{}",
        found[0]
    );
    assert!(
        found[1].starts_with("numeric/a.rs <-> numeric/b.rs\n"),
        "{}",
        found[1]
    );
    assert!(!found[1].contains("c.rs"), "{}", found[1]);
}

/// The files of `src/` that docs/design.md's layer table does not list, and
/// the files it lists that do not exist. A row names a folder
/// (`` `src/numeric/proof/` ``) and its files without `.rs`; `mod.rs`, which
/// only declares a folder's files, is not listed.
fn unlisted(table: &str, files: &[PathBuf]) -> Vec<String> {
    let mut listed = Vec::new();
    for row in table.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let (Some(folder), Some(names)) = (cells.get(2), cells.get(3)) else {
            continue;
        };
        let Some(folder) = folder
            .strip_prefix("`src/")
            .and_then(|f| f.strip_suffix('`'))
        else {
            continue;
        };
        for name in names.split(',') {
            // `claims` (+ `paper.toml`): the data beside a file is not a file
            // of its own here.
            let name = name
                .split('(')
                .next()
                .unwrap_or("")
                .trim()
                .trim_matches('`');
            listed.push(format!("{folder}{name}.rs"));
        }
    }
    let mut wrong = Vec::new();
    let mut actual = Vec::new();
    for path in files {
        let relative = path.strip_prefix(src()).unwrap().display().to_string();
        if !relative.ends_with("mod.rs") {
            if !listed.contains(&relative) {
                wrong.push(format!("src/{relative} is not in the table"));
            }
            actual.push(relative);
        }
    }
    for name in listed {
        if !actual.contains(&name) {
            wrong.push(format!("src/{name} is listed but does not exist"));
        }
    }
    wrong
}

fn design() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/design.md");
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn the_design_table_lists_every_source_file() {
    let files = sources(&src());
    let wrong = unlisted(&design(), &files);
    assert!(
        wrong.is_empty(),
        "docs/design.md's layer table is out of date:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_design_table_check_rejects_a_missing_and_a_stale_file() {
    let table = "| layer | folder | files | owns |\n\
                 |---|---|---|---|\n\
                 | 1 algebra | `src/algebra/` | `expr`, `gone` | … |\n";
    let files = [
        src().join("algebra/expr.rs"),
        src().join("algebra/mod.rs"),
        src().join("algebra/symbol.rs"),
    ];
    let wrong = unlisted(table, &files);
    assert_eq!(
        wrong,
        [
            "src/algebra/symbol.rs is not in the table",
            "src/algebra/gone.rs is listed but does not exist",
        ],
        "{wrong:#?}"
    );
}

/// The re-exports of the library's modules: `pub use` outside lib.rs keeps
/// a second path to an item alive. A `macro_rules!` macro made usable by
/// path (`pub(crate) use forward_ring_ops;`, no `::`) is not one.
fn re_exports(files: &[(PathBuf, String)]) -> Vec<String> {
    let mut found = Vec::new();
    for (path, text) in files.iter().filter(|(p, _)| layer_of(p).is_some()) {
        for (n, line) in text.lines().enumerate() {
            let line = line.trim_start();
            let used = ["pub use ", "pub(crate) use ", "pub(super) use "]
                .iter()
                .find_map(|prefix| line.strip_prefix(prefix));
            if used.is_some_and(|used| used.contains("::")) {
                found.push(format!("{}:{}: {line}", path.display(), n + 1));
            }
        }
    }
    found
}

#[test]
fn no_module_re_exports_another_modules_items() {
    let found = re_exports(&read_all());
    assert!(
        found.is_empty(),
        "re-exports (import the item from the file that defines it; lib.rs alone re-exports):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_re_export_check_rejects_a_shim() {
    let file = |layer: &str, text: &str| (src().join(layer).join("x.rs"), text.to_string());
    let files = [
        file("paper", "pub use crate::paper::solve::Unsolvable;"),
        file(
            "output",
            "    pub(crate) use crate::output::format::escape::escape;",
        ),
        file(
            "algebra",
            "pub(crate) use forward_ring_ops;\nuse crate::algebra::expr::Expr;",
        ),
    ];
    let found = re_exports(&files);
    assert_eq!(found.len(), 2, "{found:#?}");
    assert!(found[0].ends_with("x.rs:1: pub use crate::paper::solve::Unsolvable;"));
    assert!(found[1].contains("output"));
}
