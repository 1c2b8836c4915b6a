//! The registry entries of COCO's suites ([`crate::builtin::Builtin`]): one per suite id.
//! The suites of bbob's functions share [`BbobParams`]; each but `bbob` has a newtype of
//! it (its parameters read and record as `BbobParams`), and bbob-biobj-mixint one of
//! [`MixintParams`] (5-D by default).

use super::{
    BbobParams, BbobProblem, BiobjProblem, BiobjSuite, ConstrainedProblem, MixintParams,
    MixintProblem, NoisyParams, NoisyProblem, Suite,
};
use crate::builtin::Builtin;
use optbench_core::Result;
use serde::{Deserialize, Serialize};

/// Declares a suite's newtype of `$inner` (its parameters as `$inner`'s).
macro_rules! suite_params {
    ($(#[$doc:meta])* $name:ident($inner:ty)) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
        #[serde(transparent)]
        pub struct $name(pub $inner);
    };
}

suite_params!(
    /// Parameters of the bbob-boxed suite: [`BbobParams`].
    BoxedParams(BbobParams)
);
suite_params!(
    /// Parameters of the bbob-largescale suite: [`BbobParams`].
    LargeScaleParams(BbobParams)
);
suite_params!(
    /// Parameters of the bbob-constrained suite: [`BbobParams`].
    ConstrainedParams(BbobParams)
);
suite_params!(
    /// Parameters of the bbob-biobj suite: [`BbobParams`].
    BiobjParams(BbobParams)
);
suite_params!(
    /// Parameters of the bbob-biobj-ext suite: [`BbobParams`].
    BiobjExtParams(BbobParams)
);
suite_params!(
    /// Parameters of the bbob-biobj-mixint suite: [`MixintParams`] (5-D by default).
    BiobjMixintParams(MixintParams)
);

impl Builtin for BbobParams {
    type Problem = BbobProblem;
    const ID: &'static str = "bbob";
    const SUMMARY: &'static str =
        "COCO's noiseless BBOB suite, equal to cocoex: function 1-24, dim, instance";
    fn build(self) -> Result<BbobProblem> {
        BbobProblem::new(self)
    }
}

impl Builtin for BoxedParams {
    type Problem = BbobProblem;
    const ID: &'static str = "bbob-boxed";
    const SUMMARY: &'static str = "COCO's bbob-boxed suite, equal to cocoex: bbob with optima \
                                   anywhere in [-5,5]^d, +inf outside";
    fn build(self) -> Result<BbobProblem> {
        BbobProblem::in_suite(Suite::Boxed, self.0)
    }
}

impl Builtin for LargeScaleParams {
    type Problem = BbobProblem;
    const ID: &'static str = "bbob-largescale";
    const SUMMARY: &'static str = "COCO's bbob-largescale suite, equal to cocoex: permuted \
                                   block rotations, dim 20-640";
    fn build(self) -> Result<BbobProblem> {
        BbobProblem::in_suite(Suite::LargeScale, self.0)
    }
}

impl Builtin for MixintParams {
    type Problem = MixintProblem;
    const ID: &'static str = "bbob-mixint";
    const SUMMARY: &'static str = "COCO's bbob-mixint suite, equal to cocoex: 4/5 of the \
                                   variables integer, rounded by the problem";
    fn build(self) -> Result<MixintProblem> {
        MixintProblem::new(self.0)
    }
}

impl Builtin for NoisyParams {
    type Problem = NoisyProblem;
    const ID: &'static str = "bbob-noisy";
    const SUMMARY: &'static str = "COCO's bbob-noisy suite, equal to cocoex: function 101-130, \
                                   noisy values, scored noise-free";
    fn build(self) -> Result<NoisyProblem> {
        NoisyProblem::new(self.0)
    }
}

impl Builtin for ConstrainedParams {
    type Problem = ConstrainedProblem;
    const ID: &'static str = "bbob-constrained";
    const SUMMARY: &'static str = "COCO's bbob-constrained suite, equal to cocoex: function \
                                   1-54 (9 objectives x 6 numbers of linear constraints)";
    fn build(self) -> Result<ConstrainedProblem> {
        ConstrainedProblem::new(self.0)
    }
}

impl Builtin for BiobjParams {
    type Problem = BiobjProblem;
    const ID: &'static str = "bbob-biobj";
    const SUMMARY: &'static str = "COCO's bbob-biobj suite, equal to cocoex: two objectives, \
                                   function 1-55 (pairs of bbob functions)";
    fn build(self) -> Result<BiobjProblem> {
        BiobjProblem::new(BiobjSuite::Biobj, self.0)
    }
}

impl Builtin for BiobjExtParams {
    type Problem = BiobjProblem;
    const ID: &'static str = "bbob-biobj-ext";
    const SUMMARY: &'static str =
        "COCO's bbob-biobj-ext suite, equal to cocoex: two objectives, function 1-92";
    fn build(self) -> Result<BiobjProblem> {
        BiobjProblem::new(BiobjSuite::Ext, self.0)
    }
}

impl Builtin for BiobjMixintParams {
    type Problem = BiobjProblem;
    const ID: &'static str = "bbob-biobj-mixint";
    const SUMMARY: &'static str = "COCO's bbob-biobj-mixint suite, equal to cocoex: two \
                                   objectives, 4/5 of the variables integer";
    fn build(self) -> Result<BiobjProblem> {
        BiobjProblem::new(BiobjSuite::Mixint, self.0.0)
    }
}
