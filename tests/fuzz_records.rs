//! Property tests of the record checks: the records of a real small
//! run, mutated at random in the fields a record's consistency depends on (`best_f`,
//! `best_x`, `evaluations`, `iterations`, `nonfinite`, `optimum`, the trace), are accepted
//! by [`read_checked`] exactly when they are still consistent, and refused with a message
//! naming the line otherwise; never a panic.
//!
//! The consistency predicate ([`consistent`]) is written here from the record's schema and
//! what the runner does, independently of the store's code.
//!
//! The same for the penalised trace of a constrained problem's record
//! (`form.penalized_trace`, form schema 2: COCO's logged value), from a real run on
//! bbob-constrained, its entries mutated at random.
//!
//! Case count: 512 and 256.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::record::{RunRecord, TraceEntry};
use optbench::store::grid::{Grid, read_checked};
use proptest::prelude::*;
use std::path::Path;

/// The run's budget and problem: `sphere?dim=2`, optimum 0, 40 evaluations.
const BUDGET: u64 = 40;
const DIM: usize = 2;
const OPTIMUM: f64 = 0.0;

/// The records and grid of a real run of `problem` (2 reps, random search with batches
/// of 10, [`BUDGET`] evaluations).
fn run_real(problem: &str) -> (Vec<RunRecord>, Grid) {
    let registry = Registry::default();
    let dir = tempfile::tempdir().unwrap();
    let text = format!(
        "repetitions = 2\n[budget]\nevaluations = {BUDGET}\n\
         [[problems]]\n{problem}\n\
         [[optimizers]]\nid = \"random\"\nbatch = 10\n\
         [report]\nsweeps = false\ndownstream = false\nioh = false\n"
    );
    let exp = Experiment::parse(&text, Path::new("r.toml"), &registry)
        .unwrap()
        .with_out(dir.path().to_path_buf());
    optbench::pipeline::run_records(&exp, &optbench::pipeline::RunOptions::default()).unwrap();
    let checked = read_checked(&dir.path().join("results.jsonl"), exp.grid()).unwrap();
    let grid = Grid::read(dir.path()).unwrap();
    assert_eq!(&grid, exp.grid());
    (checked.into_records(), grid)
}

/// The records and grid of a real run on `sphere?dim=2`.
fn real() -> (Vec<RunRecord>, Grid) {
    static REAL: std::sync::OnceLock<(Vec<RunRecord>, Grid)> = std::sync::OnceLock::new();
    REAL.get_or_init(|| run_real(&format!("id = \"sphere\"\ndim = {DIM}")))
        .clone()
}

/// The records and grid of a real run on bbob-constrained f2 (ellipsoid, 3 constraints)
/// in 2-D, instance 1.
fn real_constrained() -> (Vec<RunRecord>, Grid) {
    static REAL: std::sync::OnceLock<(Vec<RunRecord>, Grid)> = std::sync::OnceLock::new();
    REAL.get_or_init(|| run_real("id = \"bbob-constrained\"\nfunction = 2\ndim = 2\ninstance = 1"))
        .clone()
}

/// Whether a record of the run (its identity untouched, its point inside the box
/// [-5.12, 5.12]^2: the mutations only resize it with 0.25) is possible: the predicate
/// the checks must implement.
fn consistent(r: &RunRecord) -> bool {
    // The real runs stop for their budget (`stop = "budget"`): exactly when all of it is
    // spent. Every iteration evaluates at least one point.
    let counts =
        r.evaluations == BUDGET && r.nonfinite <= r.evaluations && r.iterations <= r.evaluations;
    let point = match r.best_f {
        None => r.best_x.is_empty(),
        Some(_) => r.best_x.len() == DIM,
    };
    let optimum = r.optimum == Some(OPTIMUM);
    let entries = r.trace.iter().all(|t| {
        t.best.is_finite()
            && (1..=r.evaluations).contains(&t.eval)
            && (1..=r.iterations).contains(&t.iter)
    });
    let order = r
        .trace
        .windows(2)
        .all(|w| w[0].eval < w[1].eval && w[0].iter <= w[1].iter && w[0].best > w[1].best);
    let best = r.best_f == r.trace.last().map(|t| t.best);
    let above = r.best_f.is_none_or(|f| f >= OPTIMUM - 1e-9);
    counts && point && optimum && entries && order && best && above
}

