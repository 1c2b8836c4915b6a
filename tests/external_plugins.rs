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
        // The huge line takes its time to write (64 MiB through `tr`: the deadline is
        // checked while bytes arrive, and the cap must come first), and so does filling
        // 64 MiB on a loaded machine.
        let message = if ["huge-line", "memory"].contains(&mode) {
            20.0
        } else {
            1.0
        };
        format!(
            "[plugins.{id}]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"{mode}\"]\n\
             memory = \"64MiB\"\nenv = {{ OPTBENCH_TEST_PIDS = {pids:?} }}\n\
             deadlines = {{ startup = 10, message = {message:?}, {extra} stop = 2 }}\n"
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
                // A failed run keeps what happened before the failure, consistently: its
                // best value is its trace's last (none without a trace).
                let last = r["trace"].as_array().unwrap().last().map(|t| &t["best"]);
                assert_eq!(
                    Some(&r["best_f"]).filter(|b| !b.is_null()),
                    last,
                    "{mode}: {r}"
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
    let log = dir
        .path()
        .join("out")
        .join(optbench_store::layout::LOGS_DIR)
        .join("sphere_dim_2_crash_0.log");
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
fn plugin_check_passes_every_shipped_python_adapter_at_its_defaults() {
    let Some(python) = adapters_python() else {
        eprintln!(
            "skipped: no .venv/plugins with cma, nevergrad and scipy \
             (python3 -m venv .venv/plugins && .venv/plugins/bin/pip install './python[all]')"
        );
        return;
    };
    // Every shipped adapter at its defaults (nevergrad's NGOpt included), this checkout's
    // package first on the path.
    for module in ["random_search", "cma", "nevergrad", "scipy"] {
        let out = Command::new(B)
            .args(["plugin", "check", "--"])
            .arg(&python)
            .args(["-m", &format!("optbench_plugin.adapters.{module}")])
            .env("PYTHONPATH", repo().join("python"))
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
        assert!(
            stdout.contains("pass  seed 1 after seed 2, reused process: the same trace"),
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

/// An experiment (in `dir`, written to `dir/out`) of one fault.sh plugin `id` in `mode`
/// on the 2-D sphere, `reps` repetitions of `evaluations`; `table` adds settings to its
/// plugin table, `optimizer` to its `[[optimizers]]` entry.
fn fault_experiment(
    dir: &Path,
    mode: &str,
    reps: u32,
    evaluations: u32,
    table: &str,
    optimizer: &str,
) -> PathBuf {
    let script = repo().join("tests/plugins/fault.sh");
    let pids = dir.join("pids");
    let toml = format!(
        "name = \"one\"\nrepetitions = {reps}\nout = \"out\"\n[budget]\nevaluations = {evaluations}\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"{mode}\"\n{optimizer}\n\
         [plugins.{mode}]\nkind = \"optimizer\"\ncommand = [\"sh\", {script:?}, \"{mode}\"]\n\
         env = {{ OPTBENCH_TEST_PIDS = {pids:?} }}\n{table}\n"
    );
    let file = dir.join(format!("{mode}.toml"));
    std::fs::write(&file, toml).unwrap();
    file
}

/// The pids fault.sh processes wrote to `dir/pids` that are still alive.
fn left_alive(dir: &Path) -> Vec<u32> {
    std::fs::read_to_string(dir.join("pids"))
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .filter(|p| alive(*p))
        .collect()
}

#[test]
fn a_60_mib_reply_is_read_whole_and_the_run_is_ok() {
    // Item 1: reading is linear (a 60 MiB line, under the 64 MiB cap, is a valid reply);
    // a longer line is refused (the fault zoo's huge-line).
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(dir.path(), "long-valid", 1, 5, "", "");
    let out = run(&file, &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let recs = records(&dir.path().join("out"));
    assert_eq!(recs[0]["status"], "ok", "{}", recs[0]);
    assert_eq!(recs[0]["evaluations"], 5);
    // The first point is the one of the long reply.
    assert_eq!(recs[0]["trace"][0]["best"], 0.1 * 0.1 + 0.1 * 0.1);
}

#[test]
fn a_plugin_log_is_cut_at_its_cap_and_the_cut_is_marked_in_the_log_and_the_record() {
    // Item 2: chatty prints 3 MiB to stderr; `max_log = "1MiB"` keeps the first MiB.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(dir.path(), "chatty", 1, 5, "max_log = \"1MiB\"", "");
    let out = run(&file, &[]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let log = dir
        .path()
        .join("out")
        .join(optbench_store::layout::LOGS_DIR)
        .join("sphere_dim_2_chatty_0.log");
    let text = std::fs::read_to_string(&log).unwrap();
    assert!(text.starts_with(&"x".repeat(1 << 20)), "{}", log.display());
    let mark = "[optbench: this log reached its cap of 1.0 MiB (1048576 bytes) (`max_log`); \
                the rest of the plugin's output is dropped]\n";
    assert_eq!(&text[1 << 20..], format!("\n{mark}"));
    let r = &records(&dir.path().join("out"))[0];
    assert_eq!(r["status"], "ok", "{r}");
    assert_eq!(
        r["plugin"]["notes"][0],
        "log truncated: the plugin printed 3145728 bytes, the log keeps the first 1048576 \
         (`max_log`)",
        "{r}"
    );
    // A bad setting is named.
    let bad = fault_experiment(dir.path(), "chatty", 1, 5, "max_log = \"lots\"", "");
    let out = run(&bad, &["--out", dir.path().join("bad").to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("plugins.chatty: max_log = \"lots\": a byte count"),
        "{stderr}"
    );
}

/// Starts `optbench run file` in the background, waits until `hung` pids of sleeping
/// grandchildren are written (`pids` has `at_least` lines), sends it `signals` (one
/// after another, `gap` apart) and returns how it ended, how long after the first
/// signal, and its stderr.
fn interrupt(
    file: &Path,
    pids: &Path,
    at_least: usize,
    signals: &[i32],
    gap: std::time::Duration,
) -> (std::process::ExitStatus, f64, String) {
    use std::time::{Duration, Instant};
    let child = Command::new(B)
        .arg("run")
        .arg(file)
        .args(["--quiet", "--threads", "2"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let until = Instant::now() + Duration::from_secs(60);
    while std::fs::read_to_string(pids)
        .unwrap_or_default()
        .lines()
        .count()
        < at_least
    {
        assert!(Instant::now() < until, "the plugins did not start");
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(300));
    let pid = i32::try_from(child.id()).unwrap();
    let sent = Instant::now();
    for (i, signal) in signals.iter().enumerate() {
        if i > 0 {
            std::thread::sleep(gap);
        }
        // SAFETY: kill has no memory effects.
        #[allow(unsafe_code)]
        unsafe {
            libc::kill(pid, *signal);
        }
    }
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.status, sent.elapsed().as_secs_f64(), stderr)
}

#[test]
fn ctrl_c_stops_hung_plugins_within_the_stop_deadline_and_a_second_one_kills_at_once() {
    use std::os::unix::process::ExitStatusExt;
    // Item 3: two runs hang in `ask` (each plugin and its sleeping child: 2 pids; the
    // first run's plugin is the process that answered `hello`). SIGINT reaches their groups; optbench ends by SIGINT within the stop
    // deadline (1 s) + 1 s, no plugin process is left and the cut runs are not recorded.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(
        dir.path(),
        "hang-ask",
        2,
        20,
        "deadlines = { message = 600, stop = 1 }",
        "",
    );
    let (status, seconds, stderr) = interrupt(
        &file,
        &dir.path().join("pids"),
        4,
        &[libc::SIGINT],
        std::time::Duration::ZERO,
    );
    assert_eq!(status.signal(), Some(libc::SIGINT), "{status:?}");
    assert!(seconds < 2.0, "optbench took {seconds} s to end");
    // The CLI says what the library is doing: the stop deadline of the experiment, 1 s.
    assert!(
        stderr.contains("optbench: SIGINT: stopping its plugins (up to 1 s;"),
        "{stderr}"
    );
    std::thread::sleep(std::time::Duration::from_millis(200));
    assert!(
        left_alive(dir.path()).is_empty(),
        "{:?}",
        left_alive(dir.path())
    );
    let results = std::fs::read_to_string(dir.path().join("out/results.jsonl")).unwrap_or_default();
    assert_eq!(results, "", "an interrupted run is not recorded");
    // A plugin deaf to SIGTERM, with a long stop deadline: a second SIGINT kills it now.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(
        dir.path(),
        "deaf",
        2,
        20,
        "deadlines = { message = 600, stop = 30 }",
        "",
    );
    let (status, seconds, _) = interrupt(
        &file,
        &dir.path().join("pids"),
        4,
        &[libc::SIGINT, libc::SIGINT],
        std::time::Duration::from_millis(300),
    );
    assert_eq!(status.signal(), Some(libc::SIGINT), "{status:?}");
    assert!(seconds < 1.5, "optbench took {seconds} s to end");
    std::thread::sleep(std::time::Duration::from_millis(200));
    assert!(
        left_alive(dir.path()).is_empty(),
        "{:?}",
        left_alive(dir.path())
    );
}

#[test]
fn a_run_whose_budget_was_spent_stays_ok_when_its_plugin_exits_late_and_the_record_says_so() {
    // Item 4: slow-exit exits 3 s after its channel closes; its stop deadline is 1 s.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(
        dir.path(),
        "slow-exit",
        1,
        30,
        "deadlines = { stop = 1 }",
        "",
    );
    let out = run(&file, &[]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r = &records(&dir.path().join("out"))[0];
    assert_eq!(r["status"], "ok", "{r}");
    assert_eq!(r["evaluations"], 30, "{r}");
    let note = r["plugin"]["notes"][0].as_str().unwrap();
    assert!(
        note.starts_with(
            "after stop: timeout(close, 1 s): no reply within the stop deadline of 1 s ("
        ),
        "{r}"
    );
    assert!(left_alive(dir.path()).is_empty());
}

#[test]
fn a_failed_run_keeps_its_evaluations_trace_identity_and_configuration() {
    // Item 5: crash answers two asks (one point each, both told) and dies at the third.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(dir.path(), "crash", 1, 20, "", "");
    let out = run(&file, &[]);
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r = &records(&dir.path().join("out"))[0];
    assert_eq!(r["status"], "failed", "{r}");
    assert_eq!(r["evaluations"], 2, "{r}");
    assert_eq!(r["iterations"], 2, "{r}");
    // Points (0.1, -0.1) then (0.2, -0.2): the first is the best, f = 0.02.
    assert_eq!(r["trace"].as_array().unwrap().len(), 1, "{r}");
    assert_eq!(r["trace"][0]["best"], 0.1 * 0.1 + 0.1 * 0.1, "{r}");
    assert_eq!(
        r["best_f"],
        0.1 * 0.1 + 0.1 * 0.1,
        "consistent with the trace"
    );
    assert_eq!(r["best_x"], serde_json::json!([0.1, -0.1]), "{r}");
    assert_eq!(r["plugin"]["identity"]["name"], "fault-crash", "{r}");
    assert_eq!(r["plugin"]["config"]["x"], 1, "{r}");
    // A run that fails at `start` still says who failed.
    let file = fault_experiment(dir.path(), "error", 1, 20, "", "");
    let out = run(
        &file,
        &["--out", dir.path().join("error").to_str().unwrap()],
    );
    assert_eq!(out.status.code(), Some(3));
    let r = &records(&dir.path().join("error"))[0];
    assert_eq!(r["evaluations"], 0, "{r}");
    assert_eq!(r["plugin"]["identity"]["name"], "fault-error", "{r}");
}

#[test]
fn a_run_deadline_message_names_the_limit_and_the_time_elapsed() {
    // Item 6: slow answers every message after 0.3 s; the run may take 1 s.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(
        dir.path(),
        "slow",
        1,
        100,
        "deadlines = { message = 10, run = 1.0 }",
        "",
    );
    let out = run(&file, &[]);
    assert_eq!(out.status.code(), Some(3));
    let r = &records(&dir.path().join("out"))[0];
    let message = r["message"].as_str().unwrap();
    let prefix = "no reply within the run deadline of 1 s (";
    let at = message.find(prefix).unwrap_or_else(|| panic!("{message}"));
    assert!(message.starts_with("timeout("), "{message}");
    assert!(message.contains(", 1 s): "), "{message}");
    let elapsed: f64 = message[at + prefix.len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((0.95..1.5).contains(&elapsed), "{message}");
}

#[test]
fn plugin_check_fails_a_plugin_whose_traces_depend_on_the_seed_that_ran_before() {
    // Item 7: leak passes "same seed again" and "fresh process" for the first seed, but
    // the second seed differs between a fresh process and one that ran the first.
    let out = Command::new(B)
        .args(["plugin", "check", "--dim", "2", "--", "sh"])
        .arg(repo().join("tests/plugins/fault.sh"))
        .arg("leak")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{stdout}");
    for line in [
        "pass  seed 1 again, reused process: the same trace, bit for bit",
        "pass  seed 2: another trace",
        "pass  seed 1, fresh process: the same trace, bit for bit",
        "FAIL  seed 2, fresh process, against seed 2 after seed 1: another trace \
         (the plugin keeps state from an earlier run)",
        "pass  seed 2 first in another reused process: the same trace, bit for bit",
        "FAIL  seed 1 after seed 2, reused process: another trace (the plugin keeps state \
         from an earlier run)",
    ] {
        assert!(stdout.contains(line), "{line}\n{stdout}");
    }
}

#[test]
fn validate_accepts_a_plugin_started_by_a_relative_path_from_the_stored_absolute_cwd() {
    // Item 9: the experiment file named relative to the current directory.
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        repo().join("tests/plugins/fault.sh"),
        dir.path().join("fault.sh"),
    )
    .unwrap();
    let toml = "name = \"rel\"\nrepetitions = 1\nout = \"out\"\n[budget]\nevaluations = 10\n\
                [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"good\"\n\
                [plugins.good]\nkind = \"optimizer\"\ncommand = [\"sh\", \"./fault.sh\", \"good\"]\n";
    std::fs::write(dir.path().join("rel.toml"), toml).unwrap();
    let out = Command::new(B)
        .args(["run", "rel.toml", "--quiet"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stored = std::fs::read_to_string(dir.path().join("out/experiment.toml")).unwrap();
    let want = format!("cwd = {:?}", std::path::absolute(dir.path()).unwrap());
    assert!(stored.contains(&want), "{want}\n{stored}");
    let provenance = std::fs::read_to_string(dir.path().join("out/provenance.json")).unwrap();
    let p: Value = serde_json::from_str(&provenance).unwrap();
    let cwd = p["entries"][0]["plugins"][0]["cwd"].as_str().unwrap();
    assert!(Path::new(cwd).is_absolute(), "{cwd}");
    // From elsewhere, validate starts the plugin from the stored directory.
    let out = Command::new(B)
        .arg("validate")
        .arg(dir.path().join("out"))
        .current_dir(repo())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn report_links_to_table_files_of_labels_with_query_characters_work_and_the_header_names_external_plugins()
 {
    // Items 10 and 14: a plugin optimiser labelled `good?x=2`.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(dir.path(), "good", 1, 10, "", "x = 2");
    let out = run(&file, &[]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out_dir = dir.path().join("out");
    let html = std::fs::read_to_string(out_dir.join("report.html")).unwrap();
    let links: Vec<&str> = html
        .split("href=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .filter(|l| l.starts_with("tables/"))
        .collect();
    assert!(links.contains(&"tables/plugin-good_x_2.csv"), "{links:?}");
    for link in &links {
        assert!(out_dir.join(link).is_file(), "{link} is not a file");
    }
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(
        !md.contains("stock plugins\n") && !md.contains("stock plugins."),
        "{md}"
    );
    assert!(
        md.contains("stock plugins and external plugin good"),
        "{md}"
    );
}

#[test]
fn bad_parameter_values_are_refused_before_any_run_naming_the_parameter() {
    // Item 12: a plugin that can `check` refuses x = 2 when the experiment loads, before
    // any run; one that cannot (good) is asked nothing and runs as before.
    let dir = tempfile::tempdir().unwrap();
    let file = fault_experiment(dir.path(), "check", 1, 10, "", "x = 2");
    let out = run(&file, &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("plugin(invalid_params): x must be 1"),
        "{stderr}"
    );
    assert!(!dir.path().join("out/results.jsonl").exists());
    let good = fault_experiment(dir.path(), "check", 1, 10, "", "x = 1");
    assert_eq!(run(&good, &[]).status.code(), Some(0));
    if !have("python3") {
        eprintln!("the Python part skipped: python3 is not installed");
        return;
    }
    // The Python package checks values at `check`: batch = 0 is refused up front.
    let toml = format!(
        "name = \"py\"\nrepetitions = 1\nout = \"py\"\n[budget]\nevaluations = 10\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"py-random\"\nbatch = 0\n\
         [plugins.py-random]\nkind = \"optimizer\"\n\
         command = [\"python3\", \"-m\", \"optbench_plugin.adapters.random_search\"]\n\
         env = {{ PYTHONPATH = {:?} }}\n",
        repo().join("python")
    );
    let file = dir.path().join("py.toml");
    std::fs::write(&file, toml).unwrap();
    let out = run(&file, &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("batch must be an integer >= 1, not 0"),
        "{stderr}"
    );
    assert!(!dir.path().join("py/results.jsonl").exists());
    // With nevergrad, a typo in the optimiser's name is named with the nearest one.
    if let Some(python) = adapters_python() {
        let out = Command::new(B)
            .args(["plugin", "check", "--param", "optimizer=NGOPT", "--"])
            .arg(&python)
            .args(["-m", "optbench_plugin.adapters.nevergrad"])
            .env("PYTHONPATH", repo().join("python"))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(3), "{stdout}");
        assert!(
            stdout.contains("unknown nevergrad optimizer 'NGOPT' (did you mean 'NGOpt'?"),
            "{stdout}"
        );
    }
}

#[test]
fn editing_a_plugin_s_code_refuses_resume_as_a_version_change_does() {
    // Item 15: the same version, another script.
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("fault.sh");
    std::fs::copy(repo().join("tests/plugins/fault.sh"), &script).unwrap();
    let toml = "name = \"edit\"\nrepetitions = 2\nout = \"out\"\n[budget]\nevaluations = 10\n\
                [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"good\"\n\
                [plugins.good]\nkind = \"optimizer\"\ncommand = [\"sh\", \"fault.sh\", \"good\"]\n";
    let file = dir.path().join("edit.toml");
    std::fs::write(&file, toml).unwrap();
    assert_eq!(run(&file, &[]).status.code(), Some(0));
    let first = records(&dir.path().join("out"));
    let files = first[0]["plugin"]["identity"]["files"].as_str().unwrap();
    assert!(
        files.starts_with("sha256:") && files.len() == 7 + 64,
        "{files}"
    );
    assert_eq!(run(&file, &["--resume"]).status.code(), Some(0));
    let mut text = std::fs::read_to_string(&script).unwrap();
    text.push_str("# edited\n");
    std::fs::write(&script, text).unwrap();
    let out = run(&file, &["--resume"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("optimizer `good` changed since its records were written (files \"sha256:"),
        "{stderr}"
    );
    assert_eq!(records(&dir.path().join("out")), first, "nothing was lost");
    // Node.js: the script given as an argument is hashed too.
    if !have("node") {
        eprintln!("the Node.js part skipped: node is not installed");
        return;
    }
    let js = dir.path().join("es.mjs");
    std::fs::copy(repo().join("plugins/js/one_plus_one.mjs"), &js).unwrap();
    let toml = "name = \"js\"\nrepetitions = 1\nout = \"js\"\n[budget]\nevaluations = 10\n\
                [[problems]]\nid = \"sphere\"\ndim = 2\n[[optimizers]]\nid = \"es\"\n\
                [plugins.es]\nkind = \"optimizer\"\ncommand = [\"node\", \"es.mjs\"]\n";
    let file = dir.path().join("js.toml");
    std::fs::write(&file, toml).unwrap();
    assert_eq!(run(&file, &[]).status.code(), Some(0));
    std::fs::write(&js, std::fs::read_to_string(&js).unwrap() + "// edited\n").unwrap();
    let out = run(&file, &["--resume"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("(files \"sha256:"), "{stderr}");
}
