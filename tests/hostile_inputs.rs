//! Hostile inputs, first round: one test per kind of failure a hostile user measured
//! (the comment above each says what the release binary did before), each checking the
//! fixed behaviour. The
//! stream tests run the real binary with its stdout or stderr closed or on /dev/full.

mod common;
use common::*;
use std::path::Path;
use std::process::{Command, Output, Stdio};

const GOOD: &str = r#"
seed = 1
repetitions = 2
[budget]
evaluations = 60
[[problems]]
id = "sphere"
dim = 2
[[optimizers]]
id = "random"
"#;

/// A writer end whose reader is already gone: writing to it fails with EPIPE.
fn closed_pipe() -> Stdio {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    Stdio::from(writer)
}

fn dev_full() -> Stdio {
    Stdio::from(
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap(),
    )
}

fn with_streams(args: &[&str], stdout: Stdio, stderr: Stdio) -> std::process::ExitStatus {
    Command::new(BIN)
        .args(args)
        .stdout(stdout)
        .stderr(stderr)
        .status()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The one error line of a failed command (exit 1, no panic).
fn error_line(o: &Output) -> String {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert_eq!(e.trim_end().lines().count(), 1, "not one line: {e}");
    assert!(!e.contains("panicked"), "{e}");
    e
}

fn run_file(dir: &Path, text: &str, extra: &[&str]) -> Output {
    let file = experiment(dir, "x.toml", text);
    let out = dir.join("o");
    let mut args = vec![
        "run",
        file.as_str(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    optbench(&args)
}

// Before: `list | true` and `eval > /dev/full` exit 101 ("failed printing to stdout");
//    `run 2>/dev/full` panics after the runs, before the report.
#[test]
fn closed_or_full_output_never_panics_and_never_costs_the_report() {
    assert_eq!(
        with_streams(&["list"], closed_pipe(), Stdio::null()).code(),
        Some(0)
    );
    let o = Command::new(BIN)
        .args(["eval", "sphere?dim=2", "--at=1,1"])
        .stdout(dev_full())
        .output()
        .unwrap();
    let e = error_line(&o);
    assert!(e.contains("cannot write to stdout"), "{e}");

    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "x.toml", GOOD);
    for (i, (out, err)) in [(Stdio::null(), dev_full()), (closed_pipe(), closed_pipe())]
        .into_iter()
        .enumerate()
    {
        let o = dir.path().join(format!("o{i}"));
        let status = with_streams(&["run", &file, "--out", o.to_str().unwrap()], out, err);
        assert_eq!(status.code(), Some(0), "case {i}");
        let report = std::fs::read_to_string(o.join("report.md")).unwrap();
        assert!(report.contains("random"), "case {i}");
    }
}

// Before: these end in "memory allocation of N bytes failed" (exit 134) or run for ever.
#[test]
fn impossible_sizes_are_refused_up_front_naming_key_and_range() {
    for (optimizer, key) in [
        (
            "random?batch=1000000000000",
            "`batch` = 1000000000000: an integer from 1 to 100000",
        ),
        (
            "ga?pop_size=1000000000",
            "`pop_size` = 1000000000: an integer from 2 to 100000",
        ),
        (
            "coa?eggs_max=1000000000&eggs_min=1",
            "`eggs_max` = 1000000000",
        ),
        (
            "coa?n_max=1000000000&n_init=1000000000",
            "`n_init` = 1000000000: an integer from 1 to 100000",
        ),
        ("coa?n_max=20000&eggs_max=10", "n_max × eggs_max"),
        (
            "de?popsize=1000000000",
            "`popsize` = 1000000000: an integer from 1 to 1000",
        ),
        (
            "pso?swarm=1000000000",
            "`swarm` = 1000000000: an integer from 2 to 100000",
        ),
        (
            "cmaes?popsize=1000000000",
            "`popsize` = 1000000000: an integer from 2 to 100000",
        ),
        (
            "cuckoo_search?nests=1000000000",
            "`nests` = 1000000000: an integer from 2 to 100000",
        ),
    ] {
        let o = optbench(&[
            "run",
            "--problem",
            "sphere?dim=2",
            "--optimizer",
            optimizer,
            "--reps",
            "1",
            "--evals",
            "10",
            "--quiet",
            "--out",
            "/nonexistent/never-written",
        ]);
        let e = error_line(&o);
        assert!(e.contains(key), "{optimizer}: {e}");
    }
    let dir = tempfile::tempdir().unwrap();
    let o = run_file(
        dir.path(),
        &GOOD.replace("repetitions = 2", "repetitions = 4294967295"),
        &[],
    );
    let e = error_line(&o);
    assert!(
        e.contains("repetitions = 4294967295: must be from 1 to 100000"),
        "{e}"
    );
}

// Before: `--threads 100000` for 2 runs spawned over 1,500 threads and never finished.
#[test]
fn threads_are_clamped_to_the_runs_with_a_note() {
    let dir = tempfile::tempdir().unwrap();
    let o = run_file(dir.path(), GOOD, &["--threads", "100000"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // One note, naming what was asked and why: not "clamped to 256", then "256 to 2".
    let err = stderr(&o);
    let notes: Vec<&str> = err.lines().filter(|l| l.contains("clamped")).collect();
    assert_eq!(
        notes,
        ["note: --threads 100000 clamped to 2 (the experiment has 2 runs)"],
        "{err}"
    );
}

// Before: `--at -1.5,0.3` is refused ("unexpected argument '-1'").
#[test]
fn negative_numbers_work_in_at_for_eval_and_track() {
    let o = optbench(&["eval", "sphere?dim=2", "--at", "-1.5,0.3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // 1.5^2 + 0.3^2 = 2.34, within the rounding of the sum.
    let f: f64 = String::from_utf8_lossy(&o.stdout).trim().parse().unwrap();
    assert!((f - 2.34).abs() < 1e-12, "{f}");
    let o = optbench(&["eval", "sphere?dim=2", "--at", " -1.5 , -0.3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    // track reads the point and a negative --phi-d: a verdict (exit 3), not a usage error.
    let o = optbench(&[
        "track",
        "path@s1",
        "--at",
        "-0.5,0.3,0.9,-0.9,0.5,0.5",
        "--phi-d",
        "-0.5",
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("FAILED"));
}

// Before: `phi_d = nan` becomes the default; `dim=2&dim=3` takes the last; a 3-element
//    `start` is accepted with the extra value dropped.
#[test]
fn non_finite_duplicate_and_wrong_length_values_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let text = GOOD.replace("id = \"sphere\"\ndim = 2", "id = \"path@s1\"\nphi_d = nan");
    let e = error_line(&run_file(dir.path(), &text, &[]));
    assert!(
        e.contains("x.toml") && e.contains("problems[0].phi_d = NaN: a finite number"),
        "{e}"
    );
    for phi in ["nan", "inf", "-inf"] {
        let o = optbench(&[
            "track",
            "path@s1",
            "--at=0.02,0.03,0.04,0.05,0.06,0.07",
            "--phi-d",
            phi,
        ]);
        assert_eq!(o.status.code(), Some(2), "{phi}: {}", stderr(&o));
        assert!(stderr(&o).contains("not a finite number"), "{}", stderr(&o));
    }
    let e = error_line(&optbench(&[
        "eval",
        "path@s1?phi_d=inf",
        "--at=0.02,0.03,0.04,0.05,0.06,0.07",
    ]));
    assert!(e.contains("phi_d = inf: a finite number"), "{e}");
    let e = error_line(&optbench(&["eval", "sphere?dim=2&dim=3", "--at=1,1"]));
    assert!(e.contains("`dim` is given twice"), "{e}");

    for key in [
        "start",
        "goal",
        "bounds.x",
        "obstacles.circles[0].centre",
        "obstacles.rectangles[0].min",
    ] {
        let mut text = String::from(
            "start = [0.01, 0.01]\ngoal = [0.05, 0.05]\n[bounds]\nx = [0, 0.1]\ny = [0, 0.1]\n\
             [[obstacles.circles]]\ncentre = [0.03, 0.08]\nradius = 0.01\n\
             [[obstacles.rectangles]]\nmin = [0.07, 0.01]\nmax = [0.08, 0.02]\n",
        );
        let leaf = key.rsplit('.').next().unwrap();
        let pos = text[..].find(&format!("{leaf} = [")).unwrap();
        let close = pos + text[pos..].find(']').unwrap();
        text.insert_str(close, ", 0.5");
        let file = dir.path().join("sc.toml");
        std::fs::write(&file, &text).unwrap();
        let spec = format!("path?scenario={}", file.display());
        let e = error_line(&optbench(&[
            "eval",
            &spec,
            "--at=0.02,0.03,0.04,0.05,0.06,0.07",
        ]));
        assert!(
            e.contains("sc.toml") && e.contains(key) && e.contains("invalid length 3"),
            "{key}: {e}"
        );
    }
}

// Before: a ~250-character problem and optimiser spec runs every run, then "File name
//    too long (os error 36)".
#[test]
fn long_labels_get_bounded_file_names_and_keep_the_full_label_in_titles() {
    let optimizer = "coa@paper?cap=every_iteration&dedup_eggs=false&egg_count=inclusive&\
        eggs_max=12&eggs_min=3&elite=perturb&kill_frac=0.2&matlab_extra_iteration=true&\
        max_iter=3&motion_coeff=2.5&n_clusters=2&n_init=4&n_max=8&omega=0.5&\
        radius_coeff=0.7&var_tol=0.0&variant=paper_text";
    let problem = "rastrigin?dim=2&instance=3&lower=[-5.12,-5.12]&rotate=true&upper=[5.12,5.12]";
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let o = optbench(&[
        "run",
        "--problem",
        problem,
        "--optimizer",
        optimizer,
        "--reps",
        "2",
        "--evals",
        "50",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut stack = vec![out.clone()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let entry = entry.unwrap();
            let name = entry.file_name().into_string().unwrap();
            // 64 bytes of stem, plus `IOHprofiler_f65535_` (IOH function ids have up to
            // five digits) and `.json` at most.
            assert!(name.len() <= 64 + 24, "{name} ({} bytes)", name.len());
            if entry.file_type().unwrap().is_dir() {
                stack.push(entry.path());
            }
        }
    }
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains(optimizer), "the full label is in the report");
    assert!(
        md.contains(problem),
        "the full problem label is in the report"
    );
}

// Before: 20,000 circles run for minutes; `sweep = { points = 100000000 }` is taken;
//    a results.jsonl that is a symlink to /dev/zero is read without bound.
#[test]
fn unbounded_costs_are_refused() {
    let e = error_line(&optbench(&[
        "eval",
        "path?scenario=random&circles=20000",
        "--at=0.05",
    ]));
    assert!(e.contains("circles + rects at most 200"), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let text = format!("{GOOD}[report]\nsweep = {{ points = 100000000 }}\n");
    let e = error_line(&run_file(dir.path(), &text, &[]));
    assert!(
        e.contains("`points` = 100000000: an integer from 2 to 10000"),
        "{e}"
    );

    let o = run_file(dir.path(), GOOD, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let results = dir.path().join("o/results.jsonl");
    std::fs::remove_file(&results).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &results).unwrap();
    let e = error_line(&optbench(&[
        "report",
        dir.path().join("o").to_str().unwrap(),
    ]));
    assert!(e.contains("results.jsonl: is not a regular file"), "{e}");
    std::fs::remove_file(&results).unwrap();
    assert!(run_file(dir.path(), GOOD, &["--fresh"]).status.success());
    let validation = dir.path().join("o/validation.jsonl");
    let _ = std::fs::remove_file(&validation);
    std::os::unix::fs::symlink("/dev/zero", &validation).unwrap();
    let e = error_line(&optbench(&[
        "report",
        dir.path().join("o").to_str().unwrap(),
    ]));
    assert!(e.contains("validation.jsonl: is not a regular file"), "{e}");
}

// Before: `track` exits 0 when its verdict is FAILED; `run` exits 0 when every run failed.
#[test]
fn failed_verdicts_and_failed_runs_have_exit_code_3() {
    let o = optbench(&["track", "path@s1", "--at=-0.5,0.3,0.9,-0.9,0.5,0.5"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("FAILED"));
    let o = optbench(&["track", "path@s1", "--at=0.02,0.03,0.04,0.05,0.06,0.07"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("PASSED"));

    let mut registry = optbench::Registry::default();
    registry.add_optimizer("panics", "fails every run", vec![], |_: NoParams| {
        Ok::<_, String>(Panics)
    });
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let code = optbench::cli::main_with_args(
        registry,
        [
            "optbench",
            "run",
            "--problem",
            "sphere?dim=2",
            "--optimizer",
            "panics",
            "--reps",
            "2",
            "--evals",
            "10",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(
        code,
        std::process::ExitCode::from(optbench::cli::EXIT_FAILED)
    );
    assert!(
        out.join("report.md").exists(),
        "the report is still written"
    );
}

#[derive(Debug, Default, serde::Serialize, serde::Deserialize)]
struct NoParams {}

/// An optimiser whose every run panics (recorded as failed).
#[derive(Debug)]
struct Panics;

impl optbench::core::Optimizer for Panics {
    fn id(&self) -> &str {
        "panics"
    }
    fn start(
        &self,
        _: &optbench::core::Bounds,
        _: &mut optbench::core::Rng,
    ) -> Box<dyn optbench::core::Search> {
        panic!("this optimiser always fails")
    }
}

// Before: a kill during the report leaves `charts/.cd.svg.tmp-*` that later runs keep.
#[test]
fn temporaries_of_an_interrupted_write_are_removed_by_the_next_run() {
    let dir = tempfile::tempdir().unwrap();
    assert!(run_file(dir.path(), GOOD, &[]).status.success());
    let out = dir.path().join("o");
    // Temporaries of files optbench writes (listed in its manifest): a chart, the report.
    let chart = std::fs::read_dir(out.join("charts"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .find(|n| n.ends_with(".svg"))
        .unwrap();
    let left = [
        out.join(format!("charts/.{chart}.tmp-4242-0")),
        out.join(".report.md.tmp-1-3"),
    ];
    for t in &left {
        std::fs::write(t, "partial").unwrap();
    }
    let keep = out.join("charts/.notes.tmp-x");
    std::fs::write(&keep, "not ours").unwrap();
    // Of the temporary's form, but of a file optbench did not write: a user's.
    let users = out.join("charts/.notes.txt.tmp-1-2");
    std::fs::write(&users, "not ours").unwrap();
    let o = run_file(dir.path(), GOOD, &["--resume"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for t in &left {
        assert!(!t.exists(), "{} is left", t.display());
    }
    assert!(keep.exists(), "a file of another shape is kept");
    assert!(
        users.exists(),
        "a temporary of a file optbench did not write is kept"
    );
    std::fs::write(&left[0], "partial").unwrap();
    assert!(
        optbench(&["report", out.to_str().unwrap()])
            .status
            .success()
    );
    assert!(!left[0].exists());
}

// Before: "EOF while parsing an object at line 2 column 0" with no hint; `alpha = nan`
//     as `null`; 2^64 "as i128"; an empty file "`.`: missing field"; `out = "/"` and
//     `""` write there, `/dev/null` says "File exists".
#[test]
fn messages_say_what_is_wrong_where_and_what_is_allowed() {
    let dir = tempfile::tempdir().unwrap();
    assert!(run_file(dir.path(), GOOD, &[]).status.success());
    let results = dir.path().join("o/results.jsonl");
    let text = std::fs::read_to_string(&results).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    let torn = &lines[0][..lines[0].len() / 2];
    lines[0] = torn;
    std::fs::write(&results, lines.join("\n") + "\n").unwrap();
    let e = error_line(&run_file(dir.path(), GOOD, &["--resume"]));
    assert!(
        e.contains("results.jsonl:1: not a complete run record"),
        "{e}"
    );
    assert!(
        e.contains("Delete that line and rerun with --resume"),
        "{e}"
    );

    let cases = [
        (
            format!("{GOOD}[report]\nalpha = nan\n"),
            "report.alpha = NaN: a finite number is required",
        ),
        (
            GOOD.replace("evaluations = 60", "evaluations = 18446744073709551616"),
            "line 5: 18446744073709551616 is out of range",
        ),
        (
            String::new(),
            "the file holds no setting; an experiment needs at least `repetitions`",
        ),
        (format!("out = \"\"\n{GOOD}"), "out = \"\": an empty path"),
        (
            format!("out = \"/\"\n{GOOD}"),
            "which optbench did not write",
        ),
        (
            format!("out = \"/dev/null\"\n{GOOD}"),
            "/dev/null: exists and is not a directory",
        ),
    ];
    for (text, want) in cases {
        let file = experiment(dir.path(), "m.toml", &text);
        let e = error_line(&optbench(&["run", &file, "--quiet"]));
        assert!(e.contains(want), "want {want:?}, got {e}");
    }
    let foreign = dir.path().join("foreign");
    std::fs::create_dir(&foreign).unwrap();
    std::fs::write(foreign.join("report.md"), "mine").unwrap();
    let file = experiment(dir.path(), "x.toml", GOOD);
    let e = error_line(&optbench(&[
        "run",
        &file,
        "--quiet",
        "--out",
        foreign.to_str().unwrap(),
    ]));
    assert!(
        e.contains("holds `report.md`, which optbench did not write"),
        "{e}"
    );
    assert_eq!(
        std::fs::read_to_string(foreign.join("report.md")).unwrap(),
        "mine"
    );
}
