//! bbob-largescale's functions with rotations (all but f1-f5, f8 and f20, which are
//! bbob's, scaled): each is the chain of transformations `suite_largescale.c` builds, a
//! raw function wrapped by maps of the variables and of the value, evaluated level by level
//! as COCO does.
//!
//! Every rotation `R` of bbob becomes `P_a B P_b`: two truncated uniform swap permutations
//! around a block-diagonal rotation ([`super::blocks`]). The seeds are COCO's: the blocks
//! of `B1` from `rseed + 1000000`, of `B2` from `rseed`, the permutations from
//! `rseed + 2000000` to `rseed + 6000000` as each `f_*_permblockdiag_bbob_problem_allocate`
//! draws them. Most values are multiplied by `min(1, 40 / n)` (`transform_obj_norm_by_dim`)
//! before `fopt` is added.

use super::LARGESCALE_MAX_DIM;
use super::blocks::{BlockRotation, swap_permutation};
use super::kernel::{Built, Kernel, Seeds};
use super::multimodal::WeierstrassSeries;
use super::random;
use super::transform::{self, Asymmetry, TWO_PI, oscillate};
use super::weak_structure::katsuura_factor;
use std::sync::Arc;

/// A map of the variables (one `transform_vars_*` level).
#[derive(Debug)]
enum Var {
    /// `x - o`.
    Shift(Vec<f64>),
    /// `y_i = x_{P_i}`.
    Permute(Vec<usize>),
    /// A block-diagonal rotation.
    Rotate(Arc<BlockRotation>),
    /// `c x`.
    Scale(f64),
    /// `s_i x_i`: `Lambda^alpha`'s `alpha^(0.5 i / (n - 1))`.
    Condition(Vec<f64>),
    /// `T_osz`.
    Oscillate,
    /// `T_asy^beta`.
    Asymmetric(Asymmetry),
    /// `(2 s_i) x_i` for signs `s_i`, kept as Lunacek's `x_hat` (`transform_vars_x_hat_generic`).
    XHat(Vec<f64>),
    /// The step ellipsoid's rounding (`transform_vars_round_step`, alpha 10); keeps
    /// `zhat_1 = |x_0| n`.
    RoundStep,
}

/// A map of the value (one `transform_obj_*` level).
#[derive(Debug, Clone, Copy)]
enum Obj {
    /// `c y`: the normalisation `min(1, 40 / n)`.
    Times(f64),
    /// `T_osz` of the value.
    Oscillate,
    /// `y^e`.
    Power(f64),
    /// `y + c pen(x)`, on the problem's own `x` (every penalty is outermost but `fopt`).
    Penalize(f64),
    /// `y + fopt`.
    Shift(f64),
}

/// What the levels of one evaluation leave for the raw function.
struct Context {
    /// The step ellipsoid's `zhat_1`.
    zhat: f64,
    /// Lunacek's `x_hat`.
    xhat: [f64; LARGESCALE_MAX_DIM],
}

/// The raw function at the core of a chain.
#[derive(Debug)]
enum Raw {
    /// f6: `sum (o_i z_i > 0 ? 1e4 z_i^2 : z_i^2)` with the unrotated optimum `o`.
    AttractiveSector(Vec<f64>),
    /// f7: `0.1 max(1e-4 zhat_1, sum 100^(i/(n-1)) z_i^2)`.
    StepEllipsoid(Vec<f64>),
    /// f9: Rosenbrock.
    Rosenbrock,
    /// f10: `z_0^2 + sum 1e6^(i/(n-1)) z_i^2`.
    Ellipsoid(Vec<f64>),
    /// f11: `1e6 sum_{i<k} z_i^2 + sum_{i>=k} z_i^2`, `k = ceil(n / 40)`.
    Discus(usize),
    /// f12: `sum_{i<k} z_i^2 + sum_{i>=k} 1e6 z_i^2`, `k = ceil(n / 40)`.
    BentCigar(usize),
    /// f13: `100 sqrt(sum_{i>=k} z_i^2) + sum_{i<k} z_i^2`, `k = ceil(n / 40)`.
    SharpRidge(usize),
    /// f14: `sqrt(sum |z_i|^(2 + 4 i/(n-1)))`.
    DifferentPowers(Vec<f64>),
    /// f15: Rastrigin.
    Rastrigin,
    /// f16: Weierstrass.
    Weierstrass(WeierstrassSeries),
    /// f17, f18: Schaffers F7.
    Schaffers,
    /// f19: Griewank-Rosenbrock F8F2 with `facftrue = 10`.
    GriewankRosenbrock,
    /// f21, f22: Gallagher's peaks.
    Gallagher(Peaks),
    /// f23: Katsuura.
    Katsuura(f64),
    /// f24: Lunacek bi-Rastrigin.
    Lunacek { s: f64, mu1: f64 },
}

