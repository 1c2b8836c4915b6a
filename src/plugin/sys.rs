//! The few POSIX calls the plugin host needs that `std` does not offer: moving the
//! protocol pipes to descriptors 3 and 4 and limiting memory in the child before `exec`,
//! signalling a process group, and seeing that a child exited without reaping it (so its
//! process-group id cannot be reused before the group is killed).
#![allow(unsafe_code)]

use std::io;
use std::os::fd::RawFd;

/// Runs in the child between `fork` and `exec` (so only async-signal-safe calls): puts
/// `requests` on descriptor 3 and `replies` on 4 (without close-on-exec), and sets the
/// address-space limit to `memory` bytes.
pub(super) fn child_setup(requests: RawFd, replies: RawFd, memory: Option<u64>) -> io::Result<()> {
    // SAFETY: fcntl, dup2, close and setrlimit are async-signal-safe and touch only
    // descriptors and limits of this (child) process. Copying to descriptors >= 10 first
    // means neither dup2 below can overwrite the other's source.
    unsafe {
        let a = libc::fcntl(requests, libc::F_DUPFD, 10);
        let b = libc::fcntl(replies, libc::F_DUPFD, 10);
        if a < 0 || b < 0 || libc::dup2(a, 3) < 0 || libc::dup2(b, 4) < 0 {
            return Err(io::Error::last_os_error());
        }
        libc::close(a);
        libc::close(b);
        if let Some(bytes) = memory {
            let limit = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) != 0 {
                return Err(io::Error::last_os_error());
            }
        }
    }
    Ok(())
}

/// Sends `signal` to every process of the group led by `leader` (ignoring a group that is
/// already gone).
pub(super) fn signal_group(leader: u32, signal: i32) {
    let Ok(pgid) = libc::pid_t::try_from(leader) else {
        return;
    };
    // SAFETY: kill has no memory effects; a negative pid addresses the process group.
    unsafe {
        libc::kill(-pgid, signal);
    }
}

/// How a child ended, read without reaping it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Ended {
    /// Exited with this status.
    Code(i32),
    /// Killed by this signal.
    Signal(i32),
}

/// Whether the child `pid` has ended, and how, leaving it a zombie (`WNOWAIT`): its pid,
/// and so its process-group id, stay reserved until [`std::process::Child::wait`] reaps
/// it.
pub(super) fn ended_unreaped(pid: u32) -> Option<Ended> {
    let pid = libc::id_t::try_from(pid).ok()?;
    // SAFETY: waitid writes only into `info`, a zeroed siginfo_t we own.
    unsafe {
        let mut info: libc::siginfo_t = std::mem::zeroed();
        let flags = libc::WEXITED | libc::WNOHANG | libc::WNOWAIT;
        if libc::waitid(libc::P_PID, pid, &mut info, flags) != 0 || info.si_pid() == 0 {
            return None;
        }
        Some(match info.si_code {
            libc::CLD_EXITED => Ended::Code(info.si_status()),
            _ => Ended::Signal(info.si_status()),
        })
    }
}

/// Makes `fd` non-blocking (so a read or write never waits: the host polls instead).
pub(super) fn set_nonblocking(fd: RawFd) -> io::Result<()> {
    // SAFETY: fcntl on a descriptor this process owns; no memory is touched.
    unsafe {
        let flags = libc::fcntl(fd, libc::F_GETFL);
        if flags < 0 || libc::fcntl(fd, libc::F_SETFL, flags | libc::O_NONBLOCK) < 0 {
            return Err(io::Error::last_os_error());
        }
    }
    Ok(())
}

/// Waits up to `millis` for `fd` to be readable (`out` false) or writable (`out` true);
/// whether it is (a hang-up or error counts as ready: the next read or write says which).
pub(super) fn wait_ready(fd: RawFd, out: bool, millis: i32) -> bool {
    let events = if out { libc::POLLOUT } else { libc::POLLIN };
    let mut p = libc::pollfd {
        fd,
        events,
        revents: 0,
    };
    // SAFETY: poll reads and writes only `p`, which lives for the call.
    let n = unsafe { libc::poll(&mut p, 1, millis) };
    n > 0
}

/// Asks for the pipe `fd` to hold `bytes` (Linux; elsewhere, and past the system's
/// maximum, the pipe keeps its size: only speed depends on it).
pub(super) fn grow_pipe(fd: RawFd, bytes: usize) {
    #[cfg(target_os = "linux")]
    {
        let bytes = libc::c_int::try_from(bytes).unwrap_or(libc::c_int::MAX);
        // SAFETY: fcntl on a descriptor this process owns; no memory is touched.
        unsafe {
            libc::fcntl(fd, libc::F_SETPIPE_SZ, bytes);
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = (fd, bytes);
}
