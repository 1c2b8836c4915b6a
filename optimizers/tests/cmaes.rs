//! CMA-ES: convergence on shifted sphere, ellipsoid and Rosenbrock against stated
//! budgets and against pycma's evaluation counts; IPOP restarts; bounds; determinism;
//! golden first asks; parameter checks.

mod common;

use common::shifted::{ellipsoid, rosenbrock, shift, sphere};
use common::{asks, drive};
use optbench_core::{Batch, Bounds, Optimizer, Rng, Search};
use optbench_optimizers::cmaes::{CmaesParams, Restarts};
use optbench_optimizers::random::RandomParams;
use rand::SeedableRng;

/// A test function.
type Objective = fn(&[f64]) -> f64;

/// Evaluations until the first value `<= target` (`None` if the run ends or the budget
/// passes first).
fn evals_to(
    opt: &dyn Optimizer,
    n: usize,
    seed: u64,
    budget: usize,
    f: Objective,
    target: f64,
) -> Option<usize> {
    let bounds = Bounds::uniform(n, -5.0, 5.0).unwrap();
    let mut count = 0;
    let mut hit = None;
    drive(opt, &bounds, seed, budget, |x| {
        count += 1;
        let v = f(x);
        if v <= target && hit.is_none() {
            hit = Some(count);
        }
        v
    });
    hit
}

fn counts(
    opt: &dyn Optimizer,
    n: usize,
    budget: usize,
    f: Objective,
    target: f64,
) -> Vec<Option<usize>> {
    (1..=20)
        .map(|s| evals_to(opt, n, s, budget, f, target))
        .collect()
}

/// Median with failures as +inf.
fn median(c: &[Option<usize>]) -> f64 {
    common::median(
        c.iter()
            .map(|v| v.map_or(f64::INFINITY, |v| v as f64))
            .collect(),
    )
}

fn default() -> optbench_optimizers::cmaes::Cmaes {
    CmaesParams::default().check().unwrap()
}

fn successes(c: &[Option<usize>]) -> usize {
    c.iter().filter(|v| v.is_some()).count()
}

/// pycma 4.6.0 with its defaults, side by side (`tests/reference/cmaes_pycma.py`: the
/// same functions and start rule, seeds 1..=20, evaluations to the first value <= 1e-8,
/// no restarts): medians 1569 (sphere, 20/20), 4016 (ellipsoid, 20/20), 5250.5
/// (Rosenbrock, 19/20; one run stops in the local minimum). optbench's `cmaes` measured
/// 1636, 4221 and 5560 (18/20), ratios 1.04, 1.05, 1.06; the issue asks for at most 1.5.
/// The remaining gap is the tutorial's learning rates against pycma's later ones (its
/// c_mu adds 0.25, its c_sigma is larger).
#[test]
fn ten_d_within_one_and_a_half_times_pycma() {
    const PYCMA: [(&str, Objective, f64, usize); 3] = [
        ("sphere", sphere, 1569.0, 20),
        ("ellipsoid", ellipsoid, 4016.0, 20),
        ("rosenbrock", rosenbrock, 5250.5, 19),
    ];
    let cma = default();
    for (name, f, pycma_median, pycma_ok) in PYCMA {
        let c = counts(&cma, 10, 30_000, f, 1e-8);
        let m = median(&c);
        assert!(
            m <= 1.5 * pycma_median,
            "{name}: median {m} vs pycma {pycma_median}: {c:?}"
        );
        assert!(successes(&c) + 2 >= pycma_ok, "{name}: {c:?}");
    }
}

