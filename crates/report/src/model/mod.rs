//! The report as data: every number the report shows, typed, computed from the stored
//! files alone (the records and the stored validation) by [`build`].
//!
//! `summary.json` is this model serialised ([`Report`]); the sections
//! ([`super::sections`]) turn it into document blocks, and the outputs
//! ([`super::output`]) write those. The model owns its data (no borrow of the records),
//! so a section reads nothing else.
//!
//! What is not serialised: the chart series (convergence quartiles on a grid, runtime
//! ECDFs, the final values behind a box plot, sweep curves and downstream time series).
//! They are drawn, and they are recomputable from `results.jsonl` and
//! `validation.jsonl`; in `summary.json` they would be most of its bytes (a bbob suite
//! has thousands of problems). Fields marked *chart data* below are those.

mod across;
pub(crate) mod aggregate;
mod build;
mod plugins;
mod quality;

pub(crate) use across::{BayesRow, ProfilesModel, SignedRankModel};
pub(crate) use build::build;

use super::settings::ReportSettings;
use optbench_core::{Figure, Series};
use optbench_stats::{Friedman, RankSumMethod, Summary, Verdict};
use optbench_store::sweep::{Sweep, SweepVerdict};
use serde::Serialize;

/// The whole report: one [`ViewModel`] per view (one, unnamed, without `[[views]]`).
#[derive(Debug, Clone, Serialize)]
pub(crate) struct Report {
    /// The experiment's name.
    pub(crate) name: String,
    /// The report's title.
    pub(crate) title: String,
    /// The binary (and plugins) that made the runs, as `optbench list` states it.
    pub(crate) producer: String,
    /// The settings the report was computed with.
    pub(crate) settings: ReportSettings,
    /// The runs of the experiment's grid missing from the results (absent when none is).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) partial: Option<crate::partial::Partial>,
    /// The scores and adaptations of problems of other forms (absent when no record has
    /// a `form`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) forms: Option<crate::forms::Forms>,
    /// The comparisons. Serialised flat (the view's fields at the top level) when the
    /// experiment has no views, else as `views: [{view, summary}]`.
    #[serde(flatten)]
    pub(crate) body: Body,
    /// The models of the extension sections, by section id, under `sections` (a namespace of
    /// their own: a section named like a built-in key, `runs` say, cannot shadow it).
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub(crate) sections: std::collections::BTreeMap<String, serde_json::Value>,
}

/// The views of a [`Report`].
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub(crate) enum Body {
    /// An experiment without `[[views]]`.
    Single(Box<ViewModel>),
    /// One entry per view, in the experiment's order.
    Views {
        /// The views.
        views: Vec<NamedView>,
    },
}

/// A view and its model.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct NamedView {
    /// The view's name.
    pub(crate) view: String,
    /// Its model.
    pub(crate) summary: ViewModel,
}

/// One comparison: runs at one budget, read on their own.
#[derive(Debug, Clone, Default, Serialize)]
pub(crate) struct ViewModel {
    /// The view's name (empty without views).
    #[serde(skip)]
    pub(crate) view: String,
    /// What each external plugin ran (none for built-in optimisers).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub(crate) plugins: Vec<plugins::PluginModel>,
    /// Records of the view.
    pub(crate) runs: usize,
    /// Of which failed.
    pub(crate) failed: usize,
    /// Every optimiser label, sorted.
    pub(crate) optimizers: Vec<String>,
    /// Per problem, in the experiment's order.
    pub(crate) problems: Vec<ProblemModel>,
    /// The Friedman test across problems (needs 2 problems and 2 optimisers).
    pub(crate) ranking: Option<RankingModel>,
    /// Performance and data profiles (needs 2 problems and 2 optimisers).
    pub(crate) profiles: Option<ProfilesModel>,
    /// The first failed runs (at most 10), sorted by problem, optimiser and rep.
    pub(crate) failed_runs: Vec<FailedRun>,
    /// Sweeps around best points.
    pub(crate) sweeps: Vec<SweepModel>,
    /// Downstream checks of best points.
    pub(crate) downstream: Vec<DownstreamModel>,
    /// Pass rates of the checks recorded with every run (`every_run`).
    pub(crate) downstream_runs: Vec<PassRate>,
    /// Problem figures of the best points (*chart data*).
    #[serde(skip)]
    pub(crate) figures: Vec<FigureModel>,
    /// What is missing, stale or failed in the stored validation.
    pub(crate) notes: Notes,
    /// The results pooled per function and dimension, when the report is aggregated
    /// (a suite: see [`aggregate`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) aggregate: Option<aggregate::Aggregate>,
}

