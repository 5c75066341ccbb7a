//! Symbols as data, and their physical dimensions.
//!
//! A [`Var`] is a polynomial variable: a [`Symbol`] (a kind, which gives
//! its name, LaTeX and dimension, and an [`Index`] of axes), or one of the
//! variables the algebra works with itself: the time T it integrates in,
//! the rate ω of its trigonometric atoms and series, π, and a claim's
//! unknowns. An [`Angle`] is an argument of a trigonometric atom
//! (`cos(m*w*T)`, `sin(m*dphi)`). Every symbol carries a [`Dimension`] so
//! that an expression mixing dimensions is caught. Which symbols exist is
//! not known here: the layers above declare their kinds.
//!
//! ```
//! use rotmod::algebra::symbol::{Axis, Dimension, Index, SymbolKind, Var};
//! static KIND: SymbolKind = SymbolKind {
//!     order: 0,
//!     text: "b#",
//!     latex: "b_{#}",
//!     dimension: Dimension::ACCELERATION,
//!     angle: false,
//! };
//! let b = Var::Symbol(KIND.at(Index::One(Axis::X)).unwrap());
//! assert_eq!(b.to_string(), "bx");
//! assert_eq!(b.dimension().to_string(), "m s^-2");
//! ```

use std::fmt;

/// An axis, the index of a symbol or of a row of a matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Axis {
    /// The x axis (index 0).
    X,
    /// The y axis (index 1).
    Y,
    /// The z axis (index 2).
    Z,
}

impl Axis {
    /// The three axes, in matrix order.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// Row or column index of this axis.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case letter used in names (`x`, `y`, `z`).
    pub fn letter(self) -> char {
        ['x', 'y', 'z'][self.index()]
    }

