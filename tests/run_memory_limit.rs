//! A run whose optimiser state exceeds the memory limit of one run fails (exit 3, the
//! record's message naming the limit and how to raise it) instead of aborting the
//! process; the limit is raised with `OPTBENCH_MAX_RUN_MEMORY`.

use std::path::Path;
use std::process::{Command, Output};

fn run(dir: &Path, problem: &str, optimizer: &str, limit: Option<&str>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_optbench"));
    cmd.args(["run", "--problem", problem, "--optimizer", optimizer])
        .args(["--reps", "1", "--evals", "10", "--out"])
        .arg(dir)
        .env_remove("OPTBENCH_MAX_RUN_MEMORY");
    if let Some(l) = limit {
        cmd.env("OPTBENCH_MAX_RUN_MEMORY", l);
    }
    cmd.output().unwrap()
}

/// The message of the only record in `dir`.
fn message(dir: &Path) -> String {
    let text = std::fs::read_to_string(dir.join("results.jsonl")).unwrap();
    let record: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    assert_eq!(record["status"], "failed", "{record}");
    record["message"].as_str().unwrap().to_owned()
}

#[test]
fn de_and_cmaes_too_large_for_the_limit_fail_their_run_with_exit_3() {
    for (problem, optimizer) in [("sphere?dim=20000", "de"), ("sphere?dim=10000", "cmaes")] {
        let dir = tempfile::tempdir().unwrap();
        let out = run(dir.path(), problem, optimizer, None);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{optimizer}: {stderr}");
        assert!(stderr.contains("1 failed"), "{stderr}");
        let msg = message(dir.path());
        assert!(msg.starts_with(optimizer), "{msg}");
        assert!(msg.contains("memory limit of 2.0 GiB"), "{msg}");
        assert!(msg.contains("OPTBENCH_MAX_RUN_MEMORY"), "{msg}");
    }
}

#[test]
fn the_limit_is_set_by_the_environment() {
    // 1 MiB: a 1000-D DE population (15,000 points) no longer fits.
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), "sphere?dim=1000", "de", Some("1MiB"));
    assert_eq!(out.status.code(), Some(3));
    assert!(message(dir.path()).contains("memory limit of 1.0 MiB"));
    // A malformed value is refused before anything runs.
    let dir = tempfile::tempdir().unwrap();
    let out = run(&dir.path().join("x"), "sphere", "de", Some("lots"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("OPTBENCH_MAX_RUN_MEMORY") && stderr.contains("GiB"),
        "{stderr}"
    );
    assert!(!dir.path().join("x").exists());
}
