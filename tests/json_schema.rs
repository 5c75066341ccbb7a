//! Every JSON output of `rotmod` against its schema, docs/json.md: each
//! section's table of keys and types is what the command produces, over
//! runs chosen to produce each optional key (a schedule, noise, a run past
//! the scan's limit, a warning, a Monte-Carlo); and every object lists its
//! keys sorted, as the doc says (the outputs are typed structs, whose
//! fields serialise in declaration order: this holds the declarations to
//! the order `json!` gave).

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};

use serde::de::{DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::Value;

use crate::cli::rotmod;

/// Key path → the set of JSON types seen there.
type Shape = BTreeMap<String, BTreeSet<&'static str>>;

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "boolean",
        Value::Number(_) => "number",
        Value::String(_) => "string",
        Value::Array(_) => "array",
        Value::Object(_) => "object",
    }
}

/// Adds the keys of `v` under `path` to `shape`; an object at a path in
/// `maps` is a map, its values under `path.*`.
fn walk(v: &Value, path: &str, maps: &BTreeSet<String>, shape: &mut Shape) {
    let mut add = |t| {
        shape.entry(path.to_string()).or_default().insert(t);
    };
    let join = |key: &str| {
        if path == "." {
            key.to_string()
        } else {
            format!("{path}.{key}")
        }
    };
    match v {
        Value::Object(map) if maps.contains(path) => {
            add("map");
            for x in map.values() {
                walk(x, &join("*"), maps, shape);
            }
        }
        Value::Object(map) => {
            add("object");
            for (key, x) in map {
                walk(x, &join(key), maps, shape);
            }
        }
        Value::Array(items) => {
            add("array");
            let inner = if path == "." {
                "[]".to_string()
            } else {
                format!("{path}[]")
            };
            for x in items {
                walk(x, &inner, maps, shape);
            }
        }
        other => add(type_name(other)),
    }
}

/// The table of section `## name` of docs/json.md.
fn documented(doc: &str, name: &str) -> Shape {
    let section = doc
        .split(&format!("\n## {name}\n"))
        .nth(1)
        .unwrap_or_else(|| panic!("docs/json.md has no section `## {name}`"));
    let section = section.split("\n## ").next().unwrap();
    let mut shape = Shape::new();
    for row in section.lines().filter(|l| l.starts_with("| `")) {
        let mut cells = row.split('|').map(str::trim).skip(1);
        let key = cells.next().unwrap().trim_matches('`');
        let types = cells.next().unwrap();
        let types: BTreeSet<&'static str> = types
            .split(" or ")
            .map(|t| match t {
                "null" => "null",
                "boolean" => "boolean",
                "number" => "number",
                "string" => "string",
                "array" => "array",
                "object" => "object",
                "map" => "map",
                other => panic!("docs/json.md `## {name}`: `{key}` has the unknown type `{other}`"),
            })
            .collect();
        assert!(
            shape.insert(key.to_string(), types).is_none(),
            "docs/json.md `## {name}`: `{key}` twice"
        );
    }
    shape
}

/// Walks a JSON text in its own order (a `Value` would sort it) and notes
/// each object key that does not come after the one before it.
struct KeyOrder<'a> {
    path: String,
    /// Whether the keys of this object are exempt (`simulate`'s header,
    /// written in the order it streams).
    exempt: bool,
    unsorted: &'a RefCell<Vec<String>>,
}

impl<'a> KeyOrder<'a> {
    fn inner(&self, path: String) -> KeyOrder<'a> {
        KeyOrder {
            path,
            exempt: false,
            unsorted: self.unsorted,
        }
    }
}

impl<'de> DeserializeSeed<'de> for KeyOrder<'_> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for KeyOrder<'_> {
    type Value = ();
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("JSON")
    }
    fn visit_bool<E>(self, _: bool) -> Result<(), E> {
        Ok(())
    }
    fn visit_i64<E>(self, _: i64) -> Result<(), E> {
        Ok(())
    }
    fn visit_u64<E>(self, _: u64) -> Result<(), E> {
        Ok(())
    }
    fn visit_f64<E>(self, _: f64) -> Result<(), E> {
        Ok(())
    }
    fn visit_str<E>(self, _: &str) -> Result<(), E> {
        Ok(())
    }
    fn visit_unit<E>(self) -> Result<(), E> {
        Ok(())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        while seq
            .next_element_seed(self.inner(format!("{}[]", self.path)))?
            .is_some()
        {}
        Ok(())
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let mut last: Option<String> = None;
        while let Some(key) = map.next_key::<String>()? {
            if let Some(last) = last.as_ref().filter(|l| **l >= key && !self.exempt) {
                let at = if self.path.is_empty() {
                    "."
                } else {
                    &self.path
                };
                (self.unsorted.borrow_mut()).push(format!("{at}: `{key}` after `{last}`"));
            }
            map.next_value_seed(self.inner(format!("{}.{key}", self.path)))?;
            last = Some(key);
        }
        Ok(())
    }
}

