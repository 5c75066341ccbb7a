//! Benchmarks with printed figures (release: `cargo bench --bench numeric`).
//! Targets: numerical verification of every entry at 1e4 periods in
//! double-double under 2 s; a 90-minute simulated run at the default
//! sample rate under 1 s; the schedule quadrature of a 90-minute run of the
//! 16-position dual-axis scheme (issue 11's `eval` target: under 20 ms);
//! the closed-form noise covariance of the paper's run and of a 90-minute
//! run of the 16-position scheme (issue 12: under 1 ms each); the
//! Monte-Carlo's speed-up on 2 threads against 1 (issue 12: ≥ 1.8× on a
//! 2-core machine); the closed-form σ and covariance against a Monte-Carlo
//! that reaches 1 % on σ (issue 12: the ratio printed).
//! `cargo bench --bench numeric -- monte-carlo` runs the speed-up alone,
//! `-- closed-form` the noise covariances' timing and the ratio alone,
//! `-- noise` the noise covariances' timing alone, `-- eval` the `rotmod eval` line alone,
//! `-- reproduce` the paper's `reproduce` twice (issue 20: ≤ 8 s wall on 2
//! cores with the PDF, the same bytes from both runs), its time by step.

use std::time::Instant;

fn main() {
    if std::env::args().any(|a| a == "reproduce") {
        reproduce_twice();
        return;
    }
    if std::env::args().any(|a| a == "monte-carlo") {
        monte_carlo_speedup();
        return;
    }
    if std::env::args().any(|a| a == "closed-form") {
        noise_covariances();
        closed_form_against_monte_carlo();
        return;
    }
    if std::env::args().any(|a| a == "noise") {
        noise_covariances();
        return;
    }
    if std::env::args().any(|a| a == "eval") {
        eval_as_the_cli();
        return;
    }
    let start = Instant::now();
    let all = rotmod::numeric::proof::crosscheck::compare(
        &rotmod::numeric::proof::crosscheck::cases(),
        1e4,
    )
    .unwrap();
    let worst = rotmod::numeric::proof::crosscheck::worst(&all).expect("entries");
    println!(
        "verify --numeric, 1e4 periods: {} entries in {:.3} s (derivations included), worst relative discrepancy {:.2e}",
        all.len(),
        start.elapsed().as_secs_f64(),
        worst.discrepancy
    );
    let scenario = rotmod::Scenario::paper_experiment();
    let start = Instant::now();
    let series = rotmod::numeric::simulate::simulate(
        &scenario,
        rotmod::model::frames::Model::Complete,
        rotmod::numeric::simulate::SAMPLE_RATE,
        rotmod::numeric::simulate::SeriesRequest {
            points: 200,
            run: 0,
        },
    )
    .expect("the paper's run at the default rate simulates");
    println!(
        "simulate, 90 min at {} Hz ({} samples): {:.3} s",
        rotmod::numeric::simulate::SAMPLE_RATE,
        (scenario.duration * rotmod::numeric::simulate::SAMPLE_RATE) as u64 + 1,
        start.elapsed().as_secs_f64()
    );
    assert_eq!(series.time.last(), Some(&scenario.duration));
    schedule_quadrature();
    closed_forms_of_schedules();
    monte_carlo_speedup();
    noise_covariances();
    closed_form_against_monte_carlo();
}

