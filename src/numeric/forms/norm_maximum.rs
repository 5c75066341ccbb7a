//! The maximum of the horizontal norms |(ΔV_x, ΔV_z)| and |(ΔS_x, ΔS_z)|
//! over a whole run [0, T], for any T, from one period's forms and the
//! growth law, without a grid over the run (the `schemes` comparison).
//!
//! At t = nP + r (see [`run_maximum`](crate::numeric::forms::run_maximum))
//! each component is, for a fixed r, ΔV_i = g_i(r) + n·V_{P,i} and
//! ΔS_i = A_i·n² + B_i(r)·n + C_i(r) with A_i = P·V_{P,i}/2,
//! B_i(r) = S_{P,i} − P·V_{P,i}/2 + V_{P,i}·r, C_i(r) = g_{S,i}(r). So the
//! squared norm is a polynomial in n:
//!
//! - for ΔV, Σ_i (g_i + n·V_{P,i})², convex: its largest value over the
//!   whole periods n ∈ [0, N−1] is in the first or the last;
//! - for ΔS, Σ_i (A_i n² + B_i n + C_i)², of degree 4, whose derivative is
//!   the cubic Σ_i 2A_i² n³ + 3A_iB_i n² + (B_i² + 2A_iC_i) n + B_iC_i: its
//!   largest value over the integers of [0, N−1] is at an end or at an
//!   integer next to a real root of the cubic (between roots the quartic is
//!   monotone). The roots are bracketed between the cubic's own turning
//!   points and bisected to a bracket one period wide, so the work does not
//!   grow with N.
//!
//! The partial period that ends the run is period N, over [0, rest].
//!
//! The search over r is [`run_maximum`](crate::numeric::forms::run_maximum)'s:
//! each piece is sampled, at each sample r the best whole period n(r) is
//! found as above, and each sampled local maximum of max_n |·| within
//! [`REFINE_MARGIN`] of the best is refined by golden section in r for each
//! period that is best at the sample or at its two neighbours, the period
//! fixed during a refinement (so what is refined is smooth in r). Equal
//! maxima (within [`TIE`] relative) are reported at their first time; a
//! norm whose components have no drift at all reaches its maximum again
//! every period, and says so.

use crate::algebra::symbol::Var;
use crate::numeric::forms::run_maximum::{
    Periodic, REFINE_MARGIN, RunMaximum, RunMaximumError, Sampled, TIE, golden_section, in_period,
    layout, periodic, sample,
};
use crate::numeric::forms::schedule::PlatformForms;
use crate::numeric::real::dd::DoubleDouble;

/// The horizontal components: x and z (y is the vertical axis).
const HORIZONTAL: [usize; 2] = [0, 2];

/// max over [0, `duration`] of |(ΔV_x, ΔV_z)| (m/s) and of |(ΔS_x, ΔS_z)|
/// (m) for the platform's forms and the error values given by `value`,
/// each with the first time it is reached and whether it repeats every
/// period (see the module docs for the method). A non-finite norm is
/// returned as the maximum, at its time, for the caller to explain.
pub fn run_horizontal_maxima(
    forms: &PlatformForms,
    value: &dyn Fn(&Var) -> Option<f64>,
    duration: f64,
) -> Result<[RunMaximum; 2], RunMaximumError> {
    let p = periodic(forms, value, duration)?;
    let (full, rest, length) = layout(&p, duration)?;
    let whole = (full >= 1.0).then(|| sample(&p, length));
    let partial = (rest > 0.0 || full == 0.0).then(|| sample(&p, rest));
    let (vp, sp) = p.drift;
    Ok(std::array::from_fn(|q| {
        let mut best = Best::default();
        if let Some(s) = whole.as_deref() {
            search_samples(
                &p,
                q,
                s,
                &|r, g| whole_candidates(&p, q, full, r, g),
                &mut best,
            );
        }
        if !best.value.is_finite() {
            return best.into_maximum(&p, None);
        }
        if let Some(s) = partial.as_deref() {
            search_samples(&p, q, s, &|_, _| vec![full], &mut best);
        }
        let drifts = HORIZONTAL
            .iter()
            .any(|&i| vp[i] != 0.0 || (q == 1 && sp[i] != 0.0));
        let repeats = (!drifts && p.period.is_some()).then_some(length);
        let maximum = best.into_maximum(&p, repeats);
        RunMaximum {
            repeats_every: maximum
                .repeats_every
                .filter(|_| maximum.time + length <= duration),
            ..maximum
        }
    }))
}

