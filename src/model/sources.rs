//! The error sources as one registry: each family is declared once
//! ([`SourceFamily`], in [`FAMILIES`]) with its symbols and their dimension,
//! its scenario table and key, the quantity it corrupts and the layout of
//! its term (added, diagonal, off-diagonal), which each side of the proof
//! turns into its own term: [`Source::block_error`] here with signals,
//! `numeric::sources` with numbers. The gyros' families (issue 18) are
//! three more declarations, with `corrupts: SensedQuantity::AngularRate`.
//!
//! ```
//! use rotmod::model::sources::{FAMILIES, Layout, Source};
//! // The accelerometers' first, in the order of (4): a family declared
//! // later does not move them.
//! let keys: Vec<&str> = FAMILIES.iter().map(|f| f.key).take(3).collect();
//! assert_eq!(keys, ["scale", "nonorthogonality", "bias"]);
//! assert_eq!(Source::GyroBias.symbols()[0].to_string(), "G0x");
//! assert_eq!(Source::Bias.family().layout, Layout::Added);
//! assert_eq!(Source::Bias.symbols()[0].to_string(), "D0x");
//! assert_eq!(Source::Bias.dimension().to_string(), "m s^-2");
//! assert_eq!(Source::of(&Source::ScaleFactor.symbols()[1]), Some(Source::ScaleFactor));
//! ```

use nalgebra::Vector3;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Dimension, Index, SymbolKind, Var};
use crate::model::signal::Signal;

/// Where an error term comes from (eq. (4)): the grouping a reader asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Source {
    /// Scale-factor errors, K1.
    ScaleFactor,
    /// Non-orthogonality angles, K2.
    NonOrthogonality,
    /// Additive errors (biases), K0.
    Bias,
    /// Gyro scale-factor errors, G1 (issue 18).
    GyroScale,
    /// Gyro non-orthogonalities, G2 (zero diagonal, row = output axis).
    GyroNonOrthogonality,
    /// Gyro biases, G0, rad/s.
    GyroBias,
}

/// The quantity a source family corrupts: what its sensor measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SensedQuantity {
    /// The specific force f_B (accelerometers), in the block frame.
    SpecificForce,
    /// The block's angular rate relative to the instrument frame ω_rel
    /// (gyros), in block coordinates: dC/dt = −[ω_rel×]·C (issue 18).
    AngularRate,
}

/// How a family's symbols s act on the sensed quantity q (block frame),
/// row i being the output axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Layout {
    /// One symbol per axis, added: term_i = s_i (a bias).
    Added,
    /// One symbol per axis, times the same axis: term_i = s_i·q_i (a
    /// scale factor).
    Diagonal,
    /// One symbol per ordered pair i ≠ j: term_i = Σ_{j≠i} s_ij·q_j (a
    /// non-orthogonality).
    OffDiagonal,
}

/// One family of error sources, declared once.
#[derive(Clone, Copy, Debug)]
pub struct SourceFamily {
    /// Its tag, the grouping of the symbols ([`Source::of`]).
    pub source: Source,
    /// The scenario file's table that holds its key.
    pub table: &'static str,
    /// Its key in that table.
    pub key: &'static str,
    /// What its terms are called where a derivation is grouped by source
    /// (`derive --group source`).
    pub title: &'static str,
    /// The quantity it corrupts.
    pub corrupts: SensedQuantity,
    /// How its symbols act on that quantity.
    pub layout: Layout,
    /// Its kind of symbol: name (`#` for each axis of the index), LaTeX,
    /// dimension, and place in the canonical order of terms.
    pub symbols: &'static SymbolKind,
}

