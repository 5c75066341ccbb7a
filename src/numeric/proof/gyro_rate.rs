//! The gyro errors and the block's rate, for the numeric proof (issue 18):
//! plain numbers, no `Expr` or `Signal`.
//!
//! C(t) maps instrument-frame (P) coordinates to block (O) coordinates.
//! The block's rate relative to P, in block coordinates, is *defined* by
//! dC/dt = −[ω_rel ×]·C, so ω_rel = −vee(dC/dt·Cᵀ). [`RateSegment`] gets
//! dC/dt analytically from its own C (no sign assumed: the derivative of
//! the rotation's entries, which are affine in cos θ and sin θ) and takes
//! ω_rel from that formula; a test holds both against finite differences
//! of C. The gyros then measure ω_rel + Δω_O with
//! Δω_O = (G1 + G2)·ω_rel + G0 ([`GyroErrors::rate_error`]), G1 the
//! diagonal scale error, G2 the non-orthogonality (row = output axis, zero
//! diagonal, laid out as the accelerometers' α_ij), G0 the bias in rad/s.
//!
//! ```
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::numeric::proof::gyro_rate::RateSegment;
//! // A turn about y at 0.5 rad/s from C = I: ω_rel = (0, −0.5, 0).
//! let turn = RateSegment::<f64>::turn(0.0, 4.0, Axis::Y, 2.0, nalgebra::Matrix3::identity());
//! let w = turn.relative_rate(1.3);
//! assert!((w - nalgebra::Vector3::new(0.0, -0.5, 0.0)).norm() < 1e-15);
//! ```

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};

use crate::algebra::symbol::{Axis, Var};
use crate::model::scenario::Scenario;
use crate::model::sources::{FAMILIES, Layout, SensedQuantity, Source, SourceFamily};
use crate::numeric::proof::orientation::rotation_about;
use crate::numeric::proof::sources::layout_term;
use crate::numeric::real::scalar::Number;

/// Where the gyros sit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GyroMount {
    /// On the turning block with the accelerometers (a rotary strapdown
    /// INS): dψ/dt = C(t)ᵀ·Δω_O(t).
    Block,
    /// Fixed in P (the paper's stabilised platform): dψ/dt = G0.
    Platform,
}

/// The gyro errors, plain numbers (`f64` or double-double): one matrix per
/// family that corrupts the angular rate, keyed by its tag and read
/// through its declaration ([`FAMILIES`]), as [`Parameters`] holds the
/// accelerometers'. A new gyro family needs no edit here: its layout
/// ([`layout_term`]) makes its term of Δω_O.
///
/// [`Parameters`]: crate::numeric::proof::parameters::Parameters
#[derive(Clone, Debug, PartialEq)]
pub struct GyroErrors<R> {
    /// Each gyro family's values at (row, column), keyed by its tag, in
    /// its symbols' units (a bias in rad/s; a scale factor or a
    /// non-orthogonality dimensionless): a bias or scale factor on the
    /// diagonal, a non-orthogonality off it (the family's layout ignores
    /// the rest). A family absent is zero.
    pub errors: BTreeMap<Source, [[R; 3]; 3]>,
}

impl<R: Number> GyroErrors<R> {
    /// No gyro error.
    pub fn zero() -> GyroErrors<R> {
        GyroErrors {
            errors: BTreeMap::new(),
        }
    }

    /// A scenario's gyro errors (zero without a `[gyroscopes]` table): the
    /// one copy of a scenario's gyro families into these numbers.
    pub fn of_scenario(scenario: &Scenario) -> GyroErrors<R> {
        let mut g = GyroErrors::zero();
        for family in gyro_families() {
            let m = scenario.error(family.source);
            let matrix = std::array::from_fn(|i| std::array::from_fn(|j| R::from_f64(m[(i, j)])));
            g.set_matrix(family.source, matrix);
        }
        g
    }

    /// The values of `source` at (row, column), zero if it is not set.
    pub fn matrix(&self, source: Source) -> [[R; 3]; 3] {
        (self.errors.get(&source).copied()).unwrap_or([[R::zero(); 3]; 3])
    }

