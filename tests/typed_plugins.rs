//! The typed protocol (docs/protocol.md, "Beyond one objective in a box") end to end with
//! small Python plugins of tests/plugins/: an external problem with integer variables and
//! a constraint run by random search; an external optimiser that declares integer
//! capability receives the domains in `start` and its constraint rows in `tell`, and is
//! refused without it; the requests of an old-style session are byte for byte those of
//! the build before the typed protocol (tests/fixtures/old_style_requests.txt). Skipped,
//! with the reason printed, where python3 is absent.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const B: &str = env!("CARGO_BIN_EXE_optbench");

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn have_python() -> bool {
    let ok = Command::new("python3")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("skipped: python3 is not installed (the typed test plugins need it)");
    }
    ok
}

fn run(file: &Path) -> Output {
    Command::new(B)
        .arg("run")
        .arg(file)
        .args(["--quiet", "--threads", "1"])
        .output()
        .unwrap()
}

/// The JSON lines of `path` (none when it does not exist).
fn json_lines(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn records(dir: &Path) -> Vec<Value> {
    json_lines(&dir.join("results.jsonl"))
}

/// A `[plugins.<id>]` table of a test plugin (`script` in tests/plugins), logging its
/// requests to `log`, with `env` added.
fn plugin(id: &str, kind: &str, script: &str, log: &Path, env: &str) -> String {
    let python_path = repo().join("python");
    let script = repo().join("tests/plugins").join(script);
    format!(
        "[plugins.{id}]\nkind = \"{kind}\"\ncommand = [\"python3\", {script:?}]\n\
         env = {{ PYTHONPATH = {python_path:?}, OPTBENCH_TEST_REQUESTS = {log:?}{env} }}\n"
    )
}

/// The integer + constraint problem (tests/plugins/typed_problem.py), whose constrained
/// optimum is 1.0 (worked by hand in the plugin's docstring), run by the built-in random
/// search and by the external typed optimiser declaring `serves`.
fn typed_experiment(dir: &Path, serves: &str, adapt: &str) -> PathBuf {
    let log = dir.join("requests.txt");
    let toml = format!(
        "name = \"typed\"\nseed = 7\nrepetitions = 2\nout = \"out\"\n[budget]\nevaluations = 400\n\
         [[problems]]\nid = \"typed\"\n\
         [[optimizers]]\nid = \"random\"\n\
         [[optimizers]]\nid = \"typed-random\"\n{adapt}\n{}{}",
        plugin(
            "typed",
            "problem",
            "typed_problem.py",
            &dir.join("problem.txt"),
            ""
        ),
        plugin(
            "typed-random",
            "optimizer",
            "typed_optimizer.py",
            &log,
            &format!(", TYPED_SERVES = \"{serves}\""),
        ),
    );
    let file = dir.join("typed.toml");
    std::fs::write(&file, toml).unwrap();
    file
}

/// The request lines in `path` of `type`.
fn requests(path: &Path, kind: &str) -> Vec<Value> {
    let mut all = json_lines(path);
    all.retain(|v| v["type"] == kind);
    all
}

#[test]
fn an_integer_constrained_external_problem_is_solved_by_random_search_and_a_typed_optimizer() {
    if !have_python() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = run(&typed_experiment(dir.path(), "integer,constraints", ""));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let recs = records(&dir.path().join("out"));
    assert_eq!(recs.len(), 4);
    for r in &recs {
        assert_eq!(r["status"], "ok", "{r}");
        // 400 uniform points over 7 x 6 integer cells find a feasible optimum cell
        // ((2, 2) or (1, 3): 2 of 42) with probability 1 - (40/42)^400 > 1 - 1e-8; the
        // continuous x2 leaves a small positive excess over the optimum 1.0.
        let best = r["best_f"].as_f64().unwrap();
        assert!((1.0..1.05).contains(&best), "{r}");
        let x: Vec<f64> = serde_json::from_value(r["best_x"].clone()).unwrap();
        assert!(x[0].fract() == 0.0 && x[1].fract() == 0.0, "{x:?}");
        assert!(4.0 - x[0] - x[1] <= 0.0, "{x:?}");
        let form = &r["form"];
        assert_eq!(form["score"], "best_feasible", "{r}");
        assert_eq!(form["constraint_evaluations"], 400, "{r}");
    }
    // The optimiser was started with the domains and the form, and told constraint rows.
    let log = dir.path().join("requests.txt");
    let starts = requests(&log, "start");
    assert_eq!(starts.len(), 2);
    for s in &starts {
        assert_eq!(
            s["domains"],
            serde_json::json!(["integer", "integer", "continuous"])
        );
        assert_eq!(
            s["form"],
            serde_json::json!({"objectives": 1, "constraints": 1, "noisy": false})
        );
    }
    let tells = requests(&log, "tell");
    assert!(!tells.is_empty());
    for t in &tells {
        let n = t["ids"].as_array().unwrap().len();
        // packed (the package takes it): one constraint value per point, 8 bytes each
        let packed = t["packed_constraints"].as_str().unwrap();
        assert_eq!(packed.len(), (n * 8).div_ceil(3) * 4, "{t}");
        assert!(t.get("objectives").is_none() && t.get("packed_objectives").is_none());
    }
}

#[test]
fn an_optimizer_without_integer_capability_is_refused_before_any_run_unless_relax_is_asked() {
    if !have_python() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = run(&typed_experiment(dir.path(), "constraints", ""));
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            "`typed-random` cannot serve problem `typed`, which has integer variables: the \
             optimiser does not serve it"
        ) && stderr.contains("adapt = [\"relax\"]"),
        "{stderr}"
    );
    assert!(!dir.path().join("out/results.jsonl").exists());
    assert!(requests(&dir.path().join("requests.txt"), "start").is_empty());
    // With `relax`, it runs; its points are not held to integers (the problem's are
    // scored as it computes them), and it still gets the domains it may ignore.
    let dir = tempfile::tempdir().unwrap();
    let out = run(&typed_experiment(
        dir.path(),
        "constraints",
        "adapt = [\"relax\"]",
    ));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let recs = records(&dir.path().join("out"));
    let relaxed: Vec<&Value> = recs
        .iter()
        .filter(|r| r["optimizer"] == "typed-random")
        .collect();
    assert_eq!(relaxed.len(), 2);
    for r in relaxed {
        assert_eq!(
            r["form"]["adaptations"],
            serde_json::json!(["relax"]),
            "{r}"
        );
    }
}

