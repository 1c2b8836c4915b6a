//! COA: the original script's semantics (COA.md §2, §5) and its origin bias (§2(k)).

mod common;

use common::{asks, drive, median, sphere};
use optbench_core::{Batch, Bounds, Rng, Search};
use optbench_optimizers::coa::{CapPolicy, CoaParams, ElitePolicy};
use rand::SeedableRng;

/// Drives a concrete COA run for `iters` iterations on `f`, calling `check` after each
/// ask with (population at the start, known centres at the start, the run, the batch).
fn step_through(
    p: CoaParams,
    bounds: &Bounds,
    seed: u64,
    iters: usize,
    f: impl Fn(&[f64]) -> f64,
    mut check: impl FnMut(usize, usize, &optbench_optimizers::coa::CoaRun, &Batch),
) {
    let coa = p.check().unwrap();
    let mut rng = Rng::seed_from_u64(seed);
    let mut run = coa.run(bounds, &mut rng);
    let mut batch = Batch::new(bounds.dim());
    for _ in 0..iters {
        let (n, known) = (run.population(), run.known_centres());
        batch.clear();
        run.ask(&mut rng, &mut batch);
        assert!(
            !batch.is_empty(),
            "stopped early at iteration {}",
            run.iteration()
        );
        check(n, known, &run, &batch);
        let values: Vec<f64> = batch.rows().map(&f).collect();
        run.tell(&batch, &values, &mut rng);
    }
}

/// The population-size recursion of COA.md §5 for the script's defaults (N0 = 5,
/// Nmax = 10, 2 or 3 eggs): 5 -> Σ eggs -> 10 -> Σ eggs -> 10 ...; with duplicate removal
/// off, Σ eggs is the sum of the drawn counts, each in {Emin, ..., Emax - 1} = {2, 3}.
#[test]
fn population_alternates_like_the_script() {
    let bounds = Bounds::uniform(4, -5.0, 5.0).unwrap();
    let p = CoaParams {
        dedup_eggs: false,
        ..CoaParams::default()
    };
    let mut sizes = Vec::new();
    let mut egg_sums = Vec::new();
    step_through(p, &bounds, 3, 30, sphere(1.7), |n, _, run, _| {
        sizes.push(n);
        assert_eq!(run.egg_counts().len(), n);
        assert!(run.egg_counts().iter().all(|e| (2..=3).contains(e)));
        egg_sums.push(run.egg_counts().iter().sum::<usize>());
    });
    assert_eq!(sizes[0], 5);
    for t in 1..sizes.len() {
        let expect = if sizes[t - 1] > 10 {
            10
        } else {
            egg_sums[t - 1]
        };
        assert_eq!(sizes[t], expect, "iteration {}: {sizes:?}", t + 1);
    }
    // The alternation itself: 5, Σ, 10, Σ, 10, ... with every Σ > 10.
    for (t, &n) in sizes.iter().enumerate().skip(1) {
        if t % 2 == 0 {
            assert_eq!(n, 10, "{sizes:?}");
        } else {
            assert!(n > 10, "{sizes:?}");
        }
    }
}

/// `coa@paper` on a 6-D problem: every iteration asks exactly the eggs plus the centres
/// of unknown cost, and the counts fall in COA.md §5's ranges: iteration 1, 55-75 (5
/// centres, 50-70 eggs); iteration 2, 500-1050; then alternately 100-150 (10 centres,
/// 100-140 eggs) and 1000-2100. The egg counts of `coa@paper` are in {10, ..., 14}.
#[test]
fn paper_preset_evaluations_per_iteration() {
    let bounds = Bounds::uniform(6, -5.0, 5.0).unwrap();
    let mut per_iter = Vec::new();
    step_through(
        CoaParams::paper(),
        &bounds,
        5,
        24,
        sphere(1.7),
        |n, known, run, b| {
            assert!(run.egg_counts().iter().all(|e| (10..=14).contains(e)));
            assert_eq!(b.len(), run.eggs_laid() + n - known);
            per_iter.push(b.len());
        },
    );
    assert!((55..=75).contains(&per_iter[0]), "{per_iter:?}");
    assert!((500..=1050).contains(&per_iter[1]), "{per_iter:?}");
    for (t, &e) in per_iter.iter().enumerate().skip(2) {
        let range = if t % 2 == 0 { 100..=150 } else { 1000..=2100 };
        assert!(range.contains(&e), "iteration {}: {per_iter:?}", t + 1);
    }
}

