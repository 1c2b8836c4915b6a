//! A run's evaluations on a problem of another form than one noise-free objective: every
//! value of each point at once ([`Problem::evaluate_full`]), the run's own noise, and the
//! one scalar per evaluation that the trace, `best_f` and every statistic use, as COCO
//! scores each kind ([`Score`]).
//!
//! - Noise: the optimiser sees the noisy value; the score is the noise-free value of the
//!   evaluated point (COCO's logger records the best noise-free value).
//! - Constraints: the score is the objective of a feasible point (violation 0) and
//!   `+inf` for an infeasible one, so `best_f` is the best feasible value and a run that
//!   found no feasible point has none. Constraint evaluations are counted apart: each
//!   evaluated point's constraints are evaluated with its objectives, as cocoex counts
//!   `evaluations_constraints` when `problem.constraint(x)` is called with `problem(x)`.
//!   With a known optimum fopt the record also keeps the trace COCO's bbob logger scores
//!   (`form.penalized_trace`, schema 2): the improvements of COCO's logged value
//!   `max(f, fopt) + sum_i max(g_i, 0)` over every evaluation, feasible or not
//!   ([`logged_value`], `logger_bbob_evaluate`, whose fopt is the problem's best value,
//!   `best_value`), for the COCO export.
//! - Two objectives: the score after each evaluation is COCO's hypervolume indicator of
//!   every non-dominated point evaluated so far ([`Indicator`], bit for bit cocoex's
//!   logger): the reference minus the normalised hypervolume (plus the distance to the
//!   region of interest before a point reaches it), negative once the reference is
//!   beaten; `best_f` is its final value, and the record keeps the final archive. A
//!   problem of two objectives gives its region ([`Problem::region`]: ideal and nadir);
//!   more than two objectives are not scored.

use super::drive::RunError;
use optbench_core::front::Indicator;
use optbench_core::{Batch, Evaluation, Evaluations, Form, Noise, Problem};
use optbench_problems::bbob::constrained::scoring::logged_value;
use optbench_store::record::{FormRecord, Score, TraceEntry};

/// The state of a run's full evaluations.
pub(crate) struct FullEvaluator {
    form: Form,
    noise: Noise,
    point: Evaluation,
    evaluations: Evaluations,
    scores: Vec<f64>,
    /// The archive and indicator of a two-objective run.
    indicator: Option<Indicator>,
    /// The problem's known optimum, with constraints: COCO's logged values are kept.
    fopt: Option<f64>,
    /// COCO's logged value of each point of the last batch (with `fopt`).
    logged: Vec<f64>,
    record: FormRecord,
}

/// The salt of a run's noise seed: the noise never shares the optimiser's stream.
const NOISE_SALT: u64 = 0x6e6f_6973_655f_7365; // "noise_se"

