//! Kinematics of the 3-RPR robot (PAPER.md section 6, eqs. 1-15): leg coordinates, leg
//! Jacobians, forward kinematics by Newton, singularity measures.

use super::params::RobotParams;
use nalgebra::{Matrix3, Vector2, Vector3};
use optbench_core::Result;
use std::f64::consts::PI;

/// Angles of the base joints A_i and of the platform joints C_i about their centroids
/// (`psi_i = phi_i = (-pi/6, pi/2, 7 pi/6)`, eq. 11).
const JOINT_ANGLES: [f64; 3] = [-PI / 6.0, PI / 2.0, 7.0 * PI / 6.0];

/// A 3-RPR robot built from [`RobotParams`]: joint positions precomputed, every method
/// allocation-free.
///
/// Pose `q = (x_p, y_p, phi_p)`: platform centroid (m) and rotation (rad, positive
/// counter-clockwise). Leg i runs from the base joint `A_i` to the platform joint
/// `C_i = P + r (cos(phi_i + phi_p), sin(phi_i + phi_p))`; its length is `l + rho_i`.
#[derive(Debug, Clone)]
pub struct Robot {
    pub(super) params: RobotParams,
    base: [Vector2<f64>; 3],
    platform: [Vector2<f64>; 3],
}

/// The three legs at one pose: everything the Jacobians and the dynamics need.
#[derive(Debug, Clone, Copy)]
pub struct Legs {
    /// Leg vectors `d_i = C_i - A_i`, m.
    pub d: [Vector2<f64>; 3],
    /// Platform joint offsets `e_i = C_i - P` in the fixed frame, m.
    pub e: [Vector2<f64>; 3],
    /// Leg lengths `|d_i| = l + rho_i`, m.
    pub length: [f64; 3],
}

/// The joint coordinates of a pose (inverse kinematics).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegCoordinates {
    /// Prismatic strokes `rho_i = |d_i| - l`, m (eq. 15 **\[fix\]**: the norm instead of
    /// eq. 15's division by cos(theta)).
    pub rho: Vector3<f64>,
    /// Leg angles `theta_i = atan2(d_iy, d_ix)`, rad (eq. 14).
    pub theta: Vector3<f64>,
}

/// How close a pose is to a singularity of `J_rho`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Singularity {
    /// `|det J_rho|`, m (columns x, y are dimensionless, column phi is in m). Zero on the
    /// singular orientation phi = 0 (base and platform are similar triangles).
    pub det: f64,
    /// 2-norm condition number of `J_rho` (in the units above); infinite when singular.
    pub condition: f64,
}

/// Forward kinematics did not converge.
#[derive(Debug, Clone, thiserror::Error)]
#[error("forward kinematics: Newton did not converge from {start:?} (residual {residual:e} m)")]
pub struct ForwardKinematicsError {
    /// The start pose.
    pub start: [f64; 3],
    /// The remaining `max_i |rho_i(q) - rho_i|`.
    pub residual: f64,
}

