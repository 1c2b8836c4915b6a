//! What the tests against cocoex share: COCO's doubles as the reference scripts write
//! them, and the Python with cocoex 2.8.2 for the live comparisons.

use optbench_problems::bbob::BbobParams;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The parameters of one bbob-family problem.
pub fn params(function: u32, dim: usize, instance: u32) -> BbobParams {
    BbobParams {
        function,
        dim,
        instance,
    }
}

/// An IEEE-754 double from its 16 hex digits.
pub fn from_bits(v: &Value) -> f64 {
    f64::from_bits(u64::from_str_radix(v.as_str().unwrap(), 16).unwrap())
}

/// A list of doubles, each its 16 hex digits.
pub fn bits_vec(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(from_bits).collect()
}

/// The Python with cocoex 2.8.2: `$OPTBENCH_COCOEX_PYTHON`, else `.venv/cocoex/bin/python`
/// under the workspace root (where CI installs it); `None`, the reason printed, when it
/// is missing or has another cocoex.
pub fn cocoex_python() -> Option<PathBuf> {
    let py = std::env::var_os("OPTBENCH_COCOEX_PYTHON").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/cocoex/bin/python"),
        PathBuf::from,
    );
    let probe = Command::new(&py)
        .args(["-c", "import cocoex; assert cocoex.__version__ == '2.8.2'"])
        .output();
    if probe.is_ok_and(|o| o.status.success()) {
        Some(py)
    } else {
        println!(
            "skipped: no Python with cocoex 2.8.2 at {} (set OPTBENCH_COCOEX_PYTHON)",
            py.display()
        );
        None
    }
}

/// The JSON that the reference script `tests/data/<script>` writes to stdout when run by
/// `py` with `args` (after the output `-`); a failure shows the script's stderr.
pub fn run_script(py: &Path, script: &str, args: &[&str]) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(script);
    let out = Command::new(py)
        .arg(&path)
        .arg("-")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}
