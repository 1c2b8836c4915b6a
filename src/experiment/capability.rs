//! Which optimiser may run on which problem: an optimiser's [`Capabilities`] against a
//! problem's form and domains, and the adaptations an experiment asks for (`adapt = [...]`
//! in an `[[optimizers]]` table). An incapable pairing is refused when the experiment is
//! checked, before any run starts.
//!
//! [`Capabilities`]: optbench_core::Capabilities

use super::{PluginFile, View};
use crate::error::{Error, Result};
use crate::registry::{BuiltOptimizer, BuiltProblem};
use optbench_core::Adaptation;

/// The names allowed in `adapt`, for messages.
fn allowed() -> String {
    Adaptation::ALL
        .iter()
        .map(|a| format!("`{}`", a.name()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Reads each `[[optimizers]]` table's `adapt` into its built optimiser; refuses an
/// unknown name, a name given twice, and `adapt` in a `[[problems]]` table.
pub(super) fn adaptations(
    problems: &[PluginFile],
    files: &[PluginFile],
    optimizers: &mut [BuiltOptimizer],
) -> Result<()> {
    if let Some(i) = problems.iter().position(|p| !p.adapt.is_empty()) {
        return Err(Error::setting(
            format!("problems[{i}].adapt"),
            "`adapt` belongs to an `[[optimizers]]` table (what the optimiser may run on \
             without serving it)",
        ));
    }
    for (i, (file, built)) in files.iter().zip(optimizers.iter_mut()).enumerate() {
        let mut asked = Vec::new();
        for name in &file.adapt {
            let Some(a) = Adaptation::ALL.iter().find(|a| a.name() == name) else {
                return Err(Error::setting(
                    format!("optimizers[{i}].adapt"),
                    format!(
                        "unknown adaptation `{name}`; allowed: {} (relax: integer and \
                         categorical variables searched as continuous ones, the problem \
                         rounding them; ignore_noise: noisy values taken as exact)",
                        allowed()
                    ),
                ));
            };
            if asked.contains(a) {
                return Err(Error::setting(
                    format!("optimizers[{i}].adapt"),
                    format!("`{name}` is listed twice"),
                ));
            }
            asked.push(*a);
        }
        asked.sort();
        built.adaptations = asked;
    }
    Ok(())
}

/// What `optimizer` lacks for `problem` that its adaptations do not cover, in words.
pub fn uncovered(optimizer: &BuiltOptimizer, problem: &BuiltProblem) -> Vec<String> {
    let p = problem.problem.as_ref();
    optimizer
        .optimizer
        .capabilities()
        .missing(&p.form(), p.bounds().domains())
        .into_iter()
        .filter(|m| !optimizer.adaptations.iter().any(|a| a.covers(m)))
        .collect()
}

/// The adaptations of `optimizer` that its run on `problem` uses (those covering a
/// capability it lacks), for the record.
pub fn used(optimizer: &BuiltOptimizer, problem: &BuiltProblem) -> Vec<Adaptation> {
    let p = problem.problem.as_ref();
    let missing = optimizer
        .optimizer
        .capabilities()
        .missing(&p.form(), p.bounds().domains());
    optimizer
        .adaptations
        .iter()
        .copied()
        .filter(|a| missing.iter().any(|m| a.covers(m)))
        .collect()
}

/// Refuses the experiment when a view pairs an optimiser with a problem that needs what
/// it does not serve, naming the optimiser, the problem and what is missing.
pub(super) fn refuse_incapable(
    problems: &[BuiltProblem],
    optimizers: &[BuiltOptimizer],
    views: &[View],
) -> Result<()> {
    for view in views {
        for &i in &view.optimizers {
            let o = &optimizers[i];
            for p in problems {
                let missing = uncovered(o, p);
                if missing.is_empty() {
                    continue;
                }
                let covering: Vec<Option<&Adaptation>> = missing
                    .iter()
                    .map(|m| Adaptation::ALL.iter().find(|a| a.covers(m)))
                    .collect();
                let mut adapt: Vec<String> = covering
                    .iter()
                    .flatten()
                    .map(|a| format!("\"{}\"", a.name()))
                    .collect();
                adapt.dedup();
                let hint = if covering.iter().all(Option::is_some) {
                    format!(
                        "; to run it anyway, ask for `adapt = [{}]` in its `[[optimizers]]` \
                         table",
                        adapt.join(", ")
                    )
                } else {
                    String::new()
                };
                return Err(Error::setting(
                    format!("optimizers[{i}]"),
                    format!(
                        "`{}` cannot serve problem `{}`, which has {}: the optimiser does not \
                         serve {} (`optbench list` shows what each optimiser serves){hint}",
                        o.label,
                        p.label,
                        missing.join(", "),
                        if missing.len() == 1 { "it" } else { "them" },
                    ),
                ));
            }
        }
    }
    Ok(())
}
