//! LaTeX artifacts: the derived matrices (`matrices.tex`), the verdicts
//! table (`verdicts.tex`) and the report that inputs them all with Fig. 3
//! ([`pgfplots`]) (`report.tex`).

use std::fmt::Write as _;

use crate::algebra::display::Collected;
use crate::algebra::expr::Expr;
use crate::algebra::latex::Latex;
use crate::algebra::symbol::Axis;
use crate::model::derivation::{Derivation, ErrorMatrices, derive};
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::output::figures::data::Fig3;
use crate::output::figures::pgfplots::{self, fig3_rows};
use crate::output::figures::scheme_growth::{SchemeGrowth, growth_preamble, growth_tex};
use crate::output::format::escape::escape;
use crate::output::format::inline_math::{self, Breaks, ConventionWording};
use crate::output::reports::entry_tex::entry_tex;
use crate::output::reports::schemes_gyro_section::GyroSection;
use crate::output::reports::verdicts;
use crate::paper::claim::eval::ideal_case;
use crate::paper::claims::Finding;
use crate::paper::verdict::{Alternative, Solved, Verdict};

/// One entry as `align*` lines, a group of terms (one kinematic factor)
/// per line, so that long general-T entries stay on the page.
fn entry_lines(name: &str, e: &Expr) -> String {
    let groups = e.collected().groups;
    let mut lines = Vec::new();
    for (i, g) in groups.into_iter().enumerate() {
        let text = Collected { groups: vec![g] }.latex();
        lines.push(match (i, text.strip_prefix('-')) {
            (0, _) => format!("{name} &= {text}"),
            (_, Some(rest)) => format!("&\\quad - {rest}"),
            (_, None) => format!("&\\quad + {text}"),
        });
    }
    // `\\*`: no page break inside an entry.
    lines.join(" \\\\*\n")
}

fn matrices_section(out: &mut String, title: &str, v: &ErrorMatrices, s: &ErrorMatrices) {
    let _ = writeln!(out, "\\subsection*{{{}}}", escape(title));
    for (symbol, m) in [("\\Delta V", v), ("\\Delta S", s)] {
        let _ = writeln!(
            out,
            "${symbol}_P(T) = M A_P + b$, nonzero entries:\n{{\\small\n\\begin{{align*}}"
        );
        let mut entries = Vec::new();
        for (i, a) in Axis::ALL.iter().enumerate() {
            for (j, b) in Axis::ALL.iter().enumerate() {
                let e = &m.multiplicative[(i, j)];
                if !e.is_empty() {
                    entries.push(entry_lines(
                        &format!("M_{{{}{}}}", a.letter(), b.letter()),
                        e,
                    ));
                }
            }
        }
        for (i, a) in Axis::ALL.iter().enumerate() {
            if !m.bias[i].is_empty() {
                entries.push(entry_lines(&format!("b_{{{}}}", a.letter()), &m.bias[i]));
            }
        }
        let _ = writeln!(out, "{}\n\\end{{align*}}\n}}", entries.join(" \\\\\n"));
    }
}

/// Every derived matrix, typeset.
pub fn matrices_tex() -> String {
    let first = derive(Variant::new(
        Model::Paper,
        AngleTreatment::FirstOrder,
        Periods::Whole,
    ));
    let exact = derive(Variant::new(
        Model::Paper,
        AngleTreatment::Exact,
        Periods::Whole,
    ));
    let any = derive(Variant::new(
        Model::Paper,
        AngleTreatment::FirstOrder,
        Periods::Any,
    ));
    let complete = derive(Variant::new(
        Model::Complete,
        AngleTreatment::FirstOrder,
        Periods::Whole,
    ));
    let ideal = |m: ErrorMatrices| ErrorMatrices {
        multiplicative: m.multiplicative.map(|e| ideal_case(&e)),
        bias: m.bias.map(|e| ideal_case(&e)),
    };
    let mut out = String::from("% Derived by rotmod; the paper's model (17) unless stated.\n");
    let sections: [(&str, &Derivation); 4] = [
        ("(18)-(24): whole periods, first order in dphi", &first),
        ("Whole periods, exact in dphi", &exact),
        ("Whole periods, first order, complete model", &complete),
        ("Any T, first order in dphi", &any),
    ];
    for (title, d) in sections {
        matrices_section(
            &mut out,
            title,
            &d.velocity_matrices(),
            &d.position_matrices(),
        );
    }
    matrices_section(
        &mut out,
        "(25)-(26): the ideal case, alpha = 0, dphi = 0, whole periods",
        &ideal(first.velocity_matrices()),
        &ideal(first.position_matrices()),
    );
    out
}

