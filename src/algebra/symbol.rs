//! The symbols of the model (eqs. (4), (9)-(11)) and their physical dimensions.
//!
//! A [`Var`] is a polynomial variable; an [`Angle`] is an argument of a
//! trigonometric atom (`cos(m*w*T)`, `sin(m*dphi)`). Every symbol carries a
//! [`Dimension`] so that an expression mixing dimensions is caught.
//!
//! ```
//! use rotmod::{Axis, Var};
//! assert_eq!(Var::Bias(Axis::X).to_string(), "D0x");
//! assert_eq!(Var::Bias(Axis::X).dimension().to_string(), "m s^-2");
//! ```

use std::fmt;

/// An axis of the block, platform or instrument frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Axis {
    /// The x axis (index 0).
    X,
    /// The y axis (index 1), the rotation axis of the platform.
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

    fn from_letter(c: char) -> Option<Axis> {
        match c {
            'x' => Some(Axis::X),
            'y' => Some(Axis::Y),
            'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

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

/// A polynomial variable of the model.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// Δ0i, additive error (bias) of accelerometer i, m/s².
    Bias(Axis),
    /// Δ1i, scale-factor error of accelerometer i, dimensionless.
    Scale(Axis),
    /// α_ij, non-orthogonality angle, rad.
    NonOrthogonality(Axis, Axis),
    /// Δφ, error of the platform angle sensor, rad.
    AngleError,
    /// a_iP, measured acceleration in the instrument frame, m/s².
    Acceleration(Axis),
    /// A noise parameter of accelerometer i (the scenario's `[noise]`):
    /// `N_x`, `sigma_x`, `tau_x`, `K_x`, and `E_x` = e^{−T/τ_x}.
    Noise(NoiseParameter, Axis),
    /// T, operating time, s.
    Time,
    /// ω, platform rate, rad/s.
    Rate,
    /// π, kept exact: a schedule's rates are angle·π/(180·duration).
    Pi,
    /// An explicit unknown of a claim (an illegible factor), dimensionless.
    Unknown(String),
    /// G0i, bias of gyro i, rad/s. (Declared after the accelerometers'
    /// symbols so that their canonical order is unchanged.)
    GyroBias(Axis),
    /// G1i, scale-factor error of gyro i, dimensionless.
    GyroScale(Axis),
    /// γ_ij, non-orthogonality of gyro i towards axis j, rad.
    GyroNonOrthogonality(Axis, Axis),
}

impl Var {
    /// Physical dimension of the variable; radians count as dimensionless.
    pub fn dimension(&self) -> Dimension {
        match self {
            Var::Bias(_) | Var::Acceleration(_) => Dimension::ACCELERATION,
            Var::Scale(_)
            | Var::NonOrthogonality(..)
            | Var::GyroScale(_)
            | Var::GyroNonOrthogonality(..)
            | Var::AngleError
            | Var::Pi
            | Var::Unknown(_) => Dimension::NONE,
            Var::Rate | Var::GyroBias(_) => Dimension::new(0, -1),
            Var::Time => Dimension::new(0, 1),
            Var::Noise(p, _) => p.dimension(),
        }
    }

    /// The error source this variable belongs to, if it is an error parameter.
    pub fn source(&self) -> Option<Source> {
        match self {
            Var::Bias(_) => Some(Source::Bias),
            Var::Scale(_) => Some(Source::ScaleFactor),
            Var::NonOrthogonality(..) => Some(Source::NonOrthogonality),
            Var::GyroBias(_) => Some(Source::GyroBias),
            Var::GyroScale(_) => Some(Source::GyroScale),
            Var::GyroNonOrthogonality(..) => Some(Source::GyroNonOrthogonality),
            _ => None,
        }
    }

    /// Parses the ASCII name of a variable (`D0x`, `D1z`, `alpha_xz`, `dphi`,
    /// `a_y`, `w`, `T`); unknowns are written `?name` and handled by the parser.
    pub fn from_name(name: &str) -> Option<Var> {
        let axis = |s: &str| {
            let mut chars = s.chars();
            match (chars.next(), chars.next()) {
                (Some(c), None) => Axis::from_letter(c),
                _ => None,
            }
        };
        match name {
            "dphi" => return Some(Var::AngleError),
            "w" => return Some(Var::Rate),
            "T" => return Some(Var::Time),
            "pi" => return Some(Var::Pi),
            _ => {}
        }
        for p in NoiseParameter::ALL {
            if let Some(rest) = name
                .strip_prefix(p.name())
                .and_then(|r| r.strip_prefix('_'))
            {
                return axis(rest).map(|a| Var::Noise(p, a));
            }
        }
        if let Some(rest) = name.strip_prefix("D0") {
            return axis(rest).map(Var::Bias);
        }
        if let Some(rest) = name.strip_prefix("D1") {
            return axis(rest).map(Var::Scale);
        }
        if let Some(rest) = name.strip_prefix("G0") {
            return axis(rest).map(Var::GyroBias);
        }
        if let Some(rest) = name.strip_prefix("G1") {
            return axis(rest).map(Var::GyroScale);
        }
        if let Some(rest) = name.strip_prefix("gamma_") {
            let mut chars = rest.chars();
            if let (Some(i), Some(j), None) = (chars.next(), chars.next(), chars.next()) {
                let (i, j) = (Axis::from_letter(i)?, Axis::from_letter(j)?);
                if i != j {
                    return Some(Var::GyroNonOrthogonality(i, j));
                }
            }
            return None;
        }
        if let Some(rest) = name.strip_prefix("a_") {
            return axis(rest).map(Var::Acceleration);
        }
        if let Some(rest) = name.strip_prefix("alpha_") {
            let mut chars = rest.chars();
            if let (Some(i), Some(j), None) = (chars.next(), chars.next(), chars.next()) {
                let (i, j) = (Axis::from_letter(i)?, Axis::from_letter(j)?);
                if i != j {
                    return Some(Var::NonOrthogonality(i, j));
                }
            }
        }
        None
    }

    /// LaTeX in the paper's notation.
    pub fn latex(&self) -> String {
        match self {
            Var::Bias(a) => format!("\\Delta_{{0{}}}", a.letter()),
            Var::Scale(a) => format!("\\Delta_{{1{}}}", a.letter()),
            Var::NonOrthogonality(i, j) => format!("\\alpha_{{{}{}}}", i.letter(), j.letter()),
            Var::AngleError => "\\Delta\\varphi".to_string(),
            Var::GyroBias(a) => format!("G_{{0{}}}", a.letter()),
            Var::GyroScale(a) => format!("G_{{1{}}}", a.letter()),
            Var::GyroNonOrthogonality(i, j) => format!("\\gamma_{{{}{}}}", i.letter(), j.letter()),
            Var::Acceleration(a) => format!("a_{{{}P}}", a.letter()),
            Var::Rate => "\\omega".to_string(),
            Var::Time => "T".to_string(),
            Var::Pi => "\\pi".to_string(),
            Var::Noise(p, a) => p.latex(*a),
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
            Var::Bias(a) => write!(f, "D0{}", a.letter()),
            Var::Scale(a) => write!(f, "D1{}", a.letter()),
            Var::NonOrthogonality(i, j) => write!(f, "alpha_{}{}", i.letter(), j.letter()),
            Var::AngleError => f.write_str("dphi"),
            Var::GyroBias(a) => write!(f, "G0{}", a.letter()),
            Var::GyroScale(a) => write!(f, "G1{}", a.letter()),
            Var::GyroNonOrthogonality(i, j) => write!(f, "gamma_{}{}", i.letter(), j.letter()),
            Var::Acceleration(a) => write!(f, "a_{}", a.letter()),
            Var::Rate => f.write_str("w"),
            Var::Time => f.write_str("T"),
            Var::Pi => f.write_str("pi"),
            Var::Noise(p, a) => write!(f, "{}_{}", p.name(), a.letter()),
            Var::Unknown(name) => write!(f, "?{name}"),
        }
    }
}

/// Which noise parameter a [`Var::Noise`] is, per axis of the block.
///
/// The ASCII names, as claims write them: `N_x` (white noise, the root of
/// its two-sided density N² = (VRW/60)², m/s/√s), `sigma_x` (steady-state σ
/// of the Gauss–Markov bias, m/s²), `tau_x` (its correlation time, s), `K_x`
/// (the bias random walk, Var b(t) = K²t, m/s^(5/2)) and `E_x`, which
/// stands for e^{−T/τ_x} in the hand-derived Gauss–Markov forms (the
/// algebra has no exponential atom: `E_x` is not differentiated or
/// integrated, only evaluated), and `L_x`, which stands for
/// 1/(1 + ω²τ_x²) in the Gauss–Markov forms under rotation (the algebra
/// has no polynomial denominator; likewise only evaluated, and the relation
/// L_x·(1 + ω²τ_x²) = 1 is applied by the forms' canonical reduction,
/// not by the algebra).
///
/// ```
/// use rotmod::{Axis, NoiseParameter, Var};
/// let n = Var::Noise(NoiseParameter::White, Axis::X);
/// assert_eq!(n.to_string(), "N_x");
/// assert_eq!(n.dimension().to_string(), "m s^(-3/2)");
/// assert_eq!(Var::from_name("tau_z"), Some(Var::Noise(NoiseParameter::CorrelationTime, Axis::Z)));
/// assert_eq!(Var::from_name("L_x"), Some(Var::Noise(NoiseParameter::Lorentz, Axis::X)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum NoiseParameter {
    /// N, white acceleration noise, m/s/√s.
    White,
    /// σ, Gauss–Markov bias instability, m/s².
    Instability,
    /// τ, Gauss–Markov correlation time, s.
    CorrelationTime,
    /// K, bias random walk, m/s^(5/2).
    Walk,
    /// E = e^{−T/τ}, dimensionless.
    Decay,
    /// L = 1/(1 + ω²τ²), dimensionless.
    Lorentz,
}

