//! The messages of protocol version 1 (`docs/protocol.md`): requests are built here, and
//! replies read into these types (unknown fields ignored).

use super::fault::Fault;
use optbench_core::{Domain, Form};
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value, json};
use std::collections::BTreeMap;

/// The protocol versions this build speaks: `[min, max]`.
pub const PROTOCOL: [u32; 2] = [1, 1];

/// The optional features of version 1 this build offers in `hello` (`docs/protocol.md`
/// §1): `packed` (vectors of floats as base64 of their little-endian bytes) and
/// `tell_ask` (a `tell` that also asks for the next generation).
pub const FEATURES: [&str; 2] = ["packed", "tell_ask"];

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
    /// The files it runs besides its command (its modules, paths relative to its working
    /// directory or absolute), hashed into its identity (optional).
    #[serde(default)]
    pub files: Vec<String>,
}

/// `hello.capabilities`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Deserialize)]
pub struct Capabilities {
    /// The process may be started again after `stopped`.
    #[serde(default)]
    pub reusable: bool,
    /// It reads and writes packed vectors (only when optbench offered `packed`).
    #[serde(default)]
    pub packed: bool,
    /// It answers a `tell` that carries `ask` with the next `points` (only when optbench
    /// offered `tell_ask`).
    #[serde(default)]
    pub tell_ask: bool,
    /// It answers `check{params}` with `checked` or an `error` (`invalid_params`), so
    /// bad values are refused before any run.
    #[serde(default)]
    pub check: bool,
    /// An optimiser: it asks integral values of integer variables.
    #[serde(default)]
    pub integer: bool,
    /// An optimiser: it asks valid codes of categorical variables, as unordered labels.
    #[serde(default)]
    pub categorical: bool,
    /// An optimiser: it reads constraint values in `tell`.
    #[serde(default)]
    pub constraints: bool,
    /// An optimiser: the largest number of objectives it optimises (absent: 1).
    #[serde(default)]
    pub objectives: Option<usize>,
    /// An optimiser: it is meant for noisy values.
    #[serde(default)]
    pub noise: bool,
}

impl Capabilities {
    /// What an optimiser plugin says it serves beyond one continuous, noise-free
    /// objective (none of it when it says nothing, as before these fields existed).
    pub fn serves(&self) -> optbench_core::Capabilities {
        optbench_core::Capabilities {
            integer: self.integer,
            categorical: self.categorical,
            constraints: self.constraints,
            objectives: self.objectives.unwrap_or(1).max(1),
            noise: self.noise,
        }
    }
}

/// A problem's form on the wire (`start.form`, `defined.form`): `objectives` (default
/// 1), `constraints` (default 0), `noisy` (default false).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub struct FormWire {
    /// The number of objectives, at least 1.
    #[serde(default = "one")]
    pub objectives: usize,
    /// The number of inequality constraints `g(x) <= 0`.
    #[serde(default)]
    pub constraints: usize,
    /// Whether a point's values are noisy.
    #[serde(default)]
    pub noisy: bool,
}

fn one() -> usize {
    1
}

impl From<FormWire> for Form {
    fn from(f: FormWire) -> Form {
        Form {
            objectives: f.objectives,
            constraints: f.constraints,
            noisy: f.noisy,
        }
    }
}

/// `form` as the host sends it in `start`.
pub fn form(form: &Form) -> Value {
    json!({
        "objectives": form.objectives,
        "constraints": form.constraints,
        "noisy": form.noisy,
    })
}

/// `started`.
#[derive(Debug, Clone, Deserialize)]
pub struct Started {
    /// The effective configuration.
    pub config: Map<String, Value>,
    /// The seed the plugin gave its library.
    #[serde(default)]
    pub library_seed: Value,
    /// Where that seed sits in `config` (keys from the top, e.g. `["rng"]` or
    /// `["options", "seed"]`), so configurations can be compared without it (optional).
    #[serde(default)]
    pub library_seed_at: Option<Vec<String>>,
}

/// `points`, read by [`points`].
#[derive(Debug, Clone, PartialEq)]
pub struct Points {
    /// One id per point.
    pub ids: Vec<u64>,
    /// The generation, row after row of `dim` coordinates.
    pub coords: Vec<f64>,
}

