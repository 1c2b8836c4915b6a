//! What an external plugin needs to know of the run it serves, beyond what the traits
//! pass: the run's name, its budget, its log file, its wall-clock deadline and its
//! problem's form.
//!
//! The runner sets it around each run on the run's thread ([`scope`]); the optimiser and
//! problem traits stay as they are for every other plugin. Outside a run (a library user
//! calling [`crate::runner::drive`] directly) the context is empty: no log file, budget
//! and run name unknown.

use std::cell::RefCell;
use std::path::PathBuf;
use std::time::Instant;

/// The run on this thread.
#[derive(Debug, Clone, Default)]
pub struct RunContext {
    /// `problem/optimizer/rep` (with a `view:` prefix for a view).
    pub run: String,
    /// Where the plugins' output of this run goes.
    pub log: Option<PathBuf>,
    /// The run's evaluation budget.
    pub evaluations: Option<u64>,
    /// The run's iteration limit.
    pub iterations: Option<u64>,
    /// When the run must have ended.
    pub deadline: Option<Deadline>,
    /// The form of the run's problem (objectives, constraints, noise), which an external
    /// optimiser's `start` carries when it is not one noise-free objective.
    pub form: optbench_core::Form,
    /// What the run's record keeps of its external optimiser so far (identity, then
    /// configuration and library seed, then notes), set by the plugin as the run goes, so
    /// that a failed run keeps it too.
    pub plugin: Option<serde_json::Value>,
}

/// A run's wall-clock deadline: when it falls and how long the run was given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    /// When the run must have ended.
    pub at: Instant,
    /// The limit it comes from, in seconds.
    pub seconds: f64,
}

impl Deadline {
    /// The deadline `seconds` after `start` (`None` if that is not a representable time).
    pub fn after(start: Instant, seconds: f64) -> Option<Deadline> {
        let d = std::time::Duration::try_from_secs_f64(seconds).ok()?;
        Some(Deadline {
            at: start.checked_add(d)?,
            seconds,
        })
    }

    /// The sooner of two deadlines.
    pub fn sooner(a: Option<Deadline>, b: Option<Deadline>) -> Option<Deadline> {
        match (a, b) {
            (Some(a), Some(b)) => Some(if b.at < a.at { b } else { a }),
            (a, b) => a.or(b),
        }
    }
}

thread_local! {
    static CURRENT: RefCell<Option<RunContext>> = const { RefCell::new(None) };
}

/// Runs `f` with `context` as this thread's run (restoring the previous one after).
pub fn scope<T>(context: RunContext, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<RunContext>);
    impl Drop for Restore {
        fn drop(&mut self) {
            CURRENT.with(|c| *c.borrow_mut() = self.0.take());
        }
    }
    let _restore = Restore(CURRENT.with(|c| c.borrow_mut().replace(context)));
    f()
}

/// Changes this thread's run context (if any) with `f`, for the rest of the scope.
pub fn amend(f: impl FnOnce(&mut RunContext)) {
    CURRENT.with(|c| {
        if let Some(ctx) = c.borrow_mut().as_mut() {
            f(ctx);
        }
    });
}

/// Adds `note` to the record's plugin object (`plugin.notes`), if this thread runs one.
pub fn note(note: String) {
    amend(|ctx| {
        if let Some(serde_json::Value::Object(p)) = ctx.plugin.as_mut() {
            let notes = p.entry("notes").or_insert_with(|| serde_json::json!([]));
            if let Some(list) = notes.as_array_mut() {
                list.push(note.into());
            }
        }
    });
}

/// This thread's run context (empty outside a run).
pub fn current() -> RunContext {
    CURRENT.with(|c| c.borrow().clone().unwrap_or_default())
}
