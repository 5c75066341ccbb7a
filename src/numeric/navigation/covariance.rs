//! The covariance of (ψ, δV, δS) at T under sensor noise through the
//! navigation loop, in closed form (issue 19).
//!
//! The state y = (x, z₁, …) augments x = (ψ, δV, δS) with each bias
//! group's three states in P ([`noise_input`](super::noise_input)). On a
//! segment, ẏ = A·y + (white noise of diffusion Q(τ)), A constant and
//! Q(τ) = Σₖ Qₖ·hₖ(wτ) over the harmonics hₖ = 1, cos, sin of θ and 2θ.
//! The segment maps the covariance as Σ ↦ Φ·Σ·Φᵀ + S, Φ = e^{Ad} and
//!
//! $$S = \int_0^d e^{A(d-\tau)}\,Q(\tau)\,e^{A^\mathsf{T}(d-\tau)}\,d\tau,$$
//!
//! each frequency ν (0, w, 2w) by doubling a short piece's series
//! ([`harmonic_covariance`](super::harmonic_covariance)): nothing divides
//! by ν, so a dwell, a slow turn and resonance with the Schuler or
//! Earth-rate frequencies take the same path. A segment is still cut into
//! pieces of at most [`DECAYS_PER_PIECE`]·τ (Van Loan's exponential, which
//! this replaced, lost e^{d/τ} roundings on a bias's decay; the cut keeps
//! the pieces, and so the numbers, as they were, and costs little: a
//! dwell's equal pieces are one map raised to a power). A piece's map is
//! computed once per (A, Q's harmonics, rate, length), which the
//! 16-position scheme's 192 pieces in a group of four cycles repeat.
//! The segments compose as the mean's do (the same walk over the cycles,
//! powered where the orientation returns).
//!
//! ```
//! use nalgebra::Vector3;
//! use rotmod::Scenario;
//! use rotmod::model::navigation::{Navigation, Vertical};
//! use rotmod::model::noise::Noise;
//! use rotmod::model::schedule::Platform;
//! use rotmod::numeric::navigation::covariance::navigation_covariance;
//! // White accelerometer noise, static, the loop open: σ(δV_x) = N·√T.
//! let mut s = Scenario::paper_experiment();
//! s.platform = Platform::Continuous(0.0);
//! s.duration = 3600.0;
//! s.noise = Some(Noise {
//!     velocity_random_walk: Vector3::repeat(0.06),
//!     bias_instability: Vector3::zeros(),
//!     correlation_time: Vector3::zeros(),
//!     bias_random_walk: Vector3::zeros(),
//!     seed: 1,
//! });
//! let nav = Navigation { schuler: false, vertical: Vertical::Open, ..Navigation::default() };
//! let p = navigation_covariance::<f64>(&s, &nav).unwrap().unwrap();
//! assert!((p[(3, 3)].sqrt() - 0.06).abs() < 1e-15);
//! ```

use nalgebra::{DMatrix, Matrix3, SMatrix};

use crate::model::navigation::Navigation;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::model::schedule::shapes::rotation;
use crate::numeric::navigation::forcing::{relative_rate, rotation_parts};
use crate::numeric::navigation::harmonic_covariance::{Harmonic, covariance_map};
use crate::numeric::navigation::noise_input::{NoiseInputs, rotated_harmonics};
use crate::numeric::navigation::run::{
    MAX_CYCLES_WALKED, NavigationRunError, Piece, PieceMaps, walk,
};
use crate::numeric::navigation::system::{cross, held_rows, state_matrix};
use crate::numeric::real::scalar::Number;

/// The longest piece of a segment, in correlation times of the fastest
/// decaying bias (see the module's note on Van Loan's cancellation).
pub const DECAYS_PER_PIECE: f64 = 4.0;

/// The most pieces a turn is cut into (each a few exponentials): a turn
/// lasting more than this many times [`DECAYS_PER_PIECE`]·τ is refused.
pub const MAX_PIECES_PER_TURN: u64 = 10_000;

/// Σ ↦ Φ·Σ·Φᵀ + S on the augmented state.
#[derive(Clone, Debug, PartialEq)]
pub struct CovarianceMap<R: Number> {
    /// Φ.
    pub transition: DMatrix<R>,
    /// S.
    pub added: DMatrix<R>,
}

impl<R: Number> CovarianceMap<R> {
    /// Φ·Σ·Φᵀ + S.
    pub fn apply(&self, sigma: &DMatrix<R>) -> DMatrix<R> {
        &self.transition * sigma * self.transition.transpose() + &self.added
    }
}