/// The objects of `text` whose keys are not sorted, one line per key out
/// of order; the top object's keys are exempt when `exempt_top`.
fn unsorted_keys(text: &str, exempt_top: bool) -> Vec<String> {
    let unsorted = RefCell::new(Vec::new());
    let order = KeyOrder {
        path: String::new(),
        exempt: exempt_top,
        unsorted: &unsorted,
    };
    order
        .deserialize(&mut serde_json::Deserializer::from_str(text))
        .expect("JSON");
    unsorted.into_inner()
}

/// The shape of the outputs of `runs`, with the maps the doc declares;
/// each object whose keys are not sorted is added to `unsorted`.
fn produced(runs: &[Vec<String>], maps: &BTreeSet<String>, unsorted: &mut Vec<String>) -> Shape {
    let mut shape = Shape::new();
    for args in runs {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = rotmod(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        let value: Value =
            serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON: {e}"));
        walk(&value, ".", maps, &mut shape);
        let header_streams = args[0] == "simulate";
        unsorted.extend(
            unsorted_keys(&out, header_streams)
                .into_iter()
                .map(|u| format!("{args:?}: keys not sorted at {u}")),
        );
    }
    shape
}

/// What differs between the doc's table and the outputs, one line each.
fn differences(doc: &Shape, out: &Shape) -> Vec<String> {
    let mut bad = Vec::new();
    for (key, types) in out {
        match doc.get(key) {
            None => bad.push(format!(
                "`{key}` ({types:?}) is produced but not documented"
            )),
            Some(d) if d != types => bad.push(format!(
                "`{key}` is documented as {d:?} but produced as {types:?}"
            )),
            Some(_) => {}
        }
    }
    for key in doc.keys().filter(|k| !out.contains_key(*k)) {
        bad.push(format!("`{key}` is documented but not produced"));
    }
    bad
}

fn maps_of(doc: &Shape) -> BTreeSet<String> {
    (doc.iter())
        .filter(|(_, t)| t.contains("map"))
        .map(|(k, _)| k.clone())
        .collect()
}

fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

/// A run of the tactical-grade scenario past the old grid scan's 1e4
/// periods (its maxima are now found for any T).
fn long_run() -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = include_str!("../scenarios/tactical-grade.toml");
    assert!(text.contains("duration = 3600.0"));
    let path = dir.join("long.toml");
    std::fs::write(&path, text.replace("duration = 3600.0", "duration = 1.0e6")).unwrap();
    path.to_string_lossy().into_owned()
}

/// rins-tactical.toml with a horizontal gyro bias alone: ψ_x periodic
/// under the rotation about y, so its maximum's `repeats_every` is a number.
fn periodic_psi() -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = include_str!("../scenarios/rins-tactical.toml");
    let start = text.find("[gyroscopes]").unwrap();
    let end = text.find("[motion]").unwrap();
    let gyros = "[gyroscopes]\nmount = \"block\"\nbias = [4.8e-6, 0, 0]\nscale = [0, 0, 0]\nnonorthogonality = { xy = 0, xz = 0, yx = 0, yz = 0, zx = 0, zy = 0 }\n";
    let path = dir.join("periodic-psi.toml");
    std::fs::write(&path, format!("{}{gyros}{}", &text[..start], &text[end..])).unwrap();
    path.to_string_lossy().into_owned()
}

/// The reversing scheme with the gyros of rins-tactical.toml on `mount`:
/// a schedule for `derive --gyro --scenario`.
fn gyro_schedule(mount: &str) -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rins = include_str!("../scenarios/rins-tactical.toml");
    let gyros = &rins[rins.find("[gyroscopes]").unwrap()..rins.find("[motion]").unwrap()];
    let gyros = gyros.replace("mount = \"block\"", &format!("mount = \"{mount}\""));
    let text = include_str!("../scenarios/schemes/reversing.toml")
        .replace("[motion]", &format!("{gyros}[motion]"));
    let path = dir.join(format!("reversing-gyros-{mount}.toml"));
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// A schedule whose exact forms are refused (a quarter turn about x, then
/// 45° steps about y: no return to I): its values at T by the quadrature
/// (`values_at_end`), its maxima not computed (`max_abs` null).
fn refused_forms() -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-json-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = include_str!("../scenarios/examples/indexing-8.toml").replacen(
        "[[platform.stage]]",
        "[[platform.stage]]\naxis = \"x\"\nangle = 90.0\nduration = 10.0\ndwell_before = 0.0\ndwell_after = 0.0\n[[platform.stage]]",
        1,
    );
    let path = dir.join("refused.toml");
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Every shipped scenario (`scenarios/`, its sub-folders included), as
/// (path, whether it is a schedule): a section run on every one of a kind
/// sees each optional key a shipped file produces. (`derive --scenario`
/// was run on one schedule, which has no super-cycle, and on no continuous
/// scenario: 14 `super_cycle` keys and the continuous output went
/// undocumented.)
fn shipped_scenarios() -> Vec<(String, bool)> {
    let mut found = Vec::new();
    let mut folders = vec![std::path::PathBuf::from("scenarios")];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "toml") {
                let text = std::fs::read_to_string(&path).unwrap();
                let schedule = text.contains("[[platform.stage]]");
                found.push((path.to_string_lossy().into_owned(), schedule));
            }
        }
    }
    found.sort();
    assert!(found.len() >= 11, "the shipped scenarios: {found:?}");
    found
}

