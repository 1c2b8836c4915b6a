//! The model of the comparisons across problems beyond Friedman's test: pairwise
//! signed-rank tests, Bayesian signed-rank tests, and performance and data profiles.

use crate::analysis::{Profiles, Ranking};
use optbench_stats::{self as stats, Profile, SignedRankMethod, Verdict};
use serde::Serialize;

/// Performance ratios at which the performance profiles are tabulated, up to the first
/// at or above the largest finite ratio ([`up_to_the_data`]).
pub(crate) const PERFORMANCE_AT: [f64; 12] = [
    1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 1e3, 1e4, 1e5,
];
/// Simplex gradients (kappa) at which the data profiles are tabulated, likewise.
pub(crate) const DATA_AT: [f64; 14] = [
    1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1e3, 2e3, 5e3, 1e4, 1e5,
];

/// The points of `grid` up to the first at or above the largest finite breakpoint of
/// `profile` (all of them when none is that large, the first two at least).
fn up_to_the_data(grid: &[f64], profile: &Profile) -> Vec<f64> {
    let top = profile
        .steps
        .iter()
        .flatten()
        .map(|s| s.0)
        .filter(|x| x.is_finite())
        .fold(0.0, f64::max);
    let end = grid
        .iter()
        .position(|&x| x >= top)
        .map_or(grid.len(), |i| i + 1)
        .max(2)
        .min(grid.len());
    grid[..end].to_vec()
}

/// Pairwise Wilcoxon signed-rank tests over the problems (Benavoli, Corani and Mangili
/// 2016), on each optimiser's median final value.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct SignedRankModel {
    /// Average rank of each optimiser (as [`super::RankingModel::optimizers`]).
    pub(crate) mean_ranks: Vec<f64>,
    /// Every pair, first before second in the optimisers' order.
    pub(crate) pairs: Vec<SignedRankRow>,
    /// The bars of the CD-style diagram at the report's alpha: maximal sets of optimisers
    /// (indices, best first), contiguous in mean rank, no pair of which differs
    /// significantly after Holm's correction.
    pub(crate) groups: Vec<Vec<usize>>,
    /// The family of the Holm correction of `pairs`.
    pub(crate) family: super::FamilyModel,
}

/// One pair of a [`SignedRankModel`].
#[derive(Debug, Clone, Serialize)]
pub(crate) struct SignedRankRow {
    /// The first optimiser.
    pub(crate) first: String,
    /// The second.
    pub(crate) second: String,
    /// Sum of the ranks of the problems where the first is higher (worse).
    pub(crate) w_plus: Option<f64>,
    /// Sum of the ranks where the first is lower (better).
    pub(crate) w_minus: Option<f64>,
    /// `W = min(W+, W-)`, SciPy's statistic.
    pub(crate) w: Option<f64>,
    /// Problems with a non-zero difference.
    pub(crate) n: usize,
    /// Problems where the two medians are equal (dropped).
    pub(crate) zeros: usize,
    /// Two-sided p (1 without a test).
    pub(crate) p: f64,
    /// Holm-adjusted over all pairs.
    pub(crate) p_holm: f64,
    /// How p was computed (`None`: equal on every problem, no test).
    pub(crate) method: Option<SignedRankMethod>,
    /// Why SciPy's rule (`method='auto'`) chose that method.
    pub(crate) why: String,
    /// Whether the first tends to be lower (`W- > W+`).
    pub(crate) first_lower: bool,
    /// The median over the problems of the score of the first against the second
    /// (negative: the first lower).
    pub(crate) effect: f64,
    /// Better / equivalent / worse (of the first) / undecided: `|effect|` within the rope
    /// is equivalent; beyond it, better or worse needs Holm p < alpha that way.
    pub(crate) verdict: Verdict,
}

/// The Bayesian signed-rank test of one pair over the problems (Benavoli et al. 2017).
#[derive(Debug, Clone, Serialize)]
pub(crate) struct BayesRow {
    /// The first optimiser (left: lower, better).
    pub(crate) first: String,
    /// The second (right).
    pub(crate) second: String,
    /// P(first better).
    pub(crate) p_first_better: f64,
    /// P(practically equivalent).
    pub(crate) p_equivalent: f64,
    /// P(second better).
    pub(crate) p_second_better: f64,
    /// The rope on the relative difference of medians.
    pub(crate) rope: f64,
    /// Monte Carlo samples.
    pub(crate) samples: usize,
    /// The sampler's seed.
    pub(crate) seed: u64,
    /// The first samples as (first, rope, second) probabilities (*chart data*).
    #[serde(skip)]
    pub(crate) points: Vec<[f64; 3]>,
    /// Better / equivalent / worse (of the first) when that posterior probability is at
    /// least [`BAYES_DECIDES`], else undecided.
    pub(crate) verdict: Verdict,
}

/// The posterior probability a Bayesian verdict needs (Benavoli et al. 2017 use 0.95).
pub(crate) const BAYES_DECIDES: f64 = 0.95;

/// Performance and data profiles (Dolan and Moré 2002; Moré and Wild 2009).
#[derive(Debug, Clone, Serialize)]
pub(crate) struct ProfilesModel {
    /// Moré and Wild's tolerance tau.
    pub(crate) tau: f64,
    /// The problems.
    pub(crate) problems: Vec<String>,
    /// Their dimensions.
    pub(crate) dims: Vec<usize>,
    /// The optimisers.
    pub(crate) optimizers: Vec<String>,
    /// `costs[p][o]`: median evaluations until the convergence test passed (`+inf`: the
    /// median run never passed it).
    pub(crate) costs: Vec<Vec<f64>>,
    /// The performance profile (breakpoints per optimiser).
    pub(crate) performance: Profile,
    /// The data profile.
    pub(crate) data: Profile,
    /// `(ratio, value per optimiser)` at [`PERFORMANCE_AT`] (up to the data).
    pub(crate) performance_at: Vec<(f64, Vec<f64>)>,
    /// `(kappa, value per optimiser)` at [`DATA_AT`] (up to the data).
    pub(crate) data_at: Vec<(f64, Vec<f64>)>,
}

