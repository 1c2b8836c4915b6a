//! The paper in one experiment: two views in one report, the claims section
//! computed from the data (changing the data changes the verdicts), and the same seed
//! giving the same summary.json.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// A reduced paper: two scenarios, 5 repetitions (the fewest for which an exact rank-sum
/// p, Holm-corrected over 3 pairs, can fall below 0.05), small budgets; the same two views as experiments/paper.toml.
const REDUCED: &str = r#"
name = "paper-small"
seed = 2015
repetitions = 5

[budget]
evaluations = 2000

[[problems]]
id = "path@s1"

[[problems]]
id = "path@s2"

[[optimizers]]
id = "coa@paper"

[[optimizers]]
id = "ga@paper"

[[optimizers]]
id = "random@paper"

[[views]]
name = "fair"
optimizers = ["coa@paper", "ga@paper", "random@paper"]

[[views]]
name = "paper"
optimizers = ["coa@paper", "ga@paper"]
axis = "iterations"
budget = { evaluations = 100000, iterations = 4 }

[report]
target_precisions = [1e-2]
ioh = false
sweep = { points = 5 }
"#;

fn stock(args: &[&str]) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_optbench"))
        .args(args)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

fn run(dir: &Path) {
    let file = dir.join("paper-small.toml");
    std::fs::write(&file, REDUCED).unwrap();
    let out = dir.join("out");
    stock(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--threads",
        "2",
    ]);
}

fn summary(out: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

fn verdict(s: &Value, id: &str) -> String {
    s["sections"]["claims"]["claims"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("no claim {id}"))["verdict"]
        .as_str()
        .unwrap()
        .to_owned()
}

/// The rows of a CSV table (header excluded).
fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    csv::Reader::from_path(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .records()
        .map(|r| r.unwrap().iter().map(str::to_owned).collect())
        .collect()
}

/// The row whose first cells are `key`.
fn find_row<'a>(rows: &'a [Vec<String>], key: &[&str]) -> &'a [String] {
    rows.iter()
        .find(|r| r.iter().zip(key).all(|(a, b)| a == b))
        .unwrap_or_else(|| panic!("no row {key:?}"))
}

