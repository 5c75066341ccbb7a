//! `rotmod derive --navigation`'s exact forms (`model::navigation_forms`:
//! `Expr`, the driven Schuler oscillator solved by undetermined
//! coefficients) against the numeric closed form of the loop
//! (`numeric::navigation`: matrix exponentials of the augmented system, no
//! `Expr`), both in double-double: every accelerometer and gyro family, the
//! loop closed, no Earth rate, vertical held, static and continuous
//! rotation, at and away from the resonances.

use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use rotmod::Scenario;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::symbol::{Angle, Var};
use rotmod::model::navigation::Navigation;
use rotmod::model::navigation_forms::{ParameterForms, navigation_forms};
use rotmod::model::schedule::Platform;
use rotmod::model::schuler::resonance_of;
use rotmod::model::sources::Source;
use rotmod::numeric::forms::evaluate::eval_direct;
use rotmod::numeric::navigation::run::navigation_errors;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

/// Relative agreement per state vector: the numeric side's own against
/// its order-16 ODE (tests/navigation_forms.rs). The forms, evaluated term
/// by term in double-double, lose the cancellation of their terms (a term
/// such as 1/(ω·ω_s²) is 1e6 times its sum at ω = 0.63 rad/s, and near a
/// resonance Q_1 is large); measured: 1e-30 to 2.5e-25 (static, one day).
const AGREEMENT: f64 = 1e-20;

const GRAVITY: f64 = 9.80665;

/// The tactical IMU of tests/navigation_forms.rs, every family set.
use crate::navigation_forms::errors;

fn scenario(rate: f64, errors: BTreeMap<Source, Matrix3<f64>>, duration: f64) -> Scenario {
    Scenario {
        name: "navigation forms".into(),
        platform: Platform::Continuous(rate),
        angle_error: 0.0,
        errors,
        // A_P off the vertical too, so that a_x and a_z terms are held.
        acceleration: Vector3::new(0.3, GRAVITY, -0.2),
        duration,
        ..Scenario::paper_experiment()
    }
}

/// The value of a form's variable in `s` under `nav`, in double-double:
/// ω_s = √(g/R) in double-double (ω_s rounded to f64 would be a gap of
/// 1e-17 by itself), Q_m = 1/(m²ω² − ω_s²).
fn value(s: &Scenario, nav: &Navigation, v: &Var) -> Option<D> {
    let w = D::from_f64(s.rate()?);
    let w_s = (D::from_f64(nav.gravity) / D::from_f64(nav.earth_radius)).sqrt();
    if let Some(m) = resonance_of(v) {
        #[allow(clippy::cast_precision_loss)] // m ≤ 4
        let m = D::from_f64(m as f64);
        return Some(D::from_f64(1.0) / (m * m * w * w - w_s * w_s));
    }
    match v {
        Var::Rate => Some(w),
        Var::SchulerRate => Some(w_s),
        Var::Time => Some(D::from_f64(s.duration)),
        _ => s.value(v).map(D::from_f64),
    }
}

/// Σ over the parameters of form × value, per quantity (ψ, δV, δS).
fn summed(forms: &[ParameterForms], s: &Scenario, nav: &Navigation) -> [[D; 3]; 3] {
    let at = |e: &Expr| eval_direct(e, &|v| value(s, nav, v)).expect("every variable has a value");
    let mut out = [[D::from_f64(0.0); 3]; 3];
    for (v, quantities) in forms {
        let x = value(s, nav, v).expect("a parameter's value");
        for (q, column) in quantities.iter().enumerate() {
            for i in 0..3 {
                out[q][i] += x * at(&column[i]);
            }
        }
    }
    out
}

