//! The messages of protocol version 1 (`docs/protocol.md`): requests are built here, and
//! replies read into these types (unknown fields ignored).

use super::fault::Fault;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value, json};
use std::collections::BTreeMap;

/// The protocol versions this build speaks: `[min, max]`.
pub const PROTOCOL: [u32; 2] = [1, 1];

/// A plugin's `hello` reply.
#[derive(Debug, Clone, Deserialize)]
pub struct Hello {
    /// The version it picked.
    pub protocol: u32,
    /// Its name.
    pub name: String,
    /// Its version.
    pub version: String,
    /// The libraries whose behaviour results depend on, with their versions.
    #[serde(default)]
    pub libraries: BTreeMap<String, String>,
    /// Every parameter with its default.
    #[serde(default)]
    pub params: Map<String, Value>,
    /// What it can do.
    #[serde(default)]
    pub capabilities: Capabilities,
}

/// `hello.capabilities`.
#[derive(Debug, Clone, Default, Deserialize)]
pub struct Capabilities {
    /// The process may be started again after `stopped`.
    #[serde(default)]
    pub reusable: bool,
}

/// `started`.
#[derive(Debug, Clone, Deserialize)]
pub struct Started {
    /// The effective configuration.
    pub config: Map<String, Value>,
    /// The seed the plugin gave its library.
    #[serde(default)]
    pub library_seed: Value,
}

/// `points`.
#[derive(Debug, Clone, Deserialize)]
pub struct Points {
    /// One id per point.
    pub ids: Vec<u64>,
    /// The generation.
    pub points: Vec<Vec<f64>>,
}

/// `defined`.
#[derive(Debug, Clone, Deserialize)]
pub struct Defined {
    /// The problem's own name for itself.
    #[serde(default)]
    pub id: Option<String>,
    /// Its dimension.
    pub dim: usize,
    /// Lower bounds.
    pub lower: Vec<f64>,
    /// Upper bounds.
    pub upper: Vec<f64>,
    /// Its optimal value, if known.
    #[serde(default)]
    pub optimum: Option<f64>,
    /// Where, if known.
    #[serde(default)]
    pub optimum_location: Option<Vec<f64>>,
    /// The names of its quality measures.
    #[serde(default)]
    pub quality: Vec<String>,
}

/// `values`.
#[derive(Debug, Clone, Deserialize)]
pub struct Values {
    /// One per point: a finite number, or `null`.
    pub values: Vec<Option<f64>>,
    /// The indices that failed.
    #[serde(default)]
    pub failed: Vec<usize>,
    /// Quality measures per point, when asked for.
    #[serde(default)]
    pub quality: Option<Vec<BTreeMap<String, Option<f64>>>>,
}

/// Reads a reply of `phase` into `T`.
///
/// # Errors
/// A field missing or of the wrong type, as a protocol fault naming it.
pub fn read<T: DeserializeOwned>(phase: &str, reply: Value) -> Result<T, Fault> {
    serde_path_to_error::deserialize(reply).map_err(|e| {
        let path = e.path().to_string();
        Fault::protocol(phase, format!("field `{path}`: {}", e.into_inner()))
    })
}

/// `hello` for `role` (`"optimizer"` or `"problem"`).
pub fn hello(role: &str) -> Value {
    json!({
        "type": "hello",
        "protocol": PROTOCOL,
        "framework": format!("optbench {}", env!("CARGO_PKG_VERSION")),
        "role": role,
    })
}

/// Checks the version a plugin picked.
///
/// # Errors
/// A version outside [`PROTOCOL`].
pub fn check_version(hello: &Hello) -> Result<(), Fault> {
    let [min, max] = PROTOCOL;
    if (min..=max).contains(&hello.protocol) {
        Ok(())
    } else {
        Err(Fault::protocol(
            "hello",
            format!(
                "plugin speaks {}, optbench supports {min}..{max}",
                hello.protocol
            ),
        ))
    }
}

/// A value on the wire: finite, or `null`.
pub fn wire_value(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// The documented 32-bit fold of a run's seed: `(seed ^ (seed >> 32)) & 0xffffffff`, 1 if
/// that is 0 (pycma reads a seed of 0 as "use the clock").
pub fn seed32(seed: u64) -> u32 {
    match ((seed ^ (seed >> 32)) & 0xffff_ffff) as u32 {
        0 => 1,
        s => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed32_is_the_documented_fold_and_never_zero() {
        assert_eq!(seed32(0), 1);
        assert_eq!(seed32(0x0000_0001_0000_0001), 1);
        assert_eq!(seed32(0xdead_beef_0000_0000), 0xdead_beef);
        assert_eq!(seed32(0x1234_5678_9abc_def0), 0x1234_5678 ^ 0x9abc_def0);
    }

    #[test]
    fn a_version_outside_the_range_is_refused_with_both_named() {
        let h: Hello = read(
            "hello",
            json!({"type":"hello","protocol":2,"name":"x","version":"1"}),
        )
        .unwrap();
        let e = check_version(&h).unwrap_err().to_string();
        assert_eq!(
            e,
            "protocol(hello): plugin speaks 2, optbench supports 1..1"
        );
    }

    #[test]
    fn a_missing_field_is_named() {
        let e = read::<Points>("ask", json!({"type":"points","points":[[1.0]]}))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("protocol(ask): field `.`: missing field `ids`"),
            "{e}"
        );
    }
}
