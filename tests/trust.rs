//! Results you can trust: budgets bind, one writer per directory, only records that
//! belong are accepted, inputs travel with the results, seeds up to 2^64 - 1 read back,
//! provenance is written.

mod common;

use common::{BIN, experiment, fails, ok, optbench};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn records(dir: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(dir.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

const SMALL: &str = common::SMALL_GRID;

/// The example: without presets, coa, ga and random each spend the 20,000
/// evaluations `--evals` gives them (before, coa stopped at 5,852 and ga at 4,750 by their
/// own default `max_iter = 100`).
#[test]
fn every_optimizer_spends_the_whole_budget_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("q");
    let args = [
        "run",
        "--problem",
        "rastrigin?dim=10&instance=1",
        "--optimizer",
        "coa",
        "--optimizer",
        "ga",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "20000",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    let err = ok(&optbench(&args));
    assert!(!err.contains("ended before the budget"), "{err}");
    let recs = records(&out);
    assert_eq!(recs.len(), 6);
    for r in &recs {
        assert_eq!(r["evaluations"], 20_000, "{}", r["optimizer"]);
        assert_eq!(r["stop"], "budget");
    }
}

/// A run ended by the optimiser's own limit is named on stderr and counted in the report.
#[test]
fn runs_ended_by_the_optimizers_limit_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("q");
    let err = ok(&optbench(&[
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "ga?max_iter=3&pop_size=10",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "500",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]));
    // 10 + 3 x 9 = 37 evaluations of 500.
    assert!(
        err.contains(
            "ga?max_iter=3&pop_size=10 on sphere?dim=2: 2 of 2 runs (fewest evaluations 37 of 500)"
        ),
        "{err}"
    );
    assert!(!err.contains("random on"), "{err}");
    let runs = std::fs::read_to_string(out.join("tables/runs.csv")).unwrap();
    let header: Vec<&str> = runs.lines().next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "ended by optimizer")
        .unwrap();
    let ga = runs.lines().find(|l| l.contains("ga?")).unwrap();
    assert_eq!(ga.split(',').nth(col), Some("2"), "{runs}");
}

/// The note on runs that ended early lists at most 10 cells, then says how many more.
#[test]
fn the_ended_early_note_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("q");
    let mut args: Vec<String> = ["run", "--optimizer", "ga?max_iter=2&pop_size=4"]
        .map(String::from)
        .to_vec();
    for d in 1..=12 {
        args.extend(["--problem".into(), format!("sphere?dim={d}")]);
    }
    for a in ["--reps", "1", "--evals", "100", "--quiet", "--out"] {
        args.push(a.into());
    }
    args.push(out.to_str().unwrap().into());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let err = ok(&optbench(&args));
    // 4 + 2 x 3 = 10 evaluations of 100, on each of the 12 problems.
    let listed = err
        .lines()
        .filter(|l| l.contains("1 of 1 runs (fewest evaluations 10 of 100)"))
        .count();
    assert_eq!(listed, 10, "{err}");
    assert!(
        err.contains("... and 2 more (problem, optimiser) cells"),
        "{err}"
    );
}

/// 40 runs of 60,000 evaluations on one thread: several seconds in the dev profile.
const LONG: &str = "seed = 3\nrepetitions = 40\n[budget]\nevaluations = 60000\n\
                    [[problems]]\nid = \"rastrigin\"\ndim = 10\n[[optimizers]]\nid = \"random\"\n\
                    [report]\nsweeps = false\nioh = false\n";

