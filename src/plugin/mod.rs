//! Optimisers and problems in any language: child processes that speak the protocol of
//! `docs/protocol.md` (JSON lines on descriptors 3 and 4), configured in experiment files
//! (`[plugins.<id>]`) and registered like built-in plugins.
//!
//! - [`Plugin`]: a configured plugin after its `hello`: how to start it, its deadlines,
//!   its identity (name, version, libraries), and its idle processes when reused.
//! - [`optimizer::ExternalOptimizer`] and [`problem::ExternalProblem`] implement the
//!   core traits over it; every fault ([`Fault`]) kills the process group and fails the
//!   run with its reason.
//! - [`crate::conformance`]: the probe behind `optbench plugin check`.
//!
//! Assumptions: a POSIX system (process groups, `RLIMIT_AS`); a plugin's descendants stay
//! in its process group (one that calls `setsid` escapes the kill); the memory limit is
//! on address space, so a runtime that reserves much virtual memory (the JVM, some
//! JavaScript engines) may need a larger `memory`.

mod error;
mod fault;
pub mod files;
pub mod message;
pub mod optimizer;
pub mod problem;
mod process;
pub mod signals;
mod sys;

pub use error::SetupError;
pub use fault::{Failure, Fault};
pub use process::{DETERMINISM_ENV, Launch, MAX_LINE, Process, Wait, log_path};

use crate::error::FormError;
use message::Hello;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Reads parameters given as `key=value` pairs (`plugin check --param`) into the table a
/// plugin's `start` or `define` receives: the value is read as JSON (`3`, `[1, 2]`,
/// `"x"`), else taken as a string (`name=cma` gives `"cma"`); the text is split at its
/// first `=`, and a key given again replaces its earlier value.
///
/// ```
/// let p = optbench::plugin::params_from_pairs(&["sigma=0.5".into(), "name=cma".into()]).unwrap();
/// assert_eq!(serde_json::Value::Object(p), serde_json::json!({"sigma": 0.5, "name": "cma"}));
/// ```
///
/// # Errors
/// [`FormError::Pair`] for a pair without `=`.
pub fn params_from_pairs(
    pairs: &[String],
) -> std::result::Result<serde_json::Map<String, Value>, FormError> {
    let mut map = serde_json::Map::new();
    for pair in pairs {
        let (key, value) = pair.split_once('=').ok_or_else(|| FormError::Pair {
            given: pair.clone(),
        })?;
        let value = serde_json::from_str(value).unwrap_or_else(|_| json!(value));
        map.insert(key.to_owned(), value);
    }
    Ok(map)
}

/// Whether a plugin is an optimiser or a problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// An optimiser (`start`, `ask`, `tell`, `stop`).
    Optimizer,
    /// A problem (`define`, `evaluate`).
    Problem,
}

impl Kind {
    /// The role named in `hello`.
    pub fn role(self) -> &'static str {
        match self {
            Kind::Optimizer => "optimizer",
            Kind::Problem => "problem",
        }
    }
}

/// The record's `plugin` object from what a run's optimiser said of itself in `report`
/// (identity, then configuration and library seed), with its notes as `notes`; `None`
/// when it said nothing (a built-in optimiser, a run that failed before starting it).
pub fn reported(report: &optbench_core::run::RunReport) -> Option<Value> {
    let mut about: Value = serde_json::from_str(&report.about()?).ok()?;
    let notes = report.notes();
    if let (Value::Object(p), false) = (&mut about, notes.is_empty()) {
        p.insert("notes".into(), json!(notes));
    }
    Some(about)
}

/// The default address-space limit of a plugin process: 8 GiB.
pub const DEFAULT_MEMORY: &str = "8GiB";

/// The default size cap of one run's plugin log: 64 MiB.
pub const DEFAULT_MAX_LOG: &str = "64MiB";

/// A byte count setting (`"64MiB"`, `"8GiB"`, a number of bytes), named by `key`.
fn bytes_setting(key: &'static str, value: &str) -> Result<u64, SetupError> {
    optbench_core::limits::RunLimits::parse(value)
        .map(|l| l.max_memory())
        .map_err(|_| SetupError::Bytes {
            key,
            value: value.to_owned(),
        })
}

