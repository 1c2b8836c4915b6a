//! The path problem's downstream checks: sliding mode tracking of the spline by the 3-RPR
//! robot ([`crate::robot`]), with collisions measured against the grown obstacles, under
//! the scenario's switching law and under the paper's pure `sgn`.

use super::obstacle::Obstacle;
use super::spline::PlanarSpline;
use crate::curve::Curve;
use crate::robot::downstream::SGN_ID;
use crate::robot::{SmcTracking, Switching, TrackingConfig};
use optbench_core::{Error, Result};

/// Builds the spline of a decision vector: start, the control points, goal, on the knots.
#[derive(Debug, Clone)]
pub(super) struct SplineOf {
    knots: Vec<f64>,
    start: [f64; 2],
    goal: [f64; 2],
}

impl SplineOf {
    pub(super) fn new(knots: &[f64], start: [f64; 2], goal: [f64; 2]) -> Self {
        SplineOf {
            knots: knots.to_vec(),
            start,
            goal,
        }
    }

    /// The spline through start, `x = [fx1..fxn, fy1..fyn]` and goal.
    ///
    /// # Errors
    /// [`Error::Param`] if `x` does not have `2 n` entries (or they are not finite).
    pub(super) fn build(&self, x: &[f64]) -> Result<PlanarSpline> {
        let n = self.knots.len() - 2;
        if x.len() != 2 * n {
            return Err(Error::param(
                "x",
                format!("{} values", x.len()),
                "2 n values [fx1..fxn, fy1..fyn]",
            ));
        }
        let (s, g) = (self.start, self.goal);
        let xs = [&[s[0]], &x[..n], &[g[0]]].concat();
        let ys = [&[s[1]], &x[n..], &[g[1]]].concat();
        PlanarSpline::not_a_knot(&self.knots, &xs, &ys)
    }
}

/// Signed distance from `p` to the nearest of `obstacles`: negative inside, `+inf` when
/// there are none.
pub(super) fn clearance_among(obstacles: &[Obstacle], p: [f64; 2]) -> f64 {
    obstacles
        .iter()
        .map(|o| o.signed_distance(p))
        .fold(f64::INFINITY, f64::min)
}

/// The tracking check of the splines `spline_of` builds, among `grown` obstacles.
fn smc_tracking(
    config: TrackingConfig,
    spline_of: SplineOf,
    grown: Vec<Obstacle>,
) -> Result<SmcTracking> {
    SmcTracking::new(
        config,
        Box::new(move |x: &[f64]| -> Result<Box<dyn Curve>> { Ok(Box::new(spline_of.build(x)?)) }),
        Box::new(move |p| clearance_among(&grown, p)),
    )
}

/// The tracking checks: [`ID`](crate::robot::downstream::ID) with `config`, then, unless `config` already switches
/// by `sgn`, [`SGN_ID`]: the same configuration with [`Switching::Sign`].
pub(super) fn smc_trackings(
    config: TrackingConfig,
    spline_of: SplineOf,
    grown: Vec<Obstacle>,
) -> Result<Vec<SmcTracking>> {
    let main = smc_tracking(config.clone(), spline_of.clone(), grown.clone())?;
    if config.switching == Switching::Sign {
        return Ok(vec![main]);
    }
    let sign = TrackingConfig {
        switching: Switching::Sign,
        ..config
    };
    Ok(vec![
        main,
        smc_tracking(sign, spline_of, grown)?.named(SGN_ID),
    ])
}
