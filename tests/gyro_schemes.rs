//! The per-cycle residual of each gyro parameter, per shipped scheme, by
//! the double-double quadrature (gyros on the block, A_P of the schemes).
//! The table is a snapshot (`snapshots/gyro_residuals_per_cycle.snap`,
//! per unit error, floats to 7 significant digits, |x| < 1e-20 shown as
//! 0); the facts derived by hand in docs/gyro-notes.md
//! are asserted.

use rotmod::Platform;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_quadrature::{
    AttitudeErrors, integrate_gyro, integrate_gyro_schedule,
};
use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real as _;

const SCHEMES: [&str; 6] = [
    "static",
    "continuous",
    "reversing",
    "indexing-4",
    "four-stage-180",
    "dual-axis-16",
];

/// The 12 parameters: name and a unit error with only it set.
fn parameters() -> Vec<(String, GyroErrors<D>)> {
    let mut out = Vec::new();
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        let mut g = GyroErrors::<D>::zero();
        g.set_axis(Source::GyroBias, i, D::from(1.0));
        out.push((format!("G0{axis}"), g));
    }
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        let mut g = GyroErrors::<D>::zero();
        g.set_axis(Source::GyroScale, i, D::from(1.0));
        out.push((format!("G1{axis}"), g));
    }
    for (i, j, name) in [
        (0, 1, "xy"),
        (0, 2, "xz"),
        (1, 0, "yx"),
        (1, 2, "yz"),
        (2, 0, "zx"),
        (2, 1, "zy"),
    ] {
        let mut g = GyroErrors::<D>::zero();
        g.set(Source::GyroNonOrthogonality, i, j, D::from(1.0));
        out.push((format!("gamma_{name}"), g));
    }
    out
}

/// ψ, ΔV, ΔS after one cycle for a unit error (static.toml is a one-stage
/// dwell schedule of 360 s; continuous: one period 2π/ω).
fn per_cycle(scheme: &str, g: &GyroErrors<D>) -> (f64, AttitudeErrors<D>) {
    let mut p = Parameters::<D>::zero(0.0);
    p.acceleration = [0.05, 9.81, -0.03].map(D::from);
    let (model, angle) = (Model::Complete, AngleTreatment::Exact);
    match shipped_scheme(scheme).expect("shipped").platform {
        Platform::Continuous(w) => {
            p.rate = D::from(w);
            let t = if w == 0.0 {
                D::from(1.0)
            } else {
                D::tau() / D::from(w)
            };
            let e = integrate_gyro(&p, g, GyroMount::Block, model, angle, t).unwrap();
            (t.to_f64(), e)
        }
        Platform::Schedule(s) => {
            let t = D::from(s.cycle());
            let e = integrate_gyro_schedule(&p, g, &s, GyroMount::Block, model, angle, t).unwrap();
            (t.to_f64(), e)
        }
    }
}

/// Below this a residual is a rounding of the cancelling cycle: the
/// largest terms are ~|A_P|·T_c² ~ 1e6 per unit error, double-double's
/// rounding 1e-32 of it.
const ZERO: f64 = 1e-20;

fn show(v: [D; 3]) -> String {
    let f = |x: D| {
        let x = x.to_f64();
        if x.abs() < ZERO {
            "0".to_string()
        } else {
            format!("{x:.6e}")
        }
    };
    format!("({}, {}, {})", f(v[0]), f(v[1]), f(v[2]))
}

#[test]
fn gyro_residuals_per_cycle_of_each_scheme() {
    let mut zero_psi = Vec::new();
    let mut table = String::from(
        "gyros on the block, A_P = (0.05, 9.81, -0.03) m/s^2, one cycle (static: 360 s), per unit error\n\
         scheme          T_c (s)  parameter psi(T_c) (rad) dV(T_c) (m/s)\n",
    );
    for scheme in SCHEMES {
        for (name, g) in parameters() {
            let (t, e) = per_cycle(scheme, &g);
            table += &format!(
                "{scheme:15} {t:8.4} {name:9} psi={} dV={}\n",
                show(e.attitude),
                show(e.velocity)
            );
            if e.attitude.iter().all(|x| x.to_f64().abs() < ZERO) {
                zero_psi.push(format!("{scheme}:{name}"));
            }
        }
    }
    snapshot!("gyro_residuals_per_cycle", table);
    let has = |s: &str| zero_psi.iter().any(|x| x == s);
    // Continuous rotation about y returns a horizontal bias over a period
    // but not G0y nor the scale error of y (notes, sections 1 and 2).
    assert!(has("continuous:G0x") && has("continuous:G0z"));
    assert!(!has("continuous:G0y") && !has("continuous:G1y"));
    // Reversing and the four-stage scheme undo the turn: G1y's ψ returns.
    assert!(has("reversing:G1y") && has("four-stage-180:G1y"));
    // A static block keeps every bias (ψ = G0·t).
    assert!(!has("static:G0x") && !has("static:G0y") && !has("static:G0z"));
}
