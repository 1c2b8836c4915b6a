//! A search box narrower (or other) than a problem's own: `lower` / `upper` keys of a
//! `[[problems]]` table.

use super::BuiltProblem;
use crate::error::{Error, Result};
use optbench_core::run::RunStart;
use optbench_core::{Batch, Bounds, Downstream, Figure, Measure, Problem};
use serde_json::Value;
use std::sync::Arc;

/// A problem searched over other bounds than its own. Everything but the bounds (and the
/// known optimum, kept only when its location lies inside the new box) is the inner
/// problem's. `P` is the shared problem, or a run's view of it ([`Problem::for_run`]).
struct Rebounded<P> {
    inner: P,
    bounds: Bounds,
}

impl<P: Problem> Problem for Rebounded<P> {
    fn id(&self) -> &str {
        self.inner.id()
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.inner.evaluate(x)
    }
    fn evaluate_batch(&self, xs: &Batch, out: &mut [f64]) {
        self.inner.evaluate_batch(xs, out)
    }
    fn try_evaluate_batch(&self, xs: &Batch, out: &mut [f64]) -> optbench_core::Result<u64> {
        self.inner.try_evaluate_batch(xs, out)
    }
    fn optimum(&self) -> Option<f64> {
        self.optimum_location().and(self.inner.optimum())
    }
    fn optimum_location(&self) -> Option<Vec<f64>> {
        self.inner
            .optimum_location()
            .filter(|x| self.bounds.contains(x))
    }
    fn variable_names(&self) -> Vec<String> {
        self.inner.variable_names()
    }
    fn breakdown(&self, x: &[f64]) -> Vec<Measure> {
        self.inner.breakdown(x)
    }
    fn quality(&self, x: &[f64]) -> Vec<Measure> {
        self.inner.quality(x)
    }
    fn figure(&self, x: &[f64]) -> Option<Figure> {
        self.inner.figure(x)
    }
    fn downstream(&self) -> Option<&dyn Downstream> {
        self.inner.downstream()
    }
    fn downstream_checks(&self) -> Vec<&dyn Downstream> {
        self.inner.downstream_checks()
    }
    /// The inner problem's view of `run`, over these bounds.
    fn for_run(&self, run: &RunStart) -> Option<Box<dyn Problem + '_>> {
        let inner = self.inner.for_run(run)?;
        Some(Box::new(Rebounded {
            inner,
            bounds: self.bounds.clone(),
        }))
    }
}

/// Reads `lower` / `upper` (a number for every variable, or one number per variable;
/// either may be left out to keep the problem's own) and replaces the problem's bounds.
pub fn rebound(
    built: BuiltProblem,
    lower: Option<&Value>,
    upper: Option<&Value>,
) -> Result<BuiltProblem> {
    if lower.is_none() && upper.is_none() {
        return Ok(built);
    }
    let own = built.problem.bounds();
    let dim = own.dim();
    let side = |key: &str, v: Option<&Value>, own: &[f64]| -> Result<Vec<f64>> {
        let bad = |what: String| Error::Param {
            target: built.label.clone(),
            message: format!("`{key}`: {what}"),
        };
        match v {
            None => Ok(own.to_vec()),
            Some(Value::Number(n)) => Ok(vec![n.as_f64().unwrap_or(f64::NAN); dim]),
            Some(Value::Array(a)) if a.len() == dim => a
                .iter()
                .map(|x| {
                    x.as_f64()
                        .ok_or_else(|| bad(format!("{x} is not a number")))
                })
                .collect(),
            Some(other) => Err(bad(format!(
                "{other}: expected a number or an array of {dim} numbers"
            ))),
        }
    };
    let lo = side("lower", lower, own.lower())?;
    let hi = side("upper", upper, own.upper())?;
    let bounds = Bounds::new(lo, hi).map_err(|e| Error::Param {
        target: built.label.clone(),
        message: format!("`lower`/`upper`: {e}"),
    })?;
    let mut params = built.params.clone();
    if let Value::Object(m) = &mut params {
        m.insert("lower".into(), serde_json::json!(bounds.lower()));
        m.insert("upper".into(), serde_json::json!(bounds.upper()));
    }
    Ok(BuiltProblem {
        label: built.label,
        params,
        problem: Arc::new(Rebounded {
            inner: built.problem,
            bounds,
        }),
        plugin: built.plugin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Evaluates to `value`; a run's view evaluates to the run's evaluation budget.
    struct Counted {
        bounds: Bounds,
        value: f64,
    }

    impl Problem for Counted {
        fn id(&self) -> &str {
            "counted"
        }
        fn bounds(&self) -> &Bounds {
            &self.bounds
        }
        fn evaluate(&self, _: &[f64]) -> f64 {
            self.value
        }
        fn for_run(&self, run: &RunStart) -> Option<Box<dyn Problem + '_>> {
            Some(Box::new(Counted {
                bounds: self.bounds.clone(),
                value: run.evaluations? as f64,
            }))
        }
    }

    #[test]
    fn a_run_evaluates_through_the_inner_problems_view_over_the_new_bounds() {
        let inner = Counted {
            bounds: Bounds::uniform(2, -5.0, 5.0).unwrap(),
            value: 1.0,
        };
        let rebounded = Rebounded {
            inner: Arc::new(inner) as Arc<dyn Problem>,
            bounds: Bounds::uniform(2, 0.0, 1.0).unwrap(),
        };
        let run = RunStart {
            evaluations: Some(40),
            ..RunStart::default()
        };
        let view = rebounded.for_run(&run).unwrap();
        assert_eq!(view.bounds(), &Bounds::uniform(2, 0.0, 1.0).unwrap());
        assert_eq!(view.evaluate(&[0.5, 0.5]), 40.0);
        assert_eq!(rebounded.evaluate(&[0.5, 0.5]), 1.0);
        // A run the inner problem keeps no view of is evaluated by the problem itself.
        assert!(rebounded.for_run(&RunStart::default()).is_none());
    }
}