/// Each section of docs/json.md and the runs that produce all its keys.
fn sections() -> Vec<(&'static str, Vec<Vec<String>>)> {
    let json = ["--format", "json"];
    let with = |first: &[&str]| {
        let mut a = args(first);
        a.extend(args(&json));
        a
    };
    let long = long_run();
    let refused = refused_forms();
    let derive_scenario = |schedule: bool| -> Vec<Vec<String>> {
        (shipped_scenarios().into_iter())
            .filter(|(_, s)| *s == schedule)
            // derive --scenario refuses a [gyroscopes] table (exit 2, tested
            // in gyro_scenario.rs): the gyros' forms are derive --gyro's.
            .filter(|(path, _)| {
                !std::fs::read_to_string(path)
                    .unwrap()
                    .contains("[gyroscopes]")
            })
            .map(|(path, _)| with(&["derive", "--scenario", &path]))
            .collect()
    };
    let periodic = periodic_psi();
    vec![
        (
            "eval",
            vec![
                with(&["eval", "--scenario", "scenarios/paper-stim300.toml"]),
                with(&["eval", "--scenario", "scenarios/slow-rotation.toml"]),
                with(&[
                    "eval",
                    "--scenario",
                    "scenarios/schemes/four-stage-180.toml",
                ]),
                with(&["eval", "--scenario", "scenarios/tactical-grade.toml"]),
                with(&["eval", "--scenario", "scenarios/rins-tactical.toml"]),
                with(&["eval", "--scenario", &periodic]),
                with(&["eval", "--scenario", &long]),
                with(&["eval", "--scenario", &refused]),
            ],
        ),
        (
            "eval with [navigation]",
            vec![
                with(&[
                    "eval",
                    "--scenario",
                    &crate::navigation_eval::navigating(
                        crate::navigation_eval::NOISY,
                        "schema-noisy.toml",
                    ),
                ]),
                with(&[
                    "eval",
                    "--scenario",
                    &crate::navigation_eval::navigating(
                        "[navigation]\nschuler = false\n",
                        "schema-quiet.toml",
                    ),
                    // The maxima refused for their scan: `max_abs` null.
                    "--max-scan-samples",
                    "10",
                ]),
                with(&[
                    "eval",
                    "--scenario",
                    &crate::navigation_eval::navigating(
                        "[noise]\nvelocity_random_walk = 0.06\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 1\n[navigation]\n",
                        "schema-no-gyro-noise.toml",
                    ),
                ]),
            ],
        ),
        ("derive", vec![with(&["derive"])]),
        ("derive --scenario", derive_scenario(true)),
        (
            "derive --scenario, continuous rotation",
            derive_scenario(false),
        ),
        ("derive --noise", vec![with(&["derive", "--noise"])]),
        (
            "derive --gyro",
            vec![
                with(&["derive", "--gyro"]),
                with(&["derive", "--gyro", "--periods", "whole"]),
                with(&[
                    "derive",
                    "--gyro",
                    "--scenario",
                    "scenarios/rins-tactical.toml",
                ]),
            ],
        ),
        (
            "derive --navigation",
            vec![
                with(&["derive", "--navigation"]),
                with(&[
                    "derive",
                    "--navigation",
                    "--scenario",
                    "scenarios/rins-tactical.toml",
                ]),
            ],
        ),
        (
            "derive --gyro --scenario, a schedule",
            ["block", "platform"]
                .map(|m| with(&["derive", "--gyro", "--scenario", &gyro_schedule(m)]))
                .to_vec(),
        ),
        (
            "simulate, with [gyroscopes]",
            vec![
                with(&["simulate", "--scenario", "scenarios/rins-tactical.toml"]),
                with(&[
                    "simulate",
                    "--scenario",
                    &gyro_schedule("platform"),
                    "--rate",
                    "100",
                ]),
            ],
        ),
        (
            "simulate with [navigation]",
            vec![
                with(&[
                    "simulate",
                    "--scenario",
                    &crate::navigation_eval::navigating(
                        "[navigation]\nlatitude = 50.45\ngravity = 9.81\n",
                        "schema-simulate.toml",
                    ),
                    "--points",
                    "3",
                ]),
                with(&[
                    "simulate",
                    "--scenario",
                    &crate::navigation_eval::navigating(
                        "[navigation]\ngravity = 9.81\n",
                        "schema-simulate-no-latitude.toml",
                    ),
                    "--points",
                    "2",
                ]),
            ],
        ),
        ("verify", vec![with(&["verify"])]),
        (
            "verify --numeric",
            vec![with(&["verify", "--numeric", "--periods", "10"])],
        ),
        (
            "simulate",
            vec![
                with(&[
                    "simulate",
                    "--scenario",
                    "scenarios/slow-rotation.toml",
                    "--rate",
                    "10",
                    "--points",
                    "3",
                ]),
                with(&[
                    "simulate",
                    "--scenario",
                    "scenarios/slow-rotation.toml",
                    "--rate",
                    "10",
                    "--runs",
                    "2",
                ]),
                // Coarse sampling: a warning.
                with(&[
                    "simulate",
                    "--scenario",
                    "scenarios/tactical-grade.toml",
                    "--rate",
                    "0.5",
                    "--points",
                    "3",
                ]),
            ],
        ),
    ]
}

