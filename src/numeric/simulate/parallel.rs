//! Runs of a Monte-Carlo in parallel over the cores (rayon), deterministic
//! whatever the thread count: run r draws its own noise from the seed + r,
//! and the runs' results come back in run order, so a reduction over them
//! in that order gives the same bits on 1 thread or 64.

use rayon::prelude::*;

use crate::model::frames::Model;
use crate::model::scenario::Scenario;
use crate::numeric::simulate::sampling::{Sampling, SimulateError};
use crate::numeric::simulate::{Sample, Simulation};

/// Samples between two calls of a progress callback: its cost stays
/// negligible against the samples' own.
pub const PROGRESS_TICK: u64 = 1 << 16;

/// A progress callback: called with the number of samples simulated since
/// its previous call, from any thread (every [`PROGRESS_TICK`] samples of a
/// run, and with the rest at the run's end).
pub type Progress<'a> = &'a (dyn Fn(u64) + Sync);

/// Runs `simulation` to its end, calling `each` on every sample and
/// `progress` every [`PROGRESS_TICK`] samples; returns the sample at T.
pub(super) fn run_to_end(
    simulation: Simulation,
    progress: Progress,
    mut each: impl FnMut(&Sample),
) -> Sample {
    let mut last = None;
    let mut since_tick = 0;
    for sample in simulation {
        each(&sample);
        since_tick += 1;
        if since_tick == PROGRESS_TICK {
            progress(PROGRESS_TICK);
            since_tick = 0;
        }
        last = Some(sample);
    }
    progress(since_tick);
    last.expect("a sampling has at least two samples")
}

/// Runs handed to the threads at a time: the results of one batch are
/// kept until they are consumed in order, so memory stays bounded however
/// many runs, and a batch this large keeps both cores busy to its end.
const BATCH: u64 = 1024;

/// `f` of every run 0 … `runs` − 1 of `scenario`, in parallel, handed to
/// `consume` in run order; stops at the first failing run in run order.
pub(super) fn each_run_in_order<T: Send>(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
    runs: u64,
    f: impl Fn(Simulation) -> Result<T, SimulateError> + Sync,
    mut consume: impl FnMut(T),
) -> Result<(), SimulateError> {
    if runs == 0 {
        return Err(SimulateError::NoRuns);
    }
    // Validated once, before the threads start: the first run, and the
    // last, whose seed is the largest.
    Simulation::new(scenario, model, sampling, 0)?;
    Simulation::new(scenario, model, sampling, runs - 1)?;
    let mut first = 0;
    while first < runs {
        let last = runs.min(first.saturating_add(BATCH));
        let results: Vec<Result<T, SimulateError>> = (first..last)
            .into_par_iter()
            .map(|run| f(Simulation::new(scenario, model, sampling, run)?))
            .collect();
        for result in results {
            consume(result?);
        }
        first = last;
    }
    Ok(())
}

/// `f` of every run, in parallel, collected in run order.
pub(super) fn each_run<T: Send>(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
    runs: u64,
    f: impl Fn(Simulation) -> Result<T, SimulateError> + Sync,
) -> Result<Vec<T>, SimulateError> {
    let mut all = Vec::new();
    each_run_in_order(scenario, model, sampling, runs, f, |x| all.push(x))?;
    Ok(all)
}
