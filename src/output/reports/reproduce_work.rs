//! How much work `reproduce` is, counted before it starts, and the limits
//! past which it is refused without `--force`: Fig. 3 simulates the whole
//! run and evaluates every period of mode 2, so its work grows with T.

use crate::model::scenario::Scenario;
use crate::numeric::simulate::SAMPLE_RATE;
use crate::output::figures::data::{CLOSED_SAMPLES_PER_PERIOD, many_periods};
use crate::output::reports::reproduce::FIG3_POINTS;

/// The most samples `reproduce` simulates for Fig. 3 without `--force`:
/// 100 times the paper's 90-minute run (two modes at 1 kHz), tens of
/// seconds of CPU. The simulation steps over the whole run, so its work
/// grows with T.
pub const MAX_SIMULATED_SAMPLES: f64 = 1.1e9;

/// The most closed-form evaluations for Fig. 3's envelope without
/// `--force`: every period at 256 times, 100 times the paper's run.
pub const MAX_CLOSED_EVALUATIONS: f64 = 5.8e7;

/// The work of a run of [`reproduce`](crate::output::reports::reproduce::reproduce) that grows with the scenario's
/// duration, counted before it starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    /// Samples simulated for Fig. 3 (both modes).
    pub simulated_samples: f64,
    /// Closed-form evaluations for Fig. 3's curves and envelopes.
    pub closed_evaluations: f64,
}

impl Work {
    /// The work of reproducing `scenario`.
    pub fn of(scenario: &Scenario) -> Work {
        let (simulated_samples, closed_evaluations) = fig3_work(scenario, FIG3_POINTS);
        Work {
            simulated_samples,
            closed_evaluations,
        }
    }

    /// Why the work is over the limits ([`MAX_SIMULATED_SAMPLES`],
    /// [`MAX_CLOSED_EVALUATIONS`]), or `None` when it is within them.
    pub fn over_limit(&self) -> Option<String> {
        let mut over = Vec::new();
        // A NaN is over too.
        if self.simulated_samples.is_nan() || self.simulated_samples > MAX_SIMULATED_SAMPLES {
            over.push(format!(
                "{:.1e} samples to simulate for Fig. 3 (limit {MAX_SIMULATED_SAMPLES:.1e})",
                self.simulated_samples
            ));
        }
        if self.closed_evaluations.is_nan() || self.closed_evaluations > MAX_CLOSED_EVALUATIONS {
            over.push(format!(
                "{:.1e} closed-form evaluations for Fig. 3's envelopes (limit {MAX_CLOSED_EVALUATIONS:.1e})",
                self.closed_evaluations
            ));
        }
        (!over.is_empty()).then(|| over.join(" and "))
    }
}

/// The work of [`fig3`](crate::output::figures::data::fig3) for `scenario`, counted before it starts:
/// (simulated samples, closed-form evaluations). Both grow with the run's
/// length: the simulation steps at [`SAMPLE_RATE`] over the whole run,
/// and the envelope of mode 2 evaluates every period at
/// `CLOSED_SAMPLES_PER_PERIOD` times.
fn fig3_work(scenario: &Scenario, points: usize) -> (f64, f64) {
    let modes = [scenario.with_rate(0.0), scenario.clone()];
    let simulated = (modes.iter())
        .map(|s| (s.duration * SAMPLE_RATE).ceil() + 1.0)
        .sum();
    // Per mode: velocity and position, x and z.
    let closed = (modes.iter())
        .map(|s| {
            let per_curve = match many_periods(s) {
                Some(p) => s.duration / (p / CLOSED_SAMPLES_PER_PERIOD) + 800.0 + 2.0,
                None => points as f64 + 1.0,
            };
            4.0 * per_curve
        })
        .sum();
    (simulated, closed)
}