/// Issue 11's speed targets for the exact closed forms: `derive` of one
/// cycle of any shipped scheme under 100 ms, `eval` of a 90-minute run of
/// the 16-position scheme under 20 ms, `schemes` for all six under 1 s.
fn closed_forms_of_schedules() {
    use rotmod::Platform;
    use rotmod::algebra::symbol::Var;
    use rotmod::model::frames::{AngleTreatment, Model};
    use rotmod::numeric::forms::schedule::ScheduleForms;
    let scenario = rotmod::Scenario::parse(
        include_str!("../scenarios/schemes/dual-axis-16.toml"),
        "dual-axis-16.toml",
    )
    .expect("a shipped scheme");
    for scheme in rotmod::model::schedule::schemes::shipped_schemes() {
        let Platform::Schedule(s) = &scheme.platform else {
            continue;
        };
        let start = Instant::now();
        let d = rotmod::model::schedule::derivation::derive_schedule(
            s,
            Model::Complete,
            AngleTreatment::Exact,
            0.0,
        )
        .expect("an exact schedule");
        println!(
            "derive one cycle, {} ({} segments): {:.1} ms",
            scheme.name,
            d.segments.len(),
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    let Some(schedule) = scenario.schedule() else {
        panic!("a schedule")
    };
    let start = Instant::now();
    let d = rotmod::model::schedule::derivation::derive_schedule(
        schedule,
        Model::Complete,
        AngleTreatment::Exact,
        0.0,
    )
    .expect("an exact schedule");
    let forms = ScheduleForms::new(&d);
    let value = |v: &Var| scenario.value(v);
    let bound = forms.bind(&value).expect("every value");
    let (dv, _) = bound.eval(5400.0).expect("every value");
    println!(
        "eval, dual-axis-16, 90 min (derive, prepare, evaluate at T): {:.1} ms, dV_x(T) = {:.6e} m/s",
        start.elapsed().as_secs_f64() * 1e3,
        dv[0]
    );
    eval_as_the_cli();
    let start = Instant::now();
    let n = 1000;
    for k in 0..n {
        let _ = bound.eval(5400.0 - k as f64 * 0.37);
    }
    println!(
        "eval, dual-axis-16, one more T: {:.2} µs (mean of {n})",
        start.elapsed().as_secs_f64() * 1e6 / n as f64
    );
    let start = Instant::now();
    for scheme in rotmod::model::schedule::schemes::shipped_schemes() {
        let errors = rotmod::output::reports::schemes::cycle_errors(&scheme.platform)
            .expect("an exact scheme");
        let _ = rotmod::output::reports::schemes::residual_table(&scheme, &errors);
        let _ = rotmod::output::reports::schemes::figures(&scenario, &scheme, Model::Complete)
            .expect("figures");
    }
    println!(
        "schemes, all six (residuals and the comparison at T, maxima included): {:.3} s",
        start.elapsed().as_secs_f64()
    );
}

/// Exactly what `rotmod eval --scenario` runs (src/cli/eval.rs) for
/// `scenarios/schemes/dual-axis-16.toml` with `run.duration = 5400.0` (issue
/// 11's target: under 20 ms), in-process, the file read included: load,
/// derive and prepare, bind the values, the errors at T, the six maxima
/// over [0, T] in one pass. The best of `RUNS` (the machine is shared).
fn eval_as_the_cli() {
    let ninety = |text: &str| text.replace("duration = 3600.0 ", "duration = 5400.0 ");
    eval_case(
        "dual-axis-16",
        &ninety(include_str!("../scenarios/schemes/dual-axis-16.toml")),
    );
    // Stage angles that are not quarter turns: exact atoms cos(k*pi/M).
    let eight = include_str!("../scenarios/examples/indexing-8.toml");
    eval_case("indexing-8 (45 deg, M = 4)", &ninety(eight));
    eval_case(
        "three-position-120 (M = 6)",
        &ninety(include_str!(
            "../scenarios/examples/three-position-120.toml"
        )),
    );
    eval_case(
        "5 deg steps (M = 36, 72 cycles to I)",
        &ninety(&eight.replace("angle = 45.0", "angle = 5.0")),
    );
}

/// One `rotmod eval` of a 90-minute run, timed as the CLI runs it.
fn eval_case(label: &str, text: &str) {
    use rotmod::algebra::symbol::Var;
    use rotmod::model::frames::{AngleTreatment, Model};
    use rotmod::numeric::forms::schedule::PlatformForms;
    const RUNS: usize = 20;
    let path = std::env::temp_dir().join(format!("rotmod-bench-eval-{}.toml", std::process::id()));
    std::fs::write(&path, text).expect("a temporary file");
    let mut best = f64::INFINITY;
    let mut largest = 0.0f64;
    for _ in 0..RUNS {
        let start = Instant::now();
        let scenario = rotmod::Scenario::load(&path).expect("a valid scenario");
        assert_eq!(scenario.duration, 5400.0, "the 90-minute run");
        let forms = PlatformForms::new(
            &scenario.platform,
            Model::Complete,
            AngleTreatment::Exact,
            scenario.angle_error,
        )
        .expect("an exact schedule");
        let PlatformForms::Schedule(schedule) = &forms else {
            panic!("a schedule")
        };
        let value = |v: &Var| scenario.value(v);
        let bound = schedule.bind(&value).expect("every value");
        let all = |t: f64| {
            let (v, s) = bound.eval(t).expect("t >= 0");
            [v[0], v[1], v[2], s[0], s[1], s[2]]
        };
        let _at_end = all(scenario.duration);
        let maxima = rotmod::numeric::forms::maximum::maximum_abs_each(
            &all,
            &|c, t| all(t)[c],
            0.0,
            scenario.duration,
            forms.scan_rate(),
        );
        best = best.min(start.elapsed().as_secs_f64());
        largest = maxima[3..].iter().map(|m| m.value).fold(0.0, f64::max);
    }
    let _ = std::fs::remove_file(&path);
    println!(
        "eval, {label}, 90 min, exactly as `rotmod eval` (load, derive, prepare, bind, at T, the six maxima in one pass): {:.1} ms (best of {RUNS}), max |dS| = {largest:.4e} m",
        best * 1e3
    );
}

/// The stages of `scenarios/schemes/dual-axis-16.toml`, read with the `toml`
/// crate (the scenario parser does not read stages yet).
fn dual_axis_16() -> rotmod::model::schedule::Schedule {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/schemes/dual-axis-16.toml"
    );
    let root: toml::Table = std::fs::read_to_string(path)
        .expect("the shipped scheme")
        .parse()
        .expect("valid TOML");
    let stages = root["platform"]["stage"].as_array().expect("stages");
    let number = |s: &toml::Value, k: &str| s[k].as_float().expect("a number");
    let stages = stages
        .iter()
        .map(|s| rotmod::model::schedule::Stage {
            axis: match s["axis"].as_str() {
                Some("x") => rotmod::algebra::symbol::Axis::X,
                Some("y") => rotmod::algebra::symbol::Axis::Y,
                _ => rotmod::algebra::symbol::Axis::Z,
            },
            angle: number(s, "angle"),
            duration: number(s, "duration"),
            dwell_before: number(s, "dwell_before"),
            dwell_after: number(s, "dwell_after"),
        })
        .collect();
    rotmod::model::schedule::Schedule::new(stages).expect("a valid schedule")
}

fn schedule_quadrature() {
    use rotmod::model::frames::{AngleTreatment, Model};
    use rotmod::model::sources::Source;
    use rotmod::numeric::proof::parameters::Parameters;
    use rotmod::numeric::proof::schedule_quadrature::integrate_schedule;
    use rotmod::numeric::real::dd::DoubleDouble;
    use rotmod::numeric::real::scalar::Number;
    fn errors<R: Number>() -> Parameters<R> {
        let r = R::from_f64;
        let mut p = Parameters::<R>::zero(0.0);
        p.set_axes(Source::Bias, [r(9.8e-3), r(4.9e-3), r(-7.4e-3)]);
        p.set_axes(Source::ScaleFactor, [r(3.0e-4), r(-2.0e-4), r(1.5e-4)]);
        p.set_matrix(
            Source::NonOrthogonality,
            [
                [r(0.0), r(1.0e-4), r(-2.0e-4)],
                [r(1.5e-4), r(0.0), r(0.5e-4)],
                [r(-1.0e-4), r(2.0e-4), r(0.0)],
            ],
        );
        p.acceleration = [r(0.05), r(9.81), r(-0.03)];
        p
    }
    fn time<R: Number>(label: &str, schedule: &rotmod::model::schedule::Schedule) {
        let p = errors::<R>();
        let runs = 20;
        let start = Instant::now();
        let mut last = None;
        for _ in 0..runs {
            last = Some(
                integrate_schedule(
                    &p,
                    schedule,
                    Model::Complete,
                    AngleTreatment::Exact,
                    R::from_f64(5400.0),
                )
                .expect("a valid run"),
            );
        }
        let (dv, _) = last.expect("runs");
        println!(
            "integrate_schedule, dual-axis-16, 90 min ({label}): {:.3} ms per run, ΔV(T)x = {:.6e} m/s",
            start.elapsed().as_secs_f64() * 1e3 / runs as f64,
            dv[0].to_f64()
        );
    }
    let schedule = dual_axis_16();
    time::<f64>("f64", &schedule);
    time::<DoubleDouble>("double-double", &schedule);
}

/// The Monte-Carlo on rayon pools of 1 and 2 threads: the paper's run (90
/// min at 1000 Hz, 5.4e6 samples) with STIM300-class noise, 4 runs per
/// timing, 1 and 2 threads alternated, the best of `ROUNDS` each (the
/// machine is shared: the best is the least disturbed); the results are
/// checked equal to the bit.
fn monte_carlo_speedup() {
    const ROUNDS: usize = 5;
    let text = rotmod::model::scenario::PAPER_EXPERIMENT.to_string()
        + "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 4.9e-4\n\
           correlation_time = 600.0\nbias_random_walk = 0.0\nseed = 1\n";
    let scenario = rotmod::Scenario::parse(&text, "paper + noise").expect("a valid scenario");
    let runs = 4;
    let pools: Vec<rayon::ThreadPool> = [1, 2]
        .map(|n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .expect("a thread pool")
        })
        .into();
    let mut best = [f64::INFINITY; 2];
    let mut cpu = [f64::INFINITY; 2];
    let mut results = [None, None];
    for _ in 0..ROUNDS {
        for (k, pool) in pools.iter().enumerate() {
            let (start, cpu_start) = (Instant::now(), cpu_seconds());
            let mc = pool.install(|| {
                rotmod::numeric::simulate::ensemble::monte_carlo(
                    &scenario,
                    rotmod::model::frames::Model::Complete,
                    rotmod::numeric::simulate::SAMPLE_RATE,
                    runs,
                )
            });
            best[k] = best[k].min(start.elapsed().as_secs_f64());
            cpu[k] = cpu[k].min(cpu_seconds() - cpu_start);
            results[k] = Some(mc.expect("the run simulates"));
        }
    }
    assert_eq!(results[0], results[1], "1 and 2 threads differ");
    let [one, two] = best;
    println!(
        "monte-carlo, 90 min at {} Hz with noise: {:.3} s per run on 1 thread; {runs} runs in {:.3} s on 1 thread, {:.3} s on 2: speed-up {:.2}x (best of {ROUNDS}, alternated, {} cores)",
        rotmod::numeric::simulate::SAMPLE_RATE,
        one / runs as f64,
        one,
        two,
        one / two,
        std::thread::available_parallelism().map_or(0, |n| n.get())
    );
    // On a machine whose cores others also use, the wall time says little;
    // the CPU time says whether the threads get in each other's way.
    println!(
        "monte-carlo, CPU time of the {runs} runs: {:.3} s on 1 thread, {:.3} s on 2 (ratio {:.2}; 1.00 is no contention between the threads)",
        cpu[0],
        cpu[1],
        cpu[1] / cpu[0]
    );
}

