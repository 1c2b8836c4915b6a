//! Problem figures: the best point of each optimiser drawn over the problem's scene.

use super::{Axis, ChartError, ChartResult, Scale, cartesian, colour, svg};
use optbench_core::{Figure, Shape};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Figures of several optimisers' best points merged into one scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Overlay {
    /// Title.
    pub title: String,
    /// Axis labels.
    pub axes: (String, String),
    /// Union of the figures' extents.
    pub extent: ((f64, f64), (f64, f64)),
    /// Shapes every figure has (obstacles, start, goal): drawn once, in grey.
    pub background: Vec<Shape>,
    /// Per optimiser, the shapes of its figure that are not background.
    pub layers: Vec<(String, Vec<Shape>)>,
}

/// Merges `(optimiser, figure)` pairs. Background (drawn once, in grey, labelled once)
/// is every shape that every figure has, such as obstacles, start and goal. A line is
/// background too when `distinct_points` says the figures are of different points and
/// there are at least two: a line the same in the figures of different points does not
/// depend on the point (a reference shortest path). Otherwise lines belong to their
/// optimiser, even when two optimisers found the same path. `None` for no figure.
pub fn overlay(figures: &[(String, Figure)], distinct_points: bool) -> Option<Overlay> {
    let (_, first) = figures.first()?;
    let lines_too = distinct_points && figures.len() >= 2;
    let background: Vec<Shape> = first
        .shapes
        .iter()
        .filter(|s| {
            figures.iter().all(|(_, f)| f.shapes.contains(s))
                && (lines_too || !matches!(s, Shape::Line { .. }))
        })
        .cloned()
        .collect();
    let layers = figures
        .iter()
        .map(|(name, f)| {
            let own = f
                .shapes
                .iter()
                .filter(|s| !background.contains(s))
                .cloned()
                .collect();
            (name.clone(), own)
        })
        .collect();
    let extent = figures
        .iter()
        .fold(first.extent, |((a, b), (c, d)), (_, f)| {
            let ((e, g), (h, i)) = f.extent;
            ((a.min(e), b.max(g)), (c.min(h), d.max(i)))
        });
    Some(Overlay {
        title: first.title.clone(),
        axes: first.axes.clone(),
        extent,
        background,
        layers,
    })
}

fn label_of(s: &Shape) -> &str {
    match s {
        Shape::Line { label, .. }
        | Shape::Points { label, .. }
        | Shape::Circle { label, .. }
        | Shape::Rect { label, .. } => label,
    }
}

/// Width in pixels of the legend column right of the plot.
const LEGEND_WIDTH: u32 = 270;

/// One legend entry: label, colour, and whether the shape is filled (else a line).
type LegendEntry = (String, RGBColor, bool);

/// The axes of an overlay's scene in a plot of `plot` pixels across (the canvas less the
/// y labels and margins, 72 + 2 * 14): both on one scale, the height following the
/// scene's aspect within [240, 900] pixels (`max_h` at most), a scene outside that range
/// widened around its centre. Returns the axes and the plot's height in pixels.
fn scene_axes(o: &Overlay, plot: u32, max_h: f64) -> ChartResult<(Axis, Axis, f64)> {
    let ((x0, x1), (y0, y1)) = o.extent;
    if !(x1 > x0 && y1 > y0 && [x0, x1, y0, y1].iter().all(|v| v.is_finite())) {
        return Err(ChartError::NoData(format!(
            "figure extent {:?} is empty or not finite",
            o.extent
        )));
    }
    let plot_w = f64::from(plot - 100);
    let plot_h = (plot_w * (y1 - y0) / (x1 - x0)).clamp(240.0, max_h);
    let scale = ((x1 - x0) / plot_w).max((y1 - y0) / plot_h);
    let widen = |lo: f64, hi: f64, px: f64| {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * scale * px);
        (mid - half, mid + half)
    };
    let ((x0, x1), (y0, y1)) = (widen(x0, x1, plot_w), widen(y0, y1, plot_h));
    Ok((
        Axis::new(x0, x1, Scale::Linear, &o.axes.0),
        Axis::new(y0, y1, Scale::Linear, &o.axes.1),
        plot_h,
    ))
}

