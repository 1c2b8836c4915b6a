//! The out-of-tree optimiser runs through optbench's CLI and does what a (1+1)-ES does.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_custom-optimizer");

#[test]
fn listed_next_to_the_built_in_plugins() {
    let out = Command::new(BIN).args(["list", "--json"]).output().unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let ids: Vec<&str> = v["optimizers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["id"].as_str().unwrap())
        .collect();
    assert!(
        ids.contains(&"one_plus_one") && ids.contains(&"random"),
        "{ids:?}"
    );
    // The listing names the binary and what it adds to the stock set.
    let p = &v["producer"];
    assert_eq!(p["binary"], "custom-optimizer");
    assert_eq!(
        p["added"]["optimizers"],
        serde_json::json!(["one_plus_one"])
    );
    assert_eq!(p["added"]["problems"], serde_json::json!([]));
    let text = Command::new(BIN).arg("list").output().unwrap();
    let first = String::from_utf8_lossy(&text.stdout)
        .lines()
        .next()
        .unwrap_or("")
        .to_owned();
    assert!(
        first.starts_with("custom-optimizer, optbench ")
            && first.ends_with(", with optimizer one_plus_one beyond the stock set"),
        "{first}"
    );
}

#[test]
fn runs_and_beats_random_search_on_the_sphere() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(BIN)
        .args([
            "run",
            "--problem",
            "sphere?dim=5",
            "--optimizer",
            "one_plus_one",
        ])
        .args([
            "--optimizer",
            "random",
            "--reps",
            "3",
            "--evals",
            "2000",
            "--quiet",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_ok(&out);
    // The report says which binary and plugins ran the experiment.
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        report.contains("Runs by custom-optimizer, optbench ")
            && report.contains("with optimizer one_plus_one beyond the stock set."),
        "{report}"
    );
    let text = std::fs::read_to_string(dir.path().join("results.jsonl")).unwrap();
    let mut best = std::collections::BTreeMap::<String, Vec<f64>>::new();
    for line in text.lines() {
        let r: serde_json::Value = serde_json::from_str(line).unwrap();
        assert_eq!(r["evaluations"], 2000);
        best.entry(r["optimizer"].as_str().unwrap().into())
            .or_default()
            .push(r["best_f"].as_f64().unwrap());
    }
    // A (1+1)-ES with the 1/5th rule converges linearly on the sphere: after 2000
    // evaluations in 5-D it is far below 1e-6, while random search over [-5, 5]^5 is
    // not below 0.1 (the volume of a ball of radius 0.3 is ~1e-5 of the box).
    assert!(best["one_plus_one"].iter().all(|&f| f < 1e-6), "{best:?}");
    assert!(best["random"].iter().all(|&f| f > 1e-1), "{best:?}");
    // This crate's report section (registered for sphere problems) names the leader the
    // records show, in the report and in summary.json; its output writes report.txt.
    assert!(report.contains("## Leaderboard"), "{report}");
    let row = report
        .lines()
        .find(|l| l.starts_with('|') && l.contains("sphere?dim=5") && l.contains("one_plus_one"));
    assert!(row.is_some(), "{report}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(
        summary["sections"]["leaderboard"][0]["leader"],
        "one_plus_one"
    );
    let plain = std::fs::read_to_string(dir.path().join("report.txt")).unwrap();
    assert!(
        plain.starts_with("Benchmark report: ") && plain.contains("\nLeaderboard\n"),
        "{plain}"
    );
}

#[test]
fn bad_parameter_is_a_one_line_error() {
    let out = Command::new(BIN)
        .args([
            "run",
            "--problem",
            "sphere",
            "--optimizer",
            "one_plus_one?sigma0=2",
        ])
        .args(["--reps", "1", "--evals", "10"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("sigma0") && err.contains("(0, 1]"), "{err}");
}

/// Fails with the command's stderr unless it succeeded.
fn assert_ok(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The stock `optbench` binary, built next to this one by `cargo test --workspace`.
fn stock_binary() -> Option<std::path::PathBuf> {
    let path = std::path::Path::new(BIN)
        .parent()?
        .join(format!("optbench{}", std::env::consts::EXE_SUFFIX));
    path.is_file().then_some(path)
}

#[test]
fn the_stock_binary_reports_the_plugin_results_with_their_stored_validation() {
    let Some(stock) = stock_binary() else {
        eprintln!(
            "SKIPPED: the stock optbench binary is not built next to {BIN} \
             (run `cargo test --workspace`, or `cargo build --bin optbench` first)"
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(BIN)
        .args([
            "run",
            "--problem",
            "sphere?dim=3",
            "--optimizer",
            "one_plus_one",
        ])
        .args(["--reps", "2", "--evals", "500", "--quiet", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_ok(&out);
    let by_plugin = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    let sweep = std::fs::read_to_string(
        dir.path()
            .join("tables/sweep_sphere_dim_3_one_plus_one.csv"),
    )
    .unwrap();
    // The stock binary does not know `one_plus_one`; it renders the stored files alone,
    // byte for byte as the plugin binary did, sweeps included, but for the plugin's own
    // section (this crate's leaderboard), which only this binary has.
    std::fs::remove_file(dir.path().join("report.md")).unwrap();
    let out = Command::new(&stock)
        .arg("report")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_ok(&out);
    let (head, rest) = by_plugin.split_once("## Leaderboard").unwrap();
    let end = "(CSV: [tables/leaderboard.csv](tables/leaderboard.csv))\n\n";
    let tail = &rest[rest.find(end).unwrap() + end.len()..];
    assert_eq!(
        std::fs::read_to_string(dir.path().join("report.md")).unwrap(),
        format!("{head}{tail}")
    );
    // The sweep is around the best point of a (1+1)-ES on the sphere, near the origin:
    // every variable is validated (x* is the lowest point of the full and zoomed curves).
    let rows: Vec<&str> = sweep.lines().skip(1).collect();
    assert_eq!(rows.len(), 3, "{sweep}");
    assert!(
        rows.iter()
            .all(|r| r.split(',').nth(9) == Some("validated")),
        "{sweep}"
    );
    let md = by_plugin;
    assert!(
        md.contains("`one_plus_one` on `sphere?dim=3` (best run rep ")
            && md.contains("all 3 variables validated"),
        "{md}"
    );
    // And the stock binary cannot re-validate (it would need the plugin): it says so.
    let out = Command::new(&stock)
        .arg("validate")
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("one_plus_one"));
}
