//! The protocol's cost: one ask/tell round trip with the Python package's random search
//! (10 points of 10-D per ask: JSON both ways, two pipes, the Python loop), and the
//! per-evaluation cost of a whole Python random-search run on `bbob?function=1&dim=10`
//! with 100 points per ask (compare `runner/drive/10` for the built-in's).
//!
//! Needs `python3` (the package is found through `PYTHONPATH=python`); without it the
//! benches print why and measure nothing.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use optbench::Registry;
use optbench::experiment::Budget;
use optbench::plugin::optimizer::ExternalOptimizer;
use optbench::plugin::{Kind, Plugin, PluginFile};
use optbench::registry::Spec;
use optbench::runner::drive;
use optbench_core::limits::RunLimits;
use optbench_core::{Batch, Bounds, Optimizer, Rng};
use rand::SeedableRng;
use serde_json::json;
use std::path::Path;
use std::sync::Arc;

/// The Python random search, started in the repository.
fn random_search() -> Option<Arc<Plugin>> {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let file = PluginFile {
        kind: Kind::Optimizer,
        command: ["python3", "-m", "optbench_plugin.adapters.random_search"]
            .map(String::from)
            .to_vec(),
        cwd: None,
        env: [(
            "PYTHONPATH".into(),
            repo.join("python").display().to_string(),
        )]
        .into(),
        reuse: true,
        memory: None,
        deadlines: Default::default(),
        summary: None,
        features: None,
    };
    match Plugin::connect("py-random", &file, repo) {
        Ok(p) => Some(Arc::new(p)),
        Err(e) => {
            eprintln!("plugin benches skipped: {e}");
            None
        }
    }
}

fn round_trip(c: &mut Criterion) {
    let Some(plugin) = random_search() else {
        return;
    };
    let optimizer = ExternalOptimizer::new(plugin.clone(), json!({"batch": 10}));
    let bounds = Bounds::uniform(10, -5.0, 5.0).unwrap();
    let mut rng = Rng::seed_from_u64(1);
    let mut search = optimizer
        .try_start(&bounds, &mut rng, &RunLimits::unlimited())
        .unwrap();
    let mut batch = Batch::new(10);
    let values = [1.5; 10];
    c.bench_function("plugin/round_trip/10x10", |b| {
        b.iter(|| {
            batch.clear();
            search.try_ask(&mut rng, &mut batch).unwrap();
            search.try_tell(&batch, &values, &mut rng).unwrap();
        })
    });
    search.finish("budget").unwrap();
}

fn per_evaluation(c: &mut Criterion) {
    let Some(plugin) = random_search() else {
        return;
    };
    const EVALS: u64 = 20_000;
    let optimizer = ExternalOptimizer::new(plugin.clone(), json!({"batch": 100}));
    let problem = Registry::default()
        .problem(&"bbob?function=1&dim=10".parse::<Spec>().unwrap())
        .unwrap();
    let budget = Budget {
        evaluations: EVALS,
        iterations: None,
    };
    let mut group = c.benchmark_group("plugin");
    group.throughput(Throughput::Elements(EVALS));
    group.sample_size(10);
    group.bench_function("python_random_search/bbob_f1_10d/batch100", |b| {
        b.iter(|| drive(problem.problem.as_ref(), &optimizer, budget, 7, None, None).unwrap())
    });
    group.finish();
}

criterion_group!(benches, round_trip, per_evaluation);
criterion_main!(benches);
