//! The Vargha-Delaney A effect size.

use super::ranks::mid_ranks;
use serde::Serialize;

/// The Vargha-Delaney `A_12` of `x` over `y`: `P(X > Y) + P(X = Y) / 2` for a random draw
/// of each, estimated from all pairs (Vargha and Delaney 2000, eq. 14, computed from the
/// rank sum: `(R_x / n_x - (n_x + 1) / 2) / n_y`). 0.5 means no effect. For minimisation,
/// `a12(y, x)` is the probability that a run of x ends lower (better) than a run of y.
/// `None` if a sample is empty.
///
/// ```
/// // 5 of the 6 pairs have x > y and one is tied: (5 + 0.5) / 6.
/// let a = optbench_stats::a12(&[3.0, 5.0], &[1.0, 2.0, 3.0]).unwrap();
/// assert!((a - 5.5 / 6.0).abs() < 1e-12);
/// ```
pub fn a12(x: &[f64], y: &[f64]) -> Option<f64> {
    let (nx, ny) = (x.len(), y.len());
    if nx == 0 || ny == 0 {
        return None;
    }
    let all: Vec<f64> = x.iter().chain(y).copied().collect();
    let rx: f64 = mid_ranks(&all)[..nx].iter().sum();
    Some((rx / nx as f64 - (nx as f64 + 1.0) / 2.0) / ny as f64)
}

/// Vargha and Delaney's (2000) labels for the size of an `A_12`, symmetric about 0.5:
/// thresholds 0.56, 0.64 and 0.71 (the values of A for Cohen's d = 0.2, 0.5 and 0.8 under
/// normality, `A = Phi(d / sqrt 2)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Magnitude {
    /// `|A - 0.5| < 0.06`.
    Negligible,
    /// `0.06 <= |A - 0.5| < 0.14`.
    Small,
    /// `0.14 <= |A - 0.5| < 0.21`.
    Medium,
    /// `|A - 0.5| >= 0.21`.
    Large,
}

impl Magnitude {
    /// The label of an `A_12` value.
    ///
    /// ```
    /// use optbench_stats::Magnitude;
    /// assert_eq!(Magnitude::of(0.3), Magnitude::Medium);
    /// ```
    pub fn of(a: f64) -> Self {
        let d = (a - 0.5).abs();
        // Rounded to avoid 0.56 - 0.5 = 0.06000000000000005 falling short.
        let d = (d * 1e9).round() / 1e9;
        if d < 0.06 {
            Magnitude::Negligible
        } else if d < 0.14 {
            Magnitude::Small
        } else if d < 0.21 {
            Magnitude::Medium
        } else {
            Magnitude::Large
        }
    }

    /// The label as a word.
    pub fn as_str(self) -> &'static str {
        match self {
            Magnitude::Negligible => "negligible",
            Magnitude::Small => "small",
            Magnitude::Medium => "medium",
            Magnitude::Large => "large",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use statrs::distribution::{ContinuousCDF, Normal};

    /// Counts pairs directly: the definition, independent of the rank formula.
    fn by_pairs(x: &[f64], y: &[f64]) -> f64 {
        let mut s = 0.0;
        for a in x {
            for b in y {
                s += if a > b {
                    1.0
                } else if a == b {
                    0.5
                } else {
                    0.0
                };
            }
        }
        s / (x.len() * y.len()) as f64
    }

    #[test]
    fn equals_the_pair_count_and_is_antisymmetric() {
        let x = [0.3, 1.2, 1.2, 4.0, 2.2, f64::INFINITY];
        let y = [1.2, 0.1, 3.3, 2.2];
        let a = a12(&x, &y).unwrap();
        assert_relative_eq!(a, by_pairs(&x, &y), max_relative = 1e-12);
        assert_relative_eq!(a + a12(&y, &x).unwrap(), 1.0, max_relative = 1e-12);
        assert_eq!(a12(&[1.0], &[]), None);
    }

    #[test]
    fn vargha_delaney_thresholds() {
        // Vargha and Delaney (2000) derive 0.56 / 0.64 / 0.71 as Phi(d / sqrt 2) for Cohen's
        // small, medium and large d = 0.2, 0.5, 0.8.
        let phi = Normal::standard();
        for (d, a) in [(0.2, 0.56), (0.5, 0.64), (0.8, 0.71)] {
            assert!((phi.cdf(d / 2f64.sqrt()) - a).abs() < 0.005, "d = {d}");
        }
        assert_eq!(Magnitude::of(0.5), Magnitude::Negligible);
        assert_eq!(Magnitude::of(0.559), Magnitude::Negligible);
        assert_eq!(Magnitude::of(0.56), Magnitude::Small);
        assert_eq!(Magnitude::of(0.36), Magnitude::Medium);
        assert_eq!(Magnitude::of(0.71), Magnitude::Large);
        assert_eq!(Magnitude::of(0.0), Magnitude::Large);
    }
}
