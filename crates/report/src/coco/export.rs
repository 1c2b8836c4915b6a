//! Export of bbob runs in the COCO format, so that cocopp (`python -m cocopp coco/*`) can
//! post-process them and set them beside COCO's archive.
//!
//! Written from the stored records (the trace of improvements, the evaluations spent and
//! the problem's best value fopt), one folder per optimiser, as cocoex's `bbob` observer
//! lays out `exdata/<name>/` (BBOB.md §9):
//! ```text
//! coco/<optimizer>/bbobexp_f<f>.info                     one 3-line block per dimension
//! coco/<optimizer>/data_f<f>/bbobexp_f<f>_DIM<d>.dat     rows at improvements over targets
//! coco/<optimizer>/data_f<f>/bbobexp_f<f>_DIM<d>.tdat    rows at fixed evaluation counts
//! ```
//! Only problems of COCO's suites ([`SUITES`]) with a known optimum, in their own box,
//! are exported, and only runs that finished (a failed run has no trustworthy trace). Each
//! suite but bbob gets folders of its own, `coco/<optimizer>_<suite>/`, whose `.info`
//! files name it (`suite = 'bbob-mixint'`), as cocoex writes one folder per suite. The
//! two-objective suites are written in the biobj logger's format (the `biobj` module). The
//! runs of a function and dimension are ordered by instance, then repetition; a run is
//! one `%` header line and its rows `evals g-evals best-fopt f best` (`%+10.9e`), with
//! best = max(best-so-far, fopt) as COCO's logger clips it.
//!
//! - bbob-noisy: the trace holds the noise-free values, the column cocopp reads ("best
//!   noise-free fitness - Fopt"); the "measured" columns hold them too (a record does not
//!   keep the noisy values).
//! - bbob-constrained: the value is COCO's. COCO's bbob logger (`logger_bbob_evaluate` in
//!   `logger_bbob.c`, `weight_constraints = 1`) logs, at every objective evaluation, the
//!   best so far of `max(f, fopt) - fopt + sum_i max(g_i, 0)` over every evaluated point,
//!   feasible or not, with fopt the problem's best value, and always a row at the first
//!   evaluation. The runner keeps the improvements of `max(f, fopt) + sum_i max(g_i, 0)` (absolute,
//!   as the trace; fopt is the record's `optimum`, subtracted here) in
//!   `form.penalized_trace` (form schema 2), and the rows are written from it. The second
//!   column holds the constraint evaluations (as many as the evaluations: each point's
//!   constraints are evaluated with it, as cocoex counts `evaluations_constraints` when
//!   `problem.constraint(x)` is called before `problem(x)`); cocopp adds them to the
//!   runtime, and the logger triggers `.tdat` rows on that sum (objective plus constraint
//!   evaluations), as here. The fourth and fifth columns are not cocoex's (it writes the
//!   point's own `f` and one digit per constraint value, which a record does not keep):
//!   here the logged value and its best, as for bbob. cocopp reads neither.
//!   A record of form schema 1 (written before) has no penalised trace: its trace of the
//!   best feasible value stands in for it, as this export wrote before, and the `.info`
//!   comment line of its function and dimension says how many runs did. Its runtimes are
//!   never shorter than cocoex's (a penalised value <= Δf needs a violation <= Δf); on the
//!   same points (`experiments/side_by_side/constrained_logging.py`: random search, 1000 x
//!   d, bbob-constrained instance 1, all 54 functions in 2 and 5-D) 40 of the 4,428
//!   (problem, target) pairs of cocopp's 41 targets differed that way, in 14 of the 108
//!   problems; from the penalised trace none does.
//!
//! The rows are those cocoex writes for the same sequence of values: `.dat` at evaluation
//! 1 and at every improvement that reaches a new target of 20 per decade down to 1e-8, or
//! a new multiple of 1e5; `.tdat` at evaluations `floor(10^(k/20))` and `d * {1, 2, 5} *
//! 10^k`; both end with a row at the last evaluation if it was not logged. They are
//! byte-identical to cocoex's in the columns cocopp reads, with three differences, all due
//! to what a record keeps: no x columns (the record holds only the final best point);
//! the `.tdat` "measured fitness" column is the best-so-far unless that evaluation
//! improved it (the value of other evaluations is not stored); and a non-finite first
//! evaluation is written as COCO's infinity, 3e21 (NaN, 2e21 in COCO, is not told apart;
//! bbob-constrained's penalised trace keeps COCO's 2e21 and 3e21 as they are logged).
//! The `.info` header holds the keys cocopp reads (`suite`, `funcId`, `DIM`, `Precision`,
//! `algId`, `data_format = 'bbob-new2'`, and `logger = 'optbench'`), not cocoex's
//! `coco_version` and `settings`.

