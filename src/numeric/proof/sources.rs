//! The error sources of (4) with numbers, for the numeric proof: each
//! family of the registry ([`FAMILIES`]) turned into its term of the
//! block's error for a specific force f_B by its layout, with the values of
//! its symbols from [`Parameters`], written independently of the symbolic
//! model's terms (no `Expr`, no `Signal`).
//!
//! ```
//! use nalgebra::Vector3;
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::proof::sources::block_error_numeric;
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.set_axes(Source::ScaleFactor, [1e-3, 0.0, 0.0]);
//! p.set_axes(Source::Bias, [0.0, 0.0, 0.01]);
//! assert_eq!(block_error_numeric(&p, &Vector3::new(2.0, 9.8, 0.0)), Vector3::new(2e-3, 0.0, 0.01));
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::algebra::symbol::Axis;
use crate::model::sources::{FAMILIES, Layout, SensedQuantity, SourceFamily};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::real::scalar::Number;

/// One family's term of ΔA_B (4) for the specific force `force`, by its
/// layout, its symbols' values read from `p`.
///
/// **Panics** if `p` has no value for one of the family's symbols (a
/// family declared without its field in [`Parameters::value`]).
pub fn source_error<R: Number>(
    family: &SourceFamily,
    p: &Parameters<R>,
    force: &Vector3<R>,
) -> Vector3<R> {
    BoundFamily::new(family, p).error(force)
}

/// One family with its symbols' values looked up once: a simulation asks
/// for ΔA_B at every sample, and a lookup reads the declarations (names,
/// kinds), which cost 6× the whole Monte-Carlo of `reproduce` when done
/// per sample.
#[derive(Clone, Copy, Debug, PartialEq)]
struct BoundFamily<R> {
    layout: Layout,
    /// The value of the family's symbol at (i, j); the diagonal for the
    /// added and diagonal layouts.
    values: [[R; 3]; 3],
}

impl<R: Number> BoundFamily<R> {
    fn new(family: &SourceFamily, p: &Parameters<R>) -> BoundFamily<R> {
        let value = |i: usize, j: usize| {
            let wanted = match family.layout {
                Layout::Added | Layout::Diagonal => i == j,
                Layout::OffDiagonal => i != j,
            };
            if !wanted {
                return R::zero();
            }
            p.value(&family.symbol(Axis::ALL[i], Axis::ALL[j]))
                .expect("Parameters::value gives every error symbol")
        };
        BoundFamily {
            layout: family.layout,
            values: std::array::from_fn(|i| std::array::from_fn(|j| value(i, j))),
        }
    }

    fn error(&self, force: &Vector3<R>) -> Vector3<R> {
        layout_term(self.layout, &self.values, force)
    }
}

/// A family's term for the sensed quantity `q` (block frame), from its
/// values at (row, column), by its layout (row i the output axis): the
/// one numeric reading of [`Layout`], for the specific force here and the
/// angular rate in the proof's `GyroErrors`. Values the layout does not
/// use (the diagonal of a non-orthogonality) are ignored.
pub fn layout_term<R: Number>(layout: Layout, values: &[[R; 3]; 3], q: &Vector3<R>) -> Vector3<R> {
    let v = values;
    match layout {
        Layout::Added => Vector3::from_fn(|i, _| v[i][i]),
        Layout::Diagonal => Vector3::from_fn(|i, _| v[i][i] * q[i]),
        Layout::OffDiagonal => {
            Matrix3::from_fn(|i, j| if i == j { R::zero() } else { v[i][j] }) * q
        }
    }
}

/// ΔA_B (4) with the values bound once ([`BoundSources::new`]), to apply at
/// many forces: the sum of the terms of every family that corrupts the
/// specific force, in [`FAMILIES`]' order.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundSources<R> {
    families: Vec<BoundFamily<R>>,
}

impl<R: Number> BoundSources<R> {
    /// The specific-force families of [`FAMILIES`] with `p`'s values.
    pub fn new(p: &Parameters<R>) -> BoundSources<R> {
        BoundSources {
            families: FAMILIES
                .iter()
                .filter(|f| f.corrupts == SensedQuantity::SpecificForce)
                .map(|f| BoundFamily::new(f, p))
                .collect(),
        }
    }

    /// ΔA_B (4) for the specific force `force`.
    pub fn error(&self, force: &Vector3<R>) -> Vector3<R> {
        let mut sum = Vector3::zeros();
        for family in &self.families {
            sum += family.error(force);
        }
        sum
    }
}

/// ΔA_B (4): the sum of the terms of every family that corrupts the
/// specific force. To apply it at many forces, bind the values once with
/// [`BoundSources`].
pub fn block_error_numeric<R: Number>(p: &Parameters<R>, force: &Vector3<R>) -> Vector3<R> {
    BoundSources::new(p).error(force)
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::*;
    use crate::algebra::symbol::Var;
    use crate::model::scenario::Scenario;
    use crate::model::signal::Signal;
    use crate::model::sources::Source;
    use crate::numeric::forms::evaluate::eval_direct;

    /// The numeric term of every family, its values read as the proof
    /// reads them (a scenario's errors through [`Parameters::of_scenario`]
    /// and [`Parameters::value`]), against the symbolic term with the
    /// scenario's own values ([`Scenario::value`]): a family that either
    /// drops, or that reads at the wrong place, fails here. Each symbol of
    /// each family is set, to a value of its own.
    #[test]
    fn each_numeric_source_is_its_symbolic_term() {
        let mut scenario = Scenario::paper_experiment();
        let mut next = 0.0;
        for source in Source::ALL {
            let mut matrix = nalgebra::Matrix3::zeros();
            for v in source.symbols() {
                let (i, j) = v.symbol().expect("a symbol").pair();
                next += 1.0;
                matrix[(i.index(), j.index())] = next * 1e-4;
            }
            scenario.errors.insert(source, matrix);
        }
        scenario.validate().expect("a scenario a file could hold");
        let p = Parameters::<f64>::of_scenario(&scenario);
        let force = Vector3::new(0.7, -9.8, 1.3);
        let symbolic_force = force.map(|f: f64| {
            let text = format!("{f}");
            Signal::constant(text.parse().expect("a decimal"))
        });
        let values = |v: &Var| Source::of(v).and_then(|_| scenario.value(v));
        for source in Source::ALL {
            let numeric = source_error(source.family(), &p, &force);
            let symbolic = source.block_error(&symbolic_force);
            for i in 0..3 {
                let value = eval_direct(&symbolic[i].at_time(), &values).expect("all values");
                assert_ne!(value, 0.0, "{source:?}[{i}]: every symbol is set");
                // Both are a few products of f64s: they agree to rounding.
                approx::assert_relative_eq!(
                    numeric[i],
                    value,
                    max_relative = 1e-14,
                    epsilon = 1e-18
                );
            }
        }
    }
}
