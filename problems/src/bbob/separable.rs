//! The separable functions f1-f5: sphere, ellipsoid, Rastrigin, Bueche-Rastrigin and
//! linear slope.

use super::kernel::{Built, Kernel, Seeds};
use super::transform::{self, Overflow, oscillate};

/// f1: `sum (x_i - o_i)^2 + fopt`.
#[derive(Debug)]
struct Sphere {
    xo: Vec<f64>,
    /// bbob-largescale's `min(1, 40 / n)`, 1 elsewhere.
    norm: f64,
    fo: f64,
}

impl Kernel for Sphere {
    fn value(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (v, o) in x.iter().zip(&self.xo) {
            let z = v - o;
            sum += z * z;
        }
        sum * self.norm + self.fo
    }
}

/// f2: the ellipsoid of `T_osz(x - o)`, condition `1e6`.
#[derive(Debug)]
struct Ellipsoid {
    xo: Vec<f64>,
    weights: Vec<f64>,
    norm: f64,
    fo: f64,
}

impl Kernel for Ellipsoid {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        let z = x
            .iter()
            .zip(&self.xo)
            .map(|(v, o)| inf.see(oscillate(v - o)));
        let raw = transform::ellipsoid(z, &self.weights);
        inf.or(raw * self.norm + self.fo)
    }
}

/// f3 and f4: Rastrigin of a per-coordinate map of `T_osz(x - o)`.
#[derive(Debug)]
struct SeparableRastrigin {
    xo: Vec<f64>,
    map: Separable,
    /// Per-coordinate scales: `Lambda^10`'s (f3) or `sqrt(10)^(i/(n-1))` (f4).
    scale: Vec<f64>,
    norm: f64,
    fo: f64,
}

/// How [`SeparableRastrigin`] maps `y = T_osz(x_i - o_i)`.
#[derive(Debug)]
enum Separable {
    /// f3: `s_i T_asy^0.2(y)`.
    Asymmetric(transform::Asymmetry),
    /// f4 (Bueche-Rastrigin): `s_i y`, `10 s_i y` for positive `y` at even `i`; plus
    /// `100 pen(x)`.
    Bueche,
}

impl Kernel for SeparableRastrigin {
    fn value(&self, x: &[f64]) -> f64 {
        let mut inf = Overflow::default();
        let z = x
            .iter()
            .zip(&self.xo)
            .zip(&self.scale)
            .enumerate()
            .map(|(i, ((v, o), s))| {
                let y = inf.see(oscillate(v - o));
                let z = match &self.map {
                    Separable::Asymmetric(asy) => s * inf.see(asy.apply(i, y)),
                    Separable::Bueche if y > 0.0 && i % 2 == 0 => s * 10.0 * y,
                    Separable::Bueche => s * y,
                };
                inf.see(z)
            });
        let raw = transform::rastrigin(z, x.len()) * self.norm + self.fo;
        inf.or(match self.map {
            Separable::Asymmetric(_) => raw,
            Separable::Bueche => raw + 100.0 * transform::penalty(x),
        })
    }
}

/// f5: the linear slope towards the corner `x*` (`+-5`), flat beyond it.
#[derive(Debug)]
struct LinearSlope {
    corner: Vec<f64>,
    slope: Vec<f64>,
    /// `5 |s_i|`.
    offset: Vec<f64>,
    norm: f64,
    fo: f64,
}

impl Kernel for LinearSlope {
    fn value(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (((v, c), s), o) in x
            .iter()
            .zip(&self.corner)
            .zip(&self.slope)
            .zip(&self.offset)
        {
            sum += if v * c < 25.0 { o - s * v } else { o - s * c };
        }
        sum * self.norm + self.fo
    }
}

/// The condition-`1e6` ellipsoid weights `1e6^(i/(n-1))`.
pub(super) fn ellipsoid_weights(n: usize) -> Vec<f64> {
    transform::powers(1e6, n)
}

/// Builds f1-f5 (`function` in `1..=5`).
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo, norm) = (s.n, s.fopt(), s.norm());
    let xo = s.xopt();
    match function {
        1 => Built::new(
            Sphere {
                xo: xo.clone(),
                norm,
                fo,
            },
            xo,
            fo,
        ),
        2 => {
            let weights = ellipsoid_weights(n);
            Built::new(
                Ellipsoid {
                    xo: xo.clone(),
                    weights,
                    norm,
                    fo,
                },
                xo,
                fo,
            )
        }
        3 => {
            let k = SeparableRastrigin {
                xo: xo.clone(),
                map: Separable::Asymmetric(transform::Asymmetry::new(0.2, n)),
                scale: transform::conditioning(10.0, n),
                norm,
                fo,
            };
            Built::new(k, xo, fo)
        }
        4 => {
            let xo: Vec<f64> = xo
                .iter()
                .enumerate()
                .map(|(i, &v)| if i % 2 == 0 { v.abs() } else { v })
                .collect();
            let k = SeparableRastrigin {
                xo: xo.clone(),
                map: Separable::Bueche,
                scale: transform::powers(10f64.sqrt(), n),
                norm,
                fo,
            };
            Built::new(k, xo, fo)
        }
        _ => {
            let corner: Vec<f64> = xo
                .iter()
                .map(|&v| if v >= 0.0 { 5.0 } else { -5.0 })
                .collect();
            let base = 100f64.sqrt();
            let slope: Vec<f64> = corner
                .iter()
                .enumerate()
                .map(|(i, &c)| {
                    let p = base.powf(transform::exponent(i, n));
                    if c > 0.0 { p } else { -p }
                })
                .collect();
            let offset = slope.iter().map(|s| 5.0 * s.abs()).collect();
            let k = LinearSlope {
                corner: corner.clone(),
                slope,
                offset,
                norm,
                fo,
            };
            Built::new(k, corner, fo)
        }
    }
}
