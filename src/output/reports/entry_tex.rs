//! A claim's entry label (`K1^P'[xx] (A)`, `C~[zx]`, `dV_P[x]`) as the
//! paper prints it, in LaTeX math, for the report's verdicts table.

use crate::output::format::escape::escape;

/// A claim's entry label as the paper prints it: `K1^P'[xx] (A)` is
/// $(K_1^{P'})_{xx}$ (A), `C~[zx]` $\tilde C_{zx}$, `dV_P[x]`
/// $(\Delta V_P)_x$, `d2/dT2 dS` $\frac{d^2}{dT^2}\Delta S$. Words (a
/// `Table 1, ` before it, an `(ideal)` or a name after) stay text; a label
/// of another shape is text, escaped.
pub(crate) fn entry_tex(label: &str) -> String {
    let (prefix, rest) = match label.strip_prefix("Table 1, ") {
        Some(rest) => ("Table 1, ", rest),
        None => ("", label),
    };
    let (derivative, rest) = if let Some(r) = rest.strip_prefix("d/dT ") {
        ("\\frac{d}{dT}", r)
    } else if let Some(r) = rest.strip_prefix("d2/dT2 ") {
        ("\\frac{d^2}{dT^2}", r)
    } else {
        ("", rest)
    };
    let end = rest.find([' ', '[']).unwrap_or(rest.len());
    let (symbol, mut rest) = rest.split_at(end);
    let Some(symbol) = symbol_tex(symbol) else {
        return escape(label);
    };
    // `K0^P (ideal)[x] (A)`: the words may come before the index.
    let mut words = String::new();
    if let Some(r) = rest.strip_prefix(" (ideal)") {
        words.push_str(" (ideal)");
        rest = r;
    }
    let index = match rest.strip_prefix('[').and_then(|r| r.split_once(']')) {
        Some((ix, r)) if !ix.is_empty() && ix.chars().all(|c| "xyz".contains(c)) => {
            rest = r;
            Some(ix)
        }
        _ => None,
    };
    words.push_str(rest);
    let math = match (index, symbol.contains(['_', '^'])) {
        (None, _) => symbol,
        // Plain parentheses: \left( would stretch them over the scripts.
        (Some(ix), true) => format!("({symbol})_{{{ix}}}"),
        (Some(ix), false) => format!("{symbol}_{{{ix}}}"),
    };
    format!("{prefix}${derivative}{math}${}", escape(&words))
}

/// `K1^P'` as $K_1^{P'}$, `C~` $\tilde C$, `dA_P` $\Delta A_P$; `None`
/// for a name of another shape.
fn symbol_tex(name: &str) -> Option<String> {
    let (delta, rest) = match name.strip_prefix('d') {
        Some(r) => ("\\Delta ", r),
        None => ("", name),
    };
    let mut chars = rest.chars().peekable();
    let letter = chars.next().filter(char::is_ascii_uppercase)?;
    let mut out = format!("{delta}{letter}");
    if chars.next_if_eq(&'~').is_some() {
        out = format!("\\tilde{{{letter}}}");
    }
    if let Some(d) = chars.next_if(char::is_ascii_digit) {
        out.push_str(&format!("_{{{d}}}"));
    }
    let tail: String = chars.collect();
    match tail.as_str() {
        "" => {}
        "^P" => out.push_str("^{P}"),
        "^P'" => out.push_str("^{P'}"),
        t => {
            let sub = t
                .strip_prefix('_')
                .filter(|s| s.len() == 1 && s.chars().all(|c| c.is_ascii_uppercase()))?;
            out.push_str(&format!("_{{{sub}}}"));
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_labels_are_typeset_as_the_paper_prints_them() {
        for (label, tex) in [
            ("K1^P'[xx] (A)", "$(K_{1}^{P'})_{xx}$ (A)"),
            ("C~[zx]", "$\\tilde{C}_{zx}$"),
            ("C[xx]", "$C_{xx}$"),
            ("dV_P[x]", "$(\\Delta V_{P})_{x}$"),
            ("dA_B", "$\\Delta A_{B}$"),
            ("K0^P (ideal)[y]", "$(K_{0}^{P})_{y}$ (ideal)"),
            ("d2/dT2 dS[z]", "$\\frac{d^2}{dT^2}\\Delta S_{z}$"),
            ("Table 1, dV[x]", "Table 1, $\\Delta V_{x}$"),
            // Another shape is text, never a broken formula.
            ("x_y^z", "x\\_y\\textasciicircum{}z"),
        ] {
            assert_eq!(entry_tex(label), tex, "{label}");
        }
    }
}
