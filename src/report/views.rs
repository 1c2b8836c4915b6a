//! One comparison per view: the records split by their `view`, and each view's blocks
//! made distinct (headings one level down, chart and table files prefixed by the view).

use super::doc::Block;
use crate::record::RunRecord;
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
/// the prefix `<view>-` so views never overwrite each other's files.
pub(crate) fn nest(blocks: Vec<Block>, view: &str, heading: String) -> Vec<Block> {
    let mut out = Vec::with_capacity(blocks.len() + 1);
    out.push(Block::Heading(2, heading));
    for b in blocks {
        out.push(match b {
            Block::Heading(1, _) => continue,
            Block::Heading(level, text) => Block::Heading((level + 1).min(3), text),
            Block::Table(mut t) => {
                t.name = format!("{view}-{}", t.name);
                Block::Table(t)
            }
            Block::Chart(mut c) => {
                c.file = match c.file.strip_prefix("charts/") {
                    Some(rest) => format!("charts/{view}-{rest}"),
                    None => format!("{view}-{}", c.file),
                };
                Block::Chart(c)
            }
            other => other,
        });
    }
    out
}
