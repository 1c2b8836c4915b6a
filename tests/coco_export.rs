//! A small bbob experiment from a `[[suites]]` table, its COCO export, and cocopp reading
//! it: the number of runs and instances of every data set, and cocopp's aRT at a few
//! targets equal to optbench's ERT; and the same for small experiments on each of COCO's
//! eight other suites (bbob-boxed, bbob-largescale, bbob-mixint, bbob-noisy,
//! bbob-constrained, bbob-biobj, bbob-biobj-ext, bbob-biobj-mixint), each exported to its
//! own folders and read by cocopp as that suite's test bed (bbob-constrained: cocopp's
//! runtime adds the constraint evaluations; the biobj suites: the biobj logger's format,
//! the hypervolume gap).
//!
//! cocopp runs from a Python venv: `$OPTBENCH_COCOPP_PYTHON`, else
//! `.venv/cocopp/bin/python` under the workspace root, made with
//! `python3 -m venv .venv/cocopp && .venv/cocopp/bin/pip install cocopp six`. Without
//! it the cocopp part is skipped with a printed reason (the export is still checked).

use optbench::experiment::Experiment;
use optbench::record::{RunRecord, Status};
use optbench::report::ReportSettings;
use optbench::{Registry, stats};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const EXPERIMENT: &str = r#"
name = "bbob-small"
seed = 7
repetitions = 1

[budget]
evaluations_per_dim = 150

[[suites]]
id = "bbob"
functions = [1, 2, 8]
dimensions = "2-3"
instances = "1-3"

[[optimizers]]
id = "random"

[[optimizers]]
id = "ga"
"#;

/// The targets Δf compared (the first ones most runs reach, the last few reach).
const DELTAS: [f64; 5] = [100.0, 10.0, 1.0, 0.1, 0.01];

fn python() -> PathBuf {
    std::env::var_os("OPTBENCH_COCOPP_PYTHON").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/cocopp/bin/python"),
        PathBuf::from,
    )
}

/// What cocopp reports of each data set, printed as JSON lines.
const COCOPP: &str = r#"
import json, os, sys, warnings
import cocopp
cocopp.genericsettings.verbose = False
deltas = json.loads(sys.argv[2])
# The export folders, as the shell glob `coco/*` gives them (no dot files: the stamp).
for alg in sorted(a for a in os.listdir(sys.argv[1]) if not a.startswith(".")):
  with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    dsl = cocopp.pproc.DataSetList(os.path.join(sys.argv[1], alg))
  for w in caught:
    print("warning:", str(w.message).replace("\n", " "))
  for ds in dsl:
    ert = [None if x == float("inf") else float(x) for x in ds.detERT(deltas)]
    print(json.dumps({"folder": alg, "algId": ds.algId, "suite": ds.suite_name, "f": int(ds.funcId), "d": int(ds.dim),
                      "runs": int(ds.nbRuns()), "instances": [int(i) for i in ds.instancenumbers],
                      "maxevals": [int(e) for e in ds.maxevals], "ert": ert}))
"#;

/// The final target Δf of every export (its `.info` files' `Precision`).
const PRECISION: f64 = 1e-8;

/// The evaluations `run` took to come within `delta` of its target: the known optimum
/// (one objective) or 0 (the hypervolume gap of two).
fn hitting_time(run: &RunRecord, delta: f64) -> Option<u64> {
    let fopt = run.optimum.unwrap_or(0.0);
    // A constrained run is scored by COCO's logged value (its penalised trace).
    let trace = match &run.form {
        Some(f) if !f.penalized_trace.is_empty() => &f.penalized_trace,
        _ => &run.trace,
    };
    stats::hitting_time(trace.iter().map(|t| (t.eval, t.best - fopt)), delta)
}

/// optbench's ERT over the runs of one optimiser, function and dimension.
fn ert(runs: &[&RunRecord], delta: f64) -> Option<f64> {
    let outcomes: Vec<(Option<u64>, u64)> = runs
        .iter()
        .map(|r| (hitting_time(r, delta), r.evaluations))
        .collect();
    let e = stats::ert(&outcomes).ert;
    e.is_finite().then_some(e)
}

