//! Parameter checks: one test per invariant, each checking that the error names the
//! offending parameter; presets; serde spelling (snake_case enums, unknown keys refused).

use optbench_core::Error;
use optbench_optimizers::cmaes::{CmaesParams, Restarts};
use optbench_optimizers::coa::{CapPolicy, CoaParams, ElitePolicy, Variant};
use optbench_optimizers::cuckoo_search::CuckooParams;
use optbench_optimizers::ga::{GaParams, Scheme};
use optbench_optimizers::random::RandomParams;

fn key_of(e: Error) -> String {
    match e {
        Error::Param { key, .. } => key,
        other => panic!("not a parameter error: {other}"),
    }
}

/// `invalid!(test_name, Params { field: value, ..base }, "key")`: the check fails
/// naming `key`.
macro_rules! invalid {
    ($name:ident, $params:expr, $key:literal) => {
        #[test]
        fn $name() {
            let err = $params.check().map(|_| ()).unwrap_err();
            assert!(err.to_string().contains($key), "{err}");
            assert_eq!(key_of(err), $key);
        }
    };
}

fn coa() -> CoaParams {
    CoaParams::default()
}
fn ga() -> GaParams {
    GaParams::default()
}

invalid!(coa_n_init_zero, CoaParams { n_init: 0, ..coa() }, "n_init");
invalid!(
    coa_n_max_below_n_init,
    CoaParams { n_max: 4, ..coa() },
    "n_max"
);
invalid!(
    coa_eggs_min_zero,
    CoaParams {
        eggs_min: 0,
        ..coa()
    },
    "eggs_min"
);
invalid!(
    coa_eggs_min_not_below_max,
    CoaParams {
        eggs_min: 4,
        ..coa()
    },
    "eggs_max"
);
invalid!(
    coa_max_iter_zero,
    CoaParams {
        max_iter: Some(0),
        ..coa()
    },
    "max_iter"
);
invalid!(
    coa_radius_zero,
    CoaParams {
        radius_coeff: 0.0,
        ..coa()
    },
    "radius_coeff"
);
invalid!(
    coa_radius_nan,
    CoaParams {
        radius_coeff: f64::NAN,
        ..coa()
    },
    "radius_coeff"
);
invalid!(
    coa_motion_negative,
    CoaParams {
        motion_coeff: -1.0,
        ..coa()
    },
    "motion_coeff"
);
invalid!(
    coa_clusters_zero,
    CoaParams {
        n_clusters: 0,
        ..coa()
    },
    "n_clusters"
);
invalid!(
    coa_var_tol_negative,
    CoaParams {
        var_tol: -1e-3,
        ..coa()
    },
    "var_tol"
);
invalid!(
    coa_accuracy_infinite,
    CoaParams {
        accuracy: Some(f64::NEG_INFINITY),
        ..coa()
    },
    "accuracy"
);
invalid!(
    coa_kill_frac_one,
    CoaParams {
        kill_frac: 1.0,
        ..coa()
    },
    "kill_frac"
);
invalid!(
    coa_omega_above_pi,
    CoaParams {
        omega: 4.0,
        ..coa()
    },
    "omega"
);

invalid!(
    ga_pop_size_one,
    GaParams {
        pop_size: 1,
        ..ga()
    },
    "pop_size"
);
invalid!(
    ga_max_iter_zero,
    GaParams {
        max_iter: Some(0),
        ..ga()
    },
    "max_iter"
);
invalid!(
    ga_elites_fill_population,
    GaParams {
        elite_count: Some(50),
        ..ga()
    },
    "elite_count"
);
invalid!(
    ga_crossover_above_one,
    GaParams {
        crossover_fraction: 1.5,
        ..ga()
    },
    "crossover_fraction"
);
invalid!(
    ga_crossover_negative,
    GaParams {
        crossover_fraction: -0.1,
        ..ga()
    },
    "crossover_fraction"
);
invalid!(
    ga_mutation_above_one,
    GaParams {
        mutation_rate: 2.0,
        ..ga()
    },
    "mutation_rate"
);

invalid!(
    random_batch_zero,
    RandomParams {
        batch: 0,
        max_iter: None
    },
    "batch"
);
invalid!(
    random_max_iter_zero,
    RandomParams {
        batch: 1,
        max_iter: Some(0)
    },
    "max_iter"
);

