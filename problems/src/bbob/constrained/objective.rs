//! bbob-constrained's nine objective functions as `suite_cons_bbob_problems.c` builds them
//! (the `f_*_cons_bbob_problem_allocate` variants): bbob's raw functions, shifted and
//! perhaps rotated, without the nonlinear transformations that the whole constrained
//! problem applies on top ([`Warp`]); and their gradient at the origin, which becomes the
//! feasible direction of the constraints.

use super::super::matrix::{Matrix, dot, dot_shifted};
use super::super::random;
use super::super::transform::{self, Asymmetry, Overflow, TWO_PI, oscillate};

/// The objective function of a bbob-constrained function `f`: type `ceil(f / 6)`
/// (`obj_function_type`), each with six numbers of constraints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    Sphere,
    Ellipsoid,
    LinearSlope,
    EllipsoidRotated,
    Discus,
    BentCigar,
    DifferentPowers,
    Rastrigin,
    RastriginRotated,
}

impl Kind {
    /// The objective of function `f` in `1..=54`.
    pub(super) fn of(function: u32) -> Kind {
        const KINDS: [Kind; 9] = [
            Kind::Sphere,
            Kind::Ellipsoid,
            Kind::LinearSlope,
            Kind::EllipsoidRotated,
            Kind::Discus,
            Kind::BentCigar,
            Kind::DifferentPowers,
            Kind::Rastrigin,
            Kind::RastriginRotated,
        ];
        KINDS[(function as usize - 1) / 6]
    }

    /// The factor the whole objective is multiplied by (`suite_cons_bbob.c`: "move initial
    /// feasible point to a delta-f between 100 and 10000").
    pub(super) fn scale(self) -> f64 {
        match self {
            Kind::Sphere | Kind::LinearSlope | Kind::Rastrigin | Kind::RastriginRotated => 10.0,
            Kind::DifferentPowers => 1e2,
            Kind::Ellipsoid | Kind::EllipsoidRotated | Kind::Discus | Kind::BentCigar => 1e-4,
        }
    }

    /// The nonlinear map of the shifted point that objective and constraints both see.
    pub(super) fn warp(self, n: usize) -> Warp {
        match self {
            Kind::Ellipsoid | Kind::EllipsoidRotated | Kind::Discus => Warp::Oscillate,
            Kind::BentCigar => Warp::Asymmetric(Asymmetry::new(0.2, n)),
            Kind::Rastrigin | Kind::RastriginRotated => Warp::Both(Asymmetry::new(0.2, n)),
            Kind::Sphere | Kind::LinearSlope | Kind::DifferentPowers => Warp::None,
        }
    }
}

/// The nonlinear transformation applied to the whole constrained problem after it is
/// built (so its optimum, at the origin, stays there): `T_osz`, `T_asy^0.2`, or both
/// (`T_asy(T_osz(z))`), per coordinate.
#[derive(Debug)]
pub(super) enum Warp {
    None,
    Oscillate,
    Asymmetric(Asymmetry),
    Both(Asymmetry),
}

impl Warp {
    /// Coordinate `i` of the map of `z`, each stage's output shown to `inf`.
    pub(super) fn apply(&self, i: usize, z: f64, inf: &mut Overflow) -> f64 {
        match self {
            Warp::None => z,
            Warp::Oscillate => inf.see(oscillate(z)),
            Warp::Asymmetric(asy) => inf.see(asy.apply(i, z)),
            Warp::Both(asy) => {
                let y = inf.see(oscillate(z));
                inf.see(asy.apply(i, y))
            }
        }
    }

    /// COCO's initial solution from the feasible direction `p` (`transform_inv_initial_*`):
    /// the preimage of `p 2^-j` under the map, for the smallest `j` that puts every
    /// coordinate of `preimage + shift` strictly inside `(-5, 5)`; then shifted by `shift`.
    pub(super) fn initial_solution(&self, p: &[f64], shift: &[f64]) -> Vec<f64> {
        let inverse = |i: usize, y: f64| -> f64 {
            match self {
                Warp::None => y,
                Warp::Oscillate => super::inverse::brentinv(oscillate, y),
                Warp::Asymmetric(asy) => super::inverse::brentinv(|x| asy.apply(i, x), y),
                Warp::Both(asy) => {
                    let t = super::inverse::brentinv(|x| asy.apply(i, x), y);
                    super::inverse::brentinv(oscillate, t)
                }
            }
        };
        let mut sol = vec![f64::NAN; p.len()];
        if matches!(self, Warp::None) {
            sol.copy_from_slice(p);
        } else {
            let mut halvings = 0;
            loop {
                let factor = 0.5f64.powf(f64::from(halvings));
                let mut outside = None;
                for (i, (s, (&v, &c))) in sol.iter_mut().zip(p.iter().zip(shift)).enumerate() {
                    let d = inverse(i, v * factor);
                    let x = d + c;
                    if !(-5.0 < x && x < 5.0) {
                        outside = Some(d);
                        break;
                    }
                    *s = d;
                }
                match outside {
                    Some(d) if !d.is_nan() => halvings += 1,
                    _ => break,
                }
            }
        }
        if sol.iter().any(|v| v.is_nan()) {
            sol.copy_from_slice(p);
        }
        sol.iter().zip(shift).map(|(s, c)| s + c).collect()
    }
}

