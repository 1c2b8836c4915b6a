//! One plugin process: spawned as a process-group leader with the protocol on descriptors
//! 3 and 4, its stdout and stderr captured into a log, every request answered within a
//! deadline or the whole group killed.

use super::fault::{Failure, Fault};
use super::sys::{self, Ended};
use serde_json::Value;
use std::collections::{BTreeMap, VecDeque};
use std::fs::File;
use std::io::{Read, Write};
use std::os::fd::AsRawFd;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// The longest protocol line read (a longer one is a protocol fault).
pub const MAX_LINE: usize = 64 << 20;

/// The most read from the reply channel at once (the size its pipe is given).
const READ_CHUNK: usize = 1 << 20;

/// How long a process has between SIGTERM and SIGKILL.
const GRACE: Duration = Duration::from_secs(2);

/// The most of the plugin's output kept for error messages, in bytes.
const TAIL_BYTES: usize = 4096;

/// The environment every plugin gets (besides the protocol descriptors): no hash
/// randomisation, one thread per numerical library, so runs reproduce.
pub const DETERMINISM_ENV: [(&str, &str); 5] = [
    ("PYTHONHASHSEED", "0"),
    ("OMP_NUM_THREADS", "1"),
    ("MKL_NUM_THREADS", "1"),
    ("OPENBLAS_NUM_THREADS", "1"),
    ("PYTHONUNBUFFERED", "1"),
];

/// How to start a plugin.
#[derive(Debug, Clone, PartialEq)]
pub struct Launch {
    /// The program and its arguments (the program found on `PATH` unless it has a `/`,
    /// then relative to `cwd`).
    pub command: Vec<String>,
    /// Its working directory.
    pub cwd: PathBuf,
    /// Variables added to optbench's environment.
    pub env: BTreeMap<String, String>,
    /// Its address-space limit in bytes (`RLIMIT_AS`), if any.
    pub memory: Option<u64>,
    /// The most bytes of its output kept per log file.
    pub max_log: u64,
    /// Its stop deadline in seconds (how long it has to exit when optbench is stopped by
    /// a signal, see [`super::signals`]).
    pub stop: f64,
}

/// How long to wait for one reply, and which deadline that is.
#[derive(Debug, Clone, Copy)]
pub struct Wait {
    /// Seconds from now.
    pub seconds: f64,
    /// `startup`, `message` or `run`.
    pub deadline: &'static str,
    /// The deadline's limit in seconds (for `run`, the whole run's; else `seconds`).
    pub limit: f64,
    /// When the deadline's clock started (for `run`, the run's start; else now).
    pub since: Instant,
}

impl Wait {
    /// A wait of `seconds` from now for the deadline named `deadline`.
    pub fn of(seconds: f64, deadline: &'static str) -> Wait {
        Wait {
            seconds,
            deadline,
            limit: seconds,
            since: Instant::now(),
        }
    }

    /// The fault of a reply to `phase` that did not come within this wait.
    fn missed(&self, phase: &str) -> Fault {
        Fault::Timeout {
            phase: phase.to_owned(),
            seconds: self.limit,
            elapsed: self.since.elapsed().as_secs_f64(),
            deadline: self.deadline,
        }
    }
}

/// A line from the plugin's reply channel.
enum Line {
    Text(Vec<u8>),
    TooLong,
    Eof,
    Failed(String),
}

/// What the plugin printed: the current log file (opened at the first byte) and a tail.
#[derive(Default)]
struct Log {
    state: Mutex<LogState>,
    done: Condvar,
}

#[derive(Default)]
struct LogState {
    path: Option<PathBuf>,
    file: Option<File>,
    tail: VecDeque<u8>,
    eof: bool,
    /// The cap of one log file, in bytes.
    max: u64,
    /// Bytes offered to the current log file, kept or not.
    written: u64,
}

impl LogState {
    /// Bytes the current log file dropped past its cap.
    fn dropped(&self) -> u64 {
        self.written.saturating_sub(self.max)
    }
}

