//! Plain line charts: sweep curves, and the panels of downstream time series; and
//! scatter charts of point sets (the final fronts of two-objective runs).

use super::{Axis, ChartError, ChartResult, SIZE, cartesian, colour, emptiest_corner, legend, svg};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One line, with an optional highlighted point (a sweep's x*).
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Legend label.
    pub label: String,
    /// Points in order (non-finite ones are left out).
    pub points: Vec<(f64, f64)>,
    /// A point drawn as a marker on the line.
    pub marker: Option<(f64, f64)>,
}

/// One line per entry; `y` is fitted to the data (log when it spans decades and is
/// positive, unless `log_y` forces it).
pub(crate) fn lines(
    title: &str,
    x_label: &str,
    y_label: &str,
    log_y: Option<bool>,
    data: &[Line],
) -> ChartResult {
    let all = finite_points(data);
    let x = Axis::fit(all.iter().map(|p| p.0), Some(false), x_label)
        .ok_or_else(|| ChartError::NoData("no finite point to draw".into()))?;
    let y = Axis::fit(all.iter().map(|p| p.1), log_y, y_label)
        .ok_or_else(|| ChartError::NoData("no finite point to draw".into()))?;
    svg(SIZE, |root| draw_lines(root, title, &x, &y, data))
}

/// One point set per entry, each point a dot (no line): linear axes fitted to the data.
pub(crate) fn scatter(title: &str, x_label: &str, y_label: &str, data: &[Line]) -> ChartResult {
    let all = finite_points(data);
    let x = Axis::fit(all.iter().map(|p| p.0), Some(false), x_label)
        .ok_or_else(|| ChartError::NoData("no finite point to draw".into()))?;
    let y = Axis::fit(all.iter().map(|p| p.1), Some(false), y_label)
        .ok_or_else(|| ChartError::NoData("no finite point to draw".into()))?;
    svg(SIZE, |root| {
        cartesian!(root, title, &x, &y, |chart| {
            for (i, set) in data.iter().enumerate() {
                let c = colour(i);
                chart
                    .draw_series(
                        set.points
                            .iter()
                            .filter(|p| p.0.is_finite() && p.1.is_finite())
                            .map(|&p| Circle::new(p, 3, c.filled())),
                    )
                    .map_err(super::err)?
                    .label(set.label.clone())
                    .legend(move |(lx, ly)| Circle::new((lx + 10, ly), 3, c.filled()));
            }
            legend!(chart, emptiest_corner(all.clone(), &x, &y));
            Ok(())
        })
    })
}

/// The finite points of every line.
pub(crate) fn finite_points(data: &[Line]) -> Vec<(f64, f64)> {
    data.iter()
        .flat_map(|l| l.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect()
}

/// Draws `data` on `area` with the axes `x` and `y`, a legend in the emptiest corner.
pub(crate) fn draw_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    x: &Axis,
    y: &Axis,
    data: &[Line],
) -> ChartResult<()> {
    cartesian!(area, title, x, y, |chart| {
        let shown = |p: &(f64, f64)| {
            p.0.is_finite() && p.1.is_finite() && (y.scale == super::Scale::Linear || p.1 > 0.0)
        };
        for (i, line) in data.iter().enumerate() {
            let c = colour(i);
            chart
                .draw_series(LineSeries::new(
                    line.points.iter().copied().filter(|p| shown(p)),
                    c.stroke_width(2),
                ))
                .map_err(super::err)?
                .label(line.label.clone())
                .legend(move |(lx, ly)| {
                    PathElement::new(vec![(lx, ly), (lx + 20, ly)], c.stroke_width(2))
                });
            if let Some(m) = line.marker.filter(|m| shown(m)) {
                chart
                    .draw_series(std::iter::once(Circle::new(m, 5, c.filled())))
                    .map_err(super::err)?;
            }
        }
        legend!(chart, emptiest_corner(finite_points(data), x, y));
        Ok(())
    })
}