    /// The value of a gyro symbol (`G0x`, `gamma_xy`); `None` for any
    /// other variable.
    pub fn value(&self, v: &Var) -> Option<R> {
        let source =
            Source::of(v).filter(|s| s.family().corrupts == SensedQuantity::AngularRate)?;
        let (i, j) = v.symbol()?.pair();
        Some(self.matrix(source)[i.index()][j.index()])
    }

    /// Sets the value of `source` at (row `i`, column `j`).
    ///
    /// **Panics** if `source` does not corrupt the angular rate (the
    /// accelerometers' values are [`Parameters`]': here they would be read
    /// by nothing), or if `i` or `j` is not an axis (0 to 2).
    ///
    /// [`Parameters`]: crate::numeric::proof::parameters::Parameters
    pub fn set(&mut self, source: Source, i: usize, j: usize, value: R) {
        assert_gyro(source);
        let z = R::zero();
        self.errors.entry(source).or_insert([[z; 3]; 3])[i][j] = value;
    }

    /// Sets the value of `source` on axis `i` (a bias or scale factor).
    pub fn set_axis(&mut self, source: Source, i: usize, value: R) {
        self.set(source, i, i, value);
    }

    /// Sets the values of `source` on the diagonal, per axis.
    pub fn set_axes(&mut self, source: Source, values: [R; 3]) {
        for (i, v) in values.into_iter().enumerate() {
            self.set_axis(source, i, v);
        }
    }

    /// Sets every value of `source`, at (row, column).
    ///
    /// **Panics** if `source` does not corrupt the angular rate, as
    /// [`GyroErrors::set`].
    pub fn set_matrix(&mut self, source: Source, values: [[R; 3]; 3]) {
        assert_gyro(source);
        self.errors.insert(source, values);
    }

    /// The part of Δω_O proportional to the rate, as a matrix: the sum of
    /// the gyro families' terms of the diagonal and off-diagonal layouts
    /// (G1 + G2: the scale error on the diagonal, γ_ij off it).
    pub fn rate_matrix(&self) -> Matrix3<R> {
        let basis = |j: usize| Vector3::from_fn(|i, _| if i == j { R::one() } else { R::zero() });
        let mut m = Matrix3::zeros();
        for family in gyro_families().filter(|f| f.layout != Layout::Added) {
            let values = self.matrix(family.source);
            for j in 0..3 {
                let column = layout_term(family.layout, &values, &basis(j));
                m.set_column(j, &(m.column(j) + column));
            }
        }
        m
    }

    /// The part of Δω_O that sees no rate: the sum of the added layouts'
    /// terms (G0, rad/s).
    pub fn bias(&self) -> Vector3<R> {
        let mut sum = Vector3::zeros();
        for family in gyro_families().filter(|f| f.layout == Layout::Added) {
            sum += layout_term(
                family.layout,
                &self.matrix(family.source),
                &Vector3::zeros(),
            );
        }
        sum
    }

    /// Δω_O = (G1 + G2)·ω_rel + G0, block coordinates, rad/s: the sum of
    /// every gyro family's term, by its layout.
    pub fn rate_error(&self, relative_rate: &Vector3<R>) -> Vector3<R> {
        let mut sum = Vector3::zeros();
        for family in gyro_families() {
            sum += layout_term(family.layout, &self.matrix(family.source), relative_rate);
        }
        sum
    }

    /// Every error multiplied by `factor` (the nonlinear test's scaling).
    pub fn scaled(&self, factor: R) -> GyroErrors<R> {
        let errors = (self.errors.iter())
            .map(|(&source, m)| (source, m.map(|row| row.map(|x| x * factor))))
            .collect();
        GyroErrors { errors }
    }
}

/// The families that corrupt the angular rate, in [`FAMILIES`]' order.
fn gyro_families() -> impl Iterator<Item = &'static SourceFamily> {
    FAMILIES
        .iter()
        .filter(|f| f.corrupts == SensedQuantity::AngularRate)
}

/// Refuses a family whose values [`GyroErrors`] would hold for nothing.
fn assert_gyro(source: Source) {
    assert!(
        source.family().corrupts == SensedQuantity::AngularRate,
        "{source:?} does not corrupt the angular rate: its values are the proof's Parameters"
    );
}

