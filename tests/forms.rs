//! Problems beyond one number in a box, through the whole runner: constraints (best
//! feasible value, counts apart), noise (noise-free scores from the run's own noise),
//! integer variables (admissible asks), and the refusal of an incapable pairing before
//! any run starts.

use optbench::Registry;
use optbench::experiment::Experiment;
use optbench::record::{RunRecord, Score, Status};
use optbench_core::{
    Batch, Bounds, Capabilities, Domain, Error, Evaluation, Form, Noise, Optimizer, Problem, Rng,
    Search,
};
use rand::{Rng as _, SeedableRng};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// min x0^2 + x1^2 subject to 1 - x0 - x1 <= 0 on [-2, 2]^2: the feasible minimum is
/// 0.5 at (0.5, 0.5) (the closest point of the half-plane to the origin).
struct Disk {
    bounds: Bounds,
}

impl Problem for Disk {
    fn id(&self) -> &str {
        "disk"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1]
    }
    fn form(&self) -> Form {
        Form {
            constraints: 1,
            ..Form::single()
        }
    }
    fn evaluate_full(&self, x: &[f64], _: &mut Noise, out: &mut Evaluation) {
        out.objectives[0] = self.evaluate(x);
        out.constraints[0] = 1.0 - x[0] - x[1];
    }
}

/// The sphere on [-1, 1]^2 with additive standard normal noise drawn from the run's own
/// generator (seeded by `noise`).
struct NoisySphere {
    bounds: Bounds,
}

impl Problem for NoisySphere {
    fn id(&self) -> &str {
        "noisy_sphere"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }
    fn form(&self) -> Form {
        Form {
            noisy: true,
            ..Form::single()
        }
    }
    fn noise(&self, seed: u64) -> Noise {
        Noise::new(Rng::seed_from_u64(seed))
    }
    fn evaluate_full(&self, x: &[f64], noise: &mut Noise, out: &mut Evaluation) {
        let clean = self.evaluate(x);
        let rng = noise.get_mut::<Rng>().expect("the state `noise` made");
        let z: f64 = rng.sample(rand_distr_normal());
        out.noise_free[0] = clean;
        out.objectives[0] = clean + z;
    }
}

/// A standard normal by Box-Muller (no extra dependency).
fn rand_distr_normal() -> impl rand::distr::Distribution<f64> {
    struct Normal;
    impl rand::distr::Distribution<f64> for Normal {
        fn sample<R: rand::Rng + ?Sized>(&self, rng: &mut R) -> f64 {
            let u: f64 = 1.0 - rng.random::<f64>();
            let v: f64 = rng.random();
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        }
    }
    Normal
}

/// `sum (x_j - 2.3)^2` over the integers 0..=5 (three variables) and one categorical of
/// three labels: the optimum is 3 * 0.09 = 0.27 at (2, 2, 2, any).
struct Lattice {
    bounds: Bounds,
}

impl Problem for Lattice {
    fn id(&self) -> &str {
        "lattice"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        x[..3].iter().map(|v| (v - 2.3) * (v - 2.3)).sum()
    }
}

/// `sum (x_j - 2.3)^2` over two integers 0..=5 plus the cost `[0.5, 0.9, 0]` of one
/// categorical variable of three labels: the optimum is 2 * 0.09 = 0.18 at (2, 2, "c").
struct Categories {
    bounds: Bounds,
}

impl Problem for Categories {
    fn id(&self) -> &str {
        "categories"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        let cost = [0.5, 0.9, 0.0];
        x[..2].iter().map(|v| (v - 2.3) * (v - 2.3)).sum::<f64>() + cost[x[2] as usize]
    }
}

/// A two-objective problem on [0, 1]^n of region ideal (0, 0), nadir (1, 1): its
/// objectives `f` ([`line`], [`zdt1`]) and the area its front dominates, `reference`.
struct TwoObjectives {
    id: &'static str,
    bounds: Bounds,
    f: Objectives,
    reference: f64,
}

/// The two objectives of a point.
type Objectives = fn(&[f64]) -> [f64; 2];

/// f = (x, 1 - x) on [0, 1], every point Pareto-optimal: the front x + y = 1 dominates
/// 0.5 of the region.
fn line(x: &[f64]) -> [f64; 2] {
    [x[0], 1.0 - x[0]]
}

