//! The worked example of docs/extending.md: a new error source, an
//! accelerometer scale error quadratic in the specific force,
//! ΔA_B,i = K_i·f_B,i², carried through the model exactly as the built-in
//! sources are (ΔA_P = C̃·ΔA_B(C·A_P), eq. (17)), integrated exactly, and
//! checked against an independent numeric form integrated by Gauss–Legendre.
//!
//! Its symbols K_i are declared as the tree declares its own, as data the
//! algebra does not interpret (a `SymbolKind`: name `D2#`, LaTeX,
//! dimension s²/m, place in the order of terms); here in the test build
//! only, in tree in its `SourceFamily` of `src/model/sources.rs`.

use nalgebra::{Matrix3, Vector3};
use rotmod::algebra::expr::Expr;
use rotmod::algebra::parse::parse_with;
use rotmod::algebra::symbol::{Axis, Dimension, Index, SymbolKind, Var};
use rotmod::model::frames::{
    AngleTreatment, Convention, instrument_to_platform, platform_to_instrument,
};
use rotmod::model::signal::Signal;
use rotmod::numeric::forms::evaluate::eval_direct;
use rotmod::numeric::proof::orientation::Turntable;
use rotmod::numeric::proof::quadrature::gauss_legendre;

/// The new source's symbols, as docs/extending.md declares them.
static QUADRATIC_SCALE: SymbolKind = SymbolKind {
    order: 11,
    text: "D2#",
    latex: "\\Delta_{2#}",
    dimension: Dimension::new(-1, 2),
    angle: false,
};

/// K_i, the new symbol of axis i.
fn k(axis: Axis) -> Var {
    Var::Symbol(QUADRATIC_SCALE.at(Index::One(axis)).expect("one axis"))
}

/// The new source's term of ΔA_B for the block's specific force: K_i·f_i².
fn quadratic_scale(force: &Vector3<Signal>) -> Vector3<Signal> {
    Vector3::from_fn(|i, _| {
        let k = Signal::constant(Expr::var(k(Axis::ALL[i])));
        &k * &(&force[i] * &force[i])
    })
}

/// The same source with numbers, written independently of the engine.
fn quadratic_scale_numeric(k: &[f64; 3], force: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from_fn(|i, _| k[i] * force[i] * force[i])
}

const RATE: f64 = 0.63;
const ANGLE_ERROR: f64 = 1e-3;
const K: [f64; 3] = [2e-4, -1e-4, 3e-4]; // s²/m
const A: [f64; 3] = [0.5, -9.81, 1.2]; // m/s²

fn value(v: &Var) -> Option<f64> {
    match v {
        Var::Rate => Some(RATE),
        symbol!("dphi") => Some(ANGLE_ERROR),
        symbol!("a_#", a) => Some(A[a.index()]),
        symbol!("D2#", a) => Some(K[a.index()]),
        _ => None,
    }
}

#[test]
fn a_new_error_source_goes_through_the_model_and_the_numeric_proof() {
    // Exact: ΔV(T) = ∫ C̃·ΔA_B(C·A_P) dt from 0.
    let convention = Convention::default();
    let c = instrument_to_platform(convention);
    let back = platform_to_instrument(AngleTreatment::Exact, convention);
    let a = Vector3::from_fn(|i, _| {
        Signal::constant(Expr::var(rotmod::model::symbols::acceleration(
            rotmod::algebra::symbol::Axis::ALL[i],
        )))
    });
    let error = &back * quadratic_scale(&(&c * &a));
    let velocity: Vec<Expr> = error.iter().map(|s| s.integral().at_time()).collect();
    // The square of a harmonic has a mean: the x and z channels drift even
    // over whole periods, unlike a bias (24).
    assert!(velocity[0].to_string().contains('T'), "{}", velocity[0]);
    // Declared symbols print, parse (with the declaration among the kinds
    // the parser knows) and carry their dimension: s²/m · (m/s²)² · s.
    let mut kinds = rotmod::model::symbols::vocabulary();
    kinds.push(&QUADRATIC_SCALE);
    let text = velocity[0].to_string();
    assert!(text.contains("D2x"), "{text}");
    assert_eq!(parse_with(&text, &kinds).as_ref(), Ok(&velocity[0]));
    assert!(
        text.parse::<Expr>().is_err(),
        "D2x is not a symbol of the tree"
    );
    assert_eq!(velocity[0].dimension(), Ok(Some(Dimension::VELOCITY)));

    // Numeric: Gauss–Legendre over 3.3 periods, 24 nodes per period.
    let duration = 3.3 * std::f64::consts::TAU / RATE;
    let table = Turntable {
        rate: RATE,
        angle_error: ANGLE_ERROR,
        angle: AngleTreatment::Exact,
    };
    let segments = 40;
    let rule = gauss_legendre::<f64>(24);
    let mut numeric = Vector3::zeros();
    for s in 0..segments {
        let (t0, h) = (
            duration * s as f64 / segments as f64,
            duration / segments as f64,
        );
        for &(x, w) in &rule {
            let t = t0 + (x + 1.0) * h / 2.0;
            let (to_block, resolve): (Matrix3<f64>, Matrix3<f64>) = table.at_phase(RATE * t);
            let force = to_block * Vector3::from(A);
            numeric += resolve * quadratic_scale_numeric(&K, &force) * (w * h / 2.0);
        }
    }
    for i in 0..3 {
        let exact = eval_direct(&velocity[i], &|v: &Var| match v {
            Var::Time => Some(duration),
            other => value(other),
        })
        .expect("every symbol has a value");
        // f64 quadrature of a trigonometric polynomial of degree 3 with
        // 24 nodes per period: exact up to rounding, ~1e-15 relative.
        approx::assert_relative_eq!(exact, numeric[i], max_relative = 1e-12, epsilon = 1e-15);
    }
}

/// The scenario of "Add a rotation scheme" in docs/extending.md.
fn scheme_of_the_guide() -> rotmod::Scenario {
    let guide = include_str!("../docs/extending.md");
    let section = guide.split("## Add a rotation scheme").nth(1).unwrap();
    let toml = section
        .split("```toml\n")
        .nth(1)
        .and_then(|s| s.split("```").next())
        .expect("the section's TOML block");
    rotmod::Scenario::parse(toml, "docs/extending.md").unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_guides_rotation_scheme_is_a_scenario_file_that_cancels_the_bias() {
    let scheme = scheme_of_the_guide();
    assert_eq!(scheme.schedule().map(|s| s.stages().len()), Some(2));
    let still = rotmod::Scenario {
        platform: rotmod::Platform::Continuous(0.0),
        ..scheme.clone()
    };
    let options = rotmod::Options::default();
    let turning = rotmod::evaluate(&scheme, &options).unwrap();
    let fixed = rotmod::evaluate(&still, &options).unwrap();
    // Static, ΔV_x(T) is mostly the x bias times T, 9.8e-3 · 3600 = 35 m/s
    // (38.9 m/s in all). Over whole cycles of two half-turns the same way
    // the horizontal biases cancel, in the dwells (0° against 180°) and in
    // the turns (through 90° against through 270°): to less than 1 % of it.
    // (Two half-turns one each way would not: both turns pass 90°.)
    for axis in [0, 2] {
        let (on, off) = (turning.velocity_error[axis], fixed.velocity_error[axis]);
        assert!(
            on.abs() < 0.01 * off.abs(),
            "axis {axis}: {on} against {off}"
        );
    }
}
