//! From run records to the numbers of the report: groups, summaries, fixed-budget and
//! fixed-target results, pairwise tests (with their power), the Friedman test, pairwise
//! signed-rank and Bayesian signed-rank tests across problems, and performance and data
//! profiles.

use super::settings::{HolmFamily, ReportSettings};
use optbench_stats::{
    self as stats, BayesSignedRank, Ert, Friedman, PairwiseSignedRank, Profile, RankSum, Summary,
};
use optbench_store::best::best_run;
pub use optbench_store::best::final_value;
use optbench_store::record::{RunRecord, Status};
use optbench_store::validation::{ProblemInfo, ValidationIndex, ValidationSet};
use std::collections::{BTreeSet, HashMap, HashSet};

/// The reference value targets are measured from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// `f_ref`.
    pub value: f64,
    /// Whether it is the problem's known optimum (else the best value any run found).
    pub known: bool,
}

/// One fixed-target result: a precision, its target value and the ERT to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetResult {
    /// Δf.
    pub precision: f64,
    /// `f_ref + Δf`.
    pub target: f64,
    /// Successes, runs and ERT.
    pub ert: Ert,
}

/// The runs of one optimiser on one problem.
#[derive(Debug, Clone)]
pub struct Group<'a> {
    /// The optimiser's label.
    pub optimizer: String,
    /// Runs with status `ok`, by rep.
    pub runs: Vec<&'a RunRecord>,
    /// Runs with status `failed` (excluded from every statistic).
    pub failed: usize,
    /// Final best value of each run in `runs` (`+inf` when it found no finite value).
    pub finals: Vec<f64>,
    /// Summary of `finals` (`None` without ok runs).
    pub summary: Option<Summary>,
    /// Summary of the best-so-far at each fixed budget of the problem.
    pub at_budget: Vec<Option<Summary>>,
    /// Fixed-target results, one per precision (empty without a reference).
    pub targets: Vec<TargetResult>,
    /// The run with the lowest final value (ties: lowest rep).
    pub best_run: Option<&'a RunRecord>,
}

impl Group<'_> {
    /// Ok runs that found no finite value.
    pub fn no_value(&self) -> usize {
        self.runs.iter().filter(|r| r.best_f.is_none()).count()
    }
}

/// A pairwise comparison of two groups of one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Pair {
    /// Index of the first group.
    pub a: usize,
    /// Index of the second group.
    pub b: usize,
    /// The rank-sum test of a's final values against b's.
    pub test: RankSum,
    /// Its p-value after Holm's correction over the pairs of this problem.
    pub p_holm: f64,
    /// Probability that a run of a ends lower than a run of b (`A12(b, a)`).
    pub a_better: f64,
    /// The score of a against b: [`stats::relative_difference`] of their medians'
    /// [`stats::precision`]s (negative: a lower), what the rope bounds.
    pub effect: f64,
    /// The level the verdicts use at best: Holm's first step, alpha / m over the m pairs
    /// of the problem.
    pub alpha_used: f64,
    /// Post hoc: the power the test had at `alpha_used` against the observed `a_better`
    /// ([`stats::rank_sum_power`] with the smaller group's runs); `None` when undefined.
    pub power: Option<f64>,
    /// Post hoc: runs per optimiser a power of 0.8 needs at `alpha_used` for the observed
    /// effect ([`stats::rank_sum_sample_size`]); `None` for no effect (A12 = 0.5).
    pub runs_needed: Option<usize>,
    /// Prospective: the power these runs had at `alpha_used` against the minimal effect
    /// (`[report] minimal_a12`).
    pub power_minimal: Option<f64>,
    /// Prospective: runs per optimiser a power of 0.8 needs at `alpha_used` for the
    /// minimal effect.
    pub runs_minimal: Option<usize>,
}

/// The family of Holm's correction a set of p-values was adjusted in
/// ([`ReportSettings::holm_family`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Family {
    /// Which tests form it.
    pub scope: HolmFamily,
    /// How many tests it has (the m of Holm's first step, alpha / m).
    pub tests: usize,
}