/// The best (norm, period, r) so far.
struct Best {
    value: f64,
    n: f64,
    r: f64,
}

impl Default for Best {
    fn default() -> Self {
        Best {
            value: f64::MIN,
            n: 0.0,
            r: 0.0,
        }
    }
}

impl Best {
    /// Keeps (value, n, r) if larger, or equal within [`TIE`] and earlier.
    fn offer(&mut self, p: &Periodic, value: f64, n: f64, r: f64) {
        if !self.value.is_finite() {
            return;
        }
        let earlier = time(p, n, r) < time(p, self.n, self.r);
        if !value.is_finite()
            || value > self.value * (1.0 + TIE)
            || (value >= self.value * (1.0 - TIE) && earlier)
        {
            *self = Best { value, n, r };
        }
    }

    fn into_maximum(self, p: &Periodic, repeats_every: Option<f64>) -> RunMaximum {
        RunMaximum {
            value: self.value,
            time: time(p, self.n, self.r),
            repeats_every,
        }
    }
}

/// t = nP + r, in double-double.
fn time(p: &Periodic, n: f64, r: f64) -> f64 {
    match p.period {
        Some(period) => (DoubleDouble::from(n) * period + DoubleDouble::from(r)).leading(),
        None => r,
    }
}

/// The horizontal norm of quantity `q` (0: ΔV, 1: ΔS) in period `n` at r.
fn norm(p: &Periodic, q: usize, n: f64, r: f64, g: &[f64; 6]) -> f64 {
    let [x, z] = HORIZONTAL.map(|i| in_period(p, 3 * q + i, n, r, g));
    x.hypot(z)
}

/// The whole periods of [0, `full` − 1] that can hold the largest norm of
/// quantity `q` at r (module docs): the ends, and for ΔS the integers next
/// to the real roots of the derivative in n.
fn whole_candidates(p: &Periodic, q: usize, full: f64, r: f64, g: &[f64; 6]) -> Vec<f64> {
    let last = full - 1.0;
    let mut periods = vec![0.0, last];
    if q == 1 && last > 1.0 {
        let period = p.period.map_or(0.0, DoubleDouble::leading);
        let (vp, sp) = p.drift;
        let mut cubic = [0.0; 4]; // c0 + c1·n + c2·n² + c3·n³
        for i in HORIZONTAL {
            let a = period * vp[i] / 2.0;
            let b = sp[i] - period * vp[i] / 2.0 + vp[i] * r;
            let c = g[3 + i];
            cubic[0] += b * c;
            cubic[1] += b * b + 2.0 * a * c;
            cubic[2] += 3.0 * a * b;
            cubic[3] += 2.0 * a * a;
        }
        for root in integer_brackets(&cubic, last) {
            for n in [root.floor(), root.floor() + 1.0] {
                if (0.0..=last).contains(&n) {
                    periods.push(n);
                }
            }
        }
    }
    periods.sort_by(f64::total_cmp);
    periods.dedup();
    periods
}

/// The cubic's value at n, by Horner's rule.
fn cubic_at(c: &[f64; 4], n: f64) -> f64 {
    ((c[3] * n + c[2]) * n + c[1]) * n + c[0]
}

