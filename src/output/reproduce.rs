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
use crate::numeric::crosscheck::{self, Comparison};
use crate::numeric::evaluate::Real as _;
use crate::output::errata;
use crate::output::escape::escape;
use crate::output::figure_data::{self, Efficiency};
use crate::output::figures;
use crate::output::pdf::compile_pdf;
use crate::output::pgfplots::fig3_data;
use crate::output::scheme_growth::{
    GROWTH_DATA_FILE, GrowthCurve, SchemeGrowth, growth_data, growth_point_times, growth_svg,
    growth_times,
};
use crate::output::schemes::{SchemeFigures, comparison_table, figures_and_samples};
use crate::output::sympy::{
    EXPORTED_SCHEDULE_CHECKS, exported_examples, exported_schedules, sympy_script,
};
use crate::output::table::Table;
use crate::output::table2_noise::noise_artifacts;
use crate::output::tables::{table1, table2_table};
use crate::output::tex::{SchemesSection, matrices_tex, report_tex, verdicts_tex};
use crate::paper::claims::verify_paper;
use crate::paper::counts::Counts;
use crate::paper::table2;

/// Run length of the closed-form vs quadrature check, in periods: long
/// enough that a secular error in a closed form shows (it grows with T).
pub const CROSSCHECK_PERIODS: f64 = 1e3;

/// Points per curve of Fig. 3.
pub const FIG3_POINTS: usize = 6000;

/// Why `reproduce` failed.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// The output folder could not be made or replaced.
    #[error("{path}: cannot write: {doing}: {reason}")]
    Folder {
        /// The folder given as `--out`.
        path: String,
        /// What was being done.
        doing: String,
        /// What the system said, or why it was not tried.
        reason: String,
    },
    /// An artifact could not be written.
    #[error("{path}: cannot write: {reason}")]
    Write {
        /// The file.
        path: String,
        /// What the system said.
        reason: std::io::Error,
    },
    /// A figure could not be drawn.
    #[error("{path}: cannot draw: {reason}")]
    Draw {
        /// The figure's file.
        path: String,
        /// What the plotting library said.
        reason: String,
    },
    /// The closed forms and the quadrature disagree beyond the tolerance.
    #[error("closed forms vs quadrature: {detail} (tolerance {tolerance:.0e})")]
    Numeric {
        /// The worst entry over the tolerance, or that none was compared.
        detail: String,
        /// The tolerance it was held to.
        tolerance: f64,
    },
    /// A shipped scheme's errors could not be derived, or are not finite
    /// numbers for the scenario.
    #[error("schemes comparison: scheme {scheme}: {reason}")]
    Schemes {
        /// The scheme.
        scheme: String,
        /// What went wrong.
        reason: String,
    },
    /// Table 2's figures against the sensor noise could not be computed.
    #[error(transparent)]
    Noise(#[from] crate::paper::table2_noise::Table2NoiseError),
    /// pdflatex ran and did not make the PDF.
    #[error("{tex}: pdflatex failed: {reason} (log: {log})")]
    Pdf {
        /// The document compiled.
        tex: String,
        /// pdflatex's error message, or why the runs did not settle.
        reason: String,
        /// The log, kept for the reader.
        log: String,
    },
}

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

/// The names of the files a run may leave in `--out`: those of the
/// README's table "What `reproduce` writes", and pdflatex's log (kept when
/// a box runs off the page or the compile fails). `*` stands for any text.
pub const ARTIFACTS: [&str; 23] = [
    "table1.tex",
    "table1.md",
    "table2.tex",
    "table2.md",
    "table2-noise.tex",
    "table2-maximum.tex",
    "table2-noise.md",
    "matrices.tex",
    "errata.md",
    "verdicts.tex",
    "fig3.svg",
    "fig3-*.dat",
    "efficiency.svg",
    "schemes.tex",
    "schemes.md",
    "schemes-growth.svg",
    "schemes-growth.dat",
    "check_sympy.py",
    "report.tex",
    "report.pdf",
    "report.log",
    "report.aux",
    "report.out",
];

/// Whether `name` is one of [`ARTIFACTS`].
pub fn is_artifact(name: &str) -> bool {
    ARTIFACTS
        .iter()
        .any(|pattern| match pattern.split_once('*') {
            Some((head, tail)) => {
                name.len() >= head.len() + tail.len()
                    && name.starts_with(head)
                    && name.ends_with(tail)
            }
            None => *pattern == name,
        })
}

fn folder_error(out: &Path, doing: &str, reason: impl std::fmt::Display) -> ReproduceError {
    ReproduceError::Folder {
        path: out.display().to_string(),
        doing: doing.to_string(),
        reason: reason.to_string(),
    }
}

