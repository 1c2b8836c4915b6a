//! The optimiser traits: a factory ([`Optimizer`]) and the state of one run ([`Search`]).

use crate::limits::{RunLimits, StateSize};
use crate::run::RunStart;
use crate::{Batch, Bounds, Capabilities, Evaluations, Result, Rng};

/// A configured optimiser: a factory of [`Search`]es, one per run.
///
/// Built by the framework's registry from validated parameters; `start` must not fail
/// (validate parameters when the optimiser is built, not here). What depends on the
/// problem's dimension, and so can only be known at the start of a run, is the size of
/// the run's state: the framework starts runs with [`Optimizer::start_run`], which
/// defaults to [`Optimizer::try_start`], which an
/// optimiser whose buffers grow with the dimension overrides to check them against the
/// run's memory limit ([`RunLimits`], 2 GiB unless the user sets
/// `OPTBENCH_MAX_RUN_MEMORY`) before `start` allocates them.
///
/// # Example
/// A (1+1) random walk: the optimiser holds the configuration, its [`Search`] the state
/// of one run.
/// ```
/// use optbench_core::prelude::*;
///
/// #[derive(Debug)]
/// struct Walk { step: f64 }
///
/// struct WalkRun { bounds: Bounds, x: Vec<f64>, fx: f64, step: f64 }
///
/// impl Optimizer for Walk {
///     fn id(&self) -> &str { "walk" }
///     fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
///         let x = (0..bounds.dim()).map(|j| bounds.from_unit(j, rng.random())).collect();
///         Box::new(WalkRun { bounds: bounds.clone(), x, fx: f64::INFINITY, step: self.step })
///     }
/// }
///
/// impl Search for WalkRun {
///     fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
///         if self.fx.is_infinite() {
///             batch.push(&self.x); // the start point first
///             return;
///         }
///         batch.push_with(|j| self.x[j] + self.step * self.bounds.width(j) * (rng.random::<f64>() - 0.5));
///         self.bounds.clip(batch.row_mut(0));
///     }
///     fn tell(&mut self, batch: &Batch, values: &[f64], _: &mut Rng) {
///         if values[0] < self.fx {
///             self.x.copy_from_slice(batch.row(0));
///             self.fx = values[0];
///         }
///     }
/// }
///
/// // What the framework's runner does, in short: ask, evaluate, tell.
/// let problem = optbench_core::testing::Sphere::new(2);
/// let mut rng = Rng::seed_from_u64(3);
/// let mut run = Walk { step: 0.1 }.start(problem.bounds(), &mut rng);
/// let (mut batch, mut values) = (Batch::new(2), vec![0.0]);
/// let mut best = f64::INFINITY;
/// for _ in 0..200 {
///     batch.clear();
///     run.ask(&mut rng, &mut batch);
///     problem.evaluate_batch(&batch, &mut values);
///     best = best.min(values[0]);
///     run.tell(&batch, &values, &mut rng);
/// }
/// assert!(best < 1.0);
/// ```
pub trait Optimizer: Send + Sync {
    /// A short identifier (`"coa"`, `"ga"`, `"random"`).
    fn id(&self) -> &str;

    /// What the optimiser serves beyond one objective in a continuous box (default:
    /// nothing more). State it honestly: the framework refuses a problem that needs more
    /// before any run, and a test suite holds every claim (an integer variable asked a
    /// non-integral value fails the run).
    fn capabilities(&self) -> Capabilities {
        Capabilities::default()
    }

    /// Begins one run on `bounds`. May draw from `rng` (an initial population).
    ///
    /// Allocates without checking any limit: the framework calls
    /// [`try_start`](Optimizer::try_start).
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search>;

