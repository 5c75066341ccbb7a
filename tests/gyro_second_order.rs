//! eval's warning on the attitude's dropped term of second order in ψ,
//! ½ψ×(ψ×A_P) (issue 18), against the nonlinear run of `rotmod simulate`
//! (computed attitude exp([ψ×])·Cᵀ): on dual-axis-16 with rins-tactical's
//! gyros on the platform, ψ = 0.0175 rad (under the 0.1 rad bound) and
//! ΔV_y, which ψ × A_P leaves untouched, is −5.52 m/s at first order and
//! −9.10 m/s in the nonlinear run. It was said nowhere: exit 0, no warning.

use crate::cli::{rotmod, rotmod_json};

const RINS: &str = include_str!("../scenarios/rins-tactical.toml");
const DUAL_AXIS: &str = include_str!("../scenarios/schemes/dual-axis-16.toml");

/// rins-tactical's errors on dual-axis-16's stages, gyros at `mount`, one
/// hour, as a file in a scratch folder.
fn scenario_file(mount: &str) -> std::path::PathBuf {
    let platform = &DUAL_AXIS[DUAL_AXIS.find("[platform]").unwrap()..]
        .split("[accelerometers]")
        .next()
        .unwrap();
    let errors = &RINS[RINS.find("[accelerometers]").unwrap()..]
        .replace("mount = \"block\"", &format!("mount = \"{mount}\""));
    let text = format!("name = \"dual-axis-16, rins-tactical, {mount}\"\n{platform}{errors}");
    let dir = std::env::temp_dir().join(format!("rotmod-second-order-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{mount}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

/// The second-order part eval's warning gives for `quantity`_`axis`
/// ("adds about X unit"), if it warns on it.
fn warned(err: &str, quantity: &str, axis: char) -> Option<f64> {
    let line = err.lines().find(|l| {
        l.contains(&format!(": {quantity}_{axis} = ")) && l.contains("[psi x]^2/2 A_P")
    })?;
    let after = line.split("adds about ").nth(1)?;
    after.split_whitespace().next()?.parse().ok()
}

#[test]
fn the_second_order_attitude_term_is_said_where_it_matters() {
    let path = scenario_file("platform");
    let (code, _, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let simulated = rotmod_json("simulate", &path);
    let difference = |q: &str, i: usize| simulated[q]["difference"][i].as_f64().unwrap();
    // The estimate against the nonlinear run's gap to first order: the
    // [ψ×]²/2 term is all of it on this axis but for ψ × ΔA, of order
    // |ψ|·|ΔA|·T ≈ 0.0175·0.01·3600 = 0.6 m/s at most, and in fact 1e-3
    // of the gap; 1 % is the warning's own resolution (it prints 4 digits).
    for (quantity, axis, i) in [("dV", 'y', 1), ("dS", 'y', 1)] {
        let estimate = warned(&err, quantity, axis)
            .unwrap_or_else(|| panic!("no warning on {quantity}_{axis}: {err}"));
        let gap = difference(quantity, i);
        assert!(
            (estimate - gap).abs() <= 0.01 * gap.abs(),
            "{quantity}_{axis}: warned {estimate}, simulate's gap {gap}"
        );
    }
    // x and z: ψ × A_P is first order there (±308 m/s), the term under 1 %.
    for axis in ['x', 'z'] {
        assert_eq!(warned(&err, "dV", axis), None, "{err}");
    }
    // The gyros on the block: ψ ≤ 6e-4 rad, and no warning (simulate's gap
    // in dV_y: 0.045 %); on the block the estimate is not made at all (the
    // attitude's own ½∫ψ×ψ̇ would join it).
    let block = scenario_file("block");
    let (code, _, err) = rotmod(&["eval", "--scenario", block.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("[psi x]^2/2 A_P"), "{err}");
}

/// The 0.1 rad bound is on the rotation's angle |ψ|, not on a component:
/// a static platform with the gyros on it and G0 = (b, −b, b), b·T = 0.08
/// rad, has every |ψ_i| at 0.08 but |ψ| = 0.08·√3 = 0.1386 rad at T, and
/// eval said nothing (hostile-18f: ψ = (0.097, −0.097, 0.097) unwarned).
#[test]
fn the_attitude_bound_is_on_the_angle_not_a_component() {
    let b = 0.08 / 3600.0;
    let text = RINS
        .replace("rate = 0.6283185307179586", "rate = 0.0")
        .replace("mount = \"block\"", "mount = \"platform\"")
        .replace(
            "bias = [4.8481368e-6, -4.8481368e-6, 4.8481368e-6]",
            &format!("bias = [{b:e}, {:e}, {b:e}]", -b),
        );
    let s = rotmod::Scenario::parse(&text, "static-platform.toml").unwrap();
    let e = rotmod::evaluate(&s, &rotmod::Options::default()).unwrap();
    let large = e.warnings.iter().find_map(|w| match w {
        rotmod::numeric::warnings::Warning::LargeAttitude { value, time } => Some((*value, *time)),
        _ => None,
    });
    let (value, time) = large.expect("the bound is passed: |psi| = 0.1386 rad");
    // ψ = G0·t exactly (the platform mount): |ψ(T)| to a few ulps.
    assert!((value - 0.08 * 3f64.sqrt()).abs() < 1e-12, "{value}");
    assert_eq!(time, 3600.0);
}
