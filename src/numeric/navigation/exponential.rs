//! e^A for a square matrix of numbers, by scaling and squaring of the
//! Taylor series, to the working type's precision (`f64` or double-double).
//!
//! The navigation's segment maps are exponentials of augmented systems
//! ([`segment`](crate::numeric::navigation::segment)) whose eigenvalues are
//! on or near the imaginary axis (the Schuler and Earth-rate oscillations,
//! the forcing's harmonics): scaling to ‖A‖/2ˢ ≤ 1/2 keeps the Taylor
//! series short and free of cancellation, and the s
//! squarings of a near-unitary map lose about s·ε, so the result is good to
//! a few hundred ε for the lengths a schedule has (‖A‖ up to a few
//! thousand).
//!
//! ```
//! use nalgebra::DMatrix;
//! use rotmod::numeric::navigation::exponential::exponential;
//! // e^{[[0, -t], [t, 0]]} is the rotation by t.
//! let t = 2.5_f64;
//! let e = exponential(&DMatrix::from_row_slice(2, 2, &[0.0, -t, t, 0.0]));
//! assert!((e[(0, 0)] - t.cos()).abs() < 1e-14 && (e[(1, 0)] - t.sin()).abs() < 1e-14);
//! ```

use nalgebra::DMatrix;

use crate::numeric::real::scalar::Number;

/// The working type's unit roundoff: the largest 2^-k with 1 + 2^-k = 1,
/// found by trying (f64: 2^-53; double-double: about 2^-106).
pub fn unit_roundoff<R: Number>() -> f64 {
    let one = R::one();
    let mut k = 1;
    while k < 200 && (one + R::from_f64(2f64.powi(-k))) != one {
        k += 1;
    }
    2f64.powi(-k)
}

/// The largest absolute row sum (the ∞-norm), as an `f64`.
fn norm<R: Number>(a: &DMatrix<R>) -> f64 {
    (0..a.nrows())
        .map(|i| {
            (0..a.ncols())
                .map(|j| a[(i, j)].to_f64().abs())
                .sum::<f64>()
        })
        .fold(0.0, f64::max)
}

/// e^A.
///
/// **Panics** if `a` is not square or has a non-finite entry (a caller's
/// bug: the navigation's matrices are built from checked settings).
pub fn exponential<R: Number>(a: &DMatrix<R>) -> DMatrix<R> {
    assert!(a.is_square(), "the exponential of a square matrix");
    let size = norm(a);
    assert!(size.is_finite(), "the exponential of a finite matrix");
    // ‖A/2ˢ‖ ≤ 1/2: the Taylor terms then fall by at least half each step.
    let squarings = if size > 0.5 {
        (size / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let scaled = a * R::from_f64(2f64.powi(-squarings));
    let n = a.nrows();
    let mut sum = DMatrix::<R>::identity(n, n);
    let mut term = DMatrix::<R>::identity(n, n);
    let tiny = unit_roundoff::<R>() * 1e-3;
    for k in 1..80 {
        term = &term * &scaled * (R::one() / R::from_f64(f64::from(k)));
        sum += &term;
        if norm(&term) < tiny {
            break;
        }
    }
    for _ in 0..squarings {
        sum = &sum * &sum;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::real::dd::DoubleDouble as D;
    use crate::numeric::real::scalar::Real;

    #[test]
    fn the_roundoff_of_each_type() {
        assert_eq!(unit_roundoff::<f64>(), 2f64.powi(-53));
        assert!(unit_roundoff::<D>() <= 2f64.powi(-104));
    }

    #[test]
    fn a_long_rotation_in_double_double() {
        // e^{[[0, -t], [t, 0]]} at t = 1000 (2^11 squarings' worth of
        // length): within 1e-28 of cos t, sin t, which dd computes to about
        // 1e-31; the squarings lose about 2^11·1e-32.
        let t = D::from(1000.0);
        let z = D::from(0.0);
        let e = exponential(&DMatrix::from_row_slice(2, 2, &[z, -t, t, z]));
        let (c, s) = t.cos_sin();
        assert!((e[(0, 0)] - c).abs().to_f64() < 1e-28);
        assert!((e[(1, 0)] - s).abs().to_f64() < 1e-28);
        // A nilpotent block: e^{[[0, t], [0, 0]]} = [[1, t], [0, 1]] exactly
        // up to rounding.
        let e = exponential(&DMatrix::from_row_slice(2, 2, &[z, t, z, z]));
        assert!((e[(0, 1)] - t).abs().to_f64() < 1e-26);
    }
}
