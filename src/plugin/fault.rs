//! Why an external plugin's run failed, as a kind a reader can act on.

use std::fmt;

/// What went wrong with an external plugin. Every fault ends the plugin's process (its
/// whole process group) and fails the run; [`Fault::with_log`] adds the tail of what the
/// plugin printed.
#[derive(Debug, Clone, PartialEq)]
pub enum Fault {
    /// The command could not be started.
    Spawn(String),
    /// No reply to `phase` (`hello`, `start`, `ask`, ...) within the deadline's limit.
    Timeout {
        /// The request that went unanswered.
        phase: String,
        /// The deadline's limit, in seconds (for `run`, the whole run's).
        seconds: f64,
        /// The time elapsed on the deadline's clock when it passed (for `run`, since the
        /// run started; else since the request was sent), in seconds.
        elapsed: f64,
        /// Which deadline: `startup`, `message`, `run` or `stop`.
        deadline: &'static str,
    },
    /// The process exited (with this status) before answering `phase`.
    Exited {
        /// The request it did not answer (`"close"` after the last one).
        phase: String,
        /// Its exit status.
        code: i32,
    },
    /// The process was killed by this signal before answering `phase`.
    Signal {
        /// The request it did not answer.
        phase: String,
        /// The signal number.
        signal: i32,
    },
    /// The plugin closed its protocol channel but kept running.
    Closed {
        /// The request it did not answer.
        phase: String,
    },
    /// The reply broke the protocol (not JSON, the wrong type, wrong shapes ...).
    Protocol {
        /// The request it answered.
        phase: String,
        /// What was wrong, in words.
        message: String,
    },
    /// The plugin replied with an `error` message.
    Plugin {
        /// Its `kind` (`invalid_params`, `library`, ...).
        kind: String,
        /// Its message.
        message: String,
    },
    /// The plugin's reported identity changed between two processes of one experiment.
    Identity(String),
}

impl Fault {
    /// This fault with `tail` (the last lines the plugin printed) and the log's path.
    pub fn with_log(self, tail: String, log: Option<&std::path::Path>) -> Failure {
        Failure {
            fault: self,
            tail,
            log: log.map(|p| p.display().to_string()),
        }
    }

    /// A protocol fault answering `phase`.
    pub fn protocol(phase: &str, message: impl Into<String>) -> Self {
        Fault::Protocol {
            phase: phase.to_owned(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fault::Spawn(m) => write!(f, "spawn: {m}"),
            Fault::Timeout {
                phase,
                seconds,
                elapsed,
                deadline,
            } => write!(
                f,
                "timeout({phase}, {seconds} s): no reply within the {deadline} deadline of \
                 {seconds} s ({elapsed:.3} s elapsed)"
            ),
            Fault::Exited { phase, code } => {
                write!(
                    f,
                    "exited({code}): the plugin exited before answering `{phase}`"
                )
            }
            Fault::Signal { phase, signal } => write!(
                f,
                "signal({signal}): the plugin was killed before answering `{phase}`"
            ),
            Fault::Closed { phase } => write!(
                f,
                "closed: the plugin closed its protocol channel before answering `{phase}`"
            ),
            Fault::Protocol { phase, message } => write!(f, "protocol({phase}): {message}"),
            Fault::Plugin { kind, message } => write!(f, "plugin({kind}): {message}"),
            Fault::Identity(m) => write!(f, "identity: {m}"),
        }
    }
}

/// A [`Fault`] with what the plugin printed: the error a failed run records.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// What went wrong.
    pub fault: Fault,
    /// The last lines of the plugin's stdout and stderr (empty if it printed nothing).
    pub tail: String,
    /// The log file holding all of it, if one was written.
    pub log: Option<String>,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.fault)?;
        if !self.tail.trim().is_empty() {
            let tail = self.tail.trim_end().replace('\n', "\n  | ");
            write!(f, "; the plugin printed:\n  | {tail}")?;
        }
        if let Some(log) = &self.log {
            write!(f, "\n  (log: {log})")?;
        }
        Ok(())
    }
}

impl std::error::Error for Failure {}

impl From<Failure> for optbench_core::Error {
    fn from(f: Failure) -> Self {
        optbench_core::Error::Plugin(Box::new(f))
    }
}
