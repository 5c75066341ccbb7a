//! The exact errors of a rotation schedule: piecewise signals.
//!
//! Each segment of the cycle (a dwell, or a turn at one rate) has a local
//! time τ from 0 to its length d. On a turn about the block's axis `a`
//! starting from C_s, C(τ) = R_a(wτ)·C_s, with w = angle·π/(180·d) kept
//! exact (π is the symbol `pi`); on a dwell C(τ) = C_s. ΔA_P(τ) follows
//! (17): C̃·ΔA_B(C·A_P), plus C̃·C·A_P − A_P in the complete model, with
//! C̃ = Cᵀ, or (R_y(Δφ)·C)ᵀ when every stage turns about y. It is a
//! [`Signal`] in τ (the signal's T and w standing for τ and the segment's
//! rate), integrated exactly from 0; the segments are joined by their
//! initial values, V and S continuous:
//!
//! V(t_j + τ) = V_j + V_seg(τ),  S(t_j + τ) = S_j + V_j·τ + S_seg(τ).
//!
//! The orientation at a segment's start is exact for any stage angle of
//! rational degrees: with every angle a multiple of 180°/M, the entries of
//! C_s and cos and sin of a turn's end are numbers of the field of the atoms
//! `cos(k*pi/M)` ([`cyclotomic`](crate::algebra::cyclotomic)), in its
//! canonical basis; for multiples of 90° (M = 2) they are 0 and ±1, and a
//! segment's forms are a signed permutation of its shape's
//! ([`Reorientation`]); otherwise C_sᵀ·E(τ; C_s·A_P) is taken in full.
//!
//! A cycle whose net rotation R_c is not I is repeated into a super-cycle
//! of n cycles, after which C = I again and the growth law holds:
//! ΔS(N·T) = N·ΔS(T) + T·N(N−1)/2·ΔV(T) for the super-cycle's T. For
//! quarter turns n ≤ 4 (R_c is a rotation of the cube); in general n is
//! the order of R_c, searched up to [`MAX_SUPER_CYCLE`] cycles: a net
//! rotation of infinite order (two turns by 45° about x and y) never
//! returns, and is an error, not a truncated answer.

use nalgebra::{Matrix3, Vector3};
use num_traits::Zero;

use num_traits::ToPrimitive;

use crate::algebra::cyclotomic::MAX_PI_DENOMINATOR;
use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Axis, Var};
use crate::algebra::trig::{Func, Trig};
use crate::model::frames::{AngleTreatment, Model};
use crate::model::propagation::{ErrorState, ErrorStateSystem, Gain};
use crate::model::schedule::exact::{
    MAX_SUPER_CYCLE, MAX_SUPER_CYCLE_SEGMENTS, Piece, ScheduleDerivationError, candidate_order,
    exact_decimal,
};
use crate::model::schedule::shapes::{
    Reorientation, SegmentShape, reoriented_exprs, reoriented_signals, rotation,
};
use crate::model::schedule::{Motion, Schedule};
use crate::model::signal::Signal;

/// One segment of the (super-)cycle, exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactSegment {
    /// The stage it belongs to (0-based, within a cycle).
    pub stage: usize,
    /// Start, seconds from the start of the super-cycle, exact.
    pub start: Rational,
    /// Length d, seconds, exact.
    pub length: Rational,
    /// The turn's rate w = angle·π/(180·d), exact in `pi`; `None` on a dwell.
    pub rate: Option<Expr>,
    /// C at the segment's start: exact numbers of the schedule's field (0
    /// and ±1 for quarter turns).
    pub orientation: Matrix3<Expr>,
    /// Its shape, an index into [`ScheduleDerivation::shapes`]: its errors
    /// are the shape's, reoriented by `orientation`
    /// ([`ScheduleDerivation::segment_errors`]).
    pub shape: usize,
    /// ΔV at the segment's start.
    pub velocity_start: Vector3<Expr>,
    /// ΔS at the segment's start.
    pub position_start: Vector3<Expr>,
}

