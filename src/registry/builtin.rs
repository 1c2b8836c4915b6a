//! The built-in plugins: the problems and optimisers as their crates list them
//! (`optbench_problems::for_each` and `optbench_optimizers::for_each`, one line each
//! there), the classic functions (one family, see below) and the report sections
//! registered for problems.

use super::Registry;
use optbench_optimizers::builtin::{Builtin as OptimizerBuiltin, Visitor as OptimizerVisitor};
use optbench_problems::builtin::{Builtin as ProblemBuiltin, Visitor as ProblemVisitor};
use optbench_problems::functions::{Function, FunctionParams, Instance};

impl Default for Registry {
    /// Every problem and optimiser that ships with optbench.
    fn default() -> Self {
        let mut r = Registry::empty();
        // The classic functions: one family of ids that share `FunctionParams` and differ
        // by a value of `Function`, not by a type, so not in the problems crate's list.
        for f in Function::ALL {
            r.add_problem(f.name(), f.summary(), FunctionParams::presets(), move |p| {
                Instance::new(f, p)
            });
        }
        // Problems: every one the problems crate lists (`optbench_problems::for_each`).
        optbench_problems::for_each(&mut AddProblem(&mut r));
        // COCO's suites (every `[[suites]]` id) register the COCO section: runtime ECDFs
        // per dimension and function group, and the `coco/` export cocopp reads.
        r.add_section(optbench_report::coco::CocoSuites, &crate::suite::SUITES);
        r.add_section(crate::paper::PaperClaims, &["path"]);
        // Optimizers: every one the optimizers crate lists (`optbench_optimizers::for_each`).
        optbench_optimizers::for_each(&mut AddOptimizer(&mut r));
        r.mark_stock();
        r
    }
}

impl Registry {
    /// Registers the problem of the parameters `P` ([`optbench_problems::builtin::Builtin`]:
    /// its id, summary, presets, file parameters and build), as the default registry
    /// registers every problem of the problems crate; [`Registry::add_builtin`] is the same
    /// for an optimiser.
    ///
    /// # Panics
    /// As [`Registry::add_problem`].
    pub fn add_builtin_problem<P: ProblemBuiltin>(&mut self) -> &mut Self {
        self.add_problem(P::ID, P::SUMMARY, P::presets(), P::build);
        for key in P::FILE_PARAMS {
            self.file_param(P::ID, key);
        }
        self
    }
}

/// Registers each problem the problems crate hands it.
struct AddProblem<'a>(&'a mut Registry);

impl ProblemVisitor for AddProblem<'_> {
    fn visit<P: ProblemBuiltin>(&mut self) {
        self.0.add_builtin_problem::<P>();
    }
}

/// Registers each optimiser the optimizers crate hands it.
struct AddOptimizer<'a>(&'a mut Registry);

impl OptimizerVisitor for AddOptimizer<'_> {
    fn visit<P: OptimizerBuiltin>(&mut self) {
        self.0.add_builtin::<P>();
    }
}
