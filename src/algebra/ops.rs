//! Ring operations on [`Expr`]: `+ - *` for owned and borrowed operands,
//! the assign forms, and `num_traits::{Zero, One}`, so that expressions are
//! nalgebra scalars and the model reads as matrix products.

use std::iter::Sum;
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_traits::{One, Zero};

use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;

impl AddAssign<&Expr> for Expr {
    fn add_assign(&mut self, rhs: &Expr) {
        for (m, c) in rhs.terms() {
            self.add_term(c.clone(), m.clone());
        }
    }
}

/// An owned operand's terms move rather than copy, and the smaller sum
/// goes into the larger: the symbolic core's long sums (a schedule's
/// errors carried over every segment) would otherwise copy the running
/// total at each step. The same canonical expression.
impl AddAssign<Expr> for Expr {
    fn add_assign(&mut self, mut rhs: Expr) {
        if rhs.len() > self.len() {
            std::mem::swap(self, &mut rhs);
        }
        for (m, c) in rhs.into_terms() {
            self.add_term(c, m);
        }
    }
}

impl Add<&Expr> for &Expr {
    type Output = Expr;
    fn add(self, rhs: &Expr) -> Expr {
        let mut out = self.clone();
        out += rhs;
        out
    }
}

impl Add<Expr> for Expr {
    type Output = Expr;
    fn add(mut self, rhs: Expr) -> Expr {
        self += rhs;
        self
    }
}

impl Add<&Expr> for Expr {
    type Output = Expr;
    fn add(mut self, rhs: &Expr) -> Expr {
        self += rhs;
        self
    }
}

impl Add<Expr> for &Expr {
    type Output = Expr;
    fn add(self, mut rhs: Expr) -> Expr {
        rhs += self;
        rhs
    }
}

impl Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.scale(&-Rational::one())
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.negated()
    }
}

impl SubAssign<&Expr> for Expr {
    fn sub_assign(&mut self, rhs: &Expr) {
        for (m, c) in rhs.terms() {
            self.add_term(-c, m.clone());
        }
    }
}

impl SubAssign<Expr> for Expr {
    fn sub_assign(&mut self, rhs: Expr) {
        *self += -rhs;
    }
}

impl Sub<&Expr> for &Expr {
    type Output = Expr;
    fn sub(self, rhs: &Expr) -> Expr {
        let mut out = self.clone();
        out -= rhs;
        out
    }
}

impl Sub<Expr> for Expr {
    type Output = Expr;
    fn sub(mut self, rhs: Expr) -> Expr {
        self -= rhs;
        self
    }
}

impl Sub<&Expr> for Expr {
    type Output = Expr;
    fn sub(mut self, rhs: &Expr) -> Expr {
        self -= rhs;
        self
    }
}

impl Sub<Expr> for &Expr {
    type Output = Expr;
    fn sub(self, rhs: Expr) -> Expr {
        -rhs + self
    }
}

/// a·b exactly, as `a * b` but without big-integer gcds where it can: a
/// factor 1 is a copy, and numerators and denominators of i64 multiply in
/// i128 (no overflow) and reduce there. The same canonical rational.
fn times(a: &Rational, b: &Rational) -> Rational {
    use num_bigint::BigInt;
    use num_traits::ToPrimitive;
    if a.is_one() {
        return b.clone();
    }
    if b.is_one() {
        return a.clone();
    }
    let small = |r: &Rational| Some((r.numer().to_i64()?, r.denom().to_i64()?));
    if let (Some((an, ad)), Some((bn, bd))) = (small(a), small(b)) {
        let n = i128::from(an) * i128::from(bn);
        let d = i128::from(ad) * i128::from(bd);
        // Euclid on |n|, |d| (< 2^126); d ≠ 0, so g ≥ 1.
        let (mut x, mut y) = (n.unsigned_abs(), d.unsigned_abs());
        while y != 0 {
            (x, y) = (y, x % y);
        }
        if let (Ok(g), true) = (i128::try_from(x), d > 0) {
            return Rational::new_raw(BigInt::from(n / g), BigInt::from(d / g));
        }
    }
    a * b
}

impl Mul<&Expr> for &Expr {
    type Output = Expr;
    fn mul(self, rhs: &Expr) -> Expr {
        let mut out = Expr::zero();
        for (ma, ca) in self.terms() {
            for (mb, cb) in rhs.terms() {
                let c = times(ca, cb);
                for (k, m) in ma.product(mb) {
                    out.add_term(times(&c, &k), m);
                }
            }
        }
        out
    }
}

impl MulAssign<&Expr> for Expr {
    fn mul_assign(&mut self, rhs: &Expr) {
        *self = &*self * rhs;
    }
}

