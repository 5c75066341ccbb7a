//! The syntax of a scenario file: the tables and keys serde reads, before
//! [`Scenario::parse`](super::Scenario::parse) validates the
//! values. Stricter than serde's defaults: a vector is exactly three
//! numbers, and `nonorthogonality` only the table of its named angles.
//! The keys of a table of error sources (`[accelerometers]`) are those of
//! the families [`FAMILIES`] declares for it, each read by its layout.

use std::collections::BTreeMap;

use nalgebra::Matrix3;
use serde::Deserialize;
use serde::de::{DeserializeSeed, Error as _, MapAccess, Visitor};

use crate::algebra::symbol::{Axis, Index, Var};
use crate::model::gyro::Mount;
use crate::model::noise::NoiseFile;
use crate::model::scenario::gyro_noise::GyroNoiseFile;
use crate::model::scenario::mount::MountOf;
use crate::model::scenario::navigation::NavigationFile;
use crate::model::schedule::{Schedule, ScheduleError, Stage};
use crate::model::sources::{FAMILIES, Layout, Source, SourceFamily};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct File {
    pub(super) name: String,
    pub(super) platform: Platform,
    #[serde(deserialize_with = "accelerometers")]
    pub(super) accelerometers: SourceTable,
    pub(super) motion: Motion,
    pub(super) run: Run,
    pub(super) noise: Option<NoiseFile>,
    pub(super) navigation: Option<toml::Spanned<NavigationFile>>,
    pub(super) gyro_noise: Option<toml::Spanned<GyroNoiseFile>>,
    #[serde(default, deserialize_with = "gyroscopes")]
    pub(super) gyroscopes: Option<SourceTable>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Platform {
    pub(super) rate: Option<f64>,
    // Spanned: a block mount's rule on it is checked after the file is
    // read, and its message still points at the key.
    pub(super) angle_error: toml::Spanned<f64>,
    pub(super) stage: Option<Vec<StageFile>>,
}

/// One `[[platform.stage]]`: every key required, each with its place in
/// the file, so that a schedule's rule on a value points at it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StageFile {
    pub(super) axis: toml::Spanned<String>,
    pub(super) angle: toml::Spanned<f64>,
    pub(super) duration: toml::Spanned<f64>,
    pub(super) dwell_before: toml::Spanned<f64>,
    pub(super) dwell_after: toml::Spanned<f64>,
}

impl StageFile {
    /// The byte offset in the file of the value `error` (of a schedule of
    /// these stages) is about; `None` for a rule on the whole schedule.
    pub(super) fn offset_of(stages: &[StageFile], error: &ScheduleError) -> Option<usize> {
        let (stage, key) = match error {
            ScheduleError::Axis { stage, .. } => (*stage, "axis"),
            ScheduleError::Time { stage, key, .. } => (*stage, *key),
            ScheduleError::Angle { stage, .. } | ScheduleError::InstantTurn { stage, .. } => {
                (*stage, "angle")
            }
            _ => return None,
        };
        let s = stages.get(stage)?;
        let span = match key {
            "axis" => s.axis.span(),
            "angle" => s.angle.span(),
            "duration" => s.duration.span(),
            "dwell_before" => s.dwell_before.span(),
            "dwell_after" => s.dwell_after.span(),
            _ => return None,
        };
        Some(span.start)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Motion {
    #[serde(deserialize_with = "acceleration")]
    pub(super) acceleration: [f64; 3],
}

/// A vector of the file: exactly three numbers, or an error that names
/// the key and shows the value (serde's `[f64; 3]` would drop a fourth).
struct Xyz(String);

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

fn acceleration<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    d.deserialize_seq(Xyz("motion.acceleration".to_string()))
}

fn accelerometers<'de, D: serde::Deserializer<'de>>(d: D) -> Result<SourceTable, D::Error> {
    d.deserialize_map(SourceTableVisitor {
        table: "accelerometers",
        declared: FAMILIES,
        mount: false,
    })
}

fn gyroscopes<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<SourceTable>, D::Error> {
    d.deserialize_map(SourceTableVisitor {
        table: "gyroscopes",
        declared: FAMILIES,
        mount: true,
    })
    .map(Some)
}

/// The values of a table of error sources, by family: the value of a
/// family's symbol at its (row, column) ([`Symbol::pair`](crate::algebra::symbol::Symbol::pair):
/// (i, i) for one axis), and the table's `mount` where it has one (the
/// gyros').
pub(super) struct SourceTable(
    pub(super) BTreeMap<Source, Matrix3<f64>>,
    pub(super) Option<Mount>,
);

/// The families of `declared` ([`FAMILIES`]) for `table`, in the
/// canonical order of their terms (K0, K1, K2: `bias`, `scale`,
/// `nonorthogonality`), the order in which messages list their keys.
pub(super) fn families_of(
    table: &str,
    declared: &'static [SourceFamily],
) -> Vec<&'static SourceFamily> {
    let mut families: Vec<_> = declared.iter().filter(|f| f.table == table).collect();
    families.sort_by_key(|f| f.symbols.order);
    families
}

