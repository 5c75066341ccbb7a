//! The covariance of (ΔV(T), ΔS(T)) under sensor noise, in closed form,
//! for a static platform, continuous rotation and any rotation schedule.
//!
//! The noise n(t) is in the block's frame and enters as C(t)ᵀ·n(t), C the
//! *true* orientation. The navigation resolves with C̃ = C(t)ᵀR_y(Δφ)ᵀ:
//! [`NoiseCovariance::resolved_with_measured_angle`] turns this covariance
//! into that one exactly (what `eval` and `simulate` print):
//! ΔV̇ = C(t)ᵀn, ΔṠ = ΔV.
//! Three independent processes, per axis i, independent across axes
//! ([`Noise`]): white noise of density N_i²; a Gauss–Markov bias
//! ṅ = −n/τ + w, E wwᵀ = diag(2σ²/τ), started stationary, n(0) ~ N(0, σ²);
//! a random walk of the bias ṅ = w, E wwᵀ = diag(K²), n(0) = 0.
//!
//! On a segment of length L starting from C_k, turning about axis a at
//! rate ω (0 on a dwell), C = R_a(ωu)·C_k in local time u. With
//! q(u) = R_a(ωu)∫₀ᵘR_a(ωu')ᵀn du' and p(u) = R_a(ωu)∫₀ᵘR_a(ωu')ᵀq du',
//! q̇ = ωS_a q + n and ṗ = ωS_a p + q have constant coefficients, and
//! ΔV(t_k + u) = ΔV_k + C(t)ᵀq(u), ΔS(t_k + u) = ΔS_k + u·ΔV_k + C(t)ᵀp(u).
//! So (n, q, p) is a linear system with constant A on the segment, whose
//! exact transition Φ and added covariance Q are computed stably in
//! [`noise_segment`](crate::numeric::noise_segment) (Van Loan's integrals,
//! by Taylor steps and doubling). These *are* the closed forms of the
//! kernel integrals ∫∫ C(t)ᵀ k(t, s) C(s) dt ds: their entries are sums of
//! uᵐ·e^{(−1/τ ± iω)u}, evaluated without the cancellation of the written
//! forms as ω → 0.
//!
//! Globally the state Y = (n, ΔV, ΔS) maps over a segment as
//! Y' = Γ·Y + Λ·η, η ~ N(0, Q), an affine map of its covariance
//! P ↦ ΓPΓᵀ + ΛQΛᵀ. Maps compose, so the cost is that of the segments of
//! one super-cycle (the cycles until C returns to I, after which the map
//! repeats) plus log₂ of the number of super-cycles (a power by squaring),
//! with (Φ, Q) computed once per distinct (axis, ω, L). A cycle whose
//! return to I is not known exactly (a turn not a multiple of 90°) is
//! powered too: cycle k is cycle 0 in the frame R_cᵏ, so the first n
//! cycles map as Fⁿ∘(F⁻¹∘M)ⁿ, F the change of frame by R_c.
//!
//! ```
//! use rotmod::{Noise, Platform, noise_covariance};
//! use nalgebra::Vector3;
//! let noise = Noise {
//!     velocity_random_walk: Vector3::repeat(0.06),
//!     bias_instability: Vector3::zeros(),
//!     correlation_time: Vector3::zeros(),
//!     bias_random_walk: Vector3::zeros(),
//!     seed: 1,
//! };
//! // White noise, static, one hour: σ(ΔV) = VRW·√(T/1 h) = 0.06 m/s.
//! let (dv, _) = noise_covariance(&Platform::Continuous(0.0), &noise, 3600.0).unwrap().sigma();
//! assert!((dv.x - 0.06).abs() < 1e-15);
//! ```

use nalgebra::{Matrix6, Vector3};

use crate::model::noise::Noise;
use crate::model::schedule::Platform;
use crate::numeric::dd::DoubleDouble;
use crate::numeric::noise_process::processes;
use crate::numeric::noise_propagation::{Precision, run_map};
use crate::numeric::noise_segment::rounding;
use crate::numeric::quadrature::Number;

