//! Runtime ECDF: the fraction of (run, target) pairs solved within a budget, as one chart
//! or as a grid of panels (a COCO suite's dimension: all functions and each group).

use super::{
    Axis, ChartError, ChartResult, FONT, SIZE, Scale, cartesian, colour, emptiest_corner, err,
    legend, svg,
};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The ECDF of one optimiser: `(evaluations, fraction)` at each grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Points, ascending in evaluations.
    pub points: Vec<(f64, f64)>,
}

/// One panel of a grid of runtime ECDFs ([`ChartSpec::EcdfGrid`](super::ChartSpec::EcdfGrid)).
#[derive(Debug, Clone, PartialEq)]
pub struct EcdfPanel {
    /// Caption of the panel.
    pub title: String,
    /// The right end of its evaluations axis.
    pub max_evals: f64,
    /// One curve per optimiser, in the same order in every panel (same colours).
    pub curves: Vec<Curve>,
}

/// Columns of an [`ecdf_grid`].
const GRID_COLUMNS: usize = 3;

/// Width in pixels of an [`ecdf_grid`]: it fits the report's page (1100 px less its
/// padding) unscaled.
const GRID_WIDTH: u32 = 1050;

/// Height in pixels of one row of panels of an [`ecdf_grid`].
const GRID_ROW_HEIGHT: u32 = 290;

/// Height in pixels of the grid's title.
const TITLE_HEIGHT: u32 = 34;

/// Step curves of the runtime ECDF against evaluations (log scale), one per optimiser.
pub(crate) fn ecdf(title: &str, max_evals: f64, curves: &[Curve]) -> ChartResult {
    svg(SIZE, |root| {
        draw(
            root,
            title,
            max_evals,
            curves,
            "fraction of (run, target) pairs solved",
            true,
        )
    })
}

/// The panels in rows of [`GRID_COLUMNS`] under `title`, each an ECDF; the legend (the
/// same colours in every panel) in the first panel only.
pub(crate) fn ecdf_grid(title: &str, panels: &[EcdfPanel]) -> ChartResult {
    if panels.is_empty() {
        return Err(ChartError::NoData("no panel to draw".into()));
    }
    let rows = panels.len().div_ceil(GRID_COLUMNS);
    let height = TITLE_HEIGHT + GRID_ROW_HEIGHT * u32::try_from(rows).map_err(err)?;
    svg((GRID_WIDTH, height), |root| {
        let body = root.titled(title, (FONT, 18)).map_err(err)?;
        for (i, (area, p)) in body
            .split_evenly((rows, GRID_COLUMNS))
            .iter()
            .zip(panels)
            .enumerate()
        {
            draw(
                area,
                &p.title,
                p.max_evals,
                &p.curves,
                "fraction solved",
                i == 0,
            )?;
        }
        Ok(())
    })
}

/// Draws one ECDF chart into `root`.
fn draw(
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    max_evals: f64,
    curves: &[Curve],
    y_label: &str,
    with_legend: bool,
) -> ChartResult<()> {
    let x = Axis::new(1.0, max_evals.max(10.0), Scale::Log, "evaluations");
    let y = Axis::new(0.0, 1.02, Scale::Linear, y_label);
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
        if with_legend {
            let pts = curves.iter().flat_map(|c| c.points.iter().copied());
            legend!(chart, emptiest_corner(pts, &x, &y));
        }
        Ok(())
    })
}
