//! The files `reproduce` writes: the paper's scenario is reproduced once,
//! into a temporary directory, and shared by the tests that read its
//! files; so is the tactical-grade scenario, whose files the command line's
//! two concurrent runs must write byte for byte (the determinism test);
//! others run it again (the slow-rotation scenario, a failing compile).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use crate::tools::available;

use rotmod::Scenario;
use rotmod::numeric::proof::crosscheck::{Comparison, TOLERANCE, cases, compare, tolerance};
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real as _;
use rotmod::output::figures::data::fig3;
use rotmod::output::reports::reproduce::{CROSSCHECK_PERIODS, check_numeric};
use rotmod::output::reports::reproduce::{Summary, reproduce};
use rotmod::output::reports::tables::table2_table;
use rotmod::paper::table2::table2;

fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG is XML");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .map(|t| t.trim().to_string())
        .collect()
}

/// Whether pdflatex runs; when it does not, `check` is skipped outside CI
/// and fails the test under `CI=true` (`tools::available`).
fn has_pdflatex(check: &str) -> bool {
    available("pdflatex", &["--version"], check)
}

/// A fresh temporary directory for `tag`.
fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

pub(super) struct Run {
    pub(super) dir: PathBuf,
    summary: Summary,
}

/// The paper's scenario, reproduced once for the tests that read its files.
pub(super) fn paper_run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = temp_dir("reproduce-paper");
        let summary = reproduce(&Scenario::paper_experiment(), &dir, &mut |_| {}).unwrap();
        Run { dir, summary }
    })
}

fn file_name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

/// The file names (and `*` patterns) of the README's table "What
/// `reproduce` writes".
fn readme_files() -> Vec<String> {
    let readme = include_str!("../../README.md");
    let section = readme.split("## What `reproduce` writes").nth(1).unwrap();
    let section = section.split("\n## ").next().unwrap();
    let mut out = Vec::new();
    for row in section.lines().filter(|l| l.starts_with("| `")) {
        let first = row.split('|').nth(1).unwrap();
        out.extend(first.split('`').skip(1).step_by(2).map(str::to_string));
    }
    out
}

fn matches(pattern: &str, name: &str) -> bool {
    match pattern.split_once('*') {
        Some((head, tail)) => {
            name.len() >= head.len() + tail.len() && name.starts_with(head) && name.ends_with(tail)
        }
        None => pattern == name,
    }
}

