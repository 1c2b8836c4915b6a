//! What the framework tells a run when it starts it ([`RunStart`]), beyond the bounds and
//! the generator: its name, budget, deadline, log file and problem's form, and a
//! [`RunReport`] in which an optimiser says what the run's record should keep of it.
//!
//! The framework builds one per run and hands it to
//! [`Optimizer::start_run`](crate::Optimizer::start_run) and
//! [`Problem::for_run`](crate::Problem::for_run). Both default to ignoring it: an
//! optimiser or a problem computed in the framework's process needs none of it. One that
//! talks to another process (optbench's external plugins) reads it to name the run,
//! direct its log and bound its waits.
//!
//! ```
//! use optbench_core::run::{RunReport, RunStart};
//!
//! let run = RunStart {
//!     name: "sphere/walk/0".into(),
//!     evaluations: Some(100),
//!     ..RunStart::default()
//! };
//! // An optimiser says who it is; the framework reads the report after the run, even
//! // when the run failed.
//! let report: RunReport = run.report.clone();
//! report.set(r#"{"identity":{"name":"walk"}}"#.into());
//! report.note("log truncated".into());
//! assert_eq!(run.report.about().as_deref(), Some(r#"{"identity":{"name":"walk"}}"#));
//! assert_eq!(run.report.notes(), ["log truncated"]);
//! ```

use crate::Form;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The facts of one run, handed to its optimiser and problem when it starts. The default
/// is a run the framework knows nothing of: no name, no budget, no deadline, no log file,
/// one noise-free objective.
#[derive(Debug, Clone, Default)]
pub struct RunStart {
    /// The run's name in logs (optbench: `problem/optimizer/rep`, with a `view:` prefix
    /// for a view); empty when not known.
    pub name: String,
    /// The run's evaluation budget, if known.
    pub evaluations: Option<u64>,
    /// The run's iteration limit, if any.
    pub iterations: Option<u64>,
    /// When the run must have ended, if it has a wall-clock limit.
    pub deadline: Option<Deadline>,
    /// Where the output of the run's outside processes goes (`None`: nowhere).
    pub log: Option<PathBuf>,
    /// The form of the run's problem (objectives, constraints, noise).
    pub form: Form,
    /// What the run's record keeps of its optimiser, written by the optimiser as the run
    /// goes (a clone shares it).
    pub report: RunReport,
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
    ///
    /// ```
    /// use optbench_core::run::Deadline;
    /// let now = std::time::Instant::now();
    /// let d = Deadline::after(now, 2.5).unwrap();
    /// assert_eq!(d.at - now, std::time::Duration::from_millis(2500));
    /// assert!(Deadline::after(now, f64::NAN).is_none());
    /// ```
    pub fn after(start: Instant, seconds: f64) -> Option<Deadline> {
        let d = Duration::try_from_secs_f64(seconds).ok()?;
        Some(Deadline {
            at: start.checked_add(d)?,
            seconds,
        })
    }

    /// The sooner of two deadlines (either, when the other is `None`).
    pub fn sooner(a: Option<Deadline>, b: Option<Deadline>) -> Option<Deadline> {
        match (a, b) {
            (Some(a), Some(b)) => Some(if b.at < a.at { b } else { a }),
            (a, b) => a.or(b),
        }
    }
}

/// What a run's record keeps of its optimiser: a JSON object the optimiser sets (who it
/// is, then what it reported at start) and notes it adds as the run goes. The framework
/// keeps the [`RunStart`] it handed out and reads the report after the run, so a run that
/// failed, even one whose optimiser never started, keeps what was said before.
#[derive(Debug, Clone, Default)]
pub struct RunReport(Arc<Mutex<Said>>);

/// The content of a [`RunReport`].
#[derive(Debug, Default)]
struct Said {
    about: Option<String>,
    notes: Vec<String>,
}

impl RunReport {
    fn said(&self) -> std::sync::MutexGuard<'_, Said> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Sets what the record keeps of the optimiser, a JSON object as text, in place of
    /// whatever was set before (notes too).
    pub fn set(&self, about: String) {
        *self.said() = Said {
            about: Some(about),
            notes: Vec::new(),
        };
    }

    /// Adds `note` to the record (after [`set`](Self::set); a note before it is dropped,
    /// as there is nothing to attach it to).
    pub fn note(&self, note: String) {
        let mut said = self.said();
        if said.about.is_some() {
            said.notes.push(note);
        }
    }

    /// What was [`set`](Self::set) last, if anything.
    pub fn about(&self) -> Option<String> {
        self.said().about.clone()
    }

    /// The notes added since, in order.
    pub fn notes(&self) -> Vec<String> {
        self.said().notes.clone()
    }
}
