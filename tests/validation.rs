//! The validation stage and the pure report: checks are computed once after the runs,
//! stored in `validation.jsonl`, and the stock binary renders results made by a plugin
//! registry it does not know, with everything the plugin's checks computed.

mod fixtures;

use optbench::core::{Bounds, BoxError, Downstream, Figure, Problem, Verdict};
use optbench::experiment::Experiment;
use optbench::record::RunRecord;
use optbench::registry::Registry;
use optbench::runner::Runner;
use optbench::validate::{self, Outcome, ValidationSettings};
use std::path::Path;
use std::process::Command;

/// No parameters.
#[derive(Debug, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct NoParams {}

/// The corridor's objective, but its downstream check and its figure panic.
struct Fragile {
    inner: fixtures::Corridor,
}

impl Problem for Fragile {
    fn id(&self) -> &str {
        "fragile"
    }
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.inner.evaluate(x)
    }
    fn figure(&self, _: &[f64]) -> Option<Figure> {
        panic!("no pencil")
    }
    fn downstream(&self) -> Option<&dyn Downstream> {
        Some(self)
    }
}

impl Downstream for Fragile {
    fn id(&self) -> &str {
        "fragile_check"
    }
    fn check(&self, _: &[f64]) -> Result<Verdict, BoxError> {
        panic!("the controller fell over")
    }
}

/// The stock registry plus two problems it does not have.
fn plugin_registry() -> Registry {
    let mut r = Registry::default();
    r.add_problem(
        "corridor",
        "toy path with a check and a figure (test plugin)",
        vec![],
        |_: NoParams| Ok::<_, String>(fixtures::Corridor::new()),
    );
    r.add_problem(
        "fragile",
        "its check and figure panic (test plugin)",
        vec![],
        |_: NoParams| {
            Ok::<_, String>(Fragile {
                inner: fixtures::Corridor::new(),
            })
        },
    );
    r
}

const PLUGIN_EXPERIMENT: &str = r#"
name = "plugin"
seed = 7
repetitions = 3
[budget]
evaluations = 300
[[problems]]
id = "corridor"
[[problems]]
id = "fragile"
[[optimizers]]
id = "random"
[[optimizers]]
id = "ga"
"#;

fn experiment(text: &str, registry: &Registry, out: &Path) -> Experiment {
    let mut exp = Experiment::parse(text, Path::new("plugin.toml"), registry).unwrap();
    exp.out = out.to_path_buf();
    exp
}

/// What `optbench run` does, in process: runs, validation, report. Returns the records.
fn run_all(exp: &Experiment, resume: bool) -> (Vec<RunRecord>, usize, validate::Updated) {
    let summary = Runner::new().threads(2).resume(resume).run(exp).unwrap();
    let settings = exp.report.validation();
    let done = validate::update(
        &exp.out,
        &exp.problems,
        &summary.records,
        &settings,
        Some(2),
    )
    .unwrap();
    optbench::report::render(&exp.out, &summary.records, &done.set, &exp.report).unwrap();
    (summary.records, summary.executed, done)
}

fn stock(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_optbench"))
        .args(args)
        .output()
        .unwrap()
}