/// Every source family: the accelerometers' in the order of (4) (K1, K2,
/// K0), then the gyros' (G1, G2, G0; issue 18). A slice, so that a new
/// family is this declaration and nothing else here ([`Source::ALL`] and
/// [`Source::GYROSCOPES`] are read from it).
pub const FAMILIES: &[SourceFamily] = &[
    SourceFamily {
        source: Source::ScaleFactor,
        table: "accelerometers",
        key: "scale",
        title: "scale-factor terms",
        corrupts: SensedQuantity::SpecificForce,
        layout: Layout::Diagonal,
        symbols: &SymbolKind {
            order: 1,
            text: "D1#",
            latex: "\\Delta_{1#}",
            dimension: Dimension::NONE,
            angle: false,
        },
    },
    SourceFamily {
        source: Source::NonOrthogonality,
        table: "accelerometers",
        key: "nonorthogonality",
        title: "non-orthogonality terms",
        corrupts: SensedQuantity::SpecificForce,
        layout: Layout::OffDiagonal,
        symbols: &SymbolKind {
            order: 2,
            text: "alpha_##",
            latex: "\\alpha_{##}",
            dimension: Dimension::NONE,
            angle: false,
        },
    },
    SourceFamily {
        source: Source::Bias,
        table: "accelerometers",
        key: "bias",
        title: "bias terms",
        corrupts: SensedQuantity::SpecificForce,
        layout: Layout::Added,
        symbols: &SymbolKind {
            order: 0,
            text: "D0#",
            latex: "\\Delta_{0#}",
            dimension: Dimension::ACCELERATION,
            angle: false,
        },
    },
    SourceFamily {
        source: Source::GyroScale,
        table: "gyroscopes",
        key: "scale",
        title: "gyro scale-factor terms",
        corrupts: SensedQuantity::AngularRate,
        layout: Layout::Diagonal,
        // Orders 11 to 13 (G0, G1, gamma, as the accelerometers' D0, D1,
        // alpha): after every accelerometer and noise symbol, so that the
        // canonical order of every accelerometer form is unchanged.
        symbols: &SymbolKind {
            order: 12,
            text: "G1#",
            latex: "G_{1#}",
            dimension: Dimension::NONE,
            angle: false,
        },
    },
    SourceFamily {
        source: Source::GyroNonOrthogonality,
        table: "gyroscopes",
        key: "nonorthogonality",
        title: "gyro non-orthogonality terms",
        corrupts: SensedQuantity::AngularRate,
        layout: Layout::OffDiagonal,
        symbols: &SymbolKind {
            order: 13,
            text: "gamma_##",
            latex: "\\gamma_{##}",
            dimension: Dimension::NONE,
            angle: false,
        },
    },
    SourceFamily {
        source: Source::GyroBias,
        table: "gyroscopes",
        key: "bias",
        title: "gyro bias terms",
        corrupts: SensedQuantity::AngularRate,
        layout: Layout::Added,
        symbols: &SymbolKind {
            order: 11,
            text: "G0#",
            latex: "G_{0#}",
            // rad/s: radians count as dimensionless.
            dimension: Dimension::new(0, -1),
            angle: false,
        },
    },
];

impl SourceFamily {
    /// Its symbol at (row, column): the pair for [`Layout::OffDiagonal`],
    /// (i, i) for the others.
    pub fn symbol(&self, i: Axis, j: Axis) -> Var {
        let index = match self.layout {
            Layout::Added | Layout::Diagonal => Index::One(i),
            Layout::OffDiagonal => Index::Pair(i, j),
        };
        let symbol = self.symbols.at(index);
        Var::Symbol(symbol.expect("a family's name has one `#` per axis of its layout"))
    }

    /// The dimension of its symbols.
    pub fn dimension(&self) -> Dimension {
        self.symbols.dimension
    }

    /// Its symbols, in matrix order (row by row).
    pub fn symbols(&self) -> Vec<Var> {
        let axes = Axis::ALL;
        match self.layout {
            Layout::Added | Layout::Diagonal => axes.iter().map(|&a| self.symbol(a, a)).collect(),
            Layout::OffDiagonal => axes
                .iter()
                .flat_map(|&i| axes.iter().filter(move |&&j| j != i).map(move |&j| (i, j)))
                .map(|(i, j)| self.symbol(i, j))
                .collect(),
        }
    }
}

impl Source {
    /// Every accelerometer source, in the order of (4): K1, K2, K0 (the
    /// tags of the families of [`FAMILIES`] that corrupt the specific
    /// force, in their order there): the sources of ΔA_P, the paper's
    /// whole model.
    pub const ALL: [Source; count(SensedQuantity::SpecificForce)] =
        tags(SensedQuantity::SpecificForce);

    /// Every gyro source: G1, G2, G0 (the families that corrupt the
    /// angular rate, in their order in [`FAMILIES`]).
    pub const GYROSCOPES: [Source; count(SensedQuantity::AngularRate)] =
        tags(SensedQuantity::AngularRate);

