//! The `optbench` binary: the CLI over the built-in plugins.

use std::io::Write as _;
use std::process::ExitCode;

fn main() -> ExitCode {
    // The memory limit of one run is read again for every run; a malformed value is
    // reported once, before anything runs.
    if let Err(e) = optbench::core::limits::RunLimits::from_env() {
        let _ = writeln!(std::io::stderr().lock(), "error: {e}");
        return ExitCode::from(optbench::cli::EXIT_ERROR);
    }
    optbench::cli::main(optbench::Registry::default())
}
