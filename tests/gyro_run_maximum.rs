//! `rotmod eval`'s max |ΔV_i|, |ΔS_i| over [0, T] with a `[gyroscopes]`
//! table (issue 18): the search of one period with the gyros' growth in its
//! law (ΔV quadratic, ΔS cubic in the period's count), against a dense scan
//! of the whole run of the closed forms themselves (the accelerometers'
//! forms plus the gyros' at each t), on rins-tactical, static, schedules,
//! both mounts, and runs of thousands of periods.
//!
//! Tolerance: 1e-9 of the largest |ΔV_i| (of |ΔS_i| for ΔS) scanned. Both
//! refine a two-sample bracket to about 3e-13 of its width, so each value
//! is the peak to rounding; the scan evaluates the forms at t itself (a
//! phase ωt of up to 7e4 rad: about 1e-11 rad of f64 rounding, and a
//! schedule's n-period sums of the drift, an ulp of each) where the search
//! takes the growth law's sums: 1e-11 relative at most. A missing term of
//! the law (the gyros' growth W = ψ_P × A_P, n² in ΔV) is of the order of
//! the whole value.

use rotmod::algebra::symbol::Var;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::gyro::Mount;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::numeric::forms::gyro::GyroForms;
use rotmod::numeric::forms::maximum::maximum_abs_each;
use rotmod::numeric::forms::schedule::PlatformForms;
use rotmod::{Options, Platform, Scenario, evaluate};

const RINS: &str = include_str!("../scenarios/rins-tactical.toml");

const TOLERANCE: f64 = 1e-9;

/// rins-tactical on `platform`, gyros at `mount`, for `duration` s, with a
/// horizontal A_P so that the rotation-axis ψ_y drives ΔV_x, ΔV_z (with the
/// file's level A_P only the platform mount's ψ grows across A_P).
fn scenario(platform: &Platform, mount: Mount, duration: f64, tilted: bool) -> Scenario {
    let mut s = Scenario::parse(RINS, "scenarios/rins-tactical.toml").unwrap();
    s.platform = platform.clone();
    s.gyro_mount = Some(mount);
    s.duration = duration;
    if tilted {
        s.acceleration.x = 0.3;
        s.acceleration.z = -0.2;
    }
    s
}

/// eval's maxima of `s` against the dense scan of its six errors (the
/// accelerometers' plus the gyros') from the closed forms of each at t.
fn dense_scan(s: &Scenario) {
    let accel = PlatformForms::new(
        &s.platform,
        Model::Complete,
        AngleTreatment::Exact,
        s.angle_error,
    )
    .unwrap();
    let gyro = GyroForms::new(&s.platform, s.gyro_mount.unwrap()).unwrap();
    let value = |v: &Var| s.value(v);
    let accel_at = accel.with_values(&value).unwrap();
    let gyro_at = gyro.bind(&value).unwrap();
    let all = |t: f64| {
        let (v, p) = accel_at(t).unwrap();
        let [_, gv, gp] = gyro_at.eval(t);
        [
            v[0] + gv[0],
            v[1] + gv[1],
            v[2] + gv[2],
            p[0] + gp[0],
            p[1] + gp[1],
            p[2] + gp[2],
        ]
    };
    // Twice the fastest turn's rate: the gyros' terms carry its second
    // harmonic (ψ resolved through C, then crossed with A_P).
    let rate = 2.0 * accel.scan_rate();
    let scanned = maximum_abs_each(&all, &|c, t| all(t)[c], 0.0, s.duration, rate);
    let found = evaluate(s, &Options::default())
        .unwrap()
        .maxima
        .expect("max |dV|, |dS| over [0, T] with the gyros");
    let found = [found.velocity_error, found.position_error].concat();
    let scale = |range: std::ops::Range<usize>| range.map(|c| scanned[c].value).fold(0.0, f64::max);
    let (velocity, position) = (scale(0..3), scale(3..6));
    assert!(velocity > 0.0 && position > 0.0);
    for c in 0..6 {
        let size = if c < 3 { velocity } else { position };
        let (f, d) = (found[c], scanned[c]);
        assert!(
            (f.value - d.value).abs() <= TOLERANCE * size,
            "{}: component {c}: {f:?} against the scan's {d:?}",
            s.name
        );
        assert!((0.0..=s.duration).contains(&f.time), "{f:?}");
        let there = all(f.time)[c].abs();
        assert!(
            (there - f.value).abs() <= TOLERANCE * size,
            "component {c}: {f:?}, but {there} there"
        );
    }
}

