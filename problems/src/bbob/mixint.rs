//! bbob-mixint: the bbob functions with four fifths of the variables integer, exposed as
//! COCO exposes them, a continuous box whose problem rounds (`suite_bbob_mixint.c`,
//! `transform_vars_discretize.c`).

use super::LARGESCALE_MAX_DIM;
use super::problem::{BbobParams, BbobProblem, FINAL_PRECISION};
use super::suite::Suite;
use super::transform;
use optbench_core::{Bounds, Error, Problem, Result};
use serde::{Deserialize, Serialize};

/// The largest dimension of a bbob-mixint problem (from 50 on, its functions are
/// bbob-largescale's, whose largest dimension this is). COCO's are 5, 10, 20, 40, 80, 160.
pub const MIXINT_MAX_DIM: usize = LARGESCALE_MAX_DIM;

/// The number of values of each fifth of the variables; 0: continuous.
const CARDINALITIES: [usize; 5] = [2, 4, 8, 16, 0];

/// From this dimension on, the inner functions are bbob-largescale's.
const LARGE_SCALE_FROM: usize = 50;

/// COCO's factors of the values, f1 to f24 (`suite_bbob_mixint_scaling_factors`).
const SCALING: [f64; 24] = [
    1.0, 1e-3, 1e-1, 1e-1, 1.0, 1e-2, 1.0, 1e-2, 1e-2, 1e-3, 1e-2, 1e-4, 1e-1, 1.0, 1e-1, 1.0,
    10.0, 1.0, 10.0, 1e-1, 1.0, 1.0, 10.0, 1e-1,
];

/// The discretisation of one integer coordinate with values `0..=upper`: value `k` stands
/// for `lower + width k / upper - offset` of the inner function, a grid placed inside
/// `[-4, 4]` and shifted so that the inner optimum is on it.
#[derive(Debug, Clone, Copy)]
struct Grid {
    upper: f64,
    lower: f64,
    width: f64,
    offset: f64,
}

impl Grid {
    /// `k` values over `[-4, 4]`, shifted to the inner optimum `xopt`; returns the grid
    /// and the integer nearest the optimum (`transform_vars_discretize`, whose lower
    /// bound 0 drops out of its formulas).
    fn new(values: usize, xopt: f64) -> (Grid, f64) {
        let (l, u) = (-4.0, 4.0);
        let n = values as f64;
        let lower = l + (u - l) / (n + 1.0);
        let upper_inner = u - (u - l) / (n + 1.0);
        let width = upper_inner - lower;
        let upper = n - 1.0;
        let outer = upper * (xopt - lower) / width;
        let outer = (outer + 1e-7 + 0.5).floor().clamp(0.0, upper);
        let approx = lower + width * outer / upper;
        let grid = Grid {
            upper,
            lower,
            width,
            offset: approx - xopt,
        };
        (grid, outer)
    }

    /// The inner coordinate of `x`: rounded half up, clamped to `0..=upper`, mapped.
    fn inner(&self, x: f64) -> f64 {
        let k = (x + 0.5).floor();
        let k = if k < 0.0 { 0.0 } else { k };
        let k = if k > self.upper { self.upper } else { k };
        self.lower + self.width * k / self.upper - self.offset
    }
}

/// The parameters of a [`MixintProblem`] (registry id `bbob-mixint`): [`BbobParams`] whose
/// default dimension is 5, the smallest a mixint problem has.
///
/// ```
/// use optbench_problems::bbob::MixintParams;
/// assert_eq!(MixintParams::default().0.dim, 5);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct MixintParams(pub BbobParams);

impl Default for MixintParams {
    fn default() -> Self {
        MixintParams(BbobParams {
            dim: 5,
            ..BbobParams::default()
        })
    }
}

