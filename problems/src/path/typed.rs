//! The paper's path problem posed with typed variables, as a user would write their own
//! problem: the number of control points is an integer variable, and the obstacles are
//! inequality constraints instead of a penalty.

use super::problem::{MAX_N, PathParams, PathProblem};
use super::scenario::Scenario;
use optbench_core::{
    Bounds, Domain, Error, Evaluation, Figure, Form, Measure, Noise, Problem, Result,
};

/// The paper's spline path planning (PAPER.md section 2) with the number of free control
/// points `k` as an integer variable and each obstacle as a constraint `g(x) <= 0`
/// (registered as `path-typed`, presets `s1`, `s2`, `s3`; parameters those of
/// [`PathParams`], with `n` the **largest** number of control points, `2..=64`).
///
/// Decision vector `x = [k, fx1..fxn, fy1..fyn]` (dimension `2 n + 1`): `k` an integer in
/// `[1, n]`, then the coordinates of `n` control points in the scenario's box, of which
/// the first `k` (`fx1..fxk`, `fy1..fyk`) are used: the spline through start, those `k`
/// points and goal at knots `j / (k + 1)`, sampled at `nop` parameters, as `path` with
/// `n = k` (the coordinates beyond `k` do not change any value). A non-integral `k` is
/// rounded to the nearest integer, as bbob-mixint rounds its integer variables, so an
/// optimiser run with the `relax` adaptation gets the value of `round(k)`.
///
/// - Objective: the polyline length `L` of the samples (eqs. 66-68): the paper's cost
///   without its penalty, since `path`'s cost `L (1 + beta OB) + alpha OB` (eq. 69) is
///   `L` exactly where `OB = 0`.
/// - Constraints, one per obstacle grown by the tool radius (circles first, then
///   rectangles): `g_o(x) = OB_o`, the paper's penalty of that obstacle (eqs. 71-78: a
///   circle's mean of `max(1 - d/r, 0)` over the samples, a rectangle's count of samples
///   `2..nop` strictly inside). `g_o >= 0` always, and `g_o <= 0` (that is `= 0`) exactly
///   when no sample enters the obstacle: the feasible points are `path`'s points of
///   `OB = 0`, where both problems have the same value. `alpha` and `beta` have no use
///   here and must keep their defaults.
///
/// ```
/// use optbench_core::{Evaluation, Noise, Problem};
/// use optbench_problems::path::{PathParams, PathTypedProblem};
/// let p = PathTypedProblem::new(PathParams { n: 4, ..PathParams::scenario("s2") })?;
/// assert_eq!(p.bounds().dim(), 9);
/// assert_eq!(p.form().constraints, 2); // the two circles of scenario 2
/// // k = 1: one control point, on the straight segment at its middle (the other three
/// // points are ignored); the segment crosses the small circle, so g_2 > 0.
/// let x = [1.0, 0.024, 0.0, 0.0, 0.0, 0.047, 0.0, 0.0, 0.0];
/// let mut out = Evaluation::for_form(&p.form());
/// p.evaluate_full(&x, &mut Noise::none(), &mut out);
/// assert!((out.objectives[0] - 0.028f64.hypot(0.074)).abs() < 1e-12);
/// assert_eq!(out.constraints[0], 0.0);
/// assert!(out.constraints[1] > 0.0);
/// # Ok::<(), optbench_core::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct PathTypedProblem {
    id: String,
    /// `path` with `n = k` for `k = 1..=n`, at index `k - 1`.
    by_count: Vec<PathProblem>,
    bounds: Bounds,
}

impl PathTypedProblem {
    /// Builds the problem the parameters describe (`n`: the largest number of control
    /// points).
    ///
    /// # Errors
    /// As [`PathProblem::new`], and [`Error::Param`] for `n < 2` or `alpha`, `beta` other
    /// than their defaults.
    pub fn new(params: PathParams) -> Result<Self> {
        let scenario = params.load_scenario()?;
        Self::with_scenario(scenario, params)
    }

    /// Builds the problem on a given scenario; `params.scenario` is ignored.
    ///
    /// # Errors
    /// As [`PathTypedProblem::new`].
    pub fn with_scenario(scenario: Scenario, params: PathParams) -> Result<Self> {
        let defaults = PathParams::default();
        if !(2..=MAX_N).contains(&params.n) {
            return Err(Error::param(
                "n",
                params.n,
                "an integer in 2..=64 (path-typed: the largest number of control points)",
            ));
        }
        for (key, v, default) in [
            ("alpha", params.alpha, defaults.alpha),
            ("beta", params.beta, defaults.beta),
        ] {
            if v != default {
                return Err(Error::param(
                    key,
                    v,
                    "unset: path-typed has no penalty weights (its obstacles are constraints)",
                ));
            }
        }
        let by_count = (1..=params.n)
            .map(|k| {
                let params = PathParams {
                    n: k,
                    ..params.clone()
                };
                PathProblem::with_scenario(scenario.clone(), params)
            })
            .collect::<Result<Vec<_>>>()?;
        let widest = &by_count[params.n - 1];
        let points = widest.bounds();
        let bounds = Bounds::new(
            [&[1.0][..], points.lower()].concat(),
            [&[params.n as f64][..], points.upper()].concat(),
        )?;
        let domains = std::iter::once(Domain::Integer)
            .chain(std::iter::repeat_n(Domain::Continuous, points.dim()))
            .collect();
        Ok(PathTypedProblem {
            id: format!("path-typed-{}", scenario.name()),
            bounds: bounds.with_domains(domains)?,
            by_count,
        })
    }

