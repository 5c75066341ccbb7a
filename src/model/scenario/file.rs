//! The syntax of a scenario file: the tables and keys serde reads, before
//! [`Scenario::parse`](super::Scenario::parse) validates the
//! values. Stricter than serde's defaults: a vector is exactly three
//! numbers, and `nonorthogonality` only the table of its named angles.

use serde::Deserialize;

use crate::algebra::symbol::Axis;
use crate::model::noise::NoiseFile;
use crate::model::schedule::{Schedule, ScheduleError, Stage};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct File {
    pub(super) name: String,
    pub(super) platform: Platform,
    pub(super) accelerometers: Accelerometers,
    pub(super) motion: Motion,
    pub(super) run: Run,
    pub(super) noise: Option<NoiseFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Platform {
    pub(super) rate: Option<f64>,
    pub(super) angle_error: f64,
    pub(super) stage: Option<Vec<StageFile>>,
}

/// One `[[platform.stage]]`: every key required.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StageFile {
    pub(super) axis: String,
    pub(super) angle: f64,
    pub(super) duration: f64,
    pub(super) dwell_before: f64,
    pub(super) dwell_after: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Accelerometers {
    #[serde(deserialize_with = "bias")]
    pub(super) bias: [f64; 3],
    #[serde(deserialize_with = "scale")]
    pub(super) scale: [f64; 3],
    pub(super) nonorthogonality: TableOnly<NonOrthogonality>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct NonOrthogonality {
    pub(super) xy: f64,
    pub(super) xz: f64,
    pub(super) yx: f64,
    pub(super) yz: f64,
    pub(super) zx: f64,
    pub(super) zy: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Motion {
    #[serde(deserialize_with = "acceleration")]
    pub(super) acceleration: [f64; 3],
}

/// A vector of the file: exactly three numbers, or an error that names
/// the key and shows the value (serde's `[f64; 3]` would drop a fourth).
struct Xyz(&'static str);

impl<'de> serde::de::Visitor<'de> for Xyz {
    type Value = [f64; 3];

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "an array of 3 numbers [x, y, z] for `{}`", self.0)
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; 3], A::Error> {
        let mut items: Vec<toml::Value> = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        let shown: Vec<String> = items.iter().map(|v| v.to_string()).collect();
        let shown = format!("[{}]", shown.join(", "));
        let mut numbers = Vec::new();
        for item in &items {
            match item {
                toml::Value::Float(x) => numbers.push(*x),
                toml::Value::Integer(i) => numbers.push(*i as f64),
                junk => {
                    return Err(serde::de::Error::custom(format!(
                        "`{}` = {shown}: {junk} is not a number; expected exactly 3 numbers [x, y, z]",
                        self.0
                    )));
                }
            }
        }
        <[f64; 3]>::try_from(numbers).map_err(|n| {
            serde::de::Error::custom(format!(
                "`{}` = {shown}: {} values, expected exactly 3 numbers [x, y, z]",
                self.0,
                n.len()
            ))
        })
    }
}

fn bias<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    d.deserialize_seq(Xyz("accelerometers.bias"))
}

fn scale<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    d.deserialize_seq(Xyz("accelerometers.scale"))
}

fn acceleration<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    d.deserialize_seq(Xyz("motion.acceleration"))
}

/// A table of named keys, and not the bare array that serde's derived
/// `Deserialize` of a struct also accepts (in an order the file cannot show).
pub(super) struct TableOnly<T>(pub(super) T);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for TableOnly<T> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Table<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> serde::de::Visitor<'de> for Table<T> {
            type Value = T;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a table of named angles { xy = .., xz = .., yx = .., yz = .., zx = .., zy = .. }")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
                T::deserialize(serde::de::value::MapAccessDeserializer::new(map))
            }
        }
        d.deserialize_map(Table(std::marker::PhantomData))
            .map(TableOnly)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Run {
    pub(super) duration: f64,
}

/// The stages of the file as a validated schedule.
pub(super) fn schedule(stages: Vec<StageFile>) -> Result<Schedule, ScheduleError> {
    let mut out = Vec::new();
    for (i, s) in stages.into_iter().enumerate() {
        let axis = match s.axis.as_str() {
            "x" => Axis::X,
            "y" => Axis::Y,
            "z" => Axis::Z,
            _ => {
                return Err(ScheduleError::Axis {
                    stage: i,
                    value: s.axis,
                });
            }
        };
        out.push(Stage {
            axis,
            angle: s.angle,
            duration: s.duration,
            dwell_before: s.dwell_before,
            dwell_after: s.dwell_after,
        });
    }
    Schedule::new(out)
}

/// `in [table]` of a syntax message (see [`table_at`]).
pub(super) fn context(table: &Option<String>) -> String {
    table
        .as_ref()
        // An element of an array of tables is named by its index, the
        // others by their header.
        .map_or(String::new(), |t| {
            if t.ends_with(']') {
                format!(" in {t}")
            } else {
                format!(" in [{t}]")
            }
        })
}

pub(super) fn source_line(text: &str) -> String {
    if text.is_empty() {
        String::new()
    } else {
        format!(": `{text}`")
    }
}

/// The table in force at `line` (1-based), if any: `platform` for a
/// `[platform]` header, `platform.stage[3]` (0-based, as the schedule's
/// messages count) inside the fourth `[[platform.stage]]`.
pub(super) fn table_at(text: &str, line: usize) -> Option<String> {
    let mut elements: std::collections::BTreeMap<String, usize> = Default::default();
    let mut current = None;
    for l in text.lines().take(line) {
        let l = l.trim();
        if let Some(rest) = l.strip_prefix("[[") {
            let name = rest.split("]]").next().unwrap_or("").trim().to_string();
            let index = elements.entry(name.clone()).or_insert(0);
            current = Some(format!("{name}[{index}]"));
            *index += 1;
        } else if let Some(rest) = l.strip_prefix('[') {
            current = rest.split(']').next().map(|t| t.trim().to_string());
        }
    }
    current
}
