//! bbob-noisy: COCO's 30 noisy functions f101-f130, eight bbob functions under three
//! noise models, as cocoex 2.8.2 computes them (`suite_bbob_noisy.c`).
//!
//! | functions | bbob function | noise |
//! |---|---|---|
//! | 101-103 | f1 sphere | moderate: Gaussian, uniform, Cauchy |
//! | 104-106 | f8 Rosenbrock | moderate |
//! | 107-109 | f1 sphere | severe |
//! | 110-112 | f8 Rosenbrock | severe |
//! | 113-115 | f7 step ellipsoid, no penalty | severe |
//! | 116-118 | f10 ellipsoid, conditioning `1e4` | severe |
//! | 119-121 | f14 different powers | severe |
//! | 122-124 | f17 Schaffers F7, no penalty | severe |
//! | 125-127 | f19 Griewank-Rosenbrock, `1 + sum / (n-1)` | severe |
//! | 128-130 | f21 Gallagher 101 peaks, no penalty | severe |
//!
//! Each uses the randomness of its bbob function (seed `f_bbob + 10000 instance`, so
//! f101 instance 1 is bbob f1 instance 1 without the noise). The noisy value adds
//! `100 sum` of the squared distances beyond `[-5, 5]` (`coco_boundary_handling`); the
//! noise-free value, which cocoex's logger records (`logger_bbob.c`: the
//! `last_noise_free_values`) and on which the targets are scored, does not.

mod draws;
mod model;

pub use draws::NoiseDraws;
pub use model::NoiseModel;

use super::problem::{BbobParams, BbobProblem};
use super::suite::Suite;
use super::transform;
use optbench_core::{Bounds, Error, Evaluation, Form, Noise, Problem, Result};
use serde::{Deserialize, Serialize};

/// The bbob function of each group of three noisy functions (f101-103, f104-106, ...).
const BASES: [u32; 10] = [1, 8, 1, 8, 7, 10, 14, 17, 19, 21];

/// The parameters of a [`NoisyProblem`] (registry id `bbob-noisy`): [`BbobParams`] whose
/// default function is 101.
///
/// ```
/// use optbench_problems::bbob::NoisyParams;
/// assert_eq!(NoisyParams::default().0.function, 101);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct NoisyParams(pub BbobParams);

impl Default for NoisyParams {
    fn default() -> Self {
        NoisyParams(BbobParams {
            function: 101,
            ..BbobParams::default()
        })
    }
}

/// One problem of COCO's `bbob-noisy` suite, as cocoex 2.8.2 computes it: function `f` in
/// `101..=130`, dimension `d`, instance `i`.
///
/// - [`id`](Problem::id) is COCO's: `bbob_noisy_f101_i01_d05`.
/// - [`evaluate`](Problem::evaluate) is the **noise-free** value, what cocoex's logger
///   records and COCO's targets are scored on; [`evaluate_full`](Problem::evaluate_full)
///   gives the noisy value the optimiser sees (`objectives`) and the noise-free one
///   (`noise_free`), drawing from the run's [`noise`](Problem::noise) state.
/// - `noise(seed)` is a [`NoiseDraws`]: COCO's two noise counters, started at
///   `30 + seed` (modulo `10^9`). `noise(0)` is the state of a fresh `cocoex.Suite`: the
///   same points in the same order give cocoex's values bit for bit. The runner hands
///   each run a noise seed mixed from the run's seed, so runs start at unrelated places
///   of COCO's `10^9` counter values (COCO's own runs continue one global sequence).
/// - [`optimum`](Problem::optimum) is COCO's best value of the noise-free function
///   ([`noise_free`](NoisyProblem::noise_free)).
/// - A NaN coordinate gives NaN, an infinite one `+inf` (checked first, as cocoex does);
///   neither draws noise (cocoex neither evaluates nor counts such a point).
///
/// ```
/// use optbench_core::{Evaluation, Problem};
/// use optbench_problems::bbob::{BbobParams, NoisyProblem};
///
/// let p = NoisyProblem::new(BbobParams { function: 101, dim: 2, instance: 1 }).unwrap();
/// assert_eq!(p.id(), "bbob_noisy_f101_i01_d02");
/// let mut noise = p.noise(0);
/// let mut out = Evaluation::for_form(&p.form());
/// p.evaluate_full(&[1.0, 2.0], &mut noise, &mut out);
/// assert_eq!(out.noise_free[0], p.evaluate(&[1.0, 2.0]));
/// assert_eq!(out.objectives[0], 90.03189337394133); // cocoex: a new Suite's first call
/// ```
#[derive(Debug)]
pub struct NoisyProblem {
    id: String,
    function: u32,
    /// The noise-free function.
    inner: BbobProblem,
    model: NoiseModel,
}

