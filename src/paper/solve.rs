//! Solving a printed formula's unknowns (illegible parts, `?kappa`) from
//! the derivation, for [`verdict`](super::verdict).
//!
//! The difference `derived − printed` must be linear in each unknown. Its
//! terms are split by their powers of a_x, a_y, a_z, each group holding at
//! most one unknown. A group `c0 + c1·u` gives `u = −c0/c1` when `c1` divides
//! `c0` exactly (`exact_quotient`); otherwise each monomial of `c1` votes
//! for the rational that cancels it, and the value with the most votes is
//! taken (`best_rational`): the verdict then reports what it leaves over.

use std::collections::BTreeMap;

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Axis, Var};
use crate::model::symbols::acceleration;

/// Why the unknowns of a printed formula could not be solved for.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Unsolvable {
    /// An unknown enters with a power other than 1.
    #[error(
        "?{unknown} enters with power {power}: rotmod solves only for unknowns that enter linearly"
    )]
    NonLinear {
        /// The unknown, without the `?`.
        unknown: String,
        /// A power it enters with.
        power: i32,
    },
    /// Two unknowns in one group of terms (the same powers of a_x, a_y, a_z).
    #[error(
        "?{first} and ?{second} multiply the same powers of a_x, a_y, a_z: one equation for two unknowns"
    )]
    Shared {
        /// One unknown, without the `?`.
        first: String,
        /// The other.
        second: String,
    },
}

/// The unknowns of `e`, sorted.
pub(crate) fn unknowns(e: &Expr) -> Vec<Var> {
    let mut out: Vec<Var> = e
        .terms()
        .flat_map(|(m, _)| m.powers().map(|(v, _)| v.clone()).collect::<Vec<_>>())
        .filter(|v| matches!(v, Var::Unknown(_)))
        .collect();
    out.sort();
    out.dedup();
    out
}

fn accelerations(m: &Monomial) -> [i32; 3] {
    Axis::ALL.map(|a| m.power(&acceleration(a)))
}

/// `a / b` when the quotient is exact and `b` is a single term, or the
/// quotient is a single term; `None` otherwise.
fn exact_quotient(a: &Expr, b: &Expr) -> Option<Expr> {
    if let Some(q) = a.checked_div(b) {
        return Some(q);
    }
    let (lead_m, lead_c) = b.terms().next()?;
    let lead = Expr::term(lead_c.clone(), lead_m.clone()).inverse()?;
    a.terms()
        .map(|(m, c)| Expr::term(c.clone(), m.clone()) * &lead)
        .find(|q| &(q * b) == a)
}

/// The value of `u` that makes `c0 + c1·u` vanish in the most monomials.
fn best_rational(c0: &Expr, c1: &Expr) -> Option<Rational> {
    let mut votes: BTreeMap<Rational, usize> = BTreeMap::new();
    for (m, k1) in c1.terms() {
        let k0 = c0
            .terms()
            .find(|(m0, _)| *m0 == m)
            .map(|(_, k)| k.clone())
            .unwrap_or_default();
        *votes.entry(-k0 / k1).or_default() += 1;
    }
    votes.into_iter().max_by_key(|(_, n)| *n).map(|(v, _)| v)
}

/// The name of an unknown, without the `?`.
pub(crate) fn name(v: &Var) -> String {
    v.to_string().trim_start_matches('?').to_string()
}

/// Every power other than 0 and 1 of an unknown, first found.
fn non_linear(e: &Expr, u: &Var) -> Option<Unsolvable> {
    e.terms()
        .map(|(m, _)| m.power(u))
        .find(|p| !matches!(p, 0 | 1))
        .map(|power| Unsolvable::NonLinear {
            unknown: name(u),
            power,
        })
}

