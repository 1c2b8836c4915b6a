//! The exports (`ioh/`, `coco/`) are rewritten exactly when their inputs change: a second
//! rendering of the same records writes none of their files, a changed record, a missing
//! file or a file of another size rewrites them all, and what is written is what a
//! fresh rendering writes.

use optbench::experiment::Experiment;
use optbench::record::RunRecord;
use optbench::report::ReportSettings;
use optbench::store::validation::ValidationSet;
use optbench::{Registry, pipeline};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const EXPERIMENT: &str = r#"
name = "stamp"
seed = 3
repetitions = 1

[budget]
evaluations_per_dim = 60

[[suites]]
id = "bbob"
functions = [1, 8]
dimensions = [2]
instances = "1-2"

[[optimizers]]
id = "random"

[[optimizers]]
id = "ga"
"#;

fn settings() -> ReportSettings {
    ReportSettings {
        sweeps: false,
        downstream: false,
        ..ReportSettings::default()
    }
}

/// The runs of the experiment (run into `out`) and their stored validation.
fn runs(out: &Path) -> (Vec<RunRecord>, ValidationSet) {
    let registry = Registry::default();
    let exp = Experiment::parse(EXPERIMENT, Path::new("stamp.toml"), &registry)
        .unwrap()
        .with_out(out.to_path_buf());
    let records = optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap()
    .records;
    let validation =
        optbench::validate::run(exp.problems(), &records, &settings().validation(), Some(2))
            .unwrap();
    (records, validation)
}

fn render(dir: &Path, records: &[RunRecord], validation: &ValidationSet) -> Vec<PathBuf> {
    pipeline::render(&Registry::default(), dir, records, validation, &settings())
        .unwrap()
        .files
}

/// Every file under `dir/ioh` and `dir/coco` (the stamps included), by relative path.
fn exports(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, at: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(at).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().to_path_buf();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    for sub in ["ioh", "coco"] {
        walk(dir, &dir.join(sub), &mut out);
    }
    out
}

/// A `.dat` file of each export, overwritten with as many other bytes.
fn scribble(dir: &Path, files: &[PathBuf]) -> Vec<PathBuf> {
    let mut done = Vec::new();
    for sub in ["ioh", "coco"] {
        let f = files
            .iter()
            .find(|f| f.starts_with(dir.join(sub)) && f.extension().is_some_and(|e| e == "dat"))
            .unwrap_or_else(|| panic!("no .dat file in {sub}/"));
        let len = std::fs::metadata(f).unwrap().len() as usize;
        std::fs::write(f, vec![b'#'; len]).unwrap();
        done.push(f.clone());
    }
    done
}

#[test]
fn unchanged_inputs_keep_the_exports_and_changed_ones_rewrite_them() {
    let dir = tempfile::tempdir().unwrap();
    let (mut records, validation) = runs(&dir.path().join("run"));
    let d = &dir.path().join("report");
    let first = render(d, &records, &validation);
    for sub in ["ioh", "coco"] {
        let stamp = std::fs::read_to_string(d.join(sub).join(".optbench-stamp")).unwrap();
        assert!(
            stamp.starts_with("optbench export stamp\nformat "),
            "{stamp}"
        );
    }
    let written = exports(d);

    // Same records: nothing of the exports is written again (a file edited to the same
    // size stays as edited), and the same files are listed.
    let edited = scribble(d, &first);
    assert_eq!(render(d, &records, &validation), first);
    for f in &edited {
        assert!(std::fs::read(f).unwrap().iter().all(|&b| b == b'#'));
    }

    // A file of another size (here: removed) rewrites the export.
    std::fs::remove_file(&edited[0]).unwrap();
    assert_eq!(render(d, &records, &validation), first);
    assert_eq!(
        exports(d)[edited[0].strip_prefix(d).unwrap()],
        written[edited[0].strip_prefix(d).unwrap()]
    );

    // A changed record rewrites both exports, as a fresh rendering writes them.
    let edited = scribble(d, &first);
    let run = records.iter_mut().find(|r| !r.trace.is_empty()).unwrap();
    run.evaluations += 1;
    render(d, &records, &validation);
    let fresh = tempfile::tempdir().unwrap();
    render(fresh.path(), &records, &validation);
    let (now, want) = (exports(d), exports(fresh.path()));
    assert_eq!(
        now.keys().collect::<Vec<_>>(),
        want.keys().collect::<Vec<_>>()
    );
    for (rel, bytes) in &want {
        assert!(
            &now[rel] == bytes,
            "{} differs from a fresh rendering",
            rel.display()
        );
    }
    assert_ne!(now, written, "the changed run is in the exports");
    for f in &edited {
        assert!(!std::fs::read(f).unwrap().contains(&b'#'));
    }
}

#[test]
fn a_rewrite_removes_the_files_of_the_old_stamp_it_no_longer_writes_and_nothing_else() {
    let dir = tempfile::tempdir().unwrap();
    let (records, validation) = runs(&dir.path().join("run"));
    let d = &dir.path().join("report");
    render(d, &records, &validation);
    assert!(d.join("ioh/ga").is_dir() && d.join("coco/ga").is_dir());
    std::fs::write(d.join("ioh/notes.txt"), "mine").unwrap();
    std::fs::create_dir_all(d.join("coco/ga/mine")).unwrap();
    std::fs::write(d.join("coco/ga/mine/x.txt"), "mine").unwrap();
    // Without ga: its files go, and its folders where nothing else is in them.
    let random: Vec<RunRecord> = records
        .iter()
        .filter(|r| r.optimizer == "random")
        .cloned()
        .collect();
    render(d, &random, &validation);
    assert!(!d.join("ioh/ga").exists());
    assert_eq!(
        std::fs::read_to_string(d.join("ioh/notes.txt")).unwrap(),
        "mine"
    );
    assert_eq!(
        std::fs::read_to_string(d.join("coco/ga/mine/x.txt")).unwrap(),
        "mine"
    );
    std::fs::remove_file(d.join("ioh/notes.txt")).unwrap();
    std::fs::remove_dir_all(d.join("coco/ga")).unwrap();
    let fresh = tempfile::tempdir().unwrap();
    render(fresh.path(), &random, &validation);
    assert_eq!(exports(d), exports(fresh.path()));
}