    /// Its declaration.
    pub fn family(self) -> &'static SourceFamily {
        FAMILIES
            .iter()
            .find(|f| f.source == self)
            .expect("every source is declared in FAMILIES")
    }

    /// Its symbol of axis `a` (a bias or a scale factor: `D0x`).
    pub fn at(self, a: Axis) -> Var {
        self.family().symbol(a, a)
    }

    /// Its symbol at (row, column): `alpha_xz` for the non-orthogonality.
    pub fn symbol(self, i: Axis, j: Axis) -> Var {
        self.family().symbol(i, j)
    }

    /// Its symbols, in matrix order.
    pub fn symbols(self) -> Vec<Var> {
        self.family().symbols()
    }

    /// The dimension of its symbols.
    pub fn dimension(self) -> Dimension {
        self.family().dimension()
    }

    /// The source a symbol belongs to, if it is an error parameter.
    pub fn of(v: &Var) -> Option<Source> {
        let kind = v.symbol()?.kind;
        FAMILIES
            .iter()
            .find(|f| *f.symbols == *kind)
            .map(|f| f.source)
    }

    /// The key of its table in a scenario file that sets it.
    pub fn scenario_key(self) -> &'static str {
        self.family().key
    }

    /// Its term of the error of its sensed quantity `force` in the block
    /// frame, by its layout: ΔA_B (4), K0, K1·f_B or K2·f_B, for an
    /// accelerometer family; Δω_O, G0, G1·ω_rel or G2·ω_rel, for a gyro's.
    pub fn block_error(self, force: &Vector3<Signal>) -> Vector3<Signal> {
        let family = self.family();
        let symbol = |i: usize, j: usize| {
            Signal::constant(Expr::var(family.symbol(Axis::ALL[i], Axis::ALL[j])))
        };
        match family.layout {
            Layout::Added => Vector3::from_fn(|i, _| symbol(i, i)),
            Layout::Diagonal => Vector3::from_fn(|i, _| &symbol(i, i) * &force[i]),
            Layout::OffDiagonal => Vector3::from_fn(|i, _| {
                let mut sum = Signal::default();
                for j in (0..3).filter(|&j| j != i) {
                    sum += &(&symbol(i, j) * &force[j]);
                }
                sum
            }),
        }
    }
}

/// How many families of [`FAMILIES`] corrupt `quantity` (the length of
/// [`Source::ALL`] and [`Source::GYROSCOPES`], so that neither is a hand
/// list to keep in step with the declarations).
const fn count(quantity: SensedQuantity) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < FAMILIES.len() {
        // `==` is not callable in a const fn; the tags of a fieldless enum
        // compare as integers.
        if FAMILIES[i].corrupts as u8 == quantity as u8 {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The tags of the families that corrupt `quantity`, in declaration order.
const fn tags<const N: usize>(quantity: SensedQuantity) -> [Source; N] {
    let mut out = [Source::Bias; N];
    let mut n = 0;
    let mut i = 0;
    while i < FAMILIES.len() {
        if FAMILIES[i].corrupts as u8 == quantity as u8 {
            out[n] = FAMILIES[i].source;
            n += 1;
        }
        i += 1;
    }
    assert!(n == N, "N is count(quantity)");
    out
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

#[cfg(test)]
mod tests {
    use super::*;

    /// What a declaration must agree with: a name with one `#` per axis of
    /// its layout, its symbols grouped under its own tag, and a key no
    /// other family of its table uses.
    fn declaration_errors(family: &SourceFamily) -> Vec<String> {
        let mut bad = Vec::new();
        let hashes = family.symbols.arity();
        let arity = match family.layout {
            Layout::Added | Layout::Diagonal => 1,
            Layout::OffDiagonal => 2,
        };
        if hashes != arity {
            bad.push(format!(
                "{}: {} has {hashes} axes, its layout {arity}",
                family.key, family.symbols.text
            ));
            return bad;
        }
        for v in &family.symbols() {
            if Source::of(v) != Some(family.source) {
                bad.push(format!(
                    "{}: {v} is grouped as {:?}",
                    family.key,
                    Source::of(v)
                ));
            }
        }
        let same_key = FAMILIES
            .iter()
            .filter(|f| f.table == family.table && f.key == family.key)
            .count();
        if same_key > 1 {
            bad.push(format!(
                "{}.{}: declared {same_key} times",
                family.table, family.key
            ));
        }
        bad
    }

    #[test]
    fn every_family_is_declared_consistently() {
        for family in FAMILIES {
            assert_eq!(declaration_errors(family), Vec::<String>::new());
        }
        for (sources, quantity) in [
            (&Source::ALL[..], SensedQuantity::SpecificForce),
            (&Source::GYROSCOPES[..], SensedQuantity::AngularRate),
        ] {
            let declared: Vec<Source> = FAMILIES
                .iter()
                .filter(|f| f.corrupts == quantity)
                .map(|f| f.source)
                .collect();
            assert_eq!(declared, sources.to_vec());
        }
    }

    #[test]
    fn the_declaration_check_rejects_a_name_without_its_axes() {
        let wrong = SourceFamily {
            layout: Layout::OffDiagonal,
            ..FAMILIES[2]
        };
        assert_eq!(
            declaration_errors(&wrong),
            ["bias: D0# has 1 axes, its layout 2"]
        );
    }

    #[test]
    fn the_declaration_check_rejects_a_symbol_of_another_family() {
        let wrong = SourceFamily {
            source: Source::ScaleFactor,
            ..FAMILIES[2]
        };
        let bad = declaration_errors(&wrong);
        assert_eq!(bad.len(), 3, "{bad:?}");
        assert_eq!(bad[0], "bias: D0x is grouped as Some(Bias)");
    }
}
