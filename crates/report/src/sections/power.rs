//! The power of the pairwise rank-sum tests (Noether 1987) and the verdicts of "no
//! significant difference" made with too little of it.

use super::{Doc, code};
use crate::doc::Table;
use crate::model::ViewModel;
use crate::text::short;

/// The section.
pub(crate) fn section(d: &mut Doc, v: &ViewModel, alpha: f64) {
    let any = v.problems.iter().any(|p| !p.pairwise.is_empty());
    if !any {
        return;
    }
    d.h(2, "Power of the pairwise tests");
    d.p(format!(
        "For every pair of the pairwise table: the power the rank-sum test had at alpha = {alpha} to \
         detect the observed A12 with the runs of the smaller group, and the runs per optimiser a power \
         of 0.8 would need for that A12 (Noether's 1987 normal approximation for equal groups). The power \
         of a test for the effect it observed is a rough guide, not a second test."
    ));
    let mut t = Table::new(
        "power",
        &[
            "problem",
            "first",
            "second",
            "A12",
            "p (Holm)",
            "power",
            "runs for 0.8",
        ],
    );
    let mut under = Vec::new();
    for p in &v.problems {
        for pair in &p.pairwise {
            t.push(vec![
                p.problem.as_str().into(),
                pair.first.as_str().into(),
                pair.second.as_str().into(),
                pair.a12_first_better.into(),
                pair.p_holm.into(),
                pair.power.into(),
                pair.runs_for_power
                    .map_or_else(|| "n/a".into(), |n| n.to_string())
                    .into(),
            ]);
            let no_difference = pair.p_holm >= alpha;
            if no_difference && pair.power.is_some_and(|w| w < 0.8) {
                under.push(match pair.runs_for_power {
                    Some(n) => format!(
                        "underpowered: on {}, {} vs {} (no significant difference, power {}): {n} runs per \
                         optimiser would be needed for A12 = {}",
                        code(&p.problem),
                        code(&pair.first),
                        code(&pair.second),
                        pair.power.map_or_else(|| "n/a".into(), short),
                        short(pair.a12_first_better),
                    ),
                    None => format!(
                        "on {}, {} vs {}: A12 = 0.5, no effect observed; no number of runs follows from it",
                        code(&p.problem),
                        code(&pair.first),
                        code(&pair.second),
                    ),
                });
            }
        }
    }
    d.table(t);
    d.list(under);
}