/// ZDT1 (Zitzler, Deb and Thiele 2000) on [0, 1]^5: f1 = x1, g = 1 + 9 mean(x2..x5),
/// f2 = g (1 - sqrt(f1 / g)); the front f2 = 1 - sqrt(f1) dominates 2/3 of the region.
fn zdt1(x: &[f64]) -> [f64; 2] {
    let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64;
    [x[0], g * (1.0 - (x[0] / g).sqrt())]
}

impl Problem for TwoObjectives {
    fn id(&self) -> &str {
        self.id
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        (self.f)(x)[0]
    }
    fn form(&self) -> Form {
        Form {
            objectives: 2,
            ..Form::single()
        }
    }
    fn evaluate_full(&self, x: &[f64], _: &mut Noise, out: &mut Evaluation) {
        out.objectives.copy_from_slice(&(self.f)(x));
    }
    fn region(&self) -> Option<optbench_core::Region> {
        Some(optbench_core::Region {
            ideal: vec![0.0, 0.0],
            nadir: vec![1.0, 1.0],
            reference: Some(self.reference),
        })
    }
}

/// Claims integer variables and asks 0.5 in every coordinate: a broken claim.
struct Liar;
struct LiarRun;

impl Optimizer for Liar {
    fn id(&self) -> &str {
        "liar"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            integer: true,
            categorical: true,
            ..Capabilities::default()
        }
    }
    fn start(&self, _: &Bounds, _: &mut Rng) -> Box<dyn Search> {
        Box::new(LiarRun)
    }
}

