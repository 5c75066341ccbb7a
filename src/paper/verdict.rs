//! Verdicts: a printed formula compared, exactly, with what the engine derives.
//!
//! A verdict says whether the printed formula holds: it [`Verdict::Agrees`],
//! it [`Verdict::Differs`] (with the exact difference `derived − printed`),
//! rotmod could not solve for its unknowns ([`Verdict::Unsolved`]), or the
//! paper is unreadable there ([`Verdict::Illegible`]).
//!
//! What was solved for is orthogonal to the verdict ([`Solved`]): with
//! unknowns (illegible parts, `?kappa`) the difference is linear in each, and
//! its terms are split by their powers of a_x, a_y, a_z, each group holding at
//! most one unknown. A group `c0 + c1·u` gives `u = −c0/c1` when `c1` divides
//! `c0` exactly; otherwise each monomial gives a rational candidate and the
//! value that satisfies the most monomials is taken (a vote). The verdict is
//! then on the rest: it agrees when the difference with the values
//! substituted is zero, and differs otherwise. A value that is a rational
//! constant solves for a factor (κ = 1/4, a sign); a value that holds model
//! symbols fills a whole illegible term in from the derivation
//! ([`Solved::is_filled_in`]), which is no evidence that the paper is right.
//! When a claim differs, the other [`Convention`]s are tried to say under
//! which it would hold.

use std::collections::BTreeMap;

use crate::algebra::expr::Expr;
use crate::model::frames::Convention;
use crate::model::noise::gauss_markov::lorentz_reduced;
use crate::paper::claim::ClaimLine;
use crate::paper::claim::eval::DeriveError;
use crate::paper::solve::Unsolvable;
use crate::paper::solve::{name, solve, substitute, unknowns};

/// The outcome of comparing one claim.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The printed formula is what the engine derives (after solving for
    /// its unknowns, if it has any).
    Agrees {
        /// The values solved for its unknowns (empty when it has none).
        solved: Solved,
    },
    /// It is not: `difference` = derived − printed (with the solved values
    /// substituted), and the first other convention under which the printed
    /// formula holds, if any.
    Differs {
        /// What the engine derives.
        derived: Expr,
        /// Derived − printed, the solved values substituted.
        difference: Expr,
        /// The values solved for its unknowns (empty when it has none).
        solved: Solved,
        /// The first other convention under which the claim holds, if any.
        holds_under: Option<Alternative>,
    },
    /// The printed formula has unknowns rotmod could not solve for.
    Unsolved {
        /// What the engine derives.
        derived: Expr,
        /// Why not.
        reason: Unsolvable,
    },
    /// Nothing legible to compare.
    Illegible,
}

/// The values solved for the unknowns of a printed formula.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Solved {
    /// The value of each unknown, by name without the `?`.
    pub values: BTreeMap<String, Expr>,
}

impl Solved {
    /// True when nothing was solved for (the formula has no unknowns).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The unknowns that stood for a constant factor (κ, a sign): their value
    /// is a rational number, and solving for it is evidence.
    pub fn factors(&self) -> impl Iterator<Item = (&str, &Expr)> {
        self.values
            .iter()
            .filter(|(_, v)| v.as_constant().is_some())
            .map(|(k, v)| (k.as_str(), v))
    }

    /// The unknowns that stood for a whole term (`?T_y`, `?illegible_xy`):
    /// their value holds model symbols, taken from the derivation, so it is
    /// filled in, not checked.
    pub fn filled_in(&self) -> impl Iterator<Item = (&str, &Expr)> {
        self.values
            .iter()
            .filter(|(_, v)| v.as_constant().is_none())
            .map(|(k, v)| (k.as_str(), v))
    }

    /// True when some unknown was filled in from the derivation.
    pub fn is_filled_in(&self) -> bool {
        self.filled_in().next().is_some()
    }
}

/// Another convention under which a claim holds, with the unknowns' values
/// under it.
#[derive(Clone, Debug, PartialEq)]
pub struct Alternative {
    /// The convention.
    pub convention: Convention,
    /// The unknowns' values under it, by name without the `?` (empty if none).
    pub values: BTreeMap<String, Expr>,
}

