//! The symbolic gyro channel (issue 18) against the numeric proof's
//! double-double gyro quadrature: the per-parameter forms of
//! `GyroDerivation`, evaluated in double-double with random parameters,
//! against `integrate_gyro` with the same numbers, for both mounts under
//! continuous rotation (any T and whole periods).
//!
//! Tolerance: both sides run in double-double. The quadrature's rule error
//! is below 1e-30 relative and the closed forms' evaluation loses a few
//! digits to the cancellation of terms of size up to ωT times the result
//! (T up to ~60 periods here), so 1e-24 relative to the size of the terms
//! (a wrong term would be of relative size 1).

use proptest::prelude::*;
use rotmod::algebra::symbol::Var;
use rotmod::model::frames::AngleTreatment;
use rotmod::model::frames::Model;
use rotmod::model::frames::Periods;
use rotmod::model::gyro::GyroDerivation;
use rotmod::model::gyro::Mount;
use rotmod::model::sources::Source;
use rotmod::numeric::forms::evaluate::eval_direct;
use rotmod::numeric::proof::gyro_quadrature::integrate_gyro;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::gyro_rate::GyroMount;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real as _;

const TIGHT: f64 = 1e-24;

fn d(x: f64) -> D {
    D::from(x)
}

/// ψ, ΔV, ΔS at T from the symbolic forms, per parameter summed.
fn symbolic(
    mount: Mount,
    periods: Periods,
    gyro: &GyroErrors<D>,
    rate: f64,
    a: [f64; 3],
    t: D,
) -> [[D; 3]; 3] {
    let derivation = GyroDerivation::continuous(mount, periods);
    let value = |v: &Var| -> Option<D> {
        Some(match v {
            Var::Time => t,
            Var::Rate => d(rate),
            Var::Pi => D::tau() * d(0.5),
            symbol!("a_#", i) => d(a[i.index()]),
            _ => return None,
        })
    };
    let gyro_value =
        |v: &Var| (gyro.value(v)).unwrap_or_else(|| panic!("{v} is not a gyro parameter"));
    let mut out = [[d(0.0); 3]; 3];
    for (v, forms) in derivation.per_parameter() {
        let g = gyro_value(&v);
        for (q, form) in forms.iter().enumerate() {
            for i in 0..3 {
                let c = eval_direct(&form[i], &value).expect("every value given");
                out[q][i] += c * g;
            }
        }
    }
    out
}

fn numeric_mount(mount: Mount) -> GyroMount {
    match mount {
        Mount::Block => GyroMount::Block,
        Mount::Platform => GyroMount::Platform,
    }
}

fn check(mount: Mount, periods: Periods, gyro: &GyroErrors<D>, rate: f64, t: D) {
    let a = [0.05, 9.81, -0.03];
    let closed = symbolic(mount, periods, gyro, rate, a, t);
    let mut p = Parameters::<D>::zero(rate);
    p.acceleration = a.map(d);
    let q = integrate_gyro(
        &p,
        gyro,
        numeric_mount(mount),
        Model::Complete,
        AngleTreatment::Exact,
        t,
    )
    .unwrap();
    // The size of the terms: the largest error times ωT (the most a
    // closed form's terms cancel), at least 1.
    let largest = (gyro.errors.values())
        .flat_map(|m| m.iter().flatten())
        .map(|x| x.to_f64().abs())
        .fold(0.0, f64::max);
    let tf = t.to_f64();
    let w = rate.abs().max(1.0);
    for (name, c, n, scale) in [
        ("psi", closed[0], q.attitude, largest * tf * w),
        ("dV", closed[1], q.velocity, largest * tf * tf * 10.0 * w),
        (
            "dS",
            closed[2],
            q.position,
            largest * tf * tf * tf * 10.0 * w,
        ),
    ] {
        for i in 0..3 {
            let diff = (c[i] - n[i]).abs().to_f64();
            assert!(
                diff <= TIGHT * scale,
                "{mount:?} {periods:?} w = {rate} T = {tf}: {name}[{i}] closed {} vs quadrature {} (diff {diff:e}, scale {scale:e})",
                c[i].to_f64(),
                n[i].to_f64(),
            );
        }
    }
}

