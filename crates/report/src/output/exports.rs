//! The IOHprofiler export of the first view's runs (IOHanalyzer, iohinspector; see the
//! `ioh` module). The COCO export (cocopp) is the COCO section's own (`coco` module).
//!
//! Each export is rewritten only when its inputs changed: a stamp in its folder holds the
//! hash of what it reads and the files it wrote (see the `stamp` module for the rule).

use super::{Context, Output, stamp};
use crate::analysis::Analysis;
use optbench_store::Result;
use optbench_store::layout::IOH_DIR;
use std::path::{Path, PathBuf};

/// The IOH export's format version, in its stamp: bump it when `ioh::export` writes
/// other bytes for the same inputs. 2: problems of COCO's suites are one function per COCO
/// function, their instances as instances.
const IOH_FORMAT: u32 = 2;

/// `ioh/`: the runs in the IOHprofiler format.
pub(crate) struct Ioh;

/// A stamp's format line: the export, its format version and this crate's version.
fn format(export: &str, version: u32) -> String {
    format!("{export} {version} optbench {}", env!("CARGO_PKG_VERSION"))
}

/// The export `name` of the first view's runs under `cx.dir/folder`: the files
/// `export(cx.dir, first view)` writes, or those kept by the stamp's rule
/// ([`stamp::write_or_keep`], the stamp naming `name` and its format `version`); none
/// without a view.
///
/// # Errors
/// As [`stamp::write_or_keep`].
pub(crate) fn write_first_view(
    cx: &Context<'_>,
    folder: &str,
    name: &str,
    version: u32,
    export: impl FnOnce(&Path, &Analysis<'_>) -> Result<Vec<PathBuf>>,
) -> Result<Vec<PathBuf>> {
    let Some(a) = cx.first else {
        return Ok(Vec::new());
    };
    let inputs = cx.export_inputs();
    stamp::write_or_keep(
        &cx.dir.join(folder),
        &format(name, version),
        &inputs,
        || export(cx.dir, a),
    )
}

impl Output for Ioh {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        write_first_view(cx, IOH_DIR, "ioh", IOH_FORMAT, crate::ioh::export)
    }
}
