//! `optbench plugin check CMD...`: a conformance probe of an external plugin
//! ([`crate::plugin`]).
//!
//! For an optimiser, on the sphere in `[-5, 5]^dim` (5-D unless asked) with the given
//! budget: the same seed gives the same trace (every point and value, bit for bit) in a
//! reused process and in a fresh one, another seed another trace, every point within the
//! bounds (a point outside fails the run), and the process exits cleanly when its channel
//! is closed. Each of the two seeds runs in a fresh process as well as in a reused one,
//! and a reusable plugin runs them in both orders (a then b, b then a), so state kept
//! from an earlier run shows as a trace that depends on what ran before. For a
//! problem: the same points give the same values in a fresh and a reused process, every
//! value is finite or `null`, a clean exit. A plugin that takes an optional protocol
//! feature (packed vectors, `tell_ask`) must give the same results in plain JSON. It also
//! states the time per message.

mod typed;

use crate::observe::{Generation, Observer, RunInfo};
use crate::plugin::optimizer::ExternalOptimizer;
use crate::plugin::problem::ExternalProblem;
use crate::plugin::{Failure, Kind, Plugin, PluginFile, SetupError};
use crate::runner::drive_keeping;
use optbench_core::run::RunStart;
use optbench_core::testing::Sphere;
use optbench_core::{Batch, Problem};
use optbench_store::record::Budget;
use rand::{Rng as _, SeedableRng};
use serde_json::Value;
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// What to probe with.
#[derive(Debug, Clone)]
pub struct CheckOptions {
    /// Optimiser or problem.
    pub kind: Kind,
    /// The command.
    pub command: Vec<String>,
    /// Evaluations per optimiser run (default 200).
    pub evaluations: u64,
    /// The optimiser's problem dimension (default 5).
    pub dim: usize,
    /// The first seed (the other is `seed + 1`).
    pub seed: u64,
    /// Parameters for the plugin (its defaults where absent).
    pub params: serde_json::Map<String, Value>,
}

/// One finding.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// Whether it passed.
    pub passed: bool,
    /// What was checked and what was seen.
    pub text: String,
}

/// The probe's findings.
#[derive(Debug, Clone, Default)]
pub struct Verdict {
    /// In order.
    pub findings: Vec<Finding>,
}

impl Verdict {
    fn add(&mut self, passed: bool, text: impl Into<String>) {
        self.findings.push(Finding {
            passed,
            text: text.into(),
        });
    }

    /// Whether every finding passed.
    pub fn passed(&self) -> bool {
        !self.findings.is_empty() && self.findings.iter().all(|f| f.passed)
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for x in &self.findings {
            let mark = if x.passed { "pass" } else { "FAIL" };
            writeln!(f, "{mark}  {}", x.text)?;
        }
        let verdict = if self.passed() {
            "the plugin conforms"
        } else {
            "the plugin does not conform"
        };
        write!(f, "verdict: {verdict}")
    }
}

/// Every point and value of a run, as bits.
#[derive(Default)]
struct Trace(Mutex<Vec<u64>>);

impl Observer for Trace {
    fn on_generation(&self, _: &RunInfo<'_>, g: &Generation<'_>) {
        let mut t = self.0.lock().unwrap_or_else(|e| e.into_inner());
        for (i, v) in g.values.iter().enumerate() {
            t.extend(g.point(i).iter().map(|x| x.to_bits()));
            t.push(v.to_bits());
        }
    }
}

