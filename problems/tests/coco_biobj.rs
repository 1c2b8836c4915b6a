//! bbob-biobj, bbob-biobj-ext and bbob-biobj-mixint against cocoex 2.8.2, and COCO's
//! two-objective indicator against its biobj logger.
//!
//! - `data/coco_biobj.json` (made by `data/coco_biobj.py`, seed 0): bbob-biobj's 55
//!   functions in 2, 10, 40-D, bbob-biobj-ext's 37 new ones in 3 and 20-D, and
//!   bbob-biobj-mixint's 92 in 5 and 80-D, instances 1 and 15: COCO's ids, names (the two
//!   bbob problems and their instances), bounds, nadir points and both objectives at
//!   random points; and for four problems, the objective vectors of 800 to 2000 points
//!   of a search-like sequence with every line the logger wrote to its `.dat` file.
//! - The same script run live by cocoex, with other points and instances 3 and 14 (and
//!   16, found by COCO's instance search), when a Python with cocoex is found:
//!   `$OPTBENCH_COCOEX_PYTHON`, else `.venv/cocoex/bin/python` under the workspace root;
//!   skipped with a printed reason otherwise.
//!
//! Objectives are required within COCO's regression tolerance `1e-9 max(1, |f|)` and the
//! number equal to the bit is printed; the indicator values equal to the bit
//! (`cargo test -p optbench-problems --test coco_biobj -- --nocapture`).

mod cocoex_support;

use cocoex_support::{bits_vec as floats, cocoex_python, from_bits as float, params, run_script};
use optbench_core::Problem;
use optbench_core::front::Indicator;
use optbench_problems::bbob::{BiobjProblem, BiobjSuite};
use serde_json::Value;

const VECTORS: &str = include_str!("data/coco_biobj.json");

fn suite(name: &str) -> BiobjSuite {
    *BiobjSuite::ALL.iter().find(|s| s.name() == name).unwrap()
}

fn build(suite_name: &str, e: &Value) -> BiobjProblem {
    let n = |k: &str| e[k].as_u64().unwrap();
    let p = params(
        n("function") as u32,
        n("dimension") as usize,
        n("instance") as u32,
    );
    BiobjProblem::new(suite(suite_name), p).unwrap()
}

/// `got` within `1e-9 max(1, |want|)` of `want`; whether it is the same double.
fn close(got: f64, want: f64, what: &str) -> bool {
    if got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) {
        return true;
    }
    let scale = want.abs().max(1.0);
    assert!(
        (got - want).abs() <= 1e-9 * scale,
        "{what}: {got:e}, cocoex {want:e}"
    );
    false
}

/// Every problem of every suite in `data["suites"]`: ids, names, boxes, nadirs, values.
fn check_suites(data: &Value, label: &str) {
    for (name, entry) in data["suites"].as_object().unwrap() {
        let (mut values, mut exact) = (0, 0);
        let problems = entry["problems"].as_array().unwrap();
        for e in problems {
            let p = build(name, e);
            let id = e["id"].as_str().unwrap();
            assert_eq!(p.id(), id);
            assert_eq!(p.name(), e["name"].as_str().unwrap(), "{id}");
            assert_eq!(e["objectives"], 2);
            let at = &entry["points"][e["dimension"].as_u64().unwrap().to_string()];
            assert_eq!(p.bounds().lower(), floats(&at["lower"]), "{id}");
            assert_eq!(p.bounds().upper(), floats(&at["upper"]), "{id}");
            assert_eq!(p.integer_variables() as u64, at["integer_variables"]);
            for (g, w) in p.nadir().iter().zip(floats(&e["nadir"])) {
                exact += usize::from(close(*g, w, &format!("{id} nadir")));
            }
            let xs = at["x"].as_array().unwrap();
            for (x, want) in xs.iter().zip(e["f"].as_array().unwrap()) {
                let y = p.objectives(&floats(x));
                for (g, w) in y.iter().zip(floats(want)) {
                    exact += usize::from(close(*g, w, &format!("{id} at {x}")));
                }
                assert_eq!(p.evaluate(&floats(x)).to_bits(), y[0].to_bits());
            }
            values += 2 + 2 * xs.len();
        }
        println!(
            "{label} {name}: {} problems, {exact} of {values} values (nadirs and objectives) \
             equal to the bit",
            problems.len()
        );
    }
}

