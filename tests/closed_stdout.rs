//! A stdout closed at start (`optbench list >&-`) is an error on stderr with exit 1,
//! while a pipe whose reader stopped (`| head`) still ends quietly with exit 0.
#![cfg(target_os = "linux")]

use std::io::Read as _;
use std::process::{Command, Stdio};

const B: &str = env!("CARGO_BIN_EXE_optbench");

/// Runs `optbench list` through `sh` with `redirect` applied to its stdout.
fn list_with(redirect: &str) -> std::process::Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("exec \"$0\" list {redirect}"))
        .arg(B)
        .output()
        .unwrap()
}

#[test]
fn a_closed_stdout_is_an_error_with_exit_1() {
    let out = list_with(">&-");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot write to stdout") && stderr.contains("closed"),
        "{stderr}"
    );
}

#[test]
fn dev_null_is_not_a_closed_stdout() {
    let out = list_with(">/dev/null");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stderr.is_empty());
}

#[test]
fn a_reader_that_stops_still_ends_quietly() {
    let mut child = Command::new(B)
        .arg("list")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader goes before anything is read
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert_eq!(child.wait().unwrap().code(), Some(0), "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
}