impl NoisyProblem {
    /// Builds the problem; an error names the parameter and its allowed range.
    pub fn new(params: BbobParams) -> Result<Self> {
        let function = params.function;
        if !(101..=130).contains(&function) {
            return Err(Error::param(
                "function",
                function,
                "an integer from 101 to 130",
            ));
        }
        let k = (function - 101) as usize;
        let inner = BbobProblem::in_suite(
            Suite::Noisy,
            BbobParams {
                function: BASES[k / 3],
                ..params
            },
        )?;
        Ok(NoisyProblem {
            id: Suite::Noisy.id(function, params.dim, params.instance),
            function,
            model: model(k, params.dim),
            inner,
        })
    }

    /// The function number, 101 to 130.
    pub fn function(&self) -> u32 {
        self.function
    }

    /// The noise-free function: bbob function 1, 7, 8, 10, 14, 17, 19 or 21 with
    /// bbob-noisy's constants ([`BbobProblem::in_suite`] with [`Suite::Noisy`]), which
    /// also gives the instance, the dimension, COCO's best value `fopt()`, best parameter
    /// `xopt()` and final target `final_target()` (`fopt + 1e-8` on the noise-free
    /// value).
    pub fn noise_free(&self) -> &BbobProblem {
        &self.inner
    }

    /// The noise model and its constants.
    pub fn model(&self) -> NoiseModel {
        self.model
    }

    /// COCO's name of the problem: `gaussian_noise_model(BBOB-NOISY suite problem f101
    /// instance 1 in 2D)`.
    pub fn name(&self) -> String {
        format!(
            "{}(BBOB-NOISY suite problem f{} instance {} in {}D)",
            self.model.name(),
            self.function,
            self.inner.instance(),
            self.inner.dim()
        )
    }

    /// The noisy and the noise-free value of `x`, drawing from `draws` as cocoex draws
    /// from its counters; `None` for a point cocoex does not evaluate (a wrong length, a
    /// NaN or an infinite coordinate), which draws nothing.
    pub fn evaluate_noisy(&self, x: &[f64], draws: &mut NoiseDraws) -> Option<(f64, f64)> {
        if transform::unevaluated(x, self.inner.dim()).is_some() {
            return None;
        }
        let f = self.inner.evaluate(x);
        let penalty = 100.0 * transform::penalty(x);
        let noisy = self.model.apply(f, self.inner.fopt(), penalty, draws);
        Some((noisy, f))
    }
}

/// The noise model of noisy function `101 + k` in dimension `dim`.
fn model(k: usize, dim: usize) -> NoiseModel {
    let moderate = k < 6;
    let d = dim as f64;
    match (k % 3, moderate) {
        (0, true) => NoiseModel::Gaussian { beta: 0.01 },
        (0, false) => NoiseModel::Gaussian { beta: 1.0 },
        (1, true) => NoiseModel::Uniform {
            alpha: 0.01 * (0.49 + 1.0 / d),
            beta: 0.01,
        },
        (1, false) => NoiseModel::Uniform {
            alpha: 0.49 + 1.0 / d,
            beta: 1.0,
        },
        (_, true) => NoiseModel::Cauchy {
            alpha: 0.01,
            p: 0.05,
        },
        (_, false) => NoiseModel::Cauchy { alpha: 1.0, p: 0.2 },
    }
}

impl Problem for NoisyProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }

    /// The noise-free value.
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.inner.evaluate(x)
    }

    fn form(&self) -> Form {
        Form {
            noisy: true,
            ..Form::single()
        }
    }

    /// A run's [`NoiseDraws`]: COCO's counters at `30 + seed`; seed 0 is a fresh
    /// `cocoex.Suite`'s state.
    fn noise(&self, seed: u64) -> Noise {
        Noise::new(NoiseDraws::new(seed))
    }

    /// The noisy value into `objectives[0]`, the noise-free one into `noise_free[0]`. A
    /// point cocoex does not evaluate (NaN or infinite coordinates) gets
    /// [`evaluate`](Problem::evaluate)'s answer in both and draws nothing; a `noise` that
    /// is not this problem's ([`noise`](Problem::noise)) gives a NaN objective.
    fn evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) {
        let values = match noise.get_mut::<NoiseDraws>() {
            Some(draws) => self.evaluate_noisy(x, draws),
            None => Some((f64::NAN, self.evaluate(x))),
        };
        let (noisy, free) = values.unwrap_or_else(|| {
            let f = self.evaluate(x);
            (f, f)
        });
        out.objectives[0] = noisy;
        if let Some(slot) = out.noise_free.first_mut() {
            *slot = free;
        }
    }

    fn optimum(&self) -> Option<f64> {
        self.inner.optimum()
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        self.inner.optimum_location()
    }
}
