//! Sensor noise per accelerometer: white noise (velocity random walk), a
//! first-order Gauss–Markov bias (bias instability) and a random walk of
//! the bias, as [`Noise`] defines them.

use nalgebra::Vector3;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

use crate::model::noise::Noise;

/// The stream of a run: ChaCha with 12 rounds, named rather than rand's
/// `StdRng`, whose algorithm rand may change in any release (and with it
/// every Monte-Carlo figure). Twelve rounds because it is the algorithm
/// `StdRng` is in rand 0.9: the figures this program printed before stay
/// bit for bit; rand_chacha keeps a version's stream value-stable.
type Stream = rand_chacha::ChaCha12Rng;

/// The noise of one run, sample after sample, per axis of the block.
pub(super) struct NoiseSource {
    rng: Stream,
    /// σ of one white sample per axis (density N over √step).
    white: Vector3<f64>,
    /// The Gauss–Markov increment σ and decay over a whole step.
    markov: Vector3<f64>,
    decay: Vector3<f64>,
    bias_instability: Vector3<f64>,
    correlation_time: Vector3<f64>,
    bias: Vector3<f64>,
    /// K of the bias random walk, and the walk (0 at the start).
    walk_rate: Vector3<f64>,
    walk: Vector3<f64>,
    step: f64,
}

/// A standard normal sample.
fn standard(rng: &mut Stream) -> f64 {
    Normal::new(0.0, 1.0).expect("σ = 1 is valid").sample(rng)
}

impl NoiseSource {
    /// The noise drawn from `seed` (run k's is the scenario's seed + k,
    /// checked by the caller) sampled every `step` s. The Gauss–Markov bias starts from its
    /// stationary law, the random walk at 0.
    pub(super) fn new(noise: &Noise, step: f64, seed: u64) -> NoiseSource {
        // N [m/s/√h] → m/s/√s; white noise of σ = N/√h per sample gives σ_v = N√T.
        let density = noise.velocity_random_walk / 60.0;
        let mut rng = Stream::seed_from_u64(seed);
        let (markov, decay) = Self::markov(noise, step);
        let bias = Vector3::from_fn(|i, _| noise.bias_instability[i] * standard(&mut rng));
        NoiseSource {
            white: density / step.sqrt(),
            markov,
            decay,
            bias_instability: noise.bias_instability,
            correlation_time: noise.correlation_time,
            bias,
            walk_rate: noise.bias_random_walk,
            walk: Vector3::zeros(),
            step,
            rng,
        }
    }

    /// The Gauss–Markov increment σ and decay over `dt` s, per axis:
    /// stationary, of σ = the bias instability.
    fn markov(noise: &Noise, dt: f64) -> (Vector3<f64>, Vector3<f64>) {
        Self::markov_of(noise.bias_instability, noise.correlation_time, dt)
    }

    fn markov_of(
        bias_instability: Vector3<f64>,
        correlation_time: Vector3<f64>,
        dt: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let decay = correlation_time.map(|tau| if tau > 0.0 { (-dt / tau).exp() } else { 0.0 });
        let sd = Vector3::from_fn(|i, _| bias_instability[i] * (1.0 - decay[i] * decay[i]).sqrt());
        (sd, decay)
    }

    /// The noise of the next sample, `dt` s after the previous one: a whole
    /// step, or the shorter last step (the biases then move over `dt`; the
    /// white noise keeps the σ of the sample rate, the sensor's). The draws
    /// are: white x y z, Gauss–Markov x y z, then the walk x y z only when
    /// the scenario has one, so a scenario without it keeps its stream.
    pub(super) fn sample(&mut self, dt: Option<f64>) -> Vector3<f64> {
        let white = Vector3::from_fn(|i, _| self.white[i] * standard(&mut self.rng));
        let (markov, decay) = match dt {
            None => (self.markov, self.decay),
            Some(dt) => Self::markov_of(self.bias_instability, self.correlation_time, dt),
        };
        let step = Vector3::from_fn(|i, _| markov[i] * standard(&mut self.rng));
        self.bias = self.bias.component_mul(&decay) + step;
        if self.walk_rate != Vector3::zeros() {
            let root = dt.unwrap_or(self.step).sqrt();
            let walk = Vector3::from_fn(|i, _| self.walk_rate[i] * root * standard(&mut self.rng));
            self.walk += walk;
        }
        white + self.bias + self.walk
    }
}
