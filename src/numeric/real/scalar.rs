//! The number types the numeric side is generic over: [`Real`], what the
//! closed forms are evaluated in, and [`Number`], what the quadrature, the
//! noise covariance and the schedule's orientation run in. Both are
//! implemented for `f64` ([`float`](crate::numeric::real::float)) and for
//! [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble); the traits sit
//! in a file of their own so that each implementation can use the other's
//! type without a circle of files.

use std::ops::{Add, Div, Mul, Neg, Sub};

use num_traits::{One, Zero};

use crate::algebra::rational::Rational;

/// A real number type the closed forms can be evaluated in.
pub trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The relative rounding error of one operation: a bound on the
    /// error of a sum is this times the number of operations times the sum
    /// of the magnitudes of its terms.
    const UNIT_ROUNDOFF: f64;
    /// The value of an `f64`.
    fn from_f64(x: f64) -> Self;
    /// An exact rational coefficient, rounded to this type.
    fn from_rational(r: &Rational) -> Self;
    /// Cosine, argument in rad.
    fn cos(self) -> Self;
    /// Sine, argument in rad.
    fn sin(self) -> Self;
    /// Rounded to an `f64`.
    fn to_f64(self) -> f64;
    /// π in this type.
    fn pi() -> Self;
    /// An argument equal to k·w·t modulo 2π, for cos and sin of a long run:
    /// the plain product by default.
    fn phase(w: Self, t: Self, k: Self) -> Self {
        w * t * k
    }

    /// Absolute value.
    fn abs(self) -> Self {
        if self < Self::from_f64(0.0) {
            -self
        } else {
            self
        }
    }

    /// `self` to the integer power `n` (reciprocal for negative `n`).
    fn powi(self, n: i32) -> Self {
        let mut acc = Self::from_f64(1.0);
        for _ in 0..n.unsigned_abs() {
            acc = acc * self;
        }
        if n < 0 {
            Self::from_f64(1.0) / acc
        } else {
            acc
        }
    }
}

/// A number type the quadrature can run in.
pub trait Number:
    Real
    + nalgebra::Scalar
    + Zero
    + One
    + nalgebra::ClosedAddAssign
    + nalgebra::ClosedSubAssign
    + nalgebra::ClosedMulAssign
{
    /// 2π.
    fn tau() -> Self;

    /// cos and sin together (one argument reduction and one series in
    /// double-double, where they are the cost of a quadrature node).
    fn cos_sin(self) -> (Self, Self) {
        (self.cos(), self.sin())
    }

    /// e^x, to the type's relative rounding.
    fn exp(self) -> Self;
}
