//! Specifications of a plugin: `id[@preset][?key=value&...]`.

use crate::error::{Error, Result};
use serde_json::{Map, Value};

/// What an experiment names: a plugin id, an optional preset and parameter overrides.
///
/// ```
/// use optbench::registry::Spec;
/// let s: Spec = "coa@paper?motion_coeff=2&variant=paper_text".parse().unwrap();
/// assert_eq!(s.id, "coa");
/// assert_eq!(s.preset.as_deref(), Some("paper"));
/// assert_eq!(s.params["motion_coeff"], 2);
/// assert_eq!(s.label(), "coa@paper?motion_coeff=2&variant=paper_text");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// The registered id.
    pub id: String,
    /// A named preset of the plugin.
    pub preset: Option<String>,
    /// Overrides, applied after the preset.
    pub params: Map<String, Value>,
}

impl Spec {
    /// Splits `id@preset` and takes `params` as the overrides.
    pub fn new(id_and_preset: &str, params: Map<String, Value>) -> Result<Self> {
        let (id, preset) = match id_and_preset.split_once('@') {
            Some((id, p)) => (id, Some(p.to_owned())),
            None => (id_and_preset, None),
        };
        let valid = |s: &str| {
            !s.is_empty()
                && s.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c))
        };
        if !valid(id) || preset.as_deref().is_some_and(|p| !valid(p)) {
            return Err(Error::Spec(format!(
                "`{id_and_preset}` is not of the form id or id@preset \
                 (letters, digits, `_`, `-`, `.`)"
            )));
        }
        Ok(Spec {
            id: id.to_owned(),
            preset,
            params,
        })
    }

    /// The normalised label: `id[@preset][?k=v&...]`, keys sorted, strings bare, other
    /// values as compact JSON. Used in records and in seed derivation.
    pub fn label(&self) -> String {
        let mut s = self.id.clone();
        if let Some(p) = &self.preset {
            s.push('@');
            s.push_str(p);
        }
        for (i, (k, v)) in self.params.iter().enumerate() {
            s.push(if i == 0 { '?' } else { '&' });
            s.push_str(k);
            s.push('=');
            match v {
                Value::String(t) => s.push_str(t),
                other => s.push_str(&other.to_string()),
            }
        }
        s
    }
}

/// Why `v` cannot be a parameter value, if it cannot: parameters are TOML values (an
/// experiment file writes them), so an integer beyond TOML's `i64` and JSON's `null`
/// (anywhere inside an array or object too) have no place.
fn unrepresentable(v: &Value) -> Option<String> {
    match v {
        Value::Null => Some(
            "null is not a value; allowed: a number, a string, a boolean, an array or a table"
                .into(),
        ),
        Value::Number(n) if n.is_u64() && n.as_i64().is_none() => Some(format!(
            "{n} is too large; integers are from {} to {}",
            i64::MIN,
            i64::MAX
        )),
        Value::Array(a) => a.iter().find_map(unrepresentable),
        Value::Object(m) => m.values().find_map(unrepresentable),
        _ => None,
    }
}

impl std::str::FromStr for Spec {
    type Err = Error;

    /// Parses `id[@preset][?key=value&...]`; a value is read as JSON when it parses as
    /// JSON (`2`, `true`, `[1,2]`), else as a string. A key given twice, a number that
    /// is not finite (`nan`, `inf`), an integer beyond `i64` (TOML's integers) and `null`
    /// are errors naming the key and the specification.
    fn from_str(s: &str) -> Result<Self> {
        let (head, query) = match s.split_once('?') {
            Some((h, q)) => (h, Some(q)),
            None => (s, None),
        };
        let mut params = Map::new();
        for pair in query.into_iter().flat_map(|q| q.split('&')) {
            let (k, v) = pair.split_once('=').ok_or_else(|| {
                Error::Spec(format!("`{pair}` in `{s}` is not of the form key=value"))
            })?;
            let value = match serde_json::from_str(v) {
                Ok(value) => value,
                Err(_) => match v.parse::<f64>() {
                    Ok(x) => super::finite_json(k, x)?,
                    Err(_) => Value::String(v.to_owned()),
                },
            };
            if let Some(why) = unrepresentable(&value) {
                return Err(Error::Spec(format!("`{k}` = {v} in `{s}`: {why}")));
            }
            if params.insert(k.to_owned(), value).is_some() {
                return Err(Error::Spec(format!(
                    "`{k}` is given twice in `{s}`; give each parameter once"
                )));
            }
        }
        Spec::new(head, params)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_toml_cannot_hold_name_the_key_and_the_spec() {
        for (text, key) in [
            ("ga?pop_size=9223372036854775808", "pop_size"),
            ("sphere?dim=18446744073709551615", "dim"),
            ("sphere?dim=2&lower=[1,18446744073709551615]", "lower"),
            ("ga?pop_size=null", "pop_size"),
            ("ga?x={\"a\":null}", "x"),
        ] {
            let e = text.parse::<Spec>().unwrap_err().to_string();
            assert!(e.contains(&format!("`{key}`")), "{e}");
            assert!(e.contains(&format!("`{text}`")), "{e}");
        }
        assert!("ga?pop_size=9223372036854775807".parse::<Spec>().is_ok());
        assert!("ga?pop_size=-9223372036854775808".parse::<Spec>().is_ok());
    }
}
