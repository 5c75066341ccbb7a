//! The navigation loop's closed forms (`numeric::navigation`) against the
//! independent proof, the order-16 collocation of the same equations
//! (`numeric::proof::navigation_ode`), both in double-double: every
//! shipped scheme, random schedules, the loop and the Earth rate on and
//! off, the vertical held and open, each accelerometer and gyro family, at
//! resonance (ω = ω_s) and at ω = 1e-9 rad/s.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use rotmod::Scenario;
use rotmod::model::navigation::{Navigation, Vertical};
use rotmod::model::schedule::Platform;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::model::sources::Source;
use rotmod::numeric::navigation::run::{NavigationErrors, navigation_errors};
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::{NavigationSettings, Vertical as ProofVertical};
use rotmod::numeric::proof::navigation_ode::{OdeSteps, integrate_navigation};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

/// The closed form against the ODE: 1e-20 relative per state vector. The
/// ODE is converged to 1e-24 or better at its default steps
/// (tests/navigation_proof.rs: step halving, order 16); the closed form's
/// exponentials lose about 2ˢ·ε_dd ≈ 1e-28 in their s squarings and a
/// few hundred roundings in the products of 9×9 maps. 1e-20 is the
/// issue's figure and leaves four digits for a long run's growth.
const AGREEMENT: f64 = 1e-20;

const GRAVITY: f64 = 9.80665;

/// The tactical IMU of tests/navigation_proof.rs, every family set.
pub fn errors() -> BTreeMap<Source, Matrix3<f64>> {
    let mut m = BTreeMap::new();
    m.insert(
        Source::Bias,
        Matrix3::from_diagonal(&Vector3::new(9.8e-3, 4.9e-3, -7.4e-3)),
    );
    m.insert(
        Source::ScaleFactor,
        Matrix3::from_diagonal(&Vector3::new(3.0e-4, -2.0e-4, 1.5e-4)),
    );
    m.insert(
        Source::NonOrthogonality,
        Matrix3::new(
            0.0, 1.0e-4, -2.0e-4, 1.5e-4, 0.0, 0.5e-4, -1.0e-4, 2.0e-4, 0.0,
        ),
    );
    m.insert(
        Source::GyroBias,
        Matrix3::from_diagonal(&Vector3::new(3e-6, -2e-6, 4e-6)),
    );
    m.insert(
        Source::GyroScale,
        Matrix3::from_diagonal(&Vector3::new(1e-4, -2e-4, 1.5e-4)),
    );
    m.insert(
        Source::GyroNonOrthogonality,
        Matrix3::new(0.0, 5e-5, -3e-5, 4e-5, 0.0, 2e-5, -6e-5, 1e-5, 0.0),
    );
    m
}

/// A scenario at rest (A_P = (0, g, 0)) with `errors`, `platform`, T.
fn scenario(platform: Platform, errors: BTreeMap<Source, Matrix3<f64>>, duration: f64) -> Scenario {
    Scenario {
        name: "navigation".into(),
        platform,
        angle_error: 0.0,
        errors,
        acceleration: Vector3::new(0.0, GRAVITY, 0.0),
        duration,
        ..Scenario::paper_experiment()
    }
}

/// The proof's inputs, built from the scenario's numbers on its own side.
fn proof_inputs(s: &Scenario) -> (Parameters<D>, GyroErrors<D>, RatePlan<D>) {
    let e = |src: Source| s.error(src).map(D::from);
    let mut p = Parameters::<D>::zero(0.0);
    let (k0, k1, k2) = (
        e(Source::Bias),
        e(Source::ScaleFactor),
        e(Source::NonOrthogonality),
    );
    p.set_axes(Source::Bias, std::array::from_fn(|i| k0[(i, i)]));
    p.set_axes(Source::ScaleFactor, std::array::from_fn(|i| k1[(i, i)]));
    p.set_matrix(
        Source::NonOrthogonality,
        std::array::from_fn(|i| std::array::from_fn(|j| k2[(i, j)])),
    );
    p.acceleration = std::array::from_fn(|i| D::from(s.acceleration[i]));
    let g = GyroErrors::of_scenario(s);
    let plan = match &s.platform {
        Platform::Continuous(w) => RatePlan::continuous(D::from(*w), D::from(s.duration)),
        Platform::Schedule(schedule) => RatePlan::schedule(schedule).unwrap(),
    };
    (p, g, plan)
}