/// For each observed sequence: the indicator after every point, as optbench's archive
/// computes it, equals the value the logger wrote at every line of its `.dat` file, and
/// every decrease of it is such a line (COCO logs each new best value; the last line is
/// the final evaluation).
fn check_indicator(data: &Value) {
    let (mut outside, mut inside) = (0, 0);
    for e in data["indicator"].as_array().unwrap() {
        let p = build(e["suite"].as_str().unwrap(), e);
        let id = e["id"].as_str().unwrap();
        assert_eq!(p.id(), id);
        assert_eq!(
            p.reference().to_bits(),
            float(&e["reference"]).to_bits(),
            "{id}"
        );
        let mut indicator = Indicator::new(p.ideal(), p.nadir(), p.reference());
        let mut trace = Vec::new();
        for y in e["y"].as_array().unwrap() {
            let y = floats(y);
            trace.push(indicator.add([y[0], y[1]]));
        }
        let dat: Vec<(usize, f64)> = e["dat"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| (l[0].as_u64().unwrap() as usize, float(&l[1])))
            .collect();
        for &(evals, want) in &dat {
            let got = trace[evals - 1];
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "{id} evaluation {evals}: {got:e} vs {want:e}"
            );
        }
        let logged: Vec<usize> = dat.iter().map(|l| l.0).collect();
        for k in 1..trace.len() {
            if trace[k] < trace[k - 1] {
                assert!(
                    logged.contains(&(k + 1)),
                    "{id}: decrease at {} not logged",
                    k + 1
                );
            }
        }
        let reached = trace.iter().filter(|v| **v <= p.reference()).count();
        println!(
            "{id}: {} evaluations, {} logged lines equal to the bit, final {:e}; {reached} \
             evaluations with a point in the region of interest",
            trace.len(),
            dat.len(),
            trace[trace.len() - 1]
        );
        (outside, inside) = (outside + trace.len() - reached, inside + reached);
    }
    assert!(outside > 0 && inside > 0, "the sequences cover both phases");
}

#[test]
fn committed_vectors_equal_cocoex() {
    let data: Value = serde_json::from_str(VECTORS).unwrap();
    assert_eq!(data["suites"].as_object().unwrap().len(), 3);
    check_suites(&data, "committed");
}

#[test]
fn indicator_equals_cocos_logger() {
    let data: Value = serde_json::from_str(VECTORS).unwrap();
    assert_eq!(data["indicator"].as_array().unwrap().len(), 4);
    check_indicator(&data);
}

/// Other points and instances straight from cocoex, the indicator sequences with another
/// seed, and instance 16 of bbob-biobj, whose bbob instances COCO searches.
#[test]
fn live_cocoex_agrees() {
    let Some(py) = cocoex_python() else {
        return;
    };
    let run = |args: &[&str]| run_script(&py, "coco_biobj.py", &[&["-"], args].concat());
    let data = run(&["--seed", "7", "--instances", "3,14"]);
    check_suites(&data, "live");
    check_indicator(&data);
    // COCO searches the bbob instances of instance 22 (the first later one that fails is
    // 46) over all of the suite's dimensions, for each problem anew (8 s each).
    let data = run(&[
        "--instances",
        "22",
        "--all-dimensions",
        "--no-indicator",
        "--suites",
        "bbob-biobj",
        "--functions",
        "1",
        "--dimensions",
        "2",
    ]);
    check_suites(&data, "live");
}

/// The bbob instances COCO finds for instances beyond 15 (16 at the first try, 22 and
/// 32 after one and two refused), as cocoex 2.8.2 printed them:
/// `python -c "import cocoex; [print(p.name) for p in cocoex.Suite('bbob-biobj',
/// 'instances: 16-40', 'function_indices: 1') if p.dimension == 2]"`.
#[test]
fn instance_search_finds_cocos_instances() {
    for (instance, want) in [(16, (33, 34)), (22, (45, 47)), (32, (65, 68))] {
        let p = BiobjProblem::new(BiobjSuite::Biobj, params(1, 2, instance)).unwrap();
        assert_eq!(p.bbob_instances(), want, "instance {instance}");
    }
}