impl ViewModel {
    /// The per-problem part of the view for just the problems `labels` (in the view's
    /// order): their results, sweeps, downstream checks, figures and the notes that name
    /// them; nothing across problems (no ranking, profiles or aggregate).
    pub(crate) fn only(&self, labels: &[String]) -> ViewModel {
        let keep = |p: &str| labels.iter().any(|l| l == p);
        let mentions = |notes: &[String]| -> Vec<String> {
            notes
                .iter()
                .filter(|n| labels.iter().any(|l| n.contains(&format!("`{l}`"))))
                .cloned()
                .collect()
        };
        ViewModel {
            view: self.view.clone(),
            plugins: Vec::new(),
            runs: self.runs,
            failed: self.failed,
            optimizers: self.optimizers.clone(),
            problems: self
                .problems
                .iter()
                .filter(|p| keep(&p.problem))
                .cloned()
                .collect(),
            ranking: None,
            profiles: None,
            failed_runs: self
                .failed_runs
                .iter()
                .filter(|r| keep(&r.problem))
                .cloned()
                .collect(),
            sweeps: self
                .sweeps
                .iter()
                .filter(|s| keep(&s.problem))
                .cloned()
                .collect(),
            downstream: self
                .downstream
                .iter()
                .filter(|c| keep(&c.problem))
                .cloned()
                .collect(),
            downstream_runs: self
                .downstream_runs
                .iter()
                .filter(|c| keep(&c.problem))
                .cloned()
                .collect(),
            figures: self
                .figures
                .iter()
                .filter(|f| keep(&f.problem))
                .cloned()
                .collect(),
            notes: Notes {
                validation: Vec::new(),
                sweeps: mentions(&self.notes.sweeps),
                downstream: mentions(&self.notes.downstream),
                figures: mentions(&self.notes.figures),
            },
            aggregate: None,
        }
    }
}

/// Lines on the stored validation, by the section they belong to.
#[derive(Debug, Clone, Default, Serialize)]
pub(crate) struct Notes {
    /// The validation file itself.
    pub(crate) validation: Vec<String>,
    /// Problems not swept, stale sweeps.
    pub(crate) sweeps: Vec<String>,
    /// Stale downstream checks.
    pub(crate) downstream: Vec<String>,
    /// Figures missing, failed or stale.
    pub(crate) figures: Vec<String>,
}

/// A failed run.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct FailedRun {
    /// Problem label.
    pub(crate) problem: String,
    /// Optimiser label.
    pub(crate) optimizer: String,
    /// Repetition.
    pub(crate) rep: u32,
    /// What failed.
    pub(crate) message: String,
}

/// The reference value targets are measured from.
#[derive(Debug, Clone, Copy, Serialize)]
pub(crate) struct ReferenceModel {
    /// `f_ref`.
    pub(crate) value: f64,
    /// Whether it is the known optimum (else the best value any run found).
    pub(crate) known_optimum: bool,
}

/// Everything the report says about one problem.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct ProblemModel {
    /// The label records carry.
    pub(crate) problem: String,
    /// The reference value of the fixed-target results.
    pub(crate) reference: Option<ReferenceModel>,
    /// Largest evaluations of a finished run.
    pub(crate) max_evaluations: u64,
    /// Largest iterations of a finished run.
    pub(crate) max_iterations: u64,
    /// The fixed budgets (evaluations), ascending.
    pub(crate) budgets: Vec<u64>,
    /// Who wins, as data.
    pub(crate) verdict: ProblemVerdict,
    /// One entry per optimiser that ran, by label.
    pub(crate) optimizers: Vec<OptimizerModel>,
    /// Every pair of optimisers with finished runs.
    pub(crate) pairwise: Vec<PairModel>,
    /// The family of the Holm correction of `pairwise`.
    pub(crate) family: FamilyModel,
    /// The quality measures of the best points of every run.
    pub(crate) quality: Vec<QualityModel>,
}

