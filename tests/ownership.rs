//! Own exactly what you wrote (issue 26): no command overwrites or removes a file optbench
//! did not write, whatever its name, nor follows a link out of the directory; merge checks
//! identity and never drops runs. The real binary, one test per reproduction, then a
//! property test over random user files given to every command.

mod common;
use common::{BIN, experiment, fails, ok, optbench};
use proptest::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The arguments of `run $Q --out OUT` plus `extra`: a quick sphere run (the issue's `Q`).
fn q_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "20",
        "--quiet",
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    args
}

/// `run $Q --out OUT` plus `extra`.
fn q(out: &Path, extra: &[&str]) -> Output {
    optbench(&q_args(s(out), extra))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every file and link under `dir` (not followed) with its bytes (a link: its target).
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let path = e.unwrap().path();
            let meta = std::fs::symlink_metadata(&path).unwrap();
            let rel = path.strip_prefix(dir).unwrap().to_path_buf();
            if meta.file_type().is_symlink() {
                let target = std::fs::read_link(&path).unwrap();
                out.insert(rel, target.into_os_string().into_encoded_bytes());
            } else if meta.is_dir() {
                out.insert(rel, b"<dir>".to_vec());
                todo.push(path);
            } else {
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    out
}

fn lines(path: &Path) -> usize {
    std::fs::read_to_string(path).unwrap().lines().count()
}

/// Item 1: `rm A/grid.json` then a merge of another experiment into A.
#[test]
fn merge_into_results_whose_grid_cannot_be_read_is_refused_and_keeps_them() {
    let t = tempfile::tempdir().unwrap();
    let (a, sh) = (t.path().join("A"), t.path().join("S"));
    ok(&optbench(&[
        "run",
        "--problem",
        "rastrigin?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "3",
        "--evals",
        "50",
        "--quiet",
        "--out",
        s(&a),
    ]));
    ok(&q(&sh, &["--shard", "1/1"]));
    for grid in [None, Some("{}")] {
        match grid {
            None => std::fs::remove_file(a.join("grid.json")).unwrap(),
            Some(text) => std::fs::write(a.join("grid.json"), text).unwrap(),
        }
        let before = std::fs::read(a.join("results.jsonl")).unwrap();
        let e = fails(&optbench(&["merge", s(&sh), "--out", s(&a)]));
        assert!(e.contains("grid"), "{e}");
        assert_eq!(std::fs::read(a.join("results.jsonl")).unwrap(), before);
    }
}

/// Item 2: a user's folder whose names look like optbench's.
#[test]
fn a_user_folder_of_optbench_names_is_never_taken_as_optbench_s() {
    let t = tempfile::tempdir().unwrap();
    let v = t.path().join("V");
    std::fs::create_dir_all(v.join("charts")).unwrap();
    std::fs::write(v.join("results.jsonl"), "x\n").unwrap();
    std::fs::write(v.join("report.md"), "n\n").unwrap();
    std::fs::write(v.join("charts/f.svg"), "s\n").unwrap();
    let before = snapshot(&v);
    let e = fails(&q(&v, &["--fresh"]));
    assert!(e.contains("did not write"), "{e}");
    assert_eq!(snapshot(&v), before);
    let sh = t.path().join("S");
    ok(&q(&sh, &["--shard", "1/1"]));
    fails(&optbench(&["merge", s(&sh), "--out", s(&v)]));
    fails(&optbench(&["report", s(&v)]));
    fails(&optbench(&["validate", s(&v)]));
    assert_eq!(snapshot(&v), before);
}

/// A directory an older optbench wrote (no manifest) is adopted when its records check
/// against its own grid, and its files are then optbench's; otherwise refused, untouched.
#[test]
fn an_older_directory_is_adopted_only_when_its_records_check_against_its_grid() {
    let t = tempfile::tempdir().unwrap();
    let (old, bad) = (t.path().join("OLD"), t.path().join("BAD"));
    for d in [&old, &bad] {
        ok(&q(d, &[]));
        std::fs::remove_file(d.join(".optbench-manifest")).unwrap();
    }
    ok(&optbench(&["report", s(&old)]));
    assert!(old.join(".optbench-manifest").is_file());
    ok(&q(&old, &["--fresh"]));
    // Another experiment's record: the directory is not adopted, and nothing is written.
    let line = std::fs::read_to_string(bad.join("results.jsonl")).unwrap();
    let edited = line.replacen("\"rep\":0", "\"rep\":7", 1);
    std::fs::write(bad.join("results.jsonl"), edited).unwrap();
    let before = snapshot(&bad);
    for extra in [&["--resume"][..], &["--fresh"]] {
        let e = fails(&q(&bad, extra));
        assert!(e.contains("results.jsonl") && e.contains("grid"), "{e}");
        assert_eq!(snapshot(&bad), before);
    }
}

/// Item 3: a run that fails in such a folder writes nothing there and advises nothing
/// that would delete the user's files.
#[test]
fn a_run_refused_in_a_user_folder_writes_nothing_and_never_advises_fresh() {
    let t = tempfile::tempdir().unwrap();
    let v = t.path().join("V");
    std::fs::create_dir_all(&v).unwrap();
    std::fs::write(v.join("results.jsonl"), "not a record\n").unwrap();
    let before = snapshot(&v);
    for extra in [&[][..], &["--resume"], &["--fresh"]] {
        let e = fails(&q(&v, extra));
        assert!(!e.contains("--fresh"), "{e}");
        assert!(e.contains("results.jsonl"), "{e}");
        assert_eq!(snapshot(&v), before, "{extra:?}");
    }
}

/// Item 4: `report` with `charts/` a link to a paper's figures, and a user's own files in
/// optbench's folders.
#[test]
fn report_never_removes_through_a_link_nor_a_user_s_file_in_its_folders() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    ok(&q(&d, &[]));
    let paper = t.path().join("paper");
    std::fs::create_dir_all(&paper).unwrap();
    std::fs::write(paper.join("figure.svg"), "<svg>mine</svg>").unwrap();
    std::fs::write(paper.join("table.csv"), "a,b\n").unwrap();
    let outside = snapshot(&paper);
    for sub in ["charts", "tables"] {
        let saved = t.path().join(format!("saved-{sub}"));
        std::fs::rename(d.join(sub), &saved).unwrap();
        std::os::unix::fs::symlink(&paper, d.join(sub)).unwrap();
        let e = fails(&optbench(&["report", s(&d)]));
        assert!(e.contains("symbolic link"), "{e}");
        assert_eq!(snapshot(&paper), outside);
        std::fs::remove_file(d.join(sub)).unwrap();
        std::fs::rename(&saved, d.join(sub)).unwrap();
    }
    // A user's files inside optbench's folders, of optbench's extensions.
    let mine = [
        "charts/mine.svg",
        "tables/mine.csv",
        "inputs/mine.toml",
        "ioh/mine.json",
    ];
    std::fs::create_dir_all(d.join("inputs")).unwrap();
    std::fs::create_dir_all(d.join("ioh")).unwrap();
    for m in mine {
        std::fs::write(d.join(m), m).unwrap();
    }
    ok(&optbench(&["report", s(&d)]));
    ok(&q(&d, &["--fresh"]));
    for m in mine {
        assert_eq!(std::fs::read_to_string(d.join(m)).unwrap(), m);
    }
}

