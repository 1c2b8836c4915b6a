//! The parameters of one tracking simulation and of its verdict.

use super::params::RobotParams;
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// The switching function of the sliding mode controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Switching {
    /// The paper's `sgn(s)` (eq. 54: +1, 0, -1): chatters at the sampling rate.
    Sign,
    /// `sat(s / Phi)` per coordinate: linear inside the layer `|s| < Phi`, `sgn` outside.
    /// Stable under sampling only when `Phi > Ts K 0.73 / 2` (PAPER.md section 7; about
    /// 0.02 for K = 50 at Ts = 1 ms), so thinner layers chatter too.
    BoundaryLayer {
        /// Layer half-widths `Phi` for (x, y, phi), in the units of `s` (m/s, m/s, rad/s).
        phi: [f64; 3],
    },
}

impl Switching {
    /// The switching term of coordinate `i` for surface value `s`.
    pub(super) fn apply(&self, i: usize, s: f64) -> f64 {
        match self {
            // Eq. 54: sgn(0) = 0.
            Switching::Sign => {
                if s > 0.0 {
                    1.0
                } else if s < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
            Switching::BoundaryLayer { phi } => (s / phi[i]).clamp(-1.0, 1.0),
        }
    }
}

/// The criteria of the feasibility verdict; a criterion fails when its measure is on the
/// wrong side of its threshold.
///
/// The defaults are chosen so that the default controller on the paper's plant passes
/// with a margin on scenario 1's straight path and a controller with too small a gain
/// (K = 20, below the ~33 m/s^2 the unmodelled load imposes) fails.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Thresholds {
    /// Settling band on the platform position error `|e_xy|`, m. The settling time is
    /// the first sample with the error inside the band; from then on the error must stay
    /// within `max_position_error`. Default 1e-4 (0.1 mm; the initial offset is 5 mm).
    pub settling_band: f64,
    /// Largest allowed settling time, s. Default 1.0.
    pub max_settling_time: f64,
    /// Largest allowed position error `|e_xy|` after settling (including the transient
    /// just after the reference stops dead at the goal), m. Default 1e-4 (0.1 mm, equal
    /// to the settling band: once in the band, stay in it; the default controller's
    /// largest error after settling is the 0.072 mm jolt of the stop at the goal).
    pub max_position_error: f64,
    /// Largest allowed orientation error `|e_phi|` after settling, rad. Default 1e-3.
    pub max_orientation_error: f64,
    /// Actuator force limit: the largest `|U_i|` allowed, N. Default 20.
    pub force_limit: f64,
    /// Largest allowed RMS leg force (continuous rating), N. Default 15.
    pub rms_force_limit: f64,
    /// Largest allowed chattering measure (total variation of the three leg forces per
    /// simulated second), N/s. Default 1000; the paper's `sgn` at 1 kHz gives ~5e4.
    pub chattering_limit: f64,
    /// Smallest allowed `|det J_rho|` along the executed motion, m. Default 0.005
    /// (about |phi| = 0.03 rad; the paper's range phi in [0.05, 0.1] gives >= 0.008).
    pub min_det_j_rho: f64,
    /// Allowed stroke range of the prismatic joints `[min, max]`, m. Default [0, 0.2]
    /// (Table 1).
    pub stroke_range: [f64; 2],
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds {
            settling_band: 1e-4,
            max_settling_time: 1.0,
            max_position_error: 1e-4,
            max_orientation_error: 1e-3,
            force_limit: 20.0,
            rms_force_limit: 15.0,
            chattering_limit: 1000.0,
            min_det_j_rho: 0.005,
            stroke_range: [0.0, 0.2],
        }
    }
}

