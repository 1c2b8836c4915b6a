//! The runner's guarantees, with plugins written for the test: panics are contained,
//! budgets are exact, non-finite values are counted, out-of-bounds asks fail the run.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::record::{Status, Stop};
use optbench_core::{Batch, Bounds, Error, Optimizer, Problem, Rng, Search};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A problem on [0, 1]^2: `x0 + x1`, NaN where `x0 < nan_below`, and a panic where
/// `x0 > panic_above`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct TrapParams {
    nan_below: f64,
    panic_above: Option<f64>,
}

struct Trap {
    p: TrapParams,
    bounds: Bounds,
}

impl Problem for Trap {
    fn id(&self) -> &str {
        "trap"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        if self.p.panic_above.is_some_and(|t| x[0] > t) {
            panic!("trap sprung at x0 = {}", x[0]);
        }
        if x[0] < self.p.nan_below {
            f64::NAN
        } else {
            x[0] + x[1]
        }
    }
}

/// Asks `batch` copies of a fixed point each generation, or a point outside the bounds.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct FixedParams {
    batch: usize,
    point: Vec<f64>,
    max_iter: Option<u64>,
}

impl Default for FixedParams {
    fn default() -> Self {
        FixedParams {
            batch: 7,
            point: vec![0.5, 0.5],
            max_iter: None,
        }
    }
}

struct Fixed(FixedParams);
struct FixedRun(FixedParams, u64);

impl Optimizer for Fixed {
    fn id(&self) -> &str {
        "fixed"
    }
    fn start(&self, _: &Bounds, _: &mut Rng) -> Box<dyn Search> {
        Box::new(FixedRun(self.0.clone(), 0))
    }
}

impl Search for FixedRun {
    fn ask(&mut self, _: &mut Rng, batch: &mut Batch) {
        if self.0.max_iter.is_some_and(|m| self.1 >= m) {
            return;
        }
        self.1 += 1;
        for i in 0..self.0.batch {
            // Later points are slightly better, so the trace records improvements.
            let mut p = self.0.point.clone();
            p[1] *= 1.0 - 1e-3 * (self.1 as f64 + i as f64 / 100.0);
            batch.push(&p);
        }
    }
    fn tell(&mut self, batch: &Batch, values: &[f64], _: &mut Rng) {
        assert_eq!(batch.len(), values.len());
    }
}

fn registry() -> Registry {
    let mut r = Registry::default();
    r.add_problem("trap", "test problem", vec![], |p: TrapParams| {
        Ok::<_, Error>(Trap {
            p,
            bounds: Bounds::uniform(2, 0.0, 1.0)?,
        })
    });
    r.add_optimizer("fixed", "test optimizer", vec![], |p: FixedParams| {
        Ok::<_, Error>(Fixed(p))
    });
    r
}

fn run(text: &str, out: &Path) -> optbench::runner::RunSummary {
    let text = format!("out = {:?}\n{text}", out.to_str().unwrap());
    let exp = Experiment::parse(&text, Path::new("test.toml"), &registry()).unwrap();
    optbench::pipeline::run_records(&exp, &optbench::pipeline::RunOptions::default().threads(2))
        .unwrap()
}

#[test]
fn a_panicking_plugin_fails_its_runs_and_the_others_complete() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        r#"
repetitions = 3
[budget]
evaluations = 50
[[problems]]
id = "trap"
panic_above = 0.9
[[problems]]
id = "trap"
[[optimizers]]
id = "fixed"
point = [0.95, 0.5]
"#,
        dir.path(),
    );
    assert_eq!(s.records.len(), 6);
    assert_eq!(s.failed, 3);
    for r in &s.records {
        if r.problem == "trap?panic_above=0.9" {
            assert_eq!((r.status, r.stop), (Status::Failed, Stop::Failed));
            let m = r.message.as_deref().unwrap();
            assert!(m.contains("trap sprung at x0 = 0.95"), "{m}");
        } else {
            assert_eq!(
                (r.status, r.stop, r.evaluations),
                (Status::Ok, Stop::Budget, 50)
            );
        }
    }
    // The results file holds every run, one line each.
    let text = std::fs::read_to_string(dir.path().join("results.jsonl")).unwrap();
    assert_eq!(text.lines().count(), 6);
}