/// One optimiser on one problem.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct OptimizerModel {
    /// The optimiser's label.
    pub(crate) optimizer: String,
    /// Finished runs.
    pub(crate) runs: usize,
    /// Failed runs (excluded from every statistic).
    pub(crate) failed: usize,
    /// Finished runs without a finite value.
    pub(crate) no_finite_value: usize,
    /// Largest evaluations of a run.
    pub(crate) max_evaluations: u64,
    /// Median evaluations of its runs.
    pub(crate) median_evaluations: Option<f64>,
    /// Runs the optimiser ended before the budget.
    pub(crate) ended_by_optimizer: usize,
    /// Largest iterations of a run.
    pub(crate) max_iterations: u64,
    /// Summary of the final values.
    #[serde(rename = "final")]
    pub(crate) final_values: Option<Summary>,
    /// The final value of each run, by rep (*chart data*).
    #[serde(skip)]
    pub(crate) finals: Vec<f64>,
    /// The run with the lowest final value.
    pub(crate) best_run: Option<BestRun>,
    /// The best-so-far at each fixed budget.
    pub(crate) fixed_budget: Vec<AtBudget>,
    /// Fixed-target results, one per precision.
    pub(crate) fixed_target: Vec<TargetModel>,
    /// Convergence against evaluations: `(evaluations, q1, median, q3)` (*chart data*).
    #[serde(skip)]
    pub(crate) convergence_evaluations: Vec<(f64, f64, f64, f64)>,
    /// Convergence against iterations (*chart data*).
    #[serde(skip)]
    pub(crate) convergence_iterations: Vec<(f64, f64, f64, f64)>,
    /// Runtime ECDF over the fixed targets: `(evaluations, fraction)` (*chart data*).
    #[serde(skip)]
    pub(crate) ecdf: Vec<(f64, f64)>,
}

/// The best run of an optimiser on a problem.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct BestRun {
    /// Its repetition.
    pub(crate) rep: u32,
    /// Its seed.
    pub(crate) seed: u64,
    /// Its final value.
    pub(crate) best_f: Option<f64>,
    /// Its best point.
    pub(crate) best_x: Vec<f64>,
}

/// The best-so-far values at one fixed budget.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct AtBudget {
    /// The budget (evaluations).
    pub(crate) budget: u64,
    /// Their summary.
    pub(crate) summary: Option<Summary>,
}

/// One fixed-target result.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct TargetModel {
    /// Δf.
    pub(crate) precision: f64,
    /// `f_ref + Δf`.
    pub(crate) target: f64,
    /// Runs that reached it.
    pub(crate) successes: usize,
    /// Runs.
    pub(crate) runs: usize,
    /// `successes / runs` (0 without runs).
    pub(crate) success_rate: f64,
    /// COCO's expected running time (`+inf` without success).
    pub(crate) ert: f64,
}

/// One pairwise comparison.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct PairModel {
    /// The first optimiser.
    pub(crate) first: String,
    /// The second.
    pub(crate) second: String,
    /// Mann-Whitney U of the first against the second.
    pub(crate) u: f64,
    /// Its z (normal approximation; none for the exact test).
    pub(crate) z: Option<f64>,
    /// Two-sided p.
    pub(crate) p: f64,
    /// Exact or normal.
    pub(crate) method: RankSumMethod,
    /// p after Holm's correction over the problem's pairs.
    pub(crate) p_holm: f64,
    /// Probability that a run of the first ends lower.
    pub(crate) a12_first_better: f64,
    /// The score of the first against the second (relative difference of the medians'
    /// precisions; negative: the first lower).
    pub(crate) effect: f64,
    /// Better / equivalent / worse (of the first) / undecided at alpha and the rope.
    pub(crate) verdict: Verdict,
    /// The level the verdicts use at best (Holm's first step, alpha / pairs).
    pub(crate) alpha_used: f64,
    /// Post hoc: the power the test had at `alpha_used` for the observed A12 (Noether
    /// 1987).
    pub(crate) power: Option<f64>,
    /// Post hoc: runs per optimiser a power of 0.8 needs at `alpha_used` for the observed
    /// A12.
    pub(crate) runs_for_power: Option<usize>,
    /// Prospective: the power these runs had at `alpha_used` against `[report]
    /// minimal_a12`.
    pub(crate) power_minimal: Option<f64>,
    /// Prospective: runs per optimiser a power of 0.8 needs at `alpha_used` for it.
    pub(crate) runs_minimal: Option<usize>,
}

