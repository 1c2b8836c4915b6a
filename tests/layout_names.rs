//! The results directory's file names are spelled in one place, `crates/store/src/layout.rs`:
//! no other library source holds them as literals (a test module or a comment may). The
//! names come from the layout itself, so a name added there is checked here untouched.

mod common;

use common::{before_tests, rust_sources};
use optbench::store::layout;
use std::path::Path;

/// The quoted literals that spell a name of the layout: each file name exactly
/// (`"results.jsonl"`), each folder as the start of a path (`"charts/`).
fn needles() -> Vec<String> {
    let files = [
        layout::MARKER_FILE,
        layout::MANIFEST_FILE,
        layout::LOCK_FILE,
        layout::EXPERIMENT_FILE,
        layout::GRID_FILE,
        layout::PROVENANCE_FILE,
        layout::RESULTS_FILE,
        layout::VALIDATION_FILE,
        layout::REPORT_MD,
        layout::REPORT_HTML,
        layout::SUMMARY_FILE,
    ];
    let folders = [
        layout::INPUTS_DIR,
        layout::TABLES_DIR,
        layout::CHARTS_DIR,
        layout::IOH_DIR,
        layout::COCO_DIR,
        layout::LOGS_DIR,
    ];
    files
        .iter()
        .map(|f| format!("\"{f}\""))
        .chain(folders.iter().map(|d| format!("\"{d}/")))
        .collect()
}

/// `file:line: text` of every literal of `needles` in the code of `text` (comments and
/// the unit-test module left out).
fn literals(file: &str, text: &str, needles: &[String]) -> Vec<String> {
    before_tests(text)
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with("//"))
        .filter(|(_, l)| needles.iter().any(|n| l.contains(n.as_str())))
        .map(|(i, l)| format!("{file}:{}: {}", i + 1, l.trim()))
        .collect()
}

#[test]
fn the_detector_finds_a_literal_and_skips_comments_and_tests() {
    let needles = needles();
    let text = "fn a() {\n    let p = dir.join(\"results.jsonl\");\n    // \"grid.json\"\n    \
                let c = format!(\"charts/{x}.svg\");\n}\n#[cfg(test)]\nmod tests {\n    \
                const X: &str = \"report.md\";\n}\n";
    assert_eq!(
        literals("x.rs", text, &needles),
        [
            "x.rs:2: let p = dir.join(\"results.jsonl\");",
            "x.rs:4: let c = format!(\"charts/{x}.svg\");"
        ]
    );
}

#[test]
fn results_directory_names_are_spelled_only_in_the_layout() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_sources(&root.join("src"), &mut files);
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        rust_sources(&e.path().join("src"), &mut files);
    }
    let layout_rs = root.join("crates/store/src/layout.rs");
    assert!(
        files.contains(&layout_rs),
        "the layout is among the sources"
    );
    let needles = needles();
    let mut found = Vec::new();
    for f in files.iter().filter(|f| **f != layout_rs) {
        let text = std::fs::read_to_string(f).unwrap();
        let name = f.strip_prefix(root).unwrap().display().to_string();
        found.extend(literals(&name, &text, &needles));
    }
    assert!(
        found.is_empty(),
        "names of the results directory spelled outside crates/store/src/layout.rs (use its \
         constants or ResultsDir):\n{}",
        found.join("\n")
    );
}
