//! The built-in plugins: one line per problem; the optimisers as the optimizers crate
//! lists them (`optbench_optimizers::for_each`, one line each there).

use super::Registry;
use optbench_optimizers::builtin::{Builtin, Visitor};
use optbench_problems::bbob::{
    BbobParams, BbobProblem, BiobjProblem, BiobjSuite, ConstrainedProblem, MixintParams,
    MixintProblem, NoisyParams, NoisyProblem, Suite,
};
use optbench_problems::functions::{Function, FunctionParams, Instance};
use optbench_problems::path::{PathParams, PathProblem, PathTypedProblem};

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
            "bbob-noisy",
            "COCO's bbob-noisy suite, equal to cocoex: function 101-130, noisy values, scored noise-free",
            Vec::<(&str, NoisyParams)>::new(),
            |p: NoisyParams| NoisyProblem::new(p.0),
        );
        r.add_problem(
            "bbob-constrained",
            "COCO's bbob-constrained suite, equal to cocoex: function 1-54 (9 objectives x 6 numbers of linear constraints)",
            Vec::<(&str, BbobParams)>::new(),
            ConstrainedProblem::new,
        );
        r.add_problem(
            "bbob-biobj",
            "COCO's bbob-biobj suite, equal to cocoex: two objectives, function 1-55 (pairs of bbob functions)",
            Vec::<(&str, BbobParams)>::new(),
            |p| BiobjProblem::new(BiobjSuite::Biobj, p),
        );
        r.add_problem(
            "bbob-biobj-ext",
            "COCO's bbob-biobj-ext suite, equal to cocoex: two objectives, function 1-92",
            Vec::<(&str, BbobParams)>::new(),
            |p| BiobjProblem::new(BiobjSuite::Ext, p),
        );
        r.add_problem(
            "bbob-biobj-mixint",
            "COCO's bbob-biobj-mixint suite, equal to cocoex: two objectives, 4/5 of the variables integer",
            Vec::<(&str, MixintParams)>::new(),
            |p: MixintParams| BiobjProblem::new(BiobjSuite::Mixint, p.0),
        );
        // COCO's suites (every `[[suites]]` id) register the COCO section: runtime ECDFs
        // per dimension and function group, and the `coco/` export cocopp reads.
        r.add_section(optbench_report::coco::CocoSuites, &crate::suite::SUITES);
        r.add_problem(
            "path",
            "the paper's spline path planning among obstacles (n control points, nop samples)",
            ["s1", "s2", "s3"]
                .map(|s| (s, PathParams::scenario(s)))
                .into(),
            PathProblem::new,
        );
        r.file_param("path", "scenario");
        r.add_problem(
            "path-typed",
            "the paper's path planning with typed variables: k control points (integer, up to n), obstacles as constraints",
            ["s1", "s2", "s3"]
                .map(|s| (s, PathParams::scenario(s)))
                .into(),
            PathTypedProblem::new,
        );
        r.file_param("path-typed", "scenario");
        r.add_section(crate::paper::PaperClaims, &["path"]);
        // Optimizers: every one the optimizers crate lists (`optbench_optimizers::for_each`).
        optbench_optimizers::for_each(&mut AddOptimizer(&mut r));
        r.mark_stock();
        r
    }
}

/// Registers each optimiser the optimizers crate hands it.
struct AddOptimizer<'a>(&'a mut Registry);

impl Visitor for AddOptimizer<'_> {
    fn visit<P: Builtin>(&mut self) {
        self.0.add_builtin::<P>();
    }
}
