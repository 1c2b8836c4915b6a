//! The margin of CMA-ES with margin for integer variables (R. Hamano, S. Saito, M.
//! Nomura and S. Shirakawa, "CMA-ES with Margin: Lower-Bounding Marginal Probability for
//! Mixed-Integer Black-Box Optimization", GECCO 2022, arXiv:2205.13482), as the `cmaes`
//! package's `CMAwM` (`cmaes/_cmawm.py`, version 0.13.1).
//!
//! An integer variable `j` keeps a continuous coordinate in the distribution; a
//! candidate `x_j` is evaluated at the integer nearest to `m_j + A_j (x_j - m_j)` (ties to
//! the lower one, clipped to the bounds) and the update sees `x_j` itself. After each
//! update the mean and `A_j` are corrected so that the marginal probability of the
//! integers next to the mean's stays at least `alpha / 2` (the margin `alpha`, by default
//! `1 / (n lambda)`): `A_j` and `m_j` solve the two quantile equations when neither side
//! holds more than one half, and at the edge of the range the mean is moved so that the
//! probability beyond the edge's threshold is `alpha`.

use optbench_core::{Bounds, Domain};
use optbench_stats::{normal_cdf, normal_quantile, normal_sf};

/// The margin's state for the integer variables of one run.
#[derive(Debug, Clone)]
pub(crate) struct Margin {
    /// The margin `alpha`.
    alpha: f64,
    /// Per variable: its slot among the integer variables, if integer.
    slot: Vec<Option<usize>>,
    /// Per integer variable: its coordinate, lower bound, number of values and `A_j`.
    coordinate: Vec<usize>,
    lower: Vec<f64>,
    size: Vec<f64>,
    a: Vec<f64>,
}

impl Margin {
    /// The margin `alpha` for the integer variables of `bounds` with `A = 1`; `None`
    /// when no variable is integer.
    pub(crate) fn new(bounds: &Bounds, alpha: f64) -> Option<Self> {
        let coordinate: Vec<usize> = (0..bounds.dim())
            .filter(|&j| *bounds.domain(j) == Domain::Integer)
            .collect();
        if coordinate.is_empty() {
            return None;
        }
        let mut slot = vec![None; bounds.dim()];
        for (s, &j) in coordinate.iter().enumerate() {
            slot[j] = Some(s);
        }
        Some(Margin {
            alpha,
            slot,
            lower: coordinate.iter().map(|&j| bounds.lower()[j]).collect(),
            size: coordinate
                .iter()
                .map(|&j| bounds.width(j) + 1.0)
                .collect(),
            a: vec![1.0; coordinate.len()],
            coordinate,
        })
    }

    /// `A_j` of each integer variable, in the order of the variables.
    pub(crate) fn scales(&self) -> &[f64] {
        &self.a
    }

    /// Whether variable `j` is integer.
    pub(crate) fn is_integer(&self, j: usize) -> bool {
        self.slot[j].is_some()
    }

    /// The index of the integer nearest to `v` (ties to the lower), clipped to the
    /// range: `_get_discrete_param_indices`.
    fn index(&self, s: usize, v: f64) -> f64 {
        (v - self.lower[s] - 0.5).ceil().clamp(0.0, self.size[s] - 1.0)
    }

    /// The integer at which variable `j` (integer) is evaluated for the genotype
    /// coordinate `x` under the mean `m`: `_encode_discrete_params`.
    pub(crate) fn encode(&self, j: usize, m: f64, x: f64) -> f64 {
        let Some(s) = self.slot[j] else {
            return x;
        };
        let v = (x - m) * self.a[s] + m;
        self.lower[s] + self.index(s, v)
    }

    /// The thresholds below and above the mean's integer (`_get_discrete_param_limits`):
    /// the midpoints to its neighbours, both the edge's own at either end of the range.
    fn limits(&self, s: usize, m: f64) -> (f64, f64) {
        let top = self.size[s] - 2.0;
        let pos = self.index(s, m);
        let mid = |k: f64| self.lower[s] + k + 0.5;
        (mid((pos - 1.0).clamp(0.0, top)), mid(pos.clamp(0.0, top)))
    }

