//! Claims: a statement that a quantity the engine derives equals a formula.
//!
//! A claim is written on one line, `target @ assumptions = formula`:
//!
//! ```text
//! dS.M[xx] @ whole, first-order = (D1x + D1z)*T^2/4 - ?kappa*(alpha_xz + alpha_zx)*T/w
//! ```
//!
//! Targets: `dA[i]`, `dV[i]`, `dS[i]` (entries of ΔA_P(t), ΔV_P(T), ΔS_P(T);
//! in `dA` the T stands for t), `dA.M[ij]`, `dV.M[ij]`, `dS.M[ij]` and
//! `dA.b[i]`, `dV.b[i]`, `dS.b[i]` (multiplicative matrix and bias, (18)-(19)), the same with a `static.`
//! prefix for the static INS (4)-(8), each optionally followed by primes for
//! d/dT (`static.dV[x]'`); `dA_O[i]` (13); the transforms `C[ij]` (12),
//! `Ct[ij]` (14), `D[ij]` (16, derived as Cᵀ − C̃ to first order); the model's
//! `K1[ij]`, `K2[ij]`, `K0[i]`, `A[i]` (4), (11); and `int(f)`, `int2(f)`,
//! the first and second integrals from 0 of a signal f written in T;
//! `noise(walk, rotating)[dVx, dSz]`, an entry of the covariance of (ΔV, ΔS)
//! at T under sensor noise ([`Target::Noise`]); `gyro(block).psi[y]`,
//! `gyro(platform, four-stage-180).dS[x]`, the gyro-induced ψ, ΔV, ΔS
//! ([`gyro_target`]); `navigation(rotating).dS[x].D0x`, ψ, δV, δS under
//! the Schuler loop ([`navigation_target`]).
//!
//! Assumptions: `whole` or `any` periods (default `any`), `exact` or
//! `first-order` in Δφ (default `exact`), `paper` or `complete` model
//! (default `paper`), `ideal` (α_ij = 0 and Δφ = 0 in the result), and
//! `isotropic` (the same noise on every axis: the y and z noise symbols
//! of the result written as the x ones).
//!
//! ```
//! use rotmod::paper::claim::ClaimLine;
//! let c: ClaimLine = "dV.b[y] @ whole, first-order = D0y*T".parse().unwrap();
//! assert_eq!(c.derived(Default::default()).unwrap().to_string(), "D0y*T");
//! ```

use std::str::FromStr;

use crate::algebra::expr::Expr;
use crate::algebra::parse::{ParseError, ParseErrorKind};
use crate::algebra::symbol::Axis;
use crate::model::noise::derivation::{NOISE_LABELS, NoisePlatform, NoiseProcess};
use crate::paper::claim::assumptions::Assumptions;
use crate::paper::claim::error::ClaimError;

pub mod assumptions;
pub mod error;
pub mod eval;
pub mod gyro_target;
pub mod navigation_target;

/// Which quantity of the model a claim is about.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// An entry of ΔA, ΔV or ΔS, whole or split, of the rotating or the
    /// static INS, differentiated `derivatives` times in T.
    Error {
        /// The static INS (4)-(8) rather than the rotating one.
        statics: bool,
        /// ΔA, ΔV or ΔS.
        quantity: Quantity,
        /// The whole entry, or its multiplicative or bias part.
        part: Part,
        /// Number of primes: d/dT applied this many times.
        derivatives: u32,
    },
    /// ΔA_O (13), entry i.
    PlatformError(Axis),
    /// An entry of C (12), C̃ (14) or D (16).
    Transform(Transform, Axis, Axis),
    /// K1, K2 entry (4).
    ErrorMatrix(Source, Axis, Axis),
    /// K0 or A_P entry (4), (11).
    ErrorVector(VectorKind, Axis),
    /// `int(f)` (1 time) or `int2(f)` (2 times), from 0.
    Integral(Expr, u32),
    /// `cycle(NAME).dV[i]`, `.dS.M[ij]`, …: the error after one cycle of a
    /// shipped rotation scheme (`scenarios/schemes/NAME.toml`), or one
    /// period T = 2π/ω for continuous rotation; Δφ = 0.
    Cycle {
        /// The scheme's name, e.g. `four-stage-180`.
        scheme: String,
        /// ΔV or ΔS.
        quantity: Quantity,
        /// The whole entry, or its multiplicative or bias part.
        part: Part,
    },
    /// `noise(PROCESS, PLATFORM)[ROW, COL]`: an entry of the covariance of
    /// (ΔV, ΔS) at T under noise, e.g. `noise(walk, rotating)[dVx, dSz]`;
    /// PROCESS `white`, `gm` or `walk`, PLATFORM `static` or `rotating`,
    /// ROW and COL among `dVx` … `dSz`.
    Noise {
        /// The noise process.
        process: NoiseProcess,
        /// The platform.
        platform: NoisePlatform,
        /// Row, 0-based in the order of [`NOISE_LABELS`].
        row: usize,
        /// Column, likewise.
        column: usize,
    },
    /// `gyro(MOUNT).psi[i]`, `gyro(MOUNT, SCHEME).dV[i]`, …: the
    /// gyro-induced ψ, ΔV or ΔS (issue 18).
    Gyro(gyro_target::GyroTarget),
    /// `navigation(rotating).dS[x]`, `navigation(static).dV[z].D0z`, …: ψ,
    /// δV or δS under the Schuler loop (issue 19).
    Navigation(navigation_target::NavigationTarget),
}

