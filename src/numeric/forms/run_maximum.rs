//! The maximum of each |error| over a whole run [0, T], for any T, from one
//! period's forms and the growth law, without a grid over the run.
//!
//! Over a period P after which the platform is back where it started (one
//! turn 2π/ω of continuous rotation; a schedule's super-cycle), the
//! integrand repeats, so at t = nP + r (0 ≤ r ≤ P)
//!
//! $$ ΔV(t) = g_V(r) + n·V_P, \qquad
//!    ΔS(t) = g_S(r) + n·S_P + P·n(n−1)/2·V_P + n·V_P·r, $$
//!
//! with g the errors of the first period and V_P, S_P its end values (see
//! [`ScheduleForms`](crate::numeric::forms::schedule::ScheduleForms)). For a
//! fixed r, ΔV is affine in n and ΔS quadratic, A·n² + B(r)·n + g_S(r) with
//! A = P·V_P/2 and B(r) = S_P − P·V_P/2 + V_P·r: |ΔV| is largest in the first
//! or the last whole period, |ΔS| there or next to the vertex
//! n*(r) = −B(r)/(2A), which moves by exactly one period as r runs over
//! [0, P]. So at most five whole periods can hold the maximum (the first,
//! the last, up to three at the vertex), plus the partial period that ends
//! the run; each is searched over its r alone.
//!
//! With the gyros, ψ(nP + r) = ψ_c(r) + n·ψ_P, so ΔV gains
//! W = ψ_P × A_P more each period (W = 0 without them):
//!
//! $$ ΔV(t) = g_V(r) + n·V_P + (P·n(n−1)/2 + n·r)·W, $$
//! $$ ΔS(t) = g_S(r) + n·S_P + P·n(n−1)/2·V_P + n·V_P·r
//!    + (P²·n(n−1)(2n−1)/12 + P·r·n(n−1)/2 + n·r²/2)·W. $$
//!
//! In u = n + r/P the derivatives in n do not depend on r:
//! ∂ΔV/∂n = P·W·u + V_P − P·W/2 and
//! ∂ΔS/∂n = P²W/2·u² + (P·V_P − P²W/2)·u + S_P − P·V_P/2 + P²W/12,
//! so each critical u* (at most two) gives the whole periods
//! n ∈ [u* − 1, u*], one more each side, as the vertex does.
//!
//! One period's search: each segment (its piece of the period, on which the
//! errors are smooth) is sampled at [`SAMPLES_PER_TURN`] per turn of its
//! fastest harmonic (at least [`MIN_SEGMENT_SAMPLES`], both ends included,
//! so a kink between segments is a sample), and every sampled local maximum
//! within [`REFINE_MARGIN`] of the period's best is refined by golden
//! section to 0.618⁶⁰ ≈ 3e-13 of its two-sample bracket. Near a smooth
//! maximum the value is quadratic in the time's error, so the value found
//! is the forms' maximum to f64 rounding; the time is to about 1e-13 of a
//! sample step. Equal maxima (within [`TIE`] relative) are reported at
//! their first time; a component whose drift is exactly 0 (its periodic
//! part alone) reaches its maximum again every period, and says so.
//!
//! ```
//! use rotmod::Platform;
//! use rotmod::model::frames::{Model, AngleTreatment};
//! use rotmod::algebra::symbol::{Axis, Var};
//! use rotmod::numeric::forms::schedule::PlatformForms;
//! use rotmod::model::sources::Source;
//! use rotmod::model::symbols::acceleration;
//! use rotmod::numeric::forms::run_maximum::run_maxima;
//! let forms = PlatformForms::new(&Platform::Continuous(0.63), Model::Paper,
//!     AngleTreatment::Exact, 0.0).unwrap();
//! let value = |v: &Var| Some(match v {
//!     v if *v == Source::Bias.at(Axis::X) => 0.023,
//!     v if *v == acceleration(Axis::Y) => 9.81,
//!     _ => 0.0,
//! });
//! // A year, 5e6 periods: no grid over the run.
//! let m = run_maxima(&forms, &value, 3.15e7).unwrap();
//! // dV_x = 0.023·sin(ωt)/ω: its peak 0.023/0.63 first after a quarter turn.
//! assert!((m[0].value - 0.023 / 0.63).abs() < 1e-15);
//! assert!((m[0].time - std::f64::consts::FRAC_PI_2 / 0.63).abs() < 1e-6);
//! assert!(m[0].repeats_every.is_some());
//! ```

