//! The pipeline as a library: an experiment run, validated and reported without the CLI;
//! observers see every evaluation; the paper's claims are the path problem's section.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::observe::{Generation, Observer, RunInfo};
use optbench::pipeline::{self, RunOptions};
use optbench::record::RunRecord;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;

/// Counts the evaluations each run's generations report, and the runs that ended.
#[derive(Default)]
struct Evaluations {
    per_run: Mutex<BTreeMap<(String, String, u32), u64>>,
    ended: Mutex<Vec<(String, String, u32, u64)>>,
}

impl Observer for Evaluations {
    fn on_generation(&self, run: &RunInfo<'_>, g: &Generation<'_>) {
        let key = (run.problem.to_owned(), run.optimizer.to_owned(), run.rep);
        *self.per_run.lock().unwrap().entry(key).or_default() += g.values.len() as u64;
    }
    fn on_run_end(&self, run: &RunInfo<'_>, record: &RunRecord) {
        let row = (
            run.problem.to_owned(),
            run.optimizer.to_owned(),
            run.rep,
            record.evaluations,
        );
        self.ended.lock().unwrap().push(row);
    }
}

fn experiment(dir: &Path, body: &str) -> Experiment {
    let text = format!(
        "name = \"t\"\nseed = 3\nout = \"{}\"\n{body}",
        dir.display()
    );
    Experiment::parse(&text, &dir.join("t.toml"), &Registry::default()).unwrap()
}

#[test]
fn an_observer_attached_from_the_library_sees_every_evaluation() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    // DE's generations (15 x 2 = 30 points) do not divide 500: the last one is cut.
    let exp = experiment(
        &out,
        "repetitions = 3\n[budget]\nevaluations = 500\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n\
         [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
    );
    let seen = std::sync::Arc::new(Evaluations::default());
    let options = RunOptions::default().threads(2).observe(seen.clone());
    let done = pipeline::run(&Registry::default(), &exp, &options).unwrap();
    assert_eq!(done.summary.records.len(), 6);
    let per_run = seen.per_run.lock().unwrap();
    assert_eq!(per_run.len(), 6);
    for r in &done.summary.records {
        assert_eq!(r.evaluations, 500, "{}", r.optimizer);
        let key = (r.problem.clone(), r.optimizer.clone(), r.rep);
        assert_eq!(
            per_run[&key], 500,
            "{key:?}: the budget, counted by the observer"
        );
    }
    let ended = seen.ended.lock().unwrap();
    assert_eq!(ended.len(), 6);
    assert!(ended.iter().all(|e| e.3 == 500));
    // ... and the pipeline validated and rendered without the CLI.
    let finished = done.finished.expect("not a shard: validated and rendered");
    assert!(
        finished
            .report
            .files
            .iter()
            .any(|f| f.ends_with("report.md"))
    );
    assert!(out.join("validation.jsonl").is_file());
}

#[test]
fn a_bbob_report_has_no_paper_claims_and_the_paper_report_has_them() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let bbob_out = dir.path().join("bbob");
    let bbob = experiment(
        &bbob_out,
        "repetitions = 1\n[budget]\nevaluations = 200\n\
         [[suites]]\nid = \"bbob\"\nfunctions = \"1-2\"\ndimensions = [2]\ninstances = \"1-2\"\n\
         [[optimizers]]\nid = \"coa\"\n[[optimizers]]\nid = \"ga\"\n",
    );
    pipeline::run(&registry, &bbob, &RunOptions::default()).unwrap();
    let md = std::fs::read_to_string(bbob_out.join("report.md")).unwrap();
    assert!(!md.contains("The paper's claims"), "{md}");
    assert!(!md.contains("Tracking"), "{md}");
    // Nor the path problem's figures and tracking (downstream) figures: the sections that
    // draw a problem's figures and checks are generic, and bbob draws none.
    assert!(!md.contains("## Problem figures"), "{md}");
    assert!(!md.contains("## Downstream checks"), "{md}");
    assert!(charts_named(&bbob_out, &["figure_", "downstream_"]).is_empty());
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(bbob_out.join("summary.json")).unwrap())
            .unwrap();
    assert!(summary["sections"].get("claims").is_none() && summary.get("claims").is_none());
    assert!(
        summary["sections"]["coco"].is_object(),
        "the COCO suites' section"
    );

    let path_out = dir.path().join("path");
    let path = experiment(
        &path_out,
        "repetitions = 2\n[budget]\nevaluations = 300\n\
         [[problems]]\nid = \"path@s1\"\n\
         [[optimizers]]\nid = \"coa\"\n[[optimizers]]\nid = \"ga\"\n",
    );
    pipeline::run(&registry, &path, &RunOptions::default()).unwrap();
    let md = std::fs::read_to_string(path_out.join("report.md")).unwrap();
    assert!(
        md.contains("## The paper's claims against this run"),
        "{md}"
    );
    assert!(md.contains("## Problem figures"), "{md}");
    assert!(md.contains("## Downstream checks"), "{md}");
    let figures = charts_named(&path_out, &["figure_"]);
    let tracking = charts_named(&path_out, &["downstream_"]);
    assert!(
        !figures.is_empty() && !tracking.is_empty(),
        "{figures:?} {tracking:?}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path_out.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(
        summary["sections"]["claims"]["claims"]
            .as_array()
            .map(Vec::len),
        Some(4)
    );
    assert!(summary["sections"].get("coco").is_none(), "no COCO suite");
    // `optbench report DIR` from the library gives the same report.
    let before = std::fs::read(path_out.join("report.md")).unwrap();
    pipeline::report(&registry, &path_out, &[]).unwrap();
    assert_eq!(std::fs::read(path_out.join("report.md")).unwrap(), before);
}

