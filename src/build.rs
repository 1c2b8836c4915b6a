//! This build of optbench: its version, git commit, compiler, target and profile (from
//! `build.rs`), as the [`Producer`] of what it writes.

use optbench_store::provenance::Producer;

/// The producer of this build, named by `line` (see [`crate::Registry::producer`]; empty
/// for a library caller that names none).
pub fn producer(line: String) -> Producer {
    Producer {
        version: env!("CARGO_PKG_VERSION").to_owned(),
        git_commit: env!("OPTBENCH_GIT_COMMIT").to_owned(),
        rustc: env!("OPTBENCH_RUSTC").to_owned(),
        target: env!("OPTBENCH_TARGET").to_owned(),
        profile: env!("OPTBENCH_PROFILE").to_owned(),
        line,
    }
}
