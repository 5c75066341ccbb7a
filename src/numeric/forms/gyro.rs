//! The gyro channel's closed forms as numbers at any t (issue 18): ψ(t)
//! and the gyro-induced ΔV(t), ΔS(t), in O(1) per call, and max |ψ_i|
//! over [0, T] for any T; their part of the run's maxima of ΔV, ΔS is
//! [`gyro_maxima`](crate::numeric::forms::gyro_maxima)'s.
//!
//! - Continuous rotation (ω ≥ 0, static included) and the platform mount
//!   under any motion: the forms of [`GyroDerivation::continuous`] in t
//!   and ω, evaluated stably ([`Stable`](crate::numeric::forms::evaluate::Stable): the exact series where |ωt| < 1).
//!   The platform mount's ψ̇ = G0 does not see the motion, so its forms
//!   hold for a schedule too.
//! - A schedule, mount "block": each segment's own errors from its shape's
//!   ψ_shape, Ψ₁, Ψ₂ ([`shape_signals`]) reoriented by C_sᵀ, the start of
//!   each segment carried by the system's free response Φ(d)
//!   ([`ErrorStateSystem::GYROSCOPES`]); at t = NP + r (P the
//!   super-cycle, after which C = I and the drive repeats)
//!   x(t) = Φ(r)·x(NP) + x_c(r), with x(NP) = Σ_{k<N} Φ(kP)·x_P the
//!   system's weighted response (weights Σ_k (kP)^p/p!, summed in closed
//!   form) and x_c(r) the walk within the first super-cycle.
//!
//! ψ over a period is affine in the period's count n, ψ(nP + r) =
//! ψ_c(r) + n·ψ_P, the law of ΔV that the run's maximum search
//! ([`run_maximum`](crate::numeric::forms::run_maximum)) takes, so max |ψ|
//! over [0, T] comes from one period for any T.

use nalgebra::{Matrix3, Vector3};
use num_traits::ToPrimitive;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::model::frames::{AngleTreatment, Model, Periods};
use crate::model::gyro::{GyroDerivation, Mount};
use crate::model::propagation::{ErrorState, ErrorStateSystem};
use crate::model::schedule::Platform;
use crate::model::schedule::derivation::{ScheduleDerivation, derive_schedule};
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::model::schedule::gyro::{segment_end_in_p, shape_signals};
use crate::model::signal::Signal;
use crate::model::symbols::acceleration;
use crate::numeric::forms::evaluate::eval_direct;
use crate::numeric::forms::gyro_carry::{GyroState, add, apply, carried, carry, carry_powers};
use crate::numeric::forms::run_maximum::{
    Periodic, Piece, RunMaximum, RunMaximumError, search_first,
};
use crate::numeric::forms::shapes::{BoundShape, ShapeForms};
use crate::numeric::real::dd::DoubleDouble;

/// ψ and its first and second integrals (or ψ, ΔV, ΔS) as the prepared
/// forms of a segment shape, two at a time: (ψ, 0) and (Ψ₁, Ψ₂), so that
/// the search for max |ψ| evaluates ψ alone and the search for max |ΔV|,
/// |ΔS| the integrals alone.
type Triple = [ShapeForms; 2];

fn prepared([psi, first, second]: &[Vector3<Signal>; 3]) -> Triple {
    let zero = Vector3::from_element(Signal::default());
    [
        ShapeForms::from_signals(psi, &zero),
        ShapeForms::from_signals(first, second),
    ]
}

/// A [`Triple`] bound to a segment: C_sᵀ·(ψ, Ψ₁, Ψ₂)(τ) from numbers.
type BoundTriple = [BoundShape; 2];

fn eval_triple(b: &BoundTriple, tau: f64) -> [Vector3<f64>; 3] {
    let (p, q) = (b[0].eval(tau), b[1].eval(tau));
    [
        Vector3::new(p[0], p[1], p[2]),
        Vector3::new(q[0], q[1], q[2]),
        Vector3::new(q[3], q[4], q[5]),
    ]
}

/// One segment of a schedule, as numbers.
#[derive(Clone, Debug)]
struct GyroSegment {
    start: f64,
    length: f64,
    rate: f64,
    shape: usize,
    orientation: Matrix3<f64>,
}

