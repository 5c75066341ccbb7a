//! report.tex into report.pdf: pdflatex run until its references settle,
//! reproducibly (no date, no ID), its failures as errors naming the log,
//! its overfull boxes as warnings.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::output::reports::reproduce_error::ReproduceError;

/// The most pdflatex runs: longtable settles its column widths in the
/// second; a reference that still moves after the fourth never will.
const PDFLATEX_RUNS: usize = 4;

/// The first run, with the figures left out (`report.tex` skips them when
/// this macro is defined): the only reference to settle is the verdicts'
/// longtable, whose widths do not depend on the figures, and the figures
/// are most of a run's time. The runs after it are whole, and give the
/// bytes two whole runs give.
const WITHOUT_FIGURES: &str = "\\def\\rotmodnofigures{}\\input{report.tex}";

/// The job names of the figure jobs are this and the figure's name: each
/// figure of `report.tex` (`\rotmodfigure{name}`) is compiled alone, beside
/// the first run and each other, to `report-figure-name.pdf`, which the
/// whole runs include rather than typeset the figure again. So a whole
/// run costs about the first run's time however many figures the report
/// has, and the figures share the cores.
pub(crate) const FIGURE_JOB_PREFIX: &str = "report-figure-";

/// The names of the figures `tex` declares, in order.
fn figure_names(tex: &str) -> Vec<String> {
    tex.split("\\rotmodfigure{")
        .skip(1)
        .filter_map(|rest| rest.split_once('}').map(|(name, _)| name.to_string()))
        .collect()
}

/// The input of figure `name`'s job: the preamble of `report` and the
/// figure's block alone, in the body's group as in the report, so that the
/// job reads and typesets only what it ships (the rest of the body, typeset
/// into a dropped box, cost each job about a whole run). `None` when
/// `report` has no such block or no `\begin{document}` (the job then reads
/// the whole report, which ships the same page).
fn figure_job_tex(report: &str, name: &str) -> Option<String> {
    const BEGIN: &str = "\\begin{document}";
    const END: &str = "\\rotmodfigureend";
    let preamble = &report[..report.find(BEGIN)? + BEGIN.len()];
    let start = report.find(&format!("\\rotmodfigure{{{name}}}"))?;
    let block = &report[start..];
    let block = &block[..block.find(END)? + END.len()];
    Some(format!(
        "\\def\\rotmodonly{{{name}}}{preamble}\n\\rotmodbody\n{block}\n\\rotmodbodyend\n\\end{{document}}\n"
    ))
}

/// One pdflatex run in `dir`: its job name and its input, and the file
/// written for it (`input` names it), when there is one.
struct Job {
    name: String,
    input: String,
    file: Option<String>,
}

/// An overfull box up to this much (pt) is invisible; over it, text runs
/// into the margin or off the page.
const OVERFULL_PT: f64 = 1.0;

/// A compiled report.
pub(crate) struct Pdf {
    pub(crate) path: PathBuf,
    /// Overfull boxes over [`OVERFULL_PT`], as the log gives them.
    pub(crate) overfull: Vec<String>,
}

/// [`first_error`] of a log without a `!` line.
const NO_ERROR_IN_LOG: &str = "no error message in the log";

