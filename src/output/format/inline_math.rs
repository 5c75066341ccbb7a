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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::frames::Convention;

    #[test]
    fn the_convention_sentence_in_each_wording() {
        let markdown = ConventionWording {
            none: "None.",
            holds_under: "It would hold under ",
            end: ".",
            latex_prose: false,
        };
        let report = ConventionWording {
            latex_prose: true,
            ..markdown
        };
        assert_eq!(convention_sentence(&None, &markdown, Breaks::None), "None.");
        let reversed = Alternative {
            convention: Convention {
                reversed_rotation: true,
                ..Convention::default()
            },
            values: [("k".to_string(), "1/2*T".parse::<Expr>().unwrap())].into(),
        };
        let alt = Some(reversed);
        // The prose's `~` and `^`: escaped for LaTeX only.
        let negated = Some(Alternative {
            convention: Convention {
                negated_angle_error: true,
                ..Convention::default()
            },
            values: Default::default(),
        });
        assert_eq!(
            convention_sentence(&negated, &markdown, Breaks::None),
            "It would hold under the opposite sign of dphi (C~ = C^T + D in (15))."
        );
        assert_ne!(
            convention_sentence(&negated, &report, Breaks::None),
            convention_sentence(&negated, &markdown, Breaks::None)
        );
        // The values in math, breakable only when asked.
        let unbroken = convention_sentence(&alt, &markdown, Breaks::None);
        let broken = convention_sentence(&alt, &markdown, Breaks::Allowed);
        assert!(
            unbroken.starts_with(
                "It would hold under the opposite sense of rotation (phi = -w*t) (with $"
            ),
            "{unbroken}"
        );
        assert!(unbroken.ends_with("$)."), "{unbroken}");
        assert!(broken.contains(" (with $"), "{broken}");
    }
}