/// Lunacek's first centre.
const MU0: f64 = 2.5;

/// The peaks of Gallagher's function in bbob-largescale: peak `i` is the sphere of
/// `c_i Lambda_i Pinv_i (t - y_i)` (`f_gallagher_permblockdiag_bbob_problem_allocate`).
#[derive(Debug)]
struct Peaks {
    /// Per peak: its centre `y_i` in rotated coordinates, at `i * n`.
    centres: Vec<f64>,
    /// Per peak: `source[j] = k` where its inverse permutation puts coordinate `k` at `j`.
    sources: Vec<usize>,
    /// Per peak: the conditioning factors `sqrt(alpha_i)^(0.5 j / (n - 1))`.
    factors: Vec<f64>,
    /// Per peak: `1 / sqrt(sqrt(sqrt(alpha_i)))`.
    scales: Vec<f64>,
    /// Per peak: `w_i`.
    heights: Vec<f64>,
}

impl Raw {
    fn value(&self, z: &[f64], ctx: &Context) -> f64 {
        let n = z.len();
        let nf = n as f64;
        match self {
            Raw::AttractiveSector(xo) => {
                let mut sum = 0.0;
                for (o, v) in xo.iter().zip(z) {
                    sum += if o * v > 0.0 {
                        100.0 * 100.0 * v * v
                    } else {
                        v * v
                    };
                }
                sum
            }
            Raw::StepEllipsoid(w) => {
                0.1 * (ctx.zhat * 1e-4).max(transform::ellipsoid(z.iter().copied(), w))
            }
            Raw::Rosenbrock => transform::rosenbrock(z.iter().copied()),
            Raw::Ellipsoid(w) => transform::ellipsoid(z.iter().copied(), w),
            Raw::Discus(k) => {
                let mut sum = 0.0;
                for v in &z[..*k] {
                    sum += v * v;
                }
                sum *= 1e6;
                for v in &z[*k..] {
                    sum += v * v;
                }
                sum
            }
            Raw::BentCigar(k) => {
                let mut sum = 0.0;
                for v in &z[..*k] {
                    sum += v * v;
                }
                for v in &z[*k..] {
                    sum += 1e6 * v * v;
                }
                sum
            }
            Raw::SharpRidge(k) => {
                let mut sum = 0.0;
                for v in &z[*k..] {
                    sum += v * v;
                }
                sum = 100.0 * sum.sqrt();
                for v in &z[..*k] {
                    sum += v * v;
                }
                sum
            }
            Raw::DifferentPowers(e) => {
                let mut sum = 0.0;
                for (v, e) in z.iter().zip(e) {
                    sum += v.abs().powf(*e);
                }
                sum.sqrt()
            }
            Raw::Rastrigin => transform::rastrigin(z.iter().copied(), n),
            Raw::Weierstrass(series) => {
                let mut g = 0.0;
                for &v in z {
                    series.add(&mut g, v);
                }
                series.finish(g, nf)
            }
            Raw::Schaffers => {
                let mut g = 0.0;
                for pair in z.windows(2) {
                    let t = pair[0] * pair[0] + pair[1] * pair[1];
                    let s = (50.0 * t.powf(0.1)).sin();
                    if t.is_infinite() && s.is_nan() {
                        return t;
                    }
                    g += t.powf(0.25) * (1.0 + s * s);
                }
                let q = g / (nf - 1.0);
                q * q
            }
            Raw::GriewankRosenbrock => {
                let mut sum = 0.0;
                for pair in z.windows(2) {
                    let c1 = pair[0] * pair[0] - pair[1];
                    let c2 = 1.0 - pair[0];
                    let t = 100.0 * c1 * c1 + c2 * c2;
                    sum += t / 4000.0 - t.cos();
                }
                10.0 + 10.0 * sum / (nf - 1.0)
            }
            Raw::Gallagher(peaks) => peaks.value(z),
            Raw::Katsuura(power) => {
                let mut product = 1.0;
                for (i, &v) in z.iter().enumerate() {
                    product *= katsuura_factor(i, v, *power);
                }
                10.0 / nf / nf * (-1.0 + product)
            }
            Raw::Lunacek { s, mu1 } => {
                let (mut y0, mut y1) = (0.0, 0.0);
                for &h in &ctx.xhat[..n] {
                    let (a, b) = (h - MU0, h - mu1);
                    y0 += a * a;
                    y1 += b * b;
                }
                let y1 = y1 * s + 1.0 * nf;
                let mut sum = nf;
                for &v in z {
                    sum -= (TWO_PI * v).cos();
                }
                sum *= 10.0;
                sum + if y0 <= y1 { y0 } else { y1 }
            }
        }
    }
}

