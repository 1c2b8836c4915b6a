//! Issue 26, items 11-16: records and stored sweeps are checked, not believed; a partial
//! report says so; a run failed by a limit runs again once the limit is raised; no
//! allocation aborts the process.
//!
//! - 11: a record whose point is outside the box, whose parameters are not the grid's, or
//!   whose iterations, stop or time do not follow from its counts and budget is refused
//!   by `report`, `validate` and `--resume`, naming `results.jsonl:LINE` and the field.
//! - 12: `validate` evaluates the problem at the best point and refuses a `best_f` it
//!   does not give (sphere: f(x) = sum of x_j^2, the closed form).
//! - 13: `validate` re-evaluates a stored sweep (its grid and a sample of every curve)
//!   before reusing it; one forged consistently with its verdict is named with its file
//!   and line and recomputed.
//! - 14: a report of a grid with runs missing says how many, in `report.md`,
//!   `report.html` and `summary.json`.
//! - 15: a run failed by the memory limit or `--max-run-seconds` runs again on `--resume`
//!   once the limit is raised.
//! - 16: a state within the memory limit but beyond what the machine can allocate fails
//!   its run alone (exit 3), never the process.

mod common;

use common::{
    copy_files as copy, fails, json_lines as lines, ok, optbench, write_json_lines as write_lines,
};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;

/// `optbench run` of `problem` with `optimizers` (each `--optimizer`), `reps` reps of
/// `evals` evaluations into `out`, with `extra` arguments and environment `env`.
fn run_with(
    out: &Path,
    problem: &str,
    optimizers: &[&str],
    reps: &str,
    evals: &str,
    extra: &[&str],
    env: &[(&str, &str)],
) -> std::process::Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_optbench"));
    cmd.args(["run", "--quiet", "--problem", problem]);
    for o in optimizers {
        cmd.args(["--optimizer", o]);
    }
    cmd.args(["--reps", reps, "--evals", evals, "--out"])
        .arg(out)
        .args(extra)
        .env_remove("OPTBENCH_MAX_RUN_MEMORY");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().unwrap()
}

/// The sphere run: `sphere?dim=3` on [-5.12, 5.12]^3, random search, 3 reps of 500
/// evaluations (5 iterations of 100 points each).
fn sphere(dir: &Path, name: &str) -> PathBuf {
    let out = dir.join(name);
    ok(&run_with(
        &out,
        "sphere?dim=3",
        &["random"],
        "3",
        "500",
        &[],
        &[],
    ));
    out
}

/// Edits the record on line `line` (1-based) of `dir/results.jsonl`.
fn edit_line(dir: &Path, line: usize, edit: impl Fn(&mut Value)) {
    let path = dir.join("results.jsonl");
    let mut records = lines(&path);
    edit(&mut records[line - 1]);
    write_lines(&path, &records);
}

/// Asserts that `out` failed with exit 1 naming `results.jsonl:line` and `field`.
fn refused_at(out: &std::process::Output, line: usize, field: &str, what: &str) {
    let err = fails(out);
    assert_eq!(out.status.code(), Some(1), "{what}: {err}");
    assert!(
        err.contains(&format!("results.jsonl:{line}")),
        "{what} names the line: {err}"
    );
    assert!(err.contains(field), "{what} names `{field}`: {err}");
}

