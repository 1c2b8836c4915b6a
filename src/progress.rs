//! The progress bar on stderr.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// A bar counting finished runs with an ETA; hidden unless `show` and stderr is a terminal.
pub fn bar(total: u64, show: bool) -> ProgressBar {
    if !show || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(
        "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} runs (ETA {eta})",
    );
    if let Ok(style) = style {
        bar.set_style(style);
    }
    bar
}

/// The bar as a run observer: one step per finished run.
#[derive(Debug)]
pub struct RunsBar(pub ProgressBar);

impl crate::observe::Observer for RunsBar {
    fn on_run_end(
        &self,
        _run: &crate::observe::RunInfo<'_>,
        _record: &optbench_store::record::RunRecord,
    ) {
        self.0.inc(1);
    }
}