fn proof_settings(nav: &Navigation) -> NavigationSettings {
    NavigationSettings {
        schuler: nav.schuler,
        latitude: nav.latitude,
        vertical: match nav.vertical {
            Vertical::Held => ProofVertical::Held,
            Vertical::Open => ProofVertical::Open,
        },
        earth_rate: nav.earth_rate,
        earth_radius: nav.earth_radius,
        gravity: nav.gravity,
    }
}

/// Below this (rad, m/s, m) a state is an exact zero and its rounding: the
/// ODE's ψ with no gyro error is 1e-35 from products of Ω with zeros.
const ZERO: f64 = 1e-30;

/// The largest relative gap of ψ, δV, δS (vector norms) between the
/// closed form and the ODE; a state below [`ZERO`] in both counts 0.
fn gap(s: &Scenario, nav: &Navigation) -> f64 {
    let closed: NavigationErrors<D> = navigation_errors(s, nav).unwrap();
    let (p, g, plan) = proof_inputs(s);
    let ode = integrate_navigation(
        &p,
        &g,
        &proof_settings(nav),
        &plan,
        D::from(s.duration),
        OdeSteps::default(),
    )
    .unwrap();
    let norm = |x: [D; 3]| x.iter().map(|v| v.to_f64().powi(2)).sum::<f64>().sqrt();
    let one = |x: [D; 3], y: [D; 3]| {
        let diff: [D; 3] = std::array::from_fn(|i| x[i] - y[i]);
        if norm(x).max(norm(y)) < ZERO {
            0.0
        } else {
            norm(diff) / norm(y)
        }
    };
    one(closed.attitude, ode.attitude)
        .max(one(closed.velocity, ode.velocity))
        .max(one(closed.position, ode.position))
}

fn navigating(latitude: Option<f64>, vertical: Vertical, schuler: bool) -> Navigation {
    Navigation {
        schuler,
        latitude,
        vertical,
        ..Navigation::default()
    }
}

#[test]
fn every_shipped_scheme_agrees_with_the_ode() {
    // The loop, the Earth rate at 50.45° and the open vertical (every
    // coupling of F), every error, T = 2000 s (whole and part cycles).
    let nav = navigating(Some(50.45), Vertical::Open, true);
    for scheme in shipped_schemes() {
        let s = scenario(scheme.platform.clone(), errors(), 2000.0);
        let g = gap(&s, &nav);
        eprintln!("{}: {g:.2e}", scheme.name);
        assert!(g < AGREEMENT, "{}: {g:e}", scheme.name);
    }
}

#[test]
fn every_setting_of_the_loop_agrees_with_the_ode() {
    // Loop on/off × Earth rate on/off × held/open, static and rotating.
    for platform in [Platform::Continuous(0.0), Platform::Continuous(0.63)] {
        for latitude in [None, Some(-33.0)] {
            for vertical in [Vertical::Held, Vertical::Open] {
                for schuler in [false, true] {
                    let nav = navigating(latitude, vertical, schuler);
                    let s = scenario(platform.clone(), errors(), 1500.0);
                    let g = gap(&s, &nav);
                    assert!(g < AGREEMENT, "{platform:?} {nav:?}: {g:e}");
                }
            }
        }
    }
}

#[test]
fn each_family_alone_agrees_with_the_ode() {
    // One accelerometer or gyro family at a time, on the 16-position
    // scheme-like quarter-turn platform and continuous rotation.
    let nav = navigating(Some(50.45), Vertical::Held, true);
    for (source, value) in errors() {
        let mut one = BTreeMap::new();
        one.insert(source, value);
        for platform in [
            Platform::Continuous(-0.4),
            shipped_schemes()[1].platform.clone(),
        ] {
            let s = scenario(platform, one.clone(), 1800.0);
            let g = gap(&s, &nav);
            assert!(g < AGREEMENT, "{source:?}: {g:e}");
        }
    }
}

