//! The model's transforms of an expression: the algebra knows nothing of
//! time, rate or angle error; these methods do, because they read `T`, `ω`
//! and `Δφ` as the model defines them (eqs. (14)-(16), (18)-(24)).
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "sin(w*T) + T*cos(dphi)".parse().unwrap();
//! assert_eq!(e.derivative_time().to_string(), "cos(dphi) + w*cos(w*T)");
//! assert_eq!(e.at_whole_periods().to_string(), "T*cos(dphi)");
//! assert_eq!(e.first_order_in_angle_error().to_string(), "sin(w*T) + T");
//! ```

use num_bigint::BigInt;

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::{Func, Trig};
use crate::model::symbols::{angle_error, angle_error_argument};

impl Expr {
    /// d/dT, with the chain rule on the `w*T` and `w_s*T` atoms.
    pub fn derivative_time(&self) -> Expr {
        self.map_terms(|m, c| {
            let p = m.power(&Var::Time);
            let mut out = Expr::zero();
            if p != 0 {
                let k = c * Rational::from_integer(BigInt::from(p));
                out.add_term(k, m.clone().with_power(Var::Time, p - 1));
            }
            for (angle, rate) in [
                (Angle::RateTime, Var::Rate),
                (Angle::SchulerTime, Var::SchulerRate),
            ] {
                let Some(t) = m.trig_of(angle) else {
                    continue;
                };
                let rest = Expr::term(c.clone(), m.clone().with_trig(angle, None));
                let k = Rational::from_integer(BigInt::from(t.multiple));
                let (sign, func) = match t.func {
                    Func::Cos => (-k, Func::Sin),
                    Func::Sin => (k, Func::Cos),
                };
                let atom = Some(Trig { func, ..t });
                let d = Expr::term(sign, Monomial::default().with_trig(angle, atom));
                out += rest * d * Expr::var(rate);
            }
            out
        })
    }

    /// The value at T a whole number of periods, T = n·2π/ω: cos(mωT) = 1,
    /// sin(mωT) = 0, while T itself stays a symbol (the paper's (18)-(24)).
    pub fn at_whole_periods(&self) -> Expr {
        self.map_terms(|m, c| match m.trig_of(Angle::RateTime) {
            Some(Trig {
                func: Func::Sin, ..
            }) => Expr::zero(),
            _ => Expr::term(c.clone(), m.clone().with_trig(Angle::RateTime, None)),
        })
    }

    /// Expansion to first order in Δφ: cos(mΔφ) → 1, sin(mΔφ) → mΔφ, and
    /// every term of degree ≥ 2 in Δφ dropped.
    pub fn first_order_in_angle_error(&self) -> Expr {
        let expanded = self.map_terms(|m, c| {
            let rest = Expr::term(c.clone(), m.clone().with_trig(angle_error_argument(), None));
            match m.trig_of(angle_error_argument()) {
                None => rest,
                Some(Trig {
                    func: Func::Cos, ..
                }) => rest,
                Some(Trig {
                    func: Func::Sin,
                    multiple,
                }) => {
                    rest * Expr::constant(Rational::from_integer(BigInt::from(multiple)))
                        * Expr::var(angle_error())
                }
            }
        });
        expanded.filter(|m| m.power(&angle_error()) <= 1)
    }

    /// Part of order `order` in Δφ (its power in each term).
    pub fn order_in_angle_error(&self, order: i32) -> Expr {
        self.filter(|m| m.power(&angle_error()) == order)
    }
}
