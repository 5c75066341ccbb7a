//! A rotation schedule simulated sample by sample, as a user of an IMU
//! would process it: independent of the closed forms and of the
//! quadrature (its own loop; the orientation of
//! [`ScheduleOrientation`](crate::numeric::proof::schedule_orientation::ScheduleOrientation)).
//!
//! The run [0, T] is cut into n = ⌈T·f⌉ equal steps h = T/n, so the last
//! sample falls on T exactly. At each sample the block sees f_B = C·A_P; the
//! accelerometers report f̃_B = (I + K1 + K2)·f_B + K0; the navigation
//! resolves it with the measured orientation, C̃ exact (14) (Δφ about y, as
//! [`simulate`](crate::numeric::simulate::simulate) does). The error is
//! C̃·f̃_B − A_P (complete model) or C̃·(f̃_B − f_B) (the paper's (17)); ΔV and
//! ΔS are integrated by the trapezoidal rule (second order). The
//! integrand's kinks at segment boundaries cost O(h²) each, so the order
//! stays 2; it is exactly the smooth-case constant when the boundaries fall
//! on samples. No noise: this is the deterministic check of the schedule
//! against its closed forms. A schedule *scenario*, noise included, runs
//! sample by sample through [`Simulation`](crate::numeric::simulate::Simulation)
//! (`rotmod simulate`), on the same
//! [`Cursor`](crate::numeric::simulate::cursor::Cursor).
//!
//! ```
//! use rotmod::{Axis, Model, Parameters, Schedule, Stage, simulate_schedule};
//! let s = Schedule::new(vec![Stage { axis: Axis::X, angle: 90.0, duration: 1.0, dwell_before: 0.0, dwell_after: 1.0 }]).unwrap();
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.bias = [0.0, 0.01, 0.0];
//! let series = simulate_schedule(&p, &s, Model::Paper, 3.3, 100.0, 10).unwrap();
//! assert_eq!(series.time.last(), Some(&3.3));
//! ```

use nalgebra::Vector3;

use crate::model::frames::Model;
use crate::model::schedule::Schedule;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::proof::sources::block_error_numeric;
use crate::numeric::simulate::Series;
use crate::numeric::simulate::cursor::Cursor;

/// The fastest turn of `schedule`, rad/s (`None` when it only dwells): what
/// limits the samples per period of a simulation, as ω does for continuous
/// rotation.
pub fn fastest_turn(schedule: &Schedule) -> Option<f64> {
    schedule
        .stages()
        .iter()
        .map(|s| s.rate().abs())
        .filter(|rate| *rate > 0.0)
        .reduce(f64::max)
}

/// Simulates `schedule` for `duration` s at `sample_rate` Hz, keeping about
/// `points` samples of the error series (and always the last, at T
/// exactly). An error for a bad duration or rate, or for Δφ = `p.angle_error`
/// ≠ 0 with a turn off y. `p.rate` is not used.
pub fn simulate_schedule(
    p: &Parameters<f64>,
    schedule: &Schedule,
    model: Model,
    duration: f64,
    sample_rate: f64,
    points: usize,
) -> Result<Series, ScheduleRunError> {
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(ScheduleRunError::Duration { value: duration });
    }
    if !(sample_rate.is_finite() && sample_rate > 0.0) {
        return Err(ScheduleRunError::SampleRate { value: sample_rate });
    }
    let mut cursor = Cursor::new(schedule, p.angle_error)?;
    let steps = (duration * sample_rate).ceil() as usize;
    let step = if steps > 0 {
        duration / steps as f64
    } else {
        0.0
    };
    let keep_every = (steps / points.max(1)).max(1);
    let truth = Vector3::from(p.acceleration);
    let mut error_at = |t: f64| -> Vector3<f64> {
        let (to_block, back) = cursor.at(t);
        let ideal = to_block * truth;
        let measured = ideal + block_error_numeric(p, &ideal);
        match model {
            Model::Complete => back * measured - truth,
            Model::Paper => back * (measured - ideal),
        }
    };
    let mut series = Series::default();
    let push = |series: &mut Series, t: f64, v: &Vector3<f64>, s: &Vector3<f64>| {
        series.time.push(t);
        series.velocity.push([v[0], v[1], v[2]]);
        series.position.push([s[0], s[1], s[2]]);
    };
    let (mut v, mut s) = (Vector3::zeros(), Vector3::zeros());
    let mut a = error_at(0.0);
    push(&mut series, 0.0, &v, &s);
    for i in 1..=steps {
        let t = if i == steps {
            duration
        } else {
            i as f64 * step
        };
        let next = error_at(t);
        let v_next = v + (a + next) * (step / 2.0);
        s += (v + v_next) * (step / 2.0);
        v = v_next;
        a = next;
        if i % keep_every == 0 || i == steps {
            push(&mut series, t, &v, &s);
        }
    }
    Ok(series)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;
    use crate::model::schedule::Stage;

    #[test]
    fn a_dwell_only_schedule_is_the_static_error() {
        // Held still at C = I: ΔV = K0·T and ΔS = K0·T²/2 exactly for a
        // constant integrand, up to the trapezoid sums' f64 rounding (1e-12
        // relative over 1000 steps).
        let s = Schedule::new(vec![Stage {
            axis: Axis::Y,
            angle: 0.0,
            duration: 0.0,
            dwell_before: 7.0,
            dwell_after: 0.0,
        }])
        .unwrap();
        let mut p = Parameters::<f64>::zero(0.0);
        p.bias = [0.01, -0.02, 0.03];
        let series = simulate_schedule(&p, &s, Model::Paper, 10.0, 100.0, 1).unwrap();
        let (v, x) = (
            series.velocity.last().unwrap(),
            series.position.last().unwrap(),
        );
        for i in 0..3 {
            assert!((v[i] - p.bias[i] * 10.0).abs() < 1e-12 * 0.3);
            assert!((x[i] - p.bias[i] * 50.0).abs() < 1e-12 * 1.5);
        }
    }

    #[test]
    fn bad_runs_are_errors() {
        let s = Schedule::new(vec![Stage {
            axis: Axis::X,
            angle: 90.0,
            duration: 1.0,
            dwell_before: 0.0,
            dwell_after: 0.0,
        }])
        .unwrap();
        let mut p = Parameters::<f64>::zero(0.0);
        let run = |p: &Parameters<f64>, t: f64, f: f64| {
            simulate_schedule(p, &s, Model::Paper, t, f, 10)
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            run(&p, -2.0, 100.0),
            "run.duration = -2: must be a finite number of seconds >= 0"
        );
        assert_eq!(
            run(&p, 2.0, 0.0),
            "sample rate = 0: must be a finite number of Hz > 0"
        );
        p.angle_error = 1e-3;
        assert!(run(&p, 2.0, 100.0).starts_with("platform.angle_error = 0.001"));
    }
}