/// One `[plugins.<id>]` table of an experiment file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PluginFile {
    /// `optimizer` or `problem`.
    pub kind: Kind,
    /// The program and its arguments.
    pub command: Vec<String>,
    /// The working directory; default the experiment file's folder (a relative path is
    /// relative to it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cwd: Option<PathBuf>,
    /// Variables added to the environment.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub env: BTreeMap<String, String>,
    /// Keep a process between runs (if the plugin says it is reusable). Default false: a
    /// fresh process per run.
    #[serde(default)]
    pub reuse: bool,
    /// The address-space limit of the process (`"8GiB"`, `"512MiB"`, bytes); default
    /// [`DEFAULT_MEMORY`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub memory: Option<String>,
    /// Deadlines in seconds.
    #[serde(default)]
    pub deadlines: Deadlines,
    /// One line for `optbench list`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub summary: Option<String>,
    /// The optional protocol features optbench offers the plugin (default: all of
    /// [`message::FEATURES`]; `[]` speaks plain JSON only). They change how numbers
    /// cross the channel, never the results.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub features: Option<Vec<String>>,
    /// The most of one run's log kept (what the plugin prints; `"64MiB"`, bytes); default
    /// [`DEFAULT_MAX_LOG`]. Past it the log is cut, marked so in the log and the record.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_log: Option<String>,
}

impl PluginFile {
    /// Reads the short form of a plugin, `ID=KIND:COMMAND ARGS...` (the command line's
    /// `--plugin`):
    /// KIND is `optimizer` or `problem`, the command is split at blanks, every other
    /// setting is its default (a fresh process per run, no extra environment). Returns the
    /// id and the plugin, as in an experiment file's `[plugins.ID]`.
    ///
    /// # Example
    /// ```
    /// use optbench::plugin::{Kind, PluginFile};
    ///
    /// let (id, plugin) = PluginFile::from_spec("js-es=optimizer:node es.mjs --fast").unwrap();
    /// assert_eq!(id, "js-es");
    /// assert_eq!(plugin.kind, Kind::Optimizer);
    /// assert_eq!(plugin.command, ["node", "es.mjs", "--fast"]);
    /// assert!(!plugin.reuse);
    /// assert!(PluginFile::from_spec("js-es=solver:node es.mjs").is_err());
    /// ```
    ///
    /// # Errors
    /// [`FormError::Plugin`] when the text is not of that form (no `=` or `:`, another
    /// KIND, no command).
    pub fn from_spec(text: &str) -> std::result::Result<(String, PluginFile), FormError> {
        let fail = || FormError::Plugin {
            given: text.to_owned(),
        };
        let (id, rest) = text.split_once('=').ok_or_else(fail)?;
        let (kind, command) = rest.split_once(':').ok_or_else(fail)?;
        let kind = match kind.trim() {
            "optimizer" => Kind::Optimizer,
            "problem" => Kind::Problem,
            _ => return Err(fail()),
        };
        let command: Vec<String> = command.split_whitespace().map(str::to_owned).collect();
        if command.is_empty() {
            return Err(fail());
        }
        Ok((id.trim().to_owned(), PluginFile::command(kind, command)))
    }

    /// The plugin of `kind` run as `command`, with every other setting at its default
    /// (as an `[plugins.<id>]` table with only `kind` and `command`): started in the
    /// experiment file's folder, no extra environment, a fresh process per run, the
    /// default memory limit, deadlines and log size, every optional feature offered.
    pub fn command(kind: Kind, command: Vec<String>) -> PluginFile {
        PluginFile {
            kind,
            command,
            cwd: None,
            env: BTreeMap::new(),
            reuse: false,
            memory: None,
            deadlines: Deadlines::default(),
            summary: None,
            features: None,
            max_log: None,
        }
    }

    /// The features to offer: the configured ones, checked, or all.
    ///
    /// # Errors
    /// An unknown feature, named with the allowed ones.
    pub fn offered_features(&self) -> Result<Vec<String>, SetupError> {
        let Some(given) = &self.features else {
            return Ok(message::FEATURES.map(String::from).to_vec());
        };
        match given
            .iter()
            .find(|f| !message::FEATURES.contains(&f.as_str()))
        {
            Some(f) => Err(SetupError::UnknownFeature {
                feature: f.clone(),
                allowed: message::FEATURES.join(", "),
            }),
            None => Ok(given.clone()),
        }
    }
}

/// How long a plugin may take, in seconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Deadlines {
    /// From spawn to the `hello` reply (imports are slow). Default 60.
    pub startup: f64,
    /// Each other reply. Default 60.
    pub message: f64,
    /// The whole run (default: none, or the run's `max_run_seconds`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub run: Option<f64>,
    /// From `stop` or closing the channel to the exit. Default 5.
    pub stop: f64,
}

