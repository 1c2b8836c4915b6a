//! bbob-constrained: nine bbob objective functions with 1 to `6 + 3d` active linear
//! constraints (plus half as many inactive ones), perturbed by bbob's nonlinear maps, as
//! cocoex 2.8.2 computes them (`suite_cons_bbob.c`, `suite_cons_bbob_problems.c`,
//! `c_linear.c`), and how COCO counts and scores their evaluations ([`scoring`]).

mod inverse;
mod linear;
mod objective;
pub mod scoring;

use super::MAX_DIM;
use super::problem::{BbobParams, FINAL_PRECISION};
use super::random;
use super::transform::{Overflow, unevaluated, with_scratch};
use linear::{Constraints, Recipe};
use objective::{Kind, Objective, Warp};
use optbench_core::{Bounds, Error, Evaluation, Form, Noise, Problem, Result};

/// The number of bbob-constrained functions: 9 objectives x 6 numbers of constraints.
pub const CONSTRAINED_FUNCTIONS: u32 = 54;

/// The largest instance of a bbob-constrained problem: its seeds (`f + 20000 i`, plus
/// `1000000` for the rotations) then stay below `2^31 - 1`, where COCO's legacy generator
/// is the plain minimal-standard sequence.
pub const CONSTRAINED_MAX_INSTANCE: u32 = 100_000;

/// COCO's number of active constraints of function `f` in `d` dimensions
/// (`nb_of_linear_constraints`): 1, 2, 6, `6 + d/2`, `6 + d`, `6 + 3d` for the six
/// functions of each objective.
fn active_constraints(function: u32, dim: usize) -> usize {
    match (function - 1) % 6 {
        0 => 1,
        1 => 2,
        2 => 6,
        3 => 6 + dim / 2,
        4 => 6 + dim,
        _ => 6 + 3 * dim,
    }
}

/// COCO's feasible direction, scaled (`feasible_direction_set_length`): `p` times
/// `(0.75 + 0.25 u) / max_i max(p_i / (5 - c_i), p_i / (-5 - c_i))`, with `u` from
/// `bbob2009_unif(1, rseed + 412)`, so that `c + p` stays in the box.
fn set_length(p: &mut [f64], shift: &[f64], rseed: i64) {
    let max = |a: f64, b: f64| if a >= b { a } else { b };
    let mut rel = 0.0;
    for (v, c) in p.iter().zip(shift) {
        rel = max(rel, v / (5.0 - c));
        rel = max(rel, v / (-5.0 - c));
    }
    let u = random::uniform(1, rseed + 412)[0];
    let scale = (0.75 + u * (1.0 - 0.75)) / rel;
    p.iter_mut().for_each(|v| *v *= scale);
}

/// One problem of COCO's `bbob-constrained` suite, as cocoex 2.8.2 computes it: minimise
/// `f(x)` subject to `g_j(x) <= 0`, `j = 1..k`.
///
/// - Function `f` in `1..=54`: objective `ceil(f / 6)` (sphere, separable ellipsoid,
///   linear slope, rotated ellipsoid, discus, bent cigar, different powers, separable
///   and rotated Rastrigin), with `1, 2, 6, 6 + d/2, 6 + d, 6 + 3d` active constraints
///   for the six functions of each, and half as many (rounded down) inactive ones: at
///   `d = 10`, `k` is 1, 3, 9, 16, 24, 54. [`constraints`](Self::constraints) is `k`.
/// - The constraints are linear in `T(x - x*)`, where `T` is the objective's nonlinear
///   map (`T_osz` for the ellipsoids and the discus, `T_asy^0.2` for the bent cigar, both for the
///   Rastrigins, none otherwise): at `x*` ([`xopt`](Self::xopt)), the constrained
///   optimum, every active constraint is 0 and [`fopt`](Self::fopt) is the objective.
/// - [`evaluate`](Problem::evaluate) is the objective alone and
///   [`evaluate_constraints`](Self::evaluate_constraints) the `k` constraint values, each
///   as cocoex's `problem(x)` and `problem.constraint(x)` give them; nothing is defined
///   by the box `[-5, 5]^d` (no penalty, no `inf` outside). A coordinate `+-inf` gives
///   `+inf` everywhere, else a NaN gives NaN.
/// - [`initial_solution`](Self::initial_solution) is COCO's feasible starting point.
/// - The id is COCO's, `bbob-constrained_f001_i01_d05`.
///
/// How COCO counts the evaluations of these problems and scores them is [`scoring`]'s.
///
/// ```
/// use optbench_core::Problem;
/// use optbench_problems::bbob::{BbobParams, ConstrainedProblem};
///
/// let p = ConstrainedProblem::new(BbobParams { function: 2, dim: 10, instance: 1 }).unwrap();
/// assert_eq!(p.id(), "bbob-constrained_f002_i01_d10");
/// assert_eq!(p.constraints(), 3);
/// let mut g = vec![0.0; 3];
/// p.evaluate_constraints(p.initial_solution(), &mut g);
/// assert!(g.iter().all(|&v| v <= 0.0));
/// assert_eq!(p.evaluate(p.xopt()), p.fopt());
/// ```
#[derive(Debug)]
pub struct ConstrainedProblem {
    id: String,
    params: BbobParams,
    bounds: Bounds,
    kind: Kind,
    objective: Objective,
    warp: Warp,
    constraints: Constraints,
    xopt: Vec<f64>,
    fopt: f64,
    initial: Vec<f64>,
}

