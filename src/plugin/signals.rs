//! SIGINT and SIGTERM reach the plugins: each plugin leads its own process group (so a
//! kill of the group takes its descendants too), which also keeps the terminal's Ctrl-C
//! from reaching it. Once optbench has started a plugin, a first SIGINT or SIGTERM is
//! forwarded as SIGTERM to every plugin group it started and still owns; optbench waits
//! for them up to the longest stop deadline (`deadlines.stop`), kills what is left with
//! SIGKILL and then ends by the signal it got. A second signal meanwhile kills every
//! group at once. No plugin is started, and no run recorded, after the first signal: an
//! interrupted run is run again by `run --resume`.
//!
//! SIGKILL of optbench cannot be caught: its plugins then see end of file on their
//! request channel at their next read and, conforming, exit (`docs/protocol.md` §6); a
//! plugin busy in its library's computation finishes that first.
//!
//! The library prints nothing: what it is doing on a signal reaches the front end as a
//! [`Stopping`] note, handed to the function set with [`on_stopping`] (the CLI writes it
//! to stderr).
#![allow(unsafe_code)]

use std::collections::BTreeMap;
use std::os::fd::{AsRawFd, IntoRawFd};
use std::sync::atomic::{AtomicBool, AtomicI32, Ordering};
use std::sync::{Mutex, Once, OnceLock};
use std::time::{Duration, Instant};

/// What optbench does on a first SIGINT or SIGTERM while plugins run, for the front end
/// to tell the user: `optbench: SIGINT: stopping its plugins (up to 5 s; again to kill
/// them now)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stopping {
    /// The signal: `"SIGINT"` or `"SIGTERM"`.
    pub signal: &'static str,
    /// How long the plugins get to end, in seconds (the longest stop deadline).
    pub seconds: f64,
}

impl std::fmt::Display for Stopping {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "optbench: {}: stopping its plugins (up to {} s; again to kill them now)",
            self.signal, self.seconds
        )
    }
}

/// Where a [`Stopping`] note goes; unset, it is dropped.
static ON_STOPPING: OnceLock<fn(&Stopping)> = OnceLock::new();

/// Hands the [`Stopping`] note to `notify` when a signal stops the plugins (the CLI
/// writes it to stderr). The first call counts; without one, the note is dropped.
pub fn on_stopping(notify: fn(&Stopping)) {
    let _ = ON_STOPPING.set(notify);
}

/// The live plugin groups: leader pid -> its stop deadline in seconds.
static GROUPS: Mutex<BTreeMap<u32, f64>> = Mutex::new(BTreeMap::new());
/// Set at the first signal: no plugin may start after it.
static STOPPING: AtomicBool = AtomicBool::new(false);
/// The write end of the pipe the handler writes each signal's number to.
static PIPE: AtomicI32 = AtomicI32::new(-1);
static INSTALL: Once = Once::new();

/// Once optbench is stopping on a signal, never returns: the calling thread (about to
/// start a plugin, or to record a run its plugin's kill cut short) waits for the end, so
/// that nothing is started or recorded after the signal.
pub fn park_if_stopping() {
    while STOPPING.load(Ordering::SeqCst) {
        std::thread::park_timeout(Duration::from_secs(1));
    }
}

/// Registers the group led by `pid` (a plugin just started) with its stop deadline, and
/// installs the forwarding on the first call.
pub(super) fn register(pid: u32, stop: f64) {
    INSTALL.call_once(install);
    GROUPS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(pid, stop);
}

/// Forgets the group led by `pid` (killed and reaped).
pub(super) fn forget(pid: u32) {
    GROUPS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .remove(&pid);
}

extern "C" fn on_signal(signal: libc::c_int) {
    let fd = PIPE.load(Ordering::SeqCst);
    let byte = u8::try_from(signal).unwrap_or(0);
    // SAFETY: write is async-signal-safe; the buffer is a local byte.
    unsafe {
        libc::write(fd, (&raw const byte).cast(), 1);
    }
}

/// The pipe, the handlers for SIGINT and SIGTERM, and the thread that acts on them.
fn install() {
    let Ok((reader, writer)) = std::io::pipe() else {
        return;
    };
    PIPE.store(writer.into_raw_fd(), Ordering::SeqCst);
    for signal in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: the handler only writes one byte to a pipe (async-signal-safe); the
        // sigaction struct is zeroed and then filled.
        unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as usize;
            action.sa_flags = libc::SA_RESTART;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(signal, &action, std::ptr::null_mut());
        }
    }
    let spawned = std::thread::Builder::new()
        .name("optbench-signals".into())
        .spawn(move || watch(reader));
    if spawned.is_err() {
        // Without the thread, the signals keep their default action.
        for signal in [libc::SIGINT, libc::SIGTERM] {
            // SAFETY: restoring the default disposition.
            unsafe {
                libc::signal(signal, libc::SIG_DFL);
            }
        }
    }
}

/// The next signal number from the pipe, waiting up to `timeout` (`None`: forever).
fn next(reader: &std::io::PipeReader, timeout: Option<Duration>) -> Option<i32> {
    let mut p = libc::pollfd {
        fd: reader.as_raw_fd(),
        events: libc::POLLIN,
        revents: 0,
    };
    let millis = timeout.map_or(-1, |t| {
        i32::try_from(t.as_millis().max(1)).unwrap_or(i32::MAX)
    });
    // SAFETY: poll reads and writes only `p`; read writes one byte into `byte`.
    unsafe {
        if libc::poll(&mut p, 1, millis) <= 0 {
            return None;
        }
        let mut byte = 0u8;
        (libc::read(reader.as_raw_fd(), (&raw mut byte).cast(), 1) == 1).then_some(i32::from(byte))
    }
}

/// Signals every registered group.
fn signal_all(signal: i32) -> usize {
    let groups = GROUPS.lock().unwrap_or_else(|e| e.into_inner());
    for pid in groups.keys() {
        super::sys::signal_group(*pid, signal);
    }
    groups.len()
}

/// Waits for the first signal, forwards it, waits, kills, and ends optbench.
fn watch(reader: std::io::PipeReader) {
    let Some(signal) = next(&reader, None) else {
        return;
    };
    STOPPING.store(true, Ordering::SeqCst);
    let stop = {
        let groups = GROUPS.lock().unwrap_or_else(|e| e.into_inner());
        groups.values().copied().fold(0.0, f64::max)
    };
    if signal_all(libc::SIGTERM) > 0 {
        if let Some(notify) = ON_STOPPING.get() {
            notify(&Stopping {
                signal: name(signal),
                seconds: stop,
            });
        }
        let until = Instant::now() + Duration::try_from_secs_f64(stop).unwrap_or_default();
        loop {
            let left = until.saturating_duration_since(Instant::now());
            if left.is_zero() || GROUPS.lock().unwrap_or_else(|e| e.into_inner()).is_empty() {
                break;
            }
            if next(&reader, Some(left.min(Duration::from_millis(20)))).is_some() {
                break;
            }
        }
    }
    signal_all(libc::SIGKILL);
    // SAFETY: restoring the default disposition and raising the signal ends the process
    // by it, as it would have without the forwarding.
    unsafe {
        libc::signal(signal, libc::SIG_DFL);
        libc::raise(signal);
    }
}

fn name(signal: i32) -> &'static str {
    if signal == libc::SIGINT {
        "SIGINT"
    } else {
        "SIGTERM"
    }
}