    /// The axis of a letter of a name.
    pub fn from_letter(c: char) -> Option<Axis> {
        match c {
            'x' => Some(Axis::X),
            'y' => Some(Axis::Y),
            'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// What an index of a [`Symbol`] is: none, one axis, or an ordered pair
/// of distinct axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Index {
    /// A scalar symbol (`dphi`).
    None,
    /// One axis (`D0x`).
    One(Axis),
    /// An ordered pair of distinct axes (`alpha_xz`).
    Pair(Axis, Axis),
}

impl Index {
    /// The axes, in order.
    pub fn axes(self) -> Vec<Axis> {
        match self {
            Index::None => Vec::new(),
            Index::One(a) => vec![a],
            Index::Pair(i, j) => vec![i, j],
        }
    }

    fn from_axes(axes: &[Axis]) -> Option<Index> {
        match *axes {
            [] => Some(Index::None),
            [a] => Some(Index::One(a)),
            [i, j] if i != j => Some(Index::Pair(i, j)),
            _ => None,
        }
    }
}

/// A family of symbols as the algebra sees it: data it prints, parses and
/// checks the dimension of, and never interprets. Which kinds exist is
/// declared above the algebra (the model's source families and noise
/// parameters).
///
/// The templates write `#` for each axis of the index, in order.
#[derive(Clone, Copy, Debug)]
pub struct SymbolKind {
    /// The kind's place in the canonical order of symbols: terms are
    /// ordered by it, so that printed forms do not depend on the order in
    /// which kinds are declared. Unique among kinds.
    pub order: u16,
    /// The ASCII name, `D0#` for `D0x`.
    pub text: &'static str,
    /// The LaTeX form, `\Delta_{0#}` for `\Delta_{0x}`.
    pub latex: &'static str,
    /// The physical dimension (radians count as dimensionless).
    pub dimension: Dimension,
    /// True when the symbol may be the argument of cos or sin
    /// (`cos(m*dphi)`), as the rate times the time may.
    pub angle: bool,
}

impl SymbolKind {
    /// How many axes its index has: the `#` of its name.
    pub fn arity(&self) -> usize {
        self.text.matches('#').count()
    }

    /// Its symbol at `index`, `None` when the index has not its arity.
    pub fn at(&'static self, index: Index) -> Option<Symbol> {
        (index.axes().len() == self.arity()).then_some(Symbol { kind: self, index })
    }

    /// The index that spells `name` with this kind's name (`D0x` → x).
    pub fn index_of(&self, name: &str) -> Option<Index> {
        let mut axes = Vec::new();
        let mut rest = name.chars();
        for t in self.text.chars() {
            let c = rest.next()?;
            if t == '#' {
                axes.push(Axis::from_letter(c)?);
            } else if t != c {
                return None;
            }
        }
        if rest.next().is_some() {
            return None;
        }
        Index::from_axes(&axes)
    }

    fn fill(template: &str, index: Index) -> String {
        let mut letters = index.axes().into_iter().map(Axis::letter);
        template
            .chars()
            .map(|c| match c {
                '#' => letters.next().unwrap_or('#'),
                c => c,
            })
            .collect()
    }
}

impl PartialEq for SymbolKind {
    fn eq(&self, other: &SymbolKind) -> bool {
        self.order == other.order
    }
}

impl Eq for SymbolKind {}

/// A symbol the model declares: its kind (name, dimension) and its index.
/// Equal, ordered and hashed by (kind order, index), so that equality is
/// structural and the canonical order is the declaration's.
#[derive(Clone, Copy, Debug)]
pub struct Symbol {
    /// Its kind.
    pub kind: &'static SymbolKind,
    /// Its axes.
    pub index: Index,
}

impl Symbol {
    fn key(&self) -> (u16, Index) {
        (self.kind.order, self.index)
    }

    /// Its first axis (x for a scalar).
    pub fn axis(&self) -> Axis {
        self.index.axes().first().copied().unwrap_or(Axis::X)
    }

    /// Its pair of axes, (i, i) for one axis.
    pub fn pair(&self) -> (Axis, Axis) {
        match self.index {
            Index::Pair(i, j) => (i, j),
            _ => (self.axis(), self.axis()),
        }
    }

    /// LaTeX, from its kind's template.
    pub fn latex(&self) -> String {
        SymbolKind::fill(self.kind.latex, self.index)
    }
}

impl PartialEq for Symbol {
    fn eq(&self, other: &Symbol) -> bool {
        self.key() == other.key()
    }
}

impl Eq for Symbol {}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Symbol) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Symbol {
    fn cmp(&self, other: &Symbol) -> std::cmp::Ordering {
        self.key().cmp(&other.key())
    }
}

impl std::hash::Hash for Symbol {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.key().hash(state);
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&SymbolKind::fill(self.kind.text, self.index))
    }
}

/// A polynomial variable: a declared symbol, or one of the variables the
/// algebra itself works with (it integrates in T, expands series in ω,
/// keeps π exact and carries a claim's unknowns).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// A symbol the model declares (listed first: declared symbols come
    /// before T, ω and π in the canonical order).
    Symbol(Symbol),
    /// T, operating time, s.
    Time,
    /// ω, platform rate, rad/s.
    Rate,
    /// ω_s, a second rate with atoms of its own (`cos(m*w_s*T)`): the
    /// navigation loop's Schuler rate, rad/s. The algebra treats it as ω's
    /// twin and knows nothing of what it stands for.
    SchulerRate,
    /// π, kept exact: a schedule's rates are angle·π/(180·duration).
    Pi,
    /// An explicit unknown of a claim (an illegible factor), dimensionless.
    Unknown(String),
}

impl Var {
    /// Physical dimension of the variable; radians count as dimensionless.
    pub fn dimension(&self) -> Dimension {
        match self {
            Var::Symbol(s) => s.kind.dimension,
            Var::Pi | Var::Unknown(_) => Dimension::NONE,
            Var::Rate | Var::SchulerRate => Dimension::new(0, -1),
            Var::Time => Dimension::new(0, 1),
        }
    }

