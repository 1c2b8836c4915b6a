//! COCO's two-objective archive and hypervolume indicator at 10^5 evaluations on
//! bbob-biobj f1 10-D instance 1, points uniform in `[-5, 5]^10`; ids `biobj/...`:
//! - `indicator`: the archive and indicator update of 10^5 objective vectors;
//! - `evaluate`: the 10^5 evaluations alone (both objectives);
//! - `evaluate+indicator`: both, what a run pays per evaluation.
//!
//! Divide by 10^5 for the cost per evaluation. On a loaded machine wall-clock times
//! swing, so the bench also prints the CPU time of this thread per evaluation (Linux:
//! `/proc/thread-self/schedstat`; the least of five samples of 40 runs each), as the Python script measures
//! cocoex (`time.thread_time`). `problems/benches/biobj_cocoex.py` times
//! cocoex's own biobj observer on the same points: run this bench with
//! `OPTBENCH_BIOBJ_POINTS=FILE` to write them (little-endian f64, row by row), then
//! `python problems/benches/biobj_cocoex.py FILE`; both print the final indicator value.

use criterion::{Criterion, criterion_group, criterion_main};
use optbench_core::Rng;
use optbench_core::front::Indicator;
use optbench_problems::bbob::{BbobParams, BiobjProblem, BiobjSuite};
use rand::{Rng as _, SeedableRng};
use std::hint::black_box;

const EVALUATIONS: usize = 100_000;
const DIM: usize = 10;

fn bench(c: &mut Criterion) {
    let params = BbobParams {
        function: 1,
        dim: DIM,
        instance: 1,
    };
    let p = BiobjProblem::new(BiobjSuite::Biobj, params).expect("valid bench parameters");
    let mut rng = Rng::seed_from_u64(1);
    let xs: Vec<[f64; DIM]> = (0..EVALUATIONS)
        .map(|_| std::array::from_fn(|_| rng.random_range(-5.0..5.0)))
        .collect();
    if let Some(path) = std::env::var_os("OPTBENCH_BIOBJ_POINTS") {
        let bytes: Vec<u8> = xs.iter().flatten().flat_map(|v| v.to_le_bytes()).collect();
        std::fs::write(&path, bytes).expect("the points file is writable");
    }
    let ys: Vec<[f64; 2]> = xs.iter().map(|x| p.objectives(x)).collect();
    let run = |ys: &[[f64; 2]]| {
        let mut ind = Indicator::new(p.ideal(), p.nadir(), p.reference());
        for y in ys {
            ind.add(*y);
        }
        ind
    };
    let last = run(&ys);
    println!(
        "biobj f1 10-D: final indicator {:.6e}, {} archived points",
        last.value(),
        last.len()
    );
    let run_all = |xs: &[[f64; DIM]]| {
        let mut ind = Indicator::new(p.ideal(), p.nadir(), p.reference());
        for x in xs {
            ind.add(p.objectives(black_box(x)));
        }
        ind.value()
    };
    let evaluate_all = |xs: &[[f64; DIM]]| {
        xs.iter()
            .map(|x| p.objectives(black_box(x))[1])
            .sum::<f64>()
    };
    for (what, ns) in [
        ("indicator", cpu_ns(|| run(black_box(&ys)).value())),
        ("evaluate", cpu_ns(|| evaluate_all(&xs))),
        ("evaluate+indicator", cpu_ns(|| run_all(&xs))),
    ] {
        if let Some(ns) = ns {
            println!(
                "biobj/{what}: {:.1} ns CPU per evaluation",
                ns / EVALUATIONS as f64
            );
        }
    }
    let mut group = c.benchmark_group("biobj");
    group.sample_size(10);
    group.bench_function("indicator", |b| b.iter(|| run(black_box(&ys)).value()));
    group.bench_function("evaluate", |b| {
        b.iter(|| {
            xs.iter()
                .map(|x| p.objectives(black_box(x))[1])
                .sum::<f64>()
        })
    });
    group.bench_function("evaluate+indicator", |b| {
        b.iter(|| {
            let mut ind = Indicator::new(p.ideal(), p.nadir(), p.reference());
            for x in &xs {
                ind.add(p.objectives(black_box(x)));
            }
            ind.value()
        })
    });
    group.finish();
}

/// The CPU time of this thread, in ns, of one call of `f`: the least of five samples of
/// [`REPEATS`] calls each (`None` where `/proc/thread-self/schedstat` is not readable).
/// The scheduler updates that time at its ticks (a few ms), so a sample spans many.
fn cpu_ns(mut f: impl FnMut() -> f64) -> Option<f64> {
    let now = || -> Option<u64> {
        let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
        s.split_whitespace().next()?.parse().ok()
    };
    let mut least = u64::MAX;
    for _ in 0..5 {
        let t = now()?;
        for _ in 0..REPEATS {
            black_box(f());
        }
        least = least.min(now()? - t);
    }
    Some(least as f64 / REPEATS as f64)
}

/// Calls of a closure in one sample of [`cpu_ns`].
const REPEATS: u32 = 40;

criterion_group!(benches, bench);
criterion_main!(benches);