impl ConstrainedProblem {
    /// Builds the problem; an error names the parameter and its allowed range.
    pub fn new(params: BbobParams) -> Result<Self> {
        let BbobParams {
            function,
            dim,
            instance,
        } = params;
        for (key, value, range) in [
            (
                "function",
                function as usize,
                1..=CONSTRAINED_FUNCTIONS as usize,
            ),
            ("dim", dim, 2..=MAX_DIM),
            (
                "instance",
                instance as usize,
                1..=CONSTRAINED_MAX_INSTANCE as usize,
            ),
        ] {
            if !range.contains(&value) {
                let allowed = format!("an integer from {} to {}", range.start(), range.end());
                return Err(Error::param(key, value, &allowed));
            }
        }
        // The whole problem is shifted by bbob's xopt of `f + 10000 i`; the objective is
        // drawn from `f + 20000 i` (`coco_get_cons_bbob_problem`).
        let xopt = random::xopt(dim, i64::from(function) + 10_000 * i64::from(instance));
        let rseed = i64::from(function) + 20_000 * i64::from(instance);
        let kind = Kind::of(function);
        let objective = Objective::new(kind, dim, function, instance, rseed);
        let mut feasible = objective.gradient_at_origin(dim);
        set_length(&mut feasible, &xopt, rseed);
        let constraints = Recipe {
            function,
            instance,
            active: active_constraints(function, dim),
            feasible: &feasible,
        }
        .build();
        let warp = kind.warp(dim);
        let initial = warp.initial_solution(&feasible, &xopt);
        // COCO's best value: the objective at the origin of the unshifted problem (the
        // linear slope, whose objective is not shifted, at xopt), times the scale.
        let at = match kind {
            Kind::LinearSlope => xopt.clone(),
            _ => vec![0.0; dim],
        };
        let fopt = with_scratch(dim, |v| objective.value(&at, v)) * kind.scale();
        Ok(ConstrainedProblem {
            id: format!("bbob-constrained_f{function:03}_i{instance:02}_d{dim:02}"),
            params,
            bounds: Bounds::uniform(dim, -5.0, 5.0)?,
            kind,
            objective,
            warp,
            constraints,
            xopt,
            fopt,
            initial,
        })
    }

    /// The function (1 to 54), dimension and instance.
    pub fn params(&self) -> &BbobParams {
        &self.params
    }

    /// `k`, the number of constraints (cocoex's `number_of_constraints`), active and
    /// inactive.
    pub fn constraints(&self) -> usize {
        self.constraints.len()
    }

    /// COCO's best value (`best_value`, the "Fopt" of its logs and the base of its
    /// targets): the objective at [`xopt`](Self::xopt).
    pub fn fopt(&self) -> f64 {
        self.fopt
    }

    /// COCO's best parameter, the constrained optimum: bbob's `xopt` of `f + 10000 i`, on
    /// a `1e-4` grid in `[-4, 4]^d`.
    pub fn xopt(&self) -> &[f64] {
        &self.xopt
    }

