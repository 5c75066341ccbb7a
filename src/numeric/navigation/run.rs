//! ψ, δV, δS of the navigation loop at T in closed form (issue 19): each
//! segment's map from its shape's responses and its harmonics, a cycle's
//! map their composition, and many cycles one map raised to a power.
//!
//! Cycle k of a schedule starts at R_cᵏ (R_c the orientation after one
//! cycle), so its forcing differs from cycle 0's unless R_cᵏ = I. When
//! every stage angle is a multiple of 90°, R_c is a signed permutation and
//! has an order n ≤ 4: the n cycles' composed map is raised to the power
//! ⌊N/n⌋. Otherwise cycles are composed one by one, which grows with T and
//! is refused past [`MAX_CYCLES_WALKED`]. Continuous rotation is the
//! schedule of one turn by 2π per period.
//!
//! ```
//! use nalgebra::{Matrix3, Vector3};
//! use rotmod::Scenario;
//! use rotmod::model::navigation::Navigation;
//! use rotmod::model::schedule::Platform;
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::navigation::run::navigation_errors;
//! // A static north bias b with the loop closed: δS_x = b(1 − cos ω_s T)/ω_s².
//! let mut scenario = Scenario::paper_experiment();
//! scenario.platform = Platform::Continuous(0.0);
//! scenario.duration = 1000.0;
//! scenario.errors.clear();
//! scenario.errors.insert(Source::Bias, Matrix3::from_diagonal(&Vector3::new(1e-3, 0.0, 0.0)));
//! let nav = Navigation::default();
//! let e = navigation_errors::<f64>(&scenario, &nav).unwrap();
//! let w = nav.schuler_frequency();
//! let want = 1e-3 * (1.0 - (w * 1000.0).cos()) / (w * w);
//! assert!(((e.position[0] - want) / want).abs() < 1e-12);
//! ```

use nalgebra::{Matrix3, SVector, Vector3};

use crate::algebra::symbol::Axis;
use crate::model::gyro::Mount;
use crate::model::navigation::{Navigation, NavigationError};
use crate::model::scenario::Scenario;
use crate::model::schedule::shapes::rotation;
use crate::model::schedule::{Motion, Platform, Schedule};
use crate::model::sources::SensedQuantity;
use crate::numeric::navigation::forcing::{Harmonics, segment_forcing};
use crate::numeric::navigation::segment::{AffineMap, ShapeResponse};
use crate::numeric::navigation::system::{
    Matrix9, SensorErrors, cos_sin_degrees, earth_rate_vector, held_rows, sensor_errors,
    state_matrix,
};
use crate::numeric::real::scalar::Number;

/// The most cycles composed one by one (a schedule whose orientation does
/// not return to I after a few cycles): about a second of work in f64.
pub const MAX_CYCLES_WALKED: u64 = 100_000;

/// ψ, δV, δS at T, P frame (x north, y up, z east).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationErrors<R> {
    /// ψ, rad: the attitude error relative to the computed navigation
    /// frame, issue 18's sign (computed = (I + [ψ×])·true).
    pub attitude: [R; 3],
    /// δV, m/s.
    pub velocity: [R; 3],
    /// δS, m.
    pub position: [R; 3],
}

impl<R: Number> NavigationErrors<R> {
    /// φ = ψ − δθ, the attitude error relative to the true frame, with
    /// δθ = (δS_z/R, δS_z·tan L/R, −δS_x/R); without a latitude tan L = 0.
    /// At |L| = 90° tan L is infinite: δθ_y is then ±∞ (or NaN at δS_z = 0).
    pub fn true_frame_attitude(&self, nav: &Navigation) -> [R; 3] {
        let radius = R::from_f64(nav.earth_radius);
        let (c, s) = cos_sin_degrees::<R>(nav.latitude.unwrap_or(0.0));
        let p = self.position;
        let turn = [p[2] / radius, p[2] * s / (c * radius), -(p[0] / radius)];
        std::array::from_fn(|i| self.attitude[i] - turn[i])
    }
}