impl Default for Deadlines {
    fn default() -> Self {
        Deadlines {
            startup: 60.0,
            message: 60.0,
            run: None,
            stop: 5.0,
        }
    }
}

impl Deadlines {
    /// Checks that every deadline is a positive finite number of seconds.
    ///
    /// # Errors
    /// The first that is not, named `deadlines.<key>`.
    pub fn check(&self) -> Result<(), SetupError> {
        let all = [
            ("startup", Some(self.startup)),
            ("message", Some(self.message)),
            ("run", self.run),
            ("stop", Some(self.stop)),
        ];
        for (key, v) in all {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0)
            {
                return Err(SetupError::Deadline { key, value: v });
            }
        }
        Ok(())
    }
}

/// A configured plugin after its first `hello`.
pub struct Plugin {
    /// The id experiments use.
    pub id: String,
    /// Optimiser or problem.
    pub kind: Kind,
    /// How to start it.
    pub launch: Launch,
    /// Keep processes between runs.
    pub reuse: bool,
    /// Its deadlines.
    pub deadlines: Deadlines,
    /// What it said of itself.
    pub hello: Hello,
    /// `[plugins.<id>] summary`.
    pub summary: Option<String>,
    /// The optional features offered in `hello`.
    pub features: Vec<String>,
    /// The SHA-256 of the files it runs, if they could be read ([`files::digest`]).
    pub files: Option<String>,
    idle: Mutex<Vec<Process>>,
    /// A process that has answered only `hello` (and `check`): the next run's, reused or
    /// not.
    pristine: Mutex<Option<Process>>,
}

impl std::fmt::Debug for Plugin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Plugin")
            .field("id", &self.id)
            .field("kind", &self.kind)
            .field("command", &self.launch.command)
            .finish_non_exhaustive()
    }
}

impl Plugin {
    /// Starts `file`'s command once (in `base`, the experiment file's folder, unless
    /// `cwd` says otherwise) and reads its `hello`: its identity and parameters.
    ///
    /// # Errors
    /// An invalid setting (named by key), or the plugin failing its `hello`.
    pub fn connect(id: &str, file: &PluginFile, base: &Path) -> Result<Plugin, SetupError> {
        if file.command.is_empty() || file.command[0].is_empty() {
            return Err(SetupError::NoCommand);
        }
        file.deadlines.check()?;
        let features = file.offered_features()?;
        let memory = bytes_setting("memory", file.memory.as_deref().unwrap_or(DEFAULT_MEMORY))?;
        let max_log = bytes_setting(
            "max_log",
            file.max_log.as_deref().unwrap_or(DEFAULT_MAX_LOG),
        )?;
        let launch = Launch {
            command: file.command.clone(),
            cwd: absolute_cwd(base, file.cwd.as_deref()),
            env: file.env.clone(),
            memory: Some(memory),
            max_log,
            stop: file.deadlines.stop,
        };
        let (process, hello) = open(&launch, file.kind, &file.deadlines, &features, None)?;
        let files = files::digest(&launch, &hello.files)?;
        let plugin = Plugin {
            id: id.to_owned(),
            kind: file.kind,
            launch,
            reuse: file.reuse,
            deadlines: file.deadlines,
            hello,
            summary: file.summary.clone(),
            features,
            files,
            idle: Mutex::new(Vec::new()),
            pristine: Mutex::new(Some(process)),
        };
        Ok(plugin)
    }

    /// Its identity, as it enters the fingerprint and every record: the command as
    /// written, the protocol version, its name, version and libraries, and (when it
    /// could be read) the SHA-256 of the files it runs (see [`files::digest`]), so edited
    /// code is a change as a new version is.
    pub fn identity(&self) -> Value {
        let mut identity = json!({
            "command": self.launch.command,
            "protocol": self.hello.protocol,
            "name": self.hello.name,
            "version": self.hello.version,
            "libraries": self.hello.libraries,
        });
        if let Some(files) = &self.files {
            identity["files"] = json!(files);
        }
        identity
    }

    /// Asks the plugin whether `params` (resolved) are valid, before any run, when it
    /// says it can (`capabilities.check`); a plugin that cannot is asked nothing.
    ///
    /// # Errors
    /// The plugin refuses them (its message, which names the parameter) or fails.
    pub fn check_params(&self, params: &Value) -> Result<(), SetupError> {
        if !self.hello.capabilities.check {
            return Ok(());
        }
        let mut process = self.take(None)?;
        let request = json!({"type": "check", "params": params});
        let wait = Wait::of(self.deadlines.message, "message");
        match process.request("check", &request, "checked", wait) {
            // A check changes nothing: the process is as fresh as before it.
            Ok(_) => {
                self.keep_pristine(process);
                Ok(())
            }
            Err(Failure {
                fault: fault @ Fault::Plugin { .. },
                ..
            }) => Err(SetupError::Refused(fault)),
            Err(f) => Err(f.into()),
        }
    }