#[test]
fn reproduce_writes_every_artifact_the_readme_lists() {
    let Run { dir, summary } = paper_run();
    let mut written: Vec<String> = summary.written.iter().map(|p| file_name(p)).collect();
    if summary.pdf.is_some() {
        written.push("report.pdf".into());
    } else {
        assert!(
            !has_pdflatex("report.pdf among the files"),
            "pdflatex is installed but made no PDF"
        );
    }
    // What it says it wrote is what is there: every file non-empty, and
    // nothing else (no report.aux, no report.log).
    let mut present: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| file_name(&e.unwrap().path()))
        .collect();
    present.sort();
    let mut listed = written.clone();
    listed.sort();
    assert_eq!(present, listed);
    for name in &written {
        let len = std::fs::metadata(dir.join(name)).unwrap().len();
        assert!(len > 0, "{name} is empty");
    }
    // The README's table lists exactly these.
    let readme = readme_files();
    for name in &written {
        assert!(
            readme.iter().any(|p| matches(p, name)),
            "{name} is written but not in the README's table ({readme:?})"
        );
    }
    for pattern in &readme {
        let absent_pdf = pattern == "report.pdf" && summary.pdf.is_none();
        assert!(
            absent_pdf || written.iter().any(|n| matches(pattern, n)),
            "the README lists {pattern}, which is not written ({written:?})"
        );
    }
    for name in ["verdicts.tex", "fig3-a.dat", "fig3-b-sim.dat"] {
        assert!(written.iter().any(|n| n == name), "{name}");
    }
    let c = summary.counts;
    assert_eq!(
        c.agree.total + c.differ.total + c.unsolved + c.illegible,
        rotmod::paper::claims::paper_claims().len()
    );
    assert_eq!(
        c,
        rotmod::paper::counts::Counts::of(&rotmod::paper::claims::verify_paper())
    );
    // Each .dat file opens with its columns and their units.
    for name in written.iter().filter(|n| n.ends_with(".dat")) {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        let first = text.lines().next().unwrap();
        assert!(
            first.starts_with("# t: time (minutes); ")
                && ["(m/s)", "(km)", "(arcsec)", "(ratio)"]
                    .iter()
                    .any(|u| first.contains(u)),
            "{name}: {first}"
        );
    }
    let fig = texts(&std::fs::read_to_string(dir.join("fig3.svg")).unwrap());
    for label in ["time, min", "velocity error, m/s", "position error, km"] {
        assert!(fig.iter().any(|t| t == label), "{label} not in fig3.svg");
    }
    for panel in ["A: ", "B: ", "C: ", "D: ", "B, detail: "] {
        assert_eq!(
            fig.iter().filter(|t| t.starts_with(panel)).count(),
            1,
            "panel {panel}"
        );
    }
    let eff = texts(&std::fs::read_to_string(dir.join("efficiency.svg")).unwrap());
    assert!(eff.iter().any(|t| t == "operating time T, h"));
    // The PDF's Fig. 3 draws the simulation too, in every panel.
    let report = std::fs::read_to_string(dir.join("report.tex")).unwrap();
    for letter in ['a', 'b', 'c', 'd', 'e'] {
        let plot = "only marks, mark=*, mark size=0.9pt] table[x=t, y=x";
        let data = format!("] {{fig3-{letter}-sim.dat}};");
        assert!(
            report
                .lines()
                .any(|l| l.contains(plot) && l.contains(&data)),
            "panel {letter} of the PDF has no simulated points"
        );
    }
    // Every column the PDF plots is in the file it reads, and every filled
    // band is a closed polygon: forward in time along its upper edge, back
    // over the same times along its lower edge, never crossing.
    for line in report.lines().filter(|l| l.contains("table[x=")) {
        let keys = line.split("table[").nth(1).unwrap();
        let (keys, rest) = keys.split_once("] {").unwrap();
        let file = rest.split('}').next().unwrap();
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let header: Vec<&str> = (text.lines())
            .find(|l| !l.starts_with('#'))
            .unwrap()
            .split(' ')
            .collect();
        for key in keys.split(", ") {
            let column = key.split('=').nth(1).unwrap();
            assert!(
                header.contains(&column),
                "{file} has no column {column}: {line}"
            );
        }
        if line.ends_with("-- cycle;") {
            let rows: Vec<Vec<f64>> = (text.lines())
                .filter(|l| !l.starts_with('#'))
                .skip(1)
                .map(|l| l.split(' ').map(|v| v.parse().unwrap()).collect())
                .collect();
            let n = rows.len() / 2;
            assert_eq!(rows.len(), 2 * n, "{file}");
            for k in 0..n {
                let (upper, lower) = (&rows[k], &rows[2 * n - 1 - k]);
                assert_eq!(upper[0], lower[0], "{file}: row {k} and its return");
                assert!(
                    k == 0 || rows[k - 1][0] < upper[0],
                    "{file}: row {k} goes back in time"
                );
                for c in 1..upper.len() {
                    assert!(
                        upper[c] >= lower[c],
                        "{file}: column {c} crosses at row {k}"
                    );
                }
            }
        }
    }
    // The errata in out/ are the committed ones.
    assert_eq!(
        std::fs::read_to_string(dir.join("errata.md")).unwrap(),
        include_str!("../../docs/errata.md")
    );
}

