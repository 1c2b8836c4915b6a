//! The parameters of NSGA-II: [`GeneticParams`] with pymoo's `NSGA2` defaults.

use crate::moo::{Genetic, GeneticParams, Survival};
use optbench_core::Result;
use serde::{Deserialize, Serialize};

/// The parameters of NSGA-II ([`GeneticParams`]; absent `offspring`: `pop_size`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Nsga2Params(pub GeneticParams);

impl crate::builtin::Builtin for Nsga2Params {
    type Optimizer = Genetic;
    const ID: &'static str = "nsga2";
    const SUMMARY: &'static str = "NSGA-II (Deb et al. 2002), pymoo's defaults: 100 members, SBX 0.9/15, PM 0.9/20, constraint domination";

    fn build(self) -> Result<Genetic> {
        Genetic::new(self.0, Survival::RankAndCrowding)
    }
}
