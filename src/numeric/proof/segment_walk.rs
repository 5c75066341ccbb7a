//! The proof's one walk over the segments of a cycle: the moments
//! ∫τ^i·f(τ) dτ, i below a given count, of an integrand f over [0, upto]
//! of cycle 0, τ from the cycle's start. The accelerometers' quadrature
//! (ΔA_P) and the gyro channel's (C₀ᵀ·Δω_O) both integrate through it.
//!
//! **Nodes per segment.** The integrand has kinks at segment boundaries,
//! so each segment gets its own rule: a dwell is constant (its moments are
//! exact from one value), a turn is a trigonometric polynomial of degree 2
//! in θ and gets [`NODES`] = 24 nodes per piece of at most 360°, the bound
//! [`NODES`] states for a period (below double-double's rounding). A run
//! that ends mid-segment integrates the part of it that was run.

use crate::numeric::proof::quadrature::{NODES, gauss_legendre};
use crate::numeric::real::scalar::Number;

/// A segment as the walk sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Span<R> {
    /// Start, s from the cycle's start.
    pub start: R,
    /// Length, s.
    pub length: R,
    /// |angle| turned over the whole segment, in revolutions (each caller
    /// divides its own unit by its own full turn, so 360° is 1 exactly);
    /// `None` for a dwell.
    pub turns: Option<f64>,
}

/// Walks `spans` (in order, from the cycle's start) up to `upto` s:
/// `visit(j, local, weights)` is called at local time `local` of span `j`
/// with the weights of the `powers` moments there, `weights[i]` the
/// weight of τ^i·f(local); their sum over the calls is ∫₀^upto τ^i·f.
/// A dwell gets one call at local 0 with its exact weights.
pub(crate) fn walk<R: Number>(
    spans: impl IntoIterator<Item = Span<R>>,
    upto: R,
    powers: usize,
    mut visit: impl FnMut(usize, R, &[R]),
) {
    let rule = gauss_legendre::<R>(NODES);
    let half = R::from_f64(0.5);
    let mut weights = vec![R::zero(); powers];
    for (j, span) in spans.into_iter().enumerate() {
        if span.start >= upto {
            break;
        }
        let left = upto - span.start;
        let run = if left < span.length {
            left
        } else {
            span.length
        };
        match span.turns {
            None => {
                // ∫_a^{a+L} τ^i dτ = Σ_m C(i, m)·a^{i−m}·L^{m+1}/(m + 1):
                // positive terms, no cancellation of a^{i+1} against
                // (a + L)^{i+1} far into a long cycle.
                for (i, w) in weights.iter_mut().enumerate() {
                    let mut sum = R::zero();
                    let mut binomial = 1.0;
                    for m in 0..=i {
                        let a = power(span.start, i - m);
                        let l = power(run, m + 1);
                        sum += a * l * R::from_f64(binomial) / R::from_f64(m as f64 + 1.0);
                        binomial = binomial * (i - m) as f64 / (m as f64 + 1.0);
                    }
                    *w = sum;
                }
                visit(j, R::zero(), &weights);
            }
            Some(turns) => {
                let part = turns * (run / span.length).to_f64();
                let pieces = part.ceil().max(1.0) as usize;
                let piece = run / R::from_f64(pieces as f64);
                for p in 0..pieces {
                    let from = R::from_f64(p as f64) * piece;
                    for &(x, w) in &rule {
                        let local = from + (x + R::one()) * half * piece;
                        let tau = span.start + local;
                        let mut weight = w * half * piece;
                        for slot in weights.iter_mut() {
                            *slot = weight;
                            weight *= tau;
                        }
                        visit(j, local, &weights);
                    }
                }
            }
        }
    }
}

/// x^n by repeated products (n is small: a moment's order).
fn power<R: Number>(x: R, n: usize) -> R {
    (0..n).fold(R::one(), |acc, _| acc * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_moments_of_one_are_those_of_tau() {
        // f = 1 over a dwell [0, 2] and a turn [2, 5] of 1.5 turns, run to
        // 4.5: ∫τ^i = 4.5^{i+1}/(i+1). The rule integrates polynomials of
        // degree ≤ 47 exactly, so to a few roundings (1e-14 relative).
        let spans = [
            Span {
                start: 0.0,
                length: 2.0,
                turns: None,
            },
            Span {
                start: 2.0,
                length: 3.0,
                turns: Some(1.5),
            },
        ];
        let mut sums = [0.0; 3];
        walk(spans, 4.5, 3, |_, _, w| {
            for i in 0..3 {
                sums[i] += w[i];
            }
        });
        for (i, s) in sums.iter().enumerate() {
            let exact = 4.5f64.powi(i as i32 + 1) / (i as f64 + 1.0);
            assert!((s - exact).abs() < 1e-14 * exact, "{i}: {s} vs {exact}");
        }
    }

    #[test]
    fn a_dwell_is_visited_once_and_nothing_past_the_end() {
        let spans = [
            Span {
                start: 0.0,
                length: 1.0,
                turns: None,
            },
            Span {
                start: 1.0,
                length: 1.0,
                turns: Some(0.2),
            },
        ];
        let mut calls = Vec::new();
        walk(spans, 1.0, 1, |j, local, _| calls.push((j, local)));
        assert_eq!(calls, vec![(0, 0.0)]);
    }
}
