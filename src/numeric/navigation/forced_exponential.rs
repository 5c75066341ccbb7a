//! The exponential of a 9-state system forced by scalar carriers, with the
//! carriers' structure kept: Φ = e^{Fd} and the responses to a constant
//! and to cos, sin of wτ and 2wτ, in one scaling and squaring of 9×9
//! blocks instead of dense 18×18 and 27×27 exponentials.
//!
//! The augmented system is x′ = F·x + Σⱼ bⱼ·yⱼ, y′ = (K⊗I₉)·y, written
//! blockwise as M = [[F·d, B], [0, K⊗I₉]], with B = [b₁I, …, b_mI] and K
//! the carriers' m×m generator (m ≤ 5: 1; cos wτ, sin wτ; cos 2wτ,
//! sin 2wτ), all scaled by d. Every power and every product of such
//! matrices keeps the form [[E, G₁ … G_m], [0, L⊗I₉]] (L an m×m matrix of
//! numbers), so a Taylor term costs one 9×9 product (E·F·d) and a squaring
//! 1 + m of them ([[E, G], [0, L]]² = [[E², E·Gⱼ + Σᵢ Gᵢ·Lᵢⱼ], [0, L²]]),
//! where the dense 27×27 exponential costs 27 per step. The arithmetic is
//! the dense one's with the zero blocks left out: the same series, the same
//! ∞-norm scaling to ‖M/2ˢ‖ ≤ 1/2 and the same stopping rule, so the
//! rounding is of the same size (a few hundred ε, see
//! [`exponential`](super::exponential)).
//!
//! ```
//! use rotmod::numeric::navigation::forced_exponential::forced_responses;
//! use rotmod::numeric::navigation::system::Matrix9;
//! // F = 0: Φ = I, W₀ = d·I, W₁ᶜ = sin(wd)/w·I, W₁ˢ = (1 − cos wd)/w·I.
//! let (w, d) = (0.3_f64, 2.0);
//! let (phi, r) = forced_responses(&Matrix9::zeros(), w, d);
//! assert!((phi[(4, 4)] - 1.0).abs() < 1e-15 && (r[0][(2, 2)] - d).abs() < 1e-14);
//! assert!((r[1][(0, 0)] - (w * d).sin() / w).abs() < 1e-14);
//! assert!((r[2][(0, 0)] - (1.0 - (w * d).cos()) / w).abs() < 1e-14);
//! ```

use crate::numeric::navigation::exponential::unit_roundoff;
use crate::numeric::navigation::system::Matrix9;
use crate::numeric::real::scalar::Number;

/// The most carriers: 1, cos wτ, sin wτ, cos 2wτ, sin 2wτ.
const CARRIERS: usize = 5;

/// [[E, G₁ … G_m], [0, L⊗I₉]]: a power, a Taylor term or a sum of them.
#[derive(Clone)]
struct Forced<R: Number> {
    top: Matrix9<R>,
    responses: [Matrix9<R>; CARRIERS],
    carriers: [[R; CARRIERS]; CARRIERS],
}

impl<R: Number> Forced<R> {
    fn identity(m: usize) -> Forced<R> {
        let mut carriers = [[R::zero(); CARRIERS]; CARRIERS];
        for (i, row) in carriers.iter_mut().enumerate().take(m) {
            row[i] = R::one();
        }
        Forced {
            top: Matrix9::identity(),
            responses: [Matrix9::zeros(); CARRIERS],
            carriers,
        }
    }

    /// The ∞-norm of the whole (9 + 9m)-square matrix, as an `f64`.
    fn norm(&self, m: usize) -> f64 {
        let rows = (0..9)
            .map(|i| {
                (0..9)
                    .map(|j| {
                        self.top[(i, j)].to_f64().abs()
                            + self.responses[..m]
                                .iter()
                                .map(|g| g[(i, j)].to_f64().abs())
                                .sum::<f64>()
                    })
                    .sum::<f64>()
            })
            .fold(0.0, f64::max);
        let carriers = self.carriers[..m]
            .iter()
            .map(|row| row[..m].iter().map(|x| x.to_f64().abs()).sum::<f64>())
            .fold(0.0, f64::max);
        rows.max(carriers)
    }

