//! The errors of a schedule's segments by shape: a segment is a dwell or a
//! turn about x, y or z, starting from an orientation C_s that is a signed
//! permutation (every stage angle a multiple of 90°). Its error is that of
//! the same shape started from C = I, reoriented:
//!
//! ΔA_P(τ; C_s) = C_sᵀ · E(τ; A′),  A′ = C_s·A_P,
//!
//! with E(τ; A′) = X·ΔA_B(R(τ)·A′) (+ X·R(τ)·A′ − A′ in the complete model)
//! and X = (R_y(Δφ)·R(τ))ᵀ (first order in Δφ when asked). This holds for
//! any C_s, since C̃ = C_sᵀ·X and A_P = C_sᵀ·A′; and since each entry of
//! C_sᵀ·X is ± one entry of X, taking X to first order commutes with it.
//! So a cycle of many segments needs the symbolic products of at most four
//! shapes; each segment is then a renaming of A and a signed permutation of
//! the components, exact and with no arithmetic on coefficients but signs.

use nalgebra::{Matrix3, Vector3};
use num_traits::{One, Zero};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Axis;
use crate::algebra::trig::Func;
use crate::model::frames::{AngleTreatment, Model, resolved_acceleration_error};
use crate::model::propagation::{ErrorState, ErrorStateSystem, integrate_signals};
use crate::model::signal::Signal;
use crate::model::sources::Source;
use crate::model::symbols::{acceleration, angle_error_argument};

/// R_axis(θ) from cos θ and sin θ, right-handed.
pub(crate) fn rotation<T: Clone + Zero + One + std::ops::Neg<Output = T>>(
    axis: Axis,
    c: T,
    s: T,
) -> Matrix3<T> {
    let (o, l) = (T::zero(), T::one());
    match axis {
        Axis::X => Matrix3::new(
            l,
            o.clone(),
            o.clone(),
            o.clone(),
            c.clone(),
            -s.clone(),
            o,
            s,
            c,
        ),
        Axis::Y => Matrix3::new(
            c.clone(),
            o.clone(),
            s.clone(),
            o.clone(),
            l,
            o.clone(),
            -s,
            o,
            c,
        ),
        Axis::Z => Matrix3::new(
            c.clone(),
            -s.clone(),
            o.clone(),
            s,
            c,
            o.clone(),
            o.clone(),
            o,
            l,
        ),
    }
}

/// The errors of one segment shape started from C = I, in its local time τ
/// (the signal's T is τ, its w the segment's rate).
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentShape {
    /// The turn's axis; `None` for a dwell (or a turn by 0°).
    pub axis: Option<Axis>,
    /// ΔA_P(τ), the integrand.
    pub acceleration: Vector3<Signal>,
    /// ΔV_seg(τ) = ∫₀^τ ΔA_P.
    pub velocity: Vector3<Signal>,
    /// ΔS_seg(τ) = ∫₀^τ ΔV_seg.
    pub position: Vector3<Signal>,
}

impl SegmentShape {
    /// Derives the shape: the products of (17) for C(τ) = R_axis(wτ).
    pub fn new(
        model: Model,
        angle: AngleTreatment,
        with_angle_error: bool,
        axis: Option<Axis>,
    ) -> SegmentShape {
        let turn = turn(axis);
        let back = resolution(&turn, angle, with_angle_error);
        let acceleration = resolved_acceleration_error(&turn, &back, &Source::ALL, model);
        let system = ErrorStateSystem::ACCELEROMETERS;
        let states = integrate_signals(&system, &acceleration, Signal::integral)
            .expect("the accelerometer system is nilpotent");
        SegmentShape {
            axis,
            acceleration,
            velocity: states[system.index(ErrorState::Velocity)].clone(),
            position: states[system.index(ErrorState::Position)].clone(),
        }
    }
}

/// C(τ) = R_axis(wτ) of a turn, I of a dwell.
fn turn(axis: Option<Axis>) -> Matrix3<Signal> {
    match axis {
        None => Matrix3::identity(),
        Some(a) => rotation(a, Signal::cos(1), Signal::sin(1)),
    }
}