    /// Whether vectors cross the channel packed: offered and taken.
    pub fn packed(&self) -> bool {
        self.uses("packed", self.hello.capabilities.packed)
    }

    /// Whether a `tell` also asks for the next generation: offered and taken.
    pub fn tell_ask(&self) -> bool {
        self.uses("tell_ask", self.hello.capabilities.tell_ask)
    }

    fn uses(&self, feature: &str, taken: bool) -> bool {
        taken && self.features.iter().any(|f| f == feature)
    }

    /// A process ready for `start` (or `define`): an idle one, else a new one after its
    /// `hello`, which must say what the first one said.
    ///
    /// # Errors
    /// The plugin fails to start or to answer `hello`, or says something else of itself.
    pub fn take(&self, log: Option<PathBuf>) -> Result<Process, Failure> {
        let idle = self.idle.lock().unwrap_or_else(|e| e.into_inner()).pop();
        let idle = idle.or_else(|| {
            self.pristine
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .take()
        });
        if let Some(p) = idle {
            p.set_log(log);
            return Ok(p);
        }
        let (mut process, hello) = open(
            &self.launch,
            self.kind,
            &self.deadlines,
            &self.features,
            log,
        )?;
        let now = (
            &hello.name,
            &hello.version,
            &hello.libraries,
            hello.protocol,
            &hello.capabilities,
        );
        let first = (
            &self.hello.name,
            &self.hello.version,
            &self.hello.libraries,
            self.hello.protocol,
            &self.hello.capabilities,
        );
        if now != first {
            return Err(process.fail(Fault::Identity(format!(
                "this process says {} {} {:?} {:?}, the first said {} {} {:?} {:?}",
                now.0, now.1, now.2, now.4, first.0, first.1, first.2, first.4
            ))));
        }
        Ok(process)
    }

    /// Keeps a process that has run nothing (only `hello` and `check`) for the next
    /// [`Plugin::take`], reused or not: it is as fresh as a new one.
    fn keep_pristine(&self, process: Process) {
        let mut slot = self.pristine.lock().unwrap_or_else(|e| e.into_inner());
        if slot.is_none() {
            *slot = Some(process);
        } else {
            drop(slot);
            self.put_back(process);
        }
    }

    /// Returns a process after a clean `stopped` (or `hello`): kept when reused, else
    /// closed (an unclean exit then is in the log, not an error: nothing is lost).
    pub fn put_back(&self, process: Process) {
        if self.reuse && self.hello.capabilities.reusable {
            self.idle
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .push(process);
        } else {
            // An unclean exit after a complete conversation loses nothing; the log has it.
            let _ = process.close(self.deadlines.stop);
        }
    }

    /// The same, but a failed exit is an error (for a run's own process).
    ///
    /// # Errors
    /// The process does not exit with status 0 within the stop deadline.
    pub fn finish(&self, process: Process) -> Result<(), Failure> {
        if self.reuse && self.hello.capabilities.reusable {
            self.put_back(process);
            Ok(())
        } else {
            process.close(self.deadlines.stop)
        }
    }

    /// The wait for an ordinary reply: the message deadline, or what is left of the run.
    pub fn wait(&self, run: Option<optbench_core::run::Deadline>) -> Wait {
        let message = Wait::of(self.deadlines.message, "message");
        match run {
            Some(d) => {
                let now = std::time::Instant::now();
                let left = d.at.saturating_duration_since(now).as_secs_f64();
                if left < message.seconds {
                    let given = std::time::Duration::try_from_secs_f64(d.seconds).ok();
                    Wait {
                        seconds: left,
                        deadline: "run",
                        limit: d.seconds,
                        since: given.and_then(|g| d.at.checked_sub(g)).unwrap_or(now),
                    }
                } else {
                    message
                }
            }
            None => message,
        }
    }
}

impl Plugin {
    /// Closes the idle processes, each of which must exit with status 0.
    ///
    /// # Errors
    /// The first that does not.
    pub fn close_idle(mut self) -> Result<(), Failure> {
        self.unused()
            .into_iter()
            .try_for_each(|p| p.close(self.deadlines.stop))
    }