use super::format::{Runs, c_exp, tdat_evaluations_by};
use crate::analysis::{Analysis, ProblemAnalysis};
use crate::suite::{CocoProblem, Kind, SUITES, coco_problem};
use crate::text::Slugs;
use optbench_store::Result;
use optbench_store::io::write_derived;
use optbench_store::record::{RunRecord, Score, TraceEntry};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// COCO's logged value of an infinite evaluation (`INFINITY_FOR_LOGGING`).
const INFINITY_FOR_LOGGING: f64 = 3e21;

/// Log targets per decade (`OBSERVER_DEFAULT_NUMBER_OF_TARGET_TRIGGERS`).
const TARGETS_PER_DECADE: f64 = 20.0;

/// The smallest log target (`log_target_precision`).
const LOG_PRECISION: f64 = 1e-8;

/// The step of the linear targets (`lin_target_precision`).
const LIN_PRECISION: f64 = 1e5;

/// The header of every run in a `.dat` or `.tdat` file, with fopt in `%13.12e`.
fn run_header(fopt: f64) -> String {
    format!(
        "% f evaluations | g evaluations | best noise-free fitness - Fopt ({}) + sum g_i+ | \
         measured fitness | best measured fitness or single-digit g-values | x1 | x2...\n",
        c_exp(fopt, 12, false)
    )
}

/// COCO's `coco_double_round_up_with_precision`.
fn round_up_with_precision(number: f64, precision: f64) -> f64 {
    let rounded_up = (number / precision).ceil() * precision;
    let rounded = (number / precision + 0.5).floor() * precision;
    if (rounded - rounded_up).abs() < precision {
        rounded_up
    } else if (number - rounded).abs() < 1e-12 {
        rounded
    } else {
        rounded_up
    }
}

/// The `.dat` target state of a run (`coco_observer_targets_t` with known optima).
#[derive(Debug, Clone, Copy)]
struct Targets {
    /// Exponent of the last log target reached, in 1/20 decades.
    exponent: i64,
    /// The last linear target reached.
    linear: f64,
}

impl Targets {
    fn new() -> Self {
        Targets {
            exponent: i64::MAX,
            linear: f64::MAX,
        }
    }

    /// Whether `df` (>= 0) reaches a new log or linear target; both states are updated.
    fn trigger(&mut self, df: f64) -> bool {
        let verified = if df == 0.0 {
            LOG_PRECISION / 10.0
        } else {
            df.max(LOG_PRECISION)
        };
        let exponent = (verified.log10() * TARGETS_PER_DECADE).ceil() as i64;
        let log = exponent < self.exponent;
        if log {
            self.exponent = exponent;
        }
        let reached = round_up_with_precision(df, LIN_PRECISION);
        let lin = reached < self.linear;
        if lin {
            self.linear = reached;
        }
        log || lin
    }
}

/// The constraint evaluations of `run` after `evals` evaluations: each evaluated point's
/// constraints are evaluated with its objectives, so as many as the evaluations when the
/// run counted any (0 without constraints).
fn g_evals(run: &RunRecord, evals: u64) -> u64 {
    let g = run.form.as_ref().map_or(0, |f| f.constraint_evaluations);
    if g == 0 || run.evaluations == 0 {
        0
    } else {
        u64::try_from(u128::from(evals) * u128::from(g) / u128::from(run.evaluations))
            .unwrap_or(u64::MAX)
    }
}

/// One row: evaluations, constraint evaluations, best - fopt, the measured value, the
/// best.
fn row(out: &mut String, run: &RunRecord, evals: u64, fopt: f64, measured: f64, best: f64) {
    out.push_str(&format!(
        "{evals} {} {} {} {}\n",
        g_evals(run, evals),
        c_exp(best - fopt, 9, true),
        c_exp(measured, 9, true),
        c_exp(best, 9, true)
    ));
}