/// A navigation run that cannot be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NavigationRunError {
    /// Δφ ≠ 0.
    #[error(
        "platform.angle_error = {value}: must be 0 with [navigation]; the navigation loop is modelled for the gyros on the block, whose attitude comes from the gyros, not an angle sensor"
    )]
    AngleError {
        /// Δφ, rad.
        value: f64,
    },
    /// The gyros fixed in P (`mount = "platform"`): the loop's equations
    /// are the strapdown block's (issue 19: the gyros sense the Earth rate
    /// and the table rate through C); before, eval answered for the block
    /// in silence.
    #[error(
        "gyroscopes.mount = \"platform\" with [navigation]: the navigation loop is modelled for the gyros on the block (mount = \"block\"), which sense the Earth rate and the table rate"
    )]
    PlatformMount,
    /// Too many cycles to compose one by one.
    #[error(
        "duration = {duration}: {cycles} cycles of a schedule whose orientation does not return to the start after 4 cycles, above the {limit} composed one by one"
    )]
    TooManyCycles {
        /// T, s.
        duration: f64,
        /// Whole cycles in T.
        cycles: u64,
        /// The limit ([`MAX_CYCLES_WALKED`] unless lifted).
        limit: u64,
    },
    /// A turn too long for the noise's pieces (the covariance's work grows
    /// with the turn's length over the shortest correlation time).
    #[error(
        "a turn of {length} s would be cut into {pieces} pieces of 4 correlation times of the fastest noise bias, above the {limit} computed"
    )]
    TooManyPieces {
        /// The turn's length, s.
        length: f64,
        /// The pieces it needs.
        pieces: f64,
        /// [`MAX_PIECES_PER_TURN`](crate::numeric::navigation::covariance::MAX_PIECES_PER_TURN).
        limit: u64,
    },
    /// A maxima scan too long (its work grows with T over the step the
    /// fastest frequency allows).
    #[error(
        "duration = {duration}: the maxima over [0, T] need a scan of about {samples:.0} points, above the {limit} computed"
    )]
    TooManySamples {
        /// T, s.
        duration: f64,
        /// The estimated grid points.
        samples: f64,
        /// The limit ([`MAX_SCAN_SAMPLES`](crate::numeric::navigation::maxima::MAX_SCAN_SAMPLES) unless lifted).
        limit: u64,
    },
    /// A `[navigation]` value out of range.
    #[error(transparent)]
    Settings(#[from] NavigationError),
}

/// One segment of a cycle, in the working type.
pub(crate) struct Piece<R: Number> {
    pub(crate) axis: Option<Axis>,
    /// rad/s.
    pub(crate) rate: R,
    /// s.
    pub(crate) length: R,
    /// C at its start in cycle 0.
    pub(crate) start: Matrix3<R>,
}

/// What a run composes: the maps of its pieces (the mean's affine maps,
/// or the covariance's), so that one walk over the cycles serves both.
pub(crate) trait PieceMaps<R: Number> {
    /// A piece's map (or of the whole run, composed).
    type Map: Clone;
    /// The map that changes nothing.
    fn identity(&self) -> Self::Map;
    /// `first`, then `next`.
    fn then(&self, first: &Self::Map, next: &Self::Map) -> Self::Map;
    /// The map of `piece` over its first `length` s, from C_s·`shift`.
    fn piece_map(
        &mut self,
        piece: &Piece<R>,
        length: R,
        shift: &Matrix3<R>,
    ) -> Result<Self::Map, NavigationRunError>;

    /// `map` applied `n` times, by squaring (2·log₂ n compositions).
    fn power(&self, map: &Self::Map, mut n: u64) -> Self::Map {
        let mut out = self.identity();
        let mut square = map.clone();
        while n > 0 {
            if n & 1 == 1 {
                out = self.then(&out, &square);
            }
            n >>= 1;
            if n > 0 {
                square = self.then(&square, &square);
            }
        }
        out
    }

    /// The map of a whole cycle starting at `shift`.
    fn cycle_map(
        &mut self,
        pieces: &[Piece<R>],
        shift: &Matrix3<R>,
    ) -> Result<Self::Map, NavigationRunError> {
        let mut map = self.identity();
        for p in pieces {
            let next = self.piece_map(p, p.length, shift)?;
            map = self.then(&map, &next);
        }
        Ok(map)
    }
}

/// The pieces of one cycle and the orientation after it.
pub(crate) fn cycle_pieces<R: Number>(
    platform: &Platform,
) -> (Vec<Piece<R>>, Matrix3<R>, R, Option<u64>) {
    match platform {
        Platform::Continuous(w) => {
            let w = *w;
            let rate = R::from_f64(w);
            let period = R::tau() / rate.abs();
            let piece = Piece {
                axis: Some(Axis::Y),
                rate,
                length: period,
                start: Matrix3::identity(),
            };
            (vec![piece], Matrix3::identity(), period, Some(1))
        }
        Platform::Schedule(s) => schedule_pieces(s),
    }
}

