//! The framework's overhead per evaluation: random search on the sphere, where the
//! objective itself costs a few nanoseconds, so the time per evaluation is almost all
//! framework (ask, bounds check, evaluate dispatch, best-so-far, trace) and RNG.
//!
//! Compare `drive` against `bare`: the same random points and sphere values with no
//! framework at all; the difference is the overhead.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use optbench::Registry;
use optbench::experiment::Budget;
use optbench::registry::Spec;
use optbench::runner::drive;
use optbench_core::Rng;
use rand::{Rng as _, SeedableRng};
use std::hint::black_box;

const EVALS: u64 = 100_000;

fn overhead(c: &mut Criterion) {
    let registry = Registry::default();
    let mut group = c.benchmark_group("runner");
    group.throughput(Throughput::Elements(EVALS));
    for dim in [2usize, 10] {
        let problem = registry
            .problem(&format!("sphere?dim={dim}").parse::<Spec>().unwrap())
            .unwrap();
        let optimizer = registry
            .optimizer(&"random".parse::<Spec>().unwrap())
            .unwrap();
        let budget = Budget {
            evaluations: EVALS,
            iterations: None,
        };
        group.bench_with_input(BenchmarkId::new("drive", dim), &dim, |b, _| {
            b.iter(|| {
                drive(
                    problem.problem.as_ref(),
                    optimizer.optimizer.as_ref(),
                    budget,
                    7,
                    None,
                    None,
                )
            })
        });
        group.bench_with_input(BenchmarkId::new("bare", dim), &dim, |b, &dim| {
            b.iter(|| {
                let mut rng = Rng::seed_from_u64(7);
                let mut x = vec![0.0; dim];
                let mut best = f64::INFINITY;
                for _ in 0..EVALS {
                    for v in x.iter_mut() {
                        *v = -5.0 + 10.0 * rng.random::<f64>();
                    }
                    best = best.min(black_box(&x).iter().map(|v| v * v).sum::<f64>());
                }
                best
            })
        });
    }
    // The same loop on COCO's f1 in 10-D (the bbob sphere: shift and f_opt), and with a
    // run observer attached that does nothing: what observing a run costs.
    let problem = registry
        .problem(&"bbob?function=1&dim=10&instance=1".parse::<Spec>().unwrap())
        .unwrap();
    let optimizer = registry
        .optimizer(&"random".parse::<Spec>().unwrap())
        .unwrap();
    let budget = Budget {
        evaluations: EVALS,
        iterations: None,
    };
    group.bench_function("drive_bbob_f1/10", |b| {
        b.iter(|| {
            drive(
                problem.problem.as_ref(),
                optimizer.optimizer.as_ref(),
                budget,
                7,
                None,
                None,
            )
        })
    });
    struct Nothing;
    impl optbench::observe::Observer for Nothing {}
    let info = optbench::observe::RunInfo {
        view: "",
        problem: "bbob",
        optimizer: "random",
        rep: 0,
        seed: 7,
    };
    group.bench_function("drive_bbob_f1_observed/10", |b| {
        b.iter(|| {
            drive(
                problem.problem.as_ref(),
                optimizer.optimizer.as_ref(),
                budget,
                7,
                Some((&Nothing, &info)),
                None,
            )
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = overhead
}
criterion_main!(benches);
