//! How much work a simulation is, measured before it starts, and its
//! progress while it runs.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::simulate::sampling::{Sampling, SimulateError};
use rotmod::numeric::simulate::{Sample, Simulation};

/// Work estimated above this (an hour) is refused without `--force`.
pub const LIMIT: Duration = Duration::from_secs(3600);

/// The cost of a sample is the median of this many timed batches of
/// `BATCH` samples, after a warm-up batch: robust to a batch the scheduler
/// interrupts on a shared machine; about 10 ms in a release build.
const BATCHES: usize = 5;
const BATCH: u64 = 20_000;

/// The progress bar advances every this many samples, as the library's
/// Monte-Carlo advances it.
const TICK: u64 = rotmod::numeric::simulate::parallel::PROGRESS_TICK;

/// The work of a simulation: samples × runs and the time it should take.
pub struct Estimate {
    pub samples: u64,
    pub runs: u64,
    /// The threads the runs share (1 for a single run, which is sequential).
    pub threads: usize,
    pub per_sample: Duration,
    /// The set-up of one run (its schedule's segments, its noise): each
    /// run builds its own, so a schedule of many stages costs it per run
    /// (13 787 stages, the most a scenario file holds, take about 0.1 s).
    pub setup: Duration,
    /// `None`: measured on the whole run.
    pub batches: Option<usize>,
}

impl Estimate {
    /// Times the first samples of run 0 of this very scenario, model and
    /// rate (noise included): the whole run when it is short. The runs of
    /// a Monte-Carlo share rayon's threads.
    pub fn measure(
        scenario: &Scenario,
        model: Model,
        sampling: &Sampling,
        runs: u64,
    ) -> Result<Estimate, SimulateError> {
        let started = Instant::now();
        let mut simulation = Simulation::new(scenario, model, sampling, 0)?;
        let setup = started.elapsed();
        let mut time = |n: u64| {
            let start = Instant::now();
            std::hint::black_box(simulation.by_ref().take(n as usize).last());
            start.elapsed() / n as u32
        };
        let samples = sampling.samples();
        let (per_sample, batches) = if samples <= (BATCHES as u64 + 1) * BATCH {
            (time(samples), None)
        } else {
            time(BATCH);
            let mut costs: Vec<Duration> = (0..BATCHES).map(|_| time(BATCH)).collect();
            costs.sort();
            (costs[BATCHES / 2], Some(BATCHES))
        };
        let threads = if runs > 1 {
            rayon::current_num_threads().clamp(1, usize::try_from(runs).unwrap_or(usize::MAX))
        } else {
            1
        };
        Ok(Estimate {
            samples,
            runs,
            threads,
            per_sample,
            setup,
            batches,
        })
    }

    /// Samples × runs.
    pub fn total(&self) -> f64 {
        self.samples as f64 * self.runs as f64
    }

    /// The estimated wall time, s: the runs spread over the threads (whole
    /// runs per thread, the last round maybe not full).
    pub fn seconds(&self) -> f64 {
        let rounds = self.runs.div_ceil(self.threads as u64);
        (self.per_sample.as_secs_f64() * self.samples as f64 + self.setup.as_secs_f64())
            * rounds as f64
    }

    /// Whether the set-up is worth stating: 1 % of the estimate or more.
    fn setup_matters(&self) -> bool {
        let rounds = self.runs.div_ceil(self.threads as u64) as f64;
        self.setup.as_secs_f64() * rounds >= 0.01 * self.seconds()
            && self.setup >= Duration::from_millis(1)
    }

    pub fn too_long(&self) -> bool {
        self.seconds() > LIMIT.as_secs_f64()
    }
}

impl std::fmt::Display for Estimate {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{} samples", self.samples)?;
        if self.runs > 1 {
            write!(
                f,
                " × {} runs = {:.3e} samples on {} thread{}",
                self.runs,
                self.total(),
                self.threads,
                if self.threads == 1 { "" } else { "s" }
            )?;
        }
        write!(
            f,
            ", estimated {} ({:.0} ns per sample, ",
            human(self.seconds()),
            self.per_sample.as_secs_f64() * 1e9,
        )?;
        match self.batches {
            Some(n) => write!(f, "the median of {n} batches of {BATCH} timed")?,
            None => write!(f, "timed on the whole run")?,
        }
        if self.setup_matters() {
            write!(f, "; {:.3} s of set-up per run", self.setup.as_secs_f64())?;
        }
        write!(f, ")")
    }
}

/// A duration as a person reads it.
fn human(seconds: f64) -> String {
    match seconds {
        s if s < 1.0 => format!("{s:.2} s"),
        s if s < 120.0 => format!("{s:.0} s"),
        s if s < 3600.0 => format!("{:.0} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.2} h", s / 3600.0),
        s => format!("{:.1} days", s / 86_400.0),
    }
}

/// A progress bar over `total` samples on stderr when stderr is a
/// terminal; hidden (and free) otherwise.
pub fn progress(total: f64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {percent:>3}% of {human_len} samples, {eta} left",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    bar
}

/// Runs `simulation` to its end, calling `each` on every sample and
/// advancing `bar`; returns the last sample (at T).
pub fn drive<E>(
    simulation: Simulation,
    bar: &ProgressBar,
    mut each: impl FnMut(&Sample) -> Result<(), E>,
) -> Result<Option<Sample>, E> {
    let mut last = None;
    let mut since_tick = 0;
    for sample in simulation {
        each(&sample)?;
        since_tick += 1;
        if since_tick == TICK {
            bar.inc(TICK);
            since_tick = 0;
        }
        last = Some(sample);
    }
    bar.inc(since_tick);
    Ok(last)
}
