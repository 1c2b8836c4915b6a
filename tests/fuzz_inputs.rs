//! Property tests over every input a user hands optbench: experiment files, problem and
//! optimiser specifications, scenario files and results.jsonl lines. Random, truncated
//! and mutated inputs give `Ok` or an error, never a panic, an abort or a hang: each case
//! must also finish within a time bound.
//!
//! Case counts: experiment files 256, specifications 512, scenario files 256, results
//! lines 256.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::registry::Spec;
use optbench_problems::path::Scenario;
use proptest::prelude::*;
use std::path::Path;
use std::time::{Duration, Instant};

/// The most one case may take (a hang shows as a failure, not as a stuck test).
const CASE_BOUND: Duration = Duration::from_secs(10);

const EXPERIMENT: &str = r#"name = "fuzz"
seed = 7
repetitions = 2
[budget]
evaluations = 100
iterations = 5
[[problems]]
id = "rastrigin"
dim = 3
instance = 2
[[problems]]
id = "path@s1"
nop = 20
[[optimizers]]
id = "coa@paper"
motion_coeff = 2.0
[[optimizers]]
id = "ga"
pop_size = 10
[downstream]
every_run = false
[report]
alpha = 0.05
sweep = { points = 11 }
"#;

const SCENARIO: &str = r#"name = "fuzz"
start = [0.01, 0.01]
goal = [0.05, 0.08]
[bounds]
x = [0.0, 0.1]
y = [0.0, 0.1]
[[obstacles.circles]]
centre = [0.03, 0.05]
radius = 0.01
[[obstacles.rectangles]]
min = [0.06, 0.02]
max = [0.08, 0.03]
[provenance]
start = "made up"
"#;

/// Pieces that have broken parsers before: non-finite and out-of-range numbers, stray
/// brackets and quotes, huge sizes, duplicate keys.
const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "-1",
    "0",
    "1e999",
    "18446744073709551616",
    "4294967295",
    "[",
    "]",
    "{",
    "}",
    "\"",
    "'",
    "=",
    "\n",
    ",",
    ".",
    "@",
    "?",
    "&",
    "[[problems]]",
    "[[optimizers]]",
    "[report]",
    "dim = 1000000",
    "pop_size = 1000000000",
    "repetitions = 0",
    "nop = 1",
    "circles = 100000",
    "points = 100000000",
    "[1, 2, 3]",
    "id = \"path@s9\"",
    "\u{0}",
    "é",
];

/// One edit of a text: truncate, delete a range, insert a token, or replace a byte.
#[derive(Debug, Clone)]
enum Edit {
    Truncate(usize),
    Delete(usize, usize),
    Insert(usize, usize),
    Byte(usize, u8),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let edit = prop_oneof![
        any::<usize>().prop_map(Edit::Truncate),
        (any::<usize>(), 0usize..12).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(a, t)| Edit::Insert(a, t)),
        (any::<usize>(), any::<u8>()).prop_map(|(a, b)| Edit::Byte(a, b)),
    ];
    proptest::collection::vec(edit, 1..5)
}