/// The family of a Holm correction, as `summary.json` states it.
#[derive(Debug, Clone, Copy, Serialize)]
pub(crate) struct FamilyModel {
    /// Always `"holm"`.
    pub(crate) correction: &'static str,
    /// `problem` (each problem's pairs; across problems, the view's pairs) or `report`
    /// (every pairwise test of the report).
    pub(crate) scope: crate::settings::HolmFamily,
    /// Its number of tests.
    pub(crate) tests: usize,
}

impl From<crate::analysis::Family> for FamilyModel {
    fn from(f: crate::analysis::Family) -> Self {
        FamilyModel {
            correction: "holm",
            scope: f.scope,
            tests: f.tests,
        }
    }
}

/// Who wins on a problem: the optimiser with the lowest median against each other one.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct ProblemVerdict {
    /// What the data allow to say.
    pub(crate) outcome: ProblemOutcome,
    /// Optimisers all of whose runs failed, with their count.
    pub(crate) all_failed: Vec<(String, usize)>,
    /// Set when the optimisers' median evaluations differ by more than 1 %: each
    /// optimiser with its median (the final values then compare unequal costs).
    pub(crate) unequal_budgets: Option<Vec<(String, f64)>>,
}

/// The comparison part of a [`ProblemVerdict`].
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub(crate) enum ProblemOutcome {
    /// No run finished.
    NoRuns,
    /// One optimiser has runs, none with a finite value.
    NoFiniteValue {
        /// It.
        optimizer: String,
    },
    /// One optimiser has runs.
    Only {
        /// It.
        optimizer: String,
        /// Its median final value.
        median: f64,
    },
    /// Several optimisers: the one with the lowest median against the others.
    Ranked {
        /// The lowest median.
        winner: String,
        /// Significantly worse than the winner (Holm p < alpha, A12 > 0.5) by more than
        /// the rope.
        beats: Vec<Versus>,
        /// Significantly more often lower than the winner (A12 < 0.5), the medians not
        /// within the rope.
        beaten_by: Vec<Versus>,
        /// Within the rope of the winner: practically equivalent, whatever the p-value.
        equivalent: Vec<Versus>,
        /// Beyond the rope but no significant difference.
        ties: Vec<Versus>,
    },
}

/// The winner against one other optimiser.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct Versus {
    /// The other optimiser.
    pub(crate) optimizer: String,
    /// Holm-adjusted p.
    pub(crate) p_holm: f64,
    /// Probability that a run of the winner ends lower.
    pub(crate) a12: f64,
}

/// The Friedman test across problems.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct RankingModel {
    /// The problems used (blocks).
    pub(crate) problems: Vec<String>,
    /// The optimisers, in the order of the ranks.
    pub(crate) optimizers: Vec<String>,
    /// The test.
    pub(crate) friedman: Friedman,
    /// Nemenyi's critical difference at the report's alpha.
    pub(crate) nemenyi_cd: Option<f64>,
    /// The bars of the Nemenyi CD diagram: sets of optimisers (indices, best first)
    /// whose average ranks lie within the critical difference.
    pub(crate) nemenyi_groups: Vec<Vec<usize>>,
    /// Pairwise signed-rank tests over the same problems.
    pub(crate) signed_rank: Option<SignedRankModel>,
    /// Bayesian signed-rank tests of every pair.
    pub(crate) bayes: Vec<BayesRow>,
    /// The score both across-problem tests take, in words.
    pub(crate) score: String,
    /// The margin of equivalence on that score (`[report] rope`).
    pub(crate) rope: f64,
    /// What the number of problems can support.
    pub(crate) design: DesignModel,
}

/// What a design of N problems can support across problems (issue: p-values the design
/// cannot produce, a posterior that is the prior).
#[derive(Debug, Clone, Serialize)]
pub(crate) struct DesignModel {
    /// The smallest p Friedman's test can produce with these k optimisers and N problems,
    /// `1 / (k!)^(N - 1)`.
    pub(crate) friedman_p_min: f64,
    /// The smallest two-sided p a signed-rank test over N problems can produce, `2 / 2^N`
    /// (1 for N = 1).
    pub(crate) signed_rank_p_min: f64,
    /// The prior's share of the Bayesian posterior's weight, `s / (s + N)` with the prior
    /// strength s = 0.5.
    pub(crate) prior_share: f64,
    /// Whether a pairwise signed-rank verdict is possible at all at the report's alpha
    /// (`signed_rank_p_min < alpha`, before Holm's correction).
    pub(crate) supports_pairwise: bool,
}

