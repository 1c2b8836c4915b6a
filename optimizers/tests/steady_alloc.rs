//! In steady state an ask/tell round allocates nothing: one counting global allocator
//! watches the asks and the tells of every optimiser after a warm-up that grows the
//! buffers, the batch and the histories.
//!
//! - DE (immediate and deferred), Nelder-Mead (restarts included) and PSO (synchronous and
//!   asynchronous): 2,000 whole rounds on the 6-D shifted Rastrigin, after 5 of warm-up.
//! - CMA-ES: the asks of generations 21 to 60 on the shifted sphere in 3-D and 10-D (its
//!   tells update the covariance and its eigendecomposition, which is not asserted here).
//! - Cuckoo search: the asks and the tells of generations 21 to 60 on the 10-D shifted
//!   sphere.

use optbench_core::{Batch, Bounds, Optimizer, Rng};
use optbench_optimizers::cmaes::CmaesParams;
use optbench_optimizers::cuckoo_search::CuckooParams;
use optbench_optimizers::de::{DeParams, Updating};
use optbench_optimizers::nelder_mead::NelderMeadParams;
use optbench_optimizers::pso::PsoParams;
use rand::SeedableRng;

// The workspace's one counting global allocator (per thread), shared with the problems'
// allocation tests.
#[path = "../../problems/tests/alloc_support/mod.rs"]
mod alloc_support;

use alloc_support::allocations;

/// Rastrigin shifted to 1.7 in every coordinate.
fn rastrigin(x: &[f64]) -> f64 {
    x.iter()
        .map(|v| (v - 1.7) * (v - 1.7) - 10.0 * (std::f64::consts::TAU * (v - 1.7)).cos())
        .sum()
}

/// The sphere shifted to 1 in every coordinate.
fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| (v - 1.0).powi(2)).sum()
}

/// Allocations counted over some ask/tell rounds.
#[derive(Debug, PartialEq, Eq)]
struct Counts {
    /// In the asks and tells of the warm-up rounds.
    warm_up: usize,
    /// In the asks of the rounds after the warm-up.
    asks: usize,
    /// In the tells of the rounds after the warm-up.
    tells: usize,
}

/// Runs `warm_up + rounds` ask/tell rounds of `opt` on `f` over `[-5, 5]^dim` from seed 3
/// and counts the allocations of the asks and of the tells (the evaluation, into a vector
/// reserved beforehand, is left out).
fn allocations_of(
    opt: &dyn Optimizer,
    dim: usize,
    f: fn(&[f64]) -> f64,
    warm_up: usize,
    rounds: usize,
) -> Counts {
    let bounds = Bounds::uniform(dim, -5.0, 5.0).unwrap();
    let mut rng = Rng::seed_from_u64(3);
    let mut search = opt.start(&bounds, &mut rng);
    let mut batch = Batch::new(dim);
    let mut values = Vec::with_capacity(1_000);
    let mut counts = Counts {
        warm_up: 0,
        asks: 0,
        tells: 0,
    };
    for round in 0..warm_up + rounds {
        batch.clear();
        let before = allocations();
        search.ask(&mut rng, &mut batch);
        let asked = allocations();
        values.clear();
        values.extend(batch.rows().map(f));
        let evaluated = allocations();
        search.tell(&batch, &values, &mut rng);
        let told = allocations();
        if round < warm_up {
            counts.warm_up += (asked - before) + (told - evaluated);
        } else {
            counts.asks += asked - before;
            counts.tells += told - evaluated;
        }
    }
    counts
}

#[test]
fn steady_state_rounds_of_de_nelder_mead_and_pso_allocate_nothing() {
    let deferred = DeParams {
        updating: Updating::Deferred,
        ..DeParams::default()
    };
    let optimizers: Vec<Box<dyn Optimizer>> = vec![
        Box::new(DeParams::default().check().unwrap()),
        Box::new(deferred.check().unwrap()),
        Box::new(NelderMeadParams::default().check().unwrap()),
        Box::new(PsoParams::default().check().unwrap()),
        Box::new(PsoParams::asynchronous().check().unwrap()),
    ];
    for opt in optimizers {
        let counts = allocations_of(&*opt, 6, rastrigin, 5, 2_000);
        assert!(
            counts.warm_up > 0,
            "{}: the counter sees the first rounds grow buffers",
            opt.id()
        );
        assert_eq!(
            (counts.asks, counts.tells),
            (0, 0),
            "{}: allocations in the asks and tells of 2,000 rounds",
            opt.id()
        );
    }
}

#[test]
fn steady_state_asks_of_cmaes_allocate_nothing() {
    let cma = CmaesParams::default().check().unwrap();
    for dim in [3, 10] {
        let counts = allocations_of(&cma, dim, sphere, 20, 40);
        assert!(
            counts.warm_up > 0,
            "cmaes, {dim}-D: the counter sees the warm-up"
        );
        assert_eq!(counts.asks, 0, "cmaes, {dim}-D: allocations in 40 asks");
    }
}

#[test]
fn steady_state_rounds_of_cuckoo_search_allocate_nothing() {
    let cs = CuckooParams::default().check().unwrap();
    let counts = allocations_of(&cs, 10, sphere, 20, 40);
    assert!(
        counts.warm_up > 0,
        "cuckoo search: the counter sees the warm-up"
    );
    assert_eq!(
        (counts.asks, counts.tells),
        (0, 0),
        "cuckoo search: allocations in the asks and tells of 40 rounds"
    );
}
