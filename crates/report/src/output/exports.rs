//! The interoperable exports of the first view's runs: IOHprofiler (IOHanalyzer,
//! iohinspector) and COCO (cocopp). See the `ioh` and `coco` modules.

use super::{Context, Output};
use optbench_store::Result;
use std::path::PathBuf;

/// `ioh/`: the runs in the IOHprofiler format.
pub(crate) struct Ioh;

/// `coco/`: the bbob runs in the COCO format.
pub(crate) struct Coco;

impl Output for Ioh {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        cx.first
            .map_or_else(|| Ok(Vec::new()), |a| crate::ioh::export(cx.dir, a))
    }
}

impl Output for Coco {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        cx.first
            .map_or_else(|| Ok(Vec::new()), |a| crate::coco::export(cx.dir, a))
    }
}
