//! The error sources of the accelerometer block, as data: each says which
//! symbols it brings, their dimension, the scenario key that sets them, and
//! how it enters the block's error ΔA_B (4) for a specific force f_B in the
//! block frame. The model sums [`Source::ALL`]; the numeric proof has its own
//! list in `numeric::sources`, held equal to this one by a test.
//!
//! ```
//! use rotmod::Source;
//! assert_eq!(Source::ALL.map(|s| s.scenario_key()), ["scale", "nonorthogonality", "bias"]);
//! assert_eq!(Source::Bias.symbols()[0].to_string(), "D0x");
//! assert_eq!(Source::Bias.dimension().to_string(), "m s^-2");
//! ```

use nalgebra::Vector3;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Dimension, Source, Var};
use crate::model::signal::Signal;

impl Source {
    /// Every source, in the order of (4): K1, K2, K0.
    pub const ALL: [Source; 3] = [Source::ScaleFactor, Source::NonOrthogonality, Source::Bias];

    /// Its symbols, in matrix order.
    pub fn symbols(self) -> Vec<Var> {
        let axes = Axis::ALL;
        match self {
            Source::ScaleFactor => axes.iter().map(|&a| Var::Scale(a)).collect(),
            Source::NonOrthogonality => axes
                .iter()
                .flat_map(|&i| axes.iter().filter(move |&&j| j != i).map(move |&j| (i, j)))
                .map(|(i, j)| Var::NonOrthogonality(i, j))
                .collect(),
            Source::Bias => axes.iter().map(|&a| Var::Bias(a)).collect(),
        }
    }

    /// The dimension of its symbols.
    pub fn dimension(self) -> Dimension {
        self.symbols()[0].dimension()
    }

    /// The key of `[accelerometers]` in a scenario file that sets it.
    pub fn scenario_key(self) -> &'static str {
        match self {
            Source::ScaleFactor => "scale",
            Source::NonOrthogonality => "nonorthogonality",
            Source::Bias => "bias",
        }
    }

    /// Its term of ΔA_B (4) for the specific force `force` in the block
    /// frame: K1·f_B, K2·f_B or K0.
    pub fn block_error(self, force: &Vector3<Signal>) -> Vector3<Signal> {
        let symbol = |v: Var| Signal::constant(Expr::var(v));
        match self {
            Source::ScaleFactor => {
                Vector3::from_fn(|i, _| &symbol(Var::Scale(Axis::ALL[i])) * &force[i])
            }
            Source::NonOrthogonality => Vector3::from_fn(|i, _| {
                let mut sum = Signal::default();
                for j in (0..3).filter(|&j| j != i) {
                    let alpha = symbol(Var::NonOrthogonality(Axis::ALL[i], Axis::ALL[j]));
                    sum += &(&alpha * &force[j]);
                }
                sum
            }),
            Source::Bias => Vector3::from_fn(|i, _| symbol(Var::Bias(Axis::ALL[i]))),
        }
    }
}

/// ΔA_B (4) for the specific force `force` in the block frame: the sum of
/// the terms of `sources` ([`Source::ALL`] for the whole model).
pub fn block_error(sources: &[Source], force: &Vector3<Signal>) -> Vector3<Signal> {
    let mut sum = Vector3::from_element(Signal::default());
    for &source in sources {
        let term = source.block_error(force);
        for i in 0..3 {
            sum[i] += &term[i];
        }
    }
    sum
}
