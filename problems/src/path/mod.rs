//! Spline path planning among obstacles: the paper's cost (PAPER.md section 2, eqs.
//! 62-78), its scenarios, a generator of random scenarios, and exact quality measures.
//!
//! - [`PathProblem`] / [`PathParams`]: the [`optbench_core::Problem`] (registered as
//!   `path`, presets `s1`, `s2`, `s3`).
//! - [`PathTypedProblem`] / [`PathTypedParams`]: the same planning with the number of
//!   control points as an integer variable and the obstacles as constraints (registered
//!   as `path-typed`, with the same presets and parameters).
//! - [`CubicSpline`], [`PlanarSpline`]: the not-a-knot interpolating spline (MATLAB
//!   `spline`); [`PlanarSpline`] implements [`crate::curve::Curve`] for tracking.
//! - [`Scenario`]: start, goal, box and obstacles, from TOML files (the paper's three are
//!   embedded; see `problems/scenarios/`), with errors naming the file and key.
//! - [`RandomScenario`]: seeded random scenarios.
//! - [`shortest_path`]: the exact shortest collision-free path (tangent graph), and
//!   [`curve_clearance`]: the continuous curve's clearance, for the quality measures.

mod builtin;
mod clearance;
mod cost;
mod obstacle;
mod problem;
mod random;
pub mod scenario;
mod shortest;
mod spline;
mod tracking;
mod typed;

pub use builtin::PathTypedParams;
pub use clearance::curve_clearance;
pub use cost::{CostParts, knots, sample_parameters};
pub use obstacle::{Circle, Obstacle, Rect};
pub use problem::{COLLISION_TOLERANCE, MAX_N, MAX_NOP, PathParams, PathProblem};
pub use random::RandomScenario;
pub use scenario::{MAX_OBSTACLES, PAPER_BOX, Scenario, ScenarioError};
pub use shortest::{ShortestPath, shortest_path};
pub use spline::{CubicSpline, PlanarSpline};
pub use typed::PathTypedProblem;
