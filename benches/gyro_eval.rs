//! `rotmod::evaluate` with a `[gyroscopes]` table (issue 18's target: a
//! 90-minute run of the 16-position scheme under 20 ms, forms derived and
//! ψ's maximum searched, as `rotmod eval` runs it), in release:
//! `cargo bench --bench gyro_eval`. Prints per case the median of 21 runs
//! in wall time and in this thread's CPU time (on a shared machine the
//! wall time counts the other processes' turns, the CPU time much less
//! so), and the first
//! run's (what one `rotmod eval` pays: nothing is cached between calls),
//! then where the 16-position run's time goes.

use std::time::Instant;

use rotmod::model::gyro::Mount;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::{Options, Scenario, evaluate};

/// This thread's CPU time, s (`None` where the clock is unavailable).
fn cpu_time() -> Option<f64> {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to write.
    let status = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    #[allow(clippy::cast_precision_loss)] // seconds and nanoseconds, far below 2^53
    (status == 0).then_some(t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9)
}

/// Wall and CPU time of `f`, ms, median of `runs`, and the first run's.
struct Timing {
    wall: f64,
    cpu: Option<f64>,
    first_wall: f64,
}

fn time(runs: usize, f: &mut dyn FnMut()) -> Timing {
    let (mut walls, mut cpus) = (Vec::new(), Vec::new());
    for _ in 0..runs {
        let (start, cpu_start) = (Instant::now(), cpu_time());
        f();
        walls.push(start.elapsed().as_secs_f64() * 1e3);
        if let (Some(a), Some(b)) = (cpu_start, cpu_time()) {
            cpus.push((b - a) * 1e3);
        }
    }
    let first_wall = walls[0];
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    Timing {
        wall: median(&mut walls),
        cpu: (cpus.len() == runs).then(|| median(&mut cpus)),
        first_wall,
    }
}

impl std::fmt::Display for Timing {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "median wall {:.2} ms", self.wall)?;
        if let Some(cpu) = self.cpu {
            write!(f, ", cpu {cpu:.2} ms")?;
        }
        write!(f, " (first run: wall {:.2} ms)", self.first_wall)
    }
}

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
        let timing = time(21, &mut || {
            let e = evaluate(&s, &Options::default()).expect("evaluates");
            assert!(e.gyro.is_some_and(|g| g.attitude_maxima.is_ok()));
        });
        println!(
            "eval with gyros, {name}, mount {}, T = 5400 s: {timing}; target < 20 ms",
            mount.name()
        );
        if name == "dual-axis-16" && mount == Mount::Block {
            phases(&s);
        }
    }
    let mut plain = base.clone();
    plain.platform = shipped_scheme("dual-axis-16").expect("shipped").platform;
    plain.gyro_mount = None;
    for source in rotmod::model::sources::Source::GYROSCOPES {
        plain.errors.remove(&source);
    }
    plain.duration = 5400.0;
    let timing = time(21, &mut || {
        evaluate(&plain, &Options::default()).expect("evaluates");
    });
    println!("eval without gyros, dual-axis-16, T = 5400 s: {timing}");
}

/// Where one evaluation's time goes (dual-axis-16, block, 90 min): each
/// phase of `evaluate`'s gyro path run alone.
fn phases(s: &Scenario) {
    use rotmod::model::frames::{AngleTreatment, Model};
    use rotmod::model::schedule::derivation::derive_schedule;
    use rotmod::numeric::forms::gyro::GyroForms;
    use rotmod::numeric::forms::gyro_maxima::run_maxima_with_gyros;
    use rotmod::numeric::forms::schedule::PlatformForms;
    let median = |f: &mut dyn FnMut()| {
        let t = time(11, f);
        t.cpu.unwrap_or(t.wall)
    };
    let value = |v: &rotmod::algebra::symbol::Var| s.value(v);
    let mount = s.gyro_mount.expect("gyros");
    let rotmod::model::schedule::Platform::Schedule(schedule) = &s.platform else {
        return;
    };
    let derive = median(&mut || {
        derive_schedule(schedule, Model::Complete, AngleTreatment::Exact, 0.0).expect("derives");
    });
    let platform_forms = median(&mut || {
        PlatformForms::new(&s.platform, Model::Complete, AngleTreatment::Exact, 0.0)
            .expect("derives");
    });
    let gyro_forms = median(&mut || {
        GyroForms::new(&s.platform, mount).expect("derives");
    });
    let forms = PlatformForms::new(&s.platform, Model::Complete, AngleTreatment::Exact, 0.0)
        .expect("derives");
    let gyro = GyroForms::new(&s.platform, mount).expect("derives");
    let bind = median(&mut || {
        gyro.bind(&value).expect("binds");
    });
    let bound = gyro.bind(&value).expect("binds");
    let psi_max = median(&mut || {
        bound.attitude_maxima(s.duration).expect("searches");
    });
    let accel_max = median(&mut || {
        rotmod::numeric::forms::run_maximum::run_maxima(&forms, &value, s.duration)
            .expect("searches");
    });
    let both_max = median(&mut || {
        run_maxima_with_gyros(&forms, &value, s.duration, &bound).expect("searches");
    });
    println!(
        "  phases (ms, cpu median of 11): derive_schedule {derive:.2}, PlatformForms::new {platform_forms:.2}, \
         GyroForms::new {gyro_forms:.2}, GyroForms::bind {bind:.2}, max |psi| {psi_max:.2}, \
         max dV dS without gyros {accel_max:.2}, with gyros {both_max:.2}"
    );
}
