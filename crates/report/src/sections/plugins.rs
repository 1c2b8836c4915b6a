//! "What the external plugins ran": for each external optimiser, its command, version,
//! library versions and effective configuration, so a reader can check that a wrapper ran
//! what its label says.

use super::{Doc, code};
use crate::doc::Table;
use crate::model::ViewModel;
use serde_json::Value;

/// At most this many configuration options are listed per plugin (all are in
/// `summary.json`).
const OPTIONS_LISTED: usize = 60;

pub(super) fn section(d: &mut Doc, v: &ViewModel) {
    if v.plugins.is_empty() {
        return;
    }
    d.h(2, "What the external plugins ran");
    d.p(
        "Each external optimiser as it reported itself (`hello`) and the configuration it \
         said it ran with after its library's defaults (`started`), from the records.",
    );
    for p in &v.plugins {
        let id = &p.identity;
        let text = |k: &str| id[k].as_str().unwrap_or("?").to_owned();
        let command: Vec<String> = id["command"]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(Value::as_str)
                    .map(str::to_owned)
                    .collect()
            })
            .unwrap_or_default();
        let libraries: Vec<String> = id["libraries"]
            .as_object()
            .map(|m| {
                m.iter()
                    .map(|(k, v)| format!("{k} {}", v.as_str().unwrap_or("?")))
                    .collect()
            })
            .unwrap_or_default();
        let same = if p.configurations == 1 {
            "every run with the same configuration (its library seed aside)".to_owned()
        } else {
            format!(
                "{} distinct configurations (their library seed aside)",
                p.configurations
            )
        };
        d.h(
            3,
            format!(
                "{} ({} {})",
                code(&p.optimizer),
                text("name"),
                text("version")
            ),
        );
        d.p(format!(
            "Command {}, protocol {}; libraries: {}. {} runs, {same}, {} distinct library seeds. \
             The first run's configuration:",
            code(&command.join(" ")),
            id["protocol"],
            if libraries.is_empty() {
                "none reported".to_owned()
            } else {
                libraries.join(", ")
            },
            p.runs,
            p.library_seeds,
        ));
        let mut t = Table::new(&format!("plugin-{}", p.optimizer), &["option", "value"]);
        let options = p.config.as_object().cloned().unwrap_or_default();
        for (k, val) in options.iter().take(OPTIONS_LISTED) {
            let shown = match val {
                Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            t.push(vec![code(k).into(), shown.into()]);
        }
        d.table(t);
        if options.len() > OPTIONS_LISTED {
            d.p(format!(
                "... and {} more options (all are in `summary.json`).",
                options.len() - OPTIONS_LISTED
            ));
        }
    }
}