    /// The memory one run's state needs in dimension `dim`, and what needs it in words;
    /// `None` (the default): not stated, not checked. [`try_start`](Optimizer::try_start)
    /// checks it against the run's limit before anything is allocated.
    ///
    /// # Implementing
    /// State it for an optimiser whose state grows with the dimension: add up the bytes of
    /// every buffer that `start` and the asks will hold (a population is
    /// `points × dim × 8` bytes, see [`crate::limits::f64_bytes`]; count matrices, their
    /// decompositions and the generation the framework's batch holds).
    ///
    /// ```
    /// use optbench_core::limits::{RunLimits, StateSize, f64_bytes};
    /// use optbench_core::prelude::*;
    ///
    /// #[derive(Debug)]
    /// struct Wide; // keeps 1000 points of every dimension
    ///
    /// impl Optimizer for Wide {
    ///     fn id(&self) -> &str { "wide" }
    ///     fn start(&self, bounds: &Bounds, _: &mut Rng) -> Box<dyn Search> {
    ///         # struct S;
    ///         # impl Search for S {
    ///         #     fn ask(&mut self, _: &mut Rng, _: &mut Batch) {}
    ///         #     fn tell(&mut self, _: &Batch, _: &[f64], _: &mut Rng) {}
    ///         # }
    ///         # let _ = vec![0.0; 1000 * bounds.dim()];
    ///         Box::new(S)
    ///     }
    ///     fn state_size(&self, dim: usize) -> Option<StateSize> {
    ///         Some(StateSize {
    ///             what: format!("wide: 1000 points of dimension {dim}"),
    ///             bytes: f64_bytes(&[1000, dim]),
    ///         })
    ///     }
    /// }
    ///
    /// let mut rng = Rng::seed_from_u64(1);
    /// let limits = RunLimits::new(1 << 20); // 1 MiB
    /// assert!(Wide.try_start(&Bounds::uniform(10, 0.0, 1.0)?, &mut rng, &limits).is_ok());
    /// let big = Bounds::uniform(1000, 0.0, 1.0)?; // 8 MB
    /// let e = Wide.try_start(&big, &mut rng, &limits).err().unwrap();
    /// assert!(e.to_string().contains("memory limit"), "{e}");
    /// # Ok::<(), optbench_core::Error>(())
    /// ```
    fn state_size(&self, dim: usize) -> Option<StateSize> {
        let _ = dim;
        None
    }

    /// Begins one run on `bounds` as [`start`](Optimizer::start) does, after checking
    /// [`state_size`](Optimizer::state_size) against `limits`. The framework starts every
    /// run with this (through [`start_run`](Optimizer::start_run), whose default it is);
    /// override it only to hand the limits to the run itself (an optimiser
    /// that grows its state while it runs, such as CMA-ES's IPOP restarts). Nothing is
    /// drawn from `rng` before the check, so a run's points do not depend on the limit.
    ///
    /// # Errors
    /// [`crate::Error::Memory`] when the state would exceed `limits`, naming what needs
    /// the memory and the limit; the framework records the run as failed.
    fn try_start(
        &self,
        bounds: &Bounds,
        rng: &mut Rng,
        limits: &RunLimits,
    ) -> Result<Box<dyn Search>> {
        limits.check(self.state_size(bounds.dim()))?;
        Ok(self.start(bounds, rng))
    }

    /// Begins one run on `bounds` as [`try_start`](Optimizer::try_start) does, told the
    /// run's facts ([`RunStart`]: its name, budget, deadline, log file, problem's form,
    /// and the report in which the optimiser says what the run's record keeps of it). The
    /// framework starts every run with this; the default ignores `run` and calls
    /// [`try_start`](Optimizer::try_start), which is all an optimiser computed in the
    /// framework's process needs. Override it for one that runs elsewhere (optbench's
    /// external optimisers name the run, direct its log and bound their waits by its
    /// deadline).
    ///
    /// # Errors
    /// As [`try_start`](Optimizer::try_start), and whatever stops the optimiser from
    /// starting (its process failed); the framework records the run as failed, with what
    /// [`RunStart::report`] holds by then.
    fn start_run(
        &self,
        bounds: &Bounds,
        rng: &mut Rng,
        limits: &RunLimits,
        run: &RunStart,
    ) -> Result<Box<dyn Search>> {
        let _ = run;
        self.try_start(bounds, rng, limits)
    }
}

