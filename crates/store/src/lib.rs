//! optbench-store: what a results directory holds and how it is read and written.
//!
//! The run records ([`record`]) and their budget, the directory's layout ([`layout`]:
//! every file name once), atomic writes and line-by-line reads ([`io`]), the writer's lock
//! ([`lock`]), what a command may write to ([`claim`]) and the manifest of every file
//! optbench wrote, the only ones it overwrites or removes ([`manifest`]), the grid every record must match and the check of each line against it
//! ([`grid`]), provenance ([`provenance`]), copied input files ([`inputs`]), the stored
//! validation ([`validation`], [`sweep`]) and every hash the framework stores ([`hash`]).
//!
//! It depends on the plugin API ([`optbench_core`]) for the plain data plugins return and
//! on nothing of the application: the report crate reads results directories through it
//! without a registry, a runner or a plugin.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod best;
pub mod claim;
pub mod consistency;
pub mod error;
pub mod file;
pub mod grid;
pub mod hash;
pub mod inputs;
pub mod io;
pub mod layout;
pub mod lock;
pub mod manifest;
pub mod provenance;
pub mod record;
pub mod sweep;
pub mod validation;

pub use error::{Error, Result};
