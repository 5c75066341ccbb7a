//! The rules a [`Scenario`] is held to when it was built in code, not
//! read from a file: the same values the file reader refuses.

use crate::algebra::symbol::Axis;
use crate::model::gyro::Mount;
use crate::model::scenario::{BLOCK_MOUNT_ANGLE, InvalidValue, Scenario, gyro_noise, navigation};
use crate::model::schedule::Platform;
use crate::model::sources::{FAMILIES, SensedQuantity};

impl Scenario {
    /// Checks the values a scenario file is held to, for a file
    /// ([`Scenario::parse`] reads the syntax, then calls this) and for a
    /// scenario built in code alike: its fields are public, and
    /// `rotmod::evaluate` must not answer for one the file reader would
    /// refuse (a rate of −1 gave dV_x = 0.15081 in silence). The rules, in
    /// the order they are checked (the first broken one is the error):
    /// every number finite (by key: `platform.rate`, `platform.angle_error`,
    /// `run.duration`, the error sources family by family in the canonical
    /// order of their terms, `motion.acceleration`), each family's matrix
    /// zero where it declares no symbol, a rate >= 0, Δφ = 0 for a schedule
    /// that turns about x or z, a name without control characters and not
    /// blank, T > 0, and the noise's values as `[noise]` is held to (finite,
    /// >= 0, a correlation time > 0 where the bias instability is set).
    pub fn validate(&self) -> Result<(), InvalidValue> {
        let invalid = |key: String, value: f64, reason: &str| InvalidValue {
            key,
            value: crate::model::schedule::exact::short(value),
            reason: reason.to_string(),
        };
        let mut values = vec![
            ("platform.angle_error".to_string(), self.angle_error),
            ("run.duration".to_string(), self.duration),
        ];
        if let Platform::Continuous(rate) = self.platform {
            values.insert(0, ("platform.rate".to_string(), rate));
        }
        // In the canonical order of the terms (K0, K1, K2: `bias`, `scale`,
        // `nonorthogonality`), the order in which a file's messages list
        // its keys.
        let mut families: Vec<_> = FAMILIES.iter().collect();
        families.sort_by_key(|f| f.symbols.order);
        for family in families {
            let matrix = self.error(family.source);
            for i in Axis::ALL {
                for j in Axis::ALL {
                    let declared = family
                        .symbols()
                        .iter()
                        .any(|v| v.symbol().is_some_and(|s| s.pair() == (i, j)));
                    // As the file names it: `bias[x]`, `nonorthogonality.xy`.
                    let key = if declared && i == j {
                        format!("{}.{}[{}]", family.table, family.key, i.letter())
                    } else {
                        format!(
                            "{}.{}.{}{}",
                            family.table,
                            family.key,
                            i.letter(),
                            j.letter()
                        )
                    };
                    let value = matrix[(i.index(), j.index())];
                    // A file sets the gyros only in a [gyroscopes] table,
                    // which names their mount.
                    if self.gyro_mount.is_none()
                        && family.corrupts == SensedQuantity::AngularRate
                        && value != 0.0
                    {
                        return Err(invalid(
                            key,
                            value,
                            "must be 0 without a gyro mount (gyro_mount = None, a file without [gyroscopes]): the mount decides what the gyros see",
                        ));
                    }
                    if !declared && value != 0.0 {
                        return Err(invalid(
                            key,
                            value,
                            "must be 0: the family declares no symbol there (a non-orthogonality has a zero diagonal, a bias or scale factor one entry per axis)",
                        ));
                    }
                    values.push((key, value));
                }
            }
        }
        for (a, x) in Axis::ALL.into_iter().zip(self.acceleration.iter()) {
            values.push((format!("motion.acceleration[{}]", a.letter()), *x));
        }
        for (key, value) in values {
            if !value.is_finite() {
                return Err(invalid(key, value, "must be a finite number"));
            }
        }
        if let Platform::Continuous(rate) = self.platform
            && rate < 0.0
        {
            return Err(invalid(
                "platform.rate".to_string(),
                rate,
                "must be >= 0 (reverse the axis to rotate the other way)",
            ));
        }
        if let Some(nav) = &self.navigation {
            navigation::check_built(nav, self.angle_error)
                .map_err(|(key, value, reason)| invalid(key, value, &reason))?;
        }
        if let Some(g) = &self.gyro_noise {
            gyro_noise::check_built(g, self.noise.is_some(), self.navigation.is_some())
                .map_err(|(key, value, reason)| invalid(key, value, &reason))?;
        }
        if let Platform::Schedule(schedule) = &self.platform
            && self.angle_error != 0.0
            && !schedule.about_y_only()
        {
            return Err(invalid(
                "platform.angle_error".to_string(),
                self.angle_error,
                "must be 0 when a stage turns about x or z: the angle error is defined for rotation about y only (measured angle = true angle + dphi)",
            ));
        }
        let name = |reason: String| InvalidValue {
            key: "name".to_string(),
            value: format!("{:?}", self.name),
            reason,
        };
        if let Some(c) = self.name.chars().find(|c| c.is_control()) {
            return Err(name(format!(
                "holds the control character U+{:04X}: a name is printed in every output",
                u32::from(c)
            )));
        }
        // An empty name would print as a blank first line of every output.
        if self.name.trim().is_empty() {
            return Err(name(
                "must not be empty: a name titles every output".to_string(),
            ));
        }
        if self.duration <= 0.0 {
            return Err(invalid(
                "run.duration".to_string(),
                self.duration,
                "must be > 0 s",
            ));
        }
        if self.gyro_mount == Some(Mount::Block) && self.angle_error != 0.0 {
            return Err(invalid(
                "platform.angle_error".to_string(),
                self.angle_error,
                BLOCK_MOUNT_ANGLE,
            ));
        }
        // A file's `[noise]` is checked as it is read, by these same rules;
        // a `Noise` built in code is checked here.
        if let Some(noise) = &self.noise {
            noise.check().map_err(|bad| {
                invalid(
                    format!("noise.{}[{}]", bad.key, bad.axis.letter()),
                    bad.value,
                    bad.reason,
                )
            })?;
        }
        Ok(())
    }
}
