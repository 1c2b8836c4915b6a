//! `tables/<name>.csv`: every table of the document, numbers at full precision, written
//! with the `csv` crate (RFC 4180 quoting, `\n` line ends).

use super::{Context, Output};
use crate::doc::{Cell, Table};
use optbench_store::layout::TABLES_DIR;
use optbench_store::{Error, Result};
use std::path::PathBuf;

/// Writes each table as CSV.
pub(crate) struct Csv;

impl Output for Csv {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        cx.doc
            .tables()
            .map(|t| {
                let file = format!("{TABLES_DIR}/{}.csv", t.name);
                let bytes = csv_bytes(t).map_err(|e| Error::Io {
                    path: cx.dir.join(&file),
                    source: std::io::Error::other(e),
                })?;
                cx.write(&file, &bytes)
            })
            .collect()
    }
}

/// The CSV bytes of a table.
pub(crate) fn csv_bytes(t: &Table) -> std::result::Result<Vec<u8>, csv::Error> {
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    w.write_record(&t.headers)?;
    for row in &t.rows {
        w.write_record(row.iter().map(Cell::csv))?;
    }
    w.into_inner().map_err(|e| csv::Error::from(e.into_error()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quotes_as_rfc_4180() {
        let mut t = Table::new("t", &["a", "b"]);
        t.push(vec!["x,y".into(), Cell::Num(f64::INFINITY)]);
        t.push(vec!["p|q \"r\"".into(), Cell::Num(0.5)]);
        let text = String::from_utf8(csv_bytes(&t).unwrap()).unwrap();
        assert_eq!(text, "a,b\n\"x,y\",inf\n\"p|q \"\"r\"\"\",0.5\n");
    }
}
