//! `rotmod derive --gyro` on a static platform (a scenario with rate 0):
//! the forms of C = I, finite (no ω left to divide by), against the
//! double-double gyro quadrature at rate 0; and the forms of a turning
//! scenario, which divide by ω, are not what it prints there.
//!
//! Tolerance: the static forms are polynomials in T (G0·T, G0×A_P·T²/2,
//! …) evaluated in double-double, the quadrature's rule error below 1e-30
//! relative; 1e-26 of the size of the terms leaves the evaluation's few
//! roundings room, and a wrong term is of relative size 1.

use rotmod::algebra::expr::Expr;
use rotmod::algebra::symbol::Var;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::sources::Source;
use rotmod::numeric::forms::evaluate::eval_direct;
use rotmod::numeric::proof::gyro_quadrature::integrate_gyro;
use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real as _;

const TIGHT: f64 = 1e-26;

/// A scenario file turning at `rate` rad/s for 600 s.
fn scenario(name: &str, rate: f64) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-gyro-static-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!(
            "name = \"{name}\"\n[platform]\nrate = {rate:?}\nangle_error = 0.0\n\
             [accelerometers]\nbias = [0.0, 0.0, 0.0]\nscale = [0.0, 0.0, 0.0]\n\
             nonorthogonality = {{ xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n\
             [motion]\nacceleration = [0.05, 9.81, -0.03]\n[run]\nduration = 600.0\n"
        ),
    )
    .unwrap();
    path
}

fn derive_json(path: &std::path::Path) -> serde_json::Value {
    let (code, out, err) = crate::cli::rotmod(&[
        "derive",
        "--gyro",
        "--scenario",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

/// A unit error of the parameter named `symbol`.
fn unit_error(symbol: &str) -> GyroErrors<D> {
    let mut g = GyroErrors::<D>::zero();
    let axis = |c: u8| usize::from(c - b'x');
    let b = symbol.as_bytes();
    match &symbol[..2] {
        "G0" => g.set_axis(Source::GyroBias, axis(b[2]), D::from(1.0)),
        "G1" => g.set_axis(Source::GyroScale, axis(b[2]), D::from(1.0)),
        _ => g.set(
            Source::GyroNonOrthogonality,
            axis(b[6]),
            axis(b[7]),
            D::from(1.0),
        ),
    }
    g
}

#[test]
fn derive_gyro_at_rate_zero_gives_the_static_forms() {
    let a = [0.05, 9.81, -0.03];
    let t = 600.0;
    let doc = derive_json(&scenario("still.toml", 0.0));
    assert_eq!(doc["platform"], "static");
    let mounts = doc["mounts"].as_array().unwrap();
    assert_eq!(mounts.len(), 2);
    let value = |v: &Var| -> Option<D> {
        Some(match v {
            Var::Time => D::from(t),
            symbol!("a_#", i) => D::from(a[i.index()]),
            _ => return None,
        })
    };
    for m in mounts {
        let mount = match m["mount"].as_str().unwrap() {
            "block" => GyroMount::Block,
            _ => GyroMount::Platform,
        };
        let parameters = m["parameters"].as_array().unwrap();
        // Every gyro parameter (12: G0, G1, gamma), one form each.
        let declared: usize = Source::GYROSCOPES.iter().map(|s| s.symbols().len()).sum();
        assert_eq!(parameters.len(), declared);
        for p in parameters {
            let symbol = p["symbol"].as_str().unwrap();
            let mut accel = Parameters::<D>::zero(0.0);
            accel.acceleration = a.map(D::from);
            let q = integrate_gyro(
                &accel,
                &unit_error(symbol),
                mount,
                Model::Complete,
                AngleTreatment::Exact,
                D::from(t),
            )
            .unwrap();
            for (key, numeric, scale) in [
                ("psi", q.attitude, t),
                ("dV", q.velocity, 10.0 * t * t),
                ("dS", q.position, 10.0 * t * t * t),
            ] {
                for i in 0..3 {
                    let text = p[key][i].as_str().unwrap();
                    let form: Expr = text.parse().unwrap();
                    // Finite at ω = 0: the form has no ω at all.
                    assert!(!form.contains(&Var::Rate), "{symbol} {key}[{i}] = {text}");
                    let closed = eval_direct(&form, &value).expect("every value given");
                    let diff = (closed - numeric[i]).abs().to_f64();
                    assert!(
                        diff <= TIGHT * scale,
                        "{mount:?} {symbol} {key}[{i}]: {text} = {} vs quadrature {}",
                        closed.to_f64(),
                        numeric[i].to_f64()
                    );
                }
            }
        }
    }
}

#[test]
fn a_turning_scenario_keeps_the_forms_in_w() {
    // The check above can fail: the forms printed for a turning platform
    // divide by ω (G0x's ψ_x = sin(wT)/w), so they are not the static ones.
    let doc = derive_json(&scenario("turning.toml", 0.5));
    assert_eq!(doc["platform"], "continuous");
    assert_eq!(doc["periods"], "any");
    let g0x = (doc["mounts"][0]["parameters"].as_array().unwrap())
        .iter()
        .find(|p| p["symbol"] == "G0x")
        .unwrap();
    assert_eq!(g0x["psi"][0], "w^-1*sin(w*T)");
}