/// The 10-D ellipsoid with condition 1e6 to 1e-8: CMA-ES in every one of 20 seeds within
/// 6,000 evaluations (measured 3,741 to 4,816). Random search cannot: the set {f <= 1e-8}
/// is an ellipsoid of volume (pi^5 / 120) (1e-8)^5 / prod_j sqrt(a_j) = 2.55 (1e-40) /
/// 10^15 = 2.6e-55 in a box of volume 1e10, so a uniform draw lands in it with probability
/// 2.6e-65; even f <= 1 has probability 2.6e-25 per draw. 5 runs of 50,000 draws all end
/// above 1.
#[test]
fn ten_d_ellipsoid_solved_where_random_search_cannot() {
    let c = counts(&default(), 10, 6_000, ellipsoid, 1e-8);
    assert_eq!(successes(&c), 20, "{c:?}");
    let random = RandomParams::default().check().unwrap();
    let bounds = Bounds::uniform(10, -5.0, 5.0).unwrap();
    for seed in 1..=5 {
        let best = drive(&random, &bounds, seed, 50_000, ellipsoid).best;
        assert!(best > 1.0, "random search reached {best}");
    }
}

/// 5-D, 20 seeds, 1e-8, default (no restarts). Budgets: about twice the measured medians
/// (785 sphere, 1,544 ellipsoid, 1,955 Rosenbrock; pycma's 10-D figures halve to about
/// the same, CMA-ES costing roughly linear in n on the sphere and ellipsoid): 1,500 for the
/// sphere (measured max 1,097), 2,500 for the ellipsoid (max 1,766), 4,000 for Rosenbrock
/// (max 2,451). On Rosenbrock 2 of 20 runs converge to its local minimum near z_1 = -1
/// and stop (that is what IPOP is for), so 16 of 20 are required there, 19 elsewhere.
#[test]
fn five_d_tolerances_within_budgets() {
    let cma = default();
    for (name, f, budget, need) in [
        ("sphere", sphere as Objective, 1_500, 19),
        ("ellipsoid", ellipsoid, 2_500, 19),
        ("rosenbrock", rosenbrock, 4_000, 16),
    ] {
        let c = counts(&cma, 5, budget, f, 1e-8);
        assert!(successes(&c) >= need, "{name}: {c:?}");
    }
}

/// `cmaes@ipop` on 5-D Rosenbrock: the two runs that stop in the local minimum restart
/// (with 16 points) and reach 1e-8, 20 of 20 within 6,000 evaluations (measured max
/// 4,501). On the shifted 5-D Rastrigin (global minimum 0, about 10^5 local minima in
/// the box) IPOP reaches 1e-8 in 20 of 20 seeds within 60,000 evaluations (measured 3,685
/// to 45,572, median 26,227, once lambda reaches 64 to 256), where the plain strategy
/// (lambda = 8) stops in a local minimum in every one of the 20 runs.
#[test]
fn ipop_restarts_solve_multimodal_problems() {
    let ipop = CmaesParams::ipop().check().unwrap();
    let c = counts(&ipop, 5, 6_000, rosenbrock, 1e-8);
    assert_eq!(successes(&c), 20, "{c:?}");
    let rastrigin = |x: &[f64]| {
        let tau = std::f64::consts::TAU;
        x.iter()
            .enumerate()
            .map(|(j, v)| {
                let y = v - shift(j);
                10.0 + y * y - 10.0 * (tau * y).cos()
            })
            .sum::<f64>()
    };
    let c = counts(&ipop, 5, 60_000, rastrigin, 1e-8);
    assert!(successes(&c) >= 17, "{c:?}");
    let plain = counts(&default(), 5, 60_000, rastrigin, 1e-8);
    assert!(successes(&plain) <= 3, "{plain:?}");
}

/// IPOP doubles the population at each restart: 8, 16, 32, ... in 5-D; every restart is
/// preceded by a termination criterion, and without restarts the search ends there
/// (measured: `tolfun` after 160 asks on the sphere, f about 1e-12).
#[test]
fn ipop_doubles_the_population() {
    let bounds = Bounds::uniform(5, -5.0, 5.0).unwrap();
    let o = drive(
        &CmaesParams::ipop().check().unwrap(),
        &bounds,
        1,
        8_000,
        sphere,
    );
    let mut sizes = o.per_ask.clone();
    sizes.dedup();
    assert_eq!(&sizes[..4], [8, 16, 32, 64]);
    let mut rng = Rng::seed_from_u64(1);
    let mut run = default().run(&bounds);
    let mut batch = Batch::new(5);
    let mut asks = 0;
    loop {
        batch.clear();
        run.ask(&mut rng, &mut batch);
        if batch.is_empty() {
            break;
        }
        asks += 1;
        let v: Vec<f64> = batch.rows().map(sphere).collect();
        run.tell(&batch, &v, &mut rng);
    }
    assert!(run.termination().is_some());
    assert_eq!(run.restarts(), 0);
    assert!((50..500).contains(&asks), "{asks}");
}

