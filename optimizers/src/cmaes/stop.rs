//! The termination criteria that end a CMA-ES run (or trigger an IPOP restart), after
//! pycma's defaults (`cma.evolution_strategy._CMAStopDict._update`) and, for stagnation,
//! Hansen's BBOB-2009 rule.

use serde::Serialize;
use std::collections::VecDeque;

/// Why a CMA-ES run ended. Checked after every tell, in this order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// pycma `tolfun`: the range of this generation's values and of the best values of
    /// the last `10 + ceil(30 n / lambda)` generations are both `< tolfun`.
    TolFun,
    /// pycma `tolx`: `sigma sqrt(C_ii) < tolx` and `sigma |pc_i| < tolx` for every `i`.
    TolX,
    /// pycma `tolconditioncov`: `max eig(C) / min eig(C) > tolconditioncov`, or C lost
    /// positive definiteness (its eigendecomposition failed or gave an eigenvalue `<= 0`).
    ConditionCov,
    /// pycma `noeffectaxis`: adding `0.1 sigma sqrt(lambda_i) b_i` (axis `i = g mod n`)
    /// leaves the mean unchanged in floating point.
    NoEffectAxis,
    /// pycma `noeffectcoord`: adding `0.2 sigma sqrt(C_jj)` to some coordinate `j` of the
    /// mean leaves it unchanged.
    NoEffectCoord,
    /// pycma `tolfacupx`: some `sigma sqrt(C_jj)` exceeds 1e3 times its initial value
    /// (divergence).
    TolFacUpX,
    /// pycma `tolflatfitness` = 1: the best value equalled the value of rank
    /// `floor(0.75 lambda)` in more than one generation in a row.
    FlatFitness,
    /// Stagnation (Hansen, "Benchmarking a BI-population CMA-ES on the BBOB-2009
    /// function testbed", GECCO 2009): over the last 20% of the generations, at least
    /// `120 + 30 n / lambda` and at most 20,000, the median of the newest 30% of both the
    /// best and the median values per generation is not better than the median of the
    /// oldest 30%. (pycma's `tolstagnation` is a variant of this rule.) Not checked under
    /// the augmented Lagrangian, as pycma's `fmin_con2` sets `tolstagnation = 0`.
    Stagnation,
}

/// The per-generation histories the criteria read.
#[derive(Debug, Clone)]
pub(crate) struct Watch {
    tolfun_len: usize,
    stagnation_min: usize,
    best_recent: VecDeque<f64>,
    best: VecDeque<f64>,
    median: VecDeque<f64>,
    flat: u32,
    scratch: Vec<f64>,
}

/// Longest stagnation history kept (Hansen 2009).
const STAGNATION_MAX: usize = 20_000;

impl Watch {
    /// Empty histories for dimension `n` and population `lambda`.
    pub(crate) fn new(n: usize, lambda: usize) -> Self {
        let ratio = n as f64 / lambda as f64;
        let tolfun_len = 10 + (30.0 * ratio).ceil() as usize;
        Watch {
            tolfun_len,
            stagnation_min: 120 + (30.0 * ratio).ceil() as usize,
            best_recent: VecDeque::with_capacity(tolfun_len + 1),
            best: VecDeque::new(),
            median: VecDeque::new(),
            flat: 0,
            scratch: Vec::new(),
        }
    }

    /// Records a generation given its values sorted ascending; returns the criteria on
    /// values that fire (`TolFun`, `FlatFitness`, and `Stagnation` when `stagnation`
    /// asks for it), first one first.
    pub(crate) fn record(
        &mut self,
        sorted: &[f64],
        tolfun: f64,
        stagnation: bool,
    ) -> Option<Termination> {
        let (best, worst) = (sorted[0], sorted[sorted.len() - 1]);
        if self.best_recent.len() == self.tolfun_len {
            self.best_recent.pop_front();
        }
        self.best_recent.push_back(best);
        if self.best.len() == STAGNATION_MAX {
            self.best.pop_front();
            self.median.pop_front();
        }
        self.best.push_back(best);
        self.median.push_back(sorted[sorted.len() / 2]);
        self.flat = if best < sorted[sorted.len() * 3 / 4] {
            0
        } else {
            self.flat + 1
        };

        let (lo, hi) = self
            .best_recent
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        if worst - best < tolfun && hi - lo < tolfun {
            return Some(Termination::TolFun);
        }
        if self.flat > 1 {
            return Some(Termination::FlatFitness);
        }
        if stagnation && self.stagnates() {
            return Some(Termination::Stagnation);
        }
        None
    }

