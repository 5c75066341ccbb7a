//! The Monte-Carlo in parallel gives the same bits on any number of
//! threads, and is the sequential runs reduced in run order.

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::simulate::Simulation;
use rotmod::numeric::simulate::ensemble::{Ensemble, monte_carlo};
use rotmod::numeric::simulate::maxima::noise_maxima;
use rotmod::numeric::simulate::sampling::Sampling;

fn noisy(platform: &str) -> Scenario {
    let text = format!(
        "name = 'parallel'\n[platform]\n{platform}\n\
         [accelerometers]\nbias = [0.023, -0.004, 0.013]\nscale = [3e-4, -2e-4, 5e-4]\n\
         nonorthogonality = {{ xy = 1e-4, xz = -2e-4, yx = 3e-4, yz = 1e-4, zx = 2e-4, zy = -1e-4 }}\n\
         [motion]\nacceleration = [0.3, 9.81, -0.2]\n[run]\nduration = 60.0\n[noise]\n\
         velocity_random_walk = [0.07, 0.06, 0.05]\nbias_instability = 5e-4\ncorrelation_time = 30.0\n\
         bias_random_walk = 1e-5\nseed = 99\n"
    );
    Scenario::parse(&text, "parallel.toml").unwrap()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// Every number of a result as its bits.
fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn one_thread_and_three_give_the_same_bits() {
    let schedule = "angle_error = 0.0\n[[platform.stage]]\naxis = 'z'\nangle = 90.0\nduration = 5.0\ndwell_before = 2.0\ndwell_after = 3.0";
    for platform in ["rate = 0.63\nangle_error = 0.002", schedule] {
        let s = noisy(platform);
        let runs = 24;
        let results: Vec<_> = [1, 2, 3]
            .map(|n| pool(n).install(|| monte_carlo(&s, Model::Complete, 50.0, runs).unwrap()))
            .into_iter()
            .map(|mc| {
                let (v, p) = (mc.velocity, mc.position);
                let sd = [v.sd.unwrap(), p.sd.unwrap()].concat();
                bits(
                    &[
                        v.mean,
                        p.mean,
                        sd[..3].try_into().unwrap(),
                        sd[3..].try_into().unwrap(),
                    ]
                    .concat(),
                )
            })
            .collect();
        assert_eq!(results[0], results[1], "{platform}");
        assert_eq!(results[0], results[2], "{platform}");
        // The sequential runs, run k with the seed + k, reduced in order.
        let sampling = Sampling::new(s.duration, 50.0).unwrap();
        let mut ensemble = Ensemble::default();
        for run in 0..runs {
            let end = Simulation::new(&s, Model::Complete, &sampling, run)
                .unwrap()
                .last()
                .unwrap();
            ensemble.add(&end);
        }
        let sequential = ensemble.summary().unwrap();
        let parallel = pool(2).install(|| monte_carlo(&s, Model::Complete, 50.0, runs).unwrap());
        assert_eq!(sequential, parallel);
        // The maxima too, run by run.
        let maxima =
            [1, 2].map(|n| pool(n).install(|| noise_maxima(&s, &sampling, runs, &|_| ()).unwrap()));
        assert_eq!(maxima[0], maxima[1]);
    }
}

#[test]
fn progress_counts_every_sample_of_every_run() {
    let s = noisy("rate = 0.63\nangle_error = 0.0");
    let sampling = Sampling::new(s.duration, 2000.0).unwrap();
    let counted = std::sync::atomic::AtomicU64::new(0);
    let add = |n| {
        counted.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
    };
    pool(2).install(|| {
        rotmod::numeric::simulate::ensemble::monte_carlo_with(&s, Model::Paper, &sampling, 5, &add)
            .unwrap()
    });
    assert_eq!(counted.into_inner(), 5 * sampling.samples());
}

#[test]
fn runs_past_one_batch_are_reduced_in_order() {
    // 2500 short runs: three batches of the threads' work (1024 runs
    // each), reduced in run order across them, as the sequential loop.
    let mut s = noisy("rate = 0.63\nangle_error = 0.0");
    s.duration = 0.1;
    let sampling = Sampling::new(s.duration, 100.0).unwrap();
    let runs = 2500;
    let mut ensemble = Ensemble::default();
    for run in 0..runs {
        let end = Simulation::new(&s, Model::Paper, &sampling, run)
            .unwrap()
            .last()
            .unwrap();
        ensemble.add(&end);
    }
    let sequential = ensemble.summary().unwrap();
    for threads in [1, 2] {
        let parallel =
            pool(threads).install(|| monte_carlo(&s, Model::Paper, 100.0, runs).unwrap());
        assert_eq!(sequential, parallel, "{threads} threads");
    }
    let maxima = pool(2).install(|| noise_maxima(&s, &sampling, runs, &|_| ()).unwrap());
    assert_eq!(maxima.runs().len(), 2500);
}

/// The last run's seed must fit: seed u64::MAX − 1 takes 2 runs, not 3;
/// a single `Simulation` of run k checks its own seed + k. Before, the
/// seed wrapped: run 2 of seed u64::MAX − 1 drew run 0 of seed 0's noise.
#[test]
fn a_seed_past_u64_is_refused_before_any_run() {
    let mut s = noisy("rate = 0.63\nangle_error = 0.0");
    let noise = s.noise.as_mut().expect("noise");
    noise.seed = u64::MAX - 1;
    assert!(monte_carlo(&s, Model::Complete, 50.0, 2).is_ok());
    let err = monte_carlo(&s, Model::Complete, 50.0, 3).unwrap_err();
    assert_eq!(
        err,
        rotmod::numeric::simulate::sampling::SimulateError::SeedOverflow {
            seed: u64::MAX - 1,
            run: 2
        }
    );
    let sampling = Sampling::new(s.duration, 50.0).unwrap();
    assert!(Simulation::new(&s, Model::Complete, &sampling, 2).is_err());
    assert!(Simulation::new(&s, Model::Complete, &sampling, 1).is_ok());
}