/// Probes the plugin `options` describe (started in `cwd`).
pub fn check(options: &CheckOptions, cwd: &Path) -> Verdict {
    let mut verdict = Verdict::default();
    // `plain`: offer no optional feature (plain JSON, one exchange per message).
    let file = |reuse, plain: bool| PluginFile {
        reuse,
        features: plain.then(Vec::new),
        ..PluginFile::command(options.kind, options.command.clone())
    };
    let started = Instant::now();
    let plugin = match Plugin::connect("checked", &file(true, false), cwd) {
        Ok(p) => p,
        Err(e) => {
            verdict.add(false, format!("hello: {e}"));
            return verdict;
        }
    };
    let h = &plugin.hello;
    verdict.add(
        true,
        format!(
            "hello in {:.3} s: {} {} (protocol {}, features {:?}), libraries {:?}, parameters {}",
            started.elapsed().as_secs_f64(),
            h.name,
            h.version,
            h.protocol,
            features(&plugin),
            h.libraries,
            Value::Object(h.params.clone())
        ),
    );
    let mut params = h.params.clone();
    for (k, v) in &options.params {
        if !params.contains_key(k) {
            let allowed: Vec<&String> = h.params.keys().collect();
            verdict.add(
                false,
                format!("parameter `{k}` is not in hello's {allowed:?}"),
            );
            return verdict;
        }
        params.insert(k.clone(), v.clone());
    }
    let params = Value::Object(params);
    if let Err(e) = plugin.check_params(&params) {
        verdict.add(false, format!("the parameters {params}: {e}"));
        return verdict;
    }
    let reusable = h.capabilities.reusable;
    let plugin = Arc::new(plugin);
    match options.kind {
        Kind::Optimizer => check_optimizer(
            options,
            cwd,
            &plugin,
            &params,
            reusable,
            &mut verdict,
            &file,
        ),
        Kind::Problem => check_problem(cwd, &plugin, &params, reusable, &mut verdict, &file),
    }
    clean_exit(plugin, "the plugin", &mut verdict);
    verdict
}

/// One optimiser run: its trace (bits), evaluations, iterations, seconds, and whether the
/// optimiser ended it (`points: []`) before the budget.
type Run = (Vec<u64>, u64, u64, f64, bool);

