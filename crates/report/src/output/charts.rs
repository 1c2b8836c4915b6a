//! `charts/*.svg`: every chart of the document.

use super::{Context, Output};
use optbench_store::Result;
use std::path::PathBuf;

/// Writes each drawn chart to its file.
pub(crate) struct Svg;

impl Output for Svg {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        cx.doc
            .svgs
            .iter()
            .map(|(file, svg)| cx.write(file, svg.as_bytes()))
            .collect()
    }
}