    /// The declared symbol, if it is one.
    pub fn symbol(&self) -> Option<&Symbol> {
        match self {
            Var::Symbol(s) => Some(s),
            _ => None,
        }
    }

    /// The variable the algebra itself names (`w`, `T`, `pi`); declared
    /// symbols are looked up by the caller, unknowns are written `?name`
    /// and handled by the parser.
    pub fn algebraic(name: &str) -> Option<Var> {
        match name {
            "w" => Some(Var::Rate),
            "w_s" => Some(Var::SchulerRate),
            "T" => Some(Var::Time),
            "pi" => Some(Var::Pi),
            _ => None,
        }
    }

    /// LaTeX in the paper's notation.
    pub fn latex(&self) -> String {
        match self {
            Var::Symbol(s) => s.latex(),
            Var::Rate => "\\omega".to_string(),
            Var::SchulerRate => "\\omega_s".to_string(),
            Var::Time => "T".to_string(),
            Var::Pi => "\\pi".to_string(),
            // `kappa_A` → κ_A; other names marked as unknown: `T2_y` → ?T2_y.
            Var::Unknown(name) => {
                let (base, sub) = match name.split_once('_') {
                    Some((b, s)) => (b, format!("_{{{s}}}")),
                    None => (name.as_str(), String::new()),
                };
                match base {
                    "kappa" | "lambda" | "mu" | "nu" | "xi" | "beta" | "gamma" => {
                        format!("\\{base}{sub}")
                    }
                    _ => format!("\\mathord{{?}}\\mathrm{{{base}}}{sub}"),
                }
            }
        }
    }
}

impl fmt::Display for Var {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Var::Symbol(s) => s.fmt(f),
            Var::Rate => f.write_str("w"),
            Var::SchulerRate => f.write_str("w_s"),
            Var::Time => f.write_str("T"),
            Var::Pi => f.write_str("pi"),
            Var::Unknown(name) => write!(f, "?{name}"),
        }
    }
}

/// The argument of a trigonometric atom: `m*w*T`, `m*w_s*T`, `m*dphi` or `k*pi/M`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Angle {
    /// ωT, the platform angle at the end of the run.
    RateTime,
    /// ω_s·T, the second rate's angle (the Schuler loop's phase at T).
    SchulerTime,
    /// A declared symbol whose kind is an angle (`dphi`, eq. (14)).
    Symbol(Symbol),
    /// π/M for an even M ≤ [`MAX_PI_DENOMINATOR`](crate::algebra::cyclotomic::MAX_PI_DENOMINATOR):
    /// the atoms `cos(k*pi/M)` of a stage angle that is not a multiple of
    /// 90°, kept in the canonical basis of their field
    /// (`src/algebra/cyclotomic.rs`), never as floats.
    PiOver(u32),
}

impl Angle {
    pub(crate) fn text(self) -> String {
        match self {
            Angle::RateTime => "w*T".to_string(),
            Angle::SchulerTime => "w_s*T".to_string(),
            Angle::Symbol(s) => s.to_string(),
            Angle::PiOver(m) => format!("pi/{m}"),
        }
    }

    pub(crate) fn latex(self) -> String {
        match self {
            Angle::RateTime => "\\omega T".to_string(),
            Angle::SchulerTime => "\\omega_s T".to_string(),
            Angle::Symbol(s) => s.latex(),
            Angle::PiOver(m) => format!("\\pi/{m}"),
        }
    }
}

/// A physical dimension m^length · s^(time + ½·half): noise densities
/// have half powers of the second (white noise N in m/s/√s).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Dimension {
    /// Power of the metre, m.
    pub length: i32,
    /// Power of the second, s (its integer part, rounded down).
    pub time: i32,
    /// True when the power of the second is `time + 1/2`.
    pub half: bool,
}

