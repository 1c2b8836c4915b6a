//! bbob-constrained against cocoex 2.8.2.
//!
//! - `data/coco_constrained.json` (made by `data/coco_constrained.py`, seed 0): all 54
//!   functions in 2, 3, 5, 10, 20 and 40-D, instances 1 and 2 up to 5-D and 1 beyond;
//!   points inside the box, beyond it, far out, with a coordinate of `+-1e31`, `inf` and
//!   NaN, and COCO's initial solution and printed best parameter; per problem COCO's id,
//!   number of constraints, initial solution, best parameter, the objective and every
//!   constraint value at each point, and cocoex's two counters after those calls.
//! - The same script run live by cocoex, with other points, instances 3 and 15, and
//!   3-D and 20-D, when a Python with cocoex is found: `$OPTBENCH_COCOEX_PYTHON`, else
//!   `.venv/cocoex/bin/python` under the workspace root; skipped with a printed reason
//!   otherwise.
//!
//! Every value is required equal to the bit, from `evaluate` and `evaluate_constraints`
//! and again from `evaluate_full` (`cargo test -p optbench-problems --test
//! coco_constrained -- --nocapture` prints the counts). On x86_64 Linux, run live over the
//! whole suite (instances 1-15, every dimension: 4,860 problems) they were: 45,360
//! objective values, 915,300 constraint values and 64,800 coordinates of initial
//! solutions, all equal to the bit.

use cocoex_support::{bits_vec, cocoex_python, from_bits, params, run_script};
use optbench_core::{Evaluation, Form, Noise, Problem};
use optbench_problems::bbob::ConstrainedProblem;
use optbench_problems::bbob::constrained::scoring::Counts;
use serde_json::Value;
use std::collections::BTreeSet;

mod cocoex_support;

const VECTORS: &str = include_str!("data/coco_constrained.json");

/// Standard base64 (with `=` padding) decoded.
fn base64(text: &str) -> Vec<u8> {
    let digit = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let mut out = Vec::new();
    for chunk in text.as_bytes().chunks(4) {
        let data: Vec<u8> = chunk.iter().copied().filter(|&c| c != b'=').collect();
        let n = data.iter().fold(0u32, |n, &c| (n << 6) | digit(c)) << (6 * (4 - data.len()));
        out.extend_from_slice(&n.to_be_bytes()[1..data.len()]);
    }
    out
}

/// The `k` constraint values of one point as `coco_constrained.py` packs them: one value
/// (16 hex digits) standing for all, or base64 of the little-endian doubles.
fn unpack(v: &Value, k: usize) -> Vec<f64> {
    let text = v.as_str().unwrap();
    if text.len() == 16 && k > 1 {
        return vec![from_bits(v); k];
    }
    let bytes = base64(text);
    bytes
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect()
}

/// Values compared, each required equal to cocoex's to the bit (any NaN equals any NaN).
#[derive(Default)]
struct Tally {
    values: usize,
}

impl Tally {
    fn check(&mut self, got: f64, want: f64, what: &str) {
        self.values += 1;
        same_bits(got, want, what);
    }
}

/// `got` must be `want` to the bit (any NaN equals any NaN).
fn same_bits(got: f64, want: f64, what: &str) {
    if got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()) {
        return;
    }
    let rel = (got - want).abs() / want.abs().max(1.0);
    panic!("{what}: {got:e} ({got:?}) vs cocoex {want:e} ({want:?}), relative {rel:e}");
}