/// `run FILE --resume --quiet --threads 1 --out OUT`, not waited for.
fn spawn_run(file: &str, out: &Path) -> std::process::Child {
    Command::new(BIN)
        .args([
            "run",
            file,
            "--resume",
            "--quiet",
            "--threads",
            "1",
            "--out",
        ])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits (bounded) until `out` holds a record: the writer holds the lock.
fn wait_for_a_record(out: &Path) {
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::fs::read_to_string(out.join("results.jsonl")).map_or(true, |t| t.is_empty()) {
        assert!(Instant::now() < deadline, "the run wrote nothing");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Two `run --resume` on one directory at once: the second refuses at once, naming the
/// directory; the first's records are complete and unique.
#[test]
fn a_second_writer_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "long.toml", LONG);
    let out = dir.path().join("out");
    let mut first = spawn_run(&file, &out);
    wait_for_a_record(&out);
    let started = Instant::now();
    let second = spawn_run(&file, &out).wait_with_output().unwrap();
    let waited = started.elapsed();
    assert!(
        first.try_wait().unwrap().is_none(),
        "the first run ended before the second started: make the experiment longer"
    );
    let err = fails(&second);
    assert!(err.contains("another optbench process is using"), "{err}");
    assert!(err.contains(&out.display().to_string()), "{err}");
    assert!(waited < Duration::from_secs(5), "refused after {waited:?}");
    assert!(first.wait().unwrap().success());
    let recs = records(&out);
    assert_eq!(recs.len(), 40);
    let mut reps: Vec<u64> = recs.iter().map(|r| r["rep"].as_u64().unwrap()).collect();
    reps.sort_unstable();
    reps.dedup();
    assert_eq!(reps.len(), 40);
    // The lock died with its holder: a new process gets it (nothing to clean).
    ok(&optbench(&["report", out.to_str().unwrap()]));
}

/// The lock is the directory's own: deleting every file beside the records (the marker,
/// the grid, the lock file of older versions) while a run writes lets no second writer
/// in, and the first run's records stay whole.
#[test]
fn deleting_files_during_a_run_lets_no_second_writer_in() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "long.toml", LONG);
    let out = dir.path().join("out");
    let mut first = spawn_run(&file, &out);
    wait_for_a_record(&out);
    for e in std::fs::read_dir(&out).unwrap() {
        let path = e.unwrap().path();
        if path.is_file() && !path.ends_with("results.jsonl") {
            std::fs::remove_file(&path).unwrap();
        }
    }
    let second = spawn_run(&file, &out).wait_with_output().unwrap();
    assert!(
        first.try_wait().unwrap().is_none(),
        "the first run ended before the second started: make the experiment longer"
    );
    let err = fails(&second);
    assert!(err.contains("another optbench process is using"), "{err}");
    assert!(first.wait().unwrap().success());
    let recs = records(&out);
    assert_eq!(recs.len(), 40, "no duplicate, no lost line");
}

/// A killed writer leaves nothing to clean: the next process gets the lock at once and
/// drops the torn line, if the kill left one.
#[test]
fn a_killed_writer_leaves_nothing_to_clean() {
    let dir = tempfile::tempdir().unwrap();
    let file = experiment(dir.path(), "long.toml", LONG);
    let out = dir.path().join("out");
    let mut child = spawn_run(&file, &out);
    wait_for_a_record(&out);
    child.kill().unwrap(); // SIGKILL: no destructor runs.
    child.wait().unwrap();
    // The marker still says a run was writing: the report covers what it finished, and
    // says so.
    let marker = std::fs::read_to_string(out.join(".optbench")).unwrap();
    assert_eq!(marker, "optbench results directory\nwriting run\n");
    let err = ok(&optbench(&["report", out.to_str().unwrap()]));
    assert!(err.contains("runs are not in the results"), "{err}");
    assert!(err.contains("an interrupted `run`"), "{err}");
}

/// Runs SMALL into `dir/out` and returns (experiment file, out dir).
fn small_run(dir: &Path) -> (String, std::path::PathBuf) {
    let file = experiment(dir, "small.toml", SMALL);
    let out = dir.join("out");
    ok(&optbench(&[
        "run",
        &file,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]));
    (file, out)
}

/// `run FILE --resume --quiet --out OUT`.
fn resume(file: &str, out: &Path) -> std::process::Output {
    optbench(&[
        "run",
        file,
        "--resume",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ])
}