fn apply(base: &str, edits: &[Edit]) -> String {
    let mut b = base.as_bytes().to_vec();
    for e in edits {
        let at = |i: usize, len: usize| if len == 0 { 0 } else { i % (len + 1) };
        match *e {
            Edit::Truncate(i) => b.truncate(at(i, b.len())),
            Edit::Delete(i, n) => {
                let s = at(i, b.len());
                let end = (s + n).min(b.len());
                b.drain(s..end);
            }
            Edit::Insert(i, t) => {
                let s = at(i, b.len());
                b.splice(s..s, TOKENS[t].bytes());
            }
            Edit::Byte(i, v) => {
                if !b.is_empty() {
                    let s = i % b.len();
                    b[s] = v;
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn bounded<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    assert!(t.elapsed() < CASE_BOUND, "{what} took {:?}", t.elapsed());
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mutated_experiment_files_never_panic(edits in edits()) {
        let registry = Registry::default();
        let text = apply(EXPERIMENT, &edits);
        let r = bounded(&text, || Experiment::parse(&text, Path::new("fuzz.toml"), &registry));
        if let Err(e) = r {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("fuzz.toml: "), "{msg}");
        }
    }

    #[test]
    fn mutated_scenario_files_never_panic(edits in edits()) {
        let text = apply(SCENARIO, &edits);
        let r = bounded(&text, || Scenario::from_toml(&text, "fuzz.toml"));
        if let Err(e) = r {
            prop_assert!(e.to_string().contains("fuzz.toml"), "{e}");
        }
    }
}

/// Spec text: a real id and preset, then `key=value` pairs from real keys and tricky
/// values, or plain noise.
fn spec_text() -> impl Strategy<Value = String> {
    let ids = prop::sample::select(vec![
        "sphere",
        "rastrigin",
        "rosenbrock",
        "michalewicz",
        "path",
        "path@s2",
        "coa",
        "coa@paper",
        "ga@paper",
        "random",
        "random@paper",
        "nope",
        "",
    ]);
    let keys = prop::sample::select(vec![
        "dim",
        "instance",
        "rotate",
        "lower",
        "upper",
        "nop",
        "n",
        "scenario",
        "circles",
        "rects",
        "phi_d",
        "pop_size",
        "batch",
        "eggs_max",
        "eggs_min",
        "n_max",
        "n_init",
        "max_iter",
        "elite_count",
        "kill_frac",
        "omega",
        "x",
    ]);
    let values = prop::sample::select(vec![
        "2",
        "0",
        "-3",
        "1e999",
        "nan",
        "inf",
        "1000000000",
        "true",
        "[1,2]",
        "[-1,1]",
        "[]",
        "random",
        "s1",
        "\"s\"",
        "0.5",
        "18446744073709551616",
        "",
    ]);
    let pairs = proptest::collection::vec((keys, values), 0..4);
    prop_oneof![
        (ids, pairs).prop_map(|(id, pairs)| {
            let q: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
            if q.is_empty() {
                id.to_owned()
            } else {
                format!("{id}?{}", q.join("&"))
            }
        }),
        "[a-z@?&=,.0-9\\[\\]_-]{0,40}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn random_specifications_never_panic(text in spec_text()) {
        let registry = Registry::default();
        bounded(&text, || {
            if let Ok(spec) = text.parse::<Spec>() {
                let _ = registry.problem(&spec);
                let _ = registry.optimizer(&spec);
            }
        });
    }
}

/// The lines of a results.jsonl written by a real run.
fn good_lines() -> Vec<String> {
    static LINES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    LINES
        .get_or_init(|| {
            let registry = Registry::default();
            let dir = tempfile::tempdir().unwrap();
            let text = "repetitions = 2\n[budget]\nevaluations = 30\n\
                        [[problems]]\nid = \"sphere\"\ndim = 2\n\
                        [[optimizers]]\nid = \"random\"\nbatch = 10\n";
            let exp = Experiment::parse(text, Path::new("r.toml"), &registry)
                .unwrap()
                .with_out(dir.path().to_path_buf());
            optbench::pipeline::run_records(&exp, &optbench::pipeline::RunOptions::default())
                .unwrap();
            let jsonl = std::fs::read_to_string(dir.path().join("results.jsonl")).unwrap();
            jsonl.lines().map(str::to_owned).collect()
        })
        .clone()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mutated_results_lines_never_panic(edits in edits(), middle in any::<bool>()) {
        let lines = good_lines();
        let bad = apply(&lines[0], &edits);
        let text = if middle {
            format!("{bad}\n{}\n", lines[1])
        } else {
            format!("{}\n{bad}", lines[1])
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("results.jsonl");
        std::fs::write(&path, &text).unwrap();
        let r = bounded(&text, || optbench::store::io::read_results(&path));
        match r {
            Ok((records, _)) => prop_assert!(records.len() <= 2),
            Err(e) => prop_assert!(e.to_string().contains("results.jsonl"), "{e}"),
        }
    }
}

/// A real plugin and one of its integer parameters: `(kind, id, key)`.
const INTEGER_PARAMS: &[(&str, &str, &str)] = &[
    ("problem", "sphere", "dim"),
    ("problem", "rastrigin", "instance"),
    ("problem", "bbob", "dim"),
    ("problem", "bbob", "function"),
    ("problem", "bbob", "instance"),
    ("problem", "path", "nop"),
    ("problem", "path", "n"),
    ("problem", "path@s2", "nop"),
    ("optimizer", "ga", "pop_size"),
    ("optimizer", "ga@paper", "elite_count"),
    ("optimizer", "coa", "n_init"),
    ("optimizer", "coa", "eggs_max"),
    ("optimizer", "coa@paper", "n_clusters"),
    ("optimizer", "de", "popsize"),
    ("optimizer", "pso", "swarm"),
    ("optimizer", "pso", "informants"),
    ("optimizer", "cuckoo_search", "nests"),
    ("optimizer", "cmaes", "popsize"),
    ("optimizer", "random", "batch"),
];

/// Integers no parameter can hold: beyond u32, beyond i64 (TOML's integers), beyond
/// u64, and negative ones beyond i64.
fn huge_integer() -> impl Strategy<Value = String> {
    prop_oneof![
        (u64::from(u32::MAX) + 1..=i64::MAX as u64).prop_map(|n| n.to_string()),
        (i64::MAX as u64 + 1..=u64::MAX).prop_map(|n| n.to_string()),
        (any::<u64>(), 0u32..1000).prop_map(|(n, k)| format!("{n}{k:03}")),
        (0..=u64::MAX).prop_map(|n| format!("-{n}0")),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// An integer parameter out of every range is `Ok` (a parameter that takes any
    /// integer) or an error naming the key and the plugin's label, in the spec parser or
    /// the plugin's parameters alike.
    #[test]
    fn integer_overflows_name_the_key(
        which in 0..INTEGER_PARAMS.len(),
        big in huge_integer(),
        in_array in any::<bool>(),
    ) {
        let (kind, id, key) = INTEGER_PARAMS[which];
        let value = if in_array { format!("[{big}]") } else { big.clone() };
        let text = format!("{id}?{key}={value}");
        let registry = Registry::default();
        let error = bounded(&text, || match text.parse::<Spec>() {
            Err(e) => Some(e.to_string()),
            // What the command line does with a spec: its parameters become TOML.
            Ok(spec) if toml::Table::try_from(&spec.params).is_err() => {
                Some(format!("{text}: its parameters are no TOML"))
            }
            Ok(spec) if kind == "problem" => registry.problem(&spec).err().map(|e| e.to_string()),
            Ok(spec) => registry.optimizer(&spec).err().map(|e| e.to_string()),
        });
        if let Some(msg) = error {
            prop_assert!(msg.contains(&format!("`{key}`")), "{text}: {msg}");
            prop_assert!(msg.contains(&format!("{id}?{key}=")), "{text}: {msg}");
        }
    }
}
