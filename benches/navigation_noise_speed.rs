//! The speed of issue 19's target run: 90 minutes of the 16-position scheme
//! with every accelerometer and gyro error, the loop closed at 50.45°, and
//! the accelerometers' and gyros' noise (every process): the values at T
//! (double-double, as `rotmod eval`; and f64), the maxima over [0, T] with their
//! times (f64, as `rotmod eval`) and the 9×9 covariance (f64, as
//! `rotmod eval`; and in double-double): the whole of eval's numeric work.
//! Target: under 5 ms. Each figure is the median of several timings.
//! `cargo bench --bench navigation_noise_speed`.

use std::time::Instant;

use nalgebra::{Matrix3, Vector3};
use rotmod::model::navigation::Navigation;
use rotmod::model::noise::Noise;
use rotmod::model::scenario::gyro_noise::GyroNoise;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::numeric::navigation::covariance::navigation_covariance;
use rotmod::numeric::navigation::maxima::{MAX_SCAN_SAMPLES, navigation_maxima};
use rotmod::numeric::navigation::run::navigation_errors;
use rotmod::numeric::real::dd::DoubleDouble as D;

/// The median time of `runs` calls of `f`, ms (the median, so that another
/// process taking the shared machine for one call does not move it).
fn time<T>(runs: u32, mut f: impl FnMut() -> T) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(f());
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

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
        Source::GyroBias,
        Matrix3::from_diagonal(&Vector3::new(3e-6, -2e-6, 4e-6)),
    );
    s.errors.insert(
        Source::GyroScale,
        Matrix3::from_diagonal(&Vector3::new(1e-4, -2e-4, 1.5e-4)),
    );
    s.noise = Some(Noise {
        velocity_random_walk: Vector3::repeat(0.06),
        bias_instability: Vector3::repeat(4.9e-4),
        correlation_time: Vector3::repeat(600.0),
        bias_random_walk: Vector3::repeat(1e-6),
        seed: 1,
    });
    s.gyro_noise = Some(GyroNoise {
        angle_random_walk: Vector3::repeat(0.15),
        bias_instability: Vector3::repeat(0.5),
        correlation_time: Vector3::repeat(300.0),
    });
    let nav = Navigation {
        latitude: Some(50.45),
        ..Navigation::default()
    };
    let maxima = time(11, || {
        navigation_maxima(&s, &nav, MAX_SCAN_SAMPLES).expect("a valid run")
    });
    let mean_dd = time(11, || {
        navigation_errors::<D>(&s, &nav).expect("a valid run")
    });
    let mean_f64 = time(20, || {
        navigation_errors::<f64>(&s, &nav).expect("a valid run")
    });
    let cov_f64 = time(11, || {
        navigation_covariance::<f64>(&s, &nav).expect("a valid run")
    });
    let cov_dd = time(1, || {
        navigation_covariance::<D>(&s, &nav).expect("a valid run")
    });
    let p = navigation_covariance::<f64>(&s, &nav)
        .expect("a valid run")
        .expect("noise");
    println!(
        "dual-axis-16, 5400 s, gyros, loop closed at 50.45 deg, noise: values at T {mean_dd:.2} ms (dd, as eval; {mean_f64:.2} ms in f64), maxima {maxima:.2} ms (f64), covariance {cov_f64:.2} ms (f64, as eval; {cov_dd:.0} ms in dd); eval's total {:.2} ms; sigma dS = {:.4e} {:.4e} m",
        mean_dd + maxima + cov_f64,
        p[(6, 6)].sqrt(),
        p[(8, 8)].sqrt()
    );
}
