//! The record of one finished run: one line of `results.jsonl`.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The validated budget of one run (also stored in the records of views).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Budget {
    /// Objective evaluations, at least 1.
    pub evaluations: u64,
    /// Iterations (asks), if limited.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
}

/// The plugin id of a label (`coa` of `coa@paper?motion_coeff=2`): what comes before the
/// first `@` or `?`.
///
/// ```
/// assert_eq!(optbench_store::record::plugin_id("bbob?function=1&dim=2"), "bbob");
/// ```
pub fn plugin_id(label: &str) -> &str {
    label.split(['@', '?']).next().unwrap_or(label)
}

/// Whether a label gives `key` in its `?key=value&...` part.
///
/// ```
/// assert!(optbench_store::record::label_sets("bbob?lower=-1&upper=1", "lower"));
/// ```
pub fn label_sets(label: &str, key: &str) -> bool {
    label
        .split_once('?')
        .is_some_and(|(_, q)| q.split('&').any(|kv| kv.split('=').next() == Some(key)))
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// The run finished (budget spent or the optimiser stopped by itself).
    Ok,
    /// The problem or optimiser panicked; `message` says why. Nothing else is trusted.
    Failed,
}

/// A resource limit a run failed by, with the value it had.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Limit {
    /// The memory limit of one run's optimiser state (`OPTBENCH_MAX_RUN_MEMORY`), in
    /// bytes, and what the state needed.
    Memory {
        /// The limit, in bytes.
        limit: u64,
        /// The bytes the state needed.
        needed: u64,
    },
    /// The wall-clock limit of one run (`--max-run-seconds`), in seconds.
    Seconds {
        /// The limit, in seconds.
        limit: f64,
    },
}

impl Limit {
    /// Whether the limits now (`memory` bytes, `seconds` or none) are above the one this
    /// run failed by, so that running it again may succeed.
    ///
    /// ```
    /// use optbench_store::record::Limit;
    /// let m = Limit::Memory { limit: 1 << 30, needed: 3 << 30 };
    /// assert!(!m.raised(1 << 30, None) && m.raised(4 << 30, None));
    /// let s = Limit::Seconds { limit: 1.0 };
    /// assert!(!s.raised(0, Some(1.0)) && s.raised(0, Some(2.0)) && s.raised(0, None));
    /// ```
    pub fn raised(&self, memory: u64, seconds: Option<f64>) -> bool {
        match *self {
            Limit::Memory { limit, .. } => memory > limit,
            Limit::Seconds { limit } => seconds.is_none_or(|s| s > limit),
        }
    }
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// The evaluation budget was spent.
    Budget,
    /// The experiment's iteration limit was reached.
    Iterations,
    /// The optimiser ended the run (its own iteration limit or convergence test).
    Optimizer,
    /// The run failed.
    Failed,
}

/// One improvement of the best-so-far value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TraceEntry {
    /// 1-based index of the evaluation that found the improvement.
    pub eval: u64,
    /// 1-based iteration (generation, i.e. `ask`) it belongs to.
    pub iter: u64,
    /// The new best-so-far value (finite).
    pub best: f64,
}

