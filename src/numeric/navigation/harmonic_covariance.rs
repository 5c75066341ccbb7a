//! The covariance map of ẏ = A·y + (white noise of diffusion Q(τ)) over
//! [0, d], A constant and Q(τ) a sum of harmonics, by doubling.
//!
//! The map is Σ ↦ Φ·Σ·Φᵀ + S with Φ = e^{Ad} and
//!
//! $$S = \int_0^d e^{A(d-\tau)}\,Q(\tau)\,e^{A^\mathsf{T}(d-\tau)}\,d\tau.$$
//!
//! A harmonic Q_c cos ντ + Q_s sin ντ is Re[Q̂·e^{iντ}], Q̂ = Q_c − i·Q_s,
//! and its part of S is Re Z(d), with Z(h) = ∫₀ʰ e^{A(h−τ)}Q̂e^{Aᵀ(h−τ)}e^{iντ}dτ.
//! Splitting [0, 2h] at h gives
//!
//! $$Z(2h) = \Phi(h)\,Z(h)\,\Phi(h)^\mathsf{T} + e^{i\nu h}\,Z(h),\qquad \Phi(2h) = \Phi(h)^2,$$
//!
//! so Z(d) is Z(d/2ˢ) doubled s times, and Z(h) for a short h is the
//! series e^{iνh}·Σₖ hᵏ⁺¹/(k+1)!·Lᵏ(Q̂), L(X) = AX + XAᵀ − iνX, with
//! (2‖A‖ + |ν|)·h ≤ 1/2 so that its terms fall by at least half each step.
//! Nothing divides by ν (a dwell, a slow turn and resonance take the same
//! path), every step adds positive semi-definite parts for ν = 0 (no
//! cancellation such as Van Loan's e^{−Aᵀs}·e^{Aᵀd} on a bias's decay),
//! and each doubling costs 1 + 2 + 4 per harmonic n×n products, where a
//! dense Van Loan exponential of size 3n costs 27 per squaring.
//!
//! ```
//! use nalgebra::DMatrix;
//! use rotmod::numeric::navigation::harmonic_covariance::{Harmonic, covariance_map};
//! // A random walk ẏ = w of density q: S = q·d.
//! let q = DMatrix::from_element(1, 1, 2.0_f64);
//! let constant = Harmonic { frequency: 0.0, cosine: q, sine: DMatrix::zeros(1, 1) };
//! let (phi, s) = covariance_map(&DMatrix::zeros(1, 1), &[constant], 3.0);
//! assert_eq!((phi[(0, 0)], s[(0, 0)]), (1.0, 6.0));
//! ```

use nalgebra::DMatrix;

use crate::numeric::navigation::exponential::{exponential, unit_roundoff};
use crate::numeric::real::scalar::Number;

/// One harmonic of the diffusion: Q_c·cos ντ + Q_s·sin ντ (ν = 0: Q_c).
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonic<R: Number> {
    /// ν, rad/s.
    pub frequency: R,
    /// Q_c (symmetric).
    pub cosine: DMatrix<R>,
    /// Q_s (symmetric; ignored at ν = 0).
    pub sine: DMatrix<R>,
}

fn largest<R: Number>(m: &DMatrix<R>) -> f64 {
    m.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max)
}