fn math(e: &Expr) -> String {
    inline_math::math(e, Breaks::Allowed)
}

fn values_math<'a>(values: impl Iterator<Item = (&'a str, &'a Expr)>) -> String {
    inline_math::values_math(values, Breaks::Allowed)
}

/// Under which convention the claim holds, the values in math.
fn alternative_tex(alt: &Option<Alternative>) -> String {
    let wording = ConventionWording {
        none: "no tested convention reproduces it",
        holds_under: "it holds under ",
        end: "",
        latex_prose: true,
    };
    inline_math::convention_sentence(alt, &wording, Breaks::Allowed)
}

/// What was solved for, in words and math.
fn solved_tex(s: &Solved) -> Vec<String> {
    let mut parts = Vec::new();
    if s.factors().next().is_some() {
        parts.push(format!("solved {}", values_math(s.factors())));
    }
    if s.is_filled_in() {
        parts.push(format!(
            "filled in from the derivation: {}",
            values_math(s.filled_in())
        ));
    }
    parts
}

/// The detail of a verdict for the report: the same content as the
/// terminal's [`verdicts::detail`], with the mathematics typeset.
fn detail_tex(f: &Finding) -> String {
    let parts = match &f.verdict {
        Verdict::Agrees { solved } => {
            let mut parts = solved_tex(solved);
            parts.push("the rest agrees".into());
            parts
        }
        Verdict::Differs {
            difference,
            solved,
            holds_under,
            ..
        } => {
            let mut parts = solved_tex(solved);
            let rest = if solved.is_empty() {
                ""
            } else {
                "the rest differs: "
            };
            parts.push(format!(
                "{rest}derived $-$ printed $=$ {}",
                math(difference)
            ));
            parts.push(alternative_tex(holds_under));
            parts
        }
        Verdict::Unsolved { reason, .. } => vec![escape(&format!("cannot solve: {reason}"))],
        Verdict::Illegible => vec![escape(&verdicts::detail(f))],
    };
    parts.join("; ")
}

/// The verdicts that are not a plain `agrees` (they differ, are unsolved
/// or illegible, or needed solving), as a LaTeX table.
pub(crate) fn verdicts_tex(findings: &[Finding]) -> String {
    let mut out = String::from(
        "\\begin{longtable}{lp{4.2cm}lp{8.4cm}}\n\\toprule\neq. & entry & verdict & detail \\\\\n\\midrule\n\\endhead\n",
    );
    for f in findings
        .iter()
        .filter(|f| !matches!(&f.verdict, Verdict::Agrees { solved } if solved.is_empty()))
    {
        let _ = writeln!(
            out,
            "({}) & {} & {} & {{\\footnotesize\\raggedright {}\\par}} \\\\",
            f.claim.equation,
            entry_tex(&f.claim.entry),
            f.verdict.word(),
            detail_tex(f)
        );
    }
    out.push_str("\\bottomrule\n\\end{longtable}\n");
    out
}

/// The schemes comparison of the report: what it shows, and the figure
/// (the table is `schemes.tex`).
pub(crate) struct SchemesSection<'a> {
    /// A sentence on what the table and figure show, LaTeX.
    pub text: &'a str,
    /// The figure of error growth per scheme.
    pub growth: &'a SchemeGrowth,
    /// The gyros' part under each scheme (its table is `gyro-schemes.tex`).
    pub gyro: &'a GyroSection,
}

/// A figure of the report, `name`d: typeset in place, or included from the
/// PDF a figure job made of it, or left out by a first run that only
/// settles the references ([`figure_macros`], [`compile_pdf`](super::pdf)).
fn figure(name: &str, tex: &str) -> String {
    format!("\\rotmodfigure{{{name}}}\\ifrotmodtypeset\n{tex}\\fi\\rotmodfigureend\n")
}

