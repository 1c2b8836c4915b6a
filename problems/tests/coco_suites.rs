//! bbob-boxed, bbob-largescale and bbob-mixint against cocoex 2.8.2.
//!
//! - `data/coco_suites.json` (made by `data/coco_suites.py`, seed 0): f1-f24, instances 1
//!   and 2; boxed in 2, 5, 10, 20-D, largescale in 20, 80, 160, 640-D, mixint in 5, 10, 20,
//!   40, 80, 160-D; points inside the box, beyond it and on its edges (mixint: at
//!   half-integers), COCO's ids and bounds, and its best parameter up to 40-D.
//! - The same script run live by cocoex, with other points, instances and dimensions,
//!   when a Python with cocoex is found: `$OPTBENCH_COCOEX_PYTHON`, else
//!   `.venv/cocoex/bin/python` under the workspace root (`python3 -m venv .venv/cocoex &&
//!   .venv/cocoex/bin/pip install coco-experiment==2.8.2 numpy`); skipped with a printed
//!   reason otherwise.
//!
//! Every value is required within COCO's regression tolerance `1e-9 max(1, |f|)`, and the
//! number equal to the bit is printed with the largest relative difference per suite and
//! function (`cargo test -p optbench-problems --test coco_suites -- --nocapture`).

use optbench_core::Problem;
use optbench_problems::bbob::{BbobParams, BbobProblem, MixintProblem, Suite};
use serde_json::Value;
use std::collections::BTreeMap;

mod cocoex_support;
use cocoex_support::{bits_vec, cocoex_python, from_bits, params, run_script};

const VECTORS: &str = include_str!("data/coco_suites.json");

/// The problem of `entry` in `suite`, built by optbench.
fn problem(suite: &str, entry: &Value) -> Box<dyn Problem> {
    let int = |k: &str| entry[k].as_u64().unwrap();
    let params = BbobParams {
        function: int("function") as u32,
        dim: int("dimension") as usize,
        instance: int("instance") as u32,
    };
    match suite {
        "bbob-mixint" => Box::new(MixintProblem::new(params).unwrap()),
        "bbob-boxed" => Box::new(BbobProblem::in_suite(Suite::Boxed, params).unwrap()),
        "bbob-largescale" => Box::new(BbobProblem::in_suite(Suite::LargeScale, params).unwrap()),
        other => panic!("unknown suite {other}"),
    }
}

/// Values compared, equal to the bit, and the largest relative difference per function.
#[derive(Default)]
struct Tally {
    values: usize,
    exact: usize,
    worst: BTreeMap<u64, f64>,
}

impl Tally {
    fn check(&mut self, function: u64, got: f64, want: f64, what: &str) {
        self.values += 1;
        if got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) {
            self.exact += 1;
            self.worst.entry(function).or_insert(0.0);
            return;
        }
        assert!(
            got.is_finite() && want.is_finite(),
            "{what}: {got:e} vs cocoex {want:e}"
        );
        let rel = (got - want).abs() / want.abs().max(1.0);
        assert!(rel <= 1e-9, "{what}: {got:e} vs cocoex {want:e} ({rel:e})");
        let w = self.worst.entry(function).or_insert(0.0);
        *w = w.max(rel);
    }
}

/// Checks every problem of every suite in `data` (the JSON `coco_suites.py` writes).
fn check_all(data: &Value, label: &str) {
    let suites = data["suites"].as_object().unwrap();
    assert!(!suites.is_empty());
    for (suite, entry) in suites {
        let mut tally = Tally::default();
        let points = entry["points"].as_object().unwrap();
        let problems = entry["problems"].as_array().unwrap();
        assert!(!problems.is_empty(), "{suite}");
        let (mut xopts, mut fopts) = (0, 0);
        for e in problems {
            let p = problem(suite, e);
            let id = e["id"].as_str().unwrap();
            let f = e["function"].as_u64().unwrap();
            assert_eq!(p.id(), id);
            let dim = &points[&e["dimension"].as_u64().unwrap().to_string()];
            assert_eq!(p.bounds().lower(), bits_vec(&dim["lower"]), "{id} lower");
            assert_eq!(p.bounds().upper(), bits_vec(&dim["upper"]), "{id} upper");
            for (k, (x, want)) in dim["x"]
                .as_array()
                .unwrap()
                .iter()
                .zip(e["f"].as_array().unwrap())
                .enumerate()
            {
                let got = p.evaluate(&bits_vec(x));
                tally.check(f, got, from_bits(want), &format!("{id} point {k}"));
            }
            // COCO's best value, as cocoex gives it: f at its printed best parameter.
            let fopt = p.optimum().unwrap();
            let at_xopt = from_bits(&e["f_xopt"]);
            assert!(
                (fopt - at_xopt).abs() <= 1e-9 * fopt.abs().max(1.0) && at_xopt + 1e-13 >= fopt,
                "{id}: fopt {fopt:e}, cocoex f(xopt) {at_xopt:e}"
            );
            fopts += usize::from(fopt == at_xopt);
            if let Some(want) = e.get("xopt") {
                // Printed with %.16f: 17 significant digits from |x| >= 1 on.
                let ours = p.optimum_location().unwrap();
                for (j, (g, w)) in ours.iter().zip(bits_vec(want)).enumerate() {
                    assert!((g - w).abs() <= 1e-15, "{id} xopt[{j}]: {g} vs {w}");
                }
                let x = bits_vec(want);
                tally.check(f, p.evaluate(&x), at_xopt, &format!("{id} at xopt"));
                xopts += 1;
            }
        }
        let worst: Vec<String> = tally
            .worst
            .iter()
            .filter(|(_, w)| **w > 0.0)
            .map(|(f, w)| format!("f{f} {w:.1e}"))
            .collect();
        println!(
            "{label} {suite}: {} problems, {} of {} values bit-exact; best values equal to \
             cocoex's f(xopt) in {fopts}; best parameters checked in {xopts}; largest \
             relative differences: {}",
            problems.len(),
            tally.exact,
            tally.values,
            if worst.is_empty() {
                "none".to_owned()
            } else {
                worst.join(", ")
            }
        );
    }
}

