//! Serde helpers for numbers that may be non-finite (feature `serde`).
//!
//! JSON has no NaN or infinity (serde_json writes them as `null` and cannot read that
//! back into an `f64`), yet a downstream metric can be `inf` (a controller that never
//! settles) and a sweep curve holds `+inf` where the objective is undefined. With these
//! helpers a finite number is written as a number and a non-finite one as the string
//! `"inf"`, `"-inf"` or `"NaN"`; both read back to the same value. Use them with
//! `#[serde(with = "optbench_core::serde_float::number")]` (an `f64`), `pair` (an
//! `(f64, f64)`), `pairs` (a `Vec<(f64, f64)>`) or `extent` (`((f64, f64), (f64, f64))`).
//!
//! ```
//! #[derive(serde::Serialize, serde::Deserialize)]
//! struct Metric {
//!     #[serde(with = "optbench_core::serde_float::number")]
//!     value: f64,
//! }
//! let text = serde_json::to_string(&Metric { value: f64::INFINITY }).unwrap();
//! assert_eq!(text, r#"{"value":"inf"}"#);
//! let back: Metric = serde_json::from_str(&text).unwrap();
//! assert_eq!(back.value, f64::INFINITY);
//! ```

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// An `f64` that serialises non-finite values as text.
#[derive(Debug, Clone, Copy)]
struct F(f64);

impl Serialize for F {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f64(v)
        } else if v.is_nan() {
            s.serialize_str("NaN")
        } else if v > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }
}

struct FVisitor;

impl Visitor<'_> for FVisitor {
    type Value = F;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(r#"a number, "inf", "-inf" or "NaN""#)
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<F, E> {
        Ok(F(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<F, E> {
        Ok(F(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<F, E> {
        Ok(F(v as f64))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<F, E> {
        match v {
            "inf" => Ok(F(f64::INFINITY)),
            "-inf" => Ok(F(f64::NEG_INFINITY)),
            "NaN" => Ok(F(f64::NAN)),
            other => Err(E::invalid_value(de::Unexpected::Str(other), &self)),
        }
    }
}

impl<'de> Deserialize<'de> for F {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(FVisitor)
    }
}

/// An `f64`.
pub mod number {
    use super::*;

    /// Writes `v` (non-finite as text).
    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        F(*v).serialize(s)
    }

    /// Reads a number or `"inf"`, `"-inf"`, `"NaN"`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        F::deserialize(d).map(|f| f.0)
    }
}

/// An `(f64, f64)`, as a two-element array.
pub mod pair {
    use super::*;

    /// Writes `v` (non-finite as text).
    pub fn serialize<S: Serializer>(v: &(f64, f64), s: S) -> Result<S::Ok, S::Error> {
        (F(v.0), F(v.1)).serialize(s)
    }

    /// Reads what [`serialize`] wrote.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<(f64, f64), D::Error> {
        <(F, F)>::deserialize(d).map(|(a, b)| (a.0, b.0))
    }
}

/// A `Vec<(f64, f64)>`, as an array of two-element arrays.
pub mod pairs {
    use super::*;

    /// Writes `v` (non-finite as text).
    pub fn serialize<S: Serializer>(v: &[(f64, f64)], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|&(a, b)| (F(a), F(b))))
    }

    /// Reads what [`serialize`] wrote.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<(f64, f64)>, D::Error> {
        Vec::<(F, F)>::deserialize(d).map(|v| v.into_iter().map(|(a, b)| (a.0, b.0)).collect())
    }
}

/// A `((f64, f64), (f64, f64))` (a figure's extent).
pub mod extent {
    use super::*;

    type Extent = ((f64, f64), (f64, f64));

    /// Writes `v` (non-finite as text).
    pub fn serialize<S: Serializer>(v: &Extent, s: S) -> Result<S::Ok, S::Error> {
        ((F(v.0.0), F(v.0.1)), (F(v.1.0), F(v.1.1))).serialize(s)
    }

