//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The optbench binary built for these tests.
pub const BIN: &str = env!("CARGO_BIN_EXE_optbench");

/// Runs the binary with `args`.
pub fn optbench(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("run optbench")
}

/// The lines of a results file with the `seconds` field removed, sorted.
pub fn normalised_lines(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).expect("read results");
    let mut lines: Vec<String> = text
        .lines()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).expect("json line");
            v.as_object_mut().expect("object").remove("seconds");
            v.to_string()
        })
        .collect();
    lines.sort();
    lines
}

/// Writes `text` as an experiment file in `dir` and returns its path as a string.
pub fn experiment(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write experiment");
    path.to_string_lossy().into_owned()
}

/// Asserts that optbench succeeded; returns its stderr.
pub fn ok(out: &Output) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "optbench failed: {err}");
    err
}

/// Asserts that optbench failed; returns its stderr.
pub fn fails(out: &Output) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "optbench should have failed: {err}");
    err
}

/// A results directory's file parsed as JSON (`summary.json`, `provenance.json`).
pub fn json_file(dir: &Path, name: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join(name)).expect("read json file");
    serde_json::from_str(&text).expect("json")
}

/// The shards (`K/N`) named by a results directory's provenance entries, sorted.
pub fn provenance_shards(dir: &Path) -> Vec<String> {
    let p = json_file(dir, "provenance.json");
    let mut shards: Vec<String> = p["entries"]
        .as_array()
        .expect("entries")
        .iter()
        .filter_map(|e| e["shard"].as_str().map(str::to_owned))
        .collect();
    shards.sort();
    shards
}

/// 2 problems x 2 optimisers x 3 reps of 300 evaluations: 12 fast runs, no sweeps.
pub const SMALL_GRID: &str = r#"
seed = 7
repetitions = 3
description = "first description"

[budget]
evaluations = 300

[[problems]]
id = "sphere"
dim = 2

[[problems]]
id = "rastrigin"
dim = 3

[[optimizers]]
id = "random"
batch = 10

[[optimizers]]
id = "ga"
pop_size = 10

[report]
sweeps = false
ioh = false
"#;

/// Asserts that two results directories hold the same records (timings aside) and the
/// same summary.json.
pub fn assert_same_results(a: &Path, b: &Path) {
    assert_eq!(
        normalised_lines(&a.join("results.jsonl")),
        normalised_lines(&b.join("results.jsonl"))
    );
    assert_eq!(json_file(a, "summary.json"), json_file(b, "summary.json"));
}

/// A copy of the files (not the folders) of results directory `from` as `dir/name`.
pub fn copy_files(from: &Path, dir: &Path, name: &str) -> std::path::PathBuf {
    let to = dir.join(name);
    std::fs::create_dir_all(&to).expect("create the copy");
    for e in std::fs::read_dir(from).expect("read the directory") {
        let e = e.expect("read an entry");
        if e.file_type().expect("its type").is_file() {
            std::fs::copy(e.path(), to.join(e.file_name())).expect("copy a file");
        }
    }
    to
}

/// The lines of a JSON-lines file, parsed.
pub fn json_lines(path: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(path)
        .expect("read a JSON-lines file")
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect()
}

/// Writes `lines` as a JSON-lines file.
pub fn write_json_lines(path: &Path, lines: &[serde_json::Value]) {
    let text: String = lines.iter().map(|l| format!("{l}\n")).collect();
    std::fs::write(path, text).expect("write a JSON-lines file");
}

/// experiments/paper.toml made quick: 3 repetitions, 3,000 evaluations per run in the
/// fair view, 10 iterations in the paper view, sweeps of 5 points; every problem,
/// optimiser, view and `[report]` key as the file has them, and `report` (TOML lines)
/// added to its `[report]` table. Panics when the file no longer has the lines it
/// changes (so the copy cannot silently stop being reduced).
pub fn reduced_paper(report: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper.toml");
    let mut text = std::fs::read_to_string(&path).expect("read experiments/paper.toml");
    for (from, to) in [
        ("\nrepetitions = 30\n", "\nrepetitions = 3\n"),
        ("\nevaluations = 76200\n", "\nevaluations = 3000\n"),
        (
            "budget = { evaluations = 1000000, iterations = 400 }",
            "budget = { evaluations = 1000000, iterations = 10 }",
        ),
        ("\npoints = 201\n", "\npoints = 5\n"),
        ("\n[report]\n", &format!("\n[report]\n{report}\n")),
    ] {
        assert!(
            text.contains(from),
            "experiments/paper.toml has no `{from}`"
        );
        text = text.replacen(from, to, 1);
    }
    text
}

/// Runs [`reduced_paper`] with `report` into `dir/out` (2 threads, quiet) and returns
/// that directory.
pub fn run_reduced_paper(dir: &Path, report: &str) -> std::path::PathBuf {
    let file = dir.join("paper-reduced.toml");
    std::fs::write(&file, reduced_paper(report)).expect("write the experiment");
    let out = dir.join("out");
    let o = optbench(&[
        "run",
        file.to_str().expect("utf-8 path"),
        "--out",
        out.to_str().expect("utf-8 path"),
        "--quiet",
        "--threads",
        "2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// Appends every `.rs` file under `dir` to `out` (nothing if `dir` does not exist).
pub fn rust_sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The text of a source file before its unit-test module (`#[cfg(test)]` then `mod tests`).
pub fn before_tests(text: &str) -> &str {
    text.find("#[cfg(test)]\nmod tests")
        .map_or(text, |at| &text[..at])
}
