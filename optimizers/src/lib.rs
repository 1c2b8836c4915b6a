//! Optimisers for optbench, each an [`optbench_core::Optimizer`] driven by ask/tell.
//!
//! - [`cmaes`]: CMA-ES as in Hansen's tutorial (2016), with IPOP restarts as an option;
//!   constraints by pycma's augmented Lagrangian.
//! - [`cmawm`]: CMA-ES with margin for integer variables (the `cmaes` package's CMAwM).
//! - [`coa`]: the Cuckoo Optimization Algorithm, Rajabioun's original semantics by default.
//! - [`cuckoo_search`]: Yang and Deb's cuckoo search (2009), Levy flights by Mantegna.
//! - [`de`]: differential evolution, SciPy's `differential_evolution` defaults.
//! - [`feasibility`]: the comparison of constrained points (Lampinen's, Deb's and the
//!   ε-level rules) that DE, the GA, PSO and cuckoo search share.
//! - [`ga`]: a real-coded genetic algorithm with MATLAB `ga` semantics by default.
//! - [`nelder_mead`]: SciPy's Nelder-Mead with adaptive coefficients and restarts.
//! - [`nsga2`]: NSGA-II (Deb et al. 2002), pymoo's defaults; two or more objectives.
//! - [`pso`]: Standard PSO 2011 (Clerc).
//! - [`random`]: uniform random search, the baseline every comparison needs.
//! - [`sms_emoa`]: SMS-EMOA (Beume et al. 2007), steady state, exact 2-D hypervolume contributions.
//! - [`moo`]: what NSGA-II and SMS-EMOA share (not an optimiser of the registry).
//!
//! # Registry ids, presets and budgets
//! Without a preset no optimiser has an iteration limit of its own, so the experiment's
//! budget binds for all: `--evals N` gives each of them N evaluations (unless a
//! convergence test ends a run sooner). The presets that reproduce the paper keep its
//! 400 iterations.
//!
//! | spec | what | asks | evaluations (full run; COA measured on a 6-D sphere) |
//! |---|---|---|---|
//! | `coa` | Rajabioun's script defaults (COA.md §4), no iteration limit | - | the framework's budget (the script's `maxIter = 100` is `max_iter = 100`: ≈ 5,900) |
//! | `coa@paper` | PAPER.md Table 2 on the script's semantics | 400 | ≈ 336,800 (≈ 842 per iteration, 6-D) |
//! | `coa@paper_text` | Table 2 on the paper's text (egg killing, deviation, cap every iteration) | ≤ 400 | ≈ 49,000 (≈ 123 per iteration; the variance test may end it sooner) |
//! | `ga` | MATLAB-semantics GA, P = 50, no generation limit | - | the framework's budget (`max_iter = 100`: 50 + 100 × 47 = 4,750) |
//! | `ga@paper` | PAPER.md Table 3, MATLAB semantics | 401 | 200 + 400 × 190 = 76,200 |
//! | `ga@textbook` | Table 3, textbook reading | 401 | 200 + 400 × 198 = 79,400 |
//! | `de` | SciPy's defaults: best1bin, `NP = 15 dim`, F ~ U[0.5, 1), CR 0.7, immediate | - | the budget; ask 1: NP points, then 1 trial per ask |
//! | `de@storn_price` | Storn and Price 1997: rand1bin, `NP = 10 dim`, F 0.5, CR 0.1, deferred | - | the budget; NP points per ask |
//! | `de@storn_price_fast` | as `storn_price` with CR 0.9 | - | the budget; NP points per ask |
//! | `nelder_mead` | SciPy's, adaptive coefficients, clipping, restarts | - | the budget; `n + 1`, 1 or `n` points per ask |
//! | `nelder_mead@classic` | Nelder and Mead's coefficients 1, 2, 1/2, 1/2 | - | as `nelder_mead` |
//! | `pso` | SPSO 2011: S = 40, K = 3, synchronous | - | the budget; 40 points per ask |
//! | `pso@async` | as `pso`, particle by particle (Clerc's C code loop) | - | the budget; 1 point per ask after the initial 40 |
//! | `cmaes` | Hansen's tutorial, active weights, no restarts | until a termination criterion | `4 + floor(3 ln n)` per ask (10 in 10-D); ends at `tolfun`/`tolx`/... |
//! | `cmaes@ipop` | IPOP: population doubled at each restart | - | the framework's budget |
//! | `cmawm` | CMA-ES with margin `1 / (n lambda)` for integer variables, no restarts | until a termination criterion | as `cmaes` |
//! | `cmawm@ipop` | as `cmawm`, IPOP restarts | - | the framework's budget |
//! | `cuckoo_search` | 25 nests, pa = 0.25, beta = 1.5, alpha = 0.01 | - | the framework's budget (25, then about 24 and 25 per ask) |
//! | `nsga2` | pymoo's NSGA-II: 100 members, SBX 0.9/15, PM 0.9/20 | - | the budget; 100, then 100 children per ask |
//! | `sms_emoa` | steady-state SMS-EMOA, pymoo's operators | - | the budget; 100, then 1 child per ask |
//! | `sms_emoa@pymoo` | pymoo's 100 children a generation | - | the budget; 100 per ask |
//! | `random` | 100 points per ask, no limit | - | the framework's budget |
//! | `random@paper` | the budget of `ga@paper` | 381 | 200 × 381 = 76,200 |
//! | `random@coa_paper` | the budget of `coa@paper` | 400 | 842 × 400 = 336,800 |
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod builtin;
mod domain;
pub mod feasibility;
mod kmeans;
pub mod moo;
mod normal;

// Every optimiser of the default registry: its module and its parameters' type
// (`builtin::Builtin`). Adding one is its folder (or file) and one line here.
builtin::optimizers! {
    cmaes::CmaesParams,
    cmawm::CmawmParams,
    coa::CoaParams,
    cuckoo_search::CuckooParams,
    de::DeParams,
    ga::GaParams,
    nelder_mead::NelderMeadParams,
    nsga2::Nsga2Params,
    pso::PsoParams,
    random::RandomParams,
    sms_emoa::SmsEmoaParams,
}
