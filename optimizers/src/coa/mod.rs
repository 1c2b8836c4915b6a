//! The Cuckoo Optimization Algorithm (R. Rajabioun, "Cuckoo Optimization Algorithm",
//! Applied Soft Computing 11 (2011) 5508-5518), specified by `COA.md`.
//!
//! The default semantics are those of Rajabioun's own MATLAB script (COA.md §2, source
//! S1), with its defaults ([`CoaParams::default`]); the paper's text (COA.md §3) and the
//! alternatives of COA.md §6 are options ([`Variant`], [`EggCount`], [`CapPolicy`],
//! [`ElitePolicy`], `n_clusters`, ...).
//!
//! # One iteration = one ask/tell
//! The script minimises by maximising `-cost`; here costs are minimised directly and the
//! order of every step is kept:
//!
//! | step | rule (COA.md §2) |
//! |---|---|
//! | (a) | each centre draws `n_i` eggs ([`EggCount`]) |
//! | (b) | `ELR_ij = α n_i / Σ n (hi_j - lo_j)` |
//! | (c) | radius-and-angle placement, `|offset_j| <= sqrt(2) ELR_ij`, then clip |
//! | (d) | exact duplicates among one centre's eggs removed (`dedup_eggs`) |
//! | ask | the centres whose cost is unknown, each followed by its eggs |
//! | (e) | tell: the costs |
//! | (f) | pool `c_1, eggs_1, ...` sorted (stable); survivors by [`CapPolicy`] |
//! | (g) | global best updated (strictly better only) |
//! | (h) | stop if the survivors' summed variance < `var_tol` (or best <= `accuracy`) |
//! | (i) | k-means (k-means++ seeding) on the survivors; goal = best of best-mean cluster |
//! | (j) | migration `clip(x + M U^D ⊙ (goal - x))` of every survivor |
//! | (k) | last centre := global best; the one before := randomised elite ([`ElitePolicy`]) |
//!
//! # What each ask contains, and what it costs
//! The script re-evaluates every centre each iteration (plus 4 redundant evaluations);
//! here a point whose cost is known is never asked again. Iteration 1 asks for the
//! `n_init` initial centres and their eggs. Iteration `t > 1` asks for the eggs plus the
//! centres that are new points: migrated survivors that moved and the randomised elite.
//! The global best (last slot) and the goal (it does not move) are not asked, nor is a
//! migrated point that clipping returned exactly to where it was. So an iteration
//! starting from `N` centres costs `Σ n_i + N - (number of known centres)` evaluations:
//! at most `Σ n_i + N - 1` after the first iteration (the global best is always known;
//! the goal is too unless an elite slot overwrote it), usually `Σ n_i + N - 2`, where the
//! script spends `Σ n_i + N + 4`. With the `paper` preset the population alternates 5,
//! 50-70, 10, 100-140, 10, ... (COA.md §5) and a 400-iteration run on a 6-D problem
//! costs about 842 evaluations per iteration (336,800 in all; measured over 5 seeds).
//!
//! # Assumptions where the script is silent or cannot be followed
//! - Bounds are per coordinate; the radius uses each coordinate's width (COA.md §6).
//! - `n_clusters` is clamped to the number of survivors (MATLAB's `kmeans` would fail).
//! - With a single survivor the variance test is skipped and only the global best is
//!   re-inserted (the script would index slot 0).
//! - NaN costs are treated as `+inf`; ties keep the earlier point (MATLAB's stable sort).

mod eggs;
mod params;
mod run;

pub use params::{CapPolicy, CoaParams, EggCount, ElitePolicy, Variant};
pub use run::CoaRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Optimizer, Rng, Search};

/// A checked COA configuration; built by [`CoaParams::check`].
///
/// ```
/// use optbench_core::{Batch, Bounds, Optimizer, Rng};
/// use optbench_optimizers::coa::CoaParams;
/// use rand::SeedableRng;
///
/// let coa = CoaParams::paper().check().unwrap();
/// let bounds = Bounds::uniform(2, -1.0, 1.0).unwrap();
/// let mut rng = Rng::seed_from_u64(1);
/// let mut search = coa.start(&bounds, &mut rng);
/// let mut batch = Batch::new(2);
/// search.ask(&mut rng, &mut batch);
/// // 5 initial centres with 10 to 14 eggs each.
/// assert!((55..=75).contains(&batch.len()));
/// ```
#[derive(Debug, Clone)]
pub struct Coa {
    params: CoaParams,
}

impl Coa {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: four arrays of up to `n_max × (eggs_max + 1) + n_init` points of `dim` numbers (the eggs drawn and laid, the pool, the asked batch).
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        let p = &self.params;
        // At most `n_max` centres lay `eggs_max` eggs each: the drawn and laid eggs, the
        // pool of eggs and survivors and the asked batch hold up to that many points,
        // the initial centres `n_init`.
        let points = p
            .n_max
            .saturating_mul(p.eggs_max.saturating_add(1))
            .saturating_add(p.n_init);
        f64_bytes(&[points, dim])
            .saturating_mul(4)
            .saturating_add(f64_bytes(&[points]).saturating_mul(4))
    }

    /// The checked parameters.
    pub fn params(&self) -> &CoaParams {
        &self.params
    }

    /// Begins a run, drawing the initial centres; as [`Optimizer::start`] but with the
    /// concrete run type, whose accessors show the state between iterations.
    pub fn run(&self, bounds: &Bounds, rng: &mut Rng) -> CoaRun {
        CoaRun::new(self.params.clone(), bounds, rng)
    }
}

impl Optimizer for Coa {
    fn id(&self) -> &str {
        "coa"
    }
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
        Box::new(self.run(bounds, rng))
    }

    fn state_size(&self, dim: usize) -> Option<StateSize> {
        Some(StateSize {
            what: format!(
                "coa: up to {} cuckoos of {} eggs in dimension {dim}",
                self.params.n_max, self.params.eggs_max
            ),
            bytes: self.state_bytes(dim),
        })
    }
}
