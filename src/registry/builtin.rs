//! The built-in plugins: one line per problem or optimiser.

use super::Registry;
use optbench_optimizers::cmaes::CmaesParams;
use optbench_optimizers::coa::CoaParams;
use optbench_optimizers::cuckoo_search::CuckooParams;
use optbench_optimizers::de::DeParams;
use optbench_optimizers::ga::GaParams;
use optbench_optimizers::nelder_mead::NelderMeadParams;
use optbench_optimizers::pso::PsoParams;
use optbench_optimizers::random::RandomParams;
use optbench_problems::bbob::{BbobParams, BbobProblem, MixintParams, MixintProblem, Suite};
use optbench_problems::functions::{Function, FunctionParams, Instance};
use optbench_problems::path::{PathParams, PathProblem};

impl Default for Registry {
    /// Every problem and optimiser that ships with optbench.
    fn default() -> Self {
        let mut r = Registry::empty();
        // Problems.
        for f in Function::ALL {
            r.add_problem(f.name(), f.summary(), FunctionParams::presets(), move |p| {
                Instance::new(f, p)
            });
        }
        r.add_problem(
            "bbob",
            "COCO's noiseless BBOB suite, equal to cocoex: function 1-24, dim, instance",
            Vec::<(&str, BbobParams)>::new(),
            BbobProblem::new,
        );
        r.add_problem(
            "bbob-boxed",
            "COCO's bbob-boxed suite, equal to cocoex: bbob with optima anywhere in [-5,5]^d, +inf outside",
            Vec::<(&str, BbobParams)>::new(),
            |p| BbobProblem::in_suite(Suite::Boxed, p),
        );
        r.add_problem(
            "bbob-largescale",
            "COCO's bbob-largescale suite, equal to cocoex: permuted block rotations, dim 20-640",
            Vec::<(&str, BbobParams)>::new(),
            |p| BbobProblem::in_suite(Suite::LargeScale, p),
        );
        r.add_problem(
            "bbob-mixint",
            "COCO's bbob-mixint suite, equal to cocoex: 4/5 of the variables integer, rounded by the problem",
            Vec::<(&str, MixintParams)>::new(),
            |p: MixintParams| MixintProblem::new(p.0),
        );
        r.add_problem(
            "path",
            "the paper's spline path planning among obstacles (n control points, nop samples)",
            ["s1", "s2", "s3"]
                .map(|s| (s, PathParams::scenario(s)))
                .into(),
            PathProblem::new,
        );
        r.file_param("path", "scenario");
        r.add_section(crate::paper::PaperClaims, &["path"]);
        // Optimizers.
        r.add_optimizer(
            "coa",
            "Cuckoo Optimization Algorithm, Rajabioun's original script (COA.md §2)",
            vec![
                ("paper", CoaParams::paper()),
                ("paper_text", CoaParams::paper_text()),
            ],
            CoaParams::check,
        );
        r.add_optimizer(
            "ga",
            "real-coded genetic algorithm, MATLAB `ga` semantics (COA.md §10)",
            vec![
                ("paper", GaParams::paper()),
                ("textbook", GaParams::textbook()),
            ],
            GaParams::check,
        );
        r.add_optimizer(
            "de",
            "differential evolution, SciPy `differential_evolution` defaults (best1bin, immediate)",
            vec![
                ("storn_price", DeParams::storn_price()),
                ("storn_price_fast", DeParams::storn_price_fast()),
            ],
            DeParams::check,
        );
        r.add_optimizer(
            "nelder_mead",
            "Nelder-Mead simplex, SciPy's with adaptive coefficients, clipping and restarts",
            vec![("classic", NelderMeadParams::classic())],
            NelderMeadParams::check,
        );
        r.add_optimizer(
            "pso",
            "Standard PSO 2011 (Clerc), adaptive random topology",
            vec![("async", PsoParams::asynchronous())],
            PsoParams::check,
        );
        r.add_optimizer(
            "cmaes",
            "CMA-ES as in Hansen's tutorial (2016), pycma's bound transform, IPOP as a preset",
            vec![("ipop", CmaesParams::ipop())],
            CmaesParams::check,
        );
        r.add_optimizer(
            "cuckoo_search",
            "Yang and Deb's cuckoo search (2009), Levy flights by Mantegna",
            vec![],
            CuckooParams::check,
        );
        r.add_optimizer(
            "random",
            "uniform random search (baseline)",
            vec![
                ("paper", RandomParams::paper()),
                ("coa_paper", RandomParams::coa_paper()),
            ],
            RandomParams::check,
        );
        r.mark_stock();
        r
    }
}
