//! Signals in time: finite sums of `coefficient · t^k · h(mωt)` with `h` one
//! of 1, cos, sin and an [`Expr`] coefficient (free of t).
//!
//! Products use the product-to-sum rules, integration from 0 is exact (by
//! parts), as is differentiation; [`Signal::at_time`] evaluates at t = T for
//! any T (atoms `cos(m*w*T)`), [`Signal::at_whole_periods`] at
//! T = n·2π/ω. Table 1 of the paper is this module's integration rule.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! use rotmod::model::signal::Signal;
//! // Table 1, column (2): the integral of sin(ωt) from 0.
//! let v = Signal::sin(1).integral();
//! assert_eq!(v.to_string(), "w^-1 - w^-1*cos(w*t)");
//! assert_eq!(v.derivative(), Signal::sin(1));
//! ```

use std::collections::BTreeMap;
use std::fmt;
use std::ops::{AddAssign, MulAssign, SubAssign};

use num_traits::{One, Zero};

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::ops::forward_ring_ops;
use crate::algebra::rational::{Rational, rational};
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::{Func, Trig};

/// A t-power and a harmonic: `t^k · h(mωt)`, `None` for h = 1.
type Basis = (u32, Option<Trig>);

/// A trigonometric polynomial in ωt with polynomial weights in t.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Signal {
    terms: BTreeMap<Basis, Expr>,
}

impl Signal {
    /// A constant signal.
    pub fn constant(c: Expr) -> Signal {
        Signal::basis(c, 0, None)
    }

    /// `cos(mωt)`.
    pub fn cos(m: i64) -> Signal {
        Signal::harmonic(Func::Cos, m)
    }

    /// `sin(mωt)`.
    pub fn sin(m: i64) -> Signal {
        Signal::harmonic(Func::Sin, m)
    }

    fn harmonic(func: Func, m: i64) -> Signal {
        match Trig::normalise(func, i128::from(m)) {
            None => Signal::default(),
            Some((sign, atom)) => Signal::basis(Expr::int(sign), 0, atom),
        }
    }

    /// `t^k`.
    pub fn time_power(k: u32) -> Signal {
        Signal::basis(Expr::one(), k, None)
    }

    fn basis(c: Expr, k: u32, h: Option<Trig>) -> Signal {
        let mut s = Signal::default();
        s.add(c, (k, h));
        s
    }

    fn add(&mut self, c: Expr, b: Basis) {
        if c.is_empty() {
            return;
        }
        let slot = self.terms.entry(b).or_default();
        *slot += c;
        if slot.is_empty() {
            self.terms.remove(&b);
        }
    }

    /// True for the zero signal.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms: (power of t, harmonic, coefficient).
    pub fn terms(&self) -> impl Iterator<Item = (u32, Option<Trig>, &Expr)> {
        self.terms.iter().map(|((k, h), c)| (*k, *h, c))
    }

    /// Applies `f` to every coefficient.
    pub fn map_coefficients(&self, mut f: impl FnMut(&Expr) -> Expr) -> Signal {
        let mut out = Signal::default();
        for (b, c) in &self.terms {
            out.add(f(c), *b);
        }
        out
    }

    /// ∫₀ᵗ s(τ) dτ, exactly, so the result is 0 at t = 0.
    pub fn integral(&self) -> Signal {
        let out = self.antiderivative();
        let at_zero = out.at_zero();
        out - Signal::constant(at_zero)
    }

    /// The antiderivative by the rules of Table 1 without their constant
    /// (∫ sin ωt = −cos ωt / ω): not zero at t = 0 in general.
    pub fn antiderivative(&self) -> Signal {
        let mut out = Signal::default();
        for (&(k, h), c) in &self.terms {
            for (coefficient, basis) in antiderivative(k, h) {
                out.add(c * &coefficient, basis);
            }
        }
        out
    }

    /// The signal whose value at t = T is `e`: the inverse of
    /// [`Signal::at_time`], so that a claim about a signal can be written
    /// with T standing for t. `None` if `e` has negative powers of T.
    pub fn from_value_at_time(e: &Expr) -> Option<Signal> {
        let mut out = Signal::default();
        for (m, c) in e.terms() {
            let k = u32::try_from(m.power(&Var::Time)).ok()?;
            let h = m.trig_of(Angle::RateTime);
            let rest = m
                .clone()
                .with_power(Var::Time, 0)
                .with_trig(Angle::RateTime, None);
            out.add(Expr::term(c.clone(), rest), (k, h));
        }
        Some(out)
    }

    /// d/dt.
    pub fn derivative(&self) -> Signal {
        let mut out = Signal::default();
        let w = Expr::var(Var::Rate);
        for (&(k, h), c) in &self.terms {
            if k > 0 {
                out.add(c * Expr::int(i64::from(k)), (k - 1, h));
            }
            if let Some(t) = h {
                let m = Expr::constant(Rational::from_integer(t.multiple.into()));
                let (sign, func) = match t.func {
                    Func::Cos => (-1, Func::Sin),
                    Func::Sin => (1, Func::Cos),
                };
                let atom = Trig { func, ..t };
                out.add(c * &m * &w * Expr::int(sign), (k, Some(atom)));
            }
        }
        out
    }