/// Item 11: each edit the issue lists passes no command that reads the records.
#[test]
fn records_outside_the_box_or_the_grid_are_refused_by_report_validate_and_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let good = sphere(tmp.path(), "good");
    let grid = common::json_file(&good, "grid.json");
    // Sphere's box is [-5.12, 5.12]^3, stored as one number a side.
    assert_eq!(grid["problems"][0]["lower"], json!(-5.12), "{grid}");
    assert_eq!(grid["problems"][0]["upper"], json!(5.12), "{grid}");
    assert_eq!(grid["budget"], json!({}), "{grid}");
    type Edit = fn(&mut Value);
    let edits: &[(&str, &str, Edit)] = &[
        ("point_outside_the_box", "`best_x[0]` = 7 is outside", |r| {
            r["best_x"][0] = json!(7.0);
        }),
        ("params_not_the_grids", "`problem_params`", |r| {
            r["problem_params"]["dim"] = json!(4);
        }),
        ("optimizer_params_not_the_grids", "`params`", |r| {
            r["params"]["batch"] = json!(7);
        }),
        (
            "iterations_beyond_evaluations",
            "`iterations` = 1000000 exceeds `evaluations` = 500",
            |r| {
                r["iterations"] = json!(1_000_000);
            },
        ),
        (
            "stop_budget_with_half_spent",
            "`stop` = \"budget\" with `evaluations` = 250",
            |r| {
                // Forged consistently: the trace cut to the first 250 evaluations.
                let trace: Vec<Value> = r["trace"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .filter(|t| t["eval"].as_u64().unwrap() <= 250)
                    .cloned()
                    .collect();
                r["best_f"] = trace.last().unwrap()["best"].clone();
                r["trace"] = Value::Array(trace);
                r["evaluations"] = json!(250);
                r["iterations"] = json!(3);
            },
        ),
        (
            "stop_optimizer_at_the_budget",
            "`stop` = \"optimizer\"",
            |r| {
                r["stop"] = json!("optimizer");
            },
        ),
        ("stop_failed_of_an_ok_run", "`stop` = \"failed\"", |r| {
            r["stop"] = json!("failed");
        }),
        ("negative_seconds", "`seconds` = -5", |r| {
            r["seconds"] = json!(-5.0);
        }),
    ];
    for (name, field, edit) in edits {
        let dir = copy(&good, tmp.path(), name);
        edit_line(&dir, 2, edit);
        let d = dir.to_str().unwrap();
        refused_at(
            &optbench(&["report", d]),
            2,
            field,
            &format!("{name}: report"),
        );
        refused_at(
            &optbench(&["validate", d]),
            2,
            field,
            &format!("{name}: validate"),
        );
        let toml = dir.join("experiment.toml");
        let resume = optbench(&["run", toml.to_str().unwrap(), "--out", d, "--resume"]);
        refused_at(&resume, 2, field, &format!("{name}: --resume"));
    }
    // The untouched directory passes all three.
    let d = good.to_str().unwrap();
    ok(&optbench(&["report", d]));
    ok(&optbench(&["validate", d]));
    let toml = good.join("experiment.toml");
    ok(&optbench(&[
        "run",
        toml.to_str().unwrap(),
        "--out",
        d,
        "--resume",
    ]));
}

/// The number after `key` in `text` (up to the next blank, `)` or `,`).
fn number_after(text: &str, key: &str) -> f64 {
    let at = text
        .find(key)
        .unwrap_or_else(|| panic!("no `{key}` in {text}"))
        + key.len();
    let end = text[at..]
        .find([' ', ')', ','])
        .map_or(text.len(), |e| at + e);
    text[at..end].parse().unwrap()
}

/// Item 12: a best value lowered by hand, with its trace, is refused by `validate`.
#[test]
fn validate_refuses_a_best_value_the_problem_does_not_give_naming_the_line() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sphere(tmp.path(), "lowered");
    let records = lines(&dir.join("results.jsonl"));
    let x: Vec<f64> = serde_json::from_value(records[0]["best_x"].clone()).unwrap();
    // Sphere's closed form at the stored point.
    let f: f64 = x.iter().map(|v| v * v).sum();
    edit_line(&dir, 1, |r| {
        r["best_f"] = json!(1e-12);
        let last = r["trace"].as_array().unwrap().len() - 1;
        r["trace"][last]["best"] = json!(1e-12);
    });
    // The record passes the checks that need no problem code ...
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    // ... and validate, which evaluates the problem, refuses it.
    let out = optbench(&["validate", dir.to_str().unwrap()]);
    refused_at(&out, 1, "`best_f` = 0.000000000001", "validate");
    let err = fails(&out);
    let given = number_after(&err, "f(best_x) = ");
    assert!(
        (given - f).abs() <= 1e-12 * f.max(1.0),
        "{given} vs {f}: {err}"
    );
    assert!(err.contains("delete the line"), "{err}");
}

/// The 1-based line of the sweep of `optimizer` in `dir/validation.jsonl`.
fn sweep_line_number(dir: &Path, optimizer: &str) -> usize {
    lines(&dir.join("validation.jsonl"))
        .iter()
        .position(|e| e["kind"] == "sweep" && e["source"]["optimizer"] == optimizer)
        .unwrap()
        + 1
}

/// The report's line of the sweep of `random` on the problem.
fn sweep_report_line(dir: &Path) -> String {
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    md.lines()
        .find(|l| l.starts_with("- `random` on `sphere?dim=3` (best run"))
        .unwrap_or_else(|| panic!("no sweep line: {md}"))
        .to_owned()
}

