//! The problem trait: a black-box objective to minimise inside a box.

use crate::run::RunStart;
use crate::{Batch, Bounds, Downstream, Evaluation, Figure, Form, Noise, Region};

/// A named number a problem reports about a point: a part of its cost (`eval --json`) or
/// an exact quality measure the framework stores with each run.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Measure {
    /// A short snake_case name, unique within one list (`"length"`, `"ob_circle_1"`).
    pub name: String,
    /// The value; flags are 0 or 1.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_float::number"))]
    pub value: f64,
    /// The unit of `value` (`"m"`, `"N/s"`, `"1"` for flags and ratios); empty when not
    /// stated (and then left out of JSON, so records without units still parse).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "String::is_empty")
    )]
    pub unit: String,
}

impl Measure {
    /// Builds a measure without a unit.
    pub fn new(name: impl Into<String>, value: f64) -> Self {
        Self::with_unit(name, value, "")
    }

    /// Builds a measure with its unit.
    ///
    /// ```
    /// use optbench_core::Measure;
    /// let m = Measure::with_unit("peak_force", 14.4, "N");
    /// assert_eq!((m.name.as_str(), m.unit.as_str()), ("peak_force", "N"));
    /// ```
    pub fn with_unit(name: impl Into<String>, value: f64, unit: impl Into<String>) -> Self {
        Measure {
            name: name.into(),
            value,
            unit: unit.into(),
        }
    }
}

/// A black-box objective to minimise over [`Bounds`].
///
/// Only [`id`](Problem::id), [`bounds`](Problem::bounds) and
/// [`evaluate`](Problem::evaluate) are required; every other capability has a default
/// that says "not offered".
///
/// # Properties the framework relies on
/// - `evaluate` is a pure function of `x`: the same `x` gives the same bits, on every
///   call, thread and machine. No interior randomness, no clock, no I/O.
/// - It does not panic on any `x` inside the bounds; where the objective is undefined it
///   returns NaN, which the framework counts and treats as `+inf`.
/// - It allocates nothing per call (keep scratch space on the stack or precompute it in
///   the constructor): it is the hot path of every benchmark.
/// - `Send + Sync`: runs evaluate the same problem from several threads at once.
///
/// # Implementing
/// ```
/// use optbench_core::{Bounds, Problem};
///
/// struct Booth { bounds: Bounds }
/// impl Problem for Booth {
///     fn id(&self) -> &str { "booth" }
///     fn bounds(&self) -> &Bounds { &self.bounds }
///     fn evaluate(&self, x: &[f64]) -> f64 {
///         (x[0] + 2.0 * x[1] - 7.0).powi(2) + (2.0 * x[0] + x[1] - 5.0).powi(2)
///     }
///     fn optimum(&self) -> Option<f64> { Some(0.0) }
/// }
/// let p = Booth { bounds: Bounds::uniform(2, -10.0, 10.0).unwrap() };
/// assert_eq!(p.evaluate(&[1.0, 3.0]), 0.0);
/// ```
pub trait Problem: Send + Sync {
    /// A stable identifier of this instance, used in records and seeds.
    fn id(&self) -> &str;

    /// The search box; its dimension is the problem's.
    fn bounds(&self) -> &Bounds;

    /// The objective at `x` (`x.len() == bounds().dim()`), to minimise.
    fn evaluate(&self, x: &[f64]) -> f64;

    /// Evaluates the first `out.len()` points of `xs` into `out`.
    ///
    /// The default loops over [`evaluate`](Problem::evaluate); being a default method it
    /// is compiled for each implementor, so the loop dispatches statically and the
    /// framework pays one dynamic call per generation, not per point.
    fn evaluate_batch(&self, xs: &Batch, out: &mut [f64]) {
        for (f, x) in out.iter_mut().zip(xs.rows()) {
            *f = self.evaluate(x);
        }
    }

    /// [`evaluate_batch`](Problem::evaluate_batch) for a problem that can fail (one that
    /// runs in another process, say): the framework calls this one. Returns how many of
    /// the points *failed* to evaluate (the problem could not compute a value, as opposed
    /// to returning a bad one); their entries in `out` are NaN. The default evaluates and
    /// reports none.
    ///
    /// # Errors
    /// The problem as a whole broke (its process died, timed out ...): the run fails.
    fn try_evaluate_batch(&self, xs: &Batch, out: &mut [f64]) -> crate::Result<u64> {
        self.evaluate_batch(xs, out);
        Ok(0)
    }

