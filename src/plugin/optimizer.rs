//! An external optimiser: [`Optimizer`] and [`Search`] over the protocol.

use super::context;
use super::fault::{Failure, Fault};
use super::message::{self, Points, Started, wire_value};
use super::{Plugin, Process};
use optbench_core::limits::RunLimits;
use optbench_core::rand::{Rng as _, RngCore as _};
use optbench_core::{Batch, Bounds, Optimizer, Result, Rng, Search};
use serde_json::{Value, json};
use std::collections::HashSet;
use std::sync::Arc;

/// An optimiser that runs in a plugin process, with resolved parameters.
#[derive(Debug)]
pub struct ExternalOptimizer {
    plugin: Arc<Plugin>,
    params: Value,
}

impl ExternalOptimizer {
    /// The optimiser `plugin` runs with `params` (resolved: its defaults, then the
    /// experiment's values).
    pub fn new(plugin: Arc<Plugin>, params: Value) -> Self {
        ExternalOptimizer { plugin, params }
    }
}

impl Optimizer for ExternalOptimizer {
    fn id(&self) -> &str {
        &self.plugin.id
    }

    /// # Panics
    /// When the plugin fails to start (the framework calls [`Optimizer::try_start`],
    /// which returns the failure instead).
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
        match self.try_start(bounds, rng, &RunLimits::unlimited()) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        }
    }

    /// Draws the run's plugin seed (`rng.next_u64()`), then `x0` (one uniform draw per
    /// coordinate, [`Bounds::from_unit`]), takes a process and sends `start`.
    fn try_start(&self, bounds: &Bounds, rng: &mut Rng, _: &RunLimits) -> Result<Box<dyn Search>> {
        let mut ctx = context::current();
        // The plugin's own run deadline, if it is sooner than the run's.
        if let Some(run) = self.plugin.deadlines.run {
            let own = std::time::Duration::try_from_secs_f64(run)
                .ok()
                .and_then(|d| std::time::Instant::now().checked_add(d));
            ctx.deadline = match (ctx.deadline, own) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            };
        }
        let seed: u64 = rng.next_u64();
        let x0: Vec<f64> = (0..bounds.dim())
            .map(|j| bounds.from_unit(j, rng.random()))
            .collect();
        let mut process = self.plugin.take(ctx.log.clone())?;
        let request = json!({
            "type": "start",
            "run": ctx.run,
            "dim": bounds.dim(),
            "lower": bounds.lower(),
            "upper": bounds.upper(),
            "x0": x0,
            "seed": seed,
            "seed32": message::seed32(seed),
            "budget": {"evaluations": ctx.evaluations, "iterations": ctx.iterations},
            "params": self.params,
        });
        let wait = self.plugin.wait(ctx.deadline);
        let reply = process.request("start", &request, "started", wait)?;
        let started: Started = message::read("start", reply).map_err(|f| process.fail(f))?;
        let record = json!({
            "identity": self.plugin.identity(),
            "config": started.config,
            "library_seed": started.library_seed,
        });
        Ok(Box::new(ExternalSearch {
            plugin: self.plugin.clone(),
            process: Some(process),
            bounds: bounds.clone(),
            ids: Vec::new(),
            told: 0,
            budget: ctx.evaluations,
            deadline: ctx.deadline,
            record: record.to_string(),
        }))
    }
}

/// One run of an external optimiser.
struct ExternalSearch {
    plugin: Arc<Plugin>,
    /// `None` once the process is gone (stopped, or killed after a fault).
    process: Option<Process>,
    bounds: Bounds,
    /// The ids of the last `points`, in order.
    ids: Vec<u64>,
    /// Evaluations told so far.
    told: u64,
    budget: Option<u64>,
    deadline: Option<std::time::Instant>,
    /// What the record keeps (identity, effective configuration, library seed), as JSON.
    record: String,
}