    /// self · next, both of this form (`next`'s coupling B is `coupling`
    /// times I, its carriers' block `generator`): only the non-zero
    /// carrier entries are visited.
    fn times(
        &self,
        top: &Matrix9<R>,
        coupling: &[R; CARRIERS],
        generator: &[[R; CARRIERS]; CARRIERS],
        m: usize,
    ) -> Forced<R> {
        let mut out = Forced {
            top: self.top * top,
            responses: [Matrix9::zeros(); CARRIERS],
            carriers: [[R::zero(); CARRIERS]; CARRIERS],
        };
        for j in 0..m {
            let mut g = if coupling[j] == R::zero() {
                Matrix9::zeros()
            } else {
                self.top * coupling[j]
            };
            for i in 0..m {
                let k = generator[i][j];
                if k != R::zero() {
                    g += self.responses[i] * k;
                }
                for (l, row) in self.carriers.iter().enumerate().take(m) {
                    if row[i] != R::zero() && k != R::zero() {
                        out.carriers[l][j] += row[i] * k;
                    }
                }
            }
            out.responses[j] = g;
        }
        out
    }

    /// self², the squaring of scaling and squaring (1 + m 9×9 products).
    fn square(&self, m: usize) -> Forced<R> {
        let mut out = Forced {
            top: self.top * self.top,
            responses: [Matrix9::zeros(); CARRIERS],
            carriers: [[R::zero(); CARRIERS]; CARRIERS],
        };
        for j in 0..m {
            let mut g = self.top * self.responses[j];
            for i in 0..m {
                let l = self.carriers[i][j];
                if l != R::zero() {
                    g += self.responses[i] * l;
                }
                for k in 0..m {
                    let (a, b) = (self.carriers[k][i], self.carriers[i][j]);
                    if a != R::zero() && b != R::zero() {
                        out.carriers[k][j] += a * b;
                    }
                }
            }
            out.responses[j] = g;
        }
        out
    }
}

