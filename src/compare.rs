//! `optbench compare BASE NEW`: did a change make an optimiser better or worse? Two
//! results directories, matched run group by run group, each pair tested.
//!
//! The runs of the two directories are matched by problem (label, and view when the
//! experiment has views) and optimiser label; when each directory holds exactly one
//! optimiser, those two are compared with each other whatever their labels. For every
//! (problem, optimiser) in both:
//!
//! - the runs that **failed** on each side; more failed runs in NEW is **worse**, whatever
//!   the finished runs say;
//! - the score of each finished run: its precision `f - f_opt` (floored at 1e-8) where the
//!   optimum is known, else its final value ([`stats::precision`]); the medians and the
//!   **effect** `(new - base) / max(|new|, |base|)` of the two medians
//!   ([`stats::relative_difference`]);
//! - a test of NEW against BASE: the **paired** Wilcoxon signed-rank test on the runs of
//!   equal seed when both groups ran the same seeds (same labels and master seed), else the
//!   Wilcoxon rank-sum test; Holm's correction over all the comparisons;
//! - a verdict at `alpha` and `margin` ([`Verdict::of`]): **equivalent** when the effect
//!   is within the margin, **better** or **worse** when it is beyond and the test is
//!   significant in that direction, else **undecided**. Lower is better.
//!
//! Before any test the two directories are checked: a directory locked by a writer (a run
//! in progress) or left by an interrupted `merge` is refused; one an interrupted command
//! left, one with fewer records than its grid or a torn last line is refused unless
//! [`Allow::partial`]; a difference of master seed, budget or input files is refused
//! unless allowed ([`Allow`]), and then stated. Reading and matching are linear in the
//! number of runs and groups.
//!
//! ```no_run
//! # fn main() -> optbench::Result<()> {
//! let options = optbench::compare::Options::default();
//! let c = optbench::compare::compare("runs/main".as_ref(), "runs/branch".as_ref(), &options)?;
//! print!("{}", c.markdown());
//! std::process::exit(if c.any_worse() { 4 } else { 0 });
//! # }
//! ```

use crate::error::{CommandLineError, Error, Result, ResultsError};
pub use optbench_stats::Verdict;
use optbench_stats::{self as stats, RankSumMethod, SignedRankMethod};
use optbench_store::best::final_value;
use optbench_store::grid::{Grid, read_checked};
use optbench_store::layout::{Marker, ResultsDir};
use optbench_store::lock::DirLock;
use optbench_store::record::{RunRecord, Status};
use serde::Serialize;
use std::collections::{BTreeSet, HashMap};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The file names [`write()`] uses in its output directory.
pub const MARKDOWN_FILE: &str = "compare.md";
/// The JSON file beside [`MARKDOWN_FILE`].
pub const JSON_FILE: &str = "compare.json";

/// What a comparison may go ahead despite (`--allow budget,seeds,inputs,partial`); each
/// allowed difference is stated in the summary.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Allow {
    /// Different budgets of matched groups.
    pub budget: bool,
    /// Different master seeds.
    pub seeds: bool,
    /// Different input files.
    pub inputs: bool,
    /// A directory an interrupted command left, or with fewer records than its grid.
    pub partial: bool,
}

impl Allow {
    /// The names `--allow` takes.
    pub const NAMES: [&'static str; 4] = ["budget", "seeds", "inputs", "partial"];

    /// Parses `--allow` values.
    ///
    /// # Errors
    /// A name that is not one of [`Allow::NAMES`].
    pub fn parse(names: &[String]) -> Result<Allow> {
        let mut a = Allow::default();
        for n in names {
            match n.trim() {
                "budget" => a.budget = true,
                "seeds" => a.seeds = true,
                "inputs" => a.inputs = true,
                "partial" => a.partial = true,
                other => {
                    return Err(CommandLineError::Allow {
                        given: other.to_owned(),
                        allowed: Allow::NAMES.join(", "),
                    }
                    .into());
                }
            }
        }
        Ok(a)
    }
}

/// How to compare.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Options {
    /// The significance level after Holm's correction, in (0, 1). Default 0.05.
    pub alpha: f64,
    /// The margin of the effect (the relative difference of the median scores) within
    /// which NEW and BASE are equivalent, finite and >= 0. Default 0.01.
    pub margin: f64,
    /// What the comparison may go ahead despite.
    pub allow: Allow,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            alpha: 0.05,
            margin: 0.01,
            allow: Allow::default(),
        }
    }
}

