//! The `[navigation]` table of a scenario file (issue 19), read key by key
//! with each value's place in the file, so that a bad value is reported at
//! its line and column with its key:
//!
//! ```toml
//! [navigation]
//! schuler = true            # gravity feedback on the horizontal position error
//! latitude = 50.45          # degrees; absent: no Earth rate
//! vertical = "held"         # "held" (an aided vertical) or "open"
//! earth_rate = 7.292115e-5  # rad/s
//! earth_radius = 6371000.0  # m
//! gravity = 9.80665         # m/s²; ω_s² = gravity / earth_radius
//! ```
//!
//! Every key is optional, with [`Navigation::default`]'s value (the loop
//! closed: see docs/navigation-notes.md); unknown keys are rejected.

use serde::Deserialize;
use toml::Spanned;

use crate::model::navigation::{Navigation, NavigationError, Vertical};

/// The table as the file writes it: each value with its span.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct NavigationFile {
    schuler: Option<Spanned<toml::Value>>,
    latitude: Option<Spanned<toml::Value>>,
    vertical: Option<Spanned<toml::Value>>,
    earth_rate: Option<Spanned<toml::Value>>,
    earth_radius: Option<Spanned<toml::Value>>,
    gravity: Option<Spanned<toml::Value>>,
}

/// A value of the table that is not one, at byte `offset` of the file.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct NavigationValueError {
    /// Where the value starts in the file, bytes.
    pub(super) offset: usize,
    /// Its key in the table (or the dotted path of a key elsewhere).
    pub(super) key: &'static str,
    /// The value as the file writes it.
    pub(super) value: String,
    /// The rule it breaks.
    pub(super) reason: String,
}

impl std::fmt::Display for NavigationValueError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        // The table's own keys are named by their path in the file.
        let path = if self.key.contains('.') {
            self.key.to_string()
        } else {
            format!("navigation.{}", self.key)
        };
        write!(f, "`{path}` = {}: {}", self.value, self.reason)
    }
}

fn bad(key: &'static str, v: &Spanned<toml::Value>, reason: &str) -> NavigationValueError {
    NavigationValueError {
        offset: v.span().start,
        key,
        value: v.get_ref().to_string(),
        reason: reason.to_string(),
    }
}

/// A number of the table (an integer is read as its value).
fn number(key: &'static str, v: &Spanned<toml::Value>) -> Result<f64, NavigationValueError> {
    match v.get_ref() {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(i) => Ok(*i as f64),
        _ => Err(bad(key, v, "must be a number")),
    }
}

/// A positive finite number, or the default when the key is absent.
fn positive(
    key: &'static str,
    v: &Option<Spanned<toml::Value>>,
    default: f64,
    unit: &str,
) -> Result<f64, NavigationValueError> {
    let Some(v) = v else { return Ok(default) };
    let x = number(key, v)?;
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(bad(
            key,
            v,
            &format!("must be a positive finite number of {unit}"),
        ))
    }
}

impl NavigationFile {
    /// The settings, each key checked; the first bad value is the error.
    pub(super) fn settings(&self) -> Result<Navigation, NavigationValueError> {
        let default = Navigation::default();
        let schuler = match &self.schuler {
            None => default.schuler,
            Some(v) => match v.get_ref() {
                toml::Value::Boolean(b) => *b,
                _ => return Err(bad("schuler", v, "must be true or false")),
            },
        };
        let latitude = match &self.latitude {
            None => None,
            Some(v) => {
                let l = number("latitude", v)?;
                if !(l.is_finite() && l.abs() <= 90.0) {
                    return Err(bad(
                        "latitude",
                        v,
                        "must be a finite number of degrees in [-90, 90]",
                    ));
                }
                Some(l)
            }
        };
        let vertical = match &self.vertical {
            None => default.vertical,
            Some(v) => match v.get_ref().as_str() {
                Some("held") => Vertical::Held,
                Some("open") => Vertical::Open,
                _ => {
                    return Err(bad(
                        "vertical",
                        v,
                        "must be \"held\" (an aided vertical) or \"open\"",
                    ));
                }
            },
        };
        let earth_rate = positive("earth_rate", &self.earth_rate, default.earth_rate, "rad/s")?;
        // Without a latitude there is no Earth rate (the issue's "absent: no
        // Earth rate"): a rate given then would be dropped in silence.
        if let (None, Some(v)) = (&latitude, &self.earth_rate) {
            return Err(bad(
                "earth_rate",
                v,
                "has no effect without navigation.latitude (without one there is no Earth rate): give the latitude, or leave earth_rate out",
            ));
        }
        Ok(Navigation {
            schuler,
            latitude,
            vertical,
            earth_rate,
            earth_radius: positive(
                "earth_radius",
                &self.earth_radius,
                default.earth_radius,
                "m",
            )?,
            gravity: positive("gravity", &self.gravity, default.gravity, "m/s²")?,
        })
    }
}

