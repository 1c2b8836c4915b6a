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
//!
//! [`builtin`] states what the default registry needs of each problem (its id, summary,
//! presets, file parameters and build), and [`for_each`] hands every listed problem to a
//! [`builtin::Visitor`]; adding a problem is its folder (or file) and one line in the
//! list of `lib.rs`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod builtin;
pub mod curve;
pub mod functions;
pub mod robot;

// Every problem of the default registry but the classic functions (one family, see the
// `builtin` module docs): its module and its parameters' type (`builtin::Builtin`), in
// braces for a module that holds several. Adding one is its folder (or file) and one line
// here.
builtin::problems! {
    bbob::{
        BbobParams,
        BoxedParams,
        LargeScaleParams,
        MixintParams,
        NoisyParams,
        ConstrainedParams,
        BiobjParams,
        BiobjExtParams,
        BiobjMixintParams,
    },
    path::{PathParams, PathTypedParams},
}
