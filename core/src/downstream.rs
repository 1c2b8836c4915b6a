//! Problem-specific downstream checks of a solution.
//!
//! A problem offers its main check through [`Problem::downstream`] and every check it has
//! through [`Problem::downstream_checks`]: several when one check comes in variants a
//! reader compares side by side (path planning tracks the same path under two controller
//! laws, a smooth one and the paper's chattering `sgn`). Each check has its own id, and
//! its [`Verdict`] names its units ([`Measure::unit`]) and headline metrics.
//!
//! [`Problem::downstream`]: crate::Problem::downstream
//! [`Problem::downstream_checks`]: crate::Problem::downstream_checks

use crate::{BoxError, Measure};

/// A time series a downstream check produces (for the report's charts).
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Series {
    /// Name of the chart this series belongs to (`"position_x"`, `"force_1"`).
    pub chart: String,
    /// Legend label (`"reference"`, `"actual"`).
    pub label: String,
    /// Unit of the values (`"m"`, `"N"`).
    pub unit: String,
    /// `(t, value)` samples.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_float::pairs"))]
    pub points: Vec<(f64, f64)>,
}

/// The outcome of a downstream check.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Verdict {
    /// Whether every criterion held.
    pub passed: bool,
    /// The measured quantities (settling time, peak force, ...).
    pub metrics: Vec<Measure>,
    /// One line per failed criterion, naming the measured value and its threshold.
    pub failures: Vec<String>,
    /// Time series for charts (may be empty).
    pub series: Vec<Series>,
    /// Names of the metrics a report shows as table columns, in order (the others are
    /// listed apart); empty means all. Left out of JSON when empty.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Vec::is_empty")
    )]
    pub headline: Vec<String>,
}

impl Verdict {
    /// The value of the metric `name`, if the check measured it.
    pub fn metric(&self, name: &str) -> Option<f64> {
        self.metrics
            .iter()
            .find(|m| m.name == name)
            .map(|m| m.value)
    }
}

/// A check that a solution is usable beyond its cost (path planning: can a controller
/// track the path on a realistic plant?). Deterministic in `x`, like the objective.
pub trait Downstream: Send + Sync {
    /// A short identifier (`"smc_tracking"`).
    fn id(&self) -> &str;

    /// Runs the check on the decision vector `x`.
    fn check(&self, x: &[f64]) -> Result<Verdict, BoxError>;
}