use crate::algebra::symbol::Var;
use crate::numeric::forms::schedule::{ErrorVectors, PlatformForms};
use crate::numeric::real::dd::DoubleDouble;

/// Samples per turn of a segment's fastest harmonic (within 0.5 % of a peak).
pub const SAMPLES_PER_TURN: f64 = 64.0;

/// The fewest samples of one segment (a dwell: a polynomial of low degree).
pub const MIN_SEGMENT_SAMPLES: f64 = 64.0;

/// Sampled maxima within this of a period's best are refined (10 × 0.5 %).
pub const REFINE_MARGIN: f64 = 0.05;

/// Maxima this close (relative) are one, reported at their first time.
pub const TIE: f64 = 1e-12;

/// The most samples of one period (about 2 s of one core, release): refused past it.
pub const MAX_PERIOD_SAMPLES: f64 = 4e6;

/// Golden-section steps: 0.618⁶⁰ ≈ 3e-13 of the bracket.
const REFINEMENTS: usize = 60;

/// Where |error| is largest over [0, T], and whether it comes back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunMaximum {
    /// max |error(t)| over [0, T].
    pub value: f64,
    /// The first t at which it is reached, s.
    pub time: f64,
    /// `Some(P)`: periodic (drift exactly 0), reached again every P s.
    pub repeats_every: Option<f64>,
}

/// Why the maximum over the run was not computed.
#[derive(Clone, Copy, Debug, thiserror::Error, PartialEq)]
pub enum RunMaximumError {
    /// A value the forms need is missing.
    #[error("a value of the model is missing")]
    MissingValue,
    /// The schedule's exact forms are refused (for their size, or a cycle
    /// that never returns to C = I), and the double-double quadrature
    /// gives the values at T only.
    #[error(
        "the schedule's exact forms are refused, and the quadrature gives the values at T only"
    )]
    ByQuadrature,
    /// One period needs more samples than [`MAX_PERIOD_SAMPLES`].
    #[error(
        "one period of {period:.6e} s would take {samples:.3e} samples (its turns at {frequency:.3e} rad/s), more than the {limit:e} the search takes"
    )]
    TooManySamples {
        /// The period, s.
        period: f64,
        /// The samples it would take.
        samples: f64,
        /// Its fastest harmonic, rad/s.
        frequency: f64,
        /// [`MAX_PERIOD_SAMPLES`].
        limit: f64,
    },
}

/// One smooth piece of the period: start, length, fastest frequency.
pub(crate) struct Piece {
    pub(crate) start: f64,
    pub(crate) length: f64,
    pub(crate) frequency: f64,
}

/// A run as one period's errors and the drift law.
pub(crate) struct Periodic<'a> {
    /// P; `None` for a static platform (no period: one piece, the run).
    pub(crate) period: Option<DoubleDouble>,
    /// V_P, S_P: the errors at the end of the first period.
    pub(crate) drift: ErrorVectors,
    /// W = ψ_P × A_P, m/s²: ΔV's increment per period grows by P·W each
    /// period (the gyros' ψ drifts by ψ_P a period); zero without gyros.
    pub(crate) growth: [f64; 3],
    pub(crate) pieces: Vec<Piece>,
    /// The first period's errors, piece j at local time τ.
    pub(crate) errors: Box<dyn Fn(usize, f64) -> [f64; 6] + 'a>,
    /// Component c of `errors` at piece j, τ alone, the same number bit
    /// for bit, where the forms can give one for less than six (the
    /// refinement evaluates one component thousands of times); `None`:
    /// `errors`' c-th.
    pub(crate) component: Option<Component<'a>>,
}

