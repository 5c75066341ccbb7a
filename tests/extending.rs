//! The worked example of docs/extending.md: a new error source, an
//! accelerometer scale error quadratic in the specific force,
//! ΔA_B,i = K_i·f_B,i², carried through the model exactly as the built-in
//! sources are (ΔA_P = C̃·ΔA_B(C·A_P), eq. (17)), integrated exactly, and
//! checked against an independent numeric form integrated by Gauss–Legendre.
//!
//! Out of tree, K_i are claim unknowns (`?K2x` …); in tree, the guide says
//! which files give them a `Var` and a scenario key of their own.

use nalgebra::{Matrix3, Vector3};
use rotmod::{
    AngleTreatment, Convention, Expr, Signal, Turntable, Var, eval_direct, gauss_legendre,
    instrument_to_platform, platform_to_instrument,
};

/// The new source's term of ΔA_B for the block's specific force: K_i·f_i².
fn quadratic_scale(force: &Vector3<Signal>) -> Vector3<Signal> {
    Vector3::from_fn(|i, _| {
        let k = Signal::constant(Expr::var(Var::Unknown(format!("K2{}", ['x', 'y', 'z'][i]))));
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
        Var::AngleError => Some(ANGLE_ERROR),
        Var::Acceleration(a) => Some(A[a.index()]),
        Var::Unknown(name) => Some(K[usize::from(name.as_bytes()[2] - b'x')]),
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
        Signal::constant(Expr::var(Var::Acceleration(rotmod::Axis::ALL[i])))
    });
    let error = &back * quadratic_scale(&(&c * &a));
    let velocity: Vec<Expr> = error.iter().map(|s| s.integral().at_time()).collect();
    // The square of a harmonic has a mean: the x and z channels drift even
    // over whole periods, unlike a bias (24).
    assert!(velocity[0].to_string().contains('T'), "{}", velocity[0]);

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