impl Log {
    fn write(&self, bytes: &[u8]) {
        let mut s = self.state.lock().unwrap_or_else(|e| e.into_inner());
        if s.file.is_none()
            && let Some(path) = s.path.clone()
        {
            s.file = optbench_store::io::append_file(&path).ok();
        }
        let room = s.max.saturating_sub(s.written);
        let keep = bytes.len().min(usize::try_from(room).unwrap_or(usize::MAX));
        let cut = keep < bytes.len() && s.written <= s.max;
        s.written += bytes.len() as u64;
        let max = s.max;
        if let Some(f) = s.file.as_mut() {
            let _ = f.write_all(&bytes[..keep]);
            if cut {
                let mark = format!(
                    "\n[optbench: this log reached its cap of {} (`max_log`); the rest of \
                     the plugin's output is dropped]\n",
                    optbench_core::limits::Bytes(max)
                );
                let _ = f.write_all(mark.as_bytes());
            }
        }
        s.tail.extend(bytes);
        let excess = s.tail.len().saturating_sub(TAIL_BYTES);
        s.tail.drain(..excess);
    }

    fn finish(&self) {
        self.state.lock().unwrap_or_else(|e| e.into_inner()).eof = true;
        self.done.notify_all();
    }
}

/// A running plugin. Dropping it kills its process group.
pub struct Process {
    child: Child,
    /// Our end of the child's descriptor 3 (non-blocking); `None` once closed.
    requests: Option<std::io::PipeWriter>,
    /// Our end of the child's descriptor 4 (non-blocking).
    replies: std::io::PipeReader,
    /// Bytes read from `replies` and not yet returned as lines.
    pending: Vec<u8>,
    /// The buffer each read of `replies` goes through.
    chunk: Box<[u8]>,
    /// Set once `replies` reached end of file or failed.
    ended: Option<Line>,
    log: Arc<Log>,
    reaped: bool,
    /// Its address-space limit, named in the fault of a process that died.
    memory: Option<u64>,
}

impl std::fmt::Debug for Process {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Process")
            .field("pid", &self.child.id())
            .finish_non_exhaustive()
    }
}

impl Process {
    /// Starts `launch` with the protocol on descriptors 3 (requests) and 4 (replies), its
    /// stdout and stderr into `log` (a file created at the plugin's first byte of output).
    ///
    /// # Errors
    /// [`Fault::Spawn`]: no such program, no pipes.
    pub fn spawn(launch: &Launch, log: Option<PathBuf>) -> Result<Process, Failure> {
        super::signals::park_if_stopping();
        let fail = |m: String| Fault::Spawn(m).with_log(String::new(), None);
        let (program, args) = launch
            .command
            .split_first()
            .ok_or_else(|| fail("the command is empty".into()))?;
        let pipe = || std::io::pipe().map_err(|e| fail(format!("no pipe: {e}")));
        let (req_r, req_w) = pipe()?;
        let (rep_r, rep_w) = pipe()?;
        let (log_r, log_w) = pipe()?;
        let log_w2 = log_w
            .try_clone()
            .map_err(|e| fail(format!("no pipe: {e}")))?;
        let mut cmd = Command::new(program);
        cmd.args(args)
            .current_dir(&launch.cwd)
            .envs(DETERMINISM_ENV)
            .envs(&launch.env)
            .env("OPTBENCH_PROTOCOL_IN", "3")
            .env("OPTBENCH_PROTOCOL_OUT", "4")
            .stdin(Stdio::null())
            .stdout(log_w)
            .stderr(log_w2)
            .process_group(0);
        let (rfd, wfd, memory) = (req_r.as_raw_fd(), rep_w.as_raw_fd(), launch.memory);
        // SAFETY: the closure only calls async-signal-safe functions (see `sys`).
        #[allow(unsafe_code)]
        unsafe {
            cmd.pre_exec(move || sys::child_setup(rfd, wfd, memory));
        }
        let child = cmd.spawn().map_err(|e| {
            fail(format!(
                "cannot start `{program}` (in {}): {e}",
                launch.cwd.display()
            ))
        })?;
        super::signals::register(child.id(), launch.stop);
        // Close the parent's copies of the child's ends, so end of file is seen.
        drop(cmd);
        drop(req_r);
        drop(rep_w);

        let sink = Arc::new(Log::default());
        {
            let mut s = sink.state.lock().unwrap_or_else(|e| e.into_inner());
            s.path = log;
            s.max = launch.max_log;
        }
        let log_sink = sink.clone();
        std::thread::spawn(move || {
            let mut r = log_r;
            let mut buf = [0u8; 8192];
            while let Ok(n @ 1..) = r.read(&mut buf) {
                log_sink.write(&buf[..n]);
            }
            log_sink.finish();
        });
        let nonblocking = |fd| {
            sys::set_nonblocking(fd)
                .map_err(|e| Fault::Spawn(format!("no pipe: {e}")).with_log(String::new(), None))
        };
        nonblocking(req_w.as_raw_fd())?;
        nonblocking(rep_r.as_raw_fd())?;
        // A larger reply pipe: fewer reads (and wake-ups) for a long line.
        sys::grow_pipe(rep_r.as_raw_fd(), READ_CHUNK);
        Ok(Process {
            child,
            requests: Some(req_w),
            replies: rep_r,
            pending: Vec::new(),
            chunk: vec![0; READ_CHUNK].into_boxed_slice(),
            ended: None,
            log: sink,
            reaped: false,
            memory: launch.memory,
        })
    }