/// serde's "unknown field" message, with the expected keys known only at
/// run time (serde's own wants a `&'static` list).
fn unknown_key<E: serde::de::Error>(key: &str, expected: &[String]) -> E {
    let quoted: Vec<String> = expected.iter().map(|k| format!("`{k}`")).collect();
    E::custom(match quoted.as_slice() {
        [] => format!("unknown field `{key}`, there are no fields"),
        [one] => format!("unknown field `{key}`, expected {one}"),
        [a, b] => format!("unknown field `{key}`, expected {a} or {b}"),
        all => format!("unknown field `{key}`, expected one of {}", all.join(", ")),
    })
}

/// A key of a table, one of `expected`: an unknown key fails while it is
/// read, so that the message points at the key itself.
struct KeyOf<'a>(&'a [String]);

impl<'de> DeserializeSeed<'de> for KeyOf<'_> {
    type Value = usize;

    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<usize, D::Error> {
        let key = String::deserialize(d)?;
        self.0
            .iter()
            .position(|k| *k == key)
            .ok_or_else(|| unknown_key(&key, self.0))
    }
}

/// A table of error sources: each key that of a family of `declared`
/// for it.
struct SourceTableVisitor {
    table: &'static str,
    declared: &'static [SourceFamily],
    /// The table also holds a required `mount` (the gyros', issue 18),
    /// and its numbers are checked finite as they are read, so that the
    /// message points at them (the accelerometers' are checked by
    /// `Scenario::parse` after reading, with the messages they always had).
    mount: bool,
}

impl<'de> Visitor<'de> for SourceTableVisitor {
    type Value = SourceTable;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "the table [{}]", self.table)
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<SourceTable, A::Error> {
        let families = families_of(self.table, self.declared);
        let mut keys: Vec<String> = families.iter().map(|f| f.key.to_string()).collect();
        if self.mount {
            keys.insert(0, "mount".to_string());
        }
        let first_family = usize::from(self.mount);
        let mut values = BTreeMap::new();
        let mut mount = None;
        while let Some(i) = map.next_key_seed(KeyOf(&keys))? {
            if i < first_family {
                let name = format!("{}.mount", self.table);
                if mount.replace(map.next_value_seed(MountOf(name))?).is_some() {
                    return Err(A::Error::duplicate_field("mount"));
                }
                continue;
            }
            let family = families[i - first_family];
            let name = format!("{}.{}", self.table, family.key);
            let value = match family.layout {
                Layout::Added | Layout::Diagonal => {
                    let v = map.next_value_seed(VectorOf(name, self.mount))?;
                    Matrix3::from_diagonal(&v.into())
                }
                Layout::OffDiagonal => map.next_value_seed(PairsOf(family, self.mount))?,
            };
            if values.insert(family.source, value).is_some() {
                return Err(A::Error::duplicate_field(family.key));
            }
        }
        if self.mount && mount.is_none() {
            return Err(A::Error::missing_field("mount"));
        }
        for family in &families {
            if !values.contains_key(&family.source) {
                return Err(A::Error::missing_field(family.key));
            }
        }
        Ok(SourceTable(values, mount))
    }
}