    /// The form of the problem's values: objectives, constraints, noise (default: one
    /// objective, no constraint, noise-free). A problem of another form also implements
    /// [`evaluate_full`](Problem::evaluate_full); its variables' domains are its
    /// bounds' ([`Bounds::with_domains`]).
    fn form(&self) -> Form {
        Form::single()
    }

    /// Every value of `x` at once, into `out` (sized for [`form`](Problem::form) by the
    /// framework): the objectives as the optimiser sees them, the constraint values and,
    /// for a noisy problem, the noise-free objectives. `noise` is the run's own state
    /// ([`noise`](Problem::noise)). The default, for [`Form::single`], is
    /// [`evaluate`](Problem::evaluate).
    ///
    /// What [`evaluate`](Problem::evaluate) returns for a problem of another form, which
    /// sweeps and `optbench eval` use: a noisy problem's noise-free value, a constrained
    /// problem's objective alone, a multi-objective problem's first objective.
    ///
    /// ```
    /// use optbench_core::{Bounds, Evaluation, Form, Noise, Problem};
    ///
    /// /// min x^2 subject to 1 - x <= 0.
    /// struct Above { bounds: Bounds }
    /// impl Problem for Above {
    ///     fn id(&self) -> &str { "above" }
    ///     fn bounds(&self) -> &Bounds { &self.bounds }
    ///     fn evaluate(&self, x: &[f64]) -> f64 { x[0] * x[0] }
    ///     fn form(&self) -> Form { Form { constraints: 1, ..Form::single() } }
    ///     fn evaluate_full(&self, x: &[f64], _: &mut Noise, out: &mut Evaluation) {
    ///         out.objectives[0] = self.evaluate(x);
    ///         out.constraints[0] = 1.0 - x[0];
    ///     }
    /// }
    /// let p = Above { bounds: Bounds::uniform(1, -2.0, 2.0)? };
    /// let mut out = Evaluation::for_form(&p.form());
    /// p.evaluate_full(&[0.5], &mut Noise::none(), &mut out);
    /// assert_eq!((out.objectives[0], out.violation()), (0.25, 0.5));
    /// # Ok::<(), optbench_core::Error>(())
    /// ```
    fn evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) {
        let _ = noise;
        out.objectives[0] = self.evaluate(x);
    }

    /// [`evaluate_full`](Problem::evaluate_full) for a problem that can fail (one in
    /// another process), as [`try_evaluate_batch`](Problem::try_evaluate_batch) is for
    /// [`evaluate_batch`](Problem::evaluate_batch): whether the point *failed* (its
    /// values are then NaN). The default evaluates and cannot fail.
    ///
    /// # Errors
    /// The problem as a whole broke: the run fails.
    fn try_evaluate_full(
        &self,
        x: &[f64],
        noise: &mut Noise,
        out: &mut Evaluation,
    ) -> crate::Result<bool> {
        self.evaluate_full(x, noise, out);
        Ok(false)
    }

    /// A fresh noise state for one run, made from the run's noise `seed` (default: none,
    /// for a noise-free problem). Each run evaluates with its own state, so a noisy run
    /// reproduces bit for bit at any thread count.
    fn noise(&self, seed: u64) -> Noise {
        let _ = seed;
        Noise::none()
    }

    /// The region of interest of a multi-objective problem (ideal, nadir and reference
    /// indicator, for COCO's scoring); `None` (the default) when not known.
    fn region(&self) -> Option<Region> {
        None
    }

    /// The known optimal value f*, if any (for targets and success rates).
    fn optimum(&self) -> Option<f64> {
        None
    }

    /// A known optimal point, if any.
    fn optimum_location(&self) -> Option<Vec<f64>> {
        None
    }

    /// Names of the variables, in order (default `x1, x2, ...`).
    fn variable_names(&self) -> Vec<String> {
        (1..=self.bounds().dim()).map(|j| format!("x{j}")).collect()
    }

    /// The parts of the cost at `x` (for `optbench eval --json`); empty if not offered.
    fn breakdown(&self, _x: &[f64]) -> Vec<Measure> {
        Vec::new()
    }

    /// Exact quality measures of `x` that the framework stores with every run's best
    /// point (clearances, gaps to a true optimum, ...); empty if not offered. May be far
    /// more expensive than `evaluate`: it runs once per run.
    fn quality(&self, _x: &[f64]) -> Vec<Measure> {
        Vec::new()
    }

    /// Plain figure data of `x` (a path among obstacles, ...), drawn by the framework.
    fn figure(&self, _x: &[f64]) -> Option<Figure> {
        None
    }

    /// A problem-specific downstream check of a solution (path planning: SMC tracking):
    /// the main one of [`downstream_checks`](Problem::downstream_checks), the one
    /// `[downstream] every_run` runs on every run.
    fn downstream(&self) -> Option<&dyn Downstream> {
        None
    }

    /// Every downstream check the problem offers, the main one
    /// ([`downstream`](Problem::downstream)) first; the stored validation runs each on
    /// every optimiser's best point. Default: the main check alone.
    ///
    /// Several checks are variants of one check that a reader wants side by side, such as
    /// one plant tracked under two controller laws (path planning: `smc_tracking` with a
    /// boundary layer and `smc_tracking_sgn` with the paper's pure `sgn`, which chatters):
    /// each keeps its own id, verdict and metrics. Ids must be distinct.
    fn downstream_checks(&self) -> Vec<&dyn Downstream> {
        self.downstream().into_iter().collect()
    }

    /// The problem as the run `run` evaluates it: the framework asks this when a run
    /// starts and evaluates the run's points with what it returns. `None` (the default):
    /// the problem itself, which is all a problem computed in the framework's process
    /// needs. A problem that evaluates elsewhere returns a view bound to the run's facts
    /// ([`RunStart`]: its log file, its deadline); a problem that wraps another forwards
    /// it, wrapping the inner view.
    fn for_run(&self, run: &RunStart) -> Option<Box<dyn Problem + '_>> {
        let _ = run;
        None
    }
}

