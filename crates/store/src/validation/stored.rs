//! The stored validation: typed items, one per line of `validation.jsonl`.

use super::ValidationSettings;
use crate::record::RunRecord;
use crate::sweep::Sweep;
use optbench_core::{Figure, Verdict};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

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
    /// Its view ([`RunRecord::view_name`]: empty without `[[views]]`, and then not
    /// written; files written before views read as empty).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub view: String,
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
            view: run.view_name().to_owned(),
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

/// A stored result whose conclusion can be re-derived from what else it stores, so that
/// a hand-edited conclusion is recognised.
pub trait Derived {
    /// What does not follow from the rest of the result, if anything.
    fn underived(&self, settings: &ValidationSettings) -> Option<String>;
}

impl Derived for Sweep {
    /// The verdicts and minima must follow from the curves ([`Sweep::mismatch`]).
    fn underived(&self, settings: &ValidationSettings) -> Option<String> {
        self.mismatch(settings.sweep.rel_tol)
    }
}

impl Derived for Verdict {
    /// `passed` must say that no criterion failed: `failures` is empty exactly when the
    /// check passed (the contract of [`Verdict`]). The criteria themselves are the
    /// problem's code and are not re-judged here.
    fn underived(&self, _: &ValidationSettings) -> Option<String> {
        (self.passed != self.failures.is_empty()).then(|| {
            format!(
                "`passed` = {} with {} failed criteria",
                self.passed,
                self.failures.len()
            )
        })
    }
}

impl Derived for Option<Figure> {
    /// A figure is drawn by the problem's code: nothing in it can be re-derived.
    fn underived(&self, _: &ValidationSettings) -> Option<String> {
        None
    }
}

impl<T: Derived> Check<T> {
    /// Why this check's stored result does not follow from what it stores (edited by
    /// hand?), if it does not; `None` for skipped and failed checks.
    pub fn edited(&self, settings: &ValidationSettings) -> Option<String> {
        match &self.outcome {
            Outcome::Done(t) => t.underived(settings),
            Outcome::Skipped(_) | Outcome::Failed(_) => None,
        }
    }
}

/// One line of `validation.jsonl`, tagged by `kind`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Entry {
    /// What the report needs to know about a problem.
    Problem(ProblemInfo),
    /// The one-at-a-time sweep around the best point of one optimiser.
    Sweep(Check<Sweep>),
    /// The downstream check of the best point of one optimiser.
    Downstream(Check<Verdict>),
    /// The figure of the best point of one optimiser (`None`: the problem draws none).
    Figure(Check<Option<Figure>>),
}

/// The validation of a results directory: everything the report shows that needed
/// plugin code, computed once and stored. Checks are of the best run of each (view,
/// problem, optimiser).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ValidationSet {
    /// One per problem, in the experiment's order.
    pub problems: Vec<ProblemInfo>,
    /// At most one per (view, problem, optimiser).
    pub sweeps: Vec<Check<Sweep>>,
    /// At most one per (view, problem, optimiser, check id).
    pub downstream: Vec<Check<Verdict>>,
    /// At most one per (view, problem, optimiser).
    pub figures: Vec<Check<Option<Figure>>>,
    /// What was wrong with the file it was read from (unreadable lines, ...), for the
    /// report; never written.
    pub notes: Vec<String>,
}

impl<T> Check<T> {
    /// Whether this is the check of the best run of `optimizer` on `problem` in `view`.
    fn is_of(&self, view: &str, problem: &str, optimizer: &str) -> bool {
        self.source.view == view && self.problem == problem && self.source.optimizer == optimizer
    }
}

/// Puts `check` into `list`, replacing the one of the same (view, problem, optimiser,
/// check id).
fn put<T>(list: &mut Vec<Check<T>>, check: Check<T>) {
    let s = &check.source;
    match list
        .iter_mut()
        .find(|x| x.is_of(&s.view, &check.problem, &s.optimizer) && x.check == check.check)
    {
        Some(slot) => *slot = check,
        None => list.push(check),
    }
}