/// Why Δφ ≠ 0 is refused with the table.
const ANGLE_ERROR: &str = "must be 0 with [navigation]: the navigation loop is modelled for the gyros on the block, whose attitude comes from the gyros, not an angle sensor (the paper model's dphi)";

/// The settings of the file's table (`table`, with its span), which must
/// not meet the paper model's angle error Δφ = `angle_error` (reported at
/// the table's header, naming `platform.angle_error`).
pub(super) fn settings(
    table: &Spanned<NavigationFile>,
    angle_error: f64,
) -> Result<Navigation, NavigationValueError> {
    let nav = table.get_ref().settings()?;
    if angle_error != 0.0 {
        return Err(NavigationValueError {
            offset: table.span().start,
            key: "platform.angle_error",
            value: crate::model::schedule::exact::short(angle_error),
            reason: ANGLE_ERROR.to_string(),
        });
    }
    Ok(nav)
}

/// The same rules for a scenario built in code: the first broken one as
/// (key, value, reason).
pub(super) fn check_built(nav: &Navigation, angle_error: f64) -> Result<(), (String, f64, String)> {
    if let Err(e) = nav.check() {
        let (key, value) = match e {
            NavigationError::Latitude { value } => ("latitude", value),
            NavigationError::NotPositive { key, value } => (key, value),
        };
        let reason = e.to_string();
        let reason = reason.split_once(": ").map_or(reason.as_str(), |(_, r)| r);
        return Err((format!("navigation.{key}"), value, reason.to_string()));
    }
    if angle_error != 0.0 {
        return Err((
            "platform.angle_error".to_string(),
            angle_error,
            ANGLE_ERROR.to_string(),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct Only {
        navigation: NavigationFile,
    }

    fn read(body: &str) -> Result<Navigation, String> {
        let text = format!("[navigation]\n{body}\n");
        let file: Only = toml::from_str(&text).map_err(|e| e.message().to_string())?;
        file.navigation.settings().map_err(|e| {
            // The span points at the value, on the line after the header.
            assert_eq!(&text[e.offset..e.offset + e.value.len()], e.value);
            e.to_string()
        })
    }

    #[test]
    fn an_empty_table_has_the_defaults() {
        assert_eq!(read(""), Ok(Navigation::default()));
        let nav = read("latitude = 50\nvertical = \"open\"\nschuler = false").unwrap();
        assert_eq!(
            (nav.latitude, nav.vertical, nav.schuler),
            (Some(50.0), Vertical::Open, false)
        );
    }

    #[test]
    fn each_bad_value_names_its_key_and_value() {
        let cases = [
            (
                "latitude = 90.5",
                "`navigation.latitude` = 90.5: must be a finite number of degrees in [-90, 90]",
            ),
            (
                "latitude = -91",
                "`navigation.latitude` = -91: must be a finite number of degrees in [-90, 90]",
            ),
            (
                "latitude = nan",
                "`navigation.latitude` = nan: must be a finite number of degrees in [-90, 90]",
            ),
            (
                "schuler = \"yes\"",
                "`navigation.schuler` = \"yes\": must be true or false",
            ),
            (
                "schuler = 1",
                "`navigation.schuler` = 1: must be true or false",
            ),
            (
                "vertical = \"closed\"",
                "`navigation.vertical` = \"closed\": must be \"held\" (an aided vertical) or \"open\"",
            ),
            (
                "earth_radius = 0.0",
                "`navigation.earth_radius` = 0.0: must be a positive finite number of m",
            ),
            (
                "gravity = -9.8",
                "`navigation.gravity` = -9.8: must be a positive finite number of m/s²",
            ),
            (
                "earth_rate = inf",
                "`navigation.earth_rate` = inf: must be a positive finite number of rad/s",
            ),
            (
                "earth_rate = \"fast\"",
                "`navigation.earth_rate` = \"fast\": must be a number",
            ),
            // Before: dropped in silence (hostile try of issue 19).
            (
                "earth_rate = 0.0001",
                "`navigation.earth_rate` = 0.0001: has no effect without navigation.latitude (without one there is no Earth rate): give the latitude, or leave earth_rate out",
            ),
        ];
        for (body, message) in cases {
            assert_eq!(read(body).unwrap_err(), message, "{body}");
        }
        assert!(
            read("altitude = 3")
                .unwrap_err()
                .starts_with("unknown field `altitude`")
        );
    }
}