/// Fig. 3 as two [`figure`]s, its first row (`fig3-ab`) and the rest
/// (`fig3-cde`): their jobs share the panels, the longest part of the
/// figures' typesetting, between the cores. Two, not one a row: each job
/// costs a pdflatex start-up, and the first row (panel B's envelopes and
/// bands) is about as much work as the others together. Each part ships
/// with the space after it, and the space between them is the one the
/// report puts between two paragraphs as tall, so the parts included stack
/// as the whole figure would.
fn fig3_figures(fig: &Fig3) -> String {
    let mut rows = fig3_rows(fig).into_iter();
    let first = rows.next();
    let rest = rows.reduce(|(letters, tex), (more, next)| (letters + &more, tex + &next));
    (first.into_iter().chain(rest))
        .map(|(letters, tex)| figure(&format!("fig3-{letters}"), &tex))
        .collect()
}

/// The macros of [`figure`], for the preamble (`#1` is the figure's
/// name). In a figure job (`\rotmodonly` defined: the job file that
/// [`compile_pdf`](super::pdf) writes, the preamble and the figure's block,
/// or `\def\rotmodonly{name}\input{report.tex}`) the body is typeset into
/// a box that is dropped, the tables are not read, and the figure named is
/// shipped out alone, as one page of its own size, at the text width. Otherwise a figure is left out
/// where `\rotmodnofigures` is defined (a first run), included where its
/// job's PDF is there, and typeset in place where not (pdflatex run by
/// hand on report.tex gives the same pages).
fn figure_macros() -> String {
    let prefix = super::pdf::FIGURE_JOB_PREFIX;
    format!(
        "\\newif\\ifrotmodtypeset\n\\newbox\\rotmodfigurebox\n\\makeatletter\n\\ifdefined\\rotmodonly\n\
         \\newcommand\\rotmodbody{{\\setbox\\z@\\vbox\\bgroup\\renewcommand\\input[1]{{}}\\renewcommand\\resizebox[3]{{}}}}\n\
         \\newcommand\\rotmodbodyend{{\\egroup}}\n\
         \\newcommand\\rotmodfigure[1]{{\\def\\rotmod@this{{#1}}\\ifx\\rotmod@this\\rotmodonly\\rotmodtypesettrue\n\
         \\setbox\\rotmodfigurebox\\vbox\\bgroup\\hsize\\textwidth\\linewidth\\textwidth\\else\\rotmodtypesetfalse\\fi}}\n\
         \\newcommand\\rotmodfigureend{{\\ifx\\rotmod@this\\rotmodonly\\egroup{{\\hoffset-\\pdfhorigin\\voffset-\\pdfvorigin\n\
         \\pdfpagewidth\\wd\\rotmodfigurebox\\pdfpageheight\\dimexpr\\ht\\rotmodfigurebox+\\dp\\rotmodfigurebox\\relax\n\
         \\shipout\\box\\rotmodfigurebox}}\\fi}}\n\
         \\else\n\\let\\rotmodbody\\relax\\let\\rotmodbodyend\\relax\n\
         \\newcommand\\rotmodfigure[1]{{\\def\\rotmod@file{{{prefix}#1.pdf}}\\let\\rotmod@after\\relax\n\
         \\ifdefined\\rotmodnofigures\\rotmodtypesetfalse\\else\\IfFileExists{{\\rotmod@file}}{{\\rotmodtypesetfalse\n\
         \\def\\rotmod@after{{\\noindent\\includegraphics{{\\rotmod@file}}\\par}}}}{{\\rotmodtypesettrue}}\\fi}}\n\
         \\newcommand\\rotmodfigureend{{\\rotmod@after}}\n\\fi\n\\makeatother\n"
    )
}