/// The boundary values that are allowed.
#[test]
fn boundary_values_are_accepted() {
    assert!(
        CoaParams {
            n_max: 5,
            eggs_min: 3,
            ..coa()
        }
        .check()
        .is_ok()
    );
    assert!(
        CoaParams {
            kill_frac: 0.0,
            omega: std::f64::consts::PI,
            var_tol: 0.0,
            ..coa()
        }
        .check()
        .is_ok()
    );
    assert!(
        GaParams {
            elite_count: Some(0),
            crossover_fraction: 1.0,
            mutation_rate: 0.0,
            ..ga()
        }
        .check()
        .is_ok()
    );
    assert!(
        GaParams {
            elite_count: Some(49),
            crossover_fraction: 0.0,
            ..ga()
        }
        .check()
        .is_ok()
    );
}

/// The presets hold PAPER.md's Table 2 and 3 values and the script's defaults.
#[test]
fn presets_match_the_paper() {
    let c = CoaParams::default();
    assert_eq!(
        (c.n_init, c.n_max, c.eggs_min, c.eggs_max, c.max_iter),
        (5, 10, 2, 4, None)
    );
    assert_eq!(
        (c.radius_coeff, c.motion_coeff, c.n_clusters),
        (5.0, 9.0, 1)
    );
    let p = CoaParams::paper();
    assert_eq!(
        (p.n_init, p.n_max, p.eggs_min, p.eggs_max, p.max_iter),
        (5, 10, 10, 15, Some(400))
    );
    assert_eq!(
        (p.radius_coeff, p.motion_coeff, p.variant),
        (0.5, 9.0, Variant::Original)
    );
    let t = CoaParams::paper_text();
    assert_eq!(
        (t.variant, t.cap, t.eggs_min, t.eggs_max),
        (Variant::PaperText, CapPolicy::EveryIteration, 10, 15)
    );
    let g = GaParams::paper();
    assert_eq!(
        (
            g.pop_size,
            g.crossover_fraction,
            g.mutation_rate,
            g.max_iter
        ),
        (200, 0.8, 0.04, Some(400))
    );
    assert_eq!((g.elites(), g.scheme), (10, Scheme::Matlab));
    assert_eq!(GaParams::textbook().elites(), 2);
    let r = RandomParams::paper();
    assert_eq!(r.batch as u64 * r.max_iter.unwrap(), 76_200);
    for p in [
        CoaParams::default(),
        CoaParams::paper(),
        CoaParams::paper_text(),
    ] {
        p.check().unwrap();
    }
    for p in [GaParams::default(), GaParams::paper(), GaParams::textbook()] {
        p.check().unwrap();
    }
}

