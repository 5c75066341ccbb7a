//! Output of derived matrices: a text report, LaTeX and JSON.
//!
//! The text and LaTeX forms print each entry in collected form (terms
//! grouped by their power of T and ω), the way the paper prints (20)-(26).

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::symbol::Axis;
use crate::model::derivation::{Derivation, ErrorMatrices};
use crate::model::sources::Source;

/// How the entries of the result are split for the reader.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Grouping {
    /// As the paper: diagonal (K1^P), off-diagonal (K2^P), bias (K0^P).
    #[default]
    Paper,
    /// By error source: scale factor, non-orthogonality, bias.
    Source,
    /// By order in Δφ (0 and 1; meant for `--dphi first-order`).
    Order,
}

/// A named part of a result: its matrix entries and bias entries.
struct Part {
    title: String,
    matrix: Option<Matrix3<Expr>>,
    bias: Option<Vector3<Expr>>,
}

fn parts(m: &ErrorMatrices, grouping: Grouping, velocity: bool, paper: bool) -> Vec<Part> {
    let (k1, k2, k0) = match (paper, velocity) {
        (true, true) => ("K1^P, eq. (20)", "K2^P, eq. (22)", "K0^P, eq. (24)"),
        (true, false) => ("K1^P', eq. (21)", "K2^P', eq. (23)", "K0^P', eq. (24)"),
        (false, _) => ("K1", "K2", "K0"),
    };
    match grouping {
        Grouping::Paper => vec![
            Part {
                title: format!("diagonal ({k1})"),
                matrix: Some(m.diagonal()),
                bias: None,
            },
            Part {
                title: format!("off-diagonal ({k2})"),
                matrix: Some(m.off_diagonal()),
                bias: None,
            },
            Part {
                title: format!("bias ({k0})"),
                matrix: None,
                bias: Some(m.bias.clone()),
            },
        ],
        Grouping::Source => {
            let mut parts: Vec<Part> = Source::ALL
                .into_iter()
                .map(|s| {
                    let g = m.by_source(s);
                    Part {
                        title: s.family().title.to_string(),
                        matrix: Some(g.multiplicative),
                        bias: Some(g.bias),
                    }
                })
                .collect();
            // The complete model's misresolution of A_P by Δφ has no error
            // parameter: without this part the groups would not add up.
            let free = |e: &Expr| e.filter(|t| t.powers().all(|(v, _)| Source::of(v).is_none()));
            let matrix = m.multiplicative.map(|e| free(&e));
            let bias = m.bias.map(|e| free(&e));
            if matrix.iter().chain(bias.iter()).any(|e| *e != Expr::zero()) {
                parts.push(Part {
                    title: "misresolution terms (no error parameter: A_P resolved through dphi)"
                        .to_string(),
                    matrix: Some(matrix),
                    bias: Some(bias),
                });
            }
            parts
        }
        Grouping::Order => (0..=1)
            .map(|order| {
                let g = m.by_order(order);
                Part {
                    title: format!("order {order} in dphi"),
                    matrix: Some(g.multiplicative),
                    bias: Some(g.bias),
                }
            })
            .collect(),
    }
}

/// ΔV and ΔS at the end of a run, split, with what they are called.
pub struct Quantities {
    /// `dV(T)` or `dV(T_c)`, and so on.
    names: [&'static str; 2],
    /// ΔV then ΔS.
    matrices: [ErrorMatrices; 2],
    /// Whether the paper's equation labels (20)-(24) apply.
    paper: bool,
}

impl Quantities {
    /// The errors of a derivation of the paper's model at its T.
    pub fn of_derivation(d: &Derivation) -> Quantities {
        Quantities {
            names: ["dV(T)", "dS(T)"],
            matrices: [d.velocity_matrices(), d.position_matrices()],
            paper: true,
        }
    }