/// Φ = e^{F·length} and W₀, W₁ᶜ, W₁ˢ, W₂ᶜ, W₂ˢ of a segment turning at
/// `rate` (see [`segment`](super::segment)): Wₖ = ∫₀ᵈ e^{F(d−τ)}·hₖ(τ) dτ
/// with hₖ = 1, cos wτ, sin wτ, cos 2wτ, sin 2wτ. At `rate` = 0 only the
/// constant carrier is taken, and W₁ᶜ = W₂ᶜ = W₀, W₁ˢ = W₂ˢ = 0.
///
/// **Panics** if F·length or rate·length is not finite (a caller's bug: the
/// navigation's matrices are built from checked settings).
pub fn forced_responses<R: Number>(
    f: &Matrix9<R>,
    rate: R,
    length: R,
) -> (Matrix9<R>, [Matrix9<R>; 5]) {
    let dwell = rate == R::zero();
    let m = if dwell { 1 } else { CARRIERS };
    // The carriers in the order 1, c₁, s₁, c₂, s₂; x is driven by 1, c₁,
    // c₂ (c starts at I, s at 0, so c = cos and s = sin), and c′ = −ν·s,
    // s′ = ν·c.
    let mut coupling = [R::zero(); CARRIERS];
    let mut generator = [[R::zero(); CARRIERS]; CARRIERS];
    coupling[0] = length;
    if !dwell {
        for order in 1..=2 {
            let (c, s) = (2 * order - 1, 2 * order);
            let turn = rate * R::from_f64(order as f64) * length;
            coupling[c] = length;
            generator[c][s] = -turn;
            generator[s][c] = turn;
        }
    }
    let fd = f * length;
    // The responses are linear in the coupling, whose size does not govern
    // the series' convergence (‖F·d‖ and ‖K‖ do): it is scaled down by a
    // power of two (exactly undone at the end) so that it adds at most
    // half to the norm that sets the squarings.
    let target = Forced {
        top: fd,
        responses: [Matrix9::zeros(); CARRIERS],
        carriers: generator,
    }
    .norm(m)
    .max(0.5)
        / (2.0 * m.min(3) as f64);
    let shrink = if length.to_f64().abs() > target {
        2f64.powi(-((length.to_f64().abs() / target).log2().ceil() as i32))
    } else {
        1.0
    };
    let coupling = coupling.map(|b| b * R::from_f64(shrink));
    let whole = Forced {
        top: fd,
        responses: std::array::from_fn(|j| Matrix9::identity() * coupling[j]),
        carriers: generator,
    };
    let size = whole.norm(m);
    assert!(size.is_finite(), "the exponential of a finite matrix");
    // ‖M/2ˢ‖ ≤ 1/2, as `exponential` scales.
    let squarings = if size > 0.5 {
        (size / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let scale = R::from_f64(2f64.powi(-squarings));
    let top = fd * scale;
    let coupling = coupling.map(|b| b * scale);
    let generator = generator.map(|row| row.map(|k| k * scale));
    let mut sum = Forced::identity(m);
    let mut term = Forced::identity(m);
    let tiny = unit_roundoff::<R>() * 1e-3;
    for k in 1..80 {
        let next = term.times(&top, &coupling, &generator, m);
        let inverse = R::one() / R::from_f64(f64::from(k));
        term = Forced {
            top: next.top * inverse,
            responses: next.responses.map(|g| g * inverse),
            carriers: next.carriers.map(|row| row.map(|x| x * inverse)),
        };
        sum.top += term.top;
        for j in 0..m {
            sum.responses[j] += term.responses[j];
            for i in 0..m {
                sum.carriers[j][i] += term.carriers[j][i];
            }
        }
        if term.norm(m) < tiny {
            break;
        }
    }
    for _ in 0..squarings {
        sum = sum.square(m);
    }
    let grow = R::from_f64(1.0 / shrink);
    let g = sum.responses.map(|r| r * grow);
    let responses = if dwell {
        [g[0], g[0], Matrix9::zeros(), g[0], Matrix9::zeros()]
    } else {
        // The response to s(0) = I is that to c = −sin: −Wˢ.
        [g[0], g[1], -g[2], g[3], -g[4]]
    };
    (sum.top, responses)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::navigation::exponential::exponential;
    use nalgebra::DMatrix;

    /// The dense augmented exponentials (18×18 for Φ and W₀, 27×27 per
    /// harmonic), as `segment` took them before this file.
    fn dense(f: &Matrix9<f64>, rate: f64, length: f64) -> (Matrix9<f64>, [Matrix9<f64>; 5]) {
        let block = |e: &DMatrix<f64>, c: usize| Matrix9::from_fn(|i, j| e[(i, 9 * c + j)]);
        let mut a = DMatrix::<f64>::zeros(18, 18);
        for i in 0..9 {
            for j in 0..9 {
                a[(i, j)] = f[(i, j)] * length;
            }
            a[(i, 9 + i)] = length;
        }
        let e = exponential(&a);
        let mut r = [block(&e, 1); 5];
        for m in 1..=2 {
            let turn = rate * m as f64 * length;
            let mut a = DMatrix::<f64>::zeros(27, 27);
            for i in 0..9 {
                for j in 0..9 {
                    a[(i, j)] = f[(i, j)] * length;
                }
                a[(i, 9 + i)] = length;
                a[(9 + i, 18 + i)] = -turn;
                a[(18 + i, 9 + i)] = turn;
            }
            let e27 = exponential(&a);
            r[2 * m - 1] = block(&e27, 1);
            r[2 * m] = -block(&e27, 2);
        }
        (block(&e, 0), r)
    }

    #[test]
    fn the_structured_exponential_is_the_dense_one() {
        // The loop's F (closed, 50.45°, vertical open) and turns of 10 s
        // at ±0.314 rad/s: each block within 1e-12 of the dense
        // exponentials' (both f64, a few hundred roundings apart, measured
        // 4e-15 to 1.7e-14); over a resonant 5400 s, ‖F·d‖ ≈ 5e4 takes 17
        // squarings, each side off by about 2¹⁷·u ≈ 1.5e-11: 1e-10.
        let nav = crate::model::navigation::Navigation {
            latitude: Some(50.45),
            vertical: crate::model::navigation::Vertical::Open,
            ..Default::default()
        };
        let f = crate::numeric::navigation::system::state_matrix(
            &nav,
            &nalgebra::Vector3::new(0.0, 9.80665, 0.0),
        );
        for (rate, length, tolerance) in [
            (0.314, 10.0, 1e-12),
            (-0.314, 10.0, 1e-12),
            (1.2e-3, 5400.0, 1e-10),
        ] {
            let (phi, r) = forced_responses(&f, rate, length);
            let (want_phi, want) = dense(&f, rate, length);
            let gap = |a: &Matrix9<f64>, b: &Matrix9<f64>| (a - b).norm() / b.norm();
            let g = gap(&phi, &want_phi);
            assert!(g < tolerance, "Φ at {rate}: {g:e}");
            for k in 0..5 {
                let g = gap(&r[k], &want[k]);
                assert!(g < tolerance, "W{k} at {rate}: {g:e}");
            }
        }
        // A dwell: the constant carrier only.
        let (phi, r) = forced_responses(&f, 0.0, 5.0);
        let (want_phi, want) = dense(&f, 0.0, 5.0);
        assert!((phi - want_phi).norm() < 1e-12 * want_phi.norm());
        assert!((r[0] - want[0]).norm() < 1e-12 * want[0].norm());
        assert_eq!(
            (r[1], r[2], r[3], r[4]),
            (r[0], Matrix9::zeros(), r[0], Matrix9::zeros())
        );
    }
}
