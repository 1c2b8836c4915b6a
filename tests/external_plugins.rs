//! External plugins (docs/protocol.md) under `optbench run`: a zoo of misbehaving
//! optimisers (tests/plugins/fault.sh) each fails its own run with its reason, exit 3,
//! no process left behind and the other runs intact; a changed plugin version is refused
//! on resume; `optbench plugin check` fails a plugin that ignores its seed. The Python
//! and JavaScript plugins run with built-ins in one experiment and reproduce at any
//! thread count (skipped, with the reason printed, where python3 or node is absent).

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const B: &str = env!("CARGO_BIN_EXE_optbench");

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Whether `program --version` runs.
fn have(program: &str) -> bool {
    Command::new(program)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

fn run(file: &Path, extra: &[&str]) -> Output {
    Command::new(B)
        .arg("run")
        .arg(file)
        .args(["--quiet"])
        .args(extra)
        .output()
        .unwrap()
}

fn records(dir: &Path) -> Vec<Value> {
    std::fs::read_to_string(dir.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// Whether `pid` is a live process (a zombie is not).
fn alive(pid: u32) -> bool {
    match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
        Ok(stat) => {
            let state = stat
                .rsplit(')')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .next();
            state != Some("Z") && state != Some("X")
        }
        Err(_) => false,
    }
}

/// The fault zoo: (mode, extra settings of its plugin table, what the message says).
const ZOO: [(&str, &str, &str); 16] = [
    ("hang-start", "", "timeout(start, 1 s)"),
    ("hang-ask", "", "timeout(ask, 1 s)"),
    ("crash", "", "exited(1)"),
    ("early-exit", "", "exited(0)"),
    ("garbage", "", "protocol(ask): not JSON"),
    ("wrong-count", "", "protocol(ask): 2 ids for 1 points"),
    (
        "wrong-dim",
        "",
        "protocol(ask): point 0 has 3 coordinates, the problem has 2",
    ),
    (
        "out-of-bounds",
        "",
        "protocol(ask): point 0 is outside the bounds",
    ),
    ("nan", "", "protocol(ask): field `points[0][1]`"),
    ("slow", "run = 1.0,", "no reply within the run deadline"),
    ("memory", "", "memory limit of 64.0 MiB"),
    ("grandchild", "", "exited(1)"),
    (
        "closes",
        "",
        "closed: the plugin closed its protocol channel",
    ),
    ("huge-line", "", "a reply line longer than 64 MiB"),
    ("protocol-2", "", "plugin speaks 2, optbench supports 1..1"),
    ("error", "", "plugin(invalid_params): x must be 2"),
];

#[test]
fn every_fault_fails_its_own_run_with_its_reason_and_leaves_no_process() {
    let dir = tempfile::tempdir().unwrap();
    let pids = dir.path().join("pids");
    let script = repo().join("tests/plugins/fault.sh");
    let mut toml = String::from(
        "name = \"zoo\"\nseed = 3\nrepetitions = 2\nout = \"out\"\n\
         [budget]\nevaluations = 20\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n\
         [[optimizers]]\nid = \"random\"\n\
         [[optimizers]]\nid = \"good\"\n",
    );
    let table = |id: &str, mode: &str, extra: &str| {
        format!(
            "[plugins.{id}]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"{mode}\"]\n\
             memory = \"64MiB\"\nenv = {{ OPTBENCH_TEST_PIDS = {pids:?} }}\n\
             deadlines = {{ startup = 10, message = 1.0, {extra} stop = 2 }}\n"
        )
    };
    toml.push_str(&table("good", "good", ""));
    // protocol-2 fails its hello, which the experiment needs before any run: it is tried
    // on its own below.
    for (mode, extra, _) in ZOO.iter().filter(|z| z.0 != "protocol-2") {
        toml.push_str(&format!("[[optimizers]]\nid = \"{mode}\"\n"));
        toml.push_str(&table(mode, mode, extra));
    }
    let file = dir.path().join("zoo.toml");
    std::fs::write(&file, &toml).unwrap();
    let out = run(&file, &["--threads", "2"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    let recs = records(&dir.path().join("out"));
    assert_eq!(recs.len(), 2 * (2 + ZOO.len() - 1), "{stderr}");
    for r in &recs {
        let optimizer = r["optimizer"].as_str().unwrap();
        match ZOO.iter().find(|z| z.0 == optimizer) {
            None => {
                // The built-in and the good plugin: complete runs, whatever the others did.
                assert_eq!(r["status"], "ok", "{r}");
                assert_eq!(r["evaluations"], 20, "{r}");
            }
            Some((mode, _, says)) => {
                assert_eq!(r["status"], "failed", "{mode}: {r}");
                let message = r["message"].as_str().unwrap();
                assert!(message.contains(says), "{mode}: {message}");
                assert_eq!(
                    r["best_f"],
                    Value::Null,
                    "{mode}: a failed run keeps no result"
                );
            }
        }
    }
    // A hang ends within its deadline (1 s) and the kill's grace.
    for r in recs.iter().filter(|r| r["optimizer"] == "hang-ask") {
        let seconds = r["seconds"].as_f64().unwrap();
        assert!(seconds < 2.5, "hang-ask ran {seconds} s");
    }
    // The plugin's stderr is in the run's log.
    let log = dir.path().join("out/plugins/sphere_dim_2_crash_0.log");
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(
        text.contains("crashing on purpose"),
        "{}: {text:?}",
        log.display()
    );
    let started: Vec<u32> = std::fs::read_to_string(&pids)
        .unwrap()
        .lines()
        .map(|l| l.trim().parse().unwrap())
        .collect();
    assert!(started.len() > 2 * ZOO.len(), "{started:?}");
    let left: Vec<u32> = started.into_iter().filter(|p| alive(*p)).collect();
    assert!(left.is_empty(), "processes left behind: {left:?}");
    // A plugin that speaks another protocol version is refused before anything runs.
    let refused = toml.replace("\"hang-start\"]", "\"protocol-2\"]");
    std::fs::write(&file, refused).unwrap();
    let out = run(&file, &["--out", dir.path().join("two").to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(
            "plugins.hang-start: protocol(hello): plugin speaks 2, optbench supports 1..1"
        ),
        "{stderr}"
    );
}

#[test]
fn fifty_crashing_runs_leave_no_process_behind() {
    let dir = tempfile::tempdir().unwrap();
    let pids = dir.path().join("pids");
    let script = repo().join("tests/plugins/fault.sh");
    let toml = format!(
        "name = \"crashes\"\nrepetitions = 50\nout = \"out\"\n[budget]\nevaluations = 10\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"grandchild\"\n\
         [plugins.grandchild]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"grandchild\"]\n\
         env = {{ OPTBENCH_TEST_PIDS = {pids:?} }}\n"
    );
    let file = dir.path().join("crashes.toml");
    std::fs::write(&file, toml).unwrap();
    let out = run(&file, &["--threads", "2"]);
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let recs = records(&dir.path().join("out"));
    assert_eq!(recs.len(), 50);
    assert!(recs.iter().all(|r| r["status"] == "failed"));
    let started: Vec<u32> = std::fs::read_to_string(&pids)
        .unwrap()
        .lines()
        .map(|l| l.trim().parse().unwrap())
        .collect();
    // Each run: the plugin and its grandchild (and the hello process at load).
    assert!(started.len() >= 100, "{}", started.len());
    let left: Vec<u32> = started.into_iter().filter(|p| alive(*p)).collect();
    assert!(left.is_empty(), "processes left behind: {left:?}");
}

#[test]
fn resuming_after_the_plugin_changed_version_is_refused_naming_the_change() {
    let dir = tempfile::tempdir().unwrap();
    let script = repo().join("tests/plugins/fault.sh");
    let requests = dir.path().join("requests.jsonl");
    let toml = |version: u32, reps: u32| {
        // `reps` stays 2: repetitions are part of the fingerprint.
        format!(
            "name = \"v\"\nrepetitions = {reps}\nout = \"out\"\n[budget]\nevaluations = 10\n\
             [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"good\"\n\
             [plugins.good]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"good\"]\n\
             env = {{ FAULT_VERSION = \"{version}\", OPTBENCH_TEST_REQUESTS = {requests:?} }}\n"
        )
    };
    let file = dir.path().join("v.toml");
    std::fs::write(&file, toml(1, 2)).unwrap();
    assert_eq!(run(&file, &[]).status.code(), Some(0));
    let first = records(&dir.path().join("out"));
    assert_eq!(first[0]["plugin"]["identity"]["version"], "1");
    assert_eq!(first[0]["plugin"]["config"]["x"], 1);
    // The same plugin: resume finds every run done.
    let out = run(&file, &["--resume"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("0 now, 2 resumed"), "{stderr}");
    // Another version: refused, naming it.
    std::fs::write(&file, toml(2, 2)).unwrap();
    let out = run(&file, &["--resume"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(
            "optimizer `good` changed since its records were written (version \"1\" -> \"2\")"
        ),
        "{stderr}"
    );
    assert_eq!(records(&dir.path().join("out")), first, "nothing was lost");
    // Every request optbench sent has the fields the protocol's JSON Schema requires.
    let schema: Value = serde_json::from_str(
        &std::fs::read_to_string(repo().join("docs/protocol.schema.json")).unwrap(),
    )
    .unwrap();
    let sent = std::fs::read_to_string(&requests).unwrap();
    let mut types = std::collections::BTreeSet::new();
    for line in sent.lines() {
        let m: Value = serde_json::from_str(line).unwrap();
        let kind = m["type"].as_str().unwrap();
        let def = match kind {
            "hello" => "hello_request",
            k => k,
        };
        let required = schema["$defs"][def]["required"]
            .as_array()
            .unwrap_or_else(|| panic!("{def}"));
        for field in required {
            let field = field.as_str().unwrap();
            assert!(m.get(field).is_some(), "{kind} lacks `{field}`: {line}");
        }
        types.insert(kind.to_owned());
    }
    let all: Vec<&str> = ["ask", "hello", "start", "stop", "tell"].to_vec();
    assert_eq!(types.iter().map(String::as_str).collect::<Vec<_>>(), all);
}

#[test]
fn plugin_check_fails_a_plugin_that_ignores_its_seed() {
    let script = repo().join("tests/plugins/fault.sh");
    let out = Command::new(B)
        .args(["plugin", "check", "--dim", "2", "--"])
        .arg("sh")
        .arg(&script)
        .arg("good")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{stdout}");
    assert!(
        stdout.contains("FAIL  seed 2: the same trace (the plugin ignores its seed)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("pass  seed 1, fresh process: the same trace, bit for bit"),
        "{stdout}"
    );
    assert!(
        stdout.ends_with("verdict: the plugin does not conform\n"),
        "{stdout}"
    );
}

#[test]
fn plugin_check_passes_the_javascript_plugin() {
    if !have("node") {
        eprintln!("skipped: node is not installed (the JavaScript plugin needs Node.js)");
        return;
    }
    let out = Command::new(B)
        .args(["plugin", "check", "--", "node"])
        .arg(repo().join("plugins/js/one_plus_one.mjs"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains("pass  seed 1 again, reused process: the same trace, bit for bit"),
        "{stdout}"
    );
    assert!(stdout.contains("pass  seed 2: another trace"), "{stdout}");
}

/// The Python of the plugin adapters: `OPTBENCH_PLUGINS_PYTHON`, else `.venv/plugins`
/// (made by `.ci/run`), if it imports cma, nevergrad and scipy.
fn adapters_python() -> Option<PathBuf> {
    let python = std::env::var_os("OPTBENCH_PLUGINS_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join(".venv/plugins/bin/python"));
    let ok = Command::new(&python)
        .args(["-c", "import cma, nevergrad, scipy, optbench_plugin"])
        .output()
        .is_ok_and(|o| o.status.success());
    ok.then_some(python)
}

/// Records without their only non-reproducible field.
fn reproducible(dir: &Path) -> Vec<Value> {
    let mut recs = records(dir);
    for r in &mut recs {
        r.as_object_mut().unwrap().remove("seconds");
    }
    recs.sort_by_key(|r| {
        (
            r["problem"].to_string(),
            r["optimizer"].to_string(),
            r["rep"].as_u64(),
        )
    });
    recs
}

/// An experiment with built-in, Python and JavaScript plugins side by side (and the
/// pycma, nevergrad and SciPy adapters when `adapters` names their Python).
fn mixed_experiment(adapters: Option<&Path>) -> String {
    let python_path = repo().join("python");
    let env = format!("env = {{ PYTHONPATH = {python_path:?} }}");
    let mut toml = format!(
        "name = \"mixed\"\nseed = 11\nrepetitions = 2\nout = \"out\"\n[budget]\nevaluations = 300\n\
         [[problems]]\nid = \"sphere\"\ndim = 4\n\
         [[problems]]\nid = \"py-quadratic\"\ndim = 4\ncenter = 0.25\n\
         [plugins.py-quadratic]\nkind = \"problem\"\n\
         command = [\"python3\", \"-m\", \"optbench_plugin.problems.quadratic\"]\n{env}\n\
         [[optimizers]]\nid = \"random\"\n\
         [[optimizers]]\nid = \"py-random\"\nbatch = 7\n\
         [plugins.py-random]\nkind = \"optimizer\"\nreuse = true\n\
         command = [\"python3\", \"-m\", \"optbench_plugin.adapters.random_search\"]\n{env}\n"
    );
    if have("node") {
        let js = repo().join("plugins/js/one_plus_one.mjs");
        toml.push_str(&format!(
            "[[optimizers]]\nid = \"js-es\"\n[plugins.js-es]\nkind = \"optimizer\"\nreuse = true\n\
             command = [\"node\", {js:?}]\n"
        ));
    }
    if let Some(py) = adapters {
        for (id, module, params) in [
            ("py-cma", "cma", "popsize = 8\n"),
            (
                "ng-de",
                "nevergrad",
                "optimizer = \"TwoPointsDE\"\nnum_workers = 5\n",
            ),
            ("scipy-de", "scipy", "method = \"differential_evolution\"\n"),
        ] {
            toml.push_str(&format!(
                "[[optimizers]]\nid = \"{id}\"\n{params}[plugins.{id}]\nkind = \"optimizer\"\nreuse = true\n\
                 command = [{py:?}, \"-m\", \"optbench_plugin.adapters.{module}\"]\n"
            ));
        }
    }
    toml
}

#[test]
fn python_and_javascript_plugins_run_beside_built_ins_and_reproduce_at_any_thread_count() {
    if !have("python3") {
        eprintln!("skipped: python3 is not installed (the Python plugins need it)");
        return;
    }
    let adapters = adapters_python();
    if adapters.is_none() {
        eprintln!(
            "pycma, nevergrad and SciPy adapters skipped: no .venv/plugins with them \
             (python3 -m venv .venv/plugins && .venv/plugins/bin/pip install './python[all]')"
        );
    }
    if !have("node") {
        eprintln!("JavaScript plugin skipped: node is not installed");
    }
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("mixed.toml");
    std::fs::write(&file, mixed_experiment(adapters.as_deref())).unwrap();
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let out_dir = dir.path().join(format!("t{threads}"));
        let out = run(
            &file,
            &["--threads", threads, "--out", out_dir.to_str().unwrap()],
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{stderr}");
        outs.push(out_dir);
    }
    let one = reproducible(&outs[0]);
    assert_eq!(
        one,
        reproducible(&outs[1]),
        "records differ between 1 and 2 threads"
    );
    // A variant of the experiment (its text edited), run at 2 threads: its records.
    let text = std::fs::read_to_string(&file).unwrap();
    let variant = |name: &str, edited: String| {
        let variant_file = dir.path().join(format!("{name}.toml"));
        std::fs::write(&variant_file, edited).unwrap();
        let out_dir = dir.path().join(name);
        let out = run(
            &variant_file,
            &["--threads", "2", "--out", out_dir.to_str().unwrap()],
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{name}: {stderr}");
        reproducible(&out_dir)
    };
    // A fresh process per run gives the same records as processes reused across runs
    // (the fingerprint aside: `reuse` is not part of it, so it is equal too).
    assert_eq!(
        one,
        variant("fresh", text.replace("reuse = true", "reuse = false")),
        "records differ between reused and fresh processes"
    );
    // The optional protocol features (packed vectors, tell_ask) change how numbers
    // cross the channel, never the records: offering none gives the same ones.
    let plain = text
        .replace(
            "kind = \"optimizer\"\n",
            "kind = \"optimizer\"\nfeatures = []\n",
        )
        .replace(
            "kind = \"problem\"\n",
            "kind = \"problem\"\nfeatures = []\n",
        );
    assert_eq!(
        one,
        variant("plain", plain),
        "records differ between plain JSON and the optional features"
    );
    let optimizers = if adapters.is_some() { 6 } else { 3 } - usize::from(!have("node"));
    assert_eq!(one.len(), 2 * 2 * optimizers);
    for r in &one {
        assert_eq!(r["status"], "ok", "{r}");
        assert_eq!(r["evaluations"], 300, "{r}");
        let external = r["optimizer"] != "random";
        assert_eq!(r["plugin"].is_object(), external, "{r}");
        if r["problem"].as_str().unwrap().starts_with("py-quadratic") {
            // The Python problem's value and quality measure, from the closed form
            // f = |x - c|^2 (Python sums with math.fsum, so within an ulp or two).
            let x: Vec<f64> = r["best_x"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let f: f64 = x.iter().map(|v| (v - 0.25) * (v - 0.25)).sum();
            let best = r["best_f"].as_f64().unwrap();
            assert!(
                (best - f).abs() <= 4.0 * f64::EPSILON * f,
                "{best} vs {f}: {r}"
            );
            assert_eq!(r["optimum"], 0.0);
            let norm = r["quality"]["norm"].as_f64().unwrap();
            assert!((norm - f.sqrt()).abs() <= 1e-12 * (1.0 + norm), "{r}");
        }
    }
    // Another repetition is another run: the Python random search draws other points.
    let py: Vec<&Value> = one
        .iter()
        .filter(|r| r["optimizer"].as_str().unwrap().starts_with("py-random"))
        .collect();
    assert_ne!(py[0]["best_x"], py[1]["best_x"]);
    assert_eq!(py[0]["plugin"]["config"]["batch"], 7);
    // Resume: drop the last three records, resume, and the directory is whole again.
    let results = outs[0].join("results.jsonl");
    let text = std::fs::read_to_string(&results).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    std::fs::write(&results, lines[..lines.len() - 3].join("\n") + "\n").unwrap();
    let out = run(&file, &["--resume", "--out", outs[0].to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("3 now"), "{stderr}");
    assert_eq!(reproducible(&outs[0]), one, "a resumed run differs");
    // Provenance names what ran, and the report shows it.
    let provenance: Value =
        serde_json::from_str(&std::fs::read_to_string(outs[0].join("provenance.json")).unwrap())
            .unwrap();
    let session = &provenance["entries"][0];
    let py = session["plugins"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["id"] == "py-random")
        .unwrap();
    assert_eq!(py["identity"]["name"], "random-search", "{py}");
    assert!(
        py["program"].as_str().unwrap().ends_with("/python3"),
        "{py}"
    );
    assert_eq!(
        py["env"]["PYTHONPATH"],
        repo().join("python").display().to_string()
    );
    let report = std::fs::read_to_string(outs[0].join("report.md")).unwrap();
    assert!(
        report.contains("## What the external plugins ran"),
        "{report}"
    );
    assert!(
        report.contains("Command `python3 -m optbench_plugin.adapters.random_search`, protocol 1"),
        "{report}"
    );
}

#[test]
fn plugin_check_passes_the_python_adapters() {
    let Some(python) = adapters_python() else {
        eprintln!(
            "skipped: no .venv/plugins with cma, nevergrad and scipy \
             (python3 -m venv .venv/plugins && .venv/plugins/bin/pip install './python[all]')"
        );
        return;
    };
    for (module, params) in [
        ("random_search", vec![]),
        ("cma", vec![]),
        ("nevergrad", vec!["--param", "optimizer=TwoPointsDE"]),
        ("scipy", vec![]),
    ] {
        let out = Command::new(B)
            .args(["plugin", "check"])
            .args(&params)
            .arg("--")
            .arg(&python)
            .args(["-m", &format!("optbench_plugin.adapters.{module}")])
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{module}: {stdout}");
        assert!(
            stdout.contains("pass  seed 1 again, reused process: the same trace"),
            "{module}: {stdout}"
        );
        assert!(
            stdout.contains("pass  seed 2: another trace"),
            "{module}: {stdout}"
        );
        // The package takes both optional features, and plain JSON gives the same trace.
        assert!(
            stdout.contains("features [\"packed\", \"tell_ask\"]"),
            "{module}: {stdout}"
        );
        assert!(
            stdout.contains("pass  seed 1, plain JSON (no optional feature): the same trace"),
            "{module}: {stdout}"
        );
    }
}

#[test]
fn plugin_check_passes_the_python_problem() {
    if !have("python3") {
        eprintln!("skipped: python3 is not installed (the Python problem needs it)");
        return;
    }
    let out = Command::new(B)
        .args(["plugin", "check", "--role", "problem", "--"])
        .args(["python3", "-m", "optbench_plugin.problems.quadratic"])
        .env("PYTHONPATH", repo().join("python"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("20 finite values"), "{stdout}");
    assert!(
        stdout.contains("pass  a fresh process: the same values"),
        "{stdout}"
    );
    assert!(stdout.contains("features [\"packed\"]"), "{stdout}");
    assert!(
        stdout.contains("pass  plain JSON: the same values"),
        "{stdout}"
    );
}
