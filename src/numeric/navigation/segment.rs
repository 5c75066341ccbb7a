//! A segment's map x ↦ Φ·x + g in closed form: for F and a segment of
//! length d turning at w, the responses
//!
//! $$\Phi = e^{Fd},\quad W_0 = \int_0^d e^{F(d-\tau)}d\tau,\quad
//! W_m^{c,s} = \int_0^d e^{F(d-\tau)}\,(\cos, \sin)(m w\tau)\,d\tau\ (m = 1, 2)$$
//!
//! are blocks of the exponential of an augmented system: x′ = F·x + c,
//! c′ = −mw·s, s′ = mw·c (c, s each 9×9 identities at the start). This is
//! the harmonic solve (F − imwI)⁻¹ written so that it has no singularity
//! (taken blockwise, one exponential for all five responses:
//! [`forced_exponential`](crate::numeric::navigation::forced_exponential)):
//! at resonance (mw an eigenvalue of F, ω = ω_s) and at w → 0 the same
//! exponential is taken, and nothing divides by mw − ν. The responses
//! depend on (F, w, d) only, so a schedule computes them once per shape;
//! each segment then costs five 9×9 products with its own harmonics
//! ([`forcing`](crate::numeric::navigation::forcing)).

use nalgebra::SVector;

use crate::numeric::navigation::forced_exponential::forced_responses;
use crate::numeric::navigation::forcing::Harmonics;
use crate::numeric::navigation::system::Matrix9;
use crate::numeric::real::scalar::Number;

/// x ↦ Φ·x + g.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AffineMap<R: Number> {
    /// Φ.
    pub transition: Matrix9<R>,
    /// g.
    pub offset: SVector<R, 9>,
}

impl<R: Number> AffineMap<R> {
    /// x ↦ x.
    pub fn identity() -> AffineMap<R> {
        AffineMap {
            transition: Matrix9::identity(),
            offset: SVector::zeros(),
        }
    }

    /// This map, then `next`.
    pub fn then(&self, next: &AffineMap<R>) -> AffineMap<R> {
        AffineMap {
            transition: next.transition * self.transition,
            offset: next.transition * self.offset + next.offset,
        }
    }

    /// This map applied `n` times, by squaring (2·log₂ n compositions).
    pub fn power(&self, mut n: u64) -> AffineMap<R> {
        let mut out = AffineMap::identity();
        let mut square = *self;
        while n > 0 {
            if n & 1 == 1 {
                out = out.then(&square);
            }
            n >>= 1;
            if n > 0 {
                square = square.then(&square);
            }
        }
        out
    }

    /// Φ·x + g.
    pub fn apply(&self, x: &SVector<R, 9>) -> SVector<R, 9> {
        self.transition * x + self.offset
    }
}

/// The responses of one shape (w, d): Φ, W₀, W₁ᶜ, W₁ˢ, W₂ᶜ, W₂ˢ.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeResponse<R: Number> {
    /// w, rad/s.
    pub rate: R,
    /// d, s.
    pub length: R,
    /// e^{Fd}.
    pub transition: Matrix9<R>,
    /// W₀, W₁ᶜ, W₁ˢ, W₂ᶜ, W₂ˢ (W₀, W₀, 0, W₀, 0 at w = 0).
    pub responses: [Matrix9<R>; 5],
}

impl<R: Number> ShapeResponse<R> {
    /// The responses of F over `length` s turning at `rate` rad/s.
    pub fn new(f: &Matrix9<R>, rate: R, length: R) -> ShapeResponse<R> {
        let (transition, responses) = forced_responses(f, rate, length);
        ShapeResponse {
            rate,
            length,
            transition,
            responses,
        }
    }

    /// The map of a segment of this shape with the forcing `forcing`.
    pub fn map(&self, forcing: &Harmonics<R>) -> AffineMap<R> {
        let mut offset = SVector::<R, 9>::zeros();
        for (w, h) in self.responses.iter().zip(forcing) {
            offset += w * h;
        }
        AffineMap {
            transition: self.transition,
            offset,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_resonant_oscillator_has_its_secular_response() {
        // x'' = −ν²x + cos(ντ) (the Schuler channel forced at ω = ω_s), as
        // the 9-state system with only (δV_x, δS_x) coupled: from rest,
        // x(d) = d·sin(νd)/(2ν). No division by ω − ν anywhere; f64 to
        // 1e-12 relative (a few hundred roundings).
        let nu = 1.2e-3;
        let mut f = Matrix9::<f64>::zeros();
        f[(3, 6)] = -nu * nu;
        f[(6, 3)] = 1.0;
        let d = 5400.0;
        let shape = ShapeResponse::new(&f, nu, d);
        let mut h: Harmonics<f64> = [SVector::zeros(); 5];
        h[1][3] = 1.0;
        let x = shape.map(&h).apply(&SVector::zeros());
        let want = d * (nu * d).sin() / (2.0 * nu);
        assert!(((x[6] - want) / want).abs() < 1e-12, "{} vs {want}", x[6]);
    }

    #[test]
    fn a_power_is_repeated_composition() {
        // A map with a rotation in (0, 1) and an offset: 7 applications by
        // squaring against one by one; f64 of order-one numbers: 1e-14.
        let mut m = AffineMap::<f64>::identity();
        m.transition[(0, 0)] = 0.6;
        m.transition[(0, 1)] = -0.8;
        m.transition[(1, 0)] = 0.8;
        m.transition[(1, 1)] = 0.6;
        m.offset[0] = 1.0;
        m.offset[5] = 2.0;
        let mut x = SVector::<f64, 9>::zeros();
        for _ in 0..7 {
            x = m.apply(&x);
        }
        let y = m.power(7).apply(&SVector::zeros());
        assert!((x - y).norm() < 1e-14);
    }
}
