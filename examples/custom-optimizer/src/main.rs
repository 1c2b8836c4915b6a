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
use optbench_core::prelude::*;
use serde::{Deserialize, Serialize};
use std::process::ExitCode;

/// Parameters of the (1+1)-ES.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct EsParams {
    /// Initial step size as a fraction of each variable's range. Default 0.1.
    sigma0: f64,
}

impl Default for EsParams {
    fn default() -> Self {
        EsParams { sigma0: 0.1 }
    }
}

/// The configured optimiser.
#[derive(Debug)]
struct OnePlusOne {
    sigma0: f64,
}

impl EsParams {
    fn check(self) -> Result<OnePlusOne, Error> {
        if !(self.sigma0 > 0.0 && self.sigma0 <= 1.0) {
            return Err(Error::param("sigma0", self.sigma0, "a number in (0, 1]"));
        }
        Ok(OnePlusOne {
            sigma0: self.sigma0,
        })
    }
}

impl Optimizer for OnePlusOne {
    fn id(&self) -> &str {
        "one_plus_one"
    }
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
        let parent = (0..bounds.dim())
            .map(|j| bounds.from_unit(j, rng.random()))
            .collect();
        Box::new(EsRun {
            bounds: bounds.clone(),
            parent,
            parent_f: f64::INFINITY,
            sigma: self.sigma0,
        })
    }
}

/// One run: the parent, its value and the step size.
struct EsRun {
    bounds: Bounds,
    parent: Vec<f64>,
    parent_f: f64,
    sigma: f64,
}

impl Search for EsRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if self.parent_f.is_infinite() {
            batch.push(&self.parent); // evaluate the initial parent first
            return;
        }
        batch.push_with(|j| {
            // Box-Muller normal deviate, scaled to the variable's range.
            let (u1, u2): (f64, f64) = (1.0 - rng.random::<f64>(), rng.random());
            let n = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            self.parent[j] + self.sigma * self.bounds.width(j) * n
        });
        self.bounds.clip(batch.row_mut(0));
    }

    fn tell(&mut self, batch: &Batch, values: &[f64], _: &mut Rng) {
        let success = values[0] < self.parent_f;
        if success {
            self.parent.copy_from_slice(batch.row(0));
            self.parent_f = values[0];
        }
        // 1/5th rule: grow on success, shrink otherwise, stationary at a 1/5 success rate.
        self.sigma *= if success { 1.5 } else { 1.5f64.powf(-0.25) };
    }
}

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