fn schedule_pieces<R: Number>(s: &Schedule) -> (Vec<Piece<R>>, Matrix3<R>, R, Option<u64>) {
    let mut c = Matrix3::<R>::identity();
    let mut pieces = Vec::new();
    let mut quarter_turns = true;
    let mut cycle = R::zero();
    for seg in s.segments() {
        let length = R::from_f64(seg.length);
        cycle += length;
        match seg.motion {
            Motion::Dwell => pieces.push(Piece {
                axis: None,
                rate: R::zero(),
                length,
                start: c,
            }),
            Motion::Turn { axis, angle } => {
                let radians = R::from_f64(angle) * R::tau() / R::from_f64(360.0);
                pieces.push(Piece {
                    axis: Some(axis),
                    rate: radians / length,
                    length,
                    start: c,
                });
                quarter_turns &= angle % 90.0 == 0.0;
                let (cs, sn) = cos_sin_degrees::<R>(angle);
                c = rotation(axis, cs, sn) * c;
            }
        }
    }
    // Quarter turns compose a rotation of the cube, of order 1, 2, 3 or 4,
    // found exactly (its entries are 0 and ±1).
    let order = quarter_turns.then(|| {
        let mut p = c;
        let mut k = 1;
        while p != Matrix3::identity() && k < 12 {
            p *= c;
            k += 1;
        }
        k
    });
    (pieces, c, cycle, order)
}

/// The inputs a run needs besides its pieces.
pub(crate) struct Inputs<R: Number> {
    pub(crate) f: Matrix9<R>,
    accelerometers: SensorErrors<R>,
    gyros: SensorErrors<R>,
    specific_force: Vector3<R>,
    earth_rate: Vector3<R>,
    held: Vec<usize>,
    shapes: Vec<ShapeResponse<R>>,
    /// The walk's forcings by (axis, rate, start): the pieces of a group of
    /// cycles start from few orientations (a dwell after a turn from the
    /// one the next turn starts from), and a forcing costs more than the
    /// piece's map.
    forcings: Vec<KnownForcing<R>>,
}

/// A piece's forcing and what it was computed from: (axis, rate, start).
type KnownForcing<R> = (Option<Axis>, R, Matrix3<R>, Harmonics<R>);

impl<R: Number> Inputs<R> {
    /// The inputs of `scenario` under `nav`, the settings checked.
    pub(crate) fn new(
        scenario: &Scenario,
        nav: &Navigation,
    ) -> Result<Inputs<R>, NavigationRunError> {
        nav.check()?;
        if scenario.angle_error != 0.0 {
            return Err(NavigationRunError::AngleError {
                value: scenario.angle_error,
            });
        }
        if scenario.gyro_mount == Some(Mount::Platform) {
            return Err(NavigationRunError::PlatformMount);
        }
        let a = scenario.acceleration.map(R::from_f64);
        Ok(Inputs {
            f: state_matrix(nav, &a),
            accelerometers: sensor_errors(scenario, SensedQuantity::SpecificForce),
            gyros: sensor_errors(scenario, SensedQuantity::AngularRate),
            specific_force: a,
            earth_rate: earth_rate_vector(nav),
            held: held_rows(nav),
            shapes: Vec::new(),
            forcings: Vec::new(),
        })
    }

    /// The harmonics of a segment from `start` about `axis` at `rate`, the
    /// held vertical's rows zero.
    pub(crate) fn forcing(&self, axis: Option<Axis>, rate: R, start: &Matrix3<R>) -> Harmonics<R> {
        let mut h = segment_forcing(
            axis,
            rate,
            start,
            &self.accelerometers,
            &self.gyros,
            &self.specific_force,
            &self.earth_rate,
        );
        for k in h.iter_mut() {
            for &row in &self.held {
                k[row] = R::zero();
            }
        }
        h
    }

    /// The responses of the shape (`rate`, `length`), computed once per
    /// (|rate|, length): at −w, cos is the same and sin changes sign, so
    /// W₁ˢ and W₂ˢ are negated (exactly) and the rest kept.
    pub(crate) fn shape(&mut self, rate: R, length: R) -> ShapeResponse<R> {
        let speed = rate.abs();
        let found = self
            .shapes
            .iter()
            .position(|s| s.rate == speed && s.length == length);
        let index = match found {
            Some(i) => i,
            None => {
                self.shapes.push(ShapeResponse::new(&self.f, speed, length));
                self.shapes.len() - 1
            }
        };
        let mut shape = self.shapes[index].clone();
        if rate < R::zero() {
            shape.rate = rate;
            shape.responses[2] = -shape.responses[2];
            shape.responses[4] = -shape.responses[4];
        }
        shape
    }
}

impl<R: Number> PieceMaps<R> for Inputs<R> {
    type Map = AffineMap<R>;

    fn identity(&self) -> AffineMap<R> {
        AffineMap::identity()
    }

    fn then(&self, first: &AffineMap<R>, next: &AffineMap<R>) -> AffineMap<R> {
        first.then(next)
    }

