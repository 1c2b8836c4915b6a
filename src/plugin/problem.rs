//! An external problem: [`Problem`] over the protocol, one process per concurrent run.

use super::fault::{Failure, Fault};
use super::message::{self, Defined, Rows, Values};
use super::{Plugin, Process, SetupError};
use optbench_core::run::{Deadline, RunStart};
use optbench_core::{Batch, Bounds, Evaluation, Form, Measure, Noise, Problem};
use serde_json::{Value, json};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// A problem evaluated by a plugin process. Processes hold no per-run state: each batch
/// is evaluated by an idle process (a new one when all are busy, checked to define the
/// same problem), which is then idle again. A run evaluates through its own view of the
/// problem ([`Problem::for_run`]), which sends the processes' output to the run's log
/// and bounds their replies by the run's deadline.
#[derive(Debug)]
pub struct ExternalProblem {
    shared: Arc<Shared>,
    /// The log and deadline of the run this view serves (none outside a run).
    run: RunIo,
}

/// What every run's view of an [`ExternalProblem`] shares.
#[derive(Debug)]
struct Shared {
    plugin: Arc<Plugin>,
    params: Value,
    defined: Defined,
    bounds: Bounds,
    form: Form,
    idle: Mutex<Vec<Process>>,
}

/// Where a run's evaluations write their processes' output, and when they must be done.
#[derive(Debug, Clone, Default)]
struct RunIo {
    log: Option<PathBuf>,
    deadline: Option<Deadline>,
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
        let mut bounds = Bounds::new(defined.lower.clone(), defined.upper.clone())
            .map_err(|e| SetupError::Bounds(e.to_string()))?;
        if let Some(domains) = &defined.domains {
            bounds = bounds
                .with_domains(domains.clone())
                .map_err(|e| SetupError::Bounds(format!("the plugin's domains: {e}")))?;
        }
        let form: Form = defined.form.map(Form::from).unwrap_or_default();
        if form.objectives == 0 {
            return Err(SetupError::Bounds(
                "the plugin's form: objectives = 0; a problem has at least 1".into(),
            ));
        }
        let shared = Shared {
            plugin,
            params,
            defined,
            bounds,
            form,
            idle: Mutex::new(vec![process]),
        };
        Ok(ExternalProblem {
            shared: Arc::new(shared),
            run: RunIo::default(),
        })
    }

    /// Closes the problem's processes, each of which must exit with status 0.
    ///
    /// # Errors
    /// The first that does not.
    pub fn close(self) -> Result<(), Failure> {
        let idle = std::mem::take(&mut *self.shared.idle());
        let stop = self.shared.plugin.deadlines.stop;
        idle.into_iter().try_for_each(|p| p.close(stop))
    }

    /// An idle process, or a new one that defines the same problem; its output goes to
    /// the run's log.
    fn take(&self) -> Result<Process, Failure> {
        let log = self.run.log.clone();
        let shared = &*self.shared;
        let idle = shared.idle().pop();
        if let Some(p) = idle {
            p.set_log(log);
            return Ok(p);
        }
        let mut p = shared.plugin.take(log)?;
        let d = define(&shared.plugin, &mut p, &shared.params)?;
        let first = &shared.defined;
        if (d.dim, &d.lower, &d.upper, &d.domains, d.form)
            != (
                first.dim,
                &first.lower,
                &first.upper,
                &first.domains,
                first.form,
            )
        {
            return Err(p.fail(Fault::protocol(
                "define",
                "a second process defined other bounds, domains or form than the first",
            )));
        }
        Ok(p)
    }

    /// Evaluates `points` (quality measures too when `quality`), checking the reply's
    /// shape: its values and, for a problem of another form, its rows ([`Rows`]). A
    /// noisy problem's request carries `noise_seed`, from which the plugin draws the
    /// batch's noise.
    fn evaluate_points(
        &self,
        points: &[&[f64]],
        quality: bool,
        noise_seed: u64,
    ) -> Result<(Values, Rows), Failure> {
        let mut p = self.take()?;
        let shared = &*self.shared;
        let mut request = json!({"type": "evaluate", "quality": quality});
        if shared.form.noisy {
            request["noise_seed"] = json!(noise_seed);
        }
        if shared.plugin.packed() {
            let flat = points.iter().flat_map(|x| x.iter().copied());
            request["packed_points"] = json!(message::pack(flat));
        } else {
            request["points"] = json!(points);
        }
        let wait = shared.plugin.wait(self.run.deadline);
        let reply = p.request("evaluate", &request, "values", wait)?;
        let rows = if shared.form.is_single() {
            (None, None, None)
        } else {
            message::rows("evaluate", &reply, points.len(), &shared.form).map_err(|f| p.fail(f))?
        };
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
        if let Some(objectives) = &rows.0 {
            let m = shared.form.objectives;
            let differs = values.values.iter().enumerate().find(|(i, v)| {
                let first = objectives[i * m];
                v.map_or(first.is_finite(), |v| v.to_bits() != first.to_bits())
            });
            if let Some((i, _)) = differs {
                let m = format!("point {i}: `values` is not the first of its `objectives`");
                return Err(p.fail(Fault::protocol("evaluate", m)));
            }
        }
        shared.idle().push(p);
        Ok((values, rows))
    }
}

