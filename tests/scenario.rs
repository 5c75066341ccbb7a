//! Scenario files: every kind of bad input gets a message naming file, key, value.

use rotmod::Scenario;
use rotmod::model::sources::Source;

const GOOD: &str = include_str!("../scenarios/paper-stim300.toml");

fn error(edit: (&str, &str)) -> String {
    assert!(
        GOOD.contains(edit.0),
        "test edit `{}` does not apply",
        edit.0
    );
    Scenario::parse(&GOOD.replacen(edit.0, edit.1, 1), "paper.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn the_shipped_scenario_parses() {
    let s = Scenario::parse(GOOD, "paper.toml").unwrap();
    assert_eq!(
        (
            s.rate(),
            s.duration,
            s.error(Source::Bias)[(0, 0)],
            s.error(Source::Bias)[(2, 2)]
        ),
        (Some(0.63), 5400.0, 0.023, 0.013)
    );
}

#[test]
fn bad_input_messages() {
    insta::assert_snapshot!(error(("rate = 0.63", "rat = 0.63")), @"paper.toml:3:1: unknown field `rat`, expected one of `rate`, `angle_error`, `stage` in [platform]: `rat = 0.63`");
    insta::assert_snapshot!(error(("duration = 5400.0", "")), @"paper.toml:11:1: missing key `run.duration`");
    insta::assert_snapshot!(error(("rate = 0.63", "rate = nan")), @"paper.toml: key `platform.rate` = NaN: must be a finite number");
    insta::assert_snapshot!(error(("0.013]", "inf]")), @"paper.toml: key `accelerometers.bias[z]` = inf: must be a finite number");
    insta::assert_snapshot!(error(("duration = 5400.0", "duration = -90.0")), @"paper.toml: key `run.duration` = -90: must be > 0 s");
    insta::assert_snapshot!(error(("rate = 0.63", "rate = -0.63")), @"paper.toml: key `platform.rate` = -0.63: must be >= 0 (reverse the axis to rotate the other way)");
    insta::assert_snapshot!(error(("rate = 0.63", "rate = \"fast\"")), @r#"paper.toml:3:8: invalid type: string "fast", expected f64 in [platform]: `rate = "fast"`"#);
    insta::assert_snapshot!(error(("[0.023, 0.0, 0.013]", "[0.023, 0.0]")), @"paper.toml:6:8: `accelerometers.bias` = [0.023, 0.0]: 2 values, expected exactly 3 numbers [x, y, z] in [accelerometers]: `bias = [0.023, 0.0]`");
    insta::assert_snapshot!(error(("[run]", "[runn]")), @"paper.toml:11:2: unknown field `runn`, expected one of `name`, `platform`, `accelerometers`, `motion`, `run`, `noise`, `navigation`, `gyro_noise`, `gyroscopes` in [runn]");
    insta::assert_snapshot!(error(("name = ", "name == ")), @r#"paper.toml:1:7: extra `=`, expected nothing: `name == "STIM300 on a turntable (the paper's experiment; mode 1 is the same with rate 0)"`"#);
}

#[test]
fn a_vector_is_exactly_three_numbers() {
    insta::assert_snapshot!(error(("[0.023, 0.0, 0.013]", "[0.023, 0.0, 0.013, 99.0]")), @"paper.toml:6:8: `accelerometers.bias` = [0.023, 0.0, 0.013, 99.0]: 4 values, expected exactly 3 numbers [x, y, z] in [accelerometers]: `bias = [0.023, 0.0, 0.013, 99.0]`");
    insta::assert_snapshot!(error(("[0.023, 0.0, 0.013]", "[0.023, 0.0, 0.013, \"junk\"]")), @r#"paper.toml:6:8: `accelerometers.bias` = [0.023, 0.0, 0.013, "junk"]: "junk" is not a number; expected exactly 3 numbers [x, y, z] in [accelerometers]: `bias = [0.023, 0.0, 0.013, "junk"]`"#);
    insta::assert_snapshot!(error(("[0.023, 0.0, 0.013]", "[\"junk\", 0.0, 0.013]")), @r#"paper.toml:6:8: `accelerometers.bias` = ["junk", 0.0, 0.013]: "junk" is not a number; expected exactly 3 numbers [x, y, z] in [accelerometers]: `bias = ["junk", 0.0, 0.013]`"#);
    insta::assert_snapshot!(error(("acceleration = [0.0, 9.81, 0.0]", "acceleration = 9.81")), @"paper.toml:10:16: invalid type: floating point `9.81`, expected an array of 3 numbers [x, y, z] for `motion.acceleration` in [motion]: `acceleration = 9.81`");
    insta::assert_snapshot!(error(("scale = [0.0, 0.0, 0.0]", "scale = []")), @"paper.toml:7:9: `accelerometers.scale` = []: 0 values, expected exactly 3 numbers [x, y, z] in [accelerometers]: `scale = []`");
    // Integers are numbers.
    let s = Scenario::parse(
        &GOOD.replace("[0.0, 9.81, 0.0]", "[0, 10, 0]"),
        "paper.toml",
    )
    .unwrap();
    assert_eq!(s.acceleration[1], 10.0);
}

#[test]
fn nonorthogonality_is_only_the_named_table() {
    let table = GOOD
        .lines()
        .find(|l| l.starts_with("nonorthogonality"))
        .expect("the shipped scenario has the table");
    let bare = "nonorthogonality = [1e-4, 0.0, 0.0, 0.0, 0.0, 0.0]";
    insta::assert_snapshot!(error((table, bare)), @"paper.toml:8:20: invalid type: sequence, expected a table of named angles { xy = .., xz = .., yx = .., yz = .., zx = .., zy = .. } in [accelerometers]: `nonorthogonality = [1e-4, 0.0, 0.0, 0.0, 0.0, 0.0]`");
    let missing = "nonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0 }";
    insta::assert_snapshot!(error((table, missing)), @"paper.toml:8:20: missing field `zy` in [accelerometers]: `nonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0 }`");
}

#[test]
fn unknown_keys_are_named_in_every_table() {
    insta::assert_snapshot!(error(("name = ", "title = 'x'\nname = ")), @"paper.toml:1:1: unknown field `title`, expected one of `name`, `platform`, `accelerometers`, `motion`, `run`, `noise`, `navigation`, `gyro_noise`, `gyroscopes`: `title = 'x'`");
    insta::assert_snapshot!(error(("bias = ", "biass = [0.0, 0.0, 0.0]\nbias = ")), @"paper.toml:6:1: unknown field `biass`, expected one of `bias`, `scale`, `nonorthogonality` in [accelerometers]: `biass = [0.0, 0.0, 0.0]`");
    insta::assert_snapshot!(error(("xy = 0.0", "xx = 0.0, xy = 0.0")), @"paper.toml:8:22: unknown field `xx`, expected one of `xy`, `xz`, `yx`, `yz`, `zx`, `zy` in [accelerometers]: `nonorthogonality = { xx = 0.0, xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }`");
    insta::assert_snapshot!(error(("duration = 5400.0", "duration = 5400.0\nlength = 1.0")), @"paper.toml:13:1: unknown field `length`, expected `duration` in [run]: `length = 1.0`");
}

#[test]
fn a_file_over_the_limit_is_refused_unread() {
    let dir = std::env::temp_dir().join(format!("rotmod-scenario-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("padded.toml");
    // A valid scenario, padded with comments past 1 MiB.
    let padding = "#".repeat(rotmod::model::scenario::MAX_FILE_SIZE as usize);
    std::fs::write(&path, format!("{GOOD}\n{padding}\n")).unwrap();
    let err = Scenario::load(&path).unwrap_err().to_string();
    assert!(err.ends_with("padded.toml: larger than 1048576 bytes, not a scenario file (a scenario is a few hundred bytes)"), "{err}");
    let err = Scenario::load(std::path::Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("/dev/zero: larger than"), "{err}");
    // At the limit it is read.
    let fill = rotmod::model::scenario::MAX_FILE_SIZE as usize - GOOD.len() - 2;
    std::fs::write(&path, format!("{GOOD}\n{}\n", "#".repeat(fill))).unwrap();
    assert!(Scenario::load(&path).is_ok());
}

#[test]
fn table2_mode1_is_the_model_at_rate_0_and_says_what_the_paper_leaves_out() {
    use rotmod::Variant;
    use rotmod::algebra::symbol::Var;
    use rotmod::derive;
    use rotmod::model::frames::{AngleTreatment, Model, Periods};
    use rotmod::numeric::forms::evaluate::ClosedForms;
    use rotmod::paper::table2::table2;
    let mode2 =
        Scenario::parse(include_str!("../scenarios/tactical-grade.toml"), "tactical").unwrap();
    let mode1 = mode2.with_rate(0.0);
    let rows = table2(&mode1, &mode2);
    let forms = ClosedForms::new(&derive(Variant::new(
        Model::Complete,
        AngleTreatment::Exact,
        Periods::Any,
    )));
    let (dv, _) = forms.eval(&|v: &Var| mode1.value(v)).unwrap();
    let m1 = &rows[0].modes[0];
    assert_eq!(rows[0].quantity, "V_x");
    // What `rotmod eval` gives at rate 0, to rounding: 1e-12 relative is
    // far above the last-bit differences of the same evaluation.
    assert!(
        ((m1.at_end - dv[0]) / dv[0]).abs() < 1e-12,
        "{} vs {}",
        m1.at_end,
        dv[0]
    );
    // The paper's (7) has no dphi: it is the old 38.8872, and the table says so.
    assert!((m1.recomputed - 38.8872).abs() < 5e-5, "{}", m1.recomputed);
    assert!((m1.at_end - m1.recomputed).abs() > 0.1);
    assert_eq!(m1.formula, "(7) dV[x], without dphi");
    assert_eq!(rows[0].modes[1].formula, "(25) row x, without dphi, alpha");
    // On the paper's experiment (dphi = 0, no alpha) nothing is left out.
    let paper = Scenario::paper_experiment();
    let rows = table2(&paper.with_rate(0.0), &paper);
    assert_eq!(rows[0].modes[0].formula, "(7) dV[x]");
}

const STAGE: &str = "[[platform.stage]]\naxis = \"y\"\nangle = 180.0\nduration = 30.0\ndwell_before = 30.0\ndwell_after = 30.0\n";

/// The paper's scenario with its `rate` line replaced by `platform`.
fn schedule_error(platform: &str) -> String {
    let text = GOOD.replacen("rate = 0.63", "", 1).replacen(
        "[accelerometers]",
        &format!("{platform}[accelerometers]"),
        1,
    );
    Scenario::parse(&text, "s.toml").unwrap_err().to_string()
}

/// A scenario holds one platform: continuous rotation has a rate and no
/// schedule, a schedule has stages and no rate (the type has no field in
/// which to write "rate 0" beside a schedule).
#[test]
fn a_scenario_is_a_rate_or_a_schedule_never_both() {
    let continuous = Scenario::parse(GOOD, "paper.toml").unwrap();
    assert_eq!(continuous.platform, rotmod::Platform::Continuous(0.63));
    assert_eq!(
        (continuous.rate(), continuous.schedule()),
        (Some(0.63), None)
    );
    assert_eq!(
        continuous.periods(),
        Some(0.63 * 5400.0 / std::f64::consts::TAU)
    );
    let staged = GOOD.replacen("rate = 0.63", "", 1).replacen(
        "[accelerometers]",
        &format!("{STAGE}[accelerometers]"),
        1,
    );
    let staged = Scenario::parse(&staged, "s.toml").unwrap();
    assert!(matches!(staged.platform, rotmod::Platform::Schedule(_)));
    assert_eq!((staged.rate(), staged.periods()), (None, None));
    assert_eq!(staged.schedule().map(|s| s.stages().len()), Some(1));
    // with_rate makes any platform continuous (mode 1 of a schedule is the
    // static platform, not the schedule at rate 0).
    assert_eq!(
        staged.with_rate(0.0).platform,
        rotmod::Platform::Continuous(0.0)
    );
}

#[test]
fn bad_schedules_name_the_key() {
    // Both a rate and stages.
    let both = GOOD.replacen("[accelerometers]", &format!("{STAGE}[accelerometers]"), 1);
    let err = Scenario::parse(&both, "s.toml").unwrap_err().to_string();
    insta::assert_snapshot!(err, @"s.toml: key `platform.rate` = 0.63: give either `rate` (continuous rotation about y) or `[[platform.stage]]` tables, not both");
    insta::assert_snapshot!(schedule_error(""), @"s.toml: platform: give `rate` (continuous rotation about y) or one or more `[[platform.stage]]` tables");
    insta::assert_snapshot!(schedule_error(&STAGE.replace("\"y\"", "\"w\"")), @r#"s.toml:6:8: platform.stage[0].axis = "w": must be "x", "y" or "z" in platform.stage[0]: `axis = "w"`"#);
    insta::assert_snapshot!(schedule_error(&STAGE.replace("duration = 30.0", "duration = -1.0")), @"s.toml:8:12: platform.stage[0].duration = -1: must be a finite number of seconds >= 0 in platform.stage[0]: `duration = -1.0`");
    insta::assert_snapshot!(schedule_error(&STAGE.replace("dwell_after = 30.0", "dwell_after = nan")), @"s.toml:10:15: platform.stage[0].dwell_after = NaN: must be a finite number of seconds >= 0 in platform.stage[0]: `dwell_after = nan`");
    insta::assert_snapshot!(schedule_error(&STAGE.replace("duration = 30.0", "duration = 0.0")), @"s.toml:7:9: platform.stage[0]: angle = 180 with duration = 0: a turn needs time (give a duration > 0, or angle = 0 for a pure dwell) in platform.stage[0]: `angle = 180.0`");
    // Too many stages for the exact derivation (before its limit, 1000
    // stages took 2.3 GB): refused by the derivation, not by the schedule,
    // which `simulate` takes with any number of stages.
    let many = GOOD.replacen("rate = 0.63", "", 1).replacen(
        "[accelerometers]",
        &format!(
            "{}[accelerometers]",
            STAGE.repeat(rotmod::model::schedule::MAX_STAGES + 1)
        ),
        1,
    );
    let scenario = Scenario::parse(&many, "s.toml").expect("a schedule of any length");
    let schedule = scenario.schedule().expect("stages");
    let refused = rotmod::model::schedule::derivation::derive_schedule(
        schedule,
        rotmod::model::frames::Model::Complete,
        rotmod::model::frames::AngleTreatment::Exact,
        0.0,
    )
    .unwrap_err()
    .to_string();
    insta::assert_snapshot!(refused, @"platform.stage: 129 stages, more than the 128 the exact derivation takes (it keeps every segment's forms, about 2 MB a stage); simulate takes it");
    let missing = schedule_error(&STAGE.replace("dwell_before = 30.0\n", ""));
    assert!(
        missing.contains("missing key `platform.stage[0].dwell_before`"),
        "{missing}"
    );
    // An angle error with a turn about x.
    let tilted = GOOD
        .replacen("rate = 0.63", "", 1)
        .replacen("angle_error = 0.0", "angle_error = 0.001", 1)
        .replacen(
            "[accelerometers]",
            &format!("{}[accelerometers]", STAGE.replace("\"y\"", "\"x\"")),
            1,
        );
    let err = Scenario::parse(&tilted, "s.toml").unwrap_err().to_string();
    assert!(
        err.starts_with(
            "s.toml: key `platform.angle_error` = 0.001: must be 0 when a stage turns about x or z"
        ),
        "{err}"
    );
}

#[test]
fn every_shipped_scheme_parses_as_a_schedule_or_a_rate() {
    let schemes = rotmod::model::schedule::schemes::shipped_schemes();
    assert_eq!(schemes.len(), 6);
    for s in &schemes {
        match (&s.name[..], &s.platform) {
            ("continuous", rotmod::Platform::Continuous(w)) => assert_eq!(*w, 0.63),
            (_, rotmod::Platform::Schedule(_)) => {}
            (name, p) => panic!("{name}: {p:?}"),
        }
    }
}

/// The paper's scenario with a `[noise]` table of the given body.
fn with_noise(body: &str) -> Result<rotmod::Scenario, String> {
    let text = format!(
        "{}[noise]\n{body}",
        rotmod::model::scenario::PAPER_EXPERIMENT
    );
    Scenario::parse(&text, "n.toml").map_err(|e| e.to_string())
}

#[test]
fn noise_values_are_scalars_or_three_numbers_per_axis() {
    let noise = with_noise(
        "velocity_random_walk = [0.07, 0.06, 0.05]\nbias_instability = 4.9e-4\ncorrelation_time = [600, 600, 3600]\nbias_random_walk = 1e-6\nseed = 3\n",
    )
    .unwrap()
    .noise
    .unwrap();
    assert_eq!(
        noise.velocity_random_walk,
        nalgebra::Vector3::new(0.07, 0.06, 0.05)
    );
    assert_eq!(noise.bias_instability, nalgebra::Vector3::repeat(4.9e-4));
    assert_eq!(noise.correlation_time.z, 3600.0);
    assert_eq!(noise.bias_random_walk, nalgebra::Vector3::repeat(1e-6));
    assert_eq!(noise.seed, 3);
    // N = VRW/60 m/s/√s, density N².
    assert_eq!(noise.white_density().x, (0.07f64 / 60.0).powi(2));
}

#[test]
fn bad_noise_values_name_the_key_and_axis() {
    let all = |vrw: &str, bi: &str, tau: &str, rw: &str| {
        format!(
            "velocity_random_walk = {vrw}\nbias_instability = {bi}\ncorrelation_time = {tau}\nbias_random_walk = {rw}\nseed = 1\n"
        )
    };
    let cases = [
        (
            all("[0.07, 0.07]", "0", "0", "0"),
            "n.toml: key `noise.velocity_random_walk` = [0.07, 0.07]: expected a number or exactly 3 numbers [x, y, z]",
        ),
        (
            all("0", "0", "0", "[0, -1e-6, 0]"),
            "n.toml: key `noise.bias_random_walk[y]` = -0.000001: must be >= 0",
        ),
        (
            all("0", "[0, 0, 1e-4]", "[600, 600, 0]", "0"),
            "n.toml: key `noise.correlation_time[z]` = 0: must be > 0 when noise.bias_instability is set",
        ),
        // −1 hears the same bound as 0 (it was told ">= 0", then 0 "> 0").
        (
            all("0", "1e-4", "-1", "0"),
            "n.toml: key `noise.correlation_time` = -1: must be > 0 when noise.bias_instability is set",
        ),
        // Without a bias instability τ is unused, and 0 is allowed: >= 0 is
        // then the true bound.
        (
            all("0", "[1e-4, 1e-4, 0]", "[600, 600, -1]", "0"),
            "n.toml: key `noise.correlation_time[z]` = -1: must be >= 0 (it is unused while noise.bias_instability is 0)",
        ),
        (
            all("0", "0", "0", "[\"a\", 0, 0]"),
            "n.toml: key `noise.bias_random_walk` = [\"a\", 0, 0]: expected a number or exactly 3 numbers [x, y, z]",
        ),
    ];
    for (body, want) in cases {
        let err = with_noise(&body).unwrap_err();
        assert!(err.starts_with(want), "{err}\nwanted {want}");
    }
    // The new key is required, like the others.
    let err = with_noise(
        "velocity_random_walk = 0\nbias_instability = 0\ncorrelation_time = 0\nseed = 1\n",
    )
    .unwrap_err();
    assert!(
        err.contains("missing key `noise.bias_random_walk`"),
        "{err}"
    );
}

#[test]
fn a_name_with_a_control_character_is_refused() {
    // Before: printed raw into every header, escape sequences and all.
    let text = rotmod::model::scenario::PAPER_EXPERIMENT.replacen(
        "name = \"",
        "name = \"\\u001b[31mred ",
        1,
    );
    assert_ne!(text, rotmod::model::scenario::PAPER_EXPERIMENT);
    let err = Scenario::parse(&text, "c.toml").unwrap_err().to_string();
    assert!(
        err.starts_with("c.toml: key `name` = \"\\u{1b}[31mred ")
            && err
                .ends_with("holds the control character U+001B: a name is printed in every output"),
        "{err}"
    );
}

#[test]
fn a_noise_value_of_the_wrong_type_or_a_subnormal_tau_is_named() {
    // Before: "data did not match any variant of untagged enum PerAxis",
    // and a τ of 5e-324 was blamed on noise.bias_instability by an overflow.
    let err = with_noise(
        "velocity_random_walk = \"0.06\"\nbias_instability = 0\ncorrelation_time = 0\nbias_random_walk = 0\nseed = 1\n",
    )
    .unwrap_err();
    assert!(
        err.contains("expected a number or exactly 3 numbers [x, y, z]"),
        "{err}"
    );
    assert!(!err.contains("PerAxis"), "{err}");
    let err = with_noise(
        "velocity_random_walk = 0\nbias_instability = 4.9e-4\ncorrelation_time = 5e-324\nbias_random_walk = 0\nseed = 1\n",
    )
    .unwrap_err();
    assert!(
        err.starts_with("n.toml: key `noise.correlation_time` = 5e-324: ")
            && err.ends_with("too small: 1/τ is not a finite number"),
        "{err}"
    );
}

/// The `[accelerometers]` table written from the declaration: every
/// family of the table with its own values, and those values by symbol.
fn declared_table() -> (String, Vec<(rotmod::algebra::symbol::Var, f64)>) {
    use rotmod::algebra::symbol::Index;
    use rotmod::model::sources::FAMILIES;
    use rotmod::model::sources::Layout;
    let mut text = "[accelerometers]\n".to_string();
    let mut values = Vec::new();
    for family in FAMILIES.iter().filter(|f| f.table == "accelerometers") {
        let mut items = Vec::new();
        for v in family.symbols() {
            // Distinct, and written with `{:?}`, which reads back exactly.
            let x = (values.len() + 1) as f64 * 1.25e-3;
            let index = v.symbol().expect("an error symbol").index;
            items.push(match (family.layout, index) {
                (Layout::OffDiagonal, Index::Pair(i, j)) => {
                    format!("{}{} = {x:?}", i.letter(), j.letter())
                }
                _ => format!("{x:?}"),
            });
            values.push((v, x));
        }
        let value = match family.layout {
            Layout::OffDiagonal => format!("{{ {} }}", items.join(", ")),
            Layout::Added | Layout::Diagonal => format!("[{}]", items.join(", ")),
        };
        text += &format!("{} = {value}\n", family.key);
    }
    (text, values)
}

/// The shipped scenario with its `[accelerometers]` table replaced.
fn with_accelerometers(table: &str) -> String {
    let start = GOOD.find("[accelerometers]").expect("the table");
    let end = GOOD.find("[motion]").expect("the next table");
    format!("{}{table}{}", &GOOD[..start], &GOOD[end..])
}

#[test]
fn every_declared_key_round_trips_through_a_scenario_file() {
    let (table, values) = declared_table();
    let s = Scenario::parse(&with_accelerometers(&table), "declared.toml").unwrap();
    assert_eq!(values.len(), 12, "{table}");
    for (v, x) in values {
        assert_eq!(s.value(&v), Some(x), "{v} in\n{table}");
    }
}

#[test]
fn every_declared_key_is_required() {
    let (table, _) = declared_table();
    for line in table.lines().skip(1) {
        let key = line.split(" = ").next().unwrap();
        let without = table.replace(&format!("{line}\n"), "");
        let err = Scenario::parse(&with_accelerometers(&without), "declared.toml").unwrap_err();
        assert_eq!(
            err.to_string(),
            format!("declared.toml:5:1: missing key `accelerometers.{key}`")
        );
    }
}

/// `rotmod::evaluate` on a scenario built in code holds it to the file's
/// rules: a rate of −1 gave dV_x = 0.15081, T = 0 and T = −5 gave values,
/// and a non-orthogonality diagonal was used as given, all with Ok.
#[test]
fn evaluate_refuses_a_scenario_built_in_code_that_a_file_could_not_hold() {
    use rotmod::model::sources::Source;
    use rotmod::{EvaluationError, Options, Platform, evaluate};
    let base = Scenario::paper_experiment();
    assert!(evaluate(&base, &Options::default()).is_ok());
    let key_of = |s: &Scenario| match evaluate(s, &Options::default()) {
        Err(EvaluationError::Invalid(e)) => e.key,
        other => panic!("not refused: {other:?}"),
    };
    let mut s = base.clone();
    s.platform = Platform::Continuous(-1.0);
    assert_eq!(key_of(&s), "platform.rate");
    for duration in [0.0, -5.0, f64::NAN] {
        let mut s = base.clone();
        s.duration = duration;
        assert_eq!(key_of(&s), "run.duration", "{duration}");
    }
    let mut s = base.clone();
    s.errors.entry(Source::NonOrthogonality).or_default()[(0, 0)] = 1e-3;
    assert_eq!(key_of(&s), "accelerometers.nonorthogonality.xx");
    let mut s = base.clone();
    s.errors.entry(Source::Bias).or_default()[(0, 0)] = f64::NAN;
    assert_eq!(key_of(&s), "accelerometers.bias[x]");
    let mut s = base;
    s.acceleration[1] = f64::INFINITY;
    assert_eq!(key_of(&s), "motion.acceleration[y]");
}

/// A number past f64 (`rate = 1e999`) is refused where it is written: the
/// line and the column of the value, in each kind of table (a hostile try
/// reported column 1).
#[test]
fn an_overflowing_number_is_pointed_at_where_it_is_written() {
    let at = |edit: (&str, &str)| {
        let message = error(edit);
        let place = message.split(": ").next().unwrap().to_string();
        assert!(
            message.contains("floating-point number overflowed"),
            "{message}"
        );
        place
    };
    // The column is 1-based: after `rate = ` (7 characters) the value is at 8.
    assert_eq!(at(("rate = 0.63", "rate = 1e999")), "paper.toml:3:8");
    assert_eq!(at(("rate = 0.63", "rate = -1E+999")), "paper.toml:3:8");
    assert_eq!(
        at(("duration = 5400.0", "duration = 1e999")),
        "paper.toml:12:12"
    );
    assert_eq!(at(("[0.023,", "[1e999,")), "paper.toml:6:9");
    assert_eq!(at(("xy = 0.0", "xy = 1e999")), "paper.toml:8:27");
    // A value on a line of its own inside a multi-line array.
    assert_eq!(at(("[0.023,", "[\n  1e999,")), "paper.toml:7:3");
}

/// One set of rules for a file and a scenario built in code: the file's
/// name rules and its full angle-error message were the reader's alone, so
/// `rotmod::evaluate` took a name holding an escape sequence, and a blank
/// one, with Ok.
#[test]
fn a_scenario_built_in_code_meets_the_files_name_and_angle_rules() {
    use rotmod::{EvaluationError, Options, evaluate};
    let refusal = |s: &Scenario| match evaluate(s, &Options::default()) {
        Err(EvaluationError::Invalid(e)) => e.to_string(),
        other => panic!("not refused: {other:?}"),
    };
    let mut s = Scenario::paper_experiment();
    s.name = "a\u{1b}[2J".to_string();
    assert_eq!(
        refusal(&s),
        r#"key `name` = "a\u{1b}[2J": holds the control character U+001B: a name is printed in every output"#
    );
    s.name = "  ".to_string();
    assert_eq!(
        refusal(&s),
        r#"key `name` = "  ": must not be empty: a name titles every output"#
    );
    // A schedule that turns about x with an angle error: the same message
    // as the file's (less its file name).
    let text = GOOD.replacen("rate = 0.63", "", 1).replacen(
        "angle_error = 0.0",
        &format!("angle_error = 1e-3\n{}", STAGE.replace("\"y\"", "\"x\"")),
        1,
    );
    let from_file = Scenario::parse(&text, "s.toml").unwrap_err().to_string();
    let mut s = Scenario::parse(
        &text.replace("angle_error = 1e-3", "angle_error = 0.0"),
        "s.toml",
    )
    .unwrap();
    s.angle_error = 1e-3;
    assert_eq!(from_file, format!("s.toml: {}", refusal(&s)));
}

/// A file with several bad values is refused for one, in the order of the
/// rules (`Scenario::validate`): the first non-finite number, then the
/// rate, the name, the duration; mending each in turn shows the next.
#[test]
fn a_file_with_several_errors_names_them_in_the_order_of_the_rules() {
    let mut text = GOOD
        .replacen("[0.023,", "[nan,", 1)
        .replacen("rate = 0.63", "rate = -1.0", 1)
        .replacen("duration = 5400.0", "duration = 0.0", 1);
    text = text.replacen(&text[..text.find('\n').unwrap()], "name = \"\"", 1);
    let mut seen = Vec::new();
    let mends = [
        ("[nan,", "[0.023,"),
        ("rate = -1.0", "rate = 0.63"),
        ("name = \"\"", "name = \"x\""),
        ("duration = 0.0", "duration = 5400.0"),
    ];
    for (bad, good) in mends {
        seen.push(Scenario::parse(&text, "p.toml").unwrap_err().to_string());
        text = text.replacen(bad, good, 1);
    }
    assert!(Scenario::parse(&text, "p.toml").is_ok());
    assert_eq!(
        seen,
        [
            "p.toml: key `accelerometers.bias[x]` = NaN: must be a finite number",
            "p.toml: key `platform.rate` = -1: must be >= 0 (reverse the axis to rotate the other way)",
            "p.toml: key `name` = \"\": must not be empty: a name titles every output",
            "p.toml: key `run.duration` = 0: must be > 0 s",
        ]
    );
}

/// Of several unknown keys, the first in the file is named (it was the
/// first in alphabetical order, a line below: hostile try of issue 17).
#[test]
fn the_first_unknown_key_in_the_file_is_named() {
    let err = error((
        "duration = 5400.0",
        "duration = 5400.0\nzeta = 1.0\nalpha = 2.0",
    ));
    assert!(err.contains("unknown field `zeta`"), "{err}");
}