/// The result of a downstream check, as stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct DownstreamRecord {
    /// The check's id.
    pub check: String,
    /// Whether every criterion held.
    pub passed: bool,
    /// Measured quantities (non-finite values are stored as `null`).
    pub metrics: BTreeMap<String, Option<f64>>,
    /// One line per failed criterion.
    pub failures: Vec<String>,
    /// Set when the check itself could not run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// One finished run: the schema of a `results.jsonl` line (see the README).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// The fingerprint of the experiment the run belongs to (see `optbench::fingerprint`);
    /// empty in records written before it existed.
    #[serde(default)]
    pub fingerprint: String,
    /// The problem's label as given in the experiment (`"path@s2"`, `"rastrigin?dim=10"`).
    pub problem: String,
    /// The problem's resolved parameters (defaults, then preset, then overrides).
    pub problem_params: serde_json::Value,
    /// The optimiser's label as given (`"coa@paper"`).
    pub optimizer: String,
    /// The optimiser's resolved parameters.
    pub params: serde_json::Value,
    /// Repetition index, 0-based.
    pub rep: u32,
    /// The experiment's view this run belongs to (absent without `[[views]]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view: Option<String>,
    /// The budget this run had (stored for runs of a view; absent without `[[views]]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<Budget>,
    /// The seed of this run's generator, derived from the master seed.
    pub seed: u64,
    /// How the run ended.
    pub status: Status,
    /// Why it stopped.
    pub stop: Stop,
    /// The panic message of a failed run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    /// The resource limit that failed the run, when one did: `--resume` runs it again
    /// once the limit is raised ([`Limit::raised`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limit: Option<Limit>,
    /// Best value found (`null` if no finite value was seen).
    pub best_f: Option<f64>,
    /// The point of `best_f` (empty if none).
    pub best_x: Vec<f64>,
    /// Objective evaluations spent (never more than the budget).
    pub evaluations: u64,
    /// Iterations (asks) begun.
    pub iterations: u64,
    /// Evaluations that returned NaN or an infinity (counted as `+inf`).
    pub nonfinite: u64,
    /// Evaluations that *failed* (an external problem could not compute a value): counted
    /// as evaluations and in `nonfinite`, and told to the optimiser as `+inf`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub failed_evaluations: u64,
    /// What an external plugin reported it ran (see `docs/protocol.md`): `identity` (name,
    /// version, libraries, command), `config` (the effective configuration, every option
    /// after defaults) and `library_seed`. Absent for built-in optimisers, whose
    /// parameters say it all.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plugin: Option<serde_json::Value>,
    /// The problem's known optimal value, if any.
    pub optimum: Option<f64>,
    /// Every improvement of the best-so-far value, in order.
    pub trace: Vec<TraceEntry>,
    /// The problem's exact quality measures of `best_x` (non-finite as `null`).
    #[serde(default)]
    pub quality: BTreeMap<String, Option<f64>>,
    /// A downstream check of `best_x`, when the experiment asks for one on every run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub downstream: Option<DownstreamRecord>,
    /// What a run on a problem of another form than one noise-free objective in a
    /// continuous box keeps (absent for those: their records are as before).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub form: Option<FormRecord>,
    /// Wall-clock seconds of the run (the only field that is not reproducible).
    pub seconds: f64,
}

/// The newest version of [`FormRecord`]'s fields; this optbench reads every version from
/// 1 to it. A record without `form` is of a problem of one noise-free objective in a
/// continuous box, as every record was before.
///
/// - 1: the fields but `penalized_trace`.
/// - 2: `penalized_trace`, COCO's logged value of a constrained problem. Only records of
///   constrained problems are written as version 2 ([`FormRecord::schema_for`]): the form
///   part of every other record holds the fields of version 1 and is written as before,
///   byte for byte. A version-1 record of a constrained problem has no penalised trace
///   (its COCO export falls back to the best feasible value).
pub const FORM_SCHEMA: u32 = 2;

/// The first version of [`FormRecord`]'s fields (without `penalized_trace`).
pub const FORM_SCHEMA_V1: u32 = 1;

/// Which scalar of a run `best_f` and the trace hold: the one the statistics, profiles
/// and `compare` use, as COCO scores each kind of problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Score {
    /// The objective value (one noise-free objective; its domains may be integer).
    #[default]
    Value,
    /// The noise-free value of the evaluated points (a noisy problem): the optimiser saw
    /// the noisy ones.
    NoiseFree,
    /// The best value among feasible points (constraints): a run that found no feasible
    /// point has no `best_f`, and ranks after every run that did.
    BestFeasible,
    /// COCO's hypervolume indicator gap of the non-dominated points evaluated so far (two
    /// objectives): the reference value minus the normalised hypervolume.
    HypervolumeGap,
}

impl Score {
    /// The words a report uses for it.
    pub fn describe(self) -> &'static str {
        match self {
            Score::Value => "the best value",
            Score::NoiseFree => "the best noise-free value (the optimiser saw noisy values)",
            Score::BestFeasible => {
                "the best feasible value (runs without a feasible point rank last)"
            }
            Score::HypervolumeGap => "the hypervolume gap to COCO's reference",
        }
    }
}

/// The part of a record of a problem with integer or categorical variables, constraints,
/// several objectives or noise (schema [`FORM_SCHEMA`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct FormRecord {
    /// The version of these fields.
    pub schema: u32,
    /// What `best_f` and the trace hold.
    pub score: Score,
    /// Constraint evaluations, counted apart from objective evaluations as cocoex counts
    /// them (each evaluated point's constraints are evaluated with its objectives).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub constraint_evaluations: u64,
    /// The evaluation that found the first feasible point (constraints), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_feasible: Option<u64>,
    /// The smallest constraint violation seen (0 once a feasible point was found).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_violation: Option<f64>,
    /// Every improvement of the best-so-far of COCO's logged value of a constrained
    /// problem with a known optimum fopt, over every evaluation, feasible or not
    /// (`logger_bbob_evaluate` in COCO's `logger_bbob.c`): `max(f, fopt) + sum_i max(g_i,
    /// 0)`, the absolute value, as the trace holds values and the export subtracts fopt
    /// (the record's `optimum`). A NaN `f` or violation counts as COCO's `2e21`, an
    /// infinite one as `3e21`, so every evaluation has a finite value and the first
    /// entry is at evaluation 1. Empty for other problems, a run without evaluations, and
    /// records of schema 1 (since schema 2).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub penalized_trace: Vec<TraceEntry>,
    /// The objectives the optimiser saw at `best_x` (noisy problem: the noisy value of
    /// the noise-free best).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub seen: Vec<f64>,
    /// The final non-dominated points, objectives only (two objectives).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub front: Vec<Vec<f64>>,
    /// The adaptations the experiment asked for this pairing (`relax`, `ignore_noise`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub adaptations: Vec<optbench_core::Adaptation>,
}