    /// Reads what [`serialize`] wrote.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Extent, D::Error> {
        <((F, F), (F, F))>::deserialize(d).map(|((a, b), (c, e))| ((a.0, b.0), (c.0, e.0)))
    }
}

#[cfg(test)]
mod tests {
    use crate::{Figure, Measure, Series, Shape, Verdict};

    #[test]
    fn every_value_survives_the_json_round_trip_bit_for_bit() {
        let odd = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.1 + 0.2,
            -0.0,
            1e-310,
            f64::MAX,
        ];
        let verdict = Verdict {
            passed: false,
            metrics: odd.iter().map(|&v| Measure::new("m", v)).collect(),
            failures: vec!["settling".into()],
            series: vec![Series {
                chart: "x".into(),
                label: "actual".into(),
                unit: "m".into(),
                points: odd.iter().map(|&v| (v, -v)).collect(),
            }],
            headline: vec!["m".into()],
        };
        let text = serde_json::to_string(&verdict).unwrap();
        let back: Verdict = serde_json::from_str(&text).unwrap();
        let bits = |v: &Verdict| -> Vec<u64> {
            v.metrics
                .iter()
                .map(|m| m.value)
                .chain(v.series[0].points.iter().flat_map(|p| [p.0, p.1]))
                .map(f64::to_bits)
                .collect()
        };
        assert_eq!(bits(&back), bits(&verdict));
        // NaN is not equal to itself: check it apart.
        let nan: Measure = serde_json::from_str(r#"{"name":"m","value":"NaN"}"#).unwrap();
        assert!(nan.value.is_nan());
        assert!(serde_json::from_str::<Measure>(r#"{"name":"m","value":"infinity"}"#).is_err());
    }

    #[test]
    fn units_and_headlines_are_optional_in_json() {
        // A record written before units: no `unit`, no `headline`.
        let old: Verdict = serde_json::from_str(
            r#"{"passed":true,"metrics":[{"name":"m","value":1.5}],"failures":[],"series":[]}"#,
        )
        .unwrap();
        assert_eq!(old.metrics, [Measure::new("m", 1.5)]);
        assert!(old.headline.is_empty());
        // Empty ones are left out; set ones kept.
        assert_eq!(
            serde_json::to_string(&old).unwrap(),
            r#"{"passed":true,"metrics":[{"name":"m","value":1.5}],"failures":[],"series":[]}"#
        );
        let with = Verdict {
            metrics: vec![Measure::with_unit("peak_force", 2.0, "N")],
            headline: vec!["peak_force".into()],
            ..old
        };
        assert_eq!(
            serde_json::to_string(&with).unwrap(),
            r#"{"passed":true,"metrics":[{"name":"peak_force","value":2.0,"unit":"N"}],"failures":[],"series":[],"headline":["peak_force"]}"#
        );
    }

    #[test]
    fn figures_round_trip_with_a_tag_per_shape() {
        let fig = Figure {
            title: "t".into(),
            axes: ("x".into(), "y".into()),
            extent: ((0.0, 1.0), (-1.0, f64::INFINITY)),
            shapes: vec![
                Shape::Line {
                    label: "path".into(),
                    points: vec![(0.0, 0.5)],
                },
                Shape::Points {
                    label: "goal".into(),
                    points: vec![(1.0, 1.0)],
                },
                Shape::Circle {
                    label: "o".into(),
                    centre: (0.5, 0.5),
                    radius: 0.25,
                },
                Shape::Rect {
                    label: "w".into(),
                    min: (0.0, 0.0),
                    max: (0.1, 0.2),
                },
            ],
        };
        let text = serde_json::to_string(&fig).unwrap();
        assert!(text.contains(r#""shape":"circle""#), "{text}");
        assert_eq!(serde_json::from_str::<Figure>(&text).unwrap(), fig);
    }
}
