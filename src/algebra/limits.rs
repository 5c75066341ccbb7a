//! The limits of what the parser accepts, and the checked products and
//! powers it builds expressions with.
//!
//! The symbolic core is exact and its ring operations cannot fail, so what
//! could make them overflow or run for hours is refused where input enters,
//! with an error that names the limit:
//!
//! - a symbol's power is at most [`MAX_POWER`] in absolute value;
//! - a cos/sin multiple is at most [`MAX_MULTIPLE`];
//! - `^n` on anything but a single symbol product is at most
//!   [`MAX_EXPANDED_EXPONENT`];
//! - a product expands into at most [`MAX_TERMS`] term products;
//! - a number, and the numerator and denominator of a coefficient, have at
//!   most [`MAX_DIGITS`] digits (so that what is printed parses back);
//! - parentheses, cos/sin and signs nest at most [`MAX_DEPTH`] deep.
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! assert!("dphi^1000000".parse::<Expr>().is_ok());
//! let e = "dphi^100000000".parse::<Expr>().unwrap_err();
//! assert!(e.to_string().contains("past the limit of 1000000"), "{e}");
//! ```

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;

/// The largest |power| of a symbol in a parsed expression. Far beyond any
/// formula, and small enough that the sums of powers made by products,
/// quotients and dimensions of parsed expressions stay far inside `i32`.
pub const MAX_POWER: i32 = 1_000_000;

/// The largest multiple m of a parsed `cos(m*w*T)` or `sin(m*dphi)`: 2^53,
/// the largest integer up to which every integer is exact in f64, so that
/// the numeric evaluation reads the multiple exactly. Products of parsed
/// atoms add multiples and stay far inside the `u64` of [`Trig`](crate::algebra::trig::Trig).
pub const MAX_MULTIPLE: u64 = 1 << 53;

/// The largest n in `base^n` when the base is a sum, holds cos/sin, or has a
/// coefficient other than ±1: the power is then expanded, and its size
/// grows with n. A single product of symbols (`dphi`, `T/w`) may be raised
/// to any power that keeps within [`MAX_POWER`], at once.
pub const MAX_EXPANDED_EXPONENT: u32 = 100;

/// The largest number of term-by-term products in one product of two
/// parsed expressions (a 300-term sum squared is 90 000).
pub const MAX_TERMS: usize = 100_000;

/// The most digits in a number, before or after its decimal point, and in
/// the numerator or denominator of a coefficient the parser computes.
pub const MAX_DIGITS: usize = 1000;

/// The deepest nesting of parentheses, cos/sin and signs.
pub const MAX_DEPTH: usize = 200;

/// An input past one of the parser's limits.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LimitError {
    /// A symbol's power past [`MAX_POWER`].
    #[error("the power {power} of `{var}` is past the limit of {MAX_POWER}")]
    Power {
        /// The symbol.
        var: Var,
        /// The power it would have.
        power: BigInt,
    },
    /// A cos/sin multiple past [`MAX_MULTIPLE`].
    #[error("the multiple {multiple} of cos/sin is past the limit of 2^53 = {MAX_MULTIPLE}")]
    Multiple {
        /// The multiple.
        multiple: BigInt,
    },
    /// `^n` on an expanded base with n past [`MAX_EXPANDED_EXPONENT`].
    #[error(
        "the exponent {exponent} is past the limit of {MAX_EXPANDED_EXPONENT} for `{base}`, which is expanded (a sum, a cos/sin or a coefficient other than 1)"
    )]
    Exponent {
        /// The exponent.
        exponent: BigInt,
        /// The base.
        base: Expr,
    },
    /// A product past [`MAX_TERMS`] term products.
    #[error("the product has {products} term-by-term products, past the limit of {MAX_TERMS}")]
    Terms {
        /// Terms of the left factor times terms of the right.
        products: usize,
    },
    /// A number past [`MAX_DIGITS`] digits.
    #[error("a number of {digits} digits is past the limit of {MAX_DIGITS}")]
    Digits {
        /// Its number of digits.
        digits: usize,
    },
    /// A computed coefficient past [`MAX_DIGITS`] digits.
    #[error("a coefficient with {digits} digits is past the limit of {MAX_DIGITS}")]
    Coefficient {
        /// The digits of its numerator or denominator.
        digits: usize,
    },
    /// Nesting past [`MAX_DEPTH`].
    #[error("parentheses, cos/sin and signs nest past the limit of {MAX_DEPTH}")]
    Depth,
}

