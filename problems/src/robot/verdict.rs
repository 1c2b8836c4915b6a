//! The feasibility verdict of a tracking simulation: metrics and failed criteria.

use super::config::Thresholds;
use super::kinematics::Robot;
use super::signals::Signals;
use nalgebra::Vector3;
use optbench_core::{Measure, Series, Verdict};

/// Extremes along the executed motion, gathered sample by sample.
#[derive(Debug, Clone, Copy)]
pub(super) struct Extremes {
    stroke_min: f64,
    stroke_max: f64,
    det_min: f64,
    condition_max: f64,
    clearance_min: f64,
}

impl Extremes {
    pub(super) fn new() -> Self {
        Extremes {
            stroke_min: f64::INFINITY,
            stroke_max: f64::NEG_INFINITY,
            det_min: f64::INFINITY,
            condition_max: 0.0,
            clearance_min: f64::INFINITY,
        }
    }

    /// Takes the plant's pose `q` into account.
    pub(super) fn observe(
        &mut self,
        plant: &Robot,
        q: &Vector3<f64>,
        clearance: &dyn Fn([f64; 2]) -> f64,
    ) {
        let rho = plant.inverse_kinematics(q).rho;
        self.stroke_min = self.stroke_min.min(rho.min());
        self.stroke_max = self.stroke_max.max(rho.max());
        let s = plant.singularity(q);
        self.det_min = self.det_min.min(s.det);
        self.condition_max = self.condition_max.max(s.condition);
        self.clearance_min = self.clearance_min.min(clearance([q.x, q.y]));
    }
}

/// The measured quantities of one tracking run. "After settling" means the samples from
/// the settling time (first entry into the settling band) to the end of the simulation,
/// which include the transient after the reference stops dead at the goal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingMetrics {
    /// Whether the state and forces stayed finite for the whole run.
    pub diverged: bool,
    /// Time the reference needs to reach the goal (arc length / V_d), s.
    pub path_time: f64,
    /// Simulated time, s (shorter than asked if the run diverged).
    pub duration: f64,
    /// The first time the position error `|e_xy|` is inside the settling band, s;
    /// `None` if it never is (or the run diverged).
    pub settling_time: Option<f64>,
    /// Largest `|e_xy|` after settling, m (NaN if never settled).
    pub max_position_error: f64,
    /// RMS of `|e_xy|` after settling, m (NaN if never settled).
    pub rms_position_error: f64,
    /// Largest `|e_xy|` from the stop at the goal on, m (NaN if the run ends first).
    pub max_position_error_after_stop: f64,
    /// Largest `|e_phi|` after settling, rad (NaN if never settled).
    pub max_orientation_error: f64,
    /// `|e_xy|` at the last sample, m.
    pub final_position_error: f64,
    /// Largest leg force `max |U_i|`, N.
    pub peak_force: f64,
    /// RMS leg force over all samples and legs, N.
    pub rms_force: f64,
    /// Chattering: total variation `sum |U_i(n) - U_i(n-1)|` over the run per simulated
    /// second, N/s.
    pub chattering: f64,
    /// Smallest stroke `min rho_i`, m.
    pub min_stroke: f64,
    /// Largest stroke `max rho_i`, m.
    pub max_stroke: f64,
    /// Smallest `|det J_rho|`, m.
    pub min_det_j_rho: f64,
    /// Largest condition number of `J_rho`.
    pub max_condition_j_rho: f64,
    /// Smallest clearance of the executed platform position to the obstacles, m
    /// (infinite without obstacles).
    pub min_clearance: f64,
}