/// The power the pairwise verdicts aim at (the rule of thumb 0.8).
pub const TARGET_POWER: f64 = 0.8;

/// Everything computed for one problem.
#[derive(Debug, Clone)]
pub struct ProblemAnalysis<'a> {
    /// The label records carry.
    pub label: String,
    /// What the stored validation knows about the problem.
    pub info: Option<&'a ProblemInfo>,
    /// Reference value for targets.
    pub reference: Option<Reference>,
    /// Largest evaluations any ok run spent.
    pub max_evals: u64,
    /// Largest iterations any ok run began.
    pub max_iters: u64,
    /// Fixed budgets (evaluations), ascending.
    pub budgets: Vec<u64>,
    /// One group per optimiser that ran on this problem, by label.
    pub groups: Vec<Group<'a>>,
    /// Every pair of groups with ok runs.
    pub pairs: Vec<Pair>,
    /// The family their Holm correction is over.
    pub family: Family,
}

impl ProblemAnalysis<'_> {
    /// The groups with ok runs, best first by median final value (then mean, then order).
    pub fn ranking(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.groups.len())
            .filter(|&i| self.groups[i].summary.is_some())
            .collect();
        let key = |i: usize| self.groups[i].summary.map(|s| (s.median, s.mean));
        idx.sort_by(|&a, &b| {
            let (ka, kb) = (key(a), key(b));
            ka.partial_cmp(&kb).unwrap_or(std::cmp::Ordering::Equal)
        });
        idx
    }

    /// The comparison of groups i and j, oriented so that `a == i`.
    pub fn pair(&self, i: usize, j: usize) -> Option<Pair> {
        self.pairs.iter().find_map(|p| {
            if p.a == i && p.b == j {
                Some(p.clone())
            } else if p.a == j && p.b == i {
                Some(Pair {
                    a: i,
                    b: j,
                    test: p.test,
                    p_holm: p.p_holm,
                    a_better: 1.0 - p.a_better,
                    effect: -p.effect,
                    alpha_used: p.alpha_used,
                    power: p.power,
                    runs_needed: p.runs_needed,
                    power_minimal: p.power_minimal,
                    runs_minimal: p.runs_minimal,
                })
            } else {
                None
            }
        })
    }
}

/// The Friedman test over the problems every optimiser ran on.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranking {
    /// The optimisers, in the order of `test.mean_ranks`.
    pub optimizers: Vec<String>,
    /// The problems used (blocks).
    pub problems: Vec<String>,
    /// The test on the median final values.
    pub test: Friedman,
    /// Nemenyi critical difference at the report's alpha.
    pub cd: Option<f64>,
    /// The blocks of Friedman's test: `medians[p][o]`, the median final value of optimiser
    /// o on problem p (ranks within a problem: no offset of its values moves them).
    pub medians: Vec<Vec<f64>>,
    /// The blocks of the signed-rank tests: the [`stats::precision`] of each median
    /// (`f - f_opt`, floored at 1e-8, where the optimum is known; the value itself
    /// elsewhere), so that no offset of a problem's values moves a score.
    pub precisions: Vec<Vec<f64>>,
    /// How many of the problems have a known optimum (their blocks are precisions).
    pub with_optimum: usize,
    /// Pairwise Wilcoxon signed-rank tests on the scores
    /// [`stats::relative_difference`] of `medians`, Holm-adjusted: the score the Bayesian
    /// test takes too.
    pub signed_rank: Option<PairwiseSignedRank>,
    /// The Bayesian signed-rank test of every pair `a < b` on the same scores (empty above
    /// [`BAYES_MAX_PROBLEMS`] problems).
    pub bayes: Vec<BayesPair>,
    /// The rope of `bayes` (the `[report]` key).
    pub rope: f64,
    /// The family the Holm correction of `signed_rank` is over.
    pub family: Family,
}

