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
        // The score both across-problem tests take: the relative difference of the medians
        // (their precisions, the optimum 0 being known, floored at 1e-8: the medians here).
        let d: Vec<f64> = column(x)
            .iter()
            .zip(column(y))
            .map(|(a, b)| optbench::stats::relative_difference(*a, b))
            .collect();
        let t = optbench::stats::signed_rank(&d, &[0.0; 5]).unwrap();
        assert_eq!(pair["p"].as_f64().unwrap(), t.p, "{x} vs {y}");
        assert_eq!(pair["w"].as_f64().unwrap(), t.statistic);
        assert_eq!(pair["w_plus"].as_f64().unwrap(), t.w_plus);
        assert_eq!(pair["method"], serde_json::to_value(t.method).unwrap());
        raw.push(t.p);
    }
    for (pair, holm) in pairs.iter().zip(optbench::stats::holm(&raw)) {
        assert_eq!(pair["p_holm"].as_f64().unwrap(), holm);
    }
    // a vs b: scores -1/3, -1/11, -3/13, 1/8, -1/6: no ties, so SciPy's rule takes the
    // exact distribution (the raw differences -0.5, -0.2, -0.9, 0.5, -1 tie at 0.5).
    assert_eq!(pairs[0]["method"], "exact");
    assert!(pairs[0]["why"].as_str().unwrap().contains("no ties"));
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
    assert_eq!(
        power[0][5..],
        [
            "alpha used",
            "power vs minimal (prospective)",
            "runs for 0.8 vs minimal (prospective)",
            "power vs observed (post hoc)",
            "runs for 0.8 vs observed (post hoc)"
        ]
    );
    // One pair: Holm's first step is alpha itself.
    assert_eq!(power[1][5], "0.05");
    // Post hoc, at the observed A12 = 2/3: as above.
    assert_eq!(power[1][9], "48");
    let w: f64 = power[1][8].parse().unwrap();
    assert!((w - 0.1051).abs() < 5e-4, "{w}");
    // Prospective, at the minimal A12 = 0.64: N = (1.96 + 0.8416)^2 / (3 * 0.14^2) = 133.5,
    // 67 runs per optimiser; power with 3 runs Phi(sqrt(18) 0.14 - 1.96) = Phi(-1.366) = 0.086.
    assert_eq!(power[1][7], "67");
    let w: f64 = power[1][6].parse().unwrap();
    assert!((w - 0.0860).abs() < 5e-4, "{w}");
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        md.contains("underpowered: on `x`, `a` vs `b`") && md.contains("67 runs per optimiser"),
        "{md}"
    );
    // A third optimiser makes 3 pairs: the verdicts' level is alpha / 3 at Holm's first
    // step, z_{1 - 0.05/6} = 2.39398, so the observed A12 = 2/3 needs
    // ceil((2.39398 + 0.84162)^2 * 12 / 2) = ceil(62.81) = 63 runs (48 at the unadjusted alpha).
    for rep in 0..3u32 {
        records.push(fixtures::record(
            "x",
            "c",
            rep,
            &[(1, 10.0 + f64::from(rep))],
            10,
        ));
    }
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    let power = csv(dir.path(), "power");
    let ab = power.iter().find(|r| r[1] == "a" && r[2] == "b").unwrap();
    assert_eq!(ab[9], "63", "{power:?}");
}

/// Every string under a key `verdict` in `v`, with its JSON path.
fn verdicts(v: &Value, path: &str, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = format!("{path}/{k}");
                match (k.as_str(), x) {
                    ("verdict", Value::String(s)) => out.push((p, s.clone())),
                    _ => verdicts(x, &p, out),
                }
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                verdicts(x, &format!("{path}/{i}"), out);
            }
        }
        _ => {}
    }
}

/// 8 bbob-like problems with a known optimum `f_opt`, 3 optimisers, 3 runs each at
/// `f_opt + 1.1 d`, `f_opt + d` and `f_opt + 0.9 d` (median precision d): on problem i,
/// `a` has d = 0.01 (i + 1), `b` d (1 + 0.001 (i + 1)) (within the 1 % rope of `a`), `c`
/// d (3 + 0.1 i) (far above both).
fn offset_records(f_opt: f64) -> Vec<RunRecord> {
    let mut out = Vec::new();
    for i in 0..8 {
        let d = 0.01 * f64::from(i + 1);
        let precisions = [
            d,
            d * (1.0 + 0.001 * f64::from(i + 1)),
            d * (3.0 + 0.1 * f64::from(i)),
        ];
        for (o, p) in OPTIMIZERS.iter().zip(precisions) {
            for (rep, f) in [1.1 * p, p, 0.9 * p].into_iter().enumerate() {
                let trace = [(1, f_opt + 100.0), (50, f_opt + f)];
                let mut r = fixtures::record(&format!("bbob{i}"), o, rep as u32, &trace, 100);
                r.optimum = Some(f_opt);
                out.push(r);
            }
        }
    }
    out
}