/// The folder `out` will be made in: its parent, `.` for a bare name.
fn parent_of(out: &Path) -> &Path {
    match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Refuses an `out` that is not a folder, or a folder with anything in it
/// that a run does not write: the run replaces the whole folder, and must
/// not take a user's own files with it.
fn check_out(out: &Path) -> Result<(), ReproduceError> {
    if out.file_name().is_none() {
        return Err(folder_error(
            out,
            "replacing the output folder",
            "the path does not end in a folder name (reproduce replaces the whole folder: name a new or empty one, as out/)",
        ));
    }
    let meta = match std::fs::symlink_metadata(out) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(folder_error(out, "reading the output folder", e)),
        Ok(meta) => meta,
    };
    if !meta.is_dir() {
        return Err(folder_error(
            out,
            "making the output folder",
            "it is a file, not a folder (name a new or empty folder)",
        ));
    }
    let entries =
        std::fs::read_dir(out).map_err(|e| folder_error(out, "reading the output folder", e))?;
    for entry in entries {
        let entry = entry.map_err(|e| folder_error(out, "reading the output folder", e))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let is_file = entry.file_type().is_ok_and(|t| t.is_file());
        if !is_file || !is_artifact(&name) {
            return Err(folder_error(
                out,
                "replacing the output folder",
                format!(
                    "it holds {name}, which reproduce does not write (reproduce replaces the whole folder: name a new or empty one)"
                ),
            ));
        }
    }
    Ok(())
}

/// How many times a run moves an earlier `out` aside before it gives up:
/// each retry means another run installed its folder in between.
const INSTALL_TRIES: usize = 100;

/// Makes `staging` the folder `out`, in one rename, moving an earlier
/// `out` aside (and deleting it) first. Two runs that install at the same
/// time each put a complete folder in place; the last one stays.
fn install(staging: tempfile::TempDir, out: &Path) -> Result<(), ReproduceError> {
    let parent = parent_of(out);
    for _ in 0..INSTALL_TRIES {
        match std::fs::rename(staging.path(), out) {
            Ok(()) => {
                // The folder is `out` now: nothing to delete.
                let _ = staging.keep();
                return Ok(());
            }
            Err(_) if out.is_dir() => {
                let aside = tempfile::Builder::new()
                    .prefix(".rotmod-old-")
                    .tempdir_in(parent)
                    .map_err(|e| folder_error(out, "moving the earlier output folder aside", e))?;
                match std::fs::rename(out, aside.path()) {
                    // Dropping `aside` deletes the earlier folder.
                    Ok(()) => drop(aside),
                    // Another run moved it first.
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                    Err(e) => {
                        return Err(folder_error(
                            out,
                            "moving the earlier output folder aside",
                            e,
                        ));
                    }
                }
            }
            Err(e) => {
                return Err(folder_error(
                    out,
                    "putting the new output folder in place",
                    e,
                ));
            }
        }
    }
    Err(folder_error(
        out,
        "putting the new output folder in place",
        format!("other runs replaced it {INSTALL_TRIES} times in a row"),
    ))
}

/// The model the schemes are compared in: the default of every command.
pub const SCHEMES_MODEL: Model = Model::Complete;

/// The schemes comparison for `scenario`'s errors: the table of
/// [`comparison_table`] (as `rotmod schemes`), the figure of error growth,
/// and a sentence on what they show (LaTeX), its figures from the
/// computation.
pub fn schemes_comparison(
    scenario: &Scenario,
) -> Result<(Table, SchemeGrowth, String), ReproduceError> {
    let times = growth_times(scenario.duration);
    let mut rows: Vec<(String, SchemeFigures)> = Vec::new();
    let mut curves = Vec::new();
    for scheme in crate::model::schemes::shipped_schemes() {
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
        escape(&table.caption)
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

/// A ratio in LaTeX, to 2 significant digits: `3.4`, `42`, and from 100
/// on as the schemes table writes its numbers, $9.2\times10^{5}$.
fn ratio_tex(ratio: f64) -> String {
    if ratio < 100.0 {
        let digits = if ratio < 10.0 { 1 } else { 0 };
        return format!("{ratio:.digits$}");
    }
    let (mantissa, exponent) = format!("{ratio:.1e}")
        .split_once('e')
        .map(|(m, e)| (m.to_string(), e.to_string()))
        .unwrap_or_default();
    format!("${mantissa}\\times10^{{{exponent}}}$")
}

/// What the comparison shows, in one or two sentences, as LaTeX.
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
    let text = format!(
        "With the errors of {} over T = {} s, the horizontal position error peaks at {} under {} (the worst scheme) and at {} under {} (the best)",
        scenario.name,
        scenario.duration,
        km(peak(&worst.1)),
        worst.0,
        km(peak(&best.1)),
        best.0
    );
    let mut text = escape(&text);
    let ratio = peak(&worst.1) / peak(&best.1);
    if ratio.is_finite() {
        text += &format!(", {} times less", ratio_tex(ratio));
    }
    text.push_str(". The table gives, per scheme, the errors at $T$ and their maxima over $[0, T]$; the figure, the horizontal position error against time.");
    text
}

/// The most samples `reproduce` simulates for Fig. 3 without `--force`:
/// 100 times the paper's 90-minute run (two modes at 1 kHz), tens of
/// seconds of CPU. The simulation steps over the whole run, so its work
/// grows with T.
pub const MAX_SIMULATED_SAMPLES: f64 = 1.1e9;

/// The most closed-form evaluations for Fig. 3's envelope without
/// `--force`: every period at 256 times, 100 times the paper's run.
pub const MAX_CLOSED_EVALUATIONS: f64 = 5.8e7;

/// The work of a run of [`reproduce`] that grows with the scenario's
/// duration, counted before it starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    /// Samples simulated for Fig. 3 (both modes).
    pub simulated_samples: f64,
    /// Closed-form evaluations for Fig. 3's curves and envelopes.
    pub closed_evaluations: f64,
}