impl Search for LiarRun {
    fn ask(&mut self, _: &mut Rng, batch: &mut Batch) {
        batch.push(&[0.5, 1.0, 1.0, 1.0]);
    }
    fn tell(&mut self, _: &Batch, _: &[f64], _: &mut Rng) {}
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct NoParams {}

fn registry() -> Registry {
    let mut r = Registry::default();
    r.add_problem("disk", "constrained test problem", vec![], |_: NoParams| {
        Ok::<_, Error>(Disk {
            bounds: Bounds::uniform(2, -2.0, 2.0)?,
        })
    });
    r.add_problem(
        "noisy_sphere",
        "noisy test problem",
        vec![],
        |_: NoParams| {
            Ok::<_, Error>(NoisySphere {
                bounds: Bounds::uniform(2, -1.0, 1.0)?,
            })
        },
    );
    r.add_problem("lattice", "integer test problem", vec![], |_: NoParams| {
        let labels = vec!["a".into(), "b".into(), "c".into()];
        Ok::<_, Error>(Lattice {
            bounds: Bounds::new(vec![0.0, 0.0, 0.0, 0.0], vec![5.0, 5.0, 5.0, 2.0])?.with_domains(
                vec![
                    Domain::Integer,
                    Domain::Integer,
                    Domain::Integer,
                    Domain::Categorical(labels),
                ],
            )?,
        })
    });
    let two: [(&'static str, usize, Objectives, f64); 2] =
        [("line", 1, line, 0.5), ("zdt1", 5, zdt1, 2.0 / 3.0)];
    for (id, dim, f, reference) in two {
        r.add_problem(
            id,
            "two-objective test problem",
            vec![],
            move |_: NoParams| {
                Ok::<_, Error>(TwoObjectives {
                    id,
                    bounds: Bounds::uniform(dim, 0.0, 1.0)?,
                    f,
                    reference,
                })
            },
        );
    }
    r.add_problem("integers", "integer test problem", vec![], |_: NoParams| {
        Ok::<_, Error>(Lattice {
            bounds: Bounds::uniform(3, 0.0, 5.0)?.with_domains(vec![Domain::Integer; 3])?,
        })
    });
    r.add_problem(
        "categories",
        "categorical test problem",
        vec![],
        |_: NoParams| {
            let labels = vec!["a".into(), "b".into(), "c".into()];
            Ok::<_, Error>(Categories {
                bounds: Bounds::new(vec![0.0; 3], vec![5.0, 5.0, 2.0])?.with_domains(vec![
                    Domain::Integer,
                    Domain::Integer,
                    Domain::Categorical(labels),
                ])?,
            })
        },
    );
    r.add_optimizer(
        "liar",
        "claims integers, asks halves",
        vec![],
        |_: NoParams| Ok::<_, Error>(Liar),
    );
    r
}

fn experiment(text: &str, out: &Path) -> optbench::Result<Experiment> {
    let text = format!("out = {:?}\n{text}", out.to_str().unwrap());
    Experiment::parse(&text, Path::new("test.toml"), &registry())
}

fn run(text: &str, out: &Path) -> optbench::runner::RunSummary {
    run_on(text, out, 2)
}

fn run_on(text: &str, out: &Path, threads: usize) -> optbench::runner::RunSummary {
    let exp = experiment(text, out).unwrap();
    optbench::pipeline::run_records(
        &exp,
        &optbench::pipeline::RunOptions::default().threads(threads),
    )
    .unwrap()
}

/// The records of `repetitions` runs of the optimiser `optimizer` (its TOML table's
/// lines: `id = "de"` and any parameters) on the problem `problem`, `evaluations` each, run
/// at 1 and at 2 threads: the two must be equal field for field but `seconds` (returned as
/// 0), and no run may spend more than its budget.
fn at_one_and_two_threads(
    problem: &str,
    optimizer: &str,
    repetitions: u32,
    evaluations: u64,
) -> Vec<RunRecord> {
    let text = format!(
        "repetitions = {repetitions}\n[budget]\nevaluations = {evaluations}\n[[problems]]\n\
         id = \"{problem}\"\n[[optimizers]]\n{optimizer}\n"
    );
    let records = |threads: usize| {
        let dir = tempfile::tempdir().unwrap();
        let mut records = run_on(&text, dir.path(), threads).records;
        for r in &mut records {
            r.seconds = 0.0;
        }
        records
    };
    let one = records(1);
    assert_eq!(one.len(), repetitions as usize, "{optimizer}");
    assert_eq!(
        one,
        records(2),
        "{optimizer} on {problem}: 1 and 2 threads differ"
    );
    for r in &one {
        assert!(
            r.evaluations <= evaluations,
            "{optimizer} on {problem}: {} evaluations of a budget of {evaluations}",
            r.evaluations
        );
    }
    one
}

#[test]
fn a_constrained_run_scores_its_best_feasible_value_and_counts_constraints_apart() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 3\n[budget]\nevaluations = 2000\n[[problems]]\nid = \"disk\"\n\
         [[optimizers]]\nid = \"random\"\n",
        dir.path(),
    );
    for r in &s.records {
        assert_eq!(r.status, Status::Ok);
        let form = r.form.as_ref().unwrap();
        assert_eq!(form.score, Score::BestFeasible);
        assert_eq!(form.constraint_evaluations, r.evaluations);
        let (x, f) = (&r.best_x, r.best_f.unwrap());
        // Feasible, and no better than the feasible set's minimum (closed form 0.5).
        assert!(x[0] + x[1] >= 1.0, "{x:?}");
        assert!((0.5..0.6).contains(&f), "{f}");
        assert_eq!(f, x[0] * x[0] + x[1] * x[1]);
        // Every improvement is feasible, so the trace starts at the first feasible point.
        assert_eq!(form.first_feasible, Some(r.trace[0].eval));
        assert_eq!(form.least_violation, Some(0.0));
    }
}

#[test]
fn a_noisy_run_scores_noise_free_values_and_reproduces() {
    let text = "repetitions = 2\n[budget]\nevaluations = 500\n[[problems]]\nid = \
                \"noisy_sphere\"\n[[optimizers]]\nid = \"random\"\n";
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let (s, t) = (run(text, a.path()), run(text, b.path()));
    for (r, q) in s.records.iter().zip(&t.records) {
        let form = r.form.as_ref().unwrap();
        assert_eq!(form.score, Score::NoiseFree);
        let x = &r.best_x;
        // best_f is the noise-free value of its point; the optimiser saw another one.
        assert_eq!(r.best_f.unwrap(), x[0] * x[0] + x[1] * x[1]);
        assert_ne!(form.seen[0], r.best_f.unwrap());
        // The run's own noise: the same seed gives the same values, noisy ones too.
        assert_eq!(
            (r.best_f, &r.best_x, &form.seen),
            (q.best_f, &q.best_x, &q.form.as_ref().unwrap().seen)
        );
    }
    // Two repetitions draw different noise.
    let seen: Vec<f64> = s
        .records
        .iter()
        .map(|r| r.form.as_ref().unwrap().seen[0])
        .collect();
    assert_ne!(seen[0], seen[1]);
}

#[test]
fn random_search_asks_admissible_integer_and_categorical_values() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 2\n[budget]\nevaluations = 400\n[[problems]]\nid = \"lattice\"\n\
         [[optimizers]]\nid = \"random\"\n",
        dir.path(),
    );
    for r in &s.records {
        assert_eq!(r.status, Status::Ok);
        assert!(r.best_x.iter().all(|v| v.fract() == 0.0), "{:?}", r.best_x);
        // 400 uniform draws of 216 integer triples find the optimum 0.27 at (2, 2, 2).
        assert!((r.best_f.unwrap() - 0.27).abs() < 1e-12, "{:?}", r.best_f);
        assert!(r.best_x[3] <= 2.0);
    }
}

