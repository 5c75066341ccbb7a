//! The Monte-Carlo against the closed-form covariance (`noise_covariance`)
//! per process × {static, continuous rotation, a schedule}, by the 99.9 %
//! chi-square test of `chi_square.rs` (its sizing: 4000 runs of T = 100 s
//! at 2.5 Hz, s²/σ² ∈ [0.928, 1.076], 20 % off rejected on every
//! component), and the off-diagonal entries by the sample correlation.
//!
//! Discretisation. The simulation samples the noise exactly at its steps
//! and integrates C(t)ᵀn by the trapezoidal rule, step h = 0.4 s; the
//! closed form integrates in continuous time. The bias on a variance is
//! O(h/T) = 4e-3 at most (white: −h/(2T) = 2e-3, see `chi_square.rs`),
//! O((h/τ)²/12) = 3e-5 for τ = 20 s, and on the terms modulated by a turn
//! at rate ω the rule's (ωh)²/12 (1 − x·cot x, x = ωh/2) relative, twice
//! that on a variance: ω = 0.1 rad/s continuous gives 3e-4; the schedule's
//! turns at π/10 rad/s give 2.6e-3. All ≤ 1/18 of the ±7.4 % resolution,
//! so the closed form is the expectation the test may hold the runs to.
//!
//! The noise differs per axis ([1, 2, 3]·base) so that a rotation mixes
//! unequal variances: the rotating closed form is not the static one.

use nalgebra::Matrix6;
use rayon::prelude::*;

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::simulate::Simulation;
use rotmod::numeric::simulate::sampling::Sampling;

use super::chi_square::{
    DURATION, Expected, RATE, RUNS, STATIC, passes_and_rejects_20_percent, scenario,
};

const CONTINUOUS: &str = "rate = 0.1\nangle_error = 0.0";

/// 180° about y, then 90° about x, 10 s each with dwells of 5 s: 40 s
/// cycles that turn every axis into every other, 2.5 cycles in T.
const SCHEDULE: &str = "angle_error = 0.0\n\
    [[platform.stage]]\naxis = 'y'\nangle = 180.0\nduration = 10.0\ndwell_before = 5.0\ndwell_after = 5.0\n\
    [[platform.stage]]\naxis = 'x'\nangle = 90.0\nduration = 10.0\ndwell_before = 5.0\ndwell_after = 5.0";

const GAUSS_MARKOV: &str = "velocity_random_walk = 0.0\nbias_instability = [5e-4, 1e-3, 1.5e-3]\ncorrelation_time = 20.0\nbias_random_walk = 0.0\nseed = 21\n";
const RANDOM_WALK: &str = "velocity_random_walk = 0.0\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = [1e-5, 2e-5, 3e-5]\nseed = 22\n";

/// The closed-form covariance of `s` at T.
fn closed(s: &Scenario) -> Matrix6<f64> {
    noise_covariance(&s.platform, s.noise.as_ref().unwrap(), s.duration)
        .unwrap()
        .total()
}

/// The variances of ΔV and ΔS from a 6×6 covariance.
fn expected(p: &Matrix6<f64>) -> Expected {
    Expected {
        velocity: [p[(0, 0)], p[(1, 1)], p[(2, 2)]],
        position: Some([p[(3, 3)], p[(4, 4)], p[(5, 5)]]),
    }
}

fn case(platform: &str, noise: &str) {
    let s = scenario(platform, noise);
    passes_and_rejects_20_percent(&s, expected(&closed(&s)));
}

#[test]
fn gauss_markov_static_continuous_and_scheduled() {
    for platform in [STATIC, CONTINUOUS, SCHEDULE] {
        case(platform, GAUSS_MARKOV);
    }
}

#[test]
fn bias_random_walk_static_continuous_and_scheduled() {
    for platform in [STATIC, CONTINUOUS, SCHEDULE] {
        case(platform, RANDOM_WALK);
    }
}

