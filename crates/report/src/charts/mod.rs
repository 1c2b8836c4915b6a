//! Charts, drawn with plotters into SVG strings. Each chart takes its data as plain
//! structs and returns `Result<String, ChartError>` (the error says what failed); nothing here
//! panics or writes files. Sections ask for charts as data ([`ChartSpec`]), drawn once
//! when the document is assembled.

mod boxplot;
mod cd;
mod convergence;
mod ecdf;
mod figure;
mod lines;
mod panels;
mod simplex;
mod spec;
mod ticks;

pub use boxplot::BoxData;
pub(crate) use boxplot::box_plot;
pub(crate) use cd::{cd_diagram, nemenyi_groups};
pub use convergence::Band;
pub(crate) use convergence::convergence;
pub use ecdf::{Curve, EcdfPanel};
pub(crate) use ecdf::{ecdf, ecdf_grid};
pub use figure::{Overlay, overlay};
pub(crate) use figure::{figure, figure_row};
pub use lines::Line;
pub(crate) use lines::{lines, scatter};
pub use panels::Panel;
pub(crate) use panels::{TIME_AXIS, series_figures, series_panels};
pub(crate) use simplex::simplex;
pub use spec::ChartSpec;
pub(crate) use ticks::{LABELS, TickFormat};

use plotters::coord::Shift;
use plotters::prelude::*;

/// What a chart function returns: the SVG text, or what went wrong.
pub(crate) type ChartResult<T = String> = Result<T, ChartError>;

/// Why a chart was not drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ChartError {
    /// Its data hold nothing it can draw (no panel, no finite point, an empty extent,
    /// fewer methods than the chart compares); says what is missing.
    #[error("{0}")]
    NoData(String),
    /// The plotting library failed (its message).
    #[error("{0}")]
    Drawing(String),
}

/// Default chart size in pixels.
pub(crate) const SIZE: (u32, u32) = (760, 460);

/// Font family of every text (SVG text elements; no font files are read).
pub(crate) const FONT: &str = "sans-serif";

/// Turns any plotting error into the chart error.
pub(crate) fn err<E: std::fmt::Display>(e: E) -> ChartError {
    ChartError::Drawing(e.to_string())
}

/// The i-th colour of the Okabe-Ito palette (distinguishable with colour blindness),
/// cycling after 7.
pub(crate) fn colour(i: usize) -> RGBColor {
    const P: [(u8, u8, u8); 7] = [
        (0, 114, 178),
        (213, 94, 0),
        (0, 158, 115),
        (230, 159, 0),
        (204, 121, 167),
        (86, 180, 233),
        (0, 0, 0),
    ];
    let (r, g, b) = P[i % P.len()];
    RGBColor(r, g, b)
}

/// Linear or logarithmic axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic (positive values only).
    Log,
}

/// One axis: its range, scale and label.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Scale.
    pub scale: Scale,
    /// Label.
    pub label: String,
}

impl Axis {
    /// An axis over the finite `values` (non-positive ones ignored on a log axis), padded
    /// by 5 % (a factor on log axes); `None` if there is no usable value. `log`: `Some`
    /// forces the scale, `None` chooses log when every value is positive and they span at
    /// least two decades.
    pub fn fit(
        values: impl IntoIterator<Item = f64>,
        log: Option<bool>,
        label: &str,
    ) -> Option<Axis> {
        let finite: Vec<f64> = values.into_iter().filter(|v| v.is_finite()).collect();
        let (min, max) = finite
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let positive: Vec<f64> = finite.iter().copied().filter(|&v| v > 0.0).collect();
        let pmin = positive.iter().copied().fold(f64::INFINITY, f64::min);
        let pmax = positive.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let log = log.unwrap_or(
            !finite.is_empty() && positive.len() == finite.len() && pmax / pmin >= 100.0,
        );
        if log {
            if positive.is_empty() {
                return None;
            }
            let (lo, hi) = if pmax / pmin < 10.0 {
                let mid = (pmin * pmax).sqrt();
                (mid / 10f64.sqrt(), mid * 10f64.sqrt())
            } else {
                (pmin / 1.3, pmax * 1.3)
            };
            return Some(Axis {
                lo,
                hi,
                scale: Scale::Log,
                label: label.to_owned(),
            });
        }
        if finite.is_empty() {
            return None;
        }
        let span = max - min;
        let pad = if span > 0.0 {
            0.05 * span
        } else {
            0.5 * min.abs().max(1e-12)
        };
        Some(Axis {
            lo: min - pad,
            hi: max + pad,
            scale: Scale::Linear,
            label: label.to_owned(),
        })
    }

    /// An axis with a given range and scale.
    pub fn new(lo: f64, hi: f64, scale: Scale, label: &str) -> Axis {
        Axis {
            lo,
            hi,
            scale,
            label: label.to_owned(),
        }
    }
}

impl Axis {
    /// Where `v` falls on the axis, 0 at `lo` and 1 at `hi` (log scale on log axes).
    fn fraction(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln()),
        }
    }
}

