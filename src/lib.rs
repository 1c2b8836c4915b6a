//! optbench: a plugin-based, reproducible benchmark framework for black-box optimisers.
//!
//! The plugin API lives in [`optbench_core`] (re-exported as [`core`]); this crate holds the
//! framework: the [`registry`], experiment files ([`experiment`]), the seeded parallel
//! [`runner`], the run [`record`]s, their stored [`validate`]ion, and the reports.
//!
//! The public modules are what a library user reaches for: build a [`Registry`], read an
//! [`experiment`], run it through the [`pipeline`] (the one way into the runner, under the
//! results directory's write rule), observe runs ([`observe`]), drive one run by hand
//! ([`runner::drive`]), sweep a point ([`sweep`]), compare two results directories
//! ([`compare`]), shard a grid ([`shard`]), speak the external [`plugin`] protocol and
//! check a plugin ([`conformance`]), and embed the command line ([`cli`]). How a merge,
//! the paper's claims and tracking, and the provenance's build facts are computed stays
//! inside the crate (`merge`, `paper`, `track`, `build`): they are reached through
//! [`pipeline::merge`], the registry's sections and downstream checks, and the records.
#![deny(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub use optbench_core as core;
pub use optbench_report as report;
pub use optbench_stats as stats;
pub use optbench_store as store;
pub use optbench_store::record;

pub(crate) mod build;
pub mod cli;
pub mod compare;
pub mod conformance;
mod console;
pub mod error;
pub mod experiment;
pub(crate) mod merge;
pub mod observe;
pub(crate) mod paper;
pub mod pipeline;
pub mod plugin;
pub mod probe;
mod progress;
pub mod registry;
pub mod runner;
pub mod shard;
pub mod sweep;
pub(crate) mod track;
pub mod validate;

pub use error::{Error, Result};
pub use experiment::{fingerprint, suite};
pub use registry::Registry;