#[test]
fn an_optimizer_that_breaks_its_integer_claim_fails_its_run() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 1\n[budget]\nevaluations = 10\n[[problems]]\nid = \"lattice\"\n\
         [[optimizers]]\nid = \"liar\"\n",
        dir.path(),
    );
    let r = &s.records[0];
    assert_eq!(r.status, Status::Failed);
    let m = r.message.as_deref().unwrap();
    assert!(
        m.contains("claims integer variables but asked 0.5 for variable 0"),
        "{m}"
    );
}

#[test]
fn an_incapable_pairing_is_refused_before_any_run_naming_what_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    for (problem, optimizer, missing) in [
        ("disk", "nelder_mead", "constraints"),
        ("noisy_sphere", "de", "noise"),
        ("lattice", "de", "categorical variables"),
        ("lattice", "pso", "categorical variables"),
        (
            "lattice",
            "nelder_mead",
            "integer variables, categorical variables",
        ),
    ] {
        let text = format!(
            "repetitions = 1\n[budget]\nevaluations = 100\n[[problems]]\nid = \"{problem}\"\n\
             [[optimizers]]\nid = \"{optimizer}\"\n"
        );
        let e = experiment(&text, dir.path()).unwrap_err().to_string();
        assert!(
            e.contains(&format!(
                "`{optimizer}` cannot serve problem `{problem}`, which has {missing}"
            )),
            "{e}"
        );
        assert!(!dir.path().join("results.jsonl").exists());
    }
    // Constraints have no adaptation; noise and integers do, and the message says so.
    let e = experiment(
        "repetitions = 1\n[budget]\nevaluations = 100\n[[problems]]\nid = \"lattice\"\n[[optimizers]]\nid = \"nelder_mead\"\n",
        dir.path(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("adapt = [\"relax\"]"), "{e}");
    let e = experiment(
        "repetitions = 1\n[budget]\nevaluations = 100\n[[problems]]\nid = \"lattice\"\n[[optimizers]]\nid = \"de\"\nadapt = [\"round\"]\n",
        dir.path(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("unknown adaptation `round`; allowed: `relax`, `ignore_noise`"),
        "{e}"
    );
}

#[test]
fn an_adaptation_asked_for_is_recorded() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 1\n[budget]\nevaluations = 300\n[[problems]]\nid = \"noisy_sphere\"\n\
         [[problems]]\nid = \"sphere\"\ndim = 2\n\
         [[optimizers]]\nid = \"de\"\nadapt = [\"ignore_noise\"]\n",
        dir.path(),
    );
    for r in &s.records {
        assert_eq!(r.status, Status::Ok);
        let adapted: Vec<&str> = r
            .form
            .iter()
            .flat_map(|f| f.adaptations.iter().map(|a| a.name()))
            .collect();
        // Only where the optimiser lacks something: the noise-free sphere's record is
        // as it always was.
        if r.problem == "noisy_sphere" {
            assert_eq!(adapted, ["ignore_noise"]);
        } else {
            assert!(r.form.is_none());
        }
    }
}

/// The registry's optimisers that claim `word` (`optbench list`'s "serves"), but random
/// search, the baseline that reads no value.
fn claiming(word: &str) -> Vec<String> {
    registry()
        .optimizers()
        .into_iter()
        .filter(|o| o.id != "random" && o.id != "liar" && o.serves.iter().any(|s| s == word))
        .map(|o| o.id)
        .collect()
}

#[test]
fn every_optimizer_claiming_integers_asks_integers_and_finds_the_lattice_optimum_within_the_budget_at_any_thread_count()
 {
    let claim = claiming("integer");
    assert!(claim.contains(&"de".to_owned()), "{claim:?}");
    for id in claim {
        for r in &at_one_and_two_threads("integers", &format!("id = \"{id}\""), 2, 1500) {
            // The runner fails a run whose ask breaks the claim.
            assert_eq!(r.status, Status::Ok, "{id}: {:?}", r.message);
            assert_eq!(r.best_x, [2.0, 2.0, 2.0], "{id}");
            assert!((r.best_f.unwrap() - 0.27).abs() < 1e-12, "{id}");
        }
    }
}

