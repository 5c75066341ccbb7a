//! The maximum of |f(t)| over an interval, for an error that is a
//! polynomial in t plus harmonics of the platform rate: on a rotating
//! platform the value at T is a phase snapshot, the maximum is what a
//! navigator sees.
//!
//! ```
//! use rotmod::numeric::forms::maximum::maximum_abs;
//! let m = maximum_abs(&|t: f64| t.sin(), 0.0, 10.0, 1.0);
//! assert!((m.value - 1.0).abs() < 1e-12);
//! assert!((m.time.sin().abs() - 1.0).abs() < 1e-12); // at a peak of |sin|
//! ```

use std::f64::consts::TAU;

/// Samples per platform period in the coarse scan: enough to bracket the
/// largest peak of a sum of harmonics at ω and 2ω.
pub const SAMPLES_PER_PERIOD: f64 = 64.0;

/// The fewest samples of the coarse scan, whatever the rate (a static run
/// is a polynomial in t: its maximum is at an end or a turning point).
pub const MIN_SAMPLES: f64 = 4096.0;

/// Golden-section steps refining the bracket: 0.618⁶⁰ ≈ 3e-13 of its width.
const REFINEMENTS: usize = 60;

/// Where |f| is largest, and its value there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Maximum {
    /// max |f(t)| over the interval.
    pub value: f64,
    /// The t at which it occurs.
    pub time: f64,
}

/// max over t ∈ [from, to] of |f(t)| for a platform turning at `rate`
/// rad/s: a scan at [`SAMPLES_PER_PERIOD`] (at least [`MIN_SAMPLES`] in
/// all), then a golden-section refinement in the bracket of the best sample.
pub fn maximum_abs(f: &dyn Fn(f64) -> f64, from: f64, to: f64, rate: f64) -> Maximum {
    let [m] = maximum_abs_each(&|t| [f(t)], &|_, t| f(t), from, to, rate);
    m
}

/// The maximum of |f_c| over [from, to] for each of N components at once,
/// the same numbers as [`maximum_abs`] of each component alone: one coarse
/// scan evaluates `all` (every component at t) once per sample, and each
/// component's golden-section refinement evaluates `one(c, t)`, which must
/// equal `all(t)[c]` bit for bit.
///
/// ```
/// use rotmod::numeric::forms::maximum::{maximum_abs, maximum_abs_each};
/// let all = |t: f64| [t.sin(), 2.0 * t.cos()];
/// let each = maximum_abs_each(&all, &|c, t| all(t)[c], 0.0, 10.0, 1.0);
/// assert_eq!(each[0], maximum_abs(&|t| t.sin(), 0.0, 10.0, 1.0));
/// assert_eq!(each[1], maximum_abs(&|t| 2.0 * t.cos(), 0.0, 10.0, 1.0));
/// ```
pub fn maximum_abs_each<const N: usize>(
    all: &dyn Fn(f64) -> [f64; N],
    one: &dyn Fn(usize, f64) -> f64,
    from: f64,
    to: f64,
    rate: f64,
) -> [Maximum; N] {
    let span = (to - from).max(0.0);
    let periods = if rate > 0.0 { span * rate / TAU } else { 0.0 };
    let samples = (periods * SAMPLES_PER_PERIOD).ceil().max(MIN_SAMPLES);
    // A count of samples far beyond any run's need is capped, not wrapped.
    let n = if samples < 1e9 {
        samples as usize
    } else {
        1_000_000_000
    };
    let step = span / n as f64;
    let at = |k: usize| from + k as f64 * step;
    // Per component, the first sample of the largest |f| (NaN never wins).
    let mut best = [(0usize, f64::MIN); N];
    for k in 0..=n {
        let values = all(at(k));
        for (b, v) in best.iter_mut().zip(values) {
            if v.abs() > b.1 {
                *b = (k, v.abs());
            }
        }
    }
    std::array::from_fn(|c| {
        let f = |t: f64| one(c, t);
        let best = best[c].0;
        let (mut lo, mut hi) = (at(best.saturating_sub(1)), at(best + 1).min(to));
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..REFINEMENTS {
            let (a, b) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if f(a).abs() > f(b).abs() {
                hi = b
            } else {
                lo = a
            }
        }
        let (sampled, refined) = (at(best), (lo + hi) / 2.0);
        if f(refined).abs() > f(sampled).abs() {
            Maximum {
                value: f(refined).abs(),
                time: refined,
            }
        } else {
            Maximum {
                value: f(sampled).abs(),
                time: sampled,
            }
        }
    })
}
