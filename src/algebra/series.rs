//! Expansion in powers of the rate ω: the `cos(m*w*T)`, `sin(m*w*T)` atoms
//! replaced by their Taylor series, exactly. The derived errors are entire
//! functions of ω (they are integrals over a finite time), so the negative
//! powers of ω in a closed form cancel in the expansion; what remains is a
//! polynomial in ω whose ω⁰ part is the limit ω → 0.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "w^-2 - w^-2*cos(w*T)".parse().unwrap();
//! assert_eq!(e.rate_to_zero().unwrap().to_string(), "1/2*T^2");
//! ```

use num_bigint::BigInt;
use num_traits::One;

use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::Func;

impl Expr {
    /// The Taylor expansion in ω up to and including ω^`order`, or `None`
    /// when a negative power of ω does not cancel (not analytic at ω = 0).
    pub fn series_in_rate(&self, order: i32) -> Option<Expr> {
        let w = Var::Rate;
        let mut out = Expr::zero();
        for (m, c) in self.terms() {
            let p = m.power(&w);
            let rest = Expr::term(c.clone(), m.clone().with_trig(Angle::RateTime, None));
            let Some(t) = m.trig_of(Angle::RateTime) else {
                if p <= order {
                    out += rest;
                }
                continue;
            };
            // cos(x) = Σ (−1)^j x^(2j)/(2j)!, sin(x) = Σ (−1)^j x^(2j+1)/(2j+1)!,
            // x = m·ω·T; terms up to ω^order overall.
            let start = match t.func {
                Func::Cos => 0,
                Func::Sin => 1,
            };
            let mut n = start;
            let mut factorial = BigInt::one();
            for i in 1..=n {
                factorial *= BigInt::from(i);
            }
            while p + n <= order {
                let sign = if (n - start) % 4 == 0 { 1 } else { -1 };
                // n counts up from 0 or 1: non-negative, so its magnitude is n.
                let power = n.unsigned_abs();
                let k = BigInt::from(t.multiple).pow(power) * BigInt::from(sign);
                let x_n = (Expr::var(Var::Rate) * Expr::var(Var::Time)).pow(power);
                out += &rest * Expr::constant(Rational::new(k, factorial.clone())) * x_n;
                factorial *= BigInt::from((n + 1) * (n + 2));
                n += 2;
            }
        }
        let out = out.filter(|m| m.power(&w) <= order);
        let analytic = out.terms().all(|(m, _)| m.power(&w) >= 0);
        analytic.then_some(out)
    }

    /// The limit ω → 0, `None` if the expression has a pole there.
    pub fn rate_to_zero(&self) -> Option<Expr> {
        Some(self.series_in_rate(0)?.coefficient(&Var::Rate, 0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(s: &str, order: i32) -> String {
        let e: Expr = s.parse().unwrap();
        e.series_in_rate(order)
            .map_or("pole".into(), |x| x.to_string())
    }

    #[test]
    fn expansions() {
        assert_eq!(series("w^-1*sin(w*T)", 2), "T - 1/6*T^3*w^2");
        assert_eq!(series("w^-2 - w^-2*cos(w*T)", 2), "1/2*T^2 - 1/24*T^4*w^2");
        assert_eq!(series("w^-1*cos(2*w*T)", 2), "pole");
        assert_eq!(series("w^-1", 3), "pole");
        assert_eq!(series("sin(3*w*T)", 3), "3*T*w - 9/2*T^3*w^3");
    }
}