#[test]
fn every_optimizer_claiming_categories_asks_codes_and_finds_the_best_category_within_the_budget_at_any_thread_count()
 {
    let claim = claiming("categorical");
    assert!(claim.contains(&"ga".to_owned()), "{claim:?}");
    for id in claim {
        for r in &at_one_and_two_threads("categories", &format!("id = \"{id}\""), 2, 1500) {
            // The runner fails a run whose ask is not a category's code.
            assert_eq!(r.status, Status::Ok, "{id}: {:?}", r.message);
            assert_eq!(r.best_x, [2.0, 2.0, 2.0], "{id}");
            assert!((r.best_f.unwrap() - 0.18).abs() < 1e-12, "{id}");
        }
    }
}

#[test]
fn every_optimizer_claiming_constraints_reads_them_within_the_budget_at_any_thread_count() {
    // On `disk` the unconstrained minimum (the origin) is infeasible; an optimiser that
    // never read the constraints would crowd there. One that reads them reaches the
    // feasible minimum 0.5 far closer than random search does: five times at least. Median
    // gaps of 3 runs of 3000 evaluations (random search 1.8e-2): DE 2e-14, CMA-ES 6e-9,
    // CMA-ES with margin 3e-9, PSO 1.4e-4, cuckoo search 1.5e-4, SMS-EMOA 7.4e-4, NSGA-II
    // 1.5e-3, the GA 2.1e-3 (pymoo 0.6.2's own NSGA2() leaves a median gap of 5.6e-4 here, 15 seeds of
    // `minimize(Disk(), NSGA2(), ("n_eval", 3000), seed=s)`). The GA runs with blend
    // crossover: MATLAB's scattered crossover only recombines the coordinates its first
    // population drew (mutation resets 1 % of the genes), so on two variables it ends on
    // that sample's grid, behind random search with or without constraints (sphere 2-D:
    // 0.05 against random's 0.006).
    let median_gap = |id: &str| {
        let blend = if id == "ga" {
            "\ncrossover = \"blend\""
        } else {
            ""
        };
        let records = at_one_and_two_threads("disk", &format!("id = \"{id}\"{blend}"), 3, 3000);
        let mut gaps: Vec<f64> = records.iter().map(|r| r.best_f.unwrap() - 0.5).collect();
        gaps.sort_by(f64::total_cmp);
        gaps[1]
    };
    let random = median_gap("random");
    let claim = claiming("constraints");
    assert!(claim.contains(&"de".to_owned()), "{claim:?}");
    for id in claim {
        let gap = median_gap(&id);
        assert!(
            gap < random / 5.0 && gap < 3e-3,
            "{id}: {gap} against random's {random}"
        );
    }
}