/// A piece of time on which the block is still or turns at one rate about
/// one of its own axes: C(τ) = R_axis(θ(τ))·C_s, θ = radians·τ/length.
#[derive(Clone, Debug, PartialEq)]
pub struct RateSegment<R> {
    /// Start, s from the cycle's start.
    pub start: R,
    /// Length, s, > 0.
    pub length: R,
    /// The axis turned about; `None` on a dwell.
    pub axis: Option<Axis>,
    /// The angle turned over the whole segment, rad (0 on a dwell).
    pub radians: R,
    /// C_s, C at the segment's start.
    pub initial: Matrix3<R>,
}

/// vee of a skew matrix: [v×] = [[0,−v₃,v₂],[v₃,0,−v₁],[−v₂,v₁,0]] ↦ v,
/// from the antisymmetric part (so a rounding-level symmetric part is
/// ignored).
pub fn vee<R: Number>(m: &Matrix3<R>) -> Vector3<R> {
    let half = R::from_f64(0.5);
    Vector3::new(
        (m[(2, 1)] - m[(1, 2)]) * half,
        (m[(0, 2)] - m[(2, 0)]) * half,
        (m[(1, 0)] - m[(0, 1)]) * half,
    )
}

impl<R: Number> RateSegment<R> {
    /// A dwell at C_s.
    pub fn dwell(start: f64, length: f64, initial: Matrix3<R>) -> RateSegment<R> {
        RateSegment {
            start: R::from_f64(start),
            length: R::from_f64(length),
            axis: None,
            radians: R::zero(),
            initial,
        }
    }

    /// A turn by `radians` about `axis` over `length` s, from C_s.
    pub fn turn(
        start: f64,
        length: f64,
        axis: Axis,
        radians: f64,
        initial: Matrix3<R>,
    ) -> RateSegment<R> {
        RateSegment {
            start: R::from_f64(start),
            length: R::from_f64(length),
            axis: Some(axis),
            radians: R::from_f64(radians),
            initial,
        }
    }

    /// dθ/dτ, rad/s (0 on a dwell).
    pub fn angular_rate(&self) -> R {
        self.radians / self.length
    }

    /// θ at local time `local`, rad.
    pub fn angle_at(&self, local: R) -> R {
        self.radians * (local / self.length)
    }

    /// C at local time `local` (s), in this segment's cycle.
    pub fn orientation(&self, local: R) -> Matrix3<R> {
        match self.axis {
            None => self.initial,
            Some(axis) => {
                let (c, s) = self.angle_at(local).cos_sin();
                rotation_about(axis, c, s) * self.initial
            }
        }
    }

    /// dC/dτ at `local`: θ̇·(dR/dθ)·C_s. R's entries are affine in (cos θ,
    /// sin θ), R = R(c, s), so dR/dθ = R(−s, c) − R(0, 0): the derivative
    /// read off the rotation's own formula, not a sign assumed.
    pub fn orientation_rate(&self, local: R) -> Matrix3<R> {
        match self.axis {
            None => Matrix3::zeros(),
            Some(axis) => {
                let (c, s) = self.angle_at(local).cos_sin();
                let z = R::zero();
                let derivative = rotation_about(axis, -s, c) - rotation_about(axis, z, z);
                derivative * self.initial * self.angular_rate()
            }
        }
    }