/// Solves `derived = printed` for the unknowns of `printed`. An unknown
/// whose terms cancel from the difference needs no value and gets none.
pub(crate) fn solve(printed: &Expr, derived: &Expr) -> Result<BTreeMap<Var, Expr>, Unsolvable> {
    let diff = derived - printed;
    let mut groups: BTreeMap<[i32; 3], Expr> = BTreeMap::new();
    for (m, c) in diff.terms() {
        *groups.entry(accelerations(m)).or_default() += Expr::term(c.clone(), m.clone());
    }
    let mut values = BTreeMap::new();
    for u in unknowns(printed) {
        if let Some(e) = non_linear(printed, &u).or_else(|| non_linear(&diff, &u)) {
            return Err(e);
        }
        for group in groups.values() {
            let in_group = unknowns(group);
            if !in_group.contains(&u) {
                continue;
            }
            if let Some(other) = in_group.iter().find(|v| **v != u) {
                return Err(Unsolvable::Shared {
                    first: name(&u),
                    second: name(other),
                });
            }
            let c1 = group.coefficient(&u, 1);
            let c0 = group.coefficient(&u, 0);
            // c1 holds the terms of u, which enters the group linearly, so it
            // is not zero and the vote has at least one monomial.
            let value =
                exact_quotient(&-&c0, &c1).or_else(|| best_rational(&c0, &c1).map(Expr::constant));
            if let Some(value) = value {
                values.entry(u.clone()).or_insert(value);
            }
        }
    }
    Ok(values)
}

/// `e` with the values substituted. The unknowns enter `e` linearly
/// (checked by [`solve`]), so no inverse is needed and no substitution fails.
pub(crate) fn substitute(e: &Expr, values: &BTreeMap<Var, Expr>) -> Expr {
    values.iter().fold(e.clone(), |acc, (v, x)| {
        acc.substitute(v, x)
            .expect("a positive power needs no inverse")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(s: &str) -> Expr {
        s.parse().unwrap()
    }

    fn solved(printed: &str, derived: &str) -> Result<String, Unsolvable> {
        let values = solve(&e(printed), &e(derived))?;
        Ok(values
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", "))
    }

    #[test]
    fn an_exact_quotient_solves_a_factor() {
        assert_eq!(
            solved("?k*(D0x + D0z)*T", "(D0x + D0z)*T/4"),
            Ok("?k = 1/4".into())
        );
        // A quotient that is a whole term: the unknown stands for it.
        assert_eq!(solved("D0y*?T_y", "D0y*T"), Ok("?T_y = T".into()));
    }

    #[test]
    fn the_vote_takes_the_value_most_monomials_agree_on() {
        // c1 = −(D0x + D0y + D0z)·T does not divide c0: the monomials vote
        // 1/4, 1/4, 1/2, and the majority wins.
        let (printed, derived) = (e("?k*(D0x + D0y + D0z)*T"), e("(D0x + D0y + 2*D0z)*T/4"));
        let c1 = -printed.coefficient(&Var::Unknown("k".into()), 1);
        assert_eq!(exact_quotient(&-&derived, &c1), None);
        assert_eq!(
            best_rational(&derived, &c1),
            Some(crate::algebra::rational::rational(1, 4))
        );
        assert_eq!(
            solved("?k*(D0x + D0y + D0z)*T", "(D0x + D0y + 2*D0z)*T/4"),
            Ok("?k = 1/4".into())
        );
    }

    #[test]
    fn unknowns_in_separate_groups_are_solved_each() {
        assert_eq!(
            solved("?a*D1x*a_x*T + ?b*D1z*a_z*T", "(D1x*a_x - D1z*a_z)*T/2"),
            Ok("?a = 1/2, ?b = -1/2".into())
        );
    }

    #[test]
    fn an_unknown_that_cancels_gets_no_value() {
        // The unknown is in the target too: the difference does not hold it.
        assert_eq!(solved("?k*D0x*T + D0z*T", "?k*D0x*T"), Ok(String::new()));
    }

    #[test]
    fn what_cannot_be_solved_fails_with_the_reason() {
        let reason =
            |printed: &str, derived: &str| solved(printed, derived).unwrap_err().to_string();
        assert_eq!(
            reason("?k^2*D0x*T", "D0x*T/4"),
            "?k enters with power 2: rotmod solves only for unknowns that enter linearly"
        );
        assert_eq!(
            reason("?k^-1*D0x*T + ?k*D0z*T", "D0x*T"),
            "?k enters with power -1: rotmod solves only for unknowns that enter linearly"
        );
        assert_eq!(
            reason("?a*D0x*T + ?b*D0z*T", "D0x*T"),
            "?a and ?b multiply the same powers of a_x, a_y, a_z: one equation for two unknowns"
        );
        // Non-linear in the difference, though linear in the printed formula.
        assert_eq!(
            reason("?k*D0x*T", "?k^2*D0x*T"),
            "?k enters with power 2: rotmod solves only for unknowns that enter linearly"
        );
    }
}