/// COCO's `coco_double_max(f, fopt)`: the value the logger keeps as best.
fn clip(f: f64, fopt: f64) -> f64 {
    if f >= fopt { f } else { fopt }
}

/// The trace COCO's bbob logger scores for `run`: a constrained run's penalised trace
/// (`form.penalized_trace`, COCO's logged value `max(f, fopt) + sum_i max(g_i, 0)`) from
/// form schema 2, else the trace; `false` with it for a constrained record of schema 1,
/// which has none: its trace of the best feasible value stands in for it.
fn logged_trace(run: &RunRecord) -> (&[TraceEntry], bool) {
    match &run.form {
        Some(f) if f.score == Score::BestFeasible => {
            if f.schema >= 2 {
                (&f.penalized_trace, true)
            } else {
                (&run.trace, false)
            }
        }
        _ => (&run.trace, true),
    }
}

/// The `.dat` rows of one run (without its header) and its final best value.
pub(crate) fn dat_rows(run: &RunRecord, fopt: f64) -> (String, f64) {
    let mut out = String::new();
    let mut targets = Targets::new();
    let mut best = INFINITY_FOR_LOGGING;
    let mut last = 0;
    let (trace, _) = logged_trace(run);
    if trace.first().is_none_or(|t| t.eval != 1) && run.evaluations >= 1 {
        row(
            &mut out,
            run,
            1,
            fopt,
            INFINITY_FOR_LOGGING,
            INFINITY_FOR_LOGGING,
        );
        last = 1;
    }
    for t in trace {
        let kept = clip(t.best, fopt);
        if t.eval == 1 {
            best = kept;
            row(&mut out, run, 1, fopt, t.best, best);
            last = 1;
        } else if kept < best {
            best = kept;
            if targets.trigger(best - fopt) {
                row(&mut out, run, t.eval, fopt, t.best, best);
                last = t.eval;
            }
        }
    }
    if run.evaluations != last {
        row(&mut out, run, run.evaluations, fopt, best, best);
    }
    (out, best)
}

/// The `.tdat` rows of one run (without its header) in dimension `dim`: at the
/// evaluations whose runtime, objective plus constraint evaluations, triggers a row.
pub(crate) fn tdat_rows(run: &RunRecord, fopt: f64, dim: u64) -> String {
    let mut out = String::new();
    let (trace, _) = logged_trace(run);
    let mut trace = trace.iter().peekable();
    let mut best = INFINITY_FOR_LOGGING;
    let mut last = 0;
    for e in tdat_evaluations_by(run.evaluations, dim, |e| e + g_evals(run, e)) {
        let mut measured = None;
        while let Some(t) = trace.next_if(|t| t.eval <= e) {
            best = best.min(clip(t.best, fopt));
            if t.eval == e {
                measured = Some(t.best);
            }
        }
        row(&mut out, run, e, fopt, measured.unwrap_or(best), best);
        last = e;
    }
    for t in trace {
        best = best.min(clip(t.best, fopt));
    }
    if run.evaluations != last {
        row(&mut out, run, run.evaluations, fopt, best, best);
    }
    out
}