/// The 6×6 covariance of (ΔV(T), ΔS(T)), order ΔV x y z, ΔS x y z, in the
/// instrument frame; units m²/s², m²/s, m².
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseCovariance {
    /// From the white noise (velocity random walk).
    pub white: Matrix6<f64>,
    /// From the Gauss–Markov bias (bias instability).
    pub gauss_markov: Matrix6<f64>,
    /// From the random walk of the bias.
    pub random_walk: Matrix6<f64>,
    /// The estimated bound on the relative error of every entry, of its
    /// scale √(P_ii·P_jj) (rounding; the worst process): about 1e-14 for
    /// runs of up to 1e12 revolutions, more only for rotations of more than
    /// ~1e21 rad in all (the Gauss–Markov bias and the random walk; not white
    /// noise) or ~5e5 rad in one step. Above
    /// [`NOISE_ACCURACY`] [`warning`](Self::warning) says so; above
    /// [`NOISE_ACCURACY_LIMIT`] the covariance is an error instead.
    pub relative_error: f64,
}

/// The relative error (of each entry's scale) up to which
/// [`NoiseCovariance::warning`] is silent: 1e-10, issue 12's target.
pub const NOISE_ACCURACY: f64 = 1e-10;

/// The estimated relative error past which [`noise_covariance`] refuses
/// ([`NoiseError::Inaccurate`]): 1e-6, where σ would no longer have its
/// six printed digits.
pub const NOISE_ACCURACY_LIMIT: f64 = 1e-6;

impl NoiseCovariance {
    /// The sum of the three, the processes being independent.
    pub fn total(&self) -> Matrix6<f64> {
        self.white + self.gauss_markov + self.random_walk
    }

    /// A warning when the estimated relative error is above
    /// [`NOISE_ACCURACY`], naming it; `None` otherwise.
    pub fn warning(&self) -> Option<String> {
        (self.relative_error > NOISE_ACCURACY).then(|| {
            format!(
                "the noise covariance is accurate only to about {:.1e} of each entry's scale (sqrt(P_ii P_jj)), estimated from the rounding of its rotation, above the {NOISE_ACCURACY:e} it holds for shorter runs",
                self.relative_error
            )
        })
    }

    /// 1σ of ΔV (m/s) and of ΔS (m) per axis, from [`total`](Self::total).
    pub fn sigma(&self) -> (Vector3<f64>, Vector3<f64>) {
        let p = self.total();
        let root = |i: usize| p[(i, i)].max(0.0).sqrt();
        (
            Vector3::new(root(0), root(1), root(2)),
            Vector3::new(root(3), root(4), root(5)),
        )
    }
}

/// A rate past which a transition's overflow is put down to the rotation
/// (its powers of ω), not to the run's length: ω² is 1e200 there.
const LARGE_RATE: f64 = 1e100;