fn gyro_errors(values: &[f64; 12]) -> GyroErrors<D> {
    let mut g = GyroErrors::<D>::zero();
    for i in 0..3 {
        g.set_axis(Source::GyroBias, i, d(values[i] * 1e-5));
        g.set_axis(Source::GyroScale, i, d(values[3 + i] * 1e-4));
    }
    let mut k = 6;
    for i in 0..3 {
        for j in 0..3 {
            if i != j {
                g.set(Source::GyroNonOrthogonality, i, j, d(values[k] * 5e-5));
                k += 1;
            }
        }
    }
    g
}

#[test]
fn one_parameter_at_a_time_agrees_with_the_quadrature() {
    // Each of the 12 parameters alone, so a wrong form is not hidden by
    // another's larger term.
    for k in 0..12 {
        let mut values = [0.0; 12];
        values[k] = 1.0;
        let g = gyro_errors(&values);
        for mount in [Mount::Block, Mount::Platform] {
            let rate = 0.63;
            check(mount, Periods::Any, &g, rate, d(37.3) * D::tau() / d(rate));
            let whole = d(20.0) * D::tau() / d(rate);
            check(mount, Periods::Whole, &g, rate, whole);
        }
    }
}

#[test]
fn a_wrong_sign_of_the_rate_is_caught() {
    // The check must be able to fail: the forms evaluated at −ω (the
    // other sense of rotation) against the quadrature at +ω.
    let mut values = [0.0; 12];
    values[3 + 1] = 1.0; // G1y: ψ_y = −G1y·ω·T, odd in ω
    let g = gyro_errors(&values);
    let t = d(12.5) * D::tau() / d(0.63);
    let closed = symbolic(
        Mount::Block,
        Periods::Any,
        &g,
        -0.63,
        [0.05, 9.81, -0.03],
        t,
    );
    let mut p = Parameters::<D>::zero(0.63);
    p.acceleration = [0.05, 9.81, -0.03].map(d);
    let q = integrate_gyro(
        &p,
        &g,
        GyroMount::Block,
        Model::Complete,
        AngleTreatment::Exact,
        t,
    )
    .unwrap();
    assert!((closed[0][1] - q.attitude[1]).abs().to_f64() > 1e-6);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn random_gyro_errors_agree_with_the_quadrature(
        values in proptest::array::uniform12(-1.0f64..1.0),
        rate in prop_oneof![0.05f64..2.0, -2.0f64..-0.05],
        periods in 0.3f64..60.0,
    ) {
        let g = gyro_errors(&values);
        let t = d(periods) * D::tau() / d(rate.abs());
        check(Mount::Block, Periods::Any, &g, rate, t);
        check(Mount::Platform, Periods::Any, &g, rate, t);
    }
}

