//! COCO's own generator (`coco_random.c`): the lagged Fibonacci sequence that the suites
//! after bbob2009 draw from (bbob-constrained's constraints; `bbob2009_unif` is
//! [`random`](super::random)'s).

/// The short lag of the sequence.
const SHORT_LAG: usize = 273;
/// The long lag, and the number of values kept.
const LONG_LAG: usize = 607;

/// COCO's `coco_random_state_t`: an additive lagged Fibonacci generator of uniform
/// deviates in `[0, 1)`, `x_i = (x_{i-607} + x_{i-273}) mod 1`, seeded by Knuth's
/// multiplicative sequence (TAOCP), and Box-Muller normal deviates drawn from it.
///
/// ```
/// use optbench_problems::bbob::CocoRandom;
/// let mut r = CocoRandom::new(1);
/// let u = r.uniform();
/// assert!((0.0..1.0).contains(&u));
/// assert_eq!(CocoRandom::new(1).uniform(), u);
/// ```
#[derive(Debug, Clone)]
pub struct CocoRandom {
    x: [f64; LONG_LAG],
    index: usize,
}

impl CocoRandom {
    /// `coco_random_new(seed)`: the state filled with `seed_i / (2^32 - 1)` for
    /// `seed_{i+1} = 1812433253 (seed_i ^ (seed_i >> 30)) + i + 1` (mod `2^32`); the first
    /// deviate is the 13th of them (COCO starts at index 12, before any generation).
    pub fn new(seed: u32) -> Self {
        let mut x = [0.0; LONG_LAG];
        let mut s = seed;
        let scale = ((1_u64 << 32) - 1) as f64;
        for (i, v) in x.iter_mut().enumerate() {
            *v = f64::from(s) / scale;
            s = 1_812_433_253_u32
                .wrapping_mul(s ^ (s >> 30))
                .wrapping_add(i as u32 + 1);
        }
        CocoRandom { x, index: 12 }
    }

    /// The next state of all 607 values (`coco_random_generate`).
    fn generate(&mut self) {
        for i in 0..LONG_LAG {
            let lagged = if i < SHORT_LAG {
                self.x[i + (LONG_LAG - SHORT_LAG)]
            } else {
                self.x[i - SHORT_LAG]
            };
            let t = self.x[i] + lagged;
            self.x[i] = if t >= 1.0 { t - 1.0 } else { t };
        }
        self.index = 0;
    }

    /// The next uniform deviate in `[0, 1)` (`coco_random_uniform`).
    pub fn uniform(&mut self) -> f64 {
        if self.index >= LONG_LAG {
            self.generate();
        }
        let u = self.x[self.index];
        self.index += 1;
        u
    }

    /// The next standard normal deviate (`coco_random_normal`, polar form):
    /// `sqrt(-2 ln u1) cos(2 pi u2)` from the next two uniform deviates.
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}
