//! NSGA-II and SMS-EMOA on problems with a closed-form Pareto front (ZDT1, Zitzler, Deb
//! and Thiele 2000, and a constrained variant), constraint domination on hand cases,
//! integer variables, the budget and determinism.

use optbench_core::front::hypervolume;
use optbench_core::{Batch, Bounds, Domain, Evaluations, Form, Optimizer, Rng, Search};
use optbench_optimizers::builtin::Builtin;
use optbench_optimizers::moo::sort::{
    constrained_dominance, crowding_distance, dominance, fast_fronts, fronts, fronts_of_two,
};
use optbench_optimizers::moo::{GeneticParams, hypervolume::contributions};
use optbench_optimizers::nsga2::Nsga2Params;
use optbench_optimizers::sms_emoa::SmsEmoaParams;
use rand::{Rng as _, SeedableRng};
use std::cmp::Ordering::{Equal, Greater, Less};

/// ZDT1 on `[0, 1]^n`: `f1 = x1`, `g = 1 + 9 mean(x2..xn)`, `f2 = g (1 - sqrt(f1 / g))`.
/// The front is `f2 = 1 - sqrt(f1)` (g = 1); the area it dominates in `(1, 1)` is
/// `1 - int_0^1 (1 - sqrt t) dt = 2/3`.
fn zdt1(x: &[f64]) -> [f64; 2] {
    let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64;
    [x[0], g * (1.0 - (x[0] / g).sqrt())]
}

/// Drives `opt` on the box `bounds` for `budget` evaluations of `eval` (objectives and
/// constraint values of `form`), the last generation cut short and untold as the
/// framework does; every asked point is checked by `check`. Returns every evaluated
/// point's objectives and violation.
fn drive(
    opt: &dyn Optimizer,
    bounds: &Bounds,
    form: Form,
    seed: u64,
    budget: usize,
    eval: impl Fn(&[f64]) -> (Vec<f64>, Vec<f64>),
    check: impl Fn(&[f64]),
) -> Vec<(Vec<f64>, f64)> {
    let mut rng = Rng::seed_from_u64(seed);
    let mut search = opt.start(bounds, &mut rng);
    let mut batch = Batch::new(bounds.dim());
    let mut evaluations = Evaluations::new(form);
    let mut seen = Vec::new();
    while seen.len() < budget {
        batch.clear();
        search.ask(&mut rng, &mut batch);
        if batch.is_empty() {
            break;
        }
        let take = batch.len().min(budget - seen.len());
        evaluations.clear();
        for x in batch.rows().take(take) {
            assert!(bounds.contains(x), "outside the bounds: {x:?}");
            check(x);
            let (f, g) = eval(x);
            evaluations.push(&f, &g);
            seen.push((f, optbench_core::form::violation(&g)));
        }
        if take < batch.len() {
            break;
        }
        search
            .tell_evaluations(&batch, &evaluations, &mut rng)
            .unwrap();
    }
    seen
}

fn two() -> Form {
    Form {
        objectives: 2,
        ..Form::single()
    }
}

/// The hypervolume in `(1, 1)` of the feasible evaluated points.
fn feasible_hypervolume(seen: &[(Vec<f64>, f64)]) -> f64 {
    let pts: Vec<[f64; 2]> = seen
        .iter()
        .filter(|(_, cv)| *cv == 0.0)
        .map(|(f, _)| [f[0], f[1]])
        .collect();
    hypervolume(&pts, [1.0, 1.0])
}

fn optimizers() -> Vec<Box<dyn Optimizer>> {
    vec![
        Box::new(Nsga2Params::default().build().unwrap()),
        Box::new(SmsEmoaParams::default().build().unwrap()),
    ]
}

#[test]
fn both_reach_the_hypervolume_of_the_zdt1_front_within_10000_evaluations() {
    // 10-D ZDT1, 10,000 evaluations, 3 seeds: within 1 % of 2/3.
    let bounds = Bounds::uniform(10, 0.0, 1.0).unwrap();
    for opt in optimizers() {
        for seed in 1..=3 {
            let seen = drive(
                &*opt,
                &bounds,
                two(),
                seed,
                10_000,
                |x| (zdt1(x).to_vec(), vec![]),
                |_| {},
            );
            assert_eq!(seen.len(), 10_000, "{}", opt.id());
            let hv = feasible_hypervolume(&seen);
            assert!(
                hv > 2.0 / 3.0 * 0.99 && hv <= 2.0 / 3.0,
                "{} seed {seed}: {hv}",
                opt.id()
            );
        }
    }
}

