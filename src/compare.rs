//! `optbench compare BASE NEW`: did a change make an optimiser better or worse? Two
//! results directories, matched run group by run group, each pair tested.
//!
//! The runs of the two directories are matched by problem (label, and view when the
//! experiment has views) and optimiser label; when each directory holds exactly one
//! optimiser, those two are compared with each other whatever their labels. For every
//! (problem, optimiser) in both: the two medians of the final values, the change, the
//! Wilcoxon rank-sum test of NEW against BASE with Holm's correction over all the
//! comparisons, `A12` (the probability that a NEW run ends lower than a BASE run) and a
//! verdict at `alpha`: **better** (Holm p < alpha and A12 > 0.5), **worse** (Holm p <
//! alpha and A12 < 0.5), else **no significant difference**. Lower is better.
//!
//! ```no_run
//! # fn main() -> optbench::Result<()> {
//! let c = optbench::compare::compare("runs/main".as_ref(), "runs/branch".as_ref(), 0.05)?;
//! print!("{}", c.markdown());
//! std::process::exit(if c.any_worse() { 4 } else { 0 });
//! # }
//! ```

use crate::error::{Error, Result};
use optbench_stats::{self as stats, RankSumMethod};
use optbench_store::best::final_value;
use optbench_store::grid::{Grid, read_checked};
use optbench_store::layout::ResultsDir;
use optbench_store::record::{RunRecord, Status};
use serde::Serialize;
use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The file names [`write()`] uses in its output directory.
pub const MARKDOWN_FILE: &str = "compare.md";
/// The JSON file beside [`MARKDOWN_FILE`].
pub const JSON_FILE: &str = "compare.json";

/// What NEW is, relative to BASE, on one (problem, optimiser).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Significantly lower final values.
    Better,
    /// Significantly higher final values.
    Worse,
    /// No significant difference at alpha.
    NoSignificantDifference,
}

impl Verdict {
    /// The verdict as the summary writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Better => "better",
            Verdict::Worse => "worse",
            Verdict::NoSignificantDifference => "no significant difference",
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
    /// Median final value in BASE (`+inf`: no finite value).
    pub base_median: f64,
    /// Median final value in NEW.
    pub new_median: f64,
    /// `new_median - base_median` (negative: NEW lower).
    pub change: f64,
    /// Mann-Whitney U of NEW against BASE.
    pub u: f64,
    /// Two-sided p of the rank-sum test.
    pub p: f64,
    /// Exact or normal.
    pub method: RankSumMethod,
    /// p after Holm's correction over every comparison.
    pub p_holm: f64,
    /// The probability that a NEW run ends lower than a BASE run (ties half).
    pub a12_new_better: f64,
    /// The verdict at alpha.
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
    /// How runs were matched.
    pub matching: Matching,
    /// Every compared (problem, optimiser), in BASE's order.
    pub comparisons: Vec<Comparison>,
    /// Problems (or problem-optimiser pairs, as `problem / optimizer`) only in BASE.
    pub only_base: Vec<String>,
    /// The same only in NEW.
    pub only_new: Vec<String>,
}

/// The finished runs of one directory: final values by (problem, optimiser), in the
/// grid's order.
struct Side {
    groups: Vec<((String, String), Vec<f64>)>,
}

impl Side {
    fn read(dir: &Path) -> Result<Side> {
        let grid = Grid::read(dir)?;
        let mut records: Vec<RunRecord> =
            read_checked(&ResultsDir::new(dir).results(), &grid)?.into_records();
        grid.sort(&mut records);
        let mut groups: Vec<((String, String), Vec<f64>)> = Vec::new();
        for r in records.iter().filter(|r| r.status == Status::Ok) {
            let problem = match &r.view {
                Some(v) => format!("{v}/{}", r.problem),
                None => r.problem.clone(),
            };
            let key = (problem, r.optimizer.clone());
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, v)) => v.push(final_value(r)),
                None => groups.push((key, vec![final_value(r)])),
            }
        }
        if groups.is_empty() {
            return Err(Error::Experiment {
                file: ResultsDir::new(dir).results(),
                message: "holds no finished run to compare".into(),
            });
        }
        Ok(Side { groups })
    }

    fn problems(&self) -> BTreeSet<&str> {
        self.groups.iter().map(|((p, _), _)| p.as_str()).collect()
    }

    fn optimizers(&self) -> BTreeSet<&str> {
        self.groups.iter().map(|((_, o), _)| o.as_str()).collect()
    }
}