/// Rewrites every record of `results.jsonl` with `edit`.
fn edit_results(out: &Path, edit: impl Fn(&mut Value)) {
    let path = out.join("results.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = String::new();
    for line in text.lines() {
        let mut r: Value = serde_json::from_str(line).unwrap();
        edit(&mut r);
        lines.push_str(&serde_json::to_string(&r).unwrap());
        lines.push('\n');
    }
    std::fs::write(&path, lines).unwrap();
}

/// Rewrites every stored tracking check of `validation.jsonl` with law `check` by setting
/// the metrics `numbers`.
fn edit_tracking(out: &Path, check: &str, numbers: &[(&str, f64)]) {
    let path = out.join("validation.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = String::new();
    for line in text.lines() {
        let mut e: Value = serde_json::from_str(line).unwrap();
        if e["kind"] == "downstream" && e["check"] == check {
            let metrics = e["outcome"]["done"]["metrics"].as_array_mut().unwrap();
            for &(name, value) in numbers {
                let m = metrics.iter_mut().find(|m| m["name"] == name).unwrap();
                m["value"] = Value::from(value);
            }
        }
        lines.push_str(&serde_json::to_string(&e).unwrap());
        lines.push('\n');
    }
    std::fs::write(&path, lines).unwrap();
}

fn condition(s: &Value, id: &str) -> String {
    let c = s["sections"]["claims"]["claims"].as_array().unwrap();
    let c = c.iter().find(|c| c["id"] == id).unwrap();
    c["condition"].as_str().unwrap_or_default().to_owned()
}

#[test]
fn the_reduced_paper_reports_both_views_and_claims_that_follow_the_data() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    run(a.path());
    let out = a.path().join("out");

    // Records carry their view and budget; 2 problems x (3 + 2) optimisers x 5 reps.
    let text = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    let records: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(records.len(), 50);
    for r in &records {
        match r["view"].as_str().unwrap() {
            "fair" => {
                assert_eq!(r["budget"]["evaluations"], 2000);
                assert!(r["evaluations"].as_u64().unwrap() <= 2000);
            }
            "paper" => {
                assert_eq!(r["budget"]["iterations"], 4);
                assert!(r["iterations"].as_u64().unwrap() <= 4);
            }
            v => panic!("unexpected view {v}"),
        }
    }

    // One report: the claims, then each view's comparison with its own files.
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for heading in [
        "## The paper's claims against this run",
        "## View `fair`",
        "## View `paper`",
    ] {
        assert!(md.contains(heading), "missing {heading}");
    }
    assert!(out.join("tables/claims.csv").exists());
    assert!(out.join("tables/fair-runs.csv").exists());
    assert!(out.join("tables/paper-runs.csv").exists());
    let charts: Vec<String> = std::fs::read_dir(out.join("charts"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(charts.iter().any(|c| c.starts_with("fair-")));
    assert!(charts.iter().any(|c| c.starts_with("paper-")));
    // Both views are validated at their own best runs: per (view, problem, optimiser) a
    // sweep table of the 6 variables and, as Figs. 11-12, variables 1-3 and 4-6 on the
    // full range and zoomed.
    for (view, optimizers) in [
        ("fair", &["coa@paper", "ga@paper", "random@paper"][..]),
        ("paper", &["coa@paper", "ga@paper"][..]),
    ] {
        for problem in ["path_s1", "path_s2"] {
            for o in optimizers {
                let stem = format!("{view}-sweep_{problem}_{}", o.replace('@', "_"));
                let table = std::fs::read_to_string(out.join(format!("tables/{stem}.csv")))
                    .unwrap_or_else(|e| panic!("{stem}: {e}"));
                assert_eq!(table.lines().count(), 1 + 6, "{table}");
                for chart in ["1-3", "1-3_zoom", "4-6", "4-6_zoom"] {
                    assert!(
                        charts.contains(&format!("{stem}_{chart}.svg")),
                        "{stem}_{chart}"
                    );
                }
            }
        }
    }

    // Quality of the best points: per optimiser, the median clearance of the continuous
    // curve and the rate of best paths that collide between samples, as computed here
    // from the records themselves.
    let quality = csv_rows(&out.join("tables/fair-quality.csv"));
    let rates = csv_rows(&out.join("tables/fair-quality_rates.csv"));
    assert!(md.contains("### Quality of the best points"));
    for p in ["path@s1", "path@s2"] {
        for o in ["coa@paper", "ga@paper", "random@paper"] {
            let mine: Vec<&Value> = records
                .iter()
                .filter(|r| r["view"] == "fair" && r["problem"] == p && r["optimizer"] == o)
                .collect();
            let value = |r: &Value, k: &str| r["quality"][k].as_f64();
            // Scenario 1 has no obstacle: its clearance is +inf (`null`), and not shown.
            let mut c: Vec<f64> = mine
                .iter()
                .filter_map(|r| value(r, "min_clearance"))
                .collect();
            c.sort_by(f64::total_cmp);
            let key = [p, "min_clearance", o];
            if p == "path@s1" {
                assert!(c.is_empty());
                assert!(!quality.iter().any(|r| r[..3] == key), "{p} {o}");
            } else {
                let row = find_row(&quality, &key);
                assert_eq!(row[3], "5");
                assert_eq!(row[4].parse::<f64>().unwrap(), c[2], "{p} {o}: median of 5");
            }
            let collide: f64 = mine
                .iter()
                .map(|r| value(r, "continuous_collides").unwrap())
                .sum();
            let row = find_row(&rates, &[p, "continuous_collides", o]);
            assert_eq!(row[4].parse::<f64>().unwrap(), collide / 5.0, "{p} {o}");
            // At most two tracking figures per cell (the paper's Figs. 13-21: poses
            // against the reference, forces), every check of the cell in the same two.
            let fair = &md[..md.find("## View `paper`").unwrap()];
            let figures = fair
                .lines()
                .filter(|l| l.starts_with("![") && l.contains(&format!(": {o} on {p}]")))
                .count();
            assert!(
                (1..=2).contains(&figures),
                "{p} {o}: {figures} tracking figures"
            );
        }
    }

    // The claims hold numbers from the run: one COA iteration costs more evaluations
    // than one GA generation (GA@paper: 190 per generation after the first 200).
    let s = summary(&out);
    let claims = s["sections"]["claims"]["claims"].as_array().unwrap();
    assert_eq!(claims.len(), 4);
    let notes = claims[0]["notes"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().unwrap().contains("one GA generation")),
        "{notes:?}"
    );
    let cases = claims[0]["cases"].as_array().unwrap();
    // 2 problems x 2 views.
    assert_eq!(cases.len(), 4);

    // The same seed gives the same summary.json.
    run(b.path());
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        std::fs::read_to_string(b.path().join("out/summary.json")).unwrap()
    );

    // Make every COA run the best from its first evaluation on: COA now converges
    // faster and lower than GA everywhere (5 vs 5 runs: exact p = 2/252, x 3 by Holm, < 0.05).
    edit_results(&out, |r| {
        if r["optimizer"] == "coa@paper" {
            // From the first evaluation on, the known optimum (the lowest possible
            // record), or -1 on a problem without one.
            let best = match &r["optimum"] {
                Value::Null => Value::from(-1.0),
                known => known.clone(),
            };
            r["trace"] = serde_json::json!([{"eval": 1, "iter": 1, "best": best}]);
            r["best_f"] = best;
        }
    });
    stock(&["report", out.to_str().unwrap()]);
    assert_eq!(verdict(&summary(&out), "convergence"), "holds");
    // COA below every GA run but by 0.5 % of the median (inside the 1 % rope): significant
    // (exact p = 2/252, x 3 by Holm) yet "equivalent", so "lower" does not hold.
    edit_results(&out, |r| {
        let rep = r["rep"].as_f64().unwrap();
        let best = match r["optimizer"].as_str().unwrap() {
            "coa@paper" => 0.995 + 1e-4 * rep,
            "ga@paper" => 1.0 + 1e-4 * rep,
            _ => return,
        };
        r["trace"] = serde_json::json!([{"eval": 1, "iter": 1, "best": best}]);
        r["best_f"] = Value::from(best);
    });
    stock(&["report", out.to_str().unwrap()]);
    let s = summary(&out);
    assert_eq!(verdict(&s, "convergence"), "does_not_hold");
    for case in s["sections"]["claims"]["claims"][0]["cases"]
        .as_array()
        .unwrap()
    {
        assert_eq!(case["comparison"], "equivalent", "{case}");
    }
    let rows = csv_rows(&out.join("tables/claims.csv"));
    assert_eq!(rows[0][2], "4 equivalent", "{rows:?}");
    // And the other way round: COA always worst, the claim fails everywhere.
    edit_results(&out, |r| {
        if r["optimizer"] == "coa@paper" {
            r["trace"] = serde_json::json!([{"eval": 1, "iter": 1, "best": 1e9}]);
            r["best_f"] = Value::from(1e9);
        }
    });
    stock(&["report", out.to_str().unwrap()]);
    assert_eq!(verdict(&summary(&out), "convergence"), "does_not_hold");

    // Paths: every best path colliding on the continuous curve fails claim 2.
    edit_results(&out, |r| {
        r["quality"]["continuous_collides"] = Value::from(1.0);
    });
    stock(&["report", out.to_str().unwrap()]);
    assert_eq!(verdict(&summary(&out), "paths"), "does_not_hold");

    // Tracking and forces: every best path is tracked with both laws, and the verdicts
    // follow the stored numbers. Within every threshold with both laws: both hold.
    let text = std::fs::read_to_string(out.join("validation.jsonl")).unwrap();
    let count = |check: &str| text.matches(&format!(r#""check":"{check}""#)).count();
    assert!(count("smc_tracking") > 0);
    assert_eq!(count("smc_tracking"), count("smc_tracking_sgn"));
    let fine = [
        ("settling_time", 0.3),
        ("max_position_error", 1e-5),
        ("max_orientation_error", 1e-4),
        ("peak_force", 10.0),
        ("rms_force", 5.0),
        ("chattering", 5.0),
    ];
    for check in ["smc_tracking", "smc_tracking_sgn"] {
        edit_tracking(&out, check, &fine);
    }
    stock(&["report", out.to_str().unwrap()]);
    let s = summary(&out);
    assert_eq!(verdict(&s, "tracking"), "holds");
    assert_eq!(verdict(&s, "forces"), "holds");
    // sgn chatters at 5e4 N/s: the forces are feasible only with the boundary layer.
    edit_tracking(&out, "smc_tracking_sgn", &[("chattering", 5e4)]);
    stock(&["report", out.to_str().unwrap()]);
    let s = summary(&out);
    assert_eq!(verdict(&s, "forces"), "holds_only_when");
    assert_eq!(condition(&s, "forces"), "with the boundary layer");
    assert_eq!(verdict(&s, "tracking"), "holds");
    // sgn's error after settling 1 mm, above the 0.1 mm threshold: claim 3 too.
    edit_tracking(&out, "smc_tracking_sgn", &[("max_position_error", 1e-3)]);
    stock(&["report", out.to_str().unwrap()]);
    let s = summary(&out);
    assert_eq!(verdict(&s, "tracking"), "holds_only_when");
    assert_eq!(condition(&s, "tracking"), "with the boundary layer");
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!md.contains("not in this run's stored validation"));
}
