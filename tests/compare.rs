//! `optbench compare BASE NEW` end to end on small quick runs: a directory against
//! itself, DE against random search both ways, directories without a common problem,
//! paired runs, failed runs, different budgets and seeds, locked, interrupted and partial
//! directories, a difference inside the margin, and the cost in groups.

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
fn compare_of_two_identical_directories_gives_p_1_exactly_equivalent_and_exit_0() {
    let (root, de, _, _) = dirs();
    let out = root.path().join("self");
    let o = compare(de, de, &["--out", out.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(md.contains("| equivalent |"), "{md}");
    assert!(
        !md.contains("| worse |") && !md.contains("| better |"),
        "{md}"
    );
    assert!(md.contains("nothing worse"), "{md}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    let c = &json["comparisons"][0];
    // The same seeds on both sides: the paired test, every pair equal, p = 1 exactly.
    assert_eq!(c["p"].as_f64(), Some(1.0));
    assert_eq!(c["p_holm"].as_f64(), Some(1.0));
    assert_eq!(c["effect"].as_f64(), Some(0.0));
    assert_eq!(c["pairs"].as_u64(), Some(5));
    assert_eq!(c["verdict"], "equivalent");
    assert!(json["differences"].as_array().unwrap().is_empty());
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
    // Different optimisers run different seeds: the unpaired rank-sum test, named.
    assert_eq!(c["pairs"].as_u64(), Some(0));
    assert!(md.contains("rank-sum (exact)"), "{md}");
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

/// Runs `sphere?dim=2` with random search into `root/name` with extra `run` arguments;
/// returns the directory (the run's exit code is not checked: failed runs exit 3).
fn sphere(root: &Path, name: &str, extra: &[&str]) -> PathBuf {
    let out = root.join(name);
    let mut args = vec![
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "6",
        "--threads",
        "1",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = optbench(&args);
    assert!(
        matches!(o.status.code(), Some(0 | 3)),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    out
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `compare BASE NEW EXTRA --out ROOT/cmp`: its output and the directory.
fn compare_into(
    root: &Path,
    base: &Path,
    new: &Path,
    extra: &[&str],
) -> (std::process::Output, PathBuf) {
    let out = root.join("cmp");
    let mut args = extra.to_vec();
    args.extend(["--out", out.to_str().unwrap()]);
    (compare(base, new, &args), out)
}

fn compare_json(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("compare.json")).unwrap()).unwrap()
}

#[test]
fn matched_seeds_use_the_paired_signed_rank_test_and_a_budget_difference_is_refused_unless_allowed()
{
    let t = tempfile::tempdir().unwrap();
    let base = sphere(t.path(), "b", &["--evals", "20"]);
    let new = sphere(t.path(), "n", &["--evals", "2000"]);
    // 20 against 2,000 evaluations: refused, naming both budgets and the flag.
    let o = compare(&base, &new, &[]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("budgets differ")
            && err.contains("BASE 20 evaluations")
            && err.contains("NEW 2000 evaluations")
            && err.contains("--allow budget"),
        "{err}"
    );
    // Allowed: compared, the difference stated, and the runs paired by seed (same labels and
    // master seed give the same run seeds whatever the budget).
    let (o, out) = compare_into(t.path(), &base, &new, &["--allow", "budget"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let json = compare_json(&out);
    let c = &json["comparisons"][0];
    assert_eq!(c["pairs"].as_u64(), Some(6));
    assert_eq!(c["test"]["signed_rank"], "exact", "{c}");
    // Random search with 100x the evaluations ends lower on every seed: W+ = 0, so the exact
    // two-sided p is 2 / 2^6 = 0.03125, and the sphere's optimum is known: precisions.
    assert_eq!(c["p"].as_f64(), Some(0.03125));
    assert_eq!(c["score"], "precision");
    assert_eq!(c["verdict"], "better");
    let diffs = json["differences"].as_array().unwrap();
    assert_eq!(diffs.len(), 1, "{diffs:?}");
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(
        md.contains("**Allowed difference**: budgets differ"),
        "{md}"
    );
    assert!(md.contains("paired signed-rank (exact)"), "{md}");
}

#[test]
fn more_failed_runs_in_new_is_worse_and_exits_4() {
    let t = tempfile::tempdir().unwrap();
    let base = sphere(t.path(), "b", &["--evals", "200"]);
    // Every NEW run fails: a billion evaluations against a wall-clock limit of 0.05 s.
    let new = sphere(
        t.path(),
        "n",
        &["--evals", "1000000000", "--max-run-seconds", "0.05"],
    );
    let (o, out) = compare_into(t.path(), &base, &new, &["--allow", "budget"]);
    assert_eq!(o.status.code(), Some(4), "{}", stderr(&o));
    let json = compare_json(&out);
    let c = &json["comparisons"][0];
    assert_eq!(
        (c["base_failed"].as_u64(), c["new_failed"].as_u64()),
        (Some(0), Some(6))
    );
    assert_eq!(c["new_runs"].as_u64(), Some(0));
    assert_eq!(c["verdict"], "worse");
    assert!(json["only_base"].as_array().unwrap().is_empty(), "{json}");
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(
        md.contains("WORSE somewhere") && md.contains("| 0 / 6 |"),
        "{md}"
    );
}

#[test]
fn a_different_master_seed_is_refused_unless_allowed_and_then_unpaired() {
    let t = tempfile::tempdir().unwrap();
    let base = sphere(t.path(), "b", &["--evals", "50"]);
    let new = sphere(t.path(), "n", &["--evals", "50", "--seed", "7"]);
    let o = compare(&base, &new, &[]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("master seeds differ") && err.contains("--allow seeds"),
        "{err}"
    );
    let (o, out) = compare_into(t.path(), &base, &new, &["--allow", "seeds"]);
    assert!(matches!(o.status.code(), Some(0 | 4)), "{}", stderr(&o));
    let c = &compare_json(&out)["comparisons"][0];
    assert_eq!(c["pairs"].as_u64(), Some(0));
    assert!(c["test"]["rank_sum"].is_string(), "{c}");
}

#[test]
fn locked_interrupted_and_partial_directories_are_refused_or_flagged() {
    let t = tempfile::tempdir().unwrap();
    let base = sphere(t.path(), "b", &["--evals", "50"]);
    let copy = |name: &str| {
        let d = t.path().join(name);
        std::fs::create_dir_all(&d).unwrap();
        for e in std::fs::read_dir(&base).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_file() {
                std::fs::copy(e.path(), d.join(e.file_name())).unwrap();
            }
        }
        d
    };
    // Locked by a writer (a run in progress holds the directory's lock).
    let locked = copy("locked");
    let handle = std::fs::File::open(&locked).unwrap();
    handle.lock().unwrap();
    let o = compare(&base, &locked, &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("locked"), "{}", stderr(&o));
    drop(handle);
    // An interrupted merge: refused, even with --allow partial.
    let merged = copy("merged");
    std::fs::write(
        merged.join(".optbench"),
        "optbench results directory\nwriting merge\n",
    )
    .unwrap();
    let o = compare(&base, &merged, &["--allow", "partial"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("interrupted `merge`"), "{}", stderr(&o));
    // A killed run: refused, and with --allow partial compared and flagged.
    let killed = copy("killed");
    std::fs::write(
        killed.join(".optbench"),
        "optbench results directory\nwriting run\n",
    )
    .unwrap();
    let o = compare(&base, &killed, &[]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(
        err.contains("interrupted `run`") && err.contains("--allow partial"),
        "{err}"
    );
    let o = compare(&base, &killed, &["--allow", "partial"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let md = String::from_utf8_lossy(&o.stdout);
    assert!(
        md.contains("**Partial (allowed)**") && md.contains("interrupted `run`"),
        "{md}"
    );
    // A torn last line, and a record missing.
    let torn = copy("torn");
    let mut text = std::fs::read_to_string(torn.join("results.jsonl")).unwrap();
    text.push_str("{\"fingerprint\":\"ab");
    std::fs::write(torn.join("results.jsonl"), &text).unwrap();
    let err = stderr(&compare(&base, &torn, &[]));
    assert!(err.contains("torn"), "{err}");
    let short = copy("short");
    let text = std::fs::read_to_string(short.join("results.jsonl")).unwrap();
    let kept: Vec<&str> = text.lines().skip(1).collect();
    std::fs::write(short.join("results.jsonl"), kept.join("\n") + "\n").unwrap();
    let err = stderr(&compare(&base, &short, &[]));
    assert!(err.contains("holds 5 of the grid's 6 runs"), "{err}");
}

#[test]
fn a_difference_inside_the_margin_is_equivalent_in_compare() {
    let t = tempfile::tempdir().unwrap();
    let base = sphere(t.path(), "b", &["--evals", "20"]);
    let new = sphere(t.path(), "n", &["--evals", "2000"]);
    // The same runs are "better" at the default margin (the test above); with a margin
    // wider than any relative difference of two precisions (which lie in [-1, 1]) they
    // are equivalent, whatever the p-value.
    let (o, out) = compare_into(
        t.path(),
        &base,
        &new,
        &["--allow", "budget", "--margin", "1"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let c = &compare_json(&out)["comparisons"][0];
    assert_eq!(c["p"].as_f64(), Some(0.03125));
    assert_eq!(c["verdict"], "equivalent");
}

/// An experiment of `problems` sphere problems (dimensions 1 to `problems`) and 2
/// optimisers, one run of 1 evaluation each, run as one shard (no report).
fn many_groups(root: &Path, name: &str, problems: usize) -> PathBuf {
    let mut text = String::from("repetitions = 1\n[budget]\nevaluations = 1\n");
    for d in 1..=problems {
        text.push_str(&format!("[[problems]]\nid = \"sphere\"\ndim = {d}\n"));
    }
    for o in ["random", "random@paper"] {
        text.push_str(&format!("[[optimizers]]\nid = \"{o}\"\n"));
    }
    let file = experiment(root, &format!("{name}.toml"), &text);
    let out = root.join(name);
    // One shard of one: every run, no report (merge would write it).
    let o = optbench(&[
        "run",
        &file,
        "--shard",
        "1/1",
        "--threads",
        "2",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    out
}

#[test]
fn compare_is_linear_in_the_number_of_groups() {
    let t = tempfile::tempdir().unwrap();
    let time = |dir: &Path| {
        let started = std::time::Instant::now();
        let o = compare(dir, dir, &[]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        started.elapsed().as_secs_f64()
    };
    let small = many_groups(t.path(), "small", 200);
    let large = many_groups(t.path(), "large", 800);
    let (ts, tl) = (time(&small), time(&large));
    // 400 against 1,600 groups: a quadratic matching takes 16 times as long.
    assert!(
        tl < 8.0 * ts + 0.5,
        "400 groups {ts:.3} s, 1,600 groups {tl:.3} s"
    );
}
