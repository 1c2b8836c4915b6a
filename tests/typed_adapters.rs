//! The pymoo, Optuna and cmaes adapters (python/optbench_plugin/adapters/) through
//! optbench: `plugin check` with typed variables (the check problem with the integer or
//! categorical variables and the constraint each serves), and end-to-end experiments on
//! small typed problems: integer variables with a constraint (tests/plugins/
//! typed_problem.py, constrained optimum 1.0 worked by hand there), two objectives
//! (bbob-biobj f1, sphere/sphere), integer variables (bbob-mixint f1), reproducible at 1
//! and 2 threads. The Python is `OPTBENCH_PLUGINS_PYTHON`, else `.venv/plugins` (made by
//! `.ci/run`); without pymoo, optuna and cmaes there, each test is skipped with the
//! reason printed.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const B: &str = env!("CARGO_BIN_EXE_optbench");

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The plugin venv's Python, if it imports the three libraries.
fn adapters_python() -> Option<PathBuf> {
    let python = std::env::var_os("OPTBENCH_PLUGINS_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join(".venv/plugins/bin/python"));
    let ok = Command::new(&python)
        .args(["-c", "import pymoo, optuna, cmaes"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!(
            "skipped: no .venv/plugins with pymoo, optuna and cmaes (OPTBENCH_PLUGINS_PYTHON \
             unset; .ci/run installs them: pip install './python[all]')"
        );
    }
    ok.then_some(python)
}

fn check(python: &Path, module: &str, params: &[&str]) -> String {
    let mut cmd = Command::new(B);
    cmd.args(["plugin", "check", "--evaluations", "100"]);
    for p in params {
        cmd.args(["--param", p]);
    }
    let out = cmd
        .arg("--")
        .arg(python)
        .args(["-m", &format!("optbench_plugin.adapters.{module}")])
        .env("PYTHONPATH", repo().join("python"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(0), "{module} {params:?}: {stdout}");
    stdout
}

#[test]
fn plugin_check_passes_each_typed_adapter_on_its_typed_problem() {
    let Some(python) = adapters_python() else {
        return;
    };
    for (module, params, typed) in [
        ("pymoo", &[][..], "2 integer variables, 1 constraint"),
        (
            "pymoo",
            &["algorithm=\"CMAES\""][..],
            "2 integer variables, 1 constraint",
        ),
        (
            "optuna",
            &[][..],
            "1 integer variable, 1 categorical variable, 1 constraint",
        ),
        (
            "optuna",
            &[
                "sampler=\"NSGAIISampler\"",
                "options={\"population_size\": 10}",
            ][..],
            "1 integer variable, 1 categorical variable, 1 constraint",
        ),
        ("cmaes", &[][..], "2 integer variables"),
    ] {
        let out = check(&python, module, params);
        let label = format!("{module} {params:?}: {out}");
        for line in [
            format!("pass  typed problem ({typed}), seed 1: 100 evaluations"),
            format!("pass  typed problem ({typed}), seed 1 again: the same trace"),
            "pass  seed 1 again, reused process: the same trace".into(),
            "pass  seed 2: another trace".into(),
            "pass  seed 1, plain JSON (no optional feature): the same trace".into(),
        ] {
            assert!(out.contains(&line), "missing {line:?} in {label}");
        }
    }
}

fn run(file: &Path, out: &Path, threads: &str) -> Vec<Value> {
    let output: Output = Command::new(B)
        .arg("run")
        .arg(file)
        .args(["--quiet", "--threads", threads, "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let mut recs: Vec<Value> = std::fs::read_to_string(out.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    for r in &mut recs {
        r.as_object_mut().unwrap().remove("seconds");
    }
    recs.sort_by_key(|r| {
        (
            r["problem"].to_string(),
            r["optimizer"].to_string(),
            r["rep"].as_u64(),
        )
    });
    recs
}

/// An experiment of the three adapters (and random search) on the integer + constraint
/// external problem, bbob-biobj f1 2-D and bbob-mixint f1 5-D. An optimiser that does
/// not serve a problem's form is refused, so each problem gets its own experiment file.
fn experiment(
    python: &Path,
    dir: &Path,
    name: &str,
    problem: &str,
    optimizers: &[(&str, &str, &str)],
) -> PathBuf {
    let python_path = repo().join("python");
    let mut toml = format!(
        "name = \"{name}\"\nseed = 3\nrepetitions = 2\n[budget]\nevaluations = 400\n{problem}\n\
         [[optimizers]]\nid = \"random\"\n"
    );
    for (id, module, params) in optimizers {
        toml.push_str(&format!(
            "[[optimizers]]\nid = \"{id}\"\n{params}\n[plugins.{id}]\nkind = \"optimizer\"\n\
             reuse = true\ncommand = [{python:?}, \"-m\", \"optbench_plugin.adapters.{module}\"]\n\
             env = {{ PYTHONPATH = {python_path:?} }}\n"
        ));
    }
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, toml).unwrap();
    file
}

/// Runs `file` at 1 and 2 threads: the records, equal at both.
fn reproducible_records(dir: &Path, file: &Path) -> Vec<Value> {
    let one = run(file, &dir.join("t1"), "1");
    assert_eq!(
        one,
        run(file, &dir.join("t2"), "2"),
        "records differ between 1 and 2 threads"
    );
    for r in &one {
        assert_eq!(r["status"], "ok", "{r}");
        assert_eq!(r["evaluations"], 400, "{r}");
    }
    one
}

/// Whether record `r` is of optimiser `id` (its label is `id[?k=v&...]`).
fn of(r: &Value, id: &str) -> bool {
    let label = r["optimizer"].as_str().unwrap();
    label == id || label.starts_with(&format!("{id}?"))
}

fn best_x(r: &Value) -> Vec<f64> {
    serde_json::from_value(r["best_x"].clone()).unwrap()
}

#[test]
fn the_typed_adapters_solve_an_integer_constrained_external_problem() {
    let Some(python) = adapters_python() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let script = repo().join("tests/plugins/typed_problem.py");
    let problem = format!(
        "[[problems]]\nid = \"typed\"\n[plugins.typed]\nkind = \"problem\"\n\
         command = [\"python3\", {script:?}]\nenv = {{ PYTHONPATH = {:?} }}\n",
        repo().join("python")
    );
    let file = experiment(
        &python,
        dir.path(),
        "typed",
        &problem,
        &[
            ("py-ga", "pymoo", "algorithm = \"GA\"\npop_size = 20"),
            ("py-tpe", "optuna", "sampler = \"TPESampler\""),
        ],
    );
    let recs = reproducible_records(dir.path(), &file);
    assert_eq!(recs.len(), 6);
    for r in &recs {
        // The constrained optimum is 1.0 at (2, 2, 0) and (1, 3, 0) (typed_problem.py); the
        // continuous x2 leaves a small excess.
        let best = r["best_f"].as_f64().unwrap();
        assert!((1.0..1.05).contains(&best), "{r}");
        let x = best_x(r);
        assert!(x[0].fract() == 0.0 && x[1].fract() == 0.0, "{x:?}");
        assert!(4.0 - x[0] - x[1] <= 0.0, "{x:?}");
        assert_eq!(r["form"]["score"], "best_feasible", "{r}");
    }
    let config = |id: &str| {
        recs.iter()
            .find(|r| of(r, id))
            .map(|r| r["plugin"]["config"].clone())
            .unwrap()
    };
    assert_eq!(
        config("py-ga")["integer"]["by"],
        "repair IntegerRounding",
        "{}",
        config("py-ga")
    );
    // x0 integer in [-3, 3], x2 continuous in [-2, 2] (typed_problem.py)
    let distributions = &config("py-tpe")["distributions"];
    assert_eq!(distributions["x0"]["name"], "IntDistribution");
    assert_eq!(distributions["x0"]["attributes"]["low"], -3);
    assert_eq!(distributions["x0"]["attributes"]["high"], 3);
    assert_eq!(distributions["x2"]["name"], "FloatDistribution");
    assert_eq!(distributions["x2"]["attributes"]["high"], 2.0);
}

#[test]
fn pymoo_and_optuna_serve_two_objectives_and_cmaes_integer_variables() {
    let Some(python) = adapters_python() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let biobj = "[[problems]]\nid = \"bbob-biobj\"\nfunction = 1\ndim = 2\ninstance = 1\n";
    let file = experiment(
        &python,
        dir.path(),
        "biobj",
        biobj,
        &[
            ("py-nsga2", "pymoo", "pop_size = 20"),
            ("py-sms", "pymoo", "algorithm = \"SMSEMOA\"\npop_size = 20"),
            (
                "optuna-nsga2",
                "optuna",
                "sampler = \"NSGAIISampler\"\noptions = { population_size = 20 }",
            ),
        ],
    );
    let recs = reproducible_records(&dir.path().join("biobj"), &file);
    assert_eq!(recs.len(), 8);
    let gap = |id: &str| -> f64 {
        recs.iter()
            .filter(|r| of(r, id))
            .map(|r| {
                assert_eq!(r["form"]["score"], "hypervolume_gap", "{r}");
                r["best_f"].as_f64().unwrap()
            })
            .fold(f64::INFINITY, f64::min)
    };
    // pymoo's NSGA-II and SMS-EMOA (SBX and polynomial mutation) on sphere/sphere reach a
    // smaller gap than uniform sampling of the same 400 points. Optuna's NSGA-II
    // (uniform crossover, mutation by resampling a coordinate) need not: measured here
    // its best of 2 runs was 0.79 against random's 0.48; its runs equal Optuna's own
    // study.optimize (python/tests/test_typed_adapters.py), so only its finite gap and
    // its two directions are checked.
    for id in ["py-nsga2", "py-sms"] {
        assert!(
            gap(id) < gap("random"),
            "{id}: {} vs random {}",
            gap(id),
            gap("random")
        );
    }
    assert!(gap("optuna-nsga2").is_finite());
    let optuna = recs.iter().find(|r| of(r, "optuna-nsga2")).unwrap();
    assert_eq!(
        optuna["plugin"]["config"]["directions"],
        serde_json::json!(["minimize", "minimize"])
    );
    let mixint = "[[problems]]\nid = \"bbob-mixint\"\nfunction = 1\ndim = 5\ninstance = 1\n";
    let file = experiment(
        &python,
        dir.path(),
        "mixint",
        mixint,
        &[
            ("py-cmawm", "cmaes", ""),
            ("py-pymoo-int", "pymoo", "pop_size = 20"),
        ],
    );
    let recs = reproducible_records(&dir.path().join("mixint"), &file);
    assert_eq!(recs.len(), 6);
    let cmawm: Vec<&Value> = recs.iter().filter(|r| of(r, "py-cmawm")).collect();
    assert_eq!(cmawm.len(), 2);
    for r in cmawm {
        assert_eq!(r["plugin"]["config"]["class"], "cmaes.CMAwM", "{r}");
        // bbob-mixint 5-D: the first four variables integer, the last continuous.
        let x = best_x(r);
        assert!(x[..4].iter().all(|v| v.fract() == 0.0), "{x:?}");
    }
}