    /// The idle and pristine processes, taken out.
    fn unused(&mut self) -> Vec<Process> {
        let mut idle = std::mem::take(self.idle.get_mut().unwrap_or_else(|e| e.into_inner()));
        idle.extend(
            self.pristine
                .get_mut()
                .unwrap_or_else(|e| e.into_inner())
                .take(),
        );
        idle
    }
}

impl Drop for Plugin {
    fn drop(&mut self) {
        for p in self.unused() {
            let _ = p.close(self.deadlines.stop);
        }
    }
}

/// The producer line of a session that ran the `external` plugins (ids): the binary's
/// line (`optbench, optbench 0.1.0, stock plugins`) naming them too, so a report never
/// says "stock plugins" alone of runs made by external ones.
pub fn producer_line(line: &str, external: &[&str]) -> String {
    if external.is_empty() || line.is_empty() {
        return line.to_owned();
    }
    let plural = if external.len() > 1 { "s" } else { "" };
    format!("{line} and external plugin{plural} {}", external.join(", "))
}

/// The plugin's working directory, absolute: `cwd` relative to `base` (the experiment
/// file's folder), or `base` itself; an empty path is the current directory.
pub fn absolute_cwd(base: &Path, cwd: Option<&Path>) -> PathBuf {
    let dir = base.join(cwd.unwrap_or(Path::new("")));
    let dir = if dir.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        dir
    };
    std::path::absolute(&dir).unwrap_or(dir)
}

/// The file `program` runs: itself if it names a path (relative to `cwd`), else the
/// first executable of that name on `PATH`; `None` if there is none.
pub fn resolve_program(program: &str, cwd: &Path) -> Option<PathBuf> {
    use std::os::unix::fs::PermissionsExt;
    let runnable = |p: &Path| {
        p.metadata()
            .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    };
    if program.contains('/') {
        let p = cwd.join(program);
        return runnable(&p).then(|| std::path::absolute(&p).unwrap_or(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join(program))
        .find(|p| runnable(p))
}

/// Spawns `launch` and exchanges `hello` (within the startup deadline), offering
/// `features`.
fn open(
    launch: &Launch,
    kind: Kind,
    deadlines: &Deadlines,
    features: &[String],
    log: Option<PathBuf>,
) -> Result<(Process, Hello), Failure> {
    let mut process = Process::spawn(launch, log)?;
    let wait = Wait::of(deadlines.startup, "startup");
    let request = message::hello(kind.role(), features);
    let reply = process.request("hello", &request, "hello", wait)?;
    let hello: Hello = message::read("hello", reply).map_err(|f| process.fail(f))?;
    message::check_version(&hello).map_err(|f| process.fail(f))?;
    Ok((process, hello))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(features: Option<&[&str]>) -> PluginFile {
        PluginFile {
            features: features.map(|f| f.iter().map(|s| s.to_string()).collect()),
            ..PluginFile::command(Kind::Optimizer, vec!["true".into()])
        }
    }

    #[test]
    fn features_default_to_all_and_an_unknown_one_is_named_with_the_allowed() {
        assert_eq!(
            file(None).offered_features().unwrap(),
            ["packed", "tell_ask"]
        );
        assert!(file(Some(&[])).offered_features().unwrap().is_empty());
        assert_eq!(
            file(Some(&["packed"])).offered_features().unwrap(),
            ["packed"]
        );
        let e = file(Some(&["packed", "zstd"]))
            .offered_features()
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "features: unknown feature \"zstd\" (allowed: packed, tell_ask)"
        );
    }

    fn pairs(given: &[&str]) -> std::result::Result<Value, FormError> {
        let given: Vec<String> = given.iter().map(|s| s.to_string()).collect();
        params_from_pairs(&given).map(Value::Object)
    }

    #[test]
    fn param_pairs_are_json_else_strings() {
        assert_eq!(pairs(&[]).unwrap(), json!({}));
        assert_eq!(
            pairs(&[
                "n=3",
                "x=[1, 2.5]",
                "on=true",
                "quoted=\"a b\"",
                "word=cma",
                "empty=",
                "eq=a=b",
                "n=4",
            ])
            .unwrap(),
            json!({
                "n": 4,
                "x": [1, 2.5],
                "on": true,
                "quoted": "a b",
                "word": "cma",
                "empty": "",
                "eq": "a=b",
            })
        );
    }

    #[test]
    fn a_param_without_equals_sign_is_refused_naming_it() {
        let e = pairs(&["n=3", "sigma"]).unwrap_err().to_string();
        assert_eq!(e, "\"sigma\": write key=value");
    }
}