/// The lower ends of brackets at most one wide around each sign change of
/// the cubic `c` within [0, `last`]: the interval is cut at the cubic's
/// turning points (where it is monotone between) and each piece whose ends
/// differ in sign is bisected.
fn integer_brackets(c: &[f64; 4], last: f64) -> Vec<f64> {
    // Turning points: 3c3 n² + 2c2 n + c1 = 0.
    let (qa, qb, qc) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let mut cuts = vec![0.0, last];
    if qa != 0.0 {
        let discriminant = qb * qb - 4.0 * qa * qc;
        if discriminant >= 0.0 {
            // The stable form: no cancellation between −b and ±√D.
            let t = -(qb + qb.signum() * discriminant.sqrt()) / 2.0;
            cuts.push(t / qa);
            if t != 0.0 {
                cuts.push(qc / t);
            }
        }
    } else if qb != 0.0 {
        cuts.push(-qc / qb);
    }
    cuts.retain(|x| x.is_finite() && (0.0..=last).contains(x));
    cuts.sort_by(f64::total_cmp);
    let mut brackets = Vec::new();
    for pair in cuts.windows(2) {
        let (mut lo, mut hi) = (pair[0], pair[1]);
        let (f_lo, f_hi) = (cubic_at(c, lo), cubic_at(c, hi));
        if f_lo == 0.0 {
            brackets.push(lo);
        }
        if f_lo.signum() * f_hi.signum() >= 0.0 {
            continue;
        }
        // 2^-64 of the range: at most 64 + log2(last) halvings.
        while hi - lo > 1.0 {
            let middle = lo + (hi - lo) / 2.0;
            if middle <= lo || middle >= hi {
                break;
            }
            if cubic_at(c, middle).signum() == f_lo.signum() {
                lo = middle;
            } else {
                hi = middle;
            }
        }
        brackets.push(lo);
    }
    brackets
}