#[test]
fn the_evaluation_log_writes_every_evaluation_as_a_json_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let exp = experiment(
        &out,
        "repetitions = 2\n[budget]\nevaluations = 120\n\
         [[problems]]\nid = \"sphere\"\ndim = 3\n[[optimizers]]\nid = \"de\"\n",
    );
    let path = dir.path().join("evaluations.jsonl");
    let log = std::sync::Arc::new(optbench::observe::EvaluationLog::create(&path).unwrap());
    let done = pipeline::run(
        &Registry::default(),
        &exp,
        &RunOptions::default().observe(log.clone()),
    )
    .unwrap();
    log.finish().unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 240, "2 runs x 120 evaluations");
    for r in &done.summary.records {
        let mine: Vec<&serde_json::Value> = lines.iter().filter(|l| l["rep"] == r.rep).collect();
        let evals: Vec<u64> = mine.iter().map(|l| l["eval"].as_u64().unwrap()).collect();
        assert_eq!(evals, (1..=120).collect::<Vec<_>>());
        // The lowest logged value and its point are the record's best.
        let best = mine
            .iter()
            .min_by(|a, b| {
                a["f"]
                    .as_f64()
                    .unwrap()
                    .total_cmp(&b["f"].as_f64().unwrap())
            })
            .unwrap();
        assert_eq!(best["f"].as_f64(), r.best_f);
        let x: Vec<f64> = serde_json::from_value(best["x"].clone()).unwrap();
        assert_eq!(x, r.best_x);
        // ... and f is the sphere at x (an independent evaluation: sum of squares).
        assert!((x.iter().map(|v| v * v).sum::<f64>() - r.best_f.unwrap()).abs() < 1e-12);
    }
}

/// The report part of a results directory: (files, bytes) of report.md, report.html,
/// charts/ and tables/.
fn report_size(dir: &Path) -> (usize, u64) {
    let mut files = 0;
    let mut bytes = 0;
    for name in ["report.md", "report.html"] {
        files += 1;
        bytes += std::fs::metadata(dir.join(name)).unwrap().len();
    }
    for sub in ["charts", "tables"] {
        for e in std::fs::read_dir(dir.join(sub)).unwrap() {
            files += 1;
            bytes += e.unwrap().metadata().unwrap().len();
        }
    }
    (files, bytes)
}

#[test]
fn a_suite_report_grows_with_functions_and_dimensions_not_instances() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let suite = |instances: &str, dims: &str| {
        format!(
            "repetitions = 1\n[budget]\nevaluations_per_dim = 20\n\
             [report]\nioh = false\ncoco = false\n\
             [[suites]]\nid = \"bbob\"\nfunctions = \"1-3\"\ndimensions = {dims}\ninstances = \"{instances}\"\n\
             [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n"
        )
    };
    let mut sizes = Vec::new();
    for (name, instances, dims) in [
        ("i2", "1-2", "[2, 3]"),
        ("i6", "1-6", "[2, 3]"),
        ("i6d4", "1-6", "[2, 3, 5, 10]"),
    ] {
        let out = dir.path().join(name);
        let exp = experiment(&out, &suite(instances, dims));
        pipeline::run(&registry, &exp, &RunOptions::default()).unwrap();
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        assert!(md.contains("## Per function and dimension"), "{md}");
        assert!(
            !md.contains("## Final values"),
            "no per-problem detail: {md}"
        );
        sizes.push(report_size(&out));
    }
    let [(f2, b2), (f6, b6), (f6d4, b6d4)] = sizes[..] else {
        unreachable!()
    };
    // Three times the instances: the same files, about the same bytes.
    assert_eq!(f6, f2, "files with 2 and 6 instances");
    assert!((b6 as f64) < 1.15 * b2 as f64, "bytes {b2} -> {b6}");
    // Twice the dimensions: more, since the report is per function and dimension.
    assert!(
        f6d4 > f6 && b6d4 > b6,
        "{f6} files {b6} bytes -> {f6d4} files {b6d4} bytes"
    );
    // Per-problem detail on request.
    let out = dir.path().join("detail");
    let text = suite("1-2", "[2]").replace("[report]\n", "[report]\nper_problem = true\n");
    let exp = experiment(&out, &text);
    pipeline::run(&registry, &exp, &RunOptions::default()).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Final values") && !md.contains("## Per function and dimension"));
}

