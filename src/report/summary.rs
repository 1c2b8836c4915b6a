//! `summary.json`: every number of the report, for scripts.

use super::analysis::Analysis;
use super::checks::Checks;
use super::content::verdict;
use super::settings::ReportSettings;
use serde_json::{Value, json};

/// The summary document (non-finite numbers are `null`).
pub(crate) fn summary(
    name: &str,
    title: &str,
    a: &Analysis<'_>,
    checks: &Checks,
    settings: &ReportSettings,
) -> Value {
    let problems: Vec<Value> = a
        .problems
        .iter()
        .map(|p| {
            let groups: Vec<Value> = p
                .groups
                .iter()
                .map(|g| {
                    json!({
                        "optimizer": g.optimizer,
                        "runs": g.runs.len(),
                        "failed": g.failed,
                        "no_finite_value": g.no_value(),
                        "final": g.summary,
                        "best_run": g.best_run.map(|r| json!({
                            "rep": r.rep, "seed": r.seed, "best_f": r.best_f, "best_x": r.best_x,
                        })),
                        "fixed_budget": p.budgets.iter().zip(&g.at_budget).map(|(b, s)| json!({
                            "budget": b, "summary": s,
                        })).collect::<Vec<_>>(),
                        "fixed_target": g.targets.iter().map(|t| json!({
                            "precision": t.precision, "target": t.target,
                            "successes": t.ert.successes, "runs": t.ert.runs, "ert": t.ert.ert,
                        })).collect::<Vec<_>>(),
                    })
                })
                .collect();
            let pairs: Vec<Value> = p
                .pairs
                .iter()
                .map(|x| {
                    json!({
                        "first": p.groups[x.a].optimizer,
                        "second": p.groups[x.b].optimizer,
                        "u": x.test.u,
                        "z": x.test.z,
                        "p": x.test.p,
                        "method": x.test.method,
                        "p_holm": x.p_holm,
                        "a12_first_better": x.a_better,
                    })
                })
                .collect();
            json!({
                "problem": p.label,
                "reference": p.reference.map(|r| json!({"value": r.value, "known_optimum": r.known})),
                "max_evaluations": p.max_evals,
                "max_iterations": p.max_iters,
                "verdict": verdict(p, settings.alpha),
                "optimizers": groups,
                "pairwise": pairs,
            })
        })
        .collect();
    let ranking = a.ranking.as_ref().map(|r| {
        json!({
            "problems": r.problems,
            "optimizers": r.optimizers,
            "friedman": r.test,
            "nemenyi_cd": r.cd,
        })
    });
    let sweeps: Vec<Value> = checks
        .sweeps
        .iter()
        .map(|s| {
            json!({
                "problem": a.problems[s.problem].label,
                "optimizer": s.optimizer,
                "rep": s.rep,
                "x": s.sweep.x,
                "f": s.sweep.f,
                "validated": s.sweep.validated(),
                "variables": s.sweep.variables.iter().map(|v| json!({
                    "name": v.name, "at": v.at,
                    "full": { "window": v.full.window, "min": v.full.min },
                    "zoom": { "window": v.zoom.window, "min": v.zoom.min },
                    "verdict": v.verdict,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    let downstream: Vec<Value> = checks
        .downstream
        .iter()
        .map(|d| {
            let p = &a.problems[d.problem];
            let base = json!({
                "problem": p.label,
                "optimizer": p.groups[d.group].optimizer,
                "check": d.check,
            });
            let outcome = match &d.outcome {
                Ok(v) => json!({
                    "passed": v.passed,
                    "metrics": v.metrics.iter().map(|m| (m.name.clone(), json!(m.value))).collect::<serde_json::Map<_, _>>(),
                    "failures": v.failures,
                }),
                Err(e) => json!({ "error": e }),
            };
            match (base, outcome) {
                (Value::Object(mut b), Value::Object(o)) => {
                    b.extend(o);
                    Value::Object(b)
                }
                (b, _) => b,
            }
        })
        .collect();
    json!({
        "name": name,
        "title": title,
        "producer": settings.producer,
        "settings": settings,
        "problems": problems,
        "ranking": ranking,
        "sweeps": sweeps,
        "downstream": downstream,
    })
}
