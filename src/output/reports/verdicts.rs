//! The verdicts for a reader: a terminal table and JSON records, each
//! finding with its one-line detail, and the headline [`Counts`]. The
//! errata are in [`errata`](super::errata).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::model::sources::Source;
use crate::model::symbols::{acceleration, angle_error};
use crate::paper::claims::Finding;
use crate::paper::counts::Counts;
use crate::paper::verdict::{Alternative, Solved, Verdict};

pub(crate) fn values_text<'a>(values: impl IntoIterator<Item = (&'a str, &'a Expr)>) -> String {
    values
        .into_iter()
        .map(|(k, v)| format!("{k} = {}", v.collected()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// `solved κ = 1/4; filled in from the derivation: T_y = T`.
fn solved_text(s: &Solved) -> String {
    let mut parts = Vec::new();
    if s.factors().next().is_some() {
        parts.push(format!("solved {}", values_text(s.factors())));
    }
    if s.is_filled_in() {
        parts.push(format!(
            "filled in from the derivation: {}",
            values_text(s.filled_in())
        ));
    }
    parts.join("; ")
}

/// The conventions of an alternative, with the unknowns' values under it.
fn conditions(a: &Alternative) -> String {
    let values = if a.values.is_empty() {
        String::new()
    } else {
        let values: BTreeMap<&str, &Expr> = a.values.iter().map(|(k, v)| (k.as_str(), v)).collect();
        format!(" (with {})", values_text(values))
    };
    format!("{}{values}", a.convention.changes().join(" and "))
}

fn alternative_text(alt: &Option<Alternative>) -> String {
    match alt {
        None => "no tested convention reproduces it".to_string(),
        Some(a) => format!("it holds under {}", conditions(a)),
    }
}

/// One line describing the verdict.
pub fn detail(f: &Finding) -> String {
    match &f.verdict {
        Verdict::Agrees { solved } if solved.is_empty() => String::new(),
        Verdict::Agrees { solved } => format!("{}; the rest agrees", solved_text(solved)),
        Verdict::Illegible => f.claim.note.clone().unwrap_or_else(|| "illegible".into()),
        Verdict::Unsolved { reason, .. } => format!("cannot solve: {reason}"),
        Verdict::Differs {
            difference,
            solved,
            holds_under,
            ..
        } => {
            let rest = if solved.is_empty() {
                String::new()
            } else {
                format!("{}; the rest differs: ", solved_text(solved))
            };
            format!(
                "{rest}derived - printed = {}; {}",
                difference.collected(),
                alternative_text(holds_under)
            )
        }
    }
}

/// Units (words, or phrases kept whole) joined by spaces into lines of at
/// most `width` characters.
fn wrap<'a>(units: impl IntoIterator<Item = &'a str>, width: usize) -> String {
    let mut out = String::new();
    let mut line = 0;
    for word in units {
        let n = word.chars().count();
        if line > 0 && line + 1 + n > width {
            out.push('\n');
            line = 0;
        } else if line > 0 {
            out.push(' ');
            line += 1;
        }
        out.push_str(word);
        line += n;
    }
    out.push('\n');
    out
}

/// The ASCII names of the symbols and what they stand for, once.
pub fn legend() -> String {
    let (x, z) = (Axis::X, Axis::Z);
    let symbols = [
        (Source::Bias.at(x), "Δ0x (bias)"),
        (Source::ScaleFactor.at(x), "Δ1x (scale-factor error)"),
        (
            Source::NonOrthogonality.symbol(x, z),
            "α_xz (non-orthogonality)",
        ),
        (acceleration(x), "a_xP (measured acceleration)"),
        (angle_error(), "Δφ (angle-sensor error)"),
        (Var::Rate, "ω (platform rate)"),
        (Var::Time, "the operating time"),
    ];
    let last = symbols.len() - 1;
    let names: Vec<String> = symbols
        .iter()
        .enumerate()
        .map(|(i, (v, meaning))| format!("{v} = {meaning}{}", if i == last { ";" } else { "," }))
        .collect();
    let rest = "likewise for the y and z axes. ?name is an illegible part of the printed \
                formula: \"solved\" when it is a constant factor (kappa, a sign) found from the \
                derivation, \"filled in\" when it is a whole term taken from the derivation (no \
                evidence for that term).";
    let units = std::iter::once("Symbols:")
        .chain(names.iter().map(String::as_str))
        .chain(rest.split(' '));
    wrap(units, 100)
}

/// The terminal table: the symbols, then equation, entry, verdict, detail,
/// then the headline.
pub fn text(findings: &[Finding]) -> String {
    let mut out = legend();
    out.push('\n');
    out.push_str(&format!(
        "{:<5} {:<24} {:<9} detail\n",
        "eq", "entry", "verdict"
    ));
    for f in findings {
        out.push_str(&format!(
            "{:<5} {:<24} {:<9} {}\n",
            format!("({})", f.claim.equation),
            f.claim.entry,
            f.verdict.word(),
            detail(f)
        ));
    }
    out.push_str(&summary(findings));
    out.push('\n');
    out
}

/// The headline, "N claims: a agree (…), d differ (…), u unsolved, i illegible"
/// (see [`Counts`]).
pub fn summary(findings: &[Finding]) -> String {
    Counts::of(findings).to_string()
}

/// The JSON record of one claim, as `rotmod verify --format json` prints
/// it (fields in sorted order, as every JSON object of rotmod lists its
/// keys; docs/json.md).
#[derive(Clone, Debug, Serialize)]
pub struct VerdictRecord {
    /// The paper's conditions, as printed.
    pub assumptions: String,
    /// The printed formula.
    pub claim: String,
    /// The one-line detail of the verdict.
    pub detail: String,
    /// Derived − printed, for a claim that differs.
    pub difference: Option<String>,
    /// The matrix entry, e.g. `K1^P[1,1]`.
    pub entry: String,
    /// The paper's equation number.
    pub equation: String,
    /// Whether a value solved for is a whole term taken from the derivation.
    pub filled_in: bool,
    /// The changes of convention under which a differing claim holds.
    pub holds_under: Option<Vec<&'static str>>,
    /// The claim's name.
    pub name: String,
    /// The unknowns solved for and their values.
    pub solved: BTreeMap<String, String>,
    /// One of agrees, differs, unsolved, illegible.
    pub verdict: &'static str,
}

/// JSON records, one per claim: `verdict` is one of agrees, differs,
/// unsolved, illegible; `solved` the values solved for, `filled_in` whether
/// one of them is a whole term taken from the derivation.
pub fn json(findings: &[Finding]) -> Vec<VerdictRecord> {
    findings
        .iter()
        .map(|f| {
            let solved = f
                .verdict
                .solved()
                .into_iter()
                .flat_map(|s| s.values.iter())
                .map(|(k, v)| (k.clone(), v.to_string()))
                .collect();
            let filled_in = f.verdict.solved().is_some_and(Solved::is_filled_in);
            let (difference, holds_under) = match &f.verdict {
                Verdict::Differs {
                    difference,
                    holds_under,
                    ..
                } => (
                    Some(difference.to_string()),
                    holds_under.as_ref().map(|a| a.convention.changes()),
                ),
                _ => (None, None),
            };
            VerdictRecord {
                assumptions: f.claim.assumptions.clone(),
                claim: f.claim.text.clone(),
                detail: detail(f),
                difference,
                entry: f.claim.entry.clone(),
                equation: f.claim.equation.clone(),
                filled_in,
                holds_under,
                name: f.claim.name.clone(),
                solved,
                verdict: f.verdict.word(),
            }
        })
        .collect()
}