    /// The errors after one cycle of a schedule (`names` e.g. `dV(T_c)`).
    pub fn of_cycle(
        names: [&'static str; 2],
        velocity: &Vector3<Expr>,
        position: &Vector3<Expr>,
    ) -> Quantities {
        Quantities {
            names,
            matrices: [
                ErrorMatrices::split(velocity),
                ErrorMatrices::split(position),
            ],
            paper: false,
        }
    }

    /// ΔV then ΔS, split.
    pub fn matrices(&self) -> &[ErrorMatrices; 2] {
        &self.matrices
    }

    fn each(&self) -> [(&'static str, &'static str, &ErrorMatrices, bool); 2] {
        [
            (self.names[0], "m/s", &self.matrices[0], true),
            (self.names[1], "m", &self.matrices[1], false),
        ]
    }
}

/// A text report of the derived matrices.
pub fn text(d: &Derivation, title: &str, grouping: Grouping) -> String {
    quantities_text(&Quantities::of_derivation(d), title, grouping)
}

/// A text report of any ΔV, ΔS split as M·A_P + b.
pub fn quantities_text(q: &Quantities, title: &str, grouping: Grouping) -> String {
    let mut out = format!("# {title}\n");
    for (name, unit, m, velocity) in q.each() {
        out.push_str(&format!("\n{name} = M*A_P + b   [{unit}]\n"));
        for part in parts(m, grouping, velocity, q.paper) {
            out.push_str(&format!("  {}\n", part.title));
            if let Some(matrix) = &part.matrix {
                for i in Axis::ALL {
                    for j in Axis::ALL {
                        let e = &matrix[(i.index(), j.index())];
                        if !e.is_empty() {
                            out.push_str(&format!(
                                "    M[{}{}] = {}\n",
                                i.letter(),
                                j.letter(),
                                e.collected()
                            ));
                        }
                    }
                }
            }
            if let Some(bias) = &part.bias {
                for i in Axis::ALL {
                    let e = &bias[i.index()];
                    if !e.is_empty() {
                        out.push_str(&format!("    b[{}] = {}\n", i.letter(), e.collected()));
                    }
                }
            }
        }
    }
    out
}

/// A `bmatrix` of collected entries.
pub fn latex_matrix(m: &Matrix3<Expr>) -> String {
    let rows: Vec<String> = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| m[(i, j)].collected().latex())
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
        rows.join(" \\\\\n")
    )
}

/// A column `bmatrix`.
pub fn latex_vector(v: &Vector3<Expr>) -> String {
    let rows: Vec<String> = (0..3).map(|i| v[i].collected().latex()).collect();
    format!(
        "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
        rows.join(" \\\\\n")
    )
}

/// LaTeX (amsmath) for the derived matrices, one `align*` per part.
pub fn latex(d: &Derivation, title: &str, grouping: Grouping) -> String {
    quantities_latex(&Quantities::of_derivation(d), title, grouping)
}

/// LaTeX for any ΔV, ΔS split as M·A_P + b: per part an `align*` of its
/// nonzero entries, each broken between its terms into rows that fit an
/// article's text width (see [`latex_entry_rows`]). Needs amsmath.
pub fn quantities_latex(q: &Quantities, title: &str, grouping: Grouping) -> String {
    let mut out = format!("% {title}\n{ALIGN_PREAMBLE}");
    for (name, _, m, velocity) in q.each() {
        let time = if q.paper { "T" } else { "T_c" };
        let symbol = if velocity {
            format!("\\Delta V_P({time})")
        } else {
            format!("\\Delta S_P({time})")
        };
        out.push_str(&format!("% {name}\n"));
        for part in parts(m, grouping, velocity, q.paper) {
            let mut rows = Vec::new();
            if let Some(matrix) = &part.matrix {
                for (i, a) in Axis::ALL.iter().enumerate() {
                    for (j, b) in Axis::ALL.iter().enumerate() {
                        let e = &matrix[(i, j)];
                        if !e.is_empty() {
                            let name = format!("M_{{{}{}}}", a.letter(), b.letter());
                            rows.push(latex_entry_rows(&name, e));
                        }
                    }
                }
            }
            if let Some(bias) = &part.bias {
                for (i, a) in Axis::ALL.iter().enumerate() {
                    if !bias[i].is_empty() {
                        rows.push(latex_entry_rows(&format!("b_{{{}}}", a.letter()), &bias[i]));
                    }
                }
            }
            let form = match (&part.matrix, &part.bias) {
                (Some(_), Some(_)) => "M A_P + b",
                (Some(_), None) => "M A_P",
                _ => "b",
            };
            let entries = if rows.is_empty() {
                "every entry 0"
            } else {
                "nonzero entries"
            };
            rows.insert(
                0,
                format!("{symbol} &= {form}\\colon\\ \\text{{{entries}}}"),
            );
            out.push_str(&format!(
                "% {}\n\\begin{{align*}}\n{}\n\\end{{align*}}\n",
                part.title,
                rows.join(" \\\\\n")
            ));
        }
    }
    out + ALIGN_END
}

/// What opens a LaTeX fragment of broken entries: the package it needs,
/// and page breaks allowed between the rows of an `align*` (an entry of
/// the noise covariance is longer than a page), in a group closed at
/// the fragment's end so that the including document keeps its own rule.
pub const ALIGN_PREAMBLE: &str = "% needs \\usepackage{amsmath}\n{\\allowdisplaybreaks % page breaks between rows, in this group\n";

/// What closes a fragment opened by [`ALIGN_PREAMBLE`]: its group.
pub const ALIGN_END: &str = "}\n";

