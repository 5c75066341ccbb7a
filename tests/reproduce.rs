//! `reproduce`: the artifacts a reader gets, checked as data here and as
//! the files a run writes in [`files`].

mod files;
mod gyro;
mod interrupted;
mod schemes_table;

use std::process::Command;

use rotmod::Scenario;
use rotmod::output::figures::curve::Role;
use rotmod::output::figures::data::DETAIL_PERIODS;
use rotmod::output::figures::data::{efficiency, fig3};
use rotmod::output::format::escape::escape;
use rotmod::output::reports::tables::{table1, table2_table};
use rotmod::output::reports::tex::matrices_tex;
use rotmod::paper::table2::table2;

#[test]
fn tables_and_matrices_in_latex() {
    let t1 = table1();
    snapshot!("table1-tex", t1.latex());
    snapshot!("table1-md", t1.markdown());
    let paper = Scenario::paper_experiment();
    let t2 = table2_table(&table2(&paper.with_rate(0.0), &paper), true);
    snapshot!("table2-tex", t2.latex());
    snapshot!("matrices-tex", matrices_tex());
}

#[test]
fn latex_escapes_what_it_must() {
    insta::assert_snapshot!(escape(r"K1^P'[xx] (A) & 50% of $x_1 #2 {a} ~ \"), @r"K1\textasciicircum{}P'[xx] (A) \& 50\% of \$x\_1 \#2 \{a\} \textasciitilde{} \textbackslash{}");
    // Unicode that pdflatex's default input cannot set, as LaTeX.
    insta::assert_snapshot!(escape("Δφ = 1 mrad, Ω ≤ 2π·0.1 rad/s ± 5 %, 45°, µ < σ₀ — “x” | café"), @r"\ensuremath{\Delta}\ensuremath{\varphi} = 1 mrad, \ensuremath{\Omega} \ensuremath{\leq} 2\ensuremath{\pi}\ensuremath{\cdot}0.1 rad/s \ensuremath{\pm} 5 \%, 45\ensuremath{^\circ}, \ensuremath{\mu} \textless{} \ensuremath{\sigma}\ensuremath{_0} --- ``x'' \textbar{} café");
}

/// A few points of each curve, rounded, for a snapshot a person can read.
fn decimated(points: &[(f64, f64)], n: usize) -> String {
    let step = ((points.len() - 1) / (n - 1)).max(1);
    (0..n)
        .map(|k| {
            let (t, v) = points[(k * step).min(points.len() - 1)];
            format!("{t:.3} {v:.6e}")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn fig3_series() {
    let fig = fig3(&Scenario::paper_experiment(), 600);
    let titles: Vec<&str> = fig.panels.iter().map(|p| p.title.as_str()).collect();
    assert_eq!(titles.len(), 5, "A-D and the detail of B: {titles:?}");
    let mut text = String::new();
    for p in &fig.panels {
        text.push_str(&format!("== {} [{}] {}\n", p.title, p.y_label, p.sampling));
        for c in p.closed.iter().chain(&p.simulated) {
            let n = c.points.len();
            text.push_str(&format!(
                "-- {} ({n} points)\n{}\n",
                c.label,
                decimated(&c.points, 7)
            ));
        }
    }
    snapshot!("fig3-series", text);
    // The simulation lies on the closed form: last simulated point vs the
    // closed form at T, 1e-6 relative (trapezoidal error at 1000 Hz).
    for p in fig
        .panels
        .iter()
        .filter(|p| p.closed[0].role == Role::Value)
    {
        for (c, s) in p.closed.iter().zip(&p.simulated) {
            let (a, b) = (c.points.last().unwrap().1, s.points.last().unwrap().1);
            assert!(
                (a - b).abs() <= 1e-6 * a.abs().max(1e-9),
                "{}: {a} vs {b}",
                p.title
            );
        }
    }
}

/// The curve of `axis` with `role`.
fn pick(
    curves: &[rotmod::output::figures::curve::Curve],
    axis: char,
    role: Role,
) -> &rotmod::output::figures::curve::Curve {
    (curves.iter())
        .find(|c| c.axis == axis && c.role == role)
        .unwrap_or_else(|| panic!("no {axis} {role:?}"))
}

#[test]
fn fig3_mode_2_is_an_envelope_that_cannot_alias_and_a_detail() {
    // Mode 2 turns 541 times in 90 min: panel B draws the envelope and
    // mean of each period, closed form and simulated, not 541 oscillations
    // sampled every 90 s.
    let fig = fig3(&Scenario::paper_experiment(), 600);
    let b = &fig.panels[1];
    let period = std::f64::consts::TAU / 0.63 / 60.0; // minutes
    for axis in ['x', 'z'] {
        let pick = |curves, role| pick(curves, axis, role);
        let (upper, lower, mean) = (
            pick(&b.closed, Role::Upper),
            pick(&b.closed, Role::Lower),
            pick(&b.closed, Role::Mean),
        );
        assert_eq!(upper.points.len(), 541, "one bin per whole period");
        let step = upper.points[1].0 - upper.points[0].0;
        assert!((step - period).abs() < 1e-9, "bins of one period: {step}");
        // Each simulated marker is the envelope (or mean) of its period,
        // the closed form's within 0.1 % of the amplitude: 256 samples a
        // period find the peak within 0.03 % and the mean within 0.02 %.
        for (role, closed) in [
            (Role::Upper, upper),
            (Role::Lower, lower),
            (Role::Mean, mean),
        ] {
            let share = 1e-3;
            let simulated = pick(&b.simulated, role);
            assert!(simulated.points.len() >= 50, "{role:?}: markers");
            for &(t, v) in &simulated.points {
                let k = closed
                    .points
                    .iter()
                    .position(|p| (p.0 - t).abs() < 1e-9)
                    .unwrap();
                let amplitude = upper.points[k].1 - lower.points[k].1;
                assert!(
                    (v - closed.points[k].1).abs() <= share * amplitude,
                    "{axis} {role:?} at {t} min: {v} vs {}",
                    closed.points[k].1
                );
            }
        }
    }
    // The detail shows the last periods in full: the closed form at 200
    // points a period, the simulation at ≥ 8 of its own samples a period.
    let detail = fig
        .panels
        .iter()
        .find(|p| p.title.starts_with("B, detail"))
        .unwrap();
    let (from, to) = detail.window;
    assert!((to - from - DETAIL_PERIODS * period).abs() < 1e-9);
    for (c, s) in detail.closed.iter().zip(&detail.simulated) {
        assert!(c.points.len() as f64 >= 200.0 * DETAIL_PERIODS);
        assert!(
            s.points.len() as f64 >= 8.0 * DETAIL_PERIODS,
            "{}",
            s.points.len()
        );
        assert!(
            s.points
                .iter()
                .all(|p| p.0 >= from - 1e-9 && p.0 <= to + 1e-9)
        );
    }
    // Position D does not visibly oscillate (0.1 m on 300 m): it stays a line.
    assert!(fig.panels[3].closed.iter().all(|c| c.role == Role::Value));
}

#[test]
fn efficiency_grows_with_operating_time() {
    let e = efficiency(&Scenario::paper_experiment());
    let first = e.points.first().unwrap();
    let last = e.points.last().unwrap();
    assert!(
        last.2 > 10.0 * first.2,
        "position ratio {first:?} → {last:?}"
    );
    assert!(
        last.1 > 10.0 * first.1,
        "velocity ratio {first:?} → {last:?}"
    );
    let rows: Vec<String> = e
        .points
        .iter()
        .step_by(8)
        .map(|p| format!("{:.4} h: {:.4e} {:.4e}", p.0, p.1, p.2))
        .collect();
    snapshot!("efficiency-series", rows.join("\n"));
}

#[test]
fn the_cli_reference_is_in_sync() {
    let bin = env!("CARGO_BIN_EXE_rotmod");
    let out = Command::new("bash")
        .arg("docs/cli.sh")
        .env("ROTMOD", bin)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let generated = String::from_utf8(out.stdout).unwrap();
    assert!(
        generated == include_str!("../docs/cli.md"),
        "docs/cli.md is stale: regenerate it with `cargo build && bash docs/cli.sh > docs/cli.md`"
    );
}
