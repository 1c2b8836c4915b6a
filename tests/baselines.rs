//! `experiments/baselines.toml` and `experiments/baselines-functions.toml`: both
//! hold the same optimisers (the paper's presets among them) at the budget of their suite, and the claim of the first,
//! cheaply: on the paper's scenario 2 at its fair budget of 76,200 evaluations, a standard
//! DE (SciPy's defaults) ends below the paper's optimisers with the paper's settings.
//!
//! The references are the paper's figures as the issue quotes them: medians 0.08050 for
//! COA and 0.08082 for GA at 76,200 evaluations. The 30 repetitions of baselines.toml gave
//! DE a median of 0.08036 (worst run 0.08036), coa@paper 0.08050 and ga@paper 0.08082, every
//! DE run below every COA and GA run; seven repetitions keep the test to a few seconds.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::record::Status;
use std::path::Path;

/// The experiment file `name` of `experiments/`, loaded with the built-in registry.
fn load(name: &str) -> Experiment {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("experiments")
        .join(name);
    Experiment::load(&path, &Registry::default()).unwrap()
}

/// The optimiser labels of `exp`, in file order.
fn labels(exp: &Experiment) -> Vec<&str> {
    exp.optimizers().iter().map(|o| o.label.as_str()).collect()
}

#[test]
fn both_files_hold_the_same_optimisers_at_their_suites_budget() {
    let paths = load("baselines.toml");
    let functions = load("baselines-functions.toml");
    // The budgets of paper.toml (ga@paper's 200 + 400 x 190) and functions.toml.
    assert_eq!(paths.budget().evaluations, 76_200);
    assert_eq!(functions.budget().evaluations, 20_000);
    assert_eq!(load("paper.toml").budget().evaluations, 76_200);
    assert_eq!(load("functions.toml").budget().evaluations, 20_000);
    let problems: Vec<&str> = paths.problems().iter().map(|p| p.label.as_str()).collect();
    assert_eq!(problems, ["path@s1", "path@s2", "path@s3"]);
    assert_eq!(
        functions.problems().len(),
        load("functions.toml").problems().len()
    );
    assert_eq!(labels(&paths), labels(&functions), "the same optimisers");
    for preset in ["coa@paper", "ga@paper", "random@paper", "cmaes@ipop"] {
        assert!(labels(&paths).contains(&preset), "{preset} missing");
    }
}

/// COA's median in the paper at 76,200 evaluations on scenario 2 (the issue's figure).
const PAPER_COA_MEDIAN: f64 = 0.08050;
/// GA's median in the paper at 76,200 evaluations on scenario 2 (the issue's figure).
const PAPER_GA_MEDIAN: f64 = 0.08082;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

#[test]
fn de_ends_below_coa_and_ga_at_the_papers_budget_on_scenario_2() {
    let dir = tempfile::tempdir().unwrap();
    let text = format!(
        r#"
out = {:?}
name = "baselines-claim"
seed = 2015
repetitions = 7
[budget]
evaluations = 76200
[[problems]]
id = "path@s2"
[[optimizers]]
id = "de"
[[optimizers]]
id = "coa@paper"
[[optimizers]]
id = "ga@paper"
"#,
        dir.path().to_str().unwrap()
    );
    let exp = Experiment::parse(&text, Path::new("claim.toml"), &Registry::default()).unwrap();
    let summary = optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap();
    let finals = |optimizer: &str| -> Vec<f64> {
        let v: Vec<f64> = summary
            .records
            .iter()
            .filter(|r| r.optimizer == optimizer)
            .map(|r| {
                assert_eq!(r.status, Status::Ok, "{optimizer}: {:?}", r.message);
                assert_eq!(r.evaluations, 76_200, "{optimizer}: equal budgets");
                r.best_f.unwrap()
            })
            .collect();
        assert_eq!(v.len(), 7, "{optimizer}: runs");
        v
    };
    let de = finals("de");
    let (coa, ga) = (median(finals("coa@paper")), median(finals("ga@paper")));
    let de_worst = de.iter().copied().fold(f64::MIN, f64::max);
    let de_median = median(de);
    // Measurably below the paper's figures: by at least 1e-4 below the lower of the two
    // (COA's), where DE's 30 runs in baselines.toml spread over
    // 3e-7 (sd).
    const { assert!(PAPER_COA_MEDIAN < PAPER_GA_MEDIAN) };
    assert!(
        de_median < PAPER_COA_MEDIAN - 1e-4,
        "DE's median {de_median} against the paper's {PAPER_COA_MEDIAN} (COA), {PAPER_GA_MEDIAN} (GA)"
    );
    // And below the medians of this framework's coa@paper and ga@paper, even in its worst run.
    assert!(
        de_worst < coa && de_worst < ga,
        "DE's worst run {de_worst} against the medians {coa} (coa@paper), {ga} (ga@paper)"
    );
}
