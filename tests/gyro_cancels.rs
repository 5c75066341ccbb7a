//! `rotmod schemes`' gyro tables (issue 18): the per-cycle residual of the
//! 12 gyro parameters and the "what each scheme cancels" summary, against
//! cases derived by hand in derivations/11-gyro.md: continuous rotation
//! leaves G1y's ψ growing as T (ψ_P = −2π·G1y per period), so ΔV as T²;
//! reversing cancels G1y's ψ per cycle but leaves ΔV_P = −20π·a_z·G1y, so
//! ΔV grows as T; the ±180° four-stage scheme leaves G1y only a ΔS per
//! cycle, growing as T; a horizontal bias under continuous rotation
//! returns ψ and leaves ΔV growing as T.

use nalgebra::Vector3;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::symbol::{Axis, Var};
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::output::reports::schemes_gyro::{GyroCycle, gyro_cycle, gyro_growth};

fn cycle(scheme: &str) -> GyroCycle {
    gyro_cycle(&shipped_scheme(scheme).expect("shipped").platform).unwrap()
}

fn alone(c: &GyroCycle, q: usize, p: &Var) -> [String; 3] {
    [0, 1, 2].map(|i| c.states[q][i].coefficient(p, 1).to_string())
}

#[test]
fn the_growth_of_g1y_under_each_scheme() {
    let g1y = Source::GyroScale.at(Axis::Y);
    let continuous = cycle("continuous");
    assert_eq!(alone(&continuous, 0, &g1y), ["0", "-2*pi", "0"]);
    assert_eq!(gyro_growth(&continuous, &g1y), [2, 3]);
    let reversing = cycle("reversing");
    assert_eq!(alone(&reversing, 0, &g1y), ["0", "0", "0"]);
    assert_eq!(alone(&reversing, 1, &g1y), ["-20*a_z*pi", "0", "20*a_x*pi"]);
    assert_eq!(gyro_growth(&reversing, &g1y), [1, 2]);
    let four = cycle("four-stage-180");
    assert_eq!(alone(&four, 1, &g1y), ["0", "0", "0"]);
    assert_eq!(gyro_growth(&four, &g1y), [0, 1]);
    // The static block: no rate, the scale error is never excited.
    assert_eq!(gyro_growth(&cycle("static"), &g1y), [0, 0]);
}

#[test]
fn a_horizontal_bias_under_rotation_and_on_a_still_block() {
    let g0x = Source::GyroBias.at(Axis::X);
    let continuous = cycle("continuous");
    assert_eq!(alone(&continuous, 0, &g0x), ["0", "0", "0"]);
    assert_eq!(gyro_growth(&continuous, &g0x), [1, 2]);
    assert_eq!(gyro_growth(&cycle("static"), &g0x), [2, 3]);
}

#[test]
fn the_growth_law_reads_each_state() {
    // The rule can fail: a stretch that leaves only ψ, only ΔV, only ΔS.
    let p = Source::GyroBias.at(Axis::X);
    let x = Expr::var(p.clone());
    let zero = || Vector3::from_element(Expr::zero());
    let with = |k: usize| {
        let mut states = [zero(), zero(), zero()];
        states[k] = Vector3::new(Expr::zero(), Expr::zero(), x.clone());
        GyroCycle {
            per: String::new(),
            states,
            at_t: false,
        }
    };
    assert_eq!(gyro_growth(&with(0), &p), [2, 3]);
    assert_eq!(gyro_growth(&with(1), &p), [1, 2]);
    assert_eq!(gyro_growth(&with(2), &p), [0, 1]);
}

#[test]
fn schemes_prints_the_gyro_tables() {
    let (code, out, err) = crate::cli::rotmod(&["schemes"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("reversing: what each gyro parameter alone leaves, per cycle T_c = 20 s"));
    let line = |scheme: &str, family: &str| {
        out.lines()
            .find(|l| l.starts_with(scheme) && l.contains(family))
            .unwrap_or_else(|| panic!("no {scheme} {family} line"))
            .to_string()
    };
    assert!(line("four-stage-180 ", "gyroscopes.scale").contains("none (bounded)  "));
    assert!(line("continuous ", "gyroscopes.scale").contains("T^2: G1y"));
    assert!(line("reversing ", "gyroscopes.scale").contains("T: G1y"));
}
