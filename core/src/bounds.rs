//! The search space of a problem: a box, and each variable's domain.

use crate::{Domain, Error, Result};

/// A validated box `[lower_j, upper_j]` for each of `dim` variables.
///
/// Invariants (checked by [`Bounds::new`]): at least one variable, `lower` and `upper` of
/// equal length, every bound finite, `lower_j < upper_j` and a finite width
/// `upper_j - lower_j` for every `j` (so that [`Bounds::width`] and
/// [`Bounds::from_unit`] never overflow to infinity).
///
/// ```
/// use optbench_core::Bounds;
/// let b = Bounds::new(vec![0.0, -1.0], vec![1.0, 1.0]).unwrap();
/// assert_eq!(b.dim(), 2);
/// assert_eq!(b.width(1), 2.0);
/// assert!(Bounds::new(vec![1.0], vec![1.0]).is_err());
/// ```
///
/// Each variable is continuous unless [`Bounds::with_domains`] says otherwise (integer
/// or categorical, see [`Domain`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Empty: every variable continuous; else one domain per variable.
    domains: Vec<Domain>,
}

impl Bounds {
    /// Checks and builds bounds; the error names the first offending variable.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self> {
        if lower.len() != upper.len() {
            return Err(Error::Bounds(format!(
                "lower has {} values, upper has {}",
                lower.len(),
                upper.len()
            )));
        }
        if lower.is_empty() {
            return Err(Error::Bounds("no variables (dimension 0)".into()));
        }
        for (j, (&lo, &hi)) in lower.iter().zip(&upper).enumerate() {
            if !lo.is_finite() || !hi.is_finite() {
                return Err(Error::Bounds(format!(
                    "variable {j}: bounds must be finite, got [{lo}, {hi}]"
                )));
            }
            if lo >= hi {
                return Err(Error::Bounds(format!(
                    "variable {j}: lower ({lo}) must be < upper ({hi})"
                )));
            }
            if !(hi - lo).is_finite() {
                return Err(Error::Bounds(format!(
                    "variable {j}: the width upper - lower of [{lo:e}, {hi:e}] overflows to \
                     infinity; allowed: bounds whose difference is at most {:e}",
                    f64::MAX
                )));
            }
        }
        Ok(Bounds {
            lower,
            upper,
            domains: Vec::new(),
        })
    }

    /// The same box with one domain per variable: an integer variable needs integral
    /// bounds, a categorical one of `n >= 2` labels the bounds `[0, n - 1]`.
    ///
    /// ```
    /// use optbench_core::{Bounds, Domain};
    /// let b = Bounds::new(vec![0.0, 0.0, -5.0], vec![3.0, 2.0, 5.0])?.with_domains(vec![
    ///     Domain::Integer,
    ///     Domain::Categorical(vec!["a".into(), "b".into(), "c".into()]),
    ///     Domain::Continuous,
    /// ])?;
    /// assert_eq!(b.domain(0), &Domain::Integer);
    /// assert!(!b.is_continuous());
    /// assert_eq!(b.inadmissible(&[1.0, 2.0, 0.3]), None);
    /// assert_eq!(b.inadmissible(&[1.5, 2.0, 0.3]), Some(0));
    /// assert!(Bounds::uniform(1, 0.0, 1.5)?.with_domains(vec![Domain::Integer]).is_err());
    /// # Ok::<(), optbench_core::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Bounds`] naming the first variable whose domain does not fit its bounds,
    /// or a number of domains other than the dimension.
    pub fn with_domains(mut self, domains: Vec<Domain>) -> Result<Self> {
        if domains.len() != self.dim() {
            return Err(Error::Bounds(format!(
                "{} domains for {} variables",
                domains.len(),
                self.dim()
            )));
        }
        for (j, d) in domains.iter().enumerate() {
            let (lo, hi) = (self.lower[j], self.upper[j]);
            match d {
                Domain::Continuous => {}
                Domain::Integer if lo.fract() != 0.0 || hi.fract() != 0.0 => {
                    return Err(Error::Bounds(format!(
                        "variable {j}: an integer variable needs integral bounds, got [{lo}, {hi}]"
                    )));
                }
                Domain::Integer => {}
                Domain::Categorical(labels) => {
                    let n = labels.len();
                    if n < 2 || lo != 0.0 || hi != (n - 1) as f64 {
                        return Err(Error::Bounds(format!(
                            "variable {j}: a categorical variable of {n} labels needs at \
                             least 2 labels and the bounds [0, {}], got [{lo}, {hi}]",
                            n.max(2) - 1
                        )));
                    }
                }
            }
        }
        self.domains = if domains.iter().all(|d| *d == Domain::Continuous) {
            Vec::new()
        } else {
            domains
        };
        Ok(self)
    }

    /// The domain of variable `j`.
    pub fn domain(&self, j: usize) -> &Domain {
        const CONTINUOUS: &Domain = &Domain::Continuous;
        self.domains.get(j).unwrap_or(CONTINUOUS)
    }

    /// The domains of the variables: empty when every variable is continuous.
    pub fn domains(&self) -> &[Domain] {
        &self.domains
    }

    /// Whether every variable is continuous.
    pub fn is_continuous(&self) -> bool {
        self.domains.is_empty()
    }

    /// The first coordinate of `x` that its domain does not admit (a non-integral value
    /// of an integer or categorical variable), if any; bounds are [`contains`]'s.
    ///
    /// [`contains`]: Bounds::contains
    pub fn inadmissible(&self, x: &[f64]) -> Option<usize> {
        self.domains.iter().zip(x).position(|(d, &v)| !d.admits(v))
    }

    /// The same interval `[lo, hi]` for each of `dim` variables.
    pub fn uniform(dim: usize, lo: f64, hi: f64) -> Result<Self> {
        Self::new(vec![lo; dim], vec![hi; dim])
    }

    /// Number of variables.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// `upper_j - lower_j`.
    pub fn width(&self, j: usize) -> f64 {
        self.upper[j] - self.lower[j]
    }

    /// Whether `x` has `dim` coordinates, each inside its closed interval.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (lo, hi))| (lo..=hi).contains(&v))
    }

    /// Saturates every coordinate of `x` to its interval (MATLAB-style clipping).
    /// NaN coordinates become the lower bound.
    pub fn clip(&self, x: &mut [f64]) {
        for ((v, &lo), &hi) in x.iter_mut().zip(&self.lower).zip(&self.upper) {
            *v = if v.is_nan() { lo } else { v.clamp(lo, hi) };
        }
    }

    /// Maps `u` in `[0, 1]^dim` to the box: `lower + u (upper - lower)`.
    pub fn from_unit(&self, j: usize, u: f64) -> f64 {
        self.lower[j] + u * self.width(j)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_each_malformation() {
        assert!(Bounds::new(vec![0.0], vec![1.0, 2.0]).is_err());
        assert!(Bounds::new(vec![], vec![]).is_err());
        assert!(Bounds::new(vec![f64::NAN], vec![1.0]).is_err());
        assert!(Bounds::new(vec![0.0], vec![f64::INFINITY]).is_err());
        let e = Bounds::new(vec![0.0, 2.0], vec![1.0, 2.0]).unwrap_err();
        assert!(e.to_string().contains("variable 1"), "{e}");
    }

    #[test]
    fn rejects_a_width_that_overflows() {
        let e = Bounds::new(vec![0.0, -1.7e308], vec![1.0, 1.7e308]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("variable 1") && msg.contains("overflows"),
            "{msg}"
        );
        // The widest box whose width is still finite is allowed.
        let b = Bounds::new(vec![-f64::MAX / 2.0], vec![f64::MAX / 2.0]).unwrap();
        assert!(b.width(0).is_finite());
        assert!(b.from_unit(0, 1.0).is_finite());
    }

    #[test]
    fn clip_and_contains() {
        let b = Bounds::uniform(3, -1.0, 1.0).unwrap();
        let mut x = [-3.0, 0.5, f64::NAN];
        b.clip(&mut x);
        assert_eq!(x, [-1.0, 0.5, -1.0]);
        assert!(b.contains(&x));
        assert!(!b.contains(&[0.0, 0.0]));
        assert!(!b.contains(&[0.0, 0.0, 1.5]));
    }
}
