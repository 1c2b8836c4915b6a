//! Differential evolution: tolerances on 5-D problems, SciPy's `differential_evolution`
//! side by side in 10-D, what one ask holds, bounds, determinism.

mod common;

use common::{asks, bests20, drive, ellipsoid, median, rastrigin, rosenbrock, sphere};
use optbench_core::{Bounds, Optimizer};
use optbench_optimizers::de::{DeParams, Init, Strategy, Updating};

/// `[-5, 5]^dim`.
fn cube(dim: usize) -> Bounds {
    Bounds::uniform(dim, -5.0, 5.0).unwrap()
}

/// At least 15 of 20 seeds reach `tol` in 5-D with 20,000 evaluations.
fn most_reach(opt: &dyn Optimizer, f: &dyn Fn(&[f64]) -> f64, tol: f64, what: &str) {
    common::most_reach(opt, &cube(5), 20_000, f, tol, what);
}

/// 5-D, optimum at (1.7, ..., 1.7), 20,000 evaluations: the default has `NP = 75`, so
/// 265 generations. best1bin contracts geometrically on convex quadratics: the measured
/// 20-seed medians are 2.5e-31 (sphere) and 5.1e-26 (ellipsoid, condition 1e6: DE's
/// coordinate-wise crossover suits a separable problem), every seed alike, so 1e-20 and
/// 1e-16 leave ten orders of margin. Rosenbrock's curved valley is slower (median
/// 1.8e-13, 15th best 7.4e-13, one seed stuck at 3.9 near the local minimum): 1e-8.
#[test]
fn default_reaches_tolerances_in_5d() {
    let de = DeParams::default().check().unwrap();
    most_reach(&de, &sphere(1.7), 1e-20, "sphere");
    most_reach(&de, &ellipsoid(1.7), 1e-16, "ellipsoid");
    most_reach(&de, &rosenbrock(1.7), 1e-8, "rosenbrock");
}

/// Storn and Price's first choice (rand/1/bin, F = 0.5, CR = 0.1, NP = 50, deferred):
/// measured medians 2.5e-31 (sphere), 5.1e-26 (ellipsoid) and 9.1e-2 (Rosenbrock, worst
/// 0.21: CR = 0.1 changes one or two coordinates per trial, slow in a non-separable
/// valley); tolerances 1e-20, 1e-16 and 0.5.
#[test]
fn storn_price_reaches_tolerances_in_5d() {
    let de = DeParams::storn_price().check().unwrap();
    most_reach(&de, &sphere(1.7), 1e-20, "sphere");
    most_reach(&de, &ellipsoid(1.7), 1e-16, "ellipsoid");
    most_reach(&de, &rosenbrock(1.7), 0.5, "rosenbrock");
}

/// SciPy 1.17.1 `differential_evolution` with its defaults (best1bin, popsize 15,
/// mutation (0.5, 1), recombination 0.7, latinhypercube, immediate), `polish=False` and
/// `tol=0` so that the budget binds, on the same shifted functions in 10-D on
/// `[-5, 5]^10`, best of the first 20,000 evaluations, seeds 0-19
/// (`tests/reference/scipy_de.py`). Its upper medians of the 20 runs: sphere 2.197e-11,
/// Rastrigin 19.487, Rosenbrock 1.834 (means of the middle two: 2.03e-11, 19.48, 1.80).
/// Same algorithm, other random streams, so only the order is compared: within a factor
/// 10 for the sphere (its values span two decades between seeds: 4.9e-13 to 6.0e-10),
/// within 1.5 for Rastrigin and Rosenbrock, both ways. Measured here: 5.9e-11, 21.8,
/// 1.96.
#[test]
fn default_matches_scipy_medians_in_10d() {
    let de = DeParams::default().check().unwrap();
    type Objective<'a> = &'a dyn Fn(&[f64]) -> f64;
    let cases: [(&str, Objective, f64, f64); 3] = [
        ("sphere", &sphere(1.7), 2.197e-11, 10.0),
        ("rastrigin", &rastrigin(1.7), 19.487, 1.5),
        ("rosenbrock", &rosenbrock(1.7), 1.834, 1.5),
    ];
    for (name, f, scipy, factor) in cases {
        let m = median(bests20(&de, &cube(10), 20_000, f));
        assert!(
            m <= scipy * factor && m >= scipy / factor,
            "{name}: optbench median {m:e}, SciPy {scipy:e}, allowed factor {factor}"
        );
    }
}

/// Immediate updating: the initial population (NP = max(5, 15 × 4) = 60), then one
/// trial per ask; deferred: NP trials per ask. rand2bin on 1 variable needs 6 members.
#[test]
fn asks_hold_a_population_then_trials() {
    let bounds = Bounds::uniform(4, -1.0, 1.0).unwrap();
    let de = DeParams::default().check().unwrap();
    let o = drive(&de, &bounds, 1, 1_000, sphere(0.3));
    assert_eq!(o.per_ask[0], 60);
    assert!(o.per_ask[1..].iter().all(|&n| n == 1));
    assert_eq!(o.evals, 1_000);
    let deferred = DeParams {
        updating: Updating::Deferred,
        ..DeParams::default()
    };
    let o = drive(&deferred.check().unwrap(), &bounds, 1, 600, sphere(0.3));
    assert_eq!(o.per_ask, vec![60; 10]);
    let tiny = DeParams {
        strategy: Strategy::Rand2bin,
        popsize: 1,
        ..DeParams::default()
    };
    let one = Bounds::uniform(1, 0.0, 1.0).unwrap();
    assert_eq!(
        drive(&tiny.check().unwrap(), &one, 1, 50, sphere(0.3)).per_ask[0],
        6
    );
}

