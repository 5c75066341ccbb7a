//! Parser for the ASCII expression syntax that `Display` prints.
//!
//! Grammar: sums and differences of products and quotients of powers;
//! integers and decimals are exact (`0.5` is 1/2); `^` takes an integer
//! (`w^-1`); division is by a single term only (a monomial), since
//! expressions are polynomials; `cos(...)`/`sin(...)` take `m*w*T` or
//! `m*dphi` or a sum of such (`cos(w*T + dphi)`, expanded by the angle-sum
//! formulas), with integer multiples; an explicit unknown is `?name`.
//! Spaces and tabs separate tokens; any other character outside the
//! grammar, a non-ASCII one included, is an error at its column (counted in
//! characters, from 1). What could overflow or expand without bound is
//! refused past the limits of [`limits`].
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "(D1x + D1z)*T/2 - ?kappa*T/w".parse().unwrap();
//! assert_eq!(e.to_string(), "1/2*D1x*T + 1/2*D1z*T - T*w^-1*?kappa");
//! assert!("D1q*T".parse::<Expr>().is_err());
//! ```

use num_bigint::BigInt;

use crate::algebra::cyclotomic::MAX_PI_DENOMINATOR;
use crate::algebra::expr::Expr;
use crate::algebra::limits::{self, LimitError, MAX_DEPTH, MAX_DIGITS};
use crate::algebra::parse_trig::{angle_sum, pi_multiple, trig_of_sum};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Angle, SymbolKind, Var};
use crate::algebra::trig::Func;

/// Why a string is not an expression, and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("cannot parse `{input}` at column {column}: {reason}")]
pub struct ParseError {
    /// The whole string that was being parsed.
    pub input: String,
    /// 1-based column, in characters, where parsing failed.
    pub column: usize,
    /// What was wrong there (part of the message, not a separate cause).
    pub reason: ParseErrorKind,
}

/// What was wrong at the column of a [`ParseError`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseErrorKind {
    /// A character the grammar has no place for here.
    #[error("unexpected `{0}`")]
    Unexpected(char),
    /// A character outside ASCII: the syntax is ASCII only.
    #[error(
        "unexpected non-ASCII character U+{:04X} (the syntax is ASCII: a pasted no-break space, minus or times sign?)",
        u32::from(*.0)
    )]
    NonAscii(char),
    /// The input ended inside an expression.
    #[error("unexpected end of input")]
    End,
    /// A complete expression followed by more input.
    #[error("unexpected trailing input")]
    Trailing,
    /// An exponent or multiple is not an integer.
    #[error("expected an integer")]
    Integer,
    /// A decimal point without digits after it.
    #[error("expected digits after the decimal point")]
    Fraction,
    /// A missing closing parenthesis.
    #[error("expected `)`")]
    Close,
    /// cos or sin without its parenthesis.
    #[error("expected `(` after cos/sin")]
    Open,
    /// `?` without a name.
    #[error("expected the name of an unknown after `?`")]
    UnknownName,
    /// A name that is not a symbol of the model.
    #[error("unknown symbol `{0}` (write an unknown as `?{0}`)")]
    Symbol(String),
    /// Division by a sum or by an atom.
    #[error("can only divide by a single term without cos/sin, not `{0}`")]
    Divisor(Expr),
    /// A negative power of a sum or an atom.
    #[error("cannot raise `{0}` to a negative power")]
    NegativePower(Expr),
    /// cos/sin of something else than an integer combination of `w*T`
    /// and the angle symbols (`m*w*T + n*dphi`), or `k*pi/M`.
    #[error(
        "cos/sin take an integer combination of {angles}, or a rational multiple k*pi/M of pi with an even M at most {MAX_PI_DENOMINATOR}, not `{argument}`"
    )]
    TrigArgument {
        /// The argument given.
        argument: Expr,
        /// The angles it may combine, as the message lists them
        /// (`` `w*T` and `dphi` ``).
        angles: String,
    },
    /// Atoms `cos(k*pi/M)` whose common field is past the limit.
    #[error(
        "the atoms cos(k*pi/M) of this expression have no common M at most {MAX_PI_DENOMINATOR}"
    )]
    PiField,
    /// Past one of the parser's limits.
    #[error(transparent)]
    Limit(#[from] LimitError),
}