/// The run's noise seed from its seed (SplitMix64 of the salted seed).
pub(crate) fn noise_seed(seed: u64) -> u64 {
    let mut z = (seed ^ NOISE_SALT).wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl FullEvaluator {
    /// The evaluator of a run on `problem` from `seed`; `Ok(None)` for a problem of one
    /// noise-free objective without constraints (the scalar path).
    ///
    /// # Errors
    /// [`RunError::Unscorable`]: a problem of more than two objectives, or of two
    /// without a region of interest.
    pub(crate) fn new(problem: &dyn Problem, seed: u64) -> Result<Option<Self>, RunError> {
        let form = problem.form();
        if form.is_single() {
            return Ok(None);
        }
        let indicator = match form.objectives {
            1 => None,
            2 => Some(
                problem
                    .region()
                    .as_ref()
                    .and_then(Indicator::for_region)
                    .ok_or_else(|| RunError::Unscorable {
                        problem: problem.id().to_owned(),
                        why: "has two objectives and no region of interest (ideal and nadir \
                              points, `Problem::region`) to normalise its hypervolume"
                            .to_owned(),
                    })?,
            ),
            m => {
                return Err(RunError::Unscorable {
                    problem: problem.id().to_owned(),
                    why: format!("has {m} objectives (the runner scores one or two)"),
                });
            }
        };
        let score = if form.objectives > 1 {
            Score::HypervolumeGap
        } else if form.constraints > 0 {
            Score::BestFeasible
        } else {
            Score::NoiseFree
        };
        Ok(Some(FullEvaluator {
            form,
            noise: problem.noise(noise_seed(seed)),
            point: Evaluation::for_form(&form),
            evaluations: Evaluations::new(form),
            scores: Vec::new(),
            indicator,
            fopt: problem.optimum().filter(|_| form.constraints > 0),
            logged: Vec::new(),
            record: FormRecord {
                schema: FormRecord::schema_for(form.constraints),
                score,
                ..FormRecord::default()
            },
        }))
    }

    /// Evaluates the first `n` points of `batch`: the values the optimiser sees into
    /// `values` (its first objective), the scores into [`score`](Self::score), every
    /// value into [`evaluations`](Self::evaluations). Returns how many points failed.
    pub(crate) fn evaluate(
        &mut self,
        problem: &dyn Problem,
        batch: &Batch,
        n: usize,
        values: &mut [f64],
    ) -> optbench_core::Result<u64> {
        self.evaluations.clear();
        self.scores.clear();
        self.logged.clear();
        let mut failed = 0;
        for (i, x) in batch.rows().take(n).enumerate() {
            self.point.objectives.fill(f64::NAN);
            self.point.constraints.fill(f64::NAN);
            self.point.noise_free.fill(f64::NAN);
            if problem.try_evaluate_full(x, &mut self.noise, &mut self.point)? {
                failed += 1;
            }
            let seen = self.point.objectives[0];
            values[i] = seen;
            let value = if self.form.noisy {
                self.point.noise_free[0]
            } else {
                seen
            };
            let score = if let Some(ind) = self.indicator.as_mut() {
                let o = if self.form.noisy {
                    &self.point.noise_free
                } else {
                    &self.point.objectives
                };
                ind.add([o[0], o[1]])
            } else if self.form.constraints > 0 {
                if let Some(fopt) = self.fopt {
                    self.logged
                        .push(logged_value(value, fopt, &self.point.constraints));
                }
                let violation = self.point.violation();
                self.record.constraint_evaluations += 1;
                let least = self.record.least_violation.get_or_insert(f64::INFINITY);
                *least = least.min(violation);
                if violation == 0.0 {
                    value
                } else {
                    f64::INFINITY
                }
            } else {
                value
            };
            self.scores.push(if score.is_finite() {
                score
            } else {
                f64::INFINITY
            });
            // What an optimiser is told is finite or `+inf`, as on the scalar path.
            for v in &mut self.point.objectives {
                if !v.is_finite() {
                    *v = f64::INFINITY;
                }
            }
            self.evaluations
                .push(&self.point.objectives, &self.point.constraints);
        }
        Ok(failed)
    }

    /// Marks the first feasible evaluation and an improvement of COCO's logged value:
    /// `at` is the 1-based index of the run's evaluation of point `i` of the last batch,
    /// in iteration `iter`.
    pub(crate) fn note(&mut self, i: usize, at: u64, iter: u64) {
        if self.form.constraints == 0 {
            return;
        }
        if self.record.first_feasible.is_none() && self.evaluations.violation(i) == 0.0 {
            self.record.first_feasible = Some(at);
        }
        if let Some(&value) = self.logged.get(i) {
            let trace = &mut self.record.penalized_trace;
            // COCO's logger takes evaluation 1 whatever its value, then improvements.
            if trace.last().is_none_or(|t| value < t.best) {
                trace.push(TraceEntry {
                    eval: at,
                    iter,
                    best: value,
                });
            }
        }
    }

    /// The score of point `i` of the last batch (`+inf` when not finite).
    pub(crate) fn score(&self, i: usize) -> f64 {
        self.scores[i]
    }

    /// What the optimiser sees of point `i` of the last batch, kept for the best point.
    pub(crate) fn seen(&mut self, i: usize) {
        self.record.seen.clear();
        self.record
            .seen
            .extend_from_slice(self.evaluations.objectives(i));
    }

    /// Every value of the last batch's points.
    pub(crate) fn evaluations(&self) -> &Evaluations {
        &self.evaluations
    }

    /// What the record keeps of the run (with two objectives, the final archive).
    pub(crate) fn into_record(mut self) -> FormRecord {
        if let Some(ind) = &self.indicator {
            self.record.front = ind.front().map(|p| p.objectives.to_vec()).collect();
        }
        self.record
    }
}