/// 2-D cross product `a x b`.
pub(super) fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// `d/dphi` of a vector rotating with the platform: `(-v_y, v_x)`.
pub(super) fn perp(v: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

impl Robot {
    /// Builds the robot; fails with the offending key if `params` is invalid.
    pub fn new(params: RobotParams) -> Result<Self> {
        params.check("robot")?;
        let big_r = params.base_side / 3f64.sqrt();
        let small_r = params.platform_side / 3f64.sqrt();
        let centre = Vector2::from(params.base_center);
        let base = JOINT_ANGLES.map(|a| centre + big_r * Vector2::new(a.cos(), a.sin()));
        let platform = JOINT_ANGLES.map(|a| small_r * Vector2::new(a.cos(), a.sin()));
        Ok(Robot {
            params,
            base,
            platform,
        })
    }

    /// The parameters the robot was built from.
    pub fn params(&self) -> &RobotParams {
        &self.params
    }

    /// The base joints `A_i`, m.
    pub fn base_joints(&self) -> [Vector2<f64>; 3] {
        self.base
    }

    /// Leg vectors, platform offsets and lengths at pose `q`.
    pub fn legs(&self, q: &Vector3<f64>) -> Legs {
        let (s, c) = q.z.sin_cos();
        let p = Vector2::new(q.x, q.y);
        let e = self
            .platform
            .map(|b| Vector2::new(c * b.x - s * b.y, s * b.x + c * b.y));
        let d = [0, 1, 2].map(|i| p + e[i] - self.base[i]);
        let length = d.map(|di| di.norm());
        Legs { d, e, length }
    }

    /// Inverse kinematics: `(rho_i, theta_i)` at pose `q`.
    pub fn inverse_kinematics(&self, q: &Vector3<f64>) -> LegCoordinates {
        let legs = self.legs(q);
        LegCoordinates {
            rho: Vector3::from(legs.length.map(|len| len - self.params.link_length)),
            theta: Vector3::from(legs.d.map(|d| d.y.atan2(d.x))),
        }
    }

    /// `J_rho = d rho / d q`; row i is `(u_x, u_y, e_i x u_i)` with `u_i = d_i/|d_i|`.
    /// `H(q) = J_rho^T` maps the leg forces to generalised forces (eqs. 24-32).
    pub fn j_rho(&self, legs: &Legs) -> Matrix3<f64> {
        let mut j = Matrix3::zeros();
        for i in 0..3 {
            let u = legs.d[i] / legs.length[i];
            j[(i, 0)] = u.x;
            j[(i, 1)] = u.y;
            j[(i, 2)] = cross(&legs.e[i], &u);
        }
        j
    }

    /// `J_theta = d theta / d q`; row i is `(-d_y, d_x, d . e_i) / |d_i|^2`.
    pub fn j_theta(&self, legs: &Legs) -> Matrix3<f64> {
        let mut j = Matrix3::zeros();
        for i in 0..3 {
            let (d, e) = (legs.d[i], legs.e[i]);
            let l2 = legs.length[i] * legs.length[i];
            j[(i, 0)] = -d.y / l2;
            j[(i, 1)] = d.x / l2;
            j[(i, 2)] = d.dot(&e) / l2;
        }
        j
    }

    /// Forward kinematics: the pose whose strokes are `rho`, by Newton's method from
    /// `start`.
    ///
    /// The robot has a singular orientation at `phi = 0` for every position (PAPER.md
    /// section 6), and mirrored solutions on its two sides: `start` must lie on the same
    /// side of `phi = 0` as the answer (the paper keeps `phi` in `[0.05, 0.1]`; the box
    /// centre `(0.05, 0.05, 0.075)` is a good start there). Converges when every stroke
    /// matches within 1e-13 m; at most 50 iterations.
    pub fn forward_kinematics(
        &self,
        rho: &Vector3<f64>,
        start: &Vector3<f64>,
    ) -> std::result::Result<Vector3<f64>, ForwardKinematicsError> {
        const TOL: f64 = 1e-13;
        let mut q = *start;
        let mut residual = f64::INFINITY;
        for _ in 0..50 {
            let r = self.inverse_kinematics(&q).rho - rho;
            residual = r.amax();
            if residual <= TOL {
                return Ok(q);
            }
            let Some(inv) = self.j_rho(&self.legs(&q)).try_inverse() else {
                break;
            };
            q -= inv * r;
            if !q.iter().all(|v| v.is_finite()) {
                break;
            }
        }
        Err(ForwardKinematicsError {
            start: [start.x, start.y, start.z],
            residual,
        })
    }

    /// `|det J_rho|` and the condition number of `J_rho` at pose `q`.
    pub fn singularity(&self, q: &Vector3<f64>) -> Singularity {
        let j = self.j_rho(&self.legs(q));
        let sv = j.singular_values();
        let (max, min) = (sv.max(), sv.min());
        Singularity {
            det: j.determinant().abs(),
            condition: if min > 0.0 { max / min } else { f64::INFINITY },
        }
    }
}

/// Whether every stroke lies in `[range[0], range[1]]` (Table 1: `[0, 0.2]` m).
pub fn within_stroke(rho: &Vector3<f64>, range: [f64; 2]) -> bool {
    rho.iter().all(|r| (range[0]..=range[1]).contains(r))
}