#[test]
fn both_reach_the_front_of_a_constrained_zdt1() {
    // ZDT1 (5-D) with g(x) = 0.5 - x1 <= 0: the feasible front is f2 = 1 - sqrt(f1) for
    // f1 in [0.5, 1], of area int_0.5^1 sqrt(t) dt = (2/3)(1 - 0.5^1.5) in (1, 1). An
    // optimiser that ignored the constraint would spread over f1 < 0.5 as well.
    let exact = 2.0 / 3.0 * (1.0 - 0.5f64.powf(1.5));
    let bounds = Bounds::uniform(5, 0.0, 1.0).unwrap();
    let form = Form {
        constraints: 1,
        ..two()
    };
    for opt in optimizers() {
        let seen = drive(
            &*opt,
            &bounds,
            form,
            7,
            6_000,
            |x| (zdt1(x).to_vec(), vec![0.5 - x[0]]),
            |_| {},
        );
        let hv = feasible_hypervolume(&seen);
        assert!(
            hv > exact * 0.99 && hv <= exact,
            "{}: {hv} against {exact}",
            opt.id()
        );
        // Most of the last 1,000 points are feasible: the search lives in the feasible
        // region once it has found it.
        let late = seen[5_000..].iter().filter(|(_, cv)| *cv == 0.0).count();
        assert!(late > 700, "{}: {late} of the last 1000 feasible", opt.id());
    }
}

#[test]
fn integer_variables_receive_only_integers_in_their_bounds() {
    // ZDT1 with x2..x4 integers in [0, 3] (the front needs them 0), x1 continuous.
    let bounds = Bounds::new(vec![0.0; 4], vec![1.0, 3.0, 3.0, 3.0])
        .unwrap()
        .with_domains(vec![
            Domain::Continuous,
            Domain::Integer,
            Domain::Integer,
            Domain::Integer,
        ])
        .unwrap();
    for opt in optimizers() {
        let seen = drive(
            &*opt,
            &bounds,
            two(),
            3,
            3_000,
            |x| {
                let z: Vec<f64> = x
                    .iter()
                    .enumerate()
                    .map(|(j, v)| if j == 0 { *v } else { v / 3.0 })
                    .collect();
                (zdt1(&z).to_vec(), vec![])
            },
            |x| {
                for &v in &x[1..] {
                    assert!(v == v.round() && (0.0..=3.0).contains(&v), "{x:?}");
                }
            },
        );
        // The integers reach 0 (g = 1): the front's area, up to the spread of x1.
        let hv = feasible_hypervolume(&seen);
        assert!(hv > 0.65, "{}: {hv}", opt.id());
    }
}

#[test]
fn the_budget_binds_and_runs_reproduce() {
    let bounds = Bounds::uniform(3, 0.0, 1.0).unwrap();
    for opt in optimizers() {
        let run = |seed| {
            drive(
                &*opt,
                &bounds,
                two(),
                seed,
                1_234,
                |x| (zdt1(x).to_vec(), vec![]),
                |_| {},
            )
        };
        let a = run(5);
        assert_eq!(a.len(), 1_234);
        assert_eq!(a, run(5), "{}", opt.id());
        assert_ne!(a, run(6), "{}", opt.id());
    }
}

#[test]
fn constraint_domination_on_hand_cases() {
    // (a, violation of a, b, violation of b, the relation of a to b)
    let cases = [
        // Feasible beats infeasible, whatever the objectives.
        ([5.0, 5.0], 0.0, [0.0, 0.0], 1e-9, Less),
        ([0.0, 0.0], 0.3, [5.0, 5.0], 0.0, Greater),
        // Two infeasible: the smaller total violation, whatever the objectives.
        ([0.0, 0.0], 2.0, [1.0, 1.0], 1.5, Greater),
        ([3.0, 3.0], 0.5, [1.0, 1.0], 1.5, Less),
        // Equal violations (both feasible, or equally infeasible): Pareto dominance.
        ([1.0, 2.0], 0.0, [1.0, 3.0], 0.0, Less),
        ([1.0, 3.0], 0.0, [2.0, 1.0], 0.0, Equal),
        ([2.0, 2.0], 1.0, [1.0, 1.0], 1.0, Greater),
        ([1.0, 1.0], 0.0, [1.0, 1.0], 0.0, Equal),
    ];
    for (a, ca, b, cb, rel) in cases {
        assert_eq!(
            constrained_dominance(&a, ca, &b, cb),
            rel,
            "{a:?} {ca} {b:?} {cb}"
        );
    }
}

