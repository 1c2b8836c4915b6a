//! Records and stored checks are checked, not believed.
//!
//! - A `results.jsonl` line with values impossible for its problem or budget (a best value
//!   below the known optimum, a trace entry beyond the evaluations, a point of the wrong
//!   dimension, a best without evaluations, ...) is refused by `report DIR`, naming the
//!   field; real records of the paper's problem and of bbob pass.
//! - A stored sweep or downstream verdict that does not follow from what it stores (edited
//!   by hand) is marked by the report and recomputed by `validate DIR`.

mod common;

use common::{
    copy_files as copy, fails, json_lines as lines, ok, optbench, write_json_lines as write_lines,
};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// A quick run of `problem` with `random` into `dir/name`: its output directory.
fn quick(dir: &Path, name: &str, problem: &str, evals: &str) -> PathBuf {
    let out = dir.join(name);
    ok(&optbench(&[
        "run",
        "--quiet",
        "--problem",
        problem,
        "--optimizer",
        "random",
        "--reps",
        "3",
        "--evals",
        evals,
        "--out",
        out.to_str().unwrap(),
    ]));
    out
}

/// The sphere run of the issue: `sphere?dim=3`, random search, 3 reps of 500 evaluations.
fn sphere(dir: &Path) -> PathBuf {
    quick(dir, "sphere", "sphere?dim=3", "500")
}

/// Edits the first record of `dir/results.jsonl` with `edit`.
fn edit_first(dir: &Path, edit: impl Fn(&mut Value)) {
    let path = dir.join("results.jsonl");
    let mut records = lines(&path);
    edit(&mut records[0]);
    write_lines(&path, &records);
}

/// `report DIR` exits with 1 and an error naming `results.jsonl:1` and `field`.
fn refused(dir: &Path, field: &str) -> String {
    let out = optbench(&["report", dir.to_str().unwrap()]);
    let err = fails(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("results.jsonl:1"), "{err}");
    assert!(err.contains(field), "names `{field}`: {err}");
    assert!(
        err.contains("delete the line"),
        "says how to recover: {err}"
    );
    err
}

#[test]
fn an_untouched_directory_reports() {
    let tmp = tempfile::tempdir().unwrap();
    let out = sphere(tmp.path());
    ok(&optbench(&["report", out.to_str().unwrap()]));
    let grid: Value = common::json_file(&out, "grid.json");
    assert_eq!(grid["problems"][0]["dim"], 3);
    assert_eq!(grid["problems"][0]["optimum"], 0.0);
    assert!(grid["optimizers"][0].get("dim").is_none());
}

#[test]
fn each_impossible_edit_is_refused_naming_the_field() {
    let tmp = tempfile::tempdir().unwrap();
    let good = sphere(tmp.path());
    type Edit = fn(&mut Value);
    let edits: &[(&str, &str, Edit)] = &[
        // The four edits.
        ("best_f_below_optimum", "`best_f` = -1000000000", |r| {
            r["best_f"] = json!(-1e9);
            let last = r["trace"].as_array().unwrap().len() - 1;
            r["trace"][last]["best"] = json!(-1e9);
        }),
        ("eval_beyond_budget", ".eval = 1000000", |r| {
            let iterations = r["iterations"].clone();
            r["trace"]
                .as_array_mut()
                .unwrap()
                .push(json!({"eval": 1_000_000, "iter": iterations, "best": -1.0}));
            r["best_f"] = json!(-1.0);
        }),
        ("best_x_of_one_value", "`best_x` has 1 values", |r| {
            r["best_x"] = json!([0.5]);
        }),
        ("no_evaluations", "`evaluations` = 0", |r| {
            r["evaluations"] = json!(0);
        }),
        // And the rest of the invariants.
        (
            "best_f_not_last_best",
            "`best_f` = 0.1 is not the last",
            |r| {
                r["best_f"] = json!(0.1);
            },
        ),
        ("best_f_without_trace", "`best_f`", |r| {
            r["trace"] = json!([]);
        }),
        ("optimum_changed", "`optimum` = -5", |r| {
            r["optimum"] = json!(-5.0);
        }),
        ("nonfinite_beyond_evaluations", "`nonfinite` = 501", |r| {
            r["nonfinite"] = json!(501);
        }),
        ("trace_not_improving", ".best", |r| {
            let t = r["trace"].as_array_mut().unwrap();
            t[1]["best"] = t[0]["best"].clone();
        }),
        ("trace_eval_not_increasing", ".eval", |r| {
            let t = r["trace"].as_array_mut().unwrap();
            t[1]["eval"] = t[0]["eval"].clone();
        }),
        ("trace_iter_decreasing", ".iter", |r| {
            let t = r["trace"].as_array_mut().unwrap();
            let last = t.len() - 1;
            t[last - 1]["iter"] = json!(5);
            t[last]["iter"] = json!(4);
        }),
        ("trace_iter_beyond_iterations", ".iter = 6", |r| {
            let t = r["trace"].as_array_mut().unwrap();
            let last = t.len() - 1;
            t[last]["iter"] = json!(6);
        }),
        ("evaluations_beyond_budget", "exceed the budget", |r| {
            r["evaluations"] = json!(501);
        }),
    ];
    for (name, field, edit) in edits {
        let dir = copy(&good, tmp.path(), name);
        edit_first(&dir, edit);
        let err = refused(&dir, field);
        eprintln!("{name}: {err}");
    }
}