/// The process's user + system CPU time, s, from /proc/self/stat (Linux;
/// NaN elsewhere), in clock ticks of 1/100 s.
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // The fields after the command name, which ends with the last ')':
    // state is field 3, utime 14 and stime 15.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let fields: Vec<f64> = rest
        .split_whitespace()
        .skip(11)
        .take(2)
        .filter_map(|x| x.parse().ok())
        .collect();
    fields.iter().sum::<f64>() / 100.0
}

/// Issue 12's target: the closed-form noise covariance under 1 ms, for the
/// paper's continuous rotation over T = 5400 s and for a 90-minute run of
/// the 16-position dual-axis scheme, with every process on.
fn noise_covariances() {
    use nalgebra::Vector3;
    let noise = rotmod::model::noise::Noise {
        velocity_random_walk: Vector3::repeat(0.07),
        bias_instability: Vector3::repeat(4.9e-4),
        correlation_time: Vector3::repeat(600.0),
        bias_random_walk: Vector3::repeat(1.0e-6),
        seed: 1,
    };
    let paper = rotmod::Scenario::paper_experiment();
    for (label, platform) in [
        ("paper, continuous", paper.platform.clone()),
        ("dual-axis-16", rotmod::Platform::Schedule(dual_axis_16())),
    ] {
        let runs = 200;
        let start = Instant::now();
        let mut last = None;
        for _ in 0..runs {
            last = Some(
                rotmod::numeric::noise::covariance::noise_covariance(&platform, &noise, 5400.0)
                    .expect("a covariance"),
            );
        }
        let (dv, ds) = last.expect("runs").sigma();
        println!(
            "noise_covariance, {label}, 90 min: {:.3} ms per call, sigma dV_x = {:.4e} m/s, dS_x = {:.4e} m",
            start.elapsed().as_secs_f64() * 1e3 / runs as f64,
            dv.x,
            ds.x
        );
    }
}

