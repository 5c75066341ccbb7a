//! The sensor noise of a navigation run as inputs of a linear system that
//! is time-invariant on each segment (issue 19).
//!
//! The noise is in the block frame and enters ψ (gyros) or δV
//! (accelerometers) as C(t)ᵀ·n(t), each axis independent:
//!
//! - white noise of density q_i enters directly, with the diffusion
//!   Cᵀ·diag(q)·C, which on a segment C(τ) = R_a(θ)·C_s is a sum of the
//!   five harmonics 1, cos θ, sin θ, cos 2θ, sin 2θ ([`rotated_harmonics`]);
//! - a Gauss–Markov bias ḃ_O = −b_O/τ + w (or a random walk, 1/τ = 0) is
//!   carried in P: z = Cᵀ·Σ_{i∈g} e_i b_i over a group g of axes with one τ.
//!   Since u = Cᵀe_i obeys u̇ = [(Cᵀω_rel)×]·u and Cᵀω_rel = C_sᵀω_rel is
//!   constant on a turn about a fixed axis (ω_rel ∥ e_a), ż = [(C_sᵀω_rel)×]·z
//!   − z/τ + Cᵀw: constant coefficients, white input of diffusion
//!   Cᵀ·diag(q_g)·C, harmonic again. Grouping by τ keeps this exact when
//!   the axes' τ differ (−Cᵀdiag(1/τ)C·z would not be constant).
//!
//! Units: accelerometer white N² = (VRW/60)² m²/s³, Gauss–Markov 2σ²/τ,
//! random walk K²; gyro white (ARW·π/180/60)² rad²/s, Gauss–Markov
//! 2σ²/τ with σ in rad/s. The biases start stationary (z(0) of covariance
//! diag(σ²), C(0) = I), the random walk at 0.

use nalgebra::{Matrix3, Vector3};

use crate::model::noise::Noise;
use crate::model::scenario::gyro_noise::GyroNoise;
use crate::numeric::real::scalar::Number;

/// White noise entering three rows of x = (ψ, δV, δS).
#[derive(Clone, Debug, PartialEq)]
pub struct WhiteInput<R> {
    /// The first of its rows: 0 (ψ) or 3 (δV).
    pub rows: usize,
    /// Its density per block axis.
    pub density: Vector3<R>,
}

/// A bias of one correlation time on a group of axes, carried in P by
/// three added states z that enter three rows of x.
#[derive(Clone, Debug, PartialEq)]
pub struct ColouredInput<R> {
    /// The first of the rows of x it enters: 0 (ψ) or 3 (δV).
    pub rows: usize,
    /// 1/τ, 1/s (0 for a random walk).
    pub inverse_time: R,
    /// The density of its driving white noise per block axis (0 off the
    /// group).
    pub density: Vector3<R>,
    /// Its variance at t = 0 per block axis (σ² stationary, 0 for a walk).
    pub initial: Vector3<R>,
}

/// Every noise input of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseInputs<R> {
    /// The white inputs (accelerometers, gyros).
    pub white: Vec<WhiteInput<R>>,
    /// The biases, one per (sensor, τ).
    pub coloured: Vec<ColouredInput<R>>,
}

impl<R: Number> NoiseInputs<R> {
    /// The accelerometers' `noise` and the gyros' `gyro` (if any).
    pub fn new(noise: &Noise, gyro: Option<&GyroNoise>) -> NoiseInputs<R> {
        let mut out = NoiseInputs {
            white: Vec::new(),
            coloured: Vec::new(),
        };
        out.add_white(3, noise.white_density());
        let sigma = noise.bias_instability;
        let tau = noise.correlation_time;
        out.add_markov(3, &sigma, &tau);
        for i in 0..3 {
            let k = noise.bias_random_walk[i];
            if k > 0.0 {
                let mut density = Vector3::zeros();
                density[i] = k * k;
                out.add_coloured(3, 0.0, density, Vector3::zeros());
            }
        }
        if let Some(g) = gyro {
            out.add_white(0, g.white_density());
            out.add_markov(0, &g.instability(), &g.correlation_time);
        }
        out
    }

    fn add_white(&mut self, rows: usize, density: Vector3<f64>) {
        if density.iter().any(|&q| q > 0.0) {
            self.white.push(WhiteInput {
                rows,
                density: density.map(R::from_f64),
            });
        }
    }

    fn add_markov(&mut self, rows: usize, sigma: &Vector3<f64>, tau: &Vector3<f64>) {
        for i in 0..3 {
            if sigma[i] > 0.0 {
                let (mut density, mut initial) = (Vector3::zeros(), Vector3::zeros());
                density[i] = 2.0 * sigma[i] * sigma[i] / tau[i];
                initial[i] = sigma[i] * sigma[i];
                self.add_coloured(rows, 1.0 / tau[i], density, initial);
            }
        }
    }

