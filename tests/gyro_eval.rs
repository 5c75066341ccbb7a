//! `rotmod eval` with a `[gyroscopes]` table (issue 18) against the
//! independent double-double gyro quadrature (`numeric::proof`): ψ(T),
//! ΔV(T), ΔS(T) for every shipped scheme and both mounts, and max |ψ|
//! over [0, T].

use rotmod::model::gyro::Mount;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::model::sources::Source;
use rotmod::numeric::proof::gyro_quadrature::{
    AttitudeErrors, integrate_gyro, integrate_gyro_schedule,
};
use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::{Options, Platform, Scenario, evaluate};

const RINS: &str = include_str!("../scenarios/rins-tactical.toml");

/// Relative to the largest component of each quantity. eval's forms are
/// f64: the periodic parts at ωT ≈ 3.4e3 rad carry about 1e-16·ωT ≈ 4e-13
/// of their size and the growth law's sums a few ulps, so 1e-9 is a wide
/// margin; a missing or wrong term of these errors is 1e-6 of the scale
/// or more.
const RELATIVE: f64 = 1e-9;

/// The tactical scenario on `platform`, gyros at `mount`, for `duration` s.
fn scenario(platform: &Platform, mount: Mount, duration: f64) -> Scenario {
    let mut s = Scenario::parse(RINS, "scenarios/rins-tactical.toml").unwrap();
    s.platform = platform.clone();
    s.gyro_mount = Some(mount);
    s.duration = duration;
    s
}

/// The proof's inputs, copied from the scenario field by field.
fn proof_inputs(s: &Scenario) -> (Parameters<D>, GyroErrors<D>) {
    let d = D::from;
    let diagonal = |source| {
        let m = s.error(source);
        [m[(0, 0)], m[(1, 1)], m[(2, 2)]].map(d)
    };
    let full = |source| {
        let m = s.error(source);
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| d(m[(i, j)])))
    };
    let mut p = Parameters::<D>::zero(s.rate().unwrap_or(0.0));
    p.set_axes(Source::Bias, diagonal(Source::Bias));
    p.set_axes(Source::ScaleFactor, diagonal(Source::ScaleFactor));
    p.set_matrix(Source::NonOrthogonality, full(Source::NonOrthogonality));
    p.angle_error = d(s.angle_error);
    p.acceleration = [0, 1, 2].map(|i| d(s.acceleration[i]));
    let g = GyroErrors::of_scenario(s);
    (p, g)
}

fn quadrature(s: &Scenario, t: f64) -> AttitudeErrors<D> {
    let (p, g) = proof_inputs(s);
    let mount = match s.gyro_mount {
        Some(Mount::Block) => GyroMount::Block,
        _ => GyroMount::Platform,
    };
    let options = Options::default();
    match &s.platform {
        Platform::Continuous(_) => {
            integrate_gyro(&p, &g, mount, options.model, options.angle, D::from(t)).unwrap()
        }
        Platform::Schedule(schedule) => integrate_gyro_schedule(
            &p,
            &g,
            schedule,
            mount,
            options.model,
            options.angle,
            D::from(t),
        )
        .unwrap(),
    }
}

fn assert_close(what: &str, got: [f64; 3], expected: [D; 3]) {
    let expected = expected.map(|x| x.leading());
    let scale = expected.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for i in 0..3 {
        assert!(
            (got[i] - expected[i]).abs() <= RELATIVE * scale,
            "{what}[{i}]: eval {} against the quadrature's {} (scale {scale:e})",
            got[i],
            expected[i]
        );
    }
}