    /// COCO's final target, `fopt + 1e-8`.
    pub fn final_target(&self) -> f64 {
        self.fopt + FINAL_PRECISION
    }

    /// COCO's initial solution (`coco_problem_get_initial_solution`, cocoex's
    /// `initial_solution`): feasible, inside the box, where the objective is between
    /// 100 and 10^5 above [`fopt`](Self::fopt). It is the objective's scaled gradient at
    /// the unshifted origin, mapped back through the nonlinear map (halved until it lies
    /// inside the box) and shifted by `xopt`.
    pub fn initial_solution(&self) -> &[f64] {
        &self.initial
    }

    /// The `k` constraint values at `x` into `out` (`k` long), as cocoex's
    /// `problem.constraint(x)`: `g_j(x) <= 0` is feasible. A coordinate `+-inf` makes
    /// every value `+inf`, else a NaN makes every value NaN; so does a point of the wrong
    /// length (NaN).
    pub fn evaluate_constraints(&self, x: &[f64], out: &mut [f64]) {
        if let Some(v) = unevaluated(x, self.params.dim) {
            out.fill(v);
            return;
        }
        with_scratch(x.len(), |u| {
            self.map(x, u);
            self.constraints_at(u, out);
        });
    }

    /// `u`, the point the constraints see (and the objective but for the linear slope):
    /// `T(x - xopt)`, `T` the objective's nonlinear map, and whether a stage of `T`
    /// overflowed to an infinity.
    fn map(&self, x: &[f64], u: &mut [f64]) -> Overflow {
        let mut inf = Overflow::default();
        for (i, (u, (x, c))) in u.iter_mut().zip(x.iter().zip(&self.xopt)).enumerate() {
            *u = self.warp.apply(i, x - c, &mut inf);
        }
        inf
    }

    /// The objective, before the scale, at a finite `x` whose mapped point is `u`:
    /// `+inf` if the map overflowed (COCO's next level sees an infinite coordinate).
    fn objective_at(&self, x: &[f64], u: &[f64], inf: &Overflow) -> f64 {
        with_scratch(x.len(), |v| match self.kind {
            // The linear slope's objective is not shifted (`transform_vars_shift(...,
            // shift_constraint_only = 1)`) and has no map.
            Kind::LinearSlope => self.objective.value(x, v),
            _ => inf.or(self.objective.value(u, v)),
        })
    }

    /// The constraint values at the mapped point `u`: COCO checks it once more where
    /// the constraints are stacked (`+inf` everywhere for an infinite coordinate, else
    /// NaN for a NaN).
    fn constraints_at(&self, u: &[f64], out: &mut [f64]) {
        match unevaluated(u, u.len()) {
            Some(v) => out.fill(v),
            None => self.constraints.evaluate(u, out),
        }
    }
}

impl Problem for ConstrainedProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The objective alone, as cocoex's `problem(x)`.
    fn evaluate(&self, x: &[f64]) -> f64 {
        if let Some(v) = unevaluated(x, self.params.dim) {
            return v;
        }
        with_scratch(x.len(), |u| {
            let inf = self.map(x, u);
            self.objective_at(x, u, &inf) * self.kind.scale()
        })
    }

    /// One objective and [`constraints`](ConstrainedProblem::constraints) constraints.
    fn form(&self) -> Form {
        Form {
            constraints: self.constraints.len(),
            ..Form::single()
        }
    }

    /// The objective and every constraint value at once, each as
    /// [`evaluate`](Problem::evaluate) and
    /// [`evaluate_constraints`](ConstrainedProblem::evaluate_constraints) give them
    /// (cocoex's `problem(x)` and `problem.constraint(x)`: COCO counts one evaluation of
    /// each, [`scoring::Counts`]).
    fn evaluate_full(&self, x: &[f64], _noise: &mut Noise, out: &mut Evaluation) {
        if let Some(v) = unevaluated(x, self.params.dim) {
            out.objectives[0] = v;
            out.constraints.fill(v);
            return;
        }
        with_scratch(x.len(), |u| {
            let inf = self.map(x, u);
            out.objectives[0] = self.objective_at(x, u, &inf) * self.kind.scale();
            self.constraints_at(u, &mut out.constraints);
        });
    }

    fn optimum(&self) -> Option<f64> {
        Some(self.fopt)
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        Some(self.xopt.clone())
    }
}