/// Draws the scene of `o` titled `title` into `area` on the axes `x`, `y`: background in
/// grey, each layer in the colour `colour_of` gives its name; adds the legend entries it
/// drew and does not hold yet to `entries`.
fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (o, title): (&Overlay, &str),
    (x, y): (&Axis, &Axis),
    colour_of: &dyn Fn(usize, &str) -> RGBColor,
    entries: &mut Vec<LegendEntry>,
) -> ChartResult<()> {
    cartesian!(area, title, x, y, |chart| {
        let grey = RGBColor(110, 110, 110);
        for s in &o.background {
            draw_shape(&mut chart, s, grey)?;
            if !entries.iter().any(|e| e.0 == label_of(s)) {
                entries.push((label_of(s).to_owned(), grey, is_filled(s)));
            }
        }
        for (i, (name, shapes)) in o.layers.iter().enumerate() {
            let c = colour_of(i, name);
            for (k, s) in shapes.iter().enumerate() {
                draw_shape(&mut chart, s, c)?;
                let label = if shapes.len() == 1 || k == 0 {
                    name.clone()
                } else {
                    format!("{name}: {}", label_of(s))
                };
                if !entries.iter().any(|e| e.0 == label) {
                    entries.push((label, c, is_filled(s)));
                }
            }
        }
        ChartResult::Ok(())
    })
}

/// Draws an overlay with equal scales on both axes (circles stay round), the legend in a
/// column right of the plot, outside the scene.
pub(crate) fn figure(o: &Overlay) -> ChartResult {
    // The plot area is the canvas less the y labels and margins across and the caption,
    // margins and x labels down (96).
    let plot = 640u32;
    let (x, y, plot_h) = scene_axes(o, plot, 900.0)?;
    let height = plot_h.round() as u32 + 96;
    svg((plot + LEGEND_WIDTH, height), |root| {
        let (left, right) = root.split_horizontally(plot);
        let mut entries: Vec<LegendEntry> = Vec::new();
        draw_scene(
            &left,
            (o, o.title.as_str()),
            (&x, &y),
            &|i, _| colour(i),
            &mut entries,
        )?;
        legend_column(&right, &entries, 14 + 18 + 14)
    })
}

/// Width in pixels of one scene of [`figure_row`].
const ROW_PLOT: u32 = 420;

/// Several overlays side by side under one `title`, each with its own caption (its
/// problem) and equal scales, one legend column right of them: an optimiser has the same
/// colour in every scene (by first appearance), a background shape one legend entry.
pub(crate) fn figure_row(title: &str, scenes: &[(String, Overlay)]) -> ChartResult {
    if scenes.is_empty() {
        return Err(ChartError::NoData("no figure to draw".into()));
    }
    let axes = scenes
        .iter()
        .map(|(_, o)| scene_axes(o, ROW_PLOT, 420.0))
        .collect::<ChartResult<Vec<_>>>()?;
    let plot_h = axes.iter().map(|a| a.2).fold(0.0, f64::max);
    let title_h = 34u32;
    let height = plot_h.round() as u32 + 96 + title_h;
    let n = u32::try_from(scenes.len()).map_err(super::err)?;
    let mut names: Vec<&str> = Vec::new();
    for (_, o) in scenes {
        for (name, _) in &o.layers {
            if !names.contains(&name.as_str()) {
                names.push(name);
            }
        }
    }
    let colour_of =
        |_: usize, name: &str| colour(names.iter().position(|n| *n == name).unwrap_or(0));
    svg((ROW_PLOT * n + LEGEND_WIDTH, height), |root| {
        let body = root.titled(title, (super::FONT, 18)).map_err(super::err)?;
        let (left, right) = body.split_horizontally(ROW_PLOT * n);
        let mut entries: Vec<LegendEntry> = Vec::new();
        for (area, ((caption, o), (x, y, _))) in left
            .split_evenly((1, scenes.len()))
            .iter()
            .zip(scenes.iter().zip(&axes))
        {
            draw_scene(area, (o, caption), (x, y), &colour_of, &mut entries)?;
        }
        legend_column(&right, &entries, 14 + 18 + 14)
    })
}

/// Whether a shape is drawn filled (its legend mark is a box, else a line).
fn is_filled(s: &Shape) -> bool {
    matches!(
        s,
        Shape::Circle { .. } | Shape::Rect { .. } | Shape::Points { .. }
    )
}

/// Draws the legend entries top to bottom in `area`, starting `top` pixels down.
fn legend_column<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[LegendEntry],
    top: i32,
) -> ChartResult<()> {
    let style =
        TextStyle::from((super::FONT, 12).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, c, filled)) in entries.iter().enumerate() {
        let ly = top + 18 * i32::try_from(i).map_err(super::err)?;
        if *filled {
            area.draw(&Rectangle::new(
                [(4, ly - 5), (18, ly + 5)],
                c.mix(0.6).filled(),
            ))
        } else {
            area.draw(&PathElement::new(
                vec![(0, ly), (20, ly)],
                c.stroke_width(2),
            ))
        }
        .map_err(super::err)?;
        area.draw(&Text::new(label.clone(), (26, ly), style.clone()))
            .map_err(super::err)?;
    }
    Ok(())
}

