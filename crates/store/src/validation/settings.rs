//! What the validation computes, and the keys that tie each stored item to the settings
//! it was computed with.

use crate::sweep::SweepSettings;
use serde::Serialize;

/// The settings of the validation stage (from the `[report]` table of an experiment:
/// `sweeps`, `sweep_max_dim`, `[report.sweep]` and `downstream`; see
/// `optbench_report::ReportSettings::validation`).
///
/// They are not part of the experiment's identity: changing them changes no record, only
/// the stored validation, which `run --resume` (or `optbench validate DIR`) recomputes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidationSettings {
    /// Sweep the best point of every (view, problem, optimiser).
    pub sweeps: bool,
    /// Problems with more variables are not swept.
    pub sweep_max_dim: usize,
    /// How to sweep.
    pub sweep: SweepSettings,
    /// Run each problem's downstream check on the best point of every optimiser.
    pub downstream: bool,
}

impl Default for ValidationSettings {
    fn default() -> Self {
        ValidationSettings {
            sweeps: true,
            sweep_max_dim: 12,
            sweep: SweepSettings::default(),
            downstream: true,
        }
    }
}

/// The kinds of stored checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A validation sweep.
    Sweep,
    /// A downstream check.
    Downstream,
    /// A figure.
    Figure,
}

impl ValidationSettings {
    /// The key of the settings an item of `kind` depends on: 16 hex digits of a stable
    /// 64-bit hash ([`stable_hash`](crate::hash::stable_hash)) of the kind's name, a format version
    /// and, for sweeps, `sweep_max_dim` and `[report.sweep]` (`points`, `window`, `zoom`,
    /// `rel_tol`) as JSON. Downstream checks
    /// and figures depend on no setting (only on the point), so changing the sweep grid
    /// recomputes the sweeps alone.
    pub fn key(&self, kind: Kind) -> String {
        let text = match kind {
            Kind::Sweep => format!(
                "sweep v2 {}",
                serde_json::json!({"sweep_max_dim": self.sweep_max_dim, "sweep": self.sweep})
            ),
            Kind::Downstream => "downstream v2".to_owned(),
            Kind::Figure => "figure v1".to_owned(),
        };
        format!("{:016x}", crate::hash::stable_hash(text.as_bytes()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_sweep_settings_change_the_sweep_key() {
        let a = ValidationSettings::default();
        let mut b = a.clone();
        b.sweep.window = Some(0.2);
        assert_ne!(a.key(Kind::Sweep), b.key(Kind::Sweep));
        let mut c = a.clone();
        c.sweep.zoom = 0.05;
        assert_ne!(a.key(Kind::Sweep), c.key(Kind::Sweep));
        assert_ne!(b.key(Kind::Sweep), c.key(Kind::Sweep));
        assert_eq!(a.key(Kind::Downstream), b.key(Kind::Downstream));
        assert_eq!(a.key(Kind::Figure), b.key(Kind::Figure));
        b = a.clone();
        b.sweeps = false;
        b.downstream = false;
        assert_eq!(a.key(Kind::Sweep), b.key(Kind::Sweep));
        assert_eq!(a.key(Kind::Sweep).len(), 16);
    }
}