/// C̃ for the orientation `c`: (R_y(Δφ)·C)ᵀ with the angle error about y
/// (exact, or to first order in Δφ), Cᵀ without.
fn resolution(
    c: &Matrix3<Signal>,
    angle: AngleTreatment,
    with_angle_error: bool,
) -> Matrix3<Signal> {
    let measured = if with_angle_error {
        let (cd, sd) = (
            Expr::trig(Func::Cos, 1, angle_error_argument()),
            Expr::trig(Func::Sin, 1, angle_error_argument()),
        );
        rotation(Axis::Y, cd, sd).map(Signal::constant) * c
    } else {
        c.clone()
    };
    let back = measured.transpose();
    if angle == AngleTreatment::FirstOrder {
        back.map(|s| s.map_coefficients(Expr::first_order_in_angle_error))
    } else {
        back
    }
}

/// A start orientation C_s that is a signed permutation, as the map it
/// induces: row j of C_s has its one non-zero entry `sign[j]` in column
/// `index[j]`, so `A′_j = sign[j]·A_index[j]` and `(C_sᵀ·u)_index[j] = sign[j]·u_j`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reorientation {
    /// ±1 per row of C_s.
    pub sign: [i64; 3],
    /// The column of each row's non-zero entry.
    pub index: [usize; 3],
}

impl Reorientation {
    /// The map of `c`, `None` unless `c` is a signed permutation (entries 0
    /// and ±1, one non-zero per row and column).
    pub fn new(c: &Matrix3<Expr>) -> Option<Reorientation> {
        let (mut sign, mut index) = ([0i64; 3], [0usize; 3]);
        let mut used = [false; 3];
        for j in 0..3 {
            let mut found = None;
            for l in 0..3 {
                let e = &c[(j, l)];
                if e.is_empty() {
                    continue;
                }
                let s = if *e == Expr::int(1) {
                    1
                } else if *e == Expr::int(-1) {
                    -1
                } else {
                    return None;
                };
                if found.is_some() {
                    return None;
                }
                found = Some((s, l));
            }
            let (s, l) = found?;
            if used[l] {
                return None;
            }
            used[l] = true;
            (sign[j], index[j]) = (s, l);
        }
        Some(Reorientation { sign, index })
    }

    /// `e` with A_j replaced by `A′_j = sign[j]·A_index[j]`, all at once.
    pub fn rename(&self, e: &Expr) -> Expr {
        self.rename_signed(e, false)
    }

    /// `rename`, negated when `negate`.
    fn rename_signed(&self, e: &Expr, negate: bool) -> Expr {
        if !negate && self.is_identity() {
            return e.clone();
        }
        let accel = |i: usize| acceleration(Axis::ALL[i]);
        e.map_terms(|m, c| {
            let powers = [0, 1, 2].map(|j| m.power(&accel(j)));
            let mut renamed = m.clone();
            for j in 0..3 {
                renamed = renamed.with_power(accel(j), 0);
            }
            let mut negative = negate;
            for (j, &p) in powers.iter().enumerate() {
                if p != 0 {
                    renamed = renamed.with_power(accel(self.index[j]), p);
                    negative ^= self.sign[j] < 0 && p % 2 != 0;
                }
            }
            let c = if negative { -c.clone() } else { c.clone() };
            Expr::term(c, renamed)
        })
    }

    /// Whether C_s = I: A′ = A and C_sᵀ·v = v.
    fn is_identity(&self) -> bool {
        self.sign == [1; 3] && self.index == [0, 1, 2]
    }

    /// C_sᵀ·v of a vector of signals whose A stands for A′.
    pub fn signals(&self, v: &Vector3<Signal>) -> Vector3<Signal> {
        if self.is_identity() {
            return v.clone();
        }
        let mut out = Vector3::from_element(Signal::default());
        for j in 0..3 {
            out[self.index[j]] = v[j].map_coefficients(|c| self.rename_signed(c, self.sign[j] < 0));
        }
        out
    }

    /// C_sᵀ·v of a vector of expressions whose A stands for A′.
    pub fn exprs(&self, v: &Vector3<Expr>) -> Vector3<Expr> {
        let mut out = Vector3::from_element(Expr::zero());
        for j in 0..3 {
            out[self.index[j]] = self.rename_signed(&v[j], self.sign[j] < 0);
        }
        out
    }
}

