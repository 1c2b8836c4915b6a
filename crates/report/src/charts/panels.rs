//! Figures of stacked panels sharing one time axis: a downstream check's time series, as
//! the paper's Figs. 13-21 (position x, y and rotation against the reference in one
//! figure; the three actuator forces in another).

use super::lines::{draw_lines, finite_points};
use super::{Axis, ChartError, ChartResult, FONT, Line, SIZE, err, svg};
use optbench_core::Series;

/// Height in pixels of one panel.
const PANEL_HEIGHT: u32 = 230;

/// Height in pixels of the figure's title.
const TITLE_HEIGHT: u32 = 34;

/// One panel: its caption, y-axis label and lines.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Caption above the panel.
    pub title: String,
    /// Label of its y axis.
    pub y_label: String,
    /// Its lines.
    pub lines: Vec<Line>,
}

/// The panels stacked top to bottom under `title`, all with the same x axis (fitted to
/// every panel's points), each with its own linear y axis.
pub(crate) fn panels(title: &str, x_label: &str, panels: &[Panel]) -> ChartResult {
    let all: Vec<(f64, f64)> = panels
        .iter()
        .flat_map(|p| finite_points(&p.lines))
        .collect();
    let x = Axis::fit(all.iter().map(|p| p.0), Some(false), x_label)
        .ok_or_else(|| ChartError::NoData("no finite point to draw".into()))?;
    let ys = panels
        .iter()
        .map(|p| {
            Axis::fit(
                finite_points(&p.lines).iter().map(|q| q.1),
                Some(false),
                &p.y_label,
            )
            .ok_or_else(|| {
                ChartError::NoData(format!("panel `{}` has no finite point to draw", p.title))
            })
        })
        .collect::<ChartResult<Vec<Axis>>>()?;
    let n = u32::try_from(panels.len()).map_err(err)?;
    let height = TITLE_HEIGHT + PANEL_HEIGHT * n.max(1);
    svg((SIZE.0, height), |root| {
        let body = root.titled(title, (FONT, 18)).map_err(err)?;
        for ((area, p), y) in body
            .split_evenly((panels.len(), 1))
            .iter()
            .zip(panels)
            .zip(&ys)
        {
            draw_lines(area, &p.title, &x, y, &p.lines)?;
        }
        Ok(())
    })
}

/// The figures of a downstream check's series, as data: charts (`Series::chart`) whose
/// series carry the same labels (for the robot: `reference` and `actual` for x, y and
/// rotation; only `actual` for the forces) share a figure, one panel per chart, in order
/// of first appearance. Each item is `(figure name, title, panels)`; the name joins the
/// chart names with `-`, the title is `"<chart>, <chart>, ...: <suffix>"`.
pub(crate) fn series_panels(series: &[Series], suffix: &str) -> Vec<(String, String, Vec<Panel>)> {
    // Charts in order of first appearance, each with its series.
    let mut charts: Vec<(&str, Vec<&Series>)> = Vec::new();
    for s in series {
        match charts.iter_mut().find(|(c, _)| *c == s.chart) {
            Some((_, v)) => v.push(s),
            None => charts.push((s.chart.as_str(), vec![s])),
        }
    }
    // Figures keyed by the labels of their charts' series, in order of first appearance.
    let mut figures: Vec<(Vec<&str>, Vec<Panel>, Vec<&str>)> = Vec::new();
    for (chart, of) in charts {
        let mut labels: Vec<&str> = of.iter().map(|s| s.label.as_str()).collect();
        labels.sort_unstable();
        labels.dedup();
        let unit = of.iter().map(|s| s.unit.as_str()).find(|u| !u.is_empty());
        let panel = Panel {
            title: chart.to_owned(),
            y_label: unit.map_or_else(|| chart.to_owned(), |u| format!("{chart} [{u}]")),
            lines: of
                .iter()
                .map(|s| Line {
                    label: s.label.clone(),
                    points: s.points.clone(),
                    marker: None,
                })
                .collect(),
        };
        match figures.iter_mut().find(|(l, _, _)| *l == labels) {
            Some((_, panels, names)) => {
                panels.push(panel);
                names.push(chart);
            }
            None => figures.push((labels, vec![panel], vec![chart])),
        }
    }
    figures
        .into_iter()
        .map(|(_, ps, names)| {
            let title = format!("{}: {suffix}", names.join(", "));
            (names.join("-"), title, ps)
        })
        .collect()
}

/// [`series_panels`], drawn: `(figure name, title, svg)`.
pub(crate) fn series_figures(
    series: &[Series],
    suffix: &str,
) -> Vec<(String, String, ChartResult)> {
    series_panels(series, suffix)
        .into_iter()
        .map(|(name, title, ps)| {
            let svg = panels(&title, TIME_AXIS, &ps);
            (name, title, svg)
        })
        .collect()
}

/// The label of the shared time axis of a check's figures.
pub(crate) const TIME_AXIS: &str = "time [s]";

#[cfg(test)]
mod tests {
    use super::*;

    fn series(chart: &str, label: &str) -> Series {
        Series {
            chart: chart.into(),
            label: label.into(),
            unit: "m".into(),
            points: vec![(0.0, 1.0), (1.0, 2.0)],
        }
    }

    #[test]
    fn charts_with_the_same_labels_share_a_figure() {
        let s = [
            series("position_x", "reference"),
            series("position_x", "actual"),
            series("position_y", "reference"),
            series("position_y", "actual"),
            series("force_1", "actual"),
            series("force_2", "actual"),
        ];
        let figs = series_figures(&s, "a on p");
        let names: Vec<&str> = figs.iter().map(|f| f.0.as_str()).collect();
        assert_eq!(names, ["position_x-position_y", "force_1-force_2"]);
        assert_eq!(figs[0].1, "position_x, position_y: a on p");
        let svg = figs[0].2.as_ref().unwrap();
        // Two panels: two captions, and the canvas is two panels high.
        assert!(svg.contains(">\nposition_x\n</text>") && svg.contains(">\nposition_y\n</text>"));
        assert!(svg.contains(&format!("height=\"{}\"", TITLE_HEIGHT + 2 * PANEL_HEIGHT)));
        let empty = Series {
            points: vec![],
            ..series("rotation", "actual")
        };
        assert!(series_figures(&[empty], "x")[0].2.is_err());
    }
}
