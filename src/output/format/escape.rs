//! Text into LaTeX: the special characters escaped, and the Unicode a
//! scenario name or a label may hold (Greek letters, math symbols,
//! typographic punctuation) mapped to LaTeX commands, so that pdflatex
//! without `unicode-math` typesets it.
//!
//! ```
//! use rotmod::output::format::escape::escape;
//! assert_eq!(escape("Δφ = 1 mrad"), r"\ensuremath{\Delta}\ensuremath{\varphi} = 1 mrad");
//! ```

/// The LaTeX for `c` when it is not itself: a math symbol (typeset with
/// `\ensuremath`) or a text command.
fn mapped(c: char) -> Option<(&'static str, bool)> {
    let math = |s| Some((s, true));
    let text = |s| Some((s, false));
    match c {
        // Greek, as unicode-math maps it: φ (U+03C6) is \varphi, ϕ \phi.
        'α' => math(r"\alpha"),
        'β' => math(r"\beta"),
        'γ' => math(r"\gamma"),
        'δ' => math(r"\delta"),
        'ε' => math(r"\varepsilon"),
        'ϵ' => math(r"\epsilon"),
        'ζ' => math(r"\zeta"),
        'η' => math(r"\eta"),
        'θ' => math(r"\theta"),
        'ϑ' => math(r"\vartheta"),
        'ι' => math(r"\iota"),
        'κ' => math(r"\kappa"),
        'λ' => math(r"\lambda"),
        '\u{3bc}' | '\u{b5}' => math(r"\mu"),
        'ν' => math(r"\nu"),
        'ξ' => math(r"\xi"),
        'ο' => text("o"),
        'π' => math(r"\pi"),
        'ρ' => math(r"\rho"),
        'σ' => math(r"\sigma"),
        'ς' => math(r"\varsigma"),
        'τ' => math(r"\tau"),
        'υ' => math(r"\upsilon"),
        'φ' => math(r"\varphi"),
        'ϕ' => math(r"\phi"),
        'χ' => math(r"\chi"),
        'ψ' => math(r"\psi"),
        'ω' => math(r"\omega"),
        'Γ' => math(r"\Gamma"),
        '\u{394}' | '\u{2206}' => math(r"\Delta"),
        'Θ' => math(r"\Theta"),
        'Λ' => math(r"\Lambda"),
        'Ξ' => math(r"\Xi"),
        'Π' => math(r"\Pi"),
        'Σ' => math(r"\Sigma"),
        'Υ' => math(r"\Upsilon"),
        'Φ' => math(r"\Phi"),
        'Ψ' => math(r"\Psi"),
        '\u{3a9}' | '\u{2126}' => math(r"\Omega"),
        // Capitals that look like Latin ones.
        'Α' => text("A"),
        'Β' => text("B"),
        'Ε' => text("E"),
        'Ζ' => text("Z"),
        'Η' => text("H"),
        'Ι' => text("I"),
        'Κ' => text("K"),
        'Μ' => text("M"),
        'Ν' => text("N"),
        'Ο' => text("O"),
        'Ρ' => text("P"),
        'Τ' => text("T"),
        'Χ' => text("X"),
        // Math symbols.
        '±' => math(r"\pm"),
        '∓' => math(r"\mp"),
        '×' => math(r"\times"),
        '\u{b7}' | '\u{22c5}' => math(r"\cdot"),
        '÷' => math(r"\div"),
        '−' => math("-"),
        '≤' => math(r"\leq"),
        '≥' => math(r"\geq"),
        '≠' => math(r"\neq"),
        '≈' => math(r"\approx"),
        '≡' => math(r"\equiv"),
        '∼' => math(r"\sim"),
        '∝' => math(r"\propto"),
        '∞' => math(r"\infty"),
        '√' => math(r"\surd"),
        '∑' => math(r"\sum"),
        '∫' => math(r"\int"),
        '∂' => math(r"\partial"),
        '∇' => math(r"\nabla"),
        '∈' => math(r"\in"),
        '⊥' => math(r"\perp"),
        '∥' => math(r"\parallel"),
        '→' => math(r"\to"),
        '←' => math(r"\leftarrow"),
        '↔' => math(r"\leftrightarrow"),
        '⇒' => math(r"\Rightarrow"),
        '°' => math(r"^\circ"),
        '′' => math(r"^\prime"),
        '″' => math(r"^{\prime\prime}"),
        '⁰' => math("^0"),
        '¹' => math("^1"),
        '²' => math("^2"),
        '³' => math("^3"),
        '⁴' => math("^4"),
        '⁵' => math("^5"),
        '⁶' => math("^6"),
        '⁷' => math("^7"),
        '⁸' => math("^8"),
        '⁹' => math("^9"),
        '⁻' => math("^-"),
        '₀' => math("_0"),
        '₁' => math("_1"),
        '₂' => math("_2"),
        '₃' => math("_3"),
        '₄' => math("_4"),
        '₅' => math("_5"),
        '₆' => math("_6"),
        '₇' => math("_7"),
        '₈' => math("_8"),
        '₉' => math("_9"),
        // Text: what OT1 fonts lack or set wrong.
        '<' => text(r"\textless{}"),
        '>' => text(r"\textgreater{}"),
        '|' => text(r"\textbar{}"),
        '–' => text("--"),
        '—' => text("---"),
        '‘' => text("`"),
        '’' => text("'"),
        '“' => text("``"),
        '”' => text("''"),
        '…' => text(r"\ldots{}"),
        '\u{a0}' => text("~"),
        '§' => text(r"\S{}"),
        '¶' => text(r"\P{}"),
        '†' => text(r"\dag{}"),
        '‡' => text(r"\ddag{}"),
        '•' => text(r"\textbullet{}"),
        '©' => text(r"\copyright{}"),
        '£' => text(r"\pounds{}"),
        _ => None,
    }
}

/// Escapes text for LaTeX: the ten special characters, and the Greek
/// letters, math symbols and punctuation listed in this module's source
/// (`mapped`), as LaTeX commands. Other characters
/// pass as they are: pdflatex's UTF-8 input sets the accented Latin
/// letters, and stops on the rest with "Unicode character … not set up",
/// which `reproduce` reports as an error.
pub fn escape(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '\\' => out.push_str(r"\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str(r"\textasciitilde{}"),
            '^' => out.push_str(r"\textasciicircum{}"),
            _ => match mapped(c) {
                Some((latex, true)) => {
                    out.push_str(r"\ensuremath{");
                    out.push_str(latex);
                    out.push('}');
                }
                Some((latex, false)) => out.push_str(latex),
                None => out.push(c),
            },
        }
    }
    out
}