/// How the runs of the two directories were matched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Matching {
    /// By problem and optimiser label.
    ByLabel,
    /// Each directory holds one optimiser: those two against each other.
    SingleOptimizer,
}

/// The test behind a [`Comparison`]'s p-value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Test {
    /// The paired Wilcoxon signed-rank test on the runs of equal seed, by its method.
    SignedRank(SignedRankMethod),
    /// The Wilcoxon rank-sum test, by its method.
    RankSum(RankSumMethod),
    /// No test: a side has no finished run, or every pair is equal (p = 1).
    None,
}

impl Test {
    /// The test as the summary names it.
    pub fn name(self) -> String {
        let m = |m: &str| m.to_owned();
        match self {
            Test::SignedRank(SignedRankMethod::Exact) => m("paired signed-rank (exact)"),
            Test::SignedRank(SignedRankMethod::Permutation) => m("paired signed-rank (sign flips)"),
            Test::SignedRank(SignedRankMethod::Normal) => m("paired signed-rank (normal)"),
            Test::RankSum(RankSumMethod::Exact) => m("rank-sum (exact)"),
            Test::RankSum(RankSumMethod::Normal) => m("rank-sum (normal)"),
            Test::None => m("none"),
        }
    }
}

/// One compared (problem, optimiser).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The problem (prefixed by `view/` when the runs belong to a view).
    pub problem: String,
    /// The optimiser in BASE.
    pub base_optimizer: String,
    /// The optimiser in NEW (the same label unless [`Matching::SingleOptimizer`]).
    pub new_optimizer: String,
    /// Finished runs in BASE.
    pub base_runs: usize,
    /// Finished runs in NEW.
    pub new_runs: usize,
    /// Failed runs in BASE.
    pub base_failed: usize,
    /// Failed runs in NEW.
    pub new_failed: usize,
    /// What the runs are scored by: `"precision"` (`f - f_opt`, floored at 1e-8) or
    /// `"value"` (no known optimum).
    pub score: &'static str,
    /// Median score in BASE (`+inf`: no finite value or no finished run).
    pub base_median: f64,
    /// Median score in NEW.
    pub new_median: f64,
    /// `(new - base) / max(|new|, |base|)` of the medians (negative: NEW lower).
    pub effect: f64,
    /// The test.
    pub test: Test,
    /// Pairs of equal seed the paired test used (0 for the rank-sum test).
    pub pairs: usize,
    /// Two-sided p of the test (1 without one).
    pub p: f64,
    /// p after Holm's correction over every comparison.
    pub p_holm: f64,
    /// Whether the test sees NEW tending lower (paired: W- > W+; else A12 > 0.5).
    pub new_lower: bool,
    /// The probability that a NEW run ends lower than a BASE run (ties half; 0.5 without
    /// finished runs on a side).
    pub a12_new_better: f64,
    /// The verdict at alpha and the margin ([`Verdict::Worse`] too when NEW has more
    /// failed runs).
    pub verdict: Verdict,
}

/// The whole comparison of two results directories.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareReport {
    /// The BASE directory.
    pub base: PathBuf,
    /// The NEW directory.
    pub new: PathBuf,
    /// The significance level (after Holm's correction).
    pub alpha: f64,
    /// The margin of equivalence on the effect.
    pub margin: f64,
    /// How runs were matched.
    pub matching: Matching,
    /// Every difference of master seed, budget or input files between the two (each
    /// allowed, or there would be no report).
    pub differences: Vec<String>,
    /// Why a side is partial (allowed with `--allow partial`).
    pub partial: Vec<String>,
    /// Every compared (problem, optimiser), in BASE's order.
    pub comparisons: Vec<Comparison>,
    /// Problems (or problem-optimiser pairs, as `problem / optimizer`) only in BASE.
    pub only_base: Vec<String>,
    /// The same only in NEW.
    pub only_new: Vec<String>,
}

/// The runs of one (problem, optimiser) of a directory.
struct Group {
    problem: String,
    optimizer: String,
    /// (evaluations, iteration limit) of the runs.
    budget: (u64, Option<u64>),
    /// Whether the problem's optimum is known (the scores are precisions).
    precision: bool,
    /// (seed, score) of every finished run, by repetition.
    finished: Vec<(u64, f64)>,
    /// Seeds of the failed runs.
    failed: Vec<u64>,
}

