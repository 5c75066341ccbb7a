//! The gyros' part of the run's maxima of |ΔV_i|, |ΔS_i| over [0, T]
//! (issue 18): the accelerometers' run, one period's errors and the drift
//! law of [`run_maximum`](crate::numeric::forms::run_maximum), with the
//! gyros' errors added per sample and ψ's drift in its growth.

use crate::algebra::symbol::Var;
use crate::numeric::forms::gyro::BoundGyro;
use crate::numeric::forms::run_maximum::{Periodic, RunMaximum, RunMaximumError, periodic, search};
use crate::numeric::forms::schedule::PlatformForms;

/// The accelerometers' run `accel` (one period's errors and the drift
/// law) with the gyros' part added: their first period's ΔV, ΔS, their
/// V_P, S_P, and the growth W = ψ_P × A_P that ψ's drift gives ΔV
/// ([`run_maximum`](crate::numeric::forms::run_maximum)'s law). The
/// gyros' drive repeats over the accelerometers' period: one turn of
/// the same rate, the same super-cycle, or (ψ̇ = G0) any.
fn with_gyros<'p>(gyro: &'p BoundGyro, accel: Periodic<'p>) -> Periodic<'p> {
    let Periodic {
        period,
        drift: (mut vp, mut sp),
        mut growth,
        mut pieces,
        errors,
    } = accel;
    if let Some(p) = period {
        let [psi, v, s] = gyro.period_end(p.leading());
        let w = psi.cross(&gyro.acceleration());
        for i in 0..3 {
            vp[i] += v[i];
            sp[i] += s[i];
            growth[i] += w[i];
        }
    }
    // The gyros' harmonics may be faster than the accelerometers' on a
    // piece: the samples follow the faster.
    let gyro_segments = gyro.segment_spans();
    for piece in &mut pieces {
        let (from, to) = (piece.start, piece.start + piece.length);
        for &(start, end, frequency) in &gyro_segments {
            if start < to && end > from {
                piece.frequency = piece.frequency.max(frequency);
            }
        }
    }
    let starts: Vec<f64> = pieces.iter().map(|p| p.start).collect();
    // A schedule's pieces are its segments (the same derivation's): the
    // gyros' segment is the piece's, found by no search over the time.
    let same_segments = gyro.has_segments(&pieces);
    Periodic {
        period,
        drift: (vp, sp),
        growth,
        pieces,
        errors: Box::new(move |j, tau| {
            let g = if same_segments {
                gyro.errors_in_first_super_cycle(j, tau)
            } else {
                gyro.errors_at(starts[j] + tau)
            };
            let mut e = errors(j, tau);
            for (e, g) in e.iter_mut().zip(g) {
                *e += g;
            }
            e
        }),
    }
}

/// max |ΔV_i|, |ΔS_i| over [0, `duration`] of the accelerometers' `forms`
/// and the gyros' `gyro` together (the evaluation's ΔV, ΔS are their sum),
/// by [`run_maximum`](crate::numeric::forms::run_maximum)'s search with the
/// gyros' growth in its law.
pub fn run_maxima_with_gyros(
    forms: &PlatformForms,
    value: &dyn Fn(&Var) -> Option<f64>,
    duration: f64,
    gyro: &BoundGyro,
) -> Result<[RunMaximum; 6], RunMaximumError> {
    search(
        &with_gyros(gyro, periodic(forms, value, duration)?),
        duration,
    )
}