#[test]
fn every_json_output_is_its_documented_schema() {
    let doc = include_str!("../docs/json.md");
    let mut bad = Vec::new();
    for (name, runs) in sections() {
        let documented = documented(doc, name);
        let produced = produced(&runs, &maps_of(&documented), &mut bad);
        bad.extend(
            differences(&documented, &produced)
                .into_iter()
                .map(|d| format!("{name}: {d}")),
        );
    }
    assert!(
        bad.is_empty(),
        "the JSON outputs and docs/json.md disagree (fix the output, or the doc if the change is meant):\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_key_order_check_rejects_unsorted_keys_at_any_depth() {
    let text = r#"{"b": 1, "a": [{"y": 0, "x": 0}], "c": {"e": 1, "d": 2, "f": 3}}"#;
    assert_eq!(
        unsorted_keys(text, false),
        [
            ".: `a` after `b`",
            ".a[]: `x` after `y`",
            ".c: `d` after `e`",
        ]
        .map(String::from)
        .to_vec()
    );
    assert_eq!(
        unsorted_keys(text, true),
        [".a[]: `x` after `y`", ".c: `d` after `e`"]
            .map(String::from)
            .to_vec()
    );
    assert_eq!(
        unsorted_keys(r#"{"a": {"b": 1, "c": [1, null, "s"]}}"#, false),
        Vec::<String>::new()
    );
}

#[test]
fn the_schema_check_rejects_a_missing_an_extra_and_a_retyped_key() {
    let doc = documented(
        "\n## t\n\n| key | type |\n|---|---|\n| `.` | object |\n| `a` | number |\n| `b` | null or string |\n| `m` | map |\n| `m.*` | number |\n",
        "t",
    );
    // The shape of the outputs `texts`, as of the runs of one command.
    let shapes = |texts: &[&str]| {
        let mut s = Shape::new();
        for text in texts {
            let value = serde_json::from_str(text).unwrap();
            walk(&value, ".", &maps_of(&doc), &mut s);
        }
        s
    };
    let shape = |text: &str| shapes(&[text]);
    let good = shapes(&[
        r#"{"a": 1, "b": null, "m": {"x": 1, "y": 2}}"#,
        r#"{"a": 2, "b": "s", "m": {"z": 3}}"#,
    ]);
    assert_eq!(differences(&doc, &good), Vec::<String>::new());
    assert_eq!(
        differences(&doc, &shape(r#"{"a": 1, "m": {}}"#)),
        [
            "`b` is documented but not produced",
            "`m.*` is documented but not produced",
        ]
        .map(String::from)
        .to_vec()
    );
    assert_eq!(
        differences(
            &doc,
            &shape(r#"{"a": "1", "b": "s", "c": 0, "m": {"x": 1}}"#)
        ),
        [
            "`a` is documented as {\"number\"} but produced as {\"string\"}",
            "`b` is documented as {\"null\", \"string\"} but produced as {\"string\"}",
            "`c` ({\"number\"}) is produced but not documented",
        ]
        .map(String::from)
        .to_vec()
    );
}
