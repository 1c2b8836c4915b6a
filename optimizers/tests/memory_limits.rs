//! Every optimiser checks the memory of one run's state against the run's limit before
//! allocating it: a run too large for the limit is an `Error::Memory` naming the limit,
//! never an allocation failure (an abort), and a run within it starts exactly as
//! `start` does.

use optbench_core::limits::RunLimits;
use optbench_core::{Batch, Bounds, Error, Optimizer, Rng};
use optbench_optimizers::cmaes::CmaesParams;
use optbench_optimizers::coa::CoaParams;
use optbench_optimizers::cuckoo_search::CuckooParams;
use optbench_optimizers::de::DeParams;
use optbench_optimizers::ga::GaParams;
use optbench_optimizers::nelder_mead::NelderMeadParams;
use optbench_optimizers::pso::PsoParams;
use optbench_optimizers::random::RandomParams;
use rand::SeedableRng;

fn all() -> Vec<Box<dyn Optimizer>> {
    vec![
        Box::new(CmaesParams::default().check().unwrap()),
        Box::new(CmaesParams::ipop().check().unwrap()),
        Box::new(CoaParams::default().check().unwrap()),
        Box::new(CuckooParams::default().check().unwrap()),
        Box::new(DeParams::default().check().unwrap()),
        Box::new(GaParams::default().check().unwrap()),
        Box::new(NelderMeadParams::default().check().unwrap()),
        Box::new(PsoParams::default().check().unwrap()),
        Box::new(RandomParams::default().check().unwrap()),
    ]
}

#[test]
fn a_state_beyond_the_limit_is_refused_before_allocating() {
    // 100,000 variables: every optimiser's state is above 1 MiB (the smallest, random
    // search's batch, is 100 x 100,000 x 8 = 80 MB), and the check itself allocates
    // nothing of that size (the test would abort otherwise).
    let bounds = Bounds::uniform(100_000, -1.0, 1.0).unwrap();
    let limits = RunLimits::new(1 << 20);
    for o in all() {
        let mut rng = Rng::seed_from_u64(1);
        let e = o.try_start(&bounds, &mut rng, &limits).err();
        let e = e.unwrap_or_else(|| panic!("{} started", o.id()));
        assert!(
            matches!(e, Error::Memory { limit, .. } if limit == 1 << 20),
            "{e}"
        );
        let msg = e.to_string();
        assert!(msg.starts_with(o.id()), "{msg}");
        assert!(msg.contains("memory limit of 1.0 MiB"), "{msg}");
        assert!(msg.contains("OPTBENCH_MAX_RUN_MEMORY"), "{msg}");
    }
}

#[test]
fn the_issues_cases_fail_under_the_default_limit() {
    let limits = RunLimits::default();
    let mut rng = Rng::seed_from_u64(1);
    let de = DeParams::default().check().unwrap();
    let at = Bounds::uniform(20_000, -5.0, 5.0).unwrap();
    // 15 x 20,000 points of 20,000 variables: 48 GB a generation.
    assert!(de.state_bytes(20_000) > 48_000_000_000);
    assert!(de.try_start(&at, &mut rng, &limits).is_err());
    let cma = CmaesParams::default().check().unwrap();
    let at = Bounds::uniform(10_000, -5.0, 5.0).unwrap();
    assert!(cma.state_bytes(10_000) >= 6 * 8 * 10_000 * 10_000);
    assert!(cma.try_start(&at, &mut rng, &limits).is_err());
    // Within the default limit, CMA-ES runs up to about 6,600 variables.
    assert!(cma.state_bytes(6_500) < limits.max_memory());
}

#[test]
fn a_run_within_the_limit_starts_as_start_does() {
    let bounds = Bounds::uniform(3, -5.0, 5.0).unwrap();
    for o in all() {
        let first_ask = |checked: bool| {
            let mut rng = Rng::seed_from_u64(2026);
            let mut s = if checked {
                o.try_start(&bounds, &mut rng, &RunLimits::default())
                    .unwrap()
            } else {
                o.start(&bounds, &mut rng)
            };
            let mut b = Batch::new(3);
            s.ask(&mut rng, &mut b);
            b.rows().flatten().copied().collect::<Vec<f64>>()
        };
        assert_eq!(first_ask(true), first_ask(false), "{}", o.id());
    }
}

/// Asks until the search ends itself (an empty ask), telling a constant, so that every
/// CMA-ES run ends at once by flat fitness; `None` if it is still asking after `max`.
fn asks_until_the_end(o: &dyn Optimizer, limits: &RunLimits, max: usize) -> Option<usize> {
    let bounds = Bounds::uniform(4, -1.0, 1.0).unwrap();
    let mut rng = Rng::seed_from_u64(3);
    let mut s = o.try_start(&bounds, &mut rng, limits).unwrap();
    let mut b = Batch::new(4);
    for k in 0..max {
        b.clear();
        s.ask(&mut rng, &mut b);
        if b.is_empty() {
            return Some(k);
        }
        let v = vec![1.0; b.len()];
        s.tell(&b, &v, &mut rng);
    }
    None
}

#[test]
fn ipop_restarts_stay_within_the_limit() {
    let ipop = CmaesParams::ipop().check().unwrap();
    // Unlimited, IPOP restarts after every flat run (population 8, 16, 32, ...) until the
    // population would exceed MAX_POINTS_PER_ASK (8 x 2^14 > 100,000).
    let unlimited = asks_until_the_end(&ipop, &RunLimits::unlimited(), 1_000).unwrap();
    assert!(unlimited > 10, "{unlimited}");
    // A limit that holds the first population only: the first termination ends it.
    let limits = RunLimits::new(ipop.state_bytes(4) + 100);
    let limited = asks_until_the_end(&ipop, &limits, 1_000).unwrap();
    assert!(
        (1..unlimited).contains(&limited),
        "{limited} of {unlimited}"
    );
    let plain = CmaesParams::default().check().unwrap();
    assert_eq!(
        asks_until_the_end(&plain, &RunLimits::unlimited(), 1_000),
        Some(limited)
    );
}
