//! The independent proof of issue 19's navigation loop: the high-order
//! ODE integration of the linear error equations against formulas written
//! by hand, its convergence under step halving, and the figures.

use rotmod::Platform;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::{NavigationSettings, Vertical};
use rotmod::numeric::proof::navigation_ode::{NavigationErrors, OdeSteps};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

use crate::navigation_efficiency::{
    GRAVITY, HORIZONTAL_BIAS, biased, d, horizontal, run, still_and_turning,
};

fn plan_of(name: &str, t: f64) -> RatePlan<D> {
    match shipped_scheme(name).expect("shipped").platform {
        Platform::Continuous(w) => RatePlan::continuous(d(w), d(t)),
        Platform::Schedule(s) => RatePlan::schedule(&s).unwrap(),
    }
}

/// ω_s = √(g/R) in double-double, from the defaults.
fn schuler() -> D {
    (d(GRAVITY) / d(6_371_000.0)).sqrt()
}

/// |x − y|/|y|, as f64.
fn relative(x: D, y: D) -> f64 {
    ((x - y) / y).abs().to_f64()
}

/// The ODE's error against a formula: 1e-20 relative. The ODE's own
/// convergence (below) is 1e-24 at the default steps, and the formulas
/// are a few double-double operations (1e-30), so 1e-20 is what the issue
/// asks and still leaves four digits.
const FORMULA: f64 = 1e-20;

#[test]
fn a_static_bias_oscillates_at_the_schuler_frequency() {
    // Schuler on, no Earth rate, vertical held: δV = b·sin(ω_s t)/ω_s,
    // δS = b(1 − cos ω_s t)/ω_s², per horizontal axis (the claim).
    let (bx, bz, t) = (4.9e-4, -7.4e-3, 5400.0);
    let nav = NavigationSettings::default();
    let e = run(
        &biased([bx, 0.0, bz]),
        &GyroErrors::zero(),
        &nav,
        &RatePlan::continuous(d(0.0), d(t)),
        t,
        OdeSteps::default(),
    );
    let w = schuler();
    let (c, s) = (w * d(t)).cos_sin();
    for (axis, b) in [(0, bx), (2, bz)] {
        assert!(relative(e.velocity[axis], d(b) * s / w) < FORMULA);
        assert!(relative(e.position[axis], d(b) * (d(1.0) - c) / (w * w)) < FORMULA);
    }
    assert_eq!((e.velocity[1], e.position[1]), (d(0.0), d(0.0)));
    // The loop open: b·t, b·t²/2.
    let open = NavigationSettings {
        schuler: false,
        ..nav
    };
    let e = run(
        &biased([bx, 0.0, bz]),
        &GyroErrors::zero(),
        &open,
        &RatePlan::continuous(d(0.0), d(t)),
        t,
        OdeSteps::default(),
    );
    assert!(relative(e.position[0], d(bx) * d(t) * d(t) / d(2.0)) < FORMULA);
}

/// A north bias b in the block under continuous rotation about y, the
/// loop closed, no Earth rate: C(t)ᵀ·(b, 0, 0) = b(cos ωt, 0, sin ωt)
/// drives x'' + ω_s²x = b cos ωt and z'' + ω_s²z = b sin ωt from rest, so
/// x = b(cos ω_s t − cos ωt)/(ω² − ω_s²) and
/// z = b((ω/ω_s) sin ω_s t − sin ωt)/(ω² − ω_s²) (solved by hand).
fn driven(b: D, w: D, t: f64) -> ([D; 2], [D; 2]) {
    let ws = schuler();
    let t = d(t);
    let (cs, ss) = (ws * t).cos_sin();
    let (c, s) = (w * t).cos_sin();
    let k = b / (w * w - ws * ws);
    let position = [k * (cs - c), k * (w / ws * ss - s)];
    let velocity = [k * (w * s - ws * ss), k * (w * cs - w * c)];
    (position, velocity)
}

#[test]
fn a_rotating_bias_is_a_driven_schuler_oscillator() {
    let (b, w, t) = (4.9e-4, 0.63, 5400.0);
    let e = run(
        &biased([b, 0.0, 0.0]),
        &GyroErrors::zero(),
        &NavigationSettings::default(),
        &RatePlan::continuous(d(w), d(t)),
        t,
        OdeSteps::default(),
    );
    let (position, velocity) = driven(d(b), d(w), t);
    for (i, axis) in [0, 2].into_iter().enumerate() {
        assert!(relative(e.position[axis], position[i]) < FORMULA, "{axis}");
        assert!(relative(e.velocity[axis], velocity[i]) < FORMULA, "{axis}");
    }
}

