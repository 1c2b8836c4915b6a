//! The keys of the paper's `summary.json` are pinned: the key paths (not the values) of
//! a reduced experiments/paper.toml's summary are compared with the checked-in list
//! `tests/data/paper_summary_keys.txt`, so a key added or removed fails here until the
//! list is updated on purpose (and the change is then in its diff).
//!
//! A path joins object keys with `.`; an array's elements are `[]` (the union of their
//! keys), so the number of runs, problems or pairs does not matter. Keys present only for
//! some outcomes (a claim's `condition` exists only when it "holds only when") are as this
//! seed's reduced run gives them.

mod common;

use serde_json::Value;
use std::collections::BTreeSet;

/// Every key path of `v` under `at`.
fn paths(v: &Value, at: &str, out: &mut BTreeSet<String>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                let p = if at.is_empty() {
                    k.clone()
                } else {
                    format!("{at}.{k}")
                };
                out.insert(p.clone());
                paths(x, &p, out);
            }
        }
        Value::Array(items) => {
            for x in items {
                paths(x, &format!("{at}[]"), out);
            }
        }
        _ => {}
    }
}

const LIST: &str = "tests/data/paper_summary_keys.txt";

#[test]
fn the_paper_summary_has_exactly_the_listed_keys() {
    let dir = tempfile::tempdir().unwrap();
    let out = common::run_reduced_paper(dir.path(), "");
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let mut have = BTreeSet::new();
    paths(&summary, "", &mut have);
    let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(LIST);
    if std::env::var_os("OPTBENCH_WRITE_KEYS").is_some() {
        let text: String = have.iter().map(|p| format!("{p}\n")).collect();
        std::fs::write(&file, text).unwrap();
    }
    let listed: BTreeSet<String> = std::fs::read_to_string(&file)
        .unwrap_or_else(|e| panic!("{LIST}: {e}"))
        .lines()
        .filter(|l| !l.is_empty())
        .map(str::to_owned)
        .collect();
    let added: Vec<&String> = have.difference(&listed).collect();
    let removed: Vec<&String> = listed.difference(&have).collect();
    assert!(
        added.is_empty() && removed.is_empty(),
        "summary.json's keys changed; if on purpose, update {LIST} (OPTBENCH_WRITE_KEYS=1 \
         cargo test --test paper_summary_keys writes it) and say so in the change's note.\n\
         added: {added:#?}\nremoved: {removed:#?}"
    );
    // The walk sees what it must (so an empty list cannot pass): keys at every depth.
    assert!(have.contains("views[].summary.problems[].pairwise[].p_holm"));
    assert!(have.contains("sections.claims.claims[].verdict"));
}
