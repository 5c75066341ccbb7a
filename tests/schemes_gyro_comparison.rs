//! `rotmod schemes --scenario` with a `[gyroscopes]` table (issue 18): the
//! gyros' part at T under each scheme, held to `rotmod eval` of the same
//! scenario on that scheme's platform, and its table as a snapshot.

use rotmod::Scenario;
use rotmod::output::reports::schemes_gyro_comparison::{
    GyroComparisonError, gyro_at_end, gyro_comparison_table,
};

const RINS: &str = include_str!("../scenarios/rins-tactical.toml");
const REVERSING: &str = include_str!("../scenarios/schemes/reversing.toml");

/// The table prints five significant digits (`-1.2346e-3`): a printed
/// value is within 5e-5 of itself; 6e-5 leaves room for the last bit of
/// f64 arithmetic in eval's own JSON value.
const PRINTED: f64 = 6e-5;

/// The gyro table of `schemes`' text output: from its caption to the end.
fn gyro_table(out: &str) -> &str {
    let start = out
        .find("the gyros' part of the errors at T")
        .unwrap_or_else(|| panic!("no gyro table:\n{out}"));
    let line = out[..start].rfind('\n').map_or(0, |i| i + 1);
    &out[line..]
}

/// The numbers of the row of `scheme` in the gyro table.
fn row(table: &str, scheme: &str) -> Vec<f64> {
    let line = table
        .lines()
        .find(|l| l.split_whitespace().next() == Some(scheme))
        .unwrap_or_else(|| panic!("no row {scheme}:\n{table}"));
    line.split_whitespace()
        .skip(1)
        .map(|c| c.parse().unwrap_or_else(|_| panic!("`{c}` in {line}")))
        .collect()
}

/// rins-tactical.toml with the reversing scheme's `[platform]` in place
/// of its own.
fn rins_on_reversing() -> String {
    let section = |text: &str| {
        let start = text.find("[platform]").unwrap();
        let end = text.find("[accelerometers]").unwrap();
        (start, end)
    };
    let (a, b) = section(RINS);
    let (c, d) = section(REVERSING);
    format!("{}{}{}", &RINS[..a], &REVERSING[c..d], &RINS[b..])
}

fn close(printed: f64, exact: f64) -> bool {
    (printed - exact).abs() <= PRINTED * exact.abs()
}