/// Draws one shape in colour `c`.
fn draw_shape<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    s: &Shape,
    c: RGBColor,
) -> ChartResult<()>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate<From = (f64, f64)>,
{
    match s {
        Shape::Line { points, .. } => chart
            .draw_series(LineSeries::new(points.iter().copied(), c.stroke_width(2)))
            .map_err(super::err)?,
        Shape::Points { points, .. } => chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 4, c.filled())))
            .map_err(super::err)?,
        Shape::Circle { centre, radius, .. } => {
            let pts: Vec<(f64, f64)> = (0..96)
                .map(|i| {
                    let t = std::f64::consts::TAU * f64::from(i) / 96.0;
                    (centre.0 + radius * t.cos(), centre.1 + radius * t.sin())
                })
                .collect();
            chart
                .draw_series(std::iter::once(Polygon::new(pts, c.mix(0.35).filled())))
                .map_err(super::err)?
        }
        Shape::Rect { min, max, .. } => chart
            .draw_series(std::iter::once(Rectangle::new(
                [*min, *max],
                c.mix(0.35).filled(),
            )))
            .map_err(super::err)?,
    };
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_shapes_are_background() {
        let obstacle = Shape::Circle {
            label: "obstacle".into(),
            centre: (0.5, 0.5),
            radius: 0.1,
        };
        let path = |y: f64| Shape::Line {
            label: "path".into(),
            points: vec![(0.0, 0.0), (0.5, y), (1.0, 1.0)],
        };
        let fig = |y: f64| Figure {
            title: "t".into(),
            axes: ("x".into(), "y".into()),
            extent: ((0.0, 1.0), (0.0, 1.0)),
            shapes: vec![obstacle.clone(), path(y)],
        };
        let o = overlay(&[("a".into(), fig(0.2)), ("b".into(), fig(0.8))], false).unwrap();
        assert_eq!(o.background, std::slice::from_ref(&obstacle));
        assert_eq!(o.layers[0].1, [path(0.2)]);
        assert_eq!(o.layers[1].1, [path(0.8)]);
        // The same path twice still belongs to each optimiser.
        let same = overlay(&[("a".into(), fig(0.2)), ("b".into(), fig(0.2))], false).unwrap();
        assert_eq!(same.background, std::slice::from_ref(&obstacle));
        assert_eq!(same.layers[1].1, [path(0.2)]);
        assert!(overlay(&[], true).is_none());
        // A reference line that the figures of two different points share is background,
        // drawn once and labelled once; the optimisers' own paths are not.
        let reference = Shape::Line {
            label: "shortest path".into(),
            points: vec![(0.0, 0.0), (1.0, 1.0)],
        };
        let with_ref = |y: f64| {
            let mut f = fig(y);
            f.shapes.push(reference.clone());
            f
        };
        let r = overlay(
            &[("a".into(), with_ref(0.2)), ("b".into(), with_ref(0.8))],
            true,
        )
        .unwrap();
        assert_eq!(r.background, [obstacle.clone(), reference.clone()]);
        assert_eq!(r.layers[0].1, [path(0.2)]);
        assert_eq!(r.layers[1].1, [path(0.8)]);
        // One figure, or figures of one point: nothing tells which lines are fixed.
        let one = overlay(&[("a".into(), with_ref(0.2))], true).unwrap();
        assert_eq!(one.background, std::slice::from_ref(&obstacle));
        let svg = figure(&r).unwrap();
        assert_eq!(svg.matches(">\nshortest path\n</text>").count(), 1, "{svg}");
        assert_eq!(svg.matches(">\nobstacle\n</text>").count(), 1);
        // Canvas: the plot (540 px square for a square scene) plus the legend column.
        assert!(svg.starts_with(&format!(
            "<svg width=\"{}\" height=\"{}\"",
            640 + LEGEND_WIDTH,
            540 + 96
        )));
        // Side by side: a caption per scene, the legend once, an optimiser one colour.
        let row = figure_row("best", &[("s1".into(), r.clone()), ("s2".into(), r)]).unwrap();
        assert!(row.starts_with(&format!("<svg width=\"{}\"", 2 * ROW_PLOT + LEGEND_WIDTH)));
        for caption in ["best", "s1", "s2"] {
            assert_eq!(
                row.matches(&format!(">\n{caption}\n</text>")).count(),
                1,
                "{caption}"
            );
        }
        assert_eq!(row.matches(">\nshortest path\n</text>").count(), 1);
        assert_eq!(row.matches(">\na\n</text>").count(), 1);
        assert!(figure_row("none", &[]).is_err());
    }
}
