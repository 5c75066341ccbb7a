//! The `[gyroscopes]` table of a scenario file (issue 18): read as the
//! accelerometers' table, with a `mount`; every bad value named by file,
//! line, column, key (with its index) and value.

use rotmod::Scenario;
use rotmod::model::gyro::Mount;
use rotmod::model::sources::Source;

const PAPER: &str = include_str!("../scenarios/paper-stim300.toml");

const TABLE: &str = "[gyroscopes]
mount = \"block\"
bias = [4.8e-6, -2.4e-6, 1.0e-6]
scale = [1.0e-4, 2.0e-4, -1.0e-4]
nonorthogonality = { xy = 1.0e-5, xz = 2.0e-5, yx = 3.0e-5, yz = 4.0e-5, zx = 5.0e-5, zy = 6.0e-5 }
";

/// The paper's scenario with `table` appended (its lines 13 on).
fn with(table: &str) -> String {
    format!("{PAPER}{table}")
}

fn error(text: &str) -> String {
    Scenario::parse(text, "g.toml").unwrap_err().to_string()
}

fn edited(from: &str, to: &str) -> String {
    assert!(TABLE.contains(from), "test edit `{from}` does not apply");
    error(&with(&TABLE.replacen(from, to, 1)))
}

#[test]
fn a_gyro_table_is_read_as_the_accelerometers_table() {
    let s = Scenario::parse(&with(TABLE), "g.toml").unwrap();
    assert_eq!(s.gyro_mount, Some(Mount::Block));
    let bias = s.error(Source::GyroBias);
    assert_eq!(
        (bias[(0, 0)], bias[(1, 1)], bias[(2, 2)]),
        (4.8e-6, -2.4e-6, 1.0e-6)
    );
    assert_eq!(s.error(Source::GyroScale)[(1, 1)], 2.0e-4);
    // Row = output axis, as the accelerometers': gamma_xz at (x, z).
    let n = s.error(Source::GyroNonOrthogonality);
    assert_eq!((n[(0, 2)], n[(2, 0)], n[(1, 2)]), (2.0e-5, 5.0e-5, 4.0e-5));
    assert_eq!((n[(0, 0)], n[(1, 1)], n[(2, 2)]), (0.0, 0.0, 0.0));
    // The accelerometers are untouched.
    assert_eq!(s.error(Source::Bias)[(0, 0)], 0.023);
    let platform = Scenario::parse(&with(&TABLE.replace("block", "platform")), "g.toml").unwrap();
    assert_eq!(platform.gyro_mount, Some(Mount::Platform));
    // Without the table: no mount and no gyro family at all.
    let none = Scenario::parse(PAPER, "g.toml").unwrap();
    assert_eq!(none.gyro_mount, None);
    assert!(
        Source::GYROSCOPES
            .iter()
            .all(|s| !none.errors.contains_key(s))
    );
}

