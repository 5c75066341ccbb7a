//! The gyro section of `reproduce`'s report (issue 18): its table and
//! figures, held to forms worked out here by hand for the two schemes
//! where they are short, and its source of gyro errors, which it states.
//!
//! With the gyros on the block, Δω_O = (G1 + G2)·ω_rel + G0 and
//! dψ/dt = C(t)ᵀ·Δω_O, dΔV/dt = ψ × A_P (the gyros' part), ψ(0) = 0:
//!
//! - `static`: C = I, ω_rel = 0, so ψ(t) = G0·t, ΔV(T) = (G0 × A_P)·T²/2,
//!   ΔS(T) = (G0 × A_P)·T³/6.
//! - `continuous` about y at ω: ω_rel = (0, −ω, 0) and C turns about y,
//!   which keeps the y component: ψ_y(T) = (G0y − G1y·ω)·T (G2 has a zero
//!   diagonal, so it adds nothing to y).
//!
//! Tolerance: the tables print five significant digits, within 5e-5 of
//! the value; 6e-5 leaves room for f64 rounding. The data files print
//! seven (`{:.6e}`): 1e-6.

use std::path::Path;

use super::files::paper_run;
use rotmod::Scenario;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::model::sources::Source;

const PRINTED: f64 = 6e-5;
const DATA: f64 = 1e-6;
const ARCSEC: f64 = std::f64::consts::PI / 180.0 / 3600.0;
const RINS: &str = include_str!("../../scenarios/rins-tactical.toml");

/// A cell as a number: `$1.4267\times10^{2}$`, `0.0000` or `1.4267e2`.
fn number(cell: &str) -> f64 {
    let c = cell.trim().trim_matches('$');
    let c = c.replace("\\times10^{", "e").replace('}', "");
    c.parse()
        .unwrap_or_else(|_| panic!("`{cell}` is not a number"))
}

/// The numbers of the row of `scheme` in a Markdown table.
fn markdown_row(text: &str, scheme: &str) -> Vec<f64> {
    let line = text
        .lines()
        .find(|l| l.starts_with(&format!("| {scheme} |")))
        .unwrap_or_else(|| panic!("no row {scheme}:\n{text}"));
    let cells: Vec<&str> = line.trim_matches('|').split('|').collect();
    cells[1..].iter().map(|c| number(c)).collect()
}

fn close(printed: f64, exact: f64, tolerance: f64) -> bool {
    (printed - exact).abs() <= tolerance * exact.abs()
}

/// The gyro bias and scale of `s` (diagonals), and A_P.
fn gyros(s: &Scenario) -> ([f64; 3], [f64; 3]) {
    let d = |source| {
        let m = s.error(source);
        [m[(0, 0)], m[(1, 1)], m[(2, 2)]]
    };
    (d(Source::GyroBias), d(Source::GyroScale))
}

/// The static and continuous rows of `gyro-schemes.md` in `dir`, against
/// the forms above for the gyros of `gyro_file` and the motion and T of
/// `scenario`.
fn check_rows(dir: &Path, scenario: &Scenario, gyro_file: &Scenario) {
    let md = std::fs::read_to_string(dir.join("gyro-schemes.md")).unwrap();
    let (bias, scale) = gyros(gyro_file);
    let (a, t) = (scenario.acceleration, scenario.duration);
    let cross = [
        bias[1] * a[2] - bias[2] * a[1],
        bias[2] * a[0] - bias[0] * a[2],
        bias[0] * a[1] - bias[1] * a[0],
    ];
    let expected = [
        bias[0] * t,
        bias[1] * t,
        bias[2] * t,
        cross[0].hypot(cross[2]) * t * t / 2.0,
        cross[0].hypot(cross[2]) * t * t * t / 6.0,
        cross[1] * t * t / 2.0,
        cross[1] * t * t * t / 6.0,
    ];
    let printed = markdown_row(&md, "static");
    for (k, (p, e)) in printed.iter().zip(expected).enumerate() {
        let ok = if e == 0.0 {
            *p == 0.0
        } else {
            close(*p, e, PRINTED)
        };
        assert!(ok, "static, column {k}: printed {p}, by hand {e}\n{md}");
    }
    let continuous = shipped_schemes()
        .into_iter()
        .find(|s| s.name == "continuous")
        .unwrap();
    let rotmod::Platform::Continuous(omega) = continuous.platform else {
        panic!("the continuous scheme turns continuously");
    };
    let psi_y = (bias[1] - scale[1] * omega) * t;
    let printed = markdown_row(&md, "continuous")[1];
    assert!(
        close(printed, psi_y, PRINTED),
        "continuous psi_y: printed {printed}, by hand {psi_y}"
    );
}

