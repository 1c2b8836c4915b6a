//! The statistics across problems in the report: pairwise signed-rank tests equal to
//! `optbench_stats::signed_rank` on hand-computed medians, Bayesian probabilities that
//! sum to 1, performance and data profiles worked out by hand, byte-identical
//! re-rendering.

mod fixtures;

use optbench::record::RunRecord;
use optbench::report::ReportSettings;
use serde_json::Value;
use std::path::Path;

fn settings() -> ReportSettings {
    ReportSettings {
        name: "stats".into(),
        target_precisions: vec![0.1],
        ..ReportSettings::default()
    }
}

/// 5 problems, 3 optimisers, 3 runs each: the runs of `o` on problem `q{i}` end at
/// `1.1 v`, `v` and `0.9 v` with `v = V[o][i]`, so the median is `v`.
const V: [[f64; 5]; 3] = [
    [1.0, 2.0, 3.0, 4.0, 5.0],
    [1.5, 2.2, 3.9, 3.5, 6.0],
    [3.0, 1.0, 5.0, 6.0, 9.0],
];
const OPTIMIZERS: [&str; 3] = ["a", "b", "c"];

fn ranked_records() -> Vec<RunRecord> {
    let mut out = Vec::new();
    for (o, values) in OPTIMIZERS.iter().zip(V) {
        for (i, v) in values.iter().enumerate() {
            for (rep, f) in [1.1 * v, *v, 0.9 * v].into_iter().enumerate() {
                let trace = [(1, 100.0), (50, f)];
                out.push(fixtures::record(
                    &format!("q{i}"),
                    o,
                    rep as u32,
                    &trace,
                    100,
                ));
            }
        }
    }
    out
}

fn summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn signed_rank_table_equals_the_stats_crate_on_the_medians() {
    let dir = tempfile::tempdir().unwrap();
    let records = ranked_records();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    // The medians by hand, from the records.
    let med = |o: &str, i: usize| -> f64 {
        let p = format!("q{i}");
        median(
            records
                .iter()
                .filter(|r| r.optimizer == o && r.problem == p)
                .map(|r| r.best_f.unwrap())
                .collect(),
        )
    };
    let column = |o: &str| -> Vec<f64> { (0..5).map(|i| med(o, i)).collect() };
    let s = summary(dir.path());
    let pairs = s["ranking"]["signed_rank"]["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 3);
    let mut raw = Vec::new();
    for pair in pairs {
        let (x, y) = (
            pair["first"].as_str().unwrap(),
            pair["second"].as_str().unwrap(),
        );
        let t = optbench::stats::signed_rank(&column(x), &column(y)).unwrap();
        assert_eq!(pair["p"].as_f64().unwrap(), t.p, "{x} vs {y}");
        assert_eq!(pair["w"].as_f64().unwrap(), t.statistic);
        assert_eq!(pair["w_plus"].as_f64().unwrap(), t.w_plus);
        assert_eq!(pair["method"], serde_json::to_value(t.method).unwrap());
        raw.push(t.p);
    }
    for (pair, holm) in pairs.iter().zip(optbench::stats::holm(&raw)) {
        assert_eq!(pair["p_holm"].as_f64().unwrap(), holm);
    }
    // a vs b: differences -0.5, -0.2, -0.9, 0.5, -1: |d| = 0.5 tied, so SciPy's rule
    // takes the exact sign-flip (permutation) distribution; b vs c has no tie: exact.
    assert_eq!(pairs[0]["method"], "permutation");
    assert!(pairs[0]["why"].as_str().unwrap().contains("2^5 sign flips"));
    assert_eq!(pairs[2]["method"], "exact");
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(md.contains("Pairwise Wilcoxon signed-rank tests"), "{md}");
    assert!(md.contains("mean-rank post-hoc test"), "{md}");
    assert!(md.contains("charts/cd_signed_rank.svg"), "{md}");
}

#[test]
fn bayesian_probabilities_sum_to_one_per_pair_and_rerendering_is_byte_identical() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let records = ranked_records();
    fixtures::render(d1.path(), &records, &[], &settings()).unwrap();
    fixtures::render(d2.path(), &records, &[], &settings()).unwrap();
    let s = summary(d1.path());
    let bayes = s["ranking"]["bayes"].as_array().unwrap();
    assert_eq!(bayes.len(), 3);
    for b in bayes {
        let sum: f64 = ["p_first_better", "p_equivalent", "p_second_better"]
            .iter()
            .map(|k| b[*k].as_f64().unwrap())
            .sum();
        assert!((sum - 1.0).abs() < 1e-12, "{b}");
        assert_eq!(b["samples"], 50_000);
        assert_eq!(b["rope"], 0.01);
    }
    // a is lower than c on 4 of 5 problems by far more than the rope.
    assert!(
        bayes[1]["p_first_better"].as_f64().unwrap() > 0.5,
        "{}",
        bayes[1]
    );
    for rel in [
        "report.md",
        "summary.json",
        "tables/bayes_signed_rank.csv",
        "tables/signed_rank.csv",
    ] {
        let (a, b) = (
            std::fs::read(d1.path().join(rel)).unwrap(),
            std::fs::read(d2.path().join(rel)).unwrap(),
        );
        assert!(a == b, "{rel} differs between two renderings");
    }
    for entry in std::fs::read_dir(d1.path().join("charts")).unwrap() {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap();
        let other = std::fs::read(d2.path().join("charts").join(name)).unwrap();
        assert!(
            std::fs::read(&p).unwrap() == other,
            "{} differs",
            p.display()
        );
    }
    let md = std::fs::read_to_string(d1.path().join("report.md")).unwrap();
    assert!(md.contains("charts/bayes_a_c.svg"), "{md}");
}

