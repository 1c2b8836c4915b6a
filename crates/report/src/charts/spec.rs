//! Charts as data: what a section asks to draw, drawn later, when the report is written
//! (so a section never draws, and the drawing of all charts can run in parallel).

use super::figure::Overlay;
use super::panels::{Panel, panels};
use super::{
    Axis, Band, BoxData, ChartError, ChartResult, Curve, EcdfPanel, Line, box_plot, cd_diagram,
    convergence, ecdf, ecdf_grid, figure, figure_row, lines, scatter, simplex,
};

/// One chart to draw, with its data.
#[derive(Debug, Clone, PartialEq)]
pub enum ChartSpec {
    /// Box plots of values per label.
    Box {
        /// Title.
        title: String,
        /// Label of the y axis.
        y_label: String,
        /// One box per label.
        data: Vec<BoxData>,
    },
    /// Median lines with interquartile bands.
    Convergence {
        /// Title.
        title: String,
        /// The x axis.
        x: Axis,
        /// The y axis.
        y: Axis,
        /// One band per label.
        bands: Vec<Band>,
    },
    /// Runtime ECDFs.
    Ecdf {
        /// Title.
        title: String,
        /// The right end of the evaluations axis.
        max_evals: f64,
        /// One curve per label.
        curves: Vec<Curve>,
    },
    /// Runtime ECDFs in a grid of panels.
    EcdfGrid {
        /// Title.
        title: String,
        /// The panels, row by row.
        panels: Vec<EcdfPanel>,
    },
    /// A critical-difference diagram.
    Cd {
        /// Title.
        title: String,
        /// The methods.
        names: Vec<String>,
        /// Their average ranks.
        ranks: Vec<f64>,
        /// The critical difference (drawn as a ruler when given).
        cd: Option<f64>,
        /// The groups joined by a bar (method indices).
        bars: Vec<Vec<usize>>,
    },
    /// The samples of a Bayesian comparison on the probability simplex.
    Simplex {
        /// Title.
        title: String,
        /// The vertices' labels: left (first better), top (equivalent), right.
        labels: [String; 3],
        /// The sampled probabilities `(left, rope, right)`.
        points: Vec<[f64; 3]>,
    },
    /// Lines with a marker each.
    Lines {
        /// Title.
        title: String,
        /// Label of the x axis.
        x_label: String,
        /// Label of the y axis.
        y_label: String,
        /// Log scale on y (`None`: chosen from the data).
        log_y: Option<bool>,
        /// The lines.
        data: Vec<Line>,
    },
    /// Point sets, a dot per point.
    Scatter {
        /// Title.
        title: String,
        /// Label of the x axis.
        x_label: String,
        /// Label of the y axis.
        y_label: String,
        /// The sets (their `marker` unused).
        data: Vec<Line>,
    },
    /// A problem's figure, several best points overlaid.
    Figure(Overlay),
    /// Several problems' figures side by side, each captioned.
    FigureRow {
        /// Title.
        title: String,
        /// `(caption, overlay)` of each scene, left to right.
        scenes: Vec<(String, Overlay)>,
    },
    /// Stacked panels on one time axis.
    Panels {
        /// Title.
        title: String,
        /// Label of the shared x axis.
        x_label: String,
        /// The panels, top to bottom.
        panels: Vec<Panel>,
    },
    /// A chart whose data do not allow drawing it, with the reason.
    Unavailable(String),
}

impl ChartSpec {
    /// The SVG text, or why it could not be drawn.
    pub(crate) fn draw(&self) -> ChartResult {
        match self {
            ChartSpec::Box {
                title,
                y_label,
                data,
            } => box_plot(title, y_label, data),
            ChartSpec::Convergence { title, x, y, bands } => convergence(title, x, y, bands),
            ChartSpec::Ecdf {
                title,
                max_evals,
                curves,
            } => ecdf(title, *max_evals, curves),
            ChartSpec::EcdfGrid { title, panels } => ecdf_grid(title, panels),
            ChartSpec::Cd {
                title,
                names,
                ranks,
                cd,
                bars,
            } => cd_diagram(title, names, ranks, *cd, bars),
            ChartSpec::Simplex {
                title,
                labels,
                points,
            } => simplex(title, labels, points),
            ChartSpec::Lines {
                title,
                x_label,
                y_label,
                log_y,
                data,
            } => lines(title, x_label, y_label, *log_y, data),
            ChartSpec::Scatter {
                title,
                x_label,
                y_label,
                data,
            } => scatter(title, x_label, y_label, data),
            ChartSpec::Figure(o) => figure(o),
            ChartSpec::FigureRow { title, scenes } => figure_row(title, scenes),
            ChartSpec::Panels {
                title,
                x_label,
                panels: p,
            } => panels(title, x_label, p),
            ChartSpec::Unavailable(why) => Err(ChartError::NoData(why.clone())),
        }
    }
}