/// The part of `md` from the heading `from` to the heading `to`.
fn between<'a>(md: &'a str, from: &str, to: &str) -> &'a str {
    let start = md
        .find(from)
        .unwrap_or_else(|| panic!("no `{from}` in {md}"));
    let end = md[start..].find(to).map_or(md.len(), |i| start + i);
    &md[start..end]
}

#[test]
fn a_suite_report_shows_the_detail_of_the_problems_asked_for_only() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("suite");
    let exp = experiment(
        &out,
        "repetitions = 1\n[budget]\nevaluations_per_dim = 20\n\
         [report]\nioh = false\ncoco = false\n\
         [[suites]]\nid = \"bbob\"\nfunctions = \"1-3\"\ndimensions = [2]\ninstances = \"1-2\"\n\
         [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
    );
    pipeline::run(&registry, &exp, &RunOptions::default()).unwrap();
    let labels: Vec<String> = exp.problems().iter().map(|p| p.label.clone()).collect();
    assert_eq!(labels.len(), 6);
    let asked = &labels[3];
    let detail_of = |md: &str| -> Vec<String> {
        let detail = between(md, "## Final values", "## Across problems");
        labels
            .iter()
            .filter(|l| detail.contains(&format!("`{l}`")))
            .cloned()
            .collect()
    };

    pipeline::report(&registry, &out, std::slice::from_ref(asked)).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Per function and dimension"), "{md}");
    assert_eq!(detail_of(&md), std::slice::from_ref(asked), "{md}");
    let charts: Vec<String> = std::fs::read_dir(out.join("charts"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("instance"))
        .collect();
    assert!(!charts.is_empty(), "the asked problem's charts");
    assert!(
        charts.iter().all(|n| n.contains("function_2_instance_2")),
        "{charts:?}"
    );

    // The same from the command line, two problems as a comma list; a problem that is not
    // in the results is an error naming the setting.
    let cli = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_optbench"))
            .arg("report")
            .arg(&out)
            .args(args)
            .output()
            .unwrap()
    };
    let two = format!("{},{}", labels[0], labels[5]);
    assert!(cli(&["--problem", &two]).status.success());
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert_eq!(detail_of(&md), [labels[0].clone(), labels[5].clone()]);
    let bad = cli(&["--problem", "bbob?dim=7&function=1&instance=1"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("`problems`"));

    // Without it, no per-problem detail again.
    pipeline::report(&registry, &out, &[]).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(!md.contains("## Final values"), "{md}");
}

/// The charts of `dir` whose file name starts with one of `prefixes`.
fn charts_named(dir: &Path, prefixes: &[&str]) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir.join("charts")) else {
        return Vec::new();
    };
    entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| prefixes.iter().any(|p| n.starts_with(p)))
        .collect()
}

/// An extension section named like a built-in key of `summary.json` (`runs`).
struct Shadow;

impl optbench::report::Section for Shadow {
    fn id(&self) -> &str {
        "runs"
    }
    fn render(&self, _: &optbench::report::SectionInput<'_>) -> optbench::report::SectionOutput {
        optbench::report::SectionOutput {
            blocks: Vec::new(),
            model: Some(serde_json::json!({"shadow": true})),
        }
    }
}

#[test]
fn a_section_named_like_a_built_in_key_cannot_shadow_it() {
    let dir = tempfile::tempdir().unwrap();
    let body = "repetitions = 3\n[budget]\nevaluations = 50\n\
                [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"random\"\n";
    let out = dir.path().join("out");
    let mut registry = Registry::default();
    registry.add_section(Shadow, &["sphere"]);
    let exp = experiment(&out, body);
    pipeline::run(&registry, &exp, &RunOptions::default().threads(2)).unwrap();
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    let summary: serde_json::Value = serde_json::from_str(&text).unwrap();
    // The built-in key keeps the report's count of runs (3): with a second top-level
    // `runs` key, a JSON reader takes the last one, the section's. The section's model is
    // under its own namespace.
    assert_eq!(summary["runs"], 3, "{text}");
    assert_eq!(
        summary["sections"]["runs"],
        serde_json::json!({"shadow": true})
    );
}