/// Why a noise covariance cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NoiseError {
    /// A run length that is negative or not finite.
    #[error("run.duration = {value}: must be a finite number of seconds >= 0")]
    Duration {
        /// The duration given, s.
        value: f64,
    },
    /// A run of more cycles of a schedule than a cycle count holds (2⁶³).
    #[error(
        "run.duration = {value} s: {cycles:e} cycles of the schedule, more than the 2^63 the noise covariance counts"
    )]
    TooManyCycles {
        /// The duration given, s.
        value: f64,
        /// Cycles in it.
        cycles: f64,
    },
    /// A noise value that is negative or not finite.
    #[error("noise.{key}[{axis}] = {value}: must be a finite number >= 0")]
    Value {
        /// The key of `[noise]`.
        key: &'static str,
        /// Its axis letter.
        axis: char,
        /// The value given.
        value: f64,
    },
    /// A Gauss–Markov bias with no correlation time.
    #[error(
        "noise.correlation_time[{axis}] = {value}: must be > 0 when noise.bias_instability is set"
    )]
    CorrelationTime {
        /// Its axis letter.
        axis: char,
        /// The value given, s.
        value: f64,
    },
    /// A run whose covariance cannot be computed to
    /// [`NOISE_ACCURACY_LIMIT`]: too many radians of rotation for the
    /// rounding of the cycle map, or too many in one stage.
    #[error(
        "run.duration = {duration} s: the noise covariance would be accurate only to about {estimate:.1e} of each entry's scale (the rounding of {turn:.1e} rad of rotation, {largest:.1e} rad in one step), past the limit of {limit:e}; shorten the run or the stages' angles",
        limit = NOISE_ACCURACY_LIMIT
    )]
    Inaccurate {
        /// The run length, s.
        duration: f64,
        /// The estimated relative error.
        estimate: f64,
        /// The angle turned over the run, rad.
        turn: f64,
        /// The largest angle of one step, rad.
        largest: f64,
    },
    /// A Gauss–Markov bias whose step (~τ⁵) underflows f64, on a run too
    /// short to take it as white noise.
    #[error(
        "noise.correlation_time[{axis}] = {tau:e} s with noise.bias_instability[{axis}] = {sigma:e}: the Gauss-Markov covariance of one step (~tau^5) underflows f64, and run.duration = {duration:e} s is shorter than the 1e17 correlation times from which it is white noise of density 2 sigma^2 tau; lengthen the run or the correlation time"
    )]
    ShortCorrelationTime {
        /// Its axis letter.
        axis: char,
        /// The bias instability.
        sigma: f64,
        /// The correlation time, s.
        tau: f64,
        /// The run length, s.
        duration: f64,
    },
    /// A transition that overflows for a unit drive: the rotation, not
    /// the noise's size, is out of f64's range (ω = 1e300 rad/s).
    #[error(
        "the {process} noise covariance at T = {duration} s is not a finite number for any size of noise: {}",
        if *rate > LARGE_RATE {
            format!("the rotation's transition overflows f64 at the fastest rate of {rate:e} rad/s; lower platform.rate (or the stages' rates)")
        } else {
            "the powers of T in its transition overflow f64; shorten the run".to_string()
        }
    )]
    UnitOverflow {
        /// "white", "Gauss-Markov" or "random-walk".
        process: &'static str,
        /// The run length, s.
        duration: f64,
        /// The platform's fastest rate, rad/s.
        rate: f64,
    },
    /// A result too large for f64.
    #[error(
        "the {process} noise covariance at T = {duration} s is not a finite number: it overflows the largest f64 (1.8e308); shorten the run or reduce noise.{key}"
    )]
    Overflow {
        /// "white", "Gauss-Markov" or "random-walk".
        process: &'static str,
        /// The key of `[noise]` that sets it.
        key: &'static str,
        /// The run length, s.
        duration: f64,
    },
}

/// The covariance of (ΔV(t), ΔS(t)) on `platform` under `noise`, t ≥ 0 s.
///
/// Noise n(t) is in the block frame and enters as C(t)ᵀn(t), C the true
/// orientation. On each segment of constant motion the state (n, q, p),
/// q and p the once- and twice-integrated noise in the turning frame, is
/// linear with constant coefficients: its exact transition e^{AL} and added
/// covariance ∫e^{Av}We^{Aᵀv}dv (Van Loan 1978) are evaluated by Taylor
/// steps of ‖A‖h ≤ 1/2 and doubling, which is stable from ω = 0 and for the
/// random walk, where the written closed forms cancel. The segments' maps
/// of the covariance compose over one super-cycle, raised to the number of
/// super-cycles by squaring: O(segments + log cycles).
///
/// The linear part of the maps is composed in double-double, so that a
/// cycle's cancelling sums do not leave an f64 rounding for the cycles to
/// multiply (`numeric/noise_gain.rs`): about 1e-14 of
/// each entry's scale up to 1e12 s at 100 rad/s, and
/// [`relative_error`](NoiseCovariance::relative_error) estimates the rest.
///
/// Errors: t negative or not finite; a noise value negative or not finite,
/// or a bias instability with no correlation time; a result too large for
/// f64 ([`NoiseError::Overflow`], naming the process); an estimated error
/// above [`NOISE_ACCURACY_LIMIT`] ([`NoiseError::Inaccurate`]).
pub fn noise_covariance(
    platform: &Platform,
    noise: &Noise,
    t: f64,
) -> Result<NoiseCovariance, NoiseError> {
    covariance_in::<f64>(platform, noise, t, Precision::Fast)
}