    /// ω_rel = −vee(dC/dt·Cᵀ) at `local`, block coordinates, rad/s.
    pub fn relative_rate(&self, local: R) -> Vector3<R> {
        -vee(&(self.orientation_rate(local) * self.orientation(local).transpose()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn turns() -> Vec<RateSegment<f64>> {
        let start = crate::numeric::proof::orientation::rotation_x(0.6, 0.8);
        [Axis::X, Axis::Y, Axis::Z]
            .into_iter()
            .flat_map(|axis| {
                [1.3, -2.1].map(|radians| RateSegment::turn(0.0, 3.0, axis, radians, start))
            })
            .collect()
    }

    #[test]
    fn the_rate_is_the_finite_difference_of_c() {
        // Central difference, h = 1e-5 s: truncation |C'''|h²/6 ~ 1e-11
        // (rates below 1 rad/s) plus rounding 1e-16/h ~ 1e-11, so 1e-9.
        let h = 1e-5;
        for seg in turns() {
            for local in [0.0, 0.7, 2.9] {
                let difference =
                    (seg.orientation(local + h) - seg.orientation(local - h)) / (2.0 * h);
                assert!((difference - seg.orientation_rate(local)).norm() < 1e-9);
                let from_difference = -vee(&(difference * seg.orientation(local).transpose()));
                assert!((from_difference - seg.relative_rate(local)).norm() < 1e-9);
                // dC/dt·Cᵀ is skew (C orthogonal): its symmetric part is
                // rounding, 1e-15 for entries of size 1.
                let product = seg.orientation_rate(local) * seg.orientation(local).transpose();
                assert!((product + product.transpose()).norm() < 1e-15);
            }
        }
    }

    #[test]
    fn a_turn_about_an_axis_has_rate_minus_theta_dot_along_it() {
        // The issue's statement: ω_rel = −θ̇·e_a for a turn about a, 0 on a
        // dwell; the derivation above did not assume it. 1e-15: roundings.
        for seg in turns() {
            let mut expected = Vector3::zeros();
            expected[seg.axis.unwrap().index()] = -seg.angular_rate();
            assert!((seg.relative_rate(1.1) - expected).norm() < 1e-15);
        }
        let still = RateSegment::<f64>::dwell(0.0, 5.0, Matrix3::identity());
        assert_eq!(still.relative_rate(2.0), Vector3::zeros());
    }

    /// Every symbol of every gyro family, set in a scenario to a value of
    /// its own, reads back where the scenario holds it, through
    /// [`GyroErrors::of_scenario`] and [`GyroErrors::value`], and enters
    /// Δω_O by its layout: a family that drops, or lands at the wrong
    /// place, fails here.
    #[test]
    fn every_gyro_symbol_reads_back_and_enters_the_rate_error() {
        let mut scenario = Scenario::paper_experiment();
        let mut expected = Vec::new();
        for family in gyro_families() {
            let mut m = Matrix3::zeros();
            for v in family.symbols() {
                let (i, j) = v.symbol().expect("a symbol").pair();
                let x = expected.len() as f64 + 1.0;
                m[(i.index(), j.index())] = x;
                expected.push((v, x));
            }
            scenario.errors.insert(family.source, m);
        }
        let g = GyroErrors::<f64>::of_scenario(&scenario);
        for (v, x) in &expected {
            assert_eq!(g.value(v), Some(*x), "{v}");
        }
        assert_eq!(g.value(&Source::Bias.at(Axis::X)), None);
        // Δω_O = (G1 + G2)·ω + G0, by hand from the scenario's matrices.
        let w = Vector3::new(0.5, -2.0, 3.0);
        let (g0, g1) = (
            scenario.error(Source::GyroBias),
            scenario.error(Source::GyroScale),
        );
        let mut gamma = scenario.error(Source::GyroNonOrthogonality);
        gamma.fill_diagonal(0.0);
        let by_hand = (Matrix3::from_diagonal(&g1.diagonal()) + gamma) * w + g0.diagonal();
        assert_eq!(g.rate_error(&w), by_hand);
    }

    #[test]
    fn the_rate_error_reads_row_as_output_axis() {
        // Δω_x gets γ_xy·ω_y: row x, column y, as the accelerometers' α_xy.
        let mut g = GyroErrors::<f64>::zero();
        g.set(Source::GyroNonOrthogonality, 0, 1, 2.0);
        g.set(Source::GyroNonOrthogonality, 1, 1, 7.0); // the diagonal is ignored
        g.set_axis(Source::GyroScale, 1, 3.0);
        g.set_axes(Source::GyroBias, [0.0, 0.0, 5.0]);
        let error = g.rate_error(&Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(error, Vector3::new(2.0, 3.0, 5.0));
        // The matrix and the bias are the same terms, split by layout.
        let w = Vector3::new(0.3, 1.0, -2.0);
        assert_eq!(g.rate_matrix() * w + g.bias(), g.rate_error(&w));
        assert_eq!(g.bias(), Vector3::new(0.0, 0.0, 5.0));
    }
}