#[test]
fn cocopp_reads_the_export_and_agrees_on_ert() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let exp = Experiment::parse(EXPERIMENT, Path::new("bbob-small.toml"), &registry)
        .unwrap()
        .with_out(dir.path().join("out"));
    // 3 functions x 2 dimensions x 3 instances, 2 optimisers, one run per instance.
    assert_eq!(exp.problems().len(), 18);
    assert_eq!(exp.run_count(), 36);
    assert_eq!(exp.problems()[0].label, "bbob?dim=2&function=1&instance=1");
    assert_eq!(exp.budget_for(&exp.problems()[17]).evaluations, 450);
    let (records, out) = run_and_render(&registry, &exp);
    let coco = exp.out().join("coco");
    for folder in ["random", "ga"] {
        for f in [1, 2, 8] {
            assert!(coco.join(format!("{folder}/bbobexp_f{f}.info")).is_file());
            for d in [2, 3] {
                let stem = format!("{folder}/data_f{f}/bbobexp_f{f}_DIM{d}");
                assert!(coco.join(format!("{stem}.dat")).is_file(), "{stem}");
                assert!(coco.join(format!("{stem}.tdat")).is_file(), "{stem}");
            }
        }
    }
    let report = std::fs::read_to_string(exp.out().join("report.md")).unwrap();
    assert!(report.contains("## bbob: runtime ECDFs per dimension and function group"));
    for d in [2, 3] {
        let chart = format!("charts/coco_ecdf_bbob_d{d:02}.svg");
        assert!(out.files.iter().any(|f| f.ends_with(&chart)), "{chart}");
    }
    assert!(
        out.files
            .iter()
            .any(|f| f.ends_with("tables/coco_ecdf.csv"))
    );
    cocopp_agrees(dir.path(), &records, "bbob", &[2, 3], 1);
}

/// [`EXPERIMENT`] on bbob-mixint in 5 and 10-D: its export goes to
/// `coco/<optimizer>_bbob-mixint/`, and cocopp reads it as that test bed.
fn mixint_experiment() -> String {
    EXPERIMENT
        .replace("name = \"bbob-small\"", "name = \"mixint-small\"")
        .replace("id = \"bbob\"", "id = \"bbob-mixint\"")
        .replace("dimensions = \"2-3\"", "dimensions = [5, 10]")
        // Its problems state their integer variables, which GA does not serve; they round
        // them themselves, so GA runs on them relaxed.
        .replace("id = \"ga\"", "id = \"ga\"\nadapt = [\"relax\"]")
}

#[test]
fn cocopp_reads_the_mixint_export_and_agrees_on_ert() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let exp = Experiment::parse(
        &mixint_experiment(),
        Path::new("mixint-small.toml"),
        &registry,
    )
    .unwrap()
    .with_out(dir.path().join("out"));
    assert_eq!(
        exp.problems()[0].label,
        "bbob-mixint?dim=5&function=1&instance=1"
    );
    let (records, _) = run_and_render(&registry, &exp);
    let info = exp.out().join("coco/random_bbob-mixint/bbobexp_f8.info");
    let info = std::fs::read_to_string(&info).unwrap();
    assert!(
        info.starts_with("suite = 'bbob-mixint', funcId = 8, DIM = 5,"),
        "{info}"
    );
    cocopp_agrees(dir.path(), &records, "bbob-mixint", &[5, 10], 1);
}

/// [`EXPERIMENT`] on another suite: `functions` of `suite` in `dims`, optimisers as given.
fn suite_experiment(suite: &str, functions: &str, dims: &[u64], optimizers: &str) -> String {
    let start = EXPERIMENT.find("[[optimizers]]").unwrap();
    EXPERIMENT[..start]
        .replace(
            "name = \"bbob-small\"",
            &format!("name = \"{suite}-small\""),
        )
        .replace("id = \"bbob\"", &format!("id = \"{suite}\""))
        .replace("functions = [1, 2, 8]", &format!("functions = {functions}"))
        .replace("dimensions = \"2-3\"", &format!("dimensions = {dims:?}"))
        + optimizers
}