/// The check of `optimizer` on `problem` in `view` in `list`.
fn find<'a, T>(
    list: &'a [Check<T>],
    view: &str,
    problem: &str,
    optimizer: &str,
) -> Option<&'a Check<T>> {
    list.iter().find(|c| c.is_of(view, problem, optimizer))
}

impl ValidationSet {
    /// Adds an entry, replacing the one with the same key (kind and problem, for checks
    /// view and optimiser, and for downstream checks the check id): later lines of the
    /// file win. A downstream check without an id (an older file) takes the id of its
    /// problem's main check, when that problem is already known.
    pub fn insert(&mut self, entry: Entry) {
        match entry {
            Entry::Problem(p) => match self.problems.iter_mut().find(|x| x.problem == p.problem) {
                Some(slot) => *slot = p,
                None => self.problems.push(p),
            },
            Entry::Sweep(c) => put(&mut self.sweeps, c),
            Entry::Downstream(mut c) => {
                if c.check.is_empty()
                    && let Some(main) = self.problem(&c.problem).and_then(|p| p.downstream.first())
                {
                    c.check = main.clone();
                }
                put(&mut self.downstream, c);
            }
            Entry::Figure(c) => put(&mut self.figures, c),
        }
    }

    /// [`insert`](Self::insert)s every entry, in order, each in constant time (a suite's
    /// file has thousands of lines).
    pub fn extend(&mut self, entries: impl IntoIterator<Item = Entry>) {
        type Owned = (String, String, String, String);
        fn owned<T>(c: &Check<T>) -> Owned {
            (
                c.source.view.clone(),
                c.problem.clone(),
                c.source.optimizer.clone(),
                c.check.clone(),
            )
        }
        fn put_at<T>(list: &mut Vec<Check<T>>, at: &mut HashMap<Owned, usize>, c: Check<T>) {
            let k = owned(&c);
            match at.get(&k) {
                Some(&i) => list[i] = c,
                None => {
                    at.insert(k, list.len());
                    list.push(c);
                }
            }
        }
        let mut problems: HashMap<String, usize> = HashMap::new();
        let (mut sweeps, mut downstream, mut figures) =
            (HashMap::new(), HashMap::new(), HashMap::new());
        for (i, p) in self.problems.iter().enumerate() {
            problems.entry(p.problem.clone()).or_insert(i);
        }
        for (i, c) in self.sweeps.iter().enumerate() {
            sweeps.entry(owned(c)).or_insert(i);
        }
        for (i, c) in self.downstream.iter().enumerate() {
            downstream.entry(owned(c)).or_insert(i);
        }
        for (i, c) in self.figures.iter().enumerate() {
            figures.entry(owned(c)).or_insert(i);
        }
        for entry in entries {
            match entry {
                Entry::Problem(p) => match problems.get(&p.problem) {
                    Some(&i) => self.problems[i] = p,
                    None => {
                        problems.insert(p.problem.clone(), self.problems.len());
                        self.problems.push(p);
                    }
                },
                Entry::Sweep(c) => put_at(&mut self.sweeps, &mut sweeps, c),
                Entry::Downstream(mut c) => {
                    if c.check.is_empty()
                        && let Some(main) = problems
                            .get(&c.problem)
                            .and_then(|&i| self.problems[i].downstream.first())
                    {
                        c.check = main.clone();
                    }
                    put_at(&mut self.downstream, &mut downstream, c);
                }
                Entry::Figure(c) => put_at(&mut self.figures, &mut figures, c),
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

    /// The sweep around the best point of an optimiser on a problem in a view (`""`
    /// without `[[views]]`).
    pub fn sweep(&self, view: &str, problem: &str, optimizer: &str) -> Option<&Check<Sweep>> {
        find(&self.sweeps, view, problem, optimizer)
    }

    /// The downstream check `check` (its id) of the best point of an optimiser on a
    /// problem in a view.
    pub fn downstream_of(
        &self,
        view: &str,
        problem: &str,
        optimizer: &str,
        check: &str,
    ) -> Option<&Check<Verdict>> {
        self.downstream
            .iter()
            .find(|c| c.is_of(view, problem, optimizer) && c.check == check)
    }

    /// The figure of the best point of an optimiser on a problem in a view.
    pub fn figure_of(
        &self,
        view: &str,
        problem: &str,
        optimizer: &str,
    ) -> Option<&Check<Option<Figure>>> {
        find(&self.figures, view, problem, optimizer)
    }
}

/// The key of a check: (view, problem, optimiser, check id).
type Key<'a> = (&'a str, &'a str, &'a str, &'a str);

/// Map from key to the first check of `list` with it (what the linear lookups find);
/// without `by_id` the check id is left out of the key (sweeps, figures).
fn first_of<T>(list: &[Check<T>], by_id: bool) -> HashMap<Key<'_>, &Check<T>> {
    let mut map = HashMap::with_capacity(list.len());
    for c in list {
        let id = if by_id { c.check.as_str() } else { "" };
        map.entry((
            c.source.view.as_str(),
            c.problem.as_str(),
            c.source.optimizer.as_str(),
            id,
        ))
        .or_insert(c);
    }
    map
}

/// A [`ValidationSet`] indexed for lookups: the same answers as its methods, each in
/// constant time (a suite's report looks up thousands of problems and checks).
#[derive(Debug)]
pub struct ValidationIndex<'a> {
    problems: HashMap<&'a str, &'a ProblemInfo>,
    sweeps: HashMap<Key<'a>, &'a Check<Sweep>>,
    downstream: HashMap<Key<'a>, &'a Check<Verdict>>,
    figures: HashMap<Key<'a>, &'a Check<Option<Figure>>>,
}

impl<'a> ValidationIndex<'a> {
    /// Indexes `set`.
    pub fn new(set: &'a ValidationSet) -> Self {
        let mut problems = HashMap::with_capacity(set.problems.len());
        for p in &set.problems {
            problems.entry(p.problem.as_str()).or_insert(p);
        }
        ValidationIndex {
            problems,
            sweeps: first_of(&set.sweeps, false),
            downstream: first_of(&set.downstream, true),
            figures: first_of(&set.figures, false),
        }
    }

