//! The report pipeline on a tiny experiment: every file is written and parses, and the
//! numbers in it are the hand-computed ones.

mod fixtures;

use fixtures::render;
use optbench::report::ReportSettings;
use std::path::Path;

fn settings() -> ReportSettings {
    ReportSettings {
        name: "tiny".into(),
        target_precisions: vec![1.0, 0.1, 0.01],
        ..ReportSettings::default()
    }
}

fn rendered() -> (tempfile::TempDir, optbench::report::Rendered) {
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend(fixtures::records("corridor"));
    let out = render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    (dir, out)
}

fn read(dir: &Path, rel: &str) -> String {
    std::fs::read_to_string(dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The CSV rows of a table as vectors of fields (no field of these tables is quoted).
fn csv(dir: &Path, name: &str) -> Vec<Vec<String>> {
    read(dir, &format!("tables/{name}.csv"))
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn writes_every_file_and_every_svg_parses() {
    let (dir, out) = rendered();
    let d = dir.path();
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
    for f in ["report.md", "report.html", "summary.json"] {
        assert!(
            out.files.contains(&d.join(f)),
            "{f} missing from {:?}",
            out.files
        );
    }
    for t in [
        "runs",
        "final",
        "fixed_budget",
        "fixed_target",
        "pairwise",
        "ranks",
        "sweep_sphere_dim_2_a",
        "sweep_sphere_dim_2_b",
        "downstream_toy_tracking",
    ] {
        assert!(
            d.join("tables").join(format!("{t}.csv")).is_file(),
            "table {t}"
        );
    }
    let mut kinds = Vec::new();
    for f in &out.files {
        assert!(f.is_file(), "{} listed but missing", f.display());
        if f.extension().is_some_and(|e| e == "svg") {
            let text = std::fs::read_to_string(f).unwrap();
            let doc = roxmltree::Document::parse(&text)
                .unwrap_or_else(|e| panic!("{} is not XML: {e}", f.display()));
            assert_eq!(doc.root_element().tag_name().name(), "svg");
            kinds.push(
                f.file_name()
                    .unwrap()
                    .to_string_lossy()
                    .split('_')
                    .next()
                    .unwrap()
                    .to_owned(),
            );
        }
    }
    for k in [
        "final",
        "convergence",
        "ecdf",
        "cd.svg",
        "sweep",
        "downstream",
        "figure",
    ] {
        assert!(kinds.iter().any(|x| x == k), "no {k} chart in {kinds:?}");
    }
    // No temporary files are left behind.
    let leftovers: Vec<_> = walk(d)
        .into_iter()
        .filter(|p| p.to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // summary.json parses and holds the verdicts.
    let summary: serde_json::Value = serde_json::from_str(&read(d, "summary.json")).unwrap();
    assert_eq!(summary["problems"].as_array().unwrap().len(), 2);
    assert_eq!(
        summary["ranking"]["optimizers"],
        serde_json::json!(["a", "b"])
    );
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

#[test]
fn markdown_embeds_charts_and_states_the_verdict() {
    let (dir, _) = rendered();
    let md = read(dir.path(), "report.md");
    // Every chart is linked relatively and exists.
    let links: Vec<&str> = md
        .match_indices("](charts/")
        .map(|(i, _)| &md[i + 2..])
        .collect();
    assert!(links.len() >= 10, "{} chart links", links.len());
    for l in links {
        let rel = &l[..l.find(')').unwrap()];
        assert!(dir.path().join(rel).is_file(), "{rel}");
    }
    // a ends below every run of b (5 vs 6 finished runs, no ties): exact two-sided
    // p = 2 / C(11, 5) = 2 / 462 = 0.004329 (one pair: Holm leaves it), A12 = 1.
    assert!(
        md.contains("on `sphere?dim=2`, `a` beats `b` (p = 0.004329, A12 = 1)"),
        "{md}"
    );
    assert!(
        md.contains("(22 finished, 2 failed)"),
        "failed runs are counted"
    );
    assert!(md.starts_with("# Benchmark report: tiny\n"));
    assert!(md.contains("optimizer panicked: boom"));
    let html = read(dir.path(), "report.html");
    assert!(
        html.contains("<svg") && !html.contains("<img"),
        "charts are inline"
    );
}

#[test]
fn tables_hold_the_hand_computed_numbers() {
    let (dir, _) = rendered();
    let d = dir.path();
    let row = |table: &str, key: &[&str]| -> Vec<String> {
        csv(d, table)
            .into_iter()
            .find(|r| key.iter().enumerate().all(|(i, k)| r[i] == *k))
            .unwrap_or_else(|| panic!("no row {key:?} in {table}"))
    };
    // runs: b has 6 finished runs, 1 failed, 1 without a finite value.
    assert_eq!(row("runs", &["sphere?dim=2", "b"])[2..5], ["6", "1", "1"]);
    // final: a's finals 0.001..0.005: median 0.003, mean 0.003; b's worst is inf.
    let fa = row("final", &["sphere?dim=2", "a"]);
    assert_eq!(
        fa[3..],
        ["0.001", "0.003", "0.003", fa[6].as_str(), "0.005"]
    );
    assert_eq!(row("final", &["sphere?dim=2", "b"])[7], "inf");
    // fixed budget at 10 evaluations (1 % of 1000): a = 1 for all runs, b = 20 (and inf).
    assert_eq!(row("fixed_budget", &["sphere?dim=2", "a", "10"])[4], "1");
    assert_eq!(row("fixed_budget", &["sphere?dim=2", "b", "10"])[4], "20");
    // ERT (COCO): a reaches f* + 1 at evaluation 10 in every run -> 10; f* + 0.1 at 50;
    // f* + 0.01 at 200. b reaches f* + 1 only in rep 0 (0.5 at evaluation 100); reps 1-4
    // and 6 are unsuccessful after 1000 evaluations each: (100 + 5 * 1000) / 1 = 5100.
    // b never reaches f* + 0.1: inf.
    let ert = |o: &str, df: &str| {
        let r = row("fixed_target", &["sphere?dim=2", o, "0", df]);
        (r[5].clone(), r[6].clone(), r[8].clone())
    };
    assert_eq!(ert("a", "1"), ("5".into(), "5".into(), "10".into()));
    assert_eq!(ert("a", "0.1").2, "50");
    assert_eq!(ert("a", "0.01").2, "200");
    assert_eq!(ert("b", "1"), ("1".into(), "6".into(), "5100".into()));
    assert_eq!(ert("b", "0.1").2, "inf");
    // The sweep of the sphere ([-5.12, 5.12]^2) around a's best point (0.1, 0.2), f(x*) =
    // 0.05. Along x1 (f = x1^2 + 0.04): the full curve, 201 points over the bounds (step
    // 0.0512), holds x1 = 0 (f = 0.04); the zoomed one, x* ± 1 % of the range 10.24 =
    // [-0.0024, 0.2024] in steps of 0.001024, comes closest at -0.0024 + 2 steps = -0.000352
    // (f = 0.04 + 0.000352^2). So x1 is improvable by 0.01 (relative 0.01 / 0.05 = 0.2)
    // at x1 = 0, the full curve's minimum.
    let s = row("sweep_sphere_dim_2_a", &["x1"]);
    let v: Vec<f64> = [1, 2, 3, 4, 5, 6, 7, 8, 10, 11]
        .iter()
        .map(|&i| s[i].parse().unwrap())
        .collect();
    let want = [
        0.1,
        0.05,
        0.0,
        0.04,
        -0.0024,
        0.2024,
        -0.000352,
        0.04 + 0.000352f64.powi(2),
        0.01,
        0.2,
    ];
    for (got, want) in v.iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{s:?}");
    }
    assert_eq!(s[9], "improvable");
    // Along x2 (f = 0.01 + x2^2, x* = 0.2): 0 on the full curve (f = 0.01), Δf = 0.04,
    // relative 0.8; the zoomed window [0.0976, 0.3024] has its lowest point at its end.
    let s = row("sweep_sphere_dim_2_a", &["x2"]);
    let v: Vec<f64> = [3, 4, 5, 7, 8, 10, 11]
        .iter()
        .map(|&i| s[i].parse().unwrap())
        .collect();
    let want = [
        0.0,
        0.01,
        0.0976,
        0.0976,
        0.01 + 0.0976f64.powi(2),
        0.04,
        0.8,
    ];
    for (got, want) in v.iter().zip(want) {
        assert!((got - want).abs() < 1e-12, "{s:?}");
    }
    let md = read(d, "report.md");
    assert!(
        md.contains(
            "`a` on `sphere?dim=2` (best run rep 0, f(x*) = 0.05): variable x1 improvable by \
             0.01 (rel 0.2) at x1 = 0; variable x2 improvable by 0.04 (rel 0.8) at x2 = 0"
        ),
        "{md}"
    );
    // Downstream on the corridor: a's best point (0.1, 0.2) costs 0.04 + 0.25 = 0.29.
    // One column per metric, the failed criteria counted in the table and listed below it.
    let ds = csv(d, "downstream_toy_tracking");
    assert_eq!(
        ds[0],
        ["problem", "optimizer", "verdict", "cost", "failed criteria"]
    );
    let row = ds.iter().find(|r| r[..2] == ["corridor", "a"]).unwrap();
    assert_eq!(row[2], "FAIL");
    assert!(
        (row[3].parse::<f64>().unwrap() - 0.29).abs() < 1e-12,
        "{row:?}"
    );
    assert_eq!(row[4], "1");
    let md = read(d, "report.md");
    assert!(md.contains("- `a` on `corridor`: cost 0.2899999"), "{md}");
    // Across two problems b always ranks 2nd: average ranks 1 and 2.
    assert_eq!(csv(d, "ranks")[1..], [vec!["a", "1"], vec!["b", "2"]]);
}

#[test]
fn ioh_export_follows_the_format_rules() {
    let (dir, _) = rendered();
    // The function id of `sphere?dim=2` is 1 + FNV-1a-64("sphere?dim=2") mod 65535 = 23284
    // (computed in Python), whatever else the experiment holds.
    let base = dir.path().join("ioh").join("a");
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(base.join("IOHprofiler_f23284_sphere_dim_2.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["function_id"], 23284);
    assert_eq!(meta["function_name"], "sphere_dim_2");
    assert_eq!(meta["maximization"], false);
    assert_eq!(meta["algorithm"]["name"], "a");
    // IOHanalyzer reads the `evaluations raw_y` columns from version 0.3.3 on;
    // iohinspector requires the `attributes` key.
    assert_eq!(meta["version"], "0.3.3");
    assert_eq!(
        meta["attributes"],
        serde_json::json!(["evaluations", "raw_y"])
    );
    let scenario = &meta["scenarios"][0];
    assert_eq!(scenario["dimension"], 2);
    assert_eq!(
        scenario["path"],
        "data_f23284_sphere_dim_2/IOHprofiler_f23284_DIM2.dat"
    );
    let runs = scenario["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 5);
    let dat = std::fs::read_to_string(base.join(scenario["path"].as_str().unwrap())).unwrap();
    // Every run starts with the header line `evaluations raw_y` and then evaluation 1;
    // every data line is "<integer evaluation> <value>" with one space; evaluations
    // increase and values do not within a run, and a run ends at its last evaluation.
    let header = "evaluations raw_y\n";
    let blocks: Vec<&str> = dat.split(header).skip(1).collect();
    assert!(dat.starts_with(header));
    assert!(!dat.contains('\t'));
    assert_eq!(blocks.len(), runs.len());
    for (block, run) in blocks.iter().zip(runs) {
        let rows: Vec<(u64, f64)> = block
            .lines()
            .map(|l| {
                let f: Vec<&str> = l.split(' ').collect();
                assert_eq!(f.len(), 2, "line `{l}`");
                (f[0].parse().unwrap(), f[1].parse().unwrap())
            })
            .collect();
        assert_eq!(rows[0].0, 1);
        assert!(
            rows.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 >= w[1].1),
            "{rows:?}"
        );
        assert_eq!(rows.last().unwrap().0, run["evals"].as_u64().unwrap());
        assert_eq!(rows.last().unwrap().1, run["best"]["y"].as_f64().unwrap());
        assert_eq!(run["instance"], 1);
    }
    // a's rep 0, literally.
    assert_eq!(blocks[0], "1 10\n10 1\n50 0.05\n200 0.001\n1000 0.001\n");
    // b: the failed run and the run without a finite value are not exported.
    let b: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(
            dir.path()
                .join("ioh/b/IOHprofiler_f23284_sphere_dim_2.json"),
        )
        .unwrap(),
    )
    .unwrap();
    assert_eq!(b["scenarios"][0]["runs"].as_array().unwrap().len(), 5);
    // The corridor's id: 1 + FNV-1a-64("corridor") mod 65535 = 27907.
    assert!(
        dir.path()
            .join("ioh/a/IOHprofiler_f27907_corridor.json")
            .is_file()
    );
}

#[test]
fn rerendering_gives_the_same_files() {
    let (d1, o1) = rendered();
    let (d2, o2) = rendered();
    assert_eq!(o1.files.len(), o2.files.len());
    for (a, b) in o1.files.iter().zip(&o2.files) {
        let rel = a.strip_prefix(d1.path()).unwrap();
        assert_eq!(rel, b.strip_prefix(d2.path()).unwrap());
        let same = std::fs::read(a).unwrap() == std::fs::read(b).unwrap();
        assert!(same, "{} differs between two renderings", rel.display());
    }
}

#[test]
fn invalid_settings_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let bad = ReportSettings {
        budget_fractions: vec![0.5, 2.0],
        ..ReportSettings::default()
    };
    let e = render(dir.path(), &[], &[], &bad).unwrap_err().to_string();
    assert!(
        e.contains("budget_fractions") && e.contains("(0, 1]"),
        "{e}"
    );
    let parsed: Result<ReportSettings, _> = toml::from_str("alpah = 0.1");
    assert!(parsed.unwrap_err().to_string().contains("alpah"));
    let ok: ReportSettings = toml::from_str("alpha = 0.1\n[sweep]\npoints = 11").unwrap();
    assert_eq!(
        (ok.alpha, ok.sweep.points, ok.budget_fractions.len()),
        (0.1, 11, 4)
    );
    // `[report.sweep]`: 201 points on each curve and a zoom of 2 % of the range by
    // default; unknown keys are named.
    let d = ReportSettings::default().sweep;
    assert_eq!(
        (d.points, d.window, d.zoom, d.rel_tol),
        (201, None, 0.02, 1e-9)
    );
    assert_eq!(ok.sweep.zoom, 0.02);
    let parsed: Result<ReportSettings, _> = toml::from_str("[sweep]\nzom = 0.1");
    let e = parsed.unwrap_err().to_string();
    assert!(e.contains("zom") && e.contains("zoom"), "{e}");
}

#[test]
fn an_empty_experiment_still_renders() {
    let dir = tempfile::tempdir().unwrap();
    let out = render(dir.path(), &[], &[], &ReportSettings::default()).unwrap();
    assert!(dir.path().join("report.md").is_file());
    assert!(out.files.iter().any(|f| f.ends_with("summary.json")));
}

#[test]
fn the_order_of_the_records_does_not_matter() {
    // Runs finish in any order; the report must not depend on it.
    let (d1, o1) = rendered();
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend(fixtures::records("corridor"));
    records.reverse();
    let o2 = render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    assert_eq!(o1.files.len(), o2.files.len());
    for (a, b) in o1.files.iter().zip(&o2.files) {
        assert_eq!(
            a.strip_prefix(d1.path()).unwrap(),
            b.strip_prefix(dir.path()).unwrap()
        );
        let same = std::fs::read(a).unwrap() == std::fs::read(b).unwrap();
        assert!(same, "{} depends on the record order", a.display());
    }
}

#[test]
fn a_chart_that_cannot_be_drawn_is_reported_and_the_rest_is_written() {
    // No run of `void` found a finite value: its value charts cannot be drawn.
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend((0..3).map(|rep| fixtures::record("void", "a", rep, &[], 100)));
    let out = render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    assert!(
        out.warnings
            .iter()
            .any(|w| w.contains("charts/final_void.svg")),
        "{:?}",
        out.warnings
    );
    let md = read(dir.path(), "report.md");
    assert!(
        md.contains("`charts/final_void.svg` (Final values on void (box plots)) not drawn"),
        "{md}"
    );
    assert!(dir.path().join("charts/final_sphere_dim_2.svg").is_file());
    assert!(dir.path().join("summary.json").is_file() && dir.path().join("report.html").is_file());
    assert!(md.contains("on `void`, `a` has runs but"), "{md}");
}

#[test]
fn quality_measures_give_medians_iqrs_and_flag_rates() {
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("corridor");
    let a: Vec<u32> = records
        .iter()
        .filter(|r| r.optimizer == "a")
        .map(|r| r.rep)
        .collect();
    assert_eq!(a, [0, 1, 2, 3, 4]);
    for r in records.iter_mut() {
        let k = f64::from(r.rep);
        // clearance 0.1, 0.2, ..., 0.5 by rep (b's reps 4 and 6 without a finite
        // value); `collides` on the odd reps.
        let clearance = (r.optimizer == "a" || r.rep < 4).then_some(0.1 * (k + 1.0));
        r.quality.insert("clearance".into(), clearance);
        r.quality
            .insert("collides".into(), Some(f64::from(r.rep % 2 == 1)));
    }
    render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    let md = read(dir.path(), "report.md");
    assert!(md.contains("## Quality of the best points"), "{md}");
    // Median and quartiles of 0.1 .. 0.5 (linear interpolation, as numpy): 0.3, 0.2, 0.4;
    // of 0.1 .. 0.4: 0.25, 0.175, 0.325.
    let rows = csv(dir.path(), "quality");
    let row = |o: &str| {
        rows.iter()
            .find(|r| r[1] == "clearance" && r[2] == o)
            .unwrap()
    };
    let nums = |r: &[String]| -> Vec<f64> { r[4..].iter().map(|x| x.parse().unwrap()).collect() };
    assert_eq!(row("a")[3], "5");
    for (got, want) in nums(row("a")).iter().zip([0.3, 0.2, 0.4, 0.1, 0.5]) {
        assert!((got - want).abs() < 1e-12, "{:?}", row("a"));
    }
    assert_eq!(row("b")[3], "4");
    for (got, want) in nums(row("b")).iter().zip([0.25, 0.175, 0.325, 0.1, 0.4]) {
        assert!((got - want).abs() < 1e-12, "{:?}", row("b"));
    }
    // The 0/1 measure is a rate over the finished runs: 2 of a's 5, 2 of b's 6 (reps 0-4
    // and 6; rep 5 failed).
    let rates = csv(dir.path(), "quality_rates");
    assert_eq!(
        rates[0],
        ["problem", "measure", "optimizer", "runs", "rate"]
    );
    for (o, runs, rate) in [("a", "5", 0.4), ("b", "6", 2.0 / 6.0)] {
        let r = rates
            .iter()
            .find(|r| r[1] == "collides" && r[2] == o)
            .unwrap();
        assert_eq!(r[3], runs);
        assert!((r[4].parse::<f64>().unwrap() - rate).abs() < 1e-15, "{r:?}");
    }
    assert!(
        md.contains("`collides` = 1 in 40 % of the runs of `a`"),
        "{md}"
    );
}

#[test]
fn per_run_downstream_records_give_pass_rates() {
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("corridor");
    for r in records.iter_mut().filter(|r| r.optimizer == "a") {
        // reps 0, 2, 4 pass; rep 3 could not run the check.
        r.downstream = Some(optbench::record::DownstreamRecord {
            check: "toy_tracking".into(),
            passed: r.rep % 2 == 0,
            error: (r.rep == 3).then(|| "diverged".to_owned()),
            ..Default::default()
        });
    }
    render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    let rows = csv(dir.path(), "downstream_runs");
    assert_eq!(
        rows[0],
        [
            "problem",
            "optimizer",
            "check",
            "checked runs",
            "passed",
            "errors",
            "pass rate"
        ]
    );
    assert_eq!(
        rows[1],
        ["corridor", "a", "toy_tracking", "5", "3", "1", "0.6"]
    );
    assert_eq!(rows.len(), 2);
}

#[test]
fn overlapping_samples_give_no_significant_difference() {
    // a ends at 1, 3, 5 and b at 2, 4, 6. U_a (pairs with a > b) = 1 + 2 = 3. The exact
    // null distribution of U for 3 + 3 values has counts 1 1 2 3 3 3 3 2 1 1 (of 20), so
    // P(U <= 3) = 7/20 and the two-sided p = 0.7; A12 (a lower) = 1 - 3/9 = 0.6667.
    let dir = tempfile::tempdir().unwrap();
    let mut records = Vec::new();
    for (rep, (fa, fb)) in [(1.0, 2.0), (3.0, 4.0), (5.0, 6.0)].into_iter().enumerate() {
        records.push(fixtures::record("x", "a", rep as u32, &[(1, fa)], 10));
        records.push(fixtures::record("x", "b", rep as u32, &[(1, fb)], 10));
    }
    render(dir.path(), &records, &[], &settings()).unwrap();
    let md = read(dir.path(), "report.md");
    assert!(
        md.contains(
            "- on `x`, `a` has the lowest median; undecided against `b` (p = 0.7, A12 = 0.6667)"
        ),
        "{md}"
    );
}

#[test]
fn verdicts_flag_unequal_budgets() {
    // Equal budgets (1000 evaluations each, as in the fixtures): no warning.
    let (dir, _) = rendered();
    assert!(!read(dir.path(), "report.md").contains("unequal budgets"));
    // b's runs spend twice a's evaluations: the verdict says the final values compare
    // unequal costs, with both medians.
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    for r in records.iter_mut().filter(|r| r.optimizer == "b") {
        r.evaluations = 2000;
    }
    render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    let md = read(dir.path(), "report.md");
    let line = md
        .lines()
        .find(|l| l.starts_with("- on `sphere?dim=2`"))
        .unwrap();
    assert!(
        line.contains("**unequal budgets** (median evaluations: `a` 1000, `b` 2000)"),
        "{line}"
    );
}

/// The tick labels of one axis with their positions.
type Axis = Vec<(String, (i64, i64))>;

/// The tick labels of every axis of `svg` (plotters' layout: y tick labels are
/// end-anchored and vertically centred, `dy="0.5ex"`; x tick labels are centred and hang
/// from their tick, `dy="0.76em"`), each as `(label, position)`. Stacked panels share the
/// x of their y labels, so a run of y labels ends at any centred text between two of
/// them (the x labels and caption of the next panel).
fn axes_of(svg: &str) -> Vec<Axis> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let texts: Vec<(String, i64, i64, &str, &str)> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text") && n.attribute("transform").is_none())
        .map(|n| {
            let num = |a: &str| n.attribute(a).and_then(|v| v.parse::<f64>().ok()).unwrap() as i64;
            (
                n.text().unwrap_or("").trim().to_owned(),
                num("x"),
                num("y"),
                n.attribute("text-anchor").unwrap_or(""),
                n.attribute("dy").unwrap_or(""),
            )
        })
        .filter(|t| !t.0.is_empty())
        .collect();
    let centred: Vec<i64> = texts
        .iter()
        .filter(|t| t.3 == "middle")
        .map(|t| t.2)
        .collect();
    let mut axes = Vec::new();
    let mut by_x: std::collections::BTreeMap<i64, Vec<(String, i64)>> = Default::default();
    let mut by_y: std::collections::BTreeMap<i64, Axis> = Default::default();
    for (text, x, y, anchor, dy) in &texts {
        match (*anchor, *dy) {
            ("end", "0.5ex") => by_x.entry(*x).or_default().push((text.clone(), *y)),
            ("middle", "0.76em") => by_y.entry(*y).or_default().push((text.clone(), (*x, *y))),
            _ => {}
        }
    }
    for (x, mut labels) in by_x {
        labels.sort_by_key(|l| l.1);
        let mut axis: Axis = Vec::new();
        for (text, y) in labels {
            let last = axis.last().map(|l| l.1.1);
            if last.is_some_and(|ly| centred.iter().any(|&c| c > ly && c < y)) {
                axes.push(std::mem::take(&mut axis));
            }
            axis.push((text, (x, y)));
        }
        axes.push(axis);
    }
    axes.extend(by_y.into_values());
    axes
}

/// Two different positions on one axis with the same label.
fn repeated_label(axis: &[(String, (i64, i64))]) -> Option<String> {
    let mut seen: std::collections::BTreeMap<&str, (i64, i64)> = Default::default();
    for (text, pos) in axis {
        match seen.insert(text, *pos) {
            Some(p) if p != *pos => return Some(text.clone()),
            _ => {}
        }
    }
    None
}

#[test]
fn no_axis_has_two_equal_tick_labels() {
    // The box plot of path@s1: final values between 0.0789 and 0.0826, labelled
    // 0.079, 0.08, 0.08, 0.081, ... before.
    let dir = tempfile::tempdir().unwrap();
    let mut records = fixtures::records("sphere?dim=2");
    records.extend(fixtures::records("corridor"));
    for (rep, v) in [0.0789, 0.0801, 0.0813, 0.0826].into_iter().enumerate() {
        let rep = rep as u32;
        records.push(fixtures::record(
            "narrow",
            "a",
            rep,
            &[(1, 0.5), (90, v)],
            100,
        ));
        records.push(fixtures::record(
            "narrow",
            "b",
            rep,
            &[(1, 0.5), (80, v + 1e-4)],
            100,
        ));
    }
    let out = render(dir.path(), &records, &fixtures::problems(), &settings()).unwrap();
    let svgs: Vec<_> = out
        .files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "svg"))
        .collect();
    assert!(svgs.len() > 10, "{svgs:?}");
    let mut axes_seen = 0;
    for f in svgs {
        let svg = std::fs::read_to_string(f).unwrap();
        for axis in axes_of(&svg) {
            axes_seen += 1;
            if let Some(l) = repeated_label(&axis) {
                panic!(
                    "{}: tick label {l} twice on one axis: {axis:?}",
                    f.display()
                );
            }
        }
    }
    assert!(axes_seen > 20, "{axes_seen} axes");
    // The narrow box plot: steps of 0.0005 need four decimals.
    let boxes = read(dir.path(), "charts/final_narrow.svg");
    assert!(
        boxes.contains("\n0.0795\n") && boxes.contains("\n0.0800\n"),
        "{boxes}"
    );
    // The checker itself finds the old labels' repetition.
    let old = [("0.08", (76, 200)), ("0.08", (76, 180))].map(|(t, p)| (t.to_owned(), p));
    assert_eq!(repeated_label(&old).as_deref(), Some("0.08"));
}

/// The robot's tracking series (the paper's Figs. 13-21: x, y and rotation against the
/// reference, the three actuator forces) become two figures of three panels each.
#[test]
fn tracking_series_are_two_figures_of_panels() {
    let built = optbench::Registry::default()
        .problem(&"path@s1".parse::<optbench::registry::Spec>().unwrap())
        .unwrap();
    let check = built
        .problem
        .downstream()
        .expect("path has a downstream check");
    // The README's point: L = 0.0791201617794.
    let x = [0.017, 0.024, 0.031, 0.0285, 0.047, 0.0655];
    let verdict = check.check(&x).unwrap();
    assert_eq!(verdict.series.len(), 9);
    let figs = optbench::report::series_svgs(&verdict.series, "best of coa");
    let names: Vec<&str> = figs.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(
        names,
        ["position_x-position_y-rotation", "force_1-force_2-force_3"]
    );
    for (name, svg) in &figs {
        let svg = svg.as_ref().unwrap_or_else(|e| panic!("{name}: {e}"));
        roxmltree::Document::parse(svg).unwrap();
        for panel in name.split('-') {
            assert_eq!(
                svg.matches(&format!(">\n{panel}\n</text>")).count(),
                1,
                "{name}: caption {panel}"
            );
        }
    }
}
