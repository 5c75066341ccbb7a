//! The navigation loop on the command line (issue 19): `rotmod eval` of a
//! scenario with a `[navigation]` table gives ψ, φ = ψ − δθ, δV and δS at
//! T from the closed form (`rotmod::numeric::navigation`), and every other
//! command refuses such a scenario rather than answer for the open loop.

use std::path::Path;

use rotmod::Scenario;
use rotmod::model::navigation::Navigation;
use rotmod::numeric::navigation::run::navigation_errors;
use rotmod::numeric::real::dd::DoubleDouble;
use rotmod::numeric::real::scalar::Real;

use super::Failure;
use super::args::EvalFormat;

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

/// `rotmod eval` of a scenario with `[navigation]`.
pub fn eval_navigation(
    path: &Path,
    scenario: &Scenario,
    nav: &Navigation,
    format: EvalFormat,
) -> Result<String, Failure> {
    if let EvalFormat::Json = format {
        return Err(Failure::Input(anyhow::anyhow!(
            "{}: [navigation]: `rotmod eval --format json` has no schema for the navigation loop yet; use --format text",
            path.display()
        )));
    }
    // Double-double: the loop's maps are products of many near-unitary
    // matrices, and the value at T is printed to 7 digits.
    let e = navigation_errors::<DoubleDouble>(scenario, nav)
        .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
    let f = |v: [DoubleDouble; 3]| v.map(|x| x.to_f64());
    let psi = f(e.attitude);
    let phi = f(e.true_frame_attitude(nav));
    let arcsec = |v: [f64; 3]| v.map(|x| x.to_degrees() * 3600.0);
    super::output::note(&format!(
        "warning: {}: [navigation]: the maxima over [0, T] and the noise sigma are not computed with the navigation loop yet; only the values at T are given",
        path.display()
    ));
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
    out += &row("dV", "m/s", f(e.velocity));
    out += &row("dS", "m", f(e.position));
    Ok(out)
}
