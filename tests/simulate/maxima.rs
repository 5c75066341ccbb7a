//! The law of the maximum from noise alone against that of a Brownian
//! motion: static white noise integrates to ΔV = N·W, so max over [0, T]
//! of |ΔV_i|/(N√T) is max over [0, 1] of |W|, whose tail is Feller's
//! series ([`brownian_abs_max_tail`]).
//!
//! Sizing: 1000 runs × 3 independent axes; T = 20 s at 100 Hz (2001
//! samples). The maximum over the samples falls short of the continuous
//! one by about β·N√h, β = 0.5826 (Broadie–Glasserman–Kou), 1.3 % of N√T
//! here: its effect on a tail probability, |P(c) − P(c + β√(h/T))|, is
//! added to the tolerance, with 4 binomial standard errors of the sample.

use rotmod::Scenario;
use rotmod::numeric::simulate::maxima::{Peaks, noise_maxima};
use rotmod::numeric::simulate::sampling::Sampling;

use super::stats::brownian_abs_max_tail;
use rotmod::numeric::stats::chi_square::normal_cdf;

const RUNS: u64 = 1000;
const T: f64 = 20.0;
const RATE: f64 = 100.0;
const VRW: f64 = 0.07;

/// The BGK shift of a maximum over samples, in units of σ√T.
fn shift() -> f64 {
    0.5826 * (1.0 / (RATE * T)).sqrt()
}

fn scenario(extra_errors: bool) -> Scenario {
    // Instrument errors that noise_maxima must switch off.
    let (bias, dphi) = if extra_errors {
        ("[0.02, 0.01, -0.03]", "0.002")
    } else {
        ("[0.0, 0.0, 0.0]", "0.0")
    };
    let text = format!(
        "name = 'maxima'\n[platform]\nrate = 0.0\nangle_error = {dphi}\n\
         [accelerometers]\nbias = {bias}\nscale = [1e-3, 0.0, 0.0]\n\
         nonorthogonality = {{ xy = 1e-3, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n\
         [motion]\nacceleration = [0.0, 9.81, 0.0]\n[run]\nduration = {T}\n[noise]\n\
         velocity_random_walk = {VRW}\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 21\n"
    );
    Scenario::parse(&text, "maxima.toml").unwrap()
}

/// Whether the fraction of the 3 × RUNS maxima of |ΔV_i| reaching c·N√T
/// agrees with `law(c)` within 4 standard errors plus the discretisation
/// shift; the (observed, expected, tolerance).
fn agrees(fraction: f64, c: f64, law: impl Fn(f64) -> f64) -> (bool, f64, f64, f64) {
    let p = law(c);
    let se = (p * (1.0 - p) / (3 * RUNS) as f64).sqrt();
    let tolerance = 4.0 * se + (law(c) - law(c + shift())).abs();
    ((fraction - p).abs() <= tolerance, fraction, p, tolerance)
}

#[test]
fn the_maximum_of_white_noise_follows_the_brownian_law() {
    let s = scenario(true);
    let sampling = Sampling::new(T, RATE).unwrap();
    let maxima = noise_maxima(&s, &sampling, RUNS, &|_| ()).unwrap();
    assert_eq!(maxima.runs().len() as u64, RUNS);
    let scale = VRW / 60.0 * T.sqrt();
    for c in [0.8, 1.2, 1.6, 2.0, 2.5] {
        let summary = maxima.summary(&Peaks {
            velocity: [c * scale; 3],
            position: [1.0; 3],
        });
        let reach = summary.reach.velocity;
        let fraction = reach.iter().map(|r| r.fraction).sum::<f64>() / 3.0;
        for r in reach {
            // The stated standard error is the binomial one of its fraction.
            let se = (r.fraction * (1.0 - r.fraction) / RUNS as f64).sqrt();
            assert_eq!(r.standard_error, se);
            assert_eq!(r.threshold, c * scale);
        }
        let (ok, f, p, tol) = agrees(fraction, c, brownian_abs_max_tail);
        assert!(ok, "c = {c}: {f} vs {p} ± {tol}");
        // A wrong law must be rejected: the one-sided reflection law
        // P(max W ≥ c) = 2(1 − Φ(c)), half the two-sided one and more.
        let one_sided = |c: f64| 2.0 * (1.0 - normal_cdf(c).unwrap());
        assert!(!agrees(fraction, c, one_sided).0, "c = {c}");
        // And so must a noise 20 % stronger than the one simulated.
        assert!(
            !agrees(fraction, c, |c| brownian_abs_max_tail(c / 1.2)).0,
            "c = {c}"
        );
    }
    // The median and the 95th percentile, per axis, in probability: the
    // law's tail at the sample quantile is 0.5 (0.05) within 4 binomial
    // standard errors of 1000 runs and the shift.
    let summary = maxima.summary(&Peaks::default());
    for q in summary.quantiles.velocity {
        for (value, p) in [(q.median, 0.5), (q.p95, 0.05)] {
            let c = value / scale;
            let tail = brownian_abs_max_tail(c);
            let tolerance = 4.0 * (p * (1.0 - p) / RUNS as f64).sqrt()
                + (tail - brownian_abs_max_tail(c + shift())).abs();
            assert!((tail - p).abs() <= tolerance, "{q:?}: {tail} vs {p}");
        }
    }
    // Errors off: the same maxima as a scenario without errors, to the bit.
    let clean = noise_maxima(&scenario(false), &sampling, 20, &|_| ()).unwrap();
    assert_eq!(clean.runs(), &maxima.runs()[..20]);
}

#[test]
fn noise_maxima_needs_noise_and_runs() {
    let mut s = scenario(false);
    let sampling = Sampling::new(T, RATE).unwrap();
    assert_eq!(
        noise_maxima(&s, &sampling, 0, &|_| ()).unwrap_err(),
        rotmod::numeric::simulate::sampling::SimulateError::NoRuns
    );
    s.noise = None;
    let e = noise_maxima(&s, &sampling, 10, &|_| ()).unwrap_err();
    insta::assert_snapshot!(e, @"the scenario has no [noise] table: there is no noise to simulate");
}
