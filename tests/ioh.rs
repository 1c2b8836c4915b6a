//! The IOHprofiler export loads in iohinspector (PyPI 0.0.8), IOHprofiler's Python loader:
//! every run, with its evaluations and best value. Needs a Python with iohinspector: the
//! interpreter named by `OPTBENCH_IOH_PYTHON`, by default `.venv/ioh/bin/python` under the
//! workspace root (`python3 -m venv .venv/ioh && .venv/ioh/bin/pip install
//! iohinspector==0.0.8`); skips with a printed reason where it is absent.

mod fixtures;

use fixtures::render;
use optbench::report::ReportSettings;
use std::path::PathBuf;
use std::process::Command;

/// Loads the folder `argv[1]` with `DataManager.add_folder` and prints, as JSON, the
/// loader's warnings, one row per run of its overview and the rows of `load`.
const LOADER: &str = r#"
import json, math, sys, warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    from iohinspector import DataManager
    dm = DataManager()
    dm.add_folder(sys.argv[1])
    runs = dm.overview.sort(["algorithm_name", "function_id", "run_id"]).select(
        ["data_id", "algorithm_name", "function_id", "function_name", "dimension",
         "run_id", "evals", "best_y"]).to_dicts()
    data = dm.load(monotonic=False).select(["data_id", "evaluations", "raw_y"]).to_dicts()
data = [{**d, "raw_y": d["raw_y"] if math.isfinite(d["raw_y"]) else None} for d in data]
print(json.dumps({"warnings": [str(w.message) for w in caught], "runs": runs, "data": data}))
"#;

fn python() -> Option<PathBuf> {
    let p = std::env::var_os("OPTBENCH_IOH_PYTHON").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/ioh/bin/python"),
        PathBuf::from,
    );
    p.is_file().then_some(p)
}

/// Runs the iohinspector script `script` on `folder` with `python` and returns its JSON
/// output, after checking that it succeeded and that the loader warned of nothing.
fn inspect(python: &std::path::Path, script: &str, folder: &std::path::Path) -> serde_json::Value {
    let out = Command::new(python)
        .arg("-c")
        .arg(script)
        .arg(folder)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "iohinspector failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["warnings"], serde_json::json!([]), "{}", v["warnings"]);
    v
}

