//! The parameters of SMS-EMOA: [`GeneticParams`] with pymoo's `SMSEMOA` operators.

use crate::moo::{Genetic, GeneticParams, Survival};
use optbench_core::Result;
use serde::{Deserialize, Serialize};

/// The parameters of SMS-EMOA ([`GeneticParams`]; absent `offspring`: 1, steady state).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct SmsEmoaParams(pub GeneticParams);

impl SmsEmoaParams {
    /// Preset `pymoo`: pymoo's own default of `pop_size` (100) children a generation.
    pub fn pymoo() -> Self {
        SmsEmoaParams(GeneticParams {
            offspring: Some(100),
            ..GeneticParams::default()
        })
    }
}

impl crate::builtin::Builtin for SmsEmoaParams {
    type Optimizer = Genetic;
    const ID: &'static str = "sms_emoa";
    const SUMMARY: &'static str = "SMS-EMOA (Beume et al. 2007), steady state, exact 2-D hypervolume contribution, pymoo's operators";

    fn presets() -> Vec<(&'static str, Self)> {
        vec![("pymoo", Self::pymoo())]
    }

    fn build(self) -> Result<Genetic> {
        Genetic::new(self.0, Survival::LeastContribution)
    }
}
