//! bbob-noisy (f101-f130) against cocoex 2.8.2: noisy values, noise-free values and the
//! noise draws.
//!
//! - `data/bbob_noisy.json` (made by `data/bbob_noisy.py`, seed 0): the first 200 uniform
//!   and normal draws of a fresh cocoex noise state; f101-f130 in 2, 3, 5, 10, 20 and
//!   40-D, instances 1 and 2, at 4 points in the box and 2 beyond it, each problem
//!   evaluated in order from a fresh state (`coco_reset_seeds()`, as a new `cocoex.Suite`
//!   does); and 5 sequences of 40 evaluations, repeated points, NaN and infinite ones
//!   among them.
//! - The same script run live by cocoex, with other points, instances 3 and 15 and other
//!   dimensions, when a Python with cocoex is found: `$OPTBENCH_COCOEX_PYTHON`, else
//!   `.venv/cocoex/bin/python` under the workspace root; skipped with a printed reason
//!   otherwise.
//!
//! optbench's run state `noise(0)` is cocoex's fresh state. Every value is required bit
//! for bit; the count is printed
//! (`cargo test -p optbench-problems --test bbob_noisy -- --nocapture`).

use optbench_core::{Evaluation, Problem};
use optbench_problems::bbob::{
    BbobParams, BbobProblem, MixintProblem, NoiseDraws, NoiseModel, NoisyProblem,
};
use serde_json::Value;

mod cocoex_support;
use cocoex_support::{bits_vec, cocoex_python, from_bits, params, run_script};

const VECTORS: &str = include_str!("data/bbob_noisy.json");

fn problem(e: &Value) -> NoisyProblem {
    let int = |k: &str| e[k].as_u64().unwrap();
    NoisyProblem::new(BbobParams {
        function: int("function") as u32,
        dim: int("dimension") as usize,
        instance: int("instance") as u32,
    })
    .unwrap()
}

fn same(got: f64, want: f64) -> bool {
    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan())
}

/// Evaluates `p` at `xs` in order from `noise(0)` and requires cocoex's noisy and
/// noise-free values; returns the number of values compared.
fn check_sequence(p: &NoisyProblem, xs: &[Vec<f64>], noisy: &[f64], free: &[f64]) -> usize {
    let mut noise = p.noise(0);
    let mut out = Evaluation::for_form(&p.form());
    let mut compared = 0;
    for (k, x) in xs.iter().enumerate() {
        p.evaluate_full(x, &mut noise, &mut out);
        let what = format!("{} evaluation {k}", p.id());
        assert!(
            same(out.objectives[0], noisy[k]),
            "{what}: noisy {:e} vs cocoex {:e}",
            out.objectives[0],
            noisy[k]
        );
        compared += 1;
        if x.iter().all(|v| v.is_finite()) {
            // cocoex keeps no noise-free value of a point it does not evaluate.
            assert!(
                same(out.noise_free[0], free[k]),
                "{what}: noise-free {:e} vs cocoex {:e}",
                out.noise_free[0],
                free[k]
            );
            assert_eq!(p.evaluate(x).to_bits(), free[k].to_bits(), "{what}");
            compared += 1;
        }
    }
    compared
}

