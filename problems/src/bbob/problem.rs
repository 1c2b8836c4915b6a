//! The `bbob` problem: one (function, dimension, instance) of COCO's noiseless suite.

use super::kernel::{Built, Seeds};
use super::suite::Suite;
use super::{MAX_INSTANCE, gallagher, ill_conditioned, largescale, moderate, multimodal};
use super::{separable, transform, weak_structure};
use optbench_core::{Bounds, Error, Problem, Result};
use serde::{Deserialize, Serialize};

/// COCO's precision: the final target is `fopt + 1e-8`.
pub const FINAL_PRECISION: f64 = 1e-8;

/// Parameters of a [`BbobProblem`] (registry id `bbob`):
/// `bbob?function=3&dim=5&instance=2`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BbobParams {
    /// The function, 1 to 24 (default 1, the sphere).
    pub function: u32,
    /// The dimension, 2 to [`MAX_DIM`](super::MAX_DIM) (default 2; bbob-largescale to
    /// [`LARGESCALE_MAX_DIM`](super::LARGESCALE_MAX_DIM)). COCO's are 2, 3, 5, 10, 20, 40.
    pub dim: usize,
    /// The instance, 1 to [`MAX_INSTANCE`] (default 1).
    pub instance: u32,
}

impl Default for BbobParams {
    fn default() -> Self {
        BbobParams {
            function: 1,
            dim: 2,
            instance: 1,
        }
    }
}

/// One problem of COCO's noiseless `bbob` suite, as `cocoex` 2.8.2 computes it
/// (BBOB.md): function `f` in `1..=24`, dimension `d`, instance `i`; or of another
/// [`Suite`] made of the same functions ([`in_suite`](BbobProblem::in_suite)).
///
/// - [`id`](Problem::id) is COCO's, `bbob_f%03u_i%02u_d%02u`: `bbob_f001_i01_d05`
///   ([`Suite::id`] for the others).
/// - The box is `[-5, 5]^d`; the functions are defined, and penalised where COCO
///   penalises them, outside it too (in bbob-boxed, the value outside is `+inf`).
/// - [`optimum`](Problem::optimum) is [`fopt`](BbobProblem::fopt), COCO's best value, and
///   [`optimum_location`](Problem::optimum_location) is [`xopt`](BbobProblem::xopt),
///   COCO's best parameter. Both are COCO's to the bit (f20's best parameter is COCO's
///   `+-2.10484373165`, where `f` lies up to 4e-15 below `fopt`).
/// - COCO's final target is [`final_target`](BbobProblem::final_target), `fopt + 1e-8`.
/// - A NaN coordinate gives NaN and an infinite one `+inf` (the infinity first: `[NaN,
///   inf]` gives `+inf`), as in cocoex.
///
/// Everything (rotations, their products with the scalings, peaks) is computed at
/// construction; an evaluation allocates nothing and is a pure function of `x`.
///
/// ```
/// use optbench_core::Problem;
/// use optbench_problems::bbob::{BbobParams, BbobProblem};
///
/// let p = BbobProblem::new(BbobParams { function: 1, dim: 5, instance: 1 }).unwrap();
/// assert_eq!(p.id(), "bbob_f001_i01_d05");
/// assert_eq!(p.fopt(), 79.48);
/// assert_eq!(p.evaluate(p.xopt()), 79.48);
/// assert_eq!(p.final_target(), 79.48 + 1e-8);
/// ```
#[derive(Debug)]
pub struct BbobProblem {
    id: String,
    suite: Suite,
    params: BbobParams,
    bounds: Bounds,
    built: Built,
}

impl BbobProblem {
    /// Builds the problem; an error names the parameter and its allowed range.
    pub fn new(params: BbobParams) -> Result<Self> {
        Self::in_suite(Suite::Bbob, params)
    }