/// The entry names of matrices.tex (`Mxx`, `bx`), block by block: a block
/// is a section title or a ΔV/ΔS line, and the entries under it.
fn matrix_blocks(tex: &str) -> Vec<(String, Vec<String>)> {
    let mut blocks: Vec<(String, Vec<String>)> = Vec::new();
    for line in tex.lines() {
        if let Some(title) = line.strip_prefix("\\subsection*{") {
            blocks.push((title.trim_end_matches('}').to_string(), Vec::new()));
        } else if line.starts_with("$\\Delta V_P") {
            blocks.push(("∆VP (T ) = M AP + b".into(), Vec::new()));
        } else if line.starts_with("$\\Delta S_P") {
            blocks.push(("∆SP (T ) = M AP + b".into(), Vec::new()));
        } else if let Some((name, _)) = line.split_once(" &= ") {
            let name: String = name.chars().filter(|c| c.is_alphanumeric()).collect();
            blocks.last_mut().unwrap().1.push(name);
        }
    }
    blocks
}

#[test]
fn report_pdf_has_every_entry_and_nothing_off_the_page() {
    let Run { dir, summary } = paper_run();
    if !has_pdflatex("report.pdf") {
        return;
    }
    // No box over 1 pt off the page (the log, kept when there is one).
    assert!(
        summary.overfull.is_empty(),
        "{:?} (see {})",
        summary.overfull,
        dir.join("report.log").display()
    );
    if !available("pdftotext", &["-v"], "the PDF's text (poppler-utils)") {
        return;
    }
    let out = Command::new("pdftotext")
        .args(["-layout", "report.pdf", "-"])
        .current_dir(dir)
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    // Every entry of matrices.tex, in its block, in order.
    let tex = std::fs::read_to_string(dir.join("matrices.tex")).unwrap();
    let blocks = matrix_blocks(&tex);
    assert_eq!(blocks.len(), 15, "5 sections, ΔV and ΔS each");
    let mut at = text.find("Derived matrices").expect("the matrices section");
    let mut entries = 0;
    for (heading, names) in &blocks {
        at += text[at..]
            .find(heading.as_str())
            .unwrap_or_else(|| panic!("{heading} not in the PDF"));
        at += heading.len();
        for name in names {
            let entry = format!("{name} =");
            let found = text[at..].find(&entry);
            let next_heading = (blocks.iter())
                .filter_map(|(h, _)| text[at..].find(h.as_str()))
                .min()
                .unwrap_or(usize::MAX);
            match found {
                Some(i) if i < next_heading => at += i + entry.len(),
                _ => panic!("{name} of \"{heading}\" is not in the PDF"),
            }
            entries += 1;
        }
    }
    assert!(entries > 80, "{entries} entries");
}

/// The shipped scenario `name`, with Unicode added to its name, as a user
/// writes it: it must typeset.
fn with_unicode_name(name: &str) -> Scenario {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"))
        .join(format!("{name}.toml"));
    let mut s = Scenario::load(&path).unwrap();
    s.name = format!(
        "{} (Δφ = {} rad, ω = {} rad/s, Ω ± 1°)",
        s.name,
        s.angle_error,
        s.rate().unwrap()
    );
    s
}

/// Reproduces `s` (the shipped scenario `name`) by the library into a
/// folder that an earlier run of the paper's scenario left files in.
fn reproduce_over_stale_files(name: &str, s: &Scenario) -> Run {
    let dir = temp_dir(&format!("reproduce-{name}"));
    // An earlier run of the paper's scenario left files this one does not
    // write (its noise tables, a panel E of Fig. 3, a PDF): none may stay.
    std::fs::create_dir_all(&dir).unwrap();
    for stale in [
        "table2-noise.tex",
        "fig3-e-noise.dat",
        "report.pdf",
        "report.log",
    ] {
        std::fs::write(dir.join(stale), "stale").unwrap();
    }
    let summary = reproduce(s, &dir, &mut |_| {}).unwrap_or_else(|e| panic!("{name}: {e}"));
    Run { dir, summary }
}