/// One quality measure of a problem: its values over the best points of the runs.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct QualityModel {
    /// The measure's name.
    pub(crate) measure: String,
    /// Whether every value is 0 or 1 (a flag: shown as a rate).
    pub(crate) flag: bool,
    /// One entry per optimiser with finished runs.
    pub(crate) optimizers: Vec<QualityStats>,
}

/// A quality measure over one optimiser's runs.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct QualityStats {
    /// The optimiser.
    pub(crate) optimizer: String,
    /// Runs with a finite value of the measure.
    pub(crate) runs: usize,
    /// Their median.
    pub(crate) median: f64,
    /// Their first quartile.
    pub(crate) q1: f64,
    /// Their third quartile.
    pub(crate) q3: f64,
    /// The least value.
    pub(crate) min: f64,
    /// The largest value.
    pub(crate) max: f64,
    /// For a flag: the fraction of runs at 1.
    pub(crate) rate: Option<f64>,
}

/// A sweep around the best point of one optimiser on one problem.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct SweepModel {
    /// The problem.
    pub(crate) problem: String,
    /// The optimiser whose best run found the point.
    pub(crate) optimizer: String,
    /// That run's rep.
    pub(crate) rep: u32,
    /// The point x*.
    pub(crate) x: Vec<f64>,
    /// `f(x*)`.
    pub(crate) f: f64,
    /// Whether every variable is validated.
    pub(crate) validated: bool,
    /// Per variable: the windows, minima and verdict.
    pub(crate) variables: Vec<SweepVariable>,
    /// The sweep with its curves (*chart data*).
    #[serde(skip)]
    pub(crate) sweep: Sweep,
}

/// One variable of a [`SweepModel`].
#[derive(Debug, Clone, Serialize)]
pub(crate) struct SweepVariable {
    /// Its name.
    pub(crate) name: String,
    /// x*_j.
    pub(crate) at: f64,
    /// The full curve's window and its lowest point `(x_j, f)`.
    pub(crate) full: ((f64, f64), (f64, f64)),
    /// The zoomed curve's window and its lowest point.
    pub(crate) zoom: ((f64, f64), (f64, f64)),
    /// Validated, or improvable by how much and where.
    pub(crate) verdict: SweepVerdict,
}

/// A downstream check of a best point.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct DownstreamModel {
    /// The problem.
    pub(crate) problem: String,
    /// The optimiser.
    pub(crate) optimizer: String,
    /// The check's id.
    pub(crate) check: String,
    /// Whether every criterion held (`None`: the check could not run).
    pub(crate) passed: Option<bool>,
    /// The measured quantities.
    pub(crate) metrics: Vec<MetricModel>,
    /// The names of the metrics shown as columns (empty: all).
    pub(crate) headline: Vec<String>,
    /// One line per failed criterion.
    pub(crate) failures: Vec<String>,
    /// Why the check could not run.
    pub(crate) error: Option<String>,
    /// Time series of the check (*chart data*).
    #[serde(skip)]
    pub(crate) series: Vec<Series>,
}

/// One measured quantity of a downstream check.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct MetricModel {
    /// Its name.
    pub(crate) name: String,
    /// Its value.
    pub(crate) value: f64,
    /// Its unit (empty: none given).
    pub(crate) unit: String,
}

/// The pass rate of a check recorded with every run.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct PassRate {
    /// The problem.
    pub(crate) problem: String,
    /// The optimiser.
    pub(crate) optimizer: String,
    /// The check.
    pub(crate) check: String,
    /// Runs checked.
    pub(crate) checked: usize,
    /// Of which passed.
    pub(crate) passed: usize,
    /// Of which the check could not run.
    pub(crate) errors: usize,
    /// `passed / checked`.
    pub(crate) rate: f64,
}

/// The figure of the best point of one optimiser.
#[derive(Debug, Clone)]
pub(crate) struct FigureModel {
    /// The problem.
    pub(crate) problem: String,
    /// The optimiser.
    pub(crate) optimizer: String,
    /// The figure.
    pub(crate) figure: Figure,
    /// The best point it draws (figures of equal points share their lines).
    pub(crate) point: Vec<f64>,
}