impl Peaks {
    fn new(s: &Seeds, peaks: usize, rotation: &BlockRotation) -> (Self, Vec<f64>) {
        let n = s.n;
        let (b, c, first) = if peaks == 101 {
            (10.0, 5.0, 1000.0)
        } else {
            (9.8, 4.9, 1000.0 * 1000.0)
        };
        let conditions: Vec<f64> = (0..peaks - 1)
            .map(|i| 1000f64.powf(2.0 * i as f64 / (peaks - 2) as f64))
            .collect();
        let order = random::argsort(&random::uniform(peaks - 1, s.rseed));
        let u = random::uniform(n * peaks, s.rseed);
        let mut out = Peaks {
            centres: Vec::with_capacity(n * peaks),
            sources: Vec::with_capacity(n * peaks),
            factors: Vec::with_capacity(n * peaks),
            scales: Vec::with_capacity(peaks),
            heights: Vec::with_capacity(peaks),
        };
        let mut xopt = Vec::new();
        let mut rotated = vec![0.0; n];
        for i in 0..peaks {
            let mut y: Vec<f64> = u[i * n..(i + 1) * n].iter().map(|u| b * u - c).collect();
            if i == 0 {
                y.iter_mut().for_each(|v| *v *= 0.8);
                xopt.clone_from(&y);
            }
            rotation.apply(&y, &mut rotated);
            out.centres.extend_from_slice(&rotated);
            let alpha = if i == 0 {
                first
            } else {
                conditions[order[i - 1]]
            };
            let perm = random::argsort(&random::uniform(n, s.rseed + 1000 * i as i64));
            let mut source = vec![0; n];
            for (k, &p) in perm.iter().enumerate() {
                source[p] = k;
            }
            out.sources.extend(source);
            out.factors.extend(transform::conditioning(alpha.sqrt(), n));
            out.scales.push(1.0 / alpha.sqrt().sqrt().sqrt());
            out.heights.push(if i == 0 {
                10.0
            } else {
                1.1 + 8.0 * ((i as f64 + 1.0) - 2.0) / (peaks as f64 - 2.0)
            });
        }
        (out, xopt)
    }

    /// `10 - max_i w_i exp(-1/(2n) sphere_i(t))`.
    fn value(&self, t: &[f64]) -> f64 {
        let n = t.len();
        let factor = -1.0 / (2.0 * n as f64);
        let mut best = f64::MAX;
        for (i, (&scale, &w)) in self.scales.iter().zip(&self.heights).enumerate() {
            let at = i * n..(i + 1) * n;
            let (centre, source, lambda) = (
                &self.centres[at.clone()],
                &self.sources[at.clone()],
                &self.factors[at],
            );
            let mut sum = 0.0;
            for (&k, l) in source.iter().zip(lambda) {
                let v = scale * (l * (t[k] - centre[k]));
                sum += v * v;
            }
            let y = w * (factor * sum).exp();
            if i == 0 || best < y {
                best = y;
            }
        }
        10.0 - best
    }
}

