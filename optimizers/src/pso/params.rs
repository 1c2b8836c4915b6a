//! The parameters of SPSO 2011, their presets and their checks.

use super::Pso;
use crate::feasibility::{EpsilonLevel, Feasibility};
use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// When a particle's new previous best becomes visible to the others.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PsoUpdating {
    /// All particles move from the iteration's start state, then all are told: one ask
    /// is one iteration of `S` points.
    #[default]
    Synchronous,
    /// Particles move one at a time, in a fresh random order each iteration, each
    /// seeing the previous bests told before it (the loop of Clerc's C code): one ask
    /// is one particle.
    Asynchronous,
}

/// Parameters of Standard PSO 2011. The defaults are SPSO 2011's (M. Clerc, "Standard
/// Particle Swarm Optimisation", 2012; Zambrano-Bigiarini, Clerc and Rojas 2013).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PsoParams {
    /// Swarm size S, >= 2. Default 40.
    pub swarm: usize,
    /// Inertia weight w, finite. Default `1 / (2 ln 2)` ≈ 0.7213.
    pub inertia: f64,
    /// Acceleration c (cognitive and social alike), finite and >= 0. Default
    /// `0.5 + ln 2` ≈ 1.1931.
    pub acceleration: f64,
    /// Informants K each particle picks (with replacement) when the topology is redrawn,
    /// >= 1. Default 3.
    pub informants: usize,
    /// Synchronous (a swarm per ask) or asynchronous (a particle per ask) updating.
    /// Default `synchronous`.
    pub updating: PsoUpdating,
    /// How two points compare on a problem with constraints ([`crate::feasibility`]):
    /// `deb` (Deb's feasibility rules, the default), `epsilon` (the ε-level comparison)
    /// or `lampinen`.
    pub feasibility: Feasibility,
    /// The ε-level control of `feasibility = "epsilon"`.
    pub epsilon: EpsilonLevel,
}

impl Default for PsoParams {
    fn default() -> Self {
        PsoParams {
            swarm: 40,
            inertia: 1.0 / (2.0 * std::f64::consts::LN_2),
            acceleration: 0.5 + std::f64::consts::LN_2,
            informants: 3,
            updating: PsoUpdating::Synchronous,
            feasibility: Feasibility::Deb,
            epsilon: EpsilonLevel::default(),
        }
    }
}

impl PsoParams {
    /// Preset `async`: asynchronous updating, particle by particle in a random order
    /// per iteration, as Clerc's SPSO 2011 C code loops.
    pub fn asynchronous() -> Self {
        PsoParams {
            updating: PsoUpdating::Asynchronous,
            ..PsoParams::default()
        }
    }

    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<Pso> {
        count("swarm", self.swarm, 2, MAX_POINTS_PER_ASK)?;
        if !self.inertia.is_finite() {
            return Err(Error::param("inertia", self.inertia, "a finite number"));
        }
        if !(self.acceleration >= 0.0 && self.acceleration.is_finite()) {
            return Err(Error::param(
                "acceleration",
                self.acceleration,
                "a finite number >= 0",
            ));
        }
        if self.informants == 0 {
            return Err(Error::param(
                "informants",
                self.informants,
                "an integer >= 1",
            ));
        }
        self.epsilon.check()?;
        Ok(Pso { params: self })
    }
}

impl crate::builtin::Builtin for PsoParams {
    type Optimizer = Pso;
    const ID: &'static str = "pso";
    const SUMMARY: &'static str = "Standard PSO 2011 (Clerc), adaptive random topology";
    const LATE: &'static [&'static str] = crate::feasibility::PARAMETERS;

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("async", Self::asynchronous()),
        ]
    }

    fn build(self) -> Result<Pso> {
        self.check()
    }
}
