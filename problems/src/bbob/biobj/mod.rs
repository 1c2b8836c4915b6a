//! COCO's two-objective suites bbob-biobj, bbob-biobj-ext and bbob-biobj-mixint: each
//! problem is two bbob problems of one dimension, minimised together (`suite_biobj.c`,
//! `suite_biobj_utilities.c`, `suite_biobj_mixint.c`, `coco_problem_stacked_allocate`).

mod pairs;
mod reference;

use super::mixint::MixintProblem;
use super::problem::{BbobParams, BbobProblem};
use super::suite::Suite;
use super::{MAX_DIM, MIXINT_MAX_DIM};
use optbench_core::front::Indicator;
use optbench_core::{Bounds, Domain, Error, Evaluation, Form, Noise, Problem, Region, Result};

/// The largest instance: its bbob instances, `2 i + 1` and up to 1000 more, stay within
/// bbob's [`MAX_INSTANCE`](super::MAX_INSTANCE).
pub const BIOBJ_MAX_INSTANCE: u32 = 99_000;

/// COCO's dimensions of bbob-biobj and bbob-biobj-ext.
const DIMENSIONS: [usize; 6] = [2, 3, 5, 10, 20, 40];

/// COCO's dimensions of bbob-biobj-mixint.
const MIXINT_DIMENSIONS: [usize; 6] = [5, 10, 20, 40, 80, 160];

/// The three two-objective COCO suites (COCO-SUITES.md).
///
/// ```
/// use optbench_problems::bbob::BiobjSuite;
/// assert_eq!(BiobjSuite::Ext.functions(), 92);
/// assert_eq!(BiobjSuite::Mixint.id(1, 5, 1), "bbob-biobj-mixint_f001_i01_d005");
/// assert_eq!(BiobjSuite::Ext.id(56, 5, 1), "bbob-biobj_f56_i01_d05");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BiobjSuite {
    /// `bbob-biobj`: 55 functions, the pairs (with repetition) of ten bbob functions
    /// (1, 2, 6, 8, 13, 14, 15, 17, 20, 21), in `[-100, 100]^d`.
    Biobj,
    /// `bbob-biobj-ext`: bbob-biobj's 55 and 37 more pairs of distinct functions of one
    /// bbob group. COCO gives its problems bbob-biobj's ids.
    Ext,
    /// `bbob-biobj-mixint`: bbob-biobj-ext's 92 pairs, each objective discretised as in
    /// bbob-mixint (four fifths of the variables integer, the functions bbob-largescale's
    /// from 50-D on) and scaled by bbob-mixint's factors.
    Mixint,
}

impl BiobjSuite {
    /// Every two-objective suite, in COCO's naming order.
    pub const ALL: [BiobjSuite; 3] = [BiobjSuite::Biobj, BiobjSuite::Ext, BiobjSuite::Mixint];

    /// COCO's name of the suite (also the registry id of its problems).
    pub fn name(self) -> &'static str {
        match self {
            BiobjSuite::Biobj => "bbob-biobj",
            BiobjSuite::Ext => "bbob-biobj-ext",
            BiobjSuite::Mixint => "bbob-biobj-mixint",
        }
    }

    /// The number of functions: 55, or 92 in bbob-biobj-ext and bbob-biobj-mixint.
    pub fn functions(self) -> u32 {
        match self {
            BiobjSuite::Biobj => 55,
            BiobjSuite::Ext | BiobjSuite::Mixint => 92,
        }
    }

    /// COCO's dimensions of the suite (its default `dimensions`).
    pub fn dimensions(self) -> &'static [usize] {
        match self {
            BiobjSuite::Biobj | BiobjSuite::Ext => &DIMENSIONS,
            BiobjSuite::Mixint => &MIXINT_DIMENSIONS,
        }
    }

    /// COCO's problem id: `bbob-biobj_f01_i01_d05` (bbob-biobj-ext's too), and
    /// `bbob-biobj-mixint_f001_i01_d005`.
    pub fn id(self, function: u32, dim: usize, instance: u32) -> String {
        match self {
            BiobjSuite::Biobj | BiobjSuite::Ext => {
                format!("bbob-biobj_f{function:02}_i{instance:02}_d{dim:02}")
            }
            BiobjSuite::Mixint => {
                format!("bbob-biobj-mixint_f{function:03}_i{instance:02}_d{dim:03}")
            }
        }
    }
}