/// The tactical-grade scenario with its Unicode name, reproduced once: its
/// folder is checked as a shipped scenario's, and is what the command
/// line's runs of the same scenario must write byte for byte. One run
/// where there were two (a second run of the paper's scenario served only
/// the comparison of bytes).
fn tactical_run() -> &'static (Scenario, Run) {
    static RUN: OnceLock<(Scenario, Run)> = OnceLock::new();
    RUN.get_or_init(|| {
        let s = with_unicode_name("tactical-grade");
        let run = reproduce_over_stale_files("tactical-grade", &s);
        (s, run)
    })
}

/// Checks what the run of the shipped scenario `name` (as `s`) wrote.
fn check_shipped(name: &str, s: &Scenario, Run { dir, summary }: &Run) {
    let mut present: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| file_name(&e.unwrap().path()))
        .collect();
    present.sort();
    let mut listed: Vec<String> = summary.written.iter().map(|p| file_name(p)).collect();
    listed.extend(summary.pdf.as_ref().map(|_| "report.pdf".to_string()));
    listed.sort();
    assert_eq!(
        present, listed,
        "{name}: the folder holds what the run wrote"
    );
    if has_pdflatex(&format!("{name}'s report.pdf")) {
        assert!(summary.pdf.is_some(), "{name}: no PDF");
        assert!(
            summary.overfull.is_empty(),
            "{name}: {:?}",
            summary.overfull
        );
    }
    for p in &summary.written {
        assert!(std::fs::metadata(p).unwrap().len() > 0, "{}", p.display());
    }
    // Table 2 of this scenario, not of the paper's: each of its maxima over
    // [0, T] (4 decimals in the table) is in the file written.
    let rows = table2(&s.with_rate(0.0), s);
    let t2 = table2_table(&rows, false);
    assert_eq!(t2.rows.len(), 2 * rows.len(), "two modes per quantity");
    let written = std::fs::read_to_string(dir.join("table2.tex")).unwrap();
    for row in &rows {
        for mode in &row.modes {
            let figure = format!("{:.4}", mode.maximum);
            assert!(
                written.contains(&figure),
                "{name}: {figure} not in table2.tex"
            );
        }
    }
    let fig = fig3(s, 200);
    assert!(fig.panels.iter().all(|p| {
        (p.closed.iter().chain(&p.simulated)).all(|c| {
            !c.points.is_empty() && c.points.iter().all(|(t, v)| t.is_finite() && v.is_finite())
        })
    }));
}

#[test]
fn reproduce_works_with_the_tactical_grade_scenario() {
    let (s, run) = tactical_run();
    check_shipped("tactical-grade", s, run);
}

#[test]
fn reproduce_works_with_the_slow_rotation_scenario() {
    let s = with_unicode_name("slow-rotation");
    let run = reproduce_over_stale_files("slow-rotation", &s);
    check_shipped("slow-rotation", &s, &run);
    let _ = std::fs::remove_dir_all(&run.dir);
}