/// δV and δS of dδV/dt = a − 2Ω × δV from rest, a constant: with k the
/// unit Earth axis and θ = 2Ω·σ, e^{−θ[k×]}a = a cos θ − (k × a) sin θ +
/// k(k·a)(1 − cos θ), integrated once and twice over σ by hand.
fn coriolis(a: [D; 3], rate: D, latitude: f64, t: f64) -> ([D; 3], [D; 3]) {
    let (cl, sl) = rotmod::numeric::proof::orientation::cos_sin_degrees::<D>(latitude);
    let k = nalgebra::Vector3::new(cl, sl, d(0.0));
    let a = nalgebra::Vector3::from(a);
    let (ka, along) = (k.cross(&a), k.dot(&a));
    let (two, t) = (d(2.0) * rate, d(t));
    let (c, s) = (two * t).cos_sin();
    let (v1, v2, v3) = (s / two, (d(1.0) - c) / two, t - s / two);
    let (s1, s2) = ((d(1.0) - c) / (two * two), t / two - s / (two * two));
    let s3 = t * t / d(2.0) - s1;
    let v = a * v1 - ka * v2 + k * (along * v3);
    let p = a * s1 - ka * s2 + k * (along * s3);
    ([v[0], v[1], v[2]], [p[0], p[1], p[2]])
}

#[test]
fn the_open_vertical_feeds_the_east_channel_through_coriolis() {
    // A vertical bias, the loop open, at 50.45°: the vertical velocity
    // error turns into the east channel through −2Ω × δV.
    let (b, latitude, t) = (4.9e-3, 50.45, 5400.0);
    let nav = NavigationSettings {
        schuler: false,
        latitude: Some(latitude),
        vertical: Vertical::Open,
        ..NavigationSettings::default()
    };
    let plan = RatePlan::continuous(d(0.0), d(t));
    let e = run(
        &biased([0.0, b, 0.0]),
        &GyroErrors::zero(),
        &nav,
        &plan,
        t,
        OdeSteps::default(),
    );
    let (v, p) = coriolis([d(0.0), d(b), d(0.0)], d(nav.earth_rate), latitude, t);
    for i in 0..3 {
        assert!(relative(e.velocity[i], v[i]) < FORMULA, "velocity {i}");
        assert!(relative(e.position[i], p[i]) < FORMULA, "position {i}");
    }
    // Held, nothing reaches the horizontal channels.
    let held = NavigationSettings {
        vertical: Vertical::Held,
        ..nav
    };
    let e = run(
        &biased([0.0, b, 0.0]),
        &GyroErrors::zero(),
        &held,
        &plan,
        t,
        OdeSteps::default(),
    );
    assert_eq!(e.position, [d(0.0); 3]);
}

/// Every error of the tests of issue 18 (a tactical IMU), at rest.
fn every_error() -> (Parameters<D>, GyroErrors<D>) {
    let mut p = biased([9.8e-3, 4.9e-3, -7.4e-3]);
    p.set_axes(Source::ScaleFactor, [3.0e-4, -2.0e-4, 1.5e-4].map(d));
    p.set_matrix(
        Source::NonOrthogonality,
        [
            [0.0, 1.0e-4, -2.0e-4],
            [1.5e-4, 0.0, 0.5e-4],
            [-1.0e-4, 2.0e-4, 0.0],
        ]
        .map(|row| row.map(d)),
    );
    let mut g = GyroErrors::zero();
    g.set_axes(Source::GyroBias, [3e-6, -2e-6, 4e-6].map(d));
    g.set_axes(Source::GyroScale, [1e-4, -2e-4, 1.5e-4].map(d));
    let gamma = [[0.0, 5e-5, -3e-5], [4e-5, 0.0, 2e-5], [-6e-5, 1e-5, 0.0]];
    g.set_matrix(Source::GyroNonOrthogonality, gamma.map(|row| row.map(d)));
    (p, g)
}

/// The largest of |Δψ|/|ψ|, |ΔδV|/|δV|, |ΔδS|/|δS| between two runs.
fn difference(a: &NavigationErrors<D>, b: &NavigationErrors<D>) -> f64 {
    let norm = |x: [D; 3]| x.iter().map(|v| v.to_f64().powi(2)).sum::<f64>().sqrt();
    let gap = |x: [D; 3], y: [D; 3]| {
        let diff: [D; 3] = std::array::from_fn(|i| x[i] - y[i]);
        norm(diff) / norm(y)
    };
    gap(a.attitude, b.attitude)
        .max(gap(a.velocity, b.velocity))
        .max(gap(a.position, b.position))
}

