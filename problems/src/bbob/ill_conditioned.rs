//! The ill-conditioned functions f10-f14: rotated ellipsoid, discus, bent cigar, sharp
//! ridge and different powers.

use super::kernel::{Built, Kernel, Seeds};
use super::matrix::{self, Matrix};
use super::separable::ellipsoid_weights;
use super::suite::Suite;
use super::transform::{self, Asymmetry, Overflow, oscillate, with_scratch};

/// f10 and f11: a sum of weighted squares of `T_osz(R (x - o))`.
#[derive(Debug)]
struct OscillatedQuadratic {
    xo: Vec<f64>,
    r: Matrix,
    shape: Quadratic,
    fo: f64,
}

/// The quadratic form of [`OscillatedQuadratic`].
#[derive(Debug)]
enum Quadratic {
    /// f10: `z_0^2 + sum 1e6^(i/(n-1)) z_i^2` (`1e4` in bbob-noisy's f116-f118).
    Ellipsoid(Vec<f64>),
    /// f11: `1e6 z_0^2 + sum_{i>=1} z_i^2`.
    Discus,
}

impl Kernel for OscillatedQuadratic {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        let z = self
            .r
            .rows()
            .map(|row| inf.see(oscillate(matrix::dot_shifted(row, x, &self.xo))));
        let raw = match &self.shape {
            Quadratic::Ellipsoid(w) => transform::ellipsoid(z, w),
            Quadratic::Discus => {
                let mut sum = 0.0;
                for (i, v) in z.enumerate() {
                    sum += if i == 0 { 1e6 * v * v } else { v * v };
                }
                sum
            }
        };
        inf.or(raw + self.fo)
    }
}

/// f12: `z_0^2 + 1e6 sum_{i>=1} z_i^2` for `z = R T_asy^0.5(R (x - o))`.
#[derive(Debug)]
struct BentCigar {
    xo: Vec<f64>,
    r: Matrix,
    asy: Asymmetry,
    fo: f64,
}

impl Kernel for BentCigar {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        with_scratch(x.len(), |w| {
            for (i, (w, row)) in w.iter_mut().zip(self.r.rows()).enumerate() {
                *w = inf.see(self.asy.apply(i, matrix::dot_shifted(row, x, &self.xo)));
            }
            let mut sum = 0.0;
            for (i, row) in self.r.rows().enumerate() {
                let z = inf.see(matrix::dot(row, w));
                sum += if i == 0 { z * z } else { 1e6 * z * z };
            }
            inf.or(sum + self.fo)
        })
    }
}

/// f13: `z_0^2 + 100 sqrt(sum_{i>=1} z_i^2)` for `z = M (x - o)`.
#[derive(Debug)]
struct SharpRidge {
    xo: Vec<f64>,
    m: Matrix,
    fo: f64,
}

impl Kernel for SharpRidge {
    fn value(&self, x: &[f64]) -> f64 {
        let mut rows = self.m.rows();
        let z0 = rows
            .next()
            .map_or(0.0, |row| matrix::dot_shifted(row, x, &self.xo));
        let mut sum = 0.0;
        for row in rows {
            let z = matrix::dot_shifted(row, x, &self.xo);
            sum += z * z;
        }
        100.0 * sum.sqrt() + z0 * z0 + self.fo
    }
}

/// f14: `sqrt(sum |z_i|^(2 + 4 i/(n-1)))` for `z = R (x - o)`.
#[derive(Debug)]
struct DifferentPowers {
    xo: Vec<f64>,
    r: Matrix,
    exponents: Vec<f64>,
    fo: f64,
}

impl Kernel for DifferentPowers {
    fn value(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (row, e) in self.r.rows().zip(&self.exponents) {
            sum += matrix::dot_shifted(row, x, &self.xo).abs().powf(*e);
        }
        sum.sqrt() + self.fo
    }
}

/// Builds f10-f14 (`function` in `10..=14`).
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo) = (s.n, s.fopt());
    let xo = if function == 12 {
        s.xopt_at(s.rseed + 1_000_000)
    } else {
        s.xopt()
    };
    let kernel: Box<dyn Kernel> = match function {
        10 | 11 => Box::new(OscillatedQuadratic {
            xo: xo.clone(),
            r: s.r(),
            shape: if function == 10 && s.suite == Suite::Noisy {
                Quadratic::Ellipsoid(transform::powers(1e4, n))
            } else if function == 10 {
                Quadratic::Ellipsoid(ellipsoid_weights(n))
            } else {
                Quadratic::Discus
            },
            fo,
        }),
        12 => Box::new(BentCigar {
            xo: xo.clone(),
            r: s.r(),
            asy: Asymmetry::new(0.5, n),
            fo,
        }),
        13 => Box::new(SharpRidge {
            xo: xo.clone(),
            m: Matrix::rlq(&s.r(), &transform::powers(10f64.sqrt(), n), &s.q()),
            fo,
        }),
        _ => Box::new(DifferentPowers {
            xo: xo.clone(),
            r: s.r(),
            exponents: (0..n)
                .map(|i| 2.0 + 4.0 * i as f64 / (n as f64 - 1.0))
                .collect(),
            fo,
        }),
    };
    Built {
        kernel,
        xopt: xo,
        fopt: fo,
    }
}