/// The widest row of a broken entry, in estimated characters of typeset
/// math (see [`typeset_width`]): at about 5.5 pt a character, the 345 pt
/// of an article's text width less the entry's name and indent.
const ROW_WIDTH: usize = 48;

/// `name &= …` as `align*` rows: the sum broken between its terms, also
/// inside parentheses (typeset `\bigl( … \bigr)`, which a row may end
/// inside, unlike `\left( … \right)`), into rows of at most `ROW_WIDTH`
/// estimated characters. A single term wider than that stays whole.
pub fn latex_entry_rows(name: &str, e: &Expr) -> String {
    let text = e.collected().latex_breakable();
    let mut rows: Vec<String> = Vec::new();
    let mut row = String::new();
    for term in top_level_terms(&text) {
        if !row.is_empty() && typeset_width(&row) + typeset_width(term) > ROW_WIDTH {
            rows.push(std::mem::take(&mut row));
        }
        if !row.is_empty() {
            row.push(' ');
        }
        row.push_str(term);
    }
    rows.push(row);
    let mut out = format!("{name} &= {}", rows[0]);
    for r in &rows[1..] {
        out.push_str(&format!(" \\\\\n&\\quad {r}"));
    }
    out
}

/// `text` cut before each ` + ` and ` - ` outside braces (so not inside a
/// fraction, a subscript or an argument), each piece its sign first.
fn top_level_terms(text: &str) -> Vec<&str> {
    let mut terms = Vec::new();
    let mut depth = 0usize;
    let mut start = 0;
    let bytes = text.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        match b {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            b' ' if depth == 0
                && i > start
                && matches!(bytes.get(i + 1), Some(b'+' | b'-'))
                && bytes.get(i + 2) == Some(&b' ') =>
            {
                terms.push(&text[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    terms.push(&text[start..]);
    terms
}

/// A conservative estimate of the typeset width of math `latex`, in
/// characters: a command that prints a glyph counts 1 (`\cos` 3), one that
/// only shapes (`\frac`, `\bigl`) 0, a binary operator 2 for its spacing;
/// both parts of a fraction count, as do sub- and superscripts at full size.
fn typeset_width(latex: &str) -> usize {
    let mut width = 0;
    let mut chars = latex.chars().peekable();
    while let Some(c) = chars.next() {
        width += match c {
            '\\' => {
                let mut command = String::new();
                while let Some(&n) = chars.peek().filter(|n| n.is_ascii_alphabetic()) {
                    command.push(n);
                    chars.next();
                }
                match command.as_str() {
                    "" => usize::from(chars.next().is_some()),
                    "frac" | "left" | "right" | "bigl" | "bigr" | "operatorname" | "mathrm" => 0,
                    "cos" | "sin" => 3,
                    "quad" | "qquad" => 2,
                    _ => 1,
                }
            }
            '{' | '}' | '^' | '_' | ' ' => 0,
            '+' | '-' | '=' => 2,
            _ => 1,
        };
    }
    width
}

/// The JSON of `rotmod derive`: the matrices of ΔV and ΔS and the variant
/// they are of. Fields are declared in sorted order, the order every JSON
/// object of rotmod lists its keys in (docs/json.md).
#[derive(Serialize)]
pub struct DerivationJson<V> {
    /// ΔS(T).
    #[serde(rename = "dS")]
    pub position: MatricesJson,
    /// ΔV(T).
    #[serde(rename = "dV")]
    pub velocity: MatricesJson,
    /// What was derived (model, Δφ, periods, …), as the caller describes it.
    pub variant: V,
}

/// One quantity's errors as JSON, `{"bias": […], "multiplicative": [[…]]}`,
/// each entry in the claim syntax.
#[derive(Serialize)]
pub struct MatricesJson {
    /// The bias vector b (K0 terms).
    pub bias: Vec<String>,
    /// The matrix M multiplying A_P, row by row.
    pub multiplicative: Vec<Vec<String>>,
}

/// JSON: for `dV` and `dS`, the multiplicative matrix and bias as strings.
pub fn json<V: Serialize>(d: &Derivation, variant: V) -> DerivationJson<V> {
    let q = Quantities::of_derivation(d);
    DerivationJson {
        position: matrices_json(&q.matrices[1]),
        velocity: matrices_json(&q.matrices[0]),
        variant,
    }
}

/// The entries of `m` as strings.
pub fn matrices_json(m: &ErrorMatrices) -> MatricesJson {
    MatricesJson {
        bias: (0..3).map(|i| m.bias[i].to_string()).collect(),
        multiplicative: (0..3)
            .map(|i| {
                (0..3)
                    .map(|j| m.multiplicative[(i, j)].to_string())
                    .collect()
            })
            .collect(),
    }
}
