//! The nonlinear strapdown navigation against the linear ODE (issue 19):
//! scaling every error by +s and −s and taking half the difference leaves
//! the odd part, the first order plus the third; so the half difference
//! agrees with the linear solution to a relative s², a quarter when s
//! halves.

use rotmod::Platform;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::{NavigationSettings, Vertical};
use rotmod::numeric::proof::navigation_ode::{NavigationErrors, OdeSteps, integrate_navigation};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::simulate::navigation_strapdown::simulate_navigation;
use rotmod::numeric::simulate::strapdown::StrapdownSteps;

const GRAVITY: f64 = 9.80665;

/// The tactical IMU times s, at rest.
fn errors(s: f64) -> (Parameters<f64>, GyroErrors<f64>) {
    crate::tactical_imu::tactical_errors(s, [0.0, GRAVITY, 0.0])
}

fn plan_of(name: &str, t: f64) -> RatePlan<f64> {
    match shipped_scheme(name).expect("shipped").platform {
        Platform::Continuous(w) => RatePlan::continuous(w, t),
        Platform::Schedule(s) => RatePlan::schedule(&s).unwrap(),
    }
}

/// ψ, δV, δS and φ as one list of four vectors.
type Quantities = [[f64; 3]; 4];

fn linear(nav: &NavigationSettings, plan: &RatePlan<f64>, s: f64, t: f64) -> Quantities {
    let (p, g) = errors(s);
    let e: NavigationErrors<f64> =
        integrate_navigation(&p, &g, nav, plan, t, OdeSteps::default()).unwrap();
    [
        e.attitude,
        e.velocity,
        e.position,
        e.true_frame_attitude(nav),
    ]
}

/// Half the difference of the runs at +s and −s: the odd part.
fn odd_part(nav: &NavigationSettings, plan: &RatePlan<f64>, s: f64, t: f64) -> Quantities {
    let at = |s: f64| {
        let (p, g) = errors(s);
        let r = simulate_navigation(&p, &g, nav, plan, t, StrapdownSteps::default()).unwrap();
        let e = r.errors;
        [e.attitude, e.velocity, e.position, r.true_frame_attitude]
    };
    let (plus, minus) = (at(s), at(-s));
    std::array::from_fn(|q| std::array::from_fn(|i| (plus[q][i] - minus[q][i]) / 2.0))
}

/// |odd part − linear| / |linear| per quantity.
fn relative_gaps(nav: &NavigationSettings, plan: &RatePlan<f64>, s: f64, t: f64) -> [f64; 4] {
    relative_gaps_against(nav, nav, plan, s, t)
}

fn relative_gaps_against(
    simulated: &NavigationSettings,
    linearised: &NavigationSettings,
    plan: &RatePlan<f64>,
    s: f64,
    t: f64,
) -> [f64; 4] {
    let (a, b) = (
        odd_part(simulated, plan, s, t),
        linear(linearised, plan, s, t),
    );
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    std::array::from_fn(|q| norm(std::array::from_fn(|i| a[q][i] - b[q][i])) / norm(b[q]))
}

/// The relative gap's fall when s halves: 4 for an s² gap, up to the
/// fifth-order terms, whose share is the errors' size squared again (ψ up
/// to 0.1 rad about the turn axis here, so a few per cent): 3.6 to 4.4
/// accepts that and rejects an s¹ gap (2) or none (1).
const SECOND_ORDER: std::ops::RangeInclusive<f64> = 3.6..=4.4;

/// Held and open verticals, the loop and the Earth rate on, on three
/// motions; T = 1500 s is 0.3 of a Schuler period (ω_s·T = 1.9 rad), so
/// the loop has turned the errors well away from open loop.
#[test]
fn the_half_difference_agrees_with_the_linear_equations_to_s_squared() {
    let t = 1500.0;
    for (name, vertical) in [
        ("static", Vertical::Held),
        ("continuous", Vertical::Held),
        ("dual-axis-16", Vertical::Open),
    ] {
        let nav = NavigationSettings {
            latitude: Some(50.45),
            vertical,
            ..NavigationSettings::default()
        };
        let plan = plan_of(name, t);
        let (full, half) = (
            relative_gaps(&nav, &plan, 1.0, t),
            relative_gaps(&nav, &plan, 0.5, t),
        );
        let ratios: [f64; 4] = std::array::from_fn(|q| full[q] / half[q]);
        let shown = full.map(|x| format!("{x:.2e}"));
        eprintln!(
            "{name} {vertical:?}: relative gaps at s = 1 {shown:?}, ratios s -> s/2 {ratios:.3?}"
        );
        for (q, ratio) in ratios.iter().enumerate() {
            assert!(
                SECOND_ORDER.contains(ratio),
                "{name}: quantity {q} ratio {ratio}"
            );
        }
    }
}

#[test]
fn the_check_rejects_a_linear_model_without_the_loop() {
    // The same simulation against the linear equations with the Schuler
    // term left out: their gap is first order, it does not fall with s.
    let t = 1500.0;
    let nav = NavigationSettings {
        latitude: Some(50.45),
        ..NavigationSettings::default()
    };
    let wrong = NavigationSettings {
        schuler: false,
        ..nav
    };
    let plan = plan_of("continuous", t);
    let full = relative_gaps_against(&nav, &wrong, &plan, 1.0, t);
    let half = relative_gaps_against(&nav, &wrong, &plan, 0.5, t);
    let ratios: [f64; 4] = std::array::from_fn(|q| full[q] / half[q]);
    eprintln!("without the loop: ratios {ratios:.3?}");
    // δV and δS feel the loop (ψ does not: its equation has no δg).
    assert!(
        ratios[1..3].iter().all(|r| (0.9..1.1).contains(r)),
        "{ratios:?}"
    );
}

#[test]
fn the_simulation_refuses_a_vehicle_not_at_rest() {
    let (mut p, g) = errors(1.0);
    p.acceleration = [0.0, 9.81, 0.0];
    let nav = NavigationSettings::default();
    let err = simulate_navigation(
        &p,
        &g,
        &nav,
        &plan_of("static", 10.0),
        10.0,
        StrapdownSteps::default(),
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "motion.acceleration = [0.0, 9.81, 0.0]: must be [0, 9.80665, 0] (navigation.gravity, up) for the nonlinear navigation, whose vehicle is at rest"
    );
}
