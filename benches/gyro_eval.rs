//! `rotmod::evaluate` with a `[gyroscopes]` table (issue 18's target: a
//! 90-minute run of the 16-position scheme under 20 ms, forms derived and
//! ψ's maximum searched, as `rotmod eval` runs it), in release:
//! `cargo bench --bench gyro_eval`. Prints the median of 11 runs per case.

use std::time::Instant;

use rotmod::model::gyro::Mount;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::{Options, Scenario, evaluate};

fn main() {
    let rins = include_str!("../scenarios/rins-tactical.toml");
    let base = Scenario::parse(rins, "scenarios/rins-tactical.toml").expect("shipped");
    for (name, mount) in [
        ("dual-axis-16", Mount::Block),
        ("dual-axis-16", Mount::Platform),
        ("continuous", Mount::Block),
        ("four-stage-180", Mount::Block),
    ] {
        let mut s = base.clone();
        s.platform = shipped_scheme(name).expect("shipped").platform;
        s.gyro_mount = Some(mount);
        s.duration = 5400.0;
        let mut times: Vec<f64> = (0..11)
            .map(|_| {
                let start = Instant::now();
                let e = evaluate(&s, &Options::default()).expect("evaluates");
                assert!(e.gyro.is_some_and(|g| g.attitude_maxima.is_ok()));
                start.elapsed().as_secs_f64()
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!(
            "eval with gyros, {name}, mount {}, T = 5400 s: median {:.2} ms (min {:.2}, max {:.2}; target < 20 ms)",
            mount.name(),
            times[5] * 1e3,
            times[0] * 1e3,
            times[10] * 1e3
        );
    }
    let mut plain = base.clone();
    plain.platform = shipped_scheme("dual-axis-16").expect("shipped").platform;
    plain.gyro_mount = None;
    for source in rotmod::model::sources::Source::GYROSCOPES {
        plain.errors.remove(&source);
    }
    plain.duration = 5400.0;
    let start = Instant::now();
    evaluate(&plain, &Options::default()).expect("evaluates");
    println!(
        "eval without gyros, dual-axis-16, T = 5400 s: {:.2} ms (one run)",
        start.elapsed().as_secs_f64() * 1e3
    );
}
