//! What every BBOB function is built from: its seeds, and the kernel interface.

use super::matrix::Matrix;
use super::random;
use super::suite::Suite;

/// One BBOB function's precomputed evaluation, `fopt` and penalties included.
pub(super) trait Kernel: std::fmt::Debug + Send + Sync {
    /// `f(x)` for a finite `x` of the right length.
    fn value(&self, x: &[f64]) -> f64;
}

/// A function as built: its kernel and what COCO reports as its best parameter and value.
#[derive(Debug)]
pub(super) struct Built {
    pub(super) kernel: Box<dyn Kernel>,
    pub(super) xopt: Vec<f64>,
    pub(super) fopt: f64,
}

impl Built {
    /// A kernel with COCO's best parameter and value (mostly `compute_fopt`).
    pub(super) fn new(kernel: impl Kernel + 'static, xopt: Vec<f64>, fopt: f64) -> Self {
        Built {
            kernel: Box::new(kernel),
            xopt,
            fopt,
        }
    }
}

/// The randomness of one (function, dimension, instance), as COCO derives it (BBOB.md §2),
/// and what the suite changes in the functions built from it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Seeds {
    /// `n`, the dimension.
    pub(super) n: usize,
    /// `rseed = f + 10000 instance` (f4 uses 3's, f18 17's).
    pub(super) rseed: i64,
    /// The suite the function belongs to.
    pub(super) suite: Suite,
    function: u32,
    instance: u32,
}

impl Seeds {
    pub(super) fn new(function: u32, n: usize, instance: u32, suite: Suite) -> Self {
        Seeds {
            n,
            rseed: random::seed(function, instance),
            suite,
            function,
            instance,
        }
    }

    /// `compute_xopt(rseed)`: bbob2009's in `[-4, 4]`, or SBOX-COST's in `[-5, 5]` for
    /// bbob-boxed.
    pub(super) fn xopt(&self) -> Vec<f64> {
        self.xopt_at(self.rseed)
    }

    /// `compute_xopt(seed)` of the suite (f12 draws from `rseed + 1000000`).
    pub(super) fn xopt_at(&self, seed: i64) -> Vec<f64> {
        match self.suite {
            Suite::Boxed => random::xopt_boxed(self.n, seed),
            Suite::Bbob | Suite::LargeScale | Suite::Noisy => random::xopt(self.n, seed),
        }
    }

    /// The factor bbob-largescale multiplies the raw values by (`transform_obj_norm_by_dim`):
    /// `min(1, 40 / n)`; 1 in the other suites (a product by 1 changes no value).
    pub(super) fn norm(&self) -> f64 {
        match self.suite {
            Suite::LargeScale => (40.0 / self.n as f64).min(1.0),
            Suite::Bbob | Suite::Boxed | Suite::Noisy => 1.0,
        }
    }

    /// The factor of the boundary penalty a bbob function adds itself: `bbob` says
    /// `bbob_factor` (f7, f17, f21), bbob-noisy adds none (its noise layer penalises
    /// instead, `suite_bbob_noisy.c`: `penalty_scale = 0`).
    pub(super) fn penalty_factor(&self, bbob_factor: f64) -> f64 {
        match self.suite {
            Suite::Noisy => 0.0,
            Suite::Bbob | Suite::Boxed | Suite::LargeScale => bbob_factor,
        }
    }

    /// `compute_fopt(f, instance)`.
    pub(super) fn fopt(&self) -> f64 {
        random::fopt(self.function, self.instance)
    }

    /// "R": `rotation(rseed + 1000000)`.
    pub(super) fn r(&self) -> Matrix {
        random::rotation(self.n, self.rseed + 1_000_000)
    }

    /// "Q": `rotation(rseed)`.
    pub(super) fn q(&self) -> Matrix {
        random::rotation(self.n, self.rseed)
    }

    /// `c = max(1, sqrt(n) / 8)`, Rosenbrock's scale; bbob-largescale takes the block
    /// size `min(n, 40)` for `n`, so that `c = 1` there.
    pub(super) fn rosenbrock_scale(&self) -> f64 {
        let n = match self.suite {
            Suite::LargeScale => self.n.min(super::blocks::MAX_BLOCK),
            Suite::Bbob | Suite::Boxed | Suite::Noisy => self.n,
        };
        ((n as f64).sqrt() / 8.0).max(1.0)
    }
}
