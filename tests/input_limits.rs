//! Inputs beyond what optbench can hold are refused up front, with a message naming the
//! file or argument, the key and what is allowed, and without a panic, an abort or a
//! run that does not end: suite ranges, box bounds, integer parameters, tracking
//! substeps and non-UTF-8 paths.

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const B: &str = env!("CARGO_BIN_EXE_optbench");

/// Runs the binary in `dir` with `args`; it must end within 20 s.
fn optbench(dir: &Path, args: &[&std::ffi::OsStr]) -> (Output, String) {
    let started = Instant::now();
    let out = Command::new(B)
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        started.elapsed() < Duration::from_secs(20),
        "{args:?} took too long"
    );
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (out, stderr)
}

fn os(args: &[&str]) -> Vec<std::ffi::OsString> {
    args.iter().map(Into::into).collect()
}

/// Writes `file` in `dir` and runs `optbench run file --out out`.
fn run_file(dir: &Path, file: &str, text: &str) -> (Output, String) {
    std::fs::write(dir.join(file), text).unwrap();
    let args = os(&["run", file, "--out", "out"]);
    optbench(dir, &args.iter().map(|a| a.as_os_str()).collect::<Vec<_>>())
}

const HEAD: &str = "name = \"x\"\nseed = 1\nrepetitions = 1\n[budget]\nevaluations = 10\n\
                    [[optimizers]]\nid = \"random\"\n";

#[test]
fn huge_suite_ranges_are_refused_before_they_are_expanded() {
    for range in ["1-18446744073709551615", "1-4000000000"] {
        let dir = tempfile::tempdir().unwrap();
        let text = format!(
            "{HEAD}[[suites]]\nid = \"bbob\"\nfunctions = \"1\"\ndimensions = [2]\n\
             instances = \"{range}\"\n"
        );
        let (out, stderr) = run_file(dir.path(), "suite.toml", &text);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains("suite.toml: suites[0]: instances: "),
            "{stderr}"
        );
        assert!(stderr.contains("at most 1000000"), "{stderr}");
        assert!(!dir.path().join("out").exists());
    }
}

#[test]
fn bounds_whose_width_overflows_are_refused_naming_the_variable() {
    let dir = tempfile::tempdir().unwrap();
    let text = format!(
        "{HEAD}[[problems]]\nid = \"sphere\"\ndim = 2\nlower = [0.0, -1.7e308]\n\
         upper = [1.0, 1.7e308]\n"
    );
    let (out, stderr) = run_file(dir.path(), "box.toml", &text);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("box.toml: problems[0]: "), "{stderr}");
    assert!(
        stderr.contains("variable 1") && stderr.contains("overflows"),
        "{stderr}"
    );
}

#[test]
fn too_large_integer_parameters_name_the_key_and_the_label() {
    let dir = tempfile::tempdir().unwrap();
    for (problem, optimizer, key) in [
        ("sphere", "ga?pop_size=9223372036854775808", "pop_size"),
        ("sphere?dim=18446744073709551615", "random", "dim"),
        ("sphere?dim=18446744073709551616", "random", "dim"),
        ("bbob?instance=4294967296", "random", "instance"),
    ] {
        let args = os(&[
            "run",
            "--problem",
            problem,
            "--optimizer",
            optimizer,
            "--reps",
            "1",
            "--evals",
            "10",
            "--out",
            "out",
        ]);
        let (out, stderr) = optbench(
            dir.path(),
            &args.iter().map(|a| a.as_os_str()).collect::<Vec<_>>(),
        );
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        let label = if key == "pop_size" {
            optimizer
        } else {
            problem
        };
        assert!(stderr.contains(&format!("`{key}`")), "{stderr}");
        assert!(
            stderr.contains(label.split('=').next().unwrap()),
            "{stderr}"
        );
    }
    // In a file: the line and its key.
    let text = format!("{HEAD}[[problems]]\nid = \"sphere\"\ndim = 18446744073709551615\n");
    let (out, stderr) = run_file(dir.path(), "big.toml", &text);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("big.toml: line 10: ") && stderr.contains("`dim`"),
        "{stderr}"
    );
}

#[test]
fn tracking_substeps_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = "name = \"big\"\nstart = [0.01, 0.01]\ngoal = [0.038, 0.084]\n\
                    [bounds]\nx = [0.0, 0.1]\ny = [0.0, 0.1]\n\
                    [tracking]\nsubsteps = 1000000000\n";
    std::fs::write(dir.path().join("big.toml"), scenario).unwrap();
    let args = os(&[
        "track",
        "path?scenario=big.toml",
        "--at",
        "0.02,0.03,0.03,0.05,0.035,0.07",
    ]);
    let (out, stderr) = optbench(
        dir.path(),
        &args.iter().map(|a| a.as_os_str()).collect::<Vec<_>>(),
    );
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("tracking.substeps = 1000000000"),
        "{stderr}"
    );
    assert!(stderr.contains("from 1 to 1000"), "{stderr}");
}

#[cfg(unix)]
#[test]
fn non_utf8_paths_are_refused_naming_the_argument() {
    use std::os::unix::ffi::OsStrExt as _;
    let dir = tempfile::tempdir().unwrap();
    let bad = std::ffi::OsStr::from_bytes(b"out\xff");
    let text = format!("{HEAD}[[problems]]\nid = \"sphere\"\n");
    std::fs::write(dir.path().join(bad), &text).unwrap();
    std::fs::write(dir.path().join("ok.toml"), &text).unwrap();
    let cases: [(Vec<&std::ffi::OsStr>, &str); 3] = [
        (
            vec!["run".as_ref(), bad, "--out".as_ref(), "o".as_ref()],
            "[FILE]",
        ),
        (
            vec!["run".as_ref(), "ok.toml".as_ref(), "--out".as_ref(), bad],
            "--out",
        ),
        (vec!["report".as_ref(), bad], "<DIR>"),
    ];
    for (args, name) in cases {
        let (out, stderr) = optbench(dir.path(), &args);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(
            stderr.contains(name) && stderr.contains("not valid UTF-8"),
            "{stderr}"
        );
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    // Nothing was created: no output directory holding only a lock.
    let mut names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(names, ["ok.toml".as_ref(), bad]);
}
