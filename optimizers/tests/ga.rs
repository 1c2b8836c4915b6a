//! The GA: evaluation counts of the presets (COA.md §10.3-10.4), elitism, bounds,
//! determinism.

mod common;

use common::{asks, drive, sphere};
use optbench_core::{Batch, Bounds, Rng, Search};
use optbench_optimizers::ga::{Crossover, GaParams};
use rand::SeedableRng;

/// `ga@paper`: 200 initial points plus 400 generations of 200 - 10 elites children,
/// 200 + 400 × 190 = 76,200 evaluations in 401 asks, then the run ends by itself.
#[test]
fn paper_preset_uses_76200_evaluations() {
    let bounds = Bounds::uniform(6, -5.0, 5.0).unwrap();
    let ga = GaParams::paper().check().unwrap();
    let o = drive(&ga, &bounds, 1, usize::MAX, sphere(1.7));
    assert_eq!(o.evals, 76_200);
    assert_eq!(o.per_ask.len(), 401);
    assert_eq!(o.per_ask[0], 200);
    assert!(o.per_ask[1..].iter().all(|&n| n == 190));
}

/// The textbook reading keeps 2 elites: 200 + 400 × 198 = 79,400 (COA.md §10.4).
#[test]
fn textbook_preset_uses_79400_evaluations() {
    let bounds = Bounds::uniform(2, -5.0, 5.0).unwrap();
    let ga = GaParams::textbook().check().unwrap();
    let o = drive(&ga, &bounds, 1, usize::MAX, sphere(1.7));
    assert_eq!(o.evals, 79_400);
}

/// With elites the population's best is the best point told so far, every generation.
#[test]
fn elites_keep_the_best() {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    for p in [GaParams::default(), GaParams::textbook()] {
        let ga = p.check().unwrap();
        let mut rng = Rng::seed_from_u64(3);
        let mut run = ga.run(&bounds);
        let mut batch = Batch::new(3);
        let mut best_told = f64::INFINITY;
        for _ in 0..30 {
            batch.clear();
            run.ask(&mut rng, &mut batch);
            let v: Vec<f64> = batch.rows().map(sphere(1.0)).collect();
            best_told = v.iter().copied().fold(best_told, f64::min);
            run.tell(&batch, &v, &mut rng);
            assert_eq!(run.best().map(|b| b.1), Some(best_told));
        }
    }
}

/// Every child is inside an asymmetric box, for both schemes and both operators, with
/// a mutation rate of 1 (every gene reset) and of 0.
#[test]
fn every_point_within_bounds() {
    let bounds = Bounds::new(vec![2.0, -3.0, 10.0], vec![7.0, -1.0, 10.5]).unwrap();
    for base in [GaParams::default(), GaParams::textbook()] {
        for crossover in [Crossover::Scattered, Crossover::Blend] {
            for mutation_rate in [0.0, 0.3, 1.0] {
                let p = GaParams {
                    crossover,
                    mutation_rate,
                    max_iter: Some(20),
                    pop_size: 31,
                    ..base.clone()
                };
                let o = drive(&p.check().unwrap(), &bounds, 7, usize::MAX, sphere(0.0));
                assert!(o.evals > 31);
            }
        }
    }
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    let bounds = Bounds::uniform(3, -1.0, 1.0).unwrap();
    for p in [GaParams::default(), GaParams::textbook()] {
        let ga = p.check().unwrap();
        let trace = |seed| asks(&ga, &bounds, seed, 4, sphere(0.2));
        assert_eq!(trace(1), trace(1));
        assert_ne!(trace(1), trace(2));
    }
}