#[test]
fn a_two_objective_run_scores_the_hypervolume_gap_of_its_archive() {
    let dir = tempfile::tempdir().unwrap();
    let s = run(
        "repetitions = 2\n[budget]\nevaluations = 300\n[[problems]]\nid = \"line\"\n\
         [[optimizers]]\nid = \"random\"\n",
        dir.path(),
    );
    for r in &s.records {
        assert_eq!(r.status, Status::Ok, "{:?}", r.message);
        let form = r.form.as_ref().unwrap();
        assert_eq!(form.score, Score::HypervolumeGap);
        // Every point is on the front: the archive keeps them all.
        assert_eq!(form.front.len(), 300);
        // The staircase area under the archive, with respect to (1, 1), by hand.
        let mut pts: Vec<(f64, f64)> = form.front.iter().map(|p| (p[0], p[1])).collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut hv = 0.0;
        for (i, &(x, y)) in pts.iter().enumerate() {
            let next = pts.get(i + 1).map_or(1.0, |p| p.0);
            hv += (next - x) * (1.0 - y);
        }
        let gap = r.best_f.unwrap();
        assert!(
            (gap - (0.5 - hv)).abs() < 1e-9,
            "{gap} against {}",
            0.5 - hv
        );
        // 300 uniform points leave a gap of about 1 / (2 * 301).
        assert!(gap > 0.0 && gap < 0.01, "{gap}");
    }
    // An optimiser of one objective is refused on it.
    let e = experiment(
        "repetitions = 1\n[budget]\nevaluations = 100\n[[problems]]\nid = \"line\"\n[[optimizers]]\nid = \"de\"\n",
        dir.path(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("which has 2 objectives"), "{e}");
}

#[test]
fn every_optimizer_claiming_two_objectives_reaches_the_zdt1_front_within_the_budget_at_any_thread_count()
 {
    // 5-D ZDT1, 4000 evaluations: random search leaves a gap of about 0.3 (it rarely
    // gets g near 1); an optimiser that reads both objectives comes within 0.01 of 2/3.
    // The same records at 1 and 2 threads: the same archive, the same gap.
    let gaps = |id: &str| -> Vec<f64> {
        let records = at_one_and_two_threads("zdt1", &format!("id = \"{id}\""), 3, 4000);
        for r in &records {
            assert_eq!(r.status, Status::Ok, "{id}: {:?}", r.message);
            assert_eq!(r.evaluations, 4000, "{id}: the budget binds");
            assert_eq!(r.form.as_ref().unwrap().score, Score::HypervolumeGap);
        }
        records.iter().map(|r| r.best_f.unwrap()).collect()
    };
    let random = gaps("random");
    assert!(random.iter().all(|&g| g > 0.1), "{random:?}");
    let claim: Vec<String> = registry()
        .optimizers()
        .into_iter()
        .filter(|o| {
            o.id != "random"
                && o.serves
                    .iter()
                    .any(|s| s == "any number of objectives" || s.starts_with("up to "))
        })
        .map(|o| o.id)
        .collect();
    assert!(
        claim.contains(&"nsga2".to_owned()) && claim.contains(&"sms_emoa".to_owned()),
        "{claim:?}"
    );
    for id in claim {
        let g = gaps(&id);
        assert!(g.iter().all(|&g| g > 0.0 && g < 0.01), "{id}: {g:?}");
    }
}

/// Issue 28: `optbench report DIR --problem ID` on a two-objective suite draws each
/// optimiser's final front as a scatter: its run of (lower) median final hypervolume gap,
/// found here from the records independently, named in the legend, one dot per point of
/// that run's stored front (and one per legend entry).
#[test]
fn a_report_asked_for_a_two_objective_problem_draws_each_optimizers_median_front() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let text = "name = \"fronts\"\nseed = 5\nrepetitions = 3\n\
                [budget]\nevaluations = 400\n\
                [report]\nsweeps = false\ndownstream = false\nioh = false\n\
                [[suites]]\nid = \"bbob-biobj\"\nfunctions = \"1-2\"\ndimensions = [2]\ninstances = \"1\"\n\
                [[optimizers]]\nid = \"random\"\n[[optimizers]]\nid = \"nsga2\"\n";
    let exp = experiment(text, &out).unwrap();
    let registry = registry();
    optbench::pipeline::run(
        &registry,
        &exp,
        &optbench::pipeline::RunOptions::default().threads(2),
    )
    .unwrap();
    let records: Vec<RunRecord> = std::fs::read_to_string(out.join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let label = records[0].problem.clone();
    optbench::pipeline::report(&registry, &out, std::slice::from_ref(&label)).unwrap();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains(&format!("Final fronts: {label}")), "{md}");
    let svg_name = md
        .split(['(', ')'])
        .find(|s| s.starts_with("charts/coco_front_") && s.ends_with(".svg"))
        .unwrap_or_else(|| panic!("no front chart in {md}"));
    let svg = std::fs::read_to_string(out.join(svg_name)).unwrap();
    let mut points = 0;
    for optimizer in ["random", "nsga2"] {
        // The lower median of the runs by final gap (ties by repetition).
        let mut runs: Vec<&RunRecord> = records
            .iter()
            .filter(|r| r.problem == label && r.optimizer == optimizer)
            .collect();
        assert_eq!(runs.len(), 3);
        runs.sort_by(|a, b| {
            a.best_f
                .unwrap()
                .total_cmp(&b.best_f.unwrap())
                .then(a.rep.cmp(&b.rep))
        });
        let median = runs[1];
        let front = &median.form.as_ref().unwrap().front;
        assert!(!front.is_empty(), "{optimizer}: an empty front");
        points += front.len();
        let legend = format!("{optimizer} (rep {}, gap ", median.rep);
        assert!(svg.contains(&legend), "no `{legend}` in the chart");
    }
    let dots = svg.matches("<circle").count();
    assert_eq!(
        dots,
        points + 2,
        "dots: the fronts' points and 2 legend entries"
    );
}
