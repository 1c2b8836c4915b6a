//! Which two bbob problems make a two-objective problem: COCO's pairs of functions and its
//! pairs of instances (`suite_biobj_utilities.c`, `coco_get_biobj_problem`).

use crate::bbob::{BbobParams, BbobProblem};
use optbench_core::{Problem, Result};
use std::collections::HashMap;
use std::sync::{Mutex, PoisonError};

/// The ten bbob functions whose pairs (with repetition) make bbob-biobj's 55.
const SELECTED: [u32; 10] = [1, 2, 6, 8, 13, 14, 15, 17, 20, 21];

/// bbob-biobj-ext's functions 56 to 92: the pairs of distinct functions of one bbob group
/// not in bbob-biobj, Weierstrass (f16) left out.
const EXTENDED: [(u32, u32); 37] = [
    (1, 3),
    (1, 4),
    (1, 5),
    (2, 3),
    (2, 4),
    (2, 5),
    (3, 4),
    (3, 5),
    (4, 5),
    (6, 7),
    (6, 9),
    (7, 8),
    (7, 9),
    (8, 9),
    (10, 11),
    (10, 12),
    (10, 13),
    (10, 14),
    (11, 12),
    (11, 13),
    (11, 14),
    (12, 13),
    (12, 14),
    (15, 18),
    (15, 19),
    (17, 18),
    (17, 19),
    (18, 19),
    (20, 22),
    (20, 23),
    (20, 24),
    (21, 22),
    (21, 23),
    (21, 24),
    (22, 23),
    (22, 24),
    (23, 24),
];

/// The bbob instances of bbob-biobj's instances 1 to 15 (`suite_biobj_instances`).
const INSTANCES: [(u32, u32); 15] = [
    (2, 4),
    (3, 5),
    (7, 8),
    (9, 10),
    (11, 12),
    (13, 14),
    (15, 16),
    (17, 18),
    (19, 21),
    (21, 22),
    (23, 24),
    (25, 26),
    (27, 28),
    (29, 30),
    (31, 34),
];

/// The most second instances COCO tries for an instance beyond 15.
const MAX_TRIES: u32 = 1000;

/// The two bbob functions of two-objective function `function` (1 to 92; bbob-biobj's
/// are the first 55, bbob-biobj-ext's all 92).
pub(super) fn functions(function: u32) -> (u32, u32) {
    match function {
        1..=55 => {
            // Pairs (i, j) of the selected functions with i <= j, in order.
            let mut k = function - 1;
            let mut i = 0;
            while k >= 10 - i {
                k -= 10 - i;
                i += 1;
            }
            (SELECTED[i as usize], SELECTED[(i + k) as usize])
        }
        _ => EXTENDED[(function - 56) as usize],
    }
}

/// The instances of the two bbob problems of two-objective instance `instance` (at least
/// 1), for a suite whose dimensions are `dims`: COCO's table up to 15; beyond,
/// `2 instance + 1` and the first later instance that keeps every pair of bbob functions
/// (all distinct pairs, and the selected functions with themselves) two-objective in every
/// dimension of `dims` ([`apart`]). Each search is done once per process.
pub(super) fn instances(instance: u32, dims: &'static [usize]) -> Result<(u32, u32)> {
    if let Some(&pair) = INSTANCES.get(instance as usize - 1) {
        return Ok(pair);
    }
    type Found = HashMap<(u32, &'static [usize]), u32>;
    static FOUND: Mutex<Option<Found>> = Mutex::new(None);
    let key = (instance, dims);
    let first = 2 * instance + 1;
    if let Some(&second) = FOUND
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .get_or_insert_with(HashMap::new)
        .get(&key)
    {
        return Ok((first, second));
    }
    for tries in 1..=MAX_TRIES {
        let second = first + tries;
        if apart(first, second, dims)? {
            FOUND
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .get_or_insert_with(HashMap::new)
                .insert(key, second);
            return Ok((first, second));
        }
    }
    Err(optbench_core::Error::param(
        "instance",
        instance,
        "an instance for which COCO finds a second bbob instance within 1000 tries",
    ))
}

/// Whether bbob instances `first` and `second` make every pair COCO checks two-objective
/// in every dimension of `dims` (`suite_biobj_check_inst_consistency`): the ideal and nadir
/// points at least 0.1 apart, and the two optima at least `1e-4` apart.
fn apart(first: u32, second: u32, dims: &[usize]) -> Result<bool> {
    for &dim in dims {
        let build = |function: u32, instance: u32| {
            BbobProblem::new(BbobParams {
                function,
                dim,
                instance,
            })
        };
        let a: Vec<BbobProblem> = (1..=24).map(|f| build(f, first)).collect::<Result<_>>()?;
        let b: Vec<BbobProblem> = (1..=24).map(|f| build(f, second)).collect::<Result<_>>()?;
        let distinct = (1..=24usize).flat_map(|f| (f + 1..=24).map(move |g| (f, g)));
        let same = SELECTED.iter().map(|&f| (f as usize, f as usize));
        for (f, g) in distinct.chain(same) {
            let (p, q) = (&a[f - 1], &b[g - 1]);
            let ideal = [p.fopt(), q.fopt()];
            let nadir = [p.evaluate(q.xopt()), q.evaluate(p.xopt())];
            if norm(&ideal, &nadir) < 0.1 || norm(p.xopt(), q.xopt()) < 1e-4 {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// The Euclidean distance of two points (`mo_get_norm`).
pub(super) fn norm(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .fold(0.0, |s, t| s + t)
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// COCO's "magic formula" for the first 55 (`coco_get_biobj_problem`), transcribed.
    #[test]
    fn pairs_follow_cocos_formula() {
        for idx in 0..55usize {
            let f1 = 10 - (-0.5 + (0.25 + 2.0 * (55 - idx - 1) as f64).sqrt()).floor() as usize - 1;
            let f2 = idx + f1 * (f1 + 1) / 2 - f1 * 10;
            assert_eq!(functions(idx as u32 + 1), (SELECTED[f1], SELECTED[f2]));
        }
        assert_eq!(functions(56), (1, 3));
        assert_eq!(functions(92), (23, 24));
    }
}