#[test]
fn committed_vectors_equal_cocoex() {
    let data: Value = serde_json::from_str(VECTORS).unwrap();
    assert_eq!(data["suites"].as_object().unwrap().len(), 3);
    check_all(&data, "committed");
}

/// New points, instances 3 and 15 and other dimensions, straight from cocoex.
#[test]
fn live_cocoex_agrees() {
    let Some(py) = cocoex_python() else {
        return;
    };
    for (suite, dims) in [
        ("bbob-boxed", "3,40"),
        ("bbob-largescale", "40,320"),
        ("bbob-mixint", "10,80"),
    ] {
        let args = ["-", "--seed", "7", "--instances", "3,15", "--suites", suite];
        let data = run_script(
            &py,
            "coco_suites.py",
            &[&args[..], &["--dimensions", dims]].concat(),
        );
        check_all(&data, "live");
    }
}

#[test]
fn bad_parameters_name_the_key_and_what_is_allowed() {
    for dim in [0, 7, 645] {
        let e = MixintProblem::new(params(1, dim, 1))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`dim`") && e.contains("a multiple of 5 from 5 to 640"),
            "{e}"
        );
    }
    let e = BbobProblem::in_suite(Suite::LargeScale, params(3, 641, 1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`dim`") && e.contains("2 to 640"), "{e}");
    let e = MixintProblem::new(params(25, 5, 1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`function`") && e.contains("1 to 24"), "{e}");
    // bbob-largescale reaches 640-D, bbob-boxed stops where bbob does.
    assert!(BbobProblem::in_suite(Suite::LargeScale, params(24, 640, 1)).is_ok());
    assert!(BbobProblem::in_suite(Suite::Boxed, params(1, 201, 1)).is_err());
}

/// COCO's answers to NaN and infinite coordinates, and bbob-boxed's box edges.
#[test]
fn special_inputs_give_cocos_answers() {
    for function in [1, 7, 21, 24] {
        let boxed = BbobProblem::in_suite(Suite::Boxed, params(function, 3, 1)).unwrap();
        assert!(boxed.evaluate(&[5.0, -5.0, 0.0]).is_finite());
        assert_eq!(boxed.evaluate(&[5.0, -5.000_000_1, 0.0]), f64::INFINITY);
        assert!(boxed.evaluate(&[f64::NAN, 9.0, 0.0]).is_nan());
        let mixint = MixintProblem::new(params(function, 10, 2)).unwrap();
        let mut x = vec![0.0; 10];
        x[3] = f64::INFINITY;
        assert_eq!(mixint.evaluate(&x), f64::INFINITY);
        x[3] = f64::NAN;
        assert!(mixint.evaluate(&x).is_nan());
        let large = BbobProblem::in_suite(Suite::LargeScale, params(function, 80, 1)).unwrap();
        let mut x = vec![0.0; 80];
        x[70] = f64::NEG_INFINITY;
        assert_eq!(large.evaluate(&x), f64::INFINITY);
    }
}

/// The integer coordinates are rounded half up and clamped to their range by the problem,
/// so any point gives the value of its rounded point; the continuous fifth is not rounded.
#[test]
fn mixint_rounds_its_integer_coordinates() {
    let p = MixintProblem::new(params(10, 10, 3)).unwrap();
    assert_eq!(p.integer_variables(), 8);
    let upper = p.bounds().upper().to_vec();
    assert_eq!(upper, [1.0, 1.0, 3.0, 3.0, 7.0, 7.0, 15.0, 15.0, 5.0, 5.0]);
    let x = [0.49, 0.5, 2.51, -3.0, 9.0, 6.4, 14.5, 15.49, 0.3, -0.3];
    let rounded = [0.0, 1.0, 3.0, 0.0, 7.0, 6.0, 15.0, 15.0, 0.3, -0.3];
    assert_eq!(p.evaluate(&x), p.evaluate(&rounded));
    let mut moved = rounded;
    moved[8] = 0.31;
    assert_ne!(p.evaluate(&moved), p.evaluate(&rounded));
}
