//! `experiments/path-typed.toml` (the paper's path problem with an integer number of
//! control points and the obstacles as constraints), at a reduced budget: it runs from
//! the experiment file with its parameters, reproduces at 1 and 2 threads, and every
//! run's best point is admissible, feasible and priced as `path` prices it.

mod common;
use common::*;
use optbench_core::Problem;
use optbench_problems::path::{PathParams, PathProblem};

#[test]
fn the_experiment_runs_reproduces_at_one_and_two_threads_and_scores_feasible_points() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/experiments/path-typed.toml"
    ))
    .unwrap();
    let small = text
        .replace("repetitions = 10", "repetitions = 2")
        .replace("evaluations = 20000", "evaluations = 3000");
    assert_ne!(small, text, "the replacements must apply");
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "path-typed.toml", &small);
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.path().join(format!("t{threads}"));
        ok(&optbench(&[
            "run",
            &file,
            "--threads",
            threads,
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ]));
        outputs.push(normalised_lines(&out.join("results.jsonl")));
    }
    // 2 problems x 2 optimisers x 2 repetitions.
    assert_eq!(outputs[0].len(), 8);
    assert_eq!(outputs[0], outputs[1]);
    for line in &outputs[0] {
        let r: serde_json::Value = serde_json::from_str(line).unwrap();
        let scenario = if r["problem"].as_str().unwrap().contains("s2") {
            "s2"
        } else {
            "s3"
        };
        let x: Vec<f64> = serde_json::from_value(r["best_x"].clone()).unwrap();
        let f = r["best_f"].as_f64().unwrap();
        assert_eq!(x.len(), 13, "{line}");
        // k: an integer in [1, 6], asked as such.
        let k = x[0];
        assert!(k.fract() == 0.0 && (1.0..=6.0).contains(&k), "{line}");
        let k = k as usize;
        // Feasible, and priced as `path` with n = k prices the k points used: no penalty
        // (OB = 0), the cost is the length.
        assert_eq!(r["form"]["least_violation"], 0.0, "{line}");
        let points = [&x[1..=k], &x[7..7 + k]].concat();
        let path = PathProblem::new(PathParams {
            n: k,
            ..PathParams::scenario(scenario)
        })
        .unwrap();
        let (parts, _) = path.cost_parts(&points).unwrap();
        assert_eq!(parts.ob, 0.0, "{line}");
        assert_eq!(path.evaluate(&points), f, "{line}");
        // No spline from start to goal is shorter than the straight segment, which
        // crosses an obstacle in both scenarios.
        let (s, g) = (path.scenario().start(), path.scenario().goal());
        assert!(f > (g[0] - s[0]).hypot(g[1] - s[1]), "{line}");
    }
}
