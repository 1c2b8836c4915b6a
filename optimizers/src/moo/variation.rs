//! pymoo 0.6.2's variation operators for real and integer variables: random sampling,
//! simulated binary crossover (SBX, Deb and Agrawal 1995), polynomial mutation (PM, Deb
//! and Goyal 1996) and the rounding of integer variables (pymoo's `RoundingRepair`).

use optbench_core::{Bounds, Domain, Rng};
use rand::Rng as _;

/// pymoo's `eps` of `cross_sbx`: parents closer than this in a variable are not crossed
/// in it.
const SBX_EPS: f64 = 1e-14;

/// The settings of SBX (pymoo's `SBX`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sbx {
    /// The distribution index `eta` (pymoo's default 15).
    pub eta: f64,
    /// The probability that a variable is crossed (pymoo's `prob_var`, default 0.5).
    pub prob_var: f64,
    /// The probability that the two children trade a crossed variable (pymoo's
    /// `prob_bin`, 0.5).
    pub prob_bin: f64,
}

/// The settings of PM (pymoo's `PM`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pm {
    /// The distribution index `eta` (pymoo's default 20).
    pub eta: f64,
    /// The probability that a variable is mutated (pymoo's default `min(0.5, 1 / n)`).
    pub prob_var: f64,
}

/// A random point of the box into `x`, pymoo's `FloatRandomSampling` for continuous
/// variables (`lower + u (upper - lower)`) and `IntegerRandomSampling` for integer ones
/// (each integer of the bounds equally likely).
pub fn sample(bounds: &Bounds, rng: &mut Rng, x: &mut [f64]) {
    for (j, x) in x.iter_mut().enumerate() {
        let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
        *x = if integral(bounds, j) {
            // Integral bounds of at most 2^53: the range of i64 holds them.
            lo + rng.random_range(0..=(hi - lo) as u64) as f64
        } else {
            (lo + rng.random::<f64>() * (hi - lo)).min(hi)
        };
    }
}

/// Whether variable `j` takes integer values.
fn integral(bounds: &Bounds, j: usize) -> bool {
    !matches!(bounds.domain(j), Domain::Continuous)
}

/// Rounds the integer variables of `x` to the nearest integer, ties to even (NumPy's
/// `around`, pymoo's `RoundingRepair`), which keeps them in their integral bounds.
pub fn round_integers(bounds: &Bounds, x: &mut [f64]) {
    for (j, x) in x.iter_mut().enumerate() {
        if integral(bounds, j) {
            *x = x.round_ties_even();
        }
    }
}

/// SBX's spread factor for the uniform `u` and the bound-dependent `beta` (pymoo's
/// `calc_betaq`: the distribution truncated to the bounds).
fn betaq(beta: f64, u: f64, eta: f64) -> f64 {
    let alpha = 2.0 - beta.powf(-(eta + 1.0));
    if u <= 1.0 / alpha {
        (u * alpha).powf(1.0 / (eta + 1.0))
    } else {
        (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
    }
}

/// SBX of the parents `a` and `b` into the children `c` and `d`, pymoo's `cross_sbx`:
/// each variable is crossed with probability `prob_var` unless the parents are within
/// `1e-14` of each other in it or its bounds are equal; a crossed variable gets the two
/// bounded SBX children of the parents (one uniform for both), which the children then
/// trade with probability `prob_bin`; the children are clamped to the bounds.
pub fn sbx(
    s: &Sbx,
    bounds: &Bounds,
    parents: [&[f64]; 2],
    children: [&mut [f64]; 2],
    rng: &mut Rng,
) {
    let [a, b] = parents;
    let [c, d] = children;
    for j in 0..a.len() {
        let (xl, xu) = (bounds.lower()[j], bounds.upper()[j]);
        let (p1, p2) = (a[j], b[j]);
        let cross = rng.random::<f64>() < s.prob_var;
        if !cross || (p1 - p2).abs() <= SBX_EPS || xl == xu {
            c[j] = p1;
            d[j] = p2;
            continue;
        }
        let (y1, y2) = if p1 < p2 { (p1, p2) } else { (p2, p1) };
        let u = rng.random::<f64>();
        let delta = y2 - y1;
        let low = 0.5 * ((y1 + y2) - betaq(1.0 + 2.0 * (y1 - xl) / delta, u, s.eta) * delta);
        let high = 0.5 * ((y1 + y2) + betaq(1.0 + 2.0 * (xu - y2) / delta, u, s.eta) * delta);
        let (mut c1, mut c2) = if p1 < p2 { (low, high) } else { (high, low) };
        if (rng.random::<f64>() < s.prob_bin) ^ (p1 > p2) {
            std::mem::swap(&mut c1, &mut c2);
        }
        c[j] = c1.clamp(xl, xu);
        d[j] = c2.clamp(xl, xu);
    }
}

/// PM of `x` in place, pymoo's `mut_pm`: each variable with distinct bounds is mutated
/// with probability `prob_var` by Deb's bounded polynomial perturbation of index `eta`,
/// then clipped to the bounds.
pub fn pm(p: &Pm, bounds: &Bounds, x: &mut [f64], rng: &mut Rng) {
    let power = 1.0 / (p.eta + 1.0);
    for (j, x) in x.iter_mut().enumerate() {
        let (xl, xu) = (bounds.lower()[j], bounds.upper()[j]);
        if rng.random::<f64>() >= p.prob_var || xl == xu {
            continue;
        }
        let width = xu - xl;
        let u = rng.random::<f64>();
        let dq = if u <= 0.5 {
            let xy = 1.0 - (*x - xl) / width;
            let val = 2.0 * u + (1.0 - 2.0 * u) * xy.powf(p.eta + 1.0);
            val.powf(power) - 1.0
        } else {
            let xy = 1.0 - (xu - *x) / width;
            let val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * xy.powf(p.eta + 1.0);
            1.0 - val.powf(power)
        };
        *x = (*x + dq * width).clamp(xl, xu);
    }
}

/// Whether `x` and `y` are duplicates by pymoo's `DefaultDuplicateElimination`: their
/// Euclidean distance is at most `1e-16`, here their squared distance at most `1e-32`,
/// summed until it exceeds that (most pairs differ in their first variable already).
///
/// ```
/// use optbench_optimizers::moo::variation::duplicate;
/// assert!(duplicate(&[1.0, 2.0], &[1.0, 2.0]));
/// assert!(duplicate(&[0.0, 0.0], &[5e-17, 0.0]));
/// assert!(!duplicate(&[0.0, 0.0], &[0.0, 2e-16]));
/// ```
pub fn duplicate(x: &[f64], y: &[f64]) -> bool {
    let mut sum = 0.0;
    for (a, b) in x.iter().zip(y) {
        sum += (a - b) * (a - b);
        if sum > 1e-32 {
            return false;
        }
    }
    true
}
