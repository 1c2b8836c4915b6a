//! The protocol's cost: one ask/tell round trip (10 points of 10-D per ask) with the
//! Python package, in plain JSON (`/plain`: two exchanges, decimals both ways) and with
//! the optional features (`/features`: packed vectors, one exchange per generation),
//! for its random search and for a fixed optimiser that returns the same 10 points every
//! time (so only the protocol and the package are measured); and the per-evaluation cost
//! of a whole Python random-search run on `bbob?function=1&dim=10` with 100 points per
//! ask (compare `runner/drive/10` for the built-in's).
//!
//! Needs `python3` (the package is found through `PYTHONPATH=python`); without it the
//! benches print why and measure nothing.
//!
//! Measured on the CI machine (2 vCPUs, Python 3.11.7), 2026-12-21, medians:
//!
//! | round trip, 10 x 10-D | plain | features | pinned to one CPU (`taskset -c 0`): plain, features |
//! |---|---|---|---|
//! | random search | 451 us | 244 us | 223 us, 108 us |
//! | fixed points | 421 us | 218 us | 165 us, 134 us |
//!
//! After the linear reads and signal forwarding (issue 31), 2026-12-22, the machine not
//! quiet (load average 3): random search 303 us plain, 171 us with the features (95%
//! intervals 280-329 and 149-194 us).
//!
//! A whole run, Python random search on bbob f1 10-D, 100 points per ask: 10.2 us per
//! evaluation (built-in random search: 84-99 ns). What the rest is: the package's own
//! work per generation, in one process without a channel, is 15 us (fixed points) and 72 us
//! (random search, 25 us of which is drawing its points); a bare Python ping-pong of one
//! line over two pipes takes 99 us across the two CPUs and 13-17 us on one, so on this
//! virtual machine the wake-ups of the two processes, not the protocol, set the floor.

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

/// An optimiser of the Python package that returns the same 10 points every time.
const FIXED: &str = "from optbench_plugin import Optimizer, main
class Fixed(Optimizer):
    name = 'fixed'
    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.points = [[lo + (hi - lo) * (i + 1) / 12 for lo, hi in zip(lower, upper)]
                       for i in range(10)]
        return {}
    def ask(self, remaining):
        return self.points
main(Fixed())";

/// The Python random search (or [`FIXED`]), started in the repository, offered the
/// optional features or not.
fn python(fixed: bool, features: bool) -> Option<Arc<Plugin>> {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let command = if fixed {
        vec!["python3", "-c", FIXED]
    } else {
        vec!["python3", "-m", "optbench_plugin.adapters.random_search"]
    };
    let file = PluginFile {
        kind: Kind::Optimizer,
        command: command.into_iter().map(String::from).collect(),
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
        features: (!features).then(Vec::new),
        max_log: None,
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
    for (name, fixed) in [("random_search", false), ("fixed", true)] {
        for (mode, features) in [("plain", false), ("features", true)] {
            let Some(plugin) = python(fixed, features) else {
                return;
            };
            let params = if fixed {
                json!({})
            } else {
                json!({"batch": 10})
            };
            let optimizer = ExternalOptimizer::new(plugin, params);
            let bounds = Bounds::uniform(10, -5.0, 5.0).unwrap();
            let mut rng = Rng::seed_from_u64(1);
            let mut search = optimizer
                .try_start(&bounds, &mut rng, &RunLimits::unlimited())
                .unwrap();
            let mut batch = Batch::new(10);
            let values = [1.5; 10];
            c.bench_function(&format!("plugin/round_trip/10x10/{name}/{mode}"), |b| {
                b.iter(|| {
                    batch.clear();
                    search.try_ask(&mut rng, &mut batch).unwrap();
                    search.try_tell(&batch, &values, &mut rng).unwrap();
                })
            });
            search.finish("budget").unwrap();
        }
    }
}

fn per_evaluation(c: &mut Criterion) {
    let Some(plugin) = python(false, true) else {
        return;
    };
    const EVALS: u64 = 20_000;
    let optimizer = ExternalOptimizer::new(plugin, json!({"batch": 100}));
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
