//! The functions of low or moderate conditioning f6-f9: attractive sector, step
//! ellipsoid, Rosenbrock and rotated Rosenbrock.

use super::kernel::{Built, Kernel, Seeds};
use super::matrix::{self, Matrix};
use super::transform::{self, oscillate, with_scratch};

/// f6: `sum (o_i z_i > 0 ? 1e4 z_i^2 : z_i^2)` for `z = M (x - o)`, through `T_osz`,
/// then to the power 0.9.
#[derive(Debug)]
struct AttractiveSector {
    xo: Vec<f64>,
    m: Matrix,
    fo: f64,
}

impl Kernel for AttractiveSector {
    fn value(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (row, o) in self.m.rows().zip(&self.xo) {
            let z = matrix::dot_shifted(row, x, &self.xo);
            sum += if o * z > 0.0 {
                100.0 * 100.0 * z * z
            } else {
                z * z
            };
        }
        oscillate(sum).powf(0.9) + self.fo
    }
}

/// f7: the step ellipsoid, one block as COCO writes it.
#[derive(Debug)]
struct StepEllipsoid {
    xo: Vec<f64>,
    /// `sqrt(10^(i/(n-1))) Q_ij`.
    cq: Matrix,
    r: Matrix,
    /// `100^(i/(n-1))`.
    weights: Vec<f64>,
    /// The factor of the boundary penalty (1; 0 in bbob-noisy).
    penalty: f64,
    fo: f64,
}

impl Kernel for StepEllipsoid {
    fn value(&self, x: &[f64]) -> f64 {
        let mut pen = 0.0;
        for v in x {
            let c = v.abs() - 5.0;
            if c > 0.0 {
                pen += c * c;
            }
        }
        with_scratch(x.len(), |zt| {
            let mut x1 = 0.0;
            for (i, (t, row)) in zt.iter_mut().zip(self.cq.rows()).enumerate() {
                let zh = matrix::dot_shifted(row, x, &self.xo);
                if i == 0 {
                    x1 = zh;
                }
                *t = if zh.abs() > 0.5 {
                    (zh + 0.5).floor()
                } else {
                    (10.0 * zh + 0.5).floor() / 10.0
                };
            }
            let mut g = 0.0;
            for (row, w) in self.r.rows().zip(&self.weights) {
                let v = matrix::dot(row, zt);
                g += w * v * v;
            }
            0.1 * (x1.abs() * 1e-4).max(g) + pen * self.penalty + self.fo
        })
    }
}

/// f8: Rosenbrock of `c (x - o) + 1`.
#[derive(Debug)]
struct Rosenbrock {
    xo: Vec<f64>,
    c: f64,
    /// bbob-largescale's `min(1, 40 / n)`, 1 elsewhere.
    norm: f64,
    fo: f64,
}

impl Kernel for Rosenbrock {
    fn value(&self, x: &[f64]) -> f64 {
        let z = x.iter().zip(&self.xo).map(|(v, o)| self.c * (v - o) - -1.0);
        transform::rosenbrock(z) * self.norm + self.fo
    }
}

/// f9: Rosenbrock of `0.5 + c R x`, no shift.
#[derive(Debug)]
struct RosenbrockRotated {
    /// `c R`, `R = rotation(rseed)`.
    m: Matrix,
    fo: f64,
}

impl Kernel for RosenbrockRotated {
    fn value(&self, x: &[f64]) -> f64 {
        let z = self.m.rows().map(|row| {
            let mut sum = 0.5;
            for (m, v) in row.iter().zip(x) {
                sum += v * m;
            }
            sum
        });
        transform::rosenbrock(z) + self.fo
    }
}

/// `R^T 1 / (2c)`: the point where `0.5 + c R x` is all ones (COCO's best parameter of
/// f9 and f19; for `n <= 64`, `c = 1`, this is `sum_i R_ij / 2`).
pub(super) fn rosenbrock_corner(r: &Matrix, c: f64) -> Vec<f64> {
    (0..r.dim())
        .map(|j| {
            let mut sum = 0.0;
            for i in 0..r.dim() {
                sum += r.get(i, j);
            }
            sum / (2.0 * c)
        })
        .collect()
}

/// Builds f6-f9 (`function` in `6..=9`).
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo) = (s.n, s.fopt());
    match function {
        6 => {
            let xo = s.xopt();
            let m = Matrix::rlq(&s.r(), &transform::powers(10f64.sqrt(), n), &s.q());
            Built::new(
                AttractiveSector {
                    xo: xo.clone(),
                    m,
                    fo,
                },
                xo,
                fo,
            )
        }
        7 => {
            let xo = s.xopt();
            let c: Vec<f64> = transform::powers(10.0, n)
                .iter()
                .map(|p| p.sqrt())
                .collect();
            let k = StepEllipsoid {
                xo: xo.clone(),
                cq: s.q().scale_rows(&c),
                r: s.r(),
                weights: transform::powers(100.0, n),
                penalty: s.penalty_factor(1.0),
                fo,
            };
            Built::new(k, xo, fo)
        }
        8 => {
            let xo: Vec<f64> = s.xopt().iter().map(|v| v * 0.75).collect();
            let c = s.rosenbrock_scale();
            Built::new(
                Rosenbrock {
                    xo: xo.clone(),
                    c,
                    norm: s.norm(),
                    fo,
                },
                xo,
                fo,
            )
        }
        _ => {
            let c = s.rosenbrock_scale();
            let r = s.q();
            let xopt = rosenbrock_corner(&r, c);
            Built::new(RosenbrockRotated { m: r.scale(c), fo }, xopt, fo)
        }
    }
}
