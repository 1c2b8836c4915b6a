//! Descriptive statistics of one sample.

use serde::Serialize;

/// Order statistics, mean and standard deviation of a sample (lower is better).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Sample size.
    pub n: usize,
    /// The smallest value.
    pub best: f64,
    /// First quartile.
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
    /// The largest value.
    pub worst: f64,
    /// Arithmetic mean (`+inf` if any value is `+inf`).
    pub mean: f64,
    /// Sample standard deviation (divisor n - 1); `None` for n = 1 or when a value is
    /// infinite.
    pub sd: Option<f64>,
}

/// The [`Summary`] of `values`, or `None` if it is empty. Quartiles as [`quantile`].
///
/// ```
/// let s = optbench_stats::summarize(&[4.0, 1.0, 3.0, 2.0]).unwrap();
/// assert_eq!((s.best, s.median, s.worst, s.mean), (1.0, 2.5, 4.0, 2.5));
/// assert_eq!((s.q1, s.q3), (1.75, 3.25));
/// ```
pub fn summarize(values: &[f64]) -> Option<Summary> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    let mean = sorted.iter().sum::<f64>() / n as f64;
    let sd = (n > 1 && mean.is_finite()).then(|| {
        let ss: f64 = sorted.iter().map(|v| (v - mean).powi(2)).sum();
        (ss / (n - 1) as f64).sqrt()
    });
    Some(Summary {
        n,
        best: sorted[0],
        q1: quantile(&sorted, 0.25),
        median: quantile(&sorted, 0.5),
        q3: quantile(&sorted, 0.75),
        worst: sorted[n - 1],
        mean,
        sd,
    })
}

/// The `p`-quantile of an ascending, non-empty sample by linear interpolation between order
/// statistics (Hyndman and Fan's type 7, the default of R and NumPy): position
/// `h = (n - 1) p`, value `x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])`.
/// Infinite values are handled (the quantile is infinite when it interpolates towards one).
/// `p` is clamped to [0, 1]; an empty sample gives NaN.
///
/// ```
/// assert_eq!(optbench_stats::quantile(&[1.0, 2.0, 4.0], 0.75), 3.0);
/// ```
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * p.clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let w = h - lo as f64;
    let a = sorted[lo];
    if w == 0.0 || lo + 1 >= sorted.len() {
        return a;
    }
    let b = sorted[lo + 1];
    if a == b { a } else { a + w * (b - a) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn hand_computed_summary() {
        // values 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares 32, sd = sqrt(32/7).
        let s = summarize(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_relative_eq!(s.mean, 5.0);
        assert_relative_eq!(s.sd.unwrap(), (32.0f64 / 7.0).sqrt());
        assert_relative_eq!(s.median, 4.5);
        // type 7: h = 7 * 0.25 = 1.75 -> 4 + 0.75 * 0 = 4; h = 5.25 -> 5 + 0.25 * 2 = 5.5
        assert_relative_eq!(s.q1, 4.0);
        assert_relative_eq!(s.q3, 5.5);
    }

    #[test]
    fn infinite_values_and_small_samples() {
        let s = summarize(&[1.0, f64::INFINITY, 3.0]).unwrap();
        assert_eq!(s.worst, f64::INFINITY);
        assert_eq!(s.median, 3.0);
        assert_eq!(s.q3, f64::INFINITY);
        assert_eq!(s.mean, f64::INFINITY);
        assert_eq!(s.sd, None);
        assert_eq!(summarize(&[2.0]).unwrap().sd, None);
        assert!(summarize(&[]).is_none());
        assert!(quantile(&[], 0.5).is_nan());
    }
}