#[test]
fn bad_parameters_name_the_key_and_what_is_allowed() {
    let new = |suite, function, dim, instance| {
        let p = params(function, dim, instance);
        BiobjProblem::new(suite, p).unwrap_err().to_string()
    };
    let e = new(BiobjSuite::Biobj, 56, 5, 1);
    assert!(e.contains("`function`") && e.contains("1 to 55"), "{e}");
    let e = new(BiobjSuite::Ext, 93, 5, 1);
    assert!(e.contains("`function`") && e.contains("1 to 92"), "{e}");
    let e = new(BiobjSuite::Mixint, 1, 12, 1);
    assert!(e.contains("`dim`") && e.contains("multiple of 5"), "{e}");
    let e = new(BiobjSuite::Biobj, 1, 1, 1);
    assert!(e.contains("`dim`") && e.contains("2 to 200"), "{e}");
    let e = new(BiobjSuite::Biobj, 1, 5, 0);
    assert!(e.contains("`instance`") && e.contains("1 to 99000"), "{e}");
}

/// COCO's answers to infinite and NaN coordinates (`coco_evaluate_function`): an infinite
/// one first, then NaN; and mixint rounds its integer coordinates.
#[test]
fn special_inputs_give_cocos_answers() {
    for suite in BiobjSuite::ALL {
        let p = BiobjProblem::new(suite, params(7, 10, 2)).unwrap();
        let mut x = vec![0.0; 10];
        x[2] = f64::NAN;
        assert!(p.objectives(&x).iter().all(|v| v.is_nan()));
        x[5] = f64::NEG_INFINITY;
        assert_eq!(p.objectives(&x), [f64::INFINITY; 2]);
    }
    let p = BiobjProblem::new(BiobjSuite::Mixint, params(7, 10, 2)).unwrap();
    assert_eq!(p.integer_variables(), 8);
    let x = [0.49, 0.5, 2.51, -3.0, 9.0, 6.4, 14.5, 15.49, 0.3, -0.3];
    let rounded = [0.0, 1.0, 3.0, 0.0, 7.0, 6.0, 15.0, 15.0, 0.3, -0.3];
    assert_eq!(p.objectives(&x), p.objectives(&rounded));
}

/// The core model: two objectives, both from `evaluate_full`; the region's ideal point
/// is the two bbob problems' best values (COCO's, checked against cocoex in
/// `tests/bbob_vectors.rs`); the reference is COCO's where its table has one; mixint's
/// integer variables are integer domains.
#[test]
fn form_region_and_domains() {
    use optbench_core::{Domain, Evaluation, Noise};
    use optbench_problems::bbob::BbobProblem;
    let p = BiobjProblem::new(BiobjSuite::Biobj, params(12, 3, 4)).unwrap();
    assert_eq!(p.bbob_functions(), (2, 6));
    assert_eq!(p.form().objectives, 2);
    assert!(p.form().constraints == 0 && !p.form().noisy);
    let (i1, i2) = p.bbob_instances();
    assert_eq!((i1, i2), (9, 10));
    let fopt = |f, i| BbobProblem::new(params(f, 3, i)).unwrap().fopt();
    let region = p.region().unwrap();
    assert_eq!(region.ideal, [fopt(2, 9), fopt(6, 10)]);
    assert_eq!(region.nadir, p.nadir());
    // "bbob-biobj_f12_i04_d03 0.934336745551181" in suite_biobj_best_values_hyp.c.
    assert_eq!(region.reference, Some(0.934336745551181));
    let mut out = Evaluation::for_form(&p.form());
    let x = [1.0, -2.0, 3.5];
    p.evaluate_full(&x, &mut Noise::none(), &mut out);
    assert_eq!(out.objectives, p.objectives(&x));
    assert!(
        p.bounds()
            .domains()
            .iter()
            .all(|d| *d == Domain::Continuous)
    );
    for (suite, function, instance) in [
        (BiobjSuite::Ext, 60, 1),
        (BiobjSuite::Biobj, 1, 11),
        (BiobjSuite::Mixint, 1, 1),
    ] {
        let dim = if suite == BiobjSuite::Mixint { 10 } else { 3 };
        let q = BiobjProblem::new(suite, params(function, dim, instance)).unwrap();
        assert_eq!(q.region().unwrap().reference, None, "{}", q.id());
        assert_eq!(q.reference(), 1.0);
    }
    let m = BiobjProblem::new(BiobjSuite::Mixint, params(1, 10, 1)).unwrap();
    let domains = m.bounds().domains();
    assert_eq!(domains.iter().filter(|d| **d == Domain::Integer).count(), 8);
    assert_eq!(domains[8..], [Domain::Continuous, Domain::Continuous]);
}
