//! The navigation loop on the command line (issue 19): `rotmod eval` of a
//! scenario with a `[navigation]` table gives ψ, φ = ψ − δθ, δV and δS at
//! T from the closed form (`rotmod::numeric::navigation`), with `[noise]`
//! (and `[gyro_noise]`) their σ and 9×9 covariance, and every other
//! command refuses such a scenario rather than answer for the open loop.

use std::path::Path;

use rotmod::Scenario;
use rotmod::model::navigation::Navigation;
use rotmod::numeric::navigation::covariance::navigation_covariance_within;
use rotmod::numeric::navigation::maxima::{Maximum, navigation_maxima};
use rotmod::numeric::navigation::run::{NavigationRunError, navigation_errors_within};
use rotmod::numeric::real::dd::DoubleDouble;
use rotmod::numeric::real::scalar::Real;
use rotmod::numeric::warnings::{ATTITUDE_BOUND, Warning};

use super::Failure;
use super::args::EvalFormat;
use super::navigation_json::{
    GyroNoiseJson, LoopJson, MaximumJson, NavigationEvalJson, NavigationMaximaJson,
    NavigationNoiseJson, SigmaJson, UNITS,
};

/// Reads a scenario for `command`, which integrates open loop: a
/// `[navigation]` table is an error (exit 2), not a silent open loop.
pub fn load_open_loop(path: &Path, command: &str) -> Result<Scenario, Failure> {
    let s = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    if s.navigation.is_some() {
        return Err(Failure::Input(anyhow::anyhow!(
            "{}: [navigation]: `rotmod {command}` integrates the accelerometers open loop and does not model the navigation loop; `rotmod eval` gives the navigating INS's errors at T (remove the table for the paper's open loop)",
            path.display()
        )));
    }
    Ok(s)
}

/// One 3-vector as text.
fn row(name: &str, unit: &str, v: [f64; 3]) -> String {
    format!(
        "  {name:<22} {:>14.6e} {:>14.6e} {:>14.6e}  {unit}\n",
        v[0], v[1], v[2]
    )
}

fn describe(nav: &Navigation) -> String {
    let loop_ = if nav.schuler {
        format!(
            "Schuler loop closed (period {:.2} min)",
            std::f64::consts::TAU / nav.schuler_frequency() / 60.0
        )
    } else {
        "Schuler loop open".to_string()
    };
    let earth = match nav.latitude {
        Some(l) => format!("Earth rate {} rad/s at latitude {l} deg", nav.earth_rate),
        None => "no Earth rate (no latitude)".to_string(),
    };
    format!(
        "{loop_}, {earth}, vertical {}, R = {} m, g = {} m/s^2",
        nav.vertical.name(),
        nav.earth_radius,
        nav.gravity
    )
}

/// The rows of φ = ψ − δθ in x = (ψ, δV, δS): J with φ = J·x, for the
/// covariance J·P·Jᵀ (δθ = (δS_z/R, δS_z·tan L/R, −δS_x/R), tan L = 0
/// without a latitude, as `true_frame_attitude` takes it).
fn true_frame_rows(nav: &Navigation) -> nalgebra::SMatrix<f64, 3, 9> {
    let r = nav.earth_radius;
    let tan = nav.latitude.map_or(0.0, |l| l.to_radians().tan());
    let mut j = nalgebra::SMatrix::<f64, 3, 9>::zeros();
    for i in 0..3 {
        j[(i, i)] = 1.0;
    }
    j[(0, 8)] = -1.0 / r;
    j[(1, 8)] = -tan / r;
    j[(2, 6)] = 1.0 / r;
    j
}

/// 1σ of each of ψ, φ, δV, δS from the 9×9 covariance.
fn sigmas(p: &nalgebra::SMatrix<f64, 9, 9>, nav: &Navigation) -> [[f64; 3]; 4] {
    let j = true_frame_rows(nav);
    let phi = j * p * j.transpose();
    let root = |x: f64| x.max(0.0).sqrt();
    [
        std::array::from_fn(|i| root(p[(i, i)])),
        std::array::from_fn(|i| root(phi[(i, i)])),
        std::array::from_fn(|i| root(p[(3 + i, 3 + i)])),
        std::array::from_fn(|i| root(p[(6 + i, 6 + i)])),
    ]
}

const FRAME: &str = "P: x north, y up, z east; gyros on the block; psi relative to the computed frame (computed = (I + [psi x])·true), phi = psi - dtheta relative to the true frame";