/// The files of one optimiser on one suite of one objective: `(path relative to its
/// folder, text)`.
pub(crate) fn files(
    suite: &str,
    algorithm: &str,
    info: &str,
    runs: &BTreeMap<(u64, u64), Runs<'_>>,
) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut infos: BTreeMap<u64, String> = BTreeMap::new();
    for (&(function, dim), cell) in runs {
        let stem = format!("data_f{function}/bbobexp_f{function}_DIM{dim}");
        let (mut dat, mut tdat) = (String::new(), String::new());
        let text = infos.entry(function).or_default();
        if !text.is_empty() {
            text.push('\n');
        }
        let stand_ins = cell.iter().filter(|(_, r)| !logged_trace(r).1).count();
        let note = if stand_ins == 0 {
            String::new()
        } else {
            format!(
                " (optbench: {stand_ins} of {} runs from records of form schema 1, without \
                 COCO's logged value: their best feasible value stands in for it)",
                cell.len()
            )
        };
        text.push_str(&format!(
            "suite = '{suite}', funcId = {function}, DIM = {dim}, Precision = {}, algId = '{algorithm}', \
             logger = 'optbench', data_format = 'bbob-new2'\n% {info}{note}\n{stem}.dat",
            c_exp(LOG_PRECISION, 3, false)
        ));
        for (p, run) in cell {
            dat.push_str(&run_header(p.fopt));
            let (rows, best) = dat_rows(run, p.fopt);
            dat.push_str(&rows);
            tdat.push_str(&run_header(p.fopt));
            tdat.push_str(&tdat_rows(run, p.fopt, dim));
            text.push_str(&format!(
                ", {}:{}|{}",
                p.instance,
                run.evaluations,
                c_exp(best - p.fopt, 1, false)
            ));
        }
        out.push((format!("{stem}.dat"), dat));
        out.push((format!("{stem}.tdat"), tdat));
    }
    for (function, text) in infos {
        out.push((format!("bbobexp_f{function}.info"), text));
    }
    out
}