/// The manifest's paths agree with a relative `--out`: every chart and table the report
/// links is there after `run` and after `report` (none taken for stale).
#[test]
fn a_relative_out_keeps_every_chart_and_table_the_report_links() {
    let t = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        Command::new(BIN)
            .current_dir(t.path())
            .args(args)
            .output()
            .unwrap()
    };
    ok(&run(&q_args("R", &[])));
    for step in ["run", "report"] {
        if step == "report" {
            ok(&run(&["report", "R"]));
        }
        let md = std::fs::read_to_string(t.path().join("R/report.md")).unwrap();
        let linked: Vec<&str> = md
            .split(['(', ')'])
            .filter(|p| p.starts_with("charts/") || p.starts_with("tables/"))
            .collect();
        assert!(linked.len() >= 4, "{md}");
        for l in linked {
            assert!(
                t.path().join("R").join(l).is_file(),
                "{step}: {l} is missing"
            );
        }
    }
}

/// Item 5: rerunning the stored experiment with `--fresh` keeps the input copies it reads.
#[test]
fn fresh_rerun_of_the_stored_experiment_keeps_its_inputs() {
    let t = tempfile::tempdir().unwrap();
    std::fs::write(
        t.path().join("one.toml"),
        "start = [0.01, 0.01]\ngoal = [0.038, 0.084]\n\
         [[obstacles.circles]]\ncentre = [0.03, 0.05]\nradius = 0.01\n",
    )
    .unwrap();
    let file = experiment(
        t.path(),
        "path.toml",
        "seed = 5\nrepetitions = 2\nout = \"OUT\"\n[budget]\nevaluations = 100\n\
         [[problems]]\nid = \"path\"\nscenario = \"one.toml\"\nnop = 20\n\
         [[optimizers]]\nid = \"random\"\nbatch = 20\n\
         [report]\nsweeps = false\nioh = false\ndownstream = false\n",
    );
    ok(&optbench(&["run", &file, "--quiet"]));
    let out = t.path().join("OUT");
    let inputs = snapshot(&out.join("inputs"));
    assert_eq!(inputs.len(), 1);
    let stored = out.join("experiment.toml");
    ok(&optbench(&[
        "run",
        s(&stored),
        "--out",
        s(&out),
        "--fresh",
        "--quiet",
    ]));
    assert_eq!(snapshot(&out.join("inputs")), inputs);
    ok(&optbench(&["validate", s(&out)]));
    ok(&optbench(&[
        "run",
        s(&stored),
        "--out",
        s(&out),
        "--resume",
        "--quiet",
    ]));
}