/// Component c of a [`Periodic`]'s errors at piece j, local time τ:
/// `(j, c, τ)`.
pub(crate) type Component<'a> = Box<dyn Fn(usize, usize, f64) -> f64 + 'a>;

impl Periodic<'_> {
    /// Component `c` of the first period's errors at piece `j`, τ.
    pub(crate) fn error_component(&self, j: usize, c: usize, tau: f64) -> f64 {
        match &self.component {
            Some(component) => component(j, c, tau),
            None => (self.errors)(j, tau)[c],
        }
    }
}

/// max |ΔV_x|, |ΔV_y|, |ΔV_z|, |ΔS_x|, |ΔS_y|, |ΔS_z| over [0, `duration`]
/// for the platform's forms and the error values given by `value` (see the
/// module docs for the method and its accuracy). A non-finite error is
/// returned as the maximum, at its time, for the caller to explain.
pub fn run_maxima(
    forms: &PlatformForms,
    value: &dyn Fn(&Var) -> Option<f64>,
    duration: f64,
) -> Result<[RunMaximum; 6], RunMaximumError> {
    search(&periodic(forms, value, duration)?, duration)
}

/// The run of `forms` under `value` as one period's errors and the drift
/// law (a static platform: one piece, the whole `duration`).
pub(crate) fn periodic<'a>(
    forms: &'a PlatformForms,
    value: &'a dyn Fn(&Var) -> Option<f64>,
    duration: f64,
) -> Result<Periodic<'a>, RunMaximumError> {
    let with_pi = |v: &Var| match v {
        Var::Pi => Some(std::f64::consts::PI),
        other => value(other),
    };
    match forms {
        PlatformForms::Continuous {
            shape,
            rate,
            whole_periods,
            ..
        } => {
            let bound = std::rc::Rc::new(
                shape
                    .bind(&nalgebra::Matrix3::identity(), *rate, &with_pi)
                    .ok_or(RunMaximumError::MissingValue)?,
            );
            let rate = rate.abs();
            let turn = DoubleDouble::tau() / DoubleDouble::from(rate);
            let period = (rate > 0.0 && turn.leading().is_finite()).then_some(turn);
            let length = period.map_or(duration, DoubleDouble::leading);
            let drift = match period {
                Some(p) => {
                    let at = |v: &Var| match v {
                        Var::Time => Some(p.leading()),
                        Var::Rate => Some(rate),
                        other => with_pi(other),
                    };
                    let mut end = [0.0; 6];
                    for (e, form) in end.iter_mut().zip(whole_periods.iter()) {
                        *e = form.eval(&at).ok_or(RunMaximumError::MissingValue)?;
                    }
                    ([end[0], end[1], end[2]], [end[3], end[4], end[5]])
                }
                None => ([0.0; 3], [0.0; 3]),
            };
            let periodic = Periodic {
                period,
                drift,
                growth: [0.0; 3],
                pieces: vec![Piece {
                    start: 0.0,
                    length,
                    frequency: bound.fastest_frequency(),
                }],
                errors: Box::new({
                    let bound = bound.clone();
                    move |_, tau| bound.eval(tau)
                }),
                component: Some(Box::new(move |_, c, tau| bound.component(c, tau))),
            };
            Ok(periodic)
        }
        PlatformForms::Schedule(s) => {
            let bound = std::rc::Rc::new(s.bind(value).ok_or(RunMaximumError::MissingValue)?);
            let piece = |(start, length, frequency)| Piece {
                start,
                length,
                frequency,
            };
            let periodic = Periodic {
                period: Some(DoubleDouble::from(s.period())),
                drift: bound.super_cycle_end(),
                growth: [0.0; 3],
                pieces: bound.segments().map(piece).collect(),
                errors: Box::new({
                    let bound = bound.clone();
                    move |j, tau| bound.in_first_super_cycle(j, tau)
                }),
                component: Some(Box::new(move |j, c, tau| {
                    bound.component_in_first_super_cycle(j, c, tau)
                })),
            };
            Ok(periodic)
        }
    }
}