/// One objective: a bbob problem, or a bbob-mixint one.
#[derive(Debug)]
enum Objective {
    Continuous(BbobProblem),
    Mixint(MixintProblem),
}

impl Objective {
    fn evaluate(&self, x: &[f64]) -> f64 {
        match self {
            Objective::Continuous(p) => p.evaluate(x),
            Objective::Mixint(p) => p.evaluate(x),
        }
    }

    /// COCO's best value of the objective.
    fn fopt(&self) -> f64 {
        match self {
            Objective::Continuous(p) => p.fopt(),
            Objective::Mixint(p) => p.fopt(),
        }
    }

    /// COCO's best parameter of the objective (for mixint, on the grid).
    fn xopt(&self) -> Vec<f64> {
        match self {
            Objective::Continuous(p) => p.xopt().to_vec(),
            Objective::Mixint(p) => p.optimum_location().unwrap_or_default(),
        }
    }

    /// The id of the bbob (or bbob-largescale) problem underneath.
    fn bbob_id(&self) -> &str {
        match self {
            Objective::Continuous(p) => p.id(),
            Objective::Mixint(p) => p.inner().id(),
        }
    }
}

/// One problem of COCO's two-objective suites, as cocoex 2.8.2 computes it: two bbob
/// problems of dimension `d`, minimised together.
///
/// - Function `f` (1 to 55, or 92 in bbob-biobj-ext and bbob-biobj-mixint) names a pair of
///   bbob functions ([`bbob_functions`](BiobjProblem::bbob_functions)); instance `i` two
///   bbob instances ([`bbob_instances`](BiobjProblem::bbob_instances)): COCO's table up to
///   15 (instance 1 is bbob's 2 and 4), beyond it `2i + 1` and the first later instance
///   that keeps every pair two-objective, found as COCO finds it.
/// - [`name`](BiobjProblem::name) is COCO's, the two bbob ids:
///   `bbob_f001_i02_d05__bbob_f001_i04_d05`.
/// - The box is `[-100, 100]^d` (mixint: `[0, 1]`, `[0, 3]`, `[0, 7]`, `[0, 15]` on each
///   fifth, `[-100, 100]` on the last); outside it, the objectives are bbob's.
/// - [`ideal`](BiobjProblem::ideal) holds the two best values, [`nadir`](BiobjProblem::nadir)
///   each objective at the other's optimum (cocoex's `largest_fvalues_of_interest`), and
///   [`reference`](BiobjProblem::reference) COCO's reference hypervolume in the space they
///   normalise (`suite_biobj_best_values_hyp.c`; 1.0 where COCO knows none).
/// - [`evaluate`](Problem::evaluate) is the first objective,
///   [`objectives`](BiobjProblem::objectives) and [`evaluate_full`](Problem::evaluate_full)
///   both: as in COCO, both are `+inf` if a coordinate is infinite, else NaN if one is
///   NaN. [`form`](Problem::form) says two objectives, [`region`](Problem::region) gives
///   the ideal, nadir and reference, and in bbob-biobj-mixint the bounds' domains say
///   which variables are integer.
/// - [`indicator`](BiobjProblem::indicator) starts COCO's archive and indicator for a run.
///
/// ```
/// use optbench_core::Problem;
/// use optbench_problems::bbob::{BbobParams, BiobjProblem, BiobjSuite};
///
/// let params = BbobParams { function: 1, dim: 5, instance: 1 };
/// let p = BiobjProblem::new(BiobjSuite::Biobj, params).unwrap();
/// assert_eq!(p.id(), "bbob-biobj_f01_i01_d05");
/// assert_eq!(p.name(), "bbob_f001_i02_d05__bbob_f001_i04_d05");
/// assert_eq!(p.bbob_instances(), (2, 4));
/// assert_eq!(p.reference(), 0.833332871970114);
/// let y = p.objectives(&[0.0; 5]);
/// assert_eq!(y[0], p.evaluate(&[0.0; 5]));
/// assert!(y[0] > p.ideal()[0] && y[1] > p.ideal()[1]);
/// ```
#[derive(Debug)]
pub struct BiobjProblem {
    id: String,
    name: String,
    suite: BiobjSuite,
    params: BbobParams,
    bounds: Bounds,
    objectives: [Objective; 2],
    bbob_functions: (u32, u32),
    bbob_instances: (u32, u32),
    ideal: [f64; 2],
    nadir: [f64; 2],
    reference: Option<f64>,
}