/// The gyro channel's forms of a platform and mount.
#[derive(Clone, Debug)]
pub struct GyroForms(Kind);

#[derive(Clone, Debug)]
enum Kind {
    /// ψ, ΔV, ΔS in t (and ω = `rate`); ψ, ΔV, ΔS at whole periods,
    /// exact in T and ω, whose values at T = one period are the exact
    /// drifts per period.
    Closed {
        forms: Box<Triple>,
        rate: f64,
        whole: Box<[Vector3<Expr>; 3]>,
    },
    /// A schedule with the gyros on the block: per shape ψ_shape, Ψ₁, Ψ₂
    /// in the local time and the rate; the segments of one super-cycle;
    /// the super-cycle P, s.
    Schedule {
        shapes: Vec<Triple>,
        segments: Vec<GyroSegment>,
        period: f64,
        drift: Box<Vector3<Expr>>,
    },
}

fn pi_or(value: &dyn Fn(&Var) -> Option<f64>, v: &Var) -> Option<f64> {
    match v {
        Var::Pi => Some(std::f64::consts::PI),
        other => value(other),
    }
}

impl GyroForms {
    /// The forms of `platform` with the gyros at `mount`.
    pub fn new(platform: &Platform, mount: Mount) -> Result<GyroForms, ScheduleDerivationError> {
        let closed = |rate: f64| {
            let d = GyroDerivation::continuous(mount, Periods::Any);
            let whole = Box::new(
                [&d.attitude, &d.velocity, &d.position].map(|q| q.map(|s| s.at_whole_periods())),
            );
            GyroForms(Kind::Closed {
                forms: Box::new(prepared(&[d.attitude, d.velocity, d.position])),
                rate,
                whole,
            })
        };
        let schedule = match (platform, mount) {
            (Platform::Continuous(rate), _) => return Ok(closed(*rate)),
            // ψ̇ = G0 whatever the motion.
            (Platform::Schedule(_), Mount::Platform) => return Ok(closed(0.0)),
            (Platform::Schedule(s), Mount::Block) => s,
        };
        // The block mount has no angle sensor (Δφ = 0); the accelerometers'
        // model does not enter the segments' geometry used here.
        let d = derive_schedule(schedule, Model::Complete, AngleTreatment::Exact, 0.0)?;
        Ok(GyroForms::of_schedule(&d))
    }

    /// The forms of a schedule with the gyros on the block, from its
    /// derivation `d` for the accelerometers (any model and Δφ treatment:
    /// only its segments' geometry is read, the start, length, rate, shape
    /// axis and orientation of each, which the model does not change), so
    /// that `evaluate` derives a schedule once for both channels.
    pub fn of_schedule(d: &ScheduleDerivation) -> GyroForms {
        let number = |e: &crate::algebra::expr::Expr| {
            eval_direct(e, &|v: &Var| pi_or(&|_| None, v)).unwrap_or(f64::NAN)
        };
        let segments = d
            .segments
            .iter()
            .map(|s| GyroSegment {
                start: s.start.to_f64().unwrap_or(f64::NAN),
                length: s.length.to_f64().unwrap_or(f64::NAN),
                rate: s.rate.as_ref().map_or(0.0, number),
                shape: s.shape,
                orientation: s.orientation.map(|e| number(&e)),
            })
            .collect();
        let signals: Vec<_> = d
            .shapes
            .iter()
            .map(|s| shape_signals(s.axis, Mount::Block))
            .collect();
        // ψ over the super-cycle, exact: ψ is driven by no state, so it is
        // the sum of the segments' own ψ at their ends.
        let drift = d
            .segments
            .iter()
            .fold(Vector3::from_element(Expr::zero()), |sum, s| {
                sum + segment_end_in_p(s, &signals[s.shape][0], Mount::Block)
            });
        let shapes = signals.iter().map(prepared).collect();
        #[allow(clippy::cast_precision_loss)] // a few cycles
        let period = d.cycle.to_f64().unwrap_or(f64::NAN) * d.cycles_to_identity as f64;
        GyroForms(Kind::Schedule {
            shapes,
            segments,
            period,
            drift: Box::new(drift),
        })
    }