/// Why one run or batch of the check failed: a line of its verdict.
#[derive(Debug, thiserror::Error)]
enum CheckError {
    /// The run or the evaluation panicked (the panic's message).
    #[error("panicked: {0}")]
    Panicked(#[from] crate::runner::Panicked),
    /// The plugin could not be set up or define its problem.
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// The run failed.
    #[error(transparent)]
    Run(#[from] crate::runner::RunError),
    /// The evaluation failed.
    #[error(transparent)]
    Evaluate(#[from] optbench_core::Error),
    /// The plugin's process did not close cleanly.
    #[error(transparent)]
    Close(#[from] Failure),
}

/// One optimiser run on the sphere of `dim` (see [`Run`]).
fn run(
    plugin: &Arc<Plugin>,
    params: &Value,
    seed: u64,
    evaluations: u64,
    dim: usize,
) -> Result<Run, CheckError> {
    run_on(&Sphere::new(dim), plugin, params, seed, evaluations)
}

/// One optimiser run on `problem` (see [`Run`]).
fn run_on(
    problem: &dyn Problem,
    plugin: &Arc<Plugin>,
    params: &Value,
    seed: u64,
    evaluations: u64,
) -> Result<Run, CheckError> {
    let optimizer = ExternalOptimizer::new(plugin.clone(), params.clone());
    let trace = Trace::default();
    let info = RunInfo {
        view: "",
        problem: "sphere",
        optimizer: "checked",
        rep: 0,
        seed,
    };
    let started = Instant::now();
    let run = RunStart {
        name: "sphere/checked/0".into(),
        evaluations: Some(evaluations),
        form: problem.form(),
        ..RunStart::default()
    };
    let budget = Budget {
        evaluations,
        iterations: None,
    };
    let observer = Some((&trace as &dyn Observer, &info));
    let tally = crate::runner::catch(|| {
        let (tally, outcome) =
            drive_keeping(problem, &optimizer, budget, seed, observer, None, &run);
        outcome.map(|()| tally)
    })
    .map_err(CheckError::Panicked)??;
    let seconds = started.elapsed().as_secs_f64();
    let trace = trace.0.into_inner().unwrap_or_else(|e| e.into_inner());
    let finished = tally.stop == optbench_store::record::Stop::Optimizer;
    Ok((
        trace,
        tally.evaluations,
        tally.iterations,
        seconds,
        finished,
    ))
}

#[allow(clippy::too_many_arguments)]
fn check_optimizer(
    options: &CheckOptions,
    cwd: &Path,
    plugin: &Arc<Plugin>,
    params: &Value,
    reusable: bool,
    verdict: &mut Verdict,
    file: &dyn Fn(bool, bool) -> PluginFile,
) {
    let (n, d) = (options.evaluations, options.dim.max(1));
    let (a, b) = (options.seed, options.seed.wrapping_add(1));
    let first = match run(plugin, params, a, n, d) {
        Ok(r) => r,
        Err(e) => {
            verdict.add(false, format!("run with seed {a}: {e}"));
            return;
        }
    };
    verdict.add(
        first.1 == n || first.4,
        format!(
            "run with seed {a}: {} evaluations in {} asks, every point within the bounds; \
             {:.1} us per ask/tell round trip",
            first.1,
            first.2,
            first.3 * 1e6 / (first.2.max(1) as f64)
        ),
    );
    // `other` against `reference` (a trace that must be equal when `same`, else differ).
    let compare = |label: &str,
                   other: &Result<Run, CheckError>,
                   reference: &[u64],
                   verdict: &mut Verdict,
                   same: bool| match other {
        Ok(o) => {
            let equal = o.0 == reference;
            let text = match (same, equal) {
                (true, true) => format!("{label}: the same trace, bit for bit"),
                (true, false) if label.contains(" after ") => {
                    format!("{label}: another trace (the plugin keeps state from an earlier run)")
                }
                (true, false) => {
                    format!("{label}: another trace (the plugin is not deterministic)")
                }
                (false, false) => format!("{label}: another trace"),
                (false, true) => {
                    format!("{label}: the same trace (the plugin ignores its seed)")
                }
            };
            verdict.add(equal == same, text);
        }
        Err(e) => verdict.add(false, format!("{label}: {e}")),
    };
    if reusable {
        let again = run(plugin, params, a, n, d);
        compare(
            &format!("seed {a} again, reused process"),
            &again,
            &first.0,
            verdict,
            true,
        );
    } else {
        verdict.add(true, "the plugin is not reusable: no reused-process check");
    }
    // Seed b in the process that ran seed a: it must differ from a, and (below) equal b
    // in a fresh process and b run first in another reused one.
    let second = run(plugin, params, b, n, d);
    compare(&format!("seed {b}"), &second, &first.0, verdict, false);
    // Every seed in a fresh process.
    match Plugin::connect("checked", &file(false, false), cwd) {
        Ok(fresh) => {
            let fresh = Arc::new(fresh);
            // Without reuse, the run's own process is closed at its end and must exit
            // cleanly, or the run fails.
            compare(
                &format!("seed {a}, fresh process"),
                &run(&fresh, params, a, n, d),
                &first.0,
                verdict,
                true,
            );
            let fresh_b = run(&fresh, params, b, n, d);
            if let Ok(reused) = &second {
                compare(
                    &format!("seed {b}, fresh process, against seed {b} after seed {a}"),
                    &fresh_b,
                    &reused.0,
                    verdict,
                    true,
                );
            }
            // The other order in another reused process: b first, then a.
            if reusable && let Ok(fresh_b) = &fresh_b {
                match Plugin::connect("checked", &file(true, false), cwd) {
                    Ok(other) => {
                        let other = Arc::new(other);
                        compare(
                            &format!("seed {b} first in another reused process"),
                            &run(&other, params, b, n, d),
                            &fresh_b.0,
                            verdict,
                            true,
                        );
                        compare(
                            &format!("seed {a} after seed {b}, reused process"),
                            &run(&other, params, a, n, d),
                            &first.0,
                            verdict,
                            true,
                        );
                        clean_exit(other, "another reused process", verdict);
                    }
                    Err(e) => verdict.add(false, format!("another reused process: {e}")),
                }
            }
        }
        Err(e) => verdict.add(false, format!("a fresh process: {e}")),
    }
    let serves = plugin.hello.capabilities.serves();
    if serves != optbench_core::Capabilities::default() {
        let problem = match typed::Mixed::new(&serves) {
            Ok(p) => p,
            Err(e) => return verdict.add(false, format!("internal: the typed problem: {e}")),
        };
        let label = format!("typed problem ({})", problem.what());
        match run_on(&problem, plugin, params, a, n) {
            Ok(r) => {
                verdict.add(
                    r.1 == n || r.4,
                    format!(
                        "{label}, seed {a}: {} evaluations, every point within the bounds and \
                         integral where the plugin serves integer or categorical variables",
                        r.1
                    ),
                );
                compare(
                    &format!("{label}, seed {a} again"),
                    &run_on(&problem, plugin, params, a, n),
                    &r.0,
                    verdict,
                    true,
                );
            }
            Err(e) => verdict.add(false, format!("{label}, seed {a}: {e}")),
        }
    }
    if !features(plugin).is_empty() {
        match Plugin::connect("checked", &file(false, true), cwd) {
            Ok(plain) => compare(
                &format!("seed {a}, plain JSON (no optional feature)"),
                &run(&Arc::new(plain), params, a, n, d),
                &first.0,
                verdict,
                true,
            ),
            Err(e) => verdict.add(false, format!("plain JSON: {e}")),
        }
    }
}

/// The optional protocol features the plugin took.
fn features(plugin: &Plugin) -> Vec<&'static str> {
    let taken = [("packed", plugin.packed()), ("tell_ask", plugin.tell_ask())];
    taken.iter().filter(|f| f.1).map(|f| f.0).collect()
}

fn check_problem(
    cwd: &Path,
    plugin: &Arc<Plugin>,
    params: &Value,
    reusable: bool,
    verdict: &mut Verdict,
    file: &dyn Fn(bool, bool) -> PluginFile,
) {
    let evaluate = |plugin: &Arc<Plugin>| -> Result<(Vec<u64>, usize, f64), CheckError> {
        let problem = ExternalProblem::new(plugin.clone(), params.clone())?;
        let bounds = problem.bounds().clone();
        let mut rng = optbench_core::Rng::seed_from_u64(1);
        let mut batch = Batch::new(bounds.dim());
        for _ in 0..20 {
            batch.push_with(|j| bounds.from_unit(j, rng.random()));
        }
        let mut out = vec![0.0; batch.len()];
        let started = Instant::now();
        crate::runner::catch(|| problem.try_evaluate_batch(&batch, &mut out))
            .map_err(CheckError::Panicked)??;
        let seconds = started.elapsed().as_secs_f64();
        problem.close()?;
        let finite = out.iter().filter(|v| v.is_finite()).count();
        Ok((out.iter().map(|v| v.to_bits()).collect(), finite, seconds))
    };
    let first = match evaluate(plugin) {
        Ok(r) => r,
        Err(e) => {
            verdict.add(false, format!("define and evaluate 20 points: {e}"));
            return;
        }
    };
    verdict.add(
        true,
        format!(
            "20 points evaluated in one batch in {:.1} ms, {} finite values",
            first.2 * 1e3,
            first.1
        ),
    );
    // The same 20 points again, in the reused process and in a fresh one.
    let again =
        |label: &str, other: Result<(Vec<u64>, usize, f64), CheckError>, verdict: &mut Verdict| {
            match other {
                Ok(o) if o.0 == first.0 => verdict.add(true, format!("{label}: the same values")),
                Ok(_) => verdict.add(false, format!("{label}: other values (not deterministic)")),
                Err(e) => verdict.add(false, format!("{label}: {e}")),
            }
        };
    if reusable {
        again("the same points again", evaluate(plugin), verdict);
    }
    match Plugin::connect("checked", &file(false, false), cwd) {
        Ok(fresh) => again("a fresh process", evaluate(&Arc::new(fresh)), verdict),
        Err(e) => verdict.add(false, format!("a fresh process: {e}")),
    }
    if !features(plugin).is_empty() {
        match Plugin::connect("checked", &file(false, true), cwd) {
            Ok(plain) => again("plain JSON", evaluate(&Arc::new(plain)), verdict),
            Err(e) => verdict.add(false, format!("plain JSON: {e}")),
        }
    }
}

/// Closes a plugin's idle processes and checks that they exit with status 0 (`who`
/// names them).
fn clean_exit(plugin: Arc<Plugin>, who: &str, verdict: &mut Verdict) {
    match Arc::try_unwrap(plugin) {
        Ok(p) => match p.close_idle() {
            Ok(()) => verdict.add(
                true,
                format!("{who} exits with status 0 when its channel is closed"),
            ),
            Err(e) => verdict.add(false, format!("{who}: exit: {e}")),
        },
        Err(_) => verdict.add(false, "internal: the plugin is still in use"),
    }
}