impl ExternalSearch {
    fn process(&mut self, phase: &str) -> std::result::Result<&mut Process, Failure> {
        self.process.as_mut().ok_or_else(|| {
            Fault::protocol(phase, "the plugin's process has already ended")
                .with_log(String::new(), None)
        })
    }

    /// Sends `request` and reads the `expect` reply; on any fault the process is gone.
    fn request(
        &mut self,
        phase: &str,
        request: &Value,
        expect: &str,
    ) -> std::result::Result<Value, Failure> {
        let wait = self.plugin.wait(self.deadline);
        let reply = self.process(phase)?.request(phase, request, expect, wait);
        if reply.is_err() {
            self.process = None;
        }
        reply
    }

    /// Fails the run with `fault`, killing the process.
    fn fail(&mut self, fault: Fault) -> Failure {
        match self.process.take() {
            Some(mut p) => p.fail(fault),
            None => fault.with_log(String::new(), None),
        }
    }

    /// Checks a generation against the problem: one id per point, ids unique, `dim`
    /// finite coordinates within the bounds.
    fn check(&self, points: &Points) -> std::result::Result<(), String> {
        if points.ids.len() != points.points.len() {
            return Err(format!(
                "{} ids for {} points",
                points.ids.len(),
                points.points.len()
            ));
        }
        let mut seen = HashSet::new();
        if let Some(id) = points.ids.iter().find(|id| !seen.insert(**id)) {
            return Err(format!("id {id} appears twice"));
        }
        let dim = self.bounds.dim();
        for (i, x) in points.points.iter().enumerate() {
            if x.len() != dim {
                return Err(format!(
                    "point {i} has {} coordinates, the problem has {dim}",
                    x.len()
                ));
            }
            if !self.bounds.contains(x) {
                return Err(format!("point {i} is outside the bounds: {x:?}"));
            }
        }
        Ok(())
    }
}

impl Search for ExternalSearch {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if let Err(e) = self.try_ask(rng, batch) {
            panic!("{e}");
        }
    }

    fn tell(&mut self, batch: &Batch, values: &[f64], rng: &mut Rng) {
        if let Err(e) = self.try_tell(batch, values, rng) {
            panic!("{e}");
        }
    }

    fn try_ask(&mut self, _: &mut Rng, batch: &mut Batch) -> Result<()> {
        let remaining = self.budget.map(|b| b.saturating_sub(self.told));
        let request = json!({"type": "ask", "remaining": remaining});
        let reply = self.request("ask", &request, "points")?;
        let points: Points = match message::read("ask", reply) {
            Ok(p) => p,
            Err(f) => return Err(self.fail(f).into()),
        };
        if let Err(m) = self.check(&points) {
            return Err(self.fail(Fault::protocol("ask", m)).into());
        }
        for x in &points.points {
            batch.push(x);
        }
        self.ids = points.ids;
        Ok(())
    }

    fn try_tell(&mut self, _: &Batch, values: &[f64], _: &mut Rng) -> Result<()> {
        let values: Vec<Value> = values.iter().map(|v| wire_value(*v)).collect();
        self.told += values.len() as u64;
        let request = json!({"type": "tell", "ids": self.ids, "values": values});
        self.request("tell", &request, "ok")?;
        Ok(())
    }

    fn finish(&mut self, reason: &str) -> Result<()> {
        self.request(
            "stop",
            &json!({"type": "stop", "reason": reason}),
            "stopped",
        )?;
        if let Some(p) = self.process.take() {
            self.plugin.finish(p)?;
        }
        Ok(())
    }

    fn effective_configuration(&self) -> Option<String> {
        Some(self.record.clone())
    }
}

impl Drop for ExternalSearch {
    /// A run that ended without [`Search::finish`] (a fault, a deadline of the runner's,
    /// a panic elsewhere) is `cancelled`: its process is killed, never reused.
    fn drop(&mut self) {
        if let Some(mut p) = self.process.take() {
            p.kill();
        }
    }
}
