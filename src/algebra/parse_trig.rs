//! The arguments cos and sin take in the syntax: an integer combination of
//! `w*T`, `w_s*T` and the declared angle symbols (`dphi`), or a rational
//! multiple of `pi`.

use num_bigint::BigInt;
use num_traits::{One, ToPrimitive};

use crate::algebra::cyclotomic::MAX_PI_DENOMINATOR;
use crate::algebra::expr::Expr;
use crate::algebra::limits::{LimitError, MAX_MULTIPLE};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, Symbol, SymbolKind, Var};
use crate::algebra::trig::Func;

/// An argument of cos or sin as the integer multiples of `w*T`, of
/// `w_s*T` and of the angle symbols it adds up.
pub(crate) type Multiples = (i64, i64, Vec<(i64, Symbol)>);

/// The integer multiples of `w*T` and of each angle symbol (of a kind in
/// `angles`) that `arg` adds up: `None` for another argument, an error
/// for a multiple past [`MAX_MULTIPLE`].
pub(crate) fn angle_sum(
    arg: &Expr,
    angles: &[&'static SymbolKind],
) -> Option<Result<Multiples, LimitError>> {
    let rate_time = Expr::var(Var::Rate) * Expr::var(Var::Time);
    let schuler_time = Expr::var(Var::SchulerRate) * Expr::var(Var::Time);
    let mut a = BigInt::default();
    let mut schuler = BigInt::default();
    let mut others: Vec<(BigInt, Symbol)> = Vec::new();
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
            continue;
        }
        if let Some(k) = k(&schuler_time) {
            schuler += k;
            continue;
        }
        // A term of degree one in a single angle symbol.
        let mut powers = m.powers();
        let symbol = match (powers.next(), powers.next(), m.trig().next()) {
            (Some((Var::Symbol(s), 1)), None, None) if angles.contains(&s.kind) => *s,
            _ => return None,
        };
        let k = k(&Expr::var(Var::Symbol(symbol)))?;
        match others.iter_mut().find(|(_, s)| *s == symbol) {
            Some((b, _)) => *b += k,
            None => others.push((k, symbol)),
        }
    }
    // Within ±2^53, so both fit an i64.
    let small = |k: BigInt| match k.to_i64() {
        Some(n) if n.unsigned_abs() <= MAX_MULTIPLE => Ok(n),
        _ => Err(LimitError::Multiple {
            multiple: num_traits::Signed::abs(&k),
        }),
    };
    let multiples = (|| {
        let a = small(a)?;
        let schuler = small(schuler)?;
        let others = others
            .into_iter()
            .map(|(b, s)| Ok((small(b)?, s)))
            .collect::<Result<Vec<_>, LimitError>>()?;
        Ok((a, schuler, others))
    })();
    Some(multiples)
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

/// cos or sin of `a·ωT + a_s·ω_sT + Σ b·s` (s an angle symbol), by the
/// angle-sum formulas.
pub(crate) fn trig_of_sum(func: Func, a: i64, schuler: i64, others: &[(i64, Symbol)]) -> Expr {
    let c = |m, angle| Expr::trig(Func::Cos, m, angle);
    let s = |m, angle| Expr::trig(Func::Sin, m, angle);
    let x = Angle::RateTime;
    let (mut cos, mut sin) = (c(a, x), s(a, x));
    let angles = std::iter::once((schuler, Angle::SchulerTime))
        .chain(others.iter().map(|&(b, symbol)| (b, Angle::Symbol(symbol))));
    for (b, y) in angles {
        (cos, sin) = (
            cos.clone() * c(b, y) - sin.clone() * s(b, y),
            sin * c(b, y) + cos * s(b, y),
        );
    }
    match func {
        Func::Cos => cos,
        Func::Sin => sin,
    }
}
