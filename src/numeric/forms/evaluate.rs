//! Numerical evaluation of closed forms, stable as ω → 0 and for large ωT.
//!
//! A closed form such as `(1 − cos ωT)/ω²` loses every digit to cancellation
//! when ωT is small. [`Stable`] keeps two exact forms of an expression: the
//! closed form itself, used when |ωT| ≥ 1 (there its terms are at most a few
//! times larger than their sum, since ω appears to at most the power −2),
//! and its Taylor series in ω to order [`SERIES_ORDER`], used when
//! |ωT| < 1, where the truncation error is below 1/(SERIES_ORDER+1)! ≈ 6e-26
//! of the leading term. At ω = 0 the series is the exact limit, so a static
//! platform needs no special case.
//!
//! ```
//! use rotmod::numeric::forms::evaluate::Stable;
//! use rotmod::algebra::expr::Expr;
//! use rotmod::algebra::symbol::Var;
//! let e: Expr = "w^-2 - w^-2*cos(w*T)".parse().unwrap();
//! let s: Stable = Stable::new(&e);
//! let at = |w: f64| s.eval(&|v: &Var| match v { Var::Rate => Some(w), Var::Time => Some(2.0), _ => None });
//! assert_eq!(at(0.0), Some(2.0));
//! // 1e-9 rad/s: the closed form alone gives 0 or garbage; the series gives T²/2.
//! assert!((at(1e-9).unwrap() - 2.0).abs() < 1e-15);
//! ```

use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::{Func, Trig};
use crate::numeric::real::scalar::Real;

/// Order of the Taylor series in ω used when |ωT| < 1.
pub const SERIES_ORDER: i32 = 24;

/// A multiple of a cos/sin atom as f64: exact, since the parser keeps
/// multiples at most 2^53 (`MAX_MULTIPLE`).
#[allow(clippy::cast_precision_loss)] // exact up to 2^53, see above
fn multiple_f64(m: u64) -> f64 {
    m as f64
}

/// The value of the atom `func(k·π/M)`: its argument is at most π/2 in the
/// basis, so cos and sin are accurate to their last digit.
fn pi_atom<R: Real>(angle: Angle, atom: Trig) -> R {
    let Angle::PiOver(m) = angle else {
        unreachable!("called for pi atoms only")
    };
    let x = R::from_rational(&Rational::new(
        num_bigint::BigInt::from(atom.multiple),
        num_bigint::BigInt::from(m),
    )) * R::pi();
    match atom.func {
        Func::Cos => x.cos(),
        Func::Sin => x.sin(),
    }
}

/// Evaluates `e` term by term; `None` when a variable has no value.
pub fn eval_direct<R: Real>(e: &Expr, value: &dyn Fn(&Var) -> Option<R>) -> Option<R> {
    let mut sum = R::from_f64(0.0);
    for (m, c) in e.terms() {
        let mut t = R::from_rational(c);
        let mut zero = false;
        for (v, p) in m.powers() {
            let x = value(v)?;
            // As in `Compiled::eval`: a positive power of 0 is 0.
            zero |= p > 0 && x == R::from_f64(0.0);
            t = t * x.powi(p);
        }
        if zero {
            continue;
        }
        for (angle, atom) in m.trig() {
            let k = R::from_f64(multiple_f64(atom.multiple));
            let x = match angle {
                Angle::RateTime => R::phase(value(&Var::Rate)?, value(&Var::Time)?, k),
                Angle::SchulerTime => R::phase(value(&Var::SchulerRate)?, value(&Var::Time)?, k),
                Angle::Symbol(s) => value(&Var::Symbol(s))? * k,
                Angle::PiOver(_) => {
                    t = t * pi_atom(angle, atom);
                    continue;
                }
            };
            t = t * match atom.func {
                Func::Cos => x.cos(),
                Func::Sin => x.sin(),
            };
        }
        sum = sum + t;
    }
    Some(sum)
}

/// One term, its coefficient converted once: `c · Π value(v)^p · Π trig`.
#[derive(Clone, Debug)]
struct CompiledTerm<R> {
    coefficient: R,
    powers: Vec<(usize, i32)>,
    /// Each atom: its angle, the number of its angle symbol's variable
    /// (of ω_s for ω_sT; unused for ωT), its function and its multiple.
    trig: Vec<(Angle, usize, Func, R)>,
}

/// An expression with its coefficients in `R` and its variables numbered,
/// for evaluation at many points.
#[derive(Clone, Debug)]
pub struct Compiled<R> {
    vars: Vec<Var>,
    terms: Vec<CompiledTerm<R>>,
}

