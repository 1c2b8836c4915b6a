//! A small experiment end to end, as `optbench run FILE --fresh` runs it: parse and
//! validate the file, claim the directory, run every (problem, optimiser, repetition),
//! write the records (`experiment/runs`), then the validation and the report as well
//! (`experiment/run_validate_report`), on the paper's problem with two of its optimisers.
//! Each iteration writes into a fresh directory.
//!
//! It guards the main job's cost around its runs. Issue 27 item 6 measured 83604c3 20-25 %
//! cheaper than 164fe20 on `run experiments/paper.toml --fresh`; reproduced, that was not
//! the code: at 83604c3 `--fresh` kept `validation.jsonl`, so alternated runs into one
//! directory reused the previous run's sweeps and tracking (the SMC tracking is about a
//! quarter of the job's CPU), which `--fresh` now recomputes. Into new directories the
//! three builds cost the same (the numbers are in `experiments/side_by_side/RESULTS.md`).

use criterion::{Criterion, criterion_group, criterion_main};
use optbench::experiment::Experiment;
use optbench::pipeline::{self, RunOptions};
use optbench::{Registry, Result};
use std::path::Path;

/// The experiment: 2 optimisers x 3 repetitions on the paper's first scenario, 2000
/// evaluations each; no sweeps (they would dominate the report's time).
const EXPERIMENT: &str = r#"
name = "bench"
seed = 1
repetitions = 3

[budget]
evaluations = 2000

[[problems]]
id = "path@s1"

[[optimizers]]
id = "coa"

[[optimizers]]
id = "ga"

[report]
sweeps = false
"#;

/// Parses the experiment into `out`.
fn experiment(registry: &Registry, out: &Path) -> Result<Experiment> {
    Ok(Experiment::parse(EXPERIMENT, &out.join("bench.toml"), registry)?.with_out(out))
}

fn end_to_end(c: &mut Criterion) {
    let registry = Registry::default();
    let options = RunOptions::default().threads(1);
    let mut group = c.benchmark_group("experiment");
    group.bench_function("runs", |b| {
        b.iter_batched(
            || tempfile::tempdir().expect("a temporary directory"),
            |dir| {
                let exp = experiment(&registry, dir.path()).expect("the experiment parses");
                pipeline::run_records(&exp, &options).expect("the runs succeed");
                dir
            },
            criterion::BatchSize::PerIteration,
        );
    });
    group.bench_function("run_validate_report", |b| {
        b.iter_batched(
            || tempfile::tempdir().expect("a temporary directory"),
            |dir| {
                let exp = experiment(&registry, dir.path()).expect("the experiment parses");
                pipeline::run(&registry, &exp, &options).expect("the pipeline succeeds");
                dir
            },
            criterion::BatchSize::PerIteration,
        );
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = end_to_end
}
criterion_main!(benches);
