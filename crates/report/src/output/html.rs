//! `report.html`: the document as one self-contained page (SVGs inline, no external
//! resources; tables sortable by a click on a header).

use super::{Context, Output};
use crate::doc::{Block, Cell, Document};
use optbench_store::Result;
use optbench_store::layout::{REPORT_HTML, TABLES_DIR};
use std::path::PathBuf;

/// Writes `report.html`.
pub(crate) struct Html;

impl Output for Html {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        Ok(vec![cx.write(REPORT_HTML, html(cx.doc).as_bytes())?])
    }
}

/// Escapes text for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Escaped text with `code` spans.
fn inline(s: &str) -> String {
    s.split('`')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                format!("<code>{}</code>", esc(part))
            } else {
                esc(part)
            }
        })
        .collect()
}

/// Makes the tables sortable by clicking a header, then marks the page ready
/// (`data-ready="1"` on `<body>`, which the browser test looks for).
const SCRIPT: &str = r#"document.querySelectorAll("table").forEach(function (table) {
  table.querySelectorAll("th").forEach(function (th, col) {
    th.title = "click to sort";
    th.addEventListener("click", function () {
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      var asc = th.dataset.order !== "asc";
      th.dataset.order = asc ? "asc" : "desc";
      rows.sort(function (a, b) {
        var x = a.cells[col].textContent, y = b.cells[col].textContent;
        var nx = parseFloat(x), ny = parseFloat(y);
        var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
        return asc ? c : -c;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
document.body.dataset.ready = "1";"#;

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;\
line-height:1.45;color:#222}table{border-collapse:collapse;margin:0.5em 0 0.2em}\
th,td{border:1px solid #bbb;padding:2px 8px;text-align:right}th{background:#eee;cursor:pointer}\
td:first-child,td:nth-child(2){text-align:left}figure{margin:1em 0}figcaption{font-style:italic}\
code{background:#f4f4f4;padding:0 3px}.csv{font-size:85%}\
th,td{text-align:left}td.n,th.n{text-align:right;font-variant-numeric:tabular-nums}\
table{font-size:90%}td:not(.n){overflow-wrap:anywhere}figure svg{max-width:100%;height:auto}";

/// A self-contained HTML page of a document: charts inline, no external resources.
pub(crate) fn html(doc: &Document) -> String {
    let (title, blocks) = (&doc.title, &doc.blocks);
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        esc(title)
    );
    for block in blocks {
        match block {
            Block::Heading(level, text) => {
                let l = level.clamp(&1, &6);
                out.push_str(&format!("<h{l}>{}</h{l}>\n", inline(text)));
            }
            Block::Para(text) => out.push_str(&format!("<p>{}</p>\n", inline(text))),
            Block::List(items) => {
                out.push_str("<ul>\n");
                for item in items {
                    out.push_str(&format!("<li>{}</li>\n", inline(item)));
                }
                out.push_str("</ul>\n");
            }
            Block::Table(t) => {
                out.push_str("<table>\n<thead><tr>");
                for (i, h) in t.headers.iter().enumerate() {
                    let numeric = t.rows.iter().all(|r| r.get(i).is_some_and(is_number));
                    out.push_str(&format!("<th{}>{}</th>", class(numeric), esc(h)));
                }
                out.push_str("</tr></thead>\n<tbody>\n");
                for row in &t.rows {
                    out.push_str("<tr>");
                    for c in row {
                        out.push_str(&format!(
                            "<td{}>{}</td>",
                            class(is_number(c)),
                            esc(&c.display())
                        ));
                    }
                    out.push_str("</tr>\n");
                }
                out.push_str(&format!(
                    "</tbody>\n</table>\n<p class=\"csv\"><a href=\"{TABLES_DIR}/{0}.csv\">{TABLES_DIR}/{0}.csv</a></p>\n",
                    esc(&t.name)
                ));
            }
            Block::Chart(c) => {
                out.push_str(&format!(
                    "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
                    strip_xml_declaration(doc.svg(&c.file).unwrap_or_default()),
                    inline(&c.title)
                ));
            }
        }
    }
    out.push_str(&format!(
        "<script>\n{SCRIPT}\n</script>\n</body>\n</html>\n"
    ));
    out
}

/// Whether a cell is a number (right-aligned; text is left-aligned).
fn is_number(c: &Cell) -> bool {
    matches!(c, Cell::Num(_) | Cell::Int(_))
}

/// The class attribute of a number's cell (none for text).
fn class(number: bool) -> &'static str {
    if number { " class=\"n\"" } else { "" }
}

/// An SVG document without its `<?xml ...?>` line, for inlining in HTML.
fn strip_xml_declaration(svg: &str) -> &str {
    match svg.strip_prefix("<?xml") {
        Some(rest) => rest.find("?>").map_or(svg, |i| rest[i + 2..].trim_start()),
        None => svg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::charts::ChartSpec;
    use crate::doc::Chart;

    #[test]
    fn escapes_and_inlines() {
        let doc = Document {
            title: "a < b".into(),
            blocks: vec![
                Block::Para("use `x<y` & more".into()),
                Block::Chart(Chart {
                    title: "c".into(),
                    file: "charts/c.svg".into(),
                    spec: ChartSpec::Unavailable(String::new()),
                }),
            ],
            svgs: vec![(
                "charts/c.svg".into(),
                "<?xml version=\"1.0\"?>\n<svg></svg>".into(),
            )],
            warnings: Vec::new(),
        };
        let page = html(&doc);
        assert!(page.contains("<title>a &lt; b</title>"));
        assert!(page.contains("<p>use <code>x&lt;y</code> &amp; more</p>"));
        assert!(page.contains("<figure>\n<svg></svg>"));
    }

    #[test]
    fn numbers_are_right_aligned_and_text_left() {
        let mut t = crate::doc::Table::new("t", &["cell", "runs", "mixed"]);
        t.push(vec!["f1 2-D".into(), 3usize.into(), 0.5.into()]);
        t.push(vec!["f2 2-D".into(), 4usize.into(), "n/a".into()]);
        let doc = Document {
            blocks: vec![Block::Table(t)],
            ..Document::default()
        };
        let page = html(&doc);
        // Headers: right only where every cell of the column is a number.
        assert!(page.contains("<th>cell</th><th class=\"n\">runs</th><th>mixed</th>"));
        assert!(page.contains("<td>f1 2-D</td><td class=\"n\">3</td><td class=\"n\">0.5</td>"));
        assert!(page.contains("<td>f2 2-D</td><td class=\"n\">4</td><td>n/a</td>"));
        assert!(STYLE.contains("td.n,th.n{text-align:right"));
    }
}