    /// The value at t = 0.
    pub fn at_zero(&self) -> Expr {
        self.terms
            .iter()
            .filter(|((k, h), _)| *k == 0 && h.is_none_or(|t| t.func == Func::Cos))
            .map(|(_, c)| c.clone())
            .sum()
    }

    /// The value at t = T for any T: `t^k·cos(mωt)` becomes `T^k·cos(m*w*T)`.
    ///
    /// **Panics** if a power of t is past `i32::MAX`, the largest power of T.
    pub fn at_time(&self) -> Expr {
        self.terms
            .iter()
            .map(|(&(k, h), c)| {
                let k = i32::try_from(k).expect("a power of t past i32");
                let m = Monomial::default()
                    .with_power(Var::Time, k)
                    .with_trig(Angle::RateTime, h);
                c * Expr::term(Rational::one(), m)
            })
            .sum()
    }

    /// The value at T = n·2π/ω for a whole number n of periods.
    pub fn at_whole_periods(&self) -> Expr {
        self.at_time().at_whole_periods()
    }
}

/// An antiderivative of `t^k·h(mωt)` (without constant), by parts:
/// ∫ t^k cos = t^k sin/(mω) − k/(mω) ∫ t^(k−1) sin and
/// ∫ t^k sin = −t^k cos/(mω) + k/(mω) ∫ t^(k−1) cos, unrolled into a loop
/// (k + 1 terms, no recursion however large k is).
///
/// **Panics** if k = u32::MAX (t^(k+1) would not fit).
fn antiderivative(k: u32, h: Option<Trig>) -> Vec<(Expr, Basis)> {
    let Some(mut t) = h else {
        let next = k.checked_add(1).expect("a power of t past u32");
        return vec![(Expr::constant(rational(1, i64::from(next))), (next, None))];
    };
    // 1/(mω)
    let inv = Expr::constant(Rational::new(1.into(), t.multiple.into()))
        * Expr::var(Var::Rate).inverse().expect("ω is a monomial");
    let mut out = Vec::new();
    // The factor in front of the integral still to do, ∫ t^j h.
    let mut factor = Expr::one();
    for j in (0..=k).rev() {
        let (lead_sign, swapped) = match t.func {
            Func::Cos => (1, Func::Sin),
            Func::Sin => (-1, Func::Cos),
        };
        t = Trig { func: swapped, ..t };
        out.push((&factor * &inv * Expr::int(lead_sign), (j, Some(t))));
        factor = factor * &inv * Expr::int(-lead_sign * i64::from(j));
    }
    out
}

impl AddAssign<&Signal> for Signal {
    fn add_assign(&mut self, rhs: &Signal) {
        for (b, c) in &rhs.terms {
            self.add(c.clone(), *b);
        }
    }
}

impl SubAssign<&Signal> for Signal {
    fn sub_assign(&mut self, rhs: &Signal) {
        *self += &-rhs;
    }
}

impl MulAssign<&Signal> for Signal {
    fn mul_assign(&mut self, rhs: &Signal) {
        *self = &*self * rhs;
    }
}

impl std::ops::Add<&Signal> for &Signal {
    type Output = Signal;
    fn add(self, rhs: &Signal) -> Signal {
        let mut out = self.clone();
        out += rhs;
        out
    }
}

impl std::ops::Sub<&Signal> for &Signal {
    type Output = Signal;
    fn sub(self, rhs: &Signal) -> Signal {
        self + &-rhs
    }
}

impl std::ops::Neg for &Signal {
    type Output = Signal;
    fn neg(self) -> Signal {
        self.map_coefficients(|c| -c)
    }
}

impl std::ops::Mul<&Signal> for &Signal {
    type Output = Signal;
    fn mul(self, rhs: &Signal) -> Signal {
        let mut out = Signal::default();
        for (&(ka, ha), ca) in &self.terms {
            for (&(kb, hb), cb) in &rhs.terms {
                let c = ca * cb;
                // Reuse the product-to-sum rules of the expression atoms.
                let pa = Expr::term(
                    Rational::one(),
                    Monomial::default().with_trig(Angle::RateTime, ha),
                );
                let pb = Expr::term(
                    Rational::one(),
                    Monomial::default().with_trig(Angle::RateTime, hb),
                );
                for (m, k) in (pa * pb).terms() {
                    out.add(
                        &c * Expr::constant(k.clone()),
                        (ka + kb, m.trig_of(Angle::RateTime)),
                    );
                }
            }
        }
        out
    }
}

forward_ring_ops!(Signal);

impl Zero for Signal {
    fn zero() -> Signal {
        Signal::default()
    }
    fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
}

impl One for Signal {
    fn one() -> Signal {
        Signal::constant(Expr::one())
    }
}

impl From<Expr> for Signal {
    fn from(c: Expr) -> Signal {
        Signal::constant(c)
    }
}

impl fmt::Display for Signal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Written through the expression printer with t and cos(m*w*t)
        // standing in for T and cos(m*w*T).
        let text = self.at_time().to_string();
        f.write_str(&text.replace("w*T", "w*t").replace('T', "t"))
    }
}
