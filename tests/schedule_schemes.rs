//! The shipped schemes of `scenarios/schemes/`, through the numeric proof.
//!
//! The scenario parser does not read `[[platform.stage]]` yet, so these
//! files are read here with the `toml` crate straight into `Stage`s
//! ([`read`], strict: every key required, no other key accepted). When
//! `Scenario::load` reads stages, it replaces [`read`].

use rotmod::algebra::symbol::Axis;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::model::sources::Source;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::schedule_orientation::ScheduleOrientation;
use rotmod::numeric::proof::schedule_quadrature::{integrate, integrate_schedule};

use crate::simulate::simulated_schedule_end;

/// The six schemes, by file stem.
const SCHEMES: [&str; 6] = [
    "static",
    "continuous",
    "reversing",
    "indexing-4",
    "four-stage-180",
    "dual-axis-16",
];

/// One scheme file: a rate or a schedule, the errors, the run length.
struct Scheme {
    file: String,
    rate: Option<f64>,
    schedule: Option<Schedule>,
    parameters: Parameters<f64>,
    duration: f64,
}

/// The table `key` of `table`, or a failure naming the file and key.
fn get<'a>(table: &'a toml::Table, key: &str, file: &str) -> &'a toml::Value {
    table
        .get(key)
        .unwrap_or_else(|| panic!("{file}: missing key `{key}`"))
}

fn number(v: &toml::Value, file: &str, key: &str) -> f64 {
    v.as_float()
        .or_else(|| v.as_integer().map(|i| i as f64))
        .unwrap_or_else(|| panic!("{file}: `{key}` = {v} is not a number"))
}

fn triple(v: &toml::Value, file: &str, key: &str) -> [f64; 3] {
    let a = v
        .as_array()
        .unwrap_or_else(|| panic!("{file}: `{key}` is not an array"));
    assert_eq!(a.len(), 3, "{file}: `{key}` needs three numbers");
    std::array::from_fn(|i| number(&a[i], file, key))
}

/// Only `allowed` keys in `table`.
fn only(table: &toml::Table, allowed: &[&str], file: &str, at: &str) {
    for key in table.keys() {
        assert!(
            allowed.contains(&key.as_str()),
            "{file}: unknown key `{at}{key}`"
        );
    }
}

/// Reads `scenarios/schemes/NAME.toml`.
fn read(name: &str) -> Scheme {
    let file = format!("scenarios/schemes/{name}.toml");
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&file);
    let text = std::fs::read_to_string(&path).unwrap();
    let root: toml::Table = text.parse().unwrap_or_else(|e| panic!("{file}: {e}"));
    let f = file.as_str();
    only(
        &root,
        &["name", "platform", "accelerometers", "motion", "run"],
        f,
        "",
    );
    assert!(get(&root, "name", f).is_str());
    let platform = get(&root, "platform", f).as_table().unwrap();
    only(platform, &["rate", "angle_error", "stage"], f, "platform.");
    let mut p = Parameters::<f64>::zero(0.0);
    p.angle_error = number(get(platform, "angle_error", f), f, "platform.angle_error");
    let (rate, schedule) = match (platform.get("rate"), platform.get("stage")) {
        (Some(r), None) => (Some(number(r, f, "platform.rate")), None),
        (None, Some(stages)) => {
            let stages = stages
                .as_array()
                .unwrap()
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let s = s.as_table().unwrap();
                    let keys = ["axis", "angle", "duration", "dwell_before", "dwell_after"];
                    let at = format!("platform.stage[{i}].");
                    only(s, &keys, f, &at);
                    let axis = match get(s, "axis", f).as_str() {
                        Some("x") => Axis::X,
                        Some("y") => Axis::Y,
                        Some("z") => Axis::Z,
                        other => panic!("{f}: {at}axis = {other:?}"),
                    };
                    let n = |k: &str| number(get(s, k, f), f, &format!("{at}{k}"));
                    Stage {
                        axis,
                        angle: n("angle"),
                        duration: n("duration"),
                        dwell_before: n("dwell_before"),
                        dwell_after: n("dwell_after"),
                    }
                })
                .collect();
            (None, Some(Schedule::new(stages).unwrap()))
        }
        _ => panic!("{f}: [platform] needs `rate` or `stage`, not both or neither"),
    };
    let acc = get(&root, "accelerometers", f).as_table().unwrap();
    only(
        acc,
        &["bias", "scale", "nonorthogonality"],
        f,
        "accelerometers.",
    );
    p.set_axes(Source::Bias, triple(get(acc, "bias", f), f, "bias"));
    p.set_axes(
        Source::ScaleFactor,
        triple(get(acc, "scale", f), f, "scale"),
    );
    let non = get(acc, "nonorthogonality", f).as_table().unwrap();
    only(
        non,
        &["xy", "xz", "yx", "yz", "zx", "zy"],
        f,
        "nonorthogonality.",
    );
    for (i, row) in ["x", "y", "z"].iter().enumerate() {
        for (j, col) in ["x", "y", "z"].iter().enumerate() {
            if i != j {
                let key = format!("{row}{col}");
                p.set(
                    Source::NonOrthogonality,
                    i,
                    j,
                    number(get(non, &key, f), f, &key),
                );
            }
        }
    }
    let motion = get(&root, "motion", f).as_table().unwrap();
    only(motion, &["acceleration"], f, "motion.");
    p.acceleration = triple(get(motion, "acceleration", f), f, "acceleration");
    let run = get(&root, "run", f).as_table().unwrap();
    only(run, &["duration"], f, "run.");
    let duration = number(get(run, "duration", f), f, "run.duration");
    p.rate = rate.unwrap_or(0.0);
    Scheme {
        file,
        rate,
        schedule,
        parameters: p,
        duration,
    }
}