/// The Latin hypercube puts exactly one initial member in each of the NP equal slices
/// of every variable's range.
#[test]
fn latin_hypercube_fills_every_slice() {
    let bounds = Bounds::new(vec![-2.0, 10.0, 0.0], vec![3.0, 11.0, 0.5]).unwrap();
    let de = DeParams::default().check().unwrap();
    let b = &asks(&de, &bounds, 9, 1, sphere(0.0))[0];
    let np = b.len();
    assert_eq!(np, 45);
    for j in 0..3 {
        let mut seen = vec![false; np];
        for x in b.rows() {
            let t = (x[j] - bounds.lower()[j]) / bounds.width(j);
            seen[((t * np as f64) as usize).min(np - 1)] = true;
        }
        assert!(seen.iter().all(|&s| s), "variable {j}");
    }
}

/// Never worse: the best member after each tell is the best value told so far (greedy
/// selection and promotion to slot 0), for both updatings.
#[test]
fn best_member_is_best_told() {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    for updating in [Updating::Immediate, Updating::Deferred] {
        let de = DeParams {
            updating,
            ..DeParams::default()
        };
        let mut run = de.check().unwrap().run(&bounds);
        common::assert_keeps_best_told(&mut run, 3, 4, 300, |r| r.best().map(|b| b.1));
    }
}

/// Every strategy, both initialisations and both updatings stay inside an asymmetric,
/// narrow box with F up to 1.9 (many trial coordinates leave it and are redrawn).
#[test]
fn every_point_within_bounds() {
    let bounds = Bounds::new(vec![2.0, -3.0, 10.0], vec![7.0, -1.0, 10.001]).unwrap();
    for strategy in [
        Strategy::Best1bin,
        Strategy::Rand1bin,
        Strategy::Currenttobest1bin,
        Strategy::Randtobest1bin,
        Strategy::Best2bin,
        Strategy::Rand2bin,
    ] {
        for (init, updating) in [
            (Init::LatinHypercube, Updating::Immediate),
            (Init::Random, Updating::Deferred),
        ] {
            let p = DeParams {
                strategy,
                init,
                updating,
                mutation: [1.2, 1.9],
                ..DeParams::default()
            };
            let o = drive(&p.check().unwrap(), &bounds, 3, 2_000, sphere(0.0));
            assert_eq!(o.evals, 2_000);
        }
    }
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    for p in [DeParams::default(), DeParams::storn_price()] {
        common::assert_deterministic(&p.check().unwrap(), 50);
    }
}

/// Each invalid value is refused with an error naming its key; the boundary values are
/// accepted; the TOML/JSON spelling is snake_case and unknown keys are refused.
#[test]
fn params_are_checked() {
    let base = DeParams::default;
    for (p, key) in [
        (
            DeParams {
                popsize: 0,
                ..base()
            },
            "popsize",
        ),
        (
            DeParams {
                mutation: [0.9, 0.5],
                ..base()
            },
            "mutation",
        ),
        (
            DeParams {
                mutation: [-0.1, 0.5],
                ..base()
            },
            "mutation",
        ),
        (
            DeParams {
                mutation: [0.5, 2.0],
                ..base()
            },
            "mutation",
        ),
        (
            DeParams {
                mutation: [f64::NAN, 1.0],
                ..base()
            },
            "mutation",
        ),
        (
            DeParams {
                recombination: 1.01,
                ..base()
            },
            "recombination",
        ),
        (
            DeParams {
                recombination: f64::NAN,
                ..base()
            },
            "recombination",
        ),
    ] {
        assert_eq!(common::rejected_key(p.check()), key);
    }
    for p in [
        DeParams {
            mutation: [0.0, 1.999],
            recombination: 0.0,
            popsize: 1,
            ..base()
        },
        DeParams {
            mutation: [0.5, 0.5],
            recombination: 1.0,
            ..base()
        },
    ] {
        assert!(p.check().is_ok());
    }
    let p: DeParams = serde_json::from_str(
        r#"{"strategy":"currenttobest1bin","init":"random","updating":"deferred","mutation":[0.4,0.9]}"#,
    )
    .unwrap();
    assert_eq!(p.strategy, Strategy::Currenttobest1bin);
    assert_eq!(p.mutation, [0.4, 0.9]);
    assert!(serde_json::from_str::<DeParams>(r#"{"pop":3}"#).is_err());
    assert!(serde_json::from_str::<DeParams>(r#"{"strategy":"best1exp"}"#).is_err());
}
