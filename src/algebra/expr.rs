//! Exact expressions: sparse Laurent polynomials with big-rational
//! coefficients over the model's [`Var`]s and trigonometric atoms.
//!
//! The form is canonical, so two equal expressions are structurally equal:
//! terms live in a sorted map with no zero coefficient; a monomial holds each
//! variable at most once with a non-zero integer power (negative powers, e.g.
//! of ω, are allowed), and at most one trigonometric atom per [`Angle`].
//! Products of atoms of the same angle are reduced by the product-to-sum
//! rules, so `cos(w*T)*cos(w*T)` is `1/2 + 1/2*cos(2*w*T)` and no
//! `sin² + cos² = 1` rule is ever needed: {1, cos mx, sin mx} is a basis.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "cos(w*T)*cos(w*T) + sin(w*T)^2".parse().unwrap();
//! assert_eq!(e, Expr::one());
//! ```

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Dimension, Var};
use crate::algebra::trig::{Func, Trig};

/// A product of variable powers and trigonometric atoms, without coefficient.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Monomial {
    powers: BTreeMap<Var, i32>,
    trig: BTreeMap<Angle, Trig>,
}

impl Monomial {
    /// The variables and their (non-zero) powers, sorted.
    pub fn powers(&self) -> impl Iterator<Item = (&Var, i32)> {
        self.powers.iter().map(|(v, p)| (v, *p))
    }

    /// The trigonometric atoms, at most one per angle.
    pub fn trig(&self) -> impl Iterator<Item = (Angle, Trig)> + '_ {
        self.trig.iter().map(|(a, t)| (*a, *t))
    }

    /// The power of `var` in this monomial (0 when absent).
    pub fn power(&self, var: &Var) -> i32 {
        self.powers.get(var).copied().unwrap_or(0)
    }

    /// The atom of `angle`, if any.
    pub fn trig_of(&self, angle: Angle) -> Option<Trig> {
        self.trig.get(&angle).copied()
    }

    /// This monomial with `var`'s power set to `power`.
    pub fn with_power(mut self, var: Var, power: i32) -> Monomial {
        if power == 0 {
            self.powers.remove(&var);
        } else {
            self.powers.insert(var, power);
        }
        self
    }

    /// This monomial with the atom of `angle` replaced.
    pub fn with_trig(mut self, angle: Angle, atom: Option<Trig>) -> Monomial {
        match atom {
            Some(t) => self.trig.insert(angle, t),
            None => self.trig.remove(&angle),
        };
        self
    }

    /// True for the empty monomial, 1.
    pub fn is_one(&self) -> bool {
        self.powers.is_empty() && self.trig.is_empty()
    }

    /// Physical dimension; trigonometric atoms are dimensionless.
    pub fn dimension(&self) -> Dimension {
        self.powers()
            .fold(Dimension::NONE, |d, (v, p)| d.times(v.dimension(), p))
    }

    /// The product of two monomials, a sum because of product-to-sum.
    fn times(&self, other: &Monomial) -> Vec<(Rational, Monomial)> {
        let mut powers = self.powers.clone();
        for (v, p) in &other.powers {
            let e = powers.entry(v.clone()).or_insert(0);
            // Checked in release too: a wrapped power would be a silent
            // wrong answer. The parser keeps powers within ±MAX_POWER.
            *e = e.checked_add(*p).expect("a power of a symbol past i32");
            if *e == 0 {
                powers.remove(v);
            }
        }
        let mut out = vec![(
            Rational::one(),
            Monomial {
                powers,
                trig: BTreeMap::new(),
            },
        )];
        let angles: std::collections::BTreeSet<Angle> =
            self.trig.keys().chain(other.trig.keys()).copied().collect();
        for angle in angles {
            let parts = crate::algebra::cyclotomic::in_basis(
                angle,
                Trig::product(self.trig_of(angle), other.trig_of(angle)),
            );
            out = out
                .into_iter()
                .flat_map(|(c, m)| {
                    parts
                        .iter()
                        .map(move |(k, t)| (&c * k, m.clone().with_trig(angle, *t)))
                })
                .collect();
        }
        out
    }
}

/// An exact expression in canonical form. See the module docs.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Expr {
    terms: BTreeMap<Monomial, Rational>,
}

impl Expr {
    /// The zero expression.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// The expression 1.
    pub fn one() -> Expr {
        Expr::constant(Rational::one())
    }

    /// A rational constant.
    pub fn constant(c: Rational) -> Expr {
        Expr::term(c, Monomial::default())
    }

    /// The integer `n`.
    pub fn int(n: i64) -> Expr {
        Expr::constant(Rational::from_integer(BigInt::from(n)))
    }

    /// A variable.
    pub fn var(v: Var) -> Expr {
        Expr::term(Rational::one(), Monomial::default().with_power(v, 1))
    }

    /// `func(multiple * angle)`, normalised (cos 0 = 1, sin(−x) = −sin x).
    /// For [`Angle::PiOver`], the atom in its field's basis: `cos(2*pi/6)`
    /// is 1/2.
    pub fn trig(func: Func, multiple: i64, angle: Angle) -> Expr {
        let mut e = Expr::zero();
        for (c, atom) in crate::algebra::cyclotomic::atom_parts(angle, func, i128::from(multiple)) {
            e.add_term(c, Monomial::default().with_trig(angle, atom));
        }
        e
    }

    /// `c · m`.
    pub fn term(c: Rational, m: Monomial) -> Expr {
        let mut e = Expr::zero();
        e.add_term(c, m);
        e
    }