/// The full `coa@paper` budget on a 6-D shifted sphere, 400 iterations, 2 seeds: the
/// mean evaluations per iteration lie within 5 % of COA.md §5's simulation of the script
/// (≈ 844 per iteration; the script re-evaluates the 2 known centres and 4 redundant
/// points more than this port, i.e. about 1 % of the total). Measured: 841.98 (5 seeds,
/// 839.4 to 844.0), so a run spends about 336,800 evaluations, 4.4 × `ga@paper`'s 76,200.
#[test]
fn paper_preset_spends_about_844_per_iteration() {
    let bounds = Bounds::uniform(6, -5.0, 5.0).unwrap();
    let coa = CoaParams::paper().check().unwrap();
    for seed in 0..2 {
        let o = drive(&coa, &bounds, seed, usize::MAX, sphere(1.7));
        assert_eq!(o.per_ask.len(), 400);
        let mean = o.evals as f64 / 400.0;
        assert!((844.0 * 0.95..844.0 * 1.05).contains(&mean), "{mean}");
    }
}

/// Fitness is never recomputed: the first ask holds the 5 initial centres (no cost known
/// yet); from then on at least the global best is known, and the best point told so far
/// is never asked again.
#[test]
fn known_points_are_not_asked_again() {
    let bounds = Bounds::uniform(3, -2.0, 2.0).unwrap();
    let coa = CoaParams::paper().check().unwrap();
    let mut rng = Rng::seed_from_u64(9);
    let mut run = coa.run(&bounds, &mut rng);
    assert_eq!(run.known_centres(), 0);
    let mut batch = Batch::new(3);
    let f = sphere(0.4);
    for t in 0..20 {
        let best = run.best().map(|(x, _)| x.to_vec());
        if t > 0 {
            assert!(run.known_centres() >= 1);
        }
        batch.clear();
        run.ask(&mut rng, &mut batch);
        if let Some(best) = best {
            assert!(batch.rows().all(|x| x != best.as_slice()), "gbest re-asked");
        }
        let values: Vec<f64> = batch.rows().map(&f).collect();
        run.tell(&batch, &values, &mut rng);
    }
}

/// Exactly `max_iter` iterations by default, one more with `matlab_extra_iteration`
/// (the script's `while it <= maxIter`).
#[test]
fn iteration_limit_is_exact() {
    let bounds = Bounds::uniform(2, -1.0, 1.0).unwrap();
    for (extra, expect) in [(false, 7), (true, 8)] {
        let p = CoaParams {
            max_iter: Some(7),
            var_tol: 0.0,
            matlab_extra_iteration: extra,
            ..CoaParams::default()
        };
        let o = drive(&p.check().unwrap(), &bounds, 1, usize::MAX, sphere(0.3));
        assert_eq!(o.per_ask.len(), expect);
    }
}

/// The variance stop: with a tolerance above any possible spread (a sample variance of
/// n >= 2 values in [-1, 1] is at most n/(n-1) <= 2, so the sum over 2 coordinates is at
/// most 4 < 100) the run ends after one iteration; the accuracy stop ends it once an iteration's best is below the threshold.
#[test]
fn stop_tests_end_the_run() {
    let bounds = Bounds::uniform(2, -1.0, 1.0).unwrap();
    let p = CoaParams {
        var_tol: 100.0,
        ..CoaParams::default()
    };
    let o = drive(&p.check().unwrap(), &bounds, 1, usize::MAX, sphere(0.3));
    assert_eq!(o.per_ask.len(), 1);
    let p = CoaParams {
        accuracy: Some(10.0),
        ..CoaParams::default()
    };
    let o = drive(&p.check().unwrap(), &bounds, 1, usize::MAX, sphere(0.3));
    assert_eq!(o.per_ask.len(), 1, "every cost on this box is < 10");
}

