//! The noise bbob-noisy draws, as COCO draws it (`suite_bbob_noisy_utilities.c`).
//!
//! COCO does not use its lagged-Fibonacci generator (`coco_random.c`) for the noise. Each
//! draw is the first deviate of the instance generator `bbob2009_unif` (uniform) or
//! `bbob2009_gauss` (normal) seeded with a counter, and the counter moves on by one
//! before every draw: `RANDSEED` for the uniform draws, `RANDNSEED` for the normal ones,
//! each from 1 to `10^9`, after which it starts again at 1. The two counters are global
//! in COCO: `coco_reset_seeds()` sets both to 30, and cocoex calls it whenever a
//! `cocoex.Suite` is made; all the problems of that suite then draw from them, in the
//! order they are evaluated. Here every run has its own counters ([`NoiseDraws`]).

use super::super::random::{Uniforms, first_gaussian};

/// The largest value of COCO's noise counters (`(long)1.0e9`); the next one is 1.
const COUNTER_MAX: i64 = 1_000_000_000;

/// The value `coco_reset_seeds()` gives both counters.
const COCO_START: i64 = 30;

/// A run's noise: COCO's two counters, `RANDSEED` (uniform draws) and `RANDNSEED`
/// (normal draws).
///
/// [`NoiseDraws::new`]`(seed)` starts both at `30 + seed`, modulo `10^9` in COCO's range
/// `1..=10^9`: seed 0 is the state of a fresh `cocoex.Suite`, so a fresh bbob-noisy
/// problem evaluated with `NoiseDraws::new(0)` gives the values of a problem taken from a
/// new `cocoex.Suite("bbob-noisy", ...)` and evaluated at the same points in the same
/// order. Seed `s` gives the values cocoex gives after `s` draws of each kind.
///
/// ```
/// use optbench_problems::bbob::NoiseDraws;
/// let mut a = NoiseDraws::new(0);
/// let mut b = NoiseDraws::new(1);
/// a.uniform();
/// assert_eq!(a.uniform(), b.uniform()); // one draw further along
/// assert!(a.gaussian().is_finite());
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoiseDraws {
    uniform: i64,
    gaussian: i64,
}

impl NoiseDraws {
    /// Both counters at `30 + seed` (in `1..=10^9`, COCO's range).
    pub fn new(seed: u64) -> Self {
        let offset = (seed % COUNTER_MAX as u64) as i64;
        let start = (COCO_START - 1 + offset) % COUNTER_MAX + 1;
        NoiseDraws {
            uniform: start,
            gaussian: start,
        }
    }

    /// The next uniform deviate in `(0, 1)` (`coco_sample_uniform_noise`): the first of
    /// `bbob2009_unif` seeded with the advanced `RANDSEED`.
    pub fn uniform(&mut self) -> f64 {
        self.uniform = advance(self.uniform);
        Uniforms::new(self.uniform).draw()
    }

    /// The next standard normal deviate (`coco_sample_gaussian_noise`): the first of
    /// `bbob2009_gauss` seeded with the advanced `RANDNSEED`.
    pub fn gaussian(&mut self) -> f64 {
        self.gaussian = advance(self.gaussian);
        first_gaussian(self.gaussian)
    }
}

/// COCO's step of a counter: one up, and 1 after `10^9`.
fn advance(counter: i64) -> i64 {
    if counter >= COUNTER_MAX {
        1
    } else {
        counter + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bbob::random::{gaussian, uniform};

    #[test]
    fn counters_start_at_30_and_wrap_after_a_billion() {
        let mut d = NoiseDraws::new(0);
        assert_eq!(d.uniform(), uniform(1, 31)[0]);
        assert_eq!(d.uniform(), uniform(1, 32)[0]);
        assert_eq!(d.gaussian(), gaussian(1, 31)[0]);
        let mut last = NoiseDraws::new(COUNTER_MAX as u64 - 31);
        assert_eq!(last.uniform, COUNTER_MAX - 1);
        assert_eq!(last.uniform(), uniform(1, COUNTER_MAX)[0]);
        assert_eq!(last.uniform(), uniform(1, 1)[0]);
        assert_eq!(NoiseDraws::new(COUNTER_MAX as u64), NoiseDraws::new(0));
        assert_eq!(NoiseDraws::new(u64::MAX).uniform, 30 + 709_551_615);
    }
}
