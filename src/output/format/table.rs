//! One table, three renderings: a [`Table`] is a caption, a header and rows
//! of cells, and renders as aligned plain text, GitHub Markdown, or a LaTeX
//! `booktabs` tabular. Every table rotmod prints (Table 1, Table 2) is built
//! once as a `Table`, so the three forms cannot drift apart.
//!
//! ```
//! use rotmod::output::format::table::{Align, Cell, Table};
//! let mut t = Table::new("errors", &[("quantity", Align::Left), ("value, m/s", Align::Right)]);
//! t.push(vec![Cell::math("V_x", "V_x"), "0.0626".into()]);
//! assert_eq!(t.markdown(), "| quantity | value, m/s |\n|---|---:|\n| $V_x$ | 0.0626 |\n");
//! assert_eq!(t.text(), "errors\nquantity  value, m/s\nV_x           0.0626\n");
//! ```

use std::fmt::Write as _;

use crate::output::format::escape::escape;

/// How a column's cells line up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    /// Flush left (text, names).
    Left,
    /// Flush right (numbers).
    Right,
}

/// A cell: plain text, or mathematics with a plain and a LaTeX form.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// Text, escaped for LaTeX.
    Text(String),
    /// Mathematics: `plain` in text, `$latex$` in Markdown and LaTeX.
    Math {
        /// The plain-text form (rotmod's expression syntax).
        plain: String,
        /// The LaTeX form, without dollars.
        latex: String,
    },
    /// A number: `plain` (as `1.4267e2`) in text and Markdown, `$latex$`
    /// (as `1.4267\times10^{2}`) in LaTeX, where an `e` is not read as an
    /// exponent.
    Number {
        /// The plain-text form.
        plain: String,
        /// The LaTeX form, without dollars.
        latex: String,
    },
}

impl Cell {
    /// A mathematical cell.
    pub fn math(plain: &str, latex: &str) -> Cell {
        Cell::Math {
            plain: plain.to_string(),
            latex: latex.to_string(),
        }
    }

    /// `x` in scientific notation with `decimals` digits after the point:
    /// `1.4267e2` in text, $1.4267\times10^{2}$ in LaTeX (no `\times10^{0}`).
    /// A NaN is `-`, as a value not computed; an infinity `inf`.
    pub fn scientific(x: f64, decimals: usize) -> Cell {
        if x.is_nan() {
            return Cell::from("-");
        }
        let plain = format!("{x:.decimals$e}");
        let latex = match plain.split_once('e') {
            _ if !x.is_finite() => format!("{}\\infty", if x < 0.0 { "-" } else { "" }),
            Some((mantissa, "0")) => mantissa.to_string(),
            Some((mantissa, exponent)) => format!("{mantissa}\\times10^{{{exponent}}}"),
            None => plain.clone(),
        };
        Cell::Number { plain, latex }
    }

    fn text(&self) -> &str {
        match self {
            Cell::Text(t) => t,
            Cell::Math { plain, .. } | Cell::Number { plain, .. } => plain,
        }
    }

    fn markdown(&self) -> String {
        match self {
            Cell::Text(t) => t.clone(),
            Cell::Math { latex, .. } => format!("${latex}$"),
            Cell::Number { plain, .. } => plain.clone(),
        }
    }

    fn latex(&self) -> String {
        match self {
            Cell::Text(t) => escape(t),
            Cell::Math { latex, .. } | Cell::Number { latex, .. } => format!("${latex}$"),
        }
    }
}

impl From<String> for Cell {
    fn from(t: String) -> Cell {
        Cell::Text(t)
    }
}

impl From<&str> for Cell {
    fn from(t: &str) -> Cell {
        Cell::Text(t.to_string())
    }
}

/// A caption, a header and rows of cells.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// One line saying what the table is (a comment in LaTeX and Markdown).
    pub caption: String,
    /// Column titles and alignment.
    pub columns: Vec<(Cell, Align)>,
    /// The rows, each with one cell per column.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// An empty table with these columns.
    pub fn new(caption: &str, columns: &[(&str, Align)]) -> Table {
        Table {
            caption: caption.to_string(),
            columns: columns.iter().map(|(n, a)| (Cell::from(*n), *a)).collect(),
            rows: Vec::new(),
        }
    }

    /// An empty table whose column titles may hold mathematics.
    pub fn with_columns(caption: &str, columns: Vec<(Cell, Align)>) -> Table {
        Table {
            caption: caption.to_string(),
            columns,
            rows: Vec::new(),
        }
    }

    /// Appends a row.
    ///
    /// **Panics** if the row's length is not the number of columns: a
    /// table with a dropped cell is a programming error, never output.
    pub fn push(&mut self, row: Vec<Cell>) {
        assert_eq!(row.len(), self.columns.len(), "a row of {:?}", self.caption);
        self.rows.push(row);
    }

    /// Plain text: the caption, then columns padded to their widths.
    pub fn text(&self) -> String {
        let width = |j: usize| {
            self.rows
                .iter()
                .map(|r| r[j].text().chars().count())
                .chain([self.columns[j].0.text().chars().count()])
                .max()
                .unwrap_or(0)
        };
        let widths: Vec<usize> = (0..self.columns.len()).map(width).collect();
        let line = |cells: Vec<&str>| {
            let padded: Vec<String> = cells
                .iter()
                .zip(&self.columns)
                .zip(&widths)
                .map(|((c, (_, align)), w)| match align {
                    Align::Left => format!("{c:<w$}"),
                    Align::Right => format!("{c:>w$}"),
                })
                .collect();
            padded.join("  ").trim_end().to_string() + "\n"
        };
        let mut out = format!("{}\n", self.caption);
        out += &line(self.columns.iter().map(|(n, _)| n.text()).collect());
        for r in &self.rows {
            out += &line(r.iter().map(Cell::text).collect());
        }
        out
    }

    /// GitHub Markdown, numbers right-aligned.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        let names: Vec<String> = self.columns.iter().map(|(n, _)| n.markdown()).collect();
        let _ = writeln!(out, "| {} |", names.join(" | "));
        let rules: Vec<&str> = self
            .columns
            .iter()
            .map(|(_, a)| match a {
                Align::Left => "---",
                Align::Right => "---:",
            })
            .collect();
        let _ = writeln!(out, "|{}|", rules.join("|"));
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(Cell::markdown).collect();
            let _ = writeln!(out, "| {} |", cells.join(" | "));
        }
        out
    }

    /// A LaTeX `booktabs` tabular, preceded by the caption as a comment.
    pub fn latex(&self) -> String {
        let spec: String = self
            .columns
            .iter()
            .map(|(_, a)| match a {
                Align::Left => 'l',
                Align::Right => 'r',
            })
            .collect();
        let mut out = format!(
            "% {}\n\\begin{{tabular}}{{{spec}}}\n\\toprule\n",
            self.caption
        );
        let names: Vec<String> = self.columns.iter().map(|(n, _)| n.latex()).collect();
        let _ = writeln!(out, "{} \\\\\n\\midrule", names.join(" & "));
        for r in &self.rows {
            let cells: Vec<String> = r.iter().map(Cell::latex).collect();
            let _ = writeln!(out, "{} \\\\", cells.join(" & "));
        }
        out.push_str("\\bottomrule\n\\end{tabular}\n");
        out
    }
}
