//! The paper's printed results as typed claims ([`PaperClaim`]), read from
//! the embedded `paper.toml`, and their verdicts.
//!
//! Matrix and vector claims are expanded entry by entry. Equations that the
//! paper states as products of matrices ((4)-(8), (13), (15), (17)-(19)) are
//! composed from the *printed* matrices, so that, e.g., (17) is checked
//! against the engine's ΔA_P with the paper's own C (12), C̃ (14) and K (4).
//!
//! ```
//! let claims = rotmod::paper::claims::paper_claims();
//! let a = claims.iter().find(|c| c.equation == "21" && c.entry.ends_with("(A)")).unwrap();
//! assert!(a.claim.as_ref().unwrap().formula.to_string().contains("?kappa_A"));
//! ```

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::paper::claim::ClaimLine;
use crate::paper::verdict::{Verdict, verdict};

const PAPER: &str = include_str!("paper.toml");

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    claim: Vec<Record>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Record {
    eq: String,
    entry: String,
    name: String,
    target: String,
    #[serde(default)]
    assume: String,
    printed: String,
    #[serde(default)]
    names: BTreeMap<String, String>,
    note: Option<String>,
}

/// One printed entry: a formula, or illegible.
#[derive(Clone, Debug, PartialEq)]
enum Printed {
    Formula(Expr),
    Illegible,
}

/// A numbered result of the paper, one entry of it.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperClaim {
    /// The paper's equation number, e.g. "21".
    pub equation: String,
    /// The entry, e.g. `K1^P'[xx] (A)`.
    pub entry: String,
    /// A short name.
    pub name: String,
    /// What is claimed; `None` when the entry is illegible.
    pub claim: Option<ClaimLine>,
    /// The claim line as text (target, assumptions, formula).
    pub text: String,
    /// The paper's assumptions, in words.
    pub assumptions: String,
    /// What the reading of the OCR says about this entry.
    pub note: Option<String>,
}

