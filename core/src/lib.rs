#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs, missing_debug_implementations)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]
#![doc(test(attr(deny(warnings))))]

mod batch;
mod bounds;
mod downstream;
mod error;
mod figure;
pub mod form;
pub mod front;
pub mod limits;
mod optimizer;
pub mod prelude;
mod problem;
pub mod run;
#[cfg(feature = "serde")]
pub mod serde_float;
pub mod testing;

/// The `rand` crate this crate is built with (0.9), re-exported so that plugins use the
/// same version without naming it in their `Cargo.toml`: `use optbench_core::rand::Rng as _;`
/// brings `rng.random()` into scope for the [`Rng`] handed to every optimiser call. A
/// plugin that depends on another `rand` major version gets traits that [`Rng`] does not
/// implement.
pub use rand;

pub use batch::Batch;
pub use bounds::Bounds;
pub use downstream::{Downstream, Series, Verdict};
pub use error::{BoxError, Error, Result};
pub use figure::{Figure, Shape};
pub use form::{Adaptation, Capabilities, Domain, Evaluation, Evaluations, Form, Noise, Region};
pub use optimizer::{Optimizer, Search};
pub use problem::{Measure, Problem, ProblemExt};

/// The one random number generator of optbench: ChaCha with 8 rounds.
///
/// Value-stable across platforms and releases of `rand_chacha` (unlike `StdRng` or
/// `SmallRng`), so a seed reproduces a run bit for bit. The framework seeds one per run
/// and hands it to every optimiser call; plugins use no other source of randomness.
pub type Rng = rand_chacha::ChaCha8Rng;