    /// The forms bound to the scenario's values (`value`: the error symbols
    /// and A_P), each segment's to a few numbers. `None` when one is
    /// missing.
    pub fn bind(&self, value: &dyn Fn(&Var) -> Option<f64>) -> Option<BoundGyro<'_>> {
        let with_pi = |v: &Var| pi_or(value, v);
        let a = Vector3::new(
            value(&acceleration(Axis::X))?,
            value(&acceleration(Axis::Y))?,
            value(&acceleration(Axis::Z))?,
        );
        let bind = |t: &Triple, c: &Matrix3<f64>, w: f64| -> Option<BoundTriple> {
            Some([t[0].bind(c, w, &with_pi)?, t[1].bind(c, w, &with_pi)?])
        };
        let segments = match &self.0 {
            Kind::Closed { forms, rate, .. } => vec![bind(forms, &Matrix3::identity(), *rate)?],
            Kind::Schedule {
                shapes, segments, ..
            } => segments
                .iter()
                .map(|s| bind(&shapes[s.shape], &s.orientation, s.rate))
                .collect::<Option<Vec<_>>>()?,
        };
        // ψ's drift per period from its exact form: exactly 0 where every
        // term has a zero factor, whatever the roundings of the walk.
        let mut closed_end = None;
        let drift = match &self.0 {
            Kind::Closed { rate, whole, .. } if *rate != 0.0 => {
                let period = std::f64::consts::TAU / rate.abs();
                let at_period = |v: &Var| match v {
                    Var::Time => Some(period),
                    Var::Rate => Some(*rate),
                    other => with_pi(other),
                };
                let mut end = [Vector3::zeros(); 3];
                for (e, w) in end.iter_mut().zip(whole.iter()) {
                    let d = w.map(|e| eval_direct(&e, &at_period));
                    *e = Vector3::new(d[0]?, d[1]?, d[2]?);
                }
                closed_end = Some(end);
                Some(end[0])
            }
            Kind::Closed { .. } => None,
            Kind::Schedule { drift, .. } => {
                let d = drift.map(|e| eval_direct(&e, &with_pi));
                Some(Vector3::new(d[0]?, d[1]?, d[2]?))
            }
        };
        let mut bound = BoundGyro {
            forms: self,
            segments,
            drift,
            acceleration: a,
            starts: Vec::new(),
            start_powers: Vec::new(),
            end: [Vector3::zeros(); 3],
        };
        if let Kind::Schedule { segments, .. } = &self.0 {
            let mut x: GyroState = [Vector3::zeros(); 3];
            for (j, s) in segments.iter().enumerate() {
                bound.starts.push(x);
                bound.start_powers.push(carry_powers(&x, &a));
                x = add(&carry(&x, s.length, &a), &bound.own(j, s.length));
            }
            bound.end = x;
        }
        if let Some([psi, v, s]) = closed_end {
            let system = ErrorStateSystem::GYROSCOPES;
            bound.end[system.index(ErrorState::Attitude)] = psi;
            bound.end[system.index(ErrorState::Velocity)] = v;
            bound.end[system.index(ErrorState::Position)] = s;
        }
        Some(bound)
    }
}

/// [`GyroForms`] bound to a scenario's values.
pub struct BoundGyro<'a> {
    forms: &'a GyroForms,
    /// Per segment (one for closed forms), its forms bound to the values.
    segments: Vec<BoundTriple>,
    /// ψ over one period (a schedule's super-cycle) from the exact form;
    /// `None` on a static platform.
    drift: Option<Vector3<f64>>,
    acceleration: Vector3<f64>,
    /// A schedule's states at each segment's start, from zero.
    starts: Vec<GyroState>,
    /// Their free responses as powers of the local time ([`carry_powers`]).
    start_powers: Vec<[GyroState; 3]>,
    /// The states at the end of one period, x_P (a schedule's super-cycle;
    /// continuous rotation's from the exact forms at whole periods; zero
    /// on a static platform).
    end: GyroState,
}