impl<R: Real> Compiled<R> {
    /// Compiles `e`: converts its coefficients to `R` and numbers its variables.
    pub fn new(e: &Expr) -> Compiled<R> {
        let mut vars: Vec<Var> = vec![Var::Rate, Var::Time];
        let mut index = |v: &Var| match vars.iter().position(|x| x == v) {
            Some(i) => i,
            None => {
                vars.push(v.clone());
                vars.len() - 1
            }
        };
        let terms = e
            .terms()
            .map(|(m, c)| CompiledTerm {
                // A cos(k*pi/M) atom is a number: folded in once.
                coefficient: m
                    .trig()
                    .filter(|(a, _)| matches!(a, Angle::PiOver(_)))
                    .fold(R::from_rational(c), |x, (a, t)| x * pi_atom(a, t)),
                powers: m.powers().map(|(v, p)| (index(v), p)).collect(),
                trig: m
                    .trig()
                    .filter(|(a, _)| !matches!(a, Angle::PiOver(_)))
                    .map(|(a, t)| {
                        let symbol = match a {
                            Angle::Symbol(s) => index(&Var::Symbol(s)),
                            Angle::SchulerTime => index(&Var::SchulerRate),
                            _ => 0,
                        };
                        (a, symbol, t.func, R::from_f64(multiple_f64(t.multiple)))
                    })
                    .collect(),
            })
            .collect();
        Compiled { vars, terms }
    }

    /// The value; `None` when a variable it needs has no value.
    pub fn eval(&self, value: &dyn Fn(&Var) -> Option<R>) -> Option<R> {
        self.sum(value, false).map(|(sum, _)| sum)
    }

    /// The value and a bound of its rounding error: the terms' magnitudes
    /// summed, times the unit roundoff, times the operations a term takes
    /// (its factors and its place in the sum). A form whose terms cancel
    /// (A_P's terms of the complete model at large T) has a bound many
    /// times its value, where the value has lost its digits.
    pub fn eval_with_rounding(&self, value: &dyn Fn(&Var) -> Option<R>) -> Option<(R, R)> {
        let (sum, magnitude) = self.sum(value, true)?;
        // A term's rounding: its coefficient, a multiplication per unit of
        // each power (`powi` multiplies), and an argument and a cos or sin
        // per atom; the sum's: one per term.
        let factors = self
            .terms
            .iter()
            .map(|t| {
                1 + t
                    .powers
                    .iter()
                    .map(|&(_, p)| p.unsigned_abs() as usize)
                    .sum::<usize>()
                    + 2 * t.trig.len()
            })
            .max()
            .unwrap_or(0);
        let operations = self.terms.len() + factors;
        #[allow(clippy::cast_precision_loss)] // a count of terms, far below 2^53
        let operations = operations as f64;
        Some((sum, magnitude * R::from_f64(operations * R::UNIT_ROUNDOFF)))
    }

    /// The sum of the terms and, when asked, of their magnitudes.
    fn sum(&self, value: &dyn Fn(&Var) -> Option<R>, magnitude: bool) -> Option<(R, R)> {
        let values: Vec<Option<R>> = self.vars.iter().map(value).collect();
        let rate_time = match (values[0], values[1]) {
            (Some(w), Some(t)) => Some(w * t),
            _ => None,
        };
        let mut sum = R::from_f64(0.0);
        let mut size = R::from_f64(0.0);
        'terms: for term in &self.terms {
            let mut t = term.coefficient;
            for &(i, p) in &term.powers {
                let x = values[i]?;
                // A positive power of an exact 0 makes the term 0, whatever
                // the other factors: ω = 0 with T^30 past f64 is 0, not
                // 0·inf = NaN (static runs past 7e11 s, a hostile try).
                if p > 0 && x == R::from_f64(0.0) {
                    continue 'terms;
                }
                t = t * x.powi(p);
            }
            for &(angle, symbol, func, k) in &term.trig {
                let x = match angle {
                    Angle::RateTime => {
                        rate_time?;
                        R::phase(values[0]?, values[1]?, k)
                    }
                    Angle::Symbol(_) => values[symbol]? * k,
                    Angle::SchulerTime => R::phase(values[symbol]?, values[1]?, k),
                    Angle::PiOver(_) => unreachable!("folded into the coefficient"),
                };
                t = t * match func {
                    Func::Cos => x.cos(),
                    Func::Sin => x.sin(),
                };
            }
            sum = sum + t;
            if magnitude {
                size = size + t.abs();
            }
        }
        Some((sum, size))
    }
}