/// Item 6: a partial merge into the complete results of the same experiment.
#[test]
fn a_partial_merge_never_drops_runs_the_output_holds() {
    let t = tempfile::tempdir().unwrap();
    let file = experiment(
        t.path(),
        "e.toml",
        "seed = 1\nrepetitions = 3\n[budget]\nevaluations = 20\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"random\"\n",
    );
    let (f, f1) = (t.path().join("F"), t.path().join("F1"));
    ok(&optbench(&["run", &file, "--out", s(&f), "--quiet"]));
    ok(&optbench(&[
        "run",
        &file,
        "--out",
        s(&f1),
        "--shard",
        "1/2",
        "--quiet",
    ]));
    assert_eq!(lines(&f.join("results.jsonl")), 3);
    let before = std::fs::read(f.join("results.jsonl")).unwrap();
    let e = fails(&optbench(&[
        "merge",
        s(&f1),
        "--out",
        s(&f),
        "--allow-partial",
    ]));
    assert!(e.contains("no input") && e.contains("remove"), "{e}");
    assert_eq!(std::fs::read(f.join("results.jsonl")).unwrap(), before);
    ok(&optbench(&["report", s(&f)]));
}

/// Item 7: plugin logs are where the layout says (`plugins/`): `--fresh` removes the
/// previous experiment's and keeps a user's `logs/`; `compare --out` follows the rule.
#[test]
fn plugin_logs_are_where_the_layout_says_and_fresh_keeps_a_user_s_logs() {
    let t = tempfile::tempdir().unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plugins/fault.sh");
    let file = experiment(
        t.path(),
        "crash.toml",
        &format!(
            "seed = 1\nrepetitions = 1\nout = \"OUT\"\n[budget]\nevaluations = 20\n\
             [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"crash\"\n\
             [plugins.crash]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"crash\"]\n"
        ),
    );
    let out = t.path().join("OUT");
    let o = optbench(&["run", &file, "--quiet"]);
    assert_eq!(
        o.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let logs: Vec<_> = std::fs::read_dir(out.join("plugins")).unwrap().collect();
    assert_eq!(logs.len(), 1);
    let log = logs[0].as_ref().unwrap().path();
    assert!(
        std::fs::read_to_string(&log)
            .unwrap()
            .contains("crashing on purpose")
    );
    std::fs::create_dir_all(out.join("logs")).unwrap();
    std::fs::write(out.join("logs/mine.log"), "mine").unwrap();
    ok(&q(&out, &["--fresh"]));
    assert!(!log.exists(), "the previous experiment's plugin log stayed");
    assert_eq!(
        std::fs::read_to_string(out.join("logs/mine.log")).unwrap(),
        "mine"
    );
}

/// Item 7: `compare --out` writes only into a new directory or its own, never over a
/// user's `compare.md`, never through a `compare.json` link.
#[test]
fn compare_out_never_overwrites_a_user_file_nor_follows_a_link() {
    let t = tempfile::tempdir().unwrap();
    let (base, new) = (t.path().join("B"), t.path().join("N"));
    ok(&q(&base, &[]));
    ok(&q(&new, &[]));
    let compare = |out: &Path| optbench(&["compare", s(&base), s(&new), "--out", s(out)]);
    let c = t.path().join("C");
    ok(&compare(&c));
    ok(&compare(&c));
    let written = snapshot(&c);
    assert!(written.contains_key(Path::new("compare.md")));
    // A user's compare.md in a directory of theirs, and one put into optbench's.
    let u = t.path().join("U");
    std::fs::create_dir_all(&u).unwrap();
    std::fs::write(u.join("compare.md"), "my notes").unwrap();
    fails(&compare(&u));
    assert_eq!(
        std::fs::read_to_string(u.join("compare.md")).unwrap(),
        "my notes"
    );
    let target = t.path().join("target.json");
    std::fs::write(&target, "precious").unwrap();
    std::fs::remove_file(c.join("compare.json")).unwrap();
    std::os::unix::fs::symlink(&target, c.join("compare.json")).unwrap();
    let e = fails(&compare(&c));
    assert!(e.contains("compare.json"), "{e}");
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "precious");
}