/// Monte Carlo samples of the Bayesian signed-rank test (up to [`BAYES_FULL_UP_TO`]
/// problems; [`BAYES_SAMPLES_LARGE`] above, as each sample costs the square of the
/// problems).
pub const BAYES_SAMPLES: usize = 50_000;
/// Problems up to which [`BAYES_SAMPLES`] are drawn.
pub const BAYES_FULL_UP_TO: usize = 50;
/// Samples above [`BAYES_FULL_UP_TO`] problems.
pub const BAYES_SAMPLES_LARGE: usize = 5_000;
/// Above this many problems the Bayesian test is not computed (render time).
pub const BAYES_MAX_PROBLEMS: usize = 200;

/// The Bayesian signed-rank test of optimisers `a < b` (indices into
/// [`Ranking::optimizers`]) over the problems.
#[derive(Debug, Clone, PartialEq)]
pub struct BayesPair {
    /// The first optimiser.
    pub a: usize,
    /// The second.
    pub b: usize,
    /// The sampler's seed: [`bayes_seed`] of the two labels.
    pub seed: u64,
    /// `p_left`: a better; `p_rope`: equivalent; `p_right`: b better.
    pub test: BayesSignedRank,
}

/// The seed of the Bayesian test of optimisers `a` and `b`: the stable hash of
/// `"bayes-signed-rank\0<a>\0<b>"`, so a report is the same on every run and machine.
pub fn bayes_seed(a: &str, b: &str) -> u64 {
    optbench_store::hash::stable_hash(format!("bayes-signed-rank\0{a}\0{b}").as_bytes())
}

/// Performance and data profiles (Dolan and Moré 2002; Moré and Wild 2009) over the
/// problems on which every optimiser has finished runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Profiles {
    /// The problems (rows of `costs`).
    pub problems: Vec<String>,
    /// Their dimensions (data profiles count simplex gradients, `n + 1` evaluations).
    pub dims: Vec<usize>,
    /// The optimisers (columns).
    pub optimizers: Vec<String>,
    /// Moré and Wild's tolerance.
    pub tau: f64,
    /// `costs[p][o]`: the median over o's runs of the evaluations until the convergence
    /// test passed (`+inf` for a run that never passed it).
    pub costs: Vec<Vec<f64>>,
    /// The performance profile of `costs`.
    pub performance: Profile,
    /// The data profile of `costs`.
    pub data: Profile,
}

/// The whole analysis.
#[derive(Debug, Clone)]
pub struct Analysis<'a> {
    /// Per problem: in the order of the validation's problems (the experiment's), then
    /// the others by label.
    pub problems: Vec<ProblemAnalysis<'a>>,
    /// Every optimiser label, sorted.
    pub optimizers: Vec<String>,
    /// Across problems (needs at least 2 problems and 2 optimisers).
    pub ranking: Option<Ranking>,
    /// Performance and data profiles (needs at least 2 problems and 2 optimisers).
    pub profiles: Option<Profiles>,
}

/// Analyses `records`.
pub fn analyse<'a>(
    records: &'a [RunRecord],
    validation: &'a ValidationSet,
    settings: &ReportSettings,
) -> Analysis<'a> {
    // Deterministic order whatever the order of the records (runs finish in any order):
    // problems as the validation lists them, then the others by label; optimisers by
    // label.
    let mut labels: Vec<String> = validation
        .problems
        .iter()
        .map(|p| p.problem.clone())
        .collect();
    let listed: HashSet<&str> = labels.iter().map(String::as_str).collect();
    let others: BTreeSet<&str> = records
        .iter()
        .map(|r| r.problem.as_str())
        .filter(|l| !listed.contains(l))
        .collect();
    labels.extend(others.into_iter().map(str::to_owned));
    let optimizers: Vec<String> = records
        .iter()
        .map(|r| r.optimizer.as_str())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .map(str::to_owned)
        .collect();
    // Each problem's records, in the records' order.
    let mut by_problem: HashMap<&str, Vec<&'a RunRecord>> = HashMap::new();
    for r in records {
        by_problem.entry(r.problem.as_str()).or_default().push(r);
    }
    let index = ValidationIndex::new(validation);
    let problems: Vec<ProblemAnalysis<'a>> = labels
        .iter()
        .filter_map(|label| {
            let mine = by_problem.get(label.as_str())?.clone();
            let info = index.problem(label);
            Some(analyse_problem(label, info, mine, &optimizers, settings))
        })
        .collect();
    let ranking = rank_across(&problems, &optimizers, settings);
    let profiles = profiles(&problems, &optimizers, settings.profile_tau);
    Analysis {
        problems,
        optimizers,
        ranking,
        profiles,
    }
}