    fn piece_map(
        &mut self,
        piece: &Piece<R>,
        length: R,
        shift: &Matrix3<R>,
    ) -> Result<AffineMap<R>, NavigationRunError> {
        let start = piece.start * shift;
        let known = self
            .forcings
            .iter()
            .find(|(axis, rate, from, _)| {
                *axis == piece.axis && *rate == piece.rate && *from == start
            })
            .map(|k| k.3);
        let h = match known {
            Some(h) => h,
            None => {
                let h = self.forcing(piece.axis, piece.rate, &start);
                self.forcings.push((piece.axis, piece.rate, start, h));
                h
            }
        };
        Ok(self.shape(piece.rate, length).map(&h))
    }
}

/// ψ(T), δV(T), δS(T) of `scenario` (its platform, errors, A_P and T)
/// under the navigation loop `nav`, the gyros on the block.
pub fn navigation_errors<R: Number>(
    scenario: &Scenario,
    nav: &Navigation,
) -> Result<NavigationErrors<R>, NavigationRunError> {
    navigation_errors_within(scenario, nav, MAX_CYCLES_WALKED)
}

/// [`navigation_errors`] composing at most `max_cycles_walked` cycles one by
/// one (a schedule whose orientation does not return after 4 cycles; the
/// work grows with them), in place of [`MAX_CYCLES_WALKED`].
pub fn navigation_errors_within<R: Number>(
    scenario: &Scenario,
    nav: &Navigation,
    max_cycles_walked: u64,
) -> Result<NavigationErrors<R>, NavigationRunError> {
    let mut inputs = Inputs::new(scenario, nav)?;
    let duration = R::from_f64(scenario.duration);
    let x = if let Platform::Continuous(w) = scenario.platform
        && w == 0.0
    {
        let dwell = Piece {
            axis: None,
            rate: R::zero(),
            length: duration,
            start: Matrix3::identity(),
        };
        inputs
            .piece_map(&dwell, duration, &Matrix3::identity())?
            .apply(&SVector::zeros())
    } else {
        walk(
            &mut inputs,
            &scenario.platform,
            (duration, scenario.duration),
            max_cycles_walked,
        )?
        .apply(&SVector::zeros())
    };
    let part = |i: usize| [x[i], x[i + 1], x[i + 2]];
    Ok(NavigationErrors {
        attitude: part(0),
        velocity: part(3),
        position: part(6),
    })
}

/// The map of [0, T] of a moving platform: whole cycles (powered where
/// the orientation returns after n ≤ 4 cycles, else one by one up to
/// [`MAX_CYCLES_WALKED`]), then the part cycle.
pub(crate) fn walk<R: Number, S: PieceMaps<R>>(
    inputs: &mut S,
    platform: &Platform,
    (duration, seconds): (R, f64),
    max_cycles_walked: u64,
) -> Result<S::Map, NavigationRunError> {
    let (pieces, turn, cycle, order) = cycle_pieces::<R>(platform);
    let mut whole = (duration / cycle).to_f64().floor().max(0.0) as u64;
    let mut rest = duration - cycle * R::from_f64(whole as f64);
    // The quotient's rounding can leave a rest just below 0 or a cycle.
    if rest < R::zero() && whole > 0 {
        whole -= 1;
        rest += cycle;
    }
    if rest >= cycle {
        whole += 1;
        rest -= cycle;
    }
    let mut map = inputs.identity();
    let mut shift = Matrix3::<R>::identity();
    match order {
        Some(n) => {
            if whole >= n {
                let mut group = inputs.identity();
                for _ in 0..n {
                    let next = inputs.cycle_map(&pieces, &shift)?;
                    group = inputs.then(&group, &next);
                    shift = next_cycle(&shift, &turn);
                }
                // R_cⁿ = I: every group of n cycles has the same map.
                map = inputs.power(&group, whole / n);
            }
            for _ in 0..whole % n {
                let next = inputs.cycle_map(&pieces, &shift)?;
                map = inputs.then(&map, &next);
                shift = next_cycle(&shift, &turn);
            }
        }
        None => {
            if whole > max_cycles_walked {
                return Err(NavigationRunError::TooManyCycles {
                    duration: seconds,
                    cycles: whole,
                    limit: max_cycles_walked,
                });
            }
            for _ in 0..whole {
                let next = inputs.cycle_map(&pieces, &shift)?;
                map = inputs.then(&map, &next);
                shift = next_cycle(&shift, &turn);
            }
        }
    }
    // The part cycle, from R_c^N.
    let mut left = rest;
    for p in &pieces {
        if left <= R::zero() {
            break;
        }
        let run = if left < p.length { left } else { p.length };
        let next = inputs.piece_map(p, run, &shift)?;
        map = inputs.then(&map, &next);
        left -= run;
    }
    Ok(map)
}

/// The start of the next cycle: C(t) = C₀(τ)·R_cᵏ, so R_c^{k+1}.
fn next_cycle<R: Number>(shift: &Matrix3<R>, turn: &Matrix3<R>) -> Matrix3<R> {
    shift * turn
}
