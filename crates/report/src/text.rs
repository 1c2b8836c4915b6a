//! Text conventions of the report: safe file-name stems and number formats.

use std::collections::BTreeSet;

/// The longest file-name stem derived from a label, in bytes (file systems allow 255).
pub(crate) const MAX_STEM: usize = 64;

/// Bounds a stem made from `label` (ASCII already): kept as it is up to [`MAX_STEM`]
/// bytes; a longer one becomes its first 47 bytes, `-` and 16 hex digits of the stable
/// hash of the whole label (the one seeds derive from), so two long labels that share their start still get
/// different names. The full label stays in the chart's title and alt text.
pub(crate) fn bounded(stem: String, label: &str) -> String {
    if stem.len() <= MAX_STEM {
        return stem;
    }
    let hash = optbench_store::hash::stable_hash(label.as_bytes());
    let head: String = stem.chars().take(MAX_STEM - 17).collect();
    format!("{head}-{hash:016x}")
}

/// Turns labels into distinct file-name stems: ASCII letters, digits, `-` and `.` kept,
/// everything else `_` (`"rastrigin?dim=10"` -> `"rastrigin_dim_10"`), bounded by
/// [`bounded`]; a stem already handed out gets a `-2`, `-3`, ... suffix.
#[derive(Debug, Default)]
pub(crate) struct Slugs {
    used: BTreeSet<String>,
}

impl Slugs {
    /// A fresh stem for `label`.
    pub(crate) fn make(&mut self, label: &str) -> String {
        let base: String = label
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' || c == '.' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let base = if base.is_empty() {
            "_".to_owned()
        } else {
            bounded(base, label)
        };
        let mut stem = base.clone();
        let mut i = 2;
        while !self.used.insert(stem.clone()) {
            stem = format!("{base}-{i}");
            i += 1;
        }
        stem
    }
}

/// Formats a number for tables and data files: shortest round-trip digits, in exponent
/// form outside [1e-4, 1e15); `inf` for infinity, empty for NaN (a CSV cell's "no value").
///
/// ```
/// use optbench_report::tools::num;
/// assert_eq!(num(0.1), "0.1");
/// assert_eq!(num(1e-10), "1e-10");
/// assert_eq!(num(f64::NEG_INFINITY), "-inf");
/// assert_eq!(num(f64::NAN), "");
/// ```
pub fn num(x: f64) -> String {
    if x.is_nan() {
        String::new()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else if x == 0.0 || (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Formats a number for reading, as the report's tables and sentences show it: 4
/// significant digits (`0.07912`, `1.235e-7`, `12350`), trailing zeros dropped; infinity
/// and NaN as [`num`] writes them.
///
/// ```
/// use optbench_report::tools::short;
/// assert_eq!(short(0.079123), "0.07912");
/// assert_eq!(short(1.23456e-7), "1.235e-7");
/// assert_eq!(short(12345.0), "12345");
/// assert_eq!(short(2.0), "2");
/// ```
pub fn short(x: f64) -> String {
    if !x.is_finite() {
        return num(x);
    }
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_are_safe_and_distinct() {
        let mut s = Slugs::default();
        assert_eq!(s.make("rastrigin?dim=10"), "rastrigin_dim_10");
        assert_eq!(s.make("rastrigin_dim_10"), "rastrigin_dim_10-2");
        assert_eq!(s.make("path@s2"), "path_s2");
        assert_eq!(s.make("../x"), ".._x");
    }

    #[test]
    fn long_labels_give_short_distinct_stems() {
        let mut s = Slugs::default();
        let long = |tail: &str| format!("path?scenario=random&{}{tail}", "circles=3&".repeat(30));
        let (a, b) = (s.make(&long("x")), s.make(&long("y")));
        assert_eq!(a.len(), MAX_STEM);
        assert_eq!(b.len(), MAX_STEM);
        assert_ne!(a, b);
        assert!(a.starts_with("path_scenario_random_circles_3_"), "{a}");
        let h = optbench_store::hash::stable_hash(long("x").as_bytes());
        assert!(a.ends_with(&format!("-{h:016x}")), "{a}");
        assert_eq!(s.make("sphere"), "sphere");
    }

    #[test]
    fn number_formats() {
        assert_eq!(num(0.1), "0.1");
        assert_eq!(num(1e-10), "1e-10");
        assert_eq!(num(f64::INFINITY), "inf");
        assert_eq!(num(f64::NAN), "");
        assert_eq!(short(0.079123), "0.07912");
        assert_eq!(short(12345.0), "12345");
        assert_eq!(short(1.23456e-7), "1.235e-7");
        assert_eq!(short(2.0), "2");
    }
}