/// Checks every problem in `data` (the JSON `coco_constrained.py` writes).
fn check_all(data: &Value, label: &str) {
    let problems = data["problems"].as_array().unwrap();
    assert!(!problems.is_empty());
    let (mut f_tally, mut g_tally, mut x0_tally) =
        (Tally::default(), Tally::default(), Tally::default());
    let mut functions = BTreeSet::new();
    for e in problems {
        let int = |k: &str| e[k].as_u64().unwrap();
        let (f, dim) = (int("function"), int("dimension") as usize);
        functions.insert(f);
        let p = ConstrainedProblem::new(params(f as u32, dim, int("instance") as u32)).unwrap();
        let id = e["id"].as_str().unwrap();
        assert_eq!(p.id(), id);
        let k = int("constraints") as usize;
        assert_eq!(p.constraints(), k, "{id} number of constraints");
        for (j, (g, w)) in p
            .initial_solution()
            .iter()
            .zip(bits_vec(&e["initial_solution"]))
            .enumerate()
        {
            x0_tally.check(*g, w, &format!("{id} initial_solution[{j}]"));
        }
        // COCO's best parameter as printed (%.16f) is ours to 1e-15.
        let printed = bits_vec(&e["xopt"]);
        for (j, (g, w)) in p.xopt().iter().zip(&printed).enumerate() {
            assert!((g - w).abs() <= 1e-15, "{id} xopt[{j}]: {g} vs {w}");
        }
        let mut at: Vec<Vec<f64>> = data["points"][dim.to_string()]
            .as_array()
            .unwrap()
            .iter()
            .map(bits_vec)
            .collect();
        at.push(bits_vec(&e["initial_solution"]));
        at.push(printed);
        let (fs, gs) = (e["f"].as_array().unwrap(), e["g"].as_array().unwrap());
        assert_eq!((fs.len(), gs.len()), (at.len(), at.len()), "{id}");
        assert_eq!(
            p.form(),
            Form {
                constraints: k,
                ..Form::single()
            },
            "{id}"
        );
        let mut counts = Counts::default();
        let mut values = vec![0.0; k];
        let mut full = Evaluation::for_form(&p.form());
        for (i, ((x, fw), gw)) in at.iter().zip(fs).zip(gs).enumerate() {
            let (want_f, want_g) = (from_bits(fw), unpack(gw, k));
            assert_eq!(want_g.len(), k, "{id} point {i}");
            f_tally.check(p.evaluate(x), want_f, &format!("{id} f at point {i}"));
            counts.objective(x);
            p.evaluate_constraints(x, &mut values);
            counts.constraints(x);
            for (j, (g, w)) in values.iter().zip(&want_g).enumerate() {
                g_tally.check(*g, *w, &format!("{id} g{j} at point {i}"));
            }
            // Both at once: the same values.
            p.evaluate_full(x, &mut Noise::none(), &mut full);
            same_bits(
                full.objectives[0],
                want_f,
                &format!("{id} full f at point {i}"),
            );
            for (j, (g, w)) in full.constraints.iter().zip(&want_g).enumerate() {
                same_bits(*g, *w, &format!("{id} full g{j} at point {i}"));
            }
        }
        assert_eq!(counts.evaluations, int("evaluations"), "{id} evaluations");
        assert_eq!(
            counts.evaluations_constraints,
            int("evaluations_constraints"),
            "{id} evaluations_constraints"
        );
        // COCO's best value is f at its best parameter (printed: to 1e-15 in x).
        let at_xopt = from_bits(fs.last().unwrap());
        let fopt = p.fopt();
        assert!(
            (fopt - at_xopt).abs() <= 1e-9 * fopt.abs().max(1.0),
            "{id}: fopt {fopt:e}, cocoex f(printed xopt) {at_xopt:e}"
        );
        assert_eq!(p.evaluate(p.xopt()), fopt, "{id}: f(xopt) = fopt");
    }
    assert_eq!(functions.len(), 54, "every function");
    println!(
        "{label}: {} problems; bit-exact: {} objective values, {} constraint values, {} \
         coordinates of initial solutions",
        problems.len(),
        f_tally.values,
        g_tally.values,
        x0_tally.values,
    );
}

#[test]
fn committed_vectors_equal_cocoex() {
    let data: Value = serde_json::from_str(VECTORS).unwrap();
    check_all(&data, "committed");
}

/// New points, instances 3 and 15, in 3-D and 20-D, straight from cocoex.
#[test]
fn live_cocoex_agrees() {
    let Some(py) = cocoex_python() else { return };
    let args = [
        "-",
        "--seed",
        "7",
        "--instances",
        "3,15",
        "--dimensions",
        "3,20",
    ];
    check_all(&run_script(&py, "coco_constrained.py", &args), "live");
}

#[test]
fn bad_parameters_name_the_key_and_what_is_allowed() {
    for (p, key, allowed) in [
        (params(0, 5, 1), "`function`", "1 to 54"),
        (params(55, 5, 1), "`function`", "1 to 54"),
        (params(1, 1, 1), "`dim`", "2 to 200"),
        (params(1, 201, 1), "`dim`", "2 to 200"),
        (params(1, 5, 0), "`instance`", "1 to 100000"),
        (params(1, 5, 100_001), "`instance`", "1 to 100000"),
    ] {
        let e = ConstrainedProblem::new(p).unwrap_err().to_string();
        assert!(e.contains(key) && e.contains(allowed), "{e}");
    }
}

/// COCO's promises about every problem (`suite_cons_bbob_problems.c`): the initial
/// solution is feasible and strictly inside the box; at the optimum `xopt` every
/// constraint holds and the objective is `fopt`; the number of constraints is
/// `a + a / 2` for `a` = 1, 2, 6, 6 + d/2, 6 + d, 6 + 3d active ones.
#[test]
fn initial_solution_is_feasible_and_the_optimum_holds() {
    for dim in [2, 3, 7, 10, 33, 40] {
        for function in 1..=54 {
            let p = ConstrainedProblem::new(params(function, dim, 7)).unwrap();
            let active = [1, 2, 6, 6 + dim / 2, 6 + dim, 6 + 3 * dim][(function as usize - 1) % 6];
            assert_eq!(p.constraints(), active + active / 2, "{}", p.id());
            let mut g = vec![0.0; p.constraints()];
            let x0 = p.initial_solution();
            assert!(
                x0.iter().all(|v| -5.0 < *v && *v < 5.0),
                "{} {x0:?}",
                p.id()
            );
            p.evaluate_constraints(x0, &mut g);
            assert!(g.iter().all(|&v| v <= 0.0), "{} g(x0) {g:?}", p.id());
            p.evaluate_constraints(p.xopt(), &mut g);
            assert!(g.iter().all(|&v| v <= 0.0), "{} g(xopt) {g:?}", p.id());
            assert_eq!(p.evaluate(p.xopt()), p.fopt(), "{}", p.id());
            assert!(p.evaluate(x0) > p.fopt(), "{}", p.id());
        }
    }
}
