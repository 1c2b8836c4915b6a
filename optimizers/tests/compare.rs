//! Does each optimiser optimise? Shifted sphere and shifted Rastrigin in 5-D on
//! [-5, 5]^5, optimum at x = (1.7, ..., 1.7), 20 seeds each.

mod common;

use common::{drive, median, rastrigin, sphere};
use optbench_core::{Bounds, Optimizer};
use optbench_optimizers::coa::CoaParams;
use optbench_optimizers::ga::GaParams;
use optbench_optimizers::random::RandomParams;

const SEEDS: u64 = 20;
const BUDGET: usize = 20_000;

fn bounds() -> Bounds {
    Bounds::uniform(5, -5.0, 5.0).unwrap()
}

/// Runs `opt` on `f` for every seed with `BUDGET` evaluations; the best values.
fn bests(opt: &dyn Optimizer, f: &dyn Fn(&[f64]) -> f64) -> Vec<f64> {
    (0..SEEDS)
        .map(|s| drive(opt, &bounds(), s, BUDGET, f).best)
        .collect()
}

/// Counts the seeds that reach `tol` and asserts "most": at least 15 of 20.
fn reaches(opt: &dyn Optimizer, tol: f64) {
    let b = bests(opt, &sphere(1.7));
    let hits = b.iter().filter(|&&v| v <= tol).count();
    assert!(hits >= 15, "{}: {hits}/20 reach {tol:e}; {b:?}", opt.id());
}

/// Tolerances on the shifted sphere at 20,000 evaluations (measured medians in
/// brackets): coa@paper 1e-3 (2e-4), coa@paper_text 1e-4 (6e-7), ga@paper 5e-2 (7e-3),
/// ga@textbook 1e-2 (7e-4).
#[test]
fn each_reaches_tolerance_on_shifted_sphere() {
    reaches(&CoaParams::paper().check().unwrap(), 1e-3);
    reaches(&CoaParams::paper_text().check().unwrap(), 1e-4);
    reaches(&GaParams::paper().check().unwrap(), 5e-2);
    reaches(&GaParams::textbook().check().unwrap(), 1e-2);
}

/// Random search, against a closed form: the optimum's ball of squared radius t = 2
/// lies inside the box, so one uniform point lands in it with probability
/// p = V_5(sqrt 2) / 10^5 = (8 π² / 15) 2^(5/2) / 10^5 = 2.978e-4, and 20,000 points
/// reach t with probability 1 - (1 - p)^20000 = 0.9974. 15 of 20 seeds must (the chance
/// of fewer is about 1e-11 if the search is uniform).
#[test]
fn random_reaches_the_closed_form_rate() {
    let p = 8.0 * std::f64::consts::PI.powi(2) / 15.0 * 2f64.powf(2.5) / 1e5;
    assert!((p - 2.978e-4).abs() < 1e-6);
    reaches(&RandomParams::paper().check().unwrap(), 2.0);
}

/// Shifted Rastrigin at equal budget (20,000 evaluations): each optimiser's median best
/// is below random search's, and it wins at least 15 of the 20 seed-by-seed pairs.
#[test]
fn each_beats_random_on_shifted_rastrigin() {
    let f = rastrigin(1.7);
    let random = bests(&RandomParams::paper().check().unwrap(), &f);
    let others: [(&str, Box<dyn Optimizer>); 4] = [
        ("coa@paper", Box::new(CoaParams::paper().check().unwrap())),
        (
            "coa@paper_text",
            Box::new(CoaParams::paper_text().check().unwrap()),
        ),
        ("ga@paper", Box::new(GaParams::paper().check().unwrap())),
        (
            "ga@textbook",
            Box::new(GaParams::textbook().check().unwrap()),
        ),
    ];
    for (name, opt) in others {
        let b = bests(&opt, &f);
        let wins = b.iter().zip(&random).filter(|(o, r)| o < r).count();
        assert!(
            median(b.clone()) < median(random.clone()) && wins >= 15,
            "{name}: {wins}/20 wins; {b:?} vs {random:?}"
        );
    }
}
