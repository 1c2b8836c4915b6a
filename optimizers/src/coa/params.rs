//! The parameters of COA, their presets and their checks.

use super::Coa;
use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which reading of COA runs (COA.md §2 and §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// Rajabioun's MATLAB script (COA.md §2): no egg killing, migration
    /// `x + M U^D ⊙ (goal - x)` without a deviation angle.
    #[default]
    Original,
    /// The paper's text (COA.md §3): after evaluation the worst `kill_frac` of all eggs
    /// are killed (removed before the population cap), and each migration displacement is
    /// rotated by `φ ~ U(-omega, omega)` in one uniformly drawn pair of coordinates (the
    /// S9 reading of the 2-D deviation angle; no rotation when `D = 1`).
    PaperText,
}

/// How many eggs a cuckoo lays each iteration (COA.md §6, "Egg count").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum EggCount {
    /// S1: `floor((eggs_max - eggs_min) U + eggs_min)`, an integer in
    /// `eggs_min..=eggs_max - 1` (`eggs_max` is never reached).
    #[default]
    MatlabFloor,
    /// S8: uniform on `eggs_min..=eggs_max`.
    Inclusive,
}

/// When the population is cut to `n_max` (COA.md §2(f), §6 "Population cap").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CapPolicy {
    /// S1: only when the population at the start of the iteration exceeds `n_max`; the
    /// `n_max` best of centres and eggs survive. Otherwise only the eggs survive (the
    /// centres are dropped), so the population alternates `n_max`, `Σ eggs`, `n_max`, ...
    #[default]
    WhenStartExceeds,
    /// S8: every iteration the `n_max` best of centres and eggs survive.
    EveryIteration,
}

/// The "randomised form of the best" that overwrites the second-to-last centre after
/// migration (COA.md §2(k), §6 "Elitism"). The last centre is always the global best.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ElitePolicy {
    /// S1: `clip(U^D ⊙ gbest)`, a random point of the box between the origin and the best:
    /// it contracts toward 0 and favours optima at the origin (the bias COA.md §2 warns of).
    #[default]
    ScaledByU,
    /// S7, made scale-free: `clip(gbest_j + (2U - 1) (hi_j - lo_j) / 10)`. On the box
    /// `[-5, 5]` of S7's tests this is its `gbest + U(-1, 1)^D`.
    Perturb,
    /// No randomised elite: only the global best is re-inserted.
    None,
}

/// Parameters of the Cuckoo Optimization Algorithm; the defaults are those of
/// Rajabioun's original script (S1, COA.md §4 column "S1 default").
///
/// See [`CoaParams::paper`] and [`CoaParams::paper_text`] for the presets.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CoaParams {
    /// Initial number of cuckoos (`numCuckooS`), >= 1. Default 5.
    ///
    /// Counts are bounded by [`MAX_POINTS_PER_ASK`], and so is `n_max × eggs_max`, the
    /// eggs of one iteration (one ask).
    pub n_init: usize,
    /// Population cap (`maxNumOfCuckoos`), >= `n_init`. Default 10.
    pub n_max: usize,
    /// Lower egg limit (`minNumberOfEggs`), >= 1. Default 2.
    pub eggs_min: usize,
    /// Upper egg limit (`maxNumberOfEggs`), > `eggs_min`. Default 4.
    pub eggs_max: usize,
    /// Iterations (`maxIter`), >= 1; one iteration is one ask. Default none: the run
    /// goes on until the framework's budget ends it (the script's default is 100; the
    /// presets `paper` and `paper_text` set the paper's 400).
    pub max_iter: Option<u64>,
    /// Run `max_iter + 1` iterations, as the script's `while it <= maxIter` does.
    /// Default false.
    pub matlab_extra_iteration: bool,
    /// Egg-laying radius coefficient α (`radiusCoeff`), finite and > 0. Default 5.
    pub radius_coeff: f64,
    /// Migration step multiplier M (`motionCoeff`), finite and > 0. Default 9.
    pub motion_coeff: f64,
    /// Number of k-means clusters K (`knnClusterNum`), >= 1 (clamped to the number of
    /// survivors). Default 1.
    pub n_clusters: usize,
    /// Variance stop (`cuckooPopVariance`): the run ends when the summed per-coordinate
    /// sample variance of the survivors falls below it; finite and >= 0 (0 disables).
    /// Default 1e-13.
    pub var_tol: f64,
    /// Accuracy stop: the run ends when an iteration's best cost is <= this value;
    /// finite if given. Default none (the script's `-inf`: run every iteration).
    pub accuracy: Option<f64>,
    /// Egg-count rule. Default `matlab_floor`.
    pub egg_count: EggCount,
    /// Population-cap policy. Default `when_start_exceeds`.
    pub cap: CapPolicy,
    /// Randomised-elite rule. Default `scaled_by_u`.
    pub elite: ElitePolicy,
    /// Remove exact duplicates among one cuckoo's eggs, keeping the first (S1's "each
    /// egg can only go to one nest"). Default true.
    pub dedup_eggs: bool,
    /// Algorithm reading. Default `original`.
    pub variant: Variant,
    /// `paper_text` only: fraction of all eggs killed each iteration, the worst ones
    /// (`floor(kill_frac × eggs)` of them), in `[0, 1)`. Default 0.1 (the paper's "usually 10 %").
    pub kill_frac: f64,
    /// `paper_text` only: maximum deviation angle ω in radians, in `[0, π]`.
    /// Default π/6 (the paper's "enough").
    pub omega: f64,
}

