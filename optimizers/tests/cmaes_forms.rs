//! CMA-ES beyond a continuous box: pycma's augmented Lagrangian against a convex problem
//! with a closed-form KKT point and multiplier, and CMA-ES with margin (`cmawm`) against
//! integer problems with known lattice optima.

use optbench_core::{Batch, Bounds, Domain, Evaluations, Form, Optimizer, Rng, Search};
use optbench_optimizers::cmaes::{CmaesParams, CmaesRun};
use optbench_optimizers::cmawm::CmawmParams;
use rand::SeedableRng;

/// `min |x - c|^2` s.t. `g_1 = a.x - b <= 0` (active) and `g_2 = x_2 - 3 <= 0`
/// (inactive), `c = (1, 1, 0)`, `a = (1, 2, 0)`, `b = 1/2`. KKT: `x* = c - t a` with
/// `t = (a.c - b) / |a|^2 = 2.5 / 5 = 1/2`, so `x* = (1/2, 0, 0)`, `f* = 5/4`, and
/// `2 (x* - c) + lam_1 a = 0` gives `lam_1 = 2 t = 1`; `lam_2 = 0`, `g_2(x*) = -3`.
fn kkt(x: &[f64]) -> (f64, [f64; 2]) {
    let f = (x[0] - 1.0).powi(2) + (x[1] - 1.0).powi(2) + x[2] * x[2];
    (f, [x[0] + 2.0 * x[1] - 0.5, x[2] - 3.0])
}

/// Drives a constrained run through `tell_evaluations` for `budget` evaluations.
fn drive_constrained(run: &mut CmaesRun, bounds: &Bounds, seed: u64, budget: usize) -> f64 {
    let mut rng = Rng::seed_from_u64(seed);
    let form = Form {
        constraints: 2,
        ..Form::single()
    };
    let (mut batch, mut evals) = (Batch::new(bounds.dim()), Evaluations::new(form));
    let (mut spent, mut best_feasible) = (0, f64::INFINITY);
    while spent < budget {
        batch.clear();
        run.ask(&mut rng, &mut batch);
        if batch.is_empty() {
            break;
        }
        evals.clear();
        for x in batch.rows() {
            let (f, g) = kkt(x);
            if g.iter().all(|&v| v <= 0.0) {
                best_feasible = best_feasible.min(f);
            }
            evals.push(&[f], &g);
        }
        spent += batch.len();
        run.tell_evaluations(&batch, &evals, &mut rng).unwrap();
    }
    best_feasible
}

#[test]
fn the_multiplier_converges_to_the_kkt_multiplier() {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    let cma = CmaesParams::default().check().unwrap();
    assert!(cma.capabilities().constraints);
    for seed in 1..=5 {
        let mut run = cma.run(&bounds);
        let best = drive_constrained(&mut run, &bounds, seed, 3000);
        let (lam, mu) = run.lagrangian().expect("coefficients set");
        assert!((lam[0] - 1.0).abs() < 1e-3, "seed {seed}: lam {lam:?}");
        // The inactive constraint: either never violated often enough to be set (lam 0),
        // or, once set in the first generations, outside the penalised domain at x*
        // (g_2(x*) = -3 < -lam_2 / mu_2), where pycma leaves lam_2 as it is and its
        // penalty is the constant -lam_2^2 / (2 mu_2), which ranks nothing.
        assert!(
            lam[1] == 0.0 || mu[1] * -3.0 < -lam[1],
            "seed {seed}: lam {lam:?} mu {mu:?}"
        );
        assert!(mu[0] > 0.0);
        assert!((1.25..1.25 + 1e-6).contains(&best), "seed {seed}: {best}");
    }
}

/// Without constraints, `tell_evaluations` is `tell`: the same points, bit for bit.
#[test]
fn no_constraints_is_the_plain_tell() {
    let bounds = Bounds::uniform(4, -5.0, 5.0).unwrap();
    let cma = CmaesParams::default().check().unwrap();
    let sphere = |x: &[f64]| x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum::<f64>();
    let (mut a, mut b) = (cma.run(&bounds), cma.run(&bounds));
    let (mut ra, mut rb) = (Rng::seed_from_u64(3), Rng::seed_from_u64(3));
    let (mut ba, mut bb) = (Batch::new(4), Batch::new(4));
    let mut evals = Evaluations::new(Form::single());
    for _ in 0..30 {
        ba.clear();
        bb.clear();
        a.ask(&mut ra, &mut ba);
        b.ask(&mut rb, &mut bb);
        assert_eq!(ba, bb);
        let values: Vec<f64> = ba.rows().map(sphere).collect();
        a.tell(&ba, &values, &mut ra);
        evals.clear();
        for v in &values {
            evals.push(&[*v], &[]);
        }
        b.tell_evaluations(&bb, &evals, &mut rb).unwrap();
    }
}

