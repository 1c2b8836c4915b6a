//! `cmaes` under pycma's augmented Lagrangian on one bbob-constrained problem, generation
//! by generation: per seed, the start (genotype mean), then after every generation a line
//! `T seed generation evaluations sigma best_feasible_gap [lam] [mu]` and, with
//! `--populations`, `P seed generation [[f, [g...]], ...]` (every point's objective and
//! constraint values, shortest round-trip decimals). `experiments/side_by_side/al_replay.py`
//! feeds the `P` lines to pycma's `ConstrainedFitnessAL` and compares its `lam` and `mu`
//! with the `T` lines (RESULTS.md section 2, "f8 re-examined").
//!
//! With `--states`, also `S seed generation {"x": [...], "m": [...], "sigma": s, "ps": [...],
//! "pc": [...], "C": [...]}`: the unrepaired genotypes the update sees, then the mean,
//! step size, evolution paths and covariance (column by column) after the tell, and
//! before the first generation `I seed {"m": [...], "sigma": s, "C": [...]}`;
//! `experiments/side_by_side/cma_replay.py` feeds them to pycma's `tell`.
//!
//! `cargo run --example al_trace -- FUNCTION DIM INSTANCE SEEDS [--populations] [--states]`
//! (the run is `CmaesParams::default()`, seeded `1..=SEEDS`, 2000 x DIM evaluations).

use optbench_core::{Batch, Evaluations, Form, Problem, Rng, Search};
use optbench_optimizers::cmaes::CmaesParams;
use optbench_problems::bbob::{BbobParams, ConstrainedProblem};
use rand::SeedableRng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: al_trace FUNCTION DIM INSTANCE SEEDS [--populations]";
    if args.len() < 4 {
        return Err(usage.into());
    }
    let function: u32 = args[0].parse()?;
    let dim: usize = args[1].parse()?;
    let instance: u32 = args[2].parse()?;
    let seeds: u64 = args[3].parse()?;
    let populations = args.iter().any(|a| a == "--populations");
    let states = args.iter().any(|a| a == "--states");
    let p = ConstrainedProblem::new(BbobParams {
        function,
        dim,
        instance,
    })?;
    let k = p.constraints();
    let cma = CmaesParams::default().check()?;
    let budget = 2000 * dim;
    println!("FOPT {:?}", p.fopt());
    for seed in 1..=seeds {
        let mut rng = Rng::seed_from_u64(seed);
        let mut run = cma.run(p.bounds());
        let form = Form {
            constraints: k,
            ..Form::single()
        };
        let (mut batch, mut evals) = (Batch::new(dim), Evaluations::new(form));
        let (mut spent, mut best) = (0, f64::INFINITY);
        let mut g = vec![0.0; k];
        let mut generation = 0;
        while spent < budget {
            batch.clear();
            run.ask(&mut rng, &mut batch);
            if batch.is_empty() {
                break;
            }
            if generation == 0 {
                println!("X0 {seed} {:?}", run.mean().unwrap_or_default());
                if states {
                    println!(
                        "I {seed} {{\"m\": {:?}, \"sigma\": {:?}, \"C\": {:?}}}",
                        run.mean().unwrap_or_default(),
                        run.sigma().unwrap_or(f64::NAN),
                        run.covariance().unwrap_or_default()
                    );
                }
            }
            let genotypes: Vec<String> = (0..batch.len())
                .filter_map(|k| run.genotype(k))
                .map(|x| format!("{x:?}"))
                .collect();
            evals.clear();
            let mut rows = Vec::new();
            for x in batch.rows() {
                let f = p.evaluate(x);
                p.evaluate_constraints(x, &mut g);
                if g.iter().all(|&v| v <= 0.0) {
                    best = best.min(f - p.fopt());
                }
                evals.push(&[f], &g);
                if populations {
                    rows.push(format!("[{f:?},{g:?}]"));
                }
            }
            if populations {
                println!("P {seed} {generation} [{}]", rows.join(","));
            }
            spent += batch.len();
            run.tell_evaluations(&batch, &evals, &mut rng)?;
            let (lam, mu) = run.lagrangian().unwrap_or_default();
            let sigma = run.sigma().unwrap_or(f64::NAN);
            println!("T {seed} {generation} {spent} {sigma:e} {best:e} {lam:?} {mu:?}");
            if states {
                let (ps, pc) = run.evolution_paths().unwrap_or_default();
                println!(
                    "S {seed} {generation} {{\"x\": [{}], \"m\": {:?}, \"sigma\": {sigma:?}, \"ps\": {ps:?}, \"pc\": {pc:?}, \"C\": {:?}}}",
                    genotypes.join(","),
                    run.mean().unwrap_or_default(),
                    run.covariance().unwrap_or_default()
                );
            }
            generation += 1;
        }
    }
    Ok(())
}