macro_rules! forward_problem {
    ($($t:ty),*) => {$(
        impl<P: Problem + ?Sized> Problem for $t {
            fn id(&self) -> &str { (**self).id() }
            fn bounds(&self) -> &Bounds { (**self).bounds() }
            fn evaluate(&self, x: &[f64]) -> f64 { (**self).evaluate(x) }
            fn evaluate_batch(&self, xs: &Batch, out: &mut [f64]) { (**self).evaluate_batch(xs, out) }
            fn try_evaluate_batch(&self, xs: &Batch, out: &mut [f64]) -> crate::Result<u64> { (**self).try_evaluate_batch(xs, out) }
            fn form(&self) -> Form { (**self).form() }
            fn evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) { (**self).evaluate_full(x, noise, out) }
            fn try_evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) -> crate::Result<bool> { (**self).try_evaluate_full(x, noise, out) }
            fn noise(&self, seed: u64) -> Noise { (**self).noise(seed) }
            fn region(&self) -> Option<Region> { (**self).region() }
            fn optimum(&self) -> Option<f64> { (**self).optimum() }
            fn optimum_location(&self) -> Option<Vec<f64>> { (**self).optimum_location() }
            fn variable_names(&self) -> Vec<String> { (**self).variable_names() }
            fn breakdown(&self, x: &[f64]) -> Vec<Measure> { (**self).breakdown(x) }
            fn quality(&self, x: &[f64]) -> Vec<Measure> { (**self).quality(x) }
            fn figure(&self, x: &[f64]) -> Option<Figure> { (**self).figure(x) }
            fn downstream(&self) -> Option<&dyn Downstream> { (**self).downstream() }
            fn downstream_checks(&self) -> Vec<&dyn Downstream> { (**self).downstream_checks() }
            fn for_run(&self, run: &RunStart) -> Option<Box<dyn Problem + '_>> { (**self).for_run(run) }
        }
    )*};
}
forward_problem!(&P, Box<P>, std::sync::Arc<P>);

/// Conveniences for every [`Problem`], never implemented by hand.
pub trait ProblemExt: Problem {
    /// `evaluate` with non-finite values mapped to `+inf`, as the framework counts them.
    fn evaluate_finite(&self, x: &[f64]) -> f64 {
        let f = self.evaluate(x);
        if f.is_finite() { f } else { f64::INFINITY }
    }
}

impl<P: Problem + ?Sized> ProblemExt for P {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::Sphere;

    #[test]
    fn dyn_problem_forwards_every_method() {
        let boxed: Box<dyn Problem> = Box::new(Sphere::new(2));
        let by_ref: &dyn Problem = &boxed;
        assert_eq!(by_ref.id(), "sphere");
        assert_eq!(by_ref.evaluate(&[3.0, 4.0]), 25.0);
        assert_eq!(by_ref.optimum(), Some(0.0));
        assert_eq!(by_ref.variable_names(), ["x1", "x2"]);
        let mut b = Batch::new(2);
        b.push(&[1.0, 1.0]);
        b.push(&[0.0, 2.0]);
        let mut out = [0.0; 2];
        by_ref.evaluate_batch(&b, &mut out);
        assert_eq!(out, [2.0, 4.0]);
        assert!(by_ref.downstream().is_none());
        assert!(by_ref.downstream_checks().is_empty());
    }
}
