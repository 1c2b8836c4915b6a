//! The built-in registry: every id and preset builds, parameters resolve in layers, and
//! bad specifications are errors naming what is allowed.

use optbench::Registry;
use optbench::registry::Spec;

fn spec(s: &str) -> Spec {
    s.parse().unwrap()
}

#[test]
fn every_id_and_preset_builds() {
    let r = Registry::default();
    let mut built = 0;
    for l in r.problems() {
        r.problem(&spec(&l.id)).unwrap();
        for p in l.presets.keys() {
            r.problem(&spec(&format!("{}@{p}", l.id))).unwrap();
            built += 1;
        }
    }
    for l in r.optimizers() {
        r.optimizer(&spec(&l.id)).unwrap();
        for p in l.presets.keys() {
            r.optimizer(&spec(&format!("{}@{p}", l.id))).unwrap();
            built += 1;
        }
    }
    // 12 functions x 2 presets + path's 3 + coa's 2 + ga's 2 + random's 2
    // + de's 2 + nelder_mead's 1 + pso's 1 + cmaes's 1.
    assert_eq!(built, 12 * 2 + 3 + 2 + 2 + 2 + 2 + 1 + 1 + 1);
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
    assert!(
        e.contains("unknown optimizer `bfgs`")
            && e.contains("cmaes, coa, cuckoo_search, de, ga, nelder_mead, pso, random"),
        "{e}"
    );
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

/// Every registered optimiser, at its defaults and every preset, asks only points inside
/// the bounds (the runner checks each point and fails the run otherwise), on boxes that
/// are asymmetric, exclude the origin and differ per variable, for several seeds.
#[test]
fn every_optimizer_asks_only_points_inside_the_bounds() {
    use optbench::experiment::Budget;
    use optbench::runner::{catch, drive};
    let r = Registry::default();
    let boxes = [
        "sphere?dim=3&lower=[1,-4,0.5]&upper=[1.5,-3.9,5]",
        "rastrigin?dim=6&instance=2&lower=-0.01&upper=4",
    ];
    let budget = Budget {
        evaluations: 3_000,
        iterations: None,
    };
    for problem in boxes {
        let p = r.problem(&spec(problem)).unwrap();
        for l in r.optimizers() {
            let specs = std::iter::once(l.id.clone())
                .chain(l.presets.keys().map(|k| format!("{}@{k}", l.id)));
            for s in specs {
                let o = r.optimizer(&spec(&s)).unwrap();
                for seed in 0..3 {
                    let out = catch(|| {
                        drive(
                            p.problem.as_ref(),
                            o.optimizer.as_ref(),
                            budget,
                            seed,
                            None,
                            None,
                        )
                    })
                    .map(|run| run.map_err(|e| e.to_string()));
                    let out = out
                        .and_then(|run| run)
                        .unwrap_or_else(|e| panic!("{s} on {problem}: {e}"));
                    assert!(out.evaluations > 0, "{s} on {problem}");
                    assert!(p.problem.bounds().contains(&out.best_x), "{s} on {problem}");
                }
            }
        }
    }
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