/// ΔV(T), ΔS(T) of a scheme by quadrature (f64), complete model.
fn errors(s: &Scheme) -> ([f64; 3], [f64; 3]) {
    let (model, angle) = (Model::Complete, AngleTreatment::Exact);
    match (&s.schedule, s.rate) {
        (Some(schedule), _) => {
            integrate_schedule(&s.parameters, schedule, model, angle, s.duration).unwrap()
        }
        (None, Some(_)) => integrate(&s.parameters, model, angle, s.duration).unwrap(),
        (None, None) => unreachable!("read() requires one"),
    }
}

/// `[a, b, c]` in scientific notation.
fn exp(x: &[f64; 3]) -> String {
    format!("[{:.4e}, {:.4e}, {:.4e}]", x[0], x[1], x[2])
}

#[test]
fn every_scheme_file_reads_and_runs_with_the_same_errors() {
    // Same errors and T in all six (those of tactical-grade.toml, Δφ = 0);
    // the quadrature and the simulation (20 Hz, every boundary on a sample)
    // agree to 1e-7 of the static error scale |ΔA|·T, ·T for ΔS: the
    // simulation's O(h²) error at h = 0.05 s, measured at most 6e-9.
    let reference = read("static").parameters;
    let scale = (0.0098 + 5e-3 * 9.82) * 3600.0;
    for name in SCHEMES {
        let s = read(name);
        assert_eq!(s.duration, 3600.0, "{}", s.file);
        let mut p = s.parameters.clone();
        p.rate = 0.0;
        assert_eq!(p, reference, "{}: not the common errors", s.file);
        let (dv, ds) = errors(&s);
        let norm = |x: [f64; 3]| x.iter().map(|e| e * e).sum::<f64>().sqrt();
        eprintln!(
            "{name:>15}: |ΔV(T)| = {:.4e} m/s, |ΔS(T)| = {:.4e} m",
            norm(dv),
            norm(ds)
        );
        if let Some(schedule) = &s.schedule {
            let model = Model::Complete;
            let (v, x) =
                simulated_schedule_end(&s.parameters, schedule, model, s.duration, 20.0).unwrap();
            let ev = (0..3).map(|i| (v[i] - dv[i]).abs()).fold(0.0, f64::max) / scale;
            let es = (0..3).map(|i| (x[i] - ds[i]).abs()).fold(0.0, f64::max) / (scale * 3600.0);
            eprintln!(
                "{name:>15}: simulation at 20 Hz vs quadrature: {ev:.1e} (ΔV), {es:.1e} (ΔS) of the static scale"
            );
            assert!(
                ev < 1e-7 && es < 1e-7,
                "{}: ΔV {v:?} {dv:?}, ΔS {x:?} {ds:?}",
                s.file
            );
        }
    }
}

#[test]
fn each_rotating_scheme_cancels_the_biases_it_should_over_a_cycle() {
    // A bias of 0.01 m/s² alone on one axis, one cycle, paper's model:
    // |ΔV(T_c)| below 1e-13 m/s (f64 roundings of terms ~0.01·T_c) when
    // cancelled, against a static error of 0.01·T_c ≥ 0.2 m/s. Single-axis
    // schemes (about y) cancel x and z; the dual-axis scheme all three. And
    // every cycle returns to C = I.
    for (name, cancelled) in [
        ("reversing", [true, false, true]),
        ("indexing-4", [true, false, true]),
        ("four-stage-180", [true, false, true]),
        ("dual-axis-16", [true, true, true]),
    ] {
        let s = read(name);
        let schedule = s.schedule.unwrap();
        let o = ScheduleOrientation::<f64>::new(&schedule, 0.0, AngleTreatment::Exact).unwrap();
        assert_eq!(o.order(), Some(1), "{name}: the cycle must return to C = I");
        for axis in 0..3 {
            let mut p = Parameters::<f64>::zero(0.0);
            p.set_axis(Source::Bias, axis, 0.01);
            let (dv, ds) = integrate_schedule(
                &p,
                &schedule,
                Model::Paper,
                AngleTreatment::Exact,
                schedule.cycle(),
            )
            .unwrap();
            let largest = dv.iter().map(|x| x.abs()).fold(0.0, f64::max);
            eprintln!(
                "{name:>15}, bias on {}: ΔV(T_c) = {} m/s, ΔS(T_c) = {} m",
                ["x", "y", "z"][axis],
                exp(&dv),
                exp(&ds)
            );
            assert_eq!(
                largest < 1e-13,
                cancelled[axis],
                "{name} axis {axis}: {dv:?}"
            );
        }
    }
}

#[test]
fn the_static_scheme_is_the_static_error() {
    // C = I throughout: ΔV = (K·A_P + K0)·T and ΔS = (K·A_P + K0)·T²/2,
    // 1e-13 relative (a dwell is integrated exactly; f64 roundings).
    let s = read("static");
    let p = &s.parameters;
    let (dv, ds) = integrate_schedule(
        p,
        s.schedule.as_ref().unwrap(),
        Model::Paper,
        AngleTreatment::Exact,
        s.duration,
    )
    .unwrap();
    let (k, bias) = rotmod::numeric::proof::integrand::error_matrices(p);
    let rate = k * nalgebra::Vector3::from(p.acceleration) + bias;
    for i in 0..3 {
        let v = rate[i] * s.duration;
        assert!((dv[i] - v).abs() < 1e-13 * v.abs());
        let x = rate[i] * s.duration * s.duration / 2.0;
        assert!((ds[i] - x).abs() < 1e-13 * x.abs());
    }
}
