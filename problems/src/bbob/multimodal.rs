//! The multimodal functions with adequate global structure f15-f19: rotated Rastrigin,
//! Weierstrass, Schaffers F7 (conditioning 10 and 1000) and Griewank-Rosenbrock F8F2.

use super::kernel::{Built, Kernel, Seeds};
use super::matrix::{self, Matrix};
use super::moderate::rosenbrock_corner;
use super::suite::Suite;
use super::transform::{self, Asymmetry, Overflow, TWO_PI, oscillate, with_scratch};

/// f15: Rastrigin of `M T_asy^0.2(T_osz(R (x - o)))`.
#[derive(Debug)]
struct RastriginRotated {
    xo: Vec<f64>,
    r: Matrix,
    m: Matrix,
    asy: Asymmetry,
    fo: f64,
}

impl Kernel for RastriginRotated {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        with_scratch(x.len(), |w| {
            for (i, (w, row)) in w.iter_mut().zip(self.r.rows()).enumerate() {
                let y = inf.see(oscillate(matrix::dot_shifted(row, x, &self.xo)));
                *w = inf.see(self.asy.apply(i, y));
            }
            let z = self.m.rows().map(|row| inf.see(matrix::dot(row, w)));
            let raw = transform::rastrigin(z, x.len());
            inf.or(raw + self.fo)
        })
    }
}

/// The number of terms of the Weierstrass series.
const WEIERSTRASS_TERMS: usize = 12;

/// The Weierstrass series: `a_k = 0.5^k`, `b_k = 3^k` and `f0 = sum a_k cos(2 pi b_k 0.5)`.
#[derive(Debug, Clone)]
pub(super) struct WeierstrassSeries {
    a: [f64; WEIERSTRASS_TERMS],
    b: [f64; WEIERSTRASS_TERMS],
    f0: f64,
}

impl WeierstrassSeries {
    pub(super) fn new() -> Self {
        let a: [f64; WEIERSTRASS_TERMS] = std::array::from_fn(|k| 0.5f64.powf(k as f64));
        let b: [f64; WEIERSTRASS_TERMS] = std::array::from_fn(|k| 3f64.powf(k as f64));
        let mut f0 = 0.0;
        for (a, b) in a.iter().zip(&b) {
            f0 += a * (TWO_PI * b * 0.5).cos();
        }
        WeierstrassSeries { a, b, f0 }
    }

    /// Adds `sum_k cos(2 pi (z + 0.5) b_k) a_k` to `g`, term by term.
    pub(super) fn add(&self, g: &mut f64, z: f64) {
        for (a, b) in self.a.iter().zip(&self.b) {
            *g += (TWO_PI * (z + 0.5) * b).cos() * a;
        }
    }

    /// `10 (g / n - f0)^3`.
    pub(super) fn finish(&self, g: f64, n: f64) -> f64 {
        10.0 * (g / n - self.f0).powf(3.0)
    }
}

/// f16: Weierstrass of `M T_osz(R (x - o))`, plus `(10/n) pen(x)`.
#[derive(Debug)]
struct Weierstrass {
    xo: Vec<f64>,
    r: Matrix,
    m: Matrix,
    series: WeierstrassSeries,
    fo: f64,
}

impl Weierstrass {
    fn new(s: &Seeds) -> Self {
        let n = s.n;
        Weierstrass {
            xo: s.xopt(),
            r: s.r(),
            m: Matrix::rlq(&s.r(), &transform::powers(1.0 / 100f64.sqrt(), n), &s.q()),
            series: WeierstrassSeries::new(),
            fo: s.fopt(),
        }
    }
}

impl Kernel for Weierstrass {
    fn value(&self, x: &[f64]) -> f64 {
        let n = x.len() as f64;
        let mut inf = Overflow::default();
        with_scratch(x.len(), |w| {
            for (w, row) in w.iter_mut().zip(self.r.rows()) {
                *w = inf.see(oscillate(matrix::dot_shifted(row, x, &self.xo)));
            }
            let mut g = 0.0;
            for row in self.m.rows() {
                let z = inf.see(matrix::dot(row, w));
                self.series.add(&mut g, z);
            }
            let f = self.series.finish(g, n) + self.fo;
            inf.or(f + 10.0 / n * transform::penalty(x))
        })
    }
}

/// f17 and f18: Schaffers F7 of `Lambda^cond Q T_asy^0.5(R (x - o))`, plus `10 pen(x)`
/// (no penalty in bbob-noisy's f122-f124).
#[derive(Debug)]
pub(super) struct Schaffers {
    xo: Vec<f64>,
    r: Matrix,
    /// `Q_ij sqrt(cond)^(i/(n-1))`.
    m: Matrix,
    asy: Asymmetry,
    /// The factor of the boundary penalty.
    penalty: f64,
    fo: f64,
}