impl BiobjProblem {
    /// Builds the problem; an error names the parameter and its allowed values. An
    /// instance beyond 15 searches its second bbob instance as COCO does (once per
    /// process and suite; up to a few seconds, building bbob problems in every dimension
    /// of the suite).
    pub fn new(suite: BiobjSuite, params: BbobParams) -> Result<Self> {
        let BbobParams {
            function,
            dim,
            instance,
        } = params;
        let functions = suite.functions();
        if !(1..=functions).contains(&function) {
            let allowed = format!("an integer from 1 to {functions}");
            return Err(Error::param("function", function, &allowed));
        }
        let mixint = suite == BiobjSuite::Mixint;
        if mixint && (!dim.is_multiple_of(5) || !(5..=MIXINT_MAX_DIM).contains(&dim)) {
            let allowed = format!("a multiple of 5 from 5 to {MIXINT_MAX_DIM}");
            return Err(Error::param("dim", dim, &allowed));
        }
        if !mixint && !(2..=MAX_DIM).contains(&dim) {
            let allowed = format!("an integer from 2 to {MAX_DIM}");
            return Err(Error::param("dim", dim, &allowed));
        }
        if !(1..=BIOBJ_MAX_INSTANCE).contains(&instance) {
            let allowed = format!("an integer from 1 to {BIOBJ_MAX_INSTANCE}");
            return Err(Error::param("instance", instance, &allowed));
        }
        let (f1, f2) = pairs::functions(function);
        let (i1, i2) = pairs::instances(instance, suite.dimensions())?;
        let single = |function, instance| -> Result<Objective> {
            let p = BbobParams {
                function,
                dim,
                instance,
            };
            Ok(if mixint {
                Objective::Mixint(MixintProblem::new(p)?)
            } else {
                Objective::Continuous(BbobProblem::in_suite(Suite::Bbob, p)?)
            })
        };
        let objectives = [single(f1, i1)?, single(f2, i2)?];
        let bounds = match &objectives[0] {
            Objective::Continuous(_) => Bounds::uniform(dim, -100.0, 100.0)?,
            Objective::Mixint(p) => {
                // The integer variables' ranges, and [-100, 100] for the continuous fifth.
                let k = p.integer_variables();
                let (mut lower, mut upper) = (vec![-100.0; dim], vec![100.0; dim]);
                lower[..k].copy_from_slice(&p.bounds().lower()[..k]);
                upper[..k].copy_from_slice(&p.bounds().upper()[..k]);
                let mut domains = vec![Domain::Integer; k];
                domains.resize(dim, Domain::Continuous);
                Bounds::new(lower, upper)?.with_domains(domains)?
            }
        };
        let (x1, x2) = (objectives[0].xopt(), objectives[1].xopt());
        let ideal = [objectives[0].fopt(), objectives[1].fopt()];
        let nadir = [objectives[0].evaluate(&x2), objectives[1].evaluate(&x1)];
        Ok(BiobjProblem {
            id: suite.id(function, dim, instance),
            name: format!("{}__{}", objectives[0].bbob_id(), objectives[1].bbob_id()),
            suite,
            params,
            bounds,
            bbob_functions: (f1, f2),
            bbob_instances: (i1, i2),
            ideal,
            nadir,
            reference: if mixint {
                None
            } else {
                reference(function, dim, instance)
            },
            objectives,
        })
    }