/// Enums are spelled in snake_case, missing keys take their defaults, unknown keys fail.
#[test]
fn serde_spelling() {
    let p: CoaParams = serde_json::from_str(
        r#"{"variant":"paper_text","cap":"every_iteration","elite":"scaled_by_u","egg_count":"matlab_floor","eggs_min":3}"#,
    )
    .unwrap();
    assert_eq!(p.variant, Variant::PaperText);
    assert_eq!(p.elite, ElitePolicy::ScaledByU);
    assert_eq!(p.eggs_min, 3);
    assert_eq!(p.n_max, 10);
    assert!(serde_json::from_str::<CoaParams>(r#"{"egg":3}"#).is_err());
    let g: GaParams = serde_json::from_str(r#"{"scheme":"textbook","crossover":"blend"}"#).unwrap();
    assert_eq!(g.scheme, Scheme::Textbook);
    assert!(serde_json::from_str::<GaParams>(r#"{"population":3}"#).is_err());
    // Round trip, as the registry stores resolved parameters.
    let back: CoaParams =
        serde_json::from_value(serde_json::to_value(CoaParams::paper()).unwrap()).unwrap();
    assert_eq!(back, CoaParams::paper());
}

/// The optimisers are `Send + Sync` and their runs `Send + Clone` (checked at compile time).
#[test]
fn auto_traits() {
    fn optimizer<T: Send + Sync + Clone + std::fmt::Debug>() {}
    fn run<T: Send + Clone + std::fmt::Debug>() {}
    optimizer::<optbench_optimizers::coa::Coa>();
    optimizer::<optbench_optimizers::ga::Ga>();
    optimizer::<optbench_optimizers::random::RandomSearch>();
    run::<optbench_optimizers::coa::CoaRun>();
    run::<optbench_optimizers::ga::GaRun>();
    optimizer::<optbench_optimizers::de::De>();
    optimizer::<optbench_optimizers::nelder_mead::NelderMead>();
    optimizer::<optbench_optimizers::pso::Pso>();
    run::<optbench_optimizers::de::DeRun>();
    run::<optbench_optimizers::nelder_mead::NelderMeadRun>();
    run::<optbench_optimizers::pso::PsoRun>();
    optimizer::<optbench_optimizers::cmaes::Cmaes>();
    run::<optbench_optimizers::cmaes::CmaesRun>();
    optimizer::<optbench_optimizers::cuckoo_search::CuckooSearch>();
    run::<optbench_optimizers::cuckoo_search::CuckooRun>();
}

fn cmaes() -> CmaesParams {
    CmaesParams::default()
}
fn cuckoo() -> CuckooParams {
    CuckooParams::default()
}

invalid!(
    cmaes_popsize_one,
    CmaesParams {
        popsize: Some(1),
        ..cmaes()
    },
    "popsize"
);
invalid!(
    cmaes_sigma0_zero,
    CmaesParams {
        sigma0: 0.0,
        ..cmaes()
    },
    "sigma0"
);
invalid!(
    cmaes_sigma0_inf,
    CmaesParams {
        sigma0: f64::INFINITY,
        ..cmaes()
    },
    "sigma0"
);
invalid!(
    cmaes_incpopsize_one,
    CmaesParams {
        incpopsize: 1.0,
        ..cmaes()
    },
    "incpopsize"
);
invalid!(
    cmaes_tolfun_negative,
    CmaesParams {
        tolfun: -1.0,
        ..cmaes()
    },
    "tolfun"
);
invalid!(
    cmaes_tolx_nan,
    CmaesParams {
        tolx: f64::NAN,
        ..cmaes()
    },
    "tolx"
);
invalid!(
    cmaes_tolconditioncov_one,
    CmaesParams {
        tolconditioncov: 1.0,
        ..cmaes()
    },
    "tolconditioncov"
);
invalid!(
    cmaes_max_iter_zero,
    CmaesParams {
        max_iter: Some(0),
        ..cmaes()
    },
    "max_iter"
);
invalid!(
    cuckoo_one_nest,
    CuckooParams {
        nests: 1,
        ..cuckoo()
    },
    "nests"
);
invalid!(
    cuckoo_pa_above_one,
    CuckooParams {
        pa: 1.5,
        ..cuckoo()
    },
    "pa"
);
invalid!(
    cuckoo_beta_two,
    CuckooParams {
        beta: 2.0,
        ..cuckoo()
    },
    "beta"
);
invalid!(
    cuckoo_alpha_zero,
    CuckooParams {
        alpha: 0.0,
        ..cuckoo()
    },
    "alpha"
);
invalid!(
    cuckoo_max_iter_zero,
    CuckooParams {
        max_iter: Some(0),
        ..cuckoo()
    },
    "max_iter"
);

/// The defaults are the sources' (Hansen 2016 and pycma; Yang and Deb 2009), the
/// boundary values are accepted, the `ipop` preset only switches restarts on, and the
/// serde spelling is snake_case with unknown keys refused.
#[test]
fn cmaes_and_cuckoo_defaults_presets_and_spelling() {
    let d = cmaes();
    assert_eq!(
        (d.popsize, d.sigma0, d.active, d.restarts),
        (None, 0.3, true, Restarts::None)
    );
    assert_eq!((d.tolfun, d.tolx, d.tolconditioncov), (1e-11, 1e-11, 1e14));
    assert_eq!(
        CmaesParams {
            restarts: Restarts::Ipop,
            ..cmaes()
        },
        CmaesParams::ipop()
    );
    CmaesParams {
        popsize: Some(2),
        tolfun: 0.0,
        tolx: 0.0,
        tolconditioncov: f64::INFINITY,
        ..cmaes()
    }
    .check()
    .unwrap();
    let c = cuckoo();
    assert_eq!(
        (c.nests, c.pa, c.beta, c.alpha, c.max_iter),
        (25, 0.25, 1.5, 0.01, None)
    );
    CuckooParams {
        nests: 2,
        pa: 0.0,
        beta: 0.3,
        ..cuckoo()
    }
    .check()
    .unwrap();
    CuckooParams {
        pa: 1.0,
        beta: 1.99,
        ..cuckoo()
    }
    .check()
    .unwrap();
    let p: CmaesParams = serde_json::from_str(r#"{"restarts":"ipop","popsize":12}"#).unwrap();
    assert_eq!((p.restarts, p.popsize), (Restarts::Ipop, Some(12)));
    assert!(serde_json::from_str::<CmaesParams>(r#"{"lambda":12}"#).is_err());
    assert!(serde_json::from_str::<CmaesParams>(r#"{"restarts":"bipop"}"#).is_err());
    assert!(serde_json::from_str::<CuckooParams>(r#"{"n":25}"#).is_err());
}
