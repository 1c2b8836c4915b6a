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

/// Peaks whose sums are computed side by side (vectorised).
const LANES: usize = 4;

/// Per-peak rows of `n` values (`values[i * n + j]`) in the layout of
/// [`Gallagher::scales`].
fn lanes(values: &[f64], n: usize) -> Vec<[f64; LANES]> {
    let peaks = values.len() / n;
    let mut out = vec![[0.0; LANES]; peaks.div_ceil(LANES) * n];
    for (i, row) in values.chunks_exact(n).enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[(i / LANES) * n + j][i % LANES] = *v;
        }
    }
    out
}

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
    /// The scales `C_i[j]` of peak `i = LANES g + l` at `[g * n + j][l]`: the peaks in
    /// groups of [`LANES`], whose sums are computed side by side (each in COCO's order
    /// of `j`, so each to the bit); the last group padded with zeros.
    scales: Vec<[f64; LANES]>,
    /// Their centres in rotated coordinates `y[j][i]`, laid out as `scales`.
    centres: Vec<[f64; LANES]>,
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
            scales: lanes(&scales, n),
            centres: lanes(&centres, n),
            r,
            log_heights: heights.iter().map(|w| w.ln()).collect(),
            heights,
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
            let groups = self.scales.chunks_exact(n).zip(self.centres.chunks_exact(n));
            for (k, (scales, centres)) in groups.enumerate() {
                let mut sums = [0.0; LANES];
                for ((t, y), c) in t.iter().zip(centres).zip(scales) {
                    for l in 0..LANES {
                        let d = t - y[l];
                        sums[l] += c[l] * d * d;
                    }
                }
                let first = k * LANES;
                let heights = self.heights[first..].iter().zip(&self.log_heights[first..]);
                for (sum, (w, log_w)) in sums.into_iter().zip(heights) {
                    let z = factor * sum;
                    let s = z + log_w;
                    if lead >= LEAD_FLOOR && s < lead - (1e-6 + 1e-12 * lead.abs()) {
                        continue;
                    }
                    g = g.max(w * z.exp());
                    lead = lead.max(s);
                }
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
