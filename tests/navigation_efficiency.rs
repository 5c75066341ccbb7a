//! The runs of the navigation proof that its tests
//! (`tests/navigation_proof.rs`) and its figures
//! (`benches/navigation_figures.rs`, which includes this file by `#[path]`)
//! both make: a bias at rest, its integration, the horizontal position
//! error and the efficiency of rotation's pair of runs, static and turning.
//! Written once, so that the figures the notes quote are those the tests
//! check.

use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::NavigationSettings;
use rotmod::numeric::proof::navigation_ode::{NavigationErrors, OdeSteps, integrate_navigation};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::real::dd::DoubleDouble as D;

pub fn d(x: f64) -> D {
    D::from(x)
}

/// g of the defaults: the vehicle at rest senses (0, g, 0).
pub const GRAVITY: f64 = 9.80665;

/// 0.05 mg, m/s².
pub const HORIZONTAL_BIAS: f64 = 0.05e-3 * GRAVITY;

/// A bias `bias` (m/s², block axes) and nothing else, at rest.
pub fn biased(bias: [f64; 3]) -> Parameters<D> {
    let mut p = Parameters::<D>::zero(0.0);
    p.set_axes(Source::Bias, bias.map(d));
    p.acceleration = [d(0.0), d(GRAVITY), d(0.0)];
    p
}

pub fn run(
    p: &Parameters<D>,
    g: &GyroErrors<D>,
    nav: &NavigationSettings,
    plan: &RatePlan<D>,
    t: f64,
    steps: OdeSteps,
) -> NavigationErrors<D> {
    integrate_navigation(p, g, nav, plan, d(t), steps).unwrap()
}

/// |δS_x, δS_z| at T.
pub fn horizontal(e: &NavigationErrors<D>) -> D {
    (e.position[0] * e.position[0] + e.position[2] * e.position[2]).sqrt()
}

/// The errors of `p` over `t` s without gyro errors, static and turning
/// continuously at `rate` rad/s: the two sides of the efficiency of
/// rotation.
pub fn still_and_turning(
    p: &Parameters<D>,
    nav: &NavigationSettings,
    rate: f64,
    t: f64,
) -> (NavigationErrors<D>, NavigationErrors<D>) {
    let none = GyroErrors::zero();
    let at = |w: f64| {
        let plan = RatePlan::continuous(d(w), d(t));
        run(p, &none, nav, &plan, t, OdeSteps::default())
    };
    (at(0.0), at(rate))
}