/// Writes the export under `dir/coco`; returns the files written (none without bbob runs).
pub(crate) fn export(dir: &Path, analysis: &Analysis<'_>) -> Result<Vec<PathBuf>> {
    let coco: Vec<(CocoProblem, &ProblemAnalysis<'_>)> = analysis
        .problems
        .iter()
        .filter_map(|p| coco_problem(p).map(|b| (b, p)))
        .collect();
    let mut written = Vec::new();
    let mut slugs = Slugs::default();
    for optimizer in &analysis.optimizers {
        for suite in SUITES {
            let mut runs: BTreeMap<(u64, u64), Runs<'_>> = BTreeMap::new();
            let mut params = None;
            for (b, p) in coco.iter().filter(|(b, _)| b.suite == suite) {
                for g in p.groups.iter().filter(|g| &g.optimizer == optimizer) {
                    for r in &g.runs {
                        params.get_or_insert(&r.params);
                        runs.entry((b.function, b.dim)).or_default().push((*b, r));
                    }
                }
            }
            if runs.is_empty() {
                continue;
            }
            for cell in runs.values_mut() {
                cell.sort_by_key(|(b, r)| (b.instance, r.rep));
            }
            let folder = if suite == "bbob" {
                slugs.make(optimizer)
            } else {
                slugs.make(&format!("{optimizer}_{suite}"))
            };
            let info = params.map_or_else(String::new, |p| format!("{optimizer} {p}"));
            let base = dir.join(optbench_store::layout::COCO_DIR).join(&folder);
            // Written in parallel, listed in order.
            let kind = runs.values().flatten().next().map(|(b, _)| b.kind);
            let written_files = if kind == Some(Kind::Biobj) {
                super::biobj::files(suite, &folder, &info, &runs)
            } else {
                files(suite, &folder, &info, &runs)
            };
            let paths: Vec<PathBuf> = written_files
                .into_par_iter()
                .map(|(file, text)| {
                    let path = base.join(file);
                    write_derived(&path, |w| w.write_all(text.as_bytes())).map(|()| path)
                })
                .collect::<Result<_>>()?;
            written.extend(paths);
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coco::format::{lines_starting, runs_by_problem};

    #[test]
    fn linear_targets_round_up_to_steps() {
        assert_eq!(round_up_with_precision(214_787.98, 1e5), 3e5);
        assert_eq!(round_up_with_precision(1e5, 1e5), 1e5);
        assert_eq!(round_up_with_precision(0.0, 1e5), 0.0);
        let mut t = Targets::new();
        assert!(t.trigger(9.4e6));
        assert!(!t.trigger(9.4e6 - 1.0)); // same 1/20 decade and same 1e5 step
        assert!(t.trigger(9.3e6)); // a new 1e5 step
        assert!(t.trigger(0.0));
        assert!(!t.trigger(0.0));
    }

    /// A run whose first evaluations were not finite: COCO logs evaluation 1 as its
    /// infinity (3e21), then the first finite value (a new target), then the last row.
    #[test]
    fn a_non_finite_start_is_cocos_infinity() {
        let run = RunRecord {
            trace: vec![optbench_store::record::TraceEntry {
                eval: 3,
                iter: 1,
                best: 5.0,
            }],
            evaluations: 10,
            ..serde_json::from_value(serde_json::json!({
                "problem": "bbob", "problem_params": {}, "optimizer": "o", "params": {},
                "rep": 0, "seed": 0, "status": "ok", "stop": "budget", "best_f": 5.0,
                "best_x": [], "evaluations": 0, "iterations": 0, "nonfinite": 2,
                "optimum": 1.0, "trace": [], "seconds": 0.0
            }))
            .unwrap()
        };
        let (dat, best) = dat_rows(&run, 1.0);
        assert_eq!(
            dat,
            "1 0 +3.000000000e+21 +3.000000000e+21 +3.000000000e+21\n\
             3 0 +4.000000000e+00 +5.000000000e+00 +5.000000000e+00\n\
             10 0 +4.000000000e+00 +5.000000000e+00 +5.000000000e+00\n"
        );
        assert_eq!(best, 5.0);
        let tdat = tdat_rows(&run, 1.0, 2);
        let evals: Vec<&str> = tdat.lines().map(|l| &l[..l.find(' ').unwrap()]).collect();
        assert_eq!(evals, ["1", "2", "3", "4", "5", "6", "7", "8", "10"]);
        assert!(tdat.starts_with("1 0 +3.000000000e+21"));
    }

    /// A constrained run of 4 evaluations (fopt 1): infeasible points at 1 and 2 whose
    /// logged values are 7 and 2.5, a feasible one of value 4 at 3. From form schema 2 the
    /// rows are COCO's logged value (the penalised trace); a record of schema 1 has none,
    /// and its best feasible value stands in, the `.info` comment saying so.
    #[test]
    fn a_constrained_run_is_written_from_its_penalized_trace_or_falls_back() {
        let entry = |eval, best| optbench_store::record::TraceEntry {
            eval,
            iter: eval,
            best,
        };
        let record = |schema: u32| RunRecord {
            trace: vec![entry(3, 4.0)],
            evaluations: 4,
            form: Some(optbench_store::record::FormRecord {
                schema,
                score: Score::BestFeasible,
                constraint_evaluations: 4,
                first_feasible: Some(3),
                least_violation: Some(0.0),
                penalized_trace: if schema >= 2 {
                    vec![entry(1, 7.0), entry(2, 2.5)]
                } else {
                    Vec::new()
                },
                ..Default::default()
            }),
            ..serde_json::from_value(serde_json::json!({
                "problem": "bbob-constrained", "problem_params": {}, "optimizer": "o",
                "params": {}, "rep": 0, "seed": 0, "status": "ok", "stop": "budget",
                "best_f": 4.0, "best_x": [], "evaluations": 0, "iterations": 4,
                "nonfinite": 0, "optimum": 1.0, "trace": [], "seconds": 0.0
            }))
            .unwrap()
        };
        let (new, old) = (record(2), record(1));
        let (dat, best) = dat_rows(&new, 1.0);
        assert_eq!(
            dat,
            "1 1 +6.000000000e+00 +7.000000000e+00 +7.000000000e+00\n\
             2 2 +1.500000000e+00 +2.500000000e+00 +2.500000000e+00\n\
             4 4 +1.500000000e+00 +2.500000000e+00 +2.500000000e+00\n"
        );
        assert_eq!(best, 2.5);
        let (dat, best) = dat_rows(&old, 1.0);
        assert!(dat.starts_with("1 1 +3.000000000e+21"), "{dat}");
        assert!(dat.contains("\n3 3 +3.000000000e+00 "), "{dat}");
        assert_eq!(best, 4.0);
        let p = CocoProblem {
            suite: "bbob-constrained",
            function: 1,
            dim: 2,
            instance: 1,
            fopt: 1.0,
            kind: Kind::Constrained,
        };
        let info = |r: &RunRecord| {
            let records = vec![(p, r.clone())];
            let runs = runs_by_problem(&records);
            files("bbob-constrained", "A", "A {}", &runs)
                .into_iter()
                .find(|(name, _)| name.ends_with(".info"))
                .unwrap()
                .1
        };
        assert!(!info(&new).contains("form schema 1"), "{}", info(&new));
        assert!(
            info(&old).contains("% A {} (optbench: 1 of 1 runs from records of form schema 1"),
            "{}",
            info(&old)
        );
        assert!(info(&old).ends_with(", 1:4|3.0e+00"), "{}", info(&old));
        assert!(info(&new).ends_with(", 1:4|1.5e+00"), "{}", info(&new));
    }

    /// Rebuilds the runs of `tests/fixtures/coco/reference.json` (written by cocoex's
    /// observer, see `make_reference.py` there) from their traces and compares the export
    /// with cocoex's files: `.dat` rows in every column but x, `.tdat` rows in every column
    /// but x and the measured value, and the `.info` data lines exactly.
    #[test]
    fn export_equals_cocoexs_files() {
        let fixture: serde_json::Value = serde_json::from_str(include_str!(
            "../../../../tests/fixtures/coco/reference.json"
        ))
        .unwrap();
        let bits = |v: &serde_json::Value| {
            f64::from_bits(u64::from_str_radix(v.as_str().unwrap(), 16).unwrap())
        };
        let mut records = Vec::new();
        for run in fixture["runs"].as_array().unwrap() {
            let int = |k: &str| run[k].as_u64().unwrap();
            let trace = run["trace"]
                .as_array()
                .unwrap()
                .iter()
                .map(|t| optbench_store::record::TraceEntry {
                    eval: t[0].as_u64().unwrap(),
                    iter: t[0].as_u64().unwrap(),
                    best: bits(&t[1]),
                })
                .collect();
            let p = CocoProblem {
                suite: "bbob",
                function: int("function"),
                dim: int("dim"),
                instance: int("instance"),
                fopt: bits(&run["fopt"]),
                kind: Kind::Single,
            };
            let record = RunRecord {
                fingerprint: String::new(),
                problem: format!(
                    "bbob?dim={}&function={}&instance={}",
                    p.dim, p.function, p.instance
                ),
                problem_params: serde_json::json!({}),
                optimizer: "A".into(),
                params: serde_json::json!({}),
                view: None,
                budget: None,
                rep: 0,
                seed: 0,
                status: optbench_store::record::Status::Ok,
                stop: optbench_store::record::Stop::Budget,
                message: None,
                limit: None,
                best_f: None,
                best_x: vec![],
                evaluations: int("evaluations"),
                iterations: int("evaluations"),
                nonfinite: 0,
                failed_evaluations: 0,
                plugin: None,
                optimum: Some(p.fopt),
                trace,
                quality: BTreeMap::new(),
                downstream: None,
                form: None,
                seconds: 0.0,
            };
            records.push((p, record));
        }
        let runs = runs_by_problem(&records);
        let ours: BTreeMap<String, String> = files("bbob", "A", "", &runs).into_iter().collect();
        let theirs = fixture["files"].as_object().unwrap();
        assert_eq!(ours.len(), theirs.len());
        let fields = |line: &str, keep: &[usize]| -> String {
            if line.starts_with('%') {
                return line.to_owned();
            }
            let f: Vec<&str> = line.split(' ').collect();
            keep.iter().map(|&i| f[i]).collect::<Vec<_>>().join(" ")
        };
        let (mut rows, mut info_lines) = (0, 0);
        for (name, text) in theirs {
            let text = text.as_str().unwrap();
            let mine = &ours[name];
            if name.ends_with(".info") {
                let want = lines_starting(text, "data_f");
                assert_eq!(lines_starting(mine, "data_f"), want, "{name}");
                info_lines += want.len();
                assert!(mine.starts_with("suite = 'bbob', funcId = "), "{name}");
                assert!(
                    !mine.ends_with('\n'),
                    "{name}: no trailing newline, as cocoex"
                );
                continue;
            }
            let keep: &[usize] = if name.ends_with(".tdat") {
                &[0, 1, 2, 4]
            } else {
                &[0, 1, 2, 3, 4]
            };
            let want: Vec<String> = text.lines().map(|l| fields(l, keep)).collect();
            let got: Vec<String> = mine.lines().map(|l| fields(l, keep)).collect();
            assert_eq!(got, want, "{name}");
            rows += want.len();
        }
        assert!(
            rows > 200 && info_lines == 4,
            "{rows} rows, {info_lines} info lines"
        );
    }
}