#[test]
fn a_row_of_the_gyro_comparison_is_what_eval_gives_for_that_scheme() {
    let (code, out, err) =
        crate::cli::rotmod(&["schemes", "--scenario", "scenarios/rins-tactical.toml"]);
    assert_eq!(code, 0, "{err}");
    let printed = row(gyro_table(&out), "reversing");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rins-reversing.toml");
    std::fs::write(&path, rins_on_reversing()).unwrap();
    let v = crate::cli::rotmod_json("eval", &path);
    let three = |key: &serde_json::Value| -> Vec<f64> {
        key.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (psi, dv, ds) = (
        three(&v["psi"]),
        three(&v["gyroscopes"]["dV"]),
        three(&v["gyroscopes"]["dS"]),
    );
    let expected = [
        psi[0],
        psi[1],
        psi[2],
        dv[0].hypot(dv[2]),
        ds[0].hypot(ds[2]),
        dv[1],
        ds[1],
    ];
    assert_eq!(printed.len(), expected.len(), "{printed:?}");
    for (k, (p, e)) in printed.iter().zip(expected).enumerate() {
        assert!(close(*p, e), "column {k}: printed {p}, eval {e}");
    }
    // The accelerometers' comparison says that its errors leave the gyros out.
    assert!(
        out.contains("the accelerometers' errors alone: the gyros' part is the next table"),
        "{out}"
    );
}

/// The table's text with every number under 1e-12 in magnitude written
/// `0`: a component that a scheme cancels exactly (ψ_x under reversing)
/// comes out of f64 as a few 1e-19 rad whose digits are rounding, not
/// the model; every other value is 1e-6 or more.
fn zeros_as_zero(table: &str) -> String {
    // Each cell in place, right-aligned in its own width: the columns stay.
    let line = |l: &str| {
        let mut out = String::new();
        let mut rest = l;
        while let Some(start) = rest.find(|c: char| !c.is_whitespace()) {
            out += &rest[..start];
            rest = &rest[start..];
            let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
            let cell = &rest[..end];
            match cell.parse::<f64>() {
                Ok(x) if x.abs() < 1e-12 => out += &format!("{:>width$}", "0", width = end),
                _ => out += cell,
            }
            rest = &rest[end..];
        }
        out + rest
    };
    table.lines().map(line).collect::<Vec<_>>().join("\n")
}

/// The gyro table of rins-tactical in every format `schemes` has; its
/// numbers are printed to five significant digits (`Cell::scientific(x,
/// 4)`), which is the rounding of the snapshot (and values under 1e-12
/// as 0, [`zeros_as_zero`]).
#[test]
fn the_gyro_comparison_of_rins_tactical() {
    let (code, out, err) =
        crate::cli::rotmod(&["schemes", "--scenario", "scenarios/rins-tactical.toml"]);
    assert_eq!(code, 0, "{err}");
    snapshot!("schemes-gyro-comparison", zeros_as_zero(gyro_table(&out)));
    // A row whose |psi| passes eval's small-angle bound is said as eval says
    // it: continuous (psi_y = (G0y - G1y*w)*T: 0.20935 rad at the scheme's
    // rate, the table's figure; 0.2087 at the scenario's own), not reversing
    // (G0y*T, 0.0175 rad). It was silent (hostile try of issue 18).
    for row in [
        "continuous: |psi| reaches 0.2093 rad",
        "(this scenario's own platform): |psi| reaches 0.2087 rad",
    ] {
        assert!(
            err.contains(&format!("warning: scenarios/rins-tactical.toml: {row}")),
            "{row}: {err}"
        );
    }
    assert!(!err.contains(": reversing: |psi|"), "{err}");
    for (format, marker) in [("markdown", "| reversing |"), ("latex", "\\toprule")] {
        let (code, out, err) = crate::cli::rotmod(&[
            "schemes",
            "--scenario",
            "scenarios/rins-tactical.toml",
            "--format",
            format,
        ]);
        assert_eq!(code, 0, "{format}: {err}");
        let table = gyro_table(&out);
        assert!(table.contains(marker), "{format}:\n{table}");
        // The header, as each format escapes its underscore.
        assert!(table.contains("at T, rad"), "{format}:\n{table}");
    }
}

#[test]
fn the_gyros_part_is_refused_where_it_is_not_a_number_or_absent() {
    let paper = Scenario::paper_experiment();
    assert!(matches!(
        gyro_at_end(&paper, &paper.platform),
        Err(GyroComparisonError::NoGyroscopes)
    ));
    // A gyro bias of 1e305 rad/s: ψ, about G0/ω under the rotation, is
    // finite at T; ΔV, about ψ × A_P·T, is past f64's 1.8e308.
    let mut huge = Scenario::parse(RINS, "rins-tactical.toml").unwrap();
    let bias = rotmod::model::sources::Source::GyroBias;
    huge.errors.get_mut(&bias).unwrap()[(0, 0)] = 1e305;
    let e = gyro_at_end(&huge, &huge.platform).unwrap_err();
    assert!(
        e.to_string().starts_with(
            "run.duration = 3600 s: the gyro errors are not finite numbers there (dV_"
        ),
        "{e}"
    );
}

/// A platform whose exact gyro forms are refused for their size (a stage
/// of 25.1°): its row is the gyro quadrature's, as in `eval`, and the
/// caption says so.
#[test]
fn a_row_by_the_gyro_quadrature_is_said_to_be() {
    let stage = "[platform]\nangle_error = 0.0\n[[platform.stage]]\naxis = \"y\"\nangle = 25.1\nduration = 10.0\ndwell_before = 0.0\ndwell_after = 0.0\n";
    let (a, b) = (
        RINS.find("[platform]").unwrap(),
        RINS.find("[accelerometers]").unwrap(),
    );
    let text = format!("{}{stage}{}", &RINS[..a], &RINS[b..]);
    let s = Scenario::parse(&text, "stage.toml").unwrap();
    let g = gyro_at_end(&s, &s.platform).unwrap();
    let table = gyro_comparison_table(&s, &[("one stage".into(), g)]);
    assert!(
        table.caption.ends_with("; one stage: its exact forms are refused for their size, its values at T are by the double-double gyro quadrature"),
        "{}",
        table.caption
    );
}