impl BoundGyro<'_> {
    /// Segment `j`'s own errors (from zero at its start) at local time τ:
    /// C_sᵀψ_shape, (C_sᵀΨ₁) × A_P, (C_sᵀΨ₂) × A_P.
    fn own(&self, j: usize, tau: f64) -> GyroState {
        // Bound with C_s: already C_sᵀ·(ψ, Ψ₁, Ψ₂).
        let [psi, first, second] = eval_triple(&self.segments[j], tau);
        let a = &self.acceleration;
        let system = ErrorStateSystem::GYROSCOPES;
        let mut x: GyroState = [Vector3::zeros(); 3];
        x[system.index(ErrorState::Attitude)] = psi;
        x[system.index(ErrorState::Velocity)] = first.cross(a);
        x[system.index(ErrorState::Position)] = second.cross(a);
        x
    }

    /// The states at local time τ of segment `j` of the first super-cycle.
    fn in_first_super_cycle(&self, j: usize, tau: f64) -> GyroState {
        add(&carried(&self.start_powers[j], tau), &self.own(j, tau))
    }

    /// ψ alone at local time τ of segment `j` of the first super-cycle:
    /// ψ is coupled from no state (ψ̇ is the drive alone), so the free
    /// response carries its start unchanged; the search for max |ψ| takes
    /// thousands of these.
    fn attitude_in_first_super_cycle(&self, j: usize, tau: f64) -> Vector3<f64> {
        let attitude = ErrorStateSystem::GYROSCOPES.index(ErrorState::Attitude);
        let own = self.segments[j][0].eval(tau);
        self.starts[j][attitude] + Vector3::new(own[0], own[1], own[2])
    }

    /// ψ(t), ΔV(t), ΔS(t) of the gyros, rad, m/s, m.
    pub fn eval(&self, t: f64) -> [Vector3<f64>; 3] {
        let x = match &self.forms.0 {
            // ψ, ΔV, ΔS themselves.
            Kind::Closed { .. } => return eval_triple(&self.segments[0], t),
            Kind::Schedule {
                segments, period, ..
            } => {
                let n = (t / period).floor().max(0.0);
                let r = (t - n * period).clamp(0.0, *period);
                let j = segments.iter().rposition(|s| s.start <= r).unwrap_or(0);
                let within = self.in_first_super_cycle(j, r - segments[j].start);
                // In the first super-cycle (where the maxima's search
                // samples) nothing is carried: x(0) = 0, and Φ·0 = 0.
                if n == 0.0 {
                    within
                } else {
                    let whole = self.after_super_cycles(n, *period);
                    add(&carry(&whole, r, &self.acceleration), &within)
                }
            }
        };
        let state = |s: ErrorState| x[ErrorStateSystem::GYROSCOPES.index(s)];
        [
            state(ErrorState::Attitude),
            state(ErrorState::Velocity),
            state(ErrorState::Position),
        ]
    }

    /// x(nP) = Σ_{k<n} Φ(kP)·x_P: the powers of F weighted by
    /// Σ_k (kP)^p/p!, in closed form.
    fn after_super_cycles(&self, n: f64, period: f64) -> GyroState {
        let sums = [
            n,
            n * (n - 1.0) / 2.0 * period,
            n * (n - 1.0) * (2.0 * n - 1.0) / 6.0 * period * period / 2.0,
        ];
        let a = &self.acceleration;
        let out = ErrorStateSystem::GYROSCOPES.weighted_response(
            &self.end,
            |gain, y| apply(gain, y, a),
            |y, p| y * sums[p as usize],
            |u, v| u + v,
        );
        [out[0], out[1], out[2]]
    }

    /// max |ψ_i| over [0, `duration`] with its first time, x y z.
    pub fn attitude_maxima(&self, duration: f64) -> Result<[RunMaximum; 3], RunMaximumError> {
        search_first::<3>(&self.attitude_periodic(duration), duration)
    }

    /// ψ's run as one period's values and its drift, for the search.
    pub(crate) fn attitude_periodic(&self, duration: f64) -> Periodic<'_> {
        let system = ErrorStateSystem::GYROSCOPES;
        let attitude = system.index(ErrorState::Attitude);
        assert!(
            system
                .couplings
                .iter()
                .all(|c| c.to != ErrorState::Attitude),
            "the search reads psi alone: no state may drive it"
        );
        // ψ in the slots of ΔV (its law, affine in the period's count); the
        // slots of ΔS are zero and not searched.
        let widen = |psi: Vector3<f64>| [psi[0], psi[1], psi[2], 0.0, 0.0, 0.0];
        match &self.forms.0 {
            Kind::Closed { rate, .. } => {
                let rate = rate.abs();
                let turn = DoubleDouble::tau() / DoubleDouble::from(rate);
                let period = (rate > 0.0 && turn.leading().is_finite()).then_some(turn);
                let length = period.map_or(duration, DoubleDouble::leading);
                let psi_p = self.drift.filter(|_| period.is_some()).unwrap_or_default();
                Periodic {
                    period,
                    drift: ([psi_p[0], psi_p[1], psi_p[2]], [0.0; 3]),
                    growth: [0.0; 3],
                    pieces: vec![Piece {
                        start: 0.0,
                        length,
                        frequency: self.segments[0][0].fastest_frequency(),
                    }],
                    errors: Box::new(move |_, tau| {
                        let own = self.segments[0][0].eval(tau);
                        [own[0], own[1], own[2], 0.0, 0.0, 0.0]
                    }),
                    component: Some(Box::new(move |_, c, tau| match c {
                        0..3 => self.segments[0][0].component(c, tau),
                        _ => 0.0,
                    })),
                }
            }
            Kind::Schedule {
                segments, period, ..
            } => {
                let psi_p = self.drift.unwrap_or(self.end[attitude]);
                Periodic {
                    period: Some(DoubleDouble::from(*period)),
                    drift: ([psi_p[0], psi_p[1], psi_p[2]], [0.0; 3]),
                    growth: [0.0; 3],
                    pieces: segments
                        .iter()
                        .zip(&self.segments)
                        .map(|(s, b)| Piece {
                            start: s.start,
                            length: s.length,
                            frequency: b[0].fastest_frequency(),
                        })
                        .collect(),
                    errors: Box::new(move |j, tau| {
                        widen(self.attitude_in_first_super_cycle(j, tau))
                    }),
                    // ψ_c's component alone, as attitude_in_first_super_cycle sums it.
                    component: Some(Box::new(move |j, c, tau| match c {
                        0..3 => self.starts[j][attitude][c] + self.segments[j][0].component(c, tau),
                        _ => 0.0,
                    })),
                }
            }
        }
    }
}