    /// Where the plugin's output goes from now on (a new file at its first byte); the
    /// tail starts afresh.
    pub fn set_log(&self, path: Option<PathBuf>) {
        let mut s = self.log.state.lock().unwrap_or_else(|e| e.into_inner());
        s.path = path;
        s.file = None;
        s.written = 0;
        s.tail.clear();
    }

    /// If the current log was cut at its cap: a note saying so, for the run's record.
    pub fn log_note(&self) -> Option<String> {
        let s = self.log.state.lock().unwrap_or_else(|e| e.into_inner());
        let dropped = s.dropped();
        (dropped > 0).then(|| {
            format!(
                "log truncated: the plugin printed {} bytes, the log keeps the first {} \
                 (`max_log`)",
                s.written, s.max
            )
        })
    }

    /// Sends `message` (for the `phase` it is named in faults) and waits for a reply of
    /// type `expect` within `wait`.
    ///
    /// # Errors
    /// Any fault (timeout, end of file, not JSON, an `error` reply, another type); the
    /// process group is then killed.
    pub fn request(
        &mut self,
        phase: &str,
        message: &Value,
        expect: &str,
        wait: Wait,
    ) -> Result<Value, Failure> {
        self.exchange(phase, message, expect, wait)
            .map_err(|fault| self.fail(fault))
    }

    fn exchange(
        &mut self,
        phase: &str,
        message: &Value,
        expect: &str,
        wait: Wait,
    ) -> Result<Value, Fault> {
        let mut line = message.to_string().into_bytes();
        line.push(b'\n');
        let until = Instant::now().checked_add(
            Duration::try_from_secs_f64(wait.seconds.max(0.0)).unwrap_or(Duration::MAX),
        );
        if !self.send(&line, until) {
            return Err(wait.missed(phase));
        }
        let bytes = match self.receive(until) {
            Some(Line::Text(bytes)) => bytes,
            Some(Line::TooLong) => {
                return Err(Fault::protocol(
                    phase,
                    format!("a reply line longer than {} MiB", MAX_LINE >> 20),
                ));
            }
            Some(Line::Failed(e)) => return Err(Fault::protocol(phase, e)),
            Some(Line::Eof) => {
                return Err(self.ended_fault(phase));
            }
            None => return Err(wait.missed(phase)),
        };
        let value: Value = serde_json::from_slice(&bytes)
            .map_err(|e| Fault::protocol(phase, format!("not JSON ({e}): {}", excerpt(&bytes))))?;
        let kind = value.get("type").and_then(Value::as_str).ok_or_else(|| {
            Fault::protocol(
                phase,
                format!("not an object with a \"type\": {}", excerpt(&bytes)),
            )
        })?;
        if kind == "error" {
            let text = |k: &str| {
                value
                    .get(k)
                    .and_then(Value::as_str)
                    .unwrap_or("(none given)")
                    .to_owned()
            };
            return Err(Fault::Plugin {
                kind: text("kind"),
                message: text("message"),
            });
        }
        if kind != expect {
            return Err(Fault::protocol(
                phase,
                format!("expected a reply of type `{expect}`, got `{kind}`"),
            ));
        }
        Ok(value)
    }