    /// The suite the problem belongs to.
    pub fn suite(&self) -> BiobjSuite {
        self.suite
    }

    /// The function, dimension and instance.
    pub fn params(&self) -> &BbobParams {
        &self.params
    }

    /// COCO's name of the problem: the ids of its two bbob problems, joined by `__`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The bbob functions of the two objectives.
    pub fn bbob_functions(&self) -> (u32, u32) {
        self.bbob_functions
    }

    /// The bbob instances of the two objectives.
    pub fn bbob_instances(&self) -> (u32, u32) {
        self.bbob_instances
    }

    /// The ideal point: each objective's best value.
    pub fn ideal(&self) -> [f64; 2] {
        self.ideal
    }

    /// The nadir point, COCO's `largest_fvalues_of_interest`: each objective at the
    /// other's best parameter.
    pub fn nadir(&self) -> [f64; 2] {
        self.nadir
    }

    /// COCO's reference hypervolume, in the objective space normalised by the ideal and
    /// nadir points (1.0 where COCO knows none: bbob-biobj-ext's functions 56-92,
    /// instances beyond 10, other dimensions, and every bbob-biobj-mixint problem).
    pub fn reference(&self) -> f64 {
        self.reference.unwrap_or(1.0)
    }

    /// An empty archive and indicator for a run on this problem, as COCO's biobj logger
    /// starts one.
    pub fn indicator(&self) -> Indicator {
        Indicator::new(self.ideal, self.nadir, self.reference())
    }

    /// The number of integer variables, the first ones: `4d/5` in bbob-biobj-mixint, 0
    /// otherwise. The problem rounds them itself.
    pub fn integer_variables(&self) -> usize {
        match &self.objectives[0] {
            Objective::Mixint(p) => p.integer_variables(),
            Objective::Continuous(_) => 0,
        }
    }

    /// Both objectives at `x`.
    pub fn objectives(&self, x: &[f64]) -> [f64; 2] {
        if let Some(v) = x.iter().find(|v| v.is_infinite()) {
            return [v.abs(); 2];
        }
        if x.len() != self.params.dim || x.iter().any(|v| v.is_nan()) {
            return [f64::NAN; 2];
        }
        [
            self.objectives[0].evaluate(x),
            self.objectives[1].evaluate(x),
        ]
    }
}

impl Problem for BiobjProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// The first objective.
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.objectives(x)[0]
    }

    /// Two objectives, no constraint, no noise.
    fn form(&self) -> Form {
        Form {
            objectives: 2,
            ..Form::single()
        }
    }

    fn evaluate_full(&self, x: &[f64], _: &mut Noise, out: &mut Evaluation) {
        out.objectives.copy_from_slice(&self.objectives(x));
    }

    /// The ideal and nadir points, and COCO's reference hypervolume where it has one
    /// (where it has none, COCO's indicator is relative to 1.0:
    /// [`Indicator::for_region`]).
    fn region(&self) -> Option<Region> {
        Some(Region {
            ideal: self.ideal.to_vec(),
            nadir: self.nadir.to_vec(),
            reference: self.reference,
        })
    }
}

/// COCO's reference hypervolume of bbob-biobj(-ext) function `f`, dimension `d`,
/// instance `i` (`suite_biobj_get_best_hyp_value`), where its table has one that is not
/// its default 1.0.
fn reference(function: u32, dim: usize, instance: u32) -> Option<f64> {
    let k = DIMENSIONS.iter().position(|&d| d == dim)?;
    (function <= 55 && instance <= 10)
        .then(|| reference::HYPERVOLUMES[function as usize - 1][instance as usize - 1][k])
}