/// Item 18: a scenario file named like HTML, and a plugin's ANSI escapes, reach
/// report.md escaped, as report.html has them.
#[test]
fn report_md_carries_no_html_nor_escapes_from_names() {
    let t = tempfile::tempdir().unwrap();
    let name = "<img src=x onerror=alert(1)>\u{7}.toml";
    std::fs::write(
        t.path().join(name),
        "start = [0.01, 0.01]\ngoal = [0.038, 0.084]\n\
         [[obstacles.circles]]\ncentre = [0.03, 0.05]\nradius = 0.01\n",
    )
    .unwrap();
    let file = experiment(
        t.path(),
        "path.toml",
        "seed = 5\nrepetitions = 2\nout = \"OUT\"\n[budget]\nevaluations = 100\n\
         [[problems]]\nid = \"path\"\nscenario = \"<img src=x onerror=alert(1)>\\u0007.toml\"\nnop = 20\n\
         [[optimizers]]\nid = \"random\"\nbatch = 20\n\
         [report]\nsweeps = false\nioh = false\ndownstream = false\n",
    );
    ok(&optbench(&["run", &file, "--quiet"]));
    let md = std::fs::read_to_string(t.path().join("OUT/report.md")).unwrap();
    assert!(md.contains("&lt;img src=x onerror=alert(1)&gt;"), "{md}");
    assert!(!md.contains("<img") && !md.contains('\u{7}'), "{md}");
}

/// Item 18: an error about a 10 MB name is one short line.
#[test]
fn an_error_line_is_capped() {
    let t = tempfile::tempdir().unwrap();
    let long = "x".repeat(10_000_000);
    let file = experiment(
        t.path(),
        "e.toml",
        &format!(
            "repetitions = 1\n[budget]\nevaluations = 10\n[[problems]]\nid = \"{long}\"\n\
             [[optimizers]]\nid = \"random\"\n"
        ),
    );
    let e = fails(&optbench(&["run", &file, "--quiet"]));
    assert_eq!(e.lines().count(), 1, "{}", &e[..200]);
    assert!(
        e.len() < 2100 && e.contains("more bytes"),
        "{} bytes",
        e.len()
    );
}

