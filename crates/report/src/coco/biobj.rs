//! Export of two-objective runs (bbob-biobj, -ext, -mixint) as cocoex's `bbob-biobj`
//! observer writes them (`logger_biobj.c`), for cocopp:
//! ```text
//! coco/<optimizer>_<suite>/<group>_hyp.info                          header, then one line per function and dimension
//! coco/<optimizer>_<suite>/<group>/<suite>_f<ff>_d<dd>_hyp.dat       rows at new targets
//! coco/<optimizer>_<suite>/<group>/<suite>_f<ff>_d<dd>_hyp.tdat      rows at fixed evaluation counts
//! ```
//! `<group>` is COCO's folder of the function's pair of bbob groups
//! (`1-separable_2-moderate`). The value logged is the run's trace: COCO's hypervolume
//! indicator gap (reference minus normalised hypervolume, plus the distance to the region
//! of interest before a point reaches it), which is what the runner scores.
//!
//! - `.dat`: a row `evals \t gap \t target` (`%.15e`) at every evaluation whose gap
//!   reaches a new target of 20 per decade, positive or negative
//!   (`coco_observer_targets_trigger`: a gap in (-1e-8, 1e-8) counts as 1e-8), the target
//!   being the one reached; and a last row at the final evaluation if that did not hit a
//!   new target.
//! - `.tdat`: a row `evals \t gap` at the evaluations `floor(10^(k/20))` and
//!   `d * {1, 2, 5} * 10^k`, and at the final evaluation if it is none of those.
//! - `.info`: `suite`, `algorithm`, `indicator = 'hyp'`, `folder`, `logger = 'optbench'`;
//!   the comment line; then per function and dimension `function = %2d, dim = %2d, file`
//!   and `, instance:evaluations|final gap (%.1e)` per run.
//!
//! The rows equal cocoex's for the same objective values (a test replays cocoex's files
//! from `tests/fixtures/coco/biobj_reference.json`). What a record does not keep is left
//! out: the `.dat`/`.tdat` run headers name the problem by its label and give no
//! reference value (cocopp reads it only to compare reference algorithms), and there is
//! no `archive/*.adat` (a record keeps the final front only).

use super::format::{Runs, c_exp, tdat_evaluations};
use crate::suite::{Kind, group};
use optbench_store::record::RunRecord;
use std::collections::BTreeMap;

/// Log targets per decade (cocoex's biobj observer).
const TARGETS_PER_DECADE: f64 = 20.0;

/// The precision of the targets: a gap closer to 0 counts as this.
const PRECISION: f64 = 1e-8;

/// Digits after the point of logged values (`precision_f`).
const DIGITS: usize = 15;

/// The target state of a run (`coco_observer_targets_t`).
#[derive(Debug, Clone, Copy)]
struct Targets {
    /// The exponent of the last target hit (adjusted below zero so that it keeps falling).
    exponent: i64,
    /// The last target hit.
    value: f64,
}

impl Targets {
    fn new() -> Self {
        Targets {
            exponent: i64::MAX,
            value: f64::MAX,
        }
    }

    /// Whether `gap` reaches a new target (`coco_observer_targets_trigger`).
    fn trigger(&mut self, gap: f64) -> bool {
        if gap > 0.0 {
            let exponent = (gap.max(PRECISION).log10() * TARGETS_PER_DECADE).ceil() as i64;
            if exponent < self.exponent {
                self.exponent = exponent;
                self.value = 10f64.powf(exponent as f64 / TARGETS_PER_DECADE);
                return true;
            }
        } else {
            let verified = if gap > -PRECISION { PRECISION } else { -gap };
            let exponent = (verified.log10() * TARGETS_PER_DECADE).floor() as i64;
            let floor = (PRECISION.log10() * TARGETS_PER_DECADE).ceil() as i64;
            let adjusted = 2 * floor - exponent - 1;
            if adjusted < self.exponent {
                self.exponent = adjusted;
                self.value = -(10f64.powf(exponent as f64 / TARGETS_PER_DECADE));
                return true;
            }
        }
        false
    }
}

/// `%.15e`.
fn e15(x: f64) -> String {
    c_exp(x, DIGITS, false)
}

/// The `.dat` rows of one run and its final gap.
pub(crate) fn dat_rows(run: &RunRecord) -> (String, f64) {
    let mut out = String::new();
    let mut targets = Targets::new();
    let mut gap = f64::INFINITY;
    let mut hit_last = false;
    for t in &run.trace {
        gap = t.best;
        hit_last = targets.trigger(gap);
        if hit_last {
            out.push_str(&format!(
                "{}\t{}\t{}\n",
                t.eval,
                e15(gap),
                e15(targets.value)
            ));
        }
        hit_last = hit_last && t.eval == run.evaluations;
    }
    if !hit_last {
        out.push_str(&format!(
            "{}\t{}\t{}\n",
            run.evaluations,
            e15(gap),
            e15(targets.value)
        ));
    }
    (out, gap)
}