impl Verdict {
    /// One of `agrees`, `differs`, `unsolved`, `illegible`.
    pub fn word(&self) -> &'static str {
        match self {
            Verdict::Agrees { .. } => "agrees",
            Verdict::Differs { .. } => "differs",
            Verdict::Unsolved { .. } => "unsolved",
            Verdict::Illegible => "illegible",
        }
    }

    /// What was solved for, for a verdict that agrees or differs.
    pub fn solved(&self) -> Option<&Solved> {
        match self {
            Verdict::Agrees { solved } | Verdict::Differs { solved, .. } => Some(solved),
            Verdict::Unsolved { .. } | Verdict::Illegible => None,
        }
    }
}
/// Compares one claim under one convention.
fn compare(printed: &Expr, derived: Expr) -> Verdict {
    // Atoms cos(k*pi/M) of two fields compare in their common one.
    let unify = |e: Expr| e.in_common_pi_field().unwrap_or(e);
    let difference = unify(&derived - printed);
    if difference.is_empty() {
        return Verdict::Agrees {
            solved: Solved::default(),
        };
    }
    let values = if unknowns(printed).is_empty() {
        BTreeMap::new()
    } else {
        match solve(printed, &derived) {
            Err(reason) => return Verdict::Unsolved { derived, reason },
            Ok(values) => values,
        }
    };
    let rest = unify(&derived - substitute(printed, &values));
    let solved = Solved {
        values: values.into_iter().map(|(v, x)| (name(&v), x)).collect(),
    };
    if rest.is_empty() {
        Verdict::Agrees { solved }
    } else {
        Verdict::Differs {
            derived,
            difference: rest,
            solved,
            holds_under: None,
        }
    }
}

/// The values of the unknowns if the verdict says the claim holds.
fn holds(v: &Verdict) -> Option<BTreeMap<String, Expr>> {
    match v {
        Verdict::Agrees { solved } => Some(solved.values.clone()),
        _ => None,
    }
}

/// The verdict on a claim line; an error when its target cannot be derived
/// (an integrand that is not integrable in closed form).
pub fn verdict(claim: &ClaimLine) -> Result<Verdict, DeriveError> {
    // A Gauss–Markov form spelled with L_x = 1/(1 + ω²τ_x²) in another way
    // is the same function: compare in the canonical form.
    // Likewise a Schuler form with Q_m = 1/(m²ω² − ω_s²) (no claim holds
    // both L and Q).
    let printed = crate::model::schuler::resonance_reduced(&lorentz_reduced(&claim.formula));
    let mut found = compare(&printed, claim.derived(Convention::default())?);
    if holds(&found).is_some() {
        return Ok(found);
    }
    if let Verdict::Differs { holds_under, .. } = &mut found {
        for convention in Convention::all().into_iter().skip(1) {
            if let Some(values) = holds(&compare(&printed, claim.derived(convention)?)) {
                *holds_under = Some(Alternative { convention, values });
                break;
            }
        }
    }
    Ok(found)
}
#[cfg(test)]
mod tests {
    use super::*;

    fn e(s: &str) -> Expr {
        s.parse().unwrap()
    }

    #[test]
    fn a_solved_factor_whose_rest_differs_is_a_difference() {
        match compare(&e("?k*(D0x + D0y + D0z)*T"), e("(D0x + D0y + 2*D0z)*T/4")) {
            Verdict::Differs {
                difference, solved, ..
            } => {
                assert_eq!(solved.values["k"].to_string(), "1/4");
                assert!(!solved.is_filled_in());
                assert_eq!(difference.to_string(), "1/4*D0z*T");
            }
            other => panic!("a solved factor whose rest differs must differ: {other:?}"),
        }
    }

    #[test]
    fn a_value_with_model_symbols_is_filled_in() {
        let v = compare(&e("D1y*a_y*T + D0y*?T_y"), e("(D0y + D1y*a_y)*T"));
        let solved = v.solved().unwrap();
        assert_eq!(v.word(), "agrees");
        assert!(solved.is_filled_in());
        assert_eq!(
            solved.filled_in().map(|(n, _)| n).collect::<Vec<_>>(),
            ["T_y"]
        );
        assert_eq!(solved.factors().count(), 0);
    }

    #[test]
    fn what_cannot_be_solved_is_unsolved_not_illegible() {
        match compare(&e("?k^2*D0x*T"), e("D0x*T/4")) {
            Verdict::Unsolved { reason, derived } => {
                assert_eq!(derived.to_string(), "1/4*D0x*T");
                assert!(matches!(reason, Unsolvable::NonLinear { power: 2, .. }));
            }
            other => panic!("{other:?}"),
        }
    }
}