/// A number of a table that checks its own: finite, or an error naming
/// `key` (with its index) and the value.
fn finite<E: serde::de::Error>(key: &str, value: f64) -> Result<(), E> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(E::custom(format!(
            "`{key}` = {}: must be a finite number",
            crate::model::schedule::exact::short(value)
        )))
    }
}

/// The vector of a family with one symbol per axis; with `true`, each
/// number checked finite where it is read ([`SourceTableVisitor::mount`]).
struct VectorOf(String, bool);

impl<'de> DeserializeSeed<'de> for VectorOf {
    type Value = [f64; 3];

    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<[f64; 3], D::Error> {
        let v = d.deserialize_seq(Xyz(self.0.clone()))?;
        if self.1 {
            for (a, x) in Axis::ALL.into_iter().zip(v) {
                finite(&format!("{}[{}]", self.0, a.letter()), x)?;
            }
        }
        Ok(v)
    }
}

/// The pair of axes `xy` of an off-diagonal symbol, as the file names it.
fn pair_name(v: &Var) -> Option<(String, (usize, usize))> {
    match v.symbol()?.index {
        Index::Pair(i, j) => Some((
            format!("{}{}", i.letter(), j.letter()),
            (i.index(), j.index()),
        )),
        _ => None,
    }
}

/// The table of named pairs `{ xy = .., .. }` of an off-diagonal family,
/// and not the bare array that a derived `Deserialize` of a struct also
/// accepts (in an order the file cannot show); with `true`, each angle
/// checked finite as it is read ([`SourceTableVisitor::mount`]).
struct PairsOf(&'static SourceFamily, bool);

impl PairsOf {
    fn pairs(&self) -> Vec<(String, (usize, usize))> {
        self.0.symbols().iter().filter_map(pair_name).collect()
    }
}

impl<'de> DeserializeSeed<'de> for PairsOf {
    type Value = Matrix3<f64>;

    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Matrix3<f64>, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> Visitor<'de> for PairsOf {
    type Value = Matrix3<f64>;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let shown: Vec<String> = self
            .pairs()
            .iter()
            .map(|(k, _)| format!("{k} = .."))
            .collect();
        write!(f, "a table of named angles {{ {} }}", shown.join(", "))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Matrix3<f64>, A::Error> {
        let pairs = self.pairs();
        let keys: Vec<String> = pairs.iter().map(|(k, _)| k.clone()).collect();
        let mut values: Vec<Option<f64>> = vec![None; pairs.len()];
        while let Some(i) = map.next_key_seed(KeyOf(&keys))? {
            let value: f64 = map.next_value()?;
            if self.1 {
                let key = format!("{}.{}.{}", self.0.table, self.0.key, keys[i]);
                finite(&key, value)?;
            }
            if values[i].replace(value).is_some() {
                return Err(A::Error::custom(format!("duplicate field `{}`", keys[i])));
            }
        }
        let mut matrix = Matrix3::zeros();
        for ((key, at), value) in pairs.iter().zip(values) {
            matrix[*at] =
                value.ok_or_else(|| A::Error::custom(format!("missing field `{key}`")))?;
        }
        Ok(matrix)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Run {
    pub(super) duration: f64,
}

/// The stages of the file as a validated schedule.
pub(super) fn schedule(stages: &[StageFile]) -> Result<Schedule, ScheduleError> {
    let mut out = Vec::new();
    for (i, s) in stages.iter().enumerate() {
        let axis = match s.axis.get_ref().as_str() {
            "x" => Axis::X,
            "y" => Axis::Y,
            "z" => Axis::Z,
            other => {
                return Err(ScheduleError::Axis {
                    stage: i,
                    value: other.to_string(),
                });
            }
        };
        out.push(Stage {
            axis,
            angle: *s.angle.get_ref(),
            duration: *s.duration.get_ref(),
            dwell_before: *s.dwell_before.get_ref(),
            dwell_after: *s.dwell_after.get_ref(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::{Dimension, SymbolKind};
    use crate::model::sources::SensedQuantity;

    /// A table that only this test declares, with a family of each kind of
    /// layout, in the opposite of their canonical order.
    const DECLARED: [SourceFamily; 2] = [
        SourceFamily {
            source: Source::NonOrthogonality,
            table: "gyroscopes",
            key: "misalignment",
            title: "misalignment terms",
            corrupts: SensedQuantity::SpecificForce,
            layout: Layout::OffDiagonal,
            symbols: &SymbolKind {
                order: 9,
                text: "m_##",
                latex: "m_{##}",
                dimension: Dimension::NONE,
                angle: false,
            },
        },
        SourceFamily {
            source: Source::Bias,
            table: "gyroscopes",
            key: "drift",
            title: "drift terms",
            corrupts: SensedQuantity::SpecificForce,
            layout: Layout::Added,
            symbols: &SymbolKind {
                order: 8,
                text: "G#",
                latex: "G_{#}",
                dimension: Dimension::NONE,
                angle: false,
            },
        },
    ];

    #[derive(Debug, Deserialize)]
    struct Gyroscopes {
        #[serde(deserialize_with = "gyroscopes")]
        gyroscopes: SourceTable,
    }

    impl std::fmt::Debug for SourceTable {
        fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            self.0.fmt(f)
        }
    }

    fn gyroscopes<'de, D: serde::Deserializer<'de>>(d: D) -> Result<SourceTable, D::Error> {
        d.deserialize_map(SourceTableVisitor {
            table: "gyroscopes",
            declared: &DECLARED,
            mount: false,
        })
    }

    fn read(text: &str) -> Result<BTreeMap<Source, Matrix3<f64>>, String> {
        toml::from_str::<Gyroscopes>(text)
            .map(|g| g.gyroscopes.0)
            .map_err(|e| e.message().to_string())
    }

    const GOOD: &str = "[gyroscopes]\ndrift = [1, 2, 3]\nmisalignment = { xy = 4, xz = 5, yx = 6, yz = 7, zx = 8, zy = 9 }\n";

    #[test]
    fn a_family_declared_for_a_table_is_read_from_it() {
        let read = read(GOOD).unwrap();
        assert_eq!(
            read[&Source::Bias],
            Matrix3::from_diagonal(&[1.0, 2.0, 3.0].into())
        );
        assert_eq!(
            read[&Source::NonOrthogonality],
            Matrix3::new(0.0, 4.0, 5.0, 6.0, 0.0, 7.0, 8.0, 9.0, 0.0)
        );
    }

    #[test]
    fn a_table_rejects_what_its_families_do_not_declare() {
        // A key declared for another table.
        let other = GOOD.replace("drift =", "bias =");
        assert_eq!(
            read(&other).unwrap_err(),
            "unknown field `bias`, expected `drift` or `misalignment`"
        );
        let missing = GOOD.replace("drift = [1, 2, 3]\n", "");
        assert_eq!(read(&missing).unwrap_err(), "missing field `drift`");
        let pair = GOOD.replace("xy = 4", "xx = 4");
        assert_eq!(
            read(&pair).unwrap_err(),
            "unknown field `xx`, expected one of `xy`, `xz`, `yx`, `yz`, `zx`, `zy`"
        );
        let vector = GOOD.replace("[1, 2, 3]", "[1, 2]");
        assert_eq!(
            read(&vector).unwrap_err(),
            "`gyroscopes.drift` = [1, 2]: 2 values, expected exactly 3 numbers [x, y, z]"
        );
    }
}