/// The raw function an objective evaluates.
#[derive(Debug)]
enum Raw {
    /// `sum v_i^2`.
    Sphere,
    /// `v_0^2 + sum_{i>=1} w_i v_i^2`, `w_i = 1e6^(i/(n-1))` (all `n` weights kept).
    Ellipsoid(Vec<f64>),
    /// bbob's linear slope towards the corner `c` (`+-5`), slopes `s_i`, flat beyond it.
    LinearSlope { corner: Vec<f64>, slope: Vec<f64> },
    /// `1e6 v_0^2 + sum_{i>=1} v_i^2`.
    Discus,
    /// `v_0^2 + sum_{i>=1} 1e6 v_i^2`.
    BentCigar,
    /// `sqrt(sum |v_i|^e_i)`, `e_i = 2 + 4 i / (n - 1)`.
    DifferentPowers(Vec<f64>),
    /// `10 (n - sum cos(2 pi v_i)) + sum v_i^2`.
    Rastrigin,
}

impl Raw {
    fn value(&self, v: &[f64]) -> f64 {
        match self {
            Raw::Sphere => v.iter().fold(0.0, |s, x| s + x * x),
            Raw::Ellipsoid(w) => transform::ellipsoid(v.iter().copied(), w),
            Raw::LinearSlope { corner, slope } => {
                let mut sum = 0.0;
                for ((x, c), s) in v.iter().zip(corner).zip(slope) {
                    let at = if x * c < 25.0 { x } else { c };
                    sum += 5.0 * s.abs() - s * at;
                }
                sum
            }
            Raw::Discus => {
                let first = 1e6 * v[0] * v[0];
                v[1..].iter().fold(first, |s, x| s + x * x)
            }
            Raw::BentCigar => {
                let first = v[0] * v[0];
                v[1..].iter().fold(first, |s, x| s + 1e6 * x * x)
            }
            Raw::DifferentPowers(e) => {
                let sum = v.iter().zip(e).fold(0.0, |s, (x, e)| s + x.abs().powf(*e));
                sum.sqrt()
            }
            Raw::Rastrigin => transform::rastrigin(v.iter().copied(), v.len()),
        }
    }

    /// The gradient at `t` (the `f_*_evaluate_gradient` functions).
    fn gradient(&self, t: &[f64]) -> Vec<f64> {
        let each =
            |g: &dyn Fn(usize, f64) -> f64| t.iter().enumerate().map(|(i, &x)| g(i, x)).collect();
        match self {
            Raw::Sphere => each(&|_, x| 2.0 * x),
            Raw::Ellipsoid(w) => each(&|i, x| 2.0 * w[i] * x),
            Raw::LinearSlope { slope, .. } => slope.iter().map(|s| -s).collect(),
            Raw::Discus => each(&|i, x| if i == 0 { 1e6 * 2.0 * x } else { 2.0 * x }),
            Raw::BentCigar => each(&|i, x| if i == 0 { 2.0 * x } else { 2.0 * 1e6 * x }),
            Raw::DifferentPowers(e) => {
                let sum = t.iter().zip(e).fold(0.0, |s, (x, e)| s + x.abs().powf(*e));
                each(&|i, x| {
                    let sign = if x > 0.0 {
                        1.0
                    } else if x < 0.0 {
                        -1.0
                    } else {
                        0.0
                    };
                    0.5 * e[i] / sum * (x.abs().powf(e[i] - 1.0) * sign)
                })
            }
            Raw::Rastrigin => {
                each(&|_, x| 2.0 * (10.0 * std::f64::consts::PI * (TWO_PI * x).sin() + x))
            }
        }
    }
}

/// How the raw function sees the point `u`.
#[derive(Debug)]
enum Frame {
    /// `u` itself (the linear slope, which is not shifted).
    Identity,
    /// `u - o`.
    Shift(Vec<f64>),
    /// `R (u - o)`.
    ShiftRotate(Vec<f64>, Matrix),
    /// `R u - o` (the rotated Rastrigin).
    RotateShift(Matrix, Vec<f64>),
}

/// One objective function: `raw(frame(u)) + fopt`, before the suite's [`Kind::scale`].
#[derive(Debug)]
pub(super) struct Objective {
    raw: Raw,
    frame: Frame,
    fopt: f64,
}