    /// Builds the problem of another suite made of the bbob functions: the same
    /// parameters, with the suite's optima, rotations, box handling and id ([`Suite`]).
    /// With [`Suite::Noisy`], it is the noise-free function bbob-noisy builds on bbob
    /// function `function`, with bbob-noisy's constants: what a
    /// [`NoisyProblem`](super::NoisyProblem) adds noise to.
    ///
    /// ```
    /// use optbench_core::Problem;
    /// use optbench_problems::bbob::{BbobParams, BbobProblem, Suite};
    ///
    /// let params = BbobParams { function: 1, dim: 5, instance: 1 };
    /// let p = BbobProblem::in_suite(Suite::Boxed, params).unwrap();
    /// assert_eq!(p.id(), "bbob-boxed_f001_i01_d05");
    /// assert_eq!(p.evaluate(p.xopt()), p.fopt());
    /// assert_eq!(p.evaluate(&[5.5, 0.0, 0.0, 0.0, 0.0]), f64::INFINITY);
    /// ```
    pub fn in_suite(suite: Suite, params: BbobParams) -> Result<Self> {
        let BbobParams {
            function,
            dim,
            instance,
        } = params;
        if !(1..=24).contains(&function) {
            return Err(Error::param(
                "function",
                function,
                "an integer from 1 to 24",
            ));
        }
        let max_dim = suite.max_dim();
        if !(2..=max_dim).contains(&dim) {
            let allowed = format!("an integer from 2 to {max_dim}");
            return Err(Error::param("dim", dim, &allowed));
        }
        if !(1..=MAX_INSTANCE).contains(&instance) {
            let allowed = format!("an integer from 1 to {MAX_INSTANCE}");
            return Err(Error::param("instance", instance, &allowed));
        }
        let built = build(function, &Seeds::new(function, dim, instance, suite));
        Ok(BbobProblem {
            id: suite.id(function, dim, instance),
            suite,
            params,
            bounds: Bounds::uniform(dim, -5.0, 5.0)?,
            built,
        })
    }

    /// The suite the problem belongs to.
    pub fn suite(&self) -> Suite {
        self.suite
    }

    /// The function number, 1 to 24.
    pub fn function(&self) -> u32 {
        self.params.function
    }

    /// The instance number.
    pub fn instance(&self) -> u32 {
        self.params.instance
    }

    /// The dimension.
    pub fn dim(&self) -> usize {
        self.params.dim
    }

    /// COCO's best value (`coco_problem_get_best_value`, the "Fopt" of its logs and the
    /// base of its targets).
    pub fn fopt(&self) -> f64 {
        self.built.fopt
    }

    /// COCO's best parameter (`coco_problem_get_best_parameter`).
    pub fn xopt(&self) -> &[f64] {
        &self.built.xopt
    }

    /// COCO's final target, `fopt + 1e-8` ([`FINAL_PRECISION`]): a run has solved the
    /// problem when its best value is at or below it.
    pub fn final_target(&self) -> f64 {
        self.built.fopt + FINAL_PRECISION
    }
}

/// Builds bbob function `function` (1 to 24) with the randomness and the changes of
/// `seeds`' suite.
pub(super) fn build(function: u32, seeds: &Seeds) -> Built {
    // bbob-largescale keeps bbob's separable functions, f8 and f20 (scaled by
    // `Seeds::norm`) and rotates the others by permuted blocks.
    if seeds.suite == Suite::LargeScale && !matches!(function, 1..=5 | 8 | 20) {
        return largescale::build(function, seeds);
    }
    match function {
        1..=5 => separable::build(function, seeds),
        6..=9 => moderate::build(function, seeds),
        10..=14 => ill_conditioned::build(function, seeds),
        15..=19 => multimodal::build(function, seeds),
        21 | 22 => gallagher::build(function, seeds),
        _ => weak_structure::build(function, seeds),
    }
}

impl Problem for BbobProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> f64 {
        if let Some(v) = transform::unevaluated(x, self.params.dim) {
            return v;
        }
        if self.suite == Suite::Boxed && x.iter().any(|v| !(-5.0..=5.0).contains(v)) {
            return f64::INFINITY;
        }
        self.built.kernel.value(x)
    }

    fn optimum(&self) -> Option<f64> {
        Some(self.built.fopt)
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        Some(self.built.xopt.clone())
    }
}
