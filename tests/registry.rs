//! The registry: every id and preset builds, every optimiser (built in, or registered by a
//! newcomer in one line) has the properties the runner relies on, parameters resolve in
//! layers, and bad specifications are errors naming what is allowed.

use optbench::Registry;
use optbench::registry::Spec;

fn spec(s: &str) -> Spec {
    s.parse().unwrap()
}

/// What every registered optimiser must show, whoever registered it: its id and every
/// preset build, it has a summary, and at its defaults and every preset it asks only
/// points inside the bounds (the runner checks each point and fails the run otherwise) on
/// boxes that are asymmetric, exclude the origin and differ per variable, spends no more
/// than the budget, and gives the same run for the same seed. Expectations are derived
/// from the registry, so a new optimiser passes without editing this file.
fn optimizer_properties(r: &Registry) {
    use optbench::experiment::Budget;
    use optbench::runner::{catch, drive};
    let boxes = [
        "sphere?dim=3&lower=[1,-4,0.5]&upper=[1.5,-3.9,5]",
        "rastrigin?dim=6&instance=2&lower=-0.01&upper=4",
    ];
    let budget = Budget {
        evaluations: 3_000,
        iterations: None,
    };
    for l in r.optimizers() {
        assert!(!l.summary.trim().is_empty(), "{}: no summary", l.id);
        let specs =
            std::iter::once(l.id.clone()).chain(l.presets.keys().map(|k| format!("{}@{k}", l.id)));
        for s in specs {
            let o = r.optimizer(&spec(&s)).unwrap();
            assert_eq!(o.label, s);
            for problem in boxes {
                let p = r.problem(&spec(problem)).unwrap();
                let run = |seed| {
                    catch(|| {
                        drive(
                            p.problem.as_ref(),
                            o.optimizer.as_ref(),
                            budget,
                            seed,
                            None,
                            None,
                        )
                        .map_err(|e| e.to_string())
                    })
                    .map_err(|e| e.to_string())
                    .and_then(|run| run)
                    .unwrap_or_else(|e| panic!("{s} on {problem}: {e}"))
                };
                for seed in 0..3 {
                    let out = run(seed);
                    assert!(out.evaluations > 0, "{s} on {problem}");
                    assert!(out.evaluations <= budget.evaluations, "{s} on {problem}");
                    assert!(p.problem.bounds().contains(&out.best_x), "{s} on {problem}");
                    assert_eq!(out, run(seed), "{s} on {problem}: seed {seed} twice");
                }
            }
        }
    }
}

#[test]
fn every_problem_id_and_preset_builds() {
    let r = Registry::default();
    for l in r.problems() {
        r.problem(&spec(&l.id)).unwrap();
        for p in l.presets.keys() {
            r.problem(&spec(&format!("{}@{p}", l.id))).unwrap();
        }
    }
}

