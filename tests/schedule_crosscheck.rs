//! The exact closed forms of a schedule (model/schedule/derivation.rs,
//! evaluated by numeric/forms/schedule.rs) against the independent numeric
//! proof (numeric/proof/schedule_quadrature.rs, double-double Gauss–Legendre,
//! its own orientation and error sources): every shipped scheme, and random
//! schedules with T mid-stage.

use proptest::prelude::*;
use rotmod::Platform;
use rotmod::algebra::symbol::{Axis, Var};
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::derivation::derive_schedule;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::model::sources::Source;
use rotmod::numeric::forms::schedule::ScheduleForms;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::schedule_quadrature::integrate_schedule;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

const BIAS: [f64; 3] = [9.8e-3, 4.9e-3, -7.4e-3];
const SCALE: [f64; 3] = [3.0e-4, -2.0e-4, 1.5e-4];
const ACCELERATION: [f64; 3] = [0.3, 9.81, -0.4];

fn alpha(i: usize, j: usize) -> f64 {
    if i == j {
        0.0
    } else {
        1e-4 * (1.0 + (3 * i + j) as f64)
    }
}

fn value(v: &Var) -> Option<f64> {
    Some(match v {
        symbol!("D0#", a) => BIAS[a.index()],
        symbol!("D1#", a) => SCALE[a.index()],
        symbol!("alpha_##", i, j) => alpha(i.index(), j.index()),
        symbol!("a_#", a) => ACCELERATION[a.index()],
        symbol!("dphi") => 0.0,
        _ => return None,
    })
}

fn parameters() -> Parameters<D> {
    let mut p = Parameters::<D>::zero(0.0);
    p.set_axes(Source::Bias, BIAS.map(D::from_f64));
    p.set_axes(Source::ScaleFactor, SCALE.map(D::from_f64));
    p.set_matrix(
        Source::NonOrthogonality,
        std::array::from_fn(|i| std::array::from_fn(|j| D::from_f64(alpha(i, j)))),
    );
    p.acceleration = ACCELERATION.map(D::from_f64);
    p
}

/// The largest relative discrepancy of the six entries at `t`, relative to
/// the largest entry of each quantity (a component that cancels is judged
/// against the scale of the others, not against its own zero).
fn discrepancy(schedule: &Schedule, model: Model, t: f64) -> f64 {
    let exact = derive_schedule(schedule, model, AngleTreatment::Exact, 0.0).unwrap();
    let (v, s) = ScheduleForms::new(&exact).eval(&value, t).unwrap();
    let (qv, qs) = integrate_schedule(
        &parameters(),
        schedule,
        model,
        AngleTreatment::Exact,
        D::from_f64(t),
    )
    .unwrap();
    let worst = |a: [f64; 3], b: [D; 3]| {
        let b = b.map(|x| x.to_f64());
        let scale = b.iter().map(|x| x.abs()).fold(1e-12, f64::max);
        (0..3)
            .map(|i| (a[i] - b[i]).abs() / scale)
            .fold(0.0, f64::max)
    };
    worst(v, qv).max(worst(s, qs))
}

/// f64 evaluation of exact forms (a few hundred terms, values up to 1e5
/// times the result in cancelling sums) against double-double quadrature:
/// 1e-10 of the scale leaves room for that rounding and catches any
/// error in a term (a wrong sign or factor shows at 1e-3 and above).
const TOLERANCE: f64 = 1e-10;

#[test]
fn every_shipped_scheme_agrees_with_the_quadrature() {
    for scheme in shipped_schemes() {
        let Platform::Schedule(s) = &scheme.platform else {
            continue;
        };
        for model in [Model::Paper, Model::Complete] {
            let cycle = s.cycle();
            for t in [
                0.37 * cycle,
                cycle,
                7.0 * cycle + 0.61 * cycle,
                3600.0,
                5400.0,
            ] {
                let d = discrepancy(s, model, t);
                assert!(d < TOLERANCE, "{} {model:?} at {t}: {d:e}", scheme.name);
            }
        }
    }
}

fn stage() -> impl Strategy<Value = Stage> {
    (
        prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Z)],
        -4i32..=4,
        1u32..40,
        0u32..20,
        0u32..20,
    )
        .prop_map(|(axis, q, d, before, after)| Stage {
            axis,
            angle: 90.0 * f64::from(q),
            duration: f64::from(d) * 0.5,
            dwell_before: f64::from(before) * 0.5,
            dwell_after: f64::from(after) * 0.5,
        })
}

/// A stage by any multiple of 7.5° (the field of cos(kπ/24)) about y, or
/// by a multiple of 180° about x or z: the turns generate a dihedral group,
/// so every cycle returns to I after finitely many cycles (at most 48).
fn any_angle_stage() -> impl Strategy<Value = Stage> {
    (
        prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Y), Just(Axis::Z)],
        -48i32..=48,
        1u32..40,
        0u32..20,
        0u32..20,
    )
        .prop_map(|(axis, k, d, before, after)| Stage {
            axis,
            angle: if axis == Axis::Y {
                7.5 * f64::from(k)
            } else {
                180.0 * f64::from(k / 24)
            },
            duration: f64::from(d) * 0.5,
            dwell_before: f64::from(before) * 0.5,
            dwell_after: f64::from(after) * 0.5,
        })
}