impl ExternalProblem {
    /// The scalar values of `points` into `out` (noise-free ones for a noisy problem,
    /// with the noise of seed 0); how many failed.
    fn scalar(&self, points: &[&[f64]], out: &mut [f64]) -> Result<u64, Failure> {
        let (values, (_, _, noise_free)) = self.evaluate_points(points, false, 0)?;
        match noise_free {
            Some(n) => {
                let m = self.shared.form.objectives;
                for (i, o) in out.iter_mut().enumerate() {
                    *o = n[i * m];
                }
            }
            None => {
                for (o, v) in out.iter_mut().zip(&values.values) {
                    *o = v.unwrap_or(f64::NAN);
                }
            }
        }
        let mut failed = values.failed.clone();
        failed.sort_unstable();
        failed.dedup();
        for &i in &failed {
            out[i] = f64::NAN;
        }
        Ok(failed.len() as u64)
    }
}

/// A noisy external problem's noise state for one run: the seeds of its evaluations'
/// noise, a SplitMix64 stream from the run's noise seed, so a run's noise is its own in
/// whichever process evaluates it.
struct NoiseSeeds(u64);

impl NoiseSeeds {
    /// The next seed.
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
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
        &self.shared.plugin.id
    }

    fn bounds(&self) -> &Bounds {
        &self.shared.bounds
    }

    /// The value at `x` (for a noisy problem its noise-free value, as
    /// [`Problem::evaluate_full`] documents).
    ///
    /// # Panics
    /// When the plugin fails (the framework calls [`Problem::try_evaluate_batch`]).
    fn evaluate(&self, x: &[f64]) -> f64 {
        let mut out = [f64::NAN];
        match self.scalar(&[x], &mut out) {
            Ok(_) => out[0],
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
        Ok(self.scalar(&points, out)?)
    }

    fn form(&self) -> Form {
        self.shared.form
    }

    /// # Panics
    /// As [`ExternalProblem::evaluate`].
    fn evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) {
        if let Err(e) = self.try_evaluate_full(x, noise, out) {
            panic!("{e}");
        }
    }

    /// One `evaluate` of `x` with every value; a noisy problem's request carries the
    /// next `noise_seed` of the run's noise state ([`Problem::noise`]).
    fn try_evaluate_full(
        &self,
        x: &[f64],
        noise: &mut Noise,
        out: &mut Evaluation,
    ) -> optbench_core::Result<bool> {
        let noise_seed = noise.get_mut::<NoiseSeeds>().map_or(0, NoiseSeeds::next);
        let (values, (objectives, constraints, noise_free)) =
            self.evaluate_points(&[x], false, noise_seed)?;
        let failed = !values.failed.is_empty();
        match objectives {
            Some(o) => out.objectives.copy_from_slice(&o),
            None => out.objectives[0] = values.values[0].unwrap_or(f64::NAN),
        }
        if let Some(c) = constraints {
            out.constraints.copy_from_slice(&c);
        }
        if let Some(n) = noise_free {
            out.noise_free.copy_from_slice(&n);
        }
        if failed {
            out.objectives.fill(f64::NAN);
            out.constraints.fill(f64::NAN);
            out.noise_free.fill(f64::NAN);
        }
        Ok(failed)
    }

    /// For a noisy problem, the seeds of each evaluation's noise, drawn from `seed`.
    fn noise(&self, seed: u64) -> Noise {
        if self.shared.form.noisy {
            Noise::new(NoiseSeeds(seed))
        } else {
            Noise::none()
        }
    }

    /// The view of `run`: its processes' output goes to the run's log, their replies
    /// are awaited until the run's deadline.
    fn for_run(&self, run: &RunStart) -> Option<Box<dyn Problem + '_>> {
        Some(Box::new(ExternalProblem {
            shared: Arc::clone(&self.shared),
            run: RunIo {
                log: run.log.clone(),
                deadline: run.deadline,
            },
        }))
    }

    fn optimum(&self) -> Option<f64> {
        self.shared.defined.optimum
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        self.shared.defined.optimum_location.clone()
    }

    /// # Panics
    /// As [`ExternalProblem::evaluate`] (the run is recorded as failed).
    fn quality(&self, x: &[f64]) -> Vec<Measure> {
        if self.shared.defined.quality.is_empty() {
            return Vec::new();
        }
        let values = match self.evaluate_points(&[x], true, 0) {
            Ok(v) => v.0,
            Err(e) => panic!("{e}"),
        };
        let measures = values.quality.unwrap_or_default().swap_remove(0);
        self.shared
            .defined
            .quality
            .iter()
            .map(|name| {
                let v = measures.get(name).copied().flatten().unwrap_or(f64::NAN);
                Measure::new(name.clone(), v)
            })
            .collect()
    }
}

impl Shared {
    /// The idle processes.
    fn idle(&self) -> std::sync::MutexGuard<'_, Vec<Process>> {
        self.idle.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Drop for Shared {
    /// Closes the idle processes when the problem and every run's view of it are gone.
    fn drop(&mut self) {
        let idle = std::mem::take(self.idle.get_mut().unwrap_or_else(|e| e.into_inner()));
        for p in idle {
            let _ = p.close(self.plugin.deadlines.stop);
        }
    }
}