/// One change to a record.
#[derive(Debug, Clone)]
enum Mutation {
    BestF(Option<f64>),
    BestFToLast,
    BestX(usize),
    Evaluations(u64),
    Iterations(u64),
    Nonfinite(u64),
    Optimum(Option<f64>),
    EntryEval(usize, u64),
    EntryIter(usize, u64),
    EntryBest(usize, f64),
    Push(TraceEntry),
    Remove(usize),
    Truncate(usize),
}

/// A finite value: around the optimum, far below it, or an ordinary one.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e-8..1e-8f64,
        Just(-1e9),
        Just(-5e-10),
        -20.0..60.0f64,
        Just(0.0),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        proptest::option::of(value()).prop_map(Mutation::BestF),
        Just(Mutation::BestFToLast),
        (0..=4usize).prop_map(Mutation::BestX),
        (0..=BUDGET + 5).prop_map(Mutation::Evaluations),
        (0..=6u64).prop_map(Mutation::Iterations),
        (0..=BUDGET + 5).prop_map(Mutation::Nonfinite),
        prop_oneof![Just(None), Just(Some(0.0)), Just(Some(-1.0))].prop_map(Mutation::Optimum),
        (0..12usize, 0..=BUDGET + 5).prop_map(|(i, v)| Mutation::EntryEval(i, v)),
        (0..12usize, 0..=6u64).prop_map(|(i, v)| Mutation::EntryIter(i, v)),
        (0..12usize, value()).prop_map(|(i, v)| Mutation::EntryBest(i, v)),
        (0..=BUDGET + 5, 0..=6u64, value())
            .prop_map(|(eval, iter, best)| Mutation::Push(TraceEntry { eval, iter, best })),
        (0..12usize).prop_map(Mutation::Remove),
        (0..12usize).prop_map(Mutation::Truncate),
    ]
}

/// Applies `m` to `r` (entry indices wrap around the trace).
fn apply(r: &mut RunRecord, m: &Mutation) {
    let n = r.trace.len();
    fn entry(r: &mut RunRecord, i: usize) -> Option<&mut TraceEntry> {
        let n = r.trace.len().max(1);
        r.trace.get_mut(i % n)
    }
    match *m {
        Mutation::BestF(f) => r.best_f = f,
        Mutation::BestFToLast => r.best_f = r.trace.last().map(|t| t.best),
        Mutation::BestX(len) => r.best_x.resize(len, 0.25),
        Mutation::Evaluations(v) => r.evaluations = v,
        Mutation::Iterations(v) => r.iterations = v,
        Mutation::Nonfinite(v) => r.nonfinite = v,
        Mutation::Optimum(o) => r.optimum = o,
        Mutation::EntryEval(i, v) => {
            if let Some(t) = entry(r, i) {
                t.eval = v;
            }
        }
        Mutation::EntryIter(i, v) => {
            if let Some(t) = entry(r, i) {
                t.iter = v;
            }
        }
        Mutation::EntryBest(i, v) => {
            if let Some(t) = entry(r, i) {
                t.best = v;
            }
        }
        Mutation::Push(t) => r.trace.push(t),
        Mutation::Remove(i) => {
            if n > 0 {
                r.trace.remove(i % n);
            }
        }
        Mutation::Truncate(len) => r.trace.truncate(len),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn mutated_records_are_accepted_exactly_when_consistent(
        rep in 0..2usize,
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (records, grid) = real();
        prop_assert!(records.iter().all(consistent), "the real records are consistent");
        let mut r = records[rep].clone();
        for m in &mutations {
            apply(&mut r, m);
        }
        let other = &records[1 - rep];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("results.jsonl");
        let text = format!(
            "{}\n{}\n",
            serde_json::to_string(other).unwrap(),
            serde_json::to_string(&r).unwrap()
        );
        std::fs::write(&path, text).unwrap();
        match read_checked(&path, &grid) {
            Ok(checked) => {
                prop_assert!(consistent(&r), "accepted an inconsistent record: {r:?}");
                prop_assert_eq!(checked.records.len(), 2);
            }
            Err(e) => {
                let message = e.to_string();
                prop_assert!(!consistent(&r), "refused a consistent record: {message}");
                prop_assert!(message.contains("results.jsonl:2"), "{message}");
                prop_assert!(message.contains("delete the line"), "{message}");
            }
        }
    }
}

/// Whether the penalised trace of a record of the constrained run (every other field
/// untouched, optimum known, 40 evaluations) is possible: COCO's logged value
/// `max(f, fopt) + violation` of every evaluation is finite and `>= fopt`, so the trace
/// starts at evaluation 1; its entries are improvements within the run's evaluations and
/// iterations; and the best feasible point is logged as `max(best_f, fopt)`, so the last
/// entry is at most that.
fn penalized_consistent(r: &RunRecord) -> bool {
    let fopt = r.optimum.unwrap();
    let t = &r.form.as_ref().unwrap().penalized_trace;
    let entries = t.iter().all(|e| {
        e.best.is_finite()
            && e.best >= fopt
            && (1..=r.evaluations).contains(&e.eval)
            && (1..=r.iterations).contains(&e.iter)
    });
    let order = t
        .windows(2)
        .all(|w| w[0].eval < w[1].eval && w[0].iter <= w[1].iter && w[0].best > w[1].best);
    let start = t.first().is_some_and(|e| e.eval == 1);
    let end = match (t.last(), r.best_f) {
        (Some(last), Some(best)) => last.best <= best.max(fopt),
        _ => true,
    };
    entries && order && start && end
}

/// One change to a penalised trace: an entry's evaluation, iteration or value (as an
/// offset from fopt), a new entry, or entries removed.
#[derive(Debug, Clone)]
enum Penalized {
    Eval(usize, u64),
    Iter(usize, u64),
    Best(usize, f64),
    Push(u64, u64, f64),
    Remove(usize),
    Truncate(usize),
}

/// An offset from fopt: at it, just below it, or above it.
fn offset() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-1e-9),
        -2.0..0.0f64,
        0.0..50.0f64,
        Just(1e3)
    ]
}