/// Checks the JSON `bbob_noisy.py` writes; prints what was compared.
fn check_all(data: &Value, label: &str) {
    // The draws themselves.
    let mut draws = NoiseDraws::new(0);
    for (k, want) in bits_vec(&data["draws"]["uniform"]).iter().enumerate() {
        assert_eq!(
            draws.uniform().to_bits(),
            want.to_bits(),
            "uniform draw {k}"
        );
    }
    for (k, want) in bits_vec(&data["draws"]["gaussian"]).iter().enumerate() {
        assert_eq!(
            draws.gaussian().to_bits(),
            want.to_bits(),
            "normal draw {k}"
        );
    }
    let points = &data["points"];
    let problems = data["problems"].as_array().unwrap();
    assert!(!problems.is_empty());
    let mut values = 0;
    let mut functions = std::collections::BTreeSet::new();
    for e in problems {
        let p = problem(e);
        assert_eq!(p.id(), e["id"].as_str().unwrap());
        assert_eq!(p.name(), e["name"].as_str().unwrap());
        assert_eq!(
            p.noise_free().fopt().to_bits(),
            from_bits(&e["fopt"]).to_bits(),
            "{}",
            p.id()
        );
        let xs: Vec<Vec<f64>> = points[&e["dimension"].as_u64().unwrap().to_string()]
            .as_array()
            .unwrap()
            .iter()
            .map(bits_vec)
            .collect();
        assert!(xs.iter().any(|x| x.iter().any(|v| v.abs() > 5.0)));
        values += check_sequence(&p, &xs, &bits_vec(&e["noisy"]), &bits_vec(&e["free"]));
        functions.insert(p.function());
    }
    assert_eq!(functions.len(), 30);
    let sequences = data["sequences"].as_array().unwrap();
    let mut in_sequences = 0;
    for s in sequences {
        let p = problem(s);
        let xs: Vec<Vec<f64>> = s["x"].as_array().unwrap().iter().map(bits_vec).collect();
        let noisy = bits_vec(&s["noisy"]);
        in_sequences += check_sequence(&p, &xs, &noisy, &bits_vec(&s["free"]));
        // The same point gives another value on each call (the Cauchy model's only now
        // and then: with probability p).
        if !matches!(p.model(), NoiseModel::Cauchy { .. }) {
            assert_ne!(noisy[0].to_bits(), noisy[1].to_bits(), "{}", p.id());
        }
    }
    println!(
        "{label} bbob-noisy: 400 draws, {} problems and {} sequences from a fresh state: \
         {values} + {in_sequences} noisy and noise-free values, all bit-exact",
        problems.len(),
        sequences.len()
    );
}

#[test]
fn committed_vectors_equal_cocoex() {
    let data: Value = serde_json::from_str(VECTORS).unwrap();
    check_all(&data, "committed");
}

/// New points, instances 3 and 15, straight from cocoex.
#[test]
fn live_cocoex_agrees() {
    let Some(py) = cocoex_python() else {
        return;
    };
    let args = [
        "-",
        "--seed",
        "7",
        "--instances",
        "3,15",
        "--dimensions",
        "3,10,40",
    ];
    check_all(&run_script(&py, "bbob_noisy.py", &args), "live");
}

/// The noise-free functions are bbob's where COCO builds them alike (f1, f8, f14), with
/// bbob's instance randomness; the others differ from bbob's only beyond the box (no
/// penalty: f7, f17, f21) or everywhere (f10 with conditioning 1e4, f19 scaled by 1).
#[test]
fn noise_free_values_are_bbobs_functions() {
    let x_in = [1.5, -2.25, 3.0, 0.5, -4.0];
    let x_out = [6.5, -2.25, 3.0, 0.5, -7.0];
    for function in 101..=130 {
        let p = NoisyProblem::new(params(function, 5, 3)).unwrap();
        let base = p.noise_free().function();
        let bbob = BbobProblem::new(params(base, 5, 3)).unwrap();
        assert_eq!(p.noise_free().fopt(), bbob.fopt(), "f{function}");
        assert_eq!(p.noise_free().xopt(), bbob.xopt(), "f{function}");
        let (inside, outside) = match base {
            1 | 8 | 14 => (true, true),
            7 | 17 | 21 => (true, false),
            _ => (false, false),
        };
        assert_eq!(
            p.evaluate(&x_in) == bbob.evaluate(&x_in),
            inside,
            "f{function}"
        );
        assert_eq!(
            p.evaluate(&x_out) == bbob.evaluate(&x_out),
            outside,
            "f{function}"
        );
    }
}