    /// Writes `line` before `until`; false if the plugin did not take it in time. A
    /// plugin that is gone (a broken pipe) takes it: the reply side then tells how it died.
    fn send(&mut self, mut line: &[u8], until: Option<Instant>) -> bool {
        let Some(w) = self.requests.as_mut() else {
            return true;
        };
        while !line.is_empty() {
            match w.write(line) {
                Ok(n) => line = &line[n..],
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    let left = until.map_or(Duration::from_millis(50), |u| {
                        u.saturating_duration_since(Instant::now())
                    });
                    if left.is_zero() {
                        return false;
                    }
                    sys::wait_ready(
                        w.as_raw_fd(),
                        true,
                        millis(left.min(Duration::from_millis(50))),
                    );
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(_) => return true,
            }
        }
        true
    }

    /// The next reply line before `until` (`None`: the deadline passed), in time linear in
    /// its length: each byte is searched for the newline once, the deadline is checked
    /// after every read (a plugin that keeps writing cannot outlive it), and a line
    /// longer than [`MAX_LINE`] is refused as soon as it is. The plugin's exit is watched
    /// meanwhile: one that exits while a descendant still holds its reply channel open
    /// would otherwise look like a hang until the deadline.
    fn receive(&mut self, until: Option<Instant>) -> Option<Line> {
        let mut slice = Duration::from_millis(1);
        // `pending[..scanned]` holds no newline.
        let mut scanned = 0;
        loop {
            if let Some(i) = memchr(&self.pending[scanned..]) {
                let end = scanned + i;
                let rest = self.pending.split_off(end + 1);
                let mut line = std::mem::replace(&mut self.pending, rest);
                line.pop();
                return Some(Line::Text(line));
            }
            scanned = self.pending.len();
            if self.pending.len() > MAX_LINE {
                return Some(Line::TooLong);
            }
            if let Some(end) = self.ended.take() {
                return Some(match end {
                    Line::Eof if !self.pending.is_empty() => {
                        self.ended = Some(Line::Eof);
                        Line::Text(std::mem::take(&mut self.pending))
                    }
                    other => other,
                });
            }
            let left = until.map_or(Duration::MAX, |u| {
                u.saturating_duration_since(Instant::now())
            });
            if left.is_zero() {
                return None;
            }
            match self.replies.read(&mut self.chunk) {
                Ok(0) => self.ended = Some(Line::Eof),
                Ok(n) => {
                    self.pending.extend_from_slice(&self.chunk[..n]);
                    slice = Duration::from_millis(1);
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    if !sys::wait_ready(self.replies.as_raw_fd(), false, millis(slice.min(left)))
                        && sys::ended_unreaped(self.child.id()).is_some()
                    {
                        // One more look: a reply written just before the exit counts.
                        if !sys::wait_ready(self.replies.as_raw_fd(), false, 20) {
                            return Some(Line::Eof);
                        }
                    }
                    slice = (slice * 2).min(Duration::from_millis(50));
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => self.ended = Some(Line::Failed(format!("reading the reply: {e}"))),
            }
        }
    }

    /// The fault of a plugin whose channel ended: how it exited, if it did within a
    /// second, else that it closed the channel and kept running.
    fn ended_fault(&mut self, phase: &str) -> Fault {
        let until = Instant::now() + Duration::from_secs(1);
        loop {
            match sys::ended_unreaped(self.child.id()) {
                Some(Ended::Code(code)) => {
                    return Fault::Exited {
                        phase: phase.to_owned(),
                        code,
                    };
                }
                Some(Ended::Signal(signal)) => {
                    return Fault::Signal {
                        phase: phase.to_owned(),
                        signal,
                    };
                }
                None if Instant::now() >= until => {
                    return Fault::Closed {
                        phase: phase.to_owned(),
                    };
                }
                None => std::thread::sleep(Duration::from_millis(5)),
            }
        }
    }

    /// Kills the group, then pairs `fault` with what the plugin printed.
    pub fn fail(&mut self, fault: Fault) -> Failure {
        self.kill();
        let (mut tail, path) = self.tail(Duration::from_millis(300));
        if let (Fault::Exited { .. } | Fault::Signal { .. }, Some(bytes)) = (&fault, self.memory) {
            let limit = optbench_core::limits::Bytes(bytes);
            let note = format!("(optbench: it ran under a memory limit of {limit}, `memory`)");
            tail = if tail.trim().is_empty() {
                note
            } else {
                format!("{tail}\n{note}")
            };
        }
        fault.with_log(tail, path.as_deref())
    }

    /// The last lines the plugin printed (waiting up to `settle` for its output to end)
    /// and the log file, if one was written.
    fn tail(&self, settle: Duration) -> (String, Option<PathBuf>) {
        let s = self.log.state.lock().unwrap_or_else(|e| e.into_inner());
        let (s, _) = self
            .log
            .done
            .wait_timeout_while(s, settle, |s| !s.eof)
            .unwrap_or_else(|e| e.into_inner());
        let bytes: Vec<u8> = s.tail.iter().copied().collect();
        let text = String::from_utf8_lossy(&bytes);
        let lines: Vec<&str> = text.lines().collect();
        let tail = lines[lines.len().saturating_sub(12)..].join("\n");
        (tail, s.file.as_ref().and(s.path.clone()))
    }

    /// Ends the conversation cleanly: closes descriptor 3 and waits up to `seconds` for
    /// the plugin to exit with status 0; anything left of its group is then killed.
    ///
    /// # Errors
    /// It did not exit in time, or exited with another status.
    pub fn close(mut self, seconds: f64) -> Result<(), Failure> {
        self.requests = None;
        let started = Instant::now();
        let until = started + Duration::try_from_secs_f64(seconds).unwrap_or(GRACE);
        let ended = loop {
            if let Some(e) = sys::ended_unreaped(self.child.id()) {
                break Some(e);
            }
            if Instant::now() >= until {
                break None;
            }
            std::thread::sleep(Duration::from_millis(2));
        };
        match ended {
            Some(Ended::Code(0)) => {
                self.kill();
                Ok(())
            }
            Some(Ended::Code(code)) => Err(self.fail(Fault::Exited {
                phase: "close".into(),
                code,
            })),
            Some(Ended::Signal(signal)) => Err(self.fail(Fault::Signal {
                phase: "close".into(),
                signal,
            })),
            None => {
                let mut wait = Wait::of(seconds, "stop");
                wait.since = started;
                Err(self.fail(wait.missed("close")))
            }
        }
    }

    /// SIGTERM to the group, up to 2 s for the leader to end, SIGKILL to the group
    /// (whatever else of it is left), then reaps the leader. The leader is reaped last, so
    /// the group's id cannot be reused by another process while it is signalled.
    pub fn kill(&mut self) {
        if self.reaped {
            return;
        }
        self.requests = None;
        let pid = self.child.id();
        if sys::ended_unreaped(pid).is_none() {
            sys::signal_group(pid, libc::SIGTERM);
            let until = Instant::now() + GRACE;
            while sys::ended_unreaped(pid).is_none() && Instant::now() < until {
                std::thread::sleep(Duration::from_millis(5));
            }
        }
        sys::signal_group(pid, libc::SIGKILL);
        let _ = self.child.wait();
        self.reaped = true;
        super::signals::forget(pid);
    }

    /// The process id (also its process-group id).
    pub fn pid(&self) -> u32 {
        self.child.id()
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        self.kill();
    }
}

/// `d` in whole milliseconds for poll (at least 1, at most `i32::MAX`).
fn millis(d: Duration) -> i32 {
    i32::try_from(d.as_millis().max(1)).unwrap_or(i32::MAX)
}

/// The index of the first newline in `bytes`.
fn memchr(bytes: &[u8]) -> Option<usize> {
    bytes.iter().position(|&b| b == b'\n')
}

/// The start of a reply, for an error message.
fn excerpt(bytes: &[u8]) -> String {
    let text = String::from_utf8_lossy(&bytes[..bytes.len().min(120)]).into_owned();
    if bytes.len() > 120 {
        format!("{text:?}...")
    } else {
        format!("{text:?}")
    }
}

/// The log file of one run of a plugin: `<out>/plugins/<run>.log`
/// ([`optbench_store::layout::ResultsDir::logs`]) with every character
/// that is not a letter, digit, `.`, `_` or `-` in the run's name replaced by `_`.
pub fn log_path(out: &Path, run: &str) -> PathBuf {
    let name: String = run
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    optbench_store::layout::ResultsDir::new(out)
        .logs()
        .join(format!("{name}.log"))
}
