//! The paper's records do not move, and an old results directory still reads.
//!
//! `tests/fixtures/paper-4720494/` is the results directory that main 4720494 (the last
//! main checked from outside, before integer variables, constraints and two objectives
//! reached the optimisers) wrote for the reduced paper of `common::reduced_paper` (3
//! repetitions, 3,000 evaluations, 63 runs): `results.jsonl`, the experiment, the grid,
//! the provenance and the ownership files as written, the report left out. Every field
//! of every record but `seconds` must be what that build wrote, fingerprints and seeds
//! included: a parameter added to an optimiser since then changes no record at its
//! default (`Builtin::LATE`). The directory itself must still validate, report and
//! resume.

mod common;

use std::path::Path;

const FIXTURE: &str = "tests/fixtures/paper-4720494";

fn fixture() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(FIXTURE)
}

#[test]
fn the_reduced_paper_writes_the_records_4720494_wrote_but_for_seconds() {
    let dir = tempfile::tempdir().unwrap();
    let out = common::run_reduced_paper(dir.path(), "");
    let now = common::normalised_lines(&out.join("results.jsonl"));
    let then = common::normalised_lines(&fixture().join("results.jsonl"));
    assert_eq!(then.len(), 63);
    assert_eq!(now.len(), then.len());
    for (n, t) in now.iter().zip(&then) {
        assert_eq!(n, t, "a record changed");
    }
}

#[test]
fn the_directory_4720494_wrote_validates_reports_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let old = dir.path().join("old");
    std::fs::create_dir(&old).unwrap();
    for entry in std::fs::read_dir(fixture()).unwrap() {
        let entry = entry.unwrap();
        std::fs::copy(entry.path(), old.join(entry.file_name())).unwrap();
    }
    let dir_arg = old.to_str().unwrap();
    let ok = |args: &[&str]| {
        let o = common::optbench(args);
        assert!(
            o.status.success(),
            "optbench {args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        String::from_utf8_lossy(&o.stderr).into_owned() + &String::from_utf8_lossy(&o.stdout)
    };
    ok(&["validate", dir_arg]);
    ok(&["report", dir_arg]);
    assert!(old.join("report.md").is_file() && old.join("summary.json").is_file());
    let file = old.join("experiment.toml");
    let said = ok(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        dir_arg,
        "--resume",
        "--quiet",
    ]);
    assert!(said.contains("0 now, 63 resumed"), "{said}");
    // Resuming ran nothing: the records are the old ones, byte for byte.
    assert_eq!(
        std::fs::read(old.join("results.jsonl")).unwrap(),
        std::fs::read(fixture().join("results.jsonl")).unwrap()
    );
}
