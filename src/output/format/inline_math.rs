//! Expressions as `$…$` inline math, for the errata (GitHub Markdown) and
//! the report (LaTeX, where long entries may break across lines).

use crate::algebra::display::Collected;
use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::symbol::Var;
use crate::output::format::escape::escape;
use crate::paper::verdict::Alternative;

/// How an inline formula is typeset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Breaks {
    /// One unbreakable formula (GitHub math).
    None,
    /// A formula TeX may break across lines.
    Allowed,
}

fn latex(c: &Collected, breaks: Breaks) -> String {
    match breaks {
        Breaks::None => c.latex(),
        Breaks::Allowed => c.latex_breakable(),
    }
}

/// An expression as inline math.
pub(crate) fn math(e: &Expr, breaks: Breaks) -> String {
    format!("${}$", latex(&e.collected(), breaks))
}

/// `name = value` pairs as inline math, comma-separated.
pub(crate) fn values_math<'a>(
    values: impl Iterator<Item = (&'a str, &'a Expr)>,
    breaks: Breaks,
) -> String {
    values
        .map(|(k, v)| {
            let name = Var::Unknown(k.to_string()).latex();
            format!("${name} = {}$", latex(&v.collected(), breaks))
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// How one output words the sentence saying under which convention a
/// differing claim would hold.
pub(crate) struct ConventionWording {
    /// The sentence when no tested convention reproduces the claim.
    pub none: &'static str,
    /// The words before the convention's changes.
    pub holds_under: &'static str,
    /// The words after them (and after the values, if any).
    pub end: &'static str,
    /// Whether the changes' prose is escaped for LaTeX (the report) or
    /// left as it is (Markdown).
    pub latex_prose: bool,
}

/// Under which convention a claim holds, the unknowns' values under it in
/// math typeset with `breaks`: the errata's and the report's sentence.
pub(crate) fn convention_sentence(
    alternative: &Option<Alternative>,
    wording: &ConventionWording,
    breaks: Breaks,
) -> String {
    let Some(a) = alternative else {
        return wording.none.to_string();
    };
    let with = if a.values.is_empty() {
        String::new()
    } else {
        let values = a.values.iter().map(|(k, v)| (k.as_str(), v));
        format!(" (with {})", values_math(values, breaks))
    };
    let changes = a.convention.changes().join(" and ");
    let changes = if wording.latex_prose {
        escape(&changes)
    } else {
        changes
    };
    format!("{}{changes}{with}{}", wording.holds_under, wording.end)
}
