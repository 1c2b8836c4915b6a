//! The IOHprofiler export of the first view's runs (IOHanalyzer, iohinspector; see the
//! `ioh` module). The COCO export (cocopp) is the COCO section's own (`coco` module).
//!
//! Each export is rewritten only when its inputs changed: a stamp in its folder holds the
//! hash of what it reads and the files it wrote (see the `stamp` module for the rule).

use super::{Context, Output, stamp};
use optbench_store::Result;
use optbench_store::layout::IOH_DIR;
use std::path::PathBuf;

/// The IOH export's format version, in its stamp: bump it when `ioh::export` writes
/// other bytes for the same inputs.
const IOH_FORMAT: u32 = 1;

/// `ioh/`: the runs in the IOHprofiler format.
pub(crate) struct Ioh;

/// A stamp's format line: the export, its format version and this crate's version.
pub(crate) fn format(export: &str, version: u32) -> String {
    format!("{export} {version} optbench {}", env!("CARGO_PKG_VERSION"))
}

impl Output for Ioh {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        let Some(a) = cx.first else {
            return Ok(Vec::new());
        };
        let inputs = cx.export_inputs();
        stamp::write_or_keep(
            &cx.dir.join(IOH_DIR),
            &format("ioh", IOH_FORMAT),
            &inputs,
            || crate::ioh::export(cx.dir, a),
        )
    }
}