impl Default for CoaParams {
    fn default() -> Self {
        CoaParams {
            n_init: 5,
            n_max: 10,
            eggs_min: 2,
            eggs_max: 4,
            max_iter: None,
            matlab_extra_iteration: false,
            radius_coeff: 5.0,
            motion_coeff: 9.0,
            n_clusters: 1,
            var_tol: 1e-13,
            accuracy: None,
            egg_count: EggCount::MatlabFloor,
            cap: CapPolicy::WhenStartExceeds,
            elite: ElitePolicy::ScaledByU,
            dedup_eggs: true,
            variant: Variant::Original,
            kill_frac: 0.1,
            omega: PI / 6.0,
        }
    }
}

impl CoaParams {
    /// Preset `paper`: PAPER.md Table 2 on the original semantics (5 initial and 10
    /// maximum cuckoos, eggs 10 to 15, radius coefficient 0.5, 400 iterations); everything
    /// else at the script's defaults (COA.md §4, "most likely mapping").
    pub fn paper() -> Self {
        CoaParams {
            eggs_min: 10,
            eggs_max: 15,
            max_iter: Some(400),
            radius_coeff: 0.5,
            ..CoaParams::default()
        }
    }

    /// Preset `paper_text`: Table 2 on the paper's text (COA.md §3): egg killing (10 %),
    /// deviation angle (π/6) and the population cap applied every iteration.
    pub fn paper_text() -> Self {
        CoaParams {
            variant: Variant::PaperText,
            cap: CapPolicy::EveryIteration,
            ..CoaParams::paper()
        }
    }

    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<Coa> {
        let p = &self;
        count("n_init", p.n_init, 1, MAX_POINTS_PER_ASK)?;
        count("n_max", p.n_max, p.n_init, MAX_POINTS_PER_ASK)
            .map_err(|_| Error::param("n_max", p.n_max, &within("n_init", p.n_init)))?;
        count("eggs_min", p.eggs_min, 1, MAX_POINTS_PER_ASK)?;
        if p.eggs_max <= p.eggs_min || p.eggs_max > MAX_POINTS_PER_ASK {
            return Err(Error::param(
                "eggs_max",
                p.eggs_max,
                &format!(
                    "an integer > eggs_min ({}) and <= {MAX_POINTS_PER_ASK}",
                    p.eggs_min
                ),
            ));
        }
        // One iteration lays up to n_max × eggs_max eggs: they are one ask.
        if p.n_max.saturating_mul(p.eggs_max) > MAX_POINTS_PER_ASK {
            return Err(Error::param(
                "eggs_max",
                p.eggs_max,
                &format!(
                    "n_max × eggs_max (the eggs of one iteration) at most \
                     {MAX_POINTS_PER_ASK}; with n_max = {} that is eggs_max <= {}",
                    p.n_max,
                    MAX_POINTS_PER_ASK / p.n_max
                ),
            ));
        }
        if p.max_iter == Some(0) {
            return Err(Error::param("max_iter", 0, "an integer >= 1, or absent"));
        }
        positive("radius_coeff", p.radius_coeff)?;
        positive("motion_coeff", p.motion_coeff)?;
        if p.n_clusters == 0 {
            return Err(Error::param("n_clusters", p.n_clusters, "an integer >= 1"));
        }
        if !(p.var_tol.is_finite() && p.var_tol >= 0.0) {
            return Err(Error::param("var_tol", p.var_tol, "a finite number >= 0"));
        }
        if let Some(a) = p.accuracy.filter(|a| !a.is_finite()) {
            return Err(Error::param("accuracy", a, "a finite number, or absent"));
        }
        if !(0.0..1.0).contains(&p.kill_frac) {
            return Err(Error::param("kill_frac", p.kill_frac, "a number in [0, 1)"));
        }
        if !(0.0..=PI).contains(&p.omega) {
            return Err(Error::param(
                "omega",
                p.omega,
                "an angle in [0, pi] radians",
            ));
        }
        Ok(Coa { params: self })
    }
}

impl crate::builtin::Builtin for CoaParams {
    type Optimizer = Coa;
    const ID: &'static str = "coa";
    const SUMMARY: &'static str = "Cuckoo Optimization Algorithm, Rajabioun's original script (COA.md §2)";

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("paper", Self::paper()),
            ("paper_text", Self::paper_text()),
        ]
    }

    fn build(self) -> Result<Coa> {
        self.check()
    }
}

/// "an integer from `min` (the value of `key`) to the maximum".
fn within(key: &str, min: usize) -> String {
    format!("an integer from {key} ({min}) to {MAX_POINTS_PER_ASK}")
}

fn positive(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::param(key, v, "a finite number > 0"))
    }
}