/// The run's inputs: F, the noise, the held rows, the pieces computed.
struct Inputs<R: Number> {
    f: SMatrix<R, 9, 9>,
    noise: NoiseInputs<R>,
    held: Vec<usize>,
    known: Vec<KnownPiece<R>>,
}

/// A piece's map and what it was computed from.
struct KnownPiece<R: Number> {
    rate: R,
    length: R,
    generator: DMatrix<R>,
    diffusion: [DMatrix<R>; 5],
    map: CovarianceMap<R>,
}

impl<R: Number> Inputs<R> {
    /// A on a segment whose bias states turn at `table` = C_sᵀω_rel.
    fn generator(&self, table: &nalgebra::Vector3<R>) -> DMatrix<R> {
        let n = self.noise.dimension();
        let mut a = DMatrix::<R>::zeros(n, n);
        for i in 0..9 {
            for j in 0..9 {
                a[(i, j)] = self.f[(i, j)];
            }
        }
        let turn = cross(table);
        for (g, c) in self.noise.coloured.iter().enumerate() {
            let o = 9 + 3 * g;
            for r in 0..3 {
                if !self.held.contains(&(c.rows + r)) {
                    a[(c.rows + r, o + r)] = R::one();
                }
                for k in 0..3 {
                    a[(o + r, o + k)] = turn[(r, k)];
                }
                a[(o + r, o + r)] -= c.inverse_time;
            }
        }
        a
    }

    /// The harmonics of Q(τ) on a segment from `start`.
    fn diffusion(&self, parts: &[Matrix3<R>; 3], start: &Matrix3<R>) -> [DMatrix<R>; 5] {
        let n = self.noise.dimension();
        let mut q: [DMatrix<R>; 5] = std::array::from_fn(|_| DMatrix::zeros(n, n));
        let mut place = |at: usize, h: [Matrix3<R>; 5]| {
            for (k, m) in h.iter().enumerate() {
                for r in 0..3 {
                    for c in 0..3 {
                        q[k][(at + r, at + c)] += m[(r, c)];
                    }
                }
            }
        };
        for w in &self.noise.white {
            place(w.rows, rotated_harmonics(parts, start, &w.density));
        }
        for (g, c) in self.noise.coloured.iter().enumerate() {
            place(9 + 3 * g, rotated_harmonics(parts, start, &c.density));
        }
        for m in q.iter_mut() {
            for &row in &self.held {
                m.row_mut(row).fill(R::zero());
                m.column_mut(row).fill(R::zero());
            }
        }
        q
    }

    /// The map of one piece (see the module), computed once per
    /// (A, Q's harmonics, rate, length): the pieces of a schedule whose
    /// bias states turn alike and whose diffusion is the same (the noise of
    /// equal density on the axes a turn mixes) share it.
    fn short_piece(
        &mut self,
        axis: Option<crate::algebra::symbol::Axis>,
        rate: R,
        length: R,
        start: &Matrix3<R>,
    ) -> CovarianceMap<R> {
        let parts = rotation_parts::<R>(axis);
        let a = self.generator(&(start.transpose() * relative_rate(&parts, rate)));
        let q = self.diffusion(&parts, start);
        if let Some(known) = self
            .known
            .iter()
            .find(|k| k.rate == rate && k.length == length && k.generator == a && k.diffusion == q)
        {
            return known.map.clone();
        }
        let n = a.nrows();
        let zero = DMatrix::<R>::zeros(n, n);
        let harmonics = if rate == R::zero() {
            // A dwell (or a turn by 0°): cos 0 = cos 0·2 = 1, sin = 0.
            vec![Harmonic {
                frequency: R::zero(),
                cosine: &q[0] + &q[1] + &q[3],
                sine: zero,
            }]
        } else {
            vec![
                Harmonic {
                    frequency: R::zero(),
                    cosine: q[0].clone(),
                    sine: zero,
                },
                Harmonic {
                    frequency: rate,
                    cosine: q[1].clone(),
                    sine: q[2].clone(),
                },
                Harmonic {
                    frequency: rate * R::from_f64(2.0),
                    cosine: q[3].clone(),
                    sine: q[4].clone(),
                },
            ]
        };
        let (transition, added) = covariance_map(&a, &harmonics, length);
        let map = CovarianceMap { transition, added };
        self.known.push(KnownPiece {
            rate,
            length,
            generator: a,
            diffusion: q,
            map: map.clone(),
        });
        map
    }
}

