//! SPSO 2011: tolerances on 5-D problems, the swarm per ask, confinement, the previous
//! bests, determinism.

mod common;

use common::{bests20, drive, ellipsoid, rosenbrock, sphere};
use optbench_core::{Bounds, Optimizer};
use optbench_optimizers::pso::{PsoParams, PsoUpdating};
use optbench_optimizers::random::RandomParams;

/// At least 15 of 20 seeds reach `tol` on `[-5, 5]^5` with 20,000 evaluations.
fn most_reach(opt: &dyn Optimizer, f: &dyn Fn(&[f64]) -> f64, tol: f64, what: &str) {
    let b = Bounds::uniform(5, -5.0, 5.0).unwrap();
    common::most_reach(opt, &b, 20_000, f, tol, what);
}

/// 5-D, optimum at (1.7, ..., 1.7), 20,000 evaluations = 499 moves of 40 particles.
/// On the sphere the swarm contracts geometrically (measured median 2.0e-25, worst
/// 1.0e-24): tolerance 1e-20. SPSO 2011's moves are isotropic (a ball around `G`), so on
/// the condition-1e6 ellipsoid the swarm shrinks along every axis at the pace of the
/// steep ones and stalls along the flat ones (SPSO 2011's known weakness on CEC 2013's
/// high-conditioned elliptic function, Zambrano-Bigiarini et al. 2013): measured median
/// 28, 15th best 45, worst 102; tolerance 100. Rosenbrock's valley: median 0.38, worst
/// 0.65; tolerance 1. Asynchronous updating (`pso@async`) measures alike: medians
/// 6.1e-26, 15, 0.36; 15th best 2.4e-25, 31, 0.40. Random search with the same budget,
/// for scale, stays above 1e2 on the ellipsoid in every seed (checked below).
#[test]
fn reaches_tolerances_in_5d() {
    for p in [PsoParams::default(), PsoParams::asynchronous()] {
        let pso = p.check().unwrap();
        most_reach(&pso, &sphere(1.7), 1e-20, "sphere");
        most_reach(&pso, &ellipsoid(1.7), 100.0, "ellipsoid");
        most_reach(&pso, &rosenbrock(1.7), 1.0, "rosenbrock");
    }
    let random = RandomParams::default().check().unwrap();
    let b = Bounds::uniform(5, -5.0, 5.0).unwrap();
    let v = bests20(&random, &b, 20_000, &ellipsoid(1.7));
    assert!(v.iter().all(|&v| v > 100.0), "{v:?}");
}

/// The first ask is the initial swarm of 40, every later one a move of all 40
/// (synchronous) or of one particle (asynchronous).
#[test]
fn one_ask_is_one_swarm_move_or_one_particle() {
    let bounds = Bounds::uniform(3, -1.0, 1.0).unwrap();
    let pso = PsoParams::default().check().unwrap();
    let o = drive(&pso, &bounds, 1, 4_000, sphere(0.3));
    assert_eq!(o.per_ask, vec![40; 100]);
    let pso = PsoParams::asynchronous().check().unwrap();
    let o = drive(&pso, &bounds, 1, 4_000, sphere(0.3));
    assert_eq!(o.per_ask[0], 40);
    assert!(o.per_ask[1..].iter().all(|&n| n == 1));
    assert_eq!(o.per_ask.len(), 1 + 3_960);
}

/// The swarm's best previous position is the best point told so far after every tell;
/// an iteration is 1 ask (synchronous) or 40 (asynchronous).
#[test]
fn best_previous_position_is_best_told() {
    let bounds = Bounds::uniform(4, -5.0, 5.0).unwrap();
    let mut run = PsoParams::default().check().unwrap().run(&bounds);
    common::assert_keeps_best_told(&mut run, 4, 8, 100, |r| r.best().map(|b| b.1));
    assert_eq!(run.moves(), 99);
    let mut run = PsoParams::asynchronous().check().unwrap().run(&bounds);
    common::assert_keeps_best_told(&mut run, 4, 8, 1 + 40 * 25, |r| r.best().map(|b| b.1));
    assert_eq!(run.moves(), 25);
}

/// Confinement keeps every position inside an asymmetric box even when the optimum is
/// far outside (particles pile on the bounds, their velocities reversed and halved), for
/// swarms of 2 and 40, and with K = 1 and K = 39 informants.
#[test]
fn every_point_within_bounds() {
    let bounds = Bounds::new(vec![2.0, -3.0, 10.0], vec![7.0, -1.0, 10.001]).unwrap();
    for (swarm, informants, updating) in [
        (2, 1, PsoUpdating::Synchronous),
        (40, 3, PsoUpdating::Synchronous),
        (40, 39, PsoUpdating::Synchronous),
        (40, 3, PsoUpdating::Asynchronous),
    ] {
        let p = PsoParams {
            swarm,
            informants,
            updating,
            ..PsoParams::default()
        };
        let o = drive(&p.check().unwrap(), &bounds, 5, 4_000, sphere(100.0));
        assert_eq!(o.evals, 4_000);
        // The optimum of the box is its upper corner, where confinement puts particles
        // exactly: a swarm of 40 finds it.
        let f = sphere(100.0);
        if swarm == 40 {
            assert_eq!(o.best, f(&[7.0, -1.0, 10.001]));
        }
    }
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    common::assert_deterministic(&PsoParams::default().check().unwrap(), 10);
    common::assert_deterministic(&PsoParams::asynchronous().check().unwrap(), 200);
}

/// Each invalid value is refused with an error naming its key; the defaults are SPSO
/// 2011's `w = 1/(2 ln 2) = 0.72135`, `c = 0.5 + ln 2 = 1.19315`, S = 40, K = 3.
#[test]
fn params_are_checked() {
    let base = PsoParams::default;
    for (p, key) in [
        (PsoParams { swarm: 1, ..base() }, "swarm"),
        (
            PsoParams {
                inertia: f64::NAN,
                ..base()
            },
            "inertia",
        ),
        (
            PsoParams {
                acceleration: -0.1,
                ..base()
            },
            "acceleration",
        ),
        (
            PsoParams {
                informants: 0,
                ..base()
            },
            "informants",
        ),
    ] {
        assert_eq!(common::rejected_key(p.check()), key);
    }
    let d = base();
    approx::assert_relative_eq!(d.inertia, 0.721_347_520_444_481_7, max_relative = 1e-15);
    approx::assert_relative_eq!(
        d.acceleration,
        1.193_147_180_559_945_3,
        max_relative = 1e-15
    );
    assert_eq!((d.swarm, d.informants), (40, 3));
    let p: PsoParams = serde_json::from_str(r#"{"updating":"asynchronous"}"#).unwrap();
    assert_eq!(p, PsoParams::asynchronous());
    assert!(serde_json::from_str::<PsoParams>(r#"{"particles":3}"#).is_err());
}