    /// The margin correction of `CMAwM.tell`, after the CMA-ES update: the mean's
    /// integer coordinates and `A`, given the step size and the diagonal of C.
    pub(crate) fn correct(&mut self, mean: &mut [f64], sigma: f64, c_diag: impl Fn(usize) -> f64) {
        let alpha = self.alpha;
        // sqrt(chi2.ppf(1 - 2 p, df = 1)) = Phi^-1(1 - p) for p < 1/2.
        let chi = |p: f64| -normal_quantile(p);
        for s in 0..self.coordinate.len() {
            let j = self.coordinate[s];
            let m = mean[j];
            let (low, up) = self.limits(s, m);
            let sd = c_diag(j).sqrt();
            let scale = sigma * self.a[s] * sd;
            let mut low_cdf = normal_cdf((low - m) / scale);
            let mut up_cdf = normal_sf((up - m) / scale);
            let mid_cdf = 1.0 - (low_cdf + up_cdf);
            let edge = low_cdf.max(up_cdf) > 0.5;
            if edge && low_cdf.min(up_cdf) < alpha {
                let sign = if m > up {
                    1.0
                } else if m < up {
                    -1.0
                } else {
                    0.0
                };
                let dist = sigma * self.a[s] * (chi(alpha).powi(2) * c_diag(j)).sqrt();
                mean[j] = m + (up + sign * dist - m);
            }
            low_cdf = low_cdf.max(alpha / 2.0);
            up_cdf = up_cdf.max(alpha / 2.0);
            let rest = 1.0 - low_cdf - up_cdf - mid_cdf;
            let denom = low_cdf + mid_cdf + up_cdf - 3.0 * alpha / 2.0;
            let clip = |p: f64| p.clamp(1e-10, 0.5 - 1e-10);
            let low_p = clip(low_cdf + rest * (low_cdf - alpha / 2.0) / denom);
            let up_p = clip(up_cdf + rest * (up_cdf - alpha / 2.0) / denom);
            let (chi_low, chi_up) = (chi(low_p), chi(up_p));
            if !edge {
                self.a[s] += (up - low) / ((chi_low + chi_up) * sigma * sd) - self.a[s];
                mean[j] = m + ((low * chi_up + up * chi_low) / (chi_low + chi_up) - m);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn bounds() -> Bounds {
        Bounds::new(vec![0.0, -5.0, -2.0], vec![3.0, 5.0, 2.0])
            .unwrap()
            .with_domains(vec![Domain::Integer, Domain::Continuous, Domain::Integer])
            .unwrap()
    }

    /// The encoding rounds to the nearest integer with ties to the lower one, clips to
    /// the range, and leaves continuous variables alone.
    #[test]
    fn encodes_to_the_nearest_integer_of_the_range() {
        let m = Margin::new(&bounds(), 0.1).unwrap();
        assert_eq!(m.scales(), [1.0, 1.0]);
        for (x, v) in [(1.5, 1.0), (1.51, 2.0), (-7.0, 0.0), (9.0, 3.0), (2.49, 2.0)] {
            assert_eq!(m.encode(0, 0.0, x), v, "{x}");
        }
        assert_eq!(m.encode(1, 0.0, 0.3), 0.3);
        assert_eq!(m.encode(2, 0.0, -0.5), -1.0);
        assert!(m.is_integer(2) && !m.is_integer(1));
        assert!(Margin::new(&Bounds::uniform(2, 0.0, 1.0).unwrap(), 0.1).is_none());
    }

    /// In the interior, after the correction each neighbour's side holds at least
    /// alpha / 2 of the encoded marginal: with a tiny sigma and the mean at 1.2, the
    /// corrected A and mean give P(encoded < 1) = P(encoded > 1) = alpha / 2 exactly
    /// (the paper's eq. (13): both tails were below alpha / 2).
    #[test]
    fn interior_tails_are_lifted_to_half_the_margin() {
        let mut m = Margin::new(&bounds(), 0.1).unwrap();
        let mut mean = [1.2, 0.0, 0.0];
        let sigma = 0.01;
        m.correct(&mut mean, sigma, |_| 1.0);
        let (a, mz) = (m.scales()[0], mean[0]);
        let sd = sigma * a;
        assert_abs_diff_eq!(normal_cdf((0.5 - mz) / sd), 0.05, epsilon = 1e-12);
        assert_abs_diff_eq!(normal_sf((1.5 - mz) / sd), 0.05, epsilon = 1e-12);
        // Symmetric: the mean moves to the integer's centre.
        assert_abs_diff_eq!(mz, 1.0, epsilon = 1e-12);
    }

    /// At the edge of the range (mean below the lowest threshold, the probability
    /// above it under alpha) the mean moves so that P(x > 0.5) = alpha, A unchanged.
    #[test]
    fn the_edge_keeps_alpha_beyond_its_threshold() {
        let mut m = Margin::new(&bounds(), 0.1).unwrap();
        let mut mean = [-0.4, 0.0, 0.0];
        m.correct(&mut mean, 0.1, |_| 4.0);
        assert_eq!(m.scales()[0], 1.0);
        let sd = 0.1 * 2.0;
        assert_abs_diff_eq!(normal_sf((0.5 - mean[0]) / sd), 0.1, epsilon = 1e-12);
    }
}