/// The closed-form σ and covariance (`noise_covariance`, the paper's
/// continuous rotation with STIM300-class noise, T = 90 min) against the
/// Monte-Carlo that would give σ to 1 %: the relative standard error of a
/// sample σ over N runs is 1/√(2(N − 1)), so N = 5001. That many runs of
/// 5.4e6 samples are not run: a few are timed on rayon's pool (all cores)
/// and the time scaled by runs, which the runs' independence makes linear
/// (whole batches of runs share the threads).
fn closed_form_against_monte_carlo() {
    let text = rotmod::model::scenario::PAPER_EXPERIMENT.to_string()
        + "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 4.9e-4\n\
           correlation_time = 600.0\nbias_random_walk = 0.0\nseed = 1\n";
    let scenario = rotmod::Scenario::parse(&text, "paper + noise").expect("a valid scenario");
    let noise = scenario.noise.clone().expect("noise");
    let calls = 200;
    let start = Instant::now();
    let mut covariance = None;
    for _ in 0..calls {
        covariance = Some(
            rotmod::numeric::noise::covariance::noise_covariance(
                &scenario.platform,
                &noise,
                scenario.duration,
            )
            .expect("a covariance"),
        );
    }
    let closed = start.elapsed().as_secs_f64() / calls as f64;
    let (dv, _) = covariance.expect("calls").sigma();
    let runs_for_one_percent = 5001u64;
    let timed = 4;
    let start = Instant::now();
    let mc = rotmod::numeric::simulate::ensemble::monte_carlo(
        &scenario,
        rotmod::model::frames::Model::Complete,
        rotmod::numeric::simulate::SAMPLE_RATE,
        timed,
    )
    .expect("the runs simulate");
    let per_run = start.elapsed().as_secs_f64() / timed as f64;
    let monte_carlo = per_run * runs_for_one_percent as f64;
    println!(
        "closed form vs Monte-Carlo, paper + noise, 90 min: noise_covariance {:.3} ms (sigma dV_x = {:.4e} m/s; {timed} runs' sd {:.4e}); a Monte-Carlo to 1 % on sigma ({runs_for_one_percent} runs at {} Hz) {:.0} s, SCALED from {timed} runs timed on {} threads ({:.3} s of wall time per run): ratio {:.2e}",
        closed * 1e3,
        dv.x,
        mc.velocity.sd.map_or(f64::NAN, |sd| sd[0]),
        rotmod::numeric::simulate::SAMPLE_RATE,
        monte_carlo,
        rayon::current_num_threads(),
        per_run,
        monte_carlo / closed
    );
}

