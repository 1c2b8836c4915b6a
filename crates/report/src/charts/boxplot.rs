//! Box plots of final values.

use super::{Axis, ChartError, ChartResult, FONT, SIZE, Scale, cartesian, colour, svg};
use optbench_stats::quantile;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The final values of one optimiser.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxData {
    /// Name under the box.
    pub label: String,
    /// Finite final values.
    pub values: Vec<f64>,
}

/// Tukey box plots, one per optimiser: the box spans the quartiles (type 7), the line is
/// the median, whiskers reach the most extreme values within 1.5 IQR of the box, points
/// beyond are drawn one by one.
pub(crate) fn box_plot(title: &str, y_label: &str, data: &[BoxData]) -> ChartResult {
    let y = Axis::fit(
        data.iter().flat_map(|d| d.values.iter().copied()),
        None,
        y_label,
    )
    .ok_or_else(|| ChartError::NoData("no finite value to draw".into()))?;
    let x = Axis::new(-0.5, data.len() as f64 - 0.5, Scale::Linear, "");
    let no_ticks = |_: &f64| String::new();
    svg(SIZE, |root| {
        cartesian!(root, title, &x, &y, &no_ticks, |chart| {
            for (i, d) in data.iter().enumerate() {
                let c = colour(i);
                let at = i as f64;
                let (bottom, _) = (y.lo, y.hi);
                let (px, py) = chart.backend_coord(&(at, bottom));
                root.draw(&Text::new(
                    d.label.clone(),
                    (px, py + 6),
                    TextStyle::from((FONT, 13).into_font()).pos(Pos::new(HPos::Center, VPos::Top)),
                ))
                .map_err(super::err)?;
                let mut v: Vec<f64> = d
                    .values
                    .iter()
                    .copied()
                    .filter(|v| v.is_finite() && (y.scale == Scale::Linear || *v > 0.0))
                    .collect();
                if v.is_empty() {
                    continue;
                }
                v.sort_by(f64::total_cmp);
                let (q1, m, q3) = (quantile(&v, 0.25), quantile(&v, 0.5), quantile(&v, 0.75));
                let iqr = q3 - q1;
                let lo_fence = q1 - 1.5 * iqr;
                let hi_fence = q3 + 1.5 * iqr;
                let w_lo = v.iter().copied().find(|&x| x >= lo_fence).unwrap_or(q1);
                let w_hi = v
                    .iter()
                    .rev()
                    .copied()
                    .find(|&x| x <= hi_fence)
                    .unwrap_or(q3);
                let (l, r) = (at - 0.28, at + 0.28);
                chart
                    .draw_series([
                        Rectangle::new([(l, q1), (r, q3)], c.mix(0.25).filled()),
                        Rectangle::new([(l, q1), (r, q3)], c.stroke_width(1)),
                    ])
                    .map_err(super::err)?;
                chart
                    .draw_series([
                        PathElement::new(vec![(l, m), (r, m)], c.stroke_width(3)),
                        PathElement::new(vec![(at, q3), (at, w_hi)], c.stroke_width(1)),
                        PathElement::new(vec![(at, q1), (at, w_lo)], c.stroke_width(1)),
                        PathElement::new(
                            vec![(at - 0.1, w_hi), (at + 0.1, w_hi)],
                            c.stroke_width(1),
                        ),
                        PathElement::new(
                            vec![(at - 0.1, w_lo), (at + 0.1, w_lo)],
                            c.stroke_width(1),
                        ),
                    ])
                    .map_err(super::err)?;
                chart
                    .draw_series(
                        v.iter()
                            .filter(|&&x| x < w_lo || x > w_hi)
                            .map(|&x| Circle::new((at, x), 3, c.stroke_width(1))),
                    )
                    .map_err(super::err)?;
            }
            Ok(())
        })
    })
}