/// Item 18: a damaged provenance.json blocks nothing for good: `validate` rebuilds it,
/// marked, and the report says so.
#[test]
fn a_damaged_provenance_is_rebuilt_by_validate_and_marked() {
    let t = tempfile::tempdir().unwrap();
    let d = t.path().join("D");
    ok(&q(&d, &[]));
    std::fs::write(d.join("provenance.json"), "{\"entries\": [").unwrap();
    let e = fails(&optbench(&["report", s(&d)]));
    assert!(
        e.contains("provenance.json") && e.contains("optbench validate"),
        "{e}"
    );
    let e = ok(&optbench(&["validate", s(&d)]));
    assert!(e.contains("rebuilt"), "{e}");
    let p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("provenance.json")).unwrap()).unwrap();
    assert_eq!(p["entries"].as_array().unwrap().len(), 1);
    assert!(
        p["entries"][0]["rebuilt"]
            .as_str()
            .unwrap()
            .contains("not a provenance")
    );
    ok(&optbench(&["report", s(&d)]));
    let md = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(md.contains("**Provenance rebuilt**"), "{md}");
    ok(&q(&d, &["--resume"]));
}

/// Item 18: the same problem spelled twice (equal once defaults are filled in).
#[test]
fn the_same_problem_spelled_twice_is_refused_naming_both() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("O");
    let e = fails(&optbench(&[
        "run",
        "--problem",
        "sphere?dim=2",
        "--problem",
        "sphere?dim=2&instance=0",
        "--optimizer",
        "random",
        "--reps",
        "1",
        "--evals",
        "10",
        "--quiet",
        "--out",
        s(&out),
    ]));
    assert!(
        e.contains("`sphere?dim=2&instance=0` is the same problem as `sphere?dim=2`"),
        "{e}"
    );
    assert!(!out.join("results.jsonl").exists());
}

/// A `kill -9` at any point of a run (records, validation, report) leaves a directory
/// optbench still owns: the next `--resume` finishes it, and its manifest then lists
/// every file and folder in it.
#[test]
fn a_kill_at_any_point_leaves_a_directory_optbench_still_owns() {
    let t = tempfile::tempdir().unwrap();
    let file = experiment(
        t.path(),
        "e.toml",
        "seed = 2\nrepetitions = 4\n[budget]\nevaluations = 3000\n\
         [[problems]]\nid = \"sphere\"\ndim = 3\n[[problems]]\nid = \"rastrigin\"\ndim = 3\n\
         [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
    );
    for delay in [
        2u64, 4, 5, 7, 10, 15, 30, 50, 80, 110, 150, 200, 250, 300, 350,
    ] {
        let out = t.path().join(format!("K{delay}"));
        let mut child = Command::new(BIN)
            .args(["run", &file, "--out", s(&out), "--quiet"])
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(delay));
        let _ = child.kill();
        let _ = child.wait();
        ok(&optbench(&[
            "run",
            &file,
            "--out",
            s(&out),
            "--resume",
            "--quiet",
        ]));
        let manifest = std::fs::read_to_string(out.join(".optbench-manifest")).unwrap();
        for rel in snapshot(&out).keys() {
            assert!(
                optbench_wrote(&out, rel),
                "after a kill at {delay} ms: {} is not in the manifest:\n{manifest}",
                rel.display()
            );
        }
    }
}

/// One random user entry: a file, a folder or a link to outside the directory, at a path
/// of a name optbench writes or not.
#[derive(Debug, Clone)]
enum UserEntry {
    File(String, Vec<u8>),
    Dir(String),
    Link(String),
}

fn user_entry() -> impl Strategy<Value = UserEntry> {
    let top = prop::sample::select(vec![
        "results.jsonl",
        "report.md",
        "report.html",
        "summary.json",
        "notes.txt",
        "compare.md",
        "compare.json",
        "logs",
        "plugins",
        "charts",
        "tables",
        "inputs",
        "ioh",
        "validation.jsonl",
        "provenance.json",
        "grid.json",
    ]);
    let leaf = prop::sample::select(vec![
        "",
        "/mine.svg",
        "/mine.csv",
        "/a.log",
        "/cd.svg",
        "/x/y.txt",
    ]);
    let path = (top, leaf).prop_map(|(t, l)| format!("{t}{l}"));
    prop_oneof![
        (path.clone(), prop::collection::vec(any::<u8>(), 0..16))
            .prop_map(|(p, b)| UserEntry::File(p, b)),
        path.clone().prop_map(UserEntry::Dir),
        path.prop_map(UserEntry::Link),
    ]
}

