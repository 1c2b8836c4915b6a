//! `optbench compare BASE NEW` end to end on small quick runs: a directory against
//! itself, DE against random search both ways, and directories without a common problem.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Quick runs of `optimizer` on `problem` into a fresh directory under `root`.
fn quick(root: &Path, name: &str, problem: &str, optimizer: &str) -> PathBuf {
    let out = root.join(name);
    let o = optbench(&[
        "run",
        "--problem",
        problem,
        "--optimizer",
        optimizer,
        "--reps",
        "5",
        "--evals",
        "3000",
        "--threads",
        "2",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    out
}

/// DE and random search on `path@s1`, and random search on the sphere (made once).
fn dirs() -> &'static (tempfile::TempDir, PathBuf, PathBuf, PathBuf) {
    static DIRS: OnceLock<(tempfile::TempDir, PathBuf, PathBuf, PathBuf)> = OnceLock::new();
    DIRS.get_or_init(|| {
        let root = tempfile::tempdir().unwrap();
        let de = quick(root.path(), "de", "path@s1", "de");
        let random = quick(root.path(), "random", "path@s1", "random");
        let sphere = quick(root.path(), "sphere", "sphere?dim=2", "random");
        (root, de, random, sphere)
    })
}

fn compare(base: &Path, new: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["compare", base.to_str().unwrap(), new.to_str().unwrap()];
    args.extend_from_slice(extra);
    optbench(&args)
}

#[test]
fn a_directory_against_itself_shows_no_significant_difference_and_exits_0() {
    let (_, de, _, _) = dirs();
    let o = compare(de, de, &[]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = String::from_utf8_lossy(&o.stdout);
    assert!(md.contains("| no significant difference |"), "{md}");
    assert!(
        !md.contains("| worse |") && !md.contains("| better |"),
        "{md}"
    );
    assert!(md.contains("nothing worse"), "{md}");
}

#[test]
fn random_against_de_is_better_one_way_and_worse_with_exit_4_the_other() {
    let (root, de, random, _) = dirs();
    // NEW = DE against BASE = random search: better, exit 0.
    let o = compare(random, de, &[]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = String::from_utf8_lossy(&o.stdout);
    assert!(
        md.contains("`random` -> `de`") && md.contains("| better |"),
        "{md}"
    );
    // NEW = random against BASE = DE: worse, exit 4, files written with --out.
    let out = root.path().join("cmp");
    let o = compare(
        de,
        random,
        &["--out", out.to_str().unwrap(), "--alpha", "0.05"],
    );
    assert_eq!(
        o.status.code(),
        Some(4),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(
        md.contains("| worse |") && md.contains("WORSE somewhere"),
        "{md}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    let c = &json["comparisons"][0];
    assert_eq!(c["verdict"], "worse");
    assert_eq!(c["problem"], "path@s1");
    assert_eq!(json["matching"], "single_optimizer");
    assert!(c["a12_new_better"].as_f64().unwrap() < 0.5);
    assert!(c["p_holm"].as_f64().unwrap() < 0.05);
}

#[test]
fn directories_without_a_common_problem_are_refused() {
    let (_, de, _, sphere) = dirs();
    let o = compare(de, sphere, &[]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no problem in common"), "{err}");
    assert!(
        err.contains("path@s1") && err.contains("sphere?dim=2"),
        "{err}"
    );
}
