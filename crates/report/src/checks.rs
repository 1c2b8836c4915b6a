//! The report's validation of best points, read from the stored validation (sweeps,
//! downstream checks, figures): matched to the analysed runs, never computed here.

use super::analysis::{Analysis, ProblemAnalysis};
use super::settings::ReportSettings;
use optbench_core::{Figure, Verdict};
use optbench_store::layout::VALIDATION_FILE as FILE;
use optbench_store::record::RunRecord;
use optbench_store::sweep::Sweep;
use optbench_store::validation::{
    Kind, Outcome, ValidationIndex, ValidationSet, ValidationSettings,
};

/// The sweep around the best point of one optimiser on one problem.
#[derive(Debug, Clone)]
pub(crate) struct SweepResult {
    /// Index of the problem in the analysis.
    pub(crate) problem: usize,
    /// The optimiser whose best run found the point.
    pub(crate) optimizer: String,
    /// That run's rep.
    pub(crate) rep: u32,
    /// The sweep.
    pub(crate) sweep: Sweep,
}

/// A downstream check of the best point of one optimiser on one problem.
#[derive(Debug, Clone)]
pub(crate) struct DownstreamResult {
    /// Index of the problem in the analysis.
    pub(crate) problem: usize,
    /// Index of the group (optimiser) in the problem.
    pub(crate) group: usize,
    /// The check's id.
    pub(crate) check: String,
    /// The verdict, or why the check could not run (or is not stored).
    pub(crate) outcome: Result<Verdict, NoVerdict>,
}

/// Why a downstream check of a best point has no verdict.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub(crate) enum NoVerdict {
    /// The validation file holds no such check.
    #[error("not checked (no check `{check}` in `{file}`)", file = FILE)]
    NotStored {
        /// The check's id.
        check: String,
    },
    /// The check was not run: the stored reason.
    #[error("{0}")]
    Skipped(String),
    /// The check returned an error or panicked: the stored message.
    #[error("{0}")]
    Failed(String),
}

/// The figure of the best point of one optimiser on one problem.
#[derive(Debug, Clone)]
pub(crate) struct FigureResult {
    /// Index of the problem in the analysis.
    pub(crate) problem: usize,
    /// The optimiser.
    pub(crate) optimizer: String,
    /// The figure.
    pub(crate) figure: Figure,
}

/// The validation shown by the report, each part with the notes on what is missing,
/// failed or stale.
#[derive(Debug, Clone, Default)]
pub(crate) struct Checks {
    /// One sweep per swept (problem, optimiser).
    pub(crate) sweeps: Vec<SweepResult>,
    /// Why best points were not swept, and stale sweeps.
    pub(crate) sweep_notes: Vec<String>,
    /// One per (problem, optimiser, check of the problem), checks in the problem's order.
    pub(crate) downstream: Vec<DownstreamResult>,
    /// Stale downstream checks.
    pub(crate) downstream_notes: Vec<String>,
    /// One figure per (problem that draws one, optimiser).
    pub(crate) figures: Vec<FigureResult>,
    /// Figures that failed, are missing or are stale.
    pub(crate) figure_notes: Vec<String>,
    /// What was wrong with the validation file itself.
    pub(crate) notes: Vec<String>,
}

/// The note on a stale check.
fn stale_note(what: &str, reason: &str) -> String {
    format!("{what}: stale ({reason}); `optbench validate DIR` or `run --resume` recomputes it")
}

/// The note on a stored check whose result does not follow from what it stores: treated
/// like a stale one.
fn edited_note(what: &str, reason: &str, wrong: &str) -> String {
    format!(
        "{what}: stale ({reason}: {wrong}); `optbench validate DIR` or `run --resume` \
         recomputes it"
    )
}

impl Checks {
    /// Looks up, for the analysed runs of `view` (`""` without `[[views]]`), every check
    /// `settings` ask for in `stored`.
    pub(crate) fn from_stored(
        analysis: &Analysis<'_>,
        stored: &ValidationSet,
        settings: &ReportSettings,
        view: &str,
    ) -> Self {
        let current = settings.validation();
        let mut c = Checks {
            notes: stored.notes.clone(),
            ..Checks::default()
        };
        let index = ValidationIndex::new(stored);
        for (i, p) in analysis.problems.iter().enumerate() {
            if settings.sweeps {
                c.sweeps(i, p, &index, view, &current);
            }
            if settings.downstream {
                c.downstream(i, p, stored, &index, view, &current);
            }
            c.figures(i, p, &index, view, &current);
        }
        c
    }