/// The exact errors of a schedule over one cycle and its super-cycle.
#[derive(Clone, Debug, PartialEq)]
pub struct ScheduleDerivation {
    /// Seconds in one cycle, exact.
    pub cycle: Rational,
    /// The net rotation R_c of one cycle (C at the end of the first cycle).
    pub net_rotation: Matrix3<Expr>,
    /// n: the cycles after which C = I again (1 when R_c = I).
    pub cycles_to_identity: usize,
    /// Every segment of the n cycles, in order.
    pub segments: Vec<ExactSegment>,
    /// The distinct segment shapes (a dwell, a turn about x, y or z), each
    /// derived once from C = I.
    pub shapes: Vec<SegmentShape>,
    /// ΔV and ΔS after one cycle.
    pub cycle_end: (Vector3<Expr>, Vector3<Expr>),
    /// ΔV and ΔS after the super-cycle of n cycles.
    pub super_cycle_end: (Vector3<Expr>, Vector3<Expr>),
}

fn int(n: i64) -> Expr {
    Expr::int(n)
}

/// The value at τ = d of a segment's signal: T^k → d^k, w → the rate,
/// cos(m·w·T) → cos(m·k·π/M) exactly, for a turn of k·π/M.
pub(crate) fn at_end(s: &Signal, length: &Rational, rate: Option<&Expr>, turn: (i64, u32)) -> Expr {
    let mut out = Expr::zero();
    for (k, h, c) in s.terms() {
        let c = match rate {
            Some(w) => c
                .substitute(&Var::Rate, w)
                .expect("the rate is a monomial in pi"),
            None => c.clone(),
        };
        let power = Expr::constant(num_traits::pow(length.clone(), k as usize));
        let value = match h {
            None => Expr::one(),
            Some(Trig { func, multiple }) => {
                // Only the turn mod 2π matters, so no product overflows.
                let (k, m) = turn;
                let period = 2 * i64::from(m);
                let residue = i64::try_from(multiple % period as u64).expect("below 2M");
                Expr::trig(func, residue * k.rem_euclid(period), Angle::PiOver(m))
            }
        };
        out += c * power * value;
    }
    out
}

/// A shape's ΔV and ΔS at the end of a segment of the given length and
/// rate (which, with the length, fixes the turn): (shape, length, rate, ΔV,
/// ΔS).
type ShapeEnd = (usize, Rational, Option<Expr>, Vector3<Expr>, Vector3<Expr>);

impl ScheduleDerivation {
    /// ΔV_seg(τ) and ΔS_seg(τ) of segment `j` from its start (the signals'
    /// T is τ, w its rate): its shape's, reoriented by its start orientation.
    ///
    /// **Panics** if `j` is not a segment index.
    pub fn segment_errors(&self, j: usize) -> (Vector3<Signal>, Vector3<Signal>) {
        let s = &self.segments[j];
        let shape = &self.shapes[s.shape];
        match Reorientation::new(&s.orientation) {
            Some(r) => (r.signals(&shape.velocity), r.signals(&shape.position)),
            None => (
                reoriented_signals(&s.orientation, &shape.velocity),
                reoriented_signals(&s.orientation, &shape.position),
            ),
        }
    }
}

/// (ΔV, ΔS) = (`v`, `s`) carried `length` s on with no input: Φ(length)
/// of [`ErrorStateSystem::ACCELEROMETERS`], exactly.
fn carry(v: Vector3<Expr>, s: Vector3<Expr>, length: &Rational) -> (Vector3<Expr>, Vector3<Expr>) {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let (iv, is) = (
        system.index(ErrorState::Velocity),
        system.index(ErrorState::Position),
    );
    let zero = || Vector3::from_element(Expr::zero());
    let mut start: Vec<Vector3<Expr>> = (0..system.states.len()).map(|_| zero()).collect();
    start[iv] = v;
    start[is] = s;
    let mut out = system.free_response(start, add_into, |gain, y, k| {
        // A rational factor scales each coefficient: the product by
        // the constant expression, without a product of monomials.
        let d = length / Rational::from_integer(k.into());
        match gain {
            Gain::Identity => y.map(|x| x.scale(&d)),
            Gain::CrossAcceleration => {
                let a = crate::model::frames::acceleration_vector();
                y.cross(&a).map(|x| x.scale(&d))
            }
        }
    });
    let mut take = |i: usize| std::mem::replace(&mut out[i], zero());
    (take(iv), take(is))
}