/// Compares the results directories `base` and `new` at level `alpha`.
///
/// # Errors
/// A directory that cannot be read or holds no finished run; `alpha` outside (0, 1);
/// directories without a problem in common, or without a (problem, optimiser) in common
/// when matched by label (the message names both sides' problems or optimisers).
pub fn compare(base: &Path, new: &Path, alpha: f64) -> Result<CompareReport> {
    if !(alpha > 0.0 && alpha < 1.0) {
        return Err(Error::Experiment {
            file: "<command line>".into(),
            message: format!("--alpha = {alpha}: a number in (0, 1)"),
        });
    }
    let (b, n) = (Side::read(base)?, Side::read(new)?);
    let (bp, np) = (b.problems(), n.problems());
    if bp.is_disjoint(&np) {
        let list = |s: &BTreeSet<&str>| s.iter().copied().collect::<Vec<_>>().join(", ");
        return Err(Error::Experiment {
            file: new.to_path_buf(),
            message: format!(
                "no problem in common with {}: BASE has {}; NEW has {}",
                base.display(),
                list(&bp),
                list(&np)
            ),
        });
    }
    let (bo, no) = (b.optimizers(), n.optimizers());
    let matching = if bo.len() == 1 && no.len() == 1 {
        Matching::SingleOptimizer
    } else {
        Matching::ByLabel
    };
    let partner = |(p, o): &(String, String)| -> Option<&((String, String), Vec<f64>)> {
        n.groups
            .iter()
            .find(|((np, no), _)| np == p && (matching == Matching::SingleOptimizer || no == o))
    };
    let mut comparisons = Vec::new();
    let mut only_base = Vec::new();
    for (key, base_finals) in &b.groups {
        let Some(((_, new_optimizer), new_finals)) = partner(key) else {
            only_base.push(format!("{} / {}", key.0, key.1));
            continue;
        };
        if let Some(c) = one(&key.0, &key.1, new_optimizer, base_finals, new_finals) {
            comparisons.push(c);
        }
    }
    let only_new = n
        .groups
        .iter()
        .filter(|((p, o), _)| {
            !b.groups
                .iter()
                .any(|((bp, bo), _)| bp == p && (matching == Matching::SingleOptimizer || bo == o))
        })
        .map(|((p, o), _)| format!("{p} / {o}"))
        .collect();
    if comparisons.is_empty() {
        let list = |s: &BTreeSet<&str>| s.iter().copied().collect::<Vec<_>>().join(", ");
        return Err(Error::Experiment {
            file: new.to_path_buf(),
            message: format!(
                "no optimiser in common with {} on the common problems: BASE has {}; NEW has {}",
                base.display(),
                list(&bo),
                list(&no)
            ),
        });
    }
    let raw: Vec<f64> = comparisons.iter().map(|c| c.p).collect();
    for (c, p_holm) in comparisons.iter_mut().zip(stats::holm(&raw)) {
        c.p_holm = p_holm;
        c.verdict = if p_holm < alpha && c.a12_new_better > 0.5 {
            Verdict::Better
        } else if p_holm < alpha && c.a12_new_better < 0.5 {
            Verdict::Worse
        } else {
            Verdict::NoSignificantDifference
        };
    }
    Ok(CompareReport {
        base: base.to_path_buf(),
        new: new.to_path_buf(),
        alpha,
        matching,
        comparisons,
        only_base,
        only_new,
    })
}

/// One comparison, before Holm's correction (`p_holm = p`, no verdict yet).
fn one(problem: &str, base_o: &str, new_o: &str, base: &[f64], new: &[f64]) -> Option<Comparison> {
    let (test, a12) = (stats::rank_sum(new, base)?, stats::a12(base, new)?);
    let (bm, nm) = (
        stats::summarize(base)?.median,
        stats::summarize(new)?.median,
    );
    Some(Comparison {
        problem: problem.to_owned(),
        base_optimizer: base_o.to_owned(),
        new_optimizer: new_o.to_owned(),
        base_runs: base.len(),
        new_runs: new.len(),
        base_median: bm,
        new_median: nm,
        change: if bm == nm { 0.0 } else { nm - bm },
        u: test.u,
        p: test.p,
        method: test.method,
        p_holm: test.p,
        a12_new_better: a12,
        verdict: Verdict::NoSignificantDifference,
    })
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

    /// The summary as Markdown (a table and a verdict line), for a CI job to post.
    pub fn markdown(&self) -> String {
        let mut s = String::from("## optbench compare\n\n");
        let _ = writeln!(
            s,
            "BASE `{}`, NEW `{}`; runs matched {}. Rank-sum test of NEW against BASE on the final \
             values, Holm-corrected over the {} comparisons, alpha = {}; A12 is the probability that a NEW \
             run ends lower (better).\n",
            self.base.display(),
            self.new.display(),
            match self.matching {
                Matching::ByLabel => "by problem and optimiser label",
                Matching::SingleOptimizer => "by problem (one optimiser in each directory)",
            },
            self.comparisons.len(),
            self.alpha,
        );
        let _ = writeln!(
            s,
            "**{}**: {} better, {} worse, {} no significant difference.\n",
            if self.any_worse() {
                "WORSE somewhere"
            } else {
                "nothing worse"
            },
            self.count(Verdict::Better),
            self.count(Verdict::Worse),
            self.count(Verdict::NoSignificantDifference),
        );
        s.push_str("| problem | optimizer | runs | median BASE | median NEW | change | p | p (Holm) | A12 | verdict |\n");
        s.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
        let g = |x: f64| format!("{x:.4e}");
        for c in &self.comparisons {
            let optimizer = if c.base_optimizer == c.new_optimizer {
                format!("`{}`", c.base_optimizer)
            } else {
                format!("`{}` -> `{}`", c.base_optimizer, c.new_optimizer)
            };
            let _ = writeln!(
                s,
                "| `{}` | {optimizer} | {} / {} | {} | {} | {} | {:.4} | {:.4} | {:.3} | {} |",
                c.problem,
                c.base_runs,
                c.new_runs,
                g(c.base_median),
                g(c.new_median),
                g(c.change),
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