/// A transformation chain: levels from the outermost (the first to see `x`) inwards,
/// then the raw function.
#[derive(Debug)]
struct Chain {
    vars: Vec<Var>,
    /// Each map of the value with the number of variable maps outside it.
    objs: Vec<(usize, Obj)>,
    raw: Raw,
}

impl Chain {
    fn new(raw: Raw) -> Self {
        Chain {
            vars: Vec::new(),
            objs: Vec::new(),
            raw,
        }
    }

    /// Appends a map of the variables, inside the levels so far.
    fn var(mut self, v: Var) -> Self {
        self.vars.push(v);
        self
    }

    /// Appends a map of the value, inside the levels so far.
    fn obj(mut self, o: Obj) -> Self {
        self.objs.push((self.vars.len(), o));
        self
    }

    /// Appends `P_a B P_b` in the order of evaluation: `y = x[P_a]`, then `B`, then `P_b`.
    fn rotation(self, pa: i64, b: &Arc<BlockRotation>, pb: i64, n: usize) -> Self {
        self.var(Var::Permute(swap_permutation(n, pa)))
            .var(Var::Rotate(Arc::clone(b)))
            .var(Var::Permute(swap_permutation(n, pb)))
    }

    /// The maps of the value outside `depth` variable maps, inner first, applied to `y`.
    fn finish(&self, mut y: f64, depth: usize, x: &[f64]) -> f64 {
        for &(outside, o) in self.objs.iter().rev() {
            if outside >= depth {
                continue;
            }
            y = match o {
                Obj::Times(c) => y * c,
                Obj::Oscillate => oscillate(y),
                Obj::Power(e) => y.powf(e),
                Obj::Penalize(c) => y + c * transform::penalty(x),
                Obj::Shift(fo) => y + fo,
            };
        }
        y
    }
}

impl Var {
    fn apply(&self, x: &[f64], out: &mut [f64], ctx: &mut Context) {
        match self {
            Var::Shift(o) => {
                for ((y, v), o) in out.iter_mut().zip(x).zip(o) {
                    *y = v - o;
                }
            }
            Var::Permute(p) => {
                for (y, &k) in out.iter_mut().zip(p) {
                    *y = x[k];
                }
            }
            Var::Rotate(b) => b.apply(x, out),
            Var::Scale(c) => {
                for (y, v) in out.iter_mut().zip(x) {
                    *y = c * v;
                }
            }
            Var::Condition(s) => {
                for ((y, v), s) in out.iter_mut().zip(x).zip(s) {
                    *y = s * v;
                }
            }
            Var::Oscillate => {
                for (y, &v) in out.iter_mut().zip(x) {
                    *y = oscillate(v);
                }
            }
            Var::Asymmetric(asy) => {
                for (i, (y, &v)) in out.iter_mut().zip(x).enumerate() {
                    *y = asy.apply(i, v);
                }
            }
            Var::XHat(signs) => {
                for (((y, h), v), s) in out.iter_mut().zip(&mut ctx.xhat).zip(x).zip(signs) {
                    *y = s * v;
                    *h = *y;
                }
            }
            Var::RoundStep => {
                ctx.zhat = x.first().map_or(0.0, |v| v.abs()) * x.len() as f64;
                for (y, &v) in out.iter_mut().zip(x) {
                    *y = if v.abs() > 0.5 {
                        (v + 0.5).floor()
                    } else {
                        (10.0 * v + 0.5).floor() / 10.0
                    };
                }
            }
        }
    }
}