/// `points` as it comes: nested lists, or packed.
#[derive(Deserialize)]
struct PointsWire {
    ids: Vec<u64>,
    #[serde(default)]
    points: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    packed: Option<String>,
}

/// Reads a `points` reply of `phase` for a problem of `dim` coordinates: `points` (one
/// list per id) or `packed` (ids x dim floats).
///
/// # Errors
/// A missing or malformed field, both forms or neither, or a point of another
/// dimension, as a protocol fault naming it.
pub fn points(phase: &str, reply: Value, dim: usize) -> Result<Points, Fault> {
    let wire: PointsWire = read(phase, reply)?;
    let coords = match (wire.points, wire.packed) {
        (Some(rows), None) => {
            if rows.len() != wire.ids.len() {
                return Err(Fault::protocol(
                    phase,
                    format!("{} ids for {} points", wire.ids.len(), rows.len()),
                ));
            }
            if let Some((i, x)) = rows.iter().enumerate().find(|(_, x)| x.len() != dim) {
                return Err(Fault::protocol(
                    phase,
                    format!(
                        "point {i} has {} coordinates, the problem has {dim}",
                        x.len()
                    ),
                ));
            }
            rows.concat()
        }
        (None, Some(text)) => {
            let coords = unpack(&text).map_err(|e| Fault::protocol(phase, e.to_string()))?;
            if coords.len() != wire.ids.len() * dim {
                return Err(Fault::protocol(
                    phase,
                    format!(
                        "packed holds {} numbers, {} ids x {dim} coordinates are {}",
                        coords.len(),
                        wire.ids.len(),
                        wire.ids.len() * dim
                    ),
                ));
            }
            coords
        }
        (Some(_), Some(_)) => {
            return Err(Fault::protocol(phase, "both `points` and `packed`"));
        }
        (None, None) => {
            return Err(Fault::protocol(phase, "neither `points` nor `packed`"));
        }
    };
    Ok(Points {
        ids: wire.ids,
        coords,
    })
}