    fn sweeps(
        &mut self,
        i: usize,
        p: &ProblemAnalysis<'_>,
        stored: &ValidationIndex<'_>,
        view: &str,
        current: &ValidationSettings,
    ) {
        let label = &p.label;
        if !p.groups.iter().any(|g| with_point(g.best_run).is_some()) {
            self.sweep_notes
                .push(format!("`{label}`: not swept (no run has a best point)"));
            return;
        }
        for g in &p.groups {
            let Some(run) = with_point(g.best_run) else {
                continue;
            };
            let what = format!("`{}` on `{label}`", g.optimizer);
            let Some(check) = stored.sweep(view, label, &g.optimizer) else {
                self.sweep_notes
                    .push(format!("{what}: not swept (no sweep in `{FILE}`)"));
                continue;
            };
            if let Some(reason) = check.stale(&current.key(Kind::Sweep), run) {
                self.sweep_notes
                    .push(stale_note(&format!("{what}: the stored sweep"), reason));
            } else if let Some(wrong) = check.edited(current) {
                self.sweep_notes.push(edited_note(
                    &format!("{what}: the stored sweep"),
                    "does not match its curves (edited?)",
                    &wrong,
                ));
            }
            match &check.outcome {
                Outcome::Done(sweep) => self.sweeps.push(SweepResult {
                    problem: i,
                    optimizer: check.source.optimizer.clone(),
                    rep: check.source.rep,
                    sweep: sweep.clone(),
                }),
                Outcome::Skipped(why) => {
                    self.sweep_notes.push(format!("{what}: not swept ({why})"));
                }
                Outcome::Failed(why) => {
                    self.sweep_notes
                        .push(format!("{what}: sweep failed: {why}"));
                }
            }
        }
    }

    fn downstream(
        &mut self,
        i: usize,
        p: &ProblemAnalysis<'_>,
        stored: &ValidationSet,
        index: &ValidationIndex<'_>,
        view: &str,
        current: &ValidationSettings,
    ) {
        for (j, g) in p.groups.iter().enumerate() {
            let Some(run) = with_point(g.best_run) else {
                continue;
            };
            // The problem's checks or, without its information, the ones stored.
            let ids: Vec<&str> = match p.info {
                Some(info) => info.downstream.iter().map(String::as_str).collect(),
                None => stored
                    .downstream
                    .iter()
                    .filter(|c| {
                        c.source.view == view
                            && c.problem == p.label
                            && c.source.optimizer == g.optimizer
                    })
                    .map(|c| c.check.as_str())
                    .collect(),
            };
            for id in ids {
                let outcome = match index.downstream_of(view, &p.label, &g.optimizer, id) {
                    None => Err(NoVerdict::NotStored {
                        check: id.to_owned(),
                    }),
                    Some(found) => {
                        if let Some(reason) = found.stale(&current.key(Kind::Downstream), run) {
                            let what = format!(
                                "`{id}` of `{}` on `{}`: the stored check",
                                g.optimizer, p.label
                            );
                            self.downstream_notes.push(stale_note(&what, reason));
                        } else if let Some(wrong) = found.edited(current) {
                            let what = format!(
                                "`{id}` of `{}` on `{}`: the stored check",
                                g.optimizer, p.label
                            );
                            self.downstream_notes.push(edited_note(
                                &what,
                                "its verdict does not match its failures (edited?)",
                                &wrong,
                            ));
                        }
                        match &found.outcome {
                            Outcome::Done(v) => Ok(v.clone()),
                            Outcome::Skipped(why) => Err(NoVerdict::Skipped(why.clone())),
                            Outcome::Failed(why) => Err(NoVerdict::Failed(why.clone())),
                        }
                    }
                };
                self.downstream.push(DownstreamResult {
                    problem: i,
                    group: j,
                    check: id.to_owned(),
                    outcome,
                });
            }
        }
    }

    fn figures(
        &mut self,
        i: usize,
        p: &ProblemAnalysis<'_>,
        stored: &ValidationIndex<'_>,
        view: &str,
        current: &ValidationSettings,
    ) {
        for g in &p.groups {
            let Some(run) = with_point(g.best_run) else {
                continue;
            };
            let what = format!("the figure of `{}` on `{}`", g.optimizer, p.label);
            let Some(check) = stored.figure_of(view, &p.label, &g.optimizer) else {
                if stored.problem(&p.label).is_some() {
                    self.figure_notes
                        .push(format!("{what}: not drawn (not in `{FILE}`)"));
                }
                continue;
            };
            if let Some(reason) = check.stale(&current.key(Kind::Figure), run) {
                self.figure_notes.push(stale_note(&what, reason));
            }
            match &check.outcome {
                Outcome::Done(Some(figure)) => self.figures.push(FigureResult {
                    problem: i,
                    optimizer: g.optimizer.clone(),
                    figure: figure.clone(),
                }),
                Outcome::Done(None) => {}
                Outcome::Skipped(why) | Outcome::Failed(why) => {
                    self.figure_notes.push(format!("{what}: failed: {why}"));
                }
            }
        }
    }
}

/// A best run that has a point to check.
fn with_point(run: Option<&RunRecord>) -> Option<&RunRecord> {
    run.filter(|r| !r.best_x.is_empty())
}