/// This process's CPU time (user + system) so far, s, and that of the
/// children it waited for (pdflatex), from /proc (Linux; 0 elsewhere).
fn cpu_with_children_seconds() -> (f64, f64) {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command's `(name)`; utime is the 14th field.
    let fields: Vec<f64> = stat
        .rsplit_once(')')
        .map(|(_, rest)| {
            rest.split_whitespace()
                .filter_map(|f| f.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    // Clock ticks: 100 a second on Linux.
    let tick = |i: usize| fields.get(i).copied().unwrap_or(0.0) / 100.0;
    // Fields 14-17 (utime, stime, cutime, cstime) are 10-13 of the numbers
    // after the name (the state, a letter, is not one).
    (tick(10) + tick(11), tick(12) + tick(13))
}

/// The paper's `reproduce`, twice, into fresh folders: wall and CPU time,
/// the time to each step (from its progress lines), the load average, and
/// whether both runs wrote the same bytes.
fn reproduce_twice() {
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("reproduce: load average before: {}", load.trim());
    let mut outputs = Vec::new();
    for run in 1..=2 {
        let out = std::env::temp_dir().join(format!(
            "rotmod-bench-reproduce-{}-{run}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&out);
        let start = Instant::now();
        let cpu = cpu_with_children_seconds();
        let mut steps: Vec<(f64, String)> = Vec::new();
        let summary = rotmod::output::reports::reproduce::reproduce(
            &rotmod::Scenario::paper_experiment(),
            &out,
            &mut |line| {
                steps.push((start.elapsed().as_secs_f64(), line.to_string()));
            },
        )
        .expect("the paper reproduces");
        let wall = start.elapsed().as_secs_f64();
        let end = cpu_with_children_seconds();
        assert!(
            summary.pdf.is_some(),
            "the benchmark needs pdflatex on PATH"
        );
        println!(
            "reproduce run {run}: {wall:.1} s wall; CPU {:.1} s in rotmod, {:.1} s in pdflatex",
            end.0 - cpu.0,
            end.1 - cpu.1
        );
        // The steps: the time since the last one, at the file that ends it.
        let mut last = 0.0;
        for (at, line) in &steps {
            let name = line.rsplit('/').next().unwrap_or(line);
            if [
                "table2-noise.tex",
                "verdicts.tex",
                "fig3.svg",
                "schemes.tex",
                "report.tex",
                "report.pdf",
            ]
            .contains(&name)
            {
                println!("  {:>6.2} s to {name}", at - last);
                last = *at;
            }
        }
        outputs.push(out);
    }
    let names = |dir: &std::path::Path| {
        let mut n: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        n.sort();
        n
    };
    let (a, b) = (&outputs[0], &outputs[1]);
    let same = names(a) == names(b)
        && names(a)
            .iter()
            .all(|n| std::fs::read(a.join(n)).unwrap() == std::fs::read(b.join(n)).unwrap());
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "reproduce: the two runs wrote {} bytes; load average after: {}",
        if same { "the same" } else { "DIFFERENT" },
        load.trim()
    );
    for out in outputs {
        let _ = std::fs::remove_dir_all(out);
    }
    assert!(same, "two runs of reproduce wrote different bytes");
}
