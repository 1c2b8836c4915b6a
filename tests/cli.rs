//! The CLI end to end: list, run (with the report at the end), report, eval, track.

mod common;
use common::*;

#[test]
fn list_shows_every_built_in_plugin_with_presets() {
    let o = optbench(&["list", "--json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ids = |k: &str| -> Vec<String> {
        v[k].as_array()
            .unwrap()
            .iter()
            .map(|p| p["id"].as_str().unwrap().to_owned())
            .collect()
    };
    let problems = ids("problems");
    for p in [
        "path",
        "sphere",
        "rastrigin",
        "rosenbrock",
        "michalewicz",
        "bent_cigar",
    ] {
        assert!(problems.contains(&p.to_owned()), "{p} not in {problems:?}");
    }
    let optimizers = ids("optimizers");
    for o in [
        "cmaes",
        "coa",
        "cuckoo_search",
        "de",
        "ga",
        "nelder_mead",
        "pso",
        "random",
    ] {
        assert!(
            optimizers.contains(&o.to_owned()),
            "{o} not in {optimizers:?}"
        );
    }
    let coa = &v["optimizers"][optimizers.iter().position(|o| o == "coa").unwrap()];
    assert_eq!(coa["presets"]["paper"]["eggs_min"], 10);
    assert_eq!(coa["presets"]["paper"]["eggs_max"], 15);
    assert_eq!(coa["defaults"]["motion_coeff"], 9.0);
}

#[test]
fn run_renders_the_report_and_report_rerenders_it_identically() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let out_s = out.to_str().unwrap();
    let o = optbench(&[
        "run",
        "--problem",
        "path@s2?nop=50",
        "--problem",
        "rastrigin?dim=3&instance=2",
        "--optimizer",
        "coa@paper",
        "--optimizer",
        "ga@paper",
        "--reps",
        "4",
        "--evals",
        "3000",
        "--quiet",
        "--out",
        out_s,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "results.jsonl",
        "experiment.toml",
        "report.md",
        "report.html",
        "summary.json",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let first = std::fs::read(out.join("report.md")).unwrap();
    let summary = std::fs::read(out.join("summary.json")).unwrap();
    std::fs::remove_file(out.join("report.md")).unwrap();
    let o = optbench(&["report", out_s]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(out.join("report.md")).unwrap(), first);
    assert_eq!(std::fs::read(out.join("summary.json")).unwrap(), summary);
    // The quality measures of the path problem are in every record.
    let text = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    let path_runs = text
        .lines()
        .filter(|l| l.contains("\"problem\":\"path@s2?nop=50\""));
    for l in path_runs {
        let r: serde_json::Value = serde_json::from_str(l).unwrap();
        assert!(r["quality"]["shortest_path_length"].as_f64().unwrap() > 0.079);
    }
}

#[test]
fn report_of_a_directory_without_results_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let o = optbench(&["report", dir.path().to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("experiment.toml"));
}

/// Scenario 1's straight segment, control points at the knots 1/4, 1/2, 3/4.
const STRAIGHT_S1: &str = "0.017,0.024,0.031,0.0285,0.047,0.0655";

#[test]
fn track_prints_the_verdict_and_honours_phi_d() {
    let o = optbench(&[
        "track",
        "path@s1",
        "--at",
        STRAIGHT_S1,
        "--phi-d",
        "0.08",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["check"], "smc_tracking");
    assert_eq!(v["passed"], true, "{v}");
    // The path is 0.0791 m long, tracked at 0.01 m/s (PAPER.md section 5).
    assert!((v["metrics"]["path_time"].as_f64().unwrap() - 7.912).abs() < 1e-3);
    let peak = v["metrics"]["peak_force"].as_f64().unwrap();
    assert!(peak < 20.0, "{peak}");
}

#[test]
fn track_of_a_problem_without_a_check_says_so() {
    let o = optbench(&["track", "sphere?dim=2", "--at", "0,0"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("no downstream check"));
    // A point of the wrong length: the CLI names its flag.
    let o = optbench(&["track", "sphere?dim=2", "--at", "0,0,0"]);
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("--at has 3 values; `sphere?dim=2` has 2 variables"),
        "{stderr}"
    );
}
