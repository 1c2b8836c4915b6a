//! Attaching a run observer from the library: every evaluation of a small experiment
//! written to `evaluations.jsonl` as JSON lines, while the pipeline runs, validates and
//! reports as `optbench run` does.
//!
//! `cargo run --release --example observe_jsonl -- OUT_DIR [EXPERIMENT.toml]`: the
//! experiment file's runs instead of the small one below, its output in `OUT_DIR`, its
//! evaluations in `OUT_DIR.evaluations.jsonl` (as
//! `experiments/side_by_side/constrained_logging.py` reads them).

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::observe::EvaluationLog;
use optbench::pipeline::{self, RunOptions};
use std::sync::Arc;

fn main() -> optbench::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "reports/observe".into());
    let registry = Registry::default();
    let text = format!(
        "name = \"observe\"\nseed = 1\nrepetitions = 2\nout = \"{out}\"\n\
         [budget]\nevaluations = 200\n\
         [[problems]]\nid = \"sphere\"\ndim = 3\n\
         [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n"
    );
    let exp = match std::env::args().nth(2) {
        Some(file) => {
            Experiment::load(file.as_ref(), &registry)?.with_out(std::path::PathBuf::from(&out))
        }
        None => Experiment::parse(&text, "observe.toml".as_ref(), &registry)?,
    };
    std::fs::create_dir_all(&out).map_err(|e| optbench::Error::io(&out, e))?;
    let log_path = std::path::Path::new(&out).with_extension("evaluations.jsonl");
    let log = Arc::new(EvaluationLog::create(&log_path)?);
    let done = pipeline::run(&registry, &exp, &RunOptions::default().observe(log.clone()))?;
    log.finish()?;
    println!(
        "{} runs, {} evaluations logged to {}",
        done.summary.records.len(),
        done.summary
            .records
            .iter()
            .map(|r| r.evaluations)
            .sum::<u64>(),
        log_path.display()
    );
    Ok(())
}