/// The old-style session: the stock fault.sh `good` optimiser on the 2-D sphere and the
/// typed problem with `typed = false` under random search, both logging their requests.
fn old_style_requests() -> String {
    let dir = tempfile::tempdir().unwrap();
    let script = repo().join("tests/plugins/fault.sh");
    let opt_log = dir.path().join("optimizer.txt");
    let prob_log = dir.path().join("problem.txt");
    let a = format!(
        "name = \"old-a\"\nseed = 5\nrepetitions = 1\nout = \"out-a\"\n[budget]\nevaluations = 6\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"good\"\n\
         [plugins.good]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"good\"]\n\
         env = {{ OPTBENCH_TEST_REQUESTS = {opt_log:?} }}\n"
    );
    let b = format!(
        "name = \"old-b\"\nseed = 5\nrepetitions = 1\nout = \"out-b\"\n[budget]\nevaluations = 3\n\
         [[problems]]\nid = \"typed\"\ntyped = false\n[[optimizers]]\nid = \"random\"\n{}",
        plugin("typed", "problem", "typed_problem.py", &prob_log, "")
    );
    for (name, toml) in [("a.toml", a), ("b.toml", b)] {
        let file = dir.path().join(name);
        std::fs::write(&file, toml).unwrap();
        let out = run(&file);
        assert!(out.status.success(), "{out:?}");
    }
    // The problem's requests of the run and the first of its postprocessing (the rest
    // are more of the same, and the fixture stays small).
    let problem: String = std::fs::read_to_string(&prob_log)
        .unwrap()
        .lines()
        .take(12)
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::read_to_string(&opt_log).unwrap() + &problem
}

#[test]
fn an_old_style_session_sends_the_bytes_it_sent_before_the_typed_protocol() {
    if !have_python() {
        return;
    }
    let got = old_style_requests();
    let golden = repo().join("tests/fixtures/old_style_requests.txt");
    if std::env::var_os("OPTBENCH_WRITE_OLD_STYLE").is_some() {
        std::fs::write(&golden, &got).unwrap();
    }
    let want = std::fs::read_to_string(&golden).unwrap();
    assert_eq!(got, want);
}

/// `optbench plugin check` of the typed optimiser serving `serves`, with `cheat` set.
fn check_typed(serves: &str, cheat: bool) -> Output {
    let mut cmd = Command::new(B);
    cmd.args(["plugin", "check", "--evaluations", "60", "--"])
        .arg("python3")
        .arg(repo().join("tests/plugins/typed_optimizer.py"))
        .env("PYTHONPATH", repo().join("python"))
        .env("TYPED_SERVES", serves)
        .env_remove("OPTBENCH_TEST_REQUESTS");
    if cheat {
        cmd.env("TYPED_CHEAT", "1");
    }
    cmd.output().unwrap()
}

#[test]
fn plugin_check_runs_a_typed_problem_when_the_plugin_serves_more_and_fails_a_false_claim() {
    if !have_python() {
        return;
    }
    let out = check_typed("integer,constraints", false);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains(
            "pass  typed problem (2 integer variables, 1 constraint), seed 1: 60 evaluations"
        ) && stdout.contains(
            "pass  typed problem (2 integer variables, 1 constraint), seed 1 again: the same trace"
        ),
        "{stdout}"
    );
    // A plugin that serves nothing more is not asked.
    let plain = check_typed("", false);
    let stdout = String::from_utf8_lossy(&plain.stdout);
    assert_eq!(plain.status.code(), Some(0), "{stdout}");
    assert!(!stdout.contains("typed problem"), "{stdout}");
    // Claiming integer variables and asking x + 0.5 there fails the check.
    let cheat = check_typed("integer", true);
    let stdout = String::from_utf8_lossy(&cheat.stdout);
    assert_eq!(cheat.status.code(), Some(3), "{stdout}");
    assert!(
        stdout.contains("FAIL  typed problem (2 integer variables), seed 1:")
            && stdout.contains("is not integral"),
        "{stdout}"
    );
}
