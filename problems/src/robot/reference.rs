//! The constant-speed reference along a path (PAPER.md section 5, eqs. 79-81).

use crate::curve::Curve;
use nalgebra::Vector2;

/// Desired platform position, velocity and acceleration at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceSample {
    /// `x_d = f(k)`, m.
    pub position: Vector2<f64>,
    /// `dx_d = f'(k) k'`, m/s.
    pub velocity: Vector2<f64>,
    /// `ddx_d = f''(k) k'^2 + f'(k) k''`, m/s^2.
    pub acceleration: Vector2<f64>,
}

/// Why a curve cannot be followed at constant speed.
#[derive(Debug, Clone, thiserror::Error)]
pub enum ReferenceError {
    /// `|f'(k)|` vanishes or is not finite, so `dk/dt = V_d / |f'(k)|` is undefined.
    #[error("the path has no finite non-zero tangent at k = {k} (|f'| = {speed})")]
    Tangent {
        /// Where.
        k: f64,
        /// `|f'(k)|` there.
        speed: f64,
    },
}

/// Below this `|f'(k)|` (m per unit k) the tangent counts as vanished.
const MIN_TANGENT: f64 = 1e-9;

/// `V_d / |f'(k)|`, checked.
fn rate(curve: &dyn Curve, speed: f64, k: f64) -> Result<f64, ReferenceError> {
    let n = Vector2::from(curve.velocity(k)).norm();
    if n.is_finite() && n > MIN_TANGENT {
        Ok(speed / n)
    } else {
        Err(ReferenceError::Tangent { k, speed: n })
    }
}

/// The time the constant-speed reference needs to traverse `curve`: its arc length
/// `int_0^1 |f'(k)| dk` (composite 5-point Gauss-Legendre on 64 panels) over `speed`.
pub fn path_time(curve: &dyn Curve, speed: f64) -> f64 {
    const NODES: [f64; 5] = [
        -0.906_179_845_938_664,
        -0.538_469_310_105_683,
        0.0,
        0.538_469_310_105_683,
        0.906_179_845_938_664,
    ];
    const WEIGHTS: [f64; 5] = [
        0.236_926_885_056_189,
        0.478_628_670_499_366,
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
    ];
    const PANELS: usize = 64;
    let h = 1.0 / PANELS as f64;
    let mut length = 0.0;
    for p in 0..PANELS {
        let mid = (p as f64 + 0.5) * h;
        for (x, w) in NODES.iter().zip(WEIGHTS) {
            let k = mid + 0.5 * h * x;
            length += 0.5 * h * w * Vector2::from(curve.velocity(k)).norm();
        }
    }
    length / speed
}

/// The reference of PAPER.md section 5 sampled every `dt` seconds from `t = 0`: the curve
/// parameter obeys `dk/dt = V_d / |f'(k)|`, `k(0) = 0` (integrated by RK4 with step `dt`;
/// stages clamped to `k <= 1`), so the point moves at speed `V_d` until `k` reaches 1;
/// from the first sample with `k >= 1` on it holds the goal `f(1)` at rest.
///
/// An infinite iterator over [`ReferenceSample`]s (`Result` because a path may have a
/// vanishing tangent, found where the integration meets it).
#[derive(Clone)]
pub struct ConstantSpeed<'a> {
    curve: &'a dyn Curve,
    speed: f64,
    dt: f64,
    k: f64,
    failed: bool,
}

impl std::fmt::Debug for ConstantSpeed<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ConstantSpeed")
            .field("speed", &self.speed)
            .field("dt", &self.dt)
            .field("k", &self.k)
            .finish_non_exhaustive()
    }
}

impl<'a> ConstantSpeed<'a> {
    /// The reference along `curve` at `speed` (m/s, > 0) sampled every `dt` (s, > 0);
    /// both checked by the caller ([`super::TrackingConfig::check`]).
    pub fn new(curve: &'a dyn Curve, speed: f64, dt: f64) -> Self {
        ConstantSpeed {
            curve,
            speed,
            dt,
            k: 0.0,
            failed: false,
        }
    }

    /// The sample at the current `k`.
    fn sample(&self) -> Result<ReferenceSample, ReferenceError> {
        let c = self.curve;
        let position = Vector2::from(c.position(self.k));
        if self.k >= 1.0 {
            return Ok(ReferenceSample {
                position,
                velocity: Vector2::zeros(),
                acceleration: Vector2::zeros(),
            });
        }
        let f1 = Vector2::from(c.velocity(self.k));
        let f2 = Vector2::from(c.acceleration(self.k));
        let kd = rate(c, self.speed, self.k)?;
        let kdd = -self.speed * self.speed * f1.dot(&f2) / f1.norm_squared().powi(2);
        Ok(ReferenceSample {
            position,
            velocity: f1 * kd,
            acceleration: f2 * (kd * kd) + f1 * kdd,
        })
    }

    /// Advances `k` by one RK4 step of `dt`.
    fn advance(&mut self) -> Result<(), ReferenceError> {
        if self.k >= 1.0 {
            return Ok(());
        }
        let (c, v, h) = (self.curve, self.speed, self.dt);
        let at = |k: f64| rate(c, v, k.min(1.0));
        let k1 = at(self.k)?;
        let k2 = at(self.k + h / 2.0 * k1)?;
        let k3 = at(self.k + h / 2.0 * k2)?;
        let k4 = at(self.k + h * k3)?;
        self.k = (self.k + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)).min(1.0);
        Ok(())
    }
}

impl Iterator for ConstantSpeed<'_> {
    type Item = Result<ReferenceSample, ReferenceError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        let out = self.sample().and_then(|s| self.advance().map(|()| s));
        self.failed = out.is_err();
        Some(out)
    }
}