/// The origin bias of COA.md §2(k). Sphere in 5-D on [-5, 5], `coa@paper` cut to 20
/// iterations, 5 seeds, medians. With the script's elite `clip(U ⊙ gbest)` the centred
/// sphere ends at least 10^6 times lower than the same sphere shifted to x = 1.7 (COA.md
/// reports 1e-300 vs 1e-5); with the other elite rules the two differ by less than a
/// factor 100 (the problems are the same up to a translation).
#[test]
fn original_elite_favours_the_origin() {
    let bounds = Bounds::uniform(5, -5.0, 5.0).unwrap();
    let gap = |elite: ElitePolicy| {
        let p = CoaParams {
            elite,
            max_iter: Some(20),
            ..CoaParams::paper()
        };
        let coa = p.check().unwrap();
        let best = |c: f64| {
            median(
                (0..5)
                    .map(|s| drive(&coa, &bounds, s, usize::MAX, sphere(c)).best)
                    .collect(),
            )
        };
        (best(0.0), best(1.7))
    };
    let (centred, shifted) = gap(ElitePolicy::ScaledByU);
    assert!(centred < 1e-6 * shifted, "{centred:e} vs {shifted:e}");
    for elite in [ElitePolicy::Perturb, ElitePolicy::None] {
        let (centred, shifted) = gap(elite);
        assert!(
            centred > 1e-2 * shifted && shifted > 1e-2 * centred,
            "{elite:?}: {centred:e} vs {shifted:e}"
        );
    }
}

/// Every asked point lies in the bounds, for every option, on a box that excludes the
/// origin (so `U ⊙ gbest` must be clipped) and has unequal widths.
#[test]
fn every_point_within_bounds() {
    let bounds = Bounds::new(vec![2.0, -3.0, 10.0], vec![7.0, -1.0, 10.5]).unwrap();
    let variants = [
        CoaParams::default(),
        CoaParams::paper(),
        CoaParams::paper_text(),
        CoaParams {
            elite: ElitePolicy::Perturb,
            n_clusters: 3,
            egg_count: optbench_optimizers::coa::EggCount::Inclusive,
            motion_coeff: 20.0,
            ..CoaParams::default()
        },
        CoaParams {
            cap: CapPolicy::EveryIteration,
            elite: ElitePolicy::None,
            radius_coeff: 50.0,
            ..CoaParams::default()
        },
    ];
    for p in variants {
        let coa = p.check().unwrap();
        let o = drive(&coa, &bounds, 4, 20_000, sphere(0.0));
        assert!(o.evals > 0 && o.best.is_finite());
    }
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    let bounds = Bounds::uniform(3, -1.0, 1.0).unwrap();
    let coa = CoaParams::paper_text().check().unwrap();
    let trace = |seed| asks(&coa, &bounds, seed, 6, sphere(0.2));
    assert_eq!(trace(1), trace(1));
    assert_ne!(trace(1), trace(2));
}

/// One cluster per survivor or several: k-means with more than one cluster still
/// optimises (goal from the best-mean cluster) and stays deterministic.
#[test]
fn several_clusters_work() {
    let bounds = Bounds::uniform(4, -5.0, 5.0).unwrap();
    let p = CoaParams {
        n_clusters: 4,
        motion_coeff: 2.0,
        ..CoaParams::paper()
    };
    let coa = p.check().unwrap();
    let a = drive(&coa, &bounds, 2, 10_000, sphere(1.7));
    let b = drive(&coa, &bounds, 2, 10_000, sphere(1.7));
    assert_eq!(a.best, b.best);
    assert!(a.best < 0.5, "{}", a.best);
}

/// Paper text, step (5): after iteration 1 with a cap that never binds (n_max = 1000,
/// cap every iteration), the survivors are the 5 centres and the eggs minus the
/// floor(0.1 × eggs) worst; with kill_frac = 0 nothing dies. Duplicate removal is off
/// so the egg total is the sum of the drawn counts.
#[test]
fn paper_text_kills_the_worst_tenth() {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    for kill_frac in [0.1, 0.0, 0.5] {
        let p = CoaParams {
            n_max: 1000,
            kill_frac,
            dedup_eggs: false,
            ..CoaParams::paper_text()
        };
        let coa = p.check().unwrap();
        let mut rng = Rng::seed_from_u64(8);
        let mut run = coa.run(&bounds, &mut rng);
        let mut batch = Batch::new(3);
        run.ask(&mut rng, &mut batch);
        let eggs: usize = run.egg_counts().iter().sum();
        assert_eq!(batch.len(), 5 + eggs);
        let v: Vec<f64> = batch.rows().map(sphere(1.7)).collect();
        run.tell(&batch, &v, &mut rng);
        let killed = (kill_frac * eggs as f64).floor() as usize;
        assert_eq!(run.population(), 5 + eggs - killed, "kill_frac {kill_frac}");
    }
}