impl<R: Number> PieceMaps<R> for Inputs<R> {
    type Map = CovarianceMap<R>;

    fn identity(&self) -> CovarianceMap<R> {
        let n = self.noise.dimension();
        CovarianceMap {
            transition: DMatrix::identity(n, n),
            added: DMatrix::zeros(n, n),
        }
    }

    fn then(&self, first: &CovarianceMap<R>, next: &CovarianceMap<R>) -> CovarianceMap<R> {
        CovarianceMap {
            transition: &next.transition * &first.transition,
            added: next.apply(&first.added),
        }
    }

    fn piece_map(
        &mut self,
        piece: &Piece<R>,
        length: R,
        shift: &Matrix3<R>,
    ) -> Result<CovarianceMap<R>, NavigationRunError> {
        let start = piece.start * shift;
        let fastest = self
            .noise
            .coloured
            .iter()
            .map(|c| c.inverse_time.to_f64())
            .fold(0.0, f64::max);
        let cuts = (length.to_f64() * fastest / DECAYS_PER_PIECE)
            .ceil()
            .max(1.0);
        let part = length / R::from_f64(cuts);
        if piece.rate == R::zero() {
            // Equal pieces of a dwell have one map: a power.
            let one = self.short_piece(piece.axis, piece.rate, part, &start);
            return Ok(self.power(&one, cuts as u64));
        }
        if cuts > MAX_PIECES_PER_TURN as f64 {
            return Err(NavigationRunError::TooManyPieces {
                length: length.to_f64(),
                pieces: cuts,
                limit: MAX_PIECES_PER_TURN,
            });
        }
        let axis = piece.axis.expect("a turn has an axis");
        let mut map = self.identity();
        for k in 0..cuts as u64 {
            let (c, s) = (piece.rate * part * R::from_f64(k as f64)).cos_sin();
            let from = rotation(axis, c, s) * start;
            let next = self.short_piece(piece.axis, piece.rate, part, &from);
            map = self.then(&map, &next);
        }
        Ok(map)
    }
}

/// The covariance of x = (ψ, δV, δS) at T (order ψ x y z, δV x y z,
/// δS x y z; P frame), from the scenario's `[noise]` and `[gyro_noise]`,
/// under the loop `nav`; `None` without a `[noise]` table.
pub fn navigation_covariance<R: Number>(
    scenario: &Scenario,
    nav: &Navigation,
) -> Result<Option<SMatrix<R, 9, 9>>, NavigationRunError> {
    navigation_covariance_within(scenario, nav, MAX_CYCLES_WALKED)
}

/// [`navigation_covariance`] with the limit on cycles composed one by one
/// lifted to `max_cycles_walked` (see
/// [`navigation_errors_within`](crate::numeric::navigation::run::navigation_errors_within)).
pub fn navigation_covariance_within<R: Number>(
    scenario: &Scenario,
    nav: &Navigation,
    max_cycles_walked: u64,
) -> Result<Option<SMatrix<R, 9, 9>>, NavigationRunError> {
    nav.check()?;
    let Some(noise) = &scenario.noise else {
        return Ok(None);
    };
    let noise = NoiseInputs::<R>::new(noise, scenario.gyro_noise.as_ref());
    let a = scenario.acceleration.map(R::from_f64);
    let mut inputs = Inputs {
        f: state_matrix(nav, &a),
        noise,
        held: held_rows(nav),
        known: Vec::new(),
    };
    let n = inputs.noise.dimension();
    let mut sigma = DMatrix::<R>::zeros(n, n);
    for (g, c) in inputs.noise.coloured.iter().enumerate() {
        for r in 0..3 {
            sigma[(9 + 3 * g + r, 9 + 3 * g + r)] = c.initial[r];
        }
    }
    let duration = R::from_f64(scenario.duration);
    let map = match scenario.platform {
        Platform::Continuous(0.0) => {
            let dwell = Piece {
                axis: None,
                rate: R::zero(),
                length: duration,
                start: Matrix3::identity(),
            };
            inputs.piece_map(&dwell, duration, &Matrix3::identity())?
        }
        _ => walk(
            &mut inputs,
            &scenario.platform,
            (duration, scenario.duration),
            max_cycles_walked,
        )?,
    };
    let sigma = map.apply(&sigma);
    Ok(Some(SMatrix::from_fn(|i, j| sigma[(i, j)])))
}