    /// As [`ValidationSet::problem`].
    pub fn problem(&self, problem: &str) -> Option<&'a ProblemInfo> {
        self.problems.get(problem).copied()
    }

    /// As [`ValidationSet::sweep`].
    pub fn sweep(&self, view: &str, problem: &str, optimizer: &str) -> Option<&'a Check<Sweep>> {
        self.sweeps.get(&(view, problem, optimizer, "")).copied()
    }

    /// As [`ValidationSet::downstream_of`].
    pub fn downstream_of(
        &self,
        view: &str,
        problem: &str,
        optimizer: &str,
        check: &str,
    ) -> Option<&'a Check<Verdict>> {
        self.downstream
            .get(&(view, problem, optimizer, check))
            .copied()
    }

    /// As [`ValidationSet::figure_of`].
    pub fn figure_of(
        &self,
        view: &str,
        problem: &str,
        optimizer: &str,
    ) -> Option<&'a Check<Option<Figure>>> {
        self.figures.get(&(view, problem, optimizer, "")).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lines as written before views: no `view` in the sources.
    const OLD: [&str; 3] = [
        r#"{"kind":"problem","problem":"p","dim":2,"variables":["x1","x2"],"optimum":null,"downstream":"c"}"#,
        r#"{"kind":"downstream","problem":"p","source":{"optimizer":"ga","rep":1,"seed":9,"x":[0.5,0.25]},"settings":"0011223344556677","outcome":{"done":{"passed":true,"metrics":[],"failures":[],"series":[]}}}"#,
        r#"{"kind":"figure","problem":"p","source":{"optimizer":"ga","rep":1,"seed":9,"x":[0.5,0.25]},"settings":"8899aabbccddeeff","outcome":{"done":null}}"#,
    ];

    /// `extend` gives the set one `insert` per entry gives, and the index answers as the
    /// set's linear lookups, replaced lines included.
    #[test]
    fn extend_and_the_index_agree_with_insert_and_the_lookups() {
        let mut lines: Vec<Entry> = OLD
            .iter()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        lines.extend(lines.clone());
        let mut one_by_one = ValidationSet::default();
        for e in lines.clone() {
            one_by_one.insert(e);
        }
        let mut bulk = ValidationSet::default();
        bulk.extend(lines);
        assert_eq!(bulk, one_by_one);
        assert_eq!(bulk.figures.len(), 1);
        let index = ValidationIndex::new(&bulk);
        assert_eq!(index.problem("p"), bulk.problem("p"));
        assert_eq!(
            index.figure_of("", "p", "ga"),
            bulk.figure_of("", "p", "ga")
        );
        assert_eq!(
            index.downstream_of("", "p", "ga", "c"),
            bulk.downstream_of("", "p", "ga", "c")
        );
        assert!(index.downstream_of("", "p", "ga", "").is_none());
        assert!(index.sweep("", "p", "ga").is_none() && index.problem("q").is_none());
    }

    #[test]
    fn lines_written_before_views_read_as_the_unnamed_view() {
        let mut set = ValidationSet::default();
        for line in OLD {
            set.insert(serde_json::from_str(line).unwrap());
        }
        // The old single downstream id is the problem's main check.
        let d = set.downstream_of("", "p", "ga", "c").unwrap();
        assert_eq!(d.source.view, "");
        assert_eq!((d.source.rep, d.source.seed), (1, 9));
        assert_eq!(d.source.x, [0.5, 0.25]);
        assert!(matches!(&d.outcome, Outcome::Done(v) if v.passed));
        assert!(set.figure_of("", "p", "ga").is_some());
        assert!(set.downstream_of("fair", "p", "ga", "c").is_none());
        // Written back, the unnamed view is left out; the figure's line is as it was.
        let entries = set.entries();
        for entry in &entries {
            assert!(!serde_json::to_string(entry).unwrap().contains("\"view\""));
        }
        assert_eq!(serde_json::to_string(&entries[2]).unwrap(), OLD[2]);
    }

    #[test]
    fn each_view_keeps_its_own_check() {
        let mut set = ValidationSet::default();
        for (view, rep) in [("fair", 1), ("paper", 2), ("fair", 3)] {
            let mut line: serde_json::Value = serde_json::from_str(OLD[2]).unwrap();
            line["source"]["view"] = view.into();
            line["source"]["rep"] = rep.into();
            set.insert(serde_json::from_value(line).unwrap());
        }
        // Two views, the later line of `fair` replacing the earlier one.
        assert_eq!(set.figures.len(), 2);
        assert_eq!(set.figure_of("fair", "p", "ga").unwrap().source.rep, 3);
        assert_eq!(set.figure_of("paper", "p", "ga").unwrap().source.rep, 2);
        assert!(set.figure_of("", "p", "ga").is_none());
        let text = serde_json::to_string(&set.entries()[0]).unwrap();
        assert!(
            text.contains(r#""source":{"view":"fair","optimizer":"ga""#),
            "{text}"
        );
    }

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
                view: String::new(),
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
        assert_eq!(set.downstream_of("", "p", "o", "a").unwrap().check, "a");
        let b = set.downstream_of("", "p", "o", "b").unwrap();
        assert_eq!(b.outcome, Outcome::Done(Verdict::default()));
        assert!(set.downstream_of("", "p", "o", "c").is_none());
        // A later line with the same key replaces the earlier one.
        set.insert(Entry::Downstream(check("b", true)));
        assert_eq!(set.downstream.len(), 2);
        assert!(matches!(
            &set.downstream_of("", "p", "o", "b").unwrap().outcome,
            Outcome::Done(v) if v.passed
        ));
    }
}