/// The error pdflatex stopped on: the log's first `!` line and the lines
/// that continue it.
fn first_error(log: &str) -> String {
    let mut lines = log.lines().skip_while(|l| !l.starts_with('!'));
    let Some(first) = lines.next() else {
        return NO_ERROR_IN_LOG.into();
    };
    let rest = lines
        .take_while(|l| !l.trim().is_empty() && !l.starts_with("l."))
        .take(2);
    let text: Vec<&str> = std::iter::once(first).chain(rest).collect();
    text.join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The overfull boxes of `log` over [`OVERFULL_PT`].
fn overfull(log: &str) -> Vec<String> {
    log.lines()
        .filter(|l| l.starts_with("Overfull \\"))
        .filter(|l| {
            let size = l.split('(').nth(1).and_then(|r| r.split("pt").next());
            size.and_then(|s| s.parse::<f64>().ok())
                .is_none_or(|pt| pt > OVERFULL_PT)
        })
        .map(|l| l.trim().to_string())
        .collect()
}

/// Runs `program` (pdflatex) on report.tex in `dir` until its references
/// settle: the PDF, `None` when `program` is not on PATH (a notice, not an
/// error: report.tex is complete), or an error when it fails. The first
/// run and the figure jobs ([`FIGURE_JOB_PREFIX`]) go in parallel (rayon's
/// pool). report.aux and the figure jobs' files are removed, and a log
/// unless it records an overfull box. Files are named in messages by their
/// place in `shown`, the folder `dir` becomes.
pub(crate) fn compile_pdf(
    dir: &Path,
    shown: &Path,
    program: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Option<Pdf>, ReproduceError> {
    let tex = shown.join("report.tex");
    // The job's own input (a figure's job file, kept) and its log where
    // pdflatex wrote one; and no PDF: a failed run's is not the report.
    let failed = |job: &Job, reason: String| {
        let _ = std::fs::remove_file(dir.join("report.pdf"));
        let log = format!("{}.log", job.name);
        ReproduceError::Pdf {
            tex: match &job.file {
                Some(_) => shown.join(&job.input),
                None => tex.clone(),
            }
            .display()
            .to_string(),
            log: if dir.join(&log).is_file() {
                format!("log: {}", shown.join(&log).display())
            } else {
                format!("{} wrote no log", job.name)
            },
            // An empty log has no error to quote: pdflatex's exit says it.
            reason: if dir.join(&log).is_file() || reason != NO_ERROR_IN_LOG {
                reason
            } else {
                format!("{program} exited with an error")
            },
        }
    };
    let report = std::fs::read_to_string(dir.join("report.tex")).unwrap_or_default();
    let figures: Vec<Job> = figure_names(&report)
        .into_iter()
        .map(|figure| {
            let name = format!("{FIGURE_JOB_PREFIX}{figure}");
            match figure_job_tex(&report, &figure) {
                Some(text) => Job {
                    input: format!("{name}.tex"),
                    file: Some(text),
                    name,
                },
                None => Job {
                    name,
                    input: format!("\\def\\rotmodonly{{{figure}}}\\input{{report.tex}}"),
                    file: None,
                },
            }
        })
        .collect();
    let whole = Job {
        name: "report".into(),
        input: "report.tex".into(),
        file: None,
    };
    let first = Job {
        name: "report".into(),
        input: WITHOUT_FIGURES.into(),
        file: None,
    };
    let remove = |job: &Job, extension: &str| {
        let _ = std::fs::remove_file(dir.join(format!("{}.{extension}", job.name)));
    };
    // The auxiliary files and the figure jobs' PDFs go, and the logs and
    // job files but those of the jobs named in `keep` (a failed one, one
    // with an overfull box: its log's line numbers are its job file's).
    let clean = |keep: &[&str]| {
        for job in figures.iter().chain([&whole]) {
            remove(job, "aux");
            if !std::ptr::eq(job, &whole) {
                remove(job, "pdf");
            }
            if !keep.contains(&job.name.as_str()) {
                if job.file.is_some() {
                    remove(job, "tex");
                }
                remove(job, "log");
            }
        }
    };
    // Stale files would make this run depend on the last one.
    clean(&[]);
    for job in &figures {
        if let Some(text) = &job.file {
            std::fs::write(dir.join(&job.input), text).map_err(|reason| ReproduceError::Write {
                path: shown.join(&job.input).display().to_string(),
                reason,
            })?;
        }
    }
    // The figures first, in the report's order (Fig. 3's first row, the
    // longest, first), the first run last; its result is read first, as a
    // document's error stops every job.
    let mut parallel: Vec<&Job> = figures.iter().collect();
    parallel.push(&first);
    let mut statuses = run_in_order(&parallel, |job| run_job(dir, program, job));
    statuses.rotate_right(1);
    let mut logs = Vec::new();
    for (job, status) in statuses {
        let log = read_log(dir, job);
        match status {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                clean(&[]);
                progress(&format!(
                    "notice: {program} is not on PATH, so report.pdf was not made; {} is complete (install texlive-latex-base texlive-latex-recommended texlive-pictures for the PDF)",
                    tex.display()
                ));
                return Ok(None);
            }
            Err(e) => {
                clean(&[&job.name]);
                return Err(failed(job, format!("cannot run {program}: {e}")));
            }
            Ok(false) => {
                clean(&[&job.name]);
                return Err(failed(job, first_error(&log)));
            }
            Ok(true) => {}
        }
        // A figure's boxes are in its own log; the first run has no figure.
        if !std::ptr::eq(job, &first) {
            logs.push((job, log));
        }
    }
    let mut log = String::new();
    for run in 1..=PDFLATEX_RUNS {
        let status = run_job(dir, program, &whole)
            .map_err(|e| failed(&whole, format!("cannot run {program}: {e}")))?;
        log = read_log(dir, &whole);
        if !status {
            clean(&["report"]);
            return Err(failed(&whole, first_error(&log)));
        }
        if !log.contains("Rerun") {
            break;
        }
        if run == PDFLATEX_RUNS {
            clean(&["report"]);
            return Err(failed(
                &whole,
                format!(
                    "the references still moved after {PDFLATEX_RUNS} runs (the log asks for a rerun)"
                ),
            ));
        }
    }
    logs.push((&whole, log));
    let mut boxes = Vec::new();
    let mut keep = Vec::new();
    for (job, log) in &logs {
        let found = overfull(log);
        let log_path = shown.join(format!("{}.log", job.name));
        for b in &found {
            progress(&format!(
                "warning: report.pdf: {b}: something runs off the page (see {})",
                log_path.display()
            ));
        }
        if !found.is_empty() {
            keep.push(job.name.as_str());
        }
        boxes.extend(found);
    }
    // The figures' PDFs are in report.pdf now.
    clean(&keep);
    let path = shown.join("report.pdf");
    progress(&format!("wrote {}", path.display()));
    Ok(Some(Pdf {
        path,
        overfull: boxes,
    }))
}

/// `run` of every job, on as many threads as rayon's pool has, each
/// thread taking the next job not yet started, in `jobs`' order: so the
/// longest, put first, start first, and the short ones fill in behind
/// them (rayon's halving of the list could leave the second longest for
/// last). The results in `jobs`' order.
fn run_in_order<'a, T: Send>(
    jobs: &[&'a Job],
    run: impl Fn(&Job) -> T + Sync,
) -> Vec<(&'a Job, T)> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = rayon::current_num_threads().clamp(1, jobs.len().max(1));
    let mut done: Vec<(usize, T)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(job) = jobs.get(i) else { break mine };
                        mine.push((i, run(job)));
                    }
                })
            })
            .collect();
        (workers.into_iter())
            .flat_map(|w| w.join().expect("a pdflatex job's thread does not panic"))
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(i, t)| (jobs[i], t)).collect()
}