/// Everything one tracking simulation needs (PAPER.md sections 5-7).
///
/// Serde with `deny_unknown_fields`; every field has a default, so `{}` is the paper's
/// simulation of scenario 1 with our documented choice of gains.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackingConfig {
    /// Orientation reference `phi_d`, rad (constant). Default 0.06 (the paper's
    /// simulation 1; 0.08 and 0.1 for simulations 2 and 3).
    pub phi_d: f64,
    /// Initial pose `(x m, y m, phi rad)`, at rest. Default (0.01, 0.005, 0.05) (§8).
    pub initial_pose: [f64; 3],
    /// Speed `V_d` of the reference along the path, m/s. Default 0.01 (§5).
    pub speed: f64,
    /// Controller sampling period `Ts` (zero-order hold), s. Default 1e-3.
    pub ts: f64,
    /// RK4 steps of the plant per controller sample, 1 to [`MAX_SUBSTEPS`], with
    /// `substeps × duration / ts` at most [`MAX_PLANT_STEPS`]. Default 10 (step Ts/10).
    pub substeps: usize,
    /// Time held at the goal after the reference arrives, s. Default 2.0.
    pub hold: f64,
    /// Simulated duration, s; `None` (the default) means path time + `hold`.
    pub duration: Option<f64>,
    /// Sliding surface bandwidths `lambda` for (x, y, phi), 1/s. Default (20, 20, 20).
    pub lambda: [f64; 3],
    /// Switching gains `K` for (x, y, phi), m/s^2 and rad/s^2. Default (50, 50, 50):
    /// K must exceed the ~33 m/s^2 the unmodelled 10 N load imposes through the nominal
    /// model (PAPER.md section 7).
    pub k: [f64; 3],
    /// Switching function. Default boundary layer with `Phi = (0.3, 0.3, 0.3)`.
    pub switching: Switching,
    /// The controller's model. Default [`RobotParams::nominal`].
    pub nominal: RobotParams,
    /// The simulated plant. Default [`RobotParams::paper_true`] (Table 4).
    pub plant: RobotParams,
    /// Verdict criteria.
    pub thresholds: Thresholds,
    /// Points per time series in the verdict's charts (evenly strided). Default 1000.
    pub series_points: usize,
}

impl Default for TrackingConfig {
    fn default() -> Self {
        TrackingConfig {
            phi_d: 0.06,
            initial_pose: [0.01, 0.005, 0.05],
            speed: 0.01,
            ts: 1e-3,
            substeps: 10,
            hold: 2.0,
            duration: None,
            lambda: [20.0; 3],
            k: [50.0; 3],
            switching: Switching::BoundaryLayer { phi: [0.3; 3] },
            nominal: RobotParams::nominal(),
            plant: RobotParams::paper_true(),
            thresholds: Thresholds::default(),
            series_points: 1000,
        }
    }
}

/// The most RK4 steps of the plant per controller sample (`substeps`): a step of
/// `Ts / 1000` is far below what the plant's dynamics need (the default is 10).
pub const MAX_SUBSTEPS: usize = 1_000;

/// The most RK4 steps of the plant one tracking check integrates, `substeps × duration /
/// ts`: 2e7, the default 10 substeps over the longest duration
/// ([`MAX_SAMPLES`](super::track::MAX_SAMPLES) samples), about ten seconds of one core.
/// It bounds the work of one check whatever the configuration.
pub const MAX_PLANT_STEPS: f64 = 2e7;

/// Checks that `substeps × ceil(duration / ts)` is at most [`MAX_PLANT_STEPS`]; the error
/// names `substeps`, `duration` and the product.
pub(crate) fn check_plant_steps(duration: f64, ts: f64, substeps: usize) -> Result<()> {
    let steps = (duration / ts).ceil() * substeps as f64;
    if steps.is_nan() || steps > MAX_PLANT_STEPS {
        return Err(Error::param(
            "substeps",
            substeps,
            &format!(
                "at most {MAX_PLANT_STEPS:e} plant steps per check in all, and `substeps` x \
                 `duration` / `ts` = {substeps} x {duration} s / {ts} s = {steps:e}; lower \
                 `substeps` or `duration`"
            ),
        ));
    }
    Ok(())
}

/// Checks that `v` is finite and `> 0`.
fn positive(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::param(key, v, "a finite number > 0"))
    }
}

/// Checks that `v` is finite and `>= 0`.
fn non_negative(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::param(key, v, "a finite number >= 0"))
    }
}

impl TrackingConfig {
    /// The paper's simulation of `scenario` (1, 2 or 3; §8): the defaults with
    /// `phi_d` = 0.06, 0.08 or 0.1 rad.
    ///
    /// ```
    /// use optbench_problems::robot::TrackingConfig;
    /// assert_eq!(TrackingConfig::paper_case(3)?.phi_d, 0.1);
    /// assert!(TrackingConfig::paper_case(4).is_err());
    /// # Ok::<(), optbench_core::Error>(())
    /// ```
    pub fn paper_case(scenario: usize) -> Result<Self> {
        let phi_d = match scenario {
            1 => 0.06,
            2 => 0.08,
            3 => 0.1,
            _ => return Err(Error::param("scenario", scenario, "1, 2 or 3")),
        };
        Ok(TrackingConfig {
            phi_d,
            ..TrackingConfig::default()
        })
    }