impl TrackingMetrics {
    /// Computes the metrics from the recorded signals.
    pub(super) fn measure(
        signals: &Signals,
        extremes: &Extremes,
        path_time: f64,
        diverged: bool,
        thresholds: &Thresholds,
    ) -> Self {
        let Signals {
            time,
            pose,
            reference,
            forces,
        } = signals;
        let n = time.len();
        let err = |i: usize| signals.position_error(i);
        let duration = time.last().copied().unwrap_or(0.0);
        // First entry into the band (the run must then stay within max_position_error).
        let settle_index = if diverged {
            None
        } else {
            (0..n).find(|&i| err(i) <= thresholds.settling_band)
        };
        let after = settle_index.map_or(0..0, |s| s..n);
        let nan_if_empty = |v: f64, empty: bool| if empty { f64::NAN } else { v };
        let empty = after.is_empty();
        let max_position_error = nan_if_empty(after.clone().map(err).fold(0.0, f64::max), empty);
        let rms_position_error = nan_if_empty(
            (after.clone().map(|i| err(i).powi(2)).sum::<f64>() / after.len().max(1) as f64).sqrt(),
            empty,
        );
        let max_orientation_error = nan_if_empty(
            after
                .clone()
                .map(|i| (pose[i][2] - reference[i][2]).abs())
                .fold(0.0, f64::max),
            empty,
        );
        let stop = time.partition_point(|&t| t < path_time);
        let max_position_error_after_stop =
            nan_if_empty((stop..n).map(err).fold(0.0, f64::max), stop == n);
        let peak_force = forces
            .iter()
            .flat_map(|u| u.iter().map(|v| v.abs()))
            .fold(0.0, f64::max);
        let rms_force = (forces
            .iter()
            .flat_map(|u| u.iter().map(|v| v * v))
            .sum::<f64>()
            / (3 * n.max(1)) as f64)
            .sqrt();
        let variation: f64 = forces
            .windows(2)
            .map(|w| (0..3).map(|j| (w[1][j] - w[0][j]).abs()).sum::<f64>())
            .sum();
        TrackingMetrics {
            diverged,
            path_time,
            duration,
            settling_time: settle_index.map(|i| time[i]),
            max_position_error,
            rms_position_error,
            max_position_error_after_stop,
            max_orientation_error,
            final_position_error: if n > 0 { err(n - 1) } else { f64::NAN },
            peak_force,
            rms_force,
            chattering: if duration > 0.0 {
                variation / duration
            } else {
                0.0
            },
            min_stroke: extremes.stroke_min,
            max_stroke: extremes.stroke_max,
            min_det_j_rho: extremes.det_min,
            max_condition_j_rho: extremes.condition_max,
            min_clearance: extremes.clearance_min,
        }
    }

    /// The metrics as named measures with their units (those of the field docs of
    /// [`TrackingMetrics`]): `diverged`, `settled` (flags 0/1, unit `1`), `path_time`,
    /// `duration`, `settling_time` (s), `max_position_error`, `rms_position_error`,
    /// `max_position_error_after_stop` (m), `max_orientation_error` (rad),
    /// `final_position_error` (m), `peak_force`, `rms_force` (N), `chattering` (N/s),
    /// `min_stroke`, `max_stroke`, `min_det_j_rho` (m), `max_condition_j_rho` (1),
    /// `min_clearance` (m).
    ///
    /// Only finite values are listed (JSON has no NaN or infinity): the after-settling
    /// errors and `settling_time` are absent when the run never settled,
    /// `max_position_error_after_stop` when it ended before the stop, `min_clearance`
    /// without obstacles, `max_condition_j_rho` at an exact singularity.
    pub fn measures(&self) -> Vec<Measure> {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let all = [
            ("diverged", flag(self.diverged), "1"),
            ("settled", flag(self.settling_time.is_some()), "1"),
            ("path_time", self.path_time, "s"),
            ("duration", self.duration, "s"),
            ("settling_time", self.settling_time.unwrap_or(f64::NAN), "s"),
            ("max_position_error", self.max_position_error, "m"),
            ("rms_position_error", self.rms_position_error, "m"),
            (
                "max_position_error_after_stop",
                self.max_position_error_after_stop,
                "m",
            ),
            ("max_orientation_error", self.max_orientation_error, "rad"),
            ("final_position_error", self.final_position_error, "m"),
            ("peak_force", self.peak_force, "N"),
            ("rms_force", self.rms_force, "N"),
            ("chattering", self.chattering, "N/s"),
            ("min_stroke", self.min_stroke, "m"),
            ("max_stroke", self.max_stroke, "m"),
            ("min_det_j_rho", self.min_det_j_rho, "m"),
            ("max_condition_j_rho", self.max_condition_j_rho, "1"),
            ("min_clearance", self.min_clearance, "m"),
        ];
        all.into_iter()
            .filter(|(_, v, _)| v.is_finite())
            .map(|(name, v, unit)| Measure::with_unit(name, v, unit))
            .collect()
    }

