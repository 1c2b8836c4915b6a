//! The command line's overrides of an experiment file (`--reps`, `--out`, `--threads`) are
//! applied before validation: the directory they produce is one whole experiment, which
//! `validate`, `report` and `--resume` accept as it is.

mod common;
use common::*;
use std::path::Path;

const FILE: &str = r#"
name = "small"
seed = 11
repetitions = 4
[budget]
evaluations = 60
[[problems]]
id = "sphere"
dim = 2
[[optimizers]]
id = "random"
[[optimizers]]
id = "de"
"#;

/// The records' fingerprint, the same on every line.
fn fingerprints(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("results.jsonl")).unwrap();
    let mut all: Vec<String> = text
        .lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            v["fingerprint"].as_str().unwrap().to_owned()
        })
        .collect();
    all.dedup();
    all
}

/// `validate`, `report` and `run --resume` each succeed on `dir`, and the resume runs
/// nothing.
fn whole(dir: &Path, file: &str, extra: &[&str]) {
    let d = dir.to_str().unwrap();
    ok(&optbench(&["validate", d]));
    ok(&optbench(&["report", d]));
    let mut args = vec!["run", file, "--resume", "--quiet"];
    args.extend_from_slice(extra);
    let err = ok(&optbench(&args));
    assert!(err.contains("(0 now,"), "the resume ran again: {err}");
}

#[test]
fn fewer_reps_on_the_command_line_make_a_directory_validate_report_and_resume_accept() {
    let tmp = tempfile::tempdir().unwrap();
    let file = experiment(tmp.path(), "small.toml", FILE);
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    // `out` is a top-level key: before the tables.
    std::fs::write(&file, format!("out = \"{o}\"\n{FILE}")).unwrap();
    ok(&optbench(&["run", &file, "--reps", "2", "--quiet"]));
    // The file's own directory is untouched; the quick look has its own, with 2 x 2 runs.
    assert!(!out.exists(), "--reps wrote into the file's directory");
    let reps2 = tmp.path().join("out-reps2");
    assert_eq!(normalised_lines(&reps2.join("results.jsonl")).len(), 4);
    // One fingerprint, the one of the experiment with 2 repetitions: the stored
    // experiment.toml says 2, and `grid.json` carries the same fingerprint.
    let prints = fingerprints(&reps2);
    assert_eq!(prints.len(), 1);
    let grid = json_file(&reps2, "grid.json");
    assert_eq!(grid["fingerprint"].as_str(), Some(prints[0].as_str()));
    assert_eq!(grid["repetitions"], 2);
    let stored = std::fs::read_to_string(reps2.join("experiment.toml")).unwrap();
    assert!(stored.contains("repetitions = 2"), "{stored}");
    whole(&reps2, &file, &["--reps", "2"]);

    // The full experiment is another one: another fingerprint, its own directory.
    ok(&optbench(&["run", &file, "--quiet"]));
    let full = fingerprints(&out);
    assert_eq!(full.len(), 1);
    assert_ne!(full, prints, "4 and 2 repetitions share a fingerprint");
    whole(&out, &file, &[]);
}

#[test]
fn out_and_threads_on_the_command_line_make_a_directory_validate_report_and_resume_accept() {
    let tmp = tempfile::tempdir().unwrap();
    let file = experiment(tmp.path(), "small.toml", FILE);
    let elsewhere = tmp.path().join("elsewhere");
    let e = elsewhere.to_str().unwrap();
    ok(&optbench(&[
        "run",
        &file,
        "--out",
        e,
        "--threads",
        "1",
        "--reps",
        "3",
        "--quiet",
    ]));
    assert_eq!(normalised_lines(&elsewhere.join("results.jsonl")).len(), 6);
    whole(
        &elsewhere,
        &file,
        &["--out", e, "--reps", "3", "--threads", "2"],
    );
    // The same overrides at 2 threads give the same records (bytes but for `seconds`).
    let two = tmp.path().join("two");
    let t = two.to_str().unwrap();
    ok(&optbench(&[
        "run",
        &file,
        "--out",
        t,
        "--threads",
        "2",
        "--reps",
        "3",
        "--quiet",
    ]));
    assert_eq!(
        normalised_lines(&two.join("results.jsonl")),
        normalised_lines(&elsewhere.join("results.jsonl"))
    );
}