#[test]
fn the_report_compares_the_gyros_under_each_scheme_from_a_stated_source() {
    let run = paper_run();
    let paper = Scenario::paper_experiment();
    let rins = Scenario::parse(RINS, "rins-tactical.toml").unwrap();
    check_rows(&run.dir, &paper, &rins);
    // |ψ(T)| = |G0|·T under `static`: the last point of its curve (the
    // maximum of its last bin, reached at T as |ψ| grows).
    let dat = std::fs::read_to_string(run.dir.join("gyro-psi.dat")).unwrap();
    let names: Vec<&str> = dat
        .lines()
        .find(|l| l.starts_with("t "))
        .unwrap()
        .split_whitespace()
        .collect();
    let column = names.iter().position(|n| *n == "static").unwrap();
    let last: Vec<f64> = (dat.lines().last().unwrap().split_whitespace())
        .map(|x| x.parse().unwrap())
        .collect();
    let (bias, _) = gyros(&rins);
    let norm = bias.iter().map(|b| b * b).sum::<f64>().sqrt();
    let by_hand = norm * paper.duration / ARCSEC;
    assert!(
        close(last[column], by_hand, DATA),
        "|psi| at T under static: {} in the data, {by_hand} by hand",
        last[column]
    );
    assert!(dat.contains("|psi| under scheme static (arcsec)"), "{dat}");
    let position = std::fs::read_to_string(run.dir.join("gyro-position.dat")).unwrap();
    assert!(
        position.contains("|dS_xz| under scheme static (km)"),
        "{position}"
    );
    // The section, its source of gyro errors, and both figures.
    let tex = std::fs::read_to_string(run.dir.join("report.tex")).unwrap();
    let section = tex
        .split("\\section*{Gyro errors under each scheme}")
        .nth(1)
        .expect("a gyro section");
    let section = section.split("\\section*").next().unwrap();
    assert!(
        section.contains("scenarios/rins-tactical.toml")
            && section.contains("since the paper gives none for its STIM300"),
        "{section}"
    );
    assert!(section.contains("\\input{gyro-schemes.tex}"), "{section}");
    for file in ["gyro-psi.dat", "gyro-position.dat"] {
        assert!(
            section.contains(&format!("{{{file}}}")),
            "{file}:\n{section}"
        );
    }
}

/// A scenario with its own `[gyroscopes]`: the section takes them and
/// says so, the run says on stderr that the paper's sections leave them
/// out.
#[test]
fn reproduce_takes_a_scenarios_own_gyros_and_says_where_they_go() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let file = "scenarios/rins-tactical.toml";
    let (code, _, err) = crate::cli::rotmod(&[
        "reproduce",
        "--scenario",
        file,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains(&format!("{file}: [gyroscopes] mount = \"block\": its gyro errors are those of the report's section \"Gyro errors under each scheme\"; the paper's sections")),
        "{err}"
    );
    let rins = Scenario::parse(RINS, file).unwrap();
    check_rows(&out, &rins, &rins);
    let tex = std::fs::read_to_string(out.join("report.tex")).unwrap();
    assert!(
        tex.contains("the [gyroscopes] table of the scenario itself"),
        "{tex}"
    );
}
