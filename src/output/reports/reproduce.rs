//! `rotmod reproduce`: the paper re-derived and checked, as files.
//!
//! Writes Table 1 and Table 2 (LaTeX with booktabs, and Markdown), every
//! derived matrix of (18)-(26) and its general-T form (`matrices.tex`),
//! the errata, Fig. 3 and the efficiency figure (SVG, and the same data for
//! pgfplots), and `report.tex` that includes them all; `report.pdf` when
//! `pdflatex` is on PATH.
//!
//! It fails (a [`ReproduceError`]) when a file cannot be written, when a
//! closed form and the quadrature differ by more than the tolerance, and
//! when pdflatex fails. The PDF is compiled until its references settle,
//! with no date and no ID in it: two runs write the same bytes.

use std::cmp::Ordering::{Equal, Less};
use std::path::{Path, PathBuf};

use crate::model::frames::Model;
use crate::model::scenario::Scenario;
use crate::numeric::proof::crosscheck::{self, Comparison};
use crate::numeric::real::scalar::Real as _;
use crate::output::figures::data::{self, Efficiency};
use crate::output::figures::pgfplots::fig3_data;
use crate::output::figures::scheme_growth::{
    GROWTH_DATA_FILE, GrowthCurve, SchemeGrowth, growth_data, growth_point_times, growth_svg,
    growth_times,
};
use crate::output::figures::svg;
use crate::output::format::table::Table;
use crate::output::reports::errata;
use crate::output::reports::pdf::compile_pdf;
use crate::output::reports::reproduce_error::ReproduceError;
use crate::output::reports::schemes::{SchemeFigures, comparison_table, figures_and_samples};
use crate::output::reports::sympy::{EXPORTED_SCHEDULE_CHECKS, exported_schedules, sympy_script};
use crate::output::reports::table2_noise::noise_artifacts;
use crate::output::reports::tables::{table1, table2_table};
use crate::output::reports::tex::{SchemesSection, matrices_tex, report_tex, verdicts_tex};
use crate::paper::claims::verify_paper;
use crate::paper::counts::Counts;
use crate::paper::table2;

/// Run length of the closed-form vs quadrature check, in periods: long
/// enough that a secular error in a closed form shows (it grows with T).
pub const CROSSCHECK_PERIODS: f64 = 1e3;

/// Points per curve of Fig. 3.
pub const FIG3_POINTS: usize = 6000;

/// What a run produced, for the summary.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// The files written, in order.
    pub written: Vec<PathBuf>,
    /// The verdicts on the paper's claims, counted.
    pub counts: Counts,
    /// The worst relative closed-form vs quadrature discrepancy.
    pub worst_discrepancy: f64,
    /// The PDF, when pdflatex made it.
    pub pdf: Option<String>,
    /// The overfull boxes over 1 pt in report.log (the log is then kept).
    pub overfull: Vec<String>,
}

/// The worst discrepancy of `comparisons`, or an error when one is over
/// `tolerance` (or not a number), or when there is none: the numeric
/// proof must have run and passed.
pub fn check_numeric(comparisons: &[Comparison], tolerance: f64) -> Result<f64, ReproduceError> {
    let periods = comparisons.first().map_or(0.0, |c| c.periods);
    let failing = comparisons
        .iter()
        // Not `>`: a NaN fails too.
        .filter(|c| !matches!(c.discrepancy.partial_cmp(&tolerance), Some(Less | Equal)))
        .max_by(|a, b| a.discrepancy.total_cmp(&b.discrepancy));
    match (crosscheck::worst(comparisons), failing) {
        (None, _) => Err(ReproduceError::Numeric {
            detail: "no entry was compared".into(),
            tolerance,
        }),
        (Some(_), Some(c)) => Err(ReproduceError::Numeric {
            detail: format!(
                "at {periods:.0e} periods, {} {:?} {:?} {}{} differs by {:.1e} (closed form {:e}, quadrature {:e})",
                c.case,
                c.model,
                c.angle,
                c.quantity,
                c.axis,
                c.discrepancy,
                c.closed.to_f64(),
                c.quadrature.to_f64()
            ),
            tolerance,
        }),
        (Some(w), None) => Ok(w.discrepancy),
    }
}

fn write(
    out: &Path,
    name: &str,
    text: &str,
    summary: &mut Summary,
    progress: &mut dyn FnMut(&str),
) -> Result<(), ReproduceError> {
    let path = out.join(name);
    std::fs::write(&path, text).map_err(|reason| ReproduceError::Write {
        path: path.display().to_string(),
        reason,
    })?;
    progress(&format!("wrote {}", path.display()));
    summary.written.push(path);
    Ok(())
}

