//! The headline of the verdicts: one count of every view (terminal, JSON,
//! Markdown errata, LaTeX report, README), taken by the verdict's type.
//!
//! ```
//! let counts = rotmod::paper::counts::Counts::of(&rotmod::paper::claims::verify_paper());
//! assert_eq!(counts.claims, counts.agree.total + counts.differ.total + counts.unsolved + counts.illegible);
//! assert!(counts.to_string().starts_with(&format!("{} claims: ", counts.claims)));
//! ```

use std::fmt;

use crate::paper::claims::Finding;
use crate::paper::verdict::{Solved, Verdict};

/// The claims of one verdict that needed solving, and those filled in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Claims with this verdict.
    pub total: usize,
    /// Of these, the claims whose unknowns were solved for.
    pub solved: usize,
    /// Of these, the claims with an unknown filled in from the derivation
    /// (a whole term, not a factor): no evidence either way for that term.
    pub filled_in: usize,
}

impl Tally {
    fn add(&mut self, solved: &Solved) {
        self.total += 1;
        if !solved.is_empty() {
            self.solved += 1;
        }
        if solved.is_filled_in() {
            self.filled_in += 1;
        }
    }
}

/// How many claims agree, differ, are unsolved or illegible.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// All claims.
    pub claims: usize,
    /// Those that agree.
    pub agree: Tally,
    /// Those that differ.
    pub differ: Tally,
    /// Those whose unknowns rotmod could not solve for.
    pub unsolved: usize,
    /// Those the paper does not show legibly.
    pub illegible: usize,
}

impl Counts {
    /// Counts the findings by their verdict.
    pub fn of(findings: &[Finding]) -> Counts {
        let mut c = Counts {
            claims: findings.len(),
            ..Counts::default()
        };
        for f in findings {
            match &f.verdict {
                Verdict::Agrees { solved } => c.agree.add(solved),
                Verdict::Differs { solved, .. } => c.differ.add(solved),
                Verdict::Unsolved { .. } => c.unsolved += 1,
                Verdict::Illegible => c.illegible += 1,
            }
        }
        c
    }
}

fn tally(f: &mut fmt::Formatter<'_>, t: &Tally, verb: &str) -> fmt::Result {
    write!(f, "{} {verb}", t.total)?;
    match (t.solved, t.filled_in) {
        (0, _) => Ok(()),
        (s, 0) => write!(f, " ({s} after solving)"),
        (s, n) => write!(f, " ({s} after solving, {n} of them filled in)"),
    }
}

impl fmt::Display for Counts {
    /// `143 claims: 123 agree (10 after solving, 6 of them filled in), …`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} claims: ", self.claims)?;
        tally(f, &self.agree, "agree")?;
        f.write_str(", ")?;
        tally(f, &self.differ, "differ")?;
        write!(
            f,
            ", {} unsolved, {} illegible",
            self.unsolved, self.illegible
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::expr::Expr;
    use crate::paper::claims::paper_claims;

    fn finding(verdict: Verdict) -> Finding {
        let claim = paper_claims().remove(0);
        Finding { claim, verdict }
    }

    fn solved(name: &str, value: &str) -> Solved {
        Solved {
            values: [(name.to_string(), value.parse::<Expr>().unwrap())].into(),
        }
    }

    #[test]
    fn a_solved_factor_whose_rest_differs_counts_as_differing() {
        let differs = finding(Verdict::Differs {
            derived: Expr::var(crate::algebra::symbol::Var::Time),
            difference: Expr::one(),
            solved: solved("kappa_A", "1/4"),
            holds_under: None,
        });
        let c = Counts::of(&[differs]);
        assert_eq!(c.agree, Tally::default());
        assert_eq!(
            c.differ,
            Tally {
                total: 1,
                solved: 1,
                filled_in: 0
            }
        );
        assert_eq!(
            c.to_string(),
            "1 claims: 0 agree, 1 differ (1 after solving), 0 unsolved, 0 illegible"
        );
    }

    #[test]
    fn filled_in_terms_are_counted_apart_from_solved_factors() {
        let findings = [
            finding(Verdict::Agrees {
                solved: solved("s", "-1"),
            }),
            finding(Verdict::Agrees {
                solved: solved("T_y", "T"),
            }),
            finding(Verdict::Agrees {
                solved: Solved::default(),
            }),
            finding(Verdict::Illegible),
        ];
        let c = Counts::of(&findings);
        assert_eq!(
            c.agree,
            Tally {
                total: 3,
                solved: 2,
                filled_in: 1
            }
        );
        assert_eq!(
            c.to_string(),
            "4 claims: 3 agree (2 after solving, 1 of them filled in), 0 differ, 0 unsolved, 1 illegible"
        );
    }
}
