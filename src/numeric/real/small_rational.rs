//! Exact rationals of i128 numerator and denominator, every operation
//! checked: `None` on overflow, so that a caller falls back to
//! [`Rational`] (big integers) and the result is the same exact number.
//! The series of a segment shape ([`shapes`](crate::numeric::forms::shapes))
//! sums hundreds of products of m^n/n! (n ≤ 24, 24! ≈ 6.2e23) and a
//! coefficient: they fit in i128 and cost a fraction of a big-integer gcd.

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive, Zero};

use crate::algebra::rational::Rational;

/// An exact number the series sums: a big or a small rational.
pub(crate) trait Exact: Clone + Sized {
    /// `r`, or `None` when it does not fit.
    fn from_rational(r: &Rational) -> Option<Self>;
    /// m^n/n!, or `None` when it does not fit.
    fn taylor(m: u64, n: u32) -> Option<Self>;
    /// −self.
    fn negated(&self) -> Option<Self>;
    /// self·other.
    fn times(&self, other: &Self) -> Option<Self>;
    /// self + other.
    fn plus(&self, other: &Self) -> Option<Self>;
    /// 0.
    fn zero() -> Self;
    /// Whether it is 0.
    fn is_zero(&self) -> bool;
    /// The same number as a [`Rational`].
    fn into_rational(self) -> Rational;
}

impl Exact for Rational {
    fn from_rational(r: &Rational) -> Option<Self> {
        Some(r.clone())
    }
    fn taylor(m: u64, n: u32) -> Option<Self> {
        let mut factorial = BigInt::one();
        for i in 2..=n {
            factorial *= BigInt::from(i);
        }
        Some(Rational::new(BigInt::from(m).pow(n), factorial))
    }
    fn negated(&self) -> Option<Self> {
        Some(-self)
    }
    fn times(&self, other: &Self) -> Option<Self> {
        Some(self * other)
    }
    fn plus(&self, other: &Self) -> Option<Self> {
        Some(self + other)
    }
    fn zero() -> Self {
        <Rational as Zero>::zero()
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn into_rational(self) -> Rational {
        self
    }
}

/// n/d in lowest terms, d > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Small {
    n: i128,
    d: i128,
}

fn gcd(a: i128, b: i128) -> i128 {
    // |i128::MIN| does not fit: such a number is refused before it gets here.
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(1)
}

impl Small {
    /// n/d reduced, `None` when d = 0 or a value is i128::MIN.
    fn new(n: i128, d: i128) -> Option<Small> {
        if d == 0 || n == i128::MIN || d == i128::MIN {
            return None;
        }
        let g = gcd(n, d);
        let (n, d) = (n / g, d / g);
        Some(if d < 0 {
            Small { n: -n, d: -d }
        } else {
            Small { n, d }
        })
    }
}

impl Exact for Small {
    fn from_rational(r: &Rational) -> Option<Self> {
        Small::new(r.numer().to_i128()?, r.denom().to_i128()?)
    }
    fn taylor(m: u64, n: u32) -> Option<Self> {
        let mut factorial: i128 = 1;
        for i in 2..=n {
            factorial = factorial.checked_mul(i128::from(i))?;
        }
        Small::new(i128::from(m).checked_pow(n)?, factorial)
    }
    fn negated(&self) -> Option<Self> {
        Some(Small {
            n: self.n.checked_neg()?,
            d: self.d,
        })
    }
    fn times(&self, o: &Self) -> Option<Self> {
        // Cross-reduced first, so that the products stay in lowest terms.
        let (g1, g2) = (gcd(self.n, o.d), gcd(o.n, self.d));
        let n = (self.n / g1).checked_mul(o.n / g2)?;
        let d = (self.d / g2).checked_mul(o.d / g1)?;
        Small::new(n, d)
    }
    fn plus(&self, o: &Self) -> Option<Self> {
        let g = gcd(self.d, o.d);
        let n = self
            .n
            .checked_mul(o.d / g)?
            .checked_add(o.n.checked_mul(self.d / g)?)?;
        let d = (self.d / g).checked_mul(o.d)?;
        Small::new(n, d)
    }
    fn zero() -> Self {
        Small { n: 0, d: 1 }
    }
    fn is_zero(&self) -> bool {
        self.n == 0
    }
    fn into_rational(self) -> Rational {
        // Already in lowest terms with d > 0: no gcd again.
        Rational::new_raw(BigInt::from(self.n), BigInt::from(self.d))
    }
}

/// Whether `r` is an integer of at most `bits` bits (for tests).
#[cfg(test)]
fn fits(r: &Rational, bits: u64) -> bool {
    use num_traits::Signed;
    r.is_integer() && r.numer().abs().bits() <= bits
}

#[cfg(test)]
mod tests {
    use super::*;

    fn big(n: i64, d: i64) -> Rational {
        Rational::new(BigInt::from(n), BigInt::from(d))
    }

    #[test]
    fn small_and_big_agree_exactly() {
        let values = [(3, 4), (-5, 6), (7, -9), (0, 1), (12, 8), (1, 3628800)];
        for &(a, b) in &values {
            for &(c, d) in &values {
                let (x, y) = (big(a, b), big(c, d));
                let (sx, sy) = (
                    Small::from_rational(&x).expect("fits"),
                    Small::from_rational(&y).expect("fits"),
                );
                assert_eq!(sx.times(&sy).expect("fits").into_rational(), &x * &y);
                assert_eq!(sx.plus(&sy).expect("fits").into_rational(), &x + &y);
                assert_eq!(sx.negated().expect("fits").into_rational(), -&x);
                // In lowest terms, as Rational::new would leave it (the
                // equality above holds for unreduced fractions too).
                let sum = sx.plus(&sy).expect("fits").into_rational();
                let reduced = Rational::new(sum.numer().clone(), sum.denom().clone());
                assert_eq!(
                    (sum.numer(), sum.denom()),
                    (reduced.numer(), reduced.denom())
                );
            }
        }
        for (m, n) in [(1, 0), (2, 5), (4, 24), (3, 17)] {
            assert_eq!(
                Small::taylor(m, n).expect("fits").into_rational(),
                <Rational as Exact>::taylor(m, n).expect("always")
            );
        }
    }

    #[test]
    fn overflow_is_refused_not_wrapped() {
        let huge = Small::from_rational(&big(i64::MAX, 1)).expect("fits");
        let square = huge.times(&huge).expect("2^126 fits");
        assert!(fits(&square.into_rational(), 126));
        assert_eq!(square.times(&huge), None);
        assert_eq!(square.plus(&square).and_then(|x| x.plus(&square)), None);
        let too_big = Rational::from_integer(BigInt::from(i128::MAX) * 2);
        assert_eq!(Small::from_rational(&too_big), None);
        assert_eq!(Small::taylor(1 << 20, 24), None);
    }
}
