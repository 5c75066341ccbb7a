//! LaTeX rendering in the paper's notation: `\Delta_{1x}`, `\alpha_{xz}`,
//! `\Delta\varphi`, `\omega`, fractions for rational coefficients and for
//! negative powers (`\frac{T}{\omega}`).
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! use rotmod::algebra::latex::Latex;
//! let e: Expr = "1/2*D1x*T + 1/2*D1z*T - D0x*w^-1".parse().unwrap();
//! assert_eq!(e.collected().latex(), r"\frac{1}{2}\left(\Delta_{1x} + \Delta_{1z}\right)T - \frac{\Delta_{0x}}{\omega}");
//! ```

use num_traits::{One, Signed};

use crate::algebra::display::Collected;
use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::Angle;
use crate::algebra::trig::Func;

/// Anything with a LaTeX form.
pub trait Latex {
    /// The LaTeX source (math mode, without delimiters).
    fn latex(&self) -> String;
}

fn power(base: String, p: i32) -> String {
    if p == 1 {
        base
    } else {
        format!("{base}^{{{p}}}")
    }
}

/// Numerator and denominator factor lists of a monomial (atoms excluded).
fn split(m: &Monomial) -> (Vec<String>, Vec<String>) {
    let mut num = Vec::new();
    let mut den = Vec::new();
    for (v, p) in m.powers() {
        if p > 0 {
            num.push(power(v.latex(), p));
        } else {
            den.push(power(v.latex(), -p));
        }
    }
    (num, den)
}

fn atoms(m: &Monomial) -> String {
    m.trig()
        .map(|(angle, t)| {
            let f = match t.func {
                Func::Cos => "\\cos",
                Func::Sin => "\\sin",
            };
            let k = if t.multiple == 1 {
                String::new()
            } else {
                t.multiple.to_string()
            };
            match angle {
                Angle::RateTime | Angle::SchulerTime => format!("{f}({k}{})", angle.latex()),
                Angle::Symbol(_) if k.is_empty() => format!("{f}{}", angle.latex()),
                Angle::Symbol(_) => format!("{f}({k}{})", angle.latex()),
                Angle::PiOver(m) => {
                    let (k, m) = crate::algebra::display::lowest_terms(t.multiple, u64::from(m));
                    let k = if k == 1 { String::new() } else { k.to_string() };
                    format!("{f}\\tfrac{{{k}\\pi}}{{{m}}}")
                }
            }
        })
        .collect()
}

/// `|c|·m` (sign handled by the caller). A parenthesised `group` sum is
/// placed between the coefficient and the kinematic factors:
/// `\frac{1}{2}\left(…\right)\frac{T}{\omega}`.
fn positive_term(c: &Rational, group: Option<&str>, m: &Monomial) -> String {
    let (num, mut den) = split(m);
    let (p, q) = (c.numer().abs(), c.denom().clone());
    let fraction = |num: &[String], den: &[String]| {
        let n = if num.is_empty() {
            "1".to_string()
        } else {
            num.join(" ")
        };
        if den.is_empty() {
            n
        } else {
            format!("\\frac{{{n}}}{{{}}}", den.join(" "))
        }
    };
    let mut out = String::new();
    match group {
        Some(sum) => {
            if !(p.is_one() && q.is_one()) {
                out.push_str(&fraction(
                    &[p.to_string()],
                    &[q.to_string()][..usize::from(!q.is_one())],
                ));
            }
            out.push_str(sum);
            if !num.is_empty() || !den.is_empty() {
                out.push_str(&fraction(&num, &den));
            }
        }
        None => {
            let mut num = num;
            if !p.is_one() || (num.is_empty() && m.trig().next().is_none()) {
                num.insert(0, p.to_string());
            }
            if !q.is_one() {
                den.insert(0, q.to_string());
            }
            if !num.is_empty() || !den.is_empty() {
                out.push_str(&fraction(&num, &den));
            }
        }
    }
    out.push_str(&atoms(m));
    out
}

fn join_signed(pieces: impl Iterator<Item = (bool, String)>) -> String {
    let mut out = String::new();
    for (i, (negative, body)) in pieces.enumerate() {
        out.push_str(match (i == 0, negative) {
            (true, true) => "-",
            (true, false) => "",
            (false, true) => " - ",
            (false, false) => " + ",
        });
        out.push_str(&body);
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

impl Latex for Expr {
    fn latex(&self) -> String {
        join_signed(
            self.terms()
                .map(|(m, c)| (c.is_negative(), positive_term(c, None, m))),
        )
    }
}

impl Latex for Collected {
    fn latex(&self) -> String {
        self.latex_with(("\\left(", "\\right)"))
    }
}

impl Collected {
    /// LaTeX that TeX can break across lines in running text: the groups in
    /// `\bigl( … \bigr)`, which, unlike `\left( … \right)`, do not make
    /// their content one unbreakable box (for long differences in a table).
    pub fn latex_breakable(&self) -> String {
        self.latex_with(("\\bigl(", "\\bigr)"))
    }

    fn latex_with(&self, (open, close): (&str, &str)) -> String {
        join_signed(self.groups.iter().map(|g| {
            let text = if g.inner.len() > 1 {
                let sum = format!("{open}{}{close}", g.inner.latex());
                positive_term(&g.content, Some(&sum), &g.scaling)
            } else {
                // A single parameter term folds into the fraction: \frac{\Delta_{0x}}{\omega}.
                let whole =
                    g.inner.scale(&g.content) * Expr::term(Rational::one(), g.scaling.clone());
                let (m, c) = whole
                    .as_term()
                    .expect("a single term times a monomial is one term");
                positive_term(c, None, m)
            };
            (g.content.is_negative(), text)
        }))
    }
}