/// The decimal digits of `n` when there may be more than [`MAX_DIGITS`]:
/// 3321 bits hold at most 1000 digits (2^3321 < 10^1000).
fn too_many_digits(n: &BigInt) -> Option<usize> {
    if n.bits() <= 3321 {
        return None;
    }
    let digits = n.magnitude().to_string().len();
    (digits > MAX_DIGITS).then_some(digits)
}

/// Checks that every power, multiple and coefficient of `e` is within the
/// limits.
pub(crate) fn within_limits(e: &Expr) -> Result<(), LimitError> {
    for (m, c) in e.terms() {
        if let Some(digits) = too_many_digits(c.numer()).or_else(|| too_many_digits(c.denom())) {
            return Err(LimitError::Coefficient { digits });
        }
        if let Some((var, power)) = m.powers().find(|(_, p)| p.abs() > MAX_POWER) {
            return Err(LimitError::Power {
                var: var.clone(),
                power: power.into(),
            });
        }
        if let Some((_, t)) = m.trig().find(|(_, t)| t.multiple > MAX_MULTIPLE) {
            return Err(LimitError::Multiple {
                multiple: t.multiple.into(),
            });
        }
    }
    Ok(())
}

/// `a·b`, refused past [`MAX_TERMS`] term products or when the result
/// leaves the limits. Both factors must be within the limits.
pub(crate) fn checked_mul(a: &Expr, b: &Expr) -> Result<Expr, LimitError> {
    // A product of two cos(k*pi/M) atoms is two atoms by product-to-sum,
    // each expanded back into the field's basis: up to 2·(its dimension)
    // terms, so such a product counts that many (a claim of (cos(pi/180) +
    // cos(pi/90))^60 terms took 1.8 s each, found by a hostile try).
    let field = match (a.pi_field(), b.pi_field()) {
        (Some(x), Some(y)) => Some(num_integer::lcm(x, y)),
        (x, y) => x.or(y),
    };
    let per_product = field.map_or(1, |m| {
        if m > crate::algebra::cyclotomic::MAX_PI_DENOMINATOR {
            // Two fields with no common one stay apart (cheap); the parser
            // refuses the expression at its end.
            1
        } else {
            2 * (1 + crate::algebra::cyclotomic::pi_field_basis(m).len())
        }
    });
    let products = a.len().saturating_mul(b.len()).saturating_mul(per_product);
    if products > MAX_TERMS {
        return Err(LimitError::Terms { products });
    }
    let product = a * b;
    within_limits(&product)?;
    Ok(product)
}