/// Splits a bracketed list at its top-level commas: `[a, (b, c)]` → `a`, `(b, c)`.
fn split_list(s: &str) -> Option<Vec<&str>> {
    let inner = s.trim().strip_prefix('[')?.strip_suffix(']')?;
    let (mut depth, mut start, mut out) = (0i32, 0usize, Vec::new());
    for (i, c) in inner.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                out.push(inner[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(inner[start..].trim());
    Some(out)
}

/// The shape of a printed value: matrix, vector or one formula.
enum Shape<'a> {
    Matrix(Vec<Vec<&'a str>>),
    Vector(Vec<&'a str>),
    Scalar(&'a str),
}

fn shape(printed: &str) -> Shape<'_> {
    let Some(items) = split_list(printed) else {
        return Shape::Scalar(printed.trim());
    };
    let rows: Option<Vec<Vec<&str>>> = items.iter().map(|r| split_list(r)).collect();
    match rows {
        Some(rows) if rows.len() == 3 && rows.iter().all(|r| r.len() == 3) => Shape::Matrix(rows),
        _ => Shape::Vector(items),
    }
}

fn parse_entry(text: &str, context: &str) -> Option<Printed> {
    match text {
        "_" => None,
        "illegible" => Some(Printed::Illegible),
        f => Some(Printed::Formula(
            f.parse()
                .unwrap_or_else(|e| panic!("paper.toml, {context}: {e}")),
        )),
    }
}

/// Inserts an index before any trailing primes: `static.dV'` → `static.dV[x]'`.
fn indexed(target: &str, index: &str) -> String {
    let base = target.trim_end_matches('\'');
    format!("{base}[{index}]{}", &target[base.len()..])
}

type PrintedMatrix = Matrix3<Option<Printed>>;

/// The printed matrices and vectors, by (equation, entry).
#[derive(Default)]
struct Printed3 {
    matrices: BTreeMap<(String, String), PrintedMatrix>,
    vectors: BTreeMap<(String, String), Vec<Option<Printed>>>,
}

impl Printed3 {
    fn matrix(&self, eq: &str, entry: &str) -> Matrix3<Expr> {
        let m = &self.matrices[&(eq.to_string(), entry.to_string())];
        Matrix3::from_fn(|i, j| match &m[(i, j)] {
            Some(Printed::Formula(e)) => e.clone(),
            _ => Expr::zero(),
        })
    }

    fn vector(&self, eq: &str, entry: &str) -> Vector3<Expr> {
        let v = &self.vectors[&(eq.to_string(), entry.to_string())];
        Vector3::from_fn(|i, _| match &v[i] {
            Some(Printed::Formula(e)) => e.clone(),
            _ => Expr::zero(),
        })
    }

    /// Two complementary printed matrices (diagonal and off-diagonal
    /// equations) merged, an illegible entry becoming a fresh unknown.
    fn merged(&self, a: (&str, &str), b: (&str, &str)) -> Matrix3<Expr> {
        let (ma, mb) = (
            &self.matrices[&(a.0.to_string(), a.1.to_string())],
            &self.matrices[&(b.0.to_string(), b.1.to_string())],
        );
        Matrix3::from_fn(|i, j| match ma[(i, j)].as_ref().or(mb[(i, j)].as_ref()) {
            Some(Printed::Formula(e)) => e.clone(),
            _ => Expr::var(Var::Unknown(format!(
                "illegible_{}{}",
                Axis::ALL[i].letter(),
                Axis::ALL[j].letter()
            ))),
        })
    }

    /// The formula of a composed equation, as the paper writes it.
    fn compose(&self, eq: &str) -> Vec<Expr> {
        let k = || self.matrix("4", "K1") + self.matrix("4", "K2");
        let a = || self.vector("11", "A_P");
        let k0 = || self.vector("4", "K0");
        let c = || self.matrix("12", "C");
        let ct = || self.matrix("14", "C~");
        let t = Expr::var(Var::Time);
        let v: Vector3<Expr> = match eq {
            "4" => k() * a() + k0(),
            "7" => (k() * a() + k0()) * t,
            "8" => {
                (k() * a() + k0())
                    * (&t * &t * Expr::constant(crate::algebra::rational::rational(1, 2)))
            }
            "13" => k() * (c() * a()) + k0(),
            "17" => ct() * (k() * (c() * a())) + ct() * k0(),
            "18" => self.merged(("20", "K1^P"), ("22", "K2^P")) * a() + self.vector("24", "K0^P"),
            "19" => {
                self.merged(("21", "K1^P'"), ("23", "K2^P'")) * a() + self.vector("24", "K0^P'")
            }
            "15" => {
                let m =
                    c().transpose() + self.matrix("16", "D") * Expr::var(Var::Unknown("s".into()));
                return m.iter().cloned().collect();
            }
            other => panic!("paper.toml: no composition for ({other})"),
        };
        v.iter().cloned().collect()
    }
}

fn matrix_index(i: usize, j: usize) -> String {
    format!("{}{}", Axis::ALL[i].letter(), Axis::ALL[j].letter())
}

/// The paper's claims, entry by entry, in the order of the paper.
pub fn paper_claims() -> Vec<PaperClaim> {
    let file: File = toml::from_str(PAPER).expect("the embedded paper.toml parses");
    let mut printed = Printed3::default();
    // First pass: the printed matrices and vectors, for compositions.
    for r in &file.claim {
        let key = (r.eq.clone(), r.entry.clone());
        match shape(&r.printed) {
            Shape::Matrix(rows) => {
                let m = Matrix3::from_fn(|i, j| parse_entry(rows[i][j], &r.eq));
                printed.matrices.insert(key, m);
            }
            Shape::Vector(items) => {
                let v = items.iter().map(|x| parse_entry(x, &r.eq)).collect();
                printed.vectors.insert(key, v);
            }
            Shape::Scalar(_) => {}
        }
    }
    let mut out = Vec::new();
    for r in &file.claim {
        // (index label, entry printed)
        let entries: Vec<(Option<String>, Printed)> = if let Some(eq) = r
            .printed
            .strip_prefix("compose(")
            .and_then(|x| x.strip_suffix(')'))
        {
            let composed = printed.compose(eq);
            if composed.len() == 9 {
                // Column-major from nalgebra's iterator.
                (0..9)
                    .map(|k| {
                        (
                            Some(matrix_index(k % 3, k / 3)),
                            Printed::Formula(composed[k].clone()),
                        )
                    })
                    .collect()
            } else {
                composed
                    .into_iter()
                    .enumerate()
                    .map(|(i, e)| (Some(Axis::ALL[i].letter().to_string()), Printed::Formula(e)))
                    .collect()
            }
        } else {
            match shape(&r.printed) {
                Shape::Matrix(rows) => (0..3)
                    .flat_map(|i| (0..3).map(move |j| (i, j)))
                    .filter_map(|(i, j)| {
                        parse_entry(rows[i][j], &r.eq).map(|p| (Some(matrix_index(i, j)), p))
                    })
                    .collect(),
                Shape::Vector(items) => items
                    .iter()
                    .enumerate()
                    .filter_map(|(i, x)| {
                        parse_entry(x, &r.eq).map(|p| (Some(Axis::ALL[i].letter().to_string()), p))
                    })
                    .collect(),
                Shape::Scalar(f) => vec![(None, parse_entry(f, &r.eq).expect("a scalar claim"))],
            }
        };
        for (index, entry) in entries {
            let target = match &index {
                Some(ix) => indexed(&r.target, ix),
                None => r.target.clone(),
            };
            let mut label = match &index {
                Some(ix) => format!("{}[{ix}]", r.entry),
                None => r.entry.clone(),
            };
            if let Some(name) = index.as_ref().and_then(|ix| r.names.get(ix)) {
                label = format!("{label} ({name})");
            }
            let lhs = if r.assume.is_empty() {
                target.clone()
            } else {
                format!("{target} @ {}", r.assume)
            };
            let (claim, text) = match entry {
                Printed::Formula(e) => {
                    let text = format!("{lhs} = {e}");
                    let claim: ClaimLine = text
                        .parse()
                        .unwrap_or_else(|err| panic!("paper.toml ({}): {err}", r.eq));
                    (Some(claim), text)
                }
                Printed::Illegible => (None, format!("{lhs} = illegible")),
            };
            let assumptions = match &claim {
                Some(c) => c.assumptions.to_string(),
                None => r.assume.clone(),
            };
            out.push(PaperClaim {
                equation: r.eq.clone(),
                entry: label,
                name: r.name.clone(),
                claim,
                text,
                assumptions,
                note: r.note.clone(),
            });
        }
    }
    out
}

/// A paper claim with its verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// The claim as the paper prints it.
    pub claim: PaperClaim,
    /// What the derivation says of it.
    pub verdict: Verdict,
}

/// The verdict on every claim of the paper.
///
/// **Panics** if the embedded `paper.toml` states a claim that is
/// dimensionally wrong or cannot be derived (a test checks it does not).
pub fn verify_paper() -> Vec<Finding> {
    paper_claims()
        .into_iter()
        .map(|claim| {
            let verdict = match &claim.claim {
                None => Verdict::Illegible,
                Some(line) => {
                    let fail = |e: &dyn std::fmt::Display| -> ! {
                        panic!("paper.toml ({}) {}: {e}", claim.equation, claim.entry)
                    };
                    line.check_dimension().unwrap_or_else(|e| fail(&e));
                    verdict(line).unwrap_or_else(|e| fail(&e))
                }
            };
            Finding { claim, verdict }
        })
        .collect()
}