/// Item 13: a sweep whose curves were raised above f(x*) with every verdict set to
/// "validated" (consistent with its curves) is not believed by `validate`.
#[test]
fn validate_reevaluates_a_stored_sweep_forged_consistently_and_recomputes_it() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = sphere(tmp.path(), "forged");
    let real = sweep_report_line(&dir);
    // Random search's best of 500 points is far from the minimum: along some variable the
    // full curve (which holds x_j = 0) is lower.
    assert!(!real.contains("all 3 variables validated"), "{real}");
    let path = dir.join("validation.jsonl");
    let mut entries = lines(&path);
    let at = sweep_line_number(&dir, "random");
    let e = &mut entries[at - 1];
    let s = &mut e["outcome"]["done"];
    let f = s["f"].as_f64().unwrap();
    for v in s["variables"].as_array_mut().unwrap() {
        let xj = v["at"].clone();
        for curve in ["full", "zoom"] {
            for p in v[curve]["points"].as_array_mut().unwrap() {
                if p[0] != xj {
                    let raised = p[1].as_f64().unwrap().max(f + 1.0);
                    p[1] = json!(raised);
                }
            }
            v[curve]["min"] = json!([xj, f]);
        }
        v["verdict"] = json!("validated");
    }
    write_lines(&path, &entries);
    // Consistent: the report (which runs no problem code) shows it as it is stored.
    ok(&optbench(&["report", dir.to_str().unwrap()]));
    assert!(sweep_report_line(&dir).contains("all 3 variables validated"));
    // validate re-evaluates it, names the file and line, and recomputes it.
    let out = optbench(&["validate", dir.to_str().unwrap()]);
    let err = ok(&out);
    let named = format!("validation.jsonl:{at}: the stored sweep of `random` on `sphere?dim=3`");
    assert!(err.contains(&named), "{err}");
    assert!(err.contains("the problem gives"), "{err}");
    assert_eq!(sweep_report_line(&dir), real);
    // Nothing forged: nothing said, everything reused.
    let again = ok(&optbench(&["validate", dir.to_str().unwrap()]));
    assert!(!again.contains("stored sweep"), "{again}");
}

/// Item 14: the report of a 2 x 2 x 40 grid of which one cell's 40 runs are in the
/// results (what a killed run leaves) says that 120 runs are missing, in every output.
#[test]
fn a_report_with_runs_of_the_grid_missing_says_how_many_in_every_output() {
    let tmp = tempfile::tempdir().unwrap();
    let text = "name = \"partial\"\nseed = 1\nrepetitions = 40\n[budget]\nevaluations = 20\n\
                [[problems]]\nid = \"sphere\"\ndim = 2\n[[problems]]\nid = \"rastrigin\"\ndim = 2\n\
                [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n";
    let file = common::experiment(tmp.path(), "partial.toml", text);
    let out = tmp.path().join("out");
    ok(&optbench(&[
        "run",
        &file,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]));
    let d = out.to_str().unwrap();
    // Complete: no mark.
    let summary = common::json_file(&out, "summary.json");
    assert!(summary.get("partial").is_none(), "{summary}");
    // Keep the 40 runs of (sphere, random) only.
    let path = out.join("results.jsonl");
    let kept: Vec<Value> = lines(&path)
        .into_iter()
        .filter(|r| r["problem"] == "sphere?dim=2" && r["optimizer"] == "random")
        .collect();
    assert_eq!(kept.len(), 40);
    write_lines(&path, &kept);
    ok(&optbench(&["report", d]));
    let mark = "Partial results: 120 of the grid's 160 runs are missing";
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains(&format!("## {mark}")), "{md}");
    assert!(md.contains("`de on sphere?dim=2: 0 of 40`"), "{md}");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains(mark), "report.html");
    let summary = common::json_file(&out, "summary.json");
    let p = &summary["partial"];
    assert_eq!(
        (&p["grid_runs"], &p["runs"], &p["missing"]),
        (&json!(160), &json!(40), &json!(120)),
        "{p}"
    );
    assert_eq!(p["incomplete_cells"], 3, "{p}");
    // Resumed to completion, the mark is gone.
    ok(&optbench(&[
        "run", &file, "--quiet", "--out", d, "--resume",
    ]));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!md.contains("Partial results"), "{md}");
}