#[test]
fn resonance_and_a_near_static_rate_agree_with_the_ode() {
    // ω = ω_s (where the harmonic solve's (F − iωI)⁻¹ is singular) and
    // ω = 1e-9 rad/s (a period of 200 years: one part turn), T = 5400 s.
    let nav = navigating(None, Vertical::Held, true);
    let resonance = nav.schuler_frequency();
    for w in [resonance, -resonance, 1e-9] {
        let s = scenario(Platform::Continuous(w), errors(), 5400.0);
        let g = gap(&s, &nav);
        eprintln!("w = {w:e}: {g:.2e}");
        assert!(g < AGREEMENT, "w = {w}: {g:e}");
    }
}

#[test]
fn the_angle_error_is_refused() {
    let mut s = scenario(Platform::Continuous(0.0), errors(), 100.0);
    s.angle_error = 1e-3;
    let e = navigation_errors::<f64>(&s, &Navigation::default()).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("platform.angle_error = 0.001: must be 0 with [navigation]")
    );
}

/// A stage of any angle about any axis, quarter turns among them (whose
/// cycles the closed form groups and raises to a power).
fn any_stage() -> impl proptest::strategy::Strategy<Value = rotmod::model::schedule::Stage> {
    use proptest::prelude::*;
    crate::strategies::stage_turning_by(prop_oneof![
        -540.0f64..540.0,
        (-4i32..=4).prop_map(|k| f64::from(k) * 90.0)
    ])
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 12, ..Default::default() })]

    #[test]
    fn random_schedules_agree_with_the_ode(
        stages in proptest::collection::vec(any_stage(), 1..5),
        cycles in 0u32..9,
        fraction in 0.0f64..1.0,
        latitude in proptest::option::of(-80.0f64..80.0),
        open in proptest::bool::ANY,
        schuler in proptest::bool::ANY,
    ) {
        let schedule = rotmod::model::schedule::Schedule::new(stages).unwrap();
        let t = (schedule.cycle() * (f64::from(cycles) + fraction)).max(10.0);
        let vertical = if open { Vertical::Open } else { Vertical::Held };
        let nav = navigating(latitude, vertical, schuler);
        let s = scenario(Platform::Schedule(schedule), errors(), t);
        let g = gap(&s, &nav);
        proptest::prop_assert!(g < AGREEMENT, "{g:e} at T = {t}");
    }
}

#[test]
fn a_turn_by_zero_degrees_is_a_dwell() {
    // A stage turning by 0° over its duration (rate 0 about x): its
    // forcing's cos θ = 1 term is constant, not a harmonic (the proptest
    // found the closed form dropping it: gaps of 0.3 and 0.8).
    let stages = vec![
        rotmod::model::schedule::Stage {
            axis: rotmod::algebra::symbol::Axis::X,
            angle: 0.0,
            duration: 4.0,
            dwell_before: 0.0,
            dwell_after: 0.0,
        },
        rotmod::model::schedule::Stage {
            axis: rotmod::algebra::symbol::Axis::Z,
            angle: 90.0,
            duration: 3.0,
            dwell_before: 1.0,
            dwell_after: 2.0,
        },
    ];
    let schedule = rotmod::model::schedule::Schedule::new(stages).unwrap();
    let s = scenario(Platform::Schedule(schedule), errors(), 95.0);
    let g = gap(&s, &navigating(Some(10.0), Vertical::Held, true));
    assert!(g < AGREEMENT, "{g:e}");
}

#[test]
fn a_run_of_days_agrees_with_the_ode() {
    // One day (17 Schuler periods, 1375 turns of the table at 0.1 rad/s
    // in one map raised to a power) against the ODE's 3·10⁴-odd steps:
    // the closed form's powers stay within the same 1e-20 (measured: 1e-25).
    let nav = navigating(Some(50.45), Vertical::Held, true);
    for platform in [
        Platform::Continuous(0.1),
        shipped_schemes()[4].platform.clone(),
    ] {
        let s = scenario(platform, errors(), 86_400.0);
        let g = gap(&s, &nav);
        eprintln!("one day: {g:.2e}");
        assert!(g < AGREEMENT, "{g:e}");
    }
}
