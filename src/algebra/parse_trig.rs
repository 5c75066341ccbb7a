//! The arguments cos and sin take in the syntax: an integer combination of
//! `w*T` and `dphi`, or a rational multiple of `pi`.

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive};

use crate::algebra::cyclotomic::MAX_PI_DENOMINATOR;
use crate::algebra::expr::Expr;
use crate::algebra::limits::{LimitError, MAX_MULTIPLE};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Var};
use crate::algebra::trig::Func;

/// Splits `m1*w*T + m2*dphi` into its integer multiples: `None` for another
/// argument, an error for a multiple past [`MAX_MULTIPLE`].
pub(crate) fn angle_sum(arg: &Expr) -> Option<Result<(i64, i64), LimitError>> {
    let rate_time = Expr::var(Var::Rate) * Expr::var(Var::Time);
    let angle_error = Expr::var(Var::AngleError);
    let (mut a, mut b) = (BigInt::default(), BigInt::default());
    for (m, c) in arg.terms() {
        let term = Expr::term(c.clone(), m.clone());
        let k = |unit: &Expr| {
            term.checked_div(unit)
                .and_then(|k| k.as_constant())
                .filter(|k| k.denom().is_one())
                .map(|k| k.numer().clone())
        };
        if let Some(k) = k(&rate_time) {
            a += k;
        } else {
            b += k(&angle_error)?;
        }
    }
    // Within ±2^53, so both fit an i64.
    let small = |k: BigInt| match k.to_i64() {
        Some(n) if n.unsigned_abs() <= MAX_MULTIPLE => Ok(n),
        _ => Err(LimitError::Multiple {
            multiple: num_traits::Signed::abs(&k),
        }),
    };
    Some(small(a).and_then(|a| Ok((a, small(b)?))))
}

/// `r·pi` as (k, M) with r = k/M, M the least even denominator, when M is
/// at most [`MAX_PI_DENOMINATOR`]: the atom `cos(k*pi/M)`.
pub(crate) fn pi_multiple(arg: &Expr) -> Option<(i64, u32)> {
    let r = arg.checked_div(&Expr::var(Var::Pi))?.as_constant()?;
    let d = r.denom().to_u32()?;
    let m = if d % 2 == 0 { d } else { d.checked_mul(2)? };
    if m > MAX_PI_DENOMINATOR {
        return None;
    }
    let k = (r * Rational::from_integer(m.into())).to_integer();
    // Reduced mod 2M first, so any integer multiple of π/M is taken.
    let two_m = BigInt::from(2 * m);
    let k = ((k % &two_m) + &two_m) % &two_m;
    Some((k.to_i64()?, m))
}

/// cos or sin of `a·ωT + b·Δφ`, by the angle-sum formulas.
pub(crate) fn trig_of_sum(func: Func, a: i64, b: i64) -> Expr {
    let c = |m, angle| Expr::trig(Func::Cos, m, angle);
    let s = |m, angle| Expr::trig(Func::Sin, m, angle);
    let (x, y) = (Angle::RateTime, Angle::AngleError);
    match func {
        Func::Cos => c(a, x) * c(b, y) - s(a, x) * s(b, y),
        Func::Sin => s(a, x) * c(b, y) + c(a, x) * s(b, y),
    }
}
