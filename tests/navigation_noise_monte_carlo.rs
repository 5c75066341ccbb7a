//! A Monte-Carlo of the navigation loop's linear error equations with
//! sampled noise against the closed-form covariance
//! (`numeric::navigation::covariance`), by the χ² interval of the sample
//! σ. The simulation is independent of the closed form: F is the numeric
//! proof's (`NavigationSettings::state_matrix`), C(t) = R_y(ωt) the proof's
//! orientation, the noise is drawn in the block frame (white increments,
//! exact Gauss–Markov steps) and resolved by C(t)ᵀ at each step's middle,
//! and the transition over a step is a Taylor series written here.

use nalgebra::{SMatrix, SVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha12Rng;
use rand_distr::{Distribution, Normal};
use rotmod::Scenario;
use rotmod::model::navigation::{Navigation, Vertical};
use rotmod::model::noise::Noise;
use rotmod::model::scenario::gyro_noise::GyroNoise;
use rotmod::model::schedule::Platform;
use rotmod::numeric::navigation::covariance::navigation_covariance;
use rotmod::numeric::proof::navigation_model::{NavigationSettings, Vertical as ProofVertical};
use rotmod::numeric::proof::orientation::rotation_y;
use rotmod::numeric::stats::chi_square::sd_ratio_interval;

type M9 = SMatrix<f64, 9, 9>;
type V9 = SVector<f64, 9>;

const RATE: f64 = 0.1;
const DURATION: f64 = 1800.0;
/// 0.25 s: ωh = 0.025 rad, so resolving a step's noise at its middle is
/// off by O((ωh)²) ≈ 6e-4 of its variance, and the Gauss–Markov input held
/// over the step by O((h/τ)²); both far inside the χ² interval (±8 %).
const STEP: f64 = 0.25;
const RUNS: u64 = 1000;

fn accelerometers() -> Noise {
    Noise {
        velocity_random_walk: Vector3::new(0.06, 0.03, 0.02),
        bias_instability: Vector3::new(4.9e-4, 2e-4, 1e-4),
        correlation_time: Vector3::new(300.0, 300.0, 120.0),
        bias_random_walk: Vector3::zeros(),
        seed: 1,
    }
}

fn gyros() -> GyroNoise {
    GyroNoise {
        angle_random_walk: Vector3::new(0.15, 0.05, 0.1),
        bias_instability: Vector3::new(0.5, 0.2, 1.0),
        correlation_time: Vector3::new(200.0, 200.0, 100.0),
    }
}

fn navigation() -> Navigation {
    Navigation {
        latitude: Some(50.45),
        ..Navigation::default()
    }
}

/// e^{Fh} by its Taylor series (‖F‖h ≈ 2.5: 40 terms leave < 1e-20).
fn transition(f: &M9, h: f64) -> M9 {
    let mut sum = M9::identity();
    let mut term = M9::identity();
    for k in 1..40 {
        term = term * f * (h / k as f64);
        sum += term;
    }
    sum
}

/// The closed form's 9×9 covariance at T.
fn closed_form(nav: &Navigation) -> M9 {
    let mut s = Scenario::paper_experiment();
    s.platform = Platform::Continuous(RATE);
    s.duration = DURATION;
    s.errors.clear();
    s.acceleration = Vector3::new(0.0, 9.80665, 0.0);
    s.noise = Some(accelerometers());
    s.gyro_noise = Some(gyros());
    navigation_covariance::<f64>(&s, nav).unwrap().unwrap()
}

/// The sample σ of each component of x(T) over [`RUNS`] runs.
fn monte_carlo() -> V9 {
    let nav = navigation();
    let settings = NavigationSettings {
        schuler: nav.schuler,
        latitude: nav.latitude,
        vertical: ProofVertical::Held,
        earth_rate: nav.earth_rate,
        earth_radius: nav.earth_radius,
        gravity: nav.gravity,
    };
    let f = settings.state_matrix::<f64>(&Vector3::new(0.0, 9.80665, 0.0));
    let (full, half) = (transition(&f, STEP), transition(&f, STEP / 2.0));
    let a = accelerometers();
    let g = gyros();
    let white_a = a.white_density().map(|q| (q * STEP).sqrt());
    let white_g = g.white_density().map(|q| (q * STEP).sqrt());
    let (sigma_a, sigma_g) = (a.bias_instability, g.instability());
    // Half-step OU: b ← e^{−h/2τ}b + σ√(1 − e^{−h/τ})·N.
    let decay = |tau: &Vector3<f64>| tau.map(|t| (-STEP / (2.0 * t)).exp());
    let (decay_a, decay_g) = (decay(&a.correlation_time), decay(&g.correlation_time));
    let kick = |s: &Vector3<f64>, d: &Vector3<f64>| s.zip_map(d, |s, d| s * (1.0 - d * d).sqrt());
    let (kick_a, kick_g) = (kick(&sigma_a, &decay_a), kick(&sigma_g, &decay_g));
    let steps = (DURATION / STEP).round() as usize;
    let normal = Normal::new(0.0, 1.0).unwrap();
    let mut rng = ChaCha12Rng::seed_from_u64(19);
    let draw = |rng: &mut ChaCha12Rng| Vector3::from_fn(|_, _| normal.sample(rng));
    let mut sum = V9::zeros();
    let mut squares = V9::zeros();
    for _ in 0..RUNS {
        let mut x = V9::zeros();
        let mut bias_a = sigma_a.component_mul(&draw(&mut rng));
        let mut bias_g = sigma_g.component_mul(&draw(&mut rng));
        for k in 0..steps {
            let t = (k as f64 + 0.5) * STEP;
            let back = rotation_y((RATE * t).cos(), (RATE * t).sin()).transpose();
            bias_a = decay_a.component_mul(&bias_a) + kick_a.component_mul(&draw(&mut rng));
            bias_g = decay_g.component_mul(&bias_g) + kick_g.component_mul(&draw(&mut rng));
            let accel = white_a.component_mul(&draw(&mut rng)) + bias_a * STEP;
            let gyro = white_g.component_mul(&draw(&mut rng)) + bias_g * STEP;
            let (dv, dpsi) = (back * accel, back * gyro);
            let mut u = V9::zeros();
            for i in 0..3 {
                u[i] = dpsi[i];
                u[3 + i] = dv[i];
            }
            // The held vertical takes no input.
            u[4] = 0.0;
            x = full * x + half * u;
            bias_a = decay_a.component_mul(&bias_a) + kick_a.component_mul(&draw(&mut rng));
            bias_g = decay_g.component_mul(&bias_g) + kick_g.component_mul(&draw(&mut rng));
        }
        sum += x;
        squares += x.component_mul(&x);
    }
    let n = RUNS as f64;
    V9::from_fn(|i, _| ((squares[i] - sum[i] * sum[i] / n) / (n - 1.0)).sqrt())
}

#[test]
fn the_closed_form_sigma_is_the_monte_carlos() {
    // Every component but the held vertical's: s/σ within the χ²
    // interval at 99.99 % (seven tests: a chance failure about 1 in 1400).
    let (low, high) = sd_ratio_interval(RUNS, 0.9999).unwrap();
    let sample = monte_carlo();
    let check = |p: &M9| -> Vec<String> {
        [0, 1, 2, 3, 5, 6, 8]
            .into_iter()
            .filter_map(|i| {
                let ratio = sample[i] / p[(i, i)].sqrt();
                (!(low..=high).contains(&ratio)).then(|| format!("x[{i}]: s/sigma = {ratio:.4}"))
            })
            .collect()
    };
    let p = closed_form(&navigation());
    let ratios: Vec<String> = [0, 1, 2, 3, 5, 6, 8]
        .iter()
        .map(|&i| format!("{:.4}", sample[i] / p[(i, i)].sqrt()))
        .collect();
    eprintln!("s/sigma: {ratios:?} in [{low:.4}, {high:.4}]");
    let outside = check(&p);
    assert!(
        outside.is_empty(),
        "outside [{low:.4}, {high:.4}]: {outside:?}"
    );
    // The check rejects a wrong model: the same noise with the Schuler
    // loop open.
    let open = closed_form(&Navigation {
        schuler: false,
        vertical: Vertical::Held,
        ..navigation()
    });
    assert!(!check(&open).is_empty(), "the open loop's sigma passed");
}
