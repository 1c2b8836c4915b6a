//! What a report computes and draws: the `[report]` table of an experiment file.

use optbench_store::sweep::SweepSettings;
use optbench_store::validation::ValidationSettings;
use optbench_store::{Error, Result};
use serde::{Deserialize, Serialize};

/// Settings of [`render`](super::render). Every field has a default, so `[report]` may
/// set any subset; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReportSettings {
    /// Name of the experiment, shown in the title and in `summary.json`. Default `""`:
    /// the report directory's name.
    pub name: String,
    /// Title of the report. Default `""`: `"Benchmark report: <name>"`.
    pub title: String,
    /// Fixed budgets of the fixed-budget table, as fractions of the largest number of
    /// evaluations any run of the problem spent. Default `[0.01, 0.1, 0.5, 1.0]`. Each in
    /// (0, 1].
    pub budget_fractions: Vec<f64>,
    /// Target precisions Δf of the fixed-target table, ERT and the runtime ECDF: a run
    /// reaches the target when `best - f_ref <= Δf`, with `f_ref` the known optimum (or,
    /// without one, the best value any run found, flagged in the report). Default
    /// `[1e-1, 1e-2, ..., 1e-8]`. Each finite and >= 0.
    pub target_precisions: Vec<f64>,
    /// Significance level of the pairwise tests (after Holm's correction) and of the
    /// Nemenyi critical difference. Default 0.05. In (0, 1).
    pub alpha: f64,
    /// Region of practical equivalence of the Bayesian signed-rank test across problems,
    /// as a relative difference of medians: on each problem the score is
    /// `d = (a - b) / max(|a|, |b|)` of the two optimisers' median final values (0 when
    /// they are equal, +1 or -1 when one of them is infinite), so problems of different
    /// scales weigh alike; Benavoli et al. (2017) apply the rope to that score, the
    /// pair is "equivalent" where `|d| <= rope`. Default 0.01 (1 %). Finite and >= 0.
    pub rope: f64,
    /// The smallest effect worth detecting, as a Vargha-Delaney A12 in (0.5, 1): the power
    /// section gives the runs per optimiser a power of 0.8 needs for it (and the power the
    /// runs had against it) at the level the verdicts use, Holm's first step. Default 0.64
    /// (Vargha and Delaney's "medium").
    pub minimal_a12: f64,
    /// The family of Holm's correction of the pairwise tests: `"problem"` (default), each
    /// problem's rank-sum pairs one family and each view's signed-rank pairs across
    /// problems another; `"report"`, one family of every pairwise test of the report
    /// (every view's pairs per problem and across problems, the pairs the paper's claims
    /// read among them), so no verdict anywhere in the report reads as one of many
    /// uncorrected tests.
    pub holm_family: HolmFamily,
    /// Moré and Wild's (2009) tolerance tau of the performance and data profiles: a run
    /// has solved a problem once its best value is at most `f_L + tau (f_0 - f_L)`.
    /// Default 1e-3. In (0, 1).
    pub profile_tau: f64,
    /// Whether to run the one-at-a-time validation sweeps around the best point of each
    /// (view, problem, optimiser) (computed by the validation stage, see
    /// `optbench::validate`). Default `true`.
    pub sweeps: bool,
    /// Problems with more variables than this are not swept (two charts, full range and
    /// zoomed, per 3 variables). Default 12.
    pub sweep_max_dim: usize,
    /// How to sweep (`[report.sweep]`). Default [`SweepSettings::default`]: 201 points
    /// over the full bounds and 201 over x* ± 1 % of the range, relative tolerance 1e-9.
    pub sweep: SweepSettings,
    /// Whether to run each problem's downstream check on the best point of every
    /// optimiser. Default `true`.
    pub downstream: bool,
    /// Whether to export the runs in the IOHprofiler format under `ioh/`. Default `true`.
    /// The export is written again only when its inputs changed (its stamp,
    /// `ioh/.optbench-stamp`, says what they were).
    pub ioh: bool,
    /// Whether to export the runs of bbob problems in the COCO format under `coco/`, for
    /// cocopp. Default `true`. Written again only when its inputs changed
    /// (`coco/.optbench-stamp`).
    pub coco: bool,
    /// The experiment's view names in file order (from `[[views]]`, not a `[report]`
    /// key): the report renders one comparison per view in this order, each with the
    /// stored validation of its own best runs. Empty: the records' views by name.
    #[serde(skip)]
    pub views: Vec<String>,
    /// Plugin sections the report has beyond those its problems bring (by id, such as
    /// `"claims"`; `optbench list` names the registered ones). Default `[]`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sections: Vec<String>,
    /// Per-problem detail (final values, convergence, tests, sweep charts of every
    /// problem): `true` always, `false` never (results pooled per function and dimension,
    /// over instances), absent: pooled when the experiment varies instances (a suite).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub per_problem: Option<bool>,
    /// The problems (labels, as in `results.jsonl`) whose per-problem detail the report
    /// shows, and only theirs: in a suite's report, below the results pooled per function
    /// and dimension (`optbench report DIR --problem ID` sets it too). Default `[]`: the
    /// detail of every problem or of none, as `per_problem` says. Each must be a problem of
    /// the results.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub problems: Vec<String>,
}