    /// The largest number of control points `n`.
    fn max_n(&self) -> usize {
        self.by_count.len()
    }

    /// The number of control points `x` uses: `round(x[0])`, when it is in `[1, n]` and
    /// `x` has the problem's dimension.
    pub fn count(&self, x: &[f64]) -> Option<usize> {
        let k = x.first()?.round();
        let admissible = x.len() == self.bounds.dim() && (1.0..=self.max_n() as f64).contains(&k);
        admissible.then_some(k as usize)
    }

    /// `f(path, points)` with `path` the problem of `k` control points and `points` the
    /// `2 k` coordinates of `x` it uses (`fx1..fxk, fy1..fyk`), copied to the stack;
    /// `None` for an `x` of the wrong dimension or `k` outside `[1, n]`.
    fn with_points<R>(&self, x: &[f64], f: impl FnOnce(&PathProblem, &[f64]) -> R) -> Option<R> {
        let k = self.count(x)?;
        let n = self.max_n();
        let mut buf = [0.0; 2 * MAX_N];
        buf[..k].copy_from_slice(&x[1..=k]);
        buf[k..2 * k].copy_from_slice(&x[1 + n..1 + n + k]);
        Some(f(&self.by_count[k - 1], &buf[..2 * k]))
    }
}

impl Problem for PathTypedProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The objective alone: the length `L` (NaN for a wrong dimension or `k` outside
    /// `[1, n]`).
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.with_points(x, |p, v| p.parts(v, |_, _| {}).length)
            .unwrap_or(f64::NAN)
    }

    /// One objective, one constraint per obstacle.
    fn form(&self) -> Form {
        Form {
            constraints: self.by_count[0].obstacles().len(),
            ..Form::single()
        }
    }

    /// The length and each obstacle's penalty `OB_o` as its constraint value, from one
    /// walk of the samples; NaN everywhere where [`evaluate`](Problem::evaluate) is NaN.
    fn evaluate_full(&self, x: &[f64], _noise: &mut Noise, out: &mut Evaluation) {
        let g = &mut out.constraints;
        match self.with_points(x, |p, v| p.parts_into(v, g).length) {
            Some(length) => out.objectives[0] = length,
            None => {
                out.objectives[0] = f64::NAN;
                out.constraints.fill(f64::NAN);
            }
        }
    }

    /// `|goal - start|` when the straight segment's samples touch no obstacle (then it is
    /// feasible, and no spline from start to goal is shorter); else unknown.
    fn optimum(&self) -> Option<f64> {
        self.by_count[self.max_n() - 1].optimum()
    }

    /// `k = n` control points evenly spaced on the straight segment, when it is feasible.
    fn optimum_location(&self) -> Option<Vec<f64>> {
        let points = self.by_count[self.max_n() - 1].optimum_location()?;
        Some([vec![self.max_n() as f64], points].concat())
    }

    /// `k`, then `path`'s names for `n` control points (`fx1..fxn`, `fy1..fyn`).
    fn variable_names(&self) -> Vec<String> {
        let points = self.by_count[self.max_n() - 1].variable_names();
        std::iter::once("k".to_owned()).chain(points).collect()
    }

    /// `k`, then `path`'s breakdown of the points used (`cost`: `path`'s penalised cost
    /// there; `length`: this problem's objective; `ob_circle_1`, ...: its constraint
    /// values).
    fn breakdown(&self, x: &[f64]) -> Vec<Measure> {
        let Some((k, parts)) = self
            .count(x)
            .zip(self.with_points(x, |p, v| p.breakdown(v)))
        else {
            return vec![Measure::new("length", f64::NAN)];
        };
        std::iter::once(Measure::new("k", k as f64))
            .chain(parts)
            .collect()
    }

    /// `control_points` (`k`), then `path`'s quality measures of the spline of the points
    /// used (clearances, continuous collision, gap to the shortest collision-free path).
    fn quality(&self, x: &[f64]) -> Vec<Measure> {
        let (Some(k), Some(measures)) = (self.count(x), self.with_points(x, |p, v| p.quality(v)))
        else {
            return Vec::new();
        };
        std::iter::once(Measure::with_unit("control_points", k as f64, "1"))
            .chain(measures)
            .collect()
    }

    /// `path`'s figure of the spline of the points used.
    fn figure(&self, x: &[f64]) -> Option<Figure> {
        self.with_points(x, |p, v| p.figure(v)).flatten()
    }
}