/// The CSV rows of `tables/<name>.csv` (no field quoted in these tables).
fn csv(dir: &Path, name: &str) -> Vec<Vec<String>> {
    std::fs::read_to_string(dir.join(format!("tables/{name}.csv")))
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn profiles_hold_the_hand_computed_values() {
    // Two problems of 2 variables, two optimisers, 3 identical runs each, all starting at
    // f_0 = 10; tau = 1e-3.
    // p1: a ends at 0.001 (evaluation 20), b at 0.005 (evaluation 40). f_L = 0.001, the
    //     test passes at f <= 0.001 + 1e-3 (10 - 0.001) = 0.010999: a at 20, b at 40.
    // p2: a ends at 0.5 (evaluation 30), b at 0.002 (evaluation 10). f_L = 0.002, target
    //     0.011998: a never, b at 10.
    // Costs [[20, 40], [inf, 10]]; ratios [[1, 2], [inf, 1]]; simplex gradients (n + 1 = 3)
    // [[6.67, 13.3], [inf, 3.33]].
    let runs = [
        ("p1", "a", 20, 0.001),
        ("p1", "b", 40, 0.005),
        ("p2", "a", 30, 0.5),
        ("p2", "b", 10, 0.002),
    ];
    let mut records = Vec::new();
    for (p, o, at, f) in runs {
        for rep in 0..3 {
            records.push(fixtures::record(p, o, rep, &[(1, 10.0), (at, f)], 100));
        }
    }
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    let costs = csv(dir.path(), "profile_costs");
    assert_eq!(costs[0], ["problem", "dim", "a", "b"]);
    assert_eq!(costs[1], ["p1", "2", "20", "40"]);
    assert_eq!(costs[2], ["p2", "2", "inf", "10"]);
    let perf = csv(dir.path(), "performance_profile");
    assert_eq!(perf[0], ["ratio r", "a", "b"]);
    // r = 1: a best on p1, b on p2; r = 2: b within 2x on p1 too; a never on p2. The
    // table stops at the largest finite ratio, 2.
    assert_eq!(
        perf[1..],
        [
            ["1", "0.5", "0.5"],
            ["1.5", "0.5", "0.5"],
            ["2", "0.5", "1"]
        ]
    );
    let data = csv(dir.path(), "data_profile");
    assert_eq!(data[0], ["kappa", "a", "b"]);
    // a solves p1 at 6.67; b p2 at 3.33 and p1 at 13.3 (the table stops at 20).
    let expected = [
        ["1", "0", "0"],
        ["2", "0", "0"],
        ["5", "0", "0.5"],
        ["10", "0.5", "0.5"],
        ["20", "0.5", "1"],
    ];
    assert_eq!(data[1..], expected);
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        md.contains("charts/performance_profile.svg") && md.contains("charts/data_profile.svg")
    );
}

#[test]
fn an_underpowered_no_difference_verdict_says_how_many_runs_are_needed() {
    // a ends at 1, 3, 5 and b at 2, 4, 6 on one problem: p = 0.7, A12 (a lower) = 2/3.
    // Noether: N = (1.96 + 0.8416)^2 / (3 (1/6)^2) = 94.19, 48 runs per optimiser; the
    // power with 3 runs is Phi(sqrt(3 * 6) / 6 - 1.96) = Phi(-1.2529) = 0.1051.
    let mut records = Vec::new();
    for (rep, (fa, fb)) in [(1.0, 2.0), (3.0, 4.0), (5.0, 6.0)].into_iter().enumerate() {
        records.push(fixtures::record("x", "a", rep as u32, &[(1, fa)], 10));
        records.push(fixtures::record("x", "b", rep as u32, &[(1, fb)], 10));
    }
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    let power = csv(dir.path(), "power");
    assert_eq!(power[0][5..], ["power", "runs for 0.8"]);
    assert_eq!(power[1][6], "48");
    let w: f64 = power[1][5].parse().unwrap();
    assert!((w - 0.1051).abs() < 5e-4, "{w}");
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        md.contains("underpowered: on `x`, `a` vs `b`") && md.contains("48 runs per optimiser"),
        "{md}"
    );
}