/// Runs the small experiment of `suite` (`functions` in 2 and 3-D) and checks its report
/// and cocopp's reading of its export; returns the report's markdown.
fn suite_case(suite: &str, functions: &str, optimizers: &str, runtime_factor: u64) -> String {
    suite_case_in(suite, functions, &[2, 3], optimizers, runtime_factor)
}

/// [`suite_case`] in the dimensions `dims` (a suite whose dimensions are not 2 and 3).
fn suite_case_in(
    suite: &str,
    functions: &str,
    dims: &[u64],
    optimizers: &str,
    runtime_factor: u64,
) -> String {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let text = suite_experiment(suite, functions, dims, optimizers);
    let exp = Experiment::parse(&text, Path::new("small.toml"), &registry)
        .unwrap()
        .with_out(dir.path().join("out"));
    let (records, out) = run_and_render(&registry, &exp);
    let report = std::fs::read_to_string(exp.out().join("report.md")).unwrap();
    assert!(
        report.contains(&format!(
            "## {suite}: runtime ECDFs per dimension and function group"
        )),
        "{report}"
    );
    for d in dims {
        let chart = format!("charts/coco_ecdf_{suite}_d{d:02}.svg");
        assert!(out.files.iter().any(|f| f.ends_with(&chart)), "{chart}");
    }
    cocopp_agrees(dir.path(), &records, suite, dims, runtime_factor);
    report
}

#[test]
fn cocopp_reads_the_noisy_export_and_agrees_on_ert() {
    let report = suite_case(
        "bbob-noisy",
        "[101, 104, 122]",
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"ga\"\nadapt = [\"ignore_noise\"]\n",
        1,
    );
    assert!(report.contains("51 targets"), "{report}");
}

/// cocopp counts a constrained run's runtime as its objective plus its constraint
/// evaluations (`weight_evaluations_constraints = [1, 1]`): twice optbench's evaluations,
/// each point's constraints being evaluated with it.
#[test]
fn cocopp_reads_the_constrained_export_and_agrees_on_ert() {
    let report = suite_case(
        "bbob-constrained",
        "[1, 8, 43]",
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
        2,
    );
    assert!(report.contains("41 targets"), "{report}");
}

/// The Python with cocoex: `$OPTBENCH_COCOEX_PYTHON`, else `.venv/cocoex/bin/python`
/// under the workspace root.
fn cocoex_python() -> PathBuf {
    std::env::var_os("OPTBENCH_COCOEX_PYTHON").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/cocoex/bin/python"),
        PathBuf::from,
    )
}

