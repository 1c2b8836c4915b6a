//! The planar 3-RPR parallel robot and sliding mode tracking of a path: the path
//! problem's downstream feasibility check (PAPER.md sections 5-7).
//!
//! - [`params`]: geometry, masses and loads ([`RobotParams::nominal`] for the controller,
//!   [`RobotParams::paper_true`] for the plant, Table 4).
//! - [`kinematics`]: inverse and forward kinematics, leg Jacobians, singularity measures.
//! - [`dynamics`]: `M(q)`, `C(q, qd)`, `H(q) = J_rho^T`, forward dynamics and RK4.
//! - [`reference`](mod@reference): the constant-speed reference along a [`Curve`](crate::curve::Curve).
//! - [`smc`]: the sliding mode controller with an integral surface.
//! - [`track`](mod@track): one closed-loop simulation, its [`Signals`] and its
//!   [`Verdict`](optbench_core::Verdict) ([`verdict`]: the metrics and criteria).
//! - [`SmcTracking`]: the [`Downstream`](optbench_core::Downstream) check `"smc_tracking"`
//!   (and its variant `"smc_tracking_sgn"` with the paper's pure `sgn`).
//!
//! Units: SI throughout (m, rad, s, kg, N).
//!
//! # What is the paper and what is ours
//! - Paper: the geometry and masses of Table 1, the nominal and true values of Table 4,
//!   the Lagrangian model (eqs. 16-34), the integral sliding surface and control law
//!   (eqs. 39-61), the constant-speed reference (eqs. 79-81), the simulation cases of §8
//!   (start (0.01, 0.005, 0.05) at rest, V_d = 0.01 m/s, phi_d = 0.06 / 0.08 / 0.1).
//! - Fixes (PAPER.md): eq. 15 uses the norm, eq. 18 `xdot^2 + ydot^2`, the rotation is
//!   `+ phi_p`, eq. 61's switching sign follows eq. 53.
//! - Reconstructions: base centroid at (0.05, 0.05); `l_p = l/2`; a closed form of `C`
//!   in leg coordinates (checked against Lagrange's equations).
//! - Our choices (the paper gives none): `lambda = 20 1/s`, `K = 50` per coordinate, a
//!   boundary layer `Phi = 0.3` by default (the paper's `sgn` is
//!   [`Switching::Sign`]); controller at 1 kHz with zero-order hold, plant by RK4 at
//!   0.1 ms; `int(e)` from 0 by the rectangle rule; 2 s hold at the goal; the verdict's
//!   thresholds ([`Thresholds`]): 0.1 mm settling band and post-settling error, 1 s
//!   settling time, 1 mrad orientation error, 20 N actuator limit, 15 N RMS, 1000 N/s
//!   chattering, `|det J_rho| >= 0.005 m`, strokes in [0, 0.2] m, no collision.
//!
//! # Example
//! ```
//! use nalgebra::Vector3;
//! use optbench_problems::robot::{Robot, RobotParams, State};
//!
//! let robot = Robot::new(RobotParams::paper_true())?;
//! let q = Vector3::new(0.03, 0.06, 0.08);
//! // Inverse kinematics, then forward kinematics from the box centre (same side of the
//! // phi = 0 singularity).
//! let rho = robot.inverse_kinematics(&q).rho;
//! let back = robot.forward_kinematics(&rho, &Vector3::new(0.05, 0.05, 0.075))?;
//! assert!((back - q).amax() < 1e-10);
//! // Leg forces that hold the plant's 10 N / 2 N load: J_rho^T U = -F_ex.
//! let u = robot.input_matrix(&q).try_inverse().unwrap() * -Vector3::new(10.0, 2.0, 0.0);
//! let rest = State { q, qd: Vector3::zeros() };
//! assert!(robot.acceleration(&rest, &u).amax() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod config;
pub mod downstream;
pub mod dynamics;
pub mod kinematics;
pub mod params;
pub mod reference;
pub mod signals;
pub mod smc;
pub mod track;
pub mod verdict;

pub use config::{Switching, Thresholds, TrackingConfig};
pub use downstream::SmcTracking;
pub use dynamics::{State, Terms};
pub use kinematics::{LegCoordinates, Legs, Robot, Singularity};
pub use params::RobotParams;
pub use reference::{ConstantSpeed, ReferenceSample, path_time};
pub use signals::Signals;
pub use smc::{ControlOutput, PoseReference, SlidingMode};
pub use track::{Tracking, track};
pub use verdict::TrackingMetrics;
