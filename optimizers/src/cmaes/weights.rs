//! The strategy parameters of the tutorial's Table 1 (Hansen 2016, arXiv:1604.00772,
//! appendix A) or of pycma 4.6 ([`Constants`]), computed once per population size.

use super::params::Constants;

/// Recombination weights and learning rates for one `(n, lambda, mu)`.
#[derive(Debug, Clone)]
pub(crate) struct Coefficients {
    /// Dimension n.
    pub n: usize,
    /// Population size lambda.
    pub lambda: usize,
    /// Parents mu = floor(lambda / 2).
    pub mu: usize,
    /// `w_1 >= ... >= w_mu > 0` summing to 1, then the negative weights (zero without
    /// active CMA).
    pub weights: Vec<f64>,
    /// Variance effective selection mass of the positive weights.
    pub mueff: f64,
    /// Sum of all weights (1 without active CMA).
    pub sum_w: f64,
    /// Cumulation for the step size.
    pub cs: f64,
    /// Step-size damping.
    pub ds: f64,
    /// Cumulation for the rank-one update.
    pub cc: f64,
    /// Rank-one learning rate.
    pub c1: f64,
    /// Rank-mu learning rate.
    pub cmu: f64,
    /// `E ||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2))`.
    pub chi_n: f64,
    /// Generations between eigendecompositions: `max(1, floor(1 / (10 n (c1 + cmu))))`.
    pub eigen_gap: u64,
    /// Whose `h_sigma` test and step-size rule ([`Constants`]).
    pub rule: Constants,
}

impl Coefficients {
    /// The constants of `rule` for dimension `n` and population `lambda` (>= 2).
    pub(crate) fn new(n: usize, lambda: usize, active: bool, rule: Constants) -> Self {
        let nf = n as f64;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=lambda)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let pos_sum: f64 = raw[..mu].iter().sum();
        let pos_sq: f64 = raw[..mu].iter().map(|w| w * w).sum();
        let mueff = pos_sum * pos_sum / pos_sq;
        let alpha_cov = 2.0;
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let pycma = rule == Constants::Pycma;
        // pycma: `interfaces.py` `parameters()` (c1, cmu, as `tell` uses them) and
        // `sigma_adaptation.py` `compute_cs`, `compute_damps` (without mirrors).
        let c1_scale = if pycma {
            (lambda as f64 / 6.0).min(1.0)
        } else {
            1.0
        };
        let c1 = c1_scale * alpha_cov / ((nf + 1.3).powi(2) + mueff);
        let rankmu_offset = if pycma { 0.25 } else { 0.0 };
        let cmu = (1.0 - c1).min(
            alpha_cov * (rankmu_offset + mueff - 2.0 + 1.0 / mueff)
                / ((nf + 2.0).powi(2) + alpha_cov * mueff / 2.0),
        );
        let (cs, inner) = if pycma {
            let inner = (3.0 * (1.0 - 0.5f64.powf(nf / 9.0))).max(1.0);
            (((mueff + 2.0) / (nf + mueff + 3.0)).min(0.5), inner)
        } else {
            ((mueff + 2.0) / (nf + mueff + 5.0), 1.0)
        };
        let ds = 1.0 + 2.0 * (inner * ((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        // Negative weights (tutorial eq. 53): raw weights i > mu scaled to a sum of
        // -min(alpha_mu^-, alpha_mueff^-, alpha_posdef^-). Weights past mu with a raw
        // value of exactly 0 (odd lambda, i = (lambda + 1) / 2) stay 0.
        let neg = &raw[mu..];
        let neg_sum: f64 = neg.iter().map(|w| w.abs()).sum();
        let neg_scale = if active && neg_sum > 0.0 {
            let neg_sq: f64 = neg.iter().map(|w| w * w).sum();
            let mueff_neg = neg_sum * neg_sum / neg_sq;
            let alpha_mu = 1.0 + c1 / cmu;
            let alpha_mueff = 1.0 + 2.0 * mueff_neg / (mueff + 2.0);
            let alpha_posdef = (1.0 - c1 - cmu) / (nf * cmu);
            alpha_mu.min(alpha_mueff).min(alpha_posdef) / neg_sum
        } else {
            0.0
        };
        let weights: Vec<f64> = raw
            .iter()
            .enumerate()
            .map(|(i, &w)| if i < mu { w / pos_sum } else { w * neg_scale })
            .collect();
        let sum_w = weights.iter().sum();
        let chi_n = if pycma {
            expected_norm(n)
        } else {
            nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf))
        };
        let eigen_gap = ((1.0 / (10.0 * nf * (c1 + cmu))).floor() as u64).max(1);
        Coefficients {
            n,
            lambda,
            mu,
            weights,
            mueff,
            sum_w,
            cs,
            ds,
            cc,
            c1,
            cmu,
            chi_n,
            eigen_gap,
            rule,
        }
    }
}