/// The default registry holds every optimiser the optimizers crate lists, and each has
/// the properties.
#[test]
fn every_built_in_optimizer_has_the_properties() {
    struct Ids(Vec<&'static str>);
    impl optbench_optimizers::builtin::Visitor for Ids {
        fn visit<P: optbench_optimizers::builtin::Builtin>(&mut self) {
            self.0.push(P::ID);
        }
    }
    let mut listed = Ids(Vec::new());
    optbench_optimizers::for_each(&mut listed);
    let r = Registry::default();
    let mut held: Vec<String> = r.optimizers().into_iter().map(|l| l.id).collect();
    let mut listed: Vec<String> = listed.0.into_iter().map(str::to_owned).collect();
    held.sort();
    listed.sort();
    assert_eq!(held, listed);
    optimizer_properties(&r);
}

/// A newcomer's optimiser: the (1+1)-ES with the 1/5th success rule (Rechenberg 1973) of
/// `examples/custom-optimizer`, this very file, registered here the in-tree way.
#[path = "../examples/custom-optimizer/src/one_plus_one.rs"]
mod newcomer;

/// The optimiser's registry entry, stated beside it as an in-tree optimiser states it;
/// one line (`add_builtin`) then registers it.
impl optbench_optimizers::builtin::Builtin for newcomer::EsParams {
    type Optimizer = newcomer::OnePlusOne;
    const ID: &'static str = "one_plus_one";
    const SUMMARY: &'static str = "(1+1)-ES with the 1/5th success rule";
    fn presets() -> Vec<(&'static str, Self)> {
        vec![("wide", newcomer::EsParams { sigma0: 0.5 })]
    }
    fn build(self) -> optbench_core::Result<newcomer::OnePlusOne> {
        self.check()
    }
}

#[test]
fn an_optimizer_registered_with_one_line_has_the_properties() {
    let mut r = Registry::default();
    r.add_builtin::<newcomer::EsParams>();
    assert!(r.optimizers().iter().any(|l| l.id == "one_plus_one"));
    optimizer_properties(&r);
    // On the sphere it improves on its first point (the 1/5th rule works).
    let es = r.optimizer(&spec("one_plus_one")).unwrap();
    let p = r.problem(&spec("sphere?dim=4")).unwrap();
    let budget = optbench::experiment::Budget {
        evaluations: 2_000,
        iterations: None,
    };
    let out = optbench::runner::drive(
        p.problem.as_ref(),
        es.optimizer.as_ref(),
        budget,
        5,
        None,
        None,
    )
    .unwrap();
    let first = out.trace.first().unwrap().best;
    assert!(
        out.best_f.unwrap() < 1e-3 * first,
        "{} from {first}",
        out.best_f.unwrap()
    );
}

#[test]
fn parameters_resolve_defaults_then_preset_then_overrides() {
    let r = Registry::default();
    let o = r.optimizer(&spec("coa@paper?motion_coeff=2")).unwrap();
    assert_eq!(o.label, "coa@paper?motion_coeff=2");
    assert_eq!(o.params["motion_coeff"], 2); // the override
    assert_eq!(o.params["eggs_min"], 10); // the preset (PAPER.md Table 2)
    let d = r.optimizer(&spec("coa")).unwrap();
    assert_eq!(d.params["eggs_min"], 2); // Rajabioun's script default (COA.md section 4)
    assert_eq!(
        (&o.params["n_max"], &d.params["n_max"]),
        (&10.into(), &10.into())
    );
}

#[test]
fn bad_specifications_say_what_is_allowed() {
    let r = Registry::default();
    let e = r.optimizer(&spec("bfgs")).unwrap_err().to_string();
    assert!(e.contains("unknown optimizer `bfgs`"), "{e}");
    // Every id of the registry is listed, in order.
    let ids: Vec<String> = r.optimizers().into_iter().map(|o| o.id).collect();
    assert!(ids.len() >= 8 && e.contains(&ids.join(", ")), "{e}");
    let e = r.problem(&spec("path@s9")).unwrap_err().to_string();
    assert!(e.contains("`s9`") && e.contains("s1, s2, s3"), "{e}");
    let e = r
        .optimizer(&spec("ga?population=\"big\""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown parameter `population`"), "{e}");
    assert!("coa@".parse::<Spec>().is_err());
    assert!("coa?eggs".parse::<Spec>().is_err());
}

/// Every plugin type is `Send + Sync` (the runner shares problems and optimisers across
/// threads); checked at compile time.
#[test]
fn plugin_types_are_send_and_sync() {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<optbench_optimizers::coa::Coa>();
    send_sync::<optbench_optimizers::ga::Ga>();
    send_sync::<optbench_optimizers::random::RandomSearch>();
    send_sync::<optbench_problems::path::PathProblem>();
    send_sync::<optbench_problems::functions::Instance>();
    send_sync::<optbench_problems::robot::SmcTracking>();
    send_sync::<optbench::registry::BuiltProblem>();
    send_sync::<optbench::registry::BuiltOptimizer>();
}

/// The default registry holds every problem the problems crate lists, with its presets;
/// those that state file parameters find a scenario file beside the experiment file and
/// report it as an input (copied with the results, part of the fingerprint).
#[test]
fn every_listed_problem_is_registered_with_its_files() {
    use optbench_problems::builtin::{Builtin, Visitor};
    #[derive(Default)]
    struct Listed(Vec<(&'static str, usize, &'static [&'static str])>);
    impl Visitor for Listed {
        fn visit<P: Builtin>(&mut self) {
            self.0.push((P::ID, P::presets().len(), P::FILE_PARAMS));
        }
    }
    let mut listed = Listed::default();
    optbench_problems::for_each(&mut listed);
    assert!(!listed.0.is_empty());
    let r = Registry::default();
    let held = r.problems();
    let dir = tempfile::tempdir().unwrap();
    let s2 = concat!(env!("CARGO_MANIFEST_DIR"), "/problems/scenarios/s2.toml");
    std::fs::copy(s2, dir.path().join("mine.toml")).unwrap();
    let files = optbench_store::inputs::Locator::beside(
        &dir.path().join("experiment.toml"),
        &Default::default(),
    );
    for (id, presets, file_params) in listed.0 {
        let l = held
            .iter()
            .find(|l| l.id == id)
            .unwrap_or_else(|| panic!("{id}"));
        assert_eq!(l.presets.len(), presets, "{id}");
        for key in file_params {
            let (_, inputs) = r
                .problem_in(&spec(&format!("{id}?{key}=mine.toml")), &files)
                .unwrap_or_else(|e| panic!("{id}?{key}=mine.toml: {e}"));
            assert_eq!(inputs.len(), 1, "{id}: {inputs:?}");
        }
    }
}

/// A newcomer's problem (Booth's function, minimum 0 at (1, 3)) states its registry entry
/// beside itself and registers with one line.
mod newcomer_problem {
    use optbench_core::prelude::*;
    use serde::{Deserialize, Serialize};

    /// Parameters of Booth's function.
    #[derive(Debug, Clone, Serialize, Deserialize)]
    #[serde(deny_unknown_fields, default)]
    pub struct BoothParams {
        /// Half the width of the box `[-w, w]^2`, > 0.
        half_width: f64,
    }

    impl Default for BoothParams {
        fn default() -> Self {
            BoothParams { half_width: 10.0 }
        }
    }

    impl optbench_problems::builtin::Builtin for BoothParams {
        type Problem = Booth;
        const ID: &'static str = "booth";
        const SUMMARY: &'static str = "Booth's function on [-w, w]^2; minimum 0 at (1, 3)";
        fn presets() -> Vec<(&'static str, Self)> {
            vec![("narrow", BoothParams { half_width: 5.0 })]
        }
        fn build(self) -> Result<Booth, Error> {
            let w = self.half_width;
            if !(w > 0.0 && w.is_finite()) {
                return Err(Error::param("half_width", w, "a finite number > 0"));
            }
            Ok(Booth {
                bounds: Bounds::new(vec![-w; 2], vec![w; 2])?,
            })
        }
    }

    /// Booth's function.
    #[derive(Debug)]
    pub struct Booth {
        bounds: Bounds,
    }

    impl Problem for Booth {
        fn id(&self) -> &str {
            "booth"
        }
        fn bounds(&self) -> &Bounds {
            &self.bounds
        }
        fn evaluate(&self, x: &[f64]) -> f64 {
            (x[0] + 2.0 * x[1] - 7.0).powi(2) + (2.0 * x[0] + x[1] - 5.0).powi(2)
        }
    }
}

#[test]
fn a_problem_registered_with_one_line_builds_with_its_presets() {
    let mut r = Registry::default();
    r.add_builtin_problem::<newcomer_problem::BoothParams>();
    let l = r.problems().into_iter().find(|l| l.id == "booth").unwrap();
    assert_eq!(l.defaults, serde_json::json!({"half_width": 10.0}));
    let p = r.problem(&spec("booth@narrow")).unwrap();
    assert_eq!(p.problem.bounds().lower(), &[-5.0, -5.0]);
    // Booth's closed form: 0 at (1, 3), (0 + 0 - 7)^2 + (0 + 0 - 5)^2 = 74 at the origin.
    assert_eq!(p.problem.evaluate(&[1.0, 3.0]), 0.0);
    assert_eq!(p.problem.evaluate(&[0.0, 0.0]), 74.0);
    let refused = r
        .problem(&spec("booth?half_width=0"))
        .unwrap_err()
        .to_string();
    assert!(refused.contains("half_width"), "{refused}");
}
