//! Experiment identity: a stable hash of everything that determines the records.
//!
//! # Algorithm
//! The fingerprint is the SHA-256 (FIPS 180-4, the `sha2` crate) of one canonical JSON
//! document, written as 64 lower-case hex digits. Canonical JSON here means: object keys
//! sorted by their UTF-8 bytes, no whitespace, strings escaped as `serde_json` escapes them,
//! numbers as `serde_json` prints them (integers exactly, floats in their shortest
//! round-trip form). The document is
//!
//! ```json
//! {"budget":{"evaluations":20000,"iterations":null},
//!  "downstream_every_run":false,
//!  "optimizers":[{"label":"coa","params":{...}}, ...],
//!  "problems":[{"files":[{"param":"scenario","sha256":"...","value":"s.toml"}],
//!               "label":"path?scenario=s.toml","params":{...}}, ...],
//!  "record_format":2,
//!  "repetitions":10,
//!  "seed":"2015"}
//! ```
//!
//! - `seed` is the master seed as a decimal string (so all of `u64` is exact);
//! - `problems` and `optimizers` are sorted by label: their order in the file changes the
//!   report's layout, not a record;
//! - `params` are the fully resolved parameters (defaults, preset, overrides), as stored
//!   in every record; a parameter naming a file keeps the value as written, and `files`
//!   adds the SHA-256 of the file's content, so editing a scenario file changes the
//!   fingerprint while moving the results directory (with its `inputs/` copies) does not;
//! - `budget.evaluations_per_dim` is present only when the file sets it (then
//!   `budget.evaluations` is the largest per-run budget of the grid);
//! - `record_format` is [`RECORD_FORMAT`];
//! - `plugin` is present in a problem or optimiser entry only for an external plugin: its
//!   identity (the command as written, the protocol version, the name, version and
//!   libraries its `hello` reported), so a library upgrade changes the fingerprint;
//! - `views` is present only when the file has `[[views]]` (so the document of an
//!   experiment without views is unchanged): one object per view in file order,
//!   `{"budget":{"evaluations":..,"iterations":..},"name":"fair","optimizers":[labels]}`
//!   with the labels in the view's order, and `budget` the view's own (or `[budget]`'s).
//!
//! Not part of it: the name, `description`, `out`, and `[report]` (title, targets, sweeps,
//! alpha ...): they change what the report says, not what a run computes.

use super::View;
use crate::registry::{BuiltOptimizer, BuiltProblem};
use optbench_store::hash::sha256_hex;
use optbench_store::inputs::InputFile;
use optbench_store::record::Budget;
use serde_json::{Value, json};

/// The version of the record format (`results.jsonl` line schema and the meaning of its
/// fields). Part of the fingerprint, so records of another format are never mixed in.
pub const RECORD_FORMAT: u32 = 2;

/// What the fingerprint is computed from (borrowed from a checked experiment).
#[derive(Debug, Clone, Copy)]
pub struct Identity<'a> {
    /// Master seed.
    pub seed: u64,
    /// Repetitions per (problem, optimiser).
    pub repetitions: u32,
    /// Per-run budget.
    pub budget: Budget,
    /// `[budget] evaluations_per_dim`, when the budget scales with the dimension.
    pub evaluations_per_dim: Option<u64>,
    /// Whether every record carries a downstream check.
    pub downstream_every_run: bool,
    /// The problems.
    pub problems: &'a [BuiltProblem],
    /// The optimisers.
    pub optimizers: &'a [BuiltOptimizer],
    /// The files the problems read.
    pub inputs: &'a [InputFile],
    /// The views (one unnamed view without `[[views]]`, which adds nothing).
    pub views: &'a [View],
}

impl Identity<'_> {
    /// The canonical document the fingerprint hashes (see the module docs).
    pub fn document(&self) -> String {
        let mut problems: Vec<Value> = self
            .problems
            .iter()
            .map(|p| {
                let files: Vec<Value> = self
                    .inputs
                    .iter()
                    .filter(|f| f.problem == p.label)
                    .map(|f| json!({"param": f.param, "value": f.value, "sha256": f.sha256}))
                    .collect();
                let mut entry = json!({"label": p.label, "params": p.params, "files": files});
                if let Some(identity) = &p.plugin {
                    entry["plugin"] = identity.clone();
                }
                entry
            })
            .collect();
        let mut optimizers: Vec<Value> = self
            .optimizers
            .iter()
            .map(|o| {
                let mut entry = json!({"label": o.label, "params": o.params});
                if let Some(identity) = &o.plugin {
                    entry["plugin"] = identity.clone();
                }
                if !o.adaptations.is_empty() {
                    let names: Vec<&str> = o.adaptations.iter().map(|a| a.name()).collect();
                    entry["adapt"] = json!(names);
                }
                entry
            })
            .collect();
        let by_label = |v: &Value| v["label"].as_str().unwrap_or_default().to_owned();
        problems.sort_by_key(by_label);
        optimizers.sort_by_key(by_label);
        let mut budget = json!({
            "evaluations": self.budget.evaluations,
            "iterations": self.budget.iterations,
        });
        if let Some(per_dim) = self.evaluations_per_dim {
            budget["evaluations_per_dim"] = json!(per_dim);
        }
        let mut doc = json!({
            "record_format": RECORD_FORMAT,
            "seed": self.seed.to_string(),
            "repetitions": self.repetitions,
            "budget": budget,
            "downstream_every_run": self.downstream_every_run,
            "problems": problems,
            "optimizers": optimizers,
        });
        if self.views.iter().any(|v| !v.name.is_empty()) {
            let views: Vec<Value> = self
                .views
                .iter()
                .map(|v| {
                    let labels: Vec<&str> = v
                        .optimizers
                        .iter()
                        .filter_map(|&i| self.optimizers.get(i).map(|o| o.label.as_str()))
                        .collect();
                    json!({
                        "name": v.name,
                        "budget": {
                            "evaluations": v.budget.evaluations,
                            "iterations": v.budget.iterations,
                        },
                        "optimizers": labels,
                    })
                })
                .collect();
            doc["views"] = Value::Array(views);
        }
        let mut out = String::new();
        canonical(&doc, &mut out);
        out
    }

    /// The fingerprint: SHA-256 of [`Identity::document`], 64 hex digits.
    pub fn fingerprint(&self) -> String {
        sha256_hex(self.document().as_bytes())
    }
}

/// Writes `v` as canonical JSON: keys sorted, no whitespace.
fn canonical(v: &Value, out: &mut String) {
    match v {
        Value::Object(m) => {
            let mut keys: Vec<&String> = m.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.into_iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String(k.clone()).to_string());
                out.push(':');
                canonical(&m[k], out);
            }
            out.push('}');
        }
        Value::Array(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                canonical(x, out);
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_json_sorts_keys_at_every_level() {
        let v = json!({"b": [ {"z": 1, "a": 2.5} ], "a": "x\"y", "c": null});
        let mut s = String::new();
        canonical(&v, &mut s);
        assert_eq!(s, r#"{"a":"x\"y","b":[{"a":2.5,"z":1}],"c":null}"#);
    }

    /// The empty-string and a two-block FIPS 180-4 vectors.
    #[test]
    fn sha256_matches_the_published_vectors() {
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
        assert_eq!(
            sha256_hex(b"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"
        );
    }
}
