//! Runtime ECDF: the fraction of (run, target) pairs solved within a budget.

use super::{Axis, ChartResult, SIZE, Scale, cartesian, colour, emptiest_corner, legend, svg};
use plotters::prelude::*;

/// The ECDF of one optimiser: `(evaluations, fraction)` at each grid point.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Curve {
    /// Legend label.
    pub(crate) label: String,
    /// Points, ascending in evaluations.
    pub(crate) points: Vec<(f64, f64)>,
}

/// Step curves of the runtime ECDF against evaluations (log scale), one per optimiser.
pub(crate) fn ecdf(title: &str, max_evals: f64, curves: &[Curve]) -> ChartResult {
    let x = Axis::new(1.0, max_evals.max(10.0), Scale::Log, "evaluations");
    let y = Axis::new(
        0.0,
        1.02,
        Scale::Linear,
        "fraction of (run, target) pairs solved",
    );
    svg(SIZE, |root| {
        cartesian!(root, title, &x, &y, |chart| {
            for (i, curve) in curves.iter().enumerate() {
                let c = colour(i);
                let mut steps = Vec::with_capacity(2 * curve.points.len());
                for (k, &(e, f)) in curve.points.iter().enumerate() {
                    if k > 0 {
                        steps.push((e, curve.points[k - 1].1));
                    }
                    steps.push((e, f));
                }
                chart
                    .draw_series(LineSeries::new(steps, c.stroke_width(2)))
                    .map_err(super::err)?
                    .label(curve.label.clone())
                    .legend(move |(lx, ly)| {
                        PathElement::new(vec![(lx, ly), (lx + 20, ly)], c.stroke_width(2))
                    });
            }
            let pts = curves.iter().flat_map(|c| c.points.iter().copied());
            legend!(chart, emptiest_corner(pts, &x, &y));
            Ok(())
        })
    })
}
