//! Benchmark problems for optbench, each a [`optbench_core::Problem`].
//!
//! - [`bbob`]: COCO's noiseless BBOB suite, its 24 functions and instances equal to
//!   COCO's reference implementation `cocoex`, and its suites bbob-boxed, bbob-largescale
//!   and bbob-mixint, and the two-objective bbob-biobj, bbob-biobj-ext and
//!   bbob-biobj-mixint.
//! - [`functions`]: the classic continuous test functions, with shifted and rotated
//!   instances.
//! - [`path`]: the paper's spline path-planning cost among obstacles.
//! - `robot`: the 3-RPR parallel robot and sliding mode tracking, the path problem's
//!   downstream check.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod bbob;
pub mod curve;
pub mod functions;
pub mod path;
pub mod robot;