/// Appends `line` to the results file, or replaces line `n` (1-based) with `edit(line)`.
fn edit_line(out: &Path, n: usize, edit: impl Fn(&mut serde_json::Value)) {
    let path = out.join("results.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let mut v: serde_json::Value = serde_json::from_str(&lines[n - 1]).unwrap();
    edit(&mut v);
    lines[n - 1] = v.to_string();
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
}

/// `report DIR` and `run --resume` both refuse a record that does not belong, naming the
/// file and line and the reason.
fn both_refuse(file: &str, out: &Path, line: usize, reason: &str) {
    let place = format!("results.jsonl:{line}:");
    let err = fails(&optbench(&["report", out.to_str().unwrap()]));
    assert!(
        err.contains(&place) && err.contains(reason),
        "report: {err}"
    );
    let err = fails(&resume(file, out));
    assert!(
        err.contains(&place) && err.contains(reason),
        "resume: {err}"
    );
    assert!(!err.contains('\n') || err.lines().count() == 1, "{err}");
}

#[test]
fn a_duplicated_line_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    let path = out.join("results.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let first = text.lines().next().unwrap().to_owned();
    std::fs::write(&path, format!("{text}{first}\n")).unwrap();
    both_refuse(&file, &out, 13, "repeats the run of line 1");
}

#[test]
fn a_record_of_another_experiment_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    // The same grid with another master seed: every line of it belongs elsewhere.
    let other = experiment(
        dir.path(),
        "other.toml",
        &SMALL.replace("seed = 7", "seed = 8"),
    );
    let other_out = dir.path().join("other");
    ok(&optbench(&[
        "run",
        &other,
        "--quiet",
        "--out",
        other_out.to_str().unwrap(),
    ]));
    let foreign = std::fs::read_to_string(other_out.join("results.jsonl")).unwrap();
    let path = out.join("results.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(
        &path,
        format!("{text}{}\n", foreign.lines().next().unwrap()),
    )
    .unwrap();
    both_refuse(&file, &out, 13, "belongs to another experiment");
    // With experiment.toml deleted and another experiment's results copied in, the
    // directory cannot be reported at all (the identity is gone with the file).
    std::fs::remove_file(out.join("experiment.toml")).unwrap();
    std::fs::copy(other_out.join("results.jsonl"), &path).unwrap();
    let err = fails(&optbench(&["report", out.to_str().unwrap()]));
    assert!(err.contains("experiment.toml"), "{err}");
}

#[test]
fn a_rep_outside_the_grid_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    edit_line(&out, 5, |v| v["rep"] = 999.into());
    both_refuse(&file, &out, 5, "rep 999 is not in the grid");
}

#[test]
fn a_seed_that_is_not_the_derived_one_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    edit_line(&out, 2, |v| v["seed"] = 12345.into());
    both_refuse(&file, &out, 2, "seed 12345 is not the derived seed");
}

#[test]
fn evaluations_above_the_budget_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    edit_line(&out, 3, |v| v["evaluations"] = 301.into());
    both_refuse(&file, &out, 3, "301 evaluations exceed the budget of 300");
}

/// A torn last line is dropped with a one-line notice, by `report` and by `--resume`
/// (which repeats that run).
#[test]
fn a_torn_last_line_is_dropped_with_a_notice() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    let path = out.join("results.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let last = text.lines().last().unwrap();
    let cut = text.len() - last.len() / 2 - 1;
    std::fs::write(&path, &text[..cut]).unwrap();
    let err = ok(&optbench(&["report", out.to_str().unwrap()]));
    assert!(err.contains("the last line is incomplete"), "{err}");
    let err = ok(&resume(&file, &out));
    let notices = err.lines().filter(|l| l.contains("incomplete")).count();
    assert_eq!(notices, 1, "{err}");
    assert!(err.contains("12 runs done (1 now, 11 resumed"), "{err}");
    assert_eq!(records(&out).len(), 12);
}

/// Report-only settings are not part of the identity: a changed description, title or
/// `[report]` re-renders on `--resume` and `report` instead of refusing.
#[test]
fn report_settings_can_change_without_refusal() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    let fingerprint = records(&out)[0]["fingerprint"].clone();
    let changed = SMALL
        .replace("first description", "another description")
        .replace(
            "ioh = false",
            "ioh = false\ntitle = \"A new title\"\nalpha = 0.01",
        );
    std::fs::write(&file, changed).unwrap();
    let err = ok(&resume(&file, &out));
    assert!(err.contains("12 runs done (0 now, 12 resumed"), "{err}");
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.starts_with("# A new title"), "{md}");
    let stored = std::fs::read_to_string(out.join("experiment.toml")).unwrap();
    assert!(stored.contains("another description"), "{stored}");
    ok(&optbench(&["report", out.to_str().unwrap()]));
    assert_eq!(records(&out)[0]["fingerprint"], fingerprint);
}

const SCENARIO: &str = "start = [0.01, 0.01]\ngoal = [0.038, 0.084]\n\
                        [[obstacles.circles]]\ncentre = [0.03, 0.05]\nradius = 0.01\n";