#[test]
fn the_rotating_closed_form_is_not_the_static_one() {
    // What makes the rotating cases evidence: the static variances are
    // rejected for the rotating runs (the rotation averages x with z).
    let rotating = scenario(CONTINUOUS, GAUSS_MARKOV);
    let still = closed(&scenario(STATIC, GAUSS_MARKOV));
    let wrong = super::chi_square::check_variances(&rotating, expected(&still)).unwrap_err();
    assert!(wrong.iter().any(|w| w.starts_with("dV_x")), "{wrong:?}");
}

/// ΔV(T), ΔS(T) of each run, in run order.
fn ends(s: &Scenario, runs: u64) -> Vec<[f64; 6]> {
    let sampling = Sampling::new(DURATION, RATE).unwrap();
    (0..runs)
        .into_par_iter()
        .map(|run| {
            let end = Simulation::new(s, Model::Paper, &sampling, run)
                .unwrap()
                .last()
                .unwrap();
            let [a, b, c] = end.velocity;
            let [d, e, f] = end.position;
            [a, b, c, d, e, f]
        })
        .collect()
}

/// The pairs (i, j), i < j, whose sample correlation is off `p`'s by more
/// than the 99.9 % bound of Fisher's z: atanh r is normal about atanh ρ
/// with variance 1/(N − 3) (to O(1/N): its bias ρ/(2N) is 1e-4 here,
/// against the bound 3.29/√(N − 3) = 0.052).
fn correlations_outside(ends: &[[f64; 6]], p: &Matrix6<f64>) -> Vec<String> {
    let n = ends.len() as f64;
    let mean: [f64; 6] = std::array::from_fn(|i| ends.iter().map(|e| e[i]).sum::<f64>() / n);
    let cov = |i: usize, j: usize| {
        ends.iter()
            .map(|e| (e[i] - mean[i]) * (e[j] - mean[j]))
            .sum::<f64>()
            / (n - 1.0)
    };
    let bound = 3.290_527 / (n - 3.0).sqrt();
    let mut outside = Vec::new();
    for i in 0..6 {
        for j in i + 1..6 {
            if p[(i, i)] == 0.0 || p[(j, j)] == 0.0 {
                continue;
            }
            let r = cov(i, j) / (cov(i, i) * cov(j, j)).sqrt();
            let rho = p[(i, j)] / (p[(i, i)] * p[(j, j)]).sqrt();
            if (r.atanh() - rho.atanh()).abs() > bound {
                outside.push(format!("({i}, {j}): r = {r:.4}, rho = {rho:.4}"));
            }
        }
    }
    outside
}

#[test]
fn the_off_diagonal_entries_match_the_closed_form() {
    // White + Gauss–Markov + random walk together, rotating: all 15 pairs
    // (a correct simulation fails one with probability ≤ 1.5 %; the seeds
    // are fixed, so the outcome is too).
    let noise = "velocity_random_walk = [0.05, 0.06, 0.07]\nbias_instability = [5e-4, 1e-3, 1.5e-3]\ncorrelation_time = 20.0\nbias_random_walk = [1e-5, 2e-5, 3e-5]\nseed = 23\n";
    let s = scenario(CONTINUOUS, noise);
    let p = closed(&s);
    let runs = ends(&s, RUNS);
    assert_eq!(correlations_outside(&runs, &p), Vec::<String>::new());
    // (ΔV_x, ΔS_x) is strongly correlated (ρ ≈ 0.9): its covariance 10 %
    // low is rejected, and so are the x-z cross terms of the static form.
    let mut low = p;
    low[(0, 3)] *= 0.9;
    low[(3, 0)] *= 0.9;
    let wrong = correlations_outside(&runs, &low);
    assert!(wrong.iter().any(|w| w.starts_with("(0, 3)")), "{wrong:?}");
    let still = closed(&scenario(STATIC, noise));
    assert!(!correlations_outside(&runs, &still).is_empty());
}
