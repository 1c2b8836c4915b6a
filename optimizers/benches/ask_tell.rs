//! One ask + tell generation per optimiser, objective excluded: the values of the
//! generation's points are computed once outside the timing (6-D shifted sphere).
//! Throughput is per proposed point, so criterion reports time per point.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use optbench_core::{Batch, Bounds, Optimizer, Rng, Search};
use optbench_optimizers::cmaes::{CmaesParams, CmaesRun};
use optbench_optimizers::coa::{CoaParams, CoaRun};
use optbench_optimizers::cuckoo_search::{CuckooParams, CuckooRun};
use optbench_optimizers::de::{DeParams, DeRun};
use optbench_optimizers::ga::{GaParams, GaRun};
use optbench_optimizers::nelder_mead::{NelderMeadParams, NelderMeadRun};
use optbench_optimizers::pso::{PsoParams, PsoRun};
use optbench_optimizers::random::RandomParams;
use rand::SeedableRng;

const DIM: usize = 6;

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| (v - 1.7) * (v - 1.7)).sum()
}

/// Runs `warmup` generations, then benches the next one from a cloned state.
/// What distinguishes generations of one optimiser in the bench id.
trait Describe {
    fn describe(&self) -> String;
}

impl Describe for CoaRun {
    fn describe(&self) -> String {
        format!("N{}", self.population())
    }
}

impl Describe for GaRun {
    fn describe(&self) -> String {
        format!("gen{}", self.generation())
    }
}

impl Describe for DeRun {
    fn describe(&self) -> String {
        format!("NP{}/gen{}", self.population(), self.generation())
    }
}

impl Describe for NelderMeadRun {
    fn describe(&self) -> String {
        format!("restarts{}", self.restarts())
    }
}

impl Describe for PsoRun {
    fn describe(&self) -> String {
        format!("move{}", self.moves())
    }
}

impl Describe for CmaesRun {
    fn describe(&self) -> String {
        format!("lambda{}", self.popsize())
    }
}

impl Describe for CuckooRun {
    fn describe(&self) -> String {
        format!("gen{}", self.generation())
    }
}

fn describe(run: &impl Describe) -> String {
    run.describe()
}

fn bench_generation<S: Search + Clone + Describe>(
    c: &mut Criterion,
    name: &str,
    mut run: S,
    mut rng: Rng,
    warmup: usize,
) {
    let mut batch = Batch::new(DIM);
    for _ in 0..warmup {
        batch.clear();
        run.ask(&mut rng, &mut batch);
        let v: Vec<f64> = batch.rows().map(sphere).collect();
        run.tell(&batch, &v, &mut rng);
    }
    let label = format!("{name}/{}", describe(&run));
    let (mut probe, mut probe_rng) = (run.clone(), rng.clone());
    batch.clear();
    probe.ask(&mut probe_rng, &mut batch);
    let values: Vec<f64> = batch.rows().map(sphere).collect();
    let mut group = c.benchmark_group("ask_tell");
    group.throughput(Throughput::Elements(values.len() as u64));
    group.bench_function(format!("{label}/{}pts", values.len()), |b| {
        b.iter_batched_ref(
            || (run.clone(), rng.clone(), Batch::new(DIM)),
            |(r, g, out)| {
                r.ask(g, out);
                r.tell(out, &values, g);
            },
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

fn benches(c: &mut Criterion) {
    let bounds = Bounds::uniform(DIM, -5.0, 5.0).unwrap_or_else(|e| panic!("{e}"));
    for (name, p) in [
        ("coa@paper", CoaParams::paper()),
        ("coa@paper_text", CoaParams::paper_text()),
    ] {
        let coa = p.check().unwrap_or_else(|e| panic!("{e}"));
        let mut rng = Rng::seed_from_u64(1);
        let run = coa.run(&bounds, &mut rng);
        // After 10 iterations N = 10 (small generation); after 11, N ≈ 120 under the
        // original cap policy (10 again under the paper-text policy).
        bench_generation(c, name, run.clone(), rng.clone(), 10);
        bench_generation(c, name, run, rng, 11);
    }
    for (name, p) in [
        ("ga@paper", GaParams::paper()),
        ("ga@textbook", GaParams::textbook()),
    ] {
        let ga = p.check().unwrap_or_else(|e| panic!("{e}"));
        bench_generation(c, name, ga.run(&bounds), Rng::seed_from_u64(1), 10);
    }
    for (name, p) in [
        ("de", DeParams::default()),
        ("de@storn_price", DeParams::storn_price()),
    ] {
        let de = p.check().unwrap_or_else(|e| panic!("{e}"));
        // Past the initial population: one trial (immediate) or one generation.
        bench_generation(c, name, de.run(&bounds), Rng::seed_from_u64(1), 200);
    }
    let nm = NelderMeadParams::default()
        .check()
        .unwrap_or_else(|e| panic!("{e}"));
    // A mid-descent step (mostly one point: reflection, expansion or contraction).
    bench_generation(c, "nelder_mead", nm.run(&bounds), Rng::seed_from_u64(1), 50);
    for (name, p, warmup) in [
        ("pso", PsoParams::default(), 10),
        ("pso@async", PsoParams::asynchronous(), 400),
    ] {
        let pso = p.check().unwrap_or_else(|e| panic!("{e}"));
        bench_generation(c, name, pso.run(&bounds), Rng::seed_from_u64(1), warmup);
    }
    // CMA-ES: the default population (9 in 6-D) and a large one, after 10 generations
    // (the eigendecomposition runs every generation at these sizes); cuckoo search: a
    // discovery ask (after 10 asks: the initial nests, then Levy and discovery in turn)
    // and a Levy ask (after 11).
    for (name, popsize) in [("cmaes", None), ("cmaes@lambda100", Some(100))] {
        let p = CmaesParams {
            popsize,
            ..CmaesParams::default()
        };
        let cma = p.check().unwrap_or_else(|e| panic!("{e}"));
        bench_generation(c, name, cma.run(&bounds), Rng::seed_from_u64(1), 10);
    }
    let cs = CuckooParams::default()
        .check()
        .unwrap_or_else(|e| panic!("{e}"));
    bench_generation(
        c,
        "cuckoo_search/discovery",
        cs.run(&bounds),
        Rng::seed_from_u64(1),
        10,
    );
    bench_generation(
        c,
        "cuckoo_search/levy",
        cs.run(&bounds),
        Rng::seed_from_u64(1),
        11,
    );
    let random = RandomParams::paper()
        .check()
        .unwrap_or_else(|e| panic!("{e}"));
    let mut group = c.benchmark_group("ask_tell");
    group.throughput(Throughput::Elements(200));
    let values = vec![1.0; 200];
    group.bench_function("random@paper/200pts", |b| {
        let mut rng = Rng::seed_from_u64(1);
        let mut s = random.start(&bounds, &mut rng);
        let mut out = Batch::new(DIM);
        b.iter(|| {
            out.clear();
            s.ask(&mut rng, &mut out);
            if out.is_empty() {
                s = random.start(&bounds, &mut rng);
            } else {
                s.tell(&out, &values, &mut rng);
            }
        })
    });
    group.finish();
}

criterion_group!(ask_tell, benches);
criterion_main!(ask_tell);
