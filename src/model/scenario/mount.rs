//! The `mount` of a scenario's `[gyroscopes]` table (issue 18): where the
//! gyros sit, `"block"` (turning with the accelerometers, a rotary
//! strapdown INS) or `"platform"` (fixed in P), read as a
//! [`Mount`](crate::model::gyro::Mount) with a message that names the key
//! and the value otherwise.
//!
//! ```toml
//! [gyroscopes]
//! mount = "block"        # or "platform" (fixed in P); "block" wants angle_error = 0
//! bias = [4.8e-6, 0.0, 0.0]      # G0x, G0y, G0z in rad/s (1 deg/h = 4.848e-6 rad/s)
//! scale = [1.0e-4, 0.0, 0.0]     # G1x, G1y, G1z
//! nonorthogonality = { xy = 5.0e-5, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }  # rad
//! ```

use serde::de::{DeserializeSeed, Visitor};

use crate::model::gyro::Mount;

/// Every mount, by its name in a scenario file.
const MOUNTS: [Mount; 2] = [Mount::Block, Mount::Platform];

/// The mount of the key named by the string (`gyroscopes.mount`).
pub(super) struct MountOf(pub(super) String);

impl MountOf {
    fn unknown<E: serde::de::Error>(&self, shown: &str) -> E {
        let names: Vec<String> = MOUNTS.iter().map(|m| format!("\"{}\"", m.name())).collect();
        E::custom(format!(
            "`{}` = {shown}: unknown mount, expected {} (the gyros turning with the block, or fixed in the instrument frame)",
            self.0,
            names.join(" or ")
        ))
    }
}

impl<'de> DeserializeSeed<'de> for MountOf {
    type Value = Mount;

    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Mount, D::Error> {
        // Any value, so that a number or a table is shown as it is written.
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for MountOf {
    type Value = Mount;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "\"block\" or \"platform\" for `{}`", self.0)
    }

    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Mount, E> {
        MOUNTS
            .into_iter()
            .find(|m| m.name() == v)
            .ok_or_else(|| self.unknown(&format!("{v:?}")))
    }

    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Mount, E> {
        Err(self.unknown(&v.to_string()))
    }

    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Mount, E> {
        Err(self.unknown(&v.to_string()))
    }

    fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<Mount, E> {
        Err(self.unknown(&v.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    struct Table {
        #[serde(deserialize_with = "mount")]
        mount: Mount,
    }

    fn mount<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Mount, D::Error> {
        MountOf("gyroscopes.mount".to_string()).deserialize(d)
    }

    fn read(text: &str) -> Result<Mount, String> {
        toml::from_str::<Table>(text)
            .map(|t| t.mount)
            .map_err(|e| e.message().to_string())
    }

    #[test]
    fn a_mount_is_one_of_its_names() {
        assert_eq!(read("mount = 'block'"), Ok(Mount::Block));
        assert_eq!(read("mount = 'platform'"), Ok(Mount::Platform));
        let expected = "expected \"block\" or \"platform\" (the gyros turning with the block, or fixed in the instrument frame)";
        assert_eq!(
            read("mount = 'gimbal'"),
            Err(format!(
                "`gyroscopes.mount` = \"gimbal\": unknown mount, {expected}"
            ))
        );
        assert_eq!(
            read("mount = 1"),
            Err(format!("`gyroscopes.mount` = 1: unknown mount, {expected}"))
        );
        // Case matters, as for every name of the file.
        assert!(read("mount = 'Block'").is_err());
    }
}