/// The samples of one piece (clipped to the range searched).
pub(crate) struct Sampled {
    pub(crate) piece: usize,
    pub(crate) start: f64,
    pub(crate) length: f64,
    pub(crate) taus: Vec<f64>,
    pub(crate) values: Vec<[f64; 6]>,
}

/// Samples a piece of `length` at `frequency` rad/s takes.
fn sample_count(length: f64, frequency: f64) -> f64 {
    (SAMPLES_PER_TURN * frequency * length / std::f64::consts::TAU)
        .ceil()
        .max(MIN_SEGMENT_SAMPLES)
}

/// The pieces of the first period clipped to [0, `upto`], sampled.
pub(crate) fn sample(p: &Periodic, upto: f64) -> Vec<Sampled> {
    p.pieces
        .iter()
        .enumerate()
        .filter(|(_, piece)| piece.start < upto || (piece.start == 0.0 && upto == 0.0))
        .map(|(j, piece)| {
            let length = piece.length.min(upto - piece.start).max(0.0);
            // Bounded by MAX_PERIOD_SAMPLES, checked before.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let count = sample_count(length, piece.frequency) as usize;
            #[allow(clippy::cast_precision_loss)] // count < 2^53
            let taus: Vec<f64> = (0..=count)
                .map(|k| length * k as f64 / count as f64)
                .collect();
            let values = taus.iter().map(|&tau| (p.errors)(j, tau)).collect();
            Sampled {
                piece: j,
                start: piece.start,
                length,
                taus,
                values,
            }
        })
        .collect()
}

/// Component `c` of the errors in period `n` at r, from the first
/// period's `g` there (the growth law of the module docs).
pub(crate) fn in_period(p: &Periodic, c: usize, n: f64, r: f64, g: &[f64; 6]) -> f64 {
    in_period_component(p, c, n, r, g[c])
}

/// [`in_period`] from the first period's component c alone, `g_c`.
fn in_period_component(p: &Periodic, c: usize, n: f64, r: f64, g_c: f64) -> f64 {
    if n == 0.0 {
        return g_c;
    }
    let period = p.period.map_or(0.0, DoubleDouble::leading);
    let (vp, sp) = p.drift;
    let i = c % 3;
    let w = p.growth[i];
    let base = if c < 3 {
        g_c + n * vp[i]
    } else {
        g_c + n * sp[i] + period * n * (n - 1.0) / 2.0 * vp[i] + n * vp[i] * r
    };
    // Without the gyros' growth, exactly the law without it (0·∞ at n past
    // 1e100 would be NaN).
    if w == 0.0 {
        return base;
    }
    let pairs = period * n * (n - 1.0) / 2.0;
    if c < 3 {
        base + (pairs + n * r) * w
    } else {
        let cubic = period * period * n * (n - 1.0) * (2.0 * n - 1.0) / 12.0;
        base + (cubic + pairs * r + n * r * r / 2.0) * w
    }
}

/// The critical u = n + r/P of component `c`'s law in n (module docs):
/// none where it is affine in n; for a quadratic ΔS' with no real root, its
/// vertex (a rounding may have hidden two close roots).
fn critical_periods(p: &Periodic, c: usize, length: f64) -> Vec<f64> {
    let (vp, sp) = p.drift;
    let i = c % 3;
    let (v, s, w, period) = (vp[i], sp[i], p.growth[i], length);
    match (c < 3, w != 0.0, v != 0.0) {
        (true, true, _) => vec![0.5 - v / (period * w)],
        (true, false, _) | (false, false, false) => Vec::new(),
        (false, false, true) => vec![-(s - period * v / 2.0) / (period * v)],
        (false, true, _) => {
            let a = period * period * w / 2.0;
            let b = period * v - period * period * w / 2.0;
            let k = s - period * v / 2.0 + period * period * w / 12.0;
            let vertex = -b / (2.0 * a);
            let discriminant = b * b - 4.0 * a * k;
            if discriminant < 0.0 {
                return vec![vertex];
            }
            // The root away from the vertex without cancellation, the
            // other from the product of the roots.
            let far = -(b + b.signum() * discriminant.sqrt()) / (2.0 * a);
            let near = if far == 0.0 { 0.0 } else { k / (a * far) };
            vec![far, near, vertex]
        }
    }
}