fn read(dir: &Path, rel: &str) -> String {
    std::fs::read_to_string(dir.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

#[test]
fn the_stock_binary_reports_plugin_results_with_their_stored_checks() {
    let dir = tempfile::tempdir().unwrap();
    let registry = plugin_registry();
    let exp = experiment(PLUGIN_EXPERIMENT, &registry, dir.path());
    let (records, executed, done) = run_all(&exp, false);
    assert_eq!(executed, 12);
    // Per problem: 1 sweep, then per optimiser 1 downstream check and 1 figure.
    assert_eq!((done.computed, done.reused), (2 * (1 + 2 + 2), 0));
    let by_plugin = read(dir.path(), "report.md");

    // The stock binary knows neither problem: it can only render the stored files.
    let d = dir.path().to_str().unwrap();
    let o = stock(&["report", d]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(read(dir.path(), "report.md"), by_plugin);
    let o = stock(&["validate", d]);
    assert!(!o.status.success(), "validate needs the plugins");
    assert!(String::from_utf8_lossy(&o.stderr).contains("corridor"));

    // What the plugin's check computed is in the stock binary's report: the corridor's
    // verdict is pass iff f < 0.01 at the optimiser's best point, its metric is that f.
    let rows: Vec<Vec<String>> = read(dir.path(), "tables/downstream_toy_tracking.csv")
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    for optimizer in ["ga", "random"] {
        let best = records
            .iter()
            .filter(|r| r.problem == "corridor" && r.optimizer == optimizer)
            .map(|r| r.best_x.clone())
            .min_by(|a, b| {
                let f = |x: &[f64]| (x[0] - 0.3).powi(2) + (x[1] - 0.7).powi(2);
                f(a).total_cmp(&f(b))
            })
            .unwrap();
        let f = (best[0] - 0.3).powi(2) + (best[1] - 0.7).powi(2);
        let row = rows
            .iter()
            .find(|r| r[0] == "corridor" && r[1] == optimizer)
            .unwrap_or_else(|| panic!("no row for {optimizer}: {rows:?}"));
        // problem, optimizer, verdict, cost, failed criteria.
        assert_eq!(row[2], if f < 0.01 { "pass" } else { "FAIL" });
        let metric: f64 = row[3].parse().unwrap();
        assert!((metric - f).abs() <= 1e-3 * f.max(1e-12), "{metric} vs {f}");
    }
    // The corridor's figure and tracking series are drawn from the stored data.
    assert!(dir.path().join("charts/figure_corridor.svg").is_file());
    assert!(
        std::fs::read_dir(dir.path().join("charts"))
            .unwrap()
            .any(|e| e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("downstream_corridor"))
    );
    // A panicking check or figure is a line of the report, not an abort.
    let fragile: Vec<Vec<String>> = read(dir.path(), "tables/downstream_fragile_check.csv")
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    for optimizer in ["ga", "random"] {
        let row = fragile
            .iter()
            .find(|r| r[0] == "fragile" && r[1] == optimizer)
            .unwrap();
        assert_eq!(row[2], "error");
        assert!(
            by_plugin.contains(&format!(
                "- `{optimizer}` on `fragile`: the check could not run: panicked: the controller fell over"
            )),
            "{by_plugin}"
        );
        assert!(
            by_plugin.contains(&format!(
                "the figure of `{optimizer}` on `fragile`: failed: panicked: no pencil"
            )),
            "{by_plugin}"
        );
    }
}

#[test]
fn a_missing_validation_is_a_line_and_the_report_still_renders() {
    let dir = tempfile::tempdir().unwrap();
    let registry = plugin_registry();
    let exp = experiment(PLUGIN_EXPERIMENT, &registry, dir.path());
    run_all(&exp, false);
    std::fs::remove_file(dir.path().join("validation.jsonl")).unwrap();
    let o = stock(&["report", dir.path().to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = read(dir.path(), "report.md");
    assert!(md.contains("`validation.jsonl` not found"), "{md}");
    assert!(
        md.contains("`corridor`: not swept (no sweep in `validation.jsonl`)"),
        "{md}"
    );
    assert!(!md.contains("charts/figure_corridor.svg"), "{md}");
}

#[test]
fn changed_sweep_settings_recompute_only_the_sweeps_and_no_run() {
    let dir = tempfile::tempdir().unwrap();
    let registry = plugin_registry();
    let exp = experiment(PLUGIN_EXPERIMENT, &registry, dir.path());
    let (records, _, first) = run_all(&exp, false);
    let results = read(dir.path(), "results.jsonl");

    // Nothing changed: everything is reused, the file is the same bytes.
    let stored = read(dir.path(), "validation.jsonl");
    let (_, executed, again) = run_all(&exp, true);
    assert_eq!(
        (executed, again.computed, again.reused),
        (0, 0, first.computed)
    );
    assert_eq!(read(dir.path(), "validation.jsonl"), stored);

    // A coarser grid: no run repeats, the two sweeps are recomputed, the checks and
    // figures are reused.
    let mut coarse = exp.clone();
    coarse.report.sweep.points = 11;
    let (_, executed, done) = run_all(&coarse, true);
    assert_eq!(
        (executed, done.computed, done.reused),
        (0, 2, first.computed - 2)
    );
    assert_eq!(read(dir.path(), "results.jsonl"), results);
    let check = done.set.sweep("corridor").unwrap();
    let Outcome::Done(sweep) = &check.outcome else {
        panic!("{:?}", check.outcome)
    };
    // The grid 0, 0.1, ..., 1 over the bounds [0, 1], plus x*_1 unless it is on it; on
    // it f = (v - 0.3)^2 + (x*_2 - 0.7)^2.
    let x = &check.source.x;
    let curve = &sweep.variables[0].curve;
    let on_grid = (0..=10).any(|i| (f64::from(i) / 10.0 - x[0]).abs() <= 1e-9);
    assert_eq!(curve.len(), if on_grid { 11 } else { 12 });
    for &(v, f) in curve {
        let expected = (v - 0.3).powi(2) + (x[1] - 0.7).powi(2);
        assert!((f - expected).abs() < 1e-12, "{v}: {f} vs {expected}");
    }
    // The sweep is around the overall best point of the stored records.
    let best = records
        .iter()
        .filter(|r| r.problem == "corridor")
        .min_by(|a, b| a.best_f.unwrap().total_cmp(&b.best_f.unwrap()))
        .unwrap();
    assert_eq!(x, &best.best_x);

    // Rendering the old settings against the new validation: stale, rendered, said so.
    let settings = exp.report.clone();
    optbench::report::render(dir.path(), &records, &done.set, &settings).unwrap();
    let md = read(dir.path(), "report.md");
    assert!(
        md.contains("`corridor`: the stored sweep: stale (computed with other settings)"),
        "{md}"
    );
    assert!(read(dir.path(), "tables/sweep.csv").contains("corridor"));
}

#[test]
fn the_stock_binary_says_when_the_stored_validation_is_stale_and_validate_fixes_it() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let o = stock(&[
        "run",
        "--problem",
        "sphere?dim=2",
        "--optimizer",
        "random",
        "--reps",
        "2",
        "--evals",
        "200",
        "--quiet",
        "--out",
        d,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let results = read(dir.path(), "results.jsonl");
    // Another sweep window in the stored experiment: the report renders the old sweep
    // and says it is stale.
    let toml = dir.path().join("experiment.toml");
    let mut text = read(dir.path(), "experiment.toml");
    text.push_str("\n[report.sweep]\nwindow = 0.5\n");
    std::fs::write(&toml, text).unwrap();
    let o = stock(&["report", d]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = read(dir.path(), "report.md");
    assert!(
        md.contains("stored sweep: stale (computed with other settings)"),
        "{md}"
    );
    // `validate` recomputes the sweep alone (the figure is reused; the sphere has no
    // downstream check); no run repeats.
    let o = stock(&["validate", d, "--threads", "1"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("validation: 2 checks (1 now, 1 stored)"),
        "{err}"
    );
    assert_eq!(read(dir.path(), "results.jsonl"), results);
    let md = read(dir.path(), "report.md");
    assert!(!md.contains("stale"), "{md}");
    assert!(md.contains("a window of 0.5 of the bound range"), "{md}");
}

#[test]
fn the_file_is_the_same_bytes_at_any_thread_count_and_reads_back() {
    let registry = plugin_registry();
    let mut files = Vec::new();
    for threads in [1, 2] {
        let dir = tempfile::tempdir().unwrap();
        let exp = experiment(PLUGIN_EXPERIMENT, &registry, dir.path());
        let summary = Runner::new().threads(threads).run(&exp).unwrap();
        let settings = ValidationSettings::default();
        let done = validate::update(
            dir.path(),
            &exp.problems,
            &summary.records,
            &settings,
            Some(threads),
        )
        .unwrap();
        let back = validate::read(&dir.path().join(validate::FILE)).unwrap();
        assert_eq!(back, done.set);
        files.push(read(dir.path(), "validation.jsonl"));
    }
    assert_eq!(files[0], files[1]);
}

#[test]
fn an_interrupted_validation_resumes_from_what_it_stored() {
    let dir = tempfile::tempdir().unwrap();
    let registry = plugin_registry();
    let exp = experiment(PLUGIN_EXPERIMENT, &registry, dir.path());
    let (records, _, first) = run_all(&exp, false);
    let path = dir.path().join("validation.jsonl");
    let full = read(dir.path(), "validation.jsonl");
    // Keep the problem lines and the first three checks, then half a line.
    let lines: Vec<&str> = full.lines().collect();
    let mut cut: String = lines[..5].iter().map(|l| format!("{l}\n")).collect();
    cut.push_str(&lines[5][..lines[5].len() / 2]);
    std::fs::write(&path, cut).unwrap();
    let stored = validate::read(&path).unwrap();
    assert_eq!(stored.notes.len(), 1, "{:?}", stored.notes);
    assert!(
        stored.notes[0].contains("line 6: incomplete"),
        "{:?}",
        stored.notes
    );
    let settings = exp.report.validation();
    let done = validate::update(dir.path(), &exp.problems, &records, &settings, Some(2)).unwrap();
    assert_eq!((done.computed, done.reused), (first.computed - 3, 3));
    assert_eq!(read(dir.path(), "validation.jsonl"), full);
}
