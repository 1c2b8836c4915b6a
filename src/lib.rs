//! optbench: a plugin-based, reproducible benchmark framework for black-box optimisers.
//!
//! The plugin API lives in [`optbench_core`] (re-exported as [`core`]); this crate holds the
//! framework: the [`registry`], experiment files ([`experiment`]), the seeded parallel
//! [`runner`], the run [`record`]s, their stored [`validate`]ion, and the reports.
#![deny(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub use optbench_core as core;
pub use optbench_report as report;
pub use optbench_stats as stats;
pub use optbench_store as store;
pub use optbench_store::record;

pub mod build;
pub mod cli;
pub mod compare;
pub mod conformance;
mod console;
pub mod error;
pub mod experiment;
pub mod merge;
pub mod observe;
pub mod paper;
pub mod pipeline;
pub mod plugin;
mod progress;
pub mod registry;
pub mod runner;
pub mod shard;
pub mod sweep;
pub mod track;
pub mod validate;

pub use error::{Error, Result};
pub use experiment::{fingerprint, suite};
pub use registry::Registry;