/// Every registered section is in the report of each problem it is registered for (its
/// model under `sections.<id>` of `summary.json`), and in no other: expectations from the
/// registry, so a section added with one registration line is checked untouched.
#[test]
fn every_registered_section_is_in_the_reports_of_its_problems_only() {
    let registry = Registry::default();
    let sections = registry.sections();
    assert!(!sections.is_empty());
    let dir = tempfile::tempdir().unwrap();
    // Random search serves every kind of problem (noise, integers, constraints, two
    // objectives), so every registered section's problems can be run.
    let report_of = |problem: &str| -> serde_json::Value {
        let out = dir.path().join(problem);
        let exp = experiment(
            &out,
            &format!(
                "repetitions = 2\n[budget]\nevaluations = 60\n\
                 [report]\nsweeps = false\ndownstream = false\nioh = false\n\
                 [[problems]]\nid = \"{problem}\"\n\
                 [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"random@paper\"\n"
            ),
        );
        pipeline::run(&registry, &exp, &RunOptions::default().threads(2)).unwrap();
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
    };
    for &(id, problems) in &sections {
        for problem in problems {
            let summary = report_of(problem);
            assert!(
                summary["sections"][id].is_object(),
                "section `{id}` missing from the report of `{problem}`: {}",
                summary["sections"]
            );
            for &(other, theirs) in &sections {
                if !theirs.contains(problem) {
                    assert!(
                        summary["sections"].get(other).is_none(),
                        "section `{other}` in the report of `{problem}`"
                    );
                }
            }
        }
    }
    // A problem no section is registered for: no `sections` at all.
    let plain = registry
        .problems()
        .into_iter()
        .map(|l| l.id)
        .find(|p| sections.iter().all(|(_, ps)| !ps.contains(p)))
        .expect("a problem without a section");
    assert!(report_of(&plain).get("sections").is_none());
}

/// A whole suite (COCO's 24 functions in its six dimensions, every registered optimiser)
/// keeps its report (report.md, report.html, charts/, tables/) within 200 files and 10 MB.
#[test]
fn a_full_suite_report_stays_within_200_files_and_10_mb() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("suite");
    let optimizers: String = registry
        .optimizers()
        .iter()
        .map(|o| format!("[[optimizers]]\nid = \"{}\"\n", o.id))
        .collect();
    let exp = experiment(
        &out,
        &format!(
            "repetitions = 1\n[budget]\nevaluations_per_dim = 20\n\
             [report]\nsweeps = false\ndownstream = false\nioh = false\ncoco = false\n\
             [[suites]]\nid = \"bbob\"\nfunctions = \"1-24\"\ndimensions = [2, 3, 5, 10, 20, 40]\n\
             instances = \"1-2\"\n{optimizers}"
        ),
    );
    pipeline::run(&registry, &exp, &RunOptions::default().threads(2)).unwrap();
    let (files, bytes) = report_size(&out);
    eprintln!(
        "{} optimisers: {files} files, {bytes} bytes",
        registry.optimizers().len()
    );
    assert!(files <= 200, "{files} files");
    assert!(bytes <= 10_000_000, "{bytes} bytes");
}

/// The reports of experiments/bbob-constrained.toml and bbob-biobj.toml, at their size in
/// functions x dimensions (the whole constrained suite in 2 and 5-D with both optimisers;
/// all 55 bbob-biobj functions in 2 and 5-D) but with 2 instances and 20 x d evaluations,
/// keep their report (report.md, report.html, charts/, tables/) within 200 files and
/// 10 MB: per-problem detail is pooled per function and dimension, and the COCO section
/// draws one figure per suite and dimension.
#[test]
fn constrained_and_biobj_reports_stay_within_200_files_and_10_mb() {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    for (name, suite, optimizers) in [
        (
            "constrained",
            "id = \"bbob-constrained\"\nfunctions = \"1-54\"",
            "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"de\"\n",
        ),
        (
            "biobj",
            "id = \"bbob-biobj\"\nfunctions = \"1-55\"",
            "[[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"random@paper\"\n",
        ),
    ] {
        let out = dir.path().join(name);
        let exp = experiment(
            &out,
            &format!(
                "repetitions = 1\n[budget]\nevaluations_per_dim = 20\n\
                 [report]\nsweeps = false\ndownstream = false\nioh = false\n\
                 [[suites]]\n{suite}\ndimensions = [2, 5]\ninstances = \"1-2\"\n{optimizers}"
            ),
        );
        pipeline::run(&registry, &exp, &RunOptions::default().threads(2)).unwrap();
        let (files, bytes) = report_size(&out);
        eprintln!("{name}: {files} files, {bytes} bytes");
        assert!(files <= 200, "{name}: {files} files");
        assert!(bytes <= 10_000_000, "{name}: {bytes} bytes");
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        assert!(
            md.contains("runtime ECDFs per dimension and function group"),
            "{md}"
        );
    }
}
