//! The figures of docs/navigation-notes.md, measured with the numeric
//! proof of the navigation loop: the efficiency of rotation at 50.45°,
//! loop open and closed, and the search for issue 19's "551 m against
//! 2647 m" case. A measurement, not a check (the checks are in
//! tests/navigation_proof.rs): `cargo bench --bench navigation_figures`.

use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::NavigationSettings;
use rotmod::numeric::proof::navigation_model::Vertical;
use rotmod::numeric::proof::navigation_ode::OdeSteps;
use rotmod::numeric::proof::navigation_ode::integrate_navigation;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::real::scalar::Real;

#[path = "../tests/navigation_efficiency.rs"]
mod navigation_efficiency;
use navigation_efficiency::{
    GRAVITY, HORIZONTAL_BIAS, biased, d, horizontal, run, still_and_turning,
};

/// One scenario of the tree, as its TOML file gives it (Δφ set to 0:
/// the navigation loop has no angle sensor).
struct Case {
    file: &'static str,
    rate: f64,
    bias: [f64; 3],
    scale: [f64; 3],
    /// xy, xz, yx, yz, zx, zy.
    nonorthogonality: [f64; 6],
    duration: f64,
}

const CASES: [Case; 3] = [
    Case {
        file: "paper-stim300",
        rate: 0.63,
        bias: [0.023, 0.0, 0.013],
        scale: [0.0; 3],
        nonorthogonality: [0.0; 6],
        duration: 5400.0,
    },
    Case {
        file: "tactical-grade",
        rate: 0.6283185307179586,
        bias: [9.8e-3, 4.9e-3, -7.4e-3],
        scale: [3.0e-4, -2.0e-4, 1.5e-4],
        nonorthogonality: [1.0e-4, -2.0e-4, 1.5e-4, 0.5e-4, -1.0e-4, 2.0e-4],
        duration: 3600.0,
    },
    Case {
        file: "slow-rotation",
        rate: 0.01,
        bias: [0.023, 0.0, 0.013],
        scale: [0.0; 3],
        nonorthogonality: [0.0; 6],
        duration: 7200.0,
    },
];

fn measure_the_issues_figures() {
    // The efficiency at 50.45° (the issue's example latitude), bias along
    // block x and along block z.
    let (w, t) = (0.63, 5400.0);
    for axis in [0, 2] {
        let mut bias = [0.0; 3];
        bias[axis] = HORIZONTAL_BIAS;
        let p = biased(bias);
        for schuler_loop in [false, true] {
            let nav = NavigationSettings {
                schuler: schuler_loop,
                latitude: Some(50.45),
                ..NavigationSettings::default()
            };
            let (still, turning) = still_and_turning(&p, &nav, w, t);
            eprintln!(
                "L = 50.45, bias axis {axis}, schuler {schuler_loop}: static {:.4} m rotating {:.6} m efficiency {:.2}",
                horizontal(&still).to_f64(),
                horizontal(&turning).to_f64(),
                (horizontal(&still) / horizontal(&turning)).to_f64()
            );
        }
    }
    // The open vertical's Coriolis feed of the east channel, case by case.
    for case in &CASES {
        let mut p = biased(case.bias);
        p.set_axes(Source::ScaleFactor, case.scale.map(d));
        let n = case.nonorthogonality;
        p.set_matrix(
            Source::NonOrthogonality,
            [[0.0, n[0], n[1]], [n[2], 0.0, n[3]], [n[4], n[5], 0.0]].map(|r| r.map(d)),
        );
        for rate in [case.rate, 0.0] {
            for t in [case.duration, 5400.0, 3600.0] {
                for schuler_loop in [true, false] {
                    let east = |vertical| {
                        let nav = NavigationSettings {
                            schuler: schuler_loop,
                            latitude: Some(50.45),
                            vertical,
                            ..NavigationSettings::default()
                        };
                        let plan = RatePlan::continuous(d(rate), d(t));
                        run(&p, &GyroErrors::zero(), &nav, &plan, t, OdeSteps::default()).position
                            [2]
                        .to_f64()
                    };
                    let (held, open) = (east(Vertical::Held), east(Vertical::Open));
                    eprintln!(
                        "{} rate {rate} T {t} schuler {schuler_loop}: east held {held:.1} open {open:.1} feed {:.1}",
                        case.file,
                        open - held
                    );
                }
            }
        }
    }
}

fn measure_the_coriolis_case_search() {
    // The issue: "an open vertical feeds the east channel through the
    // Coriolis term at first order: 551 m against 2647 m of east position
    // in one of our cases". Every case of the tree's scenarios, static and
    // at their rate, at several T and latitudes, the loop open and closed,
    // with no gyro error, a 1°/h bias on every gyro, or issue 18's
    // tactical gyro; printed when the feed (open − held, east) or the east
    // position is within 5 % of 551 m or 2647 m.
    let degree_per_hour = std::f64::consts::PI / 180.0 / 3600.0;
    let mut one_degree = GyroErrors::<f64>::zero();
    one_degree.set_axes(Source::GyroBias, [degree_per_hour; 3]);
    let mut tactical = one_degree.clone();
    tactical.set_axes(Source::GyroScale, [1e-4; 3]);
    let gamma = [[0.0, 5e-5, 5e-5], [5e-5, 0.0, 5e-5], [5e-5, 5e-5, 0.0]];
    tactical.set_matrix(Source::GyroNonOrthogonality, gamma);
    let gyros = [
        ("no gyro", GyroErrors::<f64>::zero()),
        ("1 deg/h", one_degree),
        ("tactical gyro", tactical),
    ];
    let near = |x: f64, y: f64| (x.abs() / y - 1.0).abs() < 0.05;
    for case in &CASES {
        let mut p = Parameters::<f64>::zero(0.0);
        p.set_axes(Source::Bias, case.bias);
        p.set_axes(Source::ScaleFactor, case.scale);
        let n = case.nonorthogonality;
        p.set_matrix(
            Source::NonOrthogonality,
            [[0.0, n[0], n[1]], [n[2], 0.0, n[3]], [n[4], n[5], 0.0]],
        );
        for acceleration in [[0.0, 9.81, 0.0], [0.0, GRAVITY, 0.0]] {
            p.acceleration = acceleration;
            for rate in [case.rate, 0.0] {
                for t in [case.duration, 5400.0, 3600.0] {
                    for latitude in [0.0, 15.0, 30.0, 45.0, 50.45, 60.0, 75.0] {
                        for schuler_loop in [true, false] {
                            for (gyro_name, g) in &gyros {
                                let east = |vertical| {
                                    let nav = NavigationSettings {
                                        schuler: schuler_loop,
                                        latitude: Some(latitude),
                                        vertical,
                                        ..NavigationSettings::default()
                                    };
                                    let plan = RatePlan::continuous(rate, t);
                                    integrate_navigation(&p, g, &nav, &plan, t, OdeSteps::default())
                                        .unwrap()
                                        .position[2]
                                };
                                let (held, open) = (east(Vertical::Held), east(Vertical::Open));
                                let feed = open - held;
                                if near(feed, 551.0) || near(held, 2647.0) || near(open, 2647.0) {
                                    eprintln!(
                                        "{} A_y {} rate {rate} T {t} L {latitude} schuler {schuler_loop} {gyro_name}: east held {held:.1} open {open:.1} feed {feed:.1}",
                                        case.file, acceleration[1]
                                    );
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

fn main() {
    measure_the_issues_figures();
    measure_the_coriolis_case_search();
}