/// The state of one optimisation run, driven by the framework with ask/tell.
///
/// The framework calls `ask`, evaluates the batch, then calls `tell` with the values, until
/// the evaluation budget is spent or `ask` leaves the batch empty (the algorithm's own
/// stopping rule: an iteration limit, a variance test). One `ask` is one iteration
/// (generation). When the budget runs out inside a generation, the framework evaluates only
/// the points the budget allows and ends the run without calling `tell`.
///
/// # Rules
/// - Draw randomness only from the `rng` passed in: never another generator, the clock,
///   the file system or the environment. Same seed, same points.
/// - Every point asked for lies inside the bounds given to [`Optimizer::start`].
/// - Never re-evaluate a point whose value is already known: keep it.
/// - `tell` receives exactly the batch of the preceding `ask`, with one value per point;
///   values are finite or `+inf` (the framework maps NaN to `+inf`).
///
/// # Example
/// A search that ends itself after three generations of two points (the framework stops
/// at the first `ask` that leaves the batch empty):
/// ```
/// use optbench_core::prelude::*;
///
/// struct Three { bounds: Bounds, left: u32 }
///
/// impl Search for Three {
///     fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
///         if self.left == 0 {
///             return; // empty batch: the run ends
///         }
///         self.left -= 1;
///         for _ in 0..2 {
///             batch.push_with(|j| self.bounds.from_unit(j, rng.random()));
///         }
///     }
///     fn tell(&mut self, _: &Batch, values: &[f64], _: &mut Rng) {
///         assert_eq!(values.len(), 2);
///     }
/// }
///
/// let bounds = Bounds::uniform(3, 0.0, 1.0)?;
/// let mut s = Three { bounds: bounds.clone(), left: 3 };
/// let (mut rng, mut batch, mut generations) = (Rng::seed_from_u64(1), Batch::new(3), 0);
/// loop {
///     batch.clear();
///     s.ask(&mut rng, &mut batch);
///     if batch.is_empty() {
///         break;
///     }
///     assert!(batch.rows().all(|x| bounds.contains(x)));
///     s.tell(&batch, &[1.0, 2.0], &mut rng);
///     generations += 1;
/// }
/// assert_eq!(generations, 3);
/// # Ok::<(), optbench_core::Error>(())
/// ```
pub trait Search: Send {
    /// Appends the next generation's points to `batch` (which the framework passes empty);
    /// leaving it empty ends the run.
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch);

    /// Receives the values of the points of the last `ask`, in order.
    fn tell(&mut self, batch: &Batch, values: &[f64], rng: &mut Rng);

    /// Receives every value of the points of the last `ask` (objectives and constraint
    /// values, row by row): the framework calls this in place of
    /// [`tell`](Search::tell) on a problem of more than one objective or with constraints
    /// (see [`Optimizer::capabilities`]). The default tells the first objectives.
    ///
    /// # Errors
    /// As [`try_ask`](Search::try_ask).
    fn tell_evaluations(
        &mut self,
        batch: &Batch,
        evaluations: &Evaluations,
        rng: &mut Rng,
    ) -> Result<()> {
        let first: Vec<f64> = (0..evaluations.len())
            .map(|i| evaluations.objectives(i)[0])
            .collect();
        self.try_tell(batch, &first, rng)
    }

    /// [`ask`](Search::ask) for a search that can fail (one that talks to another process,
    /// say): the framework calls this one. An error fails the run with its message. The
    /// default asks and cannot fail.
    ///
    /// # Errors
    /// Whatever stops the search from producing points (the plugin crashed, timed out ...).
    fn try_ask(&mut self, rng: &mut Rng, batch: &mut Batch) -> Result<()> {
        self.ask(rng, batch);
        Ok(())
    }

    /// [`tell`](Search::tell) for a search that can fail; the framework calls this one.
    ///
    /// # Errors
    /// As [`try_ask`](Search::try_ask).
    fn try_tell(&mut self, batch: &Batch, values: &[f64], rng: &mut Rng) -> Result<()> {
        self.tell(batch, values, rng);
        Ok(())
    }

    /// The run has ended for `reason` (`"budget"`, `"iterations"` or `"optimizer"`): a
    /// search that holds outside resources stops them here. The default does nothing.
    ///
    /// # Errors
    /// The search could not stop cleanly (the run then fails).
    fn finish(&mut self, reason: &str) -> Result<()> {
        let _ = reason;
        Ok(())
    }

    /// The configuration this run actually used, every option after defaults, as JSON
    /// text, when it is not simply the optimiser's parameters (which every record holds):
    /// an external plugin reports it at start ([`crate`]'s users store it in the run's
    /// record). `None` (the default) for a search whose parameters say it all.
    fn effective_configuration(&self) -> Option<String> {
        None
    }
}

macro_rules! forward_optimizer {
    ($($t:ty),*) => {$(
        impl<O: Optimizer + ?Sized> Optimizer for $t {
            fn id(&self) -> &str { (**self).id() }
            fn capabilities(&self) -> Capabilities { (**self).capabilities() }
            fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> { (**self).start(bounds, rng) }
            fn state_size(&self, dim: usize) -> Option<StateSize> { (**self).state_size(dim) }
            fn try_start(&self, bounds: &Bounds, rng: &mut Rng, limits: &RunLimits) -> Result<Box<dyn Search>> {
                (**self).try_start(bounds, rng, limits)
            }
            fn start_run(&self, bounds: &Bounds, rng: &mut Rng, limits: &RunLimits, run: &RunStart) -> Result<Box<dyn Search>> {
                (**self).start_run(bounds, rng, limits, run)
            }
        }
    )*};
}
forward_optimizer!(Box<O>, &O);

