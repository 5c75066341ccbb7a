//! The speed of the navigation loop's closed form (issue 19): a 90-minute
//! run of the 16-position scheme with every accelerometer and gyro error,
//! the loop closed and the Earth rate at 50.45°, in f64 and in
//! double-double, without noise (issue 19's target with noise: 5 ms).
//! `cargo bench --bench navigation_speed`.

use std::time::Instant;

use nalgebra::{Matrix3, Vector3};
use rotmod::model::navigation::Navigation;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::numeric::navigation::run::navigation_errors;
use rotmod::numeric::real::dd::DoubleDouble as D;

fn main() {
    let mut s = rotmod::Scenario::paper_experiment();
    s.platform = shipped_scheme("dual-axis-16").expect("shipped").platform;
    s.duration = 5400.0;
    s.angle_error = 0.0;
    s.acceleration = Vector3::new(0.0, 9.80665, 0.0);
    s.errors.insert(
        Source::Bias,
        Matrix3::from_diagonal(&Vector3::new(9.8e-3, 4.9e-3, -7.4e-3)),
    );
    s.errors.insert(
        Source::ScaleFactor,
        Matrix3::from_diagonal(&Vector3::new(3e-4, -2e-4, 1.5e-4)),
    );
    s.errors.insert(
        Source::GyroBias,
        Matrix3::from_diagonal(&Vector3::new(3e-6, -2e-6, 4e-6)),
    );
    s.errors.insert(
        Source::GyroScale,
        Matrix3::from_diagonal(&Vector3::new(1e-4, -2e-4, 1.5e-4)),
    );
    s.errors.insert(
        Source::GyroNonOrthogonality,
        Matrix3::new(0.0, 5e-5, -3e-5, 4e-5, 0.0, 2e-5, -6e-5, 1e-5, 0.0),
    );
    let nav = Navigation {
        latitude: Some(50.45),
        ..Navigation::default()
    };
    let runs = 20;
    let start = Instant::now();
    let mut last = None;
    for _ in 0..runs {
        last = Some(navigation_errors::<f64>(&s, &nav).expect("a valid run"));
    }
    let f64_ms = start.elapsed().as_secs_f64() * 1e3 / f64::from(runs);
    let start = Instant::now();
    let dd = navigation_errors::<D>(&s, &nav).expect("a valid run");
    let dd_ms = start.elapsed().as_secs_f64() * 1e3;
    let e = last.expect("runs");
    println!(
        "navigation closed form, dual-axis-16, 5400 s, no noise: {f64_ms:.2} ms in f64, {dd_ms:.1} ms in double-double; dS = {:.6e} {:.6e} {:.6e} m (f64), {:.6e} {:.6e} {:.6e} (dd)",
        e.position[0],
        e.position[1],
        e.position[2],
        dd.position[0].hi,
        dd.position[1].hi,
        dd.position[2].hi
    );
}