/// Which error a [`Target::Error`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// ΔA_P(t), the acceleration error (17), read at t = T.
    Acceleration,
    /// ΔV_P(T), its integral.
    Velocity,
    /// ΔS_P(T), its double integral.
    Position,
}

impl Quantity {
    /// The name in the claim syntax: `dA`, `dV`, `dS`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Acceleration => "dA",
            Quantity::Velocity => "dV",
            Quantity::Position => "dS",
        }
    }

    /// How many times the acceleration error is integrated: 0, 1 or 2.
    pub fn integrations(self) -> i32 {
        match self {
            Quantity::Acceleration => 0,
            Quantity::Velocity => 1,
            Quantity::Position => 2,
        }
    }

    fn from_name(name: &str) -> Option<Quantity> {
        [
            Quantity::Acceleration,
            Quantity::Velocity,
            Quantity::Position,
        ]
        .into_iter()
        .find(|q| q.name() == name)
    }
}

/// Whole vector entry, multiplicative-matrix entry or bias entry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Part {
    /// The whole entry i of the vector.
    Entry(Axis),
    /// Entry ij of the multiplicative matrix M (ΔX = M·A_P + b).
    Matrix(Axis, Axis),
    /// Entry i of the bias b.
    Bias(Axis),
}

/// A transform between the instrument and platform frames.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transform {
    /// C (12), instrument to platform.
    C,
    /// C̃ (14), platform to instrument with the measured angle.
    CTilde,
    /// D (16), Cᵀ − C̃ to first order in Δφ.
    D,
}

/// An error matrix of (4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Source {
    /// K1, scale-factor errors.
    ScaleFactor,
    /// K2, non-orthogonality angles.
    NonOrthogonality,
}

/// A vector of (4) or (11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VectorKind {
    /// K0, the biases.
    Bias,
    /// A_P, the measured acceleration in the instrument frame.
    Acceleration,
}

/// A claim as written: target, assumptions and the printed formula.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimLine {
    /// What the claim is about.
    pub target: Target,
    /// The target as written.
    pub target_text: String,
    /// The conditions it is stated under.
    pub assumptions: Assumptions,
    /// The printed formula.
    pub formula: Expr,
}

/// Characters before byte `at` of `s`.
fn chars_before(s: &str, at: usize) -> usize {
    s[..at].chars().count()
}

/// Byte offset of the trimmed start of `s`.
fn leading(s: &str) -> usize {
    s.len() - s.trim_start().len()
}

fn axis(c: char) -> Option<Axis> {
    Axis::ALL.into_iter().find(|a| a.letter() == c)
}

/// Parses `[i]` or `[ij]`.
fn indices(s: &str) -> Option<Vec<Axis>> {
    let inner = s.strip_prefix('[')?.strip_suffix(']')?;
    inner.chars().map(axis).collect()
}

fn one(ix: &[Axis]) -> Option<Axis> {
    match ix {
        [a] => Some(*a),
        _ => None,
    }
}

fn two(ix: &[Axis]) -> Option<(Axis, Axis)> {
    match ix {
        [a, b] => Some((*a, *b)),
        _ => None,
    }
}

/// Parses a noise claim's target, `(PROCESS, PLATFORM)[ROW, COL]` after
/// `noise` ([`Target::Noise`]).
fn noise_target(rest: &str) -> Option<Target> {
    let (args, ix) = rest.strip_prefix('(')?.split_once(')')?;
    let (process, platform) = args.split_once(',')?;
    let (row, column) = ix
        .trim()
        .strip_prefix('[')?
        .strip_suffix(']')?
        .split_once(',')?;
    let label = |s: &str| NOISE_LABELS.iter().position(|l| *l == s.trim());
    Some(Target::Noise {
        process: NoiseProcess::from_name(process.trim())?,
        platform: NoisePlatform::from_name(platform.trim())?,
        row: label(row)?,
        column: label(column)?,
    })
}

impl FromStr for Target {
    type Err = ClaimError;