impl ParseError {
    /// The same error read as part of a longer text: `input` with the parsed
    /// string starting `offset` characters into it.
    pub(crate) fn within(self, input: &str, offset: usize) -> ParseError {
        ParseError {
            input: input.to_string(),
            column: self.column + offset,
            reason: self.reason,
        }
    }
}

struct Parser<'a> {
    input: &'a str,
    /// The kinds of symbol a name may spell.
    kinds: &'a [&'static SymbolKind],
    /// Byte offset, always at a character boundary.
    pos: usize,
    depth: usize,
}

type Parsed<T> = Result<T, ParseError>;

impl<'a> Parser<'a> {
    fn error_at<T>(&self, pos: usize, reason: impl Into<ParseErrorKind>) -> Parsed<T> {
        Err(ParseError {
            input: self.input.to_string(),
            column: self.input[..pos].chars().count() + 1,
            reason: reason.into(),
        })
    }

    fn error<T>(&self, reason: impl Into<ParseErrorKind>) -> Parsed<T> {
        self.error_at(self.pos, reason)
    }

    /// Skips spaces and tabs (ASCII, one byte each).
    fn skip_space(&mut self) {
        while self.rest().starts_with([' ', '\t']) {
            self.pos += 1;
        }
    }

    fn rest(&self) -> &'a str {
        &self.input[self.pos..]
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.rest().chars().next()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> Parsed<Expr> {
        self.skip_space();
        let at = self.pos;
        let mut acc = self.product()?;
        loop {
            if self.eat('+') {
                acc += self.product()?;
            } else if self.eat('-') {
                acc -= self.product()?;
            } else {
                // Adding can carry a coefficient past its digits.
                return match limits::within_limits(&acc) {
                    Ok(()) => Ok(acc),
                    Err(e) => self.error_at(at, e),
                };
            }
        }
    }

    fn product(&mut self) -> Parsed<Expr> {
        let mut acc = self.unary()?;
        loop {
            if self.eat('*') {
                let at = self.pos;
                let factor = self.unary()?;
                acc = match limits::checked_mul(&acc, &factor) {
                    Ok(p) => p,
                    Err(e) => return self.error_at(at, e),
                };
            } else if self.eat('/') {
                let at = self.pos;
                let divisor = self.unary()?;
                let Some(q) = acc.checked_div(&divisor) else {
                    return self.error_at(at, ParseErrorKind::Divisor(divisor));
                };
                if let Err(e) = limits::within_limits(&q) {
                    return self.error_at(at, e);
                }
                acc = q;
            } else {
                return Ok(acc);
            }
        }
    }

    /// Signs, and the depth guard of every nested expression (each nesting
    /// passes through here).
    fn unary(&mut self) -> Parsed<Expr> {
        if self.depth >= MAX_DEPTH {
            return self.error(LimitError::Depth);
        }
        self.depth += 1;
        let e = if self.eat('-') {
            self.unary().map(|e| -e)
        } else if self.eat('+') {
            self.unary()
        } else {
            self.power()
        };
        self.depth -= 1;
        e
    }

    fn power(&mut self) -> Parsed<Expr> {
        let base = self.atom()?;
        if !self.eat('^') {
            return Ok(base);
        }
        let negative = self.eat('-');
        let at = self.pos;
        let n = self.integer()?;
        let base = if negative {
            match base.inverse() {
                Some(inv) => inv,
                None => return self.error(ParseErrorKind::NegativePower(base)),
            }
        } else {
            base
        };
        limits::checked_pow(&base, &n).or_else(|e| self.error_at(at, e))
    }

