//! The multimodal functions with weak global structure f20, f23 and f24: Schwefel
//! `x sin(sqrt|x|)`, Katsuura and Lunacek bi-Rastrigin (f21-f22 are in `gallagher`).

use super::kernel::{Built, Kernel, Seeds};
use super::matrix::{self, Matrix};
use super::random;
use super::transform::{self, TWO_PI, with_scratch};

/// Schwefel's optimum as COCO places it: `0.5 * 4.2096874637` times a random sign.
const SCHWEFEL_XOPT: f64 = 4.2096874637;

/// The raw point COCO evaluates to get f20's best value (`f_schwefel.c:69`).
const SCHWEFEL_BEST_RAW: f64 = 420.96874633;

/// f20: Schwefel of `100 (Lambda^10(zh - 2|o|) + 2|o|)`, `zh` the sign-flipped, doubled
/// and coupled `x`.
#[derive(Debug)]
struct Schwefel {
    /// `+-1`, the sign of `o_i`.
    sign: Vec<f64>,
    /// `2 |o_i|`.
    two_abs_xo: Vec<f64>,
    lambda: Vec<f64>,
    fo: f64,
}

impl Schwefel {
    /// The raw Schwefel sum of `z`, without `fopt`.
    fn raw(z: impl Iterator<Item = f64>, n: usize) -> f64 {
        let (mut pen, mut sum) = (0.0, 0.0);
        for v in z {
            let c = v.abs() - 500.0;
            if c > 0.0 {
                pen += c * c;
            }
            sum += v * v.abs().sqrt().sin();
        }
        0.01 * ((pen + 418.982_887_272_433_9) - sum / n as f64)
    }
}

impl Kernel for Schwefel {
    fn value(&self, x: &[f64]) -> f64 {
        let mut prev = 0.0;
        let z = x.iter().zip(&self.sign).enumerate().map(|(i, (v, s))| {
            let xh = 2.0 * (s * v);
            let zh = if i == 0 {
                xh
            } else {
                xh + 0.25 * (prev - self.two_abs_xo[i - 1])
            };
            prev = xh;
            let a = self.two_abs_xo[i];
            100.0 * (self.lambda[i] * (zh - a) - -a)
        });
        Self::raw(z, x.len()) + self.fo
    }
}

/// f23: Katsuura of `M (x - o)`, plus `pen(x)`.
#[derive(Debug)]
struct Katsuura {
    xo: Vec<f64>,
    m: Matrix,
    /// `10 / n^1.2`.
    power: f64,
    fo: f64,
}

impl Kernel for Katsuura {
    fn value(&self, x: &[f64]) -> f64 {
        let n = x.len() as f64;
        let mut product = 1.0;
        for (i, row) in self.m.rows().enumerate() {
            product *= katsuura_factor(i, matrix::dot_shifted(row, x, &self.xo), self.power);
        }
        10.0 / n / n * (-1.0 + product) + self.fo + 1.0 * transform::penalty(x)
    }
}

/// Katsuura's factor of coordinate `i`, `z = z_i`:
/// `(1 + (i + 1) sum_{j=1..32} |2^j z - round(2^j z)| / 2^j)^power`.
pub(super) fn katsuura_factor(i: usize, z: f64, power: f64) -> f64 {
    let mut sum = 0.0;
    let mut scale = 1.0;
    for _ in 1..33 {
        scale *= 2.0;
        let t = scale * z;
        sum += (t - (t + 0.5).floor()).abs() / scale;
    }
    (1.0 + (i as f64 + 1.0) * sum).powf(power)
}

/// f24: Lunacek bi-Rastrigin, one block as COCO writes it.
#[derive(Debug)]
struct LunacekBiRastrigin {
    /// `+-1`, the sign of `o_i = +-1.25`.
    sign: Vec<f64>,
    /// `10^(i/(n-1)) Q_ij`.
    cq: Matrix,
    r: Matrix,
    s: f64,
    mu1: f64,
    fo: f64,
}

/// Lunacek's first centre.
const MU0: f64 = 2.5;

impl Kernel for LunacekBiRastrigin {
    fn value(&self, x: &[f64]) -> f64 {
        let n = x.len() as f64;
        let mut pen = 0.0;
        for v in x {
            let c = v.abs() - 5.0;
            if c > 0.0 {
                pen += c * c;
            }
        }
        let xh = |j: usize| {
            let v = 2.0 * x[j];
            if self.sign[j] < 0.0 { -v } else { v }
        };
        let (mut sum1, mut sum2) = (0.0, 0.0);
        for j in 0..x.len() {
            let a = xh(j) - MU0;
            let b = xh(j) - self.mu1;
            sum1 += a * a;
            sum2 += b * b;
        }
        with_scratch(x.len(), |t| {
            for (t, row) in t.iter_mut().zip(self.cq.rows()) {
                let mut acc = 0.0;
                for (j, m) in row.iter().enumerate() {
                    acc += m * (xh(j) - MU0);
                }
                *t = acc;
            }
            let mut sum3 = 0.0;
            for row in self.r.rows() {
                sum3 += (TWO_PI * matrix::dot(row, t)).cos();
            }
            (sum1.min(1.0 * n + self.s * sum2) + 10.0 * (n - sum3)) + 1e4 * pen + self.fo
        })
    }
}

/// Builds f20, f23 and f24.
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo) = (s.n, s.fopt());
    match function {
        20 => {
            let sign: Vec<f64> = random::uniform(n, s.rseed)
                .iter()
                .map(|&u| if u < 0.5 { -1.0 } else { 1.0 })
                .collect();
            let two_abs_xo = sign
                .iter()
                .map(|sg| 2.0 * (sg * 0.5 * SCHWEFEL_XOPT).abs())
                .collect();
            let xopt = sign
                .iter()
                .map(|sg| sg * (SCHWEFEL_BEST_RAW / 200.0))
                .collect();
            let best = Schwefel::raw(std::iter::repeat_n(SCHWEFEL_BEST_RAW, n), n) + fo;
            let k = Schwefel {
                sign,
                two_abs_xo,
                lambda: transform::conditioning(10.0, n),
                fo,
            };
            Built::new(k, xopt, best)
        }
        23 => {
            let k = Katsuura {
                xo: s.xopt(),
                m: Matrix::rlq(&s.r(), &transform::powers(100f64.sqrt(), n), &s.q()),
                power: 10.0 / (n as f64).powf(1.2),
                fo,
            };
            Built::new(k, s.xopt(), fo)
        }
        _ => {
            let sign: Vec<f64> = random::gaussian(n, s.rseed)
                .iter()
                .map(|&g| if g < 0.0 { -1.0 } else { 1.0 })
                .collect();
            let xopt = sign.iter().map(|sg| sg * 0.5 * MU0).collect();
            let cs = 1.0 - 0.5 / ((n as f64 + 20.0).sqrt() - 4.1);
            let mu1 = -((MU0 * MU0 - 1.0) / cs).sqrt();
            let c = transform::powers(100f64.sqrt(), n);
            let k = LunacekBiRastrigin {
                sign,
                cq: s.q().scale_rows(&c),
                r: s.r(),
                s: cs,
                mu1,
                fo,
            };
            Built::new(k, xopt, fo)
        }
    }
}
