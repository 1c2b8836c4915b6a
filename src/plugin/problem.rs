//! An external problem: [`Problem`] over the protocol, one process per concurrent run.

use super::context;
use super::fault::{Failure, Fault};
use super::message::{self, Defined, Values};
use super::{Plugin, Process, SetupError};
use optbench_core::{Batch, Bounds, Measure, Problem};
use serde_json::{Value, json};
use std::sync::{Arc, Mutex};

/// A problem evaluated by a plugin process. Processes hold no per-run state: each batch
/// is evaluated by an idle process (a new one when all are busy, checked to define the
/// same problem), which is then idle again.
#[derive(Debug)]
pub struct ExternalProblem {
    plugin: Arc<Plugin>,
    params: Value,
    defined: Defined,
    bounds: Bounds,
    idle: Mutex<Vec<Process>>,
}

impl ExternalProblem {
    /// Defines the problem `plugin` computes with `params` (resolved).
    ///
    /// # Errors
    /// The plugin fails, or defines a problem with malformed bounds.
    pub fn new(plugin: Arc<Plugin>, params: Value) -> Result<Self, SetupError> {
        let mut process = plugin.take(None)?;
        let defined = define(&plugin, &mut process, &params)?;
        if defined.dim != defined.lower.len() || defined.dim != defined.upper.len() {
            return Err(SetupError::BoundsLength {
                dim: defined.dim,
                lower: defined.lower.len(),
                upper: defined.upper.len(),
            });
        }
        let bounds = Bounds::new(defined.lower.clone(), defined.upper.clone())
            .map_err(|e| SetupError::Bounds(e.to_string()))?;
        Ok(ExternalProblem {
            plugin,
            params,
            defined,
            bounds,
            idle: Mutex::new(vec![process]),
        })
    }

    /// Closes the problem's processes, each of which must exit with status 0.
    ///
    /// # Errors
    /// The first that does not.
    pub fn close(mut self) -> Result<(), Failure> {
        let idle = std::mem::take(self.idle.get_mut().unwrap_or_else(|e| e.into_inner()));
        let stop = self.plugin.deadlines.stop;
        idle.into_iter().try_for_each(|p| p.close(stop))
    }

    /// An idle process, or a new one that defines the same problem.
    fn take(&self) -> Result<Process, Failure> {
        let log = context::current().log;
        let idle = self.idle.lock().unwrap_or_else(|e| e.into_inner()).pop();
        if let Some(p) = idle {
            p.set_log(log);
            return Ok(p);
        }
        let mut p = self.plugin.take(log)?;
        let d = define(&self.plugin, &mut p, &self.params)?;
        if (d.dim, &d.lower, &d.upper)
            != (self.defined.dim, &self.defined.lower, &self.defined.upper)
        {
            return Err(p.fail(Fault::protocol(
                "define",
                "a second process defined other bounds than the first",
            )));
        }
        Ok(p)
    }

    /// Evaluates `points` (quality measures too when `quality`), checking the reply's
    /// shape.
    fn evaluate_points(&self, points: &[&[f64]], quality: bool) -> Result<Values, Failure> {
        let mut p = self.take()?;
        let mut request = json!({"type": "evaluate", "quality": quality});
        if self.plugin.packed() {
            let flat = points.iter().flat_map(|x| x.iter().copied());
            request["packed_points"] = json!(message::pack(flat));
        } else {
            request["points"] = json!(points);
        }
        let wait = self.plugin.wait(context::current().deadline);
        let reply = p.request("evaluate", &request, "values", wait)?;
        let values = message::values("evaluate", reply).map_err(|f| p.fail(f))?;
        if values.values.len() != points.len() {
            let m = format!("{} values for {} points", values.values.len(), points.len());
            return Err(p.fail(Fault::protocol("evaluate", m)));
        }
        if let Some(i) = values.failed.iter().find(|&&i| i >= points.len()) {
            let m = format!("failed index {i} of {} points", points.len());
            return Err(p.fail(Fault::protocol("evaluate", m)));
        }
        if quality
            && values
                .quality
                .as_ref()
                .is_none_or(|q| q.len() != points.len())
        {
            let m = "no quality measure per point, although asked";
            return Err(p.fail(Fault::protocol("evaluate", m)));
        }
        self.idle.lock().unwrap_or_else(|e| e.into_inner()).push(p);
        Ok(values)
    }
}

/// Sends `define` and reads `defined`.
fn define(plugin: &Plugin, p: &mut Process, params: &Value) -> Result<Defined, Failure> {
    let wait = plugin.wait(None);
    let request = json!({"type": "define", "params": params});
    let reply = p.request("define", &request, "defined", wait)?;
    message::read("define", reply).map_err(|f| p.fail(f))
}

impl Problem for ExternalProblem {
    fn id(&self) -> &str {
        &self.plugin.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// # Panics
    /// When the plugin fails (the framework calls [`Problem::try_evaluate_batch`]).
    fn evaluate(&self, x: &[f64]) -> f64 {
        match self.evaluate_points(&[x], false) {
            Ok(v) if v.failed.is_empty() => v.values[0].unwrap_or(f64::NAN),
            Ok(_) => f64::NAN,
            Err(e) => panic!("{e}"),
        }
    }

    /// # Panics
    /// As [`ExternalProblem::evaluate`].
    fn evaluate_batch(&self, xs: &Batch, out: &mut [f64]) {
        if let Err(e) = self.try_evaluate_batch(xs, out) {
            panic!("{e}");
        }
    }

    fn try_evaluate_batch(&self, xs: &Batch, out: &mut [f64]) -> optbench_core::Result<u64> {
        let points: Vec<&[f64]> = xs.rows().take(out.len()).collect();
        let values = self.evaluate_points(&points, false)?;
        for (o, v) in out.iter_mut().zip(&values.values) {
            *o = v.unwrap_or(f64::NAN);
        }
        let mut failed = values.failed.clone();
        failed.sort_unstable();
        failed.dedup();
        for &i in &failed {
            out[i] = f64::NAN;
        }
        Ok(failed.len() as u64)
    }

    fn optimum(&self) -> Option<f64> {
        self.defined.optimum
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        self.defined.optimum_location.clone()
    }

    /// # Panics
    /// As [`ExternalProblem::evaluate`] (the run is recorded as failed).
    fn quality(&self, x: &[f64]) -> Vec<Measure> {
        if self.defined.quality.is_empty() {
            return Vec::new();
        }
        let values = match self.evaluate_points(&[x], true) {
            Ok(v) => v,
            Err(e) => panic!("{e}"),
        };
        let measures = values.quality.unwrap_or_default().swap_remove(0);
        self.defined
            .quality
            .iter()
            .map(|name| {
                let v = measures.get(name).copied().flatten().unwrap_or(f64::NAN);
                Measure::new(name.clone(), v)
            })
            .collect()
    }
}

impl Drop for ExternalProblem {
    fn drop(&mut self) {
        let idle = std::mem::take(self.idle.get_mut().unwrap_or_else(|e| e.into_inner()));
        for p in idle {
            let _ = p.close(self.plugin.deadlines.stop);
        }
    }
}