#[test]
fn eval_agrees_with_the_double_double_gyro_quadrature_for_every_scheme_and_mount() {
    let mut cases = 0;
    for scheme in shipped_schemes() {
        for mount in [Mount::Block, Mount::Platform] {
            // 90 minutes, and a T inside a cycle (inside a segment).
            for t in [5400.0, 5437.3] {
                let s = scenario(&scheme.platform, mount, t);
                let what = format!("{} {} T = {t}", scheme.name, mount.name());
                let e = evaluate(&s, &Options::default()).unwrap_or_else(|e| panic!("{what}: {e}"));
                let g = e.gyro.as_ref().expect("the gyro part");
                let q = quadrature(&s, t);
                assert_close(&format!("{what} psi"), g.attitude_error, q.attitude);
                assert_close(&format!("{what} dV"), e.velocity_error, q.velocity);
                assert_close(&format!("{what} dS"), e.position_error, q.position);
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 24);
}

#[test]
fn max_abs_psi_is_the_quadratures_value_there_and_no_grid_point_exceeds_it() {
    for scheme in shipped_schemes() {
        let t = 1000.0;
        let s = scenario(&scheme.platform, Mount::Block, t);
        let e = evaluate(&s, &Options::default()).unwrap();
        let maxima = e.gyro.unwrap().attitude_maxima.unwrap();
        for (i, m) in maxima.iter().enumerate() {
            let what = format!("{} psi_{i}", scheme.name);
            let at = quadrature(&s, m.time).attitude[i].leading().abs();
            // The same tolerance as above, of the maximum itself.
            assert!(
                (m.value - at).abs() <= RELATIVE * m.value.max(1e-300),
                "{what}: {} at {} against {at}",
                m.value,
                m.time
            );
            // 97 times that fall between the search's samples.
            for k in 0..=96 {
                let u = t * f64::from(k) / 96.0 * 0.999_7;
                let x = quadrature(&s, u).attitude[i].leading().abs();
                assert!(
                    x <= m.value * (1.0 + RELATIVE),
                    "{what}: |psi({u})| = {x} > max {}",
                    m.value
                );
            }
        }
    }
}

#[test]
fn without_gyroscopes_the_evaluation_has_no_gyro_part() {
    let mut s = scenario(&Platform::Continuous(0.63), Mount::Block, 100.0);
    let with = evaluate(&s, &Options::default()).unwrap();
    s.gyro_mount = None;
    for source in Source::GYROSCOPES {
        s.errors.remove(&source);
    }
    let without = evaluate(&s, &Options::default()).unwrap();
    assert!(without.gyro.is_none());
    assert!(without.maxima.is_ok());
    // The gyros' part is what the two differ by.
    let g = with.gyro.unwrap();
    for i in 0..3 {
        let sum = without.velocity_error[i] + g.velocity_error[i];
        assert!((with.velocity_error[i] - sum).abs() <= 1e-15 * sum.abs().max(1.0));
    }
}

/// The figures README's "Gyro errors" quotes are `rotmod eval`'s.
#[test]
fn the_readme_quotes_the_gyro_eval_figures() {
    let (code, out, err) =
        crate::cli::rotmod(&["eval", "--scenario", "scenarios/rins-tactical.toml"]);
    assert_eq!(code, 0, "{err}");
    let row = |name: &str| -> String {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("no {name} row in\n{out}"));
        line.split_whitespace().collect::<Vec<_>>().join(" ")
    };
    let readme = include_str!("../README.md");
    let flat: String = readme.split_whitespace().collect::<Vec<_>>().join(" ");
    // psi_y rad 0.2087 (43056 arcsec) 0.2087 (43056 arcsec) 3600
    let psi_y = row("psi_y");
    let at_t: Vec<&str> = psi_y.split(' ').take(5).collect();
    let quoted = format!("`{}`", at_t.join(" "));
    assert!(flat.contains(&quoted), "README.md should quote {quoted}");
    // psi_x rad <at T> (<> arcsec) 1.021e-4 (21.06 arcsec) 6.25, again every 10
    let psi_x = row("psi_x");
    let fields: Vec<&str> = psi_x.split(' ').collect();
    let quoted = format!(
        "`{} {} {}`, reached at t = {} s",
        fields[5],
        fields[6],
        fields[7],
        fields[8..].join(" ")
    );
    assert!(flat.contains(&quoted), "README.md should quote {quoted}");
}

/// A stage whose angle the exact forms refuse (25.1° in 10 s, no dwells)
/// is answered by the gyro quadrature, as the accelerometers' part is; the
/// same motion written as continuous rotation at 2.51°/s has exact forms,
/// an independent path. Before, eval refused the block mount's schedule
/// (hostile-18, item 2). 1e-9 of each vector's size: the quadrature is
/// double-double, the continuous forms f64 at ωT ≈ 158 rad.
#[test]
fn a_refused_schedule_is_answered_by_the_gyro_quadrature() {
    let body = |platform: &str| {
        format!(
            "name = \"one stage\"\n{platform}\n[accelerometers]\nbias = [1e-3, -2e-3, 3e-3]\nscale = [1e-4, 2e-4, -1e-4]\nnonorthogonality = {{ xy = 1e-4, xz = 0.0, yx = 0.0, yz = 2e-4, zx = 0.0, zy = 0.0 }}\n[gyroscopes]\nmount = \"block\"\nbias = [4.8e-6, -4.8e-6, 2.4e-6]\nscale = [1e-4, -1e-4, 2e-4]\nnonorthogonality = {{ xy = 5e-5, xz = -5e-5, yx = 5e-5, yz = 5e-5, zx = -5e-5, zy = 5e-5 }}\n[motion]\nacceleration = [0.05, 9.81, -0.03]\n[run]\nduration = 3600.0\n"
        )
    };
    let stage = "[platform]\nangle_error = 0.0\n[[platform.stage]]\naxis = \"y\"\nangle = 25.1\nduration = 10.0\ndwell_before = 0.0\ndwell_after = 0.0";
    let rate = format!(
        "[platform]\nrate = {}\nangle_error = 0.0",
        25.1_f64.to_radians() / 10.0
    );
    let scheduled = evaluate(
        &Scenario::parse(&body(stage), "stage.toml").unwrap(),
        &Options::default(),
    )
    .unwrap();
    let continuous = evaluate(
        &Scenario::parse(&body(&rate), "rate.toml").unwrap(),
        &Options::default(),
    )
    .unwrap();
    let (gs, gc) = (scheduled.gyro.unwrap(), continuous.gyro.unwrap());
    assert!(
        gs.attitude_maxima.is_err(),
        "the quadrature gives no maximum"
    );
    for (name, a, b) in [
        ("psi", gs.attitude_error, gc.attitude_error),
        ("dV", scheduled.velocity_error, continuous.velocity_error),
        ("dS", scheduled.position_error, continuous.position_error),
    ] {
        let size = b.iter().map(|x| x * x).sum::<f64>().sqrt();
        for i in 0..3 {
            assert!(
                (a[i] - b[i]).abs() <= 1e-9 * size,
                "{name}[{i}]: {} against {}",
                a[i],
                b[i]
            );
        }
    }
}