/// The largest relative gap of the three quantities, each against its
/// vector's norm.
fn gap(forms: &[ParameterForms], s: &Scenario, nav: &Navigation) -> f64 {
    let symbolic = summed(forms, s, nav);
    let numeric = navigation_errors::<D>(s, nav).unwrap();
    [numeric.attitude, numeric.velocity, numeric.position]
        .iter()
        .zip(&symbolic)
        .map(|(n, f)| {
            let norm = n.iter().map(|x| x.to_f64().powi(2)).sum::<f64>().sqrt();
            (0..3)
                .map(|i| (n[i] - f[i]).to_f64().abs())
                .fold(0.0, f64::max)
                / norm
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_forms_are_the_numeric_closed_form() {
    let nav = Navigation::default();
    let turning = navigation_forms(true).unwrap();
    let still = navigation_forms(false).unwrap();
    let w_s = nav.schuler_frequency();
    // The paper's rate, slower ones, a long run, 3ω_s and 1e-4 off ω_s
    // (Q_1 ≈ 4e9 s²: the removable singularity's digits lost, still within).
    for (rate, duration) in [
        (0.63, 5400.0),
        (0.1, 2000.0),
        (-0.05, 20000.0),
        (3.0 * w_s, 5400.0),
        (w_s * (1.0 + 1e-4), 5400.0),
    ] {
        let g = gap(&turning, &scenario(rate, errors(), duration), &nav);
        eprintln!("w = {rate}, T = {duration}: {g:e}");
        assert!(g < AGREEMENT, "w = {rate}, T = {duration}: {g:e}");
    }
    for duration in [100.0, 5400.0, 86400.0] {
        let g = gap(&still, &scenario(0.0, errors(), duration), &nav);
        eprintln!("static, T = {duration}: {g:e}");
        assert!(g < AGREEMENT, "static, T = {duration}: {g:e}");
    }
    // Each family alone: a family's forms are not hidden by another's.
    for (source, m) in errors() {
        let alone = BTreeMap::from([(source, m)]);
        let g = gap(&turning, &scenario(0.63, alone, 5400.0), &nav);
        eprintln!("{source:?} alone: {g:e}");
        assert!(g < AGREEMENT, "{source:?}: {g:e}");
    }
}

#[test]
fn the_comparison_rejects_a_dropped_free_response_and_an_open_loop() {
    let nav = Navigation::default();
    let s = scenario(0.63, errors(), 5400.0);
    let forced_only: Vec<ParameterForms> = navigation_forms(true)
        .unwrap()
        .into_iter()
        .map(|(v, q)| {
            let dropped =
                q.map(|c| c.map(|e| e.filter(|m| m.trig_of(Angle::SchulerTime).is_none())));
            (v, dropped)
        })
        .collect();
    assert!(gap(&forced_only, &s, &nav) > 1e-3);
    let open = Navigation {
        schuler: false,
        ..Navigation::default()
    };
    // ω_s is still the table's in the forms: the loop's numbers differ.
    let forms = navigation_forms(true).unwrap();
    let symbolic = summed(&forms, &s, &nav);
    let numeric = navigation_errors::<D>(&s, &open).unwrap();
    let gap_open =
        (numeric.position[0] - symbolic[2][0]).to_f64().abs() / numeric.position[0].to_f64().abs();
    assert!(gap_open > 1e-3, "{gap_open:e}");
}

#[test]
fn the_schuler_derivation_holds() {
    let text = include_str!("../derivations/12-schuler.md");
    let results = rotmod::paper::check::check_text(text, "12-schuler.md").unwrap();
    assert!(results.len() >= 19, "{} claims", results.len());
    let failed: Vec<String> = (results.iter())
        .filter(|r| r.failure.is_some())
        .map(|r| r.to_string())
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn a_false_schuler_claim_fails() {
    // The unstable sign of ω_s², a dropped free response, the open loop's
    // T²/2, an unknown platform; then a true claim spelt another way
    // (Q_1·(ω² − ω_s²) = 1 applied by the comparison).
    let text = "```claim\n\
        navigation(static).dS[x].D0x = (cos(w_s*T) - 1)/w_s^2\n\
        navigation(rotating).dS[x].D0x = -Q_1*cos(w*T)\n\
        navigation(static).dS[x].D0x = T^2/2\n\
        navigation(sideways).dS[x].D0x = 0\n\
        navigation(rotating).dS[z].D0x = Q_1*w*sin(w_s*T)/w_s - Q_1*sin(w*T) + (w^2*Q_1 - w_s^2*Q_1 - 1)*Q_1*cos(w*T)\n\
        ```\n";
    let reports: Vec<(bool, String)> = (rotmod::paper::check::check_text(text, "t.md")
        .unwrap()
        .iter())
    .map(|r| (r.failure.is_some(), r.to_string()))
    .collect();
    let failed: Vec<bool> = reports.iter().map(|(f, _)| *f).collect();
    assert_eq!(failed, [true, true, true, true, false], "{reports:#?}");
    assert!(reports[1].1.contains("Q_1*cos(w_s*T)"), "{}", reports[1].1);
    assert!(reports[3].1.contains("unknown target"), "{}", reports[3].1);
}

#[test]
fn derive_navigation_prints_the_per_parameter_forms() {
    // Exact forms (rationals and symbols): no float to round.
    let (code, out, err) = crate::cli::rotmod(&["derive", "--navigation"]);
    assert_eq!(code, 0, "{err}");
    snapshot!("derive_navigation_continuous", out);
    let static_scenario =
        std::env::temp_dir().join(format!("rotmod-nav-static-{}.toml", std::process::id()));
    let text = std::fs::read_to_string("scenarios/rins-tactical.toml")
        .unwrap()
        .replace("rate = 0.6283185307179586", "rate = 0.0");
    std::fs::write(&static_scenario, text).unwrap();
    let (code, out, err) = crate::cli::rotmod(&[
        "derive",
        "--navigation",
        "--scenario",
        static_scenario.to_str().unwrap(),
        "--format",
        "latex",
    ]);
    assert_eq!(code, 0, "{err}");
    // The header's first line names a temporary file: not snapshotted.
    assert!(out.contains("static platform (rate 0)"), "{out}");
    assert!(out.contains("\\cos(\\omega_s T)"), "{out}");
    // A loop these forms are not is refused, naming the key.
    let open = text_with_navigation("[navigation]\nlatitude = 50.45\n");
    let (code, _, err) = crate::cli::rotmod(&[
        "derive",
        "--navigation",
        "--scenario",
        open.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("[navigation] latitude = 50.45: the forms have no Earth rate"),
        "{err}"
    );
    let platform = text_with_navigation(
        "[gyroscopes]\nmount = \"platform\"\nbias = [1e-6, 1e-6, 1e-6]\nscale = [0.0, 0.0, 0.0]\nnonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }\n",
    );
    let (code, _, err) = crate::cli::rotmod(&[
        "derive",
        "--navigation",
        "--scenario",
        platform.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("mount = \"platform\": the forms are the block mount's"),
        "{err}"
    );
    let _ = std::fs::remove_file(platform);
    let _ = std::fs::remove_file(static_scenario);
    let _ = std::fs::remove_file(open);
}

fn text_with_navigation(table: &str) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("rotmod-nav-open-{}.toml", std::process::id()));
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml").unwrap();
    std::fs::write(&path, format!("{text}\n{table}")).unwrap();
    path
}
