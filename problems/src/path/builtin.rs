//! The registry entries of the path problems ([`crate::builtin::Builtin`]): `path` and
//! `path-typed`, each with the paper's scenarios as presets and `scenario` a file
//! parameter.

use super::{PathParams, PathProblem, PathTypedProblem};
use crate::builtin::Builtin;
use optbench_core::Result;
use serde::{Deserialize, Serialize};

/// The paper's scenarios, each a preset of both path problems (`path@s1`).
const SCENARIOS: [&str; 3] = ["s1", "s2", "s3"];

/// Parameters of [`PathTypedProblem`]: [`PathParams`] (they read and record as those).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PathTypedParams(pub PathParams);

impl Builtin for PathParams {
    type Problem = PathProblem;
    const ID: &'static str = "path";
    const SUMMARY: &'static str = "the paper's spline path planning among obstacles (n control \
                                   points, nop samples)";
    const FILE_PARAMS: &'static [&'static str] = &["scenario"];
    fn presets() -> Vec<(&'static str, Self)> {
        SCENARIOS.map(|s| (s, PathParams::scenario(s))).into()
    }
    fn build(self) -> Result<PathProblem> {
        PathProblem::new(self)
    }
}

impl Builtin for PathTypedParams {
    type Problem = PathTypedProblem;
    const ID: &'static str = "path-typed";
    const SUMMARY: &'static str = "the paper's path planning with typed variables: k control \
                                   points (integer, up to n), obstacles as constraints";
    const FILE_PARAMS: &'static [&'static str] = &["scenario"];
    fn presets() -> Vec<(&'static str, Self)> {
        SCENARIOS
            .map(|s| (s, PathTypedParams(PathParams::scenario(s))))
            .into()
    }
    fn build(self) -> Result<PathTypedProblem> {
        PathTypedProblem::new(self.0)
    }
}
