//! One comparison per view: the records split by their `view`, and each view's blocks
//! made distinct (headings one level down, chart and table files prefixed by the view).

use super::doc::Block;
use super::text::bounded;
use optbench_store::layout::CHARTS_DIR;
use optbench_store::record::RunRecord;
use std::collections::BTreeSet;

/// The records of each view, in the order of `order` (then the others by name); one
/// unnamed view when no record has one.
pub(crate) fn split(records: &[RunRecord], order: &[String]) -> Vec<(String, Vec<RunRecord>)> {
    let present: BTreeSet<&str> = records.iter().map(RunRecord::view_name).collect();
    let mut names: Vec<String> = order
        .iter()
        .filter(|n| present.contains(n.as_str()))
        .cloned()
        .collect();
    names.extend(
        present
            .iter()
            .filter(|n| !order.iter().any(|o| o == *n))
            .map(|n| (*n).to_owned()),
    );
    names
        .into_iter()
        .map(|n| {
            let mine = records
                .iter()
                .filter(|r| r.view_name() == n)
                .cloned()
                .collect();
            (n, mine)
        })
        .collect()
}

/// A view's blocks under its own heading: its title (level 1) becomes `heading` at level
/// 2, every other heading moves one level down (at most 3), and chart and table files get
/// the prefix `<view>-` so views never overwrite each other's files (the stem still at
/// most [`MAX_STEM`](super::text::MAX_STEM) bytes).
pub(crate) fn nest(blocks: Vec<Block>, view: &str, heading: String) -> Vec<Block> {
    let mut out = Vec::with_capacity(blocks.len() + 1);
    out.push(Block::Heading(2, heading));
    for b in blocks {
        out.push(match b {
            Block::Heading(1, _) => continue,
            Block::Heading(level, text) => Block::Heading((level + 1).min(3), text),
            Block::Table(mut t) => {
                t.name = prefixed(view, &t.name);
                Block::Table(t)
            }
            Block::Chart(mut c) => {
                let stem = c
                    .file
                    .trim_start_matches(&format!("{CHARTS_DIR}/"))
                    .trim_end_matches(".svg");
                c.file = format!("{CHARTS_DIR}/{}.svg", prefixed(view, stem));
                Block::Chart(c)
            }
            other => other,
        });
    }
    out
}

/// `<view>-<stem>`, bounded like every stem ([`bounded`]).
fn prefixed(view: &str, stem: &str) -> String {
    let name = format!("{view}-{stem}");
    bounded(name.clone(), &name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixed_stems_stay_bounded_and_distinct() {
        let long = "x".repeat(60);
        let (a, b) = (prefixed("fair", &long), prefixed("paper", &long));
        assert!(a.len() <= crate::text::MAX_STEM, "{a}");
        assert!(a.starts_with("fair-") && b.starts_with("paper-"));
        assert_ne!(a, b);
        assert_eq!(prefixed("fair", "runs"), "fair-runs");
    }
}
