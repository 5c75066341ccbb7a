//! The error sources of (4) with numbers, for the numeric proof: the
//! block's error for a specific force f_B, written independently of the
//! symbolic model's [`Source`](crate::algebra::symbol::Source) list. A test holds the two
//! lists equal, so a source added to one and not the other fails.

use nalgebra::{Matrix3, Vector3};

use crate::numeric::proof::parameters::Parameters;
use crate::numeric::real::scalar::Number;

/// The numeric sources, by the scenario key of each, in the order of (4).
pub const NUMERIC_SOURCES: [&str; 3] = ["scale", "nonorthogonality", "bias"];

/// One source's term of ΔA_B (4) for the specific force `force`.
///
/// **Panics** for a key not in [`NUMERIC_SOURCES`].
pub fn source_error<R: Number>(key: &str, p: &Parameters<R>, force: &Vector3<R>) -> Vector3<R> {
    match key {
        "scale" => Matrix3::from_diagonal(&Vector3::from(p.scale)) * force,
        "nonorthogonality" => {
            let k2 = Matrix3::from_fn(|i, j| {
                if i == j {
                    R::zero()
                } else {
                    p.nonorthogonality[i][j]
                }
            });
            k2 * force
        }
        "bias" => Vector3::from(p.bias),
        other => panic!("no numeric error source `{other}`"),
    }
}

/// ΔA_B (4): the sum of every numeric source's term.
pub fn block_error_numeric<R: Number>(p: &Parameters<R>, force: &Vector3<R>) -> Vector3<R> {
    let mut sum = Vector3::zeros();
    for key in NUMERIC_SOURCES {
        sum += source_error(key, p, force);
    }
    sum
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector3;

    use super::*;
    use crate::algebra::symbol::{Source, Var};
    use crate::model::signal::Signal;
    use crate::numeric::forms::evaluate::eval_direct;

    #[test]
    fn the_numeric_list_is_the_models_list() {
        assert_eq!(Source::ALL.map(Source::scenario_key), NUMERIC_SOURCES);
    }

    #[test]
    fn each_numeric_source_is_its_symbolic_term() {
        let mut p = Parameters::<f64>::zero(0.0);
        p.bias = [0.1, -0.2, 0.3];
        p.scale = [1e-3, 2e-3, -3e-3];
        p.nonorthogonality = [[0.0, 1e-4, 2e-4], [3e-4, 0.0, -4e-4], [5e-4, -6e-4, 0.0]];
        let force = Vector3::new(0.7, -9.8, 1.3);
        let symbolic_force = force.map(|f: f64| {
            let text = format!("{f}");
            Signal::constant(text.parse().expect("a decimal"))
        });
        let values = |v: &Var| match v {
            Var::Bias(a) => Some(p.bias[a.index()]),
            Var::Scale(a) => Some(p.scale[a.index()]),
            Var::NonOrthogonality(i, j) => Some(p.nonorthogonality[i.index()][j.index()]),
            _ => None,
        };
        for source in Source::ALL {
            let numeric = source_error(source.scenario_key(), &p, &force);
            let symbolic = source.block_error(&symbolic_force);
            for i in 0..3 {
                let value = eval_direct(&symbolic[i].at_time(), &values).expect("all values");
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