/// The model the schemes are compared in: the default of every command.
pub const SCHEMES_MODEL: Model = Model::Complete;

/// The schemes comparison for `scenario`'s errors: the table of
/// [`comparison_table`] (as `rotmod schemes`), the figure of error growth,
/// and a sentence on what they show, its figures from the computation.
pub fn schemes_comparison(
    scenario: &Scenario,
) -> Result<(Table, SchemeGrowth, String), ReproduceError> {
    let times = growth_times(scenario.duration);
    let mut rows: Vec<(String, SchemeFigures)> = Vec::new();
    let mut curves = Vec::new();
    for scheme in crate::model::schedule::schemes::shipped_schemes() {
        let failed = |reason: String| ReproduceError::Schemes {
            scheme: scheme.name.clone(),
            reason,
        };
        let (f, samples) = figures_and_samples(scenario, &scheme, SCHEMES_MODEL, &times)
            .map_err(|e| failed(e.to_string()))?;
        let values: Vec<f64> = samples
            .iter()
            .map(|(_, s)| s[0].hypot(s[2]) / 1e3)
            .collect();
        let finite = [
            f.velocity_at_end,
            f.position_at_end,
            f.vertical_velocity,
            f.vertical_position,
        ];
        if !(finite.iter().chain(&values)).all(|x| x.is_finite()) {
            return Err(failed(format!(
                "the errors of {} are not finite numbers over [0, {} s]",
                scenario.name, scenario.duration
            )));
        }
        curves.push(GrowthCurve::from_samples(&scheme.name, &values));
        rows.push((scheme.name.clone(), f));
    }
    let table = comparison_table(scenario, &rows, SCHEMES_MODEL);
    let growth = SchemeGrowth {
        title: "Error growth per rotation scheme: horizontal position error".into(),
        errors: format!(
            "errors of {}, {} model",
            scenario.name,
            SCHEMES_MODEL.name()
        ),
        times: growth_point_times(scenario.duration),
        curves,
    };
    let text = format!(
        "{} Table: {}.",
        schemes_sentence(scenario, &rows),
        table.caption
    );
    Ok((table, growth, text))
}

/// A length in m, to 3 significant digits, in km from 1 km up.
fn length(metres: f64) -> String {
    let (x, unit) = if metres.abs() >= 1e3 {
        (metres / 1e3, "km")
    } else {
        (metres, "m")
    };
    if x == 0.0 || !x.is_finite() {
        return format!("{x} {unit}");
    }
    let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$} {unit}")
}

/// What the comparison shows, in one or two sentences.
fn schemes_sentence(scenario: &Scenario, rows: &[(String, SchemeFigures)]) -> String {
    let peak = |f: &SchemeFigures| {
        if f.position_max.is_nan() {
            f.position_at_end
        } else {
            f.position_max
        }
    };
    let by_peak = |a: &&(String, SchemeFigures), b: &&(String, SchemeFigures)| {
        peak(&a.1).total_cmp(&peak(&b.1))
    };
    let Some(best) = rows.iter().min_by(by_peak) else {
        return "No scheme was compared.".into();
    };
    let worst = rows.iter().max_by(by_peak).unwrap_or(best);
    let km = |x: f64| length(x);
    let mut text = format!(
        "With the errors of {} over T = {} s, the horizontal position error peaks at {} under {} (the worst scheme) and at {} under {} (the best)",
        scenario.name,
        scenario.duration,
        km(peak(&worst.1)),
        worst.0,
        km(peak(&best.1)),
        best.0
    );
    let ratio = peak(&worst.1) / peak(&best.1);
    if ratio.is_finite() {
        let digits = if ratio < 100.0 { 1 } else { 0 };
        text += &format!(", {ratio:.digits$} times less");
    }
    text.push_str(". The table gives, per scheme, the errors at T and their maxima over [0, T]; the figure, the horizontal position error against time.");
    text
}