/// Puts the user's entries into `dir` (an entry whose parent is a file or link is left
/// out), the links pointing at `outside`.
fn place(dir: &Path, entries: &[UserEntry], outside: &Path) {
    for e in entries {
        type Make<'a> = Box<dyn Fn(&Path) -> std::io::Result<()> + 'a>;
        let (rel, make): (&str, Make<'_>) = match e {
            UserEntry::File(p, b) => (p, Box::new(move |at| std::fs::write(at, b))),
            UserEntry::Dir(p) => (p, Box::new(|at| std::fs::create_dir(at))),
            UserEntry::Link(p) => (p, Box::new(|at| std::os::unix::fs::symlink(outside, at))),
        };
        let at = dir.join(rel);
        if std::fs::symlink_metadata(&at).is_ok() {
            continue;
        }
        let parent = at.parent().unwrap();
        let mut up = parent;
        let mut blocked = false;
        while up != dir {
            if std::fs::symlink_metadata(up).is_ok_and(|m| !m.is_dir()) {
                blocked = true;
            }
            up = up.parent().unwrap();
        }
        if blocked || std::fs::create_dir_all(parent).is_err() {
            continue;
        }
        let _ = make(&at);
    }
}

/// Every user entry of `before` still there, with its bytes (optbench's own files may
/// have come and gone).
fn untouched(before: &BTreeMap<PathBuf, Vec<u8>>, dir: &Path, step: &str) {
    let now = snapshot(dir);
    for (path, bytes) in before {
        assert_eq!(
            now.get(path),
            Some(bytes),
            "{step}: {} changed",
            path.display()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// A directory of random user files, folders and links given to every command, fresh
    /// (no manifest) and after optbench wrote it (files added beside its own).
    #[test]
    fn every_command_leaves_every_user_file_byte_identical(
        entries in prop::collection::vec(user_entry(), 1..8),
        later in prop::collection::vec(user_entry(), 1..8),
    ) {
        let t = tempfile::tempdir().unwrap();
        let outside = t.path().join("outside");
        std::fs::create_dir_all(&outside).unwrap();
        std::fs::write(outside.join("cd.svg"), "outside").unwrap();
        std::fs::write(outside.join("mine.csv"), "outside").unwrap();
        let watch_outside = snapshot(&outside);
        let (d, base, sh) = (t.path().join("D"), t.path().join("B"), t.path().join("S"));
        ok(&q(&base, &[]));
        ok(&q(&sh, &["--shard", "1/1"]));
        // A user's directory (no manifest), then optbench's directory with the user's
        // entries added.
        let own = t.path().join("O");
        ok(&q(&own, &[]));
        for (dir, user) in [(&d, &entries), (&own, &later)] {
            place(dir, user, &outside);
            let before: BTreeMap<PathBuf, Vec<u8>> = snapshot(dir)
                .into_iter()
                .filter(|(p, _)| dir == &d || !optbench_wrote(&own, p))
                .collect();
            let steps: Vec<(&str, Vec<&str>)> = vec![
                ("run", vec!["run"]),
                ("fresh", vec!["run", "--fresh"]),
                ("resume", vec!["run", "--resume"]),
                ("merge", vec!["merge"]),
                ("report", vec!["report"]),
                ("validate", vec!["validate"]),
                ("compare", vec!["compare"]),
            ];
            for (step, how) in steps {
                let _ = match how[0] {
                    "run" => q(dir, &how[1..]),
                    "merge" => optbench(&["merge", s(&sh), "--out", s(dir)]),
                    "compare" => optbench(&["compare", s(&base), s(&sh), "--out", s(dir)]),
                    other => Command::new(BIN).args([other, s(dir)]).output().unwrap(),
                };
                untouched(&before, dir, step);
                untouched(&watch_outside, &outside, step);
            }
        }
    }
}

/// Whether `rel` (in `dir`) is a path optbench's manifest lists or its bookkeeping.
fn optbench_wrote(dir: &Path, rel: &Path) -> bool {
    let manifest = std::fs::read_to_string(dir.join(".optbench-manifest")).unwrap_or_default();
    let name = serde_json::Value::from(rel.to_str().unwrap()).to_string();
    rel.to_str().unwrap().starts_with(".optbench")
        || manifest.lines().any(|l| l.ends_with(&format!(" {name}")))
}
