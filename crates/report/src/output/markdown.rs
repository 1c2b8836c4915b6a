//! `report.md`: the document in Markdown (charts linked as images, tables with a link
//! to their CSV).

use super::{Context, Output};
use crate::doc::Block;
use optbench_store::Result;
use std::path::PathBuf;

/// Writes `report.md`.
pub(crate) struct Markdown;

impl Output for Markdown {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        Ok(vec![
            cx.write("report.md", markdown(&cx.doc.blocks).as_bytes())?,
        ])
    }
}

/// The Markdown of a document (charts linked as images, tables with a CSV link).
pub(crate) fn markdown(blocks: &[Block]) -> String {
    let mut out = String::new();
    for block in blocks {
        match block {
            Block::Heading(level, text) => {
                out.push_str(&"#".repeat(usize::from(*level).clamp(1, 6)));
                out.push(' ');
                out.push_str(&esc(text));
                out.push_str("\n\n");
            }
            Block::Para(text) => {
                out.push_str(&esc(text));
                out.push_str("\n\n");
            }
            Block::List(items) => {
                for item in items {
                    out.push_str("- ");
                    out.push_str(&esc(item));
                    out.push('\n');
                }
                out.push('\n');
            }
            Block::Table(t) => {
                let cell = |s: String| esc(&s).replace('|', "\\|").replace('\n', " ");
                out.push_str(&format!(
                    "| {} |\n",
                    t.headers
                        .iter()
                        .map(|h| cell(h.clone()))
                        .collect::<Vec<_>>()
                        .join(" | ")
                ));
                out.push_str(&format!("|{}\n", "---|".repeat(t.headers.len())));
                for row in &t.rows {
                    out.push_str(&format!(
                        "| {} |\n",
                        row.iter()
                            .map(|c| cell(c.display()))
                            .collect::<Vec<_>>()
                            .join(" | ")
                    ));
                }
                out.push_str(&format!(
                    "\n(CSV: [tables/{0}.csv](tables/{0}.csv))\n\n",
                    t.name
                ));
            }
            Block::Chart(c) => {
                let title = esc(&c.title).replace('[', "\\[").replace(']', "\\]");
                out.push_str(&format!("![{title}]({})\n\n*{title}*\n\n", c.file));
            }
            // Placed as a chart before any output reads the blocks.
            Block::Figure(_) => {}
        }
    }
    out
}

/// Text for Markdown, escaped as report.html escapes it: `<` and `>` as entities (so a
/// name or a plugin's message never becomes HTML, even in a code span a hostile backtick
/// could end), control characters (ANSI escapes) shown escaped; the section's own
/// Markdown (backticks, emphasis) is kept.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '\n' => out.push('\n'),
            c if c.is_control() => out.extend(c.escape_default()),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::doc::{Cell, Table};

    #[test]
    fn escapes_pipes_in_cells() {
        let mut t = Table::new("t", &["a", "b"]);
        t.push(vec!["p|q \"r\"".into(), Cell::Num(0.5)]);
        let md = markdown(&[Block::Table(t)]);
        assert!(md.contains("| p\\|q \"r\" | 0.5 |"), "{md}");
        assert!(md.contains("(CSV: [tables/t.csv](tables/t.csv))"), "{md}");
    }

    #[test]
    fn html_and_escapes_from_names_are_escaped() {
        let md = markdown(&[
            Block::Heading(2, "<img src=x onerror=alert(1)>".into()),
            Block::Para("plugin `a` said `` <script>`\u{1b}[31m".into()),
            Block::List(vec!["<b>x</b>".into()]),
        ]);
        assert!(!md.contains('<') && !md.contains('\u{1b}'), "{md}");
        assert!(md.contains("## &lt;img src=x onerror=alert(1)&gt;"), "{md}");
        assert!(md.contains("\\u{1b}[31m"), "{md}");
        assert!(md.contains("plugin `a` said"), "{md}");
    }
}
