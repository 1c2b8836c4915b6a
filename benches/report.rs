//! Benchmarks of the statistics and of rendering a report.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use optbench::record::{RunRecord, Status, Stop, TraceEntry};
use optbench::registry::Spec;
use optbench::report::{Extensions, ReportSettings, render};
use optbench_stats::{friedman, nemenyi_cd, rank_sum};
use std::hint::black_box;

/// Deterministic pseudo-random values in (0, 1) (a fixed LCG; no RNG crate needed).
fn values(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        })
        .collect()
}

fn stats(c: &mut Criterion) {
    let mut g = c.benchmark_group("stats");
    for n in [10usize, 30, 49] {
        let (x, y) = (values(n, 1), values(n, 2));
        g.bench_with_input(BenchmarkId::new("rank_sum_exact", n), &n, |b, _| {
            b.iter(|| rank_sum(black_box(&x), black_box(&y)))
        });
    }
    let (x, y) = (values(200, 3), values(200, 4));
    g.bench_function(BenchmarkId::new("rank_sum_normal", 200), |b| {
        b.iter(|| rank_sum(black_box(&x), black_box(&y)))
    });
    let blocks: Vec<Vec<f64>> = (0..30).map(|i| values(8, 10 + i)).collect();
    g.bench_function(BenchmarkId::new("friedman", "30x8"), |b| {
        b.iter(|| friedman(black_box(&blocks)))
    });
    g.bench_function(BenchmarkId::new("nemenyi_cd", 8), |b| {
        b.iter(|| nemenyi_cd(black_box(8), 30, 0.05))
    });
    g.finish();
}

/// `reps` runs of each of 3 optimisers on the sphere, 200 improvements in 10 000
/// evaluations each.
fn records(reps: u32) -> Vec<RunRecord> {
    let mut out = Vec::new();
    for (k, opt) in ["a", "b", "c"].iter().enumerate() {
        for rep in 0..reps {
            let noise = values(200, u64::from(rep) * 7 + k as u64);
            let trace: Vec<TraceEntry> = (0..200u64)
                .map(|i| TraceEntry {
                    eval: 1 + i * 50,
                    iter: 1 + i * 5,
                    best: 10f64.powf(1.0 - i as f64 * (0.03 + 0.01 * k as f64))
                        * (1.0 + noise[i as usize]),
                })
                .collect();
            out.push(RunRecord {
                fingerprint: String::new(),
                problem: "sphere?dim=2".into(),
                problem_params: serde_json::json!({"dim": 2}),
                optimizer: (*opt).into(),
                params: serde_json::json!({}),
                rep,
                view: None,
                budget: None,
                seed: u64::from(rep),
                status: Status::Ok,
                stop: Stop::Budget,
                message: None,
                limit: None,
                best_f: trace.last().map(|t| t.best),
                best_x: vec![0.01, -0.02],
                evaluations: 10_000,
                iterations: 1_000,
                nonfinite: 0,
                failed_evaluations: 0,
                plugin: None,
                optimum: Some(0.0),
                trace,
                quality: Default::default(),
                downstream: None,
                form: None,
                seconds: 0.1,
            });
        }
    }
    out
}

fn report(c: &mut Criterion) {
    let problems = vec![
        optbench::Registry::default()
            .problem(&"sphere?dim=2".parse::<Spec>().unwrap())
            .unwrap(),
    ];
    let recs = records(30);
    let dir = tempfile::tempdir().unwrap();
    let settings = ReportSettings::default();
    // The validation (sweeps, figures) is a stage of its own, run once after the runs;
    // the report reads it.
    let validation =
        optbench::validate::run(&problems, &recs, &settings.validation(), None).unwrap();
    let mut g = c.benchmark_group("report");
    g.sample_size(10);
    g.bench_function(
        BenchmarkId::new("render", "1 problem x 3 optimizers x 30 reps"),
        |b| {
            b.iter(|| {
                render(
                    dir.path(),
                    black_box(&recs),
                    &validation,
                    &settings,
                    &Extensions::default(),
                )
                .unwrap()
            })
        },
    );
    g.finish();
}

criterion_group!(benches, stats, report);
criterion_main!(benches);