#[test]
fn sorting_crowding_and_contributions_on_hand_cases() {
    // Points: a (1,5) b (2,3) c (4,1) d (3,4) e (5,5) f (2,3).
    let f = [1.0, 5.0, 2.0, 3.0, 4.0, 1.0, 3.0, 4.0, 5.0, 5.0, 2.0, 3.0];
    let all = [0, 1, 2, 3, 4, 5];
    assert_eq!(fronts(&f, 2, &all, 6), [vec![0, 1, 2, 5], vec![3], vec![4]]);
    // Crowding of the front {a, b, c}: b's neighbours span 3 of 3 in f1 and 4 of 4 in f2.
    let cd = crowding_distance(&f, 2, &[0, 1, 2]);
    assert_eq!(
        cd,
        [f64::INFINITY, (3.0 / 3.0 + 4.0 / 4.0) / 2.0, f64::INFINITY]
    );
    // Contributions in (6, 6): a (2-1)(6-5), b (4-2)(5-3), c (6-4)(3-1).
    let mut out = Vec::new();
    contributions(&[[1.0, 5.0], [2.0, 3.0], [4.0, 1.0]], [6.0, 6.0], &mut out);
    assert_eq!(out, [1.0, 4.0, 4.0]);
}

/// The two-objective sweep against the definition of the fronts and Deb's fast sort, on
/// random points of a coarse grid (many ties, duplicates, -0 and 0, infinities), random
/// subsets of members and every stop.
#[test]
fn the_sweep_of_two_objectives_gives_debs_fronts() {
    let mut rng = Rng::seed_from_u64(7);
    let grid = [
        f64::NEG_INFINITY,
        -1.0,
        -0.0,
        0.0,
        0.5,
        1.0,
        2.0,
        f64::INFINITY,
    ];
    for case in 0..300 {
        let n = 1 + case % 60;
        let f: Vec<f64> = (0..2 * n)
            .map(|_| {
                if case % 3 == 0 {
                    grid[rng.random_range(0..grid.len())]
                } else {
                    f64::from(rng.random_range(0..6u8))
                }
            })
            .collect();
        let members: Vec<usize> = (0..n).filter(|_| rng.random_bool(0.8)).collect();
        let row = |i: usize| &f[2 * i..2 * i + 2];
        let all = fronts_of_two(&f, &members, members.len());
        // The definition: no member of a front is dominated by one of it or a later
        // front, each member of front k + 1 is dominated by one of front k, and the
        // fronts hold every member once, in the members' order.
        let mut seen: Vec<usize> = all.iter().flatten().copied().collect();
        seen.sort_unstable();
        let mut want = members.clone();
        want.sort_unstable();
        assert_eq!(seen, want, "case {case}");
        for (k, front) in all.iter().enumerate() {
            let position = |i: &usize| members.iter().position(|m| m == i);
            assert!(front.windows(2).all(|w| position(&w[0]) < position(&w[1])));
            for &p in front {
                for later in &all[k..] {
                    assert!(later.iter().all(|&q| dominance(row(q), row(p)) != Less));
                }
                if k > 0 {
                    assert!(
                        all[k - 1]
                            .iter()
                            .any(|&q| dominance(row(q), row(p)) == Less)
                    );
                }
            }
        }
        for stop in 0..=members.len() {
            assert_eq!(
                fronts_of_two(&f, &members, stop),
                fast_fronts(&f, 2, &members, stop),
                "case {case}, stop {stop}"
            );
        }
    }
}

#[test]
fn parameters_out_of_range_are_refused_by_name() {
    let d = GeneticParams::default;
    let cases = [
        (
            GeneticParams {
                crossover_prob: 1.5,
                ..d()
            },
            "crossover_prob",
        ),
        (
            GeneticParams {
                mutation_prob_var: Some(-0.1),
                ..d()
            },
            "mutation_prob_var",
        ),
        (
            GeneticParams {
                mutation_eta: 0.0,
                ..d()
            },
            "mutation_eta",
        ),
        (GeneticParams { pop_size: 1, ..d() }, "pop_size"),
        (
            GeneticParams {
                offspring: Some(0),
                ..d()
            },
            "offspring",
        ),
    ];
    for (p, key) in cases {
        let e = SmsEmoaParams(p).build().unwrap_err().to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
}
