//! The stored validation: typed items, one per line of `validation.jsonl`.

use crate::record::RunRecord;
use crate::sweep::Sweep;
use optbench_core::{Figure, Verdict};
use serde::{Deserialize, Serialize};

/// What the report needs to know about a problem without building it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProblemInfo {
    /// The problem's label (as in the records).
    pub problem: String,
    /// Number of variables.
    pub dim: usize,
    /// Names of the variables.
    pub variables: Vec<String>,
    /// The known optimal value, if any.
    pub optimum: Option<f64>,
    /// The ids of the problem's downstream checks, the main one first (empty: none).
    /// Files written before a problem could offer several hold one id or `null`; both
    /// are read.
    #[serde(default, deserialize_with = "one_or_many")]
    pub downstream: Vec<String>,
}

/// Reads a list of ids, or the older single id or `null`.
fn one_or_many<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Ids {
        One(String),
        Many(Vec<String>),
    }
    Ok(match Option::<Ids>::deserialize(d)? {
        None => Vec::new(),
        Some(Ids::One(id)) => vec![id],
        Some(Ids::Many(ids)) => ids,
    })
}

/// The run whose best point a check examined.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Source {
    /// Its optimiser's label.
    pub optimizer: String,
    /// Its rep.
    pub rep: u32,
    /// Its seed.
    pub seed: u64,
    /// The point checked (the run's `best_x`).
    pub x: Vec<f64>,
}

impl Source {
    /// The source of a check of `run`'s best point.
    pub fn of(run: &RunRecord) -> Self {
        Source {
            optimizer: run.optimizer.clone(),
            rep: run.rep,
            seed: run.seed,
            x: run.best_x.clone(),
        }
    }
}

/// How a check ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome<T> {
    /// It ran; its result.
    Done(T),
    /// It was not run, for the reason given (a problem too large to sweep, ...).
    Skipped(String),
    /// It returned an error or panicked (the message says which).
    Failed(String),
}

/// One check of one best point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Check<T> {
    /// The problem's label.
    pub problem: String,
    /// Downstream checks: the id of the check (one problem may offer several); empty
    /// for sweeps and figures, and left out of the file then. A downstream line of an
    /// older file without it is the problem's main check ([`ValidationSet::insert`]).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub check: String,
    /// The run whose best point was checked.
    pub source: Source,
    /// The key of the settings it was computed with (see [`ValidationSettings`]).
    ///
    /// [`ValidationSettings`]: super::ValidationSettings
    pub settings: String,
    /// What it gave.
    pub outcome: Outcome<T>,
}

impl<T> Check<T> {
    /// Why this check does not validate the current results, if it does not: computed
    /// with other settings (`settings` is the current key) or on another point than
    /// `run`'s (the best run changed since).
    pub fn stale(&self, settings: &str, run: &RunRecord) -> Option<&'static str> {
        if self.settings != settings {
            Some("computed with other settings")
        } else if self.source != Source::of(run) {
            Some("computed on another point: the best run changed")
        } else {
            None
        }
    }
}

/// One line of `validation.jsonl`, tagged by `kind`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Entry {
    /// What the report needs to know about a problem.
    Problem(ProblemInfo),
    /// The one-at-a-time sweep around the best point of a problem.
    Sweep(Check<Sweep>),
    /// The downstream check of the best point of one optimiser.
    Downstream(Check<Verdict>),
    /// The figure of the best point of one optimiser (`None`: the problem draws none).
    Figure(Check<Option<Figure>>),
}

/// The validation of a results directory: everything the report shows that needed
/// plugin code, computed once and stored.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ValidationSet {
    /// One per problem, in the experiment's order.
    pub problems: Vec<ProblemInfo>,
    /// At most one per problem.
    pub sweeps: Vec<Check<Sweep>>,
    /// At most one per (problem, optimiser, check id).
    pub downstream: Vec<Check<Verdict>>,
    /// At most one per (problem, optimiser).
    pub figures: Vec<Check<Option<Figure>>>,
    /// What was wrong with the file it was read from (unreadable lines, ...), for the
    /// report; never written.
    pub notes: Vec<String>,
}

