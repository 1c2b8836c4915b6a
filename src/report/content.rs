//! The report's content: tables, charts and text, as one list of blocks.

use super::analysis::{self, Analysis, ProblemAnalysis};
use super::charts::{self, Axis, Scale};
use super::checks::{Checks, DownstreamResult, FigureResult, SweepResult};
use super::doc::{Block, Cell, Table};
use super::settings::ReportSettings;
use super::text::{Slugs, short};
use crate::record::{RunRecord, Status, Stop};
use crate::stats::Magnitude;

/// The report before it is written: blocks (which hold the tables and charts), and the
/// problems met while building it.
#[derive(Debug, Default)]
pub(crate) struct Content {
    /// The document.
    pub(crate) blocks: Vec<Block>,
    /// Charts that could not be drawn, with the reason.
    pub(crate) warnings: Vec<String>,
    slugs: Slugs,
}

impl Content {
    fn h(&mut self, level: u8, text: impl Into<String>) {
        self.blocks.push(Block::Heading(level, text.into()));
    }

    fn p(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Para(text.into()));
    }

    fn table(&mut self, t: Table) {
        if !t.rows.is_empty() {
            self.blocks.push(Block::Table(t));
        }
    }

    /// Adds a chart under `charts/<stem>.svg`, or a note saying why it is missing.
    fn chart(&mut self, stem: &str, title: String, svg: charts::ChartResult) {
        let block = chart_block(&mut self.slugs, &mut self.warnings, stem, title, svg);
        self.blocks.push(block);
    }
}

/// The block of a chart under `charts/<stem>.svg` (the stem made distinct by `slugs`), or
/// the note saying why it is missing (also added to `warnings`).
pub(crate) fn chart_block(
    slugs: &mut Slugs,
    warnings: &mut Vec<String>,
    stem: &str,
    title: String,
    svg: charts::ChartResult,
) -> Block {
    let stem = slugs.make(stem);
    match svg {
        Ok(svg) => Block::Chart {
            title,
            file: format!("charts/{stem}.svg"),
            svg,
        },
        Err(e) => {
            let msg = format!("chart `charts/{stem}.svg` ({title}) not drawn: {e}");
            warnings.push(msg.clone());
            Block::Para(format!("*{msg}*"))
        }
    }
}

/// The tables of `blocks`, in order.
pub(crate) fn tables_of(blocks: &[Block]) -> impl Iterator<Item = &Table> {
    blocks.iter().filter_map(|b| match b {
        Block::Table(t) => Some(t),
        _ => None,
    })
}

/// The charts `(relative file, svg)` of `blocks`, in order.
pub(crate) fn charts_of(blocks: &[Block]) -> impl Iterator<Item = (&str, &str)> {
    blocks.iter().filter_map(|b| match b {
        Block::Chart { file, svg, .. } => Some((file.as_str(), svg.as_str())),
        _ => None,
    })
}

fn code(s: &str) -> String {
    format!("`{}`", s.replace('`', "'"))
}

