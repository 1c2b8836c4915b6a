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
    /// Arithmetic mean (`+inf` if any value is `+inf`), from a compensated sum.
    pub mean: f64,
    /// Sample standard deviation (divisor n - 1); `None` for n = 1 or when a value is
    /// infinite.
    pub sd: Option<f64>,
}

/// The [`Summary`] of `values`, or `None` if it is empty. Quartiles as [`quantile`].
///
/// The mean is Neumaier's compensated sum divided by n; the standard deviation comes from
/// the corrected two-pass sum of squares `sum (d - m)^2 - (sum (d - m))^2 / n` of the
/// deviations d from the sample's middle order statistic about their mean m (all sums
/// compensated), so that it stays within an ulp or two when the spread is far below the
/// rounding of the mean (n - 1 equal values and one an ulp above: `ulp / sqrt n`).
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
    let sorted = ascending(values);
    let n = sorted.len();
    let mean = if sorted[n - 1].is_finite() {
        compensated_sum(sorted.iter().copied()) / n as f64
    } else {
        f64::INFINITY
    };
    let sd = (n > 1 && mean.is_finite()).then(|| {
        // The corrected two-pass algorithm (Chan, Golub and LeVeque 1983, eq. 1.7) on the
        // deviations from the middle order statistic, a value of the sample: those are
        // exact (Sterbenz) for every value within a factor 2 of it, so the rounding of the
        // mean cannot enter (shifting by the rounded mean itself lost up to 10 ulps when
        // it fell an ulp off the sample's values). The second term removes the error of
        // the rounded mean of the deviations; every sum is compensated.
        let shift = sorted[n / 2];
        let dev_mean = compensated_sum(sorted.iter().map(|v| v - shift)) / n as f64;
        let ss = compensated_sum(sorted.iter().map(|v| (v - shift - dev_mean).powi(2)));
        let drift = compensated_sum(sorted.iter().map(|v| v - shift - dev_mean));
        ((ss - drift * drift / n as f64).max(0.0) / (n - 1) as f64).sqrt()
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

/// The median of `values` (in any order): [`quantile`] at 0.5 of the sorted values, the
/// mean of the two middle ones for an even count; `None` if it is empty.
///
/// ```
/// assert_eq!(optbench_stats::median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
/// assert_eq!(optbench_stats::median(&[3.0, 1.0, 2.0]), Some(2.0));
/// assert_eq!(optbench_stats::median(&[]), None);
/// ```
pub fn median(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| quantile(&ascending(values), 0.5))
}

/// `values` sorted ascending (NaN last).
fn ascending(values: &[f64]) -> Vec<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted
}

/// Neumaier's (1974) compensated sum: Kahan's, also exact when an addend is larger than the
/// running sum. Finite addends only.
fn compensated_sum(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut compensation) = (0.0f64, 0.0f64);
    for v in values {
        let t = sum + v;
        compensation += if sum.abs() >= v.abs() {
            (sum - t) + v
        } else {
            (v - t) + sum
        };
        sum = t;
    }
    sum + compensation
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
    fn sd_is_exact_below_the_rounding_of_the_mean() {
        // 29 copies of 0.0791201617794 and one of the next double up (0.07912016177940001):
        // the exact sample sd of these doubles is ulp / sqrt(30) = 2.533725810203382e-18
        // (Python 3.11.7, statistics.stdev, which sums exactly in fractions; also the
        // square root at 200 bits with mpmath 1.4.1 of the exact Fraction variance).
        // The plain two-pass formula gives ulp / sqrt(29) (NumPy: 1.3877787807814457e-17
        // with a naive mean).
        let x = 0.0791201617794f64;
        let mut v = vec![x; 29];
        v.push(f64::from_bits(x.to_bits() + 1));
        let s = summarize(&v).unwrap();
        assert_eq!(s.sd, Some(2.533725810203382e-18));
        // 1e9 + 0.1, ..., 1e9 + 0.4 (as doubles): exact sd 0.129099414093878 (the same
        // exact computation; np.std(ddof=1) gives 0.1290994140939514).
        let s = summarize(&[1e9 + 0.1, 1e9 + 0.2, 1e9 + 0.3, 1e9 + 0.4]).unwrap();
        assert_relative_eq!(s.sd.unwrap(), 0.129099414093878, max_relative = 4e-16);
        // 10 x 0.1 and 0.7: exact mean 0.15454545454545454, sd 0.18090680674665816
        // (statistics.fmean / statistics.stdev).
        let mut v = vec![0.1; 10];
        v.push(0.7);
        let s = summarize(&v).unwrap();
        assert_eq!(s.mean, 0.15454545454545454);
        assert_relative_eq!(s.sd.unwrap(), 0.18090680674665816, max_relative = 4e-16);
    }

    #[test]
    fn sd_of_equal_values_and_one_an_ulp_above_is_ulp_over_sqrt_n() {
        // n - 1 copies of x and one of x + u (u = the ulp of x): the deviations from x are
        // 0 and u, the mean u / n, so sum (x - mean)^2 = u^2 (n - 1) / n and the sample sd is
        // exactly u / sqrt(n) (a closed form; u is a power of two, so u / sqrt(n) rounds
        // once more at most). Issue 30 item 9 measured up to 10.4 ulps off on such samples
        // (113 of 7,257 above 4 ulps) before the deviations were taken from a sample value.
        let mut worst = 0.0f64;
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..150 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // x across twelve decades, of either sign.
            let mantissa = 1.0 + (state >> 11) as f64 / (1u64 << 53) as f64;
            let x = mantissa * 10f64.powi((state % 12) as i32 - 6);
            let x = if state & (1 << 7) == 0 { x } else { -x };
            let above = f64::from_bits(if x > 0.0 {
                x.to_bits() + 1
            } else {
                x.to_bits() - 1
            });
            let u = above - x;
            for n in 2..=50usize {
                let mut v = vec![x; n - 1];
                v.push(above);
                let sd = summarize(&v).unwrap().sd.unwrap();
                let exact = u / (n as f64).sqrt();
                let ulp = f64::from_bits(exact.to_bits() + 1) - exact;
                worst = worst.max((sd - exact).abs() / ulp);
            }
        }
        assert!(worst <= 1.0, "worst error {worst} ulps");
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