/// Owned and mixed forms of `+ - *` and their assign forms, delegating
/// to the borrowed `&T op &T` impls and `AddAssign<&T>`, `SubAssign<&T>`,
/// `MulAssign<&T>` that the type writes itself.
macro_rules! forward_ring_ops {
    ($t:ty) => {
        forward_ring_ops!(@one $t, Add add AddAssign add_assign);
        forward_ring_ops!(@one $t, Sub sub SubAssign sub_assign);
        forward_ring_ops!(@one $t, Mul mul MulAssign mul_assign);
        impl std::ops::Neg for $t {
            type Output = $t;
            fn neg(self) -> $t { -&self }
        }
    };
    (@one $t:ty, $op:ident $method:ident $assign:ident $assign_method:ident) => {
        impl std::ops::$op<$t> for $t {
            type Output = $t;
            fn $method(self, rhs: $t) -> $t { (&self).$method(&rhs) }
        }
        impl std::ops::$op<&$t> for $t {
            type Output = $t;
            fn $method(self, rhs: &$t) -> $t { (&self).$method(rhs) }
        }
        impl std::ops::$op<$t> for &$t {
            type Output = $t;
            fn $method(self, rhs: $t) -> $t { self.$method(&rhs) }
        }
        impl std::ops::$assign<$t> for $t {
            fn $assign_method(&mut self, rhs: $t) { self.$assign_method(&rhs) }
        }
    };
}
pub(crate) use forward_ring_ops;

impl Mul<Expr> for Expr {
    type Output = Expr;
    fn mul(self, rhs: Expr) -> Expr {
        &self * &rhs
    }
}

impl Mul<&Expr> for Expr {
    type Output = Expr;
    fn mul(self, rhs: &Expr) -> Expr {
        &self * rhs
    }
}

impl Mul<Expr> for &Expr {
    type Output = Expr;
    fn mul(self, rhs: Expr) -> Expr {
        self * &rhs
    }
}

impl MulAssign<Expr> for Expr {
    fn mul_assign(&mut self, rhs: Expr) {
        *self *= &rhs;
    }
}

impl Zero for Expr {
    fn zero() -> Expr {
        Expr::zero()
    }
    fn is_zero(&self) -> bool {
        self.is_empty()
    }
}

impl One for Expr {
    fn one() -> Expr {
        Expr::one()
    }
}

impl Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        iter.fold(Expr::zero(), |a, b| a + b)
    }
}

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<Rational> for Expr {
    fn from(c: Rational) -> Expr {
        Expr::constant(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::rational::rational;
    use num_bigint::BigInt;

    /// The owned forms move terms (and add the smaller sum into the
    /// larger), the borrowed ones copy: the same canonical expressions
    /// (two code paths compared), through a cancellation to zero and a
    /// term that cancels to a new coefficient.
    #[test]
    fn owned_and_borrowed_sums_are_the_same_expression() {
        use crate::algebra::symbol::Var;
        let (t, w) = (Expr::var(Var::Time), Expr::var(Var::Rate));
        let long = &(&(&t * &t) + &(&w * &t)) + &(&Expr::int(3) * &w) - Expr::int(7);
        let short = &Expr::int(2) * &w - &t;
        for (a, b) in [(&long, &short), (&short, &long), (&long, &long)] {
            let sum = a + b;
            assert_eq!(a.clone() + b.clone(), sum);
            assert_eq!(a.clone() + b, sum);
            assert_eq!(a + b.clone(), sum);
            let mut assigned = a.clone();
            assigned += b.clone();
            assert_eq!(assigned, sum);
            let difference = a - b;
            assert_eq!(a.clone() - b.clone(), difference);
            assert_eq!(a.clone() - b, difference);
            assert_eq!(a - b.clone(), difference);
            let mut assigned = a.clone();
            assigned -= b.clone();
            assert_eq!(assigned, difference);
            assert_eq!(-a.clone(), -a);
        }
        assert!((long.clone() - long.clone()).is_empty());
        assert_eq!((long.clone() + long.clone()).len(), long.len());
    }

    #[test]
    fn times_is_the_canonical_product() {
        let values = [
            rational(3, 4),
            rational(-5, 6),
            rational(7, 9),
            rational(0, 1),
            rational(1, 1),
            rational(i64::MAX, 3),
            rational(-1, i64::MAX),
        ];
        let huge = Rational::from_integer(BigInt::from(i64::MAX) * 4);
        for a in values.iter().chain([&huge]) {
            for b in values.iter().chain([&huge]) {
                let (got, want) = (times(a, b), a * b);
                // Bit for bit: the same numerator and denominator.
                assert_eq!((got.numer(), got.denom()), (want.numer(), want.denom()));
            }
        }
    }
}
