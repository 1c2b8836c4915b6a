//! Statistics a benchmark report needs to say "A beats B".
//!
//! - [`summarize`]: best / quartiles / median / mean / sd / worst of a sample (mean by a
//!   compensated sum, sd by the corrected two-pass algorithm: exact to a few ulps).
//!   [`median`] and [`quantile`] alone (type 7, R's and NumPy's default).
//! - [`erfc`], [`normal_sf`], [`normal_cdf`], [`normal_quantile`]: the standard normal to a
//!   few ulps relative, tails included (`erfc` is msun's `s_erf.c`, as the C library's
//!   and so Python's `math.erfc`); every normal-approximation p-value here uses them.
//! - [`rank_sum`]: the Wilcoxon rank-sum (Mann-Whitney U) test, exact for small samples
//!   without ties, normal approximation with tie and continuity correction otherwise
//!   (SciPy's `mannwhitneyu` to ~1e-14 relative).
//! - [`signed_rank`]: the Wilcoxon signed-rank test of paired samples, equal to SciPy's
//!   `wilcoxon(x, y)` with its defaults: zero differences dropped; exact without ties or
//!   zeros up to 50 pairs, the exact sign-flip distribution with them up to 13 pairs, the
//!   tie-corrected normal approximation otherwise.
//! - [`pairwise_signed_rank`]: [`signed_rank`] between every pair of methods over the
//!   problems, Holm-adjusted, with the mean ranks of [`friedman`] (Benavoli, Corani and
//!   Mangili 2016); [`PairwiseSignedRank::groups`] gives the bars of the CD diagram at a
//!   level alpha (maximal runs in mean-rank order with no significant pair, as autorank).
//! - [`bayes_signed_rank`]: the Bayesian signed-rank test with a Dirichlet process prior
//!   (Benavoli et al. 2017), baycomp's `SignedRankTest` with the arguments swapped (lower
//!   is better here): P(x better), P(rope), P(y better) by seeded Monte Carlo, with points
//!   for a simplex plot.
//! - [`rank_sum_sample_size`] and [`rank_sum_power`]: runs per group for the rank-sum test
//!   to detect an `A_12` at a level and power, and the power of a given size, by
//!   Noether's (1987) normal approximation for equal groups.
//! - [`precision`] and [`relative_difference`]: the one scale-free score of two optimisers
//!   on a problem (precision `f - f_opt` where the optimum is known, floored at 1e-8), and
//!   [`Verdict`]: better / equivalent / worse beyond a declared margin.
//! - [`holm`]: Holm's (1979) step-down correction of a family of p-values.
//! - [`a12`]: the Vargha-Delaney (2000) effect size, with its magnitude labels.
//! - [`friedman`] and [`nemenyi_cd`]: the Friedman test over problems with average ranks,
//!   and the Nemenyi critical difference for the CD diagram (Demšar 2006); its
//!   [`Permutation`] p-value, exact for small designs (seeded Monte Carlo with its
//!   standard error beyond), and the smallest p the design can produce.
//! - [`ert`] and [`hitting_time`]: fixed-target measures (COCO's expected running time).
//! - [`performance_profile`] (Dolan and Moré 2002) and [`data_profile`] (Moré and Wild
//!   2009): step functions per solver over a table of costs (`+inf` = failed), as
//!   [`Profile`]; [`convergence_target`] and [`converged_at`]: Moré and Wild's
//!   convergence test `f <= f_L + tau (f_0 - f_L)` and the first evaluation of a trace
//!   passing it.
//!
//! Every function takes plain slices of `f64` where **lower is better** (minimisation);
//! values may be `+inf` (a run with no finite value), never NaN (callers map NaN to
//! `+inf`, as the framework does for objective values). The normal distribution is this
//! crate's own ([`erfc`]), the chi-square and F distributions come from `statrs`, random
//! draws from `rand_chacha`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

mod bayes_signed_rank;
mod descriptive;
mod effect;
mod friedman;
mod friedman_exact;
mod holm;
mod normal;
mod pairwise;
mod power;
mod profiles;
mod rank_sum;
mod ranks;
mod runtime;
mod score;
mod signed_rank;

pub use bayes_signed_rank::{BAYCOMP_PRIOR, BayesSignedRank, PLOT_POINTS, bayes_signed_rank};
pub use descriptive::{Summary, median, quantile, summarize};
pub use effect::{Magnitude, a12};
pub use friedman::{Friedman, friedman, nemenyi_cd, nemenyi_p, nemenyi_q, studentized_range_cdf};
pub use friedman_exact::{MONTE_CARLO_DRAWS, Permutation, PermutationMethod};
pub use holm::holm;
pub use normal::{erfc, normal_cdf, normal_quantile, normal_sf};
pub use pairwise::{PairwiseSignedRank, SignedRankPair, pairwise_signed_rank};
pub use power::{rank_sum_power, rank_sum_sample_size};
pub use profiles::{Profile, converged_at, convergence_target, data_profile, performance_profile};
pub use rank_sum::{RankSum, RankSumMethod, rank_sum};
pub use ranks::{mid_ranks, tie_sizes};
pub use runtime::{Ert, ert, hitting_time};
pub use score::{PRECISION_FLOOR, Verdict, precision, relative_difference};
pub use signed_rank::{SignedRank, SignedRankMethod, signed_rank};