/// The largest norm of quantity `q` over the samples, each sample's periods
/// given by `candidates`, into `best`.
fn search_samples(
    p: &Periodic,
    q: usize,
    samples: &[Sampled],
    candidates: &dyn Fn(f64, &[f64; 6]) -> Vec<f64>,
    best: &mut Best,
) {
    // At each sample: its candidate periods and the best norm among them.
    let at_samples: Vec<Vec<(Vec<f64>, f64)>> = samples
        .iter()
        .map(|s| {
            s.taus
                .iter()
                .zip(&s.values)
                .map(|(&tau, g)| {
                    let r = s.start + tau;
                    let periods = candidates(r, g);
                    let value = periods
                        .iter()
                        .map(|&n| norm(p, q, n, r, g))
                        .fold(f64::MIN, |a, b| if a.is_finite() { a.max(b) } else { a });
                    (periods, value)
                })
                .collect()
        })
        .collect();
    let mut sampled_best = f64::MIN;
    for (s, values) in samples.iter().zip(&at_samples) {
        for (k, (periods, v)) in values.iter().enumerate() {
            if !v.is_finite() {
                // The first period whose norm is not finite, at its time.
                let r = s.start + s.taus[k];
                let n = periods
                    .iter()
                    .copied()
                    .find(|&n| !norm(p, q, n, r, &s.values[k]).is_finite())
                    .unwrap_or(0.0);
                best.offer(p, *v, n, r);
                return;
            }
            sampled_best = sampled_best.max(*v);
        }
    }
    let threshold = sampled_best * (1.0 - REFINE_MARGIN);
    for (s, values) in samples.iter().zip(&at_samples) {
        let last = s.taus.len() - 1;
        for k in 0..=last {
            let v = values[k].1;
            let left = if k > 0 { values[k - 1].1 } else { f64::MIN };
            let right = if k < last { values[k + 1].1 } else { f64::MIN };
            if v < threshold || v < left || v < right {
                continue;
            }
            let (lo, hi) = (k.saturating_sub(1), (k + 1).min(last));
            let mut periods: Vec<f64> = (lo..=hi).flat_map(|j| values[j].0.clone()).collect();
            periods.sort_by(f64::total_cmp);
            periods.dedup();
            for n in periods {
                let at = |tau: f64| norm(p, q, n, s.start + tau, &(p.errors)(s.piece, tau));
                let middle = golden_section(&at, s.taus[lo], s.taus[hi]);
                let sampled = at(s.taus[k]);
                let (value, tau) = if at(middle) > sampled {
                    (at(middle), middle)
                } else {
                    (sampled, s.taus[k])
                };
                best.offer(p, value, n, s.start + tau.min(s.length));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::forms::run_maximum::Piece;

    /// A run of period 1 s whose horizontal ΔS has its largest norm inside
    /// the run, at the vertex of ΔS_x's parabola in n (n ≈ 1000 of 2000
    /// periods), not at an end: ΔS_x = n² − 2(1000 − r)·n + 0,
    /// ΔS_z = 3e5·sin(2πr) + 1e3·r, from V_P = (2, 0, 0), S_P = (−1999, 0, 0).
    fn parabola() -> Periodic<'static> {
        Periodic {
            period: Some(DoubleDouble::from(1.0)),
            drift: ([2.0, 0.0, 0.0], [-1999.0, 0.0, 0.0]),
            growth: [0.0; 3],
            pieces: vec![Piece {
                start: 0.0,
                length: 1.0,
                frequency: std::f64::consts::TAU,
            }],
            errors: Box::new(|_, r| {
                let z = 3e5 * (std::f64::consts::TAU * r).sin() + 1e3 * r;
                [2.0 * r, 0.0, 0.0, 0.0, 0.0, z]
            }),
            component: None,
        }
    }

    #[test]
    fn an_interior_period_holds_the_maximum_of_the_position_norm() {
        let p = parabola();
        let duration = 2000.25;
        let (full, rest, length) = layout(&p, duration).unwrap();
        assert_eq!((full, rest, length), (2000.0, 0.25, 1.0));
        let whole = sample(&p, length);
        let mut best = Best::default();
        search_samples(
            &p,
            1,
            &whole,
            &|r, g| whole_candidates(&p, 1, full, r, g),
            &mut best,
        );
        let partial = sample(&p, rest);
        search_samples(&p, 1, &partial, &|_, _| vec![full], &mut best);
        // The dense scan: every period n of the run and 8192 steps of r in
        // each, the growth law written out again here.
        let mut scanned = (0.0f64, 0.0, 0.0);
        for n in 0..=2000u32 {
            let n = f64::from(n);
            let end = if n == 2000.0 { 0.25 } else { 1.0 };
            for k in 0..=8192u32 {
                let r = end * f64::from(k) / 8192.0;
                let x = n * n - 2.0 * (1000.0 - r) * n;
                let z = 3e5 * (std::f64::consts::TAU * r).sin() + 1e3 * r;
                let norm = x.hypot(z);
                if norm > scanned.0 {
                    scanned = (norm, n, r);
                }
            }
        }
        // In the interior: ΔS_x ≈ −1e6 near n = 1000; at the ends it is
        // about 0 and 2000.
        assert!((scanned.1 - 1000.0).abs() < 3.0, "{scanned:?}");
        // 1e-9 relative: the scan's step 1/8192 of r misses a smooth peak
        // by (π/8192)²/2·(3e5/1e6) ≈ 2e-8 at most, the search by rounding:
        // the search is at least the scan, and above it by at most that.
        assert!(
            best.value >= scanned.0 * (1.0 - 1e-12),
            "{} < {scanned:?}",
            best.value
        );
        assert!(
            best.value <= scanned.0 * (1.0 + 1e-7),
            "{} > {scanned:?}",
            best.value
        );
        assert!((best.n - scanned.1).abs() <= 1.0, "{} {scanned:?}", best.n);
    }

    #[test]
    fn the_brackets_hold_every_real_root_of_a_cubic() {
        // (n − 10)(n − 500.5)(n − 1e6) = n³ − 1000510.5n² + 510505005n − 5005000000.
        let c = [-5_005_000_000.0, 510_505_005.0, -1_000_510.5, 1.0];
        let brackets = integer_brackets(&c, 2e6);
        assert_eq!(brackets.len(), 3, "{brackets:?}");
        for (lo, root) in brackets.iter().zip([10.0, 500.5, 1e6]) {
            assert!(*lo <= root && root <= lo + 1.0, "{lo} for {root}");
        }
        // A cubic with no root in the range has no bracket.
        assert!(integer_brackets(&[1.0, 1.0, 1.0, 1.0], 1e3).is_empty());
    }
}