/// Before, eval gave no maximum with gyros (`NotScanned::Gyroscopes`):
/// rins-tactical as shipped, its hour (360 turns), both mounts.
#[test]
fn rins_tactical_maxima_with_the_gyros_agree_with_a_dense_scan() {
    for mount in [Mount::Block, Mount::Platform] {
        let s = scenario(
            &Platform::Continuous(0.6283185307179586),
            mount,
            3600.0,
            false,
        );
        dense_scan(&s);
        dense_scan(&Scenario {
            acceleration: scenario(&s.platform, mount, 1.0, true).acceleration,
            ..s
        });
    }
}

/// 1e4 turns (a day and more), where the gyros' n² in ΔV and n³ in ΔS
/// dominate: the maximum is the law's, not the first period's.
#[test]
fn many_periods_with_the_gyros_growth() {
    for mount in [Mount::Block, Mount::Platform] {
        let s = scenario(
            &Platform::Continuous(0.6283185307179586),
            mount,
            1.00025e5,
            true,
        );
        dense_scan(&s);
    }
}

/// A static platform (one piece, the run) and the shipped schedules
/// (reversing, four-stage ±180°, the dual-axis 16-position), both mounts,
/// over several super-cycles and a part of one.
#[test]
fn schedules_and_a_static_platform_agree_with_a_dense_scan() {
    for mount in [Mount::Block, Mount::Platform] {
        dense_scan(&scenario(&Platform::Continuous(0.0), mount, 3600.0, true));
        for scheme in shipped_schemes() {
            if !matches!(scheme.platform, Platform::Schedule(_)) {
                continue;
            }
            let s = scenario(&scheme.platform, mount, 7_777.7, true);
            dense_scan(&Scenario {
                name: scheme.name.clone(),
                ..s
            });
        }
    }
}

/// Where the gyro channel's forms are refused (a stage of 25.1°: its
/// field of exact cos and sin is too fine) and its quadrature gives the
/// values at T only, the maxima stay not computed, and eval says why,
/// with the derivation's own reason (it said "for their size" whatever
/// the reason: a cycle that never returns to C = I too, hostile-18c).
/// Why eval's maxima are not computed for rins-tactical on `stages` (its
/// rate, the rest of the line a comment, replaced by them), gyros on the
/// block.
fn refusal_on(stages: &str) -> String {
    let text = RINS
        .replace("rate = 0.6283185307179586", "")
        .replace("[accelerometers]", &format!("{stages}[accelerometers]"));
    let platform = Scenario::parse(&text, "stages.toml").unwrap().platform;
    let s = scenario(&platform, Mount::Block, 3600.0, true);
    let e = evaluate(&s, &Options::default()).unwrap();
    e.maxima.unwrap_err().to_string()
}

#[test]
fn refused_gyro_forms_keep_the_note() {
    let stage = |axis: char, angle: f64| {
        format!(
            "[[platform.stage]]\naxis = '{axis}'\nangle = {angle:?}\nduration = 10.0\ndwell_before = 0.0\ndwell_after = 0.0\n"
        )
    };
    let why = refusal_on(&stage('y', 25.1));
    assert!(
        why.contains("gyro channel's exact forms are refused (platform.stage[0].angle = 25.1: the exact forms need the stage angles to be multiples of 180/M degrees"),
        "{why}"
    );
    // Two turns by 45° about x and y: a net rotation of infinite order.
    let why = refusal_on(&(stage('x', 45.0) + &stage('y', 45.0)));
    assert!(
        why.contains("gyro channel's exact forms are refused (platform.stage: the cycle's net rotation does not return to C = I"),
        "{why}"
    );
    assert!(!why.contains("for their size"), "{why}");
}
