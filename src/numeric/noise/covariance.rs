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
//! `noise_segment` (Van Loan's integrals,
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
//! use rotmod::Platform;
//! use rotmod::model::noise::Noise;
//! use rotmod::numeric::noise::covariance::noise_covariance;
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
use crate::numeric::noise::error::{NOISE_ACCURACY, NOISE_ACCURACY_LIMIT, NoiseError};
use crate::numeric::noise::process::processes;
use crate::numeric::noise::propagation::{Precision, run_map};
use crate::numeric::noise::segment::rounding;
use crate::numeric::proof::orientation::rotation_y;
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Number;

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

    /// The covariance as the navigation resolves the noise, with the
    /// measured C̃ (an `angle_error` Δφ about y): each process's P turned
    /// to G·P·Gᵀ by [`resolved_with_measured_angle`], exactly (the rotation
    /// commutes with every turn about y). The relative error estimate is
    /// kept as it is: the turn mixes the x and z entries, so it bounds each
    /// turned entry against the larger of the two scales mixed into it.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use rotmod::Platform;
    /// use rotmod::model::noise::Noise;
    /// use rotmod::numeric::noise::covariance::noise_covariance;
    /// // White noise on x only, static, Δφ = 0.5 rad: the z axis sees
    /// // sin Δφ of it, σ(ΔV_z) = 0.2·sin 0.5 m/s over one hour.
    /// let noise = Noise {
    ///     velocity_random_walk: Vector3::new(0.2, 0.0, 0.0),
    ///     bias_instability: Vector3::zeros(),
    ///     correlation_time: Vector3::zeros(),
    ///     bias_random_walk: Vector3::zeros(),
    ///     seed: 1,
    /// };
    /// let true_c = noise_covariance(&Platform::Continuous(0.0), &noise, 3600.0).unwrap();
    /// let measured = true_c.resolved_with_measured_angle(0.5);
    /// assert_eq!(true_c.sigma().0.z, 0.0);
    /// assert!((measured.sigma().0.z - 0.2 * 0.5f64.sin()).abs() < 1e-15);
    /// ```
    pub fn resolved_with_measured_angle(&self, angle_error: f64) -> Self {
        if angle_error == 0.0 {
            return self.clone();
        }
        let turn = |p: &Matrix6<f64>| resolved_with_measured_angle(p, angle_error);
        Self {
            white: turn(&self.white),
            gauss_markov: turn(&self.gauss_markov),
            random_walk: turn(&self.random_walk),
            relative_error: self.relative_error,
        }
    }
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
/// multiply (`numeric/noise/gain.rs`): about 1e-14 of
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

/// `covariance` (order ΔV x y z, ΔS x y z, resolved with the true C) as
/// resolved with the measured angle: G·P·Gᵀ, G = diag(R_y(Δφ)ᵀ, R_y(Δφ)ᵀ),
/// for an `angle_error` Δφ (rad) of a platform turning about y only.
///
/// The closed-form covariance as the simulation draws it. The closed form
/// ([`noise_covariance`]) resolves the block-frame noise with the true
/// C(t); the simulation, as a navigation would, with the measured C̃(t) = R_y(θ(t) + Δφ)ᵀ (14). Δφ ≠ 0
/// is allowed only when every turn is about y, so C(t) = R_y(θ(t)) and
/// C̃(t) = C(t)ᵀ·R_y(Δφ)ᵀ = R_y(Δφ)ᵀ·C(t)ᵀ: the simulated (ΔV, ΔS) is the
/// closed form's turned by the constant R_y(Δφ)ᵀ, exactly, and its
/// covariance G·P·Gᵀ with G = diag(R_y(Δφ)ᵀ, R_y(Δφ)ᵀ). Equivalently the
/// noise is turned by R_y(Δφ)ᵀ in the block frame, which leaves its law
/// unchanged when the x and z axes have the same noise: then the two
/// covariances are equal, whatever Δφ; otherwise they differ at O(Δφ)
/// relative to the x-z difference.
pub fn resolved_with_measured_angle(covariance: &Matrix6<f64>, angle_error: f64) -> Matrix6<f64> {
    let r = rotation_y(angle_error.cos(), angle_error.sin()).transpose();
    let mut g = Matrix6::zeros();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    g.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    g * covariance * g.transpose()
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
            rate: crate::numeric::noise::process::fastest_rate(platform),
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
                advice: match platform {
                    Platform::Schedule(_) => "shorten the run or the stages' angles",
                    Platform::Continuous(_) => "shorten the run or lower platform.rate",
                },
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