/// Reproduces the paper for `scenario` into `out`.
pub fn reproduce(
    scenario: &Scenario,
    out: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Summary, ReproduceError> {
    std::fs::create_dir_all(out).map_err(|reason| ReproduceError::Write {
        path: out.display().to_string(),
        reason,
    })?;
    let mut summary = Summary::default();
    let is_paper = *scenario == Scenario::paper_experiment();

    let t1 = table1();
    write(out, "table1.tex", &t1.latex(), &mut summary, progress)?;
    write(out, "table1.md", &t1.markdown(), &mut summary, progress)?;

    let rows = table2::table2(&scenario.with_rate(0.0), scenario);
    let t2 = table2_table(&rows, is_paper);
    write(out, "table2.tex", &t2.latex(), &mut summary, progress)?;
    write(out, "table2.md", &t2.markdown(), &mut summary, progress)?;
    let noise = noise_artifacts(scenario, &rows, is_paper)?;
    for (name, text) in noise.iter().flat_map(|n| &n.files) {
        write(out, name, text, &mut summary, progress)?;
    }
    write(out, "matrices.tex", &matrices_tex(), &mut summary, progress)?;

    let findings = verify_paper();
    summary.counts = Counts::of(&findings);
    write(
        out,
        "errata.md",
        &errata::markdown(&findings, &rows, noise.as_ref().map(|n| &n.figures)),
        &mut summary,
        progress,
    )?;
    write(
        out,
        "verdicts.tex",
        &verdicts_tex(&findings),
        &mut summary,
        progress,
    )?;

    let numeric = crosscheck::compare(&crosscheck::cases(), CROSSCHECK_PERIODS)
        .expect("CROSSCHECK_PERIODS periods of the built-in cases are a finite run");
    let tolerance = crosscheck::tolerance(CROSSCHECK_PERIODS);
    summary.worst_discrepancy = check_numeric(&numeric, tolerance)?;
    progress(&format!(
        "checked {} closed-form entries against quadrature at {CROSSCHECK_PERIODS:.0e} periods: worst {:.1e}, tolerance {tolerance:.0e}",
        numeric.len(),
        summary.worst_discrepancy
    ));
    let mut fig = data::fig3(scenario, FIG3_POINTS);
    crate::output::reports::table2_noise::fig3_noise(&mut fig, scenario, is_paper)?;
    let draw = |name: &str, r: Result<String, Box<dyn std::error::Error>>| {
        r.map_err(|e| ReproduceError::Draw {
            path: out.join(name).display().to_string(),
            reason: e.to_string(),
        })
    };
    write(
        out,
        "fig3.svg",
        &draw("fig3.svg", svg::fig3_svg(&fig))?,
        &mut summary,
        progress,
    )?;
    let eff: Efficiency = data::efficiency(scenario);
    write(
        out,
        "efficiency.svg",
        &draw("efficiency.svg", svg::efficiency_svg(&eff))?,
        &mut summary,
        progress,
    )?;
    for (name, text) in fig3_data(&fig) {
        write(out, &name, &text, &mut summary, progress)?;
    }
    write(
        out,
        "check_sympy.py",
        &sympy_script(),
        &mut summary,
        progress,
    )?;
    let (schemes, growth, schemes_text) = schemes_comparison(scenario)?;
    write(out, "schemes.tex", &schemes.latex(), &mut summary, progress)?;
    write(
        out,
        "schemes.md",
        &format!("{}\n\n{}", schemes.caption, schemes.markdown()),
        &mut summary,
        progress,
    )?;
    let svg = draw("schemes-growth.svg", growth_svg(&growth))?;
    write(out, "schemes-growth.svg", &svg, &mut summary, progress)?;
    write(
        out,
        GROWTH_DATA_FILE,
        &growth_data(&growth),
        &mut summary,
        progress,
    )?;
    let line = format!(
        "Paper: Mathematical model of the method of auto-compensation of instrumental errors of accelerometers in inertial navigation systems of a cruising moving object (in Ukrainian, with an English abstract; the scan shows no authors or journal). Scenario: {}. {}. Worst closed-form vs quadrature discrepancy: {:.1e}. Every derived entry and every verdict, and the per-cycle errors of the {} shipped schemes with a schedule ({} checks, from C(t) rebuilt segment by segment), can be re-checked in SymPy, independently of rotmod: run python3 check_sympy.py in this folder (it needs only sympy; it ends with N passed, M failed).",
        scenario.name,
        summary.counts,
        summary.worst_discrepancy,
        exported_schedules(),
        exported_schedules() * EXPORTED_SCHEDULE_CHECKS
    );
    write(
        out,
        "report.tex",
        &report_tex(
            &fig,
            &line,
            &SchemesSection {
                text: &schemes_text,
                growth: &growth,
            },
            noise.as_ref().map_or("", |n| &n.section),
        ),
        &mut summary,
        progress,
    )?;
    if let Some(pdf) = compile_pdf(out, "pdflatex", progress)? {
        summary.pdf = Some(pdf.path.display().to_string());
        summary.overfull = pdf.overfull;
    }
    Ok(summary)
}