impl Dimension {
    /// Dimensionless (radians included), `1`.
    pub const NONE: Dimension = Dimension::new(0, 0);
    /// Acceleration, m/s² (`m s^-2`).
    pub const ACCELERATION: Dimension = Dimension::new(1, -2);
    /// Velocity, m/s (`m s^-1`).
    pub const VELOCITY: Dimension = Dimension::new(1, -1);
    /// Length, m.
    pub const LENGTH: Dimension = Dimension::new(1, 0);

    /// The dimension m^`length` · s^`time`.
    pub const fn new(length: i32, time: i32) -> Dimension {
        Dimension {
            length,
            time,
            half: false,
        }
    }

    /// The same times s^(1/2): `Dimension::new(1, -2).with_half_second()`
    /// is m·s^(−3/2).
    pub const fn with_half_second(self) -> Dimension {
        self.in_half_seconds(2 * self.time + self.half as i32 + 1)
    }

    const fn in_half_seconds(self, halves: i32) -> Dimension {
        Dimension {
            length: self.length,
            time: halves.div_euclid(2),
            half: halves.rem_euclid(2) == 1,
        }
    }

    /// The dimension of a product of `self` and `other` raised to `power`.
    pub fn times(self, other: Dimension, power: i32) -> Dimension {
        let halves = |d: Dimension| 2 * d.time + i32::from(d.half);
        Dimension {
            length: self.length + other.length * power,
            ..self
        }
        .in_half_seconds(halves(self) + halves(other) * power)
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        match self.length {
            0 => {}
            1 => parts.push("m".to_string()),
            p => parts.push(format!("m^{p}")),
        }
        match (self.time, self.half) {
            (0, false) => {}
            (1, false) => parts.push("s".to_string()),
            (p, false) => parts.push(format!("s^{p}")),
            (p, true) => parts.push(format!("s^({}/2)", 2 * p + 1)),
        }
        if parts.is_empty() {
            f.write_str("1")
        } else {
            f.write_str(&parts.join(" "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAIR: SymbolKind = SymbolKind {
        order: 7,
        text: "q_##",
        latex: "q_{##}",
        dimension: Dimension::NONE,
        angle: false,
    };

    #[test]
    fn names_round_trip() {
        static KIND: SymbolKind = PAIR;
        let s = KIND.at(Index::Pair(Axis::Z, Axis::X)).unwrap();
        assert_eq!(s.to_string(), "q_zx");
        assert_eq!(s.latex(), "q_{zx}");
        assert_eq!(KIND.index_of("q_zx"), Some(s.index));
        for v in [Var::Rate, Var::SchulerRate, Var::Time, Var::Pi] {
            assert_eq!(Var::algebraic(&v.to_string()), Some(v));
        }
    }

    #[test]
    fn rejects_bad_names() {
        for bad in ["q_xx", "q_x", "q_xyz", "q_qx", "Q_xy", "q_"] {
            assert_eq!(PAIR.index_of(bad), None, "{bad}");
        }
        for bad in ["omega", "t", "Pi"] {
            assert_eq!(Var::algebraic(bad), None, "{bad}");
        }
    }

    #[test]
    fn half_second_dimensions_multiply() {
        let n = Dimension::new(1, -2).with_half_second();
        assert_eq!(n.to_string(), "m s^(-3/2)");
        let k = Dimension::new(1, -3).with_half_second();
        assert_eq!(k.to_string(), "m s^(-5/2)");
        // N²·T is a variance of velocity, K²·T³ too.
        let time = Dimension::new(0, 1);
        assert_eq!(
            Dimension::NONE.times(n, 2).times(time, 1).to_string(),
            "m^2 s^-2"
        );
        assert_eq!(
            Dimension::NONE.times(k, 2).times(time, 3).to_string(),
            "m^2 s^-2"
        );
        assert_eq!(n.times(n, -1), Dimension::NONE);
    }
}
