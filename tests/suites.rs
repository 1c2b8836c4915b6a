//! `[[suites]]` tables and `evaluations_per_dim` in experiment files: what they expand
//! to, the one-line errors naming file and key, and a resume that finds every run done.

use optbench::Registry;
use optbench::experiment::Experiment;
use std::path::Path;

const GOOD: &str = r#"
repetitions = 1
[budget]
evaluations_per_dim = 10
[[problems]]
id = "sphere"
dim = 4
[[suites]]
id = "bbob"
functions = [1, 24]
dimensions = [3, 2]
year = 2010
[[optimizers]]
id = "random"
"#;

fn parse(text: &str) -> optbench::Result<Experiment> {
    Experiment::parse(text, Path::new("s.toml"), &Registry::default())
}

/// The error of `GOOD` with `from` replaced by `to`: one line naming the file.
fn error_of(from: &str, to: &str) -> String {
    let text = GOOD.replace(from, to);
    assert_ne!(text, GOOD, "the replacement must change the file");
    let e = parse(&text).unwrap_err().to_string();
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(e.starts_with("s.toml: "), "{e}");
    e
}

#[test]
fn a_suite_expands_after_the_problems_in_cocos_order() {
    let exp = parse(GOOD).unwrap();
    // sphere, then 2 dimensions x 2 functions x 15 instances (2010: 1-15).
    assert_eq!(exp.problems().len(), 1 + 2 * 2 * 15);
    assert_eq!(exp.problems()[0].label, "sphere?dim=4");
    assert_eq!(exp.problems()[1].label, "bbob?dim=3&function=1&instance=1");
    assert_eq!(
        exp.problems()[16].label,
        "bbob?dim=3&function=24&instance=1"
    );
    assert_eq!(exp.problems()[31].label, "bbob?dim=2&function=1&instance=1");
    assert_eq!(
        exp.problems()[60].label,
        "bbob?dim=2&function=24&instance=15"
    );
    assert_eq!(exp.problems()[1].problem.id(), "bbob_f001_i01_d03");
    // 10 evaluations per variable; the largest is the experiment's budget.
    let budgets: Vec<u64> = [0, 1, 31]
        .map(|i| exp.budget_for(&exp.problems()[i]).evaluations)
        .into();
    assert_eq!(budgets, [40, 30, 20]);
    assert_eq!(exp.budget().evaluations, 40);
}

#[test]
fn the_2009_set_needs_three_repetitions() {
    let text = GOOD.replace("year = 2010", "year = 2009");
    let e = parse(&text).unwrap_err().to_string();
    assert!(
        e.contains("suites[0]") && e.contains("repetitions = 3"),
        "{e}"
    );
    let exp = parse(&text.replace("repetitions = 1", "repetitions = 3")).unwrap();
    assert_eq!(exp.problems().len(), 1 + 2 * 2 * 5);
    assert_eq!(exp.run_count(), 3 * (1 + 2 * 2 * 5));
}

#[test]
fn bad_suites_and_budgets_name_their_key() {
    let e = error_of("functions = [1, 24]", "functions = \"1-25\"");
    assert!(e.contains("suites[0]: functions: 25"), "{e}");
    let e = error_of("year = 2010", "year = 2011");
    assert!(e.contains("suites[0]: year = 2011"), "{e}");
    let e = error_of("year = 2010", "year = 2010\ninstances = 1");
    assert!(e.contains("not both"), "{e}");
    let e = error_of("id = \"bbob\"", "id = \"bbob-foo\"");
    assert!(e.contains("unknown suite; allowed: bbob"), "{e}");
    let e = error_of("dimensions = [3, 2]", "dimensions = [3.5]");
    assert!(e.contains("suites[0].dimensions"), "{e}");
    let e = error_of("dimensions = [3, 2]", "dimension = [3]");
    assert!(e.contains("dimension"), "{e}");
    let e = error_of("dimensions = [3, 2]", "dimensions = [2, 201]");
    assert!(e.contains("suites[0]") && e.contains("bbob?dim=201"), "{e}");
    let e = error_of("id = \"sphere\"\ndim = 4", "id = \"bbob\"\ndim = 2");
    assert!(e.contains("listed twice"), "{e}");
    let e = error_of("evaluations_per_dim = 10", "evaluations_per_dim = 0");
    assert!(e.contains("budget.evaluations_per_dim = 0"), "{e}");
    let e = error_of(
        "evaluations_per_dim = 10",
        "evaluations_per_dim = 10\nevaluations = 5",
    );
    assert!(e.contains("not both"), "{e}");
    let e = error_of("evaluations_per_dim = 10", "iterations = 5");
    assert!(e.contains("is required"), "{e}");
}