/// The `.tdat` rows of one run in dimension `dim`.
pub(crate) fn tdat_rows(run: &RunRecord, dim: u64) -> String {
    let mut out = String::new();
    let mut trace = run.trace.iter().peekable();
    let mut gap = f64::INFINITY;
    let mut last = 0;
    for e in tdat_evaluations(run.evaluations, dim) {
        while let Some(t) = trace.next_if(|t| t.eval <= e) {
            gap = t.best;
        }
        out.push_str(&format!("{e}\t{}\n", e15(gap)));
        last = e;
    }
    for t in trace {
        gap = t.best;
    }
    if run.evaluations != last {
        out.push_str(&format!("{}\t{}\n", run.evaluations, e15(gap)));
    }
    out
}

/// The header of a run in a `.dat` (`target hit` column) or `.tdat` file.
fn run_header(run: &RunRecord, instance: u64, dat: bool) -> String {
    format!(
        "%\n% problem = {}\n% instance = {instance}\n% function evaluation | indicator value{}\n",
        run.problem,
        if dat { " | target hit" } else { "" }
    )
}

/// The files of one optimiser on one two-objective suite: `(path relative to its
/// folder, text)`.
pub(crate) fn files(
    suite: &str,
    algorithm: &str,
    info: &str,
    runs: &BTreeMap<(u64, u64), Runs<'_>>,
) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut infos: BTreeMap<String, String> = BTreeMap::new();
    for (&(function, dim), cell) in runs {
        let folder = group(suite, Kind::Biobj, function)
            .map_or_else(|| format!("f{function:02}"), |g| g.key);
        let file = format!("{suite}_f{function:02}_d{dim:02}_hyp");
        let text = infos.entry(folder.clone()).or_insert_with(|| {
            format!(
                "suite = '{suite}', algorithm = '{algorithm}', indicator = 'hyp', folder = '{folder}', \
                 logger = 'optbench'\n% {info}"
            )
        });
        text.push_str(&format!(
            "\nfunction = {function:>2}, dim = {dim:>2}, {file}.dat"
        ));
        let (mut dat, mut tdat) = (String::new(), String::new());
        for (p, run) in cell {
            dat.push_str(&run_header(run, p.instance, true));
            let (rows, gap) = dat_rows(run);
            dat.push_str(&rows);
            tdat.push_str(&run_header(run, p.instance, false));
            tdat.push_str(&tdat_rows(run, dim));
            text.push_str(&format!(
                ", {}:{}|{}",
                p.instance,
                run.evaluations,
                c_exp(gap, 1, false)
            ));
        }
        out.push((format!("{folder}/{file}.dat"), dat));
        out.push((format!("{folder}/{file}.tdat"), tdat));
    }
    for (folder, text) in infos {
        out.push((format!("{folder}_hyp.info"), text));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coco::format::{lines_starting, runs_by_problem};
    use crate::suite::CocoProblem;
    use optbench_core::front::Indicator;
    use optbench_store::record::TraceEntry;

    #[test]
    fn targets_fall_through_zero() {
        let mut t = Targets::new();
        assert!(t.trigger(367.97) && (t.value - 398.107_170_553_497_25).abs() < 1e-9);
        assert!(!t.trigger(380.0));
        assert!(t.trigger(0.14) && (t.value - 0.141_253_754_462_275_43).abs() < 1e-15);
        assert!(t.trigger(1e-9) && t.value == 1e-8);
        // Beyond the reference: -1e-8 < gap <= 0 is the first negative target, -1e-8.
        assert!(t.trigger(0.0) && t.value == -1e-8);
        assert!(!t.trigger(-5e-9));
        assert!(t.trigger(-2e-8) && t.value < -1e-8);
        assert!(!t.trigger(-1.9e-8));
    }

    /// Replays cocoex 2.8.2's bbob-biobj observer (`tests/fixtures/coco/biobj_reference.json`,
    /// written by `make_biobj_reference.py` there): the objective values of its points
    /// through optbench's indicator ([`Indicator`]) into a trace, as the runner records
    /// it, then this export; the `.dat` and `.tdat` rows and the `.info` data lines must
    /// equal cocoex's files.
    #[test]
    fn export_equals_cocoexs_files() {
        let fixture: serde_json::Value = serde_json::from_str(include_str!(
            "../../../../tests/fixtures/coco/biobj_reference.json"
        ))
        .unwrap();
        let hex = |v: &serde_json::Value| -> f64 {
            let s = v.as_str().unwrap();
            float_from_hex(s)
        };
        let reference = |f: u64, d: u64, i: u64| -> f64 {
            // The reference value as cocoex's .dat header prints it (%.15e).
            let (_, text) = fixture["files"]
                .as_object()
                .unwrap()
                .iter()
                .find(|(k, _)| k.ends_with(&format!("_f{f:02}_d{d:02}_hyp.dat")))
                .unwrap();
            let line = text
                .as_str()
                .unwrap()
                .lines()
                .find(|l| l.starts_with(&format!("% instance = {i}, reference value = ")))
                .unwrap();
            line.rsplit(' ').next().unwrap().parse().unwrap()
        };
        let mut records = Vec::new();
        for run in fixture["runs"].as_array().unwrap() {
            let int = |k: &str| run[k].as_u64().unwrap();
            let (f, d, i) = (int("function"), int("dim"), int("instance"));
            let pair = |k: &str| [hex(&run[k][0]), hex(&run[k][1])];
            let mut ind = Indicator::new(pair("ideal"), pair("nadir"), reference(f, d, i));
            let mut trace: Vec<TraceEntry> = Vec::new();
            let ys = run["objectives"].as_array().unwrap();
            for (k, y) in ys.iter().enumerate() {
                let gap = ind.add([hex(&y[0]), hex(&y[1])]);
                if trace.last().is_none_or(|t| gap < t.best) {
                    let eval = k as u64 + 1;
                    trace.push(TraceEntry {
                        eval,
                        iter: eval,
                        best: gap,
                    });
                }
            }
            let p = CocoProblem {
                suite: "bbob-biobj",
                function: f,
                dim: d,
                instance: i,
                fopt: 0.0,
                kind: Kind::Biobj,
            };
            let record = RunRecord {
                trace,
                evaluations: ys.len() as u64,
                ..serde_json::from_value(serde_json::json!({
                    "problem": format!("bbob-biobj?dim={d}&function={f}&instance={i}"),
                    "problem_params": {}, "optimizer": "A", "params": {}, "rep": 0, "seed": 0,
                    "status": "ok", "stop": "budget", "best_f": null, "best_x": [],
                    "evaluations": 0, "iterations": 0, "nonfinite": 0, "optimum": null,
                    "trace": [], "seconds": 0.0
                }))
                .unwrap()
            };
            records.push((p, record));
        }
        let runs = runs_by_problem(&records);
        let ours: BTreeMap<String, String> =
            files("bbob-biobj", "A", "", &runs).into_iter().collect();
        let theirs = fixture["files"].as_object().unwrap();
        assert_eq!(
            ours.keys().collect::<Vec<_>>(),
            theirs.keys().collect::<Vec<_>>()
        );
        let rows = |t: &str| -> Vec<String> {
            t.lines()
                .filter(|l| !l.starts_with('%'))
                .map(str::to_owned)
                .collect()
        };
        let mut compared = 0;
        for (name, text) in theirs {
            let text = text.as_str().unwrap();
            let mine = &ours[name];
            if name.ends_with(".info") {
                assert_eq!(
                    lines_starting(mine, "function"),
                    lines_starting(text, "function"),
                    "{name}"
                );
                assert!(mine.starts_with(
                    "suite = 'bbob-biobj', algorithm = 'A', indicator = 'hyp', folder = "
                ));
                continue;
            }
            assert_eq!(rows(mine), rows(text), "{name}");
            compared += rows(text).len();
        }
        assert!(compared > 150, "{compared} rows");
    }

    /// A hexadecimal float as Python's `float.hex` writes it (`0x1.8p+1`, `-0x0.0p+0`).
    fn float_from_hex(s: &str) -> f64 {
        let (neg, s) = s.strip_prefix('-').map_or((false, s), |r| (true, r));
        let s = s.strip_prefix("0x").unwrap();
        let (mantissa, exp) = s.split_once('p').unwrap();
        let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let mut m = u64::from_str_radix(int, 16).unwrap() as f64;
        let mut scale = 1.0 / 16.0;
        for c in frac.chars() {
            m += f64::from(c.to_digit(16).unwrap()) * scale;
            scale /= 16.0;
        }
        let v = m * 2f64.powi(exp.parse::<i32>().unwrap());
        if neg { -v } else { v }
    }
}
