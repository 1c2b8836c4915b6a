//! The power of the pairwise rank-sum tests (Noether 1987) and the verdicts of "no
//! significant difference" made with too little of it.

use super::{Doc, code};
use crate::doc::Table;
use crate::model::ViewModel;
use crate::text::short;

/// The section.
pub(crate) fn section(d: &mut Doc, v: &ViewModel, alpha: f64, minimal: f64) {
    let any = v.problems.iter().any(|p| !p.pairwise.is_empty());
    if !any {
        return;
    }
    d.h(2, "Power of the pairwise tests");
    d.p(format!(
        "For every pair of the pairwise table, at the level its verdict uses at best (Holm's first \
         step: alpha = {alpha} divided by the tests of the family; Noether's 1987 normal approximation for \
         equal groups, the runs of the smaller group). **Prospective**: the power these runs had against \
         the minimal effect A12 = {minimal} (`[report] minimal_a12`) and the runs per optimiser a power \
         of 0.8 needs for it: what the design can detect. **Post hoc** (labelled so): the same for the \
         observed A12, a monotone function of the p-value, so a rough guide and not a second test."
    ));
    d.p(super::problem_families(v));
    let mut t = Table::new(
        "power",
        &[
            "problem",
            "first",
            "second",
            "A12",
            "p (Holm)",
            "alpha used",
            "power vs minimal (prospective)",
            "runs for 0.8 vs minimal (prospective)",
            "power vs observed (post hoc)",
            "runs for 0.8 vs observed (post hoc)",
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
                pair.alpha_used.into(),
                pair.power_minimal.into(),
                pair.runs_minimal
                    .map_or_else(|| "n/a".into(), |n| n.to_string())
                    .into(),
                pair.power.into(),
                pair.runs_for_power
                    .map_or_else(|| "n/a".into(), |n| n.to_string())
                    .into(),
            ]);
            let no_difference = pair.p_holm >= alpha;
            if let (true, Some(w), Some(n)) = (no_difference, pair.power_minimal, pair.runs_minimal)
                && w < 0.8
            {
                under.push(format!(
                    "underpowered: on {}, {} vs {} (no significant difference; power {} against the \
                     minimal effect A12 = {minimal}): {n} runs per optimiser would be needed for it",
                    code(&p.problem),
                    code(&pair.first),
                    code(&pair.second),
                    short(w),
                ));
            }
        }
    }
    d.table(t);
    d.list(under);
}
