//! The report's "Environment" section and partial-merge note, from `provenance.json`.

use super::doc::{Block, Cell, Table};
use optbench_store::provenance::Provenance;

/// Adds the "Environment" section (one row per session) before the "Files" section, and
/// a note under the title when the results are a partial merge. Nothing without entries.
pub(crate) fn section(blocks: &mut Vec<Block>, provenance: &Provenance) {
    let missing = provenance.missing_runs();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(5).map(String::as_str).collect();
        let more = if missing.len() > shown.len() {
            ", ..."
        } else {
            ""
        };
        let note = Block::Para(format!(
            "**Partial results**: merged with `--allow-partial`; {} runs of the grid are missing \
             ({}{more}). Every statistic below is computed without them.",
            missing.len(),
            shown.join("; ")
        ));
        blocks.insert(blocks.len().min(2), note);
    }
    if provenance.entries.is_empty() {
        return;
    }
    let rebuilt = provenance.entries.iter().find_map(|e| e.rebuilt.as_deref());
    let mut t = Table::new(
        "environment",
        &[
            "session",
            "shard",
            "optbench",
            "commit",
            "rustc",
            "target / profile",
            "os",
            "cpu",
            "cores / threads",
            "host",
            "started (UTC)",
            "ended (UTC)",
            "runs",
            "producer",
            "command",
        ],
    );
    for e in &provenance.entries {
        t.push(vec![
            e.role.as_str().into(),
            e.shard.as_deref().unwrap_or("").into(),
            e.optbench_version.as_str().into(),
            e.git_commit.chars().take(12).collect::<String>().into(),
            e.rustc.as_str().into(),
            format!("{} / {}", e.target, e.profile).into(),
            e.os.as_str().into(),
            e.cpu.as_str().into(),
            format!("{} / {}", e.logical_cores, e.threads).into(),
            e.host.as_str().into(),
            e.started.as_str().into(),
            e.ended.as_str().into(),
            e.runs.into(),
            e.producer.as_str().into(),
            Cell::Text(e.command.join(" ")),
        ]);
    }
    let at = blocks
        .iter()
        .rposition(|b| matches!(b, Block::Heading(2, h) if h == "Files"))
        .unwrap_or(blocks.len());
    let section = [
        Block::Heading(2, "Environment".into()),
        Block::Para(
            "Who made these results, from `provenance.json`: one row per session that wrote \
             records (a run, a `--resume`, a shard) and one per merge."
                .into(),
        ),
        Block::Table(t),
    ];
    blocks.splice(at..at, section);
    if let Some(reason) = rebuilt {
        let note = Block::Para(format!(
            "**Provenance rebuilt**: `provenance.json` was damaged ({reason}) and rebuilt by \
             `optbench validate`; the sessions that wrote these records are unknown."
        ));
        blocks.insert(at + 2, note);
    }
}