#[test]
fn bad_gyro_values_name_file_line_column_key_and_value() {
    insta::assert_snapshot!(edited("\"block\"", "\"gimbal\""), @r#"g.toml:14:9: `gyroscopes.mount` = "gimbal": unknown mount, expected "block" or "platform" (the gyros turning with the block, or fixed in the instrument frame) in [gyroscopes]: `mount = "gimbal"`"#);
    insta::assert_snapshot!(edited("mount = \"block\"\n", ""), @"g.toml:13:1: missing key `gyroscopes.mount`");
    insta::assert_snapshot!(edited("[4.8e-6, -2.4e-6, 1.0e-6]", "[4.8e-6, -2.4e-6]"), @"g.toml:15:8: `gyroscopes.bias` = [0.0000048, -0.0000024]: 2 values, expected exactly 3 numbers [x, y, z] in [gyroscopes]: `bias = [4.8e-6, -2.4e-6]`");
    insta::assert_snapshot!(edited("[1.0e-4, 2.0e-4, -1.0e-4]", "[1.0e-4, 2.0e-4, -1.0e-4, 0.0]"), @"g.toml:16:9: `gyroscopes.scale` = [0.0001, 0.0002, -0.0001, 0.0]: 4 values, expected exactly 3 numbers [x, y, z] in [gyroscopes]: `scale = [1.0e-4, 2.0e-4, -1.0e-4, 0.0]`");
    insta::assert_snapshot!(edited("-2.4e-6", "nan"), @"g.toml:15:8: `gyroscopes.bias[y]` = NaN: must be a finite number in [gyroscopes]: `bias = [4.8e-6, nan, 1.0e-6]`");
    insta::assert_snapshot!(edited("-1.0e-4]", "-inf]"), @"g.toml:16:9: `gyroscopes.scale[z]` = -inf: must be a finite number in [gyroscopes]: `scale = [1.0e-4, 2.0e-4, -inf]`");
    insta::assert_snapshot!(edited("yz = 4.0e-5", "yz = inf"), @"g.toml:17:20: `gyroscopes.nonorthogonality.yz` = inf: must be a finite number in [gyroscopes]: `nonorthogonality = { xy = 1.0e-5, xz = 2.0e-5, yx = 3.0e-5, yz = inf, zx = 5.0e-5, zy = 6.0e-5 }`");
    insta::assert_snapshot!(edited("xy = 1.0e-5", "xx = 1.0e-5"), @"g.toml:17:22: unknown field `xx`, expected one of `xy`, `xz`, `yx`, `yz`, `zx`, `zy` in [gyroscopes]: `nonorthogonality = { xx = 1.0e-5, xz = 2.0e-5, yx = 3.0e-5, yz = 4.0e-5, zx = 5.0e-5, zy = 6.0e-5 }`");
}

#[test]
fn a_gyro_key_outside_the_table_is_unknown() {
    let in_accelerometers = PAPER.replace(
        "[accelerometers]\n",
        "[accelerometers]\nmount = \"block\"\n",
    );
    insta::assert_snapshot!(error(&in_accelerometers), @r#"g.toml:6:1: unknown field `mount`, expected one of `bias`, `scale`, `nonorthogonality` in [accelerometers]: `mount = "block"`"#);
    let in_platform = PAPER.replace("[platform]\n", "[platform]\nmount = \"block\"\n");
    insta::assert_snapshot!(error(&in_platform), @r#"g.toml:3:1: unknown field `mount`, expected one of `rate`, `angle_error`, `stage` in [platform]: `mount = "block"`"#);
    let dotted = PAPER.replace("[motion]", "gyroscopes.bias = [0, 0, 0]\n[motion]");
    insta::assert_snapshot!(error(&dotted), @"g.toml:9:1: unknown field `gyroscopes`, expected one of `bias`, `scale`, `nonorthogonality` in [accelerometers]: `gyroscopes.bias = [0, 0, 0]`");
}

#[test]
fn the_block_mount_has_no_angle_sensor() {
    let text = with(TABLE).replace("angle_error = 0.0 ", "angle_error = 1e-3");
    insta::assert_snapshot!(error(&text), @r#"g.toml:4:15: key `platform.angle_error` = 0.001: must be 0 with [gyroscopes] mount = "block": a strapdown block has no angle sensor, its attitude comes from the gyros in [platform]: `angle_error = 1e-3`"#);
    // The platform mount keeps its angle sensor.
    let platform = text.replace("\"block\"", "\"platform\"");
    assert_eq!(
        Scenario::parse(&platform, "g.toml").unwrap().angle_error,
        1e-3
    );
}

/// `Scenario::validate` holds a scenario built in code to the same rules.
#[test]
fn validate_holds_a_scenario_built_in_code_to_the_gyro_rules() {
    let good = Scenario::parse(&with(TABLE), "g.toml").unwrap();
    assert_eq!(good.validate(), Ok(()));
    let key = |s: &Scenario| s.validate().map_err(|e| e.to_string()).unwrap_err();
    let mut s = good.clone();
    s.angle_error = 1e-3;
    insta::assert_snapshot!(key(&s), @r#"key `platform.angle_error` = 0.001: must be 0 with [gyroscopes] mount = "block": a strapdown block has no angle sensor, its attitude comes from the gyros"#);
    let mut s = good.clone();
    s.errors.entry(Source::GyroScale).or_default()[(2, 2)] = f64::NAN;
    insta::assert_snapshot!(key(&s), @"key `gyroscopes.scale[z]` = NaN: must be a finite number");
    let mut s = good.clone();
    s.errors.entry(Source::GyroNonOrthogonality).or_default()[(1, 1)] = 1e-5;
    insta::assert_snapshot!(key(&s), @"key `gyroscopes.nonorthogonality.yy` = 0.00001: must be 0: the family declares no symbol there (a non-orthogonality has a zero diagonal, a bias or scale factor one entry per axis)");
    // Gyro errors without a mount: no file could say what they see.
    let mut s = good;
    s.gyro_mount = None;
    insta::assert_snapshot!(key(&s), @"key `gyroscopes.bias[x]` = 0.0000048: must be 0 without a gyro mount (gyro_mount = None, a file without [gyroscopes]): the mount decides what the gyros see");
}

#[test]
fn the_command_line_exits_2_on_a_bad_gyro_table() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("g.toml");
    std::fs::write(&path, with(&TABLE.replace("\"block\"", "\"gimbal\""))).unwrap();
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    assert!(
        err.contains("g.toml:14:9: `gyroscopes.mount` = \"gimbal\": unknown mount"),
        "{err}"
    );
}

/// The one command that leaves the gyros out, `derive --scenario`, refuses
/// a `[gyroscopes]` table rather than answer without it (`simulate`,
/// `schemes` and `reproduce` take it: tests/simulate,
/// tests/schemes_gyro_comparison.rs, tests/reproduce/gyro.rs).
#[test]
fn derive_of_a_scenario_refuses_the_gyro_table() {
    let file = "scenarios/rins-tactical.toml";
    let (code, out, err) = crate::cli::rotmod(&["derive", "--scenario", file]);
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    assert!(
        err.contains(&format!(
            "{file}: [gyroscopes] mount = \"block\": `rotmod derive"
        )),
        "{err}"
    );
}