impl Work {
    /// The work of reproducing `scenario`.
    pub fn of(scenario: &Scenario) -> Work {
        let (simulated_samples, closed_evaluations) = figure_data::fig3_work(scenario, FIG3_POINTS);
        Work {
            simulated_samples,
            closed_evaluations,
        }
    }

    /// Why the work is over the limits ([`MAX_SIMULATED_SAMPLES`],
    /// [`MAX_CLOSED_EVALUATIONS`]), or `None` when it is within them.
    pub fn over_limit(&self) -> Option<String> {
        let mut over = Vec::new();
        // A NaN is over too.
        if self.simulated_samples.is_nan() || self.simulated_samples > MAX_SIMULATED_SAMPLES {
            over.push(format!(
                "{:.1e} samples to simulate for Fig. 3 (limit {MAX_SIMULATED_SAMPLES:.1e})",
                self.simulated_samples
            ));
        }
        if self.closed_evaluations.is_nan() || self.closed_evaluations > MAX_CLOSED_EVALUATIONS {
            over.push(format!(
                "{:.1e} closed-form evaluations for Fig. 3's envelopes (limit {MAX_CLOSED_EVALUATIONS:.1e})",
                self.closed_evaluations
            ));
        }
        (!over.is_empty()).then(|| over.join(" and "))
    }
}

/// Reproduces the paper for `scenario` into `out`.
///
/// The files are written into a fresh folder beside `out`, which then
/// replaces `out` in one rename: no file of an earlier run is left, and a
/// run that fails leaves `out` as it was (but for a failed pdflatex, whose
/// folder is put in place for its `report.log`). `out` must be new, empty,
/// or hold only files a run writes ([`ARTIFACTS`]).
pub fn reproduce(
    scenario: &Scenario,
    out: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Summary, ReproduceError> {
    check_out(out)?;
    let parent = parent_of(out);
    std::fs::create_dir_all(parent).map_err(|e| {
        folder_error(
            out,
            &format!("making the folder it goes in, {}", parent.display()),
            e,
        )
    })?;
    let staging = tempfile::Builder::new()
        .prefix(".rotmod-new-")
        .tempdir_in(parent)
        .map_err(|e| {
            folder_error(
                out,
                &format!("making a fresh folder in {}", parent.display()),
                e,
            )
        })?;
    let folders = Folders {
        staging: staging.path(),
        out,
    };
    match write_all(scenario, &folders, progress) {
        Ok(summary) => {
            install(staging, out)?;
            Ok(summary)
        }
        Err(e @ ReproduceError::Pdf { .. }) => {
            install(staging, out)?;
            Err(e)
        }
        // Dropping `staging` deletes what this run wrote.
        Err(e) => Err(e),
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

    let numeric = crosscheck::compare(&crosscheck::cases(), CROSSCHECK_PERIODS);
    let tolerance = crosscheck::tolerance(CROSSCHECK_PERIODS);
    summary.worst_discrepancy = check_numeric(&numeric, tolerance)?;
    progress(&format!(
        "checked {} closed-form entries against quadrature at {CROSSCHECK_PERIODS:.0e} periods: worst {:.1e}, tolerance {tolerance:.0e}",
        numeric.len(),
        summary.worst_discrepancy
    ));
    let mut fig = figure_data::fig3(scenario, FIG3_POINTS);
    crate::output::table2_noise::fig3_noise(&mut fig, scenario, is_paper)?;
    let draw = |name: &str, r: Result<String, Box<dyn std::error::Error>>| {
        r.map_err(|e| ReproduceError::Draw {
            path: out.out.join(name).display().to_string(),
            reason: e.to_string(),
        })
    };
    write(
        out,
        "fig3.svg",
        &draw("fig3.svg", figures::fig3_svg(&fig))?,
        &mut summary,
        progress,
    )?;
    let eff: Efficiency = figure_data::efficiency(scenario);
    write(
        out,
        "efficiency.svg",
        &draw("efficiency.svg", figures::efficiency_svg(&eff))?,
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
            },
            noise.as_ref().map_or("", |n| &n.section),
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
