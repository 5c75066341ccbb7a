//! The tactical IMU the strapdown tests scale: the schemes' accelerometer
//! errors and a tactical gyro (about 0.6-0.8 °/h bias, 100-200 ppm scale,
//! 10-60 µrad non-orthogonality), shared by the gyro strapdown and the
//! navigation strapdown tests.

use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::parameters::Parameters;

/// Every error times `s`, with the specific force `acceleration` (A_P).
pub fn tactical_errors(s: f64, acceleration: [f64; 3]) -> (Parameters<f64>, GyroErrors<f64>) {
    let mut p = Parameters::<f64>::zero(0.0);
    p.set_axes(Source::Bias, [9.8e-3, 4.9e-3, -7.4e-3].map(|x| x * s));
    p.set_axes(
        Source::ScaleFactor,
        [3.0e-4, -2.0e-4, 1.5e-4].map(|x| x * s),
    );
    p.set_matrix(
        Source::NonOrthogonality,
        [
            [0.0, 1.0e-4, -2.0e-4],
            [1.5e-4, 0.0, 0.5e-4],
            [-1.0e-4, 2.0e-4, 0.0],
        ]
        .map(|row| row.map(|x| x * s)),
    );
    p.acceleration = acceleration;
    let mut g = GyroErrors::zero();
    g.set_axes(Source::GyroBias, [3e-6, -2e-6, 4e-6]);
    g.set_axes(Source::GyroScale, [1e-4, -2e-4, 1.5e-4]);
    let gamma = [[0.0, 5e-5, -3e-5], [4e-5, 0.0, 2e-5], [-6e-5, 1e-5, 0.0]];
    g.set_matrix(Source::GyroNonOrthogonality, gamma);
    (p, g.scaled(s))
}
