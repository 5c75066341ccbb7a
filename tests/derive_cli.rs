//! `rotmod derive` with a scenario and as LaTeX (issue 20).

use crate::cli::rotmod;

/// `derive --scenario` of a continuous rotation ended without a newline,
/// refusing: it gives the scenario's own matrices, for any T, its values
/// named.
#[test]
fn derive_scenario_of_a_continuous_rotation_gives_its_matrices() {
    let (code, out, err) = rotmod(&["derive", "--scenario", "scenarios/tactical-grade.toml"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.ends_with('\n'), "{out}");
    let title = out.lines().next().unwrap();
    assert!(
        title.contains("scenarios/tactical-grade.toml")
            && title.contains("rate w = 0.6283185307179586 rad/s")
            && title.contains("dphi = 0.001 rad")
            && title.contains("T = 3600 s")
            && title.contains("any T"),
        "{title}"
    );
    // The forms for any T, as `derive --periods any` prints them.
    let (_, any, _) = rotmod(&["derive", "--periods", "any"]);
    let body = |s: &str| s.split_once('\n').unwrap().1.to_string();
    assert_eq!(body(&out), body(&any));
    // A static platform: the static INS's forms, not a division by ω = 0.
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml")
        .unwrap()
        .replace("rate = 0.63 ", "rate = 0.0 ");
    let path = std::env::temp_dir().join(format!("rotmod-static-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = rotmod(&["derive", "--scenario", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("static platform (rate 0)") && !out.contains("w^-1"),
        "{out}"
    );
}

/// The widths in pt of the overfull boxes a pdflatex log reports, `\hbox`
/// (too wide) and `\vbox` (too high).
fn overfull_points(log: &str) -> Vec<f64> {
    log.lines()
        .filter_map(|l| l.strip_prefix("Overfull \\"))
        .filter_map(|l| l.split_once(" (")?.1.split_once("pt too ")?.0.parse().ok())
        .collect()
}

#[test]
fn the_overfull_check_reads_both_kinds() {
    let log = "Overfull \\hbox (913.2pt too wide) detected at line 57\n[]\n\
               Overfull \\vbox (5243.03333pt too high) has occurred while \\output is active []\n\
               Underfull \\hbox (badness 10000) in paragraph at lines 3--4\n";
    assert_eq!(overfull_points(log), vec![913.2, 5243.03333]);
}

/// `derive --format latex` was overfull by up to 1046 pt (complete, whole
/// periods), 3304 pt (any T), 160 pt (a schedule) and 4674 pt (`--noise`,
/// then an entry taller than a page): each output, wrapped in a minimal
/// article, typesets within the text width and height.
#[test]
fn derive_latex_fits_the_page() {
    if !crate::tools::available(
        "pdflatex",
        &["--version"],
        "the LaTeX of derive fits the page",
    ) {
        return;
    }
    // Under 1 pt: a box that much too wide is invisible on paper; TeX's
    // own tolerance (\hfuzz) is 0.1 pt, and what was fixed was 40-4700 pt.
    const LIMIT_PT: f64 = 1.0;
    let mut cases: Vec<Vec<&str>> = vec![
        vec!["derive", "--format", "latex"],
        vec!["derive", "--periods", "any", "--format", "latex"],
        vec![
            "derive",
            "--periods",
            "any",
            "--model",
            "paper",
            "--dphi",
            "first-order",
            "--format",
            "latex",
        ],
        vec!["derive", "--noise", "--format", "latex"],
        vec![
            "derive",
            "--scenario",
            "scenarios/tactical-grade.toml",
            "--format",
            "latex",
        ],
    ];
    let schedules = [
        "scenarios/schemes/dual-axis-16.toml",
        "scenarios/schemes/four-stage-180.toml",
        "scenarios/schemes/indexing-4.toml",
        "scenarios/schemes/reversing.toml",
        "scenarios/schemes/static.toml",
        "scenarios/examples/indexing-8.toml",
        "scenarios/examples/three-position-120.toml",
    ];
    for s in &schedules {
        cases.push(vec!["derive", "--scenario", s, "--format", "latex"]);
    }
    let folder = std::env::temp_dir().join(format!("rotmod-derive-latex-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let mut bad = Vec::new();
    for (k, args) in cases.iter().enumerate() {
        let (code, out, err) = rotmod(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let tex = format!(
            "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{out}\\end{{document}}\n"
        );
        let name = format!("case{k}");
        std::fs::write(folder.join(format!("{name}.tex")), tex).unwrap();
        let run = std::process::Command::new("pdflatex")
            .args([
                "-interaction=nonstopmode",
                "-halt-on-error",
                &format!("{name}.tex"),
            ])
            .current_dir(&folder)
            .output()
            .unwrap();
        let log = std::fs::read_to_string(folder.join(format!("{name}.log"))).unwrap();
        assert!(run.status.success(), "{args:?}: pdflatex failed:\n{log}");
        let worst = overfull_points(&log).into_iter().fold(0.0, f64::max);
        if worst > LIMIT_PT {
            bad.push(format!("{args:?}: overfull by {worst} pt"));
        }
    }
    let _ = std::fs::remove_dir_all(&folder);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