impl BoundGyro<'_> {
    /// The gyros' ΔV x y z, ΔS x y z at t, m/s and m.
    pub(crate) fn errors_at(&self, t: f64) -> [f64; 6] {
        // Continuous rotation's forms are ΔV, ΔS themselves: ψ unread.
        if let Kind::Closed { .. } = &self.forms.0 {
            return self.segments[0][1].eval(t);
        }
        let [_, v, s] = self.eval(t);
        [v[0], v[1], v[2], s[0], s[1], s[2]]
    }

    /// [`errors_at`](Self::errors_at) at local time τ of segment `j` of a schedule's first
    /// super-cycle: the start carried, and (C_sᵀΨ₁, C_sᵀΨ₂) × A_P, without ψ.
    pub(crate) fn errors_in_first_super_cycle(&self, j: usize, tau: f64) -> [f64; 6] {
        let system = ErrorStateSystem::GYROSCOPES;
        let carried = carried(&self.start_powers[j], tau);
        let q = self.segments[j][1].eval(tau);
        let a = &self.acceleration;
        let v =
            carried[system.index(ErrorState::Velocity)] + Vector3::new(q[0], q[1], q[2]).cross(a);
        let s =
            carried[system.index(ErrorState::Position)] + Vector3::new(q[3], q[4], q[5]).cross(a);
        [v[0], v[1], v[2], s[0], s[1], s[2]]
    }

    /// Component `c` of [`errors_in_first_super_cycle`](Self::errors_in_first_super_cycle)
    /// alone, the same number bit for bit (the cross product's two terms
    /// as nalgebra takes them): the search's refinement follows one.
    pub(crate) fn error_component_in_first_super_cycle(&self, j: usize, c: usize, tau: f64) -> f64 {
        let system = ErrorStateSystem::GYROSCOPES;
        let (state, block) = match c {
            0..3 => (ErrorState::Velocity, 0),
            _ => (ErrorState::Position, 3),
        };
        let (i, s) = (c - block, system.index(state));
        let p = &self.start_powers[j];
        let carried = p[0][s][i] + p[1][s][i] * tau + p[2][s][i] * (tau * tau);
        let (k, l) = ((i + 1) % 3, (i + 2) % 3);
        let q = |m: usize| self.segments[j][1].component(block + m, tau);
        let a = &self.acceleration;
        carried + (q(k) * a[l] - q(l) * a[k])
    }

    /// ψ, ΔV, ΔS (in this order) over one period of `period` s from zero:
    /// from the exact forms where the gyros have a period of their own (it
    /// is the accelerometers' too: one turn, a schedule's super-cycle),
    /// else (ψ̇ = G0 alone, no period of its own) the forms at `period`.
    pub(crate) fn period_end(&self, period: f64) -> [Vector3<f64>; 3] {
        let system = ErrorStateSystem::GYROSCOPES;
        let state = |s: ErrorState| self.end[system.index(s)];
        match (&self.forms.0, self.drift) {
            (Kind::Closed { rate, .. }, Some(psi)) if *rate != 0.0 => [
                psi,
                state(ErrorState::Velocity),
                state(ErrorState::Position),
            ],
            (Kind::Schedule { .. }, Some(psi)) => [
                psi,
                state(ErrorState::Velocity),
                state(ErrorState::Position),
            ],
            _ => self.eval(period),
        }
    }

    /// Per segment (one for closed forms): start, end (s), fastest harmonic (rad/s).
    pub(crate) fn segment_spans(&self) -> Vec<(f64, f64, f64)> {
        match &self.forms.0 {
            Kind::Closed { .. } => vec![(0.0, f64::INFINITY, self.fastest(0))],
            Kind::Schedule { segments, .. } => segments
                .iter()
                .enumerate()
                .map(|(j, s)| (s.start, s.start + s.length, self.fastest(j)))
                .collect(),
        }
    }

    /// Whether `pieces` are a schedule's segments here: piece j is segment j.
    pub(crate) fn has_segments(&self, pieces: &[Piece]) -> bool {
        match &self.forms.0 {
            Kind::Schedule { segments, .. } => {
                segments.len() == pieces.len()
                    && (segments.iter().zip(pieces))
                        .all(|(s, p)| s.start == p.start && s.length == p.length)
            }
            Kind::Closed { .. } => false,
        }
    }

    /// A_P, m/s².
    pub(crate) fn acceleration(&self) -> Vector3<f64> {
        self.acceleration
    }

    /// The fastest harmonic of segment `j`'s ψ, Ψ₁, Ψ₂, rad/s.
    fn fastest(&self, j: usize) -> f64 {
        let [a, b] = &self.segments[j];
        a.fastest_frequency().max(b.fastest_frequency())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The search for max |ψ| samples each segment at the fastest harmonic
    /// of ψ alone, since ψ is prepared apart from Ψ₁, Ψ₂; it sampled at
    /// that of (ψ, Ψ₁) together before: the same, for every shape and
    /// mount, so the search takes the same samples.
    #[test]
    fn psi_alone_has_the_fastest_harmonic_of_psi_and_its_integral() {
        let zero = Vector3::from_element(Signal::default());
        let one = |_: &Var| Some(1.0);
        for mount in [Mount::Block, Mount::Platform] {
            for axis in [None, Some(Axis::X), Some(Axis::Y), Some(Axis::Z)] {
                let [psi, first, _] = shape_signals(axis, mount);
                let fastest = |f: &ShapeForms| {
                    f.bind(&Matrix3::identity(), 1.0, &one)
                        .expect("every value is 1")
                        .fastest_frequency()
                };
                let alone = fastest(&ShapeForms::from_signals(&psi, &zero));
                let together = fastest(&ShapeForms::from_signals(&psi, &first));
                assert_eq!(alone, together, "{mount:?}, axis {axis:?}");
            }
        }
    }
}