/// [`noise_covariance`] with every step in double-double (the segments'
/// full 9×9 transitions, the compositions and the squarings): the
/// reference its accuracy is measured against, rounding about 1e-30
/// relative, some 30 times slower. The same closed form, so an error of
/// the formulation is not found by it: the Gauss–Legendre kernel
/// quadrature of the tests checks that at moderate T.
pub fn noise_covariance_reference(
    platform: &Platform,
    noise: &Noise,
    t: f64,
) -> Result<NoiseCovariance, NoiseError> {
    covariance_in::<DoubleDouble>(platform, noise, t, Precision::Reference)
}

fn covariance_in<R: Number>(
    platform: &Platform,
    noise: &Noise,
    t: f64,
    precision: Precision,
) -> Result<NoiseCovariance, NoiseError> {
    if !(t.is_finite() && t >= 0.0) {
        return Err(NoiseError::Duration { value: t });
    }
    let [white, markov, walk] = processes(noise, platform, t)?;
    let mut out = [Matrix6::zeros(); 3];
    let mut relative_error: f64 = 0.0;
    for (slot, process) in out.iter_mut().zip([&white, &markov, &walk]) {
        if process.drive.amax() == 0.0 {
            continue;
        }
        let overflow = || NoiseError::Overflow {
            process: process.name,
            key: process.key,
            duration: t,
        };
        // The covariance is linear in (W, P₀): computed for their largest
        // entry scaled to 1, so that no Taylor term of a tiny drive is
        // subnormal (2σ²τ = 5e-307 at τ = 1e-300 s lost 7e-10 at 1e8
        // rad/s, the terms W·h⁵ below 1e-308), and scaled back.
        let unit = process.drive.amax().max(process.initial.amax());
        if !unit.is_finite() {
            return Err(overflow());
        }
        let scaled = process.scaled(1.0 / unit);
        // The drive is scaled to 1: a map or block that overflows here
        // does so for any size of noise, and the advice is the rotation's
        // (it was "reduce velocity_random_walk" for ω = 1e300 rad/s).
        let unit_overflow = || NoiseError::UnitOverflow {
            process: process.name,
            duration: t,
            rate: crate::numeric::noise_process::fastest_rate(platform),
        };
        let (map, accuracy) =
            run_map::<R>(platform, &scaled, t, precision)?.ok_or_else(unit_overflow)?;
        let p = map.apply(&scaled.initial.map(R::from_f64));
        let unit_block = p.fixed_view::<6, 6>(3, 3).map(|x| x.to_f64());
        if unit_block.iter().any(|x| !x.is_finite()) {
            return Err(unit_overflow());
        }
        let block = unit_block * unit;
        if block.iter().any(|x| !x.is_finite()) {
            return Err(overflow());
        }
        // After the overflow: a result that is not a number is that first.
        let estimate = accuracy.estimate(rounding::<R>(), !process.quiet());
        if estimate > NOISE_ACCURACY_LIMIT {
            return Err(NoiseError::Inaccurate {
                duration: t,
                estimate,
                turn: accuracy.total_turn,
                largest: accuracy.largest_turn,
            });
        }
        relative_error = relative_error.max(estimate);
        *slot = (block + block.transpose()) * 0.5;
    }
    Ok(NoiseCovariance {
        white: out[0],
        gauss_markov: out[1],
        random_walk: out[2],
        relative_error,
    })
}