impl Kernel for Chain {
    fn value(&self, x: &[f64]) -> f64 {
        let n = x.len().min(LARGESCALE_MAX_DIM);
        let mut a = [0.0; LARGESCALE_MAX_DIM];
        let mut b = [0.0; LARGESCALE_MAX_DIM];
        let mut ctx = Context {
            zhat: 0.0,
            xhat: [0.0; LARGESCALE_MAX_DIM],
        };
        a[..n].copy_from_slice(&x[..n]);
        let (mut cur, mut next) = (&mut a[..n], &mut b[..n]);
        for (depth, v) in self.vars.iter().enumerate() {
            v.apply(cur, next, &mut ctx);
            std::mem::swap(&mut cur, &mut next);
            // The next level receives an infinity: it returns `+inf` unevaluated.
            if cur.iter().any(|v| v.is_infinite()) {
                return self.finish(f64::INFINITY, depth + 1, x);
            }
        }
        let raw = self.raw.value(cur, &ctx);
        self.finish(raw, usize::MAX, x)
    }
}

/// `ceil(n / 40)`: the generalised discus', bent cigar's and sharp ridge's special axes.
fn special_axes(n: usize) -> usize {
    n.div_ceil(40)
}

/// Builds bbob-largescale's f6, f7, f9-f19 and f21-f24.
pub(super) fn build(function: u32, s: &Seeds) -> Built {
    let (n, fo, r) = (s.n, s.fopt(), s.rseed);
    let norm = s.norm();
    let b1 = Arc::new(BlockRotation::new(n, r + 1_000_000));
    let b2 = || Arc::new(BlockRotation::new(n, r));
    let xo = s.xopt();
    // The permutation seeds, `rseed + 2000000` to `rseed + 6000000`.
    let [p1, p2, p3, p4, p5] = [2, 3, 4, 5, 6].map(|k| r + k * 1_000_000);
    let scaled = |raw: Raw| Chain::new(raw).obj(Obj::Shift(fo)).obj(Obj::Times(norm));
    let (chain, xopt, fopt) = match function {
        6 => {
            let b2 = b2();
            let c = Chain::new(Raw::AttractiveSector(xo.clone()))
                .var(Var::Shift(xo.clone()))
                .rotation(p1, &b2, p2, n)
                .var(Var::Condition(transform::conditioning(10.0, n)))
                .rotation(p3, &b1, p4, n)
                .obj(Obj::Shift(fo))
                .obj(Obj::Power(0.9))
                .obj(Obj::Oscillate)
                .obj(Obj::Times(norm));
            (c, xo, fo)
        }
        7 => {
            let b2 = b2();
            let c = Chain::new(Raw::StepEllipsoid(transform::powers(100.0, n)))
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(1.0))
                .obj(Obj::Times(norm))
                .var(Var::Shift(xo.clone()))
                .rotation(p1, &b2, p2, n)
                .var(Var::Condition(transform::conditioning(10.0, n)))
                .var(Var::RoundStep)
                .rotation(p3, &b1, p4, n);
            (c, xo, fo)
        }
        9 => {
            let xo: Vec<f64> = xo.iter().map(|v| v * 0.75).collect();
            let c = scaled(Raw::Rosenbrock)
                .var(Var::Shift(xo.clone()))
                .rotation(p1, &b2(), p2, n)
                .var(Var::Scale(s.rosenbrock_scale()))
                .var(Var::Shift(vec![-1.0; n]));
            (c, xo, fo)
        }
        10 | 11 | 14 => {
            let raw = match function {
                10 => Raw::Ellipsoid(transform::powers(1e6, n)),
                11 => Raw::Discus(special_axes(n)),
                _ => Raw::DifferentPowers(
                    (0..n)
                        .map(|i| 2.0 + 4.0 * i as f64 / (n as f64 - 1.0))
                        .collect(),
                ),
            };
            let c = scaled(raw)
                .var(Var::Shift(xo.clone()))
                .rotation(p1, &b1, p2, n);
            let c = if function == 14 {
                c
            } else {
                c.var(Var::Oscillate)
            };
            (c, xo, fo)
        }
        12 => {
            let xo = s.xopt_at(r + 1_000_000);
            let c = scaled(Raw::BentCigar(special_axes(n)))
                .var(Var::Shift(xo.clone()))
                .rotation(p1, &b1, p2, n)
                .var(Var::Asymmetric(Asymmetry::new(0.5, n)))
                .rotation(p1, &b1, p2, n);
            (c, xo, fo)
        }
        13 => {
            let c = scaled(Raw::SharpRidge(special_axes(n)))
                .var(Var::Shift(xo.clone()))
                .rotation(p4, &b2(), p5, n)
                .var(Var::Condition(transform::conditioning(10.0, n)))
                .rotation(p2, &b1, p3, n);
            (c, xo, fo)
        }
        15 => {
            let c = scaled(Raw::Rastrigin)
                .var(Var::Shift(xo.clone()))
                .rotation(p2, &b1, p3, n)
                .var(Var::Oscillate)
                .var(Var::Asymmetric(Asymmetry::new(0.2, n)))
                .rotation(p4, &b2(), p5, n)
                .var(Var::Condition(transform::conditioning(10.0, n)))
                .rotation(p2, &b1, p3, n);
            (c, xo, fo)
        }
        16 => {
            let c = Chain::new(Raw::Weierstrass(WeierstrassSeries::new()))
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(10.0 / n as f64))
                .var(Var::Shift(xo.clone()))
                .rotation(p4, &b1, p5, n)
                .var(Var::Oscillate)
                .rotation(p2, &b2(), p3, n)
                .var(Var::Condition(transform::conditioning(1.0 / 100.0, n)))
                .rotation(p4, &b1, p5, n);
            (c, xo, fo)
        }
        17 | 18 => {
            let cond = if function == 17 { 10.0 } else { 1000.0 };
            let c = Chain::new(Raw::Schaffers)
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(10.0))
                .var(Var::Shift(xo.clone()))
                .rotation(p4, &b1, p5, n)
                .var(Var::Asymmetric(Asymmetry::new(0.5, n)))
                .rotation(p2, &b2(), p3, n)
                .var(Var::Condition(transform::conditioning(cond, n)));
            (c, xo, fo)
        }
        19 => {
            let b = b2();
            let c = s.rosenbrock_scale();
            let p = swap_permutation(n, p1);
            let mut xopt = vec![0.0; n];
            for (&k, sum) in p.iter().zip(b.column_sums()) {
                xopt[k] = sum / (2.0 * c);
            }
            let chain = Chain::new(Raw::GriewankRosenbrock)
                .obj(Obj::Shift(fo))
                .rotation(p1, &b, p2, n)
                .var(Var::Scale(c))
                .var(Var::Shift(vec![-0.5; n]));
            (chain, xopt, fo)
        }
        21 | 22 => {
            let b = b2();
            let (peaks, xopt) = Peaks::new(s, if function == 21 { 101 } else { 21 }, &b);
            let chain = Chain::new(Raw::Gallagher(peaks))
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(1.0))
                .obj(Obj::Power(2.0))
                .obj(Obj::Oscillate)
                .var(Var::Rotate(b));
            let best = chain.value(&xopt);
            (chain, xopt, best)
        }
        23 => {
            let c = Chain::new(Raw::Katsuura(10.0 / (n as f64).powf(1.2)))
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(1.0))
                .var(Var::Shift(xo.clone()))
                .rotation(p2, &b2(), p3, n)
                .var(Var::Condition(transform::conditioning(100.0, n)))
                .rotation(p4, &b1, p5, n);
            (c, xo, fo)
        }
        _ => {
            let signs: Vec<f64> = random::gaussian(n, r)
                .iter()
                .map(|&g| if g < 0.0 { -1.0 } else { 1.0 })
                .collect();
            let xopt = signs.iter().map(|sg| 0.5 * MU0 * sg).collect();
            let cs = 1.0 - 0.5 / ((n as f64 + 20.0).sqrt() - 4.1);
            let mu1 = -((MU0 * MU0 - 1.0) / cs).sqrt();
            let c = Chain::new(Raw::Lunacek { s: cs, mu1 })
                .obj(Obj::Shift(fo))
                .obj(Obj::Penalize(1e4))
                .obj(Obj::Times(norm))
                .var(Var::XHat(signs.iter().map(|sg| 2.0 * sg).collect()))
                .var(Var::Shift(vec![MU0; n]))
                .rotation(p2, &b2(), p3, n)
                .var(Var::Condition(transform::conditioning(100.0, n)))
                .rotation(p4, &b1, p5, n);
            (c, xopt, fo)
        }
    };
    Built::new(chain, xopt, fopt)
}
