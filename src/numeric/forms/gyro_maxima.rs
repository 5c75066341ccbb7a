//! The gyros' part of the run's maxima of |ΔV_i|, |ΔS_i| over [0, T]
//! (issue 18): the accelerometers' run, one period's errors and the drift
//! law of [`run_maximum`](crate::numeric::forms::run_maximum), with the
//! gyros' errors added per sample and ψ's drift in its growth.

use std::rc::Rc;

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
        component,
    } = accel;
    let errors: Rc<dyn Fn(usize, f64) -> [f64; 6] + 'p> = Rc::from(errors);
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
    let starts: Rc<[f64]> = pieces.iter().map(|p| p.start).collect();
    // A schedule's pieces are its segments (the same derivation's): the
    // gyros' segment is the piece's, found by no search over the time.
    let same_segments = gyro.has_segments(&pieces);
    Periodic {
        period,
        drift: (vp, sp),
        growth,
        pieces,
        errors: Box::new({
            let (errors, starts) = (errors.clone(), starts.clone());
            move |j, tau| {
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
            }
        }),
        // The sum above, one component: the same number.
        component: Some(Box::new(move |j, c, tau| {
            let e = match &component {
                Some(component) => component(j, c, tau),
                None => errors(j, tau)[c],
            };
            let g = if same_segments {
                gyro.error_component_in_first_super_cycle(j, c, tau)
            } else {
                gyro.errors_at(starts[j] + tau)[c]
            };
            e + g
        })),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::frames::{AngleTreatment, Model};
    use crate::model::gyro::Mount;
    use crate::model::schedule::Platform;
    use crate::model::schedule::schemes::shipped_scheme;
    use crate::numeric::forms::gyro::GyroForms;

    /// The refinement's one-component path and the samples' six: the same
    /// numbers bit for bit (two code paths compared), for the
    /// accelerometers alone, with the gyros, and for ψ, on continuous
    /// rotation and on every shipped schedule, at both mounts.
    #[test]
    fn one_component_gives_the_errors_numbers_bit_for_bit() {
        let value = |v: &Var| {
            let a = [0.3, 9.81, -0.2];
            Some(match v {
                v if *v == crate::model::symbols::acceleration(crate::algebra::symbol::Axis::X) => {
                    a[0]
                }
                v if *v == crate::model::symbols::acceleration(crate::algebra::symbol::Axis::Y) => {
                    a[1]
                }
                v if *v == crate::model::symbols::acceleration(crate::algebra::symbol::Axis::Z) => {
                    a[2]
                }
                Var::Pi => std::f64::consts::PI,
                // Every error source's symbol a distinct small value.
                other => 1e-4 * (1.0 + (format!("{other:?}").len() % 7) as f64),
            })
        };
        let mut platforms = vec![Platform::Continuous(0.63), Platform::Continuous(1e-3)];
        for name in ["reversing", "indexing-4", "four-stage-180", "dual-axis-16"] {
            platforms.push(shipped_scheme(name).expect("shipped").platform);
        }
        let mut compared = 0;
        for platform in &platforms {
            let forms = PlatformForms::new(platform, Model::Complete, AngleTreatment::Exact, 0.0)
                .expect("derives");
            for mount in [Mount::Block, Mount::Platform] {
                let gyro = GyroForms::new(platform, mount).expect("derives");
                let bound = gyro.bind(&value).expect("every value");
                let runs = [
                    periodic(&forms, &value, 5400.0).expect("binds"),
                    with_gyros(&bound, periodic(&forms, &value, 5400.0).expect("binds")),
                    bound.attitude_periodic(5400.0),
                ];
                for run in &runs {
                    assert!(run.component.is_some(), "{platform:?}: a component path");
                    for (j, piece) in run.pieces.iter().enumerate() {
                        for k in 0..=6 {
                            let tau = piece.length.min(400.0) * f64::from(k) / 6.0;
                            let all = (run.errors)(j, tau);
                            for (c, x) in all.iter().enumerate() {
                                let one = run.error_component(j, c, tau);
                                assert_eq!(
                                    one.to_bits(),
                                    x.to_bits(),
                                    "{platform:?} {mount:?} piece {j} tau {tau} c {c}"
                                );
                                compared += 1;
                            }
                        }
                    }
                }
            }
        }
        assert!(compared > 10_000, "{compared} numbers compared");
    }
}