#[test]
fn the_tolerance_below_the_optimum_is_stated_and_rounding_passes() {
    let tmp = tempfile::tempdir().unwrap();
    let good = sphere(tmp.path());
    let set_best = |r: &mut Value, f: f64| {
        r["best_f"] = json!(f);
        let last = r["trace"].as_array().unwrap().len() - 1;
        r["trace"][last]["best"] = json!(f);
    };
    // Within 1e-9 of the optimum 0: rounding, accepted.
    let within = copy(&good, tmp.path(), "within");
    edit_first(&within, |r| set_best(r, -5e-10));
    ok(&optbench(&["report", within.to_str().unwrap()]));
    // Beyond it: refused, with the tolerance stated.
    let beyond = copy(&good, tmp.path(), "beyond");
    edit_first(&beyond, |r| set_best(r, -2e-9));
    let err = refused(&beyond, "`best_f` = -0.000000002");
    assert!(err.contains("1e-9 * max(1, |optimum|)"), "{err}");
}

/// What the runner writes for a run whose optimiser panicked: no best, empty trace, zero
/// counts. It is accepted.
#[test]
fn the_record_of_a_failed_run_is_accepted() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = copy(&sphere(tmp.path()), tmp.path(), "failed");
    edit_first(&dir, |r| {
        r["status"] = json!("failed");
        r["stop"] = json!("failed");
        r["message"] = json!("optimizer panicked: boom");
        r["best_f"] = Value::Null;
        r["best_x"] = json!([]);
        r["evaluations"] = json!(0);
        r["iterations"] = json!(0);
        r["nonfinite"] = json!(0);
        r["trace"] = json!([]);
        r["quality"] = json!({});
    });
    ok(&optbench(&["report", dir.to_str().unwrap()]));
}

/// A `grid.json` written before the grid stored dimensions and optima still reads; the
/// checks that need them are skipped, the others are made.
#[test]
fn an_older_grid_skips_the_checks_it_cannot_make() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = copy(&sphere(tmp.path()), tmp.path(), "old");
    let mut grid = common::json_file(&dir, "grid.json");
    for p in grid["problems"].as_array_mut().unwrap() {
        let p = p.as_object_mut().unwrap();
        p.remove("dim");
        p.remove("optimum");
    }
    std::fs::write(dir.join("grid.json"), grid.to_string()).unwrap();
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    edit_first(&dir, |r| r["optimum"] = json!(-5.0));
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    edit_first(&dir, |r| r["nonfinite"] = json!(501));
    refused(&dir, "`nonfinite` = 501");
}

/// Real records pass: the paper's problem (with its known optimum, the straight line) and
/// bbob problems (optimum `fopt`), with optimisers that get close to the optimum.
#[test]
fn real_records_of_the_paper_problem_and_bbob_pass() {
    let tmp = tempfile::tempdir().unwrap();
    let path = quick(tmp.path(), "path", "path@s1", "200");
    ok(&optbench(&["report", path.to_str().unwrap()]));
    let out = tmp.path().join("bbob");
    ok(&optbench(&[
        "run",
        "--quiet",
        "--problem",
        "bbob?function=1&dim=2&instance=1",
        "--problem",
        "bbob?function=21&dim=3&instance=2",
        "--problem",
        "michalewicz?dim=2",
        "--optimizer",
        "cmaes",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "3000",
        "--out",
        out.to_str().unwrap(),
    ]));
    ok(&optbench(&["report", out.to_str().unwrap()]));
    let grid = common::json_file(&out, "grid.json");
    assert!(grid["problems"][0]["optimum"].is_f64(), "{grid}");
}

