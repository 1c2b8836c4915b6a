//! The building blocks the BBOB functions share (BBOB.md §3): the oscillation and
//! asymmetry maps, the per-coordinate conditioning factors, the boundary penalty, and the
//! stack scratch space an evaluation works in.

use super::MAX_DIM;

/// `T_osz` on one number: a smooth oscillation of `x` that keeps its sign and 0.
pub(super) fn oscillate(x: f64) -> f64 {
    if x > 0.0 {
        let t = x.ln() / 0.1;
        (t + 0.49 * (t.sin() + (0.79 * t).sin())).exp().powf(0.1)
    } else if x < 0.0 {
        let t = (-x).ln() / 0.1;
        -(t + 0.49 * ((0.55 * t).sin() + (0.31 * t).sin()))
            .exp()
            .powf(0.1)
    } else {
        x
    }
}

/// `e_i = i / (n - 1)`, the exponent of every per-coordinate scaling (`n >= 2`).
pub(super) fn exponent(i: usize, n: usize) -> f64 {
    i as f64 / (n as f64 - 1.0)
}

/// `base^(i / (n - 1))` for `i` in `0..n`.
pub(super) fn powers(base: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| base.powf(exponent(i, n))).collect()
}

/// The factors of `Lambda^alpha`: `alpha^(0.5 i / (n - 1))`.
pub(super) fn conditioning(alpha: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| alpha.powf(0.5 * i as f64 / (n as f64 - 1.0)))
        .collect()
}

/// `T_asy^beta`, its per-coordinate factors `beta i / (n - 1)` precomputed.
#[derive(Debug, Clone)]
pub(super) struct Asymmetry {
    factors: Vec<f64>,
}

impl Asymmetry {
    /// `T_asy^beta` in `n` dimensions.
    pub(super) fn new(beta: f64, n: usize) -> Self {
        let factors = (0..n).map(|i| beta * i as f64 / (n as f64 - 1.0)).collect();
        Asymmetry { factors }
    }

    /// Coordinate `i` of `T_asy^beta(x)`: `x^(1 + c_i sqrt(x))` for `x > 0`, else `x`.
    pub(super) fn apply(&self, i: usize, x: f64) -> f64 {
        if x > 0.0 {
            x.powf(1.0 + self.factors[i] * x.sqrt())
        } else {
            x
        }
    }
}

/// COCO's boundary penalty `sum (x_i - 5)^2 over x_i > 5, (-5 - x_i)^2 over x_i < -5`.
pub(super) fn penalty(x: &[f64]) -> f64 {
    let mut sum = 0.0;
    for &v in x {
        if v > 5.0 {
            let c = v - 5.0;
            sum += c * c;
        } else if v < -5.0 {
            let c = -5.0 - v;
            sum += c * c;
        }
    }
    sum
}

/// cocoex's answer for a point it does not evaluate (`coco_evaluate_function`): NaN for
/// the wrong number of coordinates, `+inf` when one is infinite (checked first: `[NaN,
/// inf]` gives `+inf`), NaN when one is NaN; `None` for a point it evaluates.
pub(super) fn unevaluated(x: &[f64], dim: usize) -> Option<f64> {
    if x.len() != dim {
        Some(f64::NAN)
    } else if x.iter().any(|v| v.is_infinite()) {
        Some(f64::INFINITY)
    } else if x.iter().any(|v| v.is_nan()) {
        Some(f64::NAN)
    } else {
        None
    }
}

/// Watches the outputs of a stage of transformations for infinities.
///
/// COCO evaluates each transformation as a problem wrapped around the next, and a level
/// that receives an infinite coordinate returns `+inf` without evaluating (BBOB.md §3):
/// an overflow inside the chain (from coordinates beyond about `1e30`, through `T_osz`
/// or `T_asy`) therefore gives `+inf`, where computing on would give NaN.
#[derive(Debug, Default)]
pub(super) struct Overflow(bool);

impl Overflow {
    /// Notes `v`, a stage output, and passes it on.
    pub(super) fn see(&mut self, v: f64) -> f64 {
        self.0 |= v.is_infinite();
        v
    }

    /// `+inf` if a stage overflowed, else `value`.
    pub(super) fn or(&self, value: f64) -> f64 {
        if self.0 { f64::INFINITY } else { value }
    }
}

/// The `2 pi` of COCO's cosines (`2 * 3.14159265358979323846`, exact).
pub(super) const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// Runs `f` on a zeroed stack buffer of `n <= MAX_DIM` numbers: evaluations allocate
/// nothing. Small dimensions get a small buffer, so zeroing costs little.
pub(super) fn with_scratch<T>(n: usize, f: impl FnOnce(&mut [f64]) -> T) -> T {
    const SMALL: usize = 40;
    if n <= SMALL {
        let mut buf = [0.0; SMALL];
        f(&mut buf[..n])
    } else {
        let mut buf = [0.0; MAX_DIM];
        f(&mut buf[..n.min(MAX_DIM)])
    }
}

/// Rastrigin's sum `10 (n - sum cos(2 pi z_i)) + sum z_i^2`, two accumulators.
pub(super) fn rastrigin(z: impl Iterator<Item = f64>, n: usize) -> f64 {
    let (mut cosines, mut squares) = (0.0, 0.0);
    for v in z {
        cosines += (TWO_PI * v).cos();
        squares += v * v;
    }
    10.0 * (n as f64 - cosines) + squares
}

/// The ellipsoid `z_0^2 + sum_{i>=1} w_i z_i^2` (`w = 1e6^(i/(n-1))`).
pub(super) fn ellipsoid(z: impl Iterator<Item = f64>, weights: &[f64]) -> f64 {
    let mut sum = 0.0;
    for (i, (v, w)) in z.zip(weights).enumerate() {
        if i == 0 {
            sum += v * v;
        } else {
            sum += w * v * v;
        }
    }
    sum
}

/// Rosenbrock's `100 sum (z_i^2 - z_{i+1})^2 + sum (1 - z_i)^2`.
pub(super) fn rosenbrock(mut z: impl Iterator<Item = f64>) -> f64 {
    let (mut s1, mut s2) = (0.0, 0.0);
    let Some(mut prev) = z.next() else {
        return 0.0;
    };
    for next in z {
        let c1 = prev * prev - next;
        let c2 = 1.0 - prev;
        s1 += c1 * c1;
        s2 += c2 * c2;
        prev = next;
    }
    100.0 * s1 + s2
}