/// The report that inputs every artifact, with `summary` as its abstract
/// and `noise` (LaTeX, empty for none) after Table 2.
///
/// Long displays may break across pages (`\allowdisplaybreaks`), but not
/// inside an entry (`\\*` between its lines); tables wider than the text
/// are scaled to it. The PDF carries no date and no ID, so that two runs
/// give the same bytes.
pub(crate) fn report_tex(
    fig: &Fig3,
    summary: &str,
    schemes: &SchemesSection,
    noise: &str,
) -> String {
    let fit = |file: &str| {
        format!(
            "\\resizebox{{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}}{{!}}{{\\input{{{file}}}}}"
        )
    };
    format!(
        "\\documentclass[a4paper,10pt]{{article}}\n\
         % No creation date and no random ID in the PDF: two runs, same bytes.\n\
         \\ifdefined\\pdfinfoomitdate\\pdfinfoomitdate=1\\fi\n\\ifdefined\\pdftrailerid\\pdftrailerid{{}}\\fi\n\
         \\usepackage[margin=2cm]{{geometry}}\n\
         % An inline fraction is taller than a line: keep 3pt between it and the next.\n\
         \\setlength{{\\lineskiplimit}}{{2pt}}\\setlength{{\\lineskip}}{{3pt}}\n\\usepackage{{amsmath,booktabs,graphicx,longtable}}\n\\allowdisplaybreaks\n\
         \\usepackage{{pgfplots}}\n\\pgfplotsset{{compat=1.16}}\n{}{}{}\
         \\title{{Auto-compensation of accelerometer errors: the paper re-derived by rotmod}}\n\\date{{}}\n\\begin{{document}}\n\\rotmodbody\n\\maketitle\n\
         \\noindent {}\n\n\\section*{{Table 1}}\n{}\n\n\\section*{{Table 2}}\n{{\\small {}}}\n\n{}\
         \\clearpage\n\\section*{{Fig. 3}}\n{}\n\\clearpage\n\\section*{{Rotation schemes compared}}\n\\noindent {}\n\n\\noindent{{\\small {}}}\n\n\\medskip\n{}\n\\clearpage\n\\section*{{Gyro errors under each scheme}}\n\\noindent {}\n\n\\noindent{{\\small {}}}\n\n\\medskip\n{}\n\\medskip\n{}\n\\clearpage\n\\section*{{Derived matrices}}\n\\input{{matrices.tex}}\n\n\\section*{{Verdicts that differ or needed solving}}\n\\input{{verdicts.tex}}\n\\rotmodbodyend\n\\end{{document}}\n",
        pgfplots::PREAMBLE,
        growth_preamble(),
        figure_macros(),
        escape(summary),
        fit("table1.tex"),
        fit("table2.tex"),
        noise,
        fig3_figures(fig),
        schemes.text,
        fit("schemes.tex"),
        figure("schemes-growth", &growth_tex(schemes.growth)),
        schemes.gyro.text,
        fit("gyro-schemes.tex"),
        figure("gyro-psi", &growth_tex(&schemes.gyro.attitude)),
        figure("gyro-position", &growth_tex(&schemes.gyro.position))
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::claims::verify_paper;

    /// A fresh, empty folder of the temporary directory for `tag`.
    fn scratch(tag: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("rotmod-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Each figure is typeset once, by its own job, and the whole runs
    /// include its PDF: a figure that writes a file named after the job
    /// typesetting it leaves one per figure job and none of the report's,
    /// the report's PDF has the figures' text, and no job file is left.
    #[test]
    fn each_figure_is_typeset_by_its_own_job_and_included() {
        use std::process::Command;
        if !super::super::pdf::pdflatex_for("figure-job") {
            return;
        }
        let dir = scratch("figure-jobs");
        let marked = |text: &str| {
            format!(
                "\\immediate\\openout15=typeset-\\jobname.txt\\immediate\\write15{{x}}\\immediate\\closeout15\n\\noindent {text}\\par\n"
            )
        };
        let tex = format!(
            "\\documentclass{{article}}\\usepackage{{graphicx}}\n{}\\begin{{document}}\n\\rotmodbody\nSome text.\n\n{}{}\\rotmodbodyend\n\\end{{document}}\n",
            figure_macros(),
            figure("first", &marked("Figure one.")),
            figure("second", &marked("Figure two."))
        );
        std::fs::write(dir.join("report.tex"), tex).unwrap();
        let pdf = super::super::pdf::compile_pdf(&dir, &dir, "pdflatex", &mut |_| {})
            .expect("compiles")
            .expect("pdflatex is there");
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [
                "report.pdf",
                "report.tex",
                "typeset-report-figure-first.txt",
                "typeset-report-figure-second.txt"
            ],
            "overfull: {:?}",
            pdf.overfull
        );
        if let Ok(out) = Command::new("pdftotext")
            .arg("report.pdf")
            .arg("-")
            .current_dir(&dir)
            .output()
        {
            let text = String::from_utf8_lossy(&out.stdout);
            assert!(
                text.contains("Figure one.") && text.contains("Figure two."),
                "{text}"
            );
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A figure job that fails: the error names its job file, which is
    /// kept beside its log (the log's `l.N` is a line of it, not of
    /// report.tex), and no report.pdf is left (the first run's, without
    /// the figures, is not the report). Before: the job file was removed,
    /// and a 13-page PDF of a 14-page report stayed (hostile-18r).
    #[test]
    fn a_failed_figure_job_keeps_its_file_and_leaves_no_pdf() {
        if !super::super::pdf::pdflatex_for("failed-figure") {
            return;
        }
        let dir = scratch("failed-figure");
        let tex = format!(
            "\\documentclass{{article}}\\usepackage{{graphicx}}\n{}\\begin{{document}}\n\\rotmodbody\nSome text.\n\n{}{}\\rotmodbodyend\n\\end{{document}}\n",
            figure_macros(),
            figure("good", "\\noindent Fine.\\par\n"),
            figure("bad", "\\noindent\n\\undefinedcommand\n")
        );
        std::fs::write(dir.join("report.tex"), tex).unwrap();
        let err = super::super::pdf::compile_pdf(&dir, &dir, "pdflatex", &mut |_| {})
            .err()
            .expect("a failed figure job fails the run")
            .to_string();
        let job = dir.join("report-figure-bad.tex");
        assert!(
            err.starts_with(&format!(
                "{}: pdflatex failed: ! Undefined control sequence",
                job.display()
            )),
            "{err}"
        );
        assert!(
            err.contains("log: ") && err.contains("report-figure-bad.log"),
            "{err}"
        );
        let log = std::fs::read_to_string(dir.join("report-figure-bad.log")).unwrap();
        let line: usize = log
            .lines()
            .find_map(|l| l.strip_prefix("l.")?.split(' ').next()?.parse().ok())
            .expect("the log gives the line");
        let text = std::fs::read_to_string(&job).expect("the job file is kept");
        assert_eq!(
            text.lines().nth(line - 1),
            Some("\\undefinedcommand"),
            "{log}"
        );
        assert!(
            !dir.join("report.pdf").exists(),
            "a failed run left report.pdf"
        );
        assert!(!dir.join("report-figure-good.tex").exists());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn verdicts_are_typeset_as_mathematics() {
        let tex = verdicts_tex(&verify_paper());
        assert!(!tex.contains("\\texttt"), "{tex}");
        let row = tex
            .lines()
            .find(|l| l.starts_with("(21) & $(K_{1}^{P'})_{xx}$ (A) &"))
            .expect("the row of (21) A");
        assert!(row.contains("& differs &"), "{row}");
        assert!(row.contains("solved $\\kappa_{A} = \\frac{1}{4}$"), "{row}");
        assert!(
            row.contains(
                "derived $-$ printed $=$ $\\frac{1}{2}\\bigl(\\alpha_{xz} \\Delta\\varphi"
            ),
            "{row}"
        );
        // Agreeing entries without unknowns are left out; filled-in ones stay.
        assert!(!tex.contains("Table 1"));
        assert!(tex.contains("filled in from the derivation: $\\mathord{?}\\mathrm{T}_{y} = T$"));
        // No entry is left as a raw name (`C~[xx]`, `dV_P[x]`).
        for line in tex.lines().filter(|l| l.starts_with('(')) {
            let entry = line.split(" & ").nth(1).unwrap();
            assert!(entry.starts_with('$'), "{line}");
            assert!(
                !entry.contains("textasciicircum") && !entry.contains("textasciitilde"),
                "{line}"
            );
        }
    }
}