/// The ∞-norm, as an `f64`.
fn norm<R: Number>(a: &DMatrix<R>) -> f64 {
    a.row_iter()
        .map(|r| r.iter().map(|x| x.to_f64().abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// X + Xᵀ of X = A·Y: A·Y + Y·Aᵀ for a symmetric Y, in one product.
fn sandwich_sum<R: Number>(a: &DMatrix<R>, y: &DMatrix<R>) -> DMatrix<R> {
    let x = a * y;
    &x + x.transpose()
}

/// Z = zr + i·zi (zi = None: real).
struct Complex<R: Number> {
    real: DMatrix<R>,
    imaginary: Option<DMatrix<R>>,
}

impl<R: Number> Complex<R> {
    /// e^{iθ}·self, θ given by its cos and sin.
    fn rotated(&self, (c, s): (R, R)) -> Complex<R> {
        let zero = DMatrix::zeros(self.real.nrows(), self.real.ncols());
        let zi = self.imaginary.as_ref().unwrap_or(&zero);
        Complex {
            real: &self.real * c - zi * s,
            imaginary: Some(&self.real * s + zi * c),
        }
    }
}

/// The series of Z(h) for (2‖A‖ + |ν|)·h ≤ 1/2 (see the module).
fn short_response<R: Number>(a: &DMatrix<R>, part: &Harmonic<R>, h: R) -> Complex<R> {
    let nu = part.frequency;
    let oscillates = nu != R::zero();
    let mut term = Complex {
        real: &part.cosine * h,
        imaginary: oscillates.then(|| -(&part.sine * h)),
    };
    let first = largest(&term.real).max(term.imaginary.as_ref().map_or(0.0, largest));
    let mut sum = Complex {
        real: term.real.clone(),
        imaginary: term.imaginary.clone(),
    };
    let tiny = unit_roundoff::<R>() * 1e-3 * first;
    for k in 1..80 {
        let step = h / R::from_f64(f64::from(k + 1));
        // L(X) = AX + XAᵀ − iνX, on each part of X.
        let real = sandwich_sum(a, &term.real);
        let next = match &term.imaginary {
            Some(zi) => Complex {
                real: (real + zi * nu) * step,
                imaginary: Some((sandwich_sum(a, zi) - &term.real * nu) * step),
            },
            None => Complex {
                real: real * step,
                imaginary: None,
            },
        };
        term = next;
        sum.real += &term.real;
        if let (Some(s), Some(t)) = (sum.imaginary.as_mut(), term.imaginary.as_ref()) {
            *s += t;
        }
        let size = largest(&term.real).max(term.imaginary.as_ref().map_or(0.0, largest));
        if size <= tiny {
            break;
        }
    }
    if oscillates {
        sum.rotated((nu * h).cos_sin())
    } else {
        sum
    }
}

/// (Φ, S) of A over `length` s under the diffusion Σ `harmonics`.
///
/// **Panics** if A·length is not finite (a caller's bug).
pub fn covariance_map<R: Number>(
    a: &DMatrix<R>,
    harmonics: &[Harmonic<R>],
    length: R,
) -> (DMatrix<R>, DMatrix<R>) {
    let n = a.nrows();
    let fastest = harmonics
        .iter()
        .map(|p| p.frequency.to_f64().abs())
        .fold(0.0, f64::max);
    let size = (2.0 * norm(a) + fastest) * length.to_f64().abs();
    assert!(size.is_finite(), "the covariance map of a finite system");
    let doublings = if size > 0.5 {
        (size / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let mut h = length * R::from_f64(2f64.powi(-doublings));
    let mut phi = exponential(&(a * h));
    let mut parts: Vec<(R, Complex<R>)> = harmonics
        .iter()
        .filter(|p| largest(&p.cosine) > 0.0 || largest(&p.sine) > 0.0)
        .map(|p| (p.frequency, short_response(a, p, h)))
        .collect();
    for _ in 0..doublings {
        let phi_t = phi.transpose();
        for (nu, z) in parts.iter_mut() {
            let carried = |x: &DMatrix<R>| &phi * x * &phi_t;
            let shifted = if *nu == R::zero() {
                Complex {
                    real: z.real.clone(),
                    imaginary: None,
                }
            } else {
                z.rotated((*nu * h).cos_sin())
            };
            *z = Complex {
                real: carried(&z.real) + shifted.real,
                imaginary: match (&z.imaginary, shifted.imaginary) {
                    (Some(zi), Some(si)) => Some(carried(zi) + si),
                    (None, si) => si,
                    (Some(zi), None) => Some(carried(zi)),
                },
            };
        }
        phi = &phi * &phi;
        h += h;
    }
    let mut added = DMatrix::<R>::zeros(n, n);
    for (_, z) in &parts {
        added += &z.real;
    }
    let added = (&added + added.transpose()) * R::from_f64(0.5);
    (phi, added)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decaying_state_under_a_harmonic_diffusion() {
        // ẏ = −y/τ + w, Q(t) = q(1 + cos νt): S = q∫₀ᵈ e^{−2(d−t)/τ}(1 + cos νt)dt,
        // by hand: with a = 2/τ, q[(1 − e^{−ad})/a + (a cos νd + ν sin νd
        // − a e^{−ad})/(a² + ν²)]. f64, a few tens of doublings: 1e-13.
        let (tau, nu, d, q) = (300.0_f64, 0.314, 1000.0, 3.0);
        let a = DMatrix::from_element(1, 1, -1.0 / tau);
        let parts = [
            Harmonic {
                frequency: 0.0,
                cosine: DMatrix::from_element(1, 1, q),
                sine: DMatrix::zeros(1, 1),
            },
            Harmonic {
                frequency: nu,
                cosine: DMatrix::from_element(1, 1, q),
                sine: DMatrix::zeros(1, 1),
            },
        ];
        let (phi, s) = covariance_map(&a, &parts, d);
        let k = 2.0 / tau;
        let want = q
            * ((1.0 - (-k * d).exp()) / k
                + (k * (nu * d).cos() + nu * (nu * d).sin() - k * (-k * d).exp())
                    / (k * k + nu * nu));
        assert!(
            ((s[(0, 0)] - want) / want).abs() < 1e-13,
            "{} vs {want}",
            s[(0, 0)]
        );
        assert!((phi[(0, 0)] - (-d / tau).exp()).abs() < 1e-14);
        // Q_s sin νt alone: q∫e^{−a(d−t)} sin νt dt = q(a sin νd − ν cos νd + ν e^{−ad})/(a² + ν²).
        let sine = [Harmonic {
            frequency: nu,
            cosine: DMatrix::zeros(1, 1),
            sine: DMatrix::from_element(1, 1, q),
        }];
        let (_, s) = covariance_map(&a, &sine, d);
        let want = q * (k * (nu * d).sin() - nu * (nu * d).cos() + nu * (-k * d).exp())
            / (k * k + nu * nu);
        assert!(
            (s[(0, 0)] - want).abs() < 1e-13 * q / k,
            "{} vs {want}",
            s[(0, 0)]
        );
    }
}