fn analyse_problem<'a>(
    label: &str,
    info: Option<&'a ProblemInfo>,
    mine: Vec<&'a RunRecord>,
    optimizers: &[String],
    settings: &ReportSettings,
) -> ProblemAnalysis<'a> {
    let ok = || mine.iter().filter(|r| r.status == Status::Ok);
    let max_evals = ok().map(|r| r.evaluations).max().unwrap_or(0);
    let max_iters = ok().map(|r| r.iterations).max().unwrap_or(0);
    let optimum = mine
        .iter()
        .find_map(|r| r.optimum)
        .or_else(|| info.and_then(|i| i.optimum));
    let reference = match optimum {
        Some(value) => Some(Reference { value, known: true }),
        None => ok()
            .filter_map(|r| r.best_f)
            .min_by(f64::total_cmp)
            .map(|value| Reference {
                value,
                known: false,
            }),
    };
    let mut budgets: Vec<u64> = settings
        .budget_fractions
        .iter()
        .map(|f| ((f * max_evals as f64).ceil() as u64).max(1))
        .filter(|_| max_evals > 0)
        .collect();
    budgets.sort_unstable();
    budgets.dedup();
    let groups: Vec<Group<'a>> = optimizers
        .iter()
        .filter(|o| mine.iter().any(|r| &&r.optimizer == o))
        .map(|o| {
            let of_o: Vec<&'a RunRecord> =
                mine.iter().copied().filter(|r| &r.optimizer == o).collect();
            group(o, &of_o, &budgets, reference, settings)
        })
        .collect();
    let pairs = compare(&groups, settings, optimum);
    let family = Family {
        scope: HolmFamily::Problem,
        tests: pairs.len(),
    };
    ProblemAnalysis {
        label: label.to_owned(),
        info,
        reference,
        max_evals,
        max_iters,
        budgets,
        groups,
        pairs,
        family,
    }
}

fn group<'a>(
    optimizer: &str,
    runs: &[&'a RunRecord],
    budgets: &[u64],
    reference: Option<Reference>,
    settings: &ReportSettings,
) -> Group<'a> {
    let mut ok: Vec<&'a RunRecord> = runs
        .iter()
        .copied()
        .filter(|r| r.status == Status::Ok)
        .collect();
    ok.sort_by_key(|r| r.rep);
    let failed = runs.len() - ok.len();
    let finals: Vec<f64> = ok.iter().map(|r| final_value(r)).collect();
    let at_budget = budgets
        .iter()
        .map(|&b| {
            let v: Vec<f64> = ok
                .iter()
                .map(|r| r.best_at_eval(b).unwrap_or(f64::INFINITY))
                .collect();
            stats::summarize(&v)
        })
        .collect();
    let targets = reference.map_or_else(Vec::new, |reference| {
        settings
            .target_precisions
            .iter()
            .map(|&precision| {
                let target = reference.value + precision;
                let outcomes: Vec<(Option<u64>, u64)> = ok
                    .iter()
                    .map(|r| {
                        let hit =
                            stats::hitting_time(r.trace.iter().map(|t| (t.eval, t.best)), target);
                        (hit, r.evaluations)
                    })
                    .collect();
                TargetResult {
                    precision,
                    target,
                    ert: stats::ert(&outcomes),
                }
            })
            .collect()
    });
    let best_run = best_run(ok.iter().copied());
    Group {
        optimizer: optimizer.to_owned(),
        summary: stats::summarize(&finals),
        runs: ok,
        failed,
        finals,
        at_budget,
        targets,
        best_run,
    }
}