/// The models and constants of `suite_bbob_noisy.c`; each group of three is Gaussian,
/// uniform, Cauchy.
#[test]
fn noise_models_are_cocos() {
    let model = |f: u32, d: usize| NoisyProblem::new(params(f, d, 1)).unwrap().model();
    assert_eq!(model(104, 5), NoiseModel::Gaussian { beta: 0.01 });
    assert_eq!(
        model(102, 4),
        NoiseModel::Uniform {
            alpha: 0.01 * (0.49 + 0.25),
            beta: 0.01
        }
    );
    assert_eq!(
        model(106, 2),
        NoiseModel::Cauchy {
            alpha: 0.01,
            p: 0.05
        }
    );
    assert_eq!(model(125, 5), NoiseModel::Gaussian { beta: 1.0 });
    assert_eq!(
        model(129, 4),
        NoiseModel::Uniform {
            alpha: 0.74,
            beta: 1.0
        }
    );
    assert_eq!(model(130, 2), NoiseModel::Cauchy { alpha: 1.0, p: 0.2 });
}

/// Runs own their noise: the same seed gives the same values, another seed others, and
/// two problems evaluated in turn do not disturb each other's sequences.
#[test]
fn each_run_owns_its_noise() {
    let p = NoisyProblem::new(params(107, 3, 1)).unwrap();
    let q = NoisyProblem::new(params(122, 3, 1)).unwrap();
    let x = [0.5, 1.0, -1.0];
    let run = |p: &NoisyProblem, seed: u64, n: usize| {
        let mut noise = p.noise(seed);
        let mut out = Evaluation::for_form(&p.form());
        (0..n)
            .map(|_| {
                p.evaluate_full(&x, &mut noise, &mut out);
                out.objectives[0]
            })
            .collect::<Vec<_>>()
    };
    let alone = run(&p, 5, 10);
    assert_eq!(alone, run(&p, 5, 10));
    assert_ne!(alone, run(&p, 6, 10));
    let (mut a, mut b) = (p.noise(5), q.noise(5));
    let mut out = Evaluation::for_form(&p.form());
    for want in &alone {
        p.evaluate_full(&x, &mut a, &mut out);
        assert_eq!(out.objectives[0], *want);
        q.evaluate_full(&x, &mut b, &mut out);
    }
    // Seed s is cocoex's state after s draws of each kind (f107: one normal draw per
    // evaluation).
    assert_eq!(run(&p, 0, 10)[4..8], run(&p, 4, 4)[..]);
}

#[test]
fn bad_parameters_name_the_key_and_what_is_allowed() {
    for function in [1, 100, 131] {
        let e = NoisyProblem::new(params(function, 5, 1))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`function`") && e.contains("101 to 130"), "{e}");
    }
    let e = NoisyProblem::new(params(101, 1, 1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`dim`") && e.contains("2 to 200"), "{e}");
    let e = NoisyProblem::new(params(130, 5, 0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`instance`") && e.contains("1 to 200000"), "{e}");
}

/// cocoex answers an infinite coordinate before a NaN one (`coco_evaluate_function`),
/// in every suite: `[NaN, inf]` gives `+inf` (cocoex 2.8.2: bbob f1 2-D at `[nan, inf]`,
/// `[inf, nan]` and `[-inf, 1]` gives `inf` each).
#[test]
fn an_infinity_comes_before_a_nan() {
    let bbob = BbobProblem::new(params(1, 2, 1)).unwrap();
    let noisy = NoisyProblem::new(params(101, 2, 1)).unwrap();
    for x in [
        [f64::NAN, f64::INFINITY],
        [f64::INFINITY, f64::NAN],
        [f64::NEG_INFINITY, 1.0],
    ] {
        assert_eq!(bbob.evaluate(&x), f64::INFINITY);
        assert_eq!(noisy.evaluate(&x), f64::INFINITY);
    }
    assert!(bbob.evaluate(&[f64::NAN, 1.0]).is_nan());
    // cocoex 2.8.2: bbob-mixint f1 5-D at [nan, inf, 0, 0, 0] gives inf.
    let mixint = MixintProblem::new(params(1, 5, 1)).unwrap();
    let x = [f64::NAN, f64::INFINITY, 0.0, 0.0, 0.0];
    assert_eq!(mixint.evaluate(&x), f64::INFINITY);
}