impl Objective {
    /// The objective of `kind` for function `function`, instance `instance` in `n`
    /// dimensions, drawn from `rseed = function + 20000 instance`; its `fopt` is bbob's
    /// `compute_fopt(function, instance)`.
    pub(super) fn new(kind: Kind, n: usize, function: u32, instance: u32, rseed: i64) -> Self {
        let xo = || random::xopt(n, rseed);
        let r = || random::rotation(n, rseed + 1_000_000);
        let ellipsoid = || Raw::Ellipsoid(transform::powers(1e6, n));
        let (raw, frame) = match kind {
            Kind::Sphere => (Raw::Sphere, Frame::Shift(xo())),
            Kind::Ellipsoid => (ellipsoid(), Frame::Shift(xo())),
            Kind::LinearSlope => {
                let corner: Vec<f64> = xo()
                    .iter()
                    .map(|&v| if v < 0.0 { -5.0 } else { 5.0 })
                    .collect();
                let slope = corner
                    .iter()
                    .enumerate()
                    .map(|(i, &c)| {
                        let s = 100f64.sqrt().powf(transform::exponent(i, n));
                        if c > 0.0 { s } else { -s }
                    })
                    .collect();
                (Raw::LinearSlope { corner, slope }, Frame::Identity)
            }
            Kind::EllipsoidRotated => (ellipsoid(), Frame::ShiftRotate(xo(), r())),
            Kind::Discus => (Raw::Discus, Frame::ShiftRotate(xo(), r())),
            Kind::BentCigar => {
                let xo = random::xopt(n, rseed + 1_000_000);
                (Raw::BentCigar, Frame::ShiftRotate(xo, r()))
            }
            Kind::DifferentPowers => {
                // The optimum moved to distance 1e-2 from the origin.
                let mut xo = xo();
                let norm = xo.iter().fold(0.0, |s, v| s + v * v).sqrt();
                xo.iter_mut().for_each(|v| *v *= 1e-2 / norm);
                let e = (0..n)
                    .map(|i| 2.0 + (4.0 * i as f64) / (n as f64 - 1.0))
                    .collect();
                (Raw::DifferentPowers(e), Frame::ShiftRotate(xo, r()))
            }
            Kind::Rastrigin => (Raw::Rastrigin, Frame::Shift(rastrigin_xopt(n, rseed))),
            Kind::RastriginRotated => (
                Raw::Rastrigin,
                Frame::RotateShift(r(), rastrigin_xopt(n, rseed)),
            ),
        };
        Objective {
            raw,
            frame,
            fopt: random::fopt(function, instance),
        }
    }

    /// The value at a finite `u`, `v` a scratch buffer of its length: `+inf` when a
    /// stage overflows (COCO's levels return `+inf` for an infinite input).
    pub(super) fn value(&self, u: &[f64], v: &mut [f64]) -> f64 {
        let mut inf = Overflow::default();
        match &self.frame {
            Frame::Identity => v.copy_from_slice(u),
            Frame::Shift(o) => {
                for ((v, u), o) in v.iter_mut().zip(u).zip(o) {
                    *v = u - o;
                }
            }
            Frame::ShiftRotate(o, r) => {
                for (v, row) in v.iter_mut().zip(r.rows()) {
                    *v = inf.see(dot_shifted(row, u, o));
                }
            }
            Frame::RotateShift(r, o) => {
                for ((v, row), o) in v.iter_mut().zip(r.rows()).zip(o) {
                    *v = inf.see(dot(row, u)) - o;
                }
            }
        }
        inf.or(self.raw.value(v) + self.fopt)
    }

    /// The gradient at the origin of `R^n` (`bbob_evaluate_gradient(problem, 0)` through
    /// the shift and rotation: `R^T grad(R (0 - o))`, summed over the rows in order).
    pub(super) fn gradient_at_origin(&self, n: usize) -> Vec<f64> {
        let zeros = vec![0.0; n];
        let minus = |o: &[f64]| -> Vec<f64> { o.iter().map(|o| 0.0 - o).collect() };
        let (t, r) = match &self.frame {
            Frame::Identity => (zeros, None),
            Frame::Shift(o) => (minus(o), None),
            Frame::ShiftRotate(o, r) => {
                let t = r.rows().map(|row| dot_shifted(row, &zeros, o)).collect();
                (t, Some(r))
            }
            Frame::RotateShift(r, o) => (minus(o), Some(r)),
        };
        let y = self.raw.gradient(&t);
        let Some(r) = r else { return y };
        (0..n)
            .map(|j| {
                let mut sum = 0.0;
                for (yi, row) in y.iter().zip(r.rows()) {
                    sum += yi * row[j];
                }
                sum
            })
            .collect()
    }
}

/// The Rastrigin optimum of bbob-constrained (`f_rastrigin_cons_compute_xopt`): the
/// integer part of `10 u_i - 5` (C's `(int)` cast) for `u = uniform(n, rseed)`, so a local optimum of
/// Rastrigin; `(i mod 9) - 4` if that is the origin.
fn rastrigin_xopt(n: usize, rseed: i64) -> Vec<f64> {
    let xo: Vec<f64> = random::uniform(n, rseed)
        .iter()
        .map(|u| (10.0 * u - 5.0) as i32 as f64)
        .collect();
    if xo.iter().all(|&v| v == 0.0) {
        (0..n).map(|i| (i % 9) as f64 - 4.0).collect()
    } else {
        xo
    }
}