/// One problem of COCO's `bbob-mixint` suite, as cocoex 2.8.2 computes it: bbob's
/// function `f` (bbob-largescale's from `d = 50` on) with its first `4d/5` coordinates
/// integer, times COCO's factor for `f`.
///
/// - The dimension is a multiple of 5. Each fifth of the coordinates has its own values:
///   `{0, 1}`, `{0..3}`, `{0..7}`, `{0..15}`, and the last fifth is continuous in
///   `[-5, 5]`; [`bounds`](Problem::bounds) is that box (`[0, 1]`, `[0, 3]`, ...), its
///   first `4d/5` variables of [`Domain::Integer`](optbench_core::Domain::Integer).
/// - The problem rounds its integer coordinates itself (half up, then clamped to their
///   range), so `f(x) = f(round(x))`: an optimiser without integer support runs on it
///   with the adaptation `relax` (`adapt = ["relax"]`).
/// - [`optimum`](Problem::optimum) is COCO's best value (the inner best value times the
///   factor) and [`optimum_location`](Problem::optimum_location) COCO's best parameter
///   (the inner optimum moved to the nearest grid point).
/// - The id is COCO's, `bbob-mixint_f001_i01_d05`.
///
/// ```
/// use optbench_core::Problem;
/// use optbench_problems::bbob::{BbobParams, MixintProblem};
///
/// let p = MixintProblem::new(BbobParams { function: 1, dim: 5, instance: 1 }).unwrap();
/// assert_eq!(p.id(), "bbob-mixint_f001_i01_d05");
/// assert_eq!(p.bounds().upper(), &[1.0, 3.0, 7.0, 15.0, 5.0]);
/// let x = [0.7, 2.2, 6.5, 11.0, 0.3];
/// assert_eq!(p.evaluate(&x), p.evaluate(&[1.0, 2.0, 7.0, 11.0, 0.3]));
/// ```
#[derive(Debug)]
pub struct MixintProblem {
    id: String,
    inner: BbobProblem,
    bounds: Bounds,
    grids: Vec<Grid>,
    factor: f64,
    xopt: Vec<f64>,
}

impl MixintProblem {
    /// Builds the problem; an error names the parameter and its allowed values.
    pub fn new(params: BbobParams) -> Result<Self> {
        let dim = params.dim;
        if !dim.is_multiple_of(5) || !(5..=MIXINT_MAX_DIM).contains(&dim) {
            let allowed = format!("a multiple of 5 from 5 to {MIXINT_MAX_DIM}");
            return Err(Error::param("dim", dim, &allowed));
        }
        let suite = if dim < LARGE_SCALE_FROM {
            Suite::Bbob
        } else {
            Suite::LargeScale
        };
        let inner = BbobProblem::in_suite(suite, params.clone())?;
        let fifth = dim / 5;
        let integers = dim - fifth;
        let (mut lower, mut upper) = (vec![-5.0; dim], vec![5.0; dim]);
        let mut xopt = inner.xopt().to_vec();
        let mut grids = Vec::with_capacity(integers);
        for (i, (x, (lo, up))) in xopt
            .iter_mut()
            .zip(lower.iter_mut().zip(upper.iter_mut()))
            .enumerate()
            .take(integers)
        {
            let (grid, at) = Grid::new(CARDINALITIES[i / fifth], *x);
            (*lo, *up) = (0.0, grid.upper);
            *x = at;
            grids.push(grid);
        }
        Ok(MixintProblem {
            id: format!(
                "bbob-mixint_f{:03}_i{:02}_d{dim:02}",
                params.function, params.instance
            ),
            factor: SCALING[params.function as usize - 1],
            bounds: Bounds::new(lower, upper)?.with_domains(
                (0..dim)
                    .map(|j| {
                        if j < integers {
                            optbench_core::Domain::Integer
                        } else {
                            optbench_core::Domain::Continuous
                        }
                    })
                    .collect(),
            )?,
            inner,
            grids,
            xopt,
        })
    }

    /// The continuous problem that is discretised (bbob's, or bbob-largescale's from
    /// `d = 50` on), unscaled.
    pub fn inner(&self) -> &BbobProblem {
        &self.inner
    }

    /// The number of integer coordinates, the first ones: `4d/5`.
    pub fn integer_variables(&self) -> usize {
        self.grids.len()
    }

    /// COCO's best value: the inner one times the function's factor.
    pub fn fopt(&self) -> f64 {
        self.inner.fopt() * self.factor
    }

    /// COCO's final target, `fopt + 1e-8`.
    pub fn final_target(&self) -> f64 {
        self.fopt() + FINAL_PRECISION
    }
}

impl Problem for MixintProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> f64 {
        let n = self.xopt.len();
        if let Some(v) = transform::unevaluated(x, n) {
            return v;
        }
        let mut z = [0.0; MIXINT_MAX_DIM];
        let z = &mut z[..n];
        z.copy_from_slice(x);
        for (v, g) in z.iter_mut().zip(&self.grids) {
            *v = g.inner(*v);
        }
        self.inner.evaluate(z) * self.factor
    }

    fn optimum(&self) -> Option<f64> {
        Some(self.fopt())
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        Some(self.xopt.clone())
    }
}