/// The only record of `dir`.
fn only_record(dir: &Path) -> Value {
    let records = lines(&dir.join("results.jsonl"));
    assert_eq!(records.len(), 1, "{records:?}");
    records[0].clone()
}

/// Item 15: a run failed by a limit is run again by `--resume` once the limit is raised,
/// and only then.
#[test]
fn resume_runs_again_what_failed_by_a_limit_once_the_limit_is_raised() {
    let tmp = tempfile::tempdir().unwrap();
    // The memory limit: a 1000-D DE population (15,000 points, 360 MB) and 1 MiB.
    let out = tmp.path().join("memory");
    let small = [("OPTBENCH_MAX_RUN_MEMORY", "1MiB")];
    let run = |env: &[(&str, &str)], extra: &[&str]| {
        run_with(&out, "sphere?dim=1000", &["de"], "1", "10", extra, env)
    };
    let first = run(&small, &[]);
    assert_eq!(first.status.code(), Some(3), "{}", fails(&first));
    let r = only_record(&out);
    assert_eq!(r["status"], "failed");
    assert_eq!(r["limit"]["memory"]["limit"], json!(1 << 20), "{r}");
    assert!(
        r["message"]
            .as_str()
            .unwrap()
            .contains("`--resume` with the limit raised"),
        "{r}"
    );
    // Not raised: nothing to run again, still failed, and the note says how.
    let same = run(&small, &["--resume"]);
    assert_eq!(same.status.code(), Some(3));
    let err = String::from_utf8_lossy(&same.stderr);
    assert!(err.contains("(0 now, 1 resumed, 0 failed)"), "{err}");
    assert!(
        err.contains("`--resume` with the limit raised runs them again"),
        "{err}"
    );
    // Raised (the default 2 GiB): run again, and it succeeds.
    let raised = run(&[], &["--resume"]);
    let err = ok(&raised);
    assert!(err.contains("(1 now, 0 resumed, 0 failed)"), "{err}");
    assert!(
        err.contains("1 runs that had failed by a resource limit ran again"),
        "{err}"
    );
    let r = only_record(&out);
    assert_eq!(
        (&r["status"], &r["evaluations"]),
        (&json!("ok"), &json!(10))
    );
    assert!(r.get("limit").is_none(), "{r}");

    // The time limit: 1 ns, past after the first generation.
    let out = tmp.path().join("seconds");
    let run = |extra: &[&str]| run_with(&out, "sphere?dim=2", &["random"], "1", "500", extra, &[]);
    let first = run(&["--max-run-seconds", "0.000000001"]);
    assert_eq!(first.status.code(), Some(3), "{}", fails(&first));
    let r = only_record(&out);
    assert_eq!(r["limit"], json!({"seconds": {"limit": 1e-9}}), "{r}");
    let same = run(&["--max-run-seconds", "0.000000001", "--resume"]);
    assert_eq!(same.status.code(), Some(3));
    // No limit at all is a raised limit.
    ok(&run(&["--resume"]));
    assert_eq!(only_record(&out)["status"], "ok");
}

/// Item 16: DE's state within the memory limit (set to 1000 TiB) but beyond any
/// machine's address space (218 TiB: 3 generations of 10^8 points of 10^5 variables)
/// fails its run with the reason; the random search beside it runs; the process exits 3.
#[test]
fn a_state_the_machine_cannot_allocate_fails_its_run_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("huge");
    let run = run_with(
        &out,
        "sphere?dim=100000",
        &["de?popsize=1000", "random"],
        "1",
        "10",
        &[],
        &[("OPTBENCH_MAX_RUN_MEMORY", "1000TiB")],
    );
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(3), "{err}");
    assert!(!err.contains("memory allocation of"), "{err}");
    let records = lines(&out.join("results.jsonl"));
    let de = records
        .iter()
        .find(|r| r["optimizer"] == "de?popsize=1000")
        .unwrap();
    assert_eq!(de["status"], "failed", "{de}");
    let msg = de["message"].as_str().unwrap();
    assert!(msg.contains("the machine could not allocate it"), "{msg}");
    assert!(
        msg.starts_with("de: a population of 100000000 points"),
        "{msg}"
    );
    let random = records.iter().find(|r| r["optimizer"] == "random").unwrap();
    assert_eq!(
        (&random["status"], &random["evaluations"]),
        (&json!("ok"), &json!(10))
    );
}
