//! Convergence: the median best-so-far with its interquartile band.

use super::{Axis, ChartResult, SIZE, cartesian, colour, emptiest_corner, legend, svg};
use plotters::prelude::*;

/// The convergence of one optimiser: `(x, q1, median, q3)` of the best-so-far over its
/// runs at each grid point (`+inf` where runs have no finite value yet).
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Legend label.
    pub label: String,
    /// Grid points.
    pub points: Vec<(f64, f64, f64, f64)>,
}

/// Median lines with shaded interquartile bands, one per optimiser. Points whose median is
/// not finite (or not positive on a log axis) are left out; band edges are clipped to the
/// axis.
pub(crate) fn convergence(title: &str, x: &Axis, y: &Axis, bands: &[Band]) -> ChartResult {
    svg(SIZE, |root| {
        cartesian!(root, title, x, y, |chart| {
            let usable = |v: f64| v.is_finite() && (y.scale == super::Scale::Linear || v > 0.0);
            for (i, band) in bands.iter().enumerate() {
                let c = colour(i);
                let pts: Vec<&(f64, f64, f64, f64)> =
                    band.points.iter().filter(|p| usable(p.2)).collect();
                let clip = |v: f64| v.clamp(y.lo, y.hi);
                let mut poly: Vec<(f64, f64)> = pts.iter().map(|p| (p.0, clip(p.3))).collect();
                poly.extend(pts.iter().rev().map(|p| (p.0, clip(p.1))));
                if poly.len() >= 3 {
                    chart
                        .draw_series(std::iter::once(Polygon::new(poly, c.mix(0.18).filled())))
                        .map_err(super::err)?;
                }
                chart
                    .draw_series(LineSeries::new(
                        pts.iter().map(|p| (p.0, clip(p.2))),
                        c.stroke_width(2),
                    ))
                    .map_err(super::err)?
                    .label(band.label.clone())
                    .legend(move |(lx, ly)| {
                        PathElement::new(vec![(lx, ly), (lx + 20, ly)], c.stroke_width(2))
                    });
            }
            let pts = bands.iter().flat_map(|b| {
                b.points
                    .iter()
                    .flat_map(|p| [(p.0, p.1), (p.0, p.2), (p.0, p.3)])
            });
            legend!(chart, emptiest_corner(pts, x, y));
            Ok(())
        })
    })
}
