//! Families of Holm's correction: by default each problem's pairwise tests are one
//! family (and each view's signed-rank pairs across problems another); with `[report]
//! holm_family = "report"` every pairwise test of the report is one family. The adjusted
//! p-values of `summary.json` are checked against Holm's step-down procedure computed
//! here, independently of the code under test.

mod common;

use serde_json::Value;

/// Holm (1979) by its definition: sort ascending, the i-th smallest (from 0) times
/// m - i, a running maximum, capped at 1; returned in the input's order.
fn holm_by_hand(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (i, &k) in order.iter().enumerate() {
        running = running.max(((m - i) as f64 * p[k]).min(1.0));
        out[k] = running;
    }
    out
}

/// One pairwise test of `summary.json`: where, raw p, adjusted p and the family it says.
struct Test {
    at: String,
    p: f64,
    p_holm: f64,
    family: Value,
}

/// Every pairwise test of the report, view by view: each problem's rank-sum pairs, then
/// the signed-rank pairs across problems; last the claims' early comparisons (their
/// adjusted p is `early_p_holm`, absent without the report's one family: then NaN).
fn tests_of(summary: &Value) -> Vec<Test> {
    let mut out = Vec::new();
    for v in summary["views"].as_array().expect("views") {
        let view = v["view"].as_str().unwrap();
        let s = &v["summary"];
        for p in s["problems"].as_array().unwrap() {
            for x in p["pairwise"].as_array().unwrap() {
                out.push(Test {
                    at: format!("{view} {} {} {}", p["problem"], x["first"], x["second"]),
                    p: x["p"].as_f64().unwrap(),
                    p_holm: x["p_holm"].as_f64().unwrap(),
                    family: p["family"].clone(),
                });
            }
        }
        let sr = &s["ranking"]["signed_rank"];
        for x in sr["pairs"].as_array().unwrap() {
            out.push(Test {
                at: format!("{view} across {} {}", x["first"], x["second"]),
                p: x["p"].as_f64().unwrap(),
                p_holm: x["p_holm"].as_f64().unwrap(),
                family: sr["family"].clone(),
            });
        }
    }
    let claims = summary["sections"]["claims"]["claims"].as_array().unwrap();
    for c in &claims[0]["cases"].as_array().unwrap()[..] {
        out.push(Test {
            at: format!("claims early {}", c["case"]),
            p: c["early_p"].as_f64().unwrap(),
            p_holm: c["early_p_holm"].as_f64().unwrap_or(f64::NAN),
            family: Value::Null,
        });
    }
    out
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-300)
}

fn summary(out: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn one_family_across_views_is_holm_over_every_pairwise_test() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let union = summary(&common::run_reduced_paper(
        a.path(),
        "holm_family = \"report\"",
    ));
    let apart = summary(&common::run_reduced_paper(b.path(), ""));
    assert_eq!(union["settings"]["holm_family"], "report");
    assert_eq!(apart["settings"]["holm_family"], "problem");

    // With the key: one family of every test, Holm over all of them.
    let all = tests_of(&union);
    // The paper: 5 optimisers on 3 scenarios (10 pairs each, 10 across) and COA vs GA
    // on the same 3 (1 pair each, 1 across); the claims compare COA and GA early on in
    // each of the 3 scenarios of both views.
    let early = 2 * 3;
    assert_eq!(all.len(), 3 * 10 + 10 + 3 + 1 + early);
    let raw: Vec<f64> = all.iter().map(|t| t.p).collect();
    let expected = holm_by_hand(&raw);
    for (t, e) in all.iter().zip(&expected) {
        assert!(
            close(t.p_holm, *e),
            "{}: p (Holm) {} by hand {e}",
            t.at,
            t.p_holm
        );
        if t.family.is_null() {
            continue;
        }
        assert_eq!(t.family["scope"], "report", "{}", t.at);
        assert_eq!(t.family["tests"], all.len(), "{}", t.at);
        assert_eq!(t.family["correction"], "holm", "{}", t.at);
    }
    // The same raw tests without the key (the same runs): each problem its own family,
    // each view's pairs across problems another.
    let each = tests_of(&apart);
    assert_eq!(
        each.iter().map(|t| t.p).collect::<Vec<_>>(),
        raw,
        "the raw p-values do not depend on the family"
    );
    // Without the key the early comparisons are uncorrected.
    assert!(each[each.len() - early..].iter().all(|t| t.p_holm.is_nan()));
    let each = &each[..each.len() - early];
    let mut families: std::collections::BTreeMap<String, Vec<usize>> = Default::default();
    for (i, t) in each.iter().enumerate() {
        let key = t.at.rsplitn(3, ' ').nth(2).unwrap().to_owned();
        families.entry(key).or_default().push(i);
    }
    assert_eq!(families.len(), 3 + 1 + 3 + 1, "{:?}", families.keys());
    for (key, members) in &families {
        let raw: Vec<f64> = members.iter().map(|&i| each[i].p).collect();
        for (&i, e) in members.iter().zip(holm_by_hand(&raw)) {
            let t = &each[i];
            assert!(
                close(t.p_holm, e),
                "{}: p (Holm) {} by hand {e}",
                t.at,
                t.p_holm
            );
            assert_eq!(t.family["scope"], "problem", "{key}");
            assert_eq!(t.family["tests"], members.len(), "{key}");
        }
    }
    // A larger family corrects at least as much, and here strictly more somewhere.
    assert!(
        all.iter()
            .zip(each)
            .all(|(u, e)| u.p_holm >= e.p_holm - 1e-15)
    );
    assert!(all.iter().zip(each).any(|(u, e)| u.p_holm > e.p_holm));

    // Each table of pairwise tests says its family, in report.md too.
    let md = std::fs::read_to_string(a.path().join("out/report.md")).unwrap();
    let said = format!("Holm over all {} pairwise tests of the report", all.len());
    assert!(md.matches(&said).count() >= 2 * 4, "{said}");
    assert!(md.contains(&format!(
        "Family and correction: Holm over all {} pairwise tests of the report, the early \
         comparisons among them",
        all.len()
    )));
    let md = std::fs::read_to_string(b.path().join("out/report.md")).unwrap();
    assert!(md.contains(
        "Family and correction: Holm over the 10 pairs of each of `path@s1`, `path@s2`, `path@s3`."
    ));
    assert!(md.contains("Holm over the 10 pairs of this view across problems"));
    assert!(md.contains(
        "Family and correction: Holm over the 1 pair of each of `path@s1`, `path@s2`, `path@s3`."
    ));
}