#[test]
fn a_suite_experiment_resumes_from_its_stored_file() {
    let dir = tempfile::tempdir().unwrap();
    let text = GOOD.replace("dimensions = [3, 2]", "dimensions = 2\nfunctions = \"3-4\"");
    let exp = parse(&text.replace("functions = [1, 24]\n", ""))
        .unwrap()
        .with_out(dir.path().join("out"));
    let first = optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap();
    assert_eq!(first.executed, 31);
    let evals: Vec<u64> = first.records.iter().map(|r| r.evaluations).collect();
    assert_eq!(evals[0], 40);
    assert!(evals[1..].iter().all(|&e| e == 20), "{evals:?}");
    // The stored experiment.toml parses back to the same grid, and a resume runs nothing.
    let stored = std::fs::read_to_string(exp.out().join("experiment.toml")).unwrap();
    let again = parse(&stored).unwrap().with_out(exp.out());
    let labels = |e: &Experiment| {
        e.problems()
            .iter()
            .map(|p| p.label.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(labels(&again), labels(&exp));
    let second = optbench::pipeline::run_records(
        &again,
        &optbench::pipeline::RunOptions::default().resume(true),
    )
    .unwrap();
    assert_eq!((second.executed, second.skipped), (0, 31));
}

#[test]
fn a_view_without_budget_scales_by_dimension_and_one_with_budget_does_not() {
    let views = "[[views]]\nname = \"scaled\"\noptimizers = [\"random\"]\n\
                 [[views]]\nname = \"fixed\"\noptimizers = [\"random\"]\n\
                 budget = { evaluations = 7, iterations = 3 }\n";
    let exp = parse(&format!("{GOOD}{views}")).unwrap();
    let budgets = |v: usize| -> Vec<u64> {
        [0, 1, 31]
            .map(|i| exp.views()[v].budget_for(&exp.problems()[i]).evaluations)
            .into()
    };
    // `scaled` runs at `[budget]`: 10 per variable of 4, 3 and 2 variables.
    assert_eq!(budgets(0), [40, 30, 20]);
    assert_eq!(budgets(1), [7, 7, 7]);
    assert_eq!(
        exp.views()[1].budget_for(&exp.problems()[0]).iterations,
        Some(3)
    );
    // 61 problems x 2 views of one optimiser x 1 repetition.
    assert_eq!(exp.run_count(), 122);
    // The views enter the fingerprint; without views the document has no `views` key.
    let plain = parse(GOOD).unwrap();
    assert_ne!(plain.fingerprint(), exp.fingerprint());
    let doc = |e: &Experiment| {
        optbench::fingerprint::Identity {
            seed: e.seed(),
            repetitions: e.repetitions(),
            budget: e.budget(),
            evaluations_per_dim: e.evaluations_per_dim(),
            downstream_every_run: e.downstream().every_run,
            problems: e.problems(),
            optimizers: e.optimizers(),
            inputs: e.inputs(),
            views: e.views(),
        }
        .document()
    };
    assert!(!doc(&plain).contains("\"views\""));
    assert!(doc(&exp).contains(
        r#""views":[{"budget":{"evaluations":40,"iterations":null},"name":"scaled","optimizers":["random"]},{"budget":{"evaluations":7,"iterations":3},"name":"fixed","optimizers":["random"]}]"#
    ));
}
