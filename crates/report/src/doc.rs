//! The report as a document: blocks (text, typed tables, charts as data), drawn once
//! into a [`Document`] that every output reads.

use super::charts::{ChartResult, ChartSpec};
use super::text::{num, short};

/// One cell of a [`Table`].
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Text, as is.
    Text(String),
    /// A number: 4 significant digits for reading, full precision in CSV; NaN is empty.
    Num(f64),
    /// A count.
    Int(u64),
    /// Verdicts, each a word with its [`Tone`] (report.html colours them; elsewhere the
    /// words, joined by `, `).
    Verdicts(Vec<Mark>),
}

/// How a verdict reads at a glance: report.html gives each tone its colour (the word
/// always says it too).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tone {
    /// In favour ("better", "holds").
    Good,
    /// In favour in some cases only ("holds only when").
    Mixed,
    /// No difference beyond the margin ("equivalent").
    Equivalent,
    /// Against ("worse", "does not hold").
    Bad,
    /// Not decided or not tested.
    Open,
}

impl Tone {
    /// The CSS class of report.html (`v-good`, `v-mixed`, `v-equivalent`, `v-bad`,
    /// `v-open`).
    pub fn class(self) -> &'static str {
        match self {
            Tone::Good => "v-good",
            Tone::Mixed => "v-mixed",
            Tone::Equivalent => "v-equivalent",
            Tone::Bad => "v-bad",
            Tone::Open => "v-open",
        }
    }

    /// The tone of a three-way verdict of the first of a pair.
    pub fn of(v: optbench_stats::Verdict) -> Self {
        match v {
            optbench_stats::Verdict::Better => Tone::Good,
            optbench_stats::Verdict::Equivalent => Tone::Equivalent,
            optbench_stats::Verdict::Worse => Tone::Bad,
            optbench_stats::Verdict::Undecided => Tone::Open,
        }
    }
}

/// One verdict of a [`Cell::Verdicts`]: its words and tone.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mark {
    /// The words ("better", "2 equivalent").
    pub text: String,
    /// How it reads.
    pub tone: Tone,
}

impl Mark {
    /// A mark.
    pub fn new(text: impl Into<String>, tone: Tone) -> Self {
        Mark {
            text: text.into(),
            tone,
        }
    }
}

impl From<optbench_stats::Verdict> for Cell {
    /// The three-way verdict as its word, toned.
    fn from(v: optbench_stats::Verdict) -> Self {
        Cell::Verdicts(vec![Mark::new(v.as_str(), Tone::of(v))])
    }
}

impl Cell {
    /// The cell for reading (Markdown, HTML).
    pub fn display(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Num(x) => short(*x),
            Cell::Int(i) => i.to_string(),
            Cell::Verdicts(_) => self.csv(),
        }
    }

    /// Whether the cell holds a number (report.html aligns numbers right, text left).
    pub fn is_number(&self) -> bool {
        matches!(self, Cell::Num(_) | Cell::Int(_))
    }

    /// The cell in a CSV file.
    pub fn csv(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Num(x) => num(*x),
            Cell::Int(i) => i.to_string(),
            Cell::Verdicts(marks) => marks
                .iter()
                .map(|m| m.text.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        }
    }
}

impl From<&str> for Cell {
    fn from(s: &str) -> Self {
        Cell::Text(s.to_owned())
    }
}

impl From<String> for Cell {
    fn from(s: String) -> Self {
        Cell::Text(s)
    }
}

impl From<f64> for Cell {
    fn from(x: f64) -> Self {
        Cell::Num(x)
    }
}

impl From<Option<f64>> for Cell {
    fn from(x: Option<f64>) -> Self {
        Cell::Num(x.unwrap_or(f64::NAN))
    }
}

impl From<u64> for Cell {
    fn from(i: u64) -> Self {
        Cell::Int(i)
    }
}

impl From<usize> for Cell {
    fn from(i: usize) -> Self {
        Cell::Int(i as u64)
    }
}