/// A constrained problem's records keep COCO's logged value (`form.penalized_trace`, form
/// schema 2): real ones pass, edited ones are refused naming it, and a record of form
/// schema 1 (written before, without it) still reads, its COCO export falling back to the
/// best feasible value and saying so in the `.info` comment line.
#[test]
fn a_constrained_records_penalized_trace_is_checked_and_schema_1_still_reads() {
    let tmp = tempfile::tempdir().unwrap();
    let good = quick(
        tmp.path(),
        "constrained",
        "bbob-constrained?function=8&dim=2&instance=1",
        "200",
    );
    ok(&optbench(&["report", good.to_str().unwrap()]));
    let first = &lines(&good.join("results.jsonl"))[0];
    assert_eq!(first["form"]["schema"], 2, "{first}");
    assert_eq!(first["form"]["penalized_trace"][0]["eval"], 1, "{first}");
    let info = |dir: &Path| {
        std::fs::read_to_string(dir.join("coco/random_bbob-constrained/bbobexp_f8.info")).unwrap()
    };
    assert!(!info(&good).contains("form schema 1"), "{}", info(&good));
    type Edit = fn(&mut Value);
    let edits: &[(&str, &str, Edit)] = &[
        ("penalized_late_start", "starts at evaluation 2", |r| {
            r["form"]["penalized_trace"][0]["eval"] = json!(2);
        }),
        ("penalized_below_optimum", "is below the optimum", |r| {
            let fopt = r["optimum"].as_f64().unwrap();
            let t = r["form"]["penalized_trace"].as_array_mut().unwrap();
            let last = t.len() - 1;
            t[last]["best"] = json!(fopt - 1.0);
        }),
        ("penalized_in_schema_1", "record of form schema 1", |r| {
            r["form"]["schema"] = json!(1);
        }),
        ("penalized_not_improving", "values strictly decrease", |r| {
            let t = r["form"]["penalized_trace"].as_array_mut().unwrap();
            t.push(t[t.len() - 1].clone());
            let last = t.len() - 1;
            t[last]["eval"] = json!(200);
        }),
    ];
    for (name, field, edit) in edits {
        let dir = copy(&good, tmp.path(), name);
        edit_first(&dir, edit);
        let err = refused(&dir, field);
        eprintln!("{name}: {err}");
    }
    let old = copy(&good, tmp.path(), "schema_1");
    let path = old.join("results.jsonl");
    let mut records = lines(&path);
    for r in &mut records {
        r["form"]["schema"] = json!(1);
        r["form"].as_object_mut().unwrap().remove("penalized_trace");
    }
    write_lines(&path, &records);
    ok(&optbench(&["report", old.to_str().unwrap()]));
    assert!(
        info(&old).contains("3 of 3 runs from records of form schema 1"),
        "{}",
        info(&old)
    );
}

/// The report's line of the sweep of `random` on the problem.
fn sweep_line(dir: &Path) -> String {
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    md.lines()
        .find(|l| l.starts_with("- `random` on `sphere?dim=3` (best run"))
        .unwrap_or_else(|| panic!("no sweep line: {md}"))
        .to_owned()
}

/// Edits the first stored check of `kind` in `dir/validation.jsonl`.
fn edit_stored(dir: &Path, kind: &str, edit: impl Fn(&mut Value)) {
    let path = dir.join("validation.jsonl");
    let mut entries = lines(&path);
    let e = entries
        .iter_mut()
        .find(|e| e["kind"] == kind)
        .unwrap_or_else(|| panic!("no {kind} in validation.jsonl"));
    edit(e);
    write_lines(&path, &entries);
}

/// The stdout and stderr of `validate DIR`.
fn validate(dir: &Path) -> String {
    let out = optbench(&["validate", dir.to_str().unwrap()]);
    let err = ok(&out);
    format!("{}{err}", String::from_utf8_lossy(&out.stdout))
}

#[test]
fn an_edited_sweep_verdict_is_marked_and_recomputed() {
    let tmp = tempfile::tempdir().unwrap();
    let good = sphere(tmp.path());
    let real = sweep_line(&good);
    let dir = copy(&good, tmp.path(), "edited");
    edit_stored(&dir, "sweep", |e| {
        e["outcome"]["done"]["variables"][0]["verdict"] =
            json!({"improvable": {"at": 0.1, "by": 5.0, "relative": 0.9}});
    });
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("does not match its curves (edited?)"), "{md}");
    assert!(validate(&dir).contains("(1 now, 1 stored)"));
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(!md.contains("edited?"), "{md}");
    assert_eq!(sweep_line(&dir), real);
    // Nothing edited: everything reused.
    assert!(validate(&good).contains("(0 now, 2 stored)"));
}

#[test]
fn an_edited_sweep_minimum_is_marked_and_recomputed() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sphere(tmp.path());
    edit_stored(&dir, "sweep", |e| {
        let v = &mut e["outcome"]["done"]["variables"][1];
        v["zoom"]["min"] = json!([0.0, -3.0]);
    });
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("does not match its curves (edited?)"), "{md}");
    assert!(md.contains("zoom curve's min"), "{md}");
    assert!(validate(&dir).contains("(1 now, 1 stored)"));
}

#[test]
fn an_edited_downstream_verdict_is_marked_and_recomputed() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = quick(tmp.path(), "path", "path@s1", "200");
    let path = dir.join("validation.jsonl");
    let before = lines(&path)
        .iter()
        .filter(|e| e["kind"] == "downstream")
        .count();
    assert!(before > 0);
    edit_stored(&dir, "downstream", |e| {
        let v = &mut e["outcome"]["done"];
        v["passed"] = json!(!v["passed"].as_bool().unwrap());
    });
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(
        md.contains("its verdict does not match its failures (edited?)"),
        "{md}"
    );
    assert!(validate(&dir).contains("(1 now,"));
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(!md.contains("edited?"), "{md}");
}
