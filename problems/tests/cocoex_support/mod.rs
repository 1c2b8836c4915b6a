//! What the tests against cocoex share: the vector files' floats (16 hex digits each) and
//! the Python with cocoex 2.8.2 that the live comparisons run.

use optbench_problems::bbob::BbobParams;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// An IEEE-754 double from its 16 hex digits.
pub fn from_bits(v: &Value) -> f64 {
    f64::from_bits(u64::from_str_radix(v.as_str().unwrap(), 16).unwrap())
}

/// The parameters of function `function` in dimension `dim`, instance `instance`.
pub fn params(function: u32, dim: usize, instance: u32) -> BbobParams {
    BbobParams {
        function,
        dim,
        instance,
    }
}

/// A JSON array of 16-hex-digit doubles.
pub fn bits_vec(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(from_bits).collect()
}

/// The Python with cocoex 2.8.2: `$OPTBENCH_COCOEX_PYTHON`, else `.venv/cocoex/bin/python`
/// under the workspace root (`python3 -m venv .venv/cocoex && .venv/cocoex/bin/pip install
/// coco-experiment==2.8.2 numpy`); `None`, after printing why the live test is skipped,
/// when it is not there.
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

/// The JSON a script of `tests/data/` writes to stdout, run by `py` with `args`.
pub fn run_script(py: &Path, script: &str, args: &[&str]) -> Value {
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(script);
    let out = Command::new(py).arg(&script).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}