/// Floats in the packed form: base64 (standard alphabet, padded) of their little-endian
/// IEEE 754 bytes, 8 per float, so every bit crosses the channel.
pub fn pack(values: impl IntoIterator<Item = f64>) -> String {
    use base64::Engine as _;
    let bytes: Vec<u8> = values.into_iter().flat_map(f64::to_le_bytes).collect();
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// Why a packed string holds no floats.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnpackError {
    /// Not base64.
    #[error("packed is not base64: {0}")]
    Base64(#[from] base64::DecodeError),
    /// A length that is not a multiple of 8 bytes (the length).
    #[error("packed holds {0} bytes, not a whole number of 8-byte floats")]
    Length(usize),
}

/// The floats of a packed string.
///
/// # Errors
/// Not base64, or a length that is not a multiple of 8 bytes.
pub fn unpack(text: &str) -> Result<Vec<f64>, UnpackError> {
    use base64::Engine as _;
    let bytes = base64::engine::general_purpose::STANDARD.decode(text)?;
    if bytes.len() % 8 != 0 {
        return Err(UnpackError::Length(bytes.len()));
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect())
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
    /// Each variable's domain (`"continuous"`, `"integer"`, `{"categorical":[labels]}`);
    /// absent: every variable continuous.
    #[serde(default)]
    pub domains: Option<Vec<Domain>>,
    /// Its form (absent: one objective, no constraint, noise-free).
    #[serde(default)]
    pub form: Option<FormWire>,
}

/// `values`, read by [`values`].
#[derive(Debug, Clone, Deserialize)]
pub struct Values {
    /// One per point: a finite number, or `null`.
    #[serde(default)]
    pub values: Vec<Option<f64>>,
    /// The same, packed (a non-finite float is `null`); read into `values`.
    #[serde(default)]
    packed: Option<String>,
    /// The indices that failed.
    #[serde(default)]
    pub failed: Vec<usize>,
    /// Quality measures per point, when asked for.
    #[serde(default)]
    pub quality: Option<Vec<BTreeMap<String, Option<f64>>>>,
}

/// The vectors of a `values` reply of a problem of another form, read by [`rows`]:
/// `objectives` (m >= 2), `constraints` (k >= 1), `noise_free` (noisy), each row after
/// row, in plain lists or packed (`packed_objectives`, ...).
#[derive(Debug, Clone, Default, Deserialize)]
pub struct Vectors {
    #[serde(default)]
    objectives: Option<Vec<Value>>,
    #[serde(default)]
    packed_objectives: Option<String>,
    #[serde(default)]
    constraints: Option<Vec<Value>>,
    #[serde(default)]
    packed_constraints: Option<String>,
    #[serde(default)]
    noise_free: Option<Vec<Value>>,
    #[serde(default)]
    packed_noise_free: Option<String>,
}

/// One of the vectors of [`Vectors`], flat: `n` rows of `width` numbers (NaN for
/// `null`), from its plain or its packed field; `None` when neither is given. A row of
/// width 1 may be a number in place of a one-element list (`noise_free` of one
/// objective).
///
/// # Errors
/// Both fields, a row of another width, or another number of rows, naming the field.
fn flat(
    phase: &str,
    name: &str,
    plain: Option<Vec<Value>>,
    packed: Option<String>,
    n: usize,
    width: usize,
) -> Result<Option<Vec<f64>>, Fault> {
    let fault = |m: String| Fault::protocol(phase, m);
    let out = match (plain, packed) {
        (Some(_), Some(_)) => return Err(fault(format!("both `{name}` and `packed_{name}`"))),
        (None, None) => return Ok(None),
        (None, Some(text)) => unpack(&text).map_err(|e| fault(format!("packed_{name}: {e}")))?,
        (Some(rows), None) => {
            if rows.len() != n {
                return Err(fault(format!(
                    "`{name}` has {} rows for {n} points",
                    rows.len()
                )));
            }
            let mut out = Vec::with_capacity(n * width);
            for (i, row) in rows.iter().enumerate() {
                let cells = match row {
                    Value::Array(cells) => cells.as_slice(),
                    one if width == 1 => std::slice::from_ref(one),
                    _ => return Err(fault(format!("`{name}` row {i} is not a list"))),
                };
                if cells.len() != width {
                    return Err(fault(format!(
                        "`{name}` row {i} has {} numbers, the problem's form {width}",
                        cells.len()
                    )));
                }
                for c in cells {
                    out.push(match c {
                        Value::Null => f64::NAN,
                        v => v.as_f64().ok_or_else(|| {
                            fault(format!("`{name}` row {i}: {v} is not a number or null"))
                        })?,
                    });
                }
            }
            out
        }
    };
    if out.len() != n * width {
        return Err(fault(format!(
            "packed_{name} holds {} numbers, {n} points x {width} are {}",
            out.len(),
            n * width
        )));
    }
    Ok(Some(out))
}

/// The rows of a `values` reply for `n` points of `form`, flat, each `None` when absent:
/// objectives (rows of m, for m >= 2), constraints (rows of k), noise-free objectives
/// (rows of m).
pub type Rows = (Option<Vec<f64>>, Option<Vec<f64>>, Option<Vec<f64>>);

/// Reads the vectors of a `values` reply of `phase` for `n` points of `form`; a vector
/// the form needs and the reply lacks is a fault, one it does not need is ignored.
///
/// # Errors
/// A malformed or missing vector, as a protocol fault naming it.
pub fn rows(phase: &str, reply: &Value, n: usize, form: &Form) -> Result<Rows, Fault> {
    let v: Vectors = read(phase, reply.clone())?;
    let (m, k) = (form.objectives, form.constraints);
    let objectives = if m > 1 {
        flat(phase, "objectives", v.objectives, v.packed_objectives, n, m)?
    } else {
        None
    };
    let constraints = if k > 0 {
        flat(
            phase,
            "constraints",
            v.constraints,
            v.packed_constraints,
            n,
            k,
        )?
    } else {
        None
    };
    let noise_free = if form.noisy {
        flat(phase, "noise_free", v.noise_free, v.packed_noise_free, n, m)?
    } else {
        None
    };
    for (name, needed, got) in [
        ("objectives", m > 1, objectives.is_some()),
        ("constraints", k > 0, constraints.is_some()),
        ("noise_free", form.noisy, noise_free.is_some()),
    ] {
        if needed && !got {
            return Err(Fault::protocol(
                phase,
                format!("no `{name}`, which the problem's form needs"),
            ));
        }
    }
    Ok((objectives, constraints, noise_free))
}

/// Reads a `values` reply of `phase`: `values`, or `packed` in its place.
///
/// # Errors
/// A missing or malformed field, or both forms, as a protocol fault naming it.
pub fn values(phase: &str, reply: Value) -> Result<Values, Fault> {
    let has_values = reply.get("values").is_some();
    let mut v: Values = read(phase, reply)?;
    match (has_values, v.packed.take()) {
        (true, Some(_)) => Err(Fault::protocol(phase, "both `values` and `packed`")),
        (false, None) => Err(Fault::protocol(phase, "neither `values` nor `packed`")),
        (true, None) => Ok(v),
        (false, Some(text)) => {
            let floats = unpack(&text).map_err(|e| Fault::protocol(phase, e.to_string()))?;
            v.values = floats
                .into_iter()
                .map(|x| x.is_finite().then_some(x))
                .collect();
            Ok(v)
        }
    }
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

/// `hello` for `role` (`"optimizer"` or `"problem"`), offering `features` (some of
/// [`FEATURES`]).
pub fn hello(role: &str, features: &[String]) -> Value {
    json!({
        "type": "hello",
        "protocol": PROTOCOL,
        "framework": format!("optbench {}", env!("CARGO_PKG_VERSION")),
        "role": role,
        "features": features,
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

/// Puts rows of `width` numbers (`flat`, row after row) into `message` as `name` (lists
/// of numbers or `null`), or as `packed_<name>` when `packed`.
pub fn put_rows(message: &mut Value, name: &str, flat: &[f64], width: usize, packed: bool) {
    if packed {
        message[format!("packed_{name}")] = json!(pack(flat.iter().copied()));
    } else {
        message[name] = flat
            .chunks_exact(width)
            .map(|row| row.iter().map(|v| wire_value(*v)).collect::<Value>())
            .collect();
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
        let e = points("ask", json!({"type":"points","points":[[1.0]]}), 1)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("protocol(ask): field `.`: missing field `ids`"),
            "{e}"
        );
    }

    #[test]
    fn packed_is_base64_of_little_endian_bytes() {
        // 1.0 is 0x3ff0000000000000: bytes 00 00 00 00 00 00 f0 3f, "AAAAAAAA8D8=" in
        // base64 (RFC 4648, checked with Python's base64.b64encode(struct.pack("<d", 1))).
        assert_eq!(pack([1.0]), "AAAAAAAA8D8=");
        // -2.5 is 0xc004000000000000.
        assert_eq!(pack([1.0, -2.5]), "AAAAAAAA8D8AAAAAAAAEwA==");
        let odd = [0.1, -0.0, f64::MIN_POSITIVE / 3.0, f64::MAX, f64::NAN];
        let back = unpack(&pack(odd)).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back), bits(&odd));
        assert_eq!(unpack("AAAA").unwrap_err(), UnpackError::Length(3));
        assert!(matches!(unpack("not base64!"), Err(UnpackError::Base64(_))));
    }

    #[test]
    fn packed_and_nested_points_read_alike_and_shapes_are_checked() {
        let nested = json!({"type":"points","ids":[4,5],"points":[[1.0,-2.5],[0.5,3.0]]});
        let packed = json!({"type":"points","ids":[4,5],"packed":pack([1.0,-2.5,0.5,3.0])});
        let a = points("ask", nested, 2).unwrap();
        assert_eq!(a, points("ask", packed.clone(), 2).unwrap());
        assert_eq!(a.coords, [1.0, -2.5, 0.5, 3.0]);
        let e = points("ask", packed, 3).unwrap_err().to_string();
        assert!(
            e.contains("packed holds 4 numbers, 2 ids x 3 coordinates are 6"),
            "{e}"
        );
        let both = json!({"type":"points","ids":[],"points":[],"packed":""});
        assert!(
            points("ask", both, 2)
                .unwrap_err()
                .to_string()
                .contains("both")
        );
        let short = json!({"type":"points","ids":[0],"points":[[1.0]]});
        let e = points("ask", short, 2).unwrap_err().to_string();
        assert!(
            e.contains("point 0 has 1 coordinates, the problem has 2"),
            "{e}"
        );
    }

    #[test]
    fn rows_of_a_typed_reply_are_read_plain_or_packed_and_their_shapes_checked() {
        let form = Form {
            objectives: 2,
            constraints: 1,
            noisy: true,
        };
        let plain = json!({"type":"values","values":[1.0,null],
            "objectives":[[1.0,2.0],[null,3.0]],"constraints":[[-1.0],[0.5]],
            "noise_free":[[0.5,1.5],[2.0,2.5]]});
        let (o, c, n) = rows("evaluate", &plain, 2, &form).unwrap();
        let bits = |v: Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(o.unwrap()), bits(vec![1.0, 2.0, f64::NAN, 3.0]));
        assert_eq!(c.unwrap(), [-1.0, 0.5]);
        assert_eq!(n.unwrap(), [0.5, 1.5, 2.0, 2.5]);
        let packed = json!({"type":"values","packed":pack([1.0, 4.0]),
            "packed_objectives":pack([1.0, 2.0, 4.0, 3.0]),"packed_constraints":pack([-1.0, 0.5]),
            "packed_noise_free":pack([0.5, 1.5, 2.0, 2.5])});
        let (o, c, _) = rows("evaluate", &packed, 2, &form).unwrap();
        assert_eq!(
            (o.unwrap(), c.unwrap()),
            (vec![1.0, 2.0, 4.0, 3.0], vec![-1.0, 0.5])
        );
        let short = json!({"type":"values","values":[1.0],"objectives":[[1.0]],
            "constraints":[[0.0]],"noise_free":[[1.0,1.0]]});
        let e = rows("evaluate", &short, 1, &form).unwrap_err().to_string();
        assert!(
            e.contains("`objectives` row 0 has 1 numbers, the problem's form 2"),
            "{e}"
        );
        let missing = json!({"type":"values","values":[1.0],"objectives":[[1.0,2.0]]});
        let e = rows("evaluate", &missing, 1, &form)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no `constraints`, which the problem's form needs"),
            "{e}"
        );
        // One objective with noise: a row of width 1 may be its number.
        let one = Form {
            objectives: 1,
            constraints: 0,
            noisy: true,
        };
        let r = json!({"type":"values","values":[1.0],"noise_free":[0.75]});
        assert_eq!(rows("evaluate", &r, 1, &one).unwrap().2.unwrap(), [0.75]);
    }

    #[test]
    fn capabilities_absent_serve_nothing_more() {
        let h: Hello = read(
            "hello",
            json!({"type":"hello","protocol":1,"name":"x","version":"1",
                "capabilities":{"reusable":true}}),
        )
        .unwrap();
        assert_eq!(
            h.capabilities.serves(),
            optbench_core::Capabilities::default()
        );
        let h: Hello = read(
            "hello",
            json!({"type":"hello","protocol":1,"name":"x","version":"1",
                "capabilities":{"integer":true,"constraints":true,"objectives":2}}),
        )
        .unwrap();
        let c = h.capabilities.serves();
        assert!(c.integer && c.constraints && !c.categorical && !c.noise);
        assert_eq!(c.objectives, 2);
    }

    #[test]
    fn packed_values_map_non_finite_floats_to_null() {
        let r = json!({"type":"values","packed":pack([2.5, f64::NAN, f64::INFINITY]),"failed":[1]});
        let v = values("evaluate", r).unwrap();
        assert_eq!(v.values, [Some(2.5), None, None]);
        assert_eq!(v.failed, [1]);
        let plain = values("evaluate", json!({"type":"values","values":[1.0,null]})).unwrap();
        assert_eq!(plain.values, [Some(1.0), None]);
        let none = values("evaluate", json!({"type":"values"})).unwrap_err();
        assert!(none.to_string().contains("neither"), "{none}");
    }
}
