//! The plain ASCII syntax of [`Expr`]: `Display` in canonical term order, and
//! a *collected* form that groups terms by their kinematic factor (powers of
//! T and ω and the `w*T` atoms), the way the paper writes
//! `(Δ1x + Δ1z)·T/2`. Both forms parse back (see `parse.rs`) to the same value.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "1/2*D1x*T + 1/2*D1z*T - D0x*w^-1".parse().unwrap();
//! assert_eq!(e.collected().to_string(), "1/2*(D1x + D1z)*T - D0x*w^-1");
//! ```

use std::fmt;

use num_traits::{One, Signed};

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::{Func, Trig};

pub(crate) fn trig_text(angle: Angle, t: Trig) -> String {
    let f = match t.func {
        Func::Cos => "cos",
        Func::Sin => "sin",
    };
    if let Angle::PiOver(m) = angle {
        // In lowest terms: cos(2π/8) of the field of M = 8 reads cos(pi/4),
        // and parses back into the field of 4, which meets 8's in claims
        // ([`Expr::in_pi_field`]).
        let (k, m) = lowest_terms(t.multiple, u64::from(m));
        return match k {
            1 => format!("{f}(pi/{m})"),
            _ => format!("{f}({k}*pi/{m})"),
        };
    }
    if t.multiple == 1 {
        format!("{f}({})", angle.text())
    } else {
        format!("{f}({}*{})", t.multiple, angle.text())
    }
}

/// k/m in lowest terms.
pub(crate) fn lowest_terms(k: u64, m: u64) -> (u64, u64) {
    let g = num_integer::gcd(k, m).max(1);
    (k / g, m / g)
}

/// The factors of a monomial joined by `*`; empty for 1.
fn factors(m: &Monomial) -> String {
    let mut parts: Vec<String> = m
        .powers()
        .map(|(v, p)| match p {
            1 => v.to_string(),
            p => format!("{v}^{p}"),
        })
        .collect();
    parts.extend(m.trig().map(|(a, t)| trig_text(a, t)));
    parts.join("*")
}

/// Writes `c*m` with its sign handled by the caller: `c` is positive here.
fn positive_term(c: &Rational, m: &Monomial) -> String {
    let f = factors(m);
    match (c.is_one(), f.is_empty()) {
        (_, true) => c.to_string(),
        (true, false) => f,
        (false, false) => format!("{c}*{f}"),
    }
}

/// Joins signed pieces as `a + b - c`.
fn join_signed(
    pieces: impl Iterator<Item = (bool, String)>,
    f: &mut fmt::Formatter<'_>,
) -> fmt::Result {
    let mut first = true;
    for (negative, body) in pieces {
        match (first, negative) {
            (true, true) => write!(f, "-{body}")?,
            (true, false) => write!(f, "{body}")?,
            (false, true) => write!(f, " - {body}")?,
            (false, false) => write!(f, " + {body}")?,
        }
        first = false;
    }
    if first {
        f.write_str("0")?;
    }
    Ok(())
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        join_signed(
            self.terms()
                .map(|(m, c)| (c.is_negative(), positive_term(&c.abs(), m))),
            f,
        )
    }
}

/// True for the factors that make up the kinematic part of a term.
fn is_kinematic(v: &Var) -> bool {
    matches!(v, Var::Rate | Var::Time)
}

/// One group of a collected expression: `content · (inner) · scaling`.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// Rational content pulled out of `inner`, carrying the sign.
    pub content: Rational,
    /// The error-parameter part, with coprime integer coefficients.
    pub inner: Expr,
    /// Powers of T and ω and the `w*T` atom shared by the group.
    pub scaling: Monomial,
}

/// An expression grouped by kinematic factor, for reading. `Display` and
/// the LaTeX renderer print it; it parses back to the same [`Expr`].
#[derive(Clone, Debug, PartialEq)]
pub struct Collected {
    /// The groups, highest power of T first, then by |power of ω|.
    pub groups: Vec<Group>,
}

impl Expr {
    /// Groups the terms by their kinematic factor (T, ω, `w*T` atoms).
    pub fn collected(&self) -> Collected {
        let mut by_scaling: std::collections::BTreeMap<Monomial, Expr> = Default::default();
        for (m, c) in self.terms() {
            let mut scaling = Monomial::default();
            let mut inner = m.clone();
            for (v, p) in m.powers() {
                if is_kinematic(v) {
                    scaling = scaling.with_power(v.clone(), p);
                    inner = inner.with_power(v.clone(), 0);
                }
            }
            if let Some(t) = m.trig_of(Angle::RateTime) {
                scaling = scaling.with_trig(Angle::RateTime, Some(t));
                inner = inner.with_trig(Angle::RateTime, None);
            }
            *by_scaling.entry(scaling).or_default() += Expr::term(c.clone(), inner);
        }
        // Highest power of T first, as the paper writes T²/4 before T/ω.
        let mut groups: Vec<Group> = by_scaling
            .into_iter()
            .map(|(scaling, inner)| {
                let content = inner.content();
                Group {
                    inner: inner.scale(&content.recip()),
                    content,
                    scaling,
                }
            })
            .collect();
        groups.sort_by_key(|g| {
            (
                -g.scaling.power(&Var::Time),
                g.scaling.power(&Var::Rate).abs(),
                g.scaling.trig_of(Angle::RateTime),
            )
        });
        Collected { groups }
    }
}

impl fmt::Display for Collected {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        join_signed(
            self.groups.iter().map(|g| {
                let k = g.content.abs();
                let inner = if g.inner.len() > 1 {
                    format!("({})", g.inner)
                } else {
                    g.inner.to_string()
                };
                let mut parts = Vec::new();
                if !k.is_one() {
                    parts.push(k.to_string());
                }
                if !(inner == "1" && (!parts.is_empty() || !g.scaling.is_one())) {
                    parts.push(inner);
                }
                let s = factors(&g.scaling);
                if !s.is_empty() {
                    parts.push(s);
                }
                (g.content.is_negative(), parts.join("*"))
            }),
            f,
        )
    }
}
