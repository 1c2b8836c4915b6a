//! Writing to stdout and stderr without panics.
//!
//! `println!` and `eprintln!` panic when the stream cannot be written (a closed pipe, a
//! full device). The CLI writes through these functions instead: [`print`] turns a
//! failure into [`Error::Output`], which [`crate::cli::main`] maps to a quiet exit for a
//! broken pipe (the reader stopped reading, as `head` does) and to one line on stderr
//! with a non-zero exit otherwise; [`note`] writes a line to stderr and ignores a failure
//! (there is nowhere left to report it).
//!
//! A stdout closed when the process started (`optbench list >&-`) is an error too, not
//! a silent success: Rust's runtime reopens a closed standard stream on `/dev/null`
//! (read-write) before `main`, so writes to it would succeed and the output vanish.
//! [`print`] recognises that stream (on Linux, from `/proc/self/fd/1`: `/dev/null`
//! opened read-write, which a shell's `>/dev/null` never does) and fails with
//! [`Error::Output`].

use crate::error::{Error, Result};
use std::fmt::Write as _;
use std::io::Write;

/// Writes `text` to stdout and flushes it.
///
/// # Errors
/// [`Error::Output`] if stdout cannot be written.
pub(crate) fn print(text: &str) -> Result<()> {
    if stdout_was_closed() {
        return Err(Error::Output {
            stream: "stdout",
            source: closed(),
        });
    }
    write_to(&mut std::io::stdout().lock(), "stdout", text)
}

/// The error of a write to a closed stdout.
fn closed() -> std::io::Error {
    std::io::Error::other(
        "stdout is closed (Bad file descriptor); redirect it to a file or to /dev/null \
         instead of closing it",
    )
}

/// Whether stdout was closed when the process started (see the module docs); looked up
/// once.
fn stdout_was_closed() -> bool {
    static CLOSED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *CLOSED.get_or_init(|| {
        let target = std::fs::read_link("/proc/self/fd/1");
        let info = std::fs::read_to_string("/proc/self/fdinfo/1");
        match (target, info) {
            (Ok(target), Ok(info)) => is_reopened_null(&target, &info),
            _ => false, // not Linux, or no /proc: nothing to tell
        }
    })
}

/// Whether a descriptor pointing at `target`, described by `fdinfo` (the text of
/// `/proc/self/fdinfo/N`), is the `/dev/null` Rust's runtime opens read-write in place
/// of a closed standard stream.
fn is_reopened_null(target: &std::path::Path, fdinfo: &str) -> bool {
    const O_ACCMODE: u32 = 0o3;
    const O_RDWR: u32 = 0o2;
    let flags = fdinfo
        .lines()
        .find_map(|l| l.strip_prefix("flags:"))
        .and_then(|f| u32::from_str_radix(f.trim(), 8).ok());
    target == std::path::Path::new("/dev/null") && flags.is_some_and(|f| f & O_ACCMODE == O_RDWR)
}

/// Writes `text` to `w` and flushes it; a failure is [`Error::Output`] naming `stream`.
fn write_to(w: &mut impl Write, stream: &'static str, text: &str) -> Result<()> {
    w.write_all(text.as_bytes())
        .and_then(|()| w.flush())
        .map_err(|source| Error::Output { stream, source })
}

/// The longest line [`note`] writes, in bytes: a 10 MB name in an error is cut here.
pub(crate) const MAX_NOTE_LINE: usize = 2000;

/// Writes `line` and a newline to stderr, best effort: a failure is ignored. Each line is
/// cut at [`MAX_NOTE_LINE`] bytes (saying how much was left out), and control characters
/// (a plugin's ANSI escapes) are shown escaped, never sent to the terminal.
pub(crate) fn note(line: &str) {
    let mut text = String::with_capacity(line.len().min(4 * MAX_NOTE_LINE) + 1);
    for (i, l) in line.split('\n').enumerate() {
        if i > 0 {
            text.push('\n');
        }
        text.push_str(&capped(l));
    }
    text.push('\n');
    let _ = write_to(&mut std::io::stderr().lock(), "stderr", &text);
}

/// `line` with control characters escaped, cut at [`MAX_NOTE_LINE`] bytes.
fn capped(line: &str) -> String {
    let mut out = String::new();
    for (at, c) in line.char_indices() {
        if out.len() >= MAX_NOTE_LINE {
            let _ = write!(out, "... ({} more bytes)", line.len() - at);
            break;
        }
        if c.is_control() && c != '\t' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether `e` is a write to a pipe whose reader has gone: the quiet end of a filter.
pub(crate) fn is_broken_pipe(e: &Error) -> bool {
    matches!(e, Error::Output { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A writer that fails every write with `kind`.
    struct Failing(std::io::ErrorKind);

    impl Write for Failing {
        fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
            Err(self.0.into())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn only_a_read_write_dev_null_counts_as_a_closed_stdout() {
        let null = std::path::Path::new("/dev/null");
        let info = |flags: &str| format!("pos:\t0\nflags:\t{flags}\nmnt_id:\t24\n");
        assert!(is_reopened_null(null, &info("0100002")));
        // `>/dev/null` (write-only), a terminal, a file opened read-write.
        assert!(!is_reopened_null(null, &info("0100001")));
        assert!(!is_reopened_null(
            std::path::Path::new("/dev/pts/0"),
            &info("0100002")
        ));
        assert!(!is_reopened_null(
            std::path::Path::new("/tmp/x"),
            &info("02")
        ));
        assert!(!is_reopened_null(null, "garbage"));
        let e = Error::Output {
            stream: "stdout",
            source: closed(),
        };
        assert!(!is_broken_pipe(&e));
        assert!(e.to_string().contains("stdout is closed"), "{e}");
    }

    #[test]
    fn an_error_line_is_capped_and_its_escapes_shown() {
        let long = "x".repeat(10_000_000);
        let line = capped(&format!("error: `{long}`"));
        assert!(line.len() < MAX_NOTE_LINE + 40, "{}", line.len());
        // 8 + 10^7 + 1 bytes, of which MAX_NOTE_LINE are shown.
        assert!(line.ends_with(&format!("... ({} more bytes)", 10_000_009 - MAX_NOTE_LINE)));
        assert_eq!(capped("a\u{1b}[31mred"), "a\\u{1b}[31mred");
    }

    #[test]
    fn a_broken_pipe_is_told_apart_from_a_full_device() {
        let pipe = write_to(&mut Failing(std::io::ErrorKind::BrokenPipe), "stdout", "x");
        assert!(is_broken_pipe(&pipe.unwrap_err()));
        let full = write_to(&mut Failing(std::io::ErrorKind::StorageFull), "stdout", "x");
        let e = full.unwrap_err();
        assert!(!is_broken_pipe(&e));
        assert!(e.to_string().starts_with("cannot write to stdout: "), "{e}");
    }
}
