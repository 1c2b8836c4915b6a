//! COCO's instance randomness (BBOB.md §2): the legacy `bbob2009` uniform and normal
//! generators, and the rotations, optimum locations and optimal values drawn from them.
//!
//! Everything is a pure function of a seed: there is no generator state between calls.
//! The integer part is exact on every platform; the normal deviates and rotations use
//! `ln`, `cos` and `sqrt` from the platform's libm (glibc on Linux, as COCO does).

use super::matrix::Matrix;

/// The Park-Miller modulus `2^31 - 1`.
const MODULUS: i64 = 2_147_483_647;

/// One step of the Park-Miller "minimal standard" generator (Schrage's method).
fn park_miller(a: i64) -> i64 {
    let t = a / 127_773;
    let next = 16_807 * (a - t * 127_773) - 2_836 * t;
    if next < 0 { next + MODULUS } else { next }
}

/// `n` uniform deviates in `(0, 1)` from COCO's `bbob2009_unif`: Park-Miller with a
/// 32-slot Bays-Durham shuffle, warmed up by 40 steps; a 0 becomes `1e-99`.
///
/// The seed is used as `|seed|`, and as 1 when that is 0. COCO's seeds
/// (`function + 10000 instance`, plus offsets) stay below `2^31 - 1`, where this is the
/// plain minimal-standard sequence; a larger `|seed|` is reduced modulo `2^31 - 1` (COCO's
/// C code has no defined result there).
///
/// ```
/// use optbench_problems::bbob::random::uniform;
/// let u = uniform(3, 1);
/// assert_eq!(u.len(), 3);
/// assert!(u.iter().all(|&v| v > 0.0 && v < 1.0));
/// ```
pub fn uniform(n: usize, seed: i64) -> Vec<f64> {
    let mut u = Uniforms::new(seed);
    (0..n).map(|_| u.draw()).collect()
}

/// The deviates of `bbob2009_unif(., seed)`, one at a time, without allocating.
#[derive(Debug, Clone)]
pub(super) struct Uniforms {
    a: i64,
    r: i64,
    table: [i64; 32],
}

impl Uniforms {
    /// The generator of [`uniform`]`(., seed)`, warmed up.
    pub(super) fn new(seed: i64) -> Self {
        let mut a = seed.saturating_abs() % MODULUS;
        if a < 1 {
            a = 1;
        }
        let mut table = [0_i64; 32];
        for i in (0..40).rev() {
            a = park_miller(a);
            if i < 32 {
                table[i] = a;
            }
        }
        Uniforms {
            a,
            r: table[0],
            table,
        }
    }

    /// The next deviate.
    pub(super) fn draw(&mut self) -> f64 {
        self.a = park_miller(self.a);
        let j = (self.r / 67_108_865) as usize;
        self.r = self.table[j];
        self.table[j] = self.a;
        let u = self.r as f64 / 2.147_483_647e9;
        if u == 0.0 { 1e-99 } else { u }
    }
}

/// `n` standard normal deviates from COCO's `bbob2009_gauss`: Box-Muller on
/// `uniform(2n, seed)`, the `i`-th from uniforms `i` and `n + i`; a 0 becomes `1e-99`.
///
/// ```
/// use optbench_problems::bbob::random::gaussian;
/// assert_eq!(gaussian(4, 7).len(), 4);
/// ```
pub fn gaussian(n: usize, seed: i64) -> Vec<f64> {
    let u = uniform(2 * n, seed);
    let (radii, angles) = u.split_at(n);
    radii
        .iter()
        .zip(angles)
        .map(|(&r, &a)| box_muller(r, a))
        .collect()
}

/// `gaussian(1, seed)[0]`, without allocating.
pub(super) fn first_gaussian(seed: i64) -> f64 {
    let mut u = Uniforms::new(seed);
    let r = u.draw();
    box_muller(r, u.draw())
}

/// COCO's Box-Muller step: `sqrt(-2 ln r) cos(2 pi a)`, a 0 replaced by `1e-99`.
fn box_muller(r: f64, a: f64) -> f64 {
    let g = (-2.0 * r.ln()).sqrt() * (2.0 * std::f64::consts::PI * a).cos();
    if g == 0.0 { 1e-99 } else { g }
}