/// One directory, read and checked.
struct Side {
    dir: PathBuf,
    grid: Grid,
    groups: Vec<Group>,
    /// Index of each (problem, optimiser) in `groups`.
    by_key: HashMap<(String, String), usize>,
    /// The names of its copied input files (`<hash12>-<name>`).
    inputs: BTreeSet<String>,
    /// Why it is partial (empty: complete).
    partial: Vec<String>,
}

impl Side {
    /// Reads `dir` under a shared lock (a writer holding it is refused).
    fn read(dir: &Path) -> Result<Side> {
        let _lock = DirLock::shared(dir)?;
        let layout = ResultsDir::new(dir);
        let mut partial = Vec::new();
        match Marker::read(dir) {
            Some(Marker::Writing(command)) if command == "merge" => {
                return Err(Error::results(dir, ResultsError::InterruptedMerge));
            }
            Some(Marker::Writing(command)) => partial.push(format!(
                "{}: an interrupted `{command}` wrote it last",
                dir.display()
            )),
            _ => {}
        }
        let grid = Grid::read(dir)?;
        let checked = read_checked(&layout.results(), &grid)?;
        if checked.torn {
            partial.push(format!(
                "{}: its last line is torn (an interrupted run)",
                layout.results().display()
            ));
        }
        let mut records: Vec<RunRecord> = checked.into_records();
        if records.len() < grid.run_count() {
            partial.push(format!(
                "{}: holds {} of the grid's {} runs",
                dir.display(),
                records.len(),
                grid.run_count()
            ));
        }
        sort(&grid, &mut records);
        let mut groups: Vec<Group> = Vec::new();
        let mut by_key: HashMap<(String, String), usize> = HashMap::new();
        for r in &records {
            let problem = match &r.view {
                Some(v) => format!("{v}/{}", r.problem),
                None => r.problem.clone(),
            };
            let key = (problem, r.optimizer.clone());
            let i = *by_key.entry(key.clone()).or_insert_with(|| {
                groups.push(Group {
                    problem: key.0,
                    optimizer: key.1,
                    budget: r
                        .budget
                        .map_or((grid.evaluations, None), |b| (b.evaluations, b.iterations)),
                    precision: r.optimum.is_some_and(f64::is_finite),
                    finished: Vec::new(),
                    failed: Vec::new(),
                });
                groups.len() - 1
            });
            match r.status {
                Status::Ok => groups[i]
                    .finished
                    .push((r.seed, stats::precision(final_value(r), r.optimum))),
                Status::Failed => groups[i].failed.push(r.seed),
            }
        }
        if groups.is_empty() {
            return Err(Error::results(
                layout.results(),
                ResultsError::NothingToCompare,
            ));
        }
        let inputs = std::fs::read_dir(layout.inputs())
            .map(|entries| {
                entries
                    .filter_map(|e| e.ok())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        Ok(Side {
            dir: dir.to_path_buf(),
            grid,
            groups,
            by_key,
            inputs,
            partial,
        })
    }

    fn problems(&self) -> BTreeSet<&str> {
        self.groups.iter().map(|g| g.problem.as_str()).collect()
    }

    fn optimizers(&self) -> BTreeSet<&str> {
        self.groups.iter().map(|g| g.optimizer.as_str()).collect()
    }
}

/// Sorts records by the grid's view, problem and optimiser order, then repetition, through
/// maps of the labels' positions (linear in the labels, `n log n` in the records).
fn sort(grid: &Grid, records: &mut [RunRecord]) {
    let pos = |labels: Vec<&str>| -> HashMap<String, usize> {
        labels
            .into_iter()
            .enumerate()
            .map(|(i, l)| (l.to_owned(), i))
            .collect()
    };
    let views = pos(grid.views.iter().map(|v| v.name.as_str()).collect());
    let problems = pos(grid.problems.iter().map(|p| p.label.as_str()).collect());
    let optimizers = pos(grid.optimizers.iter().map(|o| o.label.as_str()).collect());
    records.sort_by_cached_key(|r| {
        (
            views.get(r.view_name()).copied(),
            problems.get(&r.problem).copied(),
            optimizers.get(&r.optimizer).copied(),
            r.rep,
        )
    });
}

/// Compares the results directories `base` and `new` with `options`.
///
/// # Errors
/// `alpha` outside (0, 1) or a negative margin; a directory that cannot be read, is locked
/// by a writer, was left by an interrupted merge, or is partial (unless allowed); a
/// difference of master seed, budget or input files that is not allowed (the message
/// names each and the `--allow` that accepts it); directories without a problem in common,
/// or without a (problem, optimiser) in common when matched by label (the message names
/// both sides' problems or optimisers).
pub fn compare(base: &Path, new: &Path, options: &Options) -> Result<CompareReport> {
    if !(options.alpha > 0.0 && options.alpha < 1.0) {
        return Err(CommandLineError::Alpha(options.alpha).into());
    }
    if !(options.margin.is_finite() && options.margin >= 0.0) {
        return Err(CommandLineError::Margin(options.margin).into());
    }
    let (b, n) = (Side::read(base)?, Side::read(new)?);
    let partial: Vec<String> = b.partial.iter().chain(&n.partial).cloned().collect();
    if !partial.is_empty() && !options.allow.partial {
        let why = partial.join("; ");
        return Err(Error::results(new, ResultsError::Partial { why }));
    }
    let (bp, np) = (b.problems(), n.problems());
    let list = |s: &BTreeSet<&str>| s.iter().copied().collect::<Vec<_>>().join(", ");
    if bp.is_disjoint(&np) {
        let error = ResultsError::NoCommonProblem {
            base_dir: base.to_path_buf(),
            base: list(&bp),
            new: list(&np),
        };
        return Err(Error::results(new, error));
    }
    let (bo, no) = (b.optimizers(), n.optimizers());
    let matching = if bo.len() == 1 && no.len() == 1 {
        Matching::SingleOptimizer
    } else {
        Matching::ByLabel
    };
    // The partner of a group on the other side: by (problem, optimiser), or by problem
    // alone when each side holds one optimiser.
    let partner = |other: &Side, g: &Group| -> Option<usize> {
        match matching {
            Matching::ByLabel => other
                .by_key
                .get(&(g.problem.clone(), g.optimizer.clone()))
                .copied(),
            Matching::SingleOptimizer => {
                let o = other.groups.first()?.optimizer.clone();
                other.by_key.get(&(g.problem.clone(), o)).copied()
            }
        }
    };
    let mut matched = Vec::new();
    let mut only_base = Vec::new();
    for g in &b.groups {
        match partner(&n, g) {
            Some(j) => matched.push((g, &n.groups[j])),
            None => only_base.push(format!("{} / {}", g.problem, g.optimizer)),
        }
    }
    let only_new = n
        .groups
        .iter()
        .filter(|g| partner(&b, g).is_none())
        .map(|g| format!("{} / {}", g.problem, g.optimizer))
        .collect();
    if matched.is_empty() {
        let error = ResultsError::NoCommonOptimizer {
            base_dir: base.to_path_buf(),
            base: list(&bo),
            new: list(&no),
        };
        return Err(Error::results(new, error));
    }
    let differences = differences(&b, &n, &matched, options.allow)?;
    let mut comparisons: Vec<Comparison> = matched.iter().map(|(bg, ng)| one(bg, ng)).collect();
    let raw: Vec<f64> = comparisons.iter().map(|c| c.p).collect();
    for (c, p_holm) in comparisons.iter_mut().zip(stats::holm(&raw)) {
        c.p_holm = p_holm;
        c.verdict = if c.new_failed > c.base_failed {
            Verdict::Worse
        } else {
            Verdict::of(
                c.effect,
                options.margin,
                p_holm < options.alpha,
                c.new_lower,
            )
        };
    }
    Ok(CompareReport {
        base: base.to_path_buf(),
        new: new.to_path_buf(),
        alpha: options.alpha,
        margin: options.margin,
        matching,
        differences,
        partial,
        comparisons,
        only_base,
        only_new,
    })
}

/// Every difference of master seed, budget or input files between the sides, as
/// sentences; an error naming those not allowed.
fn differences(
    b: &Side,
    n: &Side,
    matched: &[(&Group, &Group)],
    allow: Allow,
) -> Result<Vec<String>> {
    let mut found: Vec<(bool, &str, String)> = Vec::new();
    if b.grid.seed != n.grid.seed {
        found.push((
            allow.seeds,
            "seeds",
            format!(
                "master seeds differ: BASE {}, NEW {}",
                b.grid.seed, n.grid.seed
            ),
        ));
    }
    let budget = |(e, i): (u64, Option<u64>)| match i {
        Some(i) => format!("{e} evaluations, {i} iterations"),
        None => format!("{e} evaluations"),
    };
    let unequal: Vec<_> = matched
        .iter()
        .filter(|(bg, ng)| bg.budget != ng.budget)
        .collect();
    if let Some((bg, ng)) = unequal.first() {
        found.push((
            allow.budget,
            "budget",
            format!(
                "budgets differ on {} of {} compared groups (first: `{} / {}`, BASE {}, NEW {})",
                unequal.len(),
                matched.len(),
                bg.problem,
                bg.optimizer,
                budget(bg.budget),
                budget(ng.budget)
            ),
        ));
    }
    if b.inputs != n.inputs {
        let side = |a: &BTreeSet<String>, o: &BTreeSet<String>| {
            let d: Vec<&str> = a.difference(o).map(String::as_str).collect();
            if d.is_empty() {
                "none".to_owned()
            } else {
                d.join(", ")
            }
        };
        found.push((
            allow.inputs,
            "inputs",
            format!(
                "input files differ (by content hash): only in BASE {}; only in NEW {}",
                side(&b.inputs, &n.inputs),
                side(&n.inputs, &b.inputs)
            ),
        ));
    }
    let refused: Vec<&(bool, &str, String)> = found.iter().filter(|f| !f.0).collect();
    if !refused.is_empty() {
        let what: Vec<&str> = refused.iter().map(|f| f.1).collect();
        let why: Vec<&str> = refused.iter().map(|f| f.2.as_str()).collect();
        let error = ResultsError::NotComparable {
            why: why.join("; "),
            allow: what.join(","),
        };
        return Err(Error::results(&n.dir, error));
    }
    Ok(found.into_iter().map(|f| f.2).collect())
}

/// One comparison, before Holm's correction (`p_holm = p`, verdict pending).
fn one(base: &Group, new: &Group) -> Comparison {
    let scores = |g: &Group| -> Vec<f64> { g.finished.iter().map(|r| r.1).collect() };
    let (bs, ns) = (scores(base), scores(new));
    let median = |v: &[f64]| stats::summarize(v).map_or(f64::INFINITY, |s| s.median);
    let (bm, nm) = (median(&bs), median(&ns));
    let a12 = stats::a12(&bs, &ns).unwrap_or(0.5);
    let seeds = |g: &Group| -> Vec<u64> {
        let mut s: Vec<u64> = g
            .finished
            .iter()
            .map(|r| r.0)
            .chain(g.failed.iter().copied())
            .collect();
        s.sort_unstable();
        s
    };
    // Same labels and master seed give the same run seeds: pair the runs by seed.
    let paired = seeds(base) == seeds(new);
    let (test, pairs, p, new_lower) = if paired {
        let by_seed: HashMap<u64, f64> = base.finished.iter().copied().collect();
        let (x, y): (Vec<f64>, Vec<f64>) = new
            .finished
            .iter()
            .filter_map(|&(seed, v)| by_seed.get(&seed).map(|&b| (v, b)))
            .unzip();
        match stats::signed_rank(&x, &y) {
            Some(t) => (Test::SignedRank(t.method), x.len(), t.p, t.x_tends_lower()),
            None => (Test::None, x.len(), 1.0, false),
        }
    } else {
        match stats::rank_sum(&ns, &bs) {
            Some(t) => (Test::RankSum(t.method), 0, t.p, a12 > 0.5),
            None => (Test::None, 0, 1.0, false),
        }
    };
    Comparison {
        problem: base.problem.clone(),
        base_optimizer: base.optimizer.clone(),
        new_optimizer: new.optimizer.clone(),
        base_runs: bs.len(),
        new_runs: ns.len(),
        base_failed: base.failed.len(),
        new_failed: new.failed.len(),
        score: if base.precision && new.precision {
            "precision"
        } else {
            "value"
        },
        base_median: bm,
        new_median: nm,
        effect: stats::relative_difference(nm, bm),
        test,
        pairs,
        p,
        p_holm: p,
        new_lower,
        a12_new_better: a12,
        verdict: Verdict::Undecided,
    }
}

impl CompareReport {
    /// Whether NEW is worse somewhere.
    pub fn any_worse(&self) -> bool {
        self.comparisons.iter().any(|c| c.verdict == Verdict::Worse)
    }

    /// How many comparisons have `verdict`.
    pub fn count(&self, verdict: Verdict) -> usize {
        self.comparisons
            .iter()
            .filter(|c| c.verdict == verdict)
            .count()
    }

    /// The summary as Markdown (what was checked, a verdict line and a table), for a CI
    /// job to post.
    pub fn markdown(&self) -> String {
        let mut s = String::from("## optbench compare\n\n");
        let _ = writeln!(
            s,
            "BASE `{}`, NEW `{}`; runs matched {}. Each run is scored by its precision f - f_opt \
             (floored at 1e-8) where the optimum is known, else its final value; effect = (NEW - BASE) / \
             max(|NEW|, |BASE|) of the median scores. Test of NEW against BASE: the paired signed-rank \
             test on runs of equal seed where both ran the same seeds, else the rank-sum test; \
             Holm-corrected over the {} comparisons, alpha = {}. Verdict: equivalent when |effect| <= \
             margin = {}; better or worse when beyond it and significant that way; else undecided. \
             More failed runs in NEW is worse. A12 is the probability that a NEW run ends lower.\n",
            self.base.display(),
            self.new.display(),
            match self.matching {
                Matching::ByLabel => "by problem and optimiser label",
                Matching::SingleOptimizer => "by problem (one optimiser in each directory)",
            },
            self.comparisons.len(),
            self.alpha,
            self.margin,
        );
        for d in &self.differences {
            let _ = writeln!(s, "- **Allowed difference**: {d}.");
        }
        for d in &self.partial {
            let _ = writeln!(s, "- **Partial (allowed)**: {d}.");
        }
        if !self.differences.is_empty() || !self.partial.is_empty() {
            s.push('\n');
        }
        let _ = writeln!(
            s,
            "**{}**: {} better, {} worse, {} equivalent, {} undecided.\n",
            if self.any_worse() {
                "WORSE somewhere"
            } else {
                "nothing worse"
            },
            self.count(Verdict::Better),
            self.count(Verdict::Worse),
            self.count(Verdict::Equivalent),
            self.count(Verdict::Undecided),
        );
        s.push_str(
            "| problem | optimizer | runs | failed | score | median BASE | median NEW | effect | test | p | p (Holm) | A12 | verdict |\n",
        );
        s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        let g = |x: f64| format!("{x:.4e}");
        for c in &self.comparisons {
            let optimizer = if c.base_optimizer == c.new_optimizer {
                format!("`{}`", c.base_optimizer)
            } else {
                format!("`{}` -> `{}`", c.base_optimizer, c.new_optimizer)
            };
            let _ = writeln!(
                s,
                "| `{}` | {optimizer} | {} / {} | {} / {} | {} | {} | {} | {:+.4} | {} | {:.4} | {:.4} | {:.3} | {} |",
                c.problem,
                c.base_runs,
                c.new_runs,
                c.base_failed,
                c.new_failed,
                c.score,
                g(c.base_median),
                g(c.new_median),
                c.effect,
                c.test.name(),
                c.p,
                c.p_holm,
                c.a12_new_better,
                c.verdict.as_str(),
            );
        }
        for (side, list) in [("BASE", &self.only_base), ("NEW", &self.only_new)] {
            if !list.is_empty() {
                let _ = writeln!(s, "\nOnly in {side} (not compared): {}.", list.join(", "));
            }
        }
        s
    }
}

/// Writes [`MARKDOWN_FILE`] and [`JSON_FILE`] into `out` (created if missing); returns
/// their paths. `out` follows the rule of what a command may write to
/// ([`optbench_store::claim::open`]: a new or empty directory, or one optbench wrote; a
/// file there it did not write, a user's `compare.md`, is never overwritten, a link never
/// followed), locked while written, each file written atomically.
///
/// # Errors
/// A directory or file optbench may not write to, or that cannot be written.
pub fn write(report: &CompareReport, out: &Path) -> Result<Vec<PathBuf>> {
    let _lock = optbench_store::lock::DirLock::acquire(out)?;
    let owned = optbench_store::claim::open(out)?;
    let md = out.join(MARKDOWN_FILE);
    optbench_store::io::write_atomic(&md, report.markdown().as_bytes())?;
    let json = out.join(JSON_FILE);
    let mut text = serde_json::to_string_pretty(report).map_err(|e| Error::Io {
        path: json.clone(),
        source: std::io::Error::other(e),
    })?;
    text.push('\n');
    optbench_store::io::write_atomic(&json, text.as_bytes())?;
    owned.close()?;
    Ok(vec![md, json])
}
