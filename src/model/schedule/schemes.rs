//! The rotation schemes rotmod ships (`scenarios/schemes/*.toml`, embedded),
//! each with the source of its sequence in the file's comments: static,
//! the paper's continuous rotation, reversing, 4-position indexing, the
//! ±180° four-stage scheme and a dual-axis 16-position sequence.

use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;

/// The shipped schemes, `scenarios/schemes/*.toml`, in the order of the
/// comparison: file name and text.
pub const SHIPPED_SCHEMES: [(&str, &str); 6] = [
    (
        "static",
        include_str!("../../../scenarios/schemes/static.toml"),
    ),
    (
        "continuous",
        include_str!("../../../scenarios/schemes/continuous.toml"),
    ),
    (
        "reversing",
        include_str!("../../../scenarios/schemes/reversing.toml"),
    ),
    (
        "indexing-4",
        include_str!("../../../scenarios/schemes/indexing-4.toml"),
    ),
    (
        "four-stage-180",
        include_str!("../../../scenarios/schemes/four-stage-180.toml"),
    ),
    (
        "dual-axis-16",
        include_str!("../../../scenarios/schemes/dual-axis-16.toml"),
    ),
];

/// Example schedules with stage angles that are not multiples of 90°
/// (`scenarios/examples/*.toml`, embedded): not in the comparison of the
/// six schemes, but claims (`cycle(indexing-8)`) and the SymPy re-check
/// take them like the shipped schemes.
pub const EXAMPLE_SCHEMES: [(&str, &str); 2] = [
    (
        "indexing-8",
        include_str!("../../../scenarios/examples/indexing-8.toml"),
    ),
    (
        "three-position-120",
        include_str!("../../../scenarios/examples/three-position-120.toml"),
    ),
];

/// The example schedules, parsed, as [`shipped_schemes`] parses its own.
///
/// **Panics** if an example file does not parse: `cargo test` parses them.
pub fn example_schemes() -> Vec<Scheme> {
    parsed(&EXAMPLE_SCHEMES, "examples")
}

fn parsed(list: &[(&str, &str)], folder: &str) -> Vec<Scheme> {
    list.iter()
        .map(|(name, text)| {
            let file = format!("scenarios/{folder}/{name}.toml (embedded)");
            let s = Scenario::parse(text, &file).unwrap_or_else(|e| panic!("{e}"));
            Scheme {
                name: (*name).to_string(),
                platform: s.platform.clone(),
            }
        })
        .collect()
}

/// The shipped schemes, parsed.
///
/// **Panics** if a shipped file does not parse: `cargo test` parses them.
pub fn shipped_schemes() -> Vec<Scheme> {
    parsed(&SHIPPED_SCHEMES, "schemes")
}

/// A named rotation scheme.
#[derive(Clone, Debug, PartialEq)]
pub struct Scheme {
    /// Its name, e.g. `four-stage ±180°`.
    pub name: String,
    /// The motion.
    pub platform: Platform,
}

/// The shipped scheme or example called `name` (`four-stage-180`,
/// `indexing-8`, …), if any.
pub fn shipped_scheme(name: &str) -> Option<Scheme> {
    shipped_schemes()
        .into_iter()
        .chain(example_schemes())
        .find(|s| s.name == name)
}