#[test]
fn derive_gyro_prints_the_per_parameter_forms() {
    // Exact forms (rationals and symbols): no float to round.
    for periods in ["whole", "any"] {
        let (code, out, err) = crate::cli::rotmod(&["derive", "--gyro", "--periods", periods]);
        assert_eq!(code, 0, "{err}");
        snapshot!(format!("derive_gyro_{periods}"), out);
    }
    let (code, out, err) = crate::cli::rotmod(&["derive", "--gyro", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    let block = &doc["mounts"][0];
    assert_eq!(block["mount"], "block");
    assert_eq!(block["parameters"].as_array().unwrap().len(), 12);
    let g1y = &block["parameters"][1];
    assert_eq!(g1y["symbol"], "G1y");
    assert_eq!(g1y["psi"][1], "-T*w");
}

#[test]
fn derive_gyro_gives_a_schedule_per_cycle() {
    let (code, out, err) = crate::cli::rotmod(&[
        "derive",
        "--gyro",
        "--scenario",
        "scenarios/schemes/four-stage-180.toml",
    ]);
    assert_eq!(code, 0, "{err}");
    snapshot!("derive_gyro_four_stage_180", out);
    // A file that is not there is bad input, named.
    let (code, _, err) = crate::cli::rotmod(&["derive", "--gyro", "--scenario", "no-such.toml"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no-such.toml"), "{err}");
}

/// ψ, ΔV, ΔS of `states` evaluated with the gyro errors `gyro`.
fn evaluate_states(
    states: &rotmod::model::schedule::gyro::GyroStates,
    gyro: &GyroErrors<D>,
    a: [f64; 3],
) -> [[D; 3]; 3] {
    let value = |v: &Var| -> Option<D> {
        Some(match v {
            Var::Pi => D::tau() * d(0.5),
            symbol!("a_#", i) => d(a[i.index()]),
            other => return gyro.value(other),
        })
    };
    [0, 1, 2]
        .map(|q| [0, 1, 2].map(|i| eval_direct(&states[q][i], &value).expect("every value given")))
}

fn check_schedule(
    name: &str,
    schedule: &rotmod::model::schedule::Schedule,
    gyro: &GyroErrors<D>,
    mount: Mount,
) {
    use num_traits::ToPrimitive;
    let a = [0.05, 9.81, -0.03];
    let derivation =
        rotmod::model::schedule::gyro::GyroScheduleDerivation::with_mount(schedule, mount).unwrap();
    let cycle = derivation.cycle.to_f64().unwrap();
    let p_len = derivation.super_cycle().to_f64().unwrap();
    let mut p = Parameters::<D>::zero(0.0);
    p.acceleration = a.map(d);
    let largest = 1e-4;
    // One cycle, one super-cycle, and 7 super-cycles by the growth law.
    for (what, states, t) in [
        ("cycle", derivation.cycle_end.clone(), cycle),
        ("super-cycle", derivation.super_cycle_end.clone(), p_len),
        (
            "7 super-cycles",
            derivation.after_super_cycles(7),
            7.0 * p_len,
        ),
    ] {
        let closed = evaluate_states(&states, gyro, a);
        let q = rotmod::numeric::proof::gyro_quadrature::integrate_gyro_schedule(
            &p,
            gyro,
            schedule,
            numeric_mount(mount),
            Model::Complete,
            AngleTreatment::Exact,
            d(t),
        )
        .unwrap();
        for (quantity, c, n, scale) in [
            ("psi", closed[0], q.attitude, largest * t),
            ("dV", closed[1], q.velocity, largest * t * t * 10.0),
            ("dS", closed[2], q.position, largest * t * t * t * 10.0),
        ] {
            for i in 0..3 {
                let diff = (c[i] - n[i]).abs().to_f64();
                assert!(
                    diff <= TIGHT * scale,
                    "{name} {mount:?} {what}: {quantity}[{i}] closed {} vs quadrature {} (diff {diff:e})",
                    c[i].to_f64(),
                    n[i].to_f64()
                );
            }
        }
    }
}

#[test]
fn every_shipped_schedule_agrees_with_the_quadrature() {
    let values = [
        0.3, -0.7, 0.5, 0.9, -0.2, 0.4, 0.1, -0.6, 0.8, -0.3, 0.2, 0.7,
    ];
    let g = gyro_errors(&values);
    let mut checked = 0;
    for scheme in rotmod::model::schedule::schemes::shipped_schemes() {
        if let rotmod::Platform::Schedule(s) = &scheme.platform {
            for mount in [Mount::Block, Mount::Platform] {
                check_schedule(&scheme.name, s, &g, mount);
            }
            checked += 1;
        }
    }
    assert!(checked >= 4, "{checked} schedules");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]
    #[test]
    fn random_schedules_agree_with_the_quadrature(
        stages in proptest::collection::vec((0usize..3, -4i32..=4, 1u32..40, 0u32..20, 0u32..20), 1..4),
        values in proptest::array::uniform12(-1.0f64..1.0),
    ) {
        let stages: Vec<rotmod::model::schedule::Stage> = stages
            .into_iter()
            .map(|(axis, quarters, turn, before, after)| rotmod::model::schedule::Stage {
                axis: rotmod::algebra::symbol::Axis::ALL[axis],
                angle: 90.0 * f64::from(quarters),
                duration: f64::from(turn),
                dwell_before: f64::from(before),
                dwell_after: f64::from(after),
            })
            .collect();
        let s = rotmod::model::schedule::Schedule::new(stages).unwrap();
        for mount in [Mount::Block, Mount::Platform] {
            check_schedule("random", &s, &gyro_errors(&values), mount);
        }
    }
}