/// One line saying who wins on a problem.
pub(crate) fn verdict(p: &ProblemAnalysis<'_>, alpha: f64) -> String {
    let ranking = p.ranking();
    let mut parts: Vec<String> = Vec::new();
    match ranking.as_slice() {
        [] => parts.push(format!("on {}, no run finished", code(&p.label))),
        [only] if p.groups[*only].summary.is_some_and(|s| !s.best.is_finite()) => {
            parts.push(format!(
                "on {}, {} has runs but none found a finite value",
                code(&p.label),
                code(&p.groups[*only].optimizer)
            ));
        }
        [only] => {
            let g = &p.groups[*only];
            parts.push(format!(
                "on {}, only {} has runs (median final value {})",
                code(&p.label),
                code(&g.optimizer),
                g.summary.map_or_else(String::new, |s| short(s.median))
            ));
        }
        [w, rest @ ..] => {
            let winner = &p.groups[*w].optimizer;
            let stat = |pair: &analysis::Pair| {
                format!("p = {}, A12 = {}", short(pair.p_holm), short(pair.a_better))
            };
            let pairs: Vec<(usize, analysis::Pair)> = rest
                .iter()
                .filter_map(|&j| p.pair(*w, j).map(|pair| (j, pair)))
                .collect();
            let significant = |pair: &analysis::Pair| pair.p_holm < alpha;
            let pick = |keep: &dyn Fn(&analysis::Pair) -> bool| -> Vec<(usize, analysis::Pair)> {
                pairs.iter().filter(|(_, x)| keep(x)).cloned().collect()
            };
            let beats = pick(&|x| significant(x) && x.a_better > 0.5);
            // A lower median with a significant A12 < 0.5: the other is better more often.
            let beaten = pick(&|x| significant(x) && x.a_better < 0.5);
            let ties = pick(&|x| !significant(x) || x.a_better == 0.5);
            let list = |v: &[(usize, analysis::Pair)]| {
                v.iter()
                    .map(|(j, pair)| format!("{} ({})", code(&p.groups[*j].optimizer), stat(pair)))
                    .collect::<Vec<_>>()
                    .join(" and ")
            };
            let head = format!("on {}, {}", code(&p.label), code(winner));
            if beats.is_empty() {
                parts.push(format!("{head} has the lowest median"));
            } else {
                parts.push(format!("{head} beats {}", list(&beats)));
            }
            if !beaten.is_empty() {
                parts.push(format!(
                    "but a run of {} is more often lower",
                    list(&beaten)
                ));
            }
            if !ties.is_empty() {
                parts.push(format!("no significant difference from {}", list(&ties)));
            }
        }
    }
    for g in p
        .groups
        .iter()
        .filter(|g| g.runs.is_empty() && g.failed > 0)
    {
        parts.push(format!(
            "{}: all {} runs failed",
            code(&g.optimizer),
            g.failed
        ));
    }
    if let Some(note) = unequal_budgets(p) {
        parts.push(note);
    }
    parts.join("; ")
}

/// A warning when the optimisers of a problem spent different numbers of evaluations
/// (median over their finished runs differ by more than 1 %): their final values then
/// compare unequal costs, and the fixed-budget table is the fair comparison.
fn unequal_budgets(p: &ProblemAnalysis<'_>) -> Option<String> {
    let medians: Vec<(&str, f64)> = p
        .groups
        .iter()
        .filter(|g| !g.runs.is_empty())
        .map(|g| {
            let mut evals: Vec<f64> = g.runs.iter().map(|r| r.evaluations as f64).collect();
            evals.sort_by(f64::total_cmp);
            (g.optimizer.as_str(), crate::stats::quantile(&evals, 0.5))
        })
        .collect();
    let lo = medians.iter().map(|m| m.1).fold(f64::INFINITY, f64::min);
    let hi = medians.iter().map(|m| m.1).fold(0.0, f64::max);
    (medians.len() > 1 && hi > 1.01 * lo).then(|| {
        let list = medians
            .iter()
            .map(|(o, m)| format!("{} {}", code(o), short(*m)))
            .collect::<Vec<_>>()
            .join(", ");
        format!(
            "**unequal budgets** (median evaluations: {list}): the final values compare \
             unequal costs; the fixed-budget table compares at equal ones"
        )
    })
}

/// Builds the whole report.
pub(crate) fn build(
    name: &str,
    title: &str,
    records: &[RunRecord],
    a: &Analysis<'_>,
    checks: &Checks,
    settings: &ReportSettings,
) -> Content {
    let mut c = Content::default();
    let failed = records
        .iter()
        .filter(|r| r.status == Status::Failed)
        .count();
    c.h(1, title);
    c.p(format!(
        "Experiment {}: {} problems, {} optimisers, {} runs in `results.jsonl` ({} finished, {} failed). \
         This report is computed from the files alone (`results.jsonl`, and `validation.jsonl` for the \
         sweeps, downstream checks and figures); `optbench report DIR` re-renders it without running \
         anything.",
        code(name),
        a.problems.len(),
        a.optimizers.len(),
        records.len(),
        records.len() - failed,
        failed
    ));
    if !settings.producer.is_empty() {
        c.p(format!("Runs by {}.", settings.producer));
    }
    experiment(&mut c, a, records, settings);
    c.h(2, "Verdicts");
    c.p(format!(
        "One line per problem: the optimiser with the lowest median final value, against each other \
         optimiser. \"Beats\" means a two-sided Wilcoxon rank-sum (Mann-Whitney U) test on the final \
         values rejects equality at alpha = {} after Holm's correction over the pairs of that problem, \
         and A12 > 0.5. p is the Holm-adjusted p-value; A12 is the probability that a run of the first \
         ends lower than a run of the second (0.5: no effect; Vargha and Delaney's 0.56 / 0.64 / 0.71 \
         mark small / medium / large effects).",
        settings.alpha
    ));
    c.blocks.push(Block::List(
        a.problems
            .iter()
            .map(|p| verdict(p, settings.alpha))
            .collect(),
    ));
    final_values(&mut c, a);
    convergence(&mut c, a);
    fixed_budget(&mut c, a);
    fixed_target(&mut c, a, settings);
    pairwise(&mut c, a);
    across(&mut c, a, settings);
    if !checks.notes.is_empty() {
        c.h(2, "Validation");
        c.p("What is wrong with the stored validation (`validation.jsonl`); the sections below show what it holds:");
        c.blocks.push(Block::List(checks.notes.clone()));
    }
    sweep_section(&mut c, a, &checks.sweeps, &checks.sweep_notes, settings);
    downstream_section(
        &mut c,
        a,
        &checks.downstream,
        &checks.downstream_notes,
        records,
    );
    figures(&mut c, a, &checks.figures, &checks.figure_notes);
    files(&mut c, settings);
    c
}