impl ValidationSet {
    /// Adds an entry, replacing the one with the same key (kind, problem and, for
    /// downstream checks and figures, optimiser, and for downstream checks the check id):
    /// later lines of the file win. A downstream check without an id (an older file)
    /// takes the id of its problem's main check, when that problem is already known.
    pub fn insert(&mut self, entry: Entry) {
        fn put<T>(list: &mut Vec<T>, item: T, same: impl Fn(&T) -> bool) {
            match list.iter_mut().find(|x| same(x)) {
                Some(slot) => *slot = item,
                None => list.push(item),
            }
        }
        match entry {
            Entry::Problem(p) => {
                let label = p.problem.clone();
                put(&mut self.problems, p, |x| x.problem == label);
            }
            Entry::Sweep(c) => {
                let label = c.problem.clone();
                put(&mut self.sweeps, c, |x| x.problem == label);
            }
            Entry::Downstream(mut c) => {
                if c.check.is_empty()
                    && let Some(main) = self.problem(&c.problem).and_then(|p| p.downstream.first())
                {
                    c.check = main.clone();
                }
                let key = (
                    c.problem.clone(),
                    c.source.optimizer.clone(),
                    c.check.clone(),
                );
                put(&mut self.downstream, c, |x| {
                    (&x.problem, &x.source.optimizer, &x.check) == (&key.0, &key.1, &key.2)
                });
            }
            Entry::Figure(c) => {
                let key = (c.problem.clone(), c.source.optimizer.clone());
                put(&mut self.figures, c, |x| {
                    (&x.problem, &x.source.optimizer) == (&key.0, &key.1)
                });
            }
        }
    }

    /// Every entry: problems, then sweeps, downstream checks and figures, each in the
    /// order held (the file's canonical order).
    pub fn entries(&self) -> Vec<Entry> {
        let problems = self.problems.iter().cloned().map(Entry::Problem);
        let sweeps = self.sweeps.iter().cloned().map(Entry::Sweep);
        let downstream = self.downstream.iter().cloned().map(Entry::Downstream);
        let figures = self.figures.iter().cloned().map(Entry::Figure);
        problems
            .chain(sweeps)
            .chain(downstream)
            .chain(figures)
            .collect()
    }

    /// The information on a problem.
    pub fn problem(&self, problem: &str) -> Option<&ProblemInfo> {
        self.problems.iter().find(|p| p.problem == problem)
    }

    /// The sweep of a problem.
    pub fn sweep(&self, problem: &str) -> Option<&Check<Sweep>> {
        self.sweeps.iter().find(|c| c.problem == problem)
    }

    /// The downstream check `check` (its id) of an optimiser's best point on a problem.
    pub fn downstream_of(
        &self,
        problem: &str,
        optimizer: &str,
        check: &str,
    ) -> Option<&Check<Verdict>> {
        self.downstream
            .iter()
            .find(|c| c.problem == problem && c.source.optimizer == optimizer && c.check == check)
    }

    /// The figure of an optimiser's best point on a problem.
    pub fn figure_of(&self, problem: &str, optimizer: &str) -> Option<&Check<Option<Figure>>> {
        self.figures
            .iter()
            .find(|c| c.problem == problem && c.source.optimizer == optimizer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(downstream: &str) -> ProblemInfo {
        serde_json::from_str(&format!(
            r#"{{"problem":"p","dim":1,"variables":["x1"],"optimum":null{downstream}}}"#
        ))
        .unwrap()
    }

    #[test]
    fn problem_info_reads_the_old_single_id_and_null() {
        assert_eq!(info(r#","downstream":"a""#).downstream, ["a"]);
        assert!(info(r#","downstream":null"#).downstream.is_empty());
        assert!(info("").downstream.is_empty());
        assert_eq!(info(r#","downstream":["a","b"]"#).downstream, ["a", "b"]);
        let now = serde_json::to_string(&info(r#","downstream":"a""#)).unwrap();
        assert!(now.ends_with(r#""downstream":["a"]}"#), "{now}");
    }

    #[test]
    fn downstream_checks_are_keyed_by_their_id_and_old_lines_are_the_main_check() {
        let check = |id: &str, passed: bool| Check {
            problem: "p".into(),
            check: id.into(),
            source: Source {
                optimizer: "o".into(),
                rep: 0,
                seed: 1,
                x: vec![0.5],
            },
            settings: "k".into(),
            outcome: Outcome::Done(Verdict {
                passed,
                ..Verdict::default()
            }),
        };
        let mut set = ValidationSet::default();
        set.insert(Entry::Problem(info(r#","downstream":["a","b"]"#)));
        // A line of an older file: no `check` key.
        let mut old = serde_json::to_value(Entry::Downstream(check("", true))).unwrap();
        assert!(old.get("check").is_none());
        old.as_object_mut().unwrap().remove("check");
        set.insert(serde_json::from_value(old).unwrap());
        set.insert(Entry::Downstream(check("b", false)));
        assert_eq!(set.downstream.len(), 2);
        assert_eq!(set.downstream_of("p", "o", "a").unwrap().check, "a");
        let b = set.downstream_of("p", "o", "b").unwrap();
        assert_eq!(b.outcome, Outcome::Done(Verdict::default()));
        assert!(set.downstream_of("p", "o", "c").is_none());
        // A later line with the same key replaces the earlier one.
        set.insert(Entry::Downstream(check("b", true)));
        assert_eq!(set.downstream.len(), 2);
        assert!(matches!(
            &set.downstream_of("p", "o", "b").unwrap().outcome,
            Outcome::Done(v) if v.passed
        ));
    }
}