impl<S: Search + ?Sized> Search for Box<S> {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        (**self).ask(rng, batch)
    }
    fn tell(&mut self, batch: &Batch, values: &[f64], rng: &mut Rng) {
        (**self).tell(batch, values, rng)
    }
    fn try_ask(&mut self, rng: &mut Rng, batch: &mut Batch) -> Result<()> {
        (**self).try_ask(rng, batch)
    }
    fn try_tell(&mut self, batch: &Batch, values: &[f64], rng: &mut Rng) -> Result<()> {
        (**self).try_tell(batch, values, rng)
    }
    fn tell_evaluations(
        &mut self,
        batch: &Batch,
        evaluations: &Evaluations,
        rng: &mut Rng,
    ) -> Result<()> {
        (**self).tell_evaluations(batch, evaluations, rng)
    }
    fn finish(&mut self, reason: &str) -> Result<()> {
        (**self).finish(reason)
    }
    fn effective_configuration(&self) -> Option<String> {
        (**self).effective_configuration()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// Refuses every run: shows whether `try_start` reaches the implementation.
    struct Refuses;

    impl Optimizer for Refuses {
        fn id(&self) -> &str {
            "refuses"
        }
        fn start(&self, _: &Bounds, _: &mut Rng) -> Box<dyn Search> {
            unreachable!("the framework starts runs with try_start")
        }
        fn try_start(
            &self,
            bounds: &Bounds,
            _: &mut Rng,
            limits: &RunLimits,
        ) -> Result<Box<dyn Search>> {
            limits.check_memory(
                || "refuses".into(),
                crate::limits::f64_bytes(&[bounds.dim()]),
            )?;
            unreachable!("the limit is below one number")
        }
    }

    /// Says the run's name in its report and refuses to start: shows whether
    /// `start_run` reaches the implementation with the run.
    struct Named;

    impl Optimizer for Named {
        fn id(&self) -> &str {
            "named"
        }
        fn start(&self, _: &Bounds, _: &mut Rng) -> Box<dyn Search> {
            unreachable!("the framework starts runs with start_run")
        }
        fn start_run(
            &self,
            _: &Bounds,
            _: &mut Rng,
            _: &RunLimits,
            run: &RunStart,
        ) -> Result<Box<dyn Search>> {
            run.report.set(format!("{{\"run\":\"{}\"}}", run.name));
            Err(crate::Error::param("named", 0, "never"))
        }
    }

    #[test]
    fn dyn_optimizers_forward_start_run_with_the_run() {
        let bounds = Bounds::uniform(2, 0.0, 1.0).unwrap();
        let mut rng = Rng::seed_from_u64(0);
        let boxed: Box<dyn Optimizer> = Box::new(Named);
        let by_ref: &dyn Optimizer = &boxed;
        for (i, o) in [&boxed as &dyn Optimizer, &by_ref].into_iter().enumerate() {
            let run = RunStart {
                name: format!("sphere/named/{i}"),
                ..RunStart::default()
            };
            assert!(
                o.start_run(&bounds, &mut rng, &RunLimits::unlimited(), &run)
                    .is_err()
            );
            let said = format!("{{\"run\":\"sphere/named/{i}\"}}");
            assert_eq!(run.report.about(), Some(said));
        }
    }

    #[test]
    fn start_run_defaults_to_try_start_with_the_limits() {
        let bounds = Bounds::uniform(2, 0.0, 1.0).unwrap();
        let mut rng = Rng::seed_from_u64(0);
        let run = RunStart::default();
        let e = Refuses
            .start_run(&bounds, &mut rng, &RunLimits::new(8), &run)
            .err()
            .unwrap();
        assert!(
            matches!(
                e,
                crate::Error::Memory {
                    needed: 16,
                    limit: 8,
                    ..
                }
            ),
            "{e}"
        );
        assert_eq!(run.report.about(), None);
    }

    #[test]
    fn dyn_optimizers_forward_try_start() {
        let bounds = Bounds::uniform(2, 0.0, 1.0).unwrap();
        let mut rng = Rng::seed_from_u64(0);
        let limits = RunLimits::new(8);
        let boxed: Box<dyn Optimizer> = Box::new(Refuses);
        let by_ref: &dyn Optimizer = &boxed;
        for o in [&boxed as &dyn Optimizer, &by_ref] {
            let e = o.try_start(&bounds, &mut rng, &limits).err().unwrap();
            assert!(
                matches!(
                    e,
                    crate::Error::Memory {
                        needed: 16,
                        limit: 8,
                        ..
                    }
                ),
                "{e}"
            );
        }
    }
}