#[test]
fn the_budget_is_exact_even_inside_a_generation() {
    let dir = tempfile::tempdir().unwrap();
    // 7 points a generation, 50 evaluations: 7 full generations (49) and one point of the
    // eighth; the last generation is not told.
    let s = run(
        "repetitions = 1\n[budget]\nevaluations = 50\n[[problems]]\nid = \"trap\"\n[[optimizers]]\nid = \"fixed\"\n",
        dir.path(),
    );
    let r = &s.records[0];
    assert_eq!((r.status, r.stop), (Status::Ok, Stop::Budget));
    assert_eq!(r.evaluations, 50);
    assert_eq!(r.iterations, 8);
    // The best is the 50th point: x0 + x1 = 0.5 + 0.5 (1 - 1e-3 (8 + 0/100)).
    let expect = 0.5 + 0.5 * (1.0 - 8e-3);
    assert!((r.best_f.unwrap() - expect).abs() < 1e-15);
    assert_eq!(r.trace.last().unwrap().eval, 50);
    assert_eq!(r.trace.last().unwrap().iter, 8);
}

#[test]
fn iteration_limits_stop_runs() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        r#"
repetitions = 1
[budget]
evaluations = 1000
iterations = 4
[[problems]]
id = "trap"
[[optimizers]]
id = "fixed"
[[optimizers]]
id = "fixed"
max_iter = 2
"#,
        dir.path(),
    );
    let by = |l: &str| s.records.iter().find(|r| r.optimizer == l).unwrap();
    assert_eq!(
        (by("fixed").stop, by("fixed").evaluations),
        (Stop::Iterations, 28)
    );
    let own = by("fixed?max_iter=2");
    assert_eq!(
        (own.stop, own.evaluations, own.iterations),
        (Stop::Optimizer, 14, 2)
    );
}

#[test]
fn nan_values_are_counted_and_treated_as_infinite() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        r#"
repetitions = 1
[budget]
evaluations = 21
[[problems]]
id = "trap"
nan_below = 0.6
[[optimizers]]
id = "fixed"
[[problems]]
id = "trap"
nan_below = 0.6
lower = [0.5, 0.0]
"#,
        dir.path(),
    );
    for r in &s.records {
        assert_eq!(r.status, Status::Ok);
        assert_eq!(r.nonfinite, 21);
        assert_eq!(r.best_f, None);
        assert!(r.trace.is_empty() && r.best_x.is_empty());
    }
    // The null best value survives the JSON round trip.
    let text = std::fs::read_to_string(dir.path().join("results.jsonl")).unwrap();
    assert!(text.lines().all(|l| l.contains("\"best_f\":null")));
}

#[test]
fn an_ask_outside_the_bounds_fails_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 1\n[budget]\nevaluations = 10\n[[problems]]\nid = \"trap\"\n[[optimizers]]\nid = \"fixed\"\npoint = [0.5, 1.5]\n",
        dir.path(),
    );
    let r = &s.records[0];
    assert_eq!(r.status, Status::Failed);
    assert!(
        r.message.as_deref().unwrap().contains("outside the bounds"),
        "{:?}",
        r.message
    );
    assert_eq!(r.evaluations, 0);
}

#[test]
fn downstream_checks_run_on_every_run_when_asked() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        r#"
repetitions = 2
[budget]
evaluations = 400
[[problems]]
id = "path@s1"
[[problems]]
id = "trap"
[[optimizers]]
id = "random"
batch = 50
[downstream]
every_run = true
"#,
        dir.path(),
    );
    for r in &s.records {
        match r.problem.as_str() {
            // Scenario 1 has no obstacles: any path in the box is tracked (within the
            // 20 N limit or not); what matters is that the check ran and was stored.
            "path@s1" => {
                let d = r.downstream.as_ref().unwrap();
                assert_eq!(d.check, "smc_tracking");
                assert!(d.error.is_none(), "{:?}", d.error);
                assert!(d.metrics["path_time"].unwrap() > 0.079 / 0.01 - 1e-9);
                assert_eq!(d.passed, d.failures.is_empty());
            }
            // A problem without a check stores none.
            _ => assert!(r.downstream.is_none()),
        }
    }
}
