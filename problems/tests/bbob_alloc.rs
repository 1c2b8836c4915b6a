//! Evaluating a `bbob` problem allocates nothing: a counting global allocator watches
//! every function, in a small dimension and one past the small scratch buffer; and so for
//! bbob-boxed, bbob-largescale (in 80-D: two blocks, permuted) and bbob-mixint; and a
//! bbob-noisy evaluation with its noise (`evaluate_full`).

mod alloc_support;

use alloc_support::allocations;
use optbench_core::{Evaluation, Problem};
use optbench_problems::bbob::{BbobParams, BbobProblem, MixintProblem, NoisyProblem, Suite};

/// Evaluates `p` inside and outside its box and checks that no evaluation allocated.
fn allocates_nothing(p: &dyn Problem) {
    let dim = p.bounds().dim();
    let inside = vec![0.3; dim];
    let outside = vec![-6.5; dim];
    let before = allocations();
    let mut sum = 0.0;
    for _ in 0..5 {
        sum += p.evaluate(&inside) + p.evaluate(&outside);
    }
    let after = allocations();
    assert_eq!(after - before, 0, "{} allocated", p.id());
    assert!(!sum.is_nan(), "{}", p.id());
}

#[test]
fn evaluation_allocates_nothing() {
    for function in 1..=24 {
        let params = |dim| BbobParams {
            function,
            dim,
            instance: 1,
        };
        for dim in [10, 60] {
            let p = BbobProblem::new(params(dim)).unwrap();
            allocates_nothing(&p);
            assert!(p.evaluate(&vec![-6.5; dim]).is_finite(), "{}", p.id());
            allocates_nothing(&BbobProblem::in_suite(Suite::Boxed, params(dim)).unwrap());
        }
        allocates_nothing(&BbobProblem::in_suite(Suite::LargeScale, params(80)).unwrap());
        for dim in [10, 80] {
            allocates_nothing(&MixintProblem::new(params(dim)).unwrap());
        }
    }
    for function in 101..=130 {
        for dim in [10, 60] {
            let p = NoisyProblem::new(BbobParams {
                function,
                dim,
                instance: 1,
            })
            .unwrap();
            allocates_nothing(&p);
            let (mut noise, mut out) = (p.noise(3), Evaluation::for_form(&p.form()));
            let x = vec![-6.5; dim];
            let before = allocations();
            for _ in 0..5 {
                p.evaluate_full(&x, &mut noise, &mut out);
            }
            assert_eq!(allocations() - before, 0, "{} allocated", p.id());
            assert!(out.objectives[0].is_finite(), "{}", p.id());
            assert_eq!(out.noise_free[0], p.evaluate(&x), "{}", p.id());
        }
    }
    // The counter works: building a problem allocates.
    let before = allocations();
    let p = BbobProblem::new(BbobParams::default()).unwrap();
    assert!(allocations() > before, "{}", p.id());
}