/// `e` with A_j replaced by `A′_j = Σ_l c_jl·A_l`, all at once: the start
/// orientation of a segment that is not a signed permutation.
fn rename_general(c: &Matrix3<Expr>, e: &Expr) -> Expr {
    let accel = |i: usize| acceleration(Axis::ALL[i]);
    let primed: [Expr; 3] = std::array::from_fn(|j| {
        (0..3).fold(Expr::zero(), |sum, l| {
            sum + &c[(j, l)] * Expr::var(accel(l))
        })
    });
    e.map_terms(|m, k| {
        let mut rest = m.clone();
        let mut out = Expr::one();
        for (j, a) in primed.iter().enumerate() {
            let p = m.power(&accel(j));
            if p != 0 {
                rest = rest.with_power(accel(j), 0);
                let p = u32::try_from(p).expect("A enters (17) with a positive power");
                out *= a.pow(p);
            }
        }
        out * Expr::term(k.clone(), rest)
    })
}

/// C_sᵀ·v of a vector of signals whose A stands for A′ = C_s·A_P, for any
/// start orientation C_s (exact entries).
pub fn reoriented_signals(c: &Matrix3<Expr>, v: &Vector3<Signal>) -> Vector3<Signal> {
    let renamed = v.map(|s| s.map_coefficients(|e| rename_general(c, e)));
    Vector3::from_fn(|i, _| {
        (0..3).fold(Signal::default(), |sum, j| {
            if c[(j, i)].is_empty() {
                sum
            } else {
                &sum + &renamed[j].map_coefficients(|e| e * &c[(j, i)])
            }
        })
    })
}

/// C_sᵀ·v of a vector of expressions whose A stands for A′ = C_s·A_P.
pub fn reoriented_exprs(c: &Matrix3<Expr>, v: &Vector3<Expr>) -> Vector3<Expr> {
    let renamed = v.map(|e| rename_general(c, &e));
    Vector3::from_fn(|i, _| (0..3).fold(Expr::zero(), |sum, j| sum + &c[(j, i)] * &renamed[j]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The products of (17) for C(τ) = turn(τ)·C_s, taken directly: what
    /// the derivation did per segment before shapes.
    fn direct(
        model: Model,
        angle: AngleTreatment,
        with_angle_error: bool,
        axis: Option<Axis>,
        start: &Matrix3<Expr>,
    ) -> Vector3<Signal> {
        let c = turn(axis) * start.map(Signal::constant);
        let back = resolution(&c, angle, with_angle_error);
        resolved_acceleration_error(&c, &back, &Source::ALL, model)
    }

    /// The 24 rotations of the cube, as products of quarter turns from I.
    fn cube_rotations() -> Vec<Matrix3<Expr>> {
        let int = Expr::int;
        let mut all = vec![Matrix3::from_fn(|i, j| int(i64::from(i == j)))];
        let mut k = 0;
        while k < all.len() {
            for axis in Axis::ALL {
                let next = rotation(axis, int(0), int(1)) * &all[k];
                if !all.contains(&next) {
                    all.push(next);
                }
            }
            k += 1;
        }
        all
    }

    #[test]
    fn a_reoriented_shape_is_the_direct_product_for_every_start() {
        // Structural equality of canonical exact forms: no tolerance.
        let starts = cube_rotations();
        assert_eq!(starts.len(), 24);
        for model in [Model::Paper, Model::Complete] {
            for angle in [AngleTreatment::Exact, AngleTreatment::FirstOrder] {
                for dphi in [false, true] {
                    for axis in [None, Some(Axis::X), Some(Axis::Y), Some(Axis::Z)] {
                        let shape = SegmentShape::new(model, angle, dphi, axis);
                        for start in &starts {
                            let r = Reorientation::new(start).expect("a signed permutation");
                            assert_eq!(
                                r.signals(&shape.acceleration),
                                direct(model, angle, dphi, axis, start),
                                "{model:?} {angle:?} dphi {dphi} {axis:?} from {start:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn only_a_signed_permutation_is_a_reorientation() {
        let int = Expr::int;
        let m = |e: [i64; 9]| Matrix3::from_row_slice(&e.map(int));
        assert!(Reorientation::new(&m([0, 0, 1, 1, 0, 0, 0, -1, 0])).is_some());
        // Two entries in a row, a repeated column, a 2, a zero row.
        assert!(Reorientation::new(&m([1, 1, 0, 0, 1, 0, 0, 0, 1])).is_none());
        assert!(Reorientation::new(&m([1, 0, 0, 1, 0, 0, 0, 0, 1])).is_none());
        assert!(Reorientation::new(&m([2, 0, 0, 0, 1, 0, 0, 0, 1])).is_none());
        assert!(Reorientation::new(&m([0, 0, 0, 0, 1, 0, 0, 0, 1])).is_none());
    }
}