impl NoiseParameter {
    /// Every parameter.
    pub const ALL: [NoiseParameter; 6] = [
        NoiseParameter::White,
        NoiseParameter::Instability,
        NoiseParameter::CorrelationTime,
        NoiseParameter::Walk,
        NoiseParameter::Decay,
        NoiseParameter::Lorentz,
    ];

    /// The ASCII name before `_axis`: `N`, `sigma`, `tau`, `K`, `E`, `L`.
    pub fn name(self) -> &'static str {
        match self {
            NoiseParameter::White => "N",
            NoiseParameter::Instability => "sigma",
            NoiseParameter::CorrelationTime => "tau",
            NoiseParameter::Walk => "K",
            NoiseParameter::Decay => "E",
            NoiseParameter::Lorentz => "L",
        }
    }

    /// Physical dimension.
    pub fn dimension(self) -> Dimension {
        match self {
            NoiseParameter::White => Dimension::new(1, -2).with_half_second(),
            NoiseParameter::Instability => Dimension::ACCELERATION,
            NoiseParameter::CorrelationTime => Dimension::new(0, 1),
            NoiseParameter::Walk => Dimension::new(1, -3).with_half_second(),
            NoiseParameter::Decay | NoiseParameter::Lorentz => Dimension::NONE,
        }
    }

    pub(crate) fn latex(self, a: Axis) -> String {
        let x = a.letter();
        match self {
            NoiseParameter::White => format!("N_{{{x}}}"),
            NoiseParameter::Instability => format!("\\sigma_{{{x}}}"),
            NoiseParameter::CorrelationTime => format!("\\tau_{{{x}}}"),
            NoiseParameter::Walk => format!("K_{{{x}}}"),
            NoiseParameter::Decay => format!("{{e^{{-T/\\tau_{{{x}}}}}}}"),
            NoiseParameter::Lorentz => {
                format!("\\left(\\frac{{1}}{{1+\\omega^{{2}}\\tau_{{{x}}}^{{2}}}}\\right)")
            }
        }
    }
}

