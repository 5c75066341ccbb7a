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

use crate::model::scenario::Scenario;
use crate::numeric::navigation::run::NavigationRunError;
use crate::numeric::proof::crosscheck::{self, Comparison};
use crate::numeric::real::scalar::Real as _;
use crate::output::figures::data::{self, Efficiency, Fig3};
use crate::output::figures::pgfplots::fig3_data;
use crate::output::figures::scheme_growth::{
    GROWTH_DATA_FILE, SchemeGrowth, growth_data, growth_svg,
};
use crate::output::figures::svg;
use crate::output::format::table::Table;
use crate::output::reports::errata;
use crate::output::reports::navigation_section::{NavigationFigures, navigation_figures};
use crate::output::reports::out_folder::{check_out, fresh_folder, install, staging_done};
use crate::output::reports::pdf::compile_pdf;
use crate::output::reports::reproduce_error::ReproduceError;
use crate::output::reports::schemes_gyro_section::{GyroSection, gyro_section};
use crate::output::reports::schemes_section::{SchemesError, schemes_comparison};
use crate::output::reports::sympy::{
    EXPORTED_SCHEDULE_CHECKS, exported_examples, exported_schedules, sympy_script,
};
use crate::output::reports::table2_noise::{fig3_noise, noise_artifacts};
use crate::output::reports::tables::{table1, table2_table};
use crate::output::reports::tex::{SchemesSection, matrices_tex, report_tex, verdicts_tex};
use crate::paper::claims::{Finding, verify_paper};
use crate::paper::counts::Counts;
use crate::paper::table2;
use crate::paper::table2_noise::Table2NoiseError;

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

/// Where a run writes: the fresh folder it fills, and `--out`, which that
/// folder becomes when the run is over. Files are named by their place in
/// `--out`.
struct Folders<'a> {
    staging: &'a Path,
    out: &'a Path,
}

fn write(
    out: &Folders,
    name: &str,
    text: &str,
    summary: &mut Summary,
    progress: &mut dyn FnMut(&str),
) -> Result<(), ReproduceError> {
    let path = out.out.join(name);
    std::fs::write(out.staging.join(name), text).map_err(|reason| ReproduceError::Write {
        path: path.display().to_string(),
        reason,
    })?;
    progress(&format!("wrote {}", path.display()));
    summary.written.push(path);
    Ok(())
}

