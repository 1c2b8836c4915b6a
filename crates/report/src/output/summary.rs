//! `summary.json`: the model serialised (non-finite numbers are `null`).

use super::{Context, Output};
use optbench_store::Result;
use std::path::PathBuf;

/// Writes the model as pretty-printed JSON.
pub(crate) struct Json;

impl Output for Json {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        let text = serde_json::to_string_pretty(cx.model).unwrap_or_default();
        Ok(vec![cx.write("summary.json", text.as_bytes())?])
    }
}