/// Runs `program` on `job` in `dir`: whether it succeeded.
fn run_job(dir: &Path, program: &str, job: &Job) -> std::io::Result<bool> {
    // No date and no ID in the PDF (the preamble says so too, for pdfTeX);
    // a SOURCE_DATE_EPOCH of the caller's is kept.
    let epoch = std::env::var_os("SOURCE_DATE_EPOCH").unwrap_or_else(|| "0".into());
    let status = Command::new(program)
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            &format!("-jobname={}", job.name),
            &job.input,
        ])
        .env("SOURCE_DATE_EPOCH", &epoch)
        .env("FORCE_SOURCE_DATE", "1")
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()?;
    Ok(status.success())
}

/// The log of `job`'s last run (empty when there is none).
fn read_log(dir: &Path, job: &Job) -> String {
    std::fs::read(dir.join(format!("{}.log", job.name)))
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default()
}

/// Whether pdflatex is on PATH for the lib test `test`: skipped on a
/// developer's machine without it (with a notice), a failure under
/// `CI=true`, as every test that needs a tool (it passed in silence there).
#[cfg(test)]
pub(crate) fn pdflatex_for(test: &str) -> bool {
    if Command::new("pdflatex").arg("--version").output().is_ok() {
        return true;
    }
    assert_ne!(
        std::env::var("CI").as_deref(),
        Ok("true"),
        "CI=true: pdflatex is not available, and the {test} test needs it"
    );
    eprintln!("notice: pdflatex is not on PATH: the {test} test is skipped");
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_overfull_boxes_over_a_point() {
        let log = "Overfull \\hbox (30.41666pt too wide) in paragraph at lines 2--17\n\
                   Overfull \\hbox (0.5pt too wide) in paragraph at lines 3--4\n\
                   Overfull \\vbox (277.8274pt too high) has occurred while \\output is active []\n\
                   Underfull \\hbox (badness 10000) in paragraph at lines 10--11\n";
        assert_eq!(
            overfull(log),
            [
                "Overfull \\hbox (30.41666pt too wide) in paragraph at lines 2--17",
                "Overfull \\vbox (277.8274pt too high) has occurred while \\output is active []"
            ]
        );
    }

    /// A figure job reads the preamble and its own block, in the body's
    /// group, and nothing else of the body; a figure without a block has
    /// no job file (its job reads the whole report).
    #[test]
    fn a_figure_job_reads_only_its_figure() {
        let report = "\\documentclass{article}\\newcommand\\rotmodfigureend{}\n\\begin{document}\n\\rotmodbody\nText.\n\\rotmodfigure{a}A\\rotmodfigureend\nMore.\n\\rotmodfigure{b}B\\rotmodfigureend\n\\rotmodbodyend\n\\end{document}\n";
        assert_eq!(
            figure_job_tex(report, "b").as_deref(),
            Some(
                "\\def\\rotmodonly{b}\\documentclass{article}\\newcommand\\rotmodfigureend{}\n\\begin{document}\n\\rotmodbody\n\\rotmodfigure{b}B\\rotmodfigureend\n\\rotmodbodyend\n\\end{document}\n"
            )
        );
        assert_eq!(figure_job_tex(report, "c"), None);
        assert_eq!(
            figure_job_tex("\\rotmodfigure{a}A\\rotmodfigureend", "a"),
            None
        );
    }

    /// The results come back in the jobs' order, each with its own job,
    /// however the threads finish them (the first finishes last here).
    #[test]
    fn the_jobs_results_are_in_the_jobs_order() {
        let jobs: Vec<Job> = (0..5)
            .map(|i| Job {
                name: format!("job{i}"),
                input: String::new(),
                file: None,
            })
            .collect();
        let refs: Vec<&Job> = jobs.iter().collect();
        let results = run_in_order(&refs, |job| {
            if job.name == "job0" {
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            job.name.clone()
        });
        for (i, (job, result)) in results.iter().enumerate() {
            assert!(std::ptr::eq(*job, &jobs[i]));
            assert_eq!(result, &format!("job{i}"));
        }
        assert_eq!(results.len(), 5);
    }

    #[test]
    fn the_error_pdflatex_stopped_on() {
        let log = "(./report.tex\n! LaTeX Error: Unicode character \u{16a0} (U+16A0)\n               not set up for use with LaTeX.\n\nSee the LaTeX manual.\n";
        assert_eq!(
            first_error(log),
            "! LaTeX Error: Unicode character \u{16a0} (U+16A0) not set up for use with LaTeX."
        );
        assert_eq!(first_error("all fine"), "no error message in the log");
    }

    #[test]
    fn no_pdflatex_is_a_notice_not_an_error() {
        let out = std::env::temp_dir().join(format!("rotmod-no-pdflatex-{}", std::process::id()));
        std::fs::create_dir_all(&out).unwrap();
        let mut lines = Vec::new();
        let pdf = compile_pdf(&out, &out, "rotmod-no-such-pdflatex", &mut |l| {
            lines.push(l.to_string())
        });
        assert!(matches!(pdf, Ok(None)));
        assert!(
            lines[0].starts_with(
                "notice: rotmod-no-such-pdflatex is not on PATH, so report.pdf was not made"
            ),
            "{lines:?}"
        );
        let _ = std::fs::remove_dir_all(&out);
    }

    /// A pdflatex that fails without writing a log: the error says so
    /// rather than quote an empty log ("no error message in the log")
    /// and name a log that is not there (hostile-18f). `false` stands for
    /// it: it takes any arguments, writes nothing and exits 1.
    #[test]
    fn a_failure_without_a_log_says_so() {
        let out = std::env::temp_dir().join(format!("rotmod-no-log-{}", std::process::id()));
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("report.tex"), "\\documentclass{article}\n").unwrap();
        if Command::new("false").output().is_err() {
            eprintln!("notice: no `false` on PATH: the no-log test is skipped");
            return;
        }
        let err = compile_pdf(&out, &out, "false", &mut |_| {})
            .err()
            .expect("an error")
            .to_string();
        assert!(
            err.ends_with("pdflatex failed: false exited with an error (report wrote no log)"),
            "{err}"
        );
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn a_failed_compile_is_an_error_that_keeps_the_log() {
        if !pdflatex_for("failed-compile") {
            return;
        }
        let out = std::env::temp_dir().join(format!("rotmod-bad-tex-{}", std::process::id()));
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(
            out.join("report.tex"),
            "\\documentclass{article}\\begin{document}\\undefinedcommand\\end{document}\n",
        )
        .unwrap();
        let err = compile_pdf(&out, &out, "pdflatex", &mut |_| {})
            .err()
            .expect("an error");
        let text = err.to_string();
        assert!(
            text.contains("pdflatex failed: ! Undefined control sequence."),
            "{text}"
        );
        assert!(out.join("report.log").is_file(), "the log is kept: {text}");
        let _ = std::fs::remove_dir_all(&out);
    }
}