/// The corner of the plot holding the fewest of `points` (within 40 % of the width and
/// 35 % of the height from it): where the legend hides the least data.
pub(crate) fn emptiest_corner(
    points: impl IntoIterator<Item = (f64, f64)>,
    x: &Axis,
    y: &Axis,
) -> SeriesLabelPosition {
    let mut counts = [0usize; 4]; // upper right, upper left, lower right, lower left
    for (px, py) in points {
        let (fx, fy) = (x.fraction(px), y.fraction(py));
        if !(fx.is_finite() && fy.is_finite()) {
            continue;
        }
        let (right, left, upper, lower) = (fx > 0.6, fx < 0.4, fy > 0.65, fy < 0.35);
        counts[0] += usize::from(right && upper);
        counts[1] += usize::from(left && upper);
        counts[2] += usize::from(right && lower);
        counts[3] += usize::from(left && lower);
    }
    let best = (0..4).min_by_key(|&i| counts[i]).unwrap_or(0);
    [
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft,
    ][best]
        .clone()
}

/// Draws into a fresh SVG of `size` pixels and returns its text.
pub(crate) fn svg(
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> ChartResult<()>,
) -> ChartResult {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw(&root)?;
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// Builds a Cartesian chart with the two axes (each linear or log) and its mesh, then
/// runs `$body` with the chart bound to `$chart`. The body is compiled once per
/// combination of scales, so it may use the chart's coordinates generically. Evaluates
/// to the body's `ChartResult<()>`. Tick labels get the digits their axis needs
/// ([`TickFormat`]); an optional fifth argument (a `&dyn Fn(&f64) -> String`) formats the
/// x ticks instead.
macro_rules! cartesian {
    ($root:expr, $caption:expr, $x:expr, $y:expr, |$chart:ident| $body:block) => {
        $crate::charts::cartesian!(
            $root,
            $caption,
            $x,
            $y,
            &{
                let f = $crate::charts::TickFormat::for_axis($x);
                move |v: &f64| f.label(*v)
            },
            |$chart| $body
        )
    };
    ($root:expr, $caption:expr, $x:expr, $y:expr, $xfmt:expr, |$chart:ident| $body:block) => {{
        let (x, y): (&$crate::charts::Axis, &$crate::charts::Axis) = ($x, $y);
        let xfmt: &dyn Fn(&f64) -> String = $xfmt;
        let yfmt = {
            let f = $crate::charts::TickFormat::for_axis(y);
            move |v: &f64| f.label(*v)
        };
        let mut builder = ChartBuilder::on($root);
        builder
            .caption($caption, ($crate::charts::FONT, 18))
            .margin(14)
            .x_label_area_size(42)
            .y_label_area_size(72);
        use $crate::charts::Scale::{Linear, Log};
        macro_rules! mesh {
            ($c:ident) => {
                $c.configure_mesh()
                    .x_desc(x.label.as_str())
                    .y_desc(y.label.as_str())
                    .x_labels($crate::charts::LABELS)
                    .y_labels($crate::charts::LABELS)
                    .x_label_formatter(xfmt)
                    .y_label_formatter(&yfmt)
                    .label_style(($crate::charts::FONT, 12))
                    .light_line_style(RGBColor(235, 235, 235))
                    .draw()
                    .map_err($crate::charts::err)?
            };
        }
        match (x.scale, y.scale) {
            (Linear, Linear) => {
                let mut $chart = builder
                    .build_cartesian_2d(x.lo..x.hi, y.lo..y.hi)
                    .map_err($crate::charts::err)?;
                mesh!($chart);
                $body
            }
            (Linear, Log) => {
                let mut $chart = builder
                    .build_cartesian_2d(x.lo..x.hi, (y.lo..y.hi).log_scale())
                    .map_err($crate::charts::err)?;
                mesh!($chart);
                $body
            }
            (Log, Linear) => {
                let mut $chart = builder
                    .build_cartesian_2d((x.lo..x.hi).log_scale(), y.lo..y.hi)
                    .map_err($crate::charts::err)?;
                mesh!($chart);
                $body
            }
            (Log, Log) => {
                let mut $chart = builder
                    .build_cartesian_2d((x.lo..x.hi).log_scale(), (y.lo..y.hi).log_scale())
                    .map_err($crate::charts::err)?;
                mesh!($chart);
                $body
            }
        }
    }};
}
pub(crate) use cartesian;

/// Draws the legend of a chart whose series carry labels.
macro_rules! legend {
    ($chart:ident, $pos:expr) => {
        $chart
            .configure_series_labels()
            .position($pos)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font(($crate::charts::FONT, 12))
            .draw()
            .map_err($crate::charts::err)?
    };
}
pub(crate) use legend;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_choose_log_for_wide_positive_ranges() {
        let a = Axis::fit([1e-6, 1.0, f64::INFINITY], None, "f").unwrap();
        assert_eq!(a.scale, Scale::Log);
        assert!(a.lo < 1e-6 && a.hi > 1.0);
        let b = Axis::fit([-1.0, 2.0], None, "f").unwrap();
        assert_eq!(b.scale, Scale::Linear);
        assert!(Axis::fit([f64::INFINITY], None, "f").is_none());
        let c = Axis::fit([3.0, 3.0], Some(false), "f").unwrap();
        assert!(c.lo < 3.0 && c.hi > 3.0);
        // Data filling the upper half leaves a lower corner free.
        let unit = Axis::new(0.0, 1.0, Scale::Linear, "");
        let upper = (0..100).map(|i| (f64::from(i) / 100.0, 0.9));
        assert!(matches!(
            emptiest_corner(upper, &unit, &unit),
            SeriesLabelPosition::LowerRight
        ));
    }
}
