//! The table of schemes that `reproduce` writes (schemes.tex and
//! schemes.md), read as data and held to closed forms worked out here from
//! the scenario's numbers, not by rotmod: the two rows whose errors have a
//! textbook form. The paper's scenario (scenarios/paper-stim300.toml) has
//! only a bias b = (0.023, 0, 0.013) m/s², A_P = (0, 9.81, 0), Δφ = 0 and
//! T = 5400 s; with no scale or non-orthogonality error the complete model
//! reduces to ΔA_P = C(t)ᵀ b.
//!
//! - `static`: C = I, so ΔV(t) = b·t and ΔS(t) = b·t²/2, largest at T.
//! - `continuous` (about y at ω = 0.63 rad/s): the horizontal part of b
//!   turns at ω while b_y = 0 stays, so with z = b_x + i·b_z,
//!   |ΔV_xz(t)| = |b_xz|·|e^{iωt} − 1|/ω = 2|b_xz|·|sin(ωt/2)|/ω (largest
//!   2|b_xz|/ω, as T > π/ω), and |ΔS_xz(t)| = |b_xz|/ω·|(e^{iωt} − 1)/(iω) − t|,
//!   the same for either sense of rotation.
//!
//! Tolerance: the table prints five significant digits (`1.4267e2`), so a
//! printed value is within half a unit of its fourth decimal, at most 5e-5
//! of itself; 6e-5 leaves room for the closed form's own f64 rounding.

use super::files::{Run, paper_run};

/// Relative tolerance: the table's rounding to five significant digits
/// (≤ 5e-5) and margin for f64 arithmetic.
const PRINTED: f64 = 6e-5;

const BIAS: [f64; 3] = [0.023, 0.0, 0.013];
const T: f64 = 5400.0;
const OMEGA: f64 = 0.63;

/// A cell as a number: `$1.4267\times10^{2}$`, `0.0000` or `1.4267e2`.
fn number(cell: &str) -> Option<f64> {
    let c = cell.trim().trim_matches('$');
    let c = c.replace("\\times10^{", "e").replace('}', "");
    c.parse().ok()
}

/// The rows of a table whose lines are cells split by `sep`, each row
/// (name, numbers), for the rows named `names`.
fn rows(text: &str, sep: &str, names: &[&str]) -> Vec<(String, Vec<f64>)> {
    text.lines()
        .map(|l| l.trim().trim_end_matches("\\\\").trim().trim_matches('|'))
        .map(|l| l.split(sep).map(str::trim).collect::<Vec<_>>())
        .filter(|cells| names.contains(&cells[0]))
        .map(|cells| {
            let numbers = cells[1..]
                .iter()
                .map(|c| number(c).unwrap_or_else(|| panic!("{cells:?}: `{c}` is not a number")))
                .collect();
            (cells[0].to_string(), numbers)
        })
        .collect()
}

/// The columns after the name, as the table's header has them: dphi,
/// dV_xz at T, max dV_xz, dS_xz at T, max dS_xz, dV_y at T, dS_y at T.
fn expected(name: &str) -> [f64; 7] {
    let horizontal = BIAS[0].hypot(BIAS[2]);
    match name {
        "static" => {
            let v = horizontal * T;
            let s = horizontal * T * T / 2.0;
            [0.0, v, v, s, s, BIAS[1] * T, BIAS[1] * T * T / 2.0]
        }
        "continuous" => {
            let velocity = |t: f64| 2.0 * horizontal * (OMEGA * t / 2.0).sin().abs() / OMEGA;
            // |(e^{iωt} − 1)/(iω) − t|² = t² − 2t·sin(ωt)/ω + (2 − 2cos ωt)/ω².
            let position = |t: f64| {
                let w = OMEGA;
                horizontal / w
                    * (t * t - 2.0 * t * (w * t).sin() / w + (2.0 - 2.0 * (w * t).cos()) / (w * w))
                        .sqrt()
            };
            // t − 2/ω ≤ |…| ≤ t + 2/ω, so the largest is within 4/ω of T:
            // scanned there every 1 ms (|d/dt| ≤ 2·|b_xz|/ω per second,
            // so the scan's maximum is low by at most 1e-3·|b_xz|/ω, a
            // relative 1e-7 of it).
            let steps = (4.0 / OMEGA / 1e-3) as usize;
            let max_position = (0..=steps)
                .map(|k| position(T - k as f64 * 1e-3))
                .fold(0.0, f64::max);
            [
                0.0,
                velocity(T),
                2.0 * horizontal / OMEGA,
                position(T),
                max_position,
                0.0,
                0.0,
            ]
        }
        other => panic!("no closed form for `{other}`"),
    }
}

/// What differs between `row` and its closed form, one line per column.
fn differences(name: &str, row: &[f64]) -> Vec<String> {
    let want = expected(name);
    assert_eq!(row.len(), want.len(), "{name}: {row:?}");
    (row.iter().zip(want).enumerate())
        .filter(|(_, (got, want))| (*got - want).abs() > PRINTED * want.abs())
        .map(|(i, (got, want))| {
            format!("{name} column {}: {got} printed, {want} closed form", i + 2)
        })
        .collect()
}

#[test]
fn the_schemes_table_is_the_closed_forms_of_static_and_continuous() {
    let Run { dir, .. } = paper_run();
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let names = ["static", "continuous"];
    for (file, sep) in [("schemes.tex", " & "), ("schemes.md", " | ")] {
        let rows = rows(&read(file), sep, &names);
        assert_eq!(rows.len(), 2, "{file}: one row each of {names:?}: {rows:?}");
        let bad: Vec<String> = (rows.iter())
            .flat_map(|(name, row)| differences(name, row))
            .collect();
        assert!(bad.is_empty(), "{file}:\n{}", bad.join("\n"));
    }
}

#[test]
fn the_closed_form_check_rejects_a_misprint_in_the_last_digit() {
    // The static row as printed, then with dS_xz at T off by 3 in its
    // last digit (3.8523e5 for 3.8520e5, 8e-5 relative).
    let good = "static & 0 & $1.4267\\times10^{2}$ & $1.4267\\times10^{2}$ & $3.8520\\times10^{5}$ & $3.8520\\times10^{5}$ & 0.0000 & 0.0000 \\\\";
    let row = &rows(good, " & ", &["static"])[0].1;
    assert_eq!(differences("static", row), Vec::<String>::new());
    let bad = good.replacen("3.8520", "3.8523", 1);
    let row = &rows(&bad, " & ", &["static"])[0].1;
    assert_eq!(differences("static", row).len(), 1, "{row:?}");
}