    /// Adds one axis's bias to the group of its τ (a new group if none).
    fn add_coloured(
        &mut self,
        rows: usize,
        inverse_time: f64,
        density: Vector3<f64>,
        initial: Vector3<f64>,
    ) {
        let inverse = R::from_f64(inverse_time);
        let (density, initial) = (density.map(R::from_f64), initial.map(R::from_f64));
        match self
            .coloured
            .iter_mut()
            .find(|c| c.rows == rows && c.inverse_time == inverse)
        {
            Some(c) => {
                c.density += density;
                c.initial += initial;
            }
            None => self.coloured.push(ColouredInput {
                rows,
                inverse_time: inverse,
                density,
                initial,
            }),
        }
    }

    /// The size of the augmented state: x (9) and three per bias group.
    pub fn dimension(&self) -> usize {
        9 + 3 * self.coloured.len()
    }

    /// Whether there is no noise at all.
    pub fn is_empty(&self) -> bool {
        self.white.is_empty() && self.coloured.is_empty()
    }
}

/// The harmonics of Cᵀ·diag(q)·C for C = R_a(θ)·C_s, R_a = P₀ + cos θ·P₁
/// + sin θ·P₂: the coefficients of (1, cos θ, sin θ, cos 2θ, sin 2θ).
pub fn rotated_harmonics<R: Number>(
    parts: &[Matrix3<R>; 3],
    start: &Matrix3<R>,
    density: &Vector3<R>,
) -> [Matrix3<R>; 5] {
    let d = Matrix3::from_diagonal(density);
    let mut h = [Matrix3::zeros(); 5];
    let half = R::from_f64(0.5);
    let back = start.transpose();
    for (i, pi) in parts.iter().enumerate() {
        for (j, pj) in parts.iter().enumerate() {
            let m = back * pi.transpose() * d * pj * start;
            // cᵢcⱼ with c = (1, cos θ, sin θ), reduced to single harmonics.
            match (i.min(j), i.max(j)) {
                (0, 0) => h[0] += m,
                (0, 1) => h[1] += m,
                (0, 2) => h[2] += m,
                (1, 1) => {
                    h[0] += m * half;
                    h[3] += m * half;
                }
                (2, 2) => {
                    h[0] += m * half;
                    h[3] -= m * half;
                }
                _ => h[4] += m * half,
            }
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;
    use crate::model::schedule::shapes::rotation;
    use crate::numeric::navigation::forcing::rotation_parts;

    #[test]
    fn the_harmonics_are_the_rotated_diffusion_at_every_angle() {
        // Σ hₖ·(harmonic k at θ) against Cᵀdiag(q)C built directly, for a
        // turn about x from a tilted start; f64 of order-one numbers: 1e-14.
        let start = rotation(Axis::Z, 0.6, 0.8) * rotation(Axis::Y, 0.28, 0.96);
        let q = Vector3::new(1.0, 2.0, 5.0);
        let h = rotated_harmonics(&rotation_parts::<f64>(Some(Axis::X)), &start, &q);
        for theta in [0.0_f64, 0.3, 1.9, -2.5] {
            let sum = h[0]
                + h[1] * theta.cos()
                + h[2] * theta.sin()
                + h[3] * (2.0 * theta).cos()
                + h[4] * (2.0 * theta).sin();
            let c = rotation(Axis::X, theta.cos(), theta.sin()) * start;
            let want = c.transpose() * Matrix3::from_diagonal(&q) * c;
            assert!((sum - want).norm() < 1e-14, "at {theta}");
        }
    }

    #[test]
    fn biases_of_one_time_share_a_group() {
        let noise = Noise {
            velocity_random_walk: Vector3::zeros(),
            bias_instability: Vector3::new(1e-3, 1e-3, 2e-3),
            correlation_time: Vector3::new(100.0, 100.0, 50.0),
            bias_random_walk: Vector3::new(0.0, 1e-6, 0.0),
            seed: 1,
        };
        let inputs = NoiseInputs::<f64>::new(&noise, None);
        assert!(inputs.white.is_empty());
        // τ = 100 (x, y), τ = 50 (z), the walk (y).
        assert_eq!(inputs.coloured.len(), 3);
        assert_eq!(inputs.dimension(), 18);
        assert_eq!(inputs.coloured[0].initial, Vector3::new(1e-6, 1e-6, 0.0));
    }
}
