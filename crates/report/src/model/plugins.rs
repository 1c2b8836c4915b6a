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
    /// Distinct configurations among them (their library seed aside: at
    /// `library_seed_at`, else a top-level `seed`).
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
            // The library's seed differs by run by design: not counted, wherever it sits
            // (`library_seed_at`, else a top-level `seed`).
            let distinct = |key: &str| {
                let mut seen: Vec<String> = runs
                    .iter()
                    .map(|p| {
                        let mut v = p[key].clone();
                        if key == "config" {
                            without_seed(&mut v, p.get("library_seed_at"));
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

/// Removes the library seed from a configuration: the entry `at` names (keys from the top),
/// else a top-level `seed`.
fn without_seed(config: &mut Value, at: Option<&Value>) {
    let path: Vec<&str> = at
        .and_then(Value::as_array)
        .map(|keys| keys.iter().filter_map(Value::as_str).collect())
        .unwrap_or_else(|| vec!["seed"]);
    let Some((last, parents)) = path.split_last() else {
        return;
    };
    let parent = parents.iter().try_fold(config, |v, k| v.get_mut(*k));
    if let Some(m) = parent.and_then(Value::as_object_mut) {
        m.remove(*last);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn the_library_seed_is_removed_where_the_plugin_says_it_sits() {
        let mut c = json!({"rng": 7, "seed": 1, "opts": {"seed": 3, "x": 1}});
        without_seed(&mut c, Some(&json!(["rng"])));
        assert_eq!(c, json!({"seed": 1, "opts": {"seed": 3, "x": 1}}));
        without_seed(&mut c, Some(&json!(["opts", "seed"])));
        assert_eq!(c, json!({"seed": 1, "opts": {"x": 1}}));
        without_seed(&mut c, None);
        assert_eq!(c, json!({"opts": {"x": 1}}));
        // A path to nothing removes nothing.
        without_seed(&mut c, Some(&json!(["nowhere", "seed"])));
        assert_eq!(c, json!({"opts": {"x": 1}}));
    }
}
