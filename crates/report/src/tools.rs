//! What a section builds its blocks with: the tools of the report's own sections, the
//! same for an extension [`Section`](crate::Section) (the paper's claims, COCO's ECDFs).
//!
//! - [`Doc`]: headings, paragraphs, lists, tables and charts, with unique chart file names
//!   ([`Doc::for_section`] for an extension section).
//! - [`short`] and [`num`]: the report's number formats, for reading (4 significant digits)
//!   and for data files (round-trip digits).
//! - [`ChartSpec`]: a chart as data, drawn when the report is written; its data types
//!   ([`Axis`], [`Scale`], [`BoxData`], [`Band`], [`Curve`], [`EcdfPanel`], [`Line`],
//!   [`Panel`], [`Overlay`], built by [`overlay`] from problem figures).
//!
//! Tables and their cells are [`Table`](crate::Table) and [`Cell`](crate::Cell); the
//! analysis a section reads is [`crate::analysis`].

pub use crate::charts::{
    Axis, Band, BoxData, ChartSpec, Curve, EcdfPanel, Line, Overlay, Panel, Scale, overlay,
};
pub use crate::sections::Doc;
pub use crate::text::{num, short};