fn compare(groups: &[Group<'_>], settings: &ReportSettings, optimum: Option<f64>) -> Vec<Pair> {
    let score = |g: &Group<'_>| g.summary.map(|s| stats::precision(s.median, optimum));
    let mut pairs = Vec::new();
    for a in 0..groups.len() {
        for b in a + 1..groups.len() {
            let (x, y) = (&groups[a].finals, &groups[b].finals);
            if let (Some(test), Some(a_better), Some(sa), Some(sb)) = (
                stats::rank_sum(x, y),
                stats::a12(y, x),
                score(&groups[a]),
                score(&groups[b]),
            ) {
                pairs.push(Pair {
                    a,
                    b,
                    test,
                    p_holm: test.p,
                    a_better,
                    effect: stats::relative_difference(sa, sb),
                    alpha_used: settings.alpha,
                    power: None,
                    runs_needed: None,
                    power_minimal: None,
                    runs_minimal: None,
                });
            }
        }
    }
    let raw: Vec<f64> = pairs.iter().map(|p| p.test.p).collect();
    adjust(&mut pairs, groups, &stats::holm(&raw), raw.len(), settings);
    pairs
}

/// Sets the Holm-adjusted p of each pair (`adjusted`, in order) in a family of `tests`,
/// and the power figures at the level the verdicts then use at best, alpha / `tests`.
fn adjust(
    pairs: &mut [Pair],
    groups: &[Group<'_>],
    adjusted: &[f64],
    tests: usize,
    settings: &ReportSettings,
) {
    let alpha_used = settings.alpha / tests.max(1) as f64;
    let minimal = settings.minimal_a12;
    for (p, &adj) in pairs.iter_mut().zip(adjusted) {
        let runs = groups[p.a].finals.len().min(groups[p.b].finals.len());
        p.p_holm = adj;
        p.alpha_used = alpha_used;
        p.power = stats::rank_sum_power(runs, p.a_better, alpha_used);
        p.runs_needed = stats::rank_sum_sample_size(p.a_better, alpha_used, TARGET_POWER);
        p.power_minimal = stats::rank_sum_power(runs, minimal, alpha_used);
        p.runs_minimal = stats::rank_sum_sample_size(minimal, alpha_used, TARGET_POWER);
    }
}

/// Makes every pairwise test of `analyses` (one per view: each problem's rank-sum pairs
/// and the signed-rank pairs across problems) and the sections' own tests (`sections`:
/// raw p-values, per section) one family of Holm's correction (`[report] holm_family =
/// "report"`): all raw p-values adjusted together, in that order, the power figures at the
/// family's first step. Returns the sections' adjusted p-values, as `sections`.
pub fn one_family(
    analyses: &mut [Analysis<'_>],
    settings: &ReportSettings,
    sections: &[Vec<f64>],
) -> Vec<Vec<f64>> {
    let mut raw = Vec::new();
    for a in analyses.iter() {
        for p in &a.problems {
            raw.extend(p.pairs.iter().map(|x| x.test.p));
        }
        if let Some(s) = a.ranking.as_ref().and_then(|r| r.signed_rank.as_ref()) {
            raw.extend(s.pairs.iter().map(|x| x.p));
        }
    }
    raw.extend(sections.iter().flatten());
    let family = Family {
        scope: HolmFamily::Report,
        tests: raw.len(),
    };
    let adjusted = stats::holm(&raw);
    let mut next = adjusted.into_iter();
    for a in analyses.iter_mut() {
        for p in &mut a.problems {
            let mine: Vec<f64> = next.by_ref().take(p.pairs.len()).collect();
            adjust(&mut p.pairs, &p.groups, &mine, family.tests, settings);
            p.family = family;
        }
        if let Some(r) = a.ranking.as_mut() {
            if let Some(s) = r.signed_rank.as_mut() {
                for (x, adj) in s.pairs.iter_mut().zip(next.by_ref()) {
                    x.p_holm = adj;
                }
            }
            r.family = family;
        }
    }
    sections
        .iter()
        .map(|own| next.by_ref().take(own.len()).collect())
        .collect()
}

fn rank_across(
    problems: &[ProblemAnalysis<'_>],
    optimizers: &[String],
    settings: &ReportSettings,
) -> Option<Ranking> {
    let alpha = settings.alpha;
    let mut used = Vec::new();
    let mut blocks = Vec::new();
    let mut precisions = Vec::new();
    let mut with_optimum = 0;
    for p in problems {
        let optimum = p.reference.filter(|r| r.known).map(|r| r.value);
        let medians: Option<Vec<f64>> = optimizers
            .iter()
            .map(|o| {
                p.groups
                    .iter()
                    .find(|g| &g.optimizer == o)
                    .and_then(|g| g.summary)
                    .map(|s| s.median)
            })
            .collect();
        if let Some(m) = medians {
            used.push(p.label.clone());
            precisions.push(m.iter().map(|&v| stats::precision(v, optimum)).collect());
            blocks.push(m);
            with_optimum += usize::from(optimum.is_some());
        }
    }
    let test = stats::friedman(&blocks)?;
    let cd = stats::nemenyi_cd(test.k, test.n, alpha);
    // The pairs test the scores of the precisions; the diagram orders by Friedman's mean
    // ranks of the medians (the floor of the precisions would tie what the ranks keep apart).
    let signed_rank =
        stats::pairwise_signed_rank(&precisions, stats::relative_difference).map(|mut s| {
            s.mean_ranks.clone_from(&test.mean_ranks);
            s
        });
    let bayes = bayes_pairs(&precisions, optimizers, settings.rope);
    let family = Family {
        scope: HolmFamily::Problem,
        tests: signed_rank.as_ref().map_or(0, |s| s.pairs.len()),
    };
    Some(Ranking {
        optimizers: optimizers.to_vec(),
        problems: used,
        test,
        cd,
        medians: blocks,
        precisions,
        with_optimum,
        signed_rank,
        bayes,
        rope: settings.rope,
        family,
    })
}

/// The Bayesian signed-rank test of every pair of columns of `blocks`.
fn bayes_pairs(blocks: &[Vec<f64>], optimizers: &[String], rope: f64) -> Vec<BayesPair> {
    let n = blocks.len();
    if n > BAYES_MAX_PROBLEMS {
        return Vec::new();
    }
    let samples = if n <= BAYES_FULL_UP_TO {
        BAYES_SAMPLES
    } else {
        BAYES_SAMPLES_LARGE
    };
    let mut out = Vec::new();
    for a in 0..optimizers.len() {
        for b in a + 1..optimizers.len() {
            let d: Vec<f64> = blocks
                .iter()
                .map(|row| stats::relative_difference(row[a], row[b]))
                .collect();
            let zeros = vec![0.0; d.len()];
            let seed = bayes_seed(&optimizers[a], &optimizers[b]);
            let prior = stats::BAYCOMP_PRIOR;
            if let Some(test) = stats::bayes_signed_rank(&d, &zeros, rope, prior, samples, seed) {
                out.push(BayesPair { a, b, seed, test });
            }
        }
    }
    out
}

/// The profiles over the problems where every optimiser has finished runs: the cost of a
/// run is the evaluations until Moré and Wild's test `f <= f_L + tau (f_0 - f_L)` passes,
/// with `f_L` the best value any run found on the problem and `f_0` the run's first
/// value; the cost of an optimiser is the median over its runs.
fn profiles(problems: &[ProblemAnalysis<'_>], optimizers: &[String], tau: f64) -> Option<Profiles> {
    if optimizers.len() < 2 {
        return None;
    }
    let (mut used, mut dims, mut costs) = (Vec::new(), Vec::new(), Vec::new());
    for p in problems {
        let f_best = p
            .groups
            .iter()
            .flat_map(|g| g.finals.iter().copied())
            .fold(f64::INFINITY, f64::min);
        let row: Option<Vec<f64>> = optimizers
            .iter()
            .map(|o| {
                let g = p.groups.iter().find(|g| &g.optimizer == o)?;
                let c: Vec<f64> = g
                    .runs
                    .iter()
                    .map(|r| {
                        let trace = r.trace.iter().map(|t| (t.eval, t.best));
                        stats::converged_at(trace, None, f_best, tau)
                            .map_or(f64::INFINITY, |e| e.max(1) as f64)
                    })
                    .collect();
                stats::summarize(&c).map(|s| s.median)
            })
            .collect();
        if let Some(row) = row {
            let dim = p.info.map(|i| i.dim).filter(|&d| d > 0).unwrap_or_else(|| {
                p.groups
                    .iter()
                    .flat_map(|g| g.runs.iter().map(|r| r.best_x.len()))
                    .max()
                    .unwrap_or(0)
            });
            used.push(p.label.clone());
            dims.push(dim.max(1));
            costs.push(row);
        }
    }
    if used.len() < 2 {
        return None;
    }
    Some(Profiles {
        performance: stats::performance_profile(&costs)?,
        data: stats::data_profile(&costs, &dims)?,
        problems: used,
        dims,
        optimizers: optimizers.to_vec(),
        tau,
        costs,
    })
}

/// The median, first and third quartile of `values` (each may be `+inf`).
pub fn quartiles(values: &[f64]) -> Option<(f64, f64, f64)> {
    stats::summarize(values).map(|s| (s.q1, s.median, s.q3))
}

/// The best-so-far of every run of a group on a grid of evaluations (or iterations):
/// `(grid point, q1, median, q3)`, `+inf` before a run's first finite value.
pub fn convergence(
    runs: &[&RunRecord],
    grid: &[u64],
    by_iteration: bool,
) -> Vec<(u64, f64, f64, f64)> {
    grid.iter()
        .filter_map(|&g| {
            let v: Vec<f64> = runs
                .iter()
                .map(|r| r.best_at(g, by_iteration).unwrap_or(f64::INFINITY))
                .collect();
            quartiles(&v).map(|(q1, m, q3)| (g, q1, m, q3))
        })
        .collect()
}

/// About `n` grid points from 1 to `max`, evenly spaced in log scale, `max` included.
pub fn log_grid(max: u64, n: usize) -> Vec<u64> {
    if max == 0 {
        return Vec::new();
    }
    let top = (max as f64).ln();
    let mut g: Vec<u64> = (0..n)
        .map(|i| (top * i as f64 / (n.max(2) - 1) as f64).exp().round() as u64)
        .map(|v| v.clamp(1, max))
        .collect();
    g.push(max);
    g.sort_unstable();
    g.dedup();
    g
}

/// About `n` grid points from 1 to `max`, evenly spaced, `max` included.
pub fn linear_grid(max: u64, n: usize) -> Vec<u64> {
    if max == 0 {
        return Vec::new();
    }
    let mut g: Vec<u64> = (0..n)
        .map(|i| 1 + ((max - 1) as f64 * i as f64 / (n.max(2) - 1) as f64).round() as u64)
        .collect();
    g.push(max);
    g.sort_unstable();
    g.dedup();
    g
}

/// The runtime ECDF of a group over every (run, target) pair: at each grid point, the
/// fraction of pairs whose target was hit within that many evaluations.
pub fn runtime_ecdf(group: &Group<'_>, grid: &[u64]) -> Vec<(u64, f64)> {
    let hits: Vec<Option<u64>> = group
        .runs
        .iter()
        .flat_map(|r| {
            group.targets.iter().map(move |t| {
                stats::hitting_time(r.trace.iter().map(|e| (e.eval, e.best)), t.target)
            })
        })
        .collect();
    if hits.is_empty() {
        return Vec::new();
    }
    grid.iter()
        .map(|&g| {
            let n = hits.iter().filter(|h| h.is_some_and(|e| e <= g)).count();
            (g, n as f64 / hits.len() as f64)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_hold_their_ends() {
        let g = log_grid(1000, 4);
        assert_eq!(g, [1, 10, 100, 1000]);
        assert_eq!(linear_grid(9, 5), [1, 3, 5, 7, 9]);
        assert!(log_grid(0, 5).is_empty());
        assert_eq!(log_grid(1, 5), [1]);
    }
}