/// A table: shown in the report and written to `tables/<name>.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// File stem of the CSV.
    pub name: String,
    /// Column names.
    pub headers: Vec<String>,
    /// Rows, each as long as `headers`.
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    /// An empty table with these columns, its file stem `name` with every character that
    /// is not a letter, digit, `.`, `_` or `-` replaced by `_` (labels hold `?`, `=`,
    /// `&`, which break the links to the file).
    pub fn new(name: &str, headers: &[&str]) -> Self {
        let stem = name
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "._-".contains(c) {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        Table {
            name: stem,
            headers: headers.iter().map(|h| (*h).to_owned()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row.
    pub fn push(&mut self, row: Vec<Cell>) {
        self.rows.push(row);
    }
}

/// One block of the report.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A heading of level 1-3.
    Heading(u8, String),
    /// A paragraph; text between backticks is code.
    Para(String),
    /// A bulleted list; items as paragraphs.
    List(Vec<String>),
    /// A table (written as CSV too, and linked).
    Table(Table),
    /// A chart, as data: drawn once when the document is assembled.
    Chart(Chart),
    /// One of the report's own figures, placed by a section (an extension section
    /// brings text and tables; with this it shows a figure the report draws from its data). The
    /// report turns it into a [`Block::Chart`], or into nothing when it has no such
    /// figure, before any output reads the blocks.
    Figure(FigureRef),
}

/// A figure of the report's own, named by what it shows (see [`Block::Figure`]).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum FigureRef {
    /// The best point of each optimiser on every problem of the view (empty name: the
    /// report's only view), drawn by the problem, one panel per problem side by side
    /// (for paths: the best path of each optimiser in each scenario).
    BestPoints {
        /// The view's name.
        view: String,
    },
}

/// A chart of the report: its caption, its file and what to draw (built by the report's
/// own sections and by extension sections, with [`Doc::chart`](crate::tools::Doc::chart)).
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Caption.
    pub(crate) title: String,
    /// Path relative to the report (`charts/x.svg`).
    pub(crate) file: String,
    /// What to draw.
    pub(crate) spec: ChartSpec,
}

/// The report as the outputs see it: its blocks, and the SVG of every chart, drawn.
#[derive(Debug, Clone, Default)]
pub struct Document {
    /// The title (of the HTML page).
    pub(crate) title: String,
    /// The blocks; a chart that could not be drawn is a paragraph saying why.
    pub(crate) blocks: Vec<Block>,
    /// `(file, svg)` of every chart of `blocks`, in order.
    pub(crate) svgs: Vec<(String, String)>,
    /// Charts that could not be drawn (each names its file and the reason).
    pub(crate) warnings: Vec<String>,
}

impl Chart {
    /// Caption.
    pub fn title(&self) -> &str {
        &self.title
    }

    /// Path relative to the report (`charts/x.svg`).
    pub fn file(&self) -> &str {
        &self.file
    }
}

impl Document {
    /// Draws every chart of `blocks` (in parallel; the result does not depend on the
    /// thread count) into a document.
    pub(crate) fn draw(title: &str, blocks: Vec<Block>) -> Self {
        use rayon::prelude::*;
        let drawn: Vec<Option<ChartResult>> = blocks
            .par_iter()
            .map(|b| match b {
                Block::Chart(c) => Some(c.spec.draw()),
                _ => None,
            })
            .collect();
        let mut doc = Document {
            title: title.to_owned(),
            ..Document::default()
        };
        for (block, svg) in blocks.into_iter().zip(drawn) {
            match (block, svg) {
                (Block::Chart(c), Some(Ok(svg))) => {
                    doc.svgs.push((c.file.clone(), svg));
                    doc.blocks.push(Block::Chart(c));
                }
                (Block::Chart(c), Some(Err(e))) => {
                    let msg = format!("chart `{}` ({}) not drawn: {e}", c.file, c.title);
                    doc.blocks.push(Block::Para(format!("*{msg}*")));
                    doc.warnings.push(msg);
                }
                // Placed by the report before drawing; one left over shows nothing.
                (Block::Figure(_), _) => {}
                (other, _) => doc.blocks.push(other),
            }
        }
        doc
    }

    /// The title (of the HTML page).
    pub fn title(&self) -> &str {
        &self.title
    }

    /// The blocks; a chart that could not be drawn is a paragraph saying why.
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// The SVG of the chart in `file`.
    pub fn svg(&self, file: &str) -> Option<&str> {
        self.svgs
            .iter()
            .find(|(f, _)| f == file)
            .map(|(_, s)| s.as_str())
    }

    /// The tables, in order.
    pub fn tables(&self) -> impl Iterator<Item = &Table> {
        self.blocks.iter().filter_map(|b| match b {
            Block::Table(t) => Some(t),
            _ => None,
        })
    }
}
