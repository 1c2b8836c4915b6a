//! An external optimiser: [`Optimizer`] and [`Search`] over the protocol.

use super::fault::{Failure, Fault};
use super::message::{self, Points, Started, wire_value};
use super::{Plugin, Process};
use optbench_core::limits::RunLimits;
use optbench_core::rand::{Rng as _, RngCore as _};
use optbench_core::run::{Deadline, RunReport, RunStart};
use optbench_core::{Batch, Bounds, Capabilities, Evaluations, Optimizer, Result, Rng, Search};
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

    /// What the plugin's `hello` says it serves (`capabilities.integer`, `categorical`,
    /// `constraints`, `objectives`, `noise`); nothing beyond one continuous objective
    /// when it says nothing.
    fn capabilities(&self) -> Capabilities {
        self.plugin.hello.capabilities.serves()
    }

    /// # Panics
    /// When the plugin fails to start (the framework calls [`Optimizer::start_run`],
    /// which returns the failure instead).
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
        match self.try_start(bounds, rng, &RunLimits::unlimited()) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        }
    }

    /// [`start_run`](Optimizer::start_run) of a run the framework knows nothing of
    /// ([`RunStart::default`]: no name, budget, deadline or log file).
    fn try_start(
        &self,
        bounds: &Bounds,
        rng: &mut Rng,
        limits: &RunLimits,
    ) -> Result<Box<dyn Search>> {
        self.start_run(bounds, rng, limits, &RunStart::default())
    }

    /// Draws the run's plugin seed (`rng.next_u64()`), then `x0` (one uniform draw per
    /// coordinate, [`Bounds::from_unit`]), takes a process (its log the run's) and sends
    /// `start` with the run's name and budget; `start` carries the variables' `domains`
    /// when one is not continuous and the problem's `form` when it is not one noise-free
    /// objective, so a plugin on a continuous single-objective problem sees what it
    /// always saw. The run's report holds the plugin's identity before the process is
    /// taken (a run that fails to start keeps it), then its effective configuration and
    /// library seed.
    fn start_run(
        &self,
        bounds: &Bounds,
        rng: &mut Rng,
        _: &RunLimits,
        run: &RunStart,
    ) -> Result<Box<dyn Search>> {
        // The plugin's own run deadline, if it is sooner than the run's.
        let own = self
            .plugin
            .deadlines
            .run
            .and_then(|s| Deadline::after(std::time::Instant::now(), s));
        let deadline = Deadline::sooner(run.deadline, own);
        let seed: u64 = rng.next_u64();
        let x0: Vec<f64> = (0..bounds.dim())
            .map(|j| bounds.from_unit(j, rng.random()))
            .collect();
        // The record keeps who ran, even if the start fails.
        let identity = self.plugin.identity();
        run.report.set(json!({"identity": identity}).to_string());
        let mut process = self.plugin.take(run.log.clone())?;
        let mut request = json!({
            "type": "start",
            "run": run.name,
            "dim": bounds.dim(),
            "lower": bounds.lower(),
            "upper": bounds.upper(),
            "x0": x0,
            "seed": seed,
            "seed32": message::seed32(seed),
            "budget": {"evaluations": run.evaluations, "iterations": run.iterations},
            "params": self.params,
        });
        if !bounds.is_continuous() {
            request["domains"] = json!(bounds.domains());
        }
        if !run.form.is_single() {
            request["form"] = message::form(&run.form);
        }
        let wait = self.plugin.wait(deadline);
        let reply = process.request("start", &request, "started", wait)?;
        let started: Started = message::read("start", reply).map_err(|f| process.fail(f))?;
        let mut record = json!({
            "identity": identity,
            "config": started.config,
            "library_seed": started.library_seed,
        });
        if let Some(at) = started.library_seed_at {
            record["library_seed_at"] = json!(at);
        }
        let record = record.to_string();
        run.report.set(record.clone());
        Ok(Box::new(ExternalSearch {
            plugin: self.plugin.clone(),
            process: Some(process),
            bounds: bounds.clone(),
            ids: Vec::new(),
            next: None,
            told: 0,
            budget: run.evaluations,
            deadline,
            report: run.report.clone(),
            record,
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
    /// The next generation, when the last `tell` asked for it (`tell_ask`).
    next: Option<Points>,
    /// Evaluations told so far.
    told: u64,
    budget: Option<u64>,
    deadline: Option<Deadline>,
    /// The run's report, for notes.
    report: RunReport,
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
        let process = self.process(phase)?;
        let reply = process.request(phase, request, expect, wait);
        if reply.is_err()
            && let Some(p) = self.process.take()
        {
            note_log(&p, &self.report);
        }
        reply
    }

    /// Fails the run with `fault`, killing the process.
    fn fail(&mut self, fault: Fault) -> Failure {
        match self.process.take() {
            Some(mut p) => {
                note_log(&p, &self.report);
                p.fail(fault)
            }
            None => fault.with_log(String::new(), None),
        }
    }

    /// Reads a `points` reply of `phase` and checks it against the problem: ids
    /// unique, one point of `dim` finite coordinates within the bounds per id.
    fn points(&mut self, phase: &str, reply: Value) -> std::result::Result<Points, Failure> {
        let dim = self.bounds.dim();
        let checked = message::points(phase, reply, dim).and_then(|points| {
            let mut seen = HashSet::new();
            if let Some(id) = points.ids.iter().find(|id| !seen.insert(**id)) {
                return Err(Fault::protocol(phase, format!("id {id} appears twice")));
            }
            let outside = points
                .coords
                .chunks_exact(dim)
                .enumerate()
                .find(|(_, x)| !self.bounds.contains(x));
            if let Some((i, x)) = outside {
                let m = format!("point {i} is outside the bounds: {x:?}");
                return Err(Fault::protocol(phase, m));
            }
            Ok(points)
        });
        checked.map_err(|f| self.fail(f))
    }

    /// Evaluations left in the budget.
    fn remaining(&self) -> Option<u64> {
        self.budget.map(|b| b.saturating_sub(self.told))
    }

    /// Sends `request` (a `tell` with its ids) with `values`; with `tell_ask`, the tell
    /// also asks for the next generation (unless the budget is spent), which the next
    /// [`Search::try_ask`] takes; a generation the run never asks for is dropped unseen,
    /// as the points of a budget cut are.
    fn send_tell(&mut self, mut request: Value, values: &[f64]) -> Result<()> {
        self.told += values.len() as u64;
        if self.plugin.packed() {
            request["packed_values"] = json!(message::pack(values.iter().copied()));
        } else {
            request["values"] = values.iter().map(|v| wire_value(*v)).collect();
        }
        let remaining = self.remaining();
        if self.plugin.tell_ask() && remaining != Some(0) {
            request["ask"] = json!({"remaining": remaining});
            let reply = self.request("tell", &request, "points")?;
            self.next = Some(self.points("tell", reply)?);
        } else {
            self.request("tell", &request, "ok")?;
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
        let points = match self.next.take() {
            Some(p) => p,
            None => {
                let request = json!({"type": "ask", "remaining": self.remaining()});
                let reply = self.request("ask", &request, "points")?;
                self.points("ask", reply)?
            }
        };
        for x in points.coords.chunks_exact(self.bounds.dim()) {
            batch.push(x);
        }
        self.ids = points.ids;
        Ok(())
    }

    /// `tell` with the values (see `send_tell` for `tell_ask`).
    fn try_tell(&mut self, _: &Batch, values: &[f64], _: &mut Rng) -> Result<()> {
        let request = json!({"type": "tell", "ids": self.ids});
        self.send_tell(request, values)
    }

    /// `tell` with every value: `values` (the first objectives, as a plugin of one
    /// objective reads them) and the rows of `objectives` (two or more) and
    /// `constraints`, packed when `packed` is taken.
    fn tell_evaluations(
        &mut self,
        _: &Batch,
        evaluations: &Evaluations,
        _: &mut Rng,
    ) -> Result<()> {
        let n = evaluations.len();
        let form = *evaluations.form();
        let mut request = json!({"type": "tell", "ids": self.ids});
        let packed = self.plugin.packed();
        if form.objectives > 1 {
            let flat: Vec<f64> = (0..n)
                .flat_map(|i| evaluations.objectives(i).to_vec())
                .collect();
            message::put_rows(&mut request, "objectives", &flat, form.objectives, packed);
        }
        if form.constraints > 0 {
            let flat: Vec<f64> = (0..n)
                .flat_map(|i| evaluations.constraints(i).to_vec())
                .collect();
            message::put_rows(&mut request, "constraints", &flat, form.constraints, packed);
        }
        let first: Vec<f64> = (0..n).map(|i| evaluations.objectives(i)[0]).collect();
        self.send_tell(request, &first)
    }

    /// Sends `stop`. A run that got here (its budget spent, its iteration limit reached
    /// or the optimiser done) has all it needs: whatever the plugin does after `stop` (no
    /// reply, a crash, a slow or unclean exit) is noted in the record (`plugin.notes`)
    /// and the run stays ok.
    fn finish(&mut self, reason: &str) -> Result<()> {
        let stopped = self.request(
            "stop",
            &json!({"type": "stop", "reason": reason}),
            "stopped",
        );
        let ended = stopped.and_then(|_| match self.process.take() {
            Some(p) => {
                note_log(&p, &self.report);
                self.plugin.finish(p)
            }
            None => Ok(()),
        });
        if let Err(e) = ended {
            self.report.note(format!("after stop: {}", e.fault));
        }
        Ok(())
    }

    fn effective_configuration(&self) -> Option<String> {
        Some(self.record.clone())
    }
}

/// Notes in the run's `report` that `process`'s log was cut at its cap, if it was.
fn note_log(process: &Process, report: &RunReport) {
    if let Some(note) = process.log_note() {
        report.note(note);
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