#[test]
fn a_failed_pdf_is_a_failed_run() {
    if !has_pdflatex("a failed compile") {
        return;
    }
    // A character no LaTeX font here has (runic): pdflatex stops, and so
    // must `rotmod reproduce`, naming the log.
    let dir = temp_dir("reproduce-runic");
    std::fs::create_dir_all(&dir).unwrap();
    let paper = include_str!("../../scenarios/paper-stim300.toml");
    let (_, rest) = paper.split_once("\n[platform]").unwrap();
    let scenario = dir.join("runic.toml");
    std::fs::write(&scenario, format!("name = \"ᚠ\"\n[platform]{rest}")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(["reproduce", "--scenario"])
        .arg(&scenario)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("pdflatex failed: ! LaTeX Error: Unicode character ᚠ"),
        "{stderr}"
    );
    assert!(stderr.contains("report.log"), "{stderr}");
    assert!(dir.join("out/report.log").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}

/// `comparisons` as if the closed forms had been evaluated in f64: the
/// regression the numeric gate exists to catch.
fn in_f64(comparisons: &[Comparison]) -> Vec<Comparison> {
    comparisons
        .iter()
        .filter(|c| c.discrepancy > 0.0)
        .map(|c| {
            // discrepancy = |closed − quadrature| / scale: keep the scale.
            let scale = (c.closed - c.quadrature).abs().to_f64() / c.discrepancy;
            let closed = D::from(c.closed.to_f64());
            Comparison {
                closed,
                discrepancy: (closed - c.quadrature).abs().to_f64() / scale,
                ..c.clone()
            }
        })
        .collect()
}

#[test]
fn the_numeric_gate_catches_a_planted_error() {
    let periods = 10.0;
    let real = compare(&cases()[..6], periods).unwrap();
    let worst = check_numeric(&real, tolerance(periods)).unwrap();
    assert!(worst < 1e-24, "{worst:e}");
    // A closed form rounded to f64 is off by ~1e-17: caught by the
    // tolerance of 1e-20, not by the 1e-12 it replaced.
    let planted = in_f64(&real);
    let err = check_numeric(&planted, TOLERANCE).unwrap_err().to_string();
    assert!(
        err.starts_with("closed forms vs quadrature: at 1e1 periods, "),
        "{err}"
    );
    assert!(err.ends_with("(tolerance 1e-20)"), "{err}");
    assert!(check_numeric(&planted, 1e-12).is_ok());
    // Nothing compared, or a NaN, is a failure too.
    assert_eq!(
        check_numeric(&[], TOLERANCE).unwrap_err().to_string(),
        "closed forms vs quadrature: no entry was compared (tolerance 1e-20)"
    );
    let mut nan = real.clone();
    nan[3].discrepancy = f64::NAN;
    assert!(check_numeric(&nan, TOLERANCE).is_err());
    // reproduce holds its run to the tolerance at its length.
    assert_eq!(tolerance(CROSSCHECK_PERIODS), TOLERANCE);
    assert!(paper_run().summary.worst_discrepancy <= TOLERANCE);
}

/// The report's comparison of the schemes: its files and figures are
/// there (the table's numbers are checked against closed forms in
/// [`schemes_table`](super::schemes_table)).
#[test]
fn the_report_compares_the_shipped_schemes() {
    let Run { dir, .. } = paper_run();
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let report = read("report.tex");
    assert!(report.contains("\\input{schemes.tex}"));
    assert!(report.contains("table[x=t, y=fourstage180] {schemes-growth.dat};"));
    // The sentence's figure is the static platform's max |dS_xz|, b_xz·T²/2
    // = 385.2 km (b_xz = |(0.023, 0.013)| m/s², T = 5400 s).
    assert!(
        report.contains("peaks at 385 km under static (the worst scheme)"),
        "{report}"
    );
    // One legend entry per scheme, each drawn (none is 0 throughout).
    let svg = texts(&read("schemes-growth.svg"));
    for (name, _) in rotmod::model::schedule::schemes::SHIPPED_SCHEMES {
        assert!(svg.iter().any(|t| t == name), "{name} not in the legend");
    }
    assert!(
        svg.iter()
            .any(|t| t == "horizontal position error |dS_xz|, km")
    );
    let data = read("schemes-growth.dat");
    let rows_of_data = data.lines().filter(|l| !l.starts_with('#')).count();
    assert_eq!(
        rows_of_data,
        1 + rotmod::output::figures::scheme_growth::GROWTH_POINTS,
        "header and points"
    );
}

/// The README's table of what `reproduce` writes is the list of names
/// `reproduce` may replace, and pdflatex's by-products.
#[test]
fn the_files_reproduce_may_replace_are_the_readmes() {
    let mut readme = readme_files();
    readme.extend(
        [
            "report.log",
            "report-figure-*.log",
            "report-figure-*.tex",
            "report.aux",
            "report.out",
        ]
        .map(String::from),
    );
    readme.sort();
    let mut artifacts: Vec<String> = rotmod::output::reports::out_folder::ARTIFACTS
        .iter()
        .map(|s| s.to_string())
        .collect();
    artifacts.sort();
    assert_eq!(readme, artifacts);
    assert!(rotmod::output::reports::out_folder::is_artifact(
        "fig3-b-sim.dat"
    ));
    assert!(!rotmod::output::reports::out_folder::is_artifact(
        "notes.txt"
    ));
    // A figure job's log kept for an overfull box or a failure, and its job
    // file: a run into that folder refused it before (hostile-18r).
    for kept in ["report-figure-gyro-psi.log", "report-figure-fig3-cde.tex"] {
        assert!(
            rotmod::output::reports::out_folder::is_artifact(kept),
            "{kept}"
        );
    }
    assert!(!rotmod::output::reports::out_folder::is_artifact(
        "report-figure-x.png"
    ));
    assert!(!rotmod::output::reports::out_folder::is_artifact(
        "fig3-.txt"
    ));
}

/// The file names `wrote PATH` lines of a run's stderr name, and that
/// line's folder.
fn reported(stderr: &str) -> Vec<String> {
    let mut names: Vec<String> = (stderr.lines())
        .filter_map(|l| l.strip_prefix("wrote "))
        .map(|p| file_name(Path::new(p)))
        .collect();
    names.sort();
    names
}

/// Two runs of the command line into one folder at once leave one run's
/// folder, whole; and it is, byte for byte, what the library wrote for the
/// same scenario in this process (the determinism test: every file,
/// report.pdf included, the same in another process).
#[test]
fn two_concurrent_runs_leave_one_complete_folder() {
    let (reference, first) = tactical_run();
    let dir = temp_dir("reproduce-concurrent");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out");
    // The tactical-grade file under the reference's Unicode name.
    let shipped = include_str!("../../scenarios/tactical-grade.toml");
    let (head, tail) = shipped.split_once("\nname = ").unwrap();
    let tail = &tail[tail.find('\n').unwrap()..];
    let name = toml::Value::String(reference.name.clone());
    let scenario = dir.join("tactical-grade.toml");
    std::fs::write(&scenario, format!("{head}\nname = {name}{tail}")).unwrap();
    assert_eq!(&Scenario::load(&scenario).unwrap(), reference);
    let start = || {
        Command::new(env!("CARGO_BIN_EXE_rotmod"))
            .args(["reproduce", "--scenario"])
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let runs = [start(), start()];
    let mut lists = Vec::new();
    for run in runs {
        let o = run.wait_with_output().unwrap();
        let (stdout, stderr) = (
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr),
        );
        assert_eq!(o.status.code(), Some(0), "{stderr}");
        if has_pdflatex("the report.pdf of two concurrent runs") {
            assert!(stdout.contains("/out/report.pdf"), "{stdout}");
        }
        lists.push(reported(&stderr));
    }
    // The folder is one run's, whole: what each said it wrote is there,
    // and nothing else (no log, no aux, no half of the other run).
    let mut present: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| file_name(&e.unwrap().path()))
        .collect();
    present.sort();
    for list in &lists {
        assert_eq!(&present, list);
    }
    // No fresh or moved-aside folder is left beside it.
    let mut beside: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| file_name(&e.unwrap().path()))
        .collect();
    beside.sort();
    assert_eq!(beside, ["out", "tactical-grade.toml"]);
    // The same files as the library's run, with the same bytes.
    let mut names: Vec<String> = first.summary.written.iter().map(|p| file_name(p)).collect();
    names.extend(first.summary.pdf.as_ref().map(|_| "report.pdf".to_string()));
    names.sort();
    assert_eq!(present, names);
    for name in &names {
        let (a, b) = (
            std::fs::read(first.dir.join(name)).unwrap(),
            std::fs::read(out.join(name)).unwrap(),
        );
        assert!(a == b, "{name} differs between two runs");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
