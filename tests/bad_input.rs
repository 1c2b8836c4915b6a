//! Bad experiment files and options: one line on stderr naming the key, a non-zero exit,
//! and no panic trace.

mod common;
use common::*;

const GOOD: &str = r#"
seed = 1
repetitions = 2
[budget]
evaluations = 100
[[problems]]
id = "sphere"
dim = 3
[[optimizers]]
id = "random"
"#;

/// Runs `GOOD` with `from` replaced by `to` and returns the error line.
fn error_of(from: &str, to: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let text = GOOD.replace(from, to);
    assert_ne!(text, GOOD, "the replacement must change the file");
    let file = experiment(dir.path(), "bad.toml", &text);
    let o = optbench(&[
        "run",
        &file,
        "--quiet",
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("bad.toml"), "does not name the file: {err}");
    err
}

#[test]
fn the_good_file_runs() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "good.toml", GOOD);
    let o = optbench(&[
        "run",
        &file,
        "--quiet",
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn unknown_optimizer_lists_the_allowed_ones() {
    let e = error_of("id = \"random\"", "id = \"simulated_annealing\"");
    assert!(
        e.contains("optimizers[0]") && e.contains("simulated_annealing"),
        "{e}"
    );
    assert!(e.contains("allowed:") && e.contains("random"), "{e}");
}

#[test]
fn unknown_top_level_key() {
    let e = error_of("repetitions = 2", "repetitions = 2\nrepetitons = 3");
    assert!(e.contains("repetitons"), "{e}");
}

#[test]
fn unknown_parameter_names_it_and_the_allowed_ones() {
    let e = error_of("dim = 3", "dim = 3\ndimension = 4");
    assert!(
        e.contains("problems[0]") && e.contains("`dimension`") && e.contains("allowed: dim"),
        "{e}"
    );
}

#[test]
fn negative_budget() {
    let e = error_of("evaluations = 100", "evaluations = -100");
    assert!(e.contains("budget.evaluations"), "{e}");
}

#[test]
fn zero_budget() {
    let e = error_of("evaluations = 100", "evaluations = 0");
    assert!(e.contains("budget.evaluations"), "{e}");
}

#[test]
fn lower_not_below_upper() {
    let e = error_of("dim = 3", "dim = 3\nlower = [0, 1, 0]\nupper = [1, 1, 1]");
    assert!(e.contains("lower") && e.contains("variable 1"), "{e}");
}

#[test]
fn non_numeric_value() {
    let e = error_of("dim = 3", "dim = \"three\"");
    assert!(e.contains("`dim`") && e.contains("usize"), "{e}");
    let e = error_of("repetitions = 2", "repetitions = \"two\"");
    assert!(e.contains("repetitions"), "{e}");
}

#[test]
fn toml_syntax_error_gives_the_line() {
    let e = error_of("dim = 3", "dim = = 3");
    assert!(e.contains("line 8"), "{e}");
}

#[test]
fn missing_file_is_named() {
    let o = optbench(&["run", "/nonexistent/x.toml"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("/nonexistent/x.toml"), "{err}");
}

#[test]
fn eval_checks_the_dimension_and_prints_the_value() {
    let o = optbench(&["eval", "sphere?dim=3", "--at", "1,2"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("3 variables"));
    let o = optbench(&["eval", "sphere?dim=3", "--at", "1,-2,3"]);
    assert!(o.status.success());
    assert_eq!(String::from_utf8_lossy(&o.stdout).trim(), "14");
}

#[test]
fn views_name_known_optimizers_once_with_valid_budgets() {
    let view = |body: &str| format!("id = \"random\"\n[[views]]\n{body}");
    let e = error_of(
        "id = \"random\"",
        &view("name = \"a\"\noptimizers = [\"cmaes\"]"),
    );
    assert!(
        e.contains("views[0].optimizers: `cmaes` is not an [[optimizers]] label (known: random)"),
        "{e}"
    );
    let e = error_of(
        "id = \"random\"",
        &view(
            "name = \"a\"\noptimizers = [\"random\"]\n[[views]]\nname = \"a\"\noptimizers = [\"random\"]",
        ),
    );
    assert!(e.contains("views[1].name: `a` is used twice"), "{e}");
    let e = error_of(
        "id = \"random\"",
        &view("name = \"a\"\noptimizers = [\"random\"]\nbudget = { evaluations = 0 }"),
    );
    assert!(
        e.contains("views[0].budget.evaluations = 0: must be >= 1"),
        "{e}"
    );
    let e = error_of(
        "id = \"random\"",
        &view("name = \"a b\"\noptimizers = [\"random\"]"),
    );
    assert!(e.contains("views[0].name = \"a b\""), "{e}");
    // A view's budget is in evaluations per run; per-dimension scaling is `[budget]`'s.
    let e = error_of(
        "id = \"random\"",
        &view("name = \"a\"\noptimizers = [\"random\"]\nbudget = { evaluations_per_dim = 5 }"),
    );
    assert!(
        e.contains("views[0].budget.evaluations_per_dim: a view's budget takes `evaluations`"),
        "{e}"
    );
    let e = error_of(
        "id = \"random\"",
        &view("name = \"a\"\noptimizers = [\"random\"]\nbudget = { iterations = 5 }"),
    );
    assert!(e.contains("views[0].budget.evaluations: required"), "{e}");
}

#[test]
fn sweep_settings_name_the_key_and_what_is_allowed() {
    let sweep = |body: &str| format!("id = \"random\"\n[report.sweep]\n{body}");
    let e = error_of("id = \"random\"", &sweep("zom = 0.1"));
    assert!(e.contains("report.sweep") && e.contains("zom"), "{e}");
    let e = error_of("id = \"random\"", &sweep("zoom = 0.0"));
    assert!(e.contains("`zoom` = 0: a fraction in (0, 1]"), "{e}");
    let e = error_of("id = \"random\"", &sweep("zoom = 1.5"));
    assert!(e.contains("`zoom` = 1.5"), "{e}");
    let e = error_of("id = \"random\"", &sweep("points = 1"));
    assert!(e.contains("`points` = 1: an integer from 2"), "{e}");
    let e = error_of("id = \"random\"", &sweep("window = 2.0"));
    assert!(e.contains("`window` = 2"), "{e}");
    let e = error_of("id = \"random\"", &sweep("rel_tol = -1e-3"));
    assert!(e.contains("`rel_tol` = -0.001"), "{e}");
    let e = error_of("id = \"random\"", &sweep("zoom = \"wide\""));
    assert!(e.contains("report.sweep.zoom"), "{e}");
}

#[test]
fn holm_family_names_the_key_and_the_allowed_values() {
    let e = error_of(
        "id = \"random\"",
        "id = \"random\"\n[report]\nholm_family = \"global\"",
    );
    assert!(
        e.contains("report.holm_family") && e.contains("`problem` or `report`"),
        "{e}"
    );
    let e = error_of(
        "id = \"random\"",
        "id = \"random\"\n[report]\nholm_family = 2",
    );
    assert!(e.contains("report.holm_family"), "{e}");
}

/// A quick experiment's errors name the command line: a missing setting by its flag (the
/// library names the `Quick` field), any other error in the file `<command line>`.
#[test]
fn a_quick_experiment_names_its_flags() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let quick = |drop: &str| {
        let mut args = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
        for (flag, value) in [
            ("--problem", "sphere?dim=2"),
            ("--optimizer", "random"),
            ("--reps", "2"),
            ("--evals", "10"),
        ] {
            if flag != drop {
                args.extend([flag, value]);
            }
        }
        let o = optbench(&args);
        assert_eq!(o.status.code(), Some(1), "without {drop}");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    for flag in ["--problem", "--optimizer", "--reps", "--evals"] {
        assert_eq!(
            quick(flag),
            format!("error: <command line>: {flag} is required without an experiment file\n")
        );
    }
    let o = optbench(&[
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "10",
        "--iterations",
        "0",
    ]);
    let e = fails(&o);
    assert_eq!(
        e,
        "error: <command line>: budget.iterations = 0: must be >= 1, or left out\n"
    );
}

/// The command line's short forms, refused by the library in its own terms ("0 threads",
/// "not key=value", "not ID=KIND:COMMAND"), read as the flag they came from.
#[test]
fn bad_short_forms_name_their_flags() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "run",
            "--quiet",
            "--problem",
            "sphere?dim=2",
            "--optimizer",
            "random",
            "--reps",
            "1",
            "--evals",
            "10",
        ];
        args.extend(extra);
        fails(&optbench(&args))
    };
    assert_eq!(
        run(&["--threads", "0"]),
        "error: <command line>: --threads 0: must be from 1 to 256\n"
    );
    assert_eq!(
        run(&["--plugin", "x=solver:run"]),
        "error: <command line>: --plugin \"x=solver:run\": write ID=KIND:COMMAND ARGS..., \
         KIND optimizer or problem, e.g. --plugin 'js-es=optimizer:node \
         plugins/js/one_plus_one.mjs'\n"
    );
    assert_eq!(
        fails(&optbench(&[
            "plugin", "check", "--param", "sigma", "--", "true"
        ])),
        "error: <command line>: --param \"sigma\": write key=value\n"
    );
}