fn files(c: &mut Content, settings: &ReportSettings) {
    c.h(2, "Files");
    let mut items = vec![
        "`report.md` (this file) and `report.html` (the same, self-contained, for a browser; click a \
         table header to sort)"
            .to_owned(),
        "`summary.json`: every number above, for scripts (non-finite values are `null`)".to_owned(),
        "`tables/*.csv`: every table, numbers at full precision".to_owned(),
        "`charts/*.svg`: every chart".to_owned(),
    ];
    if settings.ioh {
        items.push(
            "`ioh/<optimizer>/`: the runs in the IOHprofiler format; zip the `ioh` folder and upload it \
             to IOHanalyzer to explore them there"
                .to_owned(),
        );
    }
    c.blocks.push(Block::List(items));
}

fn experiment(c: &mut Content, a: &Analysis<'_>, records: &[RunRecord], settings: &ReportSettings) {
    c.h(2, "Experiment");
    c.p(
        "Runs per problem and optimiser. Every run has its own seed, derived from the experiment's master \
         seed, problem, optimiser and repetition (all in `results.jsonl`); the seed of the best run is \
         given so it can be replayed. Failed runs (the problem or optimiser panicked) are counted here and \
         excluded from every statistic below. A run that found no finite value counts as +inf (the worst \
         value) in the tests and as unsuccessful for every target. \"Ended by optimizer\" counts the runs \
         that stopped before the budget because the optimiser ended them (its own iteration limit or a \
         convergence test): they had fewer evaluations than the others.",
    );
    let mut t = Table::new(
        "runs",
        &[
            "problem",
            "optimizer",
            "finished runs",
            "failed",
            "no finite value",
            "evaluations (max)",
            "ended by optimizer",
            "iterations (max)",
            "best run: rep",
            "best run: seed",
        ],
    );
    for p in &a.problems {
        for g in &p.groups {
            let best = g.best_run;
            t.push(vec![
                p.label.as_str().into(),
                g.optimizer.as_str().into(),
                g.runs.len().into(),
                g.failed.into(),
                g.no_value().into(),
                g.runs
                    .iter()
                    .map(|r| r.evaluations)
                    .max()
                    .unwrap_or(0)
                    .into(),
                g.runs
                    .iter()
                    .filter(|r| r.stop == Stop::Optimizer)
                    .count()
                    .into(),
                g.runs
                    .iter()
                    .map(|r| r.iterations)
                    .max()
                    .unwrap_or(0)
                    .into(),
                best.map_or(Cell::Text(String::new()), |r| Cell::Int(u64::from(r.rep))),
                best.map_or(Cell::Text(String::new()), |r| Cell::Int(r.seed)),
            ]);
        }
    }
    c.table(t);
    let budgets: Vec<String> = a
        .problems
        .iter()
        .map(|p| {
            let b: Vec<String> = p.budgets.iter().map(u64::to_string).collect();
            format!("{}: {}", code(&p.label), b.join(", "))
        })
        .collect();
    c.p(format!(
        "Fixed budgets (evaluations) of the fixed-budget table: {}. Target precisions Δf of the \
         fixed-target table: {}.",
        budgets.join("; "),
        settings
            .target_precisions
            .iter()
            .map(|v| short(*v))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let mut failed: Vec<&RunRecord> = records
        .iter()
        .filter(|r| r.status == Status::Failed)
        .collect();
    failed
        .sort_by(|x, y| (&x.problem, &x.optimizer, x.rep).cmp(&(&y.problem, &y.optimizer, y.rep)));
    let failures: Vec<String> = failed
        .iter()
        .take(10)
        .map(|r| {
            format!(
                "{} on {}, rep {}: {}",
                code(&r.optimizer),
                code(&r.problem),
                r.rep,
                r.message.as_deref().unwrap_or("(no message)")
            )
        })
        .collect();
    if !failures.is_empty() {
        c.p("Failed runs (first 10):");
        c.blocks.push(Block::List(failures));
    }
}

fn summary_cells(s: Option<crate::stats::Summary>) -> Vec<Cell> {
    match s {
        Some(s) => vec![
            s.best.into(),
            s.median.into(),
            s.mean.into(),
            s.sd.into(),
            s.worst.into(),
        ],
        None => vec![Cell::Num(f64::NAN); 5],
    }
}

fn final_values(c: &mut Content, a: &Analysis<'_>) {
    c.h(2, "Final values");
    c.p(
        "The best value each run found with its whole budget, summarised over the finished runs of each \
         optimiser (sd: sample standard deviation; empty when undefined). Lower is better.",
    );
    let mut t = Table::new(
        "final",
        &[
            "problem",
            "optimizer",
            "runs",
            "best",
            "median",
            "mean",
            "sd",
            "worst",
        ],
    );
    for p in &a.problems {
        for g in &p.groups {
            let mut row: Vec<Cell> = vec![
                p.label.as_str().into(),
                g.optimizer.as_str().into(),
                g.runs.len().into(),
            ];
            row.extend(summary_cells(g.summary));
            t.push(row);
        }
    }
    c.table(t);
    for p in &a.problems {
        let data: Vec<charts::BoxData> = p
            .groups
            .iter()
            .filter(|g| !g.runs.is_empty())
            .map(|g| charts::BoxData {
                label: g.optimizer.clone(),
                values: g.finals.iter().copied().filter(|v| v.is_finite()).collect(),
            })
            .collect();
        let hidden: usize = p
            .groups
            .iter()
            .map(|g| g.finals.iter().filter(|v| !v.is_finite()).count())
            .sum();
        let chart_title = if hidden > 0 {
            format!(
                "Final values on {} ({hidden} runs without a finite value not shown)",
                p.label
            )
        } else {
            format!("Final values on {}", p.label)
        };
        let svg = charts::box_plot(&chart_title, "final value", &data);
        c.chart(
            &format!("final_{}", p.label),
            format!("Final values on {} (box plots)", p.label),
            svg,
        );
    }
}

/// The y value of convergence charts and its label: `f - f*` (floored at 1e-16) when the
/// optimum is known, else `f`.
fn gap(p: &ProblemAnalysis<'_>) -> (impl Fn(f64) -> f64, &'static str) {
    let known = p.reference.filter(|r| r.known).map(|r| r.value);
    let f = move |v: f64| known.map_or(v, |opt| (v - opt).max(1e-16));
    (
        f,
        if known.is_some() {
            "best-so-far f - f*"
        } else {
            "best-so-far f"
        },
    )
}

fn convergence(c: &mut Content, a: &Analysis<'_>) {
    c.h(2, "Convergence");
    c.p(
        "The median best-so-far value over the runs of each optimiser (line) and its interquartile range \
         (band), against objective evaluations (log scale: the fair clock) and against iterations \
         (generations, the paper's view: one iteration of different optimisers costs different numbers of \
         evaluations). When the optimum f* is known the charts show the gap f - f* (floored at 1e-16).",
    );
    for p in &a.problems {
        let (floor, y_label) = gap(p);
        for by_iter in [false, true] {
            let max = if by_iter { p.max_iters } else { p.max_evals };
            let grid = if by_iter {
                analysis::linear_grid(max, 100)
            } else {
                analysis::log_grid(max, 80)
            };
            let bands: Vec<charts::Band> = p
                .groups
                .iter()
                .filter(|g| !g.runs.is_empty())
                .map(|g| charts::Band {
                    label: g.optimizer.clone(),
                    points: analysis::convergence(&g.runs, &grid, by_iter)
                        .into_iter()
                        .map(|(x, q1, m, q3)| (x as f64, floor(q1), floor(m), floor(q3)))
                        .collect(),
                })
                .collect();
            let ys = bands
                .iter()
                .flat_map(|b| b.points.iter().flat_map(|p| [p.1, p.2]));
            let (x_label, stem, what) = if by_iter {
                (
                    "iterations",
                    format!("convergence_iter_{}", p.label),
                    "iterations",
                )
            } else {
                (
                    "evaluations",
                    format!("convergence_{}", p.label),
                    "evaluations",
                )
            };
            let title = format!("Convergence on {} against {what}", p.label);
            let svg = match Axis::fit(ys, None, y_label) {
                Some(y) => {
                    let x = if by_iter {
                        Axis::new(0.0, (max as f64).max(1.0), Scale::Linear, x_label)
                    } else {
                        Axis::new(1.0, (max as f64).max(10.0), Scale::Log, x_label)
                    };
                    charts::convergence(&title, &x, &y, &bands)
                }
                None => Err("no finite best-so-far value".to_owned()),
            };
            c.chart(&stem, title, svg);
        }
    }
}

fn fixed_budget(c: &mut Content, a: &Analysis<'_>) {
    c.h(2, "Fixed budget");
    c.p(
        "The best-so-far value after fixed numbers of evaluations (fractions of the largest number of \
         evaluations a run of the problem spent): who is ahead early and who late. A run with no finite \
         value yet counts as +inf.",
    );
    let mut t = Table::new(
        "fixed_budget",
        &[
            "problem",
            "optimizer",
            "budget",
            "best",
            "median",
            "mean",
            "sd",
            "worst",
        ],
    );
    for p in &a.problems {
        for g in p.groups.iter().filter(|g| !g.runs.is_empty()) {
            for (b, s) in p.budgets.iter().zip(&g.at_budget) {
                let mut row: Vec<Cell> = vec![
                    p.label.as_str().into(),
                    g.optimizer.as_str().into(),
                    (*b).into(),
                ];
                row.extend(summary_cells(*s));
                t.push(row);
            }
        }
    }
    c.table(t);
}

fn fixed_target(c: &mut Content, a: &Analysis<'_>, settings: &ReportSettings) {
    c.h(2, "Fixed target");
    c.p(format!(
        "For each target f_ref + Δf (Δf in {}): how many runs reached it, and the expected running time \
         ERT (COCO's definition: the evaluations of all runs until they reached the target or ended, \
         divided by the number of runs that reached it; inf when none did). f_ref is the known optimum, \
         or, for problems without one (marked \"best found\"), the best value any run found.",
        settings.target_precisions.iter().map(|v| short(*v)).collect::<Vec<_>>().join(", ")
    ));
    let mut t = Table::new(
        "fixed_target",
        &[
            "problem",
            "optimizer",
            "f_ref",
            "Δf",
            "target",
            "successes",
            "runs",
            "success rate",
            "ERT",
        ],
    );
    for p in &a.problems {
        let Some(r) = p.reference else { continue };
        let kind = if r.known {
            short(r.value)
        } else {
            format!("{} (best found)", short(r.value))
        };
        for g in p.groups.iter().filter(|g| !g.runs.is_empty()) {
            for tr in &g.targets {
                t.push(vec![
                    p.label.as_str().into(),
                    g.optimizer.as_str().into(),
                    kind.clone().into(),
                    tr.precision.into(),
                    tr.target.into(),
                    tr.ert.successes.into(),
                    tr.ert.runs.into(),
                    tr.ert.success_rate().into(),
                    tr.ert.ert.into(),
                ]);
            }
        }
    }
    c.table(t);
    c.p(
        "Runtime ECDF: the fraction of (run, target) pairs solved within a number of evaluations, over all \
         targets above (COCO's empirical runtime distribution; higher and further left is better).",
    );
    for p in &a.problems {
        if p.reference.is_none() {
            continue;
        }
        let grid = analysis::log_grid(p.max_evals, 120);
        let curves: Vec<charts::Curve> = p
            .groups
            .iter()
            .filter(|g| !g.runs.is_empty())
            .map(|g| charts::Curve {
                label: g.optimizer.clone(),
                points: analysis::runtime_ecdf(g, &grid)
                    .into_iter()
                    .map(|(e, f)| (e as f64, f))
                    .collect(),
            })
            .collect();
        let title = format!("Runtime ECDF on {}", p.label);
        let svg = charts::ecdf(&title, p.max_evals as f64, &curves);
        c.chart(&format!("ecdf_{}", p.label), title, svg);
    }
}

fn pairwise(c: &mut Content, a: &Analysis<'_>) {
    c.h(2, "Pairwise comparisons");
    c.p(
        "Every pair of optimisers on each problem: U is the Mann-Whitney statistic of the first against \
         the second (pairs where the first ends higher, ties half; small U favours the first); p is \
         two-sided, exact for samples under 50 without ties, else from the normal approximation with tie \
         and continuity correction; p (Holm) is corrected over the pairs of the problem. A12 is the \
         probability that a run of the first ends lower than a run of the second.",
    );
    let mut t = Table::new(
        "pairwise",
        &[
            "problem", "first", "second", "U", "p", "method", "p (Holm)", "A12", "effect",
        ],
    );
    for p in &a.problems {
        for pair in &p.pairs {
            t.push(vec![
                p.label.as_str().into(),
                p.groups[pair.a].optimizer.as_str().into(),
                p.groups[pair.b].optimizer.as_str().into(),
                pair.test.u.into(),
                pair.test.p.into(),
                match pair.test.method {
                    crate::stats::RankSumMethod::Exact => "exact",
                    crate::stats::RankSumMethod::Normal => "normal",
                }
                .into(),
                pair.p_holm.into(),
                pair.a_better.into(),
                Magnitude::of(pair.a_better).as_str().into(),
            ]);
        }
    }
    c.table(t);
}

fn across(c: &mut Content, a: &Analysis<'_>, settings: &ReportSettings) {
    c.h(2, "Across problems");
    let Some(r) = &a.ranking else {
        c.p(
            "The Friedman test needs at least two problems on which every optimiser has finished runs, and \
             at least two optimisers; this experiment has fewer.",
        );
        return;
    };
    let f = &r.test;
    c.p(format!(
        "Friedman test on the median final value of each optimiser on the {} problems where all {} \
         optimisers have finished runs ({}): chi2_F = {} with the tie correction (p = {}); Iman-Davenport F_F = {} (p = {}). \
         Average ranks (1 = best) below; the CD diagram joins optimisers whose average ranks differ by \
         less than the Nemenyi critical difference CD = {} at alpha = {} (Demšar 2006), i.e. that the \
         data cannot tell apart.",
        f.n,
        f.k,
        r.problems.iter().map(|p| code(p)).collect::<Vec<_>>().join(", "),
        short(f.chi2),
        short(f.p_chi2),
        short(f.iman_davenport),
        if f.p_iman_davenport.is_nan() { "undefined: every problem ranks them alike".to_owned() } else { short(f.p_iman_davenport) },
        r.cd.map_or_else(|| "n/a".to_owned(), short),
        settings.alpha
    ));
    let mut t = Table::new("ranks", &["optimizer", "average rank"]);
    for (o, rank) in r.optimizers.iter().zip(&f.mean_ranks) {
        t.push(vec![o.as_str().into(), (*rank).into()]);
    }
    c.table(t);
    let svg = charts::cd_diagram(
        "Critical difference (Nemenyi)",
        &r.optimizers,
        &f.mean_ranks,
        r.cd,
    );
    c.chart(
        "cd",
        "Critical-difference diagram of the average ranks".into(),
        svg,
    );
}

fn sweep_section(
    c: &mut Content,
    a: &Analysis<'_>,
    sweeps: &[SweepResult],
    notes: &[String],
    settings: &ReportSettings,
) {
    let blocks = super::sweeps::section(a, sweeps, notes, settings, &mut c.slugs, &mut c.warnings);
    c.blocks.extend(blocks);
}

fn downstream_section(
    c: &mut Content,
    a: &Analysis<'_>,
    results: &[DownstreamResult],
    notes: &[String],
    records: &[RunRecord],
) {
    let per_run: Vec<&RunRecord> = records.iter().filter(|r| r.downstream.is_some()).collect();
    if results.is_empty() && per_run.is_empty() && notes.is_empty() {
        return;
    }
    c.h(2, "Downstream checks");
    if !notes.is_empty() {
        c.blocks.push(Block::List(notes.to_vec()));
    }
    if !results.is_empty() {
        c.p(
            "The problem's own check of the best point of each optimiser (path planning: can a controller \
             track the path on the true plant?), with its measured quantities and the criteria that \
             failed.",
        );
        let mut t = Table::new(
            "downstream",
            &[
                "problem",
                "optimizer",
                "check",
                "verdict",
                "metrics",
                "failures",
            ],
        );
        for r in results {
            let p = &a.problems[r.problem];
            let g = &p.groups[r.group];
            let (verdict, metrics, failures) = match &r.outcome {
                Ok(v) => (
                    if v.passed { "pass" } else { "FAIL" }.to_owned(),
                    v.metrics
                        .iter()
                        .map(|m| format!("{} = {}", m.name, short(m.value)))
                        .collect::<Vec<_>>()
                        .join("; "),
                    v.failures.join("; "),
                ),
                Err(e) => ("error".to_owned(), String::new(), e.clone()),
            };
            t.push(vec![
                p.label.as_str().into(),
                g.optimizer.as_str().into(),
                r.check.as_str().into(),
                verdict.into(),
                metrics.into(),
                failures.into(),
            ]);
        }
        c.table(t);
        for r in results {
            let Ok(v) = &r.outcome else { continue };
            let p = &a.problems[r.problem];
            let g = &p.groups[r.group];
            let suffix = format!("{} on {}", g.optimizer, p.label);
            for (chart, title, svg) in charts::series_figures(&v.series, &suffix) {
                c.chart(
                    &format!("downstream_{}_{}_{chart}", p.label, g.optimizer),
                    title,
                    svg,
                );
            }
        }
    }
    if !per_run.is_empty() {
        c.p("Downstream checks recorded with every run (`downstream` in `results.jsonl`): pass rates.");
        let mut t = Table::new(
            "downstream_runs",
            &[
                "problem",
                "optimizer",
                "check",
                "checked runs",
                "passed",
                "errors",
                "pass rate",
            ],
        );
        let keys: std::collections::BTreeSet<(&str, &str, &str)> = per_run
            .iter()
            .filter_map(|r| {
                let d = r.downstream.as_ref()?;
                Some((r.problem.as_str(), r.optimizer.as_str(), d.check.as_str()))
            })
            .collect();
        for (problem, optimizer, check) in keys {
            let of: Vec<_> = per_run
                .iter()
                .filter(|r| r.problem == problem && r.optimizer == optimizer)
                .filter_map(|r| r.downstream.as_ref())
                .filter(|d| d.check == check)
                .collect();
            let passed = of.iter().filter(|d| d.passed).count();
            let errors = of.iter().filter(|d| d.error.is_some()).count();
            t.push(vec![
                problem.into(),
                optimizer.into(),
                check.into(),
                of.len().into(),
                passed.into(),
                errors.into(),
                (passed as f64 / of.len() as f64).into(),
            ]);
        }
        c.table(t);
    }
}

fn figures(c: &mut Content, a: &Analysis<'_>, stored: &[FigureResult], notes: &[String]) {
    let mut any = false;
    for (i, p) in a.problems.iter().enumerate() {
        let figs: Vec<(String, optbench_core::Figure)> = stored
            .iter()
            .filter(|f| f.problem == i)
            .map(|f| (f.optimizer.clone(), f.figure.clone()))
            .collect();
        // Figures of different best points: a line they share does not depend on the point.
        let points: std::collections::BTreeSet<Vec<u64>> = figs
            .iter()
            .filter_map(|(o, _)| p.groups.iter().find(|g| &g.optimizer == o))
            .filter_map(|g| g.best_run)
            .map(|r| r.best_x.iter().map(|v| v.to_bits()).collect())
            .collect();
        let Some(o) = charts::overlay(&figs, points.len() == figs.len()) else {
            continue;
        };
        if !any {
            c.h(2, "Problem figures");
            c.p("The best point of each optimiser, drawn by the problem (for paths: obstacles, start, goal and the shortest collision-free path in grey, each optimiser's best path in colour).");
            any = true;
        }
        let title = format!("{} ({})", o.title, p.label);
        let svg = charts::figure(&o);
        c.chart(&format!("figure_{}", p.label), title, svg);
    }
    if !notes.is_empty() {
        if !any {
            c.h(2, "Problem figures");
        }
        c.blocks.push(Block::List(notes.to_vec()));
    }
}
