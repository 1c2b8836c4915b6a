//! Sample size and power of the rank-sum test from the effect size `A_12` (Noether 1987,
//! "Sample size determination for some common nonparametric tests", JASA 82).

use super::normal::{normal_cdf, normal_quantile};

/// `12 c (1 - c)` for equal groups, `c = 1/2`.
const EQUAL_GROUPS: f64 = 3.0;

/// `z_{1 - alpha / 2}`, or `None` unless `0 < alpha < 1`.
fn two_sided_z(alpha: f64) -> Option<f64> {
    (alpha > 0.0 && alpha < 1.0).then(|| normal_quantile(1.0 - alpha / 2.0))
}

/// The runs per group a two-sided rank-sum test at level `alpha` needs to detect an effect
/// `a12` (the [`a12`](crate::a12) of one group over the other, `P(X > Y) + P(X = Y) / 2`)
/// with probability `power`, by Noether's (1987) normal approximation for equal groups
/// (`c = 1/2`): the total `N = (z_{1-alpha/2} + z_{power})^2 / (12 c (1 - c) (a12 - 1/2)^2)`,
/// and `ceil(N / 2)` per group. `None` for `a12 = 0.5` (no finite size detects no effect),
/// `a12` outside [0, 1], or `alpha` or `power` outside (0, 1).
///
/// ```
/// // A12 = 0.71 (a large effect), alpha 0.05, power 0.8: N = 59.33, 30 runs per group.
/// assert_eq!(optbench_stats::rank_sum_sample_size(0.71, 0.05, 0.8), Some(30));
/// ```
pub fn rank_sum_sample_size(a12: f64, alpha: f64, power: f64) -> Option<usize> {
    if !(0.0..=1.0).contains(&a12) || a12 == 0.5 || !(power > 0.0 && power < 1.0) {
        return None;
    }
    let z = two_sided_z(alpha)? + normal_quantile(power);
    let total = z * z / (EQUAL_GROUPS * (a12 - 0.5).powi(2));
    Some((total / 2.0).ceil() as usize)
}

/// The power of a two-sided rank-sum test at level `alpha` with `n_per_group` runs in each
/// group against an effect `a12`, from the same normal approximation as
/// [`rank_sum_sample_size`] solved for the power: with `N = 2 n_per_group`,
/// `z_{power} = sqrt(12 c (1 - c) N) |a12 - 1/2| - z_{1-alpha/2}` and
/// `power = Phi(z_{power})` (the far tail of the two-sided rejection region is neglected,
/// as in Noether's formula; at `a12 = 0.5` this gives `alpha / 2`). `None` for no runs,
/// `a12` outside [0, 1] or `alpha` outside (0, 1).
///
/// ```
/// let p = optbench_stats::rank_sum_power(30, 0.71, 0.05).unwrap();
/// assert!(p > 0.8 && p < 0.81);
/// ```
pub fn rank_sum_power(n_per_group: usize, a12: f64, alpha: f64) -> Option<f64> {
    if n_per_group == 0 || !(0.0..=1.0).contains(&a12) {
        return None;
    }
    let total = 2.0 * n_per_group as f64;
    let z = (EQUAL_GROUPS * total).sqrt() * (a12 - 0.5).abs() - two_sided_z(alpha)?;
    Some(normal_cdf(z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn noether_by_hand() {
        // Python 3.11.7, nd = statistics.NormalDist(): z = nd.inv_cdf(1 - alpha / 2),
        // zb = nd.inv_cdf(power), N = (z + zb)**2 / (12 * 0.25 * (a12 - 0.5)**2),
        // n = ceil(N / 2), power(n) = nd.cdf(sqrt(3 * 2 * n) * abs(a12 - 0.5) - z):
        //   a12 0.71, alpha 0.05, power 0.8: z 1.9599639845400536, zb 0.8416212335729144,
        //     N 59.32637743272175, n 30, power(30) 0.804410628815595, power(29) 0.7910661953943345
        //   a12 0.64, alpha 0.05, power 0.9: zb 1.2815515655446008, N 178.6976711129357,
        //     n 90, power(90) 0.9020536042927405, power(89) 0.8988838864055062
        //   a12 0.3, alpha 0.01, power 0.8: z 2.5758293035489, N 97.32473478061812, n 49,
        //     power(49) 0.8032968542416542, power(48) 0.7934022647969403
        let cases = [
            (0.71, 0.05, 0.8, 30, 0.804410628815595, 0.7910661953943345),
            (0.64, 0.05, 0.9, 90, 0.9020536042927405, 0.8988838864055062),
            (0.3, 0.01, 0.8, 49, 0.8032968542416542, 0.7934022647969403),
        ];
        for (a12, alpha, power, n, at_n, below) in cases {
            assert_eq!(rank_sum_sample_size(a12, alpha, power), Some(n));
            let p = rank_sum_power(n, a12, alpha).unwrap();
            assert_relative_eq!(p, at_n, max_relative = 1e-14);
            assert_relative_eq!(
                rank_sum_power(n - 1, a12, alpha).unwrap(),
                below,
                max_relative = 1e-14
            );
            // The size is the smallest reaching the power.
            assert!(p >= power && rank_sum_power(n - 1, a12, alpha).unwrap() < power);
            // Symmetric in the direction of the effect.
            assert_eq!(rank_sum_sample_size(1.0 - a12, alpha, power), Some(n));
        }
    }

    #[test]
    fn monotone_and_edges() {
        // Power increases with n and with the effect.
        let mut last = 0.0;
        for n in 1..200 {
            let p = rank_sum_power(n, 0.6, 0.05).unwrap();
            assert!(p > last);
            last = p;
        }
        assert!(rank_sum_power(20, 0.7, 0.05) > rank_sum_power(20, 0.65, 0.05));
        assert_relative_eq!(
            rank_sum_power(10, 0.5, 0.05).unwrap(),
            0.025,
            max_relative = 1e-14
        );
        assert_eq!(rank_sum_sample_size(0.5, 0.05, 0.8), None);
        assert_eq!(rank_sum_sample_size(1.2, 0.05, 0.8), None);
        assert_eq!(rank_sum_sample_size(0.7, 0.0, 0.8), None);
        assert_eq!(rank_sum_sample_size(0.7, 0.05, 1.0), None);
        assert_eq!(rank_sum_power(0, 0.7, 0.05), None);
        assert_eq!(rank_sum_power(5, 0.7, 1.5), None);
        // A12 = 1 (every run of one group above every run of the other), alpha 0.05,
        // power 0.8: N = 2.8015852181129683^2 / 0.75 = 10.465, 6 per group.
        assert_eq!(rank_sum_sample_size(1.0, 0.05, 0.8), Some(6));
    }
}