/// `rotmod eval` of a scenario with `[navigation]`.
pub fn eval_navigation(
    path: &Path,
    scenario: &Scenario,
    nav: &Navigation,
    format: EvalFormat,
    (max_cycles_walked, max_scan_samples): (u64, u64),
) -> Result<String, Failure> {
    let failed = |e: NavigationRunError| {
        let hint = match e {
            NavigationRunError::TooManyCycles { .. } => {
                " (--max-cycles-walked lifts the limit; the work grows with the cycles)"
            }
            _ => "",
        };
        Failure::Input(anyhow::anyhow!("{}: {e}{hint}", path.display()))
    };
    if nav.latitude.is_some_and(|l| l.abs() == 90.0) {
        return Err(Failure::Input(anyhow::anyhow!(
            "{}: navigation.latitude = {}: at the pole the local-level frame's north (x) is undefined, and phi's dtheta_y = dS_z*tan(L)/R is infinite (NaN was printed); give a latitude off the pole",
            path.display(),
            nav.latitude.unwrap_or_default()
        )));
    }
    // Double-double: the loop's maps are products of many near-unitary
    // matrices, and the value at T is printed to 7 digits.
    let e = navigation_errors_within::<DoubleDouble>(scenario, nav, max_cycles_walked)
        .map_err(failed)?;
    // The covariance in f64: tests/navigation_noise.rs holds it to the
    // double-double one within 1e-9 of each entry's scale through the
    // 16-position scheme, far below the 4 digits σ is printed to.
    let covariance =
        navigation_covariance_within::<f64>(scenario, nav, max_cycles_walked).map_err(failed)?;
    let f = |v: [DoubleDouble; 3]| v.map(|x| x.to_f64());
    let psi = f(e.attitude);
    let phi = f(e.true_frame_attitude(nav));
    let (dv, ds) = (f(e.velocity), f(e.position));
    // The maxima in f64: the scan's steps are near-unitary maps of a few
    // thousand to millions of points, printed to 7 digits (the test against
    // a dense scan holds them to 1e-9).
    let maxima = match navigation_maxima(scenario, nav, max_scan_samples) {
        Ok(m) => Ok(m),
        Err(e @ NavigationRunError::TooManySamples { .. }) => {
            let note = format!(
                "{e}: max |x| over [0, T] not computed (--max-scan-samples lifts the limit; the work grows with T)"
            );
            super::output::note(&format!(
                "warning: {}: [navigation]: {note}",
                path.display()
            ));
            Err(note)
        }
        Err(e) => return Err(failed(e)),
    };
    // A number that is not finite is refused, not printed (NaN as null in
    // the JSON, or a σ of 0: the square root clamped a NaN variance to 0,
    // hostile try of issue 19), naming the loop's values it comes from.
    let settings = format!(
        "navigation.earth_radius = {}, navigation.gravity = {}, navigation.earth_rate = {}, with the sensor errors and noise",
        nav.earth_radius, nav.gravity, nav.earth_rate
    );
    let not_finite = |what: &str| {
        Failure::Input(anyhow::anyhow!(
            "{}: {what} is not a finite number: the loop's equations overflow with these inputs ({settings}); bring them back to physical sizes",
            path.display()
        ))
    };
    for (name, v) in [
        ("psi at T", psi),
        ("phi at T", phi),
        ("dV at T", dv),
        ("dS at T", ds),
    ] {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(not_finite(name));
        }
    }
    if let Some(p) = &covariance
        && p.iter().any(|x| !x.is_finite())
    {
        return Err(not_finite("the noise covariance at T"));
    }
    if let Ok(m) = &maxima {
        let all = [m.attitude, m.true_frame_attitude, m.velocity, m.position];
        if all.iter().flatten().any(|m| !m.value.is_finite()) {
            return Err(not_finite("a maximum over [0, T]"));
        }
    }
    // Past the small-angle bound the first-order model is not what it
    // computes, as eval says of the gyros open loop (schemes --navigation
    // said it; eval did not).
    if let Ok(m) = &maxima
        && let Some(worst) = (m.attitude.iter()).max_by(|a, b| a.value.total_cmp(&b.value))
        && worst.value > ATTITUDE_BOUND
    {
        let warning = Warning::LargeAttitude {
            value: worst.value,
            time: worst.time,
        };
        super::output::note(&format!("warning: {}: {warning}", path.display()));
    }
    if let Ok(m) = &maxima
        && let Some(worst) =
            (m.true_frame_attitude.iter()).max_by(|a, b| a.value.total_cmp(&b.value))
        && worst.value > ATTITUDE_BOUND
    {
        super::output::note(&format!(
            "warning: {}: |phi| reaches {:e} rad at t = {} s, over {ATTITUDE_BOUND} rad: phi = psi - dtheta is first order in the position error (dtheta = (dS_z/R, dS_z*tan(L)/R, -dS_x/R)), which at this size it no longer is",
            path.display(),
            worst.value,
            worst.time
        ));
    }
    if let EvalFormat::Json = format {
        let noise = covariance.map(|p| {
            let [s_psi, s_phi, s_dv, s_ds] = sigmas(&p, nav);
            NavigationNoiseJson {
                covariance: (0..9).map(|i| std::array::from_fn(|j| p[(i, j)])).collect(),
                covariance_order: "psi x y z, dV x y z, dS x y z",
                gyro_noise: scenario.gyro_noise.as_ref().map(|g| GyroNoiseJson {
                    angle_random_walk: g.angle_random_walk.into(),
                    bias_instability: g.bias_instability.into(),
                    correlation_time: g.correlation_time.into(),
                }),
                sigma: SigmaJson {
                    dS: s_ds,
                    dV: s_dv,
                    phi: s_phi,
                    psi: s_psi,
                },
            }
        });
        let json = NavigationEvalJson {
            dS: ds,
            dV: dv,
            duration: scenario.duration,
            frame: FRAME,
            max_abs: maxima.as_ref().ok().map(|m| {
                let each = |v: &[Maximum; 3]| {
                    v.map(|m| MaximumJson {
                        time: m.time,
                        value: m.value,
                    })
                };
                NavigationMaximaJson {
                    dS: each(&m.position),
                    dV: each(&m.velocity),
                    phi: each(&m.true_frame_attitude),
                    psi: each(&m.attitude),
                }
            }),
            max_abs_note: maxima.as_ref().err().cloned(),
            navigation: LoopJson::of(nav),
            noise,
            phi,
            psi,
            scenario: scenario.name.clone(),
            scenario_file: path.display().to_string(),
            units: UNITS,
        };
        return Ok(serde_json::to_string_pretty(&json)
            .expect("JSON of numbers and strings serialises")
            + "\n");
    }
    let arcsec = |v: [f64; 3]| v.map(|x| x.to_degrees() * 3600.0);
    let mut out = format!(
        "scenario: {}\nnavigation: {}\nvalues at T = {} s, frame P: x north, y up, z east; gyros on the block\n",
        scenario.name,
        describe(nav),
        scenario.duration
    );
    out += &format!("  {:<22} {:>14} {:>14} {:>14}\n", "", "x", "y", "z");
    out += &row("psi", "rad", psi);
    out += &row("psi", "arcsec", arcsec(psi));
    out += &row("phi = psi - dtheta", "rad", phi);
    out += &row("phi = psi - dtheta", "arcsec", arcsec(phi));
    out += &row("dV", "m/s", dv);
    out += &row("dS", "m", ds);
    if let Ok(m) = &maxima {
        out += "max |x| over [0, T], value and time (s):\n";
        for (name, unit, v) in [
            ("max |psi|", "rad", &m.attitude),
            ("max |phi|", "rad", &m.true_frame_attitude),
            ("max |dV|", "m/s", &m.velocity),
            ("max |dS|", "m", &m.position),
        ] {
            out += &row(name, unit, v.map(|m| m.value));
            out += &row("  at t", "s", v.map(|m| m.time));
        }
    }
    if let Some(p) = covariance {
        let [s_psi, s_phi, s_dv, s_ds] = sigmas(&p, nav);
        out += &format!(
            "noise: 1 sigma at T of the noise alone, closed-form covariance through the loop\n  ({})\n",
            noise_line(scenario)
        );
        out += &row("sigma psi", "rad", s_psi);
        out += &row("sigma psi", "arcsec", arcsec(s_psi));
        out += &row("sigma phi", "rad", s_phi);
        out += &row("sigma dV", "m/s", s_dv);
        out += &row("sigma dS", "m", s_ds);
        out += "covariance of (psi x y z, dV x y z, dS x y z), rad, m/s, m:\n";
        for i in 0..9 {
            out += " ";
            for j in 0..9 {
                out += &format!(" {:>11.4e}", p[(i, j)]);
            }
            out += "\n";
        }
    }
    Ok(out)
}

/// The noise's inputs in one line.
fn noise_line(scenario: &Scenario) -> String {
    let v = |x: &nalgebra::Vector3<f64>| format!("[{}, {}, {}]", x.x, x.y, x.z);
    let mut parts = Vec::new();
    if let Some(n) = &scenario.noise {
        parts.push(format!(
            "accelerometers: VRW {} m/s/sqrt(h), bias instability {} m/s^2, tau {} s, bias random walk {} m/s^2.5",
            v(&n.velocity_random_walk),
            v(&n.bias_instability),
            v(&n.correlation_time),
            v(&n.bias_random_walk)
        ));
    }
    match &scenario.gyro_noise {
        Some(g) => parts.push(format!(
            "gyros: ARW {} deg/sqrt(h), bias instability {} deg/h, tau {} s",
            v(&g.angle_random_walk),
            v(&g.bias_instability),
            v(&g.correlation_time)
        )),
        None => parts.push("gyros: no [gyro_noise]".to_string()),
    }
    parts.join("; ")
}
