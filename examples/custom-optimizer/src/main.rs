//! An optimiser added outside optbench: the (1+1) evolution strategy with the 1/5th
//! success rule (Rechenberg 1973), registered in this crate's own `main`, with a report
//! section (a leaderboard, for sphere problems) and an output format (plain text).
//!
//! Everything an out-of-tree plugin needs: depend on `optbench-core` for the traits and on
//! `optbench` for the registry and CLI, implement `Optimizer` and `Search`, register. The
//! prelude brings `rand`'s traits in optbench-core's version, so this crate names no
//! `rand` version of its own.

use optbench::Registry;
use optbench::report::tools::Doc;
use optbench::report::{Block, Context, Output, Section, SectionInput, SectionOutput, Table};
use std::process::ExitCode;

mod one_plus_one;
use one_plus_one::EsParams;

/// A report section brought by this crate: per view and problem, the optimiser with the
/// lowest median final value and that median (from the report's own analysis).
#[derive(Debug)]
struct Leaderboard;

impl Section for Leaderboard {
    fn id(&self) -> &str {
        "leaderboard"
    }

    fn render(&self, input: &SectionInput<'_>) -> SectionOutput {
        // The report's own tools: `Doc` (headings, paragraphs, tables, and charts whose
        // file names cannot collide with the report's); table cells take the report's
        // number format.
        let mut doc = Doc::for_section(self.id());
        doc.h(2, "Leaderboard");
        doc.p("The optimiser with the lowest median final value on each problem.");
        let mut table = Table::new("leaderboard", &["view", "problem", "leader", "median"]);
        let mut leaders = Vec::new();
        for view in input.views {
            for p in &view.analysis.problems {
                let Some(&first) = p.ranking().first() else {
                    continue;
                };
                let g = &p.groups[first];
                let median = g.summary.map_or(f64::INFINITY, |s| s.median);
                table.push(vec![
                    view.name.into(),
                    p.label.as_str().into(),
                    g.optimizer.as_str().into(),
                    median.into(),
                ]);
                leaders.push(serde_json::json!({"problem": p.label, "leader": g.optimizer}));
            }
        }
        doc.table(table);
        SectionOutput {
            blocks: doc.into_blocks(),
            model: Some(serde_json::Value::Array(leaders)),
        }
    }
}

/// An output format brought by this crate: the report's headings and paragraphs as plain
/// text, `report.txt`.
#[derive(Debug)]
struct PlainText;

impl Output for PlainText {
    fn write(&self, cx: &Context<'_>) -> optbench::report::Result<Vec<std::path::PathBuf>> {
        let mut text = format!("{}\n", cx.doc().title());
        for block in cx.doc().blocks() {
            match block {
                Block::Heading(_, h) => text.push_str(&format!("\n{h}\n")),
                Block::Para(p) => text.push_str(&format!("{p}\n")),
                Block::List(items) => items
                    .iter()
                    .for_each(|i| text.push_str(&format!("- {i}\n"))),
                _ => {}
            }
        }
        Ok(vec![cx.write("report.txt", text.as_bytes())?])
    }
}

fn main() -> ExitCode {
    let mut registry = Registry::default();
    registry.add_section(Leaderboard, &["sphere"]);
    registry.add_output(PlainText);
    registry.add_optimizer(
        "one_plus_one",
        "(1+1)-ES with the 1/5th success rule (out-of-tree example)",
        vec![("cautious", EsParams { sigma0: 0.01 })],
        EsParams::check,
    );
    optbench::cli::main(registry)
}