/// `base^n` for a base within the limits: at once for a product of symbols
/// with coefficient ±1, expanded by repeated squaring (each product
/// checked) up to [`MAX_EXPANDED_EXPONENT`] otherwise.
pub(crate) fn checked_pow(base: &Expr, n: &BigInt) -> Result<Expr, LimitError> {
    if n.is_zero() {
        return Ok(Expr::one());
    }
    if base.is_empty() {
        return Ok(Expr::zero());
    }
    if let Some((m, c)) = base.as_term()
        && m.trig().next().is_none()
        && c.numer().abs().is_one()
        && c.denom().is_one()
    {
        for (var, p) in m.powers() {
            let power = BigInt::from(p) * n;
            if power.abs() > BigInt::from(MAX_POWER) {
                return Err(LimitError::Power {
                    var: var.clone(),
                    power,
                });
            }
        }
        // Within MAX_POWER, so n fits; (−1)^n for a bare sign.
        let Some(n) = n.to_u32() else {
            let even = (n % 2u32).is_zero();
            return Ok(if even { base * base } else { base.clone() });
        };
        return Ok(base.pow(n));
    }
    let exponent = n
        .to_u32()
        .filter(|k| *k <= MAX_EXPANDED_EXPONENT)
        .ok_or_else(|| LimitError::Exponent {
            exponent: n.clone(),
            base: base.clone(),
        })?;
    let (mut result, mut square, mut k) = (Expr::one(), base.clone(), exponent);
    while k > 0 {
        if k & 1 == 1 {
            result = checked_mul(&result, &square)?;
        }
        k >>= 1;
        if k > 0 {
            square = checked_mul(&square, &square)?;
        }
    }
    Ok(result)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Result<Expr, String> {
        s.parse::<Expr>().map_err(|e| e.to_string())
    }

    #[test]
    fn a_symbol_is_raised_at_once_up_to_the_limit() {
        assert_eq!(p("dphi^1000000").unwrap().to_string(), "dphi^1000000");
        assert_eq!(
            p("(T/w)^-1000000").unwrap().to_string(),
            "T^-1000000*w^1000000"
        );
        assert_eq!(p("(-1)^123456789012345678901").unwrap().to_string(), "-1");
        let err = p("dphi^1000001").unwrap_err();
        assert!(
            err.contains("the power 1000001 of `dphi` is past the limit of 1000000"),
            "{err}"
        );
        let err = p("T^1000000*T").unwrap_err();
        assert!(err.contains("the power 1000001 of `T`"), "{err}");
        let err = p("w^99999999999999999999999").unwrap_err();
        assert!(err.contains("past the limit of 1000000"), "{err}");
    }

    #[test]
    fn an_expanded_power_stops_at_its_limit() {
        assert!(p("(D0x + D0z)^100").is_ok());
        assert!(p("cos(w*T)^100").is_ok());
        assert!(p("(2*T)^100").is_ok());
        let err = p("(D0x + D0z)^101").unwrap_err();
        assert!(
            err.contains("the exponent 101 is past the limit of 100"),
            "{err}"
        );
        let err = p("cos(w*T)^100000000").unwrap_err();
        assert!(
            err.contains("the exponent 100000000 is past the limit"),
            "{err}"
        );
    }

    #[test]
    fn a_product_too_large_to_expand_is_refused() {
        // (a + b + c + d + e + f)^100 would have 96 560 646 terms.
        let err = p("(D0x + D0y + D0z + D1x + D1y + D1z)^100").unwrap_err();
        assert!(
            err.contains("term-by-term products, past the limit of 100000"),
            "{err}"
        );
    }

    #[test]
    fn multiples_are_exact_up_to_the_limit() {
        let e = p("cos(4294967297*w*T)").unwrap();
        assert_eq!(e.to_string(), "cos(4294967297*w*T)");
        assert_ne!(e, p("cos(w*T)").unwrap());
        assert!(p("sin(9007199254740992*dphi)").is_ok());
        let err = p("sin(9007199254740993*dphi)").unwrap_err();
        assert!(
            err.contains("the multiple 9007199254740993 of cos/sin is past the limit of 2^53"),
            "{err}"
        );
        // A product of atoms that adds multiples past the limit.
        let err = p("cos(9007199254740992*w*T)*cos(w*T)").unwrap_err();
        assert!(err.contains("the multiple 9007199254740993"), "{err}");
    }

    #[test]
    fn numbers_and_nesting_are_bounded() {
        let long = "1".repeat(MAX_DIGITS + 1);
        let err = p(&long).unwrap_err();
        assert!(
            err.contains("a number of 1001 digits is past the limit of 1000"),
            "{err}"
        );
        let deep = format!(
            "{}T{}",
            "(".repeat(MAX_DEPTH + 1),
            ")".repeat(MAX_DEPTH + 1)
        );
        let err = p(&deep).unwrap_err();
        assert!(err.contains("nest past the limit of 200"), "{err}");
        assert!(p(&format!("{}T", "-".repeat(MAX_DEPTH + 1))).is_err());
        let ok = format!("{}T{}", "(".repeat(50), ")".repeat(50));
        assert_eq!(p(&ok).unwrap().to_string(), "T");
    }
}