    /// Checks every invariant, naming the offending key.
    pub fn check(&self) -> Result<()> {
        if !self.phi_d.is_finite() {
            return Err(Error::param("phi_d", self.phi_d, "a finite number"));
        }
        if self.initial_pose.iter().any(|v| !v.is_finite()) {
            return Err(Error::param(
                "initial_pose",
                format!("{:?}", self.initial_pose),
                "three finite numbers",
            ));
        }
        positive("speed", self.speed)?;
        positive("ts", self.ts)?;
        if !(1..=MAX_SUBSTEPS).contains(&self.substeps) {
            return Err(Error::param(
                "substeps",
                self.substeps,
                &format!("an integer from 1 to {MAX_SUBSTEPS}"),
            ));
        }
        non_negative("hold", self.hold)?;
        if let Some(d) = self.duration {
            positive("duration", d)?;
            check_plant_steps(d, self.ts, self.substeps)?;
        }
        for i in 0..3 {
            positive(&format!("lambda[{i}]"), self.lambda[i])?;
            non_negative(&format!("k[{i}]"), self.k[i])?;
            if let Switching::BoundaryLayer { phi } = &self.switching {
                positive(&format!("switching.boundary_layer.phi[{i}]"), phi[i])?;
            }
        }
        self.nominal.check("nominal")?;
        self.plant.check("plant")?;
        let t = &self.thresholds;
        positive("thresholds.settling_band", t.settling_band)?;
        non_negative("thresholds.max_settling_time", t.max_settling_time)?;
        positive("thresholds.max_position_error", t.max_position_error)?;
        if t.max_position_error < t.settling_band {
            return Err(Error::param(
                "thresholds.max_position_error",
                t.max_position_error,
                "at least thresholds.settling_band (the error at settling is up to the band)",
            ));
        }
        positive("thresholds.max_orientation_error", t.max_orientation_error)?;
        positive("thresholds.force_limit", t.force_limit)?;
        positive("thresholds.rms_force_limit", t.rms_force_limit)?;
        positive("thresholds.chattering_limit", t.chattering_limit)?;
        non_negative("thresholds.min_det_j_rho", t.min_det_j_rho)?;
        let [lo, hi] = t.stroke_range;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(Error::param(
                "thresholds.stroke_range",
                format!("[{lo}, {hi}]"),
                "finite [min, max] with min < max",
            ));
        }
        if self.series_points < 2 {
            return Err(Error::param(
                "series_points",
                self.series_points,
                "an integer >= 2",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sgn_is_eq_54_and_the_layer_saturates() {
        let sign = Switching::Sign;
        assert_eq!(
            [2.0, 0.0, -1e-300].map(|s| sign.apply(0, s)),
            [1.0, 0.0, -1.0]
        );
        let layer = Switching::BoundaryLayer {
            phi: [0.3, 0.1, 2.0],
        };
        assert_eq!(layer.apply(0, 0.15), 0.5);
        assert_eq!(layer.apply(1, -0.05), -0.5);
        assert_eq!(layer.apply(1, -0.5), -1.0);
        assert_eq!(layer.apply(2, 7.0), 1.0);
    }

    #[test]
    fn substeps_and_the_work_of_one_check_are_bounded() {
        let with = |substeps, duration| TrackingConfig {
            substeps,
            duration,
            ..TrackingConfig::default()
        };
        for bad in [0, MAX_SUBSTEPS + 1, 1_000_000_000] {
            let e = with(bad, None).check().unwrap_err().to_string();
            assert!(
                e.contains("`substeps`") && e.contains("from 1 to 1000"),
                "{e}"
            );
        }
        assert!(with(MAX_SUBSTEPS, None).check().is_ok());
        // 1000 substeps over 100 s at 1 kHz: 1e8 plant steps.
        let e = with(MAX_SUBSTEPS, Some(100.0))
            .check()
            .unwrap_err()
            .to_string();
        assert!(e.contains("`substeps`") && e.contains("at most 2e7"), "{e}");
        assert!(with(10, Some(100.0)).check().is_ok());
    }

    #[test]
    fn only_scenarios_1_to_3_are_paper_cases() {
        let phis: Vec<f64> = (1..=3)
            .map(|s| TrackingConfig::paper_case(s).map(|c| c.phi_d))
            .collect::<Result<_>>()
            .unwrap();
        assert_eq!(phis, [0.06, 0.08, 0.1]);
        let e = TrackingConfig::paper_case(0).unwrap_err().to_string();
        assert!(e.contains("`scenario`"), "{e}");
    }
}