    fn from_str(text: &str) -> Result<Target, ClaimError> {
        let bad = || ClaimError::Target(text.to_string());
        let s = text.trim();
        for (prefix, times) in [("int2(", 2), ("int(", 1)] {
            if let Some(inner) = s.strip_prefix(prefix).and_then(|r| r.strip_suffix(')')) {
                let offset = chars_before(text, leading(text) + prefix.len());
                return match inner.parse() {
                    Ok(f) => Ok(Target::Integral(f, times)),
                    Err(e) => Err(ClaimError::Formula(e).within(text, offset)),
                };
            }
        }
        if let Some(rest) = s.strip_prefix("noise") {
            return noise_target(rest).ok_or_else(bad);
        }
        if let Some(rest) = s.strip_prefix("navigation(") {
            return navigation_target::parse(rest)
                .map(Target::Navigation)
                .ok_or_else(bad);
        }
        if let Some(rest) = s.strip_prefix("gyro(") {
            return gyro_target::parse(rest).map(Target::Gyro).ok_or_else(bad);
        }
        if let Some(rest) = s.strip_prefix("cycle(") {
            let (scheme, rest) = rest.split_once(").").ok_or_else(bad)?;
            let Ok(Target::Error {
                statics: false,
                quantity,
                part,
                derivatives: 0,
            }) = rest.parse::<Target>()
            else {
                return Err(bad());
            };
            if quantity == Quantity::Acceleration {
                return Err(bad());
            }
            return Ok(Target::Cycle {
                scheme: scheme.to_string(),
                quantity,
                part,
            });
        }
        let derivatives =
            u32::try_from(s.len() - s.trim_end_matches('\'').len()).map_err(|_| bad())?;
        let s = s.trim_end_matches('\'');
        let open = s.find('[').ok_or_else(bad)?;
        let (name, ix) = (&s[..open], indices(&s[open..]).ok_or_else(bad)?);
        let (statics, name) = match name.strip_prefix("static.") {
            Some(rest) => (true, rest),
            None => (false, name),
        };

        let (base, part) = match name.split_once('.') {
            Some((b, p)) => (b, Some(p)),
            None => (name, None),
        };
        if let Some(q) = Quantity::from_name(base) {
            let part = match part {
                None => Part::Entry(one(&ix).ok_or_else(bad)?),
                Some("M") => {
                    let (i, j) = two(&ix).ok_or_else(bad)?;
                    Part::Matrix(i, j)
                }
                Some("b") => Part::Bias(one(&ix).ok_or_else(bad)?),
                _ => return Err(bad()),
            };
            return Ok(Target::Error {
                statics,
                quantity: q,
                part,
                derivatives,
            });
        }
        if statics || derivatives > 0 || part.is_some() {
            return Err(bad());
        }
        let transform = |t| two(&ix).map(|(i, j)| Target::Transform(t, i, j));
        let target = match name {
            "dA_O" => one(&ix).map(Target::PlatformError),
            "C" => transform(Transform::C),
            "Ct" => transform(Transform::CTilde),
            "D" => transform(Transform::D),
            "K1" => two(&ix).map(|(i, j)| Target::ErrorMatrix(Source::ScaleFactor, i, j)),
            "K2" => two(&ix).map(|(i, j)| Target::ErrorMatrix(Source::NonOrthogonality, i, j)),
            "K0" => one(&ix).map(|i| Target::ErrorVector(VectorKind::Bias, i)),
            "A" => one(&ix).map(|i| Target::ErrorVector(VectorKind::Acceleration, i)),
            _ => None,
        };
        target.ok_or_else(bad)
    }
}

impl FromStr for ClaimLine {
    type Err = ClaimError;

    fn from_str(s: &str) -> Result<ClaimLine, ClaimError> {
        // Only ASCII spaces separate tokens (`trim` takes a no-break space for one).
        let odd = |(_, c): &(usize, char)| c.is_whitespace() && !c.is_ascii();
        if let Some((i, c)) = s.chars().enumerate().find(odd) {
            let (input, reason) = (s.to_string(), ParseErrorKind::NonAscii(c));
            let column = i + 1;
            return Err(ParseError {
                input,
                column,
                reason,
            }
            .into());
        }
        let (lhs, formula) = s
            .split_once('=')
            .ok_or_else(|| ClaimError::Shape(s.to_string()))?;
        let (target_text, assumptions) = match lhs.split_once('@') {
            Some((t, a)) => (t.trim(), a.parse()?),
            None => (lhs.trim(), Assumptions::default()),
        };
        let target = target_text
            .parse()
            .map_err(|e: ClaimError| e.within(s, chars_before(s, leading(s))))?;
        let formula_start = lhs.len() + 1 + leading(formula);
        let formula = formula
            .trim()
            .parse()
            .map_err(|e: ParseError| e.within(s, chars_before(s, formula_start)))?;
        Ok(ClaimLine {
            target,
            target_text: target_text.to_string(),
            assumptions,
            formula,
        })
    }
}