/// The optimum outside the box, at the corner (5, ..., 5) of [-5, 5]^5 for the sphere
/// centred at 7 (f = 5 * 2^2 = 20 there): every asked point is inside (`drive` checks),
/// and the best value approaches 20 within 3,000 evaluations. On a box with widths
/// 1, 200 and 0.001, the per-coordinate initial deviations (0.3 width) make the sphere
/// centred inside reach 1e-12 as on a cube.
#[test]
fn every_ask_inside_the_box() {
    let cma = default();
    let bounds = Bounds::uniform(5, -5.0, 5.0).unwrap();
    for seed in 1..=5 {
        let best = drive(&cma, &bounds, seed, 3_000, common::sphere(7.0)).best;
        assert!((20.0..20.0 + 1e-6).contains(&best), "{best}");
    }
    let odd = Bounds::new(vec![0.0, -100.0, 3.0], vec![1.0, 100.0, 3.001]).unwrap();
    let centre = [0.3, 20.0, 3.0004];
    let f = |x: &[f64]| -> f64 {
        x.iter()
            .zip(&centre)
            .zip(odd.lower().iter().zip(odd.upper()))
            .map(|((v, c), (l, u))| ((v - c) / (u - l)).powi(2))
            .sum()
    };
    for seed in 1..=5 {
        let best = drive(&cma, &odd, seed, 3_000, f).best;
        assert!(best < 1e-12, "{best}");
    }
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    let bounds = Bounds::uniform(4, -2.0, 3.0).unwrap();
    for p in [CmaesParams::default(), CmaesParams::ipop()] {
        let cma = p.check().unwrap();
        let trace = |seed| asks(&cma, &bounds, seed, 30, sphere);
        assert_eq!(trace(1), trace(1));
        assert_ne!(trace(1), trace(2));
    }
}

/// Positive weights only (`active = false`, the tutorial's variant without negative
/// weights) still solves the 10-D ellipsoid, more slowly: measured median 5,926 (5,425 to
/// 6,212, 20 of 20) against 4,221 with active CMA; pycma 4.6.0 with `CMA_active = False`,
/// side by side as in `tests/reference/cmaes_pycma.py`: median 5,720.5 (5,253 to 6,037).
#[test]
fn positive_weights_variant_solves_the_ellipsoid() {
    let p = CmaesParams {
        active: false,
        ..CmaesParams::default()
    };
    let c = counts(&p.check().unwrap(), 10, 9_000, ellipsoid, 1e-8);
    assert!(successes(&c) >= 19, "{c:?}");
    let m = median(&c);
    // Active CMA learns the small eigenvalues faster: at least 15% fewer evaluations.
    let active = median(&counts(&default(), 10, 9_000, ellipsoid, 1e-8));
    assert!(m > 1.15 * active, "{m} vs {active}");
    assert_eq!(Restarts::default(), Restarts::None);
}

/// `max_iter` counts asks; an ask after it is empty.
#[test]
fn max_iter_limits_the_asks() {
    let p = CmaesParams {
        max_iter: Some(7),
        ..CmaesParams::ipop()
    };
    let bounds = Bounds::uniform(3, -1.0, 1.0).unwrap();
    let o = drive(&p.check().unwrap(), &bounds, 1, usize::MAX, sphere);
    assert_eq!(o.per_ask, [7; 7]);
    let _: Option<&dyn Search> = None;
}