/// An expression prepared for stable evaluation in `R`. See the module docs.
/// The series is expanded on first need, since most evaluations are at
/// |ωT| ≥ 1.
#[derive(Clone, Debug)]
pub struct Stable<R = f64> {
    closed: Expr,
    closed_compiled: Compiled<R>,
    series: std::sync::OnceLock<Option<(Expr, Compiled<R>)>>,
}

impl<R: Real> Stable<R> {
    /// Prepares `e`.
    pub fn new(e: &Expr) -> Stable<R> {
        Stable {
            closed_compiled: Compiled::new(e),
            closed: e.clone(),
            series: std::sync::OnceLock::new(),
        }
    }

    fn series_forms(&self) -> Option<&(Expr, Compiled<R>)> {
        self.series
            .get_or_init(|| {
                let series = self.closed.series_in_rate(SERIES_ORDER)?;
                let compiled = Compiled::new(&series);
                Some((series, compiled))
            })
            .as_ref()
    }

    /// The value as [`Stable::eval`] gives it, and the bound of its
    /// rounding error ([`Compiled::eval_with_rounding`]).
    pub fn eval_with_rounding(&self, value: &dyn Fn(&Var) -> Option<R>) -> Option<(R, R)> {
        let small = match (value(&Var::Rate), value(&Var::Time)) {
            (Some(w), Some(t)) => (w * t).abs() < R::from_f64(1.0),
            _ => false,
        };
        match small.then(|| self.series_forms()).flatten() {
            Some((_, series)) => series.eval_with_rounding(value),
            None => self.closed_compiled.eval_with_rounding(value),
        }
    }

    /// The closed form.
    pub fn closed(&self) -> &Expr {
        &self.closed
    }

    /// The Taylor series in ω (exact), `None` for a closed form with a pole
    /// at ω = 0.
    pub fn series(&self) -> Option<&Expr> {
        self.series_forms().map(|(e, _)| e)
    }

    /// The value, from the series when |ωT| < 1 and from the closed form
    /// otherwise. `None` when a variable has no value, or at ω = 0 for an
    /// expression with a pole there.
    pub fn eval(&self, value: &dyn Fn(&Var) -> Option<R>) -> Option<R> {
        let small = match (value(&Var::Rate), value(&Var::Time)) {
            (Some(w), Some(t)) => (w * t).abs() < R::from_f64(1.0),
            _ => false,
        };
        match small.then(|| self.series_forms()).flatten() {
            Some((_, series)) => series.eval(value),
            None => self.closed_compiled.eval(value),
        }
    }
}

/// The closed forms ΔV(T), ΔS(T) of a derivation, prepared for evaluation.
#[derive(Clone, Debug)]
pub struct ClosedForms<R = f64> {
    velocity: [Stable<R>; 3],
    position: [Stable<R>; 3],
}

impl<R: Real> ClosedForms<R> {
    /// Prepares the general-T forms of `d` (its values at t = T).
    pub fn new(d: &crate::model::derivation::Derivation) -> ClosedForms<R> {
        let prepare = |v: &nalgebra::Vector3<crate::model::signal::Signal>| {
            [0, 1, 2].map(|i| Stable::new(&v[i].at_time()))
        };
        ClosedForms {
            velocity: prepare(&d.velocity),
            position: prepare(&d.position),
        }
    }

    /// ΔV(T) and ΔS(T), x y z, for the given values (T among them).
    pub fn eval(&self, value: &dyn Fn(&Var) -> Option<R>) -> Option<([R; 3], [R; 3])> {
        let each = |forms: &[Stable<R>; 3]| -> Option<[R; 3]> {
            Some([
                forms[0].eval(value)?,
                forms[1].eval(value)?,
                forms[2].eval(value)?,
            ])
        };
        Some((each(&self.velocity)?, each(&self.position)?))
    }

    /// The prepared form of ΔV (`position = false`) or ΔS along `axis`.
    pub fn form(&self, position: bool, axis: usize) -> &Stable<R> {
        if position {
            &self.position[axis]
        } else {
            &self.velocity[axis]
        }
    }

    /// The prepared forms of ΔV (x y z) then ΔS (x y z).
    pub fn forms(&self) -> impl Iterator<Item = &Stable<R>> {
        self.velocity.iter().chain(&self.position)
    }
}