/// `E||N(0, I_n)|| = sqrt(2) Gamma((n + 1) / 2) / Gamma(n / 2)`, by the ratio's
/// recurrence `r(n + 1) = n / r(n)` from `r(1) = sqrt(2 / pi)`, `r(2) = sqrt(pi / 2)`
/// (exact to rounding; pycma tabulates the same values up to n = 100).
fn expected_norm(n: usize) -> f64 {
    let (mut r, mut k) = if n % 2 == 1 {
        ((2.0 / std::f64::consts::PI).sqrt(), 1)
    } else {
        ((std::f64::consts::PI / 2.0).sqrt(), 2)
    };
    while k < n {
        // r(k + 2) = (k + 1) / r(k + 1) = (k + 1) r(k) / k.
        r *= (k + 1) as f64 / k as f64;
        k += 2;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// n = 10, lambda = 10: mu = 5, raw weights ln(5.5) - ln i, mueff = (sum w)^2 /
    /// sum w^2 over the first 5 = 3.1672992814107017 (pycma 4.6.0's `sp.weights.mueff`
    /// for the same setting; its c1, cmu and cs follow later formulas than the
    /// tutorial's, so those are checked against the tutorial's closed forms).
    #[test]
    fn tutorial_table_one_for_n10() {
        let c = Coefficients::new(10, 10, true, Constants::Tutorial);
        assert_eq!((c.lambda, c.mu), (10, 5));
        let raw: Vec<f64> = (1..=5).map(|i| 5.5f64.ln() - f64::from(i).ln()).collect();
        let s: f64 = raw.iter().sum();
        let mueff = s * s / raw.iter().map(|w| w * w).sum::<f64>();
        assert_abs_diff_eq!(c.mueff, mueff, epsilon = 1e-12);
        assert_abs_diff_eq!(c.mueff, 3.167_299_2, epsilon = 1e-6);
        assert_abs_diff_eq!(c.weights[..5].iter().sum::<f64>(), 1.0, epsilon = 1e-12);
        assert_abs_diff_eq!(c.c1, 2.0 / (11.3 * 11.3 + mueff), epsilon = 1e-15);
        assert_abs_diff_eq!(c.cs, (mueff + 2.0) / (15.0 + mueff), epsilon = 1e-15);
        assert_abs_diff_eq!(
            c.cc,
            (4.0 + mueff / 10.0) / (14.0 + mueff / 5.0),
            epsilon = 1e-15
        );
        assert!(c.weights[5..].iter().all(|&w| w < 0.0));
        let neg: f64 = c.weights[5..].iter().sum();
        assert_abs_diff_eq!(c.sum_w, 1.0 + neg, epsilon = 1e-15);
        let positive = Coefficients::new(10, 10, false, Constants::Tutorial);
        assert_abs_diff_eq!(positive.sum_w, 1.0, epsilon = 1e-15);
        assert_eq!(positive.weights[5..], [0.0; 5]);
    }

    /// pycma 4.6.0's values for `CMAEvolutionStrategy(n * [0.1], 1, {'popsize': lambda,
    /// 'CMA_mirrors': 0})`: `sm.parameters(mueff, lambda)`'s c1 and cmu (the rates `tell`
    /// uses), `adapt_sigma.cs` and `.damps`, `sp.cc`, `Mh.chiN(n)` and `sum(sp.weights)`.
    /// The rows cover the default population, IPOP's 16-fold (the damping's inner term
    /// and the cap of 0.5 on c_sigma), a large n, and lambda < 6 (c1 scaled by lambda / 6).
    #[test]
    fn pycma_constants_equal_pycma_4_6() {
        #[rustfmt::skip]
        let rows: [(usize, usize, [f64; 8]); 5] = [
            (10, 10, [3.1672992814107017, 0.015283824524751714, 0.02355177665041747, 0.3196142529106334, 1.3196142529106334, 0.29499038303562225, 3.084327759799864, -0.6489457144406467]),
            (10, 160, [42.38365510043775, 0.011759610851068563, 0.43627483407286, 0.5, 5.750205205235628, 0.3665286336647937, 3.084327759799864, 0.8734821465810497]),
            (40, 15, [4.5409152090759575, 0.0011694327252618397, 0.0034052196437063466, 0.13758496613517535, 1.1375849661351753, 0.09300921663424917, 6.2851542079433615, -0.3434235813314506]),
            (2, 6, [2.0286114646100617, 0.1548153998964136, 0.08559277942666424, 0.5, 1.5, 0.6245545390268264, 1.2533141373155003, -1.207323654840602]),
            (3, 5, [1.649649838880741, 0.08275549376479585, 0.03796215656051165, 0.47710024847552235, 1.4771002484755225, 0.5617301741157911, 1.595769121605731, -1.0166060389134108]),
        ];
        for (n, lambda, want) in rows {
            let c = Coefficients::new(n, lambda, true, Constants::Pycma);
            let got = [c.mueff, c.c1, c.cmu, c.cs, c.ds, c.cc, c.chi_n, c.sum_w];
            for (name, (g, w)) in ["mueff", "c1", "cmu", "cs", "ds", "cc", "chi_n", "sum_w"]
                .iter()
                .zip(got.iter().zip(want))
            {
                assert!(
                    (g - w).abs() <= 1e-13 * w.abs().max(1.0),
                    "n = {n}, lambda = {lambda}: {name} = {g}, pycma {w}"
                );
            }
        }
    }
}
