//! f21 and f22: Gallagher's Gaussian peaks, 101 and 21 of them.

use super::kernel::{Built, Kernel, Seeds};
use super::matrix::{self, Matrix};
use super::random;
use super::suite::Suite;
use super::transform::{oscillate, with_scratch};

/// The least `ln w + z` of a peak whose value `w exp(z)` may rule out others without
/// computing them: its value is then a normal number, of relative rounding error below
/// `1e-15`, where a margin of `1e-6` in the logarithm is a factor `1 + 1e-6`.
const LEAD_FLOOR: f64 = -600.0;

/// The two Gallagher variants.
#[derive(Debug, Clone, Copy)]
struct Variant {
    peaks: usize,
    /// Peak positions are `b u - c` for uniform `u`.
    b: f64,
    c: f64,
    /// The condition number of the global peak.
    cond0: f64,
}

impl Variant {
    /// f21 (101 peaks) or f22 (21 peaks).
    fn of(function: u32) -> Self {
        if function == 21 {
            Variant {
                peaks: 101,
                b: 10.0,
                c: 5.0,
                cond0: 1000f64.sqrt(),
            }
        } else {
            Variant {
                peaks: 21,
                b: 9.8,
                c: 4.9,
                cond0: 1000.0,
            }
        }
    }
}

/// Gallagher's function: `T_osz(10 - max_i w_i exp(-0.5/n sum_j C_ij (t_j - y_ji)^2))^2`
/// for `t = R x`, plus `sum max(0, |x| - 5)^2`.
#[derive(Debug)]
struct Gallagher {
    r: Matrix,
    /// Peak heights `w_i`.
    heights: Vec<f64>,
    /// Their logarithms `ln w_i`, to skip the peaks that cannot be the largest.
    log_heights: Vec<f64>,
    /// Per peak `i`, the scales `C_i[j]` at `i * n + j`.
    scales: Vec<f64>,
    /// Per peak `i`, its centre in rotated coordinates `y[j][i]` at `i * n + j`.
    centres: Vec<f64>,
    /// The factor of the boundary penalty (1; 0 in bbob-noisy).
    penalty: f64,
    fo: f64,
}

impl Gallagher {
    fn new(v: Variant, s: &Seeds) -> Self {
        let (n, p) = (s.n, v.peaks);
        let r = s.q();
        let order = random::argsort(&random::uniform(p - 1, s.rseed));
        let mut heights = Vec::with_capacity(p);
        let mut scales = Vec::with_capacity(p * n);
        for i in 0..p {
            let cond = if i == 0 {
                heights.push(10.0);
                v.cond0
            } else {
                let w = (i - 1) as f64 / (p - 2) as f64 * (9.1 - 1.1) + 1.1;
                heights.push(w);
                1000f64.powf(order[i - 1] as f64 / (p - 2) as f64)
            };
            let perm = random::argsort(&random::uniform(n, s.rseed + 1000 * i as i64));
            scales.extend(
                perm.iter()
                    .map(|&k| cond.powf(k as f64 / (n as f64 - 1.0) - 0.5)),
            );
        }
        let u = random::uniform(n * p, s.rseed);
        let mut centres = Vec::with_capacity(p * n);
        for i in 0..p {
            let point: Vec<f64> = u[i * n..(i + 1) * n]
                .iter()
                .map(|u| v.b * u - v.c)
                .collect();
            for row in r.rows() {
                let y = matrix::dot(row, &point);
                centres.push(if i == 0 { y * optimum_scale(s) } else { y });
            }
        }
        Gallagher {
            r,
            log_heights: heights.iter().map(|w| w.ln()).collect(),
            heights,
            scales,
            centres,
            penalty: s.penalty_factor(1.0),
            fo: s.fopt(),
        }
    }

    /// The function without `fopt`.
    fn raw(&self, x: &[f64]) -> f64 {
        let n = x.len();
        let mut pen = 0.0;
        for v in x {
            let c = v.abs() - 5.0;
            if c > 0.0 {
                pen += c * c;
            }
        }
        let factor = -0.5 / n as f64;
        with_scratch(n, |t| {
            for (t, row) in t.iter_mut().zip(self.r.rows()) {
                *t = matrix::dot(row, x);
            }
            // `g`: the largest peak value `w exp(z)`, as COCO computes each. A peak whose
            // `ln w + z` is below the largest of the peaks computed so far (`lead`) by
            // more than any rounding of these values can bridge has a smaller value, so
            // its `exp` is skipped: the maximum, and so every value, is COCO's to the bit.
            // Only while that peak's value is a normal number (`lead >= LEAD_FLOOR`).
            let mut g: f64 = 0.0;
            let mut lead = f64::NEG_INFINITY;
            let peaks = self
                .scales
                .chunks_exact(n)
                .zip(self.centres.chunks_exact(n))
                .zip(self.heights.iter().zip(&self.log_heights));
            for ((scales, centres), (w, log_w)) in peaks {
                let mut sum = 0.0;
                for ((t, y), c) in t.iter().zip(centres).zip(scales) {
                    let d = t - y;
                    sum += c * d * d;
                }
                let z = factor * sum;
                let s = z + log_w;
                if lead >= LEAD_FLOOR && s < lead - (1e-6 + 1e-12 * lead.abs()) {
                    continue;
                }
                g = g.max(w * z.exp());
                lead = lead.max(s);
            }
            let h = oscillate(10.0 - g);
            h * h + pen * self.penalty
        })
    }
}

impl Kernel for Gallagher {
    fn value(&self, x: &[f64]) -> f64 {
        self.raw(x) + self.fo
    }
}

/// The global peak is `0.8 (b u - c)`, in `[-4, 4]`; bbob-boxed ("SBOX-COST wants
/// optima in [-5, 5]") takes `1.0 (b u - c)`.
fn optimum_scale(s: &Seeds) -> f64 {
    if s.suite == Suite::Boxed { 1.0 } else { 0.8 }
}

/// Builds f21 or f22; the best value is `raw(xopt) + fopt`, as COCO computes it.
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let v = Variant::of(function);
    let k = Gallagher::new(v, s);
    let u = random::uniform(s.n, s.rseed);
    let xopt: Vec<f64> = u
        .iter()
        .map(|u| optimum_scale(s) * (v.b * u - v.c))
        .collect();
    let best = k.raw(&xopt) + k.fo;
    Built::new(k, xopt, best)
}
