//! `report.html`: the document as one self-contained page (SVGs inline, no external
//! resources; tables sortable by a click on a header).

use super::{Context, Output};
use crate::doc::{Block, Cell, Document, Table};
use optbench_store::Result;
use std::path::PathBuf;

/// Writes `report.html`.
pub(crate) struct Html;

impl Output for Html {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        Ok(vec![cx.write("report.html", html(cx.doc).as_bytes())?])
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

/// The page's style: at most the window's width (a wide table scrolls in its own box,
/// a chart shrinks to the column), text left-aligned and numbers right-aligned, and a
/// colour per verdict tone ([`crate::doc::Tone::class`]) beside its word.
const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;\
line-height:1.45;color:#222;overflow-wrap:break-word}h1{font-size:1.6em;margin:0.4em 0}\
.wide{max-width:100%;overflow-x:auto}table{border-collapse:collapse;margin:0.5em 0 0.2em}\
th,td{border:1px solid #bbb;padding:2px 8px;text-align:left;vertical-align:top}\
th{background:#eee;cursor:pointer}th.num,td.num{text-align:right;font-variant-numeric:tabular-nums}\
.v{display:inline-block;padding:0 6px;margin:1px 0;border-radius:3px;white-space:nowrap}\
.v-good{background:#c9ecc9;color:#124d12}.v-mixed{background:#fbe3b0;color:#5c3d00}\
.v-equivalent{background:#cfe0f7;color:#12345c}.v-bad{background:#f6c6c6;color:#6b1010}\
.v-open{background:#e4e4e4;color:#444}figure{margin:1em 0;max-width:100%}\
figure svg{max-width:100%;height:auto}figcaption{font-style:italic}\
code{background:#f4f4f4;padding:0 3px}.csv{font-size:85%}";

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
            Block::Table(t) => table(&mut out, t),
            Block::Chart(c) => {
                out.push_str(&format!(
                    "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
                    strip_xml_declaration(doc.svg(&c.file).unwrap_or_default()),
                    inline(&c.title)
                ));
            }
            // Placed as a chart before any output reads the blocks.
            Block::Figure(_) => {}
        }
    }
    out.push_str(&format!(
        "<script>\n{SCRIPT}\n</script>\n</body>\n</html>\n"
    ));
    out
}

/// A table in its own scrolling box, each cell classed by kind: numbers `num`
/// (right-aligned, as is the header of a column of numbers), verdicts `verdict` with one
/// toned mark per verdict; text left-aligned.
fn table(out: &mut String, t: &Table) {
    let numeric = |col: usize| {
        let mut cells = t.rows.iter().filter_map(|r| r.get(col));
        cells.clone().any(Cell::is_number) && cells.all(|c| c.is_number() || c.display().is_empty())
    };
    out.push_str("<div class=\"wide\">\n<table>\n<thead><tr>");
    for (col, h) in t.headers.iter().enumerate() {
        let class = if numeric(col) { " class=\"num\"" } else { "" };
        out.push_str(&format!("<th{class}>{}</th>", esc(h)));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in &t.rows {
        out.push_str("<tr>");
        for c in row {
            match c {
                Cell::Verdicts(marks) => {
                    out.push_str("<td class=\"verdict\">");
                    let spans: Vec<String> = marks
                        .iter()
                        .map(|m| {
                            format!(
                                "<span class=\"v {}\">{}</span>",
                                m.tone.class(),
                                esc(&m.text)
                            )
                        })
                        .collect();
                    out.push_str(&spans.join(" "));
                    out.push_str("</td>");
                }
                c if c.is_number() => {
                    out.push_str(&format!("<td class=\"num\">{}</td>", esc(&c.display())));
                }
                c => out.push_str(&format!("<td>{}</td>", esc(&c.display()))),
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str(&format!(
        "</tbody>\n</table>\n</div>\n<p class=\"csv\"><a href=\"tables/{0}.csv\">tables/{0}.csv</a></p>\n",
        esc(&t.name)
    ));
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
    fn cells_are_classed_by_kind_and_verdicts_toned() {
        use crate::doc::{Mark, Tone};
        let mut t = Table::new("t", &["name", "value", "verdict"]);
        t.push(vec![
            "a".into(),
            Cell::Num(0.5),
            optbench_stats::Verdict::Better.into(),
        ]);
        t.push(vec![
            "b".into(),
            Cell::Num(f64::NAN),
            Cell::Verdicts(vec![
                Mark::new("2 equivalent", Tone::Equivalent),
                Mark::new("1 worse", Tone::Bad),
            ]),
        ]);
        let doc = Document {
            blocks: vec![Block::Table(t.clone())],
            ..Document::default()
        };
        let page = html(&doc);
        assert!(page.contains("<div class=\"wide\">\n<table>"), "{page}");
        // A column of numbers (an empty NaN among them) has its header right-aligned too.
        assert!(
            page.contains("<th>name</th><th class=\"num\">value</th><th>verdict</th>"),
            "{page}"
        );
        assert!(
            page.contains("<td>a</td><td class=\"num\">0.5</td>"),
            "{page}"
        );
        assert!(page.contains("<td class=\"verdict\"><span class=\"v v-good\">better</span></td>"));
        assert!(page.contains(
            "<span class=\"v v-equivalent\">2 equivalent</span> <span class=\"v v-bad\">1 worse</span>"
        ));
        // Every tone has its colour in the style.
        for tone in [
            Tone::Good,
            Tone::Mixed,
            Tone::Equivalent,
            Tone::Bad,
            Tone::Open,
        ] {
            assert!(
                STYLE.contains(&format!(".{}{{background:", tone.class())),
                "{tone:?}"
            );
        }
        // Elsewhere the words.
        assert_eq!(t.rows[1][2].csv(), "2 equivalent, 1 worse");
        assert_eq!(t.rows[0][2].display(), "better");
    }
}
