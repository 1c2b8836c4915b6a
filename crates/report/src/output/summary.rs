//! `summary.json`: the model serialised (non-finite numbers are `null`).

use super::{Context, Output};
use optbench_store::Result;
use std::path::PathBuf;

/// Writes the model as pretty-printed JSON.
pub(crate) struct Json;

impl Output for Json {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        // Streamed: a suite's model is tens of megabytes, never held as text.
        let path = cx.dir.join(optbench_store::layout::SUMMARY_FILE);
        optbench_store::io::write_derived(&path, |w| {
            serde_json::to_writer_pretty(w, cx.model).map_err(std::io::Error::other)
        })?;
        Ok(vec![path])
    }
}