/// Scenario files resolve relative to the experiment file, are copied into `inputs/`,
/// and are part of the fingerprint: an edited file makes `--resume` refuse; a moved
/// results directory still reports after the original file is gone.
#[test]
fn scenario_files_travel_with_the_results() {
    let dir = tempfile::tempdir().unwrap();
    let project = dir.path().join("project");
    std::fs::create_dir_all(project.join("scenes")).unwrap();
    std::fs::write(project.join("scenes/one.toml"), SCENARIO).unwrap();
    let file = experiment(
        &project,
        "path.toml",
        "seed = 5\nrepetitions = 2\nout = \"results/path\"\n[budget]\nevaluations = 200\n\
         [[problems]]\nid = \"path\"\nscenario = \"scenes/one.toml\"\nnop = 20\n\
         [[optimizers]]\nid = \"random\"\nbatch = 20\n\
         [report]\nsweeps = false\nioh = false\ndownstream = false\n",
    );
    // From another directory: the scenario and `out` are relative to the file.
    let elsewhere = dir.path().join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let run = |extra: &[&str]| {
        Command::new(BIN)
            .current_dir(&elsewhere)
            .args(["run", &file, "--quiet"])
            .args(extra)
            .output()
            .unwrap()
    };
    ok(&run(&[]));
    let out = project.join("results/path");
    assert_eq!(records(&out).len(), 2);
    let stored = std::fs::read_to_string(out.join("experiment.toml")).unwrap();
    assert!(stored.contains("[inputs]"), "{stored}");
    let copies: Vec<_> = std::fs::read_dir(out.join("inputs")).unwrap().collect();
    assert_eq!(copies.len(), 1);
    let copy = copies[0].as_ref().unwrap().path();
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), SCENARIO);
    assert!(
        copy.file_name()
            .unwrap()
            .to_str()
            .unwrap()
            .ends_with("-one.toml")
    );

    // The same content: resume accepts the records; an edited file: refused.
    ok(&run(&["--resume"]));
    std::fs::write(
        project.join("scenes/one.toml"),
        SCENARIO.replace("radius = 0.01", "radius = 0.012"),
    )
    .unwrap();
    let err = fails(&run(&["--resume"]));
    assert!(
        err.contains("results.jsonl:1:") && err.contains("belongs to another experiment"),
        "{err}"
    );

    // Move the results away and delete the project: the copies suffice.
    let moved = dir.path().join("moved");
    std::fs::rename(&out, &moved).unwrap();
    std::fs::remove_dir_all(&project).unwrap();
    let err = ok(&optbench(&["report", moved.to_str().unwrap()]));
    assert!(err.contains("report:"), "{err}");
    assert!(moved.join("report.md").is_file());
}

/// A master seed of 2^64 - 1 runs, is written as a string (TOML integers are i64) and
/// reads back: `report DIR` renders and the records' seeds are the derived ones.
#[test]
fn the_largest_seed_round_trips_through_experiment_toml() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("q");
    ok(&optbench(&[
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "100",
        "--seed",
        "18446744073709551615",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]));
    let stored = std::fs::read_to_string(out.join("experiment.toml")).unwrap();
    assert!(
        stored.contains("seed = \"18446744073709551615\""),
        "{stored}"
    );
    ok(&optbench(&["report", out.to_str().unwrap()]));
    // The stored file is also a valid experiment file to run again, elsewhere.
    let again = dir.path().join("again");
    ok(&optbench(&[
        "run",
        out.join("experiment.toml").to_str().unwrap(),
        "--quiet",
        "--out",
        again.to_str().unwrap(),
    ]));
    assert_eq!(
        common::normalised_lines(&out.join("results.jsonl")),
        common::normalised_lines(&again.join("results.jsonl"))
    );
}

/// provenance.json names the build, the machine and the command; the report shows it.
#[test]
fn provenance_is_written_and_reported() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = small_run(dir.path());
    ok(&resume(&file, &out));
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("provenance.json")).unwrap())
            .unwrap();
    let entries = p["entries"].as_array().unwrap();
    assert_eq!(entries.len(), 2, "one entry per session");
    let e = &entries[0];
    assert_eq!(e["optbench_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(e["runs"], 12);
    assert_eq!(entries[1]["runs"], 0);
    let commit = e["git_commit"].as_str().unwrap();
    assert!(commit == "unknown" || commit.len() == 40, "{commit}");
    assert!(e["rustc"].as_str().unwrap().starts_with("rustc "));
    assert!(e["command"][1] == "run" && e["command"][2] == file.as_str());
    for key in ["target", "profile", "os", "cpu", "host", "started", "ended"] {
        assert!(!e[key].as_str().unwrap().is_empty(), "{key}");
    }
    assert!(e["logical_cores"].as_u64().unwrap() >= 1);
    assert!(e["started"].as_str().unwrap().ends_with('Z'));
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Environment"), "{md}");
}