/// `sum_j (x_j - c_j)^2` on 4 integer variables in [-3, 4] and one continuous in
/// [-5, 5], `c = (0.3, -1.7, 2.45, 3.9, 0.6)`: the minimum over the lattice is at the
/// integers nearest to `c` and the continuous optimum, `(0, -2, 2, 4, 0.6)`, value
/// `0.09 + 0.09 + 0.2025 + 0.01 = 0.3925`.
fn mixed_sphere(x: &[f64]) -> f64 {
    let c = [0.3, -1.7, 2.45, 3.9, 0.6];
    x.iter().zip(c).map(|(v, c)| (v - c) * (v - c)).sum()
}

fn mixed_bounds() -> Bounds {
    let mut d = vec![Domain::Integer; 4];
    d.push(Domain::Continuous);
    Bounds::new(
        vec![-3.0, -3.0, -3.0, -3.0, -5.0],
        vec![4.0; 4].into_iter().chain([5.0]).collect(),
    )
    .unwrap()
    .with_domains(d)
    .unwrap()
}

#[test]
fn margin_asks_integers_and_finds_the_lattice_optimum() {
    let bounds = mixed_bounds();
    let cma = CmawmParams::default().check().unwrap();
    assert_eq!(cma.id(), "cmawm");
    assert!(cma.capabilities().integer && cma.capabilities().constraints);
    for seed in 1..=10 {
        let mut rng = Rng::seed_from_u64(seed);
        let mut run = cma.start(&bounds, &mut rng);
        let mut batch = Batch::new(5);
        let mut best = (f64::INFINITY, Vec::new());
        let mut spent = 0;
        while spent < 2000 {
            batch.clear();
            run.ask(&mut rng, &mut batch);
            if batch.is_empty() {
                break;
            }
            let values: Vec<f64> = batch
                .rows()
                .map(|x| {
                    assert_eq!(bounds.inadmissible(x), None, "{x:?}");
                    assert!(bounds.contains(x), "{x:?}");
                    mixed_sphere(x)
                })
                .collect();
            for (x, &v) in batch.rows().zip(&values) {
                if v < best.0 {
                    best = (v, x.to_vec());
                }
            }
            spent += batch.len();
            run.tell(&batch, &values, &mut rng);
        }
        assert_eq!(best.1[..4], [0.0, -2.0, 2.0, 4.0], "seed {seed}");
        assert!((best.0 - 0.3925).abs() < 1e-8, "seed {seed}: {}", best.0);
    }
}

/// The margin keeps an integer variable moving: on a function of the integer variables
/// alone whose minimum is away from where the run starts to converge, the relaxed
/// CMA-ES (sigma collapsing on a plateau) stalls more often than CMA-ES with margin.
/// Measured on `sum_j |round(x_j) - 2|` over 10 integer variables in [-10, 10], 20 seeds,
/// 3000 evaluations each.
#[test]
fn margin_beats_the_relaxed_search_on_plateaus() {
    let bounds = Bounds::uniform(10, -10.0, 10.0)
        .unwrap()
        .with_domains(vec![Domain::Integer; 10])
        .unwrap();
    let relaxed = Bounds::uniform(10, -10.0, 10.0).unwrap();
    let f = |x: &[f64]| x.iter().map(|v| (v.round() - 2.0).abs()).sum::<f64>();
    let solved = |opt: &dyn Optimizer, b: &Bounds| {
        (1..=20)
            .filter(|&seed| {
                let mut rng = Rng::seed_from_u64(seed);
                let mut run = opt.start(b, &mut rng);
                let mut batch = Batch::new(10);
                let mut spent = 0;
                while spent < 3000 {
                    batch.clear();
                    run.ask(&mut rng, &mut batch);
                    if batch.is_empty() {
                        return false;
                    }
                    let values: Vec<f64> = batch.rows().map(f).collect();
                    if values.contains(&0.0) {
                        return true;
                    }
                    spent += batch.len();
                    run.tell(&batch, &values, &mut rng);
                }
                false
            })
            .count()
    };
    let margin = solved(&CmawmParams::default().check().unwrap(), &bounds);
    let plain = solved(&CmaesParams::default().check().unwrap(), &relaxed);
    assert!(
        margin >= 18 && margin > plain,
        "margin {margin}, relaxed {plain}"
    );
}