    fn stagnates(&mut self) -> bool {
        let g = self.best.len();
        if g < self.stagnation_min {
            return false;
        }
        let window = g
            .div_ceil(5)
            .clamp(self.stagnation_min, STAGNATION_MAX)
            .min(g);
        let part = (window * 3).div_ceil(10);
        let Watch {
            best,
            median,
            scratch,
            ..
        } = self;
        [&*best, &*median].into_iter().all(|h| {
            let old = median_of(scratch, h.range(g - window..g - window + part));
            let new = median_of(scratch, h.range(g - part..));
            new >= old
        })
    }
}

fn median_of<'a>(scratch: &mut Vec<f64>, values: impl Iterator<Item = &'a f64>) -> f64 {
    scratch.clear();
    scratch.extend(values);
    scratch.sort_by(f64::total_cmp);
    scratch[scratch.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// tolfun needs both the current and the historic range below the tolerance.
    #[test]
    fn tolfun_needs_both_ranges() {
        let mut w = Watch::new(2, 6);
        assert_eq!(w.record(&[1.0, 1.5, 2.0, 3.0, 4.0, 5.0], 1e-11, true), None);
        // Flat current generation, but the history still holds 1.0 vs 0.5.
        assert_eq!(
            w.record(&[0.5, 0.5, 0.5, 0.5, 0.5, 0.5 + 1e-12], 1e-11, true),
            None
        );
        // 10 + ceil(30 * 2 / 6) = 20 generations of history: after 20 flat ones it fires.
        let mut fired = 0;
        for k in 0..20 {
            let v = 0.25 + 1e-13 * f64::from(k);
            if w.record(&[v, v + 2.0, v + 3.0, v + 4.0, v + 5.0, v + 6.0], 1e-11, true)
                .is_some()
            {
                fired += 1;
            }
        }
        assert_eq!(fired, 0, "the current range is 6");
        let flat = [0.25; 6];
        assert_eq!(w.record(&flat, 1e-11, true), Some(Termination::TolFun));
    }

    /// Two flat generations in a row (best = value at index floor(0.75 lambda) of the
    /// sorted values, pycma's `fit.fit[int(0.75 * len)]`) stop; one that is not flat
    /// resets the count. With lambda = 4 the index is 3: [1, 1, 1, 2] is not flat.
    #[test]
    fn flat_fitness_after_two_generations() {
        let mut w = Watch::new(2, 5);
        let flat = [1.0, 1.0, 1.0, 1.0, 2.0];
        let not_flat = [1.0, 1.0, 1.0, 2.0, 2.0];
        assert_eq!(w.record(&flat, 0.0, true), None);
        assert_eq!(w.record(&not_flat, 0.0, true), None);
        assert_eq!(w.record(&flat, 0.0, true), None);
        assert_eq!(w.record(&flat, 0.0, true), Some(Termination::FlatFitness));
        let mut w = Watch::new(2, 4);
        for _ in 0..5 {
            assert_eq!(w.record(&[1.0, 1.0, 1.0, 2.0], 0.0, true), None);
        }
    }

    /// Improving values never stagnate; constant best and median values stagnate as
    /// soon as 120 + 30 n / lambda generations are recorded.
    #[test]
    fn stagnation_rule() {
        let mut w = Watch::new(2, 6);
        for g in 0..1000 {
            let b = 1.0 / f64::from(g + 1);
            assert_eq!(
                w.record(&[b, 2.0 * b, 3.0 * b, 4.0 * b, 5.0 * b, 6.0 * b], 0.0, true),
                None
            );
        }
        let mut w = Watch::new(2, 6);
        let first = (0..200)
            .position(|g| {
                let b = 1.0 + f64::from(g % 2);
                w.record(&[b, b + 1.0, b + 2.0, b + 3.0, b + 4.0, b + 5.0], 0.0, true)
                    .is_some()
            })
            .map(|g| g + 1);
        assert_eq!(first, Some(130));
        // Not asked for (under the augmented Lagrangian): the same values never stop.
        let mut w = Watch::new(2, 6);
        for g in 0..1000 {
            let b = 1.0 + f64::from(g % 2);
            let fired = w.record(&[b, b + 1.0, b + 2.0, b + 3.0, b + 4.0, b + 5.0], 0.0, false);
            assert_eq!(fired, None, "generation {g}");
        }
    }
}