/// The argument of a trigonometric atom: `m*w*T`, `m*dphi` or `k*pi/M`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Angle {
    /// ωT, the platform angle at the end of the run.
    RateTime,
    /// Δφ, the angle-sensor error (exact model, eq. (14)).
    AngleError,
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
            Angle::AngleError => "dphi".to_string(),
            Angle::PiOver(m) => format!("pi/{m}"),
        }
    }

    pub(crate) fn latex(self) -> String {
        match self {
            Angle::RateTime => "\\omega T".to_string(),
            Angle::AngleError => "\\Delta\\varphi".to_string(),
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

    #[test]
    fn names_round_trip() {
        let vars = [
            Var::Bias(Axis::Z),
            Var::Scale(Axis::Y),
            Var::NonOrthogonality(Axis::Z, Axis::X),
            Var::AngleError,
            Var::Acceleration(Axis::X),
            Var::Rate,
            Var::Time,
            Var::Pi,
            Var::Noise(NoiseParameter::White, Axis::X),
            Var::Noise(NoiseParameter::Instability, Axis::Y),
            Var::Noise(NoiseParameter::CorrelationTime, Axis::Z),
            Var::Noise(NoiseParameter::Walk, Axis::X),
            Var::Noise(NoiseParameter::Decay, Axis::Y),
        ];
        for v in vars {
            assert_eq!(Var::from_name(&v.to_string()), Some(v));
        }
    }

    #[test]
    fn rejects_bad_names() {
        for bad in [
            "D0q", "alpha_xx", "alpha_x", "D2x", "a_", "omega", "t", "N_q", "Nx", "sigma_",
            "tau_xy", "K", "E_",
        ] {
            assert_eq!(Var::from_name(bad), None, "{bad}");
        }
    }

    #[test]
    fn noise_dimensions_have_half_seconds() {
        let n = Var::Noise(NoiseParameter::White, Axis::X).dimension();
        assert_eq!(n.to_string(), "m s^(-3/2)");
        let k = Var::Noise(NoiseParameter::Walk, Axis::Z).dimension();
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
