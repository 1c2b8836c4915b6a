//! What a command may write to, and what it reads: the real binary against directories
//! that are not its own, interrupted merges, read-only inputs, devices and FIFOs.

mod common;
use common::{BIN, optbench};
use std::path::Path;
use std::process::Command;

/// A quick sphere run into `out` (extra arguments after).
fn quick(out: &Path, problem: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "run",
        "--problem",
        problem,
        "--optimizer",
        "random",
        "--reps",
        "3",
        "--evals",
        "50",
        "--quiet",
        "--out",
    ];
    let out = out.to_str().unwrap();
    args.push(out);
    args.extend_from_slice(extra);
    optbench(&args)
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    n.sort();
    n
}

#[test]
fn merge_into_the_results_of_another_experiment_is_refused_and_keeps_them() {
    let t = tempfile::tempdir().unwrap();
    let (a, s) = (t.path().join("A"), t.path().join("S"));
    assert!(quick(&a, "sphere?dim=2", &[]).status.success());
    let before = std::fs::read(a.join("results.jsonl")).unwrap();
    let o = optbench(&[
        "run",
        "--problem",
        "rastrigin?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "50",
        "--shard",
        "1/1",
        "--quiet",
        "--out",
        s.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = optbench(&["merge", s.to_str().unwrap(), "--out", a.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("another experiment"), "{}", stderr(&o));
    assert_eq!(std::fs::read(a.join("results.jsonl")).unwrap(), before);
    // Nor into a directory optbench did not write.
    let u = t.path().join("U");
    std::fs::create_dir(&u).unwrap();
    std::fs::write(u.join("notes.txt"), "mine").unwrap();
    let o = optbench(&["merge", s.to_str().unwrap(), "--out", u.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(names(&u), ["notes.txt"]);
}

#[test]
fn fresh_never_writes_into_a_directory_of_other_files() {
    let t = tempfile::tempdir().unwrap();
    let u = t.path().join("U");
    std::fs::create_dir(&u).unwrap();
    std::fs::write(u.join("report.md"), "notes").unwrap();
    for extra in [&[][..], &["--fresh"][..]] {
        let o = quick(&u, "sphere?dim=2", extra);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(
            !stderr(&o).contains("--fresh"),
            "never suggested: {}",
            stderr(&o)
        );
    }
    assert_eq!(
        std::fs::read_to_string(u.join("report.md")).unwrap(),
        "notes"
    );
    assert_eq!(names(&u), ["report.md"]);
}

#[test]
fn fresh_removes_everything_the_previous_experiment_wrote() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    assert!(quick(&d, "sphere?dim=2", &[]).status.success());
    // The charts and IOH files of the previous experiment, which the new one does not write.
    let old: Vec<std::path::PathBuf> = ["charts", "ioh"]
        .iter()
        .flat_map(|sub| std::fs::read_dir(d.join(sub)).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.to_string_lossy().contains("sphere"))
        .collect();
    assert!(old.len() >= 2, "{old:?}");
    // A file of the user's among them stays (optbench did not write it).
    std::fs::write(d.join("charts").join("mine.svg"), "<svg/>").unwrap();
    let o = quick(&d, "rastrigin?dim=2", &["--fresh"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for p in &old {
        assert!(!p.exists(), "{} stayed", p.display());
    }
    assert!(d.join("charts").join("mine.svg").exists());
    let results = std::fs::read_to_string(d.join("results.jsonl")).unwrap();
    assert!(
        results.lines().all(|l| l.contains("rastrigin")),
        "{results}"
    );
}

#[test]
fn a_damaged_results_file_is_cleared_by_fresh() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    assert!(quick(&d, "sphere?dim=2", &[]).status.success());
    std::fs::write(d.join("results.jsonl"), "{\"not\": \"a record\"}\n").unwrap();
    let o = quick(&d, "sphere?dim=2", &["--resume"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--fresh"), "{}", stderr(&o));
    let o = quick(&d, "sphere?dim=2", &["--fresh"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn an_interrupted_merge_is_refused_by_report_and_a_finished_one_is_not() {
    let t = tempfile::tempdir().unwrap();
    let (s, m) = (t.path().join("S"), t.path().join("M"));
    let o = quick(&s, "sphere?dim=2", &["--shard", "1/1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = optbench(&["merge", s.to_str().unwrap(), "--out", m.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(m.join(".optbench")).unwrap(),
        "optbench results directory\ncomplete\n"
    );
    assert!(names(&m).iter().all(|n| !n.contains(".tmp-")));
    assert!(optbench(&["report", m.to_str().unwrap()]).status.success());
    // What a merge killed half-way leaves: the marker says it was writing.
    std::fs::write(
        m.join(".optbench"),
        "optbench results directory\nwriting merge\n",
    )
    .unwrap();
    let o = optbench(&["report", m.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("interrupted `merge`"), "{}", stderr(&o));
}

#[test]
fn merging_reads_its_inputs_without_writing_to_them() {
    let t = tempfile::tempdir().unwrap();
    let (s, m) = (t.path().join("S"), t.path().join("M"));
    assert!(
        quick(&s, "sphere?dim=2", &["--shard", "1/1"])
            .status
            .success()
    );
    let before = names(&s);
    let o = optbench(&["merge", s.to_str().unwrap(), "--out", m.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    // No lock file or anything else appears in an input: a read-only shard merges.
    assert_eq!(names(&s), before);
    assert!(!before.iter().any(|n| n == ".optbench.lock"));
}

#[test]
fn devices_and_fifos_are_refused_not_read() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    assert!(quick(&d, "sphere?dim=2", &[]).status.success());
    let grid = d.join("grid.json");
    std::fs::remove_file(&grid).unwrap();
    std::os::unix::fs::symlink("/dev/zero", &grid).unwrap();
    let o = optbench(&["report", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
    std::fs::remove_file(&grid).unwrap();
    assert!(quick(&d, "sphere?dim=2", &["--fresh"]).status.success());
    // results.jsonl as a FIFO: refused at once, never opened (which would block).
    let results = d.join("results.jsonl");
    std::fs::remove_file(&results).unwrap();
    let status = Command::new("mkfifo").arg(&results).status().unwrap();
    assert!(status.success());
    let mut child = Command::new(BIN)
        .args(["report", d.to_str().unwrap()])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        if started.elapsed() > std::time::Duration::from_secs(20) {
            child.kill().unwrap();
            panic!("report hangs on a FIFO");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert_eq!(code, Some(1));
}

#[test]
fn a_built_in_problem_slower_than_its_wall_clock_limit_fails_its_run_with_the_reason() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    // path@s1 with 5000 samples costs tens of microseconds an evaluation: a billion
    // evaluations would take days; the limit stops each run after about 0.3 s.
    let started = std::time::Instant::now();
    let o = optbench(&[
        "run",
        "--problem",
        "path@s1?nop=5000",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "1000000000",
        "--max-run-seconds",
        "0.3",
        "--threads",
        "1",
        "--quiet",
        "--out",
        d.to_str().unwrap(),
    ]);
    let took = started.elapsed().as_secs_f64();
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let text = std::fs::read_to_string(d.join("results.jsonl")).unwrap();
    let records: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(records.len(), 2);
    for r in &records {
        assert_eq!(r["status"], "failed");
        let m = r["message"].as_str().unwrap();
        assert!(m.contains("wall-clock limit of 0.3 s"), "{m}");
    }
    // Two runs one after the other, each within its limit and one generation.
    assert!(took < 0.6 + 10.0, "took {took} s");
    let o = optbench(&[
        "run",
        "--problem",
        "sphere",
        "--optimizer",
        "random",
        "--reps",
        "1",
        "--evals",
        "10",
        "--max-run-seconds",
        "0",
        "--quiet",
        "--out",
        t.path().join("E").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "a limit of 0 is a usage error");
}
