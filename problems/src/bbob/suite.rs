//! The COCO suites made of the bbob functions in a continuous box: what each changes in
//! the functions, its problem ids and its dimensions.

use super::{LARGESCALE_MAX_DIM, MAX_DIM};

/// A COCO suite whose problems are one of the 24 bbob functions in a continuous box
/// (COCO-SUITES.md; `suite_bbob.c`, `suite_sbox_cost.c`, `suite_largescale.c`).
///
/// ```
/// use optbench_problems::bbob::Suite;
/// assert_eq!(Suite::Boxed.name(), "bbob-boxed");
/// assert_eq!(Suite::LargeScale.id(3, 640, 1), "bbob_f003_i01_d0640");
/// assert_eq!(Suite::Noisy.id(101, 5, 1), "bbob_noisy_f101_i01_d05");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Suite {
    /// `bbob`, the noiseless suite: optima in `[-4, 4]^d`, functions defined (and
    /// penalised) outside the box.
    Bbob,
    /// `bbob-boxed` (SBOX-COST): optima drawn in the whole box `[-5, 5]^d`
    /// (`sbox_cost_compute_xopt`), and `+inf` outside the box
    /// (`transform_vars_enforce_box`); otherwise bbob's functions.
    Boxed,
    /// `bbob-largescale`: the rotations are permuted block-diagonal (blocks of at most 40,
    /// permutations by `d` truncated uniform swaps within `d / 3`), and most functions are
    /// multiplied by `min(1, 40 / d)` (`suite_largescale.c`).
    LargeScale,
    /// `bbob-noisy`: functions 101-130, eight of bbob's functions (some with other
    /// constants: no penalty, conditioning `1e4`) under three noise models
    /// ([`NoisyProblem`](super::NoisyProblem); `suite_bbob_noisy.c`). Its problems are
    /// built by `NoisyProblem`, not by `BbobProblem::in_suite`.
    Noisy,
}

impl Suite {
    /// Every suite, in COCO's naming order.
    pub const ALL: [Suite; 4] = [Suite::Bbob, Suite::Boxed, Suite::LargeScale, Suite::Noisy];

    /// COCO's name of the suite (also the registry id of its problems).
    pub fn name(self) -> &'static str {
        match self {
            Suite::Bbob => "bbob",
            Suite::Boxed => "bbob-boxed",
            Suite::LargeScale => "bbob-largescale",
            Suite::Noisy => "bbob-noisy",
        }
    }

    /// COCO's dimensions of the suite (its default `dimensions`).
    pub fn dimensions(self) -> &'static [usize] {
        match self {
            Suite::Bbob | Suite::Boxed | Suite::Noisy => &[2, 3, 5, 10, 20, 40],
            Suite::LargeScale => &[20, 40, 80, 160, 320, 640],
        }
    }

    /// The largest dimension a problem of the suite may have here.
    pub fn max_dim(self) -> usize {
        match self {
            Suite::Bbob | Suite::Boxed | Suite::Noisy => MAX_DIM,
            Suite::LargeScale => LARGESCALE_MAX_DIM,
        }
    }

    /// COCO's problem id: `bbob_f001_i01_d05`, `bbob-boxed_f001_i01_d05`, with four
    /// dimension digits in bbob-largescale, `bbob_f001_i01_d0020`, and in bbob-noisy
    /// `bbob_noisy_f101_i01_d05`.
    pub fn id(self, function: u32, dim: usize, instance: u32) -> String {
        match self {
            Suite::Bbob => format!("bbob_f{function:03}_i{instance:02}_d{dim:02}"),
            Suite::Boxed => format!("bbob-boxed_f{function:03}_i{instance:02}_d{dim:02}"),
            Suite::LargeScale => format!("bbob_f{function:03}_i{instance:02}_d{dim:04}"),
            Suite::Noisy => format!("bbob_noisy_f{function}_i{instance:02}_d{dim:02}"),
        }
    }
}