impl FormRecord {
    /// The schema a form part is written with: [`FORM_SCHEMA`] for a problem with
    /// constraints, [`FORM_SCHEMA_V1`] for the others, whose fields are those of version 1
    /// (their records do not change).
    pub fn schema_for(constraints: usize) -> u32 {
        if constraints > 0 {
            FORM_SCHEMA
        } else {
            FORM_SCHEMA_V1
        }
    }
}

/// A run's cell: (view name, problem label, optimiser label, repetition); the view is
/// empty for an experiment without `[[views]]`.
pub type RunKey = (String, String, String, u32);

impl RunRecord {
    /// The key that identifies a run within an experiment (for `--resume`, shards and
    /// merge): (view, problem, optimiser, repetition), the view empty without `[[views]]`.
    pub fn key(&self) -> RunKey {
        (
            self.view.clone().unwrap_or_default(),
            self.problem.clone(),
            self.optimizer.clone(),
            self.rep,
        )
    }

    /// The name of the view the run belongs to (empty without `[[views]]`).
    pub fn view_name(&self) -> &str {
        self.view.as_deref().unwrap_or("")
    }

    /// The best-so-far value after `evals` evaluations (`None` before the first finite one).
    pub fn best_at_eval(&self, evals: u64) -> Option<f64> {
        self.trace
            .iter()
            .take_while(|t| t.eval <= evals)
            .last()
            .map(|t| t.best)
    }

    /// The best-so-far value at `at` evaluations, or at the end of iteration `at` when
    /// `by_iteration`.
    pub fn best_at(&self, at: u64, by_iteration: bool) -> Option<f64> {
        if by_iteration {
            self.best_at_iter(at)
        } else {
            self.best_at_eval(at)
        }
    }

    /// The best-so-far value at the end of iteration `iter`.
    pub fn best_at_iter(&self, iter: u64) -> Option<f64> {
        self.trace
            .iter()
            .take_while(|t| t.iter <= iter)
            .last()
            .map(|t| t.best)
    }
}

/// For `skip_serializing_if`: a zero count is left out of a record.
#[allow(clippy::trivially_copy_pass_by_ref)] // serde passes a reference
fn is_zero(n: &u64) -> bool {
    *n == 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng as _, SeedableRng};

    /// A resumed or re-rendered experiment reads its points back from `results.jsonl`:
    /// they must be the same bits, or downstream checks and sweeps would differ from
    /// those of the run that wrote them (serde_json needs `float_roundtrip` for this).
    #[test]
    fn floats_survive_the_json_round_trip_bit_for_bit() {
        let mut rng = optbench_core::Rng::seed_from_u64(3);
        let xs: Vec<f64> = (0..20_000)
            .map(|i| match i % 3 {
                0 => rng.random::<f64>() * 0.1,
                1 => f64::from_bits(rng.random::<u64>() >> 2),
                _ => (rng.random::<f64>() - 0.5) * 1e6,
            })
            .collect();
        let record = RunRecord {
            fingerprint: String::new(),
            problem: "p".into(),
            problem_params: serde_json::json!({}),
            optimizer: "o".into(),
            params: serde_json::json!({}),
            rep: 0,
            view: None,
            budget: None,
            seed: u64::MAX,
            status: Status::Ok,
            stop: Stop::Budget,
            message: None,
            limit: None,
            best_f: Some(0.1 + 0.2),
            best_x: xs.clone(),
            evaluations: 1,
            iterations: 1,
            nonfinite: 0,
            failed_evaluations: 0,
            plugin: None,
            optimum: None,
            trace: vec![],
            quality: BTreeMap::new(),
            downstream: None,
            form: None,
            seconds: 0.0,
        };
        let back: RunRecord =
            serde_json::from_str(&serde_json::to_string(&record).unwrap()).unwrap();
        assert_eq!(back.seed, u64::MAX);
        assert_eq!(back.best_f.unwrap().to_bits(), (0.1f64 + 0.2).to_bits());
        let differ = xs
            .iter()
            .zip(&back.best_x)
            .filter(|(a, b)| a.to_bits() != b.to_bits())
            .count();
        assert_eq!(differ, 0);
    }
}