/// The largest sampled |component c| in period `n`: its value and r; a
/// non-finite value wins at once.
fn sampled_maximum(p: &Periodic, samples: &[Sampled], c: usize, n: f64) -> (f64, f64) {
    let mut best = (f64::MIN, 0.0);
    for s in samples {
        for (tau, g) in s.taus.iter().zip(&s.values) {
            let v = in_period(p, c, n, s.start + tau, g).abs();
            if !v.is_finite() {
                return (v, s.start + tau);
            }
            if v > best.0 {
                best = (v, s.start + tau);
            }
        }
    }
    best
}

/// The largest |component c| in period `n` over the sampled range, from
/// its sampled local maxima of at least `threshold` refined: its value
/// and r (`f64::MIN` when none reaches `threshold`).
fn period_maximum(
    p: &Periodic,
    samples: &[Sampled],
    c: usize,
    n: f64,
    threshold: f64,
) -> (f64, f64) {
    let abs_at =
        |s: &Sampled, k: usize| in_period(p, c, n, s.start + s.taus[k], &s.values[k]).abs();
    let mut found = (f64::MIN, 0.0);
    for s in samples {
        let last = s.taus.len() - 1;
        for k in 0..=last {
            let v = abs_at(s, k);
            let left = if k > 0 { abs_at(s, k - 1) } else { f64::MIN };
            let right = if k < last { abs_at(s, k + 1) } else { f64::MIN };
            if v < threshold || v < left || v < right {
                continue;
            }
            let at = |tau: f64| {
                in_period_component(p, c, n, s.start + tau, p.error_component(s.piece, c, tau))
                    .abs()
            };
            let middle =
                golden_section(&at, s.taus[k.saturating_sub(1)], s.taus[(k + 1).min(last)]);
            let (value, tau) = if at(middle) > v {
                (at(middle), middle)
            } else {
                (v, s.taus[k])
            };
            if value > found.0 * (1.0 + TIE) {
                found = (value, s.start + tau.min(s.length));
            }
        }
    }
    found
}

/// The middle of the bracket [`lo`, `hi`] around a maximum of `at` after
/// [`REFINEMENTS`] golden-section steps.
pub(crate) fn golden_section(at: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (lo, hi);
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..REFINEMENTS {
        let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
        if at(a) > at(b) {
            hi = b;
        } else {
            lo = a;
        }
    }
    (lo + hi) / 2.0
}

/// Whole periods in `duration` and the rest, in double-double (16 s at 1e17 s in f64).
fn whole_periods(duration: f64, period: DoubleDouble) -> (f64, f64) {
    let mut n = (duration / period.leading()).floor();
    let mut r = (DoubleDouble::from(duration) - DoubleDouble::from(n) * period).leading();
    if r < 0.0 {
        n -= 1.0;
        r += period.leading();
    }
    (n, r.max(0.0))
}

/// The whole periods in `duration`, the rest and the period's length (the
/// run for a static platform); refused when one period needs more than
/// [`MAX_PERIOD_SAMPLES`] samples.
pub(crate) fn layout(p: &Periodic, duration: f64) -> Result<(f64, f64, f64), RunMaximumError> {
    let (full, rest) = match p.period {
        Some(period) => whole_periods(duration, period),
        None => (0.0, duration),
    };
    let length = p.period.map_or(duration, DoubleDouble::leading);
    let samples: f64 = p
        .pieces
        .iter()
        .map(|s| sample_count(s.length, s.frequency))
        .sum();
    if samples > MAX_PERIOD_SAMPLES {
        return Err(RunMaximumError::TooManySamples {
            period: length,
            samples,
            frequency: p.pieces.iter().map(|s| s.frequency).fold(0.0, f64::max),
            limit: MAX_PERIOD_SAMPLES,
        });
    }
    Ok((full, rest, length))
}

