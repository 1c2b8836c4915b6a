//! SMC tracking as the path problem's downstream check.

use super::config::TrackingConfig;
use super::track::{Tracking, track};
use crate::curve::Curve;
use optbench_core::{BoxError, Downstream, Result, Verdict};

/// Maps a decision vector to the path it encodes (an error for a vector that encodes
/// none, such as one of the wrong length).
pub type CurveOf = Box<dyn Fn(&[f64]) -> Result<Box<dyn Curve>> + Send + Sync>;

/// Signed distance from a platform position to the nearest grown obstacle (negative
/// inside).
pub type Clearance = Box<dyn Fn([f64; 2]) -> f64 + Send + Sync>;

/// The id of the tracking check with the configured switching law (by default the
/// boundary layer).
pub const ID: &str = "smc_tracking";

/// The id of the tracking check with the paper's pure `sgn` ([`Switching::Sign`],
/// eq. 54), offered beside [`ID`] so that chattering and forces can be compared.
///
/// [`Switching::Sign`]: super::Switching::Sign
pub const SGN_ID: &str = "smc_tracking_sgn";

/// The downstream check `"smc_tracking"` (or another id, [`named`](Self::named)):
/// simulates the sliding mode controller tracking the path of a decision vector on the
/// true plant and returns [`track`]'s verdict.
///
/// # Example
/// ```
/// use optbench_core::Downstream;
/// use optbench_problems::curve::Curve;
/// use optbench_problems::robot::{SmcTracking, TrackingConfig};
///
/// /// The straight segment from `x[0..2]` to `x[2..4]`.
/// struct Segment([f64; 4]);
/// impl Curve for Segment {
///     fn position(&self, k: f64) -> [f64; 2] {
///         let x = &self.0;
///         [x[0] + k * (x[2] - x[0]), x[1] + k * (x[3] - x[1])]
///     }
///     fn velocity(&self, _k: f64) -> [f64; 2] {
///         [self.0[2] - self.0[0], self.0[3] - self.0[1]]
///     }
///     fn acceleration(&self, _k: f64) -> [f64; 2] {
///         [0.0, 0.0]
///     }
/// }
///
/// let config = TrackingConfig { hold: 0.1, ..TrackingConfig::default() };
/// let check = SmcTracking::new(
///     config,
///     Box::new(|x: &[f64]| -> optbench_core::Result<Box<dyn Curve>> {
///         Ok(Box::new(Segment([x[0], x[1], x[2], x[3]])))
///     }),
///     Box::new(|_| f64::INFINITY),
/// )?;
/// assert_eq!(check.id(), "smc_tracking");
/// // A 1 cm segment: 1 s of motion plus a 0.1 s hold.
/// let verdict = check.check(&[0.01, 0.01, 0.01, 0.02])?;
/// assert!(verdict.metrics.iter().any(|m| m.name == "peak_force"));
/// # Ok::<(), Box<dyn std::error::Error + Send + Sync>>(())
/// ```
pub struct SmcTracking {
    id: String,
    config: TrackingConfig,
    curve_of: CurveOf,
    clearance: Clearance,
}

impl std::fmt::Debug for SmcTracking {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SmcTracking")
            .field("id", &self.id)
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl SmcTracking {
    /// The check [`ID`] with `config` (checked here), the path of a decision vector
    /// `curve_of`, and the obstacles' `clearance`.
    pub fn new(config: TrackingConfig, curve_of: CurveOf, clearance: Clearance) -> Result<Self> {
        config.check()?;
        Ok(SmcTracking {
            id: ID.to_owned(),
            config,
            curve_of,
            clearance,
        })
    }

    /// The same check under another id (a variant, such as [`SGN_ID`]).
    pub fn named(self, id: impl Into<String>) -> Self {
        SmcTracking {
            id: id.into(),
            ..self
        }
    }

    /// The configuration.
    pub fn config(&self) -> &TrackingConfig {
        &self.config
    }

    /// The whole tracking run of the path of `x` (signals at full resolution, metrics,
    /// verdict) with this check's configuration.
    pub fn run(&self, x: &[f64]) -> Result<Tracking> {
        self.run_with(x, &self.config)
    }

    /// As [`run`](Self::run) with another configuration (`optbench track --phi-d`).
    pub fn run_with(&self, x: &[f64], config: &TrackingConfig) -> Result<Tracking> {
        let curve = (self.curve_of)(x)?;
        track(&*curve, &*self.clearance, config)
    }
}

impl Downstream for SmcTracking {
    fn id(&self) -> &str {
        &self.id
    }

    fn check(&self, x: &[f64]) -> std::result::Result<Verdict, BoxError> {
        Ok(self.run(x)?.verdict)
    }
}