/// a += b, each entry's terms moved in (the running errors of a schedule
/// are long sums: a copy per segment would cost more than the sum).
fn add_into(a: &mut Vector3<Expr>, b: Vector3<Expr>) {
    for (a, b) in a.iter_mut().zip(<[Expr; 3]>::from(b)) {
        *a += b;
    }
}

/// The exact errors of `schedule`, for the model and Δφ treatment given;
/// `angle_error` only says whether Δφ is present (it must be 0 unless every
/// stage turns about y).
pub fn derive_schedule(
    schedule: &Schedule,
    model: Model,
    angle: AngleTreatment,
    angle_error: f64,
) -> Result<ScheduleDerivation, ScheduleDerivationError> {
    // The derivation's memory, before any of it is spent.
    let count = schedule.stages().len();
    if count > crate::model::schedule::MAX_STAGES {
        return Err(ScheduleDerivationError::TooManyStages { count });
    }
    if angle_error != 0.0 && !schedule.about_y_only() {
        let (stage, s) = schedule
            .stages()
            .iter()
            .enumerate()
            .find(|(_, s)| s.axis != Axis::Y && s.angle != 0.0)
            .expect("a stage off y");
        return Err(ScheduleDerivationError::AngleErrorOffAxis {
            angle_error,
            stage,
            axis: s.axis.letter(),
        });
    }
    // Each segment's exact length, turn (its k in π/M) and rate, once; M
    // is the least even denominator of every angle/180°.
    let mut pieces = Vec::new();
    let mut field: u64 = 2;
    for segment in schedule.segments() {
        let length = exact_decimal("platform.stage duration", segment.length)?;
        let turn = match segment.motion {
            // A turn by 0° is a dwell: its rate would be 0, and 1/w undefined.
            Motion::Dwell | Motion::Turn { angle: 0.0, .. } => None,
            Motion::Turn { axis, angle } => {
                let degrees = exact_decimal("platform.stage angle", angle)?;
                let half_turns = &degrees / Rational::from_integer(180.into());
                let too_fine = |field| ScheduleDerivationError::AngleField {
                    stage: segment.stage,
                    angle,
                    field,
                    max: MAX_PI_DENOMINATOR,
                };
                let d = half_turns.denom().to_u64().ok_or_else(|| too_fine(None))?;
                field = num_integer::Integer::lcm(&field, &d);
                if field > u64::from(MAX_PI_DENOMINATOR) {
                    return Err(too_fine(Some(field)));
                }
                let rate =
                    Expr::constant(&degrees / (&length * Rational::from_integer(180.into())))
                        * Expr::var(Var::Pi);
                Some((axis, half_turns, rate))
            }
        };
        pieces.push((segment.stage, length, turn));
    }
    let m = u32::try_from(field).expect("at most MAX_PI_DENOMINATOR");
    let mut pieces_k: Vec<Piece> = Vec::with_capacity(pieces.len());
    for (stage, length, turn) in pieces {
        let turn = match turn {
            None => None,
            Some((axis, half_turns, rate)) => {
                // A turn by k·π/M, only k mod 2M mattering for cos and sin
                // (the rate keeps the whole angle): 1e20° is 280°.
                let k = (half_turns * Rational::from_integer(m.into())).to_integer();
                let period = num_bigint::BigInt::from(2 * m);
                let k = ((k % &period) + &period) % &period;
                let k = k.to_i64().expect("0 <= k < 2M");
                Some((axis, k, rate))
            }
        };
        pieces_k.push((stage, length, turn));
    }
    let pieces = pieces_k;
    let cycle: Rational = pieces.iter().map(|(_, l, _)| l.clone()).sum();
    let identity = Matrix3::from_fn(|i, j| int(i64::from(i == j)));
    let with_angle_error = angle_error != 0.0;

    let mut shapes: Vec<SegmentShape> = Vec::new();
    // The shape's ΔV, ΔS at the end of a segment of a given length and
    // quarter turns, before reorientation: the same turn recurs.
    let mut ends: Vec<ShapeEnd> = Vec::new();
    let mut segments = Vec::new();
    let mut orientation = identity.clone();
    let (mut v, mut s) = (
        Vector3::from_element(Expr::zero()),
        Vector3::from_element(Expr::zero()),
    );
    let mut start = Rational::zero();
    let mut net_rotation = None;
    let mut cycle_end = None;
    let cycles = candidate_order(&pieces, m).ok_or(ScheduleDerivationError::NoReturn {
        cycles: MAX_SUPER_CYCLE,
    })?;
    let dimension = 1 + crate::algebra::cyclotomic::pi_field_basis(m).len();
    if cycles * pieces.len() * dimension > MAX_SUPER_CYCLE_SEGMENTS {
        return Err(ScheduleDerivationError::SuperCycleTooLong {
            cycles,
            segments: cycles * pieces.len(),
            field: m,
            dimension,
        });
    }
    for cycle_index in 0..cycles {
        for (stage, length, turn) in &pieces {
            let (axis, rate, q) = match turn {
                None => (None, None, 0),
                Some((axis, q, rate)) => (Some(*axis), Some(rate.clone()), *q),
            };
            let shape = match shapes.iter().position(|x| x.axis == axis) {
                Some(i) => i,
                None => {
                    shapes.push(SegmentShape::new(model, angle, with_angle_error, axis));
                    shapes.len() - 1
                }
            };
            let end = match ends
                .iter()
                .position(|(k, l, w, _, _)| *k == shape && l == length && *w == rate)
            {
                Some(i) => i,
                None => {
                    let x = &shapes[shape];
                    let at = |s: &Signal| at_end(s, length, rate.as_ref(), (q, m));
                    ends.push((
                        shape,
                        length.clone(),
                        rate.clone(),
                        x.velocity.map(|s| at(&s)),
                        x.position.map(|s| at(&s)),
                    ));
                    ends.len() - 1
                }
            };
            // Only the segment's end values are reoriented here: its
            // signals are derived on demand (ScheduleDerivation::segment_errors),
            // as a fine field's would cost megabytes a segment.
            let (end_v, end_s) = match Reorientation::new(&orientation) {
                Some(r) => (r.exprs(&ends[end].3), r.exprs(&ends[end].4)),
                None => (
                    reoriented_exprs(&orientation, &ends[end].3),
                    reoriented_exprs(&orientation, &ends[end].4),
                ),
            };
            // The start carried over the segment by the error-state
            // system's free response, plus the segment's own errors.
            segments.push(ExactSegment {
                stage: *stage,
                start: start.clone(),
                length: length.clone(),
                rate,
                orientation: orientation.clone(),
                shape,
                velocity_start: v.clone(),
                position_start: s.clone(),
            });
            let (mut next_v, mut next_s) = carry(v, s, length);
            add_into(&mut next_v, end_v);
            add_into(&mut next_s, end_s);
            if let Some((axis, k, _)) = turn {
                let (c, sn) = (
                    Expr::trig(Func::Cos, *k, Angle::PiOver(m)),
                    Expr::trig(Func::Sin, *k, Angle::PiOver(m)),
                );
                orientation = rotation(*axis, c, sn) * &orientation;
            }
            start += length;
            v = next_v;
            s = next_s;
        }
        if cycle_index == 0 {
            net_rotation = Some(orientation.clone());
            cycle_end = Some((v.clone(), s.clone()));
        }
        if orientation == identity {
            return Ok(ScheduleDerivation {
                cycle,
                net_rotation: net_rotation.expect("one cycle done"),
                cycles_to_identity: cycle_index + 1,
                segments,
                shapes,
                cycle_end: cycle_end.expect("one cycle done"),
                super_cycle_end: (v, s),
            });
        }
    }
    // The rounded powers of R_c came back to I, the exact ones did not: a
    // rotation by an angle within 1e-9 of a return, not a return.
    Err(ScheduleDerivationError::NoReturn { cycles })
}