pub(crate) fn search(p: &Periodic, duration: f64) -> Result<[RunMaximum; 6], RunMaximumError> {
    search_first::<6>(p, duration)
}

/// [`search`] of the first `N` components alone: the ΔV slots (`N` = 3)
/// for a quantity with ΔV's growth law (the gyros' ψ), whose ΔS slots
/// would only cost a refinement of every sample of a zero.
pub(crate) fn search_first<const N: usize>(
    p: &Periodic,
    duration: f64,
) -> Result<[RunMaximum; N], RunMaximumError> {
    let (full, rest, length) = layout(p, duration)?;
    let whole = (full >= 1.0).then(|| sample(p, length));
    let partial = (rest > 0.0 || full == 0.0).then(|| sample(p, rest));
    let (vp, sp) = p.drift;
    Ok(std::array::from_fn(|c| {
        let i = c % 3;
        // The whole periods that can hold the maximum (module docs).
        let mut periods = Vec::new();
        if full >= 1.0 {
            periods.extend([0.0, full - 1.0]);
            for u in critical_periods(p, c, length) {
                // n* = u − r/P over [u − 1, u]; one more each side for
                // rounding; a count, as n + 1 = n past 2^53.
                let (low, high) = ((u - 1.0).floor() - 1.0, u.ceil() + 1.0);
                for k in 0..6u8 {
                    let n = low + f64::from(k);
                    // NaN ends it too.
                    if n.partial_cmp(&high)
                        .is_none_or(|o| o == std::cmp::Ordering::Greater)
                    {
                        break;
                    }
                    if (0.0..full).contains(&n) {
                        periods.push(n);
                    }
                }
            }
        }
        periods.sort_by(f64::total_cmp);
        periods.dedup();
        let mut candidates: Vec<(f64, &[Sampled])> = periods
            .into_iter()
            .filter_map(|n| whole.as_deref().map(|s| (n, s)))
            .collect();
        if let Some(s) = partial.as_deref() {
            candidates.push((full, s));
        }
        // The sampled local maxima within REFINE_MARGIN of the best sample
        // of every candidate period are refined: a period whose samples
        // all fall short of that cannot hold the maximum (the samples are
        // within 0.5 % of each peak), and is not refined at all.
        let sampled: Vec<(f64, f64)> = candidates
            .iter()
            .map(|(n, s)| sampled_maximum(p, s, c, *n))
            .collect();
        let mut best = (f64::MIN, 0.0, 0.0);
        let infinite = candidates
            .iter()
            .zip(&sampled)
            .find(|(_, (value, _))| !value.is_finite());
        if let Some(((n, _), &(value, r))) = infinite {
            best = (value, *n, r);
        } else {
            let top = sampled.iter().map(|s| s.0).fold(f64::MIN, f64::max);
            let threshold = top * (1.0 - REFINE_MARGIN);
            for ((n, s), &(most, _)) in candidates.into_iter().zip(&sampled) {
                if most < threshold {
                    continue;
                }
                let (value, r) = period_maximum(p, s, c, n, threshold);
                if value > best.0 * (1.0 + TIE) {
                    best = (value, n, r);
                }
            }
        }
        let (value, n, r) = best;
        let time = match p.period {
            Some(period) => (DoubleDouble::from(n) * period + DoubleDouble::from(r)).leading(),
            None => r,
        };
        let periodic = vp[i] == 0.0 && p.growth[i] == 0.0 && (c < 3 || sp[i] == 0.0);
        let repeats_every =
            (periodic && time + length <= duration && p.period.is_some()).then_some(length);
        RunMaximum {
            value,
            time,
            repeats_every,
        }
    }))
}
