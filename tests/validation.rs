//! The validation stage and the pure report: checks are computed once after the runs,
//! stored in `validation.jsonl`, and the stock binary renders results made by a plugin
//! registry it does not know, with everything the plugin's checks computed.

mod fixtures;

use optbench::core::{Bounds, BoxError, Downstream, Figure, Problem, Verdict};
use optbench::experiment::Experiment;
use optbench::record::RunRecord;
use optbench::registry::Registry;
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
    Experiment::parse(text, Path::new("plugin.toml"), registry)
        .unwrap()
        .with_out(out)
}

/// What `optbench run` does, in process: runs, validation, report. Returns the records.
fn run_all(exp: &Experiment, resume: bool) -> (Vec<RunRecord>, usize, validate::Updated) {
    let summary = optbench::pipeline::run_records(
        exp,
        &optbench::pipeline::RunOptions::default()
            .threads(2)
            .resume(resume),
    )
    .unwrap();
    let settings = exp.report().validation();
    let done = validate::update(
        exp.out(),
        exp.problems(),
        &summary.records,
        &settings,
        Some(2),
    )
    .unwrap();
    let registry = optbench::Registry::default();
    optbench::pipeline::render(
        &registry,
        exp.out(),
        &summary.records,
        &done.set,
        exp.report(),
    )
    .unwrap();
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
    // Per problem and optimiser: 1 sweep, 1 downstream check and 1 figure.
    assert_eq!((done.computed, done.reused), (2 * (2 + 2 + 2), 0));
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
        md.contains("`ga` on `corridor`: not swept (no sweep in `validation.jsonl`)"),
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

    // A coarser grid: no run repeats, the four sweeps (2 problems x 2 optimisers) are
    // recomputed, the checks and figures are reused.
    let coarse = experiment(
        &format!("{PLUGIN_EXPERIMENT}\n[report.sweep]\npoints = 11\n"),
        &registry,
        dir.path(),
    );
    let (_, executed, done) = run_all(&coarse, true);
    assert_eq!(
        (executed, done.computed, done.reused),
        (0, 4, first.computed - 4)
    );
    assert_eq!(read(dir.path(), "results.jsonl"), results);
    let check = done.set.sweep("", "corridor", "ga").unwrap();
    let Outcome::Done(sweep) = &check.outcome else {
        panic!("{:?}", check.outcome)
    };
    // The full grid 0, 0.1, ..., 1 over the bounds [0, 1], plus x*_1 unless it is on it;
    // the zoomed one x*_1 ± 0.01 (2 % of the range), clipped to [0, 1], in 11 points
    // centred on x*_1 unless clipped; on both f = (v - 0.3)^2 + (x*_2 - 0.7)^2.
    let x = &check.source.x;
    let v1 = &sweep.variables[0];
    let on_grid = (0..=10).any(|i| (f64::from(i) / 10.0 - x[0]).abs() <= 1e-9);
    assert_eq!(v1.full.points.len(), if on_grid { 11 } else { 12 });
    let (lo, hi) = ((x[0] - 0.01).max(0.0), (x[0] + 0.01).min(1.0));
    assert!((v1.zoom.window.0 - lo).abs() < 1e-15 && (v1.zoom.window.1 - hi).abs() < 1e-15);
    assert!(v1.zoom.points.len() >= 11);
    for &(v, f) in v1.full.points.iter().chain(&v1.zoom.points) {
        let expected = (v - 0.3).powi(2) + (x[1] - 0.7).powi(2);
        assert!((f - expected).abs() < 1e-12, "{v}: {f} vs {expected}");
    }
    // The sweep is around the best point of ga's runs.
    let best = records
        .iter()
        .filter(|r| r.problem == "corridor" && r.optimizer == "ga")
        .min_by(|a, b| a.best_f.unwrap().total_cmp(&b.best_f.unwrap()))
        .unwrap();
    assert_eq!(x, &best.best_x);

    // Rendering the old settings against the new validation: stale, rendered, said so.
    let settings = exp.report().clone();
    let registry = optbench::Registry::default();
    optbench::pipeline::render(&registry, dir.path(), &records, &done.set, &settings).unwrap();
    let md = read(dir.path(), "report.md");
    assert!(
        md.contains("`ga` on `corridor`: the stored sweep: stale (computed with other settings)"),
        "{md}"
    );
    assert!(read(dir.path(), "tables/sweep_corridor_ga.csv").starts_with("variable,x*,"));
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
        let summary = optbench::pipeline::run_records(
            &exp,
            &optbench::pipeline::RunOptions::default().threads(threads),
        )
        .unwrap();
        let settings = ValidationSettings::default();
        let done = validate::update(
            dir.path(),
            exp.problems(),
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
    let settings = exp.report().validation();
    let done = validate::update(dir.path(), exp.problems(), &records, &settings, Some(2)).unwrap();
    assert_eq!((done.computed, done.reused), (first.computed - 3, 3));
    assert_eq!(read(dir.path(), "validation.jsonl"), full);
}

/// The plugin experiment in two views: `fair` (both optimisers at 300 evaluations) and
/// `short` (ga alone at 60).
const TWO_VIEWS: &str = r#"
[[views]]
name = "fair"
optimizers = ["random", "ga"]

[[views]]
name = "short"
optimizers = ["ga"]
budget = { evaluations = 60 }
"#;

#[test]
fn every_view_is_validated_at_its_own_best_runs() {
    let dir = tempfile::tempdir().unwrap();
    let registry = plugin_registry();
    let text = format!("{PLUGIN_EXPERIMENT}{TWO_VIEWS}");
    let exp = experiment(&text, &registry, dir.path());
    let (records, executed, done) = run_all(&exp, false);
    assert_eq!(executed, 2 * 3 * 3);
    // Per problem: (fair: 2 optimisers + short: 1) x (sweep, downstream check, figure).
    assert_eq!((done.computed, done.reused), (2 * 3 * 3, 0));
    let set = &done.set;
    for (view, optimizer) in [("fair", "ga"), ("fair", "random"), ("short", "ga")] {
        for problem in ["corridor", "fragile"] {
            // The best run of that optimiser on that problem in that view.
            let best = records
                .iter()
                .filter(|r| r.view_name() == view)
                .filter(|r| r.problem == problem && r.optimizer == optimizer)
                .min_by(|a, b| a.best_f.unwrap().total_cmp(&b.best_f.unwrap()))
                .unwrap();
            let case = format!("{optimizer} on {problem} in {view}");
            let sweep = set.sweep(view, problem, optimizer).expect(&case);
            assert_eq!(sweep.source.view, view);
            assert_eq!(sweep.source.x, best.best_x, "{case}");
            assert_eq!(sweep.source.rep, best.rep, "{case}");
            let Outcome::Done(s) = &sweep.outcome else {
                panic!("{case}: {:?}", sweep.outcome)
            };
            assert_eq!(s.x, best.best_x);
            let id = if problem == "corridor" {
                "toy_tracking"
            } else {
                "fragile_check"
            };
            let check = set
                .downstream_of(view, problem, optimizer, id)
                .expect(&case);
            assert_eq!(check.source.x, best.best_x, "{case}");
            let figure = set.figure_of(view, problem, optimizer).expect(&case);
            assert_eq!(figure.source.x, best.best_x, "{case}");
        }
    }
    assert!(set.sweep("short", "corridor", "random").is_none());
    assert!(set.sweep("", "corridor", "ga").is_none());

    // The report shows each view's own sweeps, checks and figures.
    let md = read(dir.path(), "report.md");
    for view in ["fair", "short"] {
        let table = format!("tables/{view}-sweep_corridor_ga.csv");
        let rows = read(dir.path(), &table);
        // One row per variable, x* the view's best point.
        let best = &set.sweep(view, "corridor", "ga").unwrap().source.x;
        let xs: Vec<f64> = rows
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
            .collect();
        assert_eq!(&xs, best, "{table}");
        for chart in [
            "sweep_corridor_ga_1-2",
            "sweep_corridor_ga_1-2_zoom",
            "figure_corridor",
        ] {
            let file = format!("charts/{view}-{chart}.svg");
            assert!(dir.path().join(&file).is_file(), "{file}");
            assert!(md.contains(&format!("]({file})")), "{file} not linked");
        }
        assert!(
            read(
                dir.path(),
                &format!("tables/{view}-downstream_toy_tracking.csv")
            )
            .contains("corridor,ga,")
        );
    }
    assert!(!md.contains("stale"), "{md}");
    assert!(!md.contains("not swept"), "{md}");

    // Resuming reuses every check of both views.
    let (_, executed, again) = run_all(&exp, true);
    assert_eq!(
        (executed, again.computed, again.reused),
        (0, 0, done.computed)
    );
}