#[test]
fn halving_the_step_shows_order_16_and_reaches_1e_20() {
    // Every error, the loop and the Earth rate on, the vertical open (all
    // of F's couplings), T = 2000 s. Halving a step of order p divides the
    // error by 2^p, so successive differences fall by 2^16 = 65 536 once
    // the steps are in the asymptotic range and above double-double's
    // rounding (1e-29 relative here). Each scheme's three step sizes are
    // the first such (coarser, the ratio is pre-asymptotic; finer, the
    // rounding floor). Orders 14.5 to 18 accept 16 with the next term's
    // share and reject order 12 or 20.
    let (p, g) = every_error();
    let nav = NavigationSettings {
        latitude: Some(50.45),
        vertical: Vertical::Open,
        ..NavigationSettings::default()
    };
    let t = 2000.0;
    for (name, coarsest) in [("continuous", 120.0), ("dual-axis-16", 60.0)] {
        let plan = plan_of(name, t);
        let at = |degrees: f64| {
            let steps = OdeSteps {
                degrees,
                seconds: 4.0 * degrees,
            };
            run(&p, &g, &nav, &plan, t, steps)
        };
        let runs = [at(coarsest), at(coarsest / 2.0), at(coarsest / 4.0)];
        let (first, second) = (
            difference(&runs[0], &runs[1]),
            difference(&runs[1], &runs[2]),
        );
        let order = (first / second).log2();
        eprintln!("{name}: differences {first:.2e} {second:.2e}, observed order {order:.2}");
        assert!((14.5..18.0).contains(&order), "{name}: order {order}");
        // The default steps against half of them: below 1e-20.
        let default = run(&p, &g, &nav, &plan, t, OdeSteps::default());
        let finer = OdeSteps {
            degrees: OdeSteps::default().degrees / 2.0,
            seconds: OdeSteps::default().seconds / 2.0,
        };
        let reached = difference(&default, &run(&p, &g, &nav, &plan, t, finer));
        eprintln!("{name}: default steps within {reached:.2e}");
        assert!(reached < 1e-20, "{name}: {reached}");
    }
}

#[test]
fn the_efficiency_of_rotation_open_and_closed_loop() {
    // The issue: "for a horizontal bias of 0.05 mg, the efficiency of
    // rotation (static error / rotating error at T = 5400 s) is about 1700
    // open loop; with the loop closed it is about 100". ω = 0.63 rad/s,
    // the paper scenario's; no Earth rate (the paper's experiment has no
    // latitude); the bias along block x; position error |δS| horizontal.
    // Each side against its formula by hand (1e-20), and the ratios
    // printed beside the approximations ωT/2 and
    // (ω/ω_s)·tan(ω_s T/2).
    let (b, w, t) = (HORIZONTAL_BIAS, 0.63, 5400.0);
    let p = biased([b, 0.0, 0.0]);
    let ws = schuler();
    for schuler_loop in [false, true] {
        let nav = NavigationSettings {
            schuler: schuler_loop,
            ..NavigationSettings::default()
        };
        let (still, turning) = still_and_turning(&p, &nav, w, t);
        let (still_formula, turning_formula) = if schuler_loop {
            let (c, _) = (ws * d(t)).cos_sin();
            let (position, _) = driven(d(b), d(w), t);
            let norm = (position[0] * position[0] + position[1] * position[1]).sqrt();
            (d(b) * (d(1.0) - c) / (ws * ws), norm)
        } else {
            // Open loop: b t²/2 static; b(1 − cos ωT)/ω², b(T/ω − sin ωT/ω²)
            // rotating.
            let (c, s) = (d(w) * d(t)).cos_sin();
            let (wd, td) = (d(w), d(t));
            let x = d(b) * (d(1.0) - c) / (wd * wd);
            let z = d(b) * (td / wd - s / (wd * wd));
            (d(b) * td * td / d(2.0), (x * x + z * z).sqrt())
        };
        assert!(relative(horizontal(&still), still_formula) < FORMULA);
        assert!(relative(horizontal(&turning), turning_formula) < FORMULA);
        let ratio = (horizontal(&still) / horizontal(&turning)).to_f64();
        eprintln!(
            "schuler {schuler_loop}: static {:.4} m, rotating {:.6} m, efficiency {ratio:.2}",
            horizontal(&still).to_f64(),
            horizontal(&turning).to_f64()
        );
    }
    let wsf = ws.to_f64();
    eprintln!(
        "approximations: wT/2 = {:.2}, (w/ws) tan(ws T/2) = {:.2}",
        w * t / 2.0,
        w / wsf * (wsf * t / 2.0).tan()
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 8, ..Default::default() })]

    #[test]
    fn random_schedules_converge_to_1e_20_at_the_default_steps(
        stages in proptest::collection::vec(crate::strategies::any_stage(), 1..5),
        cycles in 0u32..4,
        fraction in 0.0f64..1.0,
        latitude in -80.0f64..80.0,
    ) {
        // Every error, the loop, the Earth rate and the open vertical; the
        // default steps against half of them, as for the shipped schemes.
        let schedule = rotmod::model::schedule::Schedule::new(stages).unwrap();
        let t = (schedule.cycle() * (f64::from(cycles) + fraction)).max(10.0);
        let plan = RatePlan::<D>::schedule(&schedule).unwrap();
        let (p, g) = every_error();
        let nav = NavigationSettings {
            latitude: Some(latitude),
            vertical: Vertical::Open,
            ..NavigationSettings::default()
        };
        let default = run(&p, &g, &nav, &plan, t, OdeSteps::default());
        let finer = OdeSteps { degrees: 15.0, seconds: 30.0 };
        let reached = difference(&default, &run(&p, &g, &nav, &plan, t, finer));
        proptest::prop_assert!(reached < 1e-20, "{reached:e} at T = {t}");
    }
}