    fn digits(&mut self) -> Parsed<&'a str> {
        let r = self.rest();
        let end = r.find(|c: char| !c.is_ascii_digit()).unwrap_or(r.len());
        if end > MAX_DIGITS {
            return self.error(LimitError::Digits { digits: end });
        }
        self.pos += end;
        Ok(&r[..end])
    }

    fn integer(&mut self) -> Parsed<BigInt> {
        self.skip_space();
        let at = self.pos;
        let digits = self.digits()?;
        match digits.parse() {
            Ok(n) => Ok(n),
            Err(_) => self.error_at(at, ParseErrorKind::Integer),
        }
    }

    fn number(&mut self) -> Parsed<Expr> {
        let mut value = Rational::from_integer(self.integer()?);
        if self.rest().starts_with('.') {
            self.pos += 1;
            let frac = self.digits()?;
            let Ok(f) = frac.parse::<BigInt>() else {
                return self.error(ParseErrorKind::Fraction);
            };
            // At most MAX_DIGITS digits, so the length fits a u32.
            let places = u32::try_from(frac.len()).expect("at most MAX_DIGITS digits");
            value += Rational::new(f, BigInt::from(10u32).pow(places));
        }
        Ok(Expr::constant(value))
    }

    fn identifier(&mut self) -> &'a str {
        self.skip_space();
        let r = self.rest();
        let end = r
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(r.len());
        self.pos += end;
        &r[..end]
    }

    fn atom(&mut self) -> Parsed<Expr> {
        match self.peek() {
            Some('(') => {
                self.eat('(');
                let e = self.sum()?;
                if !self.eat(')') {
                    return self.error(ParseErrorKind::Close);
                }
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() => self.number(),
            Some('?') => {
                self.eat('?');
                let name = self.identifier();
                if name.is_empty() {
                    return self.error(ParseErrorKind::UnknownName);
                }
                Ok(Expr::var(Var::Unknown(name.to_string())))
            }
            Some(c) if c.is_ascii_alphabetic() => {
                let at = self.pos;
                let name = self.identifier();
                let func = match name {
                    "cos" => Some(Func::Cos),
                    "sin" => Some(Func::Sin),
                    _ => None,
                };
                if let Some(func) = func {
                    return self.trig(func);
                }
                match self.named_var(name) {
                    Some(v) => Ok(Expr::var(v)),
                    None => self.error_at(at, ParseErrorKind::Symbol(name.to_string())),
                }
            }
            Some(c) if !c.is_ascii() => self.error(ParseErrorKind::NonAscii(c)),
            Some(c) => self.error(ParseErrorKind::Unexpected(c)),
            None => self.error(ParseErrorKind::End),
        }
    }

    fn trig(&mut self, func: Func) -> Parsed<Expr> {
        if !self.eat('(') {
            return self.error(ParseErrorKind::Open);
        }
        let at = self.pos;
        let arg = self.sum()?;
        if !self.eat(')') {
            return self.error(ParseErrorKind::Close);
        }
        let angles: Vec<&'static SymbolKind> =
            self.kinds.iter().copied().filter(|k| k.angle).collect();
        match angle_sum(&arg, &angles) {
            Some(Ok((rate_time, schuler_time, others))) => {
                Ok(trig_of_sum(func, rate_time, schuler_time, &others))
            }
            Some(Err(e)) => self.error_at(at, e),
            None => match pi_multiple(&arg) {
                Some((k, m)) => Ok(Expr::trig(func, k, Angle::PiOver(m))),
                None => self.error_at(
                    at,
                    ParseErrorKind::TrigArgument {
                        argument: arg,
                        angles: angle_names(&angles),
                    },
                ),
            },
        }
    }

    /// `w`, `T`, `pi` or a symbol of the vocabulary.
    fn named_var(&self, name: &str) -> Option<Var> {
        Var::algebraic(name).or_else(|| {
            self.kinds.iter().find_map(|kind| {
                let index = kind.index_of(name)?;
                kind.at(index).map(Var::Symbol)
            })
        })
    }
}

/// `` `w*T` and `dphi` ``: the angles cos and sin may combine.
fn angle_names(angles: &[&'static SymbolKind]) -> String {
    // `w_s*T` is accepted but not listed: the message predates it, and
    // outputs without the navigation loop stay as they were.
    let mut names: Vec<String> = vec!["`w*T`".to_string()];
    names.extend(angles.iter().map(|k| format!("`{}`", k.text)));
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => names.concat(),
    }
}

/// Parses `s` with the symbols of the `kinds` given (the model's, through
/// `Expr`'s `FromStr`): what `Display` prints reads back.
pub fn parse_with(s: &str, kinds: &[&'static SymbolKind]) -> Result<Expr, ParseError> {
    let mut p = Parser {
        input: s,
        kinds,
        pos: 0,
        depth: 0,
    };
    let e = p.sum()?;
    match p.peek() {
        // Atoms of several fields meet in their common one.
        None => match e.in_common_pi_field() {
            Some(e) => Ok(e),
            None => p.error(ParseErrorKind::PiField),
        },
        Some(c) if !c.is_ascii() => p.error(ParseErrorKind::NonAscii(c)),
        Some(_) => p.error(ParseErrorKind::Trailing),
    }
}
