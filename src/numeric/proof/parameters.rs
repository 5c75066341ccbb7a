//! The model's numbers for the numeric proof: the errors of (4), the
//! angle error, the rate and the acceleration, as plain numbers in the
//! working type (`f64` or
//! [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble)).
//!
//! The errors are one matrix per family, keyed by its tag and read through
//! its declaration ([`FAMILIES`]): a new family of the specific force needs
//! no edit here.
//!
//! ```
//! use rotmod::algebra::symbol::{Axis, Var};
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! let mut p = Parameters::<f64>::zero(0.63);
//! p.set_axis(Source::Bias, 2, 0.01);
//! assert_eq!(p.value(&Source::Bias.at(Axis::Z)), Some(0.01));
//! assert_eq!(p.value(&Var::Time), None); // T is the caller's
//! ```

use std::collections::BTreeMap;

use crate::algebra::symbol::Var;
use crate::model::scenario::Scenario;
use crate::model::sources::{FAMILIES, SensedQuantity, Source};
use crate::model::symbols::{ANGLE_ERROR, MEASURED_ACCELERATION, is_kind};
use crate::numeric::real::scalar::Number;

/// The model's numbers: errors (4), angle error, rate, acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters<R> {
    /// Each error family's values at (row, column), keyed by its tag, in
    /// its symbols' units: a bias or scale factor on the diagonal, a
    /// non-orthogonality off it (the family's layout ignores the rest). A
    /// family absent is zero.
    pub errors: BTreeMap<Source, [[R; 3]; 3]>,
    /// Δφ, rad.
    pub angle_error: R,
    /// ω, rad/s.
    pub rate: R,
    /// A_P, the measured acceleration in the instrument frame, m/s².
    pub acceleration: [R; 3],
}

impl<R: Number> Parameters<R> {
    /// All errors zero, at the given rate.
    pub fn zero(rate: f64) -> Parameters<R> {
        let z = R::zero();
        Parameters {
            errors: BTreeMap::new(),
            angle_error: z,
            rate: R::from_f64(rate),
            acceleration: [z; 3],
        }
    }

    /// A scenario's numbers: the errors of its families that corrupt the
    /// specific force, its angle error, acceleration and rate (0 for a
    /// schedule, whose orientation is the caller's). The one copy of a
    /// scenario's families into these numbers, which the simulation and
    /// the schedule quadrature both read.
    pub fn of_scenario(scenario: &Scenario) -> Parameters<R> {
        let mut p = Parameters::zero(scenario.rate().unwrap_or(0.0));
        let number = |x: f64| R::from_f64(x);
        for family in FAMILIES
            .iter()
            .filter(|f| f.corrupts == SensedQuantity::SpecificForce)
        {
            let m = scenario.error(family.source);
            let matrix = std::array::from_fn(|i| std::array::from_fn(|j| number(m[(i, j)])));
            p.set_matrix(family.source, matrix);
        }
        p.angle_error = number(scenario.angle_error);
        p.acceleration = scenario.acceleration.map(number).into();
        p
    }

    /// The values of `source` at (row, column), zero if it is not set.
    pub fn matrix(&self, source: Source) -> [[R; 3]; 3] {
        (self.errors.get(&source).copied()).unwrap_or([[R::zero(); 3]; 3])
    }

    /// The values of `source` on the diagonal: per axis, for a bias or a
    /// scale factor.
    pub fn axes(&self, source: Source) -> [R; 3] {
        let m = self.matrix(source);
        std::array::from_fn(|i| m[i][i])
    }

    /// Sets the value of `source` at (row `i`, column `j`).
    ///
    /// **Panics** if `source` does not corrupt the specific force (the
    /// gyros' values are the proof's `GyroErrors`: here they would be read
    /// by nothing), or if `i` or `j` is not an axis (0 to 2).
    pub fn set(&mut self, source: Source, i: usize, j: usize, value: R) {
        let z = R::zero();
        assert_writable(source);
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
    /// **Panics** if `source` does not corrupt the specific force, as
    /// [`Parameters::set`].
    pub fn set_matrix(&mut self, source: Source, values: [[R; 3]; 3]) {
        assert_writable(source);
        self.errors.insert(source, values);
    }

    /// The value of a model variable, for the closed forms (T excluded).
    pub fn value(&self, v: &Var) -> Option<R> {
        Some(match v {
            Var::Symbol(s) => {
                let (i, j) = s.pair();
                match Source::of(v) {
                    Some(source) if source.family().corrupts == SensedQuantity::SpecificForce => {
                        self.matrix(source)[i.index()][j.index()]
                    }
                    // The gyros' values are the proof's `GyroErrors`, not these.
                    Some(_) => return None,
                    None if is_kind(v, &ANGLE_ERROR) => self.angle_error,
                    None if is_kind(v, &MEASURED_ACCELERATION) => self.acceleration[i.index()],
                    // The noise parameters are the noise forms'.
                    None => return None,
                }
            }
            Var::Rate => self.rate,
            Var::Pi => R::tau() * R::from_f64(0.5),
            // The proof's loop takes ω_s from its own navigation settings.
            Var::Time | Var::SchulerRate | Var::Unknown(_) => return None,
        })
    }
}

/// Refuses a family whose values [`Parameters`] would hold for nothing.
fn assert_writable(source: Source) {
    assert!(
        source.family().corrupts == SensedQuantity::SpecificForce,
        "{source:?} does not corrupt the specific force: its values are the proof's GyroErrors"
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;

    /// Every symbol of every family of the specific force reads back
    /// where it was set, each to a value of its own, from the declaration
    /// alone: a family whose values land elsewhere, or drop, fails here.
    #[test]
    fn every_family_reads_back_where_it_was_set() {
        let mut p = Parameters::<f64>::zero(0.0);
        let mut expected = Vec::new();
        let families = FAMILIES.iter();
        for family in families.filter(|f| f.corrupts == SensedQuantity::SpecificForce) {
            for v in family.symbols() {
                let (i, j) = v.symbol().expect("a symbol").pair();
                let x = expected.len() as f64 + 1.0;
                p.set(family.source, i.index(), j.index(), x);
                expected.push((v, x));
            }
        }
        for (v, x) in &expected {
            assert_eq!(p.value(v), Some(*x), "{v}");
        }
        let set_at = |v: &Var| expected.iter().find(|(w, _)| w == v).map(|(_, x)| *x);
        let bias = Source::Bias
            .symbols()
            .iter()
            .map(set_at)
            .collect::<Vec<_>>();
        assert_eq!(p.axes(Source::Bias).map(Some).to_vec(), bias);
        assert_eq!(p.value(&Source::GyroBias.at(Axis::X)), None);
    }

    #[test]
    #[should_panic(expected = "GyroBias does not corrupt the specific force")]
    fn a_gyro_family_is_refused() {
        Parameters::<f64>::zero(0.0).set_axes(Source::GyroBias, [1e-6; 3]);
    }
}