#[test]
fn angles_that_are_not_quarter_turns_agree_with_the_quadrature() {
    // 45° indexing (eight positions), a three-position 120° scheme, ±30°
    // reversing, a 22.5° step with a half turn about z, a 1° step
    // about y after a half turn about x: the exact atoms cos(k*pi/M) against the double-double
    // quadrature, mid-turn and after many cycles.
    let cases: Vec<Vec<Stage>> = vec![
        vec![crate::schedule::stage(Axis::Y, 45.0, 7.5, 20.0, 10.0)],
        vec![crate::schedule::stage(Axis::Y, 120.0, 20.0, 30.0, 0.0)],
        vec![
            crate::schedule::stage(Axis::Y, 30.0, 5.0, 10.0, 10.0),
            crate::schedule::stage(Axis::Y, -30.0, 5.0, 10.0, 10.0),
        ],
        vec![
            crate::schedule::stage(Axis::Y, 22.5, 3.0, 4.0, 0.0),
            crate::schedule::stage(Axis::Z, 180.0, 10.0, 0.0, 5.0),
        ],
        vec![
            crate::schedule::stage(Axis::X, 180.0, 10.0, 0.0, 0.0),
            crate::schedule::stage(Axis::Y, 1.0, 0.5, 0.5, 0.0),
        ],
    ];
    for stages in cases {
        let s = Schedule::new(stages.clone()).unwrap();
        for model in [Model::Paper, Model::Complete] {
            for t in [0.37 * s.cycle(), s.cycle(), 7.61 * s.cycle(), 3600.0] {
                let d = discrepancy(&s, model, t);
                assert!(d < TOLERANCE, "{stages:?} {model:?} at {t}: {d:e}");
            }
        }
    }
}

/// The schedule of `stages` at `cycles` + `fraction` of its cycle agrees
/// with the quadrature (a run of 0 s is skipped).
fn agrees_mid_run(stages: Vec<Stage>, cycles: u32, fraction: f64) -> Result<(), TestCaseError> {
    let s = Schedule::new(stages).unwrap();
    let t = (f64::from(cycles) + fraction) * s.cycle();
    prop_assume!(t > 0.0);
    let d = discrepancy(&s, Model::Complete, t);
    prop_assert!(d < TOLERANCE, "at {}: {:e}", t, d);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn random_any_angle_schedules_agree_with_the_quadrature(
        stages in proptest::collection::vec(any_angle_stage(), 1..4),
        cycles in 0u32..30,
        fraction in 0.0f64..1.0,
    ) {
        agrees_mid_run(stages, cycles, fraction)?;
    }

    #[test]
    fn random_schedules_agree_with_the_quadrature(
        stages in proptest::collection::vec(stage(), 1..5),
        cycles in 0u32..30,
        fraction in 0.0f64..1.0,
    ) {
        agrees_mid_run(stages, cycles, fraction)?;
    }
}

#[test]
fn the_cross_check_catches_a_wrong_closed_form() {
    // A closed form for the wrong schedule (the first turn reversed) is
    // caught: the check can fail.
    let right = Schedule::new(vec![
        Stage {
            axis: Axis::Y,
            angle: 180.0,
            duration: 30.0,
            dwell_before: 30.0,
            dwell_after: 30.0,
        },
        Stage {
            axis: Axis::X,
            angle: 90.0,
            duration: 10.0,
            dwell_before: 5.0,
            dwell_after: 5.0,
        },
    ])
    .unwrap();
    let wrong = Schedule::new(vec![
        Stage {
            axis: Axis::Y,
            angle: -180.0,
            duration: 30.0,
            dwell_before: 30.0,
            dwell_after: 30.0,
        },
        Stage {
            axis: Axis::X,
            angle: 90.0,
            duration: 10.0,
            dwell_before: 5.0,
            dwell_after: 5.0,
        },
    ])
    .unwrap();
    let t = 1000.0;
    let exact = derive_schedule(&wrong, Model::Paper, AngleTreatment::Exact, 0.0).unwrap();
    let (v, _) = ScheduleForms::new(&exact).eval(&value, t).unwrap();
    let (qv, _) = integrate_schedule(
        &parameters(),
        &right,
        Model::Paper,
        AngleTreatment::Exact,
        D::from_f64(t),
    )
    .unwrap();
    let scale = qv.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
    let worst = (0..3)
        .map(|i| (v[i] - qv[i].to_f64()).abs() / scale)
        .fold(0.0, f64::max);
    assert!(worst > 1e-3, "{worst:e}");
    assert!(discrepancy(&right, Model::Paper, t) < TOLERANCE);
}
