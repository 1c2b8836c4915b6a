//! `cmaes` with pycma's augmented Lagrangian on bbob-constrained and `cmawm` (CMA-ES with
//! margin) on bbob-mixint, through the whole runner: the same records at 1 and 2 threads,
//! within the budget, integer variables asked integers (the runner fails a run that
//! breaks the claim), and constrained runs that reach the feasible optimum.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::record::{RunRecord, Status};
use std::path::Path;

fn run(text: &str, out: &Path, threads: usize) -> Vec<RunRecord> {
    let text = format!("out = {:?}\n{text}", out.to_str().unwrap());
    let exp = Experiment::parse(&text, Path::new("test.toml"), &Registry::default()).unwrap();
    let mut records = optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(threads),
    )
    .unwrap()
    .records;
    records.sort_by(|a, b| (&a.problem, &a.optimizer).cmp(&(&b.problem, &b.optimizer)));
    for r in &mut records {
        r.seconds = 0.0;
    }
    records
}

fn same_at_one_and_two_threads(text: &str) -> Vec<RunRecord> {
    let dir = tempfile::tempdir().unwrap();
    let one = run(text, &dir.path().join("t1"), 1);
    let two = run(text, &dir.path().join("t2"), 2);
    assert_eq!(one, two);
    one
}

#[test]
fn cmaes_on_bbob_constrained_reaches_the_feasible_optimum_at_any_thread_count() {
    // Sphere with 1 and with 6 constraints, 2-D and 5-D, instances 1-3: the optimum is on
    // the boundary of the feasible set (every active constraint 0). Both sets of
    // constants: the tutorial's and pycma's.
    let records = same_at_one_and_two_threads(
        "repetitions = 1\n[budget]\nevaluations_per_dim = 1500\n[[suites]]\n\
         id = \"bbob-constrained\"\nfunctions = [1, 3]\ndimensions = [2, 5]\n\
         instances = [1, 2, 3]\n[[optimizers]]\nid = \"cmaes\"\n\
         [[optimizers]]\nid = \"cmaes\"\nconstants = \"pycma\"\n",
    );
    assert_eq!(records.len(), 24);
    assert_eq!(
        records
            .iter()
            .filter(|r| r.optimizer == "cmaes?constants=pycma")
            .count(),
        12
    );
    for r in &records {
        assert_eq!(r.status, Status::Ok, "{}: {:?}", r.problem, r.message);
        let dim = r.best_x.len() as u64;
        assert!(r.evaluations <= 1500 * dim, "{}", r.problem);
        let gap = r.best_f.unwrap() - r.optimum.unwrap();
        assert!((0.0..1e-5).contains(&gap), "{}: gap {gap}", r.problem);
    }
}

#[test]
fn cmawm_on_bbob_mixint_asks_integers_at_any_thread_count() {
    // Sphere and separable ellipsoid in 5-D (4 integer variables of 2, 4, 8 and 16
    // values, one continuous): COCO places the optimum so that it is reachable.
    let records = same_at_one_and_two_threads(
        "repetitions = 1\n[budget]\nevaluations_per_dim = 1000\n[[suites]]\n\
         id = \"bbob-mixint\"\nfunctions = [1, 2]\ndimensions = [5]\ninstances = [1, 2, 3]\n\
         [[optimizers]]\nid = \"cmawm\"\n",
    );
    assert_eq!(records.len(), 6);
    for r in &records {
        assert_eq!(r.status, Status::Ok, "{}: {:?}", r.problem, r.message);
        assert!(r.evaluations <= 5000);
        assert!(
            r.best_x[..4].iter().all(|v| v.fract() == 0.0),
            "{:?}",
            r.best_x
        );
        let gap = r.best_f.unwrap() - r.optimum.unwrap();
        assert!(gap < 1e-2, "{}: gap {gap}", r.problem);
    }
}
