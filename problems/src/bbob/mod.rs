//! COCO's noiseless BBOB suite: the 24 functions with COCO's instances, equal to the
//! reference implementation `cocoex` (PyPI `coco-experiment` 2.8.2), implemented from the
//! description in `BBOB.md` (COCO is BSD-3-Clause).
//!
//! A [`BbobProblem`] is one (function, dimension, instance), registered as
//! `bbob?function=F&dim=D&instance=I`. Its id, box, best value, best parameter and values
//! are COCO's: on x86_64 Linux (glibc's libm, as cocoex uses) bit for bit; elsewhere
//! within COCO's regression tolerance `1e-9 max(1, |f|)`.
//!
//! | group | functions |
//! |---|---|
//! | separable | 1 sphere, 2 ellipsoid, 3 Rastrigin, 4 Bueche-Rastrigin, 5 linear slope |
//! | low or moderate conditioning | 6 attractive sector, 7 step ellipsoid, 8 Rosenbrock, 9 Rosenbrock rotated |
//! | high conditioning, unimodal | 10 ellipsoid, 11 discus, 12 bent cigar, 13 sharp ridge, 14 different powers |
//! | multimodal, adequate global structure | 15 Rastrigin, 16 Weierstrass, 17 Schaffers F7, 18 Schaffers F7 (cond. 1000), 19 Griewank-Rosenbrock |
//! | multimodal, weak global structure | 20 Schwefel, 21 Gallagher 101 peaks, 22 Gallagher 21 peaks, 23 Katsuura, 24 Lunacek bi-Rastrigin |
//!
//! Dimensions run from 2 to [`MAX_DIM`]. COCO's own generator is valid only up to
//! `d = 44` (its rotation code has fixed buffers of 2000 and 6000 numbers); beyond that,
//! this port continues the same construction, which cocoex cannot be compared with.
//! [`random`] holds COCO's instance generator (uniform and normal deviates, rotations,
//! `xopt`, `fopt`).
//!
//! COCO's other suites of these functions in a continuous box are here too, each equal to
//! cocoex 2.8.2 (`tests/coco_suites.rs`; COCO-SUITES.md):
//! - [`Suite::Boxed`] (`bbob-boxed`): optima anywhere in `[-5, 5]^d`, `+inf` outside it;
//! - [`Suite::LargeScale`] (`bbob-largescale`, up to [`LARGESCALE_MAX_DIM`]): the rotations
//!   permuted block-diagonal ([`BlockRotation`], [`swap_permutation`]), the values scaled by
//!   `min(1, 40/d)`;
//! - [`MixintProblem`] (`bbob-mixint`): four fifths of the coordinates integer, rounded by
//!   the problem, on bbob's functions below 50-D and bbob-largescale's from there;
//! - [`NoisyProblem`] (`bbob-noisy`, f101-f130): eight of the functions under COCO's
//!   Gaussian, uniform and Cauchy noise, drawn as cocoex draws it ([`NoiseDraws`]);
//! - [`ConstrainedProblem`] (`bbob-constrained`, [`constrained`]): nine of the objectives
//!   with 1 to `6 + 3d` linear constraints (and half as many inactive ones), with COCO's
//!   initial solution, counting and scoring ([`constrained::scoring`]).
//!
//! COCO's two-objective suites bbob-biobj, bbob-biobj-ext and bbob-biobj-mixint are
//! [`BiobjProblem`]s ([`BiobjSuite`]; `tests/coco_biobj.rs`).

mod biobj;
mod blocks;
mod builtin;
mod coco_random;
pub mod constrained;
mod gallagher;
mod ill_conditioned;
mod kernel;
mod largescale;
mod matrix;
mod mixint;
mod moderate;
mod multimodal;
mod noisy;
mod problem;
pub mod random;
mod separable;
mod suite;
mod transform;
mod weak_structure;

pub use biobj::{BIOBJ_MAX_INSTANCE, BiobjProblem, BiobjSuite};
pub use blocks::{BlockRotation, block_sizes, swap_permutation};
pub use builtin::{
    BiobjExtParams, BiobjMixintParams, BiobjParams, BoxedParams, ConstrainedParams,
    LargeScaleParams,
};
pub use coco_random::CocoRandom;
pub use constrained::{CONSTRAINED_FUNCTIONS, CONSTRAINED_MAX_INSTANCE, ConstrainedProblem};
pub use matrix::Matrix;
pub use mixint::{MIXINT_MAX_DIM, MixintParams, MixintProblem};
pub use noisy::{NoiseDraws, NoiseModel, NoisyParams, NoisyProblem};
pub use problem::{BbobParams, BbobProblem, FINAL_PRECISION};
pub use suite::Suite;

/// The largest dimension accepted: each rotation then holds `200^2` numbers (320 KB; a
/// function keeps at most two), and an evaluation costs at most `2 d^2` multiplications.
pub const MAX_DIM: usize = 200;

/// The largest dimension of a bbob-largescale problem: COCO's largest, 640. An evaluation
/// works in two stack buffers of this size.
pub const LARGESCALE_MAX_DIM: usize = 640;

/// The largest instance accepted: COCO's seeds (`function + 10000 instance`, plus up to
/// `1000000 + 100000` for the rotations and Gallagher's peaks) then stay below `2^31 - 1`,
/// where its generator is the plain minimal-standard sequence.
pub const MAX_INSTANCE: u32 = 200_000;