    pub(crate) fn add_term(&mut self, c: Rational, m: Monomial) {
        if c.is_zero() {
            return;
        }
        // A new monomial takes c as it is (already in lowest terms): adding
        // it to 0 would cost a gcd for nothing, and most additions are new.
        match self.terms.entry(m) {
            std::collections::btree_map::Entry::Vacant(slot) => {
                slot.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut slot) => {
                *slot.get_mut() += c;
                if slot.get().is_zero() {
                    slot.remove();
                }
            }
        }
    }

    /// The terms, in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }

    /// −self, in place: the monomials stay, each coefficient changes sign.
    pub(crate) fn negated(mut self) -> Expr {
        for c in self.terms.values_mut() {
            *c = -&*c;
        }
        self
    }

    /// The terms, moved out, in canonical order.
    pub(crate) fn into_terms(self) -> impl Iterator<Item = (Monomial, Rational)> {
        self.terms.into_iter()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True for 0.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// The rational value, if the expression is a constant.
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.len() {
            0 => Some(Rational::zero()),
            1 => {
                let (m, c) = self.terms.iter().next()?;
                m.is_one().then(|| c.clone())
            }
            _ => None,
        }
    }

    /// The single term, if the expression is one.
    pub fn as_term(&self) -> Option<(&Monomial, &Rational)> {
        (self.terms.len() == 1)
            .then(|| self.terms.iter().next())
            .flatten()
    }

    /// Keeps the terms for which `keep` is true.
    pub fn filter(&self, mut keep: impl FnMut(&Monomial) -> bool) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .filter(|(m, _)| keep(m))
                .map(|(m, c)| (m.clone(), c.clone()))
                .collect(),
        }
    }

    /// Rebuilds the expression term by term.
    pub fn map_terms(&self, mut f: impl FnMut(&Monomial, &Rational) -> Expr) -> Expr {
        let mut out = Expr::zero();
        for (m, c) in &self.terms {
            out += f(m, c);
        }
        out
    }

    /// The coefficient of `var^power`: the terms with exactly that power of
    /// `var`, with `var` removed.
    pub fn coefficient(&self, var: &Var, power: i32) -> Expr {
        self.map_terms(|m, c| {
            if m.power(var) == power {
                Expr::term(c.clone(), m.clone().with_power(var.clone(), 0))
            } else {
                Expr::zero()
            }
        })
    }

    /// Highest power of `var` (`None` for 0).
    pub fn degree(&self, var: &Var) -> Option<i32> {
        self.terms.keys().map(|m| m.power(var)).max()
    }

    /// True when some term contains `var`.
    pub fn contains(&self, var: &Var) -> bool {
        self.terms.keys().any(|m| m.power(var) != 0)
    }

    /// Substitutes `value` for `var`. Negative powers of `var` need a
    /// monomial value; `None` otherwise.
    pub fn substitute(&self, var: &Var, value: &Expr) -> Option<Expr> {
        let inverse = if self.terms.keys().any(|m| m.power(var) < 0) {
            Some(value.inverse()?)
        } else {
            None
        };
        let mut out = Expr::zero();
        for (m, c) in &self.terms {
            let p = m.power(var);
            let base = if p < 0 { inverse.as_ref()? } else { value };
            let rest = Expr::term(c.clone(), m.clone().with_power(var.clone(), 0));
            out += rest * base.pow(p.unsigned_abs());
        }
        Some(out)
    }

    /// The inverse of a single term without trigonometric atoms.
    pub fn inverse(&self) -> Option<Expr> {
        let (m, c) = self.as_term()?;
        if m.trig().next().is_some() || c.is_zero() {
            return None;
        }
        let mut inv = Monomial::default();
        for (v, p) in m.powers() {
            inv = inv.with_power(v.clone(), -p);
        }
        Some(Expr::term(c.recip(), inv))
    }

    /// Exact division by a single term without atoms; `None` otherwise.
    pub fn checked_div(&self, divisor: &Expr) -> Option<Expr> {
        Some(self * &divisor.inverse()?)
    }

    /// `self^n`: at once for a single term without atoms (its powers are
    /// multiplied by n), by repeated squaring otherwise.
    ///
    /// **Panics** if a power of a symbol leaves the range of `i32` (the
    /// parser rejects such inputs with an error).
    pub fn pow(&self, n: u32) -> Expr {
        if let Some((m, c)) = self.as_term()
            && m.trig.is_empty()
        {
            let mut powers = Monomial::default();
            for (v, p) in m.powers() {
                let p = i32::try_from(i64::from(p) * i64::from(n))
                    .expect("a power of a symbol past i32");
                powers = powers.with_power(v.clone(), p);
            }
            return Expr::term(num_traits::Pow::pow(c, n), powers);
        }
        let (mut result, mut square, mut n) = (Expr::one(), self.clone(), n);
        while n > 0 {
            if n & 1 == 1 {
                result = &result * &square;
            }
            n >>= 1;
            if n > 0 {
                square = &square * &square;
            }
        }
        result
    }
    /// The content: gcd of the numerators over lcm of the denominators,
    /// with the sign of the first term (1 for 0).
    pub fn content(&self) -> Rational {
        use num_integer::Integer;
        let mut num = BigInt::zero();
        let mut den = BigInt::one();
        for c in self.terms.values() {
            num = num.gcd(c.numer());
            den = den.lcm(c.denom());
        }
        if num.is_zero() {
            return Rational::one();
        }
        let sign = match self.terms.values().next() {
            Some(c) if c.is_negative() => -BigInt::one(),
            _ => BigInt::one(),
        };
        Rational::new(sign * num, den)
    }

    pub(crate) fn scale(&self, k: &Rational) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| (m.clone(), c * k))
                .filter(|(_, c)| !c.is_zero())
                .collect(),
        }
    }
}

impl Monomial {
    pub(crate) fn product(&self, other: &Monomial) -> Vec<(Rational, Monomial)> {
        self.times(other)
    }
}
