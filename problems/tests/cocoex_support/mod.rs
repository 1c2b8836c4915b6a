//! The Python with cocoex 2.8.2 that the live comparisons run: `$OPTBENCH_COCOEX_PYTHON`,
//! else `.venv/cocoex/bin/python` under the workspace root (`python3 -m venv
//! .venv/cocoex && .venv/cocoex/bin/pip install coco-experiment==2.8.2 numpy`, as CI does).

use std::path::{Path, PathBuf};
use std::process::Command;

/// The Python, if it imports cocoex 2.8.2; else `None`, with the reason printed (the live
/// test is then skipped).
pub fn python() -> Option<PathBuf> {
    let py = std::env::var_os("OPTBENCH_COCOEX_PYTHON").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/cocoex/bin/python"),
        PathBuf::from,
    );
    let probe = Command::new(&py)
        .args(["-c", "import cocoex; assert cocoex.__version__ == '2.8.2'"])
        .output();
    if probe.is_ok_and(|o| o.status.success()) {
        return Some(py);
    }
    println!(
        "skipped: no Python with cocoex 2.8.2 at {} (set OPTBENCH_COCOEX_PYTHON)",
        py.display()
    );
    None
}
