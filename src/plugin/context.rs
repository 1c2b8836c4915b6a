//! What an external plugin needs to know of the run it serves, beyond what the traits
//! pass: the run's name, its budget, its log file and its wall-clock deadline.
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
    pub deadline: Option<Instant>,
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

/// This thread's run context (empty outside a run).
pub fn current() -> RunContext {
    CURRENT.with(|c| c.borrow().clone().unwrap_or_default())
}
