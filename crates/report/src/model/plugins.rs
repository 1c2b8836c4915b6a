//! What each external plugin ran: its identity and effective configuration, from the
//! `plugin` field of its records (see `docs/protocol.md`).

use optbench_store::record::{RunRecord, Status};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// One external optimiser of a view.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct PluginModel {
    /// Its label.
    pub(crate) optimizer: String,
    /// Command as written, protocol, name, version, libraries.
    pub(crate) identity: Value,
    /// The effective configuration of its first run (in record order).
    pub(crate) config: Value,
    /// Completed runs that reported one.
    pub(crate) runs: usize,
    /// Distinct configurations among them (their `seed` option aside).
    pub(crate) configurations: usize,
    /// Distinct library seeds among them.
    pub(crate) library_seeds: usize,
}

/// The external optimisers of `records`, by label.
pub(crate) fn plugins(records: &[RunRecord]) -> Vec<PluginModel> {
    let mut by_label: BTreeMap<&str, Vec<&Value>> = BTreeMap::new();
    for r in records.iter().filter(|r| r.status == Status::Ok) {
        if let Some(p) = &r.plugin {
            by_label.entry(&r.optimizer).or_default().push(p);
        }
    }
    by_label
        .into_iter()
        .map(|(label, runs)| {
            // A configuration's `seed` option differs by run by design: not counted.
            let distinct = |key: &str| {
                let mut seen: Vec<String> = runs
                    .iter()
                    .map(|p| {
                        let mut v = p[key].clone();
                        if let Some(m) = v.as_object_mut() {
                            m.remove("seed");
                        }
                        v.to_string()
                    })
                    .collect();
                seen.sort_unstable();
                seen.dedup();
                seen.len()
            };
            PluginModel {
                optimizer: label.to_owned(),
                identity: runs[0]["identity"].clone(),
                config: runs[0]["config"].clone(),
                runs: runs.len(),
                configurations: distinct("config"),
                library_seeds: distinct("library_seed"),
            }
        })
        .collect()
}