/// The export of bbob-constrained runs equals what cocoex's own logger writes for the
/// same points: `experiments/side_by_side/constrained_logging.py` evaluates every point
/// of every run (logged by `EvaluationLog`), in order, with cocoex's observer, and
/// compares each `.dat` and `.tdat` row in the columns cocopp reads, the `.info` data
/// lines, and the evaluation at which each of cocopp's 41 targets is first reached.
/// Functions with 1 to 6 + 3d constraints (f1, f8, f20, f43, f54) in 2 and 5-D, two
/// optimisers. Skipped with a printed reason without cocoex.
#[test]
fn the_constrained_export_equals_cocoexs_logger_on_the_same_points() {
    let python = cocoex_python();
    if !python.exists() {
        eprintln!(
            "skipped: no Python with cocoex at {} (set OPTBENCH_COCOEX_PYTHON, or run \
             `python3 -m venv .venv/cocoex && .venv/cocoex/bin/pip install coco-experiment \
             numpy`)",
            python.display()
        );
        return;
    }
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let text = suite_experiment(
        "bbob-constrained",
        "[1, 8, 20, 43, 54]",
        &[2, 5],
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
    );
    let out = dir.path().join("out");
    let exp = Experiment::parse(&text, Path::new("small.toml"), &registry)
        .unwrap()
        .with_out(out.clone());
    let log = std::sync::Arc::new(
        optbench::observe::EvaluationLog::create(&dir.path().join("out.evaluations.jsonl"))
            .unwrap(),
    );
    let options = optbench::pipeline::RunOptions::default().observe(log.clone());
    let (records, _) = run_and_render_with(&registry, &exp, options);
    log.finish().unwrap();
    assert_eq!(records.len(), 60);
    assert!(records.iter().all(|r| {
        r.form.as_ref().is_some_and(|f| {
            f.schema == 2 && f.penalized_trace.first().is_some_and(|t| t.eval == 1)
        })
    }));
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("experiments/side_by_side/constrained_logging.py");
    let scratch = tempfile::tempdir().unwrap();
    let output = Command::new(&python)
        .arg(&script)
        .arg(&out)
        .current_dir(scratch.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // 5 functions x 2 dimensions x 3 instances x 2 optimisers, 41 targets each.
    assert!(
        stdout.contains("10 problems, 60 runs, 2460 (run, target) pairs: 0 differ"),
        "{stdout}"
    );
    assert!(stdout.contains(" 0 of "), "{stdout}");
    eprintln!("{stdout}");
}

#[test]
fn cocopp_reads_the_biobj_export_and_agrees_on_ert() {
    let report = suite_case(
        "bbob-biobj",
        "[1, 20, 55]",
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"random@paper\"\n",
        1,
    );
    assert!(
        report.contains("58 hypervolume indicator gap targets"),
        "{report}"
    );
}

#[test]
fn cocopp_reads_the_boxed_export_and_agrees_on_ert() {
    let report = suite_case(
        "bbob-boxed",
        "[1, 8, 21]",
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"ga\"\n",
        1,
    );
    assert!(report.contains("51 targets"), "{report}");
}

/// bbob-largescale starts at 20-D: 20 and 40-D, 3,000 and 6,000 evaluations a run.
#[test]
fn cocopp_reads_the_largescale_export_and_agrees_on_ert() {
    let report = suite_case_in(
        "bbob-largescale",
        "[1, 21, 22]",
        &[20, 40],
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"cmaes\"\n",
        1,
    );
    assert!(report.contains("51 targets"), "{report}");
}

#[test]
fn cocopp_reads_the_biobj_ext_export_and_agrees_on_ert() {
    let report = suite_case(
        "bbob-biobj-ext",
        "[1, 56, 92]",
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"random@paper\"\n",
        1,
    );
    assert!(
        report.contains("58 hypervolume indicator gap targets"),
        "{report}"
    );
}

/// bbob-biobj-mixint starts at 5-D, as bbob-mixint: 5 and 10-D.
#[test]
fn cocopp_reads_the_biobj_mixint_export_and_agrees_on_ert() {
    let report = suite_case_in(
        "bbob-biobj-mixint",
        "[1, 56, 92]",
        &[5, 10],
        "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"nsga2\"\n",
        1,
    );
    assert!(
        report.contains("58 hypervolume indicator gap targets"),
        "{report}"
    );
}

/// Runs `exp` on 2 threads (every run must succeed) and renders its report without sweeps
/// or downstream checks: the records and what was rendered.
fn run_and_render(
    registry: &Registry,
    exp: &Experiment,
) -> (Vec<RunRecord>, optbench::report::Rendered) {
    run_and_render_with(registry, exp, optbench::pipeline::RunOptions::default())
}

/// [`run_and_render`] with `options` (an observer), on 2 threads.
fn run_and_render_with(
    registry: &Registry,
    exp: &Experiment,
    options: optbench::pipeline::RunOptions,
) -> (Vec<RunRecord>, optbench::report::Rendered) {
    let summary = optbench::pipeline::run_records(exp, &options.threads(2)).unwrap();
    assert!(summary.records.iter().all(|r| r.status == Status::Ok));
    let settings = ReportSettings {
        sweeps: false,
        downstream: false,
        ..ReportSettings::default()
    };
    let validation = optbench::validate::run(
        exp.problems(),
        &summary.records,
        &settings.validation(),
        Some(2),
    )
    .unwrap();
    let out = optbench::pipeline::render(
        registry,
        exp.out(),
        &summary.records,
        &validation,
        &settings,
    )
    .unwrap();
    (summary.records, out)
}

/// Runs cocopp on `dir/out/coco` (skipped with a message without it) and checks that it
/// reads every (optimiser, function, dimension) of `records` as `suite` with optbench's
/// runs and aRT, cocopp's runtimes being `runtime_factor` times optbench's evaluations.
/// The folders are the optimisers' ids (`random`, `ga`), followed by `_<suite>` for suites
/// but bbob.
fn cocopp_agrees(
    dir: &Path,
    records: &[RunRecord],
    suite: &str,
    dims: &[u64],
    runtime_factor: u64,
) {
    let coco = dir.join("out").join("coco");
    let python = python();
    if !python.exists() {
        eprintln!(
            "skipped the cocopp check: no Python at {} (set OPTBENCH_COCOPP_PYTHON, or run \
             `python3 -m venv .venv/cocopp && .venv/cocopp/bin/pip install cocopp six`)",
            python.display()
        );
        return;
    }
    let deltas = serde_json::to_string(&DELTAS).unwrap();
    let output = Command::new(&python)
        .args(["-c", COCOPP])
        .arg(&coco)
        .arg(&deltas)
        .current_dir(dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "cocopp failed: {}\n{stdout}",
        String::from_utf8_lossy(&output.stderr)
    );
    // The only warnings allowed: instances 1-3 are not a COCO year's set (of 15; 10 on
    // bbob-biobj).
    for w in stdout.lines().filter(|l| l.starts_with("warning:")) {
        assert!(
            w.contains("less than 15 instances")
                || w.contains("less than 10 instances")
                || w.contains("was not consistent"),
            "cocopp warned: {w}"
        );
    }
    let sets: Vec<serde_json::Value> = stdout
        .lines()
        .filter(|l| l.starts_with('{'))
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let optimizers: std::collections::BTreeSet<&str> =
        records.iter().map(|r| r.optimizer.as_str()).collect();
    assert_eq!(sets.len(), optimizers.len() * 3 * dims.len(), "{stdout}");
    let suffix = if suite == "bbob" {
        String::new()
    } else {
        format!("_{suite}")
    };
    let mut by_cell: BTreeMap<(String, u64, u64), Vec<&RunRecord>> = BTreeMap::new();
    for r in records {
        let p = &r.problem_params;
        let get = |k: &str| p[k].as_u64().unwrap();
        by_cell
            .entry((
                format!("{}{suffix}", r.optimizer.replace('@', "_")),
                get("function"),
                get("dim"),
            ))
            .or_default()
            .push(r);
    }
    let mut compared = 0;
    let mut finite = 0;
    for s in &sets {
        let folder = s["folder"].as_str().unwrap().to_owned();
        let (f, d) = (s["f"].as_u64().unwrap(), s["d"].as_u64().unwrap());
        let runs = by_cell
            .get(&(folder.clone(), f, d))
            .unwrap_or_else(|| panic!("no runs of {folder} f{f} {d}-D: {s}"));
        assert_eq!(s["suite"].as_str(), Some(suite), "{s}");
        assert!(dims.contains(&d), "{s}");
        assert_eq!(s["runs"].as_u64().unwrap(), 3, "{s}");
        assert_eq!(s["instances"], serde_json::json!([1, 2, 3]), "{s}");
        // cocopp's maxevals of a run that reached its final target (the `.info`'s
        // `Precision`, 1e-8) are the evaluations it took (`DataSet._detMaxEvals`).
        let maxevals: Vec<u64> = runs
            .iter()
            .map(|r| runtime_factor * hitting_time(r, PRECISION).unwrap_or(r.evaluations))
            .collect();
        assert_eq!(s["maxevals"], serde_json::json!(maxevals), "{s}");
        for (k, &delta) in DELTAS.iter().enumerate() {
            let theirs = s["ert"][k].as_f64();
            let ours = ert(runs, delta).map(|e| e * runtime_factor as f64);
            match (theirs, ours) {
                (Some(a), Some(b)) => {
                    assert!(
                        (a - b).abs() <= 1e-9 * b,
                        "{folder} f{f} {d}-D Δf {delta}: {a} vs {b}"
                    );
                    finite += 1;
                }
                (None, None) => {}
                _ => panic!("{folder} f{f} {d}-D Δf {delta}: cocopp {theirs:?}, optbench {ours:?}"),
            }
            compared += 1;
        }
    }
    assert_eq!(compared, sets.len() * DELTAS.len());
    assert!(finite >= 15, "only {finite} finite aRT values compared");
    eprintln!("cocopp agrees with optbench on {compared} aRT values ({finite} finite)");
}