impl Schaffers {
    /// Schaffers F7 with the instance randomness of `s` and conditioning `cond`.
    pub(super) fn new(s: &Seeds, cond: f64) -> Self {
        let lambda = transform::powers(cond.sqrt(), s.n);
        Schaffers {
            xo: s.xopt(),
            r: s.r(),
            m: s.q().scale_rows(&lambda),
            asy: Asymmetry::new(0.5, s.n),
            penalty: s.penalty_factor(10.0),
            fo: s.fopt(),
        }
    }
}

impl Kernel for Schaffers {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        with_scratch(x.len(), |w| {
            for (i, (w, row)) in w.iter_mut().zip(self.r.rows()).enumerate() {
                *w = inf.see(self.asy.apply(i, matrix::dot_shifted(row, x, &self.xo)));
            }
            let mut z = self.m.rows().map(|row| inf.see(matrix::dot(row, w)));
            let mut prev = z.next().unwrap_or(0.0);
            let mut g = 0.0;
            for next in z {
                let t = prev * prev + next * next;
                let s = (50.0 * t.powf(0.1)).sin();
                if t.is_infinite() && s.is_nan() {
                    // COCO returns `t` (infinite) when the sine of an infinity is NaN.
                    return t;
                }
                g += t.powf(0.25) * (1.0 + s * s);
                prev = next;
            }
            let q = g / (x.len() as f64 - 1.0);
            inf.or(q * q + self.fo + self.penalty * transform::penalty(x))
        })
    }
}

/// f19: Griewank-Rosenbrock F8F2 of `c Q x + 0.5`, no shift.
#[derive(Debug)]
struct GriewankRosenbrock {
    /// `c Q`, `Q = rotation(rseed)`.
    m: Matrix,
    /// The scale `facftrue` of the sum: 10, and 1 in bbob-noisy (f125-f127).
    scale: f64,
    fo: f64,
}

impl Kernel for GriewankRosenbrock {
    fn value(&self, x: &[f64]) -> f64 {
        let mut z = self.m.rows().map(|row| matrix::dot(row, x) - -0.5);
        let mut prev = z.next().unwrap_or(0.0);
        let mut sum = 0.0;
        for next in z {
            let c1 = prev * prev - next;
            let c2 = 1.0 - prev;
            let t = 100.0 * c1 * c1 + c2 * c2;
            sum += t / 4000.0 - t.cos();
            prev = next;
        }
        self.scale + self.scale * sum / (x.len() as f64 - 1.0) + self.fo
    }
}

/// Builds f15-f19 (`function` in `15..=19`).
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo) = (s.n, s.fopt());
    match function {
        15 => {
            let k = RastriginRotated {
                xo: s.xopt(),
                r: s.r(),
                m: Matrix::rlq(&s.r(), &transform::powers(10f64.sqrt(), n), &s.q()),
                asy: Asymmetry::new(0.2, n),
                fo,
            };
            Built::new(k, s.xopt(), fo)
        }
        16 => Built::new(Weierstrass::new(s), s.xopt(), fo),
        17 | 18 => {
            let cond = if function == 17 { 10.0 } else { 1000.0 };
            Built::new(Schaffers::new(s, cond), s.xopt(), fo)
        }
        _ => {
            let c = s.rosenbrock_scale();
            let q = s.q();
            let xopt = rosenbrock_corner(&q, c);
            let scale = if s.suite == Suite::Noisy { 1.0 } else { 10.0 };
            let k = GriewankRosenbrock {
                m: q.scale(c),
                scale,
                fo,
            };
            Built::new(k, xopt, fo)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bbob::{BbobParams, BbobProblem};
    use optbench_core::Problem;

    /// f18 is f17 with conditioning 1000 instead of 10: the same instance randomness,
    /// shifts, rotations and optimal value.
    #[test]
    fn f18_is_f17_with_conditioning_1000() {
        for dim in [2, 5, 10] {
            for instance in [1, 2, 7] {
                let f18 = BbobProblem::new(BbobParams {
                    function: 18,
                    dim,
                    instance,
                })
                .unwrap();
                let f17 = BbobProblem::new(BbobParams {
                    function: 17,
                    dim,
                    instance,
                })
                .unwrap();
                let seeds17 = Seeds::new(17, dim, instance, Suite::Bbob);
                let as18 = Schaffers::new(&seeds17, 1000.0);
                let as17 = Schaffers::new(&Seeds::new(18, dim, instance, Suite::Bbob), 10.0);
                let mut differ = 0;
                for k in 0..7 {
                    let x: Vec<f64> = (0..dim)
                        .map(|j| 6.0 * ((j * 7 + k * 3) as f64 * 0.77).sin())
                        .collect();
                    assert_eq!(as18.value(&x).to_bits(), f18.evaluate(&x).to_bits());
                    assert_eq!(as17.value(&x).to_bits(), f17.evaluate(&x).to_bits());
                    if f17.evaluate(&x) != f18.evaluate(&x) {
                        differ += 1;
                    }
                }
                assert!(differ >= 6, "the conditioning changes the values");
            }
        }
    }
}