    /// One line per failed criterion, naming the measured value and the threshold.
    pub fn failures(&self, t: &Thresholds) -> Vec<String> {
        let mut f = Vec::new();
        if self.diverged {
            f.push(format!(
                "simulation diverged at t = {:.4} s (state or forces not finite)",
                self.duration
            ));
        }
        match self.settling_time {
            None => f.push(format!(
                "position error did not settle: final |e_xy| = {:.4e} m, band {:.4e} m",
                self.final_position_error, t.settling_band
            )),
            Some(ts) => {
                if ts > t.max_settling_time {
                    f.push(format!(
                        "settling time {ts:.4} s > {:.4} s",
                        t.max_settling_time
                    ));
                }
                if self.max_position_error > t.max_position_error {
                    f.push(format!(
                        "max position error after settling {:.4e} m > {:.4e} m",
                        self.max_position_error, t.max_position_error
                    ));
                }
                if self.max_orientation_error > t.max_orientation_error {
                    f.push(format!(
                        "max orientation error after settling {:.4e} rad > {:.4e} rad",
                        self.max_orientation_error, t.max_orientation_error
                    ));
                }
            }
        }
        if self.peak_force > t.force_limit {
            f.push(format!(
                "peak force {:.4} N > actuator limit {:.4} N",
                self.peak_force, t.force_limit
            ));
        }
        if self.rms_force > t.rms_force_limit {
            f.push(format!(
                "RMS force {:.4} N > {:.4} N",
                self.rms_force, t.rms_force_limit
            ));
        }
        if self.chattering > t.chattering_limit {
            f.push(format!(
                "chattering {:.4e} N/s > {:.4e} N/s",
                self.chattering, t.chattering_limit
            ));
        }
        let [lo, hi] = t.stroke_range;
        if self.min_stroke < lo || self.max_stroke > hi {
            f.push(format!(
                "strokes [{:.4}, {:.4}] m outside [{lo}, {hi}] m",
                self.min_stroke, self.max_stroke
            ));
        }
        if self.min_det_j_rho < t.min_det_j_rho {
            f.push(format!(
                "min |det J_rho| {:.4e} m < {:.4e} m (near the phi = 0 singularity)",
                self.min_det_j_rho, t.min_det_j_rho
            ));
        }
        if self.min_clearance < 0.0 {
            f.push(format!(
                "executed path enters an obstacle (min clearance {:.4e} m < 0)",
                self.min_clearance
            ));
        }
        f
    }

    /// The verdict with these metrics, then the thresholds the criteria judge them
    /// against (so a reader of the stored verdict can re-judge it): `settling_time_limit`
    /// (s), `position_error_limit` (m), `orientation_error_limit` (rad), `force_limit`,
    /// `rms_force_limit` (N), `chattering_limit` (N/s); the failed criteria, `series`, and
    /// as [`HEADLINE`] the metrics a report shows as columns.
    pub(super) fn verdict(&self, t: &Thresholds, series: Vec<Series>) -> Verdict {
        let failures = self.failures(t);
        let mut metrics = self.measures();
        metrics.extend([
            Measure::with_unit("settling_time_limit", t.max_settling_time, "s"),
            Measure::with_unit("position_error_limit", t.max_position_error, "m"),
            Measure::with_unit("orientation_error_limit", t.max_orientation_error, "rad"),
            Measure::with_unit("force_limit", t.force_limit, "N"),
            Measure::with_unit("rms_force_limit", t.rms_force_limit, "N"),
            Measure::with_unit("chattering_limit", t.chattering_limit, "N/s"),
        ]);
        Verdict {
            passed: failures.is_empty(),
            metrics,
            failures,
            series,
            headline: HEADLINE.iter().map(|&h| h.to_owned()).collect(),
        }
    }
}

/// The headline metrics of a tracking verdict, in the order a report's table shows them:
/// the largest position error after settling, the settling time, the largest orientation
/// error, the peak and RMS force, the chattering and the smallest clearance (absent
/// without obstacles).
pub const HEADLINE: [&str; 7] = [
    "max_position_error",
    "settling_time",
    "max_orientation_error",
    "peak_force",
    "rms_force",
    "chattering",
    "min_clearance",
];
