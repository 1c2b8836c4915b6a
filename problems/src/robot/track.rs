//! One tracking simulation: the constant-speed reference, the sliding mode controller on
//! the nominal model, the true plant, and the verdict.

use super::config::TrackingConfig;
use super::dynamics::State;
use super::kinematics::Robot;
use super::reference::{ConstantSpeed, path_time};
use super::signals::Signals;
use super::smc::{PoseReference, SlidingMode};
use super::verdict::{Extremes, TrackingMetrics};
use crate::curve::Curve;
use nalgebra::Vector3;
use optbench_core::{Error, Result, Verdict};

/// The outcome of [`track`]: the sampled signals, the metrics and the verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracking {
    /// The signals at every controller sample, at full resolution.
    pub signals: Signals,
    /// The typed metrics (also in `verdict.metrics`).
    pub metrics: TrackingMetrics,
    /// The verdict: metrics as measures, failed criteria, downsampled charts.
    pub verdict: Verdict,
}

/// The most controller samples one run records (2e6: 33 simulated minutes at 1 kHz,
/// about 160 MB of signals).
pub const MAX_SAMPLES: f64 = 2e6;

/// Simulates the plant tracking `curve` under the sliding mode controller and judges
/// the result.
///
/// `clearance` is the signed distance from a platform position to the nearest (grown)
/// obstacle, negative inside (`&|_| f64::INFINITY` when there are none); it is evaluated
/// at the executed platform position of every sample.
///
/// The controller runs every `Ts` on the nominal model with the measured (exact) state
/// and its forces are held (zero-order hold) while the plant, the true model, is
/// integrated by `substeps` RK4 steps. The simulation stops early if the state or the
/// forces stop being finite (reported as `diverged`).
///
/// # Errors
/// A parameter of `config` out of range (naming the key), a duration of more than
/// [`MAX_SAMPLES`] samples or of more than
/// [`MAX_PLANT_STEPS`](super::config::MAX_PLANT_STEPS) plant steps (`substeps ×
/// duration / ts`), or a curve whose tangent vanishes somewhere (the
/// constant-speed reference is undefined there).
pub fn track(
    curve: &dyn Curve,
    clearance: &dyn Fn([f64; 2]) -> f64,
    config: &TrackingConfig,
) -> Result<Tracking> {
    config.check()?;
    let plant = Robot::new(config.plant.clone())?;
    let model = Robot::new(config.nominal.clone())?;
    let path_time = path_time(curve, config.speed);
    let duration = config.duration.unwrap_or(path_time + config.hold);
    // Samples at t = 0, Ts, ..., the last one at or after `duration`.
    let samples = (duration / config.ts).ceil();
    if samples.is_nan() || samples > MAX_SAMPLES {
        return Err(Error::param(
            "duration",
            duration,
            &format!("at most {MAX_SAMPLES:e} controller samples (duration / ts)"),
        ));
    }
    super::config::check_plant_steps(duration, config.ts, config.substeps)?;
    let steps = samples as usize;
    let mut signals = Signals::with_capacity(steps + 1);
    let mut extremes = Extremes::new();
    let mut controller = SlidingMode::new(
        &model,
        config.lambda,
        config.k,
        config.switching.clone(),
        config.ts,
    );
    let mut state = State {
        q: Vector3::from(config.initial_pose),
        qd: Vector3::zeros(),
    };
    let h = config.ts / config.substeps as f64;
    let mut diverged = false;
    for (n, sample) in ConstantSpeed::new(curve, config.speed, config.ts)
        .take(steps + 1)
        .enumerate()
    {
        let sample = sample.map_err(|e| Error::Plugin(Box::new(e)))?;
        let r = PoseReference {
            q: Vector3::new(sample.position.x, sample.position.y, config.phi_d),
            qd: Vector3::new(sample.velocity.x, sample.velocity.y, 0.0),
            qdd: Vector3::new(sample.acceleration.x, sample.acceleration.y, 0.0),
        };
        let u = controller.control(&state, &r).forces;
        if !u.iter().all(|v| v.is_finite()) {
            diverged = true;
            break;
        }
        let t = n as f64 * config.ts;
        extremes.observe(&plant, &state.q, clearance);
        signals.push(t, &state.q, &r.q, &u);
        if n == steps {
            break;
        }
        for _ in 0..config.substeps {
            state = plant.rk4_step(&state, &u, h);
        }
        if !state.is_finite() {
            diverged = true;
            break;
        }
    }
    let metrics =
        TrackingMetrics::measure(&signals, &extremes, path_time, diverged, &config.thresholds);
    let verdict = metrics.verdict(&config.thresholds, signals.charts(config.series_points));
    Ok(Tracking {
        signals,
        metrics,
        verdict,
    })
}