#[test]
fn iohinspector_loads_every_run() {
    let Some(python) = python() else {
        eprintln!(
            "skipped: no iohinspector Python (set OPTBENCH_IOH_PYTHON or create .venv/ioh: \
             python3 -m venv .venv/ioh && .venv/ioh/bin/pip install iohinspector==0.0.8)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend(fixtures::records("corridor"));
    // A run whose first 4 evaluations gave no finite value: its first line is `1 inf`.
    records.push(fixtures::record(
        "corridor",
        "c",
        0,
        &[(5, 3.0), (40, 0.5)],
        60,
    ));
    let settings = ReportSettings {
        sweeps: false,
        downstream: false,
        ..ReportSettings::default()
    };
    render(dir.path(), &records, &fixtures::problems(), &settings).unwrap();
    let v = inspect(&python, LOADER, &dir.path().join("ioh"));

    // The fixture: on both problems `a` has 5 runs (1000 evaluations, best 0.001 (rep + 1)),
    // `b` 5 exported runs (1000 evaluations, best 0.5 + rep; its failed run and its run
    // without a finite value are not exported), `c` one run on the corridor.
    // Function ids: 1 + FNV-1a-64(label) mod 65535 (Python): corridor 27907,
    // sphere?dim=2 23284.
    let mut want: Vec<(&str, u64, u64, f64)> = Vec::new();
    for fid in [23284, 27907] {
        for rep in 0..5 {
            want.push(("a", fid, 1000, 0.001 * f64::from(rep + 1)));
        }
        for rep in 0..5 {
            want.push(("b", fid, 1000, 0.5 + f64::from(rep)));
        }
    }
    want.push(("c", 27907, 60, 0.5));
    want.sort_by(|x, y| (x.0, x.1).cmp(&(y.0, y.1)));
    let runs = v["runs"].as_array().unwrap();
    assert_eq!(runs.len(), want.len(), "{runs:?}");
    for (run, (alg, fid, evals, best)) in runs.iter().zip(&want) {
        assert_eq!(run["algorithm_name"], *alg, "{run}");
        assert_eq!(run["function_id"], *fid, "{run}");
        assert_eq!(run["dimension"], 2, "{run}");
        assert_eq!(run["evals"], *evals, "{run}");
        assert!(
            (run["best_y"].as_f64().unwrap() - best).abs() < 1e-12,
            "{run}"
        );
    }
    // The data rows: per run, the last row is at its evaluations with its best value,
    // the first at evaluation 1.
    let data = v["data"].as_array().unwrap();
    for run in runs {
        let rows: Vec<(u64, f64)> = data
            .iter()
            .filter(|d| d["data_id"] == run["data_id"])
            .map(|d| {
                let y = d["raw_y"].as_f64().unwrap_or(f64::INFINITY);
                (d["evaluations"].as_u64().unwrap(), y)
            })
            .collect();
        assert_eq!(rows.first().map(|r| r.0), Some(1), "{run}: {rows:?}");
        let last = rows.last().unwrap();
        assert_eq!(last.0, run["evals"].as_u64().unwrap(), "{run}");
        assert_eq!(last.1, run["best_y"].as_f64().unwrap(), "{run}");
    }
    // c's run, row by row ("1 inf" comes back as infinity, which JSON writes as null).
    let c = runs.iter().find(|r| r["algorithm_name"] == "c").unwrap();
    let c_rows: Vec<&serde_json::Value> = data
        .iter()
        .filter(|d| d["data_id"] == c["data_id"])
        .collect();
    assert_eq!(c_rows.len(), 4, "{c_rows:?}");
    assert_eq!(c_rows[1]["evaluations"], 5);
    assert_eq!(c_rows[2]["raw_y"], 0.5);
}

/// A bbob experiment of 2 functions (1, 8) x 2 dimensions (2, 3) x the instances
/// `instances` x 2 optimisers, 2 repetitions, run into `dir/run` and rendered into
/// `dir/report`; returns its records.
fn bbob_run(dir: &std::path::Path, instances: &str) -> Vec<optbench::record::RunRecord> {
    let suites = format!(
        "[[suites]]\nid = \"bbob\"\nfunctions = [1, 8]\ndimensions = [2, 3]\n\
         instances = \"{instances}\"\n"
    );
    suites_run(dir, &suites, &["random", "ga"])
}

/// An experiment of the `[[suites]]` tables `suites` and the optimisers `optimizers`, 2
/// repetitions of 40 evaluations per variable, run into `dir/run` and rendered into
/// `dir/report`; returns its records.
fn suites_run(
    dir: &std::path::Path,
    suites: &str,
    optimizers: &[&str],
) -> Vec<optbench::record::RunRecord> {
    use optbench::Registry;
    use optbench::experiment::Experiment;
    let mut text = format!(
        "name = \"ioh-suites\"\nseed = 5\nrepetitions = 2\n\
         [budget]\nevaluations_per_dim = 40\n{suites}"
    );
    for o in optimizers {
        text.push_str(&format!("[[optimizers]]\nid = \"{o}\"\n"));
    }
    let registry = Registry::default();
    let settings = ReportSettings {
        sweeps: false,
        downstream: false,
        ..ReportSettings::default()
    };
    let exp = Experiment::parse(&text, std::path::Path::new("ioh-suites.toml"), &registry)
        .unwrap()
        .with_out(dir.join("run"));
    let records = optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap()
    .records;
    let validation =
        optbench::validate::run(exp.problems(), &records, &settings.validation(), Some(2)).unwrap();
    let report = dir.join("report");
    optbench::pipeline::render(&registry, &report, &records, &validation, &settings).unwrap();
    records
}

/// The files under `dir/ioh` but its stamp, by path relative to it.
fn ioh_files(dir: &std::path::Path) -> Vec<String> {
    fn walk(root: &std::path::Path, at: &std::path::Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(at).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else if e.file_name() != ".optbench-stamp" {
                out.push(p.strip_prefix(root).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    let mut out = Vec::new();
    walk(&dir.join("ioh"), &dir.join("ioh"), &mut out);
    out.sort();
    out
}

#[test]
fn a_bbob_export_grows_with_functions_and_dimensions_not_instances() {
    // Per optimiser and function, IOHexperimenter's layout: one meta file, one .dat per
    // dimension; 2 optimisers x 2 functions x (1 + 2 dimensions) = 12 files, whatever the
    // instances.
    let mut want = Vec::new();
    for alg in ["ga", "random"] {
        for (f, name) in [(1, "Sphere"), (8, "Rosenbrock")] {
            want.push(format!("{alg}/IOHprofiler_f{f}_{name}.json"));
            for d in [2, 3] {
                want.push(format!(
                    "{alg}/data_f{f}_{name}/IOHprofiler_f{f}_DIM{d}.dat"
                ));
            }
        }
    }
    want.sort();
    for instances in ["1", "1-2"] {
        let dir = tempfile::tempdir().unwrap();
        bbob_run(dir.path(), instances);
        assert_eq!(
            ioh_files(&dir.path().join("report")),
            want,
            "instances {instances}"
        );
    }
}

#[test]
fn two_suites_export_into_folders_of_their_own() {
    // bbob f1 and bbob-noisy f101 (the sphere with moderate Gaussian noise), 2-D, one
    // instance: bbob in the optimiser's folder, as IOHexperimenter writes bbob, and
    // bbob-noisy in `<optimizer>_bbob-noisy`, each with its own function only.
    let dir = tempfile::tempdir().unwrap();
    let suites = "[[suites]]\nid = \"bbob\"\nfunctions = [1]\ndimensions = [2]\n\
                  instances = \"1\"\n[[suites]]\nid = \"bbob-noisy\"\nfunctions = [101]\n\
                  dimensions = [2]\ninstances = \"1\"\n";
    let records = suites_run(dir.path(), suites, &["random"]);
    assert_eq!(records.len(), 4);
    let files = ioh_files(&dir.path().join("report"));
    let (bbob, noisy): (Vec<&String>, Vec<&String>) =
        files.iter().partition(|f| f.starts_with("random/"));
    assert_eq!(
        bbob,
        [
            "random/IOHprofiler_f1_Sphere.json",
            "random/data_f1_Sphere/IOHprofiler_f1_DIM2.dat"
        ],
        "{files:?}"
    );
    assert_eq!(noisy.len(), 2, "{files:?}");
    assert!(
        noisy.iter().all(|f| f.starts_with("random_bbob-noisy/")),
        "{files:?}"
    );
    assert!(
        noisy
            .iter()
            .any(|f| f.contains("IOHprofiler_f101_") && f.ends_with(".json"))
            && noisy
                .iter()
                .any(|f| f.ends_with("IOHprofiler_f101_DIM2.dat")),
        "{files:?}"
    );
    // Each meta file names its own suite and function, and its runs are the records'.
    for (file, suite, id) in [
        (bbob[0], "bbob", 1),
        (
            noisy.iter().find(|f| f.ends_with(".json")).unwrap(),
            "bbob-noisy",
            101,
        ),
    ] {
        let text = std::fs::read_to_string(dir.path().join("report/ioh").join(file)).unwrap();
        let meta: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(meta["function_id"], id, "{file}: {text}");
        assert_eq!(meta["suite"], suite, "{file}: {text}");
        let runs: usize = meta["scenarios"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["runs"].as_array().unwrap().len())
            .sum();
        assert_eq!(runs, 2, "{file}: {text}");
    }
    // iohinspector reads both folders as one data set: both functions, all four runs.
    let Some(python) = python() else {
        eprintln!("iohinspector part skipped: no iohinspector Python (see the module doc)");
        return;
    };
    let v = inspect(&python, OVERVIEW, &dir.path().join("report/ioh"));
    let mut ids: Vec<u64> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["function_id"].as_u64().unwrap())
        .collect();
    ids.sort_unstable();
    assert_eq!(ids, [1, 1, 101, 101]);
}

/// Loads the folder `argv[1]` with `DataManager.add_folder` and prints, as JSON, the
/// loader's warnings and one row per run of its overview.
const OVERVIEW: &str = r#"
import json, sys, warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    from iohinspector import DataManager
    dm = DataManager()
    dm.add_folder(sys.argv[1])
    runs = dm.overview.select(["algorithm_name", "function_id", "function_name",
        "dimension", "instance", "evals", "best_y"]).to_dicts()
print(json.dumps({"warnings": [str(w.message) for w in caught], "runs": runs}))
"#;

#[test]
fn iohinspector_sees_bbob_functions_dimensions_and_instances() {
    let Some(python) = python() else {
        eprintln!(
            "skipped: no iohinspector Python (set OPTBENCH_IOH_PYTHON or create .venv/ioh: \
             python3 -m venv .venv/ioh && .venv/ioh/bin/pip install iohinspector==0.0.8)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let records = bbob_run(dir.path(), "1-2");
    let v = inspect(&python, OVERVIEW, &dir.path().join("report/ioh"));
    // Each run as (algorithm, function id, function name, dimension, instance,
    // evaluations, best value bits): iohinspector's, and the records' (function, dim and
    // instance from the problem's COCO parameters, the name IOHexperimenter gives it).
    type Row = (String, u64, String, u64, u64, u64, u64);
    let mut seen: Vec<Row> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["algorithm_name"].as_str().unwrap().to_owned(),
                r["function_id"].as_u64().unwrap(),
                r["function_name"].as_str().unwrap().to_owned(),
                r["dimension"].as_u64().unwrap(),
                r["instance"].as_u64().unwrap(),
                r["evals"].as_u64().unwrap(),
                r["best_y"].as_f64().unwrap().to_bits(),
            )
        })
        .collect();
    let mut want: Vec<Row> = records
        .iter()
        .map(|r| {
            let p = |k: &str| r.problem_params[k].as_u64().unwrap();
            let name = match p("function") {
                1 => "Sphere",
                8 => "Rosenbrock",
                f => panic!("f{f}"),
            };
            (
                r.optimizer.clone(),
                p("function"),
                name.to_owned(),
                p("dim"),
                p("instance"),
                r.evaluations,
                r.best_f.unwrap().to_bits(),
            )
        })
        .collect();
    seen.sort();
    want.sort();
    // 2 optimisers x 2 functions x 2 dimensions x 2 instances x 2 repetitions.
    assert_eq!(want.len(), 32);
    assert_eq!(seen, want);
    let ids: std::collections::BTreeSet<u64> = seen.iter().map(|r| r.1).collect();
    let dims: std::collections::BTreeSet<u64> = seen.iter().map(|r| r.3).collect();
    let instances: std::collections::BTreeSet<u64> = seen.iter().map(|r| r.4).collect();
    assert_eq!(
        (
            ids.into_iter().collect::<Vec<_>>(),
            dims.len(),
            instances.len()
        ),
        (vec![1, 8], 2, 2)
    );
}