/// COCO's random rotation (`bbob2009_compute_rotation`): the `dim * dim` normal deviates
/// of `gaussian(dim * dim, seed)` filled in column by column, then orthonormalised by
/// modified Gram-Schmidt over the columns, in order.
///
/// ```
/// use optbench_problems::bbob::random::rotation;
/// let r = rotation(3, 10_002);
/// let norm: f64 = r.row(0).iter().map(|v| v * v).sum();
/// assert!((norm - 1.0).abs() < 1e-12);
/// ```
pub fn rotation(dim: usize, seed: i64) -> Matrix {
    let g = gaussian(dim * dim, seed);
    // Column-major draw: element (i, j) is deviate j * dim + i.
    let mut b = Matrix::from_fn(dim, |i, j| g[j * dim + i]);
    for i in 0..dim {
        for j in 0..i {
            let mut p = 0.0;
            for k in 0..dim {
                p += b.get(k, i) * b.get(k, j);
            }
            for k in 0..dim {
                let v = b.get(k, i) - p * b.get(k, j);
                b.set(k, i, v);
            }
        }
        let mut p = 0.0;
        for k in 0..dim {
            p += b.get(k, i) * b.get(k, i);
        }
        let norm = p.sqrt();
        for k in 0..dim {
            let v = b.get(k, i) / norm;
            b.set(k, i, v);
        }
    }
    b
}

/// COCO's optimum location (`bbob2009_compute_xopt`): `8 floor(1e4 u_i) / 1e4 - 4` for
/// `u = uniform(dim, seed)`, so on a 1e-4 grid in `[-4, 4]`; an exact 0 becomes `-1e-5`.
///
/// ```
/// use optbench_problems::bbob::random::xopt;
/// assert!(xopt(5, 1).iter().all(|v| v.abs() <= 4.0));
/// ```
pub fn xopt(dim: usize, seed: i64) -> Vec<f64> {
    grid_point(dim, seed, 8.0, 4.0)
}

/// bbob-boxed's optimum location (`sbox_cost_compute_xopt`): `10 floor(1e4 u_i) / 1e4 - 5`
/// for `u = uniform(dim, seed)`, on a 1e-4 grid in `[-5, 5]`; an exact 0 becomes `-1e-5`.
///
/// ```
/// use optbench_problems::bbob::random::{uniform, xopt_boxed};
/// let u = uniform(3, 7);
/// assert_eq!(xopt_boxed(3, 7)[0], 10.0 * (1e4 * u[0]).floor() / 1e4 - 5.0);
/// ```
pub fn xopt_boxed(dim: usize, seed: i64) -> Vec<f64> {
    grid_point(dim, seed, 10.0, 5.0)
}

/// `width floor(1e4 u_i) / 1e4 - half` for `u = uniform(dim, seed)`, 0 replaced by `-1e-5`.
fn grid_point(dim: usize, seed: i64, width: f64, half: f64) -> Vec<f64> {
    uniform(dim, seed)
        .into_iter()
        .map(|u| {
            let x = width * (1e4 * u).floor() / 1e4 - half;
            if x == 0.0 { -1e-5 } else { x }
        })
        .collect()
}

/// The seed COCO derives from (function, instance): `function + 10000 instance`, with
/// function 4 using 3's and 18 using 17's (they share their instances).
pub fn seed(function: u32, instance: u32) -> i64 {
    let f = match function {
        4 => 3,
        18 => 17,
        f => f,
    };
    i64::from(f) + 10_000 * i64::from(instance)
}

/// COCO's optimal value (`bbob2009_compute_fopt`): `round(100 g1 / g2) / 100` from two
/// normal deviates (seeds [`seed`] and `seed + 1`), clamped to `[-1000, 1000]`.
///
/// ```
/// use optbench_problems::bbob::random::fopt;
/// assert_eq!(fopt(1, 1), 79.48);
/// assert_eq!(fopt(4, 1), fopt(3, 1));
/// ```
pub fn fopt(function: u32, instance: u32) -> f64 {
    let r = seed(function, instance);
    let g1 = gaussian(1, r)[0];
    let g2 = gaussian(1, r + 1)[0];
    let rounded = (10_000.0 * g1 / g2 + 0.5).floor() / 100.0;
    rounded.clamp(-1000.0, 1000.0)
}

/// The indices that sort `v` ascending (COCO sorts indices by their deviates with `qsort`;
/// the deviates of one draw are distinct, so the order is the same).
pub(super) fn argsort(v: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    idx
}