fn penalized_mutation() -> impl Strategy<Value = Penalized> {
    prop_oneof![
        (0..12usize, 0..=BUDGET + 5).prop_map(|(i, v)| Penalized::Eval(i, v)),
        (0..12usize, 0..=6u64).prop_map(|(i, v)| Penalized::Iter(i, v)),
        (0..12usize, offset()).prop_map(|(i, v)| Penalized::Best(i, v)),
        (0..=BUDGET + 5, 0..=6u64, offset()).prop_map(|(e, i, b)| Penalized::Push(e, i, b)),
        (0..12usize).prop_map(Penalized::Remove),
        (0..3usize).prop_map(Penalized::Truncate),
    ]
}

/// Applies `m` to the penalised trace of `r` (entry indices wrap around it).
fn apply_penalized(r: &mut RunRecord, m: &Penalized) {
    let fopt = r.optimum.unwrap();
    let t = &mut r.form.as_mut().unwrap().penalized_trace;
    let n = t.len();
    let i = |k: usize| k % n.max(1);
    match *m {
        Penalized::Eval(k, v) if n > 0 => t[i(k)].eval = v,
        Penalized::Iter(k, v) if n > 0 => t[i(k)].iter = v,
        Penalized::Best(k, v) if n > 0 => t[i(k)].best = fopt + v,
        Penalized::Push(eval, iter, b) => t.push(TraceEntry {
            eval,
            iter,
            best: fopt + b,
        }),
        Penalized::Remove(k) if n > 0 => {
            t.remove(i(k));
        }
        Penalized::Truncate(len) => t.truncate(len),
        _ => {}
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mutated_penalized_traces_are_accepted_exactly_when_consistent(
        rep in 0..2usize,
        mutations in proptest::collection::vec(penalized_mutation(), 1..4),
    ) {
        let (records, grid) = real_constrained();
        prop_assert!(
            records.iter().all(|r| penalized_consistent(r)
                && r.form.as_ref().is_some_and(|f| f.schema == 2)),
            "the real records are consistent"
        );
        let mut r = records[rep].clone();
        for m in &mutations {
            apply_penalized(&mut r, m);
        }
        let other = &records[1 - rep];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("results.jsonl");
        let text = format!(
            "{}\n{}\n",
            serde_json::to_string(other).unwrap(),
            serde_json::to_string(&r).unwrap()
        );
        std::fs::write(&path, text).unwrap();
        match read_checked(&path, &grid) {
            Ok(_) => prop_assert!(penalized_consistent(&r), "accepted: {r:?}"),
            Err(e) => {
                let message = e.to_string();
                prop_assert!(!penalized_consistent(&r), "refused a consistent record: {message}");
                prop_assert!(message.contains("results.jsonl:2"), "{message}");
                prop_assert!(message.contains("penalized_trace"), "{message}");
            }
        }
    }
}
