//! Expressions as `$…$` inline math, for the errata (GitHub Markdown) and
//! the report (LaTeX, where long entries may break across lines).

use crate::algebra::display::Collected;
use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::symbol::Var;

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
