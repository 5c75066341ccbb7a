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
//! The orientation at a segment's start is exact when every stage angle is
//! a multiple of 90° (the entries of C_s are then 0 and ±1, and cos and sin
//! of a turn's end are exact); other angles are refused with an error, not
//! approximated.
//!
//! A cycle whose net rotation R_c is not I is repeated into a super-cycle
//! of n ≤ 4 cycles (R_c is a rotation of the cube, of order 1, 2, 3 or 4),
//! after which C = I again and the growth law holds:
//! ΔS(N·T) = N·ΔS(T) + T·N(N−1)/2·ΔV(T) for the super-cycle's T.

use nalgebra::{Matrix3, Vector3};
use num_traits::Zero;

use crate::algebra::expr::{Expr, Func, Rational, Trig};
use crate::algebra::symbol::{Axis, Var};
use crate::model::frames::{AngleTreatment, Model};
use crate::model::schedule::{Motion, Schedule};
use crate::model::schedule_shapes::{Reorientation, SegmentShape, rotation};
use crate::model::signal::Signal;

/// A schedule the exact derivation cannot take.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScheduleDerivationError {
    /// A stage angle that is not a multiple of 90°.
    #[error(
        "platform.stage[{stage}].angle = {angle}: the exact forms need stage angles that are multiples of 90 degrees (cos and sin of other angles are not exact numbers in rotmod's algebra)"
    )]
    NotQuarterTurns {
        /// 0-based stage index.
        stage: usize,
        /// The angle, degrees.
        angle: f64,
    },
    /// An angle error with a stage that does not turn about y.
    #[error(
        "platform.angle_error = {angle_error}: the angle error is defined only when every stage turns about y (measured angle = true angle + dphi); stage {stage} turns about {axis}"
    )]
    AngleErrorOffAxis {
        /// The angle error given, rad.
        angle_error: f64,
        /// 0-based stage index.
        stage: usize,
        /// Its axis.
        axis: char,
    },
    /// A number that has no exact decimal form (not finite).
    #[error("{key} = {value}: not a finite number")]
    NotFinite {
        /// Which number.
        key: &'static str,
        /// Its value.
        value: f64,
    },
}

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
    /// C at the segment's start: 0 and ±1.
    pub orientation: Matrix3<Expr>,
    /// Its shape, an index into [`ScheduleDerivation::shapes`]: `velocity`
    /// and `position` are the shape's, reoriented by `orientation`
    /// ([`Reorientation`]).
    pub shape: usize,
    /// ΔV_seg(τ) from the segment's start (the signal's T is τ, w its rate).
    pub velocity: Vector3<Signal>,
    /// ΔS_seg(τ) from the segment's start.
    pub position: Vector3<Signal>,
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

/// The exact rational a decimal number stands for: `30.0` is 30, `0.63`
/// is 63/100 (the shortest decimal that reads back as the same f64).
pub fn exact_decimal(key: &'static str, value: f64) -> Result<Rational, ScheduleDerivationError> {
    let not_finite = ScheduleDerivationError::NotFinite { key, value };
    if !value.is_finite() {
        return Err(not_finite);
    }
    let text = format!("{value}");
    let e: Expr = text.parse().map_err(|_| not_finite.clone())?;
    e.as_constant().ok_or(not_finite)
}

fn int(n: i64) -> Expr {
    Expr::int(n)
}

/// cos and sin of q quarter turns.
fn quarter(q: i64) -> (i64, i64) {
    match q.rem_euclid(4) {
        0 => (1, 0),
        1 => (0, 1),
        2 => (-1, 0),
        _ => (0, -1),
    }
}

/// The value at τ = d of a segment's signal: T^k → d^k, w → the rate,
/// cos(m·w·T) → cos(m·q·90°) exactly.
fn at_end(s: &Signal, length: &Rational, rate: Option<&Expr>, quarter_turns: i64) -> Expr {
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
            None => 1,
            Some(Trig { func, multiple }) => {
                // Only the quarter turns mod 4 matter, so no product overflows.
                let m = i64::try_from(multiple % 4).expect("a residue mod 4");
                let (cos, sin) = quarter(m * quarter_turns.rem_euclid(4));
                match func {
                    Func::Cos => cos,
                    Func::Sin => sin,
                }
            }
        };
        out += c * power * int(value);
    }
    out
}

/// A shape's ΔV and ΔS at the end of a segment of the given length and
/// quarter turns: (shape, length, quarter turns, ΔV, ΔS).
type ShapeEnd = (usize, Rational, i64, Vector3<Expr>, Vector3<Expr>);

/// The exact errors of `schedule`, for the model and Δφ treatment given;
/// `angle_error` only says whether Δφ is present (it must be 0 unless every
/// stage turns about y).
pub fn derive_schedule(
    schedule: &Schedule,
    model: Model,
    angle: AngleTreatment,
    angle_error: f64,
) -> Result<ScheduleDerivation, ScheduleDerivationError> {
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
    // Each segment's exact length, turn and quarter turns, once.
    let mut pieces = Vec::new();
    for segment in schedule.segments() {
        let length = exact_decimal("platform.stage duration", segment.length)?;
        let turn = match segment.motion {
            // A turn by 0° is a dwell: its rate would be 0, and 1/w undefined.
            Motion::Dwell | Motion::Turn { angle: 0.0, .. } => None,
            Motion::Turn { axis, angle } => {
                let degrees = exact_decimal("platform.stage angle", angle)?;
                let quarters = &degrees / Rational::from_integer(90.into());
                if !quarters.is_integer() {
                    return Err(ScheduleDerivationError::NotQuarterTurns {
                        stage: segment.stage,
                        angle,
                    });
                }
                let q = i64::try_from(quarters.to_integer()).map_err(|_| {
                    ScheduleDerivationError::NotQuarterTurns {
                        stage: segment.stage,
                        angle,
                    }
                })?;
                let rate =
                    Expr::constant(&degrees / (&length * Rational::from_integer(180.into())))
                        * Expr::var(Var::Pi);
                Some((axis, q, rate))
            }
        };
        pieces.push((segment.stage, length, turn));
    }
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
    for cycle_index in 0..4 {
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
                .position(|(k, l, n, _, _)| *k == shape && l == length && *n == q)
            {
                Some(i) => i,
                None => {
                    let x = &shapes[shape];
                    let at = |s: &Signal| at_end(s, length, rate.as_ref(), q);
                    ends.push((
                        shape,
                        length.clone(),
                        q,
                        x.velocity.map(|s| at(&s)),
                        x.position.map(|s| at(&s)),
                    ));
                    ends.len() - 1
                }
            };
            let r = Reorientation::new(&orientation)
                .expect("quarter turns from I keep C a signed permutation");
            let velocity = r.signals(&shapes[shape].velocity);
            let position = r.signals(&shapes[shape].position);
            let end_v = r.exprs(&ends[end].3);
            let end_s = r.exprs(&ends[end].4);
            let d = Expr::constant(length.clone());
            let next_v = &v + &end_v;
            let next_s = &s + v.map(|x| x * &d) + &end_s;
            segments.push(ExactSegment {
                stage: *stage,
                start: start.clone(),
                length: length.clone(),
                rate,
                orientation: orientation.clone(),
                shape,
                velocity,
                position,
                velocity_start: v.clone(),
                position_start: s.clone(),
            });
            if let Some((axis, q, _)) = turn {
                let (c, sn) = quarter(*q);
                orientation = rotation(*axis, int(c), int(sn)) * &orientation;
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
    unreachable!("a rotation of the cube has order at most 4")
}