/// The family of Holm's correction ([`ReportSettings::holm_family`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HolmFamily {
    /// Each problem's pairs, and each view's pairs across problems.
    #[default]
    Problem,
    /// Every pairwise test of the report.
    Report,
}

impl Default for ReportSettings {
    fn default() -> Self {
        ReportSettings {
            name: String::new(),
            title: String::new(),
            budget_fractions: vec![0.01, 0.1, 0.5, 1.0],
            target_precisions: (1..=8).map(|k| 10f64.powi(-k)).collect(),
            alpha: 0.05,
            rope: 0.01,
            minimal_a12: 0.64,
            holm_family: HolmFamily::Problem,
            profile_tau: 1e-3,
            sweeps: true,
            sweep_max_dim: 12,
            sweep: SweepSettings::default(),
            downstream: true,
            ioh: true,
            coco: true,
            views: Vec::new(),
            sections: Vec::new(),
            per_problem: None,
            problems: Vec::new(),
        }
    }
}

impl ReportSettings {
    /// The settings of the validation stage (`sweeps`, `sweep_max_dim`, `sweep`,
    /// `downstream`): they key the stored validation, not the experiment.
    pub fn validation(&self) -> ValidationSettings {
        ValidationSettings {
            sweeps: self.sweeps,
            sweep_max_dim: self.sweep_max_dim,
            sweep: self.sweep.clone(),
            downstream: self.downstream,
        }
    }

    /// Checks every invariant; the error names the key and what is allowed.
    ///
    /// ```
    /// let mut s = optbench_report::ReportSettings::default();
    /// assert!(s.check().is_ok());
    /// s.alpha = 1.5;
    /// assert!(s.check().unwrap_err().to_string().contains("alpha"));
    /// ```
    pub fn check(&self) -> Result<()> {
        let bad = |key: &str, value: String, allowed: &str| Error::Param {
            target: "[report]".into(),
            message: format!("`{key}` = {value}: {allowed}"),
        };
        if let Some(f) = self
            .budget_fractions
            .iter()
            .find(|f| !(**f > 0.0 && **f <= 1.0))
        {
            return Err(bad(
                "budget_fractions",
                f.to_string(),
                "fractions in (0, 1]",
            ));
        }
        if let Some(p) = self
            .target_precisions
            .iter()
            .find(|p| !(p.is_finite() && **p >= 0.0))
        {
            return Err(bad(
                "target_precisions",
                p.to_string(),
                "finite numbers >= 0",
            ));
        }
        if !(self.alpha > 0.0 && self.alpha < 1.0) {
            return Err(bad("alpha", self.alpha.to_string(), "a number in (0, 1)"));
        }
        if !(self.rope.is_finite() && self.rope >= 0.0) {
            return Err(bad("rope", self.rope.to_string(), "a finite number >= 0"));
        }
        if !(self.minimal_a12 > 0.5 && self.minimal_a12 < 1.0) {
            return Err(bad(
                "minimal_a12",
                self.minimal_a12.to_string(),
                "a number in (0.5, 1)",
            ));
        }
        if !(self.profile_tau > 0.0 && self.profile_tau < 1.0) {
            return Err(bad(
                "profile_tau",
                self.profile_tau.to_string(),
                "a number in (0, 1)",
            ));
        }
        self.sweep.check()
    }
}