/// Reproduces the paper for `scenario` into `out`.
///
/// The files are written into a fresh folder beside `out`, which then
/// replaces `out` in one rename: no file of an earlier run is left, and a
/// run that fails leaves `out` as it was (but for a failed pdflatex, whose
/// folder is put in place for its `report.log`). `out` must be new, empty,
/// or hold only files a run writes ([`ARTIFACTS`](crate::output::reports::out_folder::ARTIFACTS)).
pub fn reproduce(
    scenario: &Scenario,
    out: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Summary, ReproduceError> {
    check_out(out)?;
    let staging = fresh_folder(out)?;
    let path = staging.path().to_path_buf();
    let folders = Folders {
        staging: &path,
        out,
    };
    let result = match write_all(scenario, &folders, progress) {
        Ok(summary) => install(staging, out).map(|()| summary).map_err(Into::into),
        Err(e @ ReproduceError::Pdf { .. }) => {
            install(staging, out).map_err(Into::into).and(Err(e))
        }
        // Dropping `staging` deletes what this run wrote.
        Err(e) => Err(e),
    };
    staging_done(&path);
    result
}

/// What a run computes beside Table 2's Monte-Carlo: all that does not
/// depend on it, each result as its stage gives it.
struct Beside {
    /// The navigating INS's figures, for the paper's experiment.
    navigation: Option<Result<NavigationFigures, NavigationRunError>>,
    matrices: String,
    findings: Vec<Finding>,
    numeric: Vec<Comparison>,
    /// Fig. 3 with its noise bands.
    fig3: Result<Fig3, Table2NoiseError>,
    efficiency: Efficiency,
    sympy: String,
    schemes: Result<(Table, SchemeGrowth, String), SchemesError>,
    gyro: Result<GyroSection, SchemesError>,
}

impl Beside {
    fn compute(scenario: &Scenario, rows: &[table2::Row], is_paper: bool) -> Beside {
        let fig3 = {
            let mut fig = data::fig3(scenario, FIG3_POINTS);
            fig3_noise(&mut fig, scenario, is_paper).map(|()| fig)
        };
        Beside {
            navigation: is_paper.then(|| navigation_figures(scenario, rows)),
            matrices: matrices_tex(),
            findings: verify_paper(),
            numeric: crosscheck::compare(&crosscheck::cases(), CROSSCHECK_PERIODS)
                .expect("CROSSCHECK_PERIODS periods of the built-in cases are a finite run"),
            fig3,
            efficiency: data::efficiency(scenario),
            sympy: sympy_script(),
            schemes: schemes_comparison(scenario),
            gyro: gyro_section(scenario),
        }
    }
}

/// Writes every file of the run into `out.staging`.
fn write_all(
    scenario: &Scenario,
    out: &Folders,
    progress: &mut dyn FnMut(&str),
) -> Result<Summary, ReproduceError> {
    let mut summary = Summary::default();
    let is_paper = *scenario == Scenario::paper_experiment();

    let t1 = table1();
    write(out, "table1.tex", &t1.latex(), &mut summary, progress)?;
    write(out, "table1.md", &t1.markdown(), &mut summary, progress)?;

    let rows = table2::table2(&scenario.with_rate(0.0), scenario);
    let t2 = table2_table(&rows, is_paper);
    write(out, "table2.tex", &t2.latex(), &mut summary, progress)?;
    write(out, "table2.md", &t2.markdown(), &mut summary, progress)?;
    // The Monte-Carlo of Table 2's noise, and beside it, on the core its
    // runs leave to it in turns, what does not depend on it; the files are
    // written after, in their order, and an error is the one the stages in
    // order meet first.
    let (noise, beside) = rayon::join(
        || noise_artifacts(scenario, &rows, is_paper),
        || Beside::compute(scenario, &rows, is_paper),
    );
    let noise = noise?;
    for (name, text) in noise.iter().flat_map(|n| &n.files) {
        write(out, name, text, &mut summary, progress)?;
    }
    // The same IMU in a navigating INS: for the paper's experiment, whose
    // Table 2 and noise it weighs.
    let navigation = match (is_paper, &noise) {
        (true, Some(_)) => {
            use crate::output::reports::navigation_section as nav;
            let f = (beside.navigation)
                .expect("the paper's experiment has its navigation figures computed")
                .map_err(|e| ReproduceError::Navigation(e.to_string()))?;
            let files = [
                (
                    nav::NAVIGATION_TEX,
                    nav::navigation_table(&rows, &f).latex(),
                ),
                (nav::NAVIGATION_MD, nav::navigation_markdown(&rows, &f)),
                (nav::EFFICIENCY_DATA, nav::efficiency_data(&f)),
            ];
            for (name, text) in &files {
                write(out, name, text, &mut summary, progress)?;
            }
            nav::navigation_section_tex(&rows, &f)
        }
        _ => String::new(),
    };
    write(
        out,
        "matrices.tex",
        &beside.matrices,
        &mut summary,
        progress,
    )?;

    let findings = beside.findings;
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

    let numeric = beside.numeric;
    let tolerance = crosscheck::tolerance(CROSSCHECK_PERIODS);
    summary.worst_discrepancy = check_numeric(&numeric, tolerance)?;
    progress(&format!(
        "checked {} closed-form entries against quadrature at {CROSSCHECK_PERIODS:.0e} periods: worst {:.1e}, tolerance {tolerance:.0e}",
        numeric.len(),
        summary.worst_discrepancy
    ));
    let fig = beside.fig3?;
    let draw = |name: &str, r: Result<String, Box<dyn std::error::Error>>| {
        r.map_err(|e| ReproduceError::Draw {
            path: out.out.join(name).display().to_string(),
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
    let eff = beside.efficiency;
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
    write(out, "check_sympy.py", &beside.sympy, &mut summary, progress)?;
    let (schemes, growth, schemes_text) = beside.schemes?;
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
    let gyro = beside.gyro?;
    write(
        out,
        "gyro-schemes.tex",
        &gyro.table.latex(),
        &mut summary,
        progress,
    )?;
    write(
        out,
        "gyro-schemes.md",
        &format!("{}\n\n{}", gyro.table.caption, gyro.table.markdown()),
        &mut summary,
        progress,
    )?;
    for (growth, svg_name) in [
        (&gyro.attitude, "gyro-psi.svg"),
        (&gyro.position, "gyro-position.svg"),
    ] {
        let svg = draw(svg_name, growth_svg(growth))?;
        write(out, svg_name, &svg, &mut summary, progress)?;
        write(
            out,
            &growth.data_file,
            &growth_data(growth),
            &mut summary,
            progress,
        )?;
    }
    let line = format!(
        "Paper: Mathematical model of the method of auto-compensation of instrumental errors of accelerometers in inertial navigation systems of a cruising moving object (in Ukrainian, with an English abstract; the scan shows no authors or journal). Scenario: {}. {}. Worst closed-form vs quadrature discrepancy: {:.1e}. Every derived entry and every verdict, and the per-cycle errors of the {} shipped schemes with a schedule and of the {} examples ({} checks, from C(t) rebuilt segment by segment), can be re-checked in SymPy, independently of rotmod: run python3 check_sympy.py in this folder (it needs only sympy; it ends with N passed, M failed).",
        scenario.name,
        summary.counts,
        summary.worst_discrepancy,
        exported_schedules() - exported_examples(),
        exported_examples(),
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
                gyro: &gyro,
            },
            &format!("{}{navigation}", noise.as_ref().map_or("", |n| &n.section)),
        ),
        &mut summary,
        progress,
    )?;
    if let Some(pdf) = compile_pdf(out.staging, out.out, "pdflatex", progress)? {
        summary.pdf = Some(pdf.path.display().to_string());
        summary.overfull = pdf.overfull;
    }
    Ok(summary)
}