#[test]
fn adding_1000_to_every_value_of_a_bbob_problem_leaves_every_across_problem_verdict_unchanged() {
    let (d0, d1) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    fixtures::render(d0.path(), &offset_records(0.0), &[], &settings()).unwrap();
    fixtures::render(d1.path(), &offset_records(1000.0), &[], &settings()).unwrap();
    let (s0, s1) = (summary(d0.path()), summary(d1.path()));
    let (mut v0, mut v1) = (Vec::new(), Vec::new());
    verdicts(&s0, "", &mut v0);
    verdicts(&s1, "", &mut v1);
    assert_eq!(v0, v1);
    // The verdicts are not all alike: a vs b within the rope, a and b far better than c.
    let across: Vec<&str> = v0
        .iter()
        .filter(|(p, _)| p.starts_with("/ranking/"))
        .map(|(_, v)| v.as_str())
        .collect();
    assert!(
        across.contains(&"equivalent") && across.contains(&"better"),
        "{v0:?}"
    );
    let r0 = &s0["ranking"];
    let r1 = &s1["ranking"];
    assert_eq!(r0["friedman"]["mean_ranks"], r1["friedman"]["mean_ranks"]);
    assert_eq!(r0["friedman"]["permutation"], r1["friedman"]["permutation"]);
    for (a, b) in r0["signed_rank"]["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .zip(r1["signed_rank"]["pairs"].as_array().unwrap())
    {
        assert_eq!((&a["p"], &a["p_holm"]), (&b["p"], &b["p_holm"]));
    }
    for (a, b) in r0["bayes"]
        .as_array()
        .unwrap()
        .iter()
        .zip(r1["bayes"].as_array().unwrap())
    {
        for k in ["p_first_better", "p_equivalent", "p_second_better"] {
            let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
            assert!((x - y).abs() < 1e-9, "{k}: {x} vs {y}");
        }
    }
    // The score is named, and is the precision on every problem.
    let md = std::fs::read_to_string(d1.path().join("report.md")).unwrap();
    assert!(
        md.contains("precisions f - f_opt (floored at 1e-8)"),
        "{md}"
    );
}

#[test]
fn a_difference_inside_the_margin_is_equivalent_in_the_pairwise_table_and_the_verdicts() {
    // Every run of a ends below every run of b (exact rank-sum p = 2 / C(20, 10) = 1.1e-5),
    // but the medians differ by 0.2 %: inside the 1 % rope.
    let mut records = Vec::new();
    for rep in 0..10 {
        let e = 1e-4 * f64::from(rep);
        records.push(fixtures::record(
            "q",
            "a",
            rep,
            &[(1, 100.0), (50, 1.0 + e)],
            100,
        ));
        records.push(fixtures::record(
            "q",
            "b",
            rep,
            &[(1, 100.0), (50, 1.002 + e)],
            100,
        ));
    }
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    let rows = csv(dir.path(), "pairwise");
    let col = |name: &str| rows[0].iter().position(|h| h == name).unwrap();
    assert_eq!(rows[1][col("verdict")], "equivalent", "{rows:?}");
    assert!(rows[1][col("p (Holm)")].parse::<f64>().unwrap() < 1e-4);
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(md.contains("equivalent to `b`"), "{md}");
    assert!(!md.contains("beats"), "{md}");
    // With no margin the same runs are "better".
    let strict = ReportSettings {
        rope: 0.0,
        ..settings()
    };
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &strict).unwrap();
    let rows = csv(dir.path(), "pairwise");
    assert_eq!(rows[1][col("verdict")], "better", "{rows:?}");
}

#[test]
fn three_problems_say_that_no_signed_rank_pair_can_be_significant() {
    // The first three problems of the ranked fixture (k = 3, N = 3): the smallest signed-rank
    // p is 2 / 2^3 = 0.25, Friedman's 1 / 3!^2 = 1/36, the prior's share 0.5 / 3.5.
    let records: Vec<RunRecord> = ranked_records()
        .into_iter()
        .filter(|r| ["q0", "q1", "q2"].contains(&r.problem.as_str()))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    fixtures::render(dir.path(), &records, &[], &settings()).unwrap();
    let s = summary(dir.path());
    let design = &s["ranking"]["design"];
    assert_eq!(design["signed_rank_p_min"].as_f64(), Some(0.25));
    assert_eq!(design["friedman_p_min"].as_f64(), Some(1.0 / 36.0));
    assert_eq!(design["prior_share"].as_f64(), Some(0.5 / 3.5));
    assert_eq!(design["supports_pairwise"], false);
    let md = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        md.contains("With 3 problems no signed-rank pair can reach alpha = 0.05"),
        "{md}"
    );
    for pair in s["ranking"]["signed_rank"]["pairs"].as_array().unwrap() {
        assert_ne!(pair["verdict"], "better");
        assert_ne!(pair["verdict"], "worse");
    }
}
