//! The nonlinear strapdown simulation against the first-order quadrature
//! (issue 18): their difference is second order in the errors.

use rotmod::Platform;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::Schedule;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::numeric::proof::gyro_quadrature::{
    AttitudeErrors, integrate_gyro, integrate_gyro_schedule,
};
use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::simulate::strapdown::{StrapdownSteps, simulate_strapdown};

/// The tactical IMU times s, A_P slightly off the vertical.
fn errors(s: f64) -> (Parameters<f64>, GyroErrors<f64>) {
    crate::tactical_imu::tactical_errors(s, [0.05, 9.81, -0.03])
}

/// A motion: a shipped scheme's plan, or continuous rotation.
enum Motion {
    Continuous(f64),
    Schedule(Schedule),
}

fn motion(name: &str) -> Motion {
    match shipped_scheme(name).expect("shipped").platform {
        Platform::Continuous(w) => Motion::Continuous(w),
        Platform::Schedule(s) => Motion::Schedule(s),
    }
}

fn linear(m: &Motion, s: f64, mount: GyroMount, t: f64) -> AttitudeErrors<f64> {
    let (mut p, g) = errors(s);
    let (model, angle) = (Model::Complete, AngleTreatment::Exact);
    match m {
        Motion::Continuous(w) => {
            p.rate = *w;
            integrate_gyro(&p, &g, mount, model, angle, t).unwrap()
        }
        Motion::Schedule(sc) => {
            integrate_gyro_schedule(&p, &g, sc, mount, model, angle, t).unwrap()
        }
    }
}

fn nonlinear(m: &Motion, s: f64, t: f64) -> AttitudeErrors<f64> {
    let (p, g) = errors(s);
    let plan = match m {
        Motion::Continuous(w) => RatePlan::continuous(*w, t),
        Motion::Schedule(sc) => RatePlan::schedule(sc).unwrap(),
    };
    simulate_strapdown(&p, &g, &plan, t, StrapdownSteps::default()).unwrap()
}

/// |simulation − first order| for ψ, ΔV, ΔS.
fn gap(m: &Motion, s: f64, mount: GyroMount, t: f64) -> [f64; 3] {
    let (a, b) = (nonlinear(m, s, t), linear(m, s, mount, t));
    let norm = |x: [f64; 3], y: [f64; 3]| {
        x.iter()
            .zip(y)
            .map(|(u, v)| (u - v).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    [
        norm(a.attitude, b.attitude),
        norm(a.velocity, b.velocity),
        norm(a.position, b.position),
    ]
}

/// gap(s)/gap(s/2) per quantity, s = 1.
fn ratios(m: &Motion, mount: GyroMount, t: f64) -> [f64; 3] {
    let (full, half) = (gap(m, 1.0, mount, t), gap(m, 0.5, mount, t));
    std::array::from_fn(|q| full[q] / half[q])
}

/// Second order: a ratio of 4 up to the third-order terms, whose relative
/// size is that of the errors times the angles they build up (ψ ≲ 3e-3
/// here, a scale error 3e-4 times turns of a few radians): 4·(1 ± 2.5%)
/// leaves room for those and rejects first order (ratio 2) by far.
const SECOND_ORDER: std::ops::RangeInclusive<f64> = 3.9..=4.1;

/// (scheme, run length s): whole cycles and a partial one.
const RUNS: [(&str, f64); 4] = [
    ("continuous", 301.7),
    ("reversing", 65.0),
    ("four-stage-180", 800.0),
    ("dual-axis-16", 400.0),
];

#[test]
fn the_strapdown_simulation_differs_from_first_order_at_second_order() {
    for (name, t) in RUNS {
        let m = motion(name);
        let r = ratios(&m, GyroMount::Block, t);
        let g = gap(&m, 1.0, GyroMount::Block, t);
        let l = linear(&m, 1.0, GyroMount::Block, t);
        eprintln!(
            "{name} T={t}: gap psi {:.3e} dV {:.3e} dS {:.3e}; |first order| psi {:.3e} dV {:.3e} dS {:.3e}; ratios {:.4} {:.4} {:.4}",
            g[0],
            g[1],
            g[2],
            l.attitude.iter().map(|x| x * x).sum::<f64>().sqrt(),
            l.velocity.iter().map(|x| x * x).sum::<f64>().sqrt(),
            l.position.iter().map(|x| x * x).sum::<f64>().sqrt(),
            r[0],
            r[1],
            r[2]
        );
        for (q, ratio) in r.iter().enumerate() {
            assert!(
                SECOND_ORDER.contains(ratio),
                "{name}: quantity {q} ratio {ratio}"
            );
        }
    }
}

#[test]
fn the_ratio_rejects_equations_that_are_not_the_blocks() {
    // The platform mount's equations (dψ/dt = G0, no rate seen) are not
    // the strapdown block's: against the simulation their gap is first
    // order, the ratio about 2, outside SECOND_ORDER.
    let m = motion("four-stage-180");
    let r = ratios(&m, GyroMount::Platform, 800.0);
    eprintln!("platform equations against the strapdown run: ratios {r:?}");
    assert!(r.iter().any(|x| !SECOND_ORDER.contains(x)), "{r:?}");
    assert!(r.iter().all(|x| (1.8..=2.2).contains(x)), "{r:?}");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 16, ..Default::default() })]

    #[test]
    fn random_schedules_differ_from_first_order_at_second_order(
        stages in proptest::collection::vec(crate::strategies::any_stage(), 1..5),
        cycles in 0u32..4,
        fraction in 0.0f64..1.0,
    ) {
        let schedule = Schedule::new(stages).unwrap();
        // At least 10 s, so that the second-order gap is far above the
        // f64 rounding of the run.
        let t = (schedule.cycle() * (f64::from(cycles) + fraction)).max(10.0);
        let r = ratios(&Motion::Schedule(schedule), GyroMount::Block, t);
        for ratio in r {
            proptest::prop_assert!(SECOND_ORDER.contains(&ratio), "ratios {r:?} at T = {t}");
        }
    }
}