/// Why `method` was chosen for a test of `n` non-zero and `zeros` zero differences, by
/// SciPy's rule.
fn why(method: SignedRankMethod, n: usize, zeros: usize) -> String {
    let pairs = n + zeros;
    match method {
        SignedRankMethod::Exact => format!("{pairs} <= 50 problems; no ties or zero differences"),
        SignedRankMethod::Permutation => {
            format!("ties or zero differences; {pairs} <= 13 problems: all 2^{n} sign flips")
        }
        SignedRankMethod::Normal if pairs > 50 => format!("{pairs} > 50 problems"),
        SignedRankMethod::Normal => {
            format!("ties or zero differences and {pairs} > 13 problems")
        }
    }
}

/// The score both across-problem tests take, in words.
pub(crate) fn score_name(r: &Ranking) -> String {
    let d = "(first - second) / max(|first|, |second|) of the two medians' ";
    if r.with_optimum == r.problems.len() {
        format!("{d}precisions f - f_opt (floored at 1e-8)")
    } else if r.with_optimum == 0 {
        format!("{d}final values (no problem has a known optimum)")
    } else {
        format!(
            "{d}precisions f - f_opt (floored at 1e-8) on the {} problems with a known optimum, final \
             values on the other {}",
            r.with_optimum,
            r.problems.len() - r.with_optimum
        )
    }
}

/// What the ranking's number of problems can support at `alpha`.
pub(crate) fn design(r: &Ranking, alpha: f64) -> super::DesignModel {
    let n = r.problems.len();
    let signed_rank_p_min = (2.0 / 2f64.powi(n as i32)).min(1.0);
    super::DesignModel {
        friedman_p_min: r.test.permutation.p_min,
        signed_rank_p_min,
        prior_share: stats::BAYCOMP_PRIOR / (stats::BAYCOMP_PRIOR + n as f64),
        supports_pairwise: signed_rank_p_min < alpha,
    }
}

/// The signed-rank model of a ranking, at `alpha`.
pub(crate) fn signed_rank(r: &Ranking, alpha: f64) -> Option<SignedRankModel> {
    let s = r.signed_rank.as_ref()?;
    let name = |i: usize| r.optimizers.get(i).cloned().unwrap_or_default();
    let pairs = s
        .pairs
        .iter()
        .map(|pair| {
            let t = pair.test;
            let scores: Vec<f64> = r
                .precisions
                .iter()
                .map(|b| stats::relative_difference(b[pair.i], b[pair.j]))
                .collect();
            let effect = stats::median(&scores).unwrap_or(0.0);
            let first_lower = t.is_some_and(|t| t.x_tends_lower());
            SignedRankRow {
                effect,
                verdict: Verdict::of(effect, r.rope, pair.p_holm < alpha, first_lower),
                first: name(pair.i),
                second: name(pair.j),
                w_plus: t.map(|t| t.w_plus),
                w_minus: t.map(|t| t.w_minus),
                w: t.map(|t| t.statistic),
                n: t.map_or(0, |t| t.n),
                zeros: t.map_or(r.medians.len(), |t| t.zeros),
                p: pair.p,
                p_holm: pair.p_holm,
                method: t.map(|t| t.method),
                why: t.map_or_else(
                    || "equal on every problem: no test".to_owned(),
                    |t| why(t.method, t.n, t.zeros),
                ),
                first_lower,
            }
        })
        .collect();
    Some(SignedRankModel {
        mean_ranks: s.mean_ranks.clone(),
        pairs,
        groups: s.groups(alpha),
        family: r.family.into(),
    })
}

/// The Bayesian rows of a ranking.
pub(crate) fn bayes(r: &Ranking) -> Vec<BayesRow> {
    r.bayes
        .iter()
        .map(|b| BayesRow {
            first: r.optimizers.get(b.a).cloned().unwrap_or_default(),
            second: r.optimizers.get(b.b).cloned().unwrap_or_default(),
            p_first_better: b.test.p_left,
            p_equivalent: b.test.p_rope,
            p_second_better: b.test.p_right,
            rope: r.rope,
            samples: b.test.samples,
            seed: b.seed,
            points: b.test.points.clone(),
            verdict: if b.test.p_left >= BAYES_DECIDES {
                Verdict::Better
            } else if b.test.p_right >= BAYES_DECIDES {
                Verdict::Worse
            } else if b.test.p_rope >= BAYES_DECIDES {
                Verdict::Equivalent
            } else {
                Verdict::Undecided
            },
        })
        .collect()
}

/// The profiles' model, with their values at the tabulated points.
pub(crate) fn profiles(p: &Profiles) -> ProfilesModel {
    let at = |profile: &Profile, grid: &[f64]| -> Vec<(f64, Vec<f64>)> {
        up_to_the_data(grid, profile)
            .into_iter()
            .map(|x| {
                let v = (0..p.optimizers.len())
                    .map(|s| profile.value(s, x).unwrap_or(f64::NAN))
                    .collect();
                (x, v)
            })
            .collect()
    };
    ProfilesModel {
        tau: p.tau,
        problems: p.problems.clone(),
        dims: p.dims.clone(),
        optimizers: p.optimizers.clone(),
        costs: p.costs.clone(),
        performance_at: at(&p.performance, &PERFORMANCE_AT),
        data_at: at(&p.data, &DATA_AT),
        performance: p.performance.clone(),
        data: p.data.clone(),
    }
}
