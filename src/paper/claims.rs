//! "The paper's claims against this run": a typed model of the four claims of the paper
//! (PAPER.md section 8), each computed from the run's records and stored validation,
//! with a verdict and its numbers, and its rendering into report blocks.
//!
//! The claims are about the Cuckoo Optimization Algorithm (optimiser id `coa`) against the
//! genetic algorithm (`ga`); optimisers are recognised by their id (the label before `@`
//! or `?`), so `coa@paper` and `coa?motion_coeff=9` both count as COA. Claims 3 and 4
//! (tracking and forces) read the stored tracking checks of each scenario's best path with
//! the boundary layer (`smc_tracking`) and with the paper's pure sgn (`smc_tracking_sgn`),
//! judged against the thresholds stored with each verdict. A claim whose data this run
//! does not hold (no COA, no path problem, no stored tracking) is "not tested", never
//! guessed.

use optbench_problems::robot;
use optbench_report::analysis::ProblemAnalysis;
use optbench_report::tools::{Doc, short};
use optbench_report::{
    Block, Cell, FigureRef, Mark, Section, SectionInput, SectionOutput, Table, Tone, ViewInput,
};
use optbench_stats as stats;
use optbench_store::record::{RunRecord, Status};
use optbench_store::validation::{Outcome, ValidationSet};
use serde::Serialize;

/// Share of the axis (evaluations or iterations) at which "faster" is judged: the
/// best-so-far values of every run at 10 % of the view's longest run.
pub(crate) const EARLY_FRACTION: f64 = 0.1;

/// Relative gap to the exact shortest collision-free path below which a best path counts
/// as "as short as possible" (1 %).
pub(crate) const SHORT_ENOUGH: f64 = 0.01;

/// Relative gap below which a path counts as shorter than the exact shortest
/// collision-free path (above it, the difference is rounding: 1e-9).
pub(crate) const SHORTER_TOL: f64 = 1e-9;

/// The section's id (its key under `sections` in summary.json).
const SECTION_ID: &str = "claims";

/// A claim's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum Verdict {
    /// True everywhere it was tested.
    Holds,
    /// True in some of the cases only (the condition says which).
    HoldsOnlyWhen,
    /// False in every case tested.
    DoesNotHold,
    /// This run holds no data for it.
    NotTested,
}

impl Verdict {
    fn text(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::HoldsOnlyWhen => "holds only when",
            Verdict::DoesNotHold => "does not hold",
            Verdict::NotTested => "not tested",
        }
    }

    /// How the verdict reads at a glance (its colour in report.html).
    fn tone(self) -> Tone {
        match self {
            Verdict::Holds => Tone::Good,
            Verdict::HoldsOnlyWhen => Tone::Mixed,
            Verdict::DoesNotHold => Tone::Bad,
            Verdict::NotTested => Tone::Open,
        }
    }

    /// The verdict of `held` cases out of `total`.
    fn of(held: usize, total: usize) -> Self {
        match (held, total) {
            (_, 0) => Verdict::NotTested,
            (h, t) if h == t => Verdict::Holds,
            (0, _) => Verdict::DoesNotHold,
            _ => Verdict::HoldsOnlyWhen,
        }
    }
}

/// One tested case of a claim: where, whether it held, and its numbers as a sentence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Case {
    /// Where (view, problem, optimiser ...).
    pub(crate) case: String,
    /// Whether the claim held there.
    pub(crate) held: bool,
    /// The numbers, as a sentence.
    pub(crate) evidence: String,
    /// The three-way verdict of COA against GA on the final costs (the convergence
    /// claim's cases): better / equivalent / worse / undecided at alpha and the rope.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) comparison: Option<stats::Verdict>,
    /// The raw p of the early comparison (the convergence claim's cases).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) early_p: Option<f64>,
    /// With `[report] holm_family = "report"`: `early_p` adjusted in the report's one
    /// family (what the early verdict then uses).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) early_p_holm: Option<f64>,
}

/// One claim of the paper with its verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Claim {
    /// Short id (`convergence`, `paths`, `tracking`, `forces`).
    pub(crate) id: &'static str,
    /// The paper's sentence.
    pub(crate) statement: &'static str,
    /// The verdict over the cases.
    pub(crate) verdict: Verdict,
    /// For "holds only when": the cases where it held.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) condition: Option<String>,
    /// Context numbers that are not pass/fail (costs per iteration, standing ...).
    pub(crate) notes: Vec<String>,
    /// Every tested case.
    pub(crate) cases: Vec<Case>,
}

impl Claim {
    fn new(
        id: &'static str,
        statement: &'static str,
        cases: Vec<Case>,
        notes: Vec<String>,
    ) -> Self {
        let held = cases.iter().filter(|c| c.held).count();
        let verdict = Verdict::of(held, cases.len());
        let condition = (verdict == Verdict::HoldsOnlyWhen).then(|| {
            cases
                .iter()
                .filter(|c| c.held)
                .map(|c| c.case.clone())
                .collect::<Vec<_>>()
                .join("; ")
        });
        Claim {
            id,
            statement,
            verdict,
            condition,
            notes,
            cases,
        }
    }
}

impl Claim {
    /// The three-way verdicts of its cases, counted, each toned: `"1 better"`,
    /// `"2 equivalent"` (none when its cases have none).
    fn comparisons(&self) -> Vec<Mark> {
        [
            stats::Verdict::Better,
            stats::Verdict::Equivalent,
            stats::Verdict::Worse,
            stats::Verdict::Undecided,
        ]
        .iter()
        .filter_map(|v| {
            let n = self
                .cases
                .iter()
                .filter(|c| c.comparison == Some(*v))
                .count();
            (n > 0).then(|| Mark::new(format!("{n} {}", v.as_str()), Tone::of(*v)))
        })
        .collect()
    }
}

/// The four claims.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Claims {
    /// In the paper's order.
    pub(crate) claims: Vec<Claim>,
    /// The family of the Holm correction of the final comparisons, in words.
    #[serde(skip)]
    pub(crate) family: String,
}

/// One comparison of the report (a view), as the claims read it.
type ViewData<'a> = ViewInput<'a>;

/// The report section "The paper's claims against this run", the path problem's: the
/// claims computed from the report's views and stored validation, and their blocks.
#[derive(Debug, Clone, Copy, Default)]
pub struct PaperClaims;

impl Section for PaperClaims {
    fn id(&self) -> &str {
        SECTION_ID
    }

    fn render(&self, input: &SectionInput<'_>) -> SectionOutput {
        let claims = compute(
            input.views,
            input.validation,
            (input.settings.alpha, input.settings.rope),
            input.adjusted,
        );
        SectionOutput {
            blocks: claims.blocks(input.views.first().map_or("", |v| v.name)),
            model: serde_json::to_value(&claims).ok(),
        }
    }

    /// The early comparisons of the convergence claim (one per view and problem with COA
    /// and GA), in the order of its cases.
    fn tests(&self, input: &SectionInput<'_>) -> Vec<f64> {
        let (alpha, rope) = (input.settings.alpha, input.settings.rope);
        convergence(input.views, alpha, rope, &[])
            .cases
            .iter()
            .filter_map(|c| c.early_p)
            .collect()
    }
}

/// The optimiser id of a label: the part before `@` or `?`.
fn id_of(label: &str) -> &str {
    optbench_store::record::plugin_id(label)
}

fn view_label(v: &ViewData<'_>) -> String {
    if v.name.is_empty() {
        String::new()
    } else {
        format!("view {}, ", v.name)
    }
}

/// Computes the claims from the views (claims 2-4 read the first one) and the stored
/// validation (of every view's best runs), judging "lower" and "faster" at `alpha` and
/// beyond the margin `rope`; `adjusted`: the early comparisons' p-values adjusted in the
/// report's one family (empty: uncorrected).
pub(crate) fn compute(
    views: &[ViewData<'_>],
    validation: &ValidationSet,
    (alpha, rope): (f64, f64),
    adjusted: &[f64],
) -> Claims {
    let primary = views.first();
    let scenarios = tracked(primary, validation);
    Claims {
        family: family(views),
        claims: vec![
            convergence(views, alpha, rope, adjusted),
            paths(primary),
            tracking(&scenarios),
            forces(&scenarios),
        ],
    }
}

/// The family of the final comparisons' Holm correction, in words.
fn family(views: &[ViewData<'_>]) -> String {
    let report = views
        .iter()
        .flat_map(|v| &v.analysis.problems)
        .find_map(|p| {
            (p.family.scope == optbench_report::HolmFamily::Report).then_some(p.family.tests)
        });
    match report {
        Some(n) => format!(
            "Holm over all {n} pairwise tests of the report, the early comparisons among them \
             (`[report] holm_family = \"report\"`)"
        ),
        None => {
            "Holm over each view's pairs of one problem; the early comparison is uncorrected".into()
        }
    }
}

fn group_of(p: &ProblemAnalysis<'_>, id: &str) -> Option<usize> {
    p.groups
        .iter()
        .position(|g| id_of(&g.optimizer) == id && g.summary.is_some())
}

/// Each run's best-so-far at the early checkpoint (`+inf` before any finite value).
fn early(p: &ProblemAnalysis<'_>, g: usize, per_iteration: bool) -> (u64, Vec<f64>) {
    let max = if per_iteration {
        p.max_iters
    } else {
        p.max_evals
    };
    let at = ((max as f64 * EARLY_FRACTION).ceil() as u64).max(1);
    let values = p.groups[g]
        .runs
        .iter()
        .map(|r| r.best_at(at, per_iteration).unwrap_or(f64::INFINITY))
        .collect();
    (at, values)
}

/// The convergence claim; `adjusted` holds its early comparisons' p-values adjusted in the
/// report's one family, in the order of its cases (empty: uncorrected).
fn convergence(views: &[ViewData<'_>], alpha: f64, rope: f64, adjusted: &[f64]) -> Claim {
    let mut cases = Vec::new();
    let mut notes = Vec::new();
    for v in views {
        let axis = if v.per_iteration {
            "iterations"
        } else {
            "evaluations"
        };
        for p in &v.analysis.problems {
            let (Some(c), Some(g)) = (group_of(p, "coa"), group_of(p, "ga")) else {
                continue;
            };
            let (Some(pair), Some(sc), Some(sg)) =
                (p.pair(c, g), p.groups[c].summary, p.groups[g].summary)
            else {
                continue;
            };
            let final_verdict =
                stats::Verdict::of(pair.effect, rope, pair.p_holm < alpha, pair.a_better > 0.5);
            let lower = final_verdict == stats::Verdict::Better;
            let (at, ec) = early(p, c, v.per_iteration);
            let (_, eg) = early(p, g, v.per_iteration);
            let raw_p = stats::rank_sum(&ec, &eg).map(|t| t.p);
            // The k-th early test (those with a p, as `tests` gives them).
            let k = cases.iter().filter(|c: &&Case| c.early_p.is_some()).count();
            let early_p_holm = raw_p.and_then(|_| adjusted.get(k).copied());
            let early_p = early_p_holm.or(raw_p).unwrap_or(f64::NAN);
            let early_a = stats::a12(&eg, &ec).unwrap_or(f64::NAN);
            let median = |v: &[f64]| stats::median(v).unwrap_or(f64::NAN);
            let (mc, mg) = (median(&ec), median(&eg));
            let optimum = p.reference.filter(|r| r.known).map(|r| r.value);
            let early_effect = stats::relative_difference(
                stats::precision(mc, optimum),
                stats::precision(mg, optimum),
            );
            let early_verdict =
                stats::Verdict::of(early_effect, rope, early_p < alpha, early_a > 0.5);
            let faster = early_verdict == stats::Verdict::Better;
            cases.push(Case {
                case: format!("{}{}, per {axis}", view_label(v), p.label),
                held: lower && faster,
                evidence: format!(
                    "final median COA {} vs GA {} (score {}, Holm p = {}, A12 = {}: {}); at {at} \
                     {axis} median COA {} vs GA {} (score {}, {}p = {}, A12 = {}: {}); margin {}",
                    short_or_na(sc.median),
                    short_or_na(sg.median),
                    short_or_na(pair.effect),
                    short_or_na(pair.p_holm),
                    short_or_na(pair.a_better),
                    final_verdict.as_str(),
                    short_or_na(mc),
                    short_or_na(mg),
                    short_or_na(early_effect),
                    if early_p_holm.is_some() { "Holm " } else { "" },
                    short_or_na(early_p),
                    short_or_na(early_a),
                    early_verdict.as_str(),
                    short_or_na(rope),
                ),
                comparison: Some(final_verdict),
                early_p: raw_p,
                early_p_holm,
            });
            if !v.per_iteration {
                notes.push(standing(v, p));
            }
        }
        notes.extend(cost_per_iteration(v));
    }
    Claim::new(
        "convergence",
        "COA converges faster and to lower costs than GA.",
        cases,
        notes,
    )
}

/// Where COA and GA rank among every optimiser of an equal-budget view.
fn standing(v: &ViewData<'_>, p: &ProblemAnalysis<'_>) -> String {
    let ranking: Vec<String> = p
        .ranking()
        .into_iter()
        .filter_map(|i| {
            let g = &p.groups[i];
            g.summary
                .map(|s| format!("{} ({})", g.optimizer, short_or_na(s.median)))
        })
        .collect();
    format!(
        "{}{}: optimisers by median final cost at equal budgets: {}",
        view_label(v),
        p.label,
        ranking.join(" < ")
    )
}

/// The mean evaluations per iteration of COA and GA in a view.
fn cost_per_iteration(v: &ViewData<'_>) -> Option<String> {
    let per = |id: &str| {
        let (e, i) = v
            .records
            .iter()
            .filter(|r| r.status == Status::Ok && id_of(&r.optimizer) == id)
            .fold((0u64, 0u64), |(e, i), r| {
                (e + r.evaluations, i + r.iterations)
            });
        (i > 0).then(|| e as f64 / i as f64)
    };
    let (c, g) = (per("coa")?, per("ga")?);
    Some(format!(
        "{}one COA iteration costs {} evaluations on average, one GA generation {} ({}x)",
        view_label(v),
        short_or_na(c),
        short_or_na(g),
        short_or_na(c / g)
    ))
}

fn quality(r: &RunRecord, key: &str) -> Option<f64> {
    r.quality.get(key).copied().flatten()
}

fn paths(view: Option<&ViewData<'_>>) -> Claim {
    let mut cases = Vec::new();
    let mut notes = Vec::new();
    if let Some(v) = view {
        for p in &v.analysis.problems {
            for g in &p.groups {
                let runs: Vec<&RunRecord> = g
                    .runs
                    .iter()
                    .copied()
                    .filter(|r| quality(r, "length_continuous").is_some())
                    .collect();
                if runs.is_empty() {
                    continue;
                }
                let n = runs.len();
                let between = runs
                    .iter()
                    .filter(|r| quality(r, "sampled_free_but_collides") == Some(1.0))
                    .count();
                let colliding = runs
                    .iter()
                    .filter(|r| quality(r, "continuous_collides") == Some(1.0))
                    .count();
                // No clearance measure: the scenario has no obstacles.
                let worst = runs
                    .iter()
                    .filter_map(|r| quality(r, "min_clearance"))
                    .fold(f64::INFINITY, f64::min);
                let worst = if worst.is_finite() {
                    short_or_na(worst)
                } else {
                    "none (no obstacles)".to_owned()
                };
                // Shorter beyond rounding: only a path that cuts an obstacle can be.
                let shorter = runs
                    .iter()
                    .filter(|r| quality(r, "gap_rel").is_some_and(|x| x < -SHORTER_TOL))
                    .count();
                let best_gap = g
                    .best_run
                    .and_then(|r| quality(r, "gap_rel"))
                    .unwrap_or(f64::NAN);
                let best_collides = g
                    .best_run
                    .is_some_and(|r| quality(r, "continuous_collides") == Some(1.0));
                let held = !best_collides && best_gap.abs() <= SHORT_ENOUGH;
                cases.push(Case {
                    case: format!("{}{}, {}", view_label(v), p.label, g.optimizer),
                    held,
                    evidence: format!(
                        "{colliding} of {n} best paths collide on the continuous curve, \
                         {between} of them between samples the cost sees; worst clearance {}; \
                         best run's gap to the shortest collision-free path {} ({}); \
                         {shorter} of {n} paths shorter than it",
                        worst,
                        pct(best_gap),
                        if best_collides {
                            "it cuts an obstacle"
                        } else {
                            "collision-free"
                        }
                    ),
                    comparison: None,
                    early_p: None,
                    early_p_holm: None,
                });
            }
        }
        if !cases.is_empty() {
            notes.push(format!(
                "a case holds when its best run's path is collision-free on the continuous curve \
                 and within {} of the shortest collision-free path",
                pct(SHORT_ENOUGH)
            ));
        }
    }
    Claim::new(
        "paths",
        "The optimal paths avoid the obstacles and are as short as possible.",
        cases,
        notes,
    )
}

/// The controller laws the tracking claims compare: the stored check's id and its name.
/// The first is the path problem's main check (the scenario's switching law, by default
/// the boundary layer), the second the paper's pure `sgn`.
const LAWS: [(&str, &str); 2] = [
    (robot::downstream::ID, "the boundary layer"),
    (robot::downstream::SGN_ID, "sgn"),
];

/// The stored tracking verdicts of one scenario (problem): per law, the verdict of each
/// optimiser's best path, and which optimiser found the scenario's best path.
struct Tracked<'v> {
    /// The problem's label.
    problem: String,
    /// The optimiser whose best run has the lowest final cost of those with a stored
    /// verdict of the main law.
    best: String,
    /// Per law (as [`LAWS`]): `(optimiser, verdict)` of every best path with a verdict.
    laws: [Vec<(String, &'v optbench_core::Verdict)>; 2],
}

impl<'v> Tracked<'v> {
    /// The verdict of the scenario's best path with law `l`.
    fn best(&self, l: usize) -> Option<&'v optbench_core::Verdict> {
        self.laws[l]
            .iter()
            .find(|(o, _)| *o == self.best)
            .map(|(_, v)| *v)
    }
}

/// The stored tracking of every scenario of the view that has one.
fn tracked<'v>(view: Option<&ViewData<'_>>, validation: &'v ValidationSet) -> Vec<Tracked<'v>> {
    let Some(v) = view else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for p in &v.analysis.problems {
        let laws = LAWS.map(|(id, _)| {
            p.groups
                .iter()
                .filter_map(|g| {
                    let check = validation.downstream_of(v.name, &p.label, &g.optimizer, id)?;
                    match &check.outcome {
                        Outcome::Done(verdict) => Some((g.optimizer.clone(), verdict)),
                        _ => None,
                    }
                })
                .collect::<Vec<_>>()
        });
        let cost = |o: &str| {
            p.groups
                .iter()
                .find(|g| g.optimizer == o)
                .and_then(|g| g.summary)
                .map_or(f64::INFINITY, |s| s.best)
        };
        let best = laws[0]
            .iter()
            .map(|(o, _)| o)
            .min_by(|a, b| cost(a).total_cmp(&cost(b)));
        if let Some(best) = best {
            out.push(Tracked {
                problem: p.label.clone(),
                best: best.clone(),
                laws,
            });
        }
    }
    out
}

/// The metric `name` of `v`, NaN when not measured.
fn metric(v: &optbench_core::Verdict, name: &str) -> f64 {
    v.metric(name).unwrap_or(f64::NAN)
}

/// `metric <= limit`, both read from the verdict (false when either is missing).
fn within(v: &optbench_core::Verdict, name: &str, limit: &str) -> bool {
    metric(v, name) <= metric(v, limit)
}

/// Claim 3 on one verdict: the run settled without diverging, and the settling time and
/// the largest position and orientation errors after settling are within the check's
/// thresholds (stored with the verdict).
fn tracks_precisely(v: &optbench_core::Verdict) -> bool {
    metric(v, "settled") == 1.0
        && metric(v, "diverged") == 0.0
        && within(v, "settling_time", "settling_time_limit")
        && within(v, "max_position_error", "position_error_limit")
        && within(v, "max_orientation_error", "orientation_error_limit")
}

/// Claim 4 on one verdict: no divergence, peak and RMS force within the actuator limits
/// and chattering within the check's limit.
fn forces_feasible(v: &optbench_core::Verdict) -> bool {
    metric(v, "diverged") == 0.0
        && within(v, "peak_force", "force_limit")
        && within(v, "rms_force", "rms_force_limit")
        && within(v, "chattering", "chattering_limit")
}

/// One case per (scenario, law): the scenario's best path judged by `held`, its numbers
/// by `evidence` (given the verdicts of both laws on that path), and how many of the
/// optimisers' best paths hold.
fn law_cases(
    scenarios: &[Tracked<'_>],
    held: fn(&optbench_core::Verdict) -> bool,
    evidence: impl Fn(usize, &optbench_core::Verdict, &Tracked<'_>) -> String,
) -> Vec<Case> {
    let mut cases = Vec::new();
    for t in scenarios {
        for (l, (_, law)) in LAWS.iter().enumerate() {
            let Some(v) = t.best(l) else { continue };
            let all = &t.laws[l];
            let n = all.iter().filter(|(_, v)| held(v)).count();
            cases.push(Case {
                case: format!("{}, with {law}", t.problem),
                held: held(v),
                evidence: format!(
                    "best path ({}): {}; holds on {n} of {} optimisers' best paths",
                    t.best,
                    evidence(l, v, t),
                    all.len()
                ),
                comparison: None,
                early_p: None,
                early_p_holm: None,
            });
        }
    }
    cases
}

/// "Holds only when" of a tracking claim, by law: "with the boundary layer" when it holds
/// in every scenario with one law and in none with the other, else the laws and
/// scenarios where it holds.
fn law_condition(claim: &mut Claim) {
    if claim.verdict != Verdict::HoldsOnlyWhen {
        return;
    }
    let parts: Vec<String> = LAWS
        .iter()
        .filter_map(|(_, law)| {
            let suffix = format!(", with {law}");
            let of: Vec<&Case> = claim
                .cases
                .iter()
                .filter(|c| c.case.ends_with(&suffix))
                .collect();
            let held: Vec<&str> = of
                .iter()
                .filter(|c| c.held)
                .map(|c| c.case.trim_end_matches(&suffix))
                .collect();
            match held.len() {
                0 => None,
                n if n == of.len() => Some(format!("with {law}")),
                _ => Some(format!("with {law} on {}", held.join(", "))),
            }
        })
        .collect();
    claim.condition = Some(parts.join("; "));
}

/// The note that sgn is missing, when no scenario has it.
fn sgn_note(scenarios: &[Tracked<'_>]) -> Option<String> {
    (!scenarios.is_empty() && scenarios.iter().all(|t| t.laws[1].is_empty())).then(|| {
        "the tracking of the paper's pure sgn law is not in this run's stored validation".into()
    })
}

/// A tracking claim over `scenarios`: one case per (scenario, law) judged by `held`, the
/// `note` on what a case is, the note on a missing sgn, the condition by law.
fn law_claim(
    (id, statement): (&'static str, &'static str),
    scenarios: &[Tracked<'_>],
    held: fn(&optbench_core::Verdict) -> bool,
    evidence: impl Fn(usize, &optbench_core::Verdict, &Tracked<'_>) -> String,
    note: &str,
) -> Claim {
    let cases = law_cases(scenarios, held, evidence);
    let mut notes = Vec::new();
    if !cases.is_empty() {
        notes.push(note.to_owned());
    }
    notes.extend(sgn_note(scenarios));
    let mut claim = Claim::new(id, statement, cases, notes);
    law_condition(&mut claim);
    claim
}

fn tracking(scenarios: &[Tracked<'_>]) -> Claim {
    law_claim(
        (
            "tracking",
            "Sliding mode control tracks the optimal paths precisely despite the uncertainties.",
        ),
        scenarios,
        tracks_precisely,
        |_, v, _| {
            format!(
                "largest position error after settling {} m (limit {} m), settling time {} s \
                 (limit {} s), largest orientation error {} rad (limit {} rad)",
                short_or_na(metric(v, "max_position_error")),
                short_or_na(metric(v, "position_error_limit")),
                short_or_na(metric(v, "settling_time")),
                short_or_na(metric(v, "settling_time_limit")),
                short_or_na(metric(v, "max_orientation_error")),
                short_or_na(metric(v, "orientation_error_limit")),
            )
        },
        "a case is the scenario's best path (the lowest final cost of any optimiser's best run) \
         tracked on the true plant with the law named; it holds when the run settles and its \
         settling time and largest errors after settling (which include the stop at the goal) \
         are within the check's thresholds",
    )
}

fn forces(scenarios: &[Tracked<'_>]) -> Claim {
    law_claim(
        (
            "forces",
            "The control forces are feasible for real actuators.",
        ),
        scenarios,
        forces_feasible,
        |l, v, t| {
            let mut text = format!(
                "peak force {} N (actuator limit {} N), RMS force {} N (limit {} N), \
                 chattering {} N/s (limit {} N/s)",
                short_or_na(metric(v, "peak_force")),
                short_or_na(metric(v, "force_limit")),
                short_or_na(metric(v, "rms_force")),
                short_or_na(metric(v, "rms_force_limit")),
                short_or_na(metric(v, "chattering")),
                short_or_na(metric(v, "chattering_limit")),
            );
            if l == 1
                && let Some(layer) = t.best(0)
            {
                text.push_str(&format!(
                    ", {}x the boundary layer's",
                    short_or_na(metric(v, "chattering") / metric(layer, "chattering"))
                ));
            }
            text
        },
        "a case holds when, on the scenario's best path, the peak and RMS leg force are within \
         the actuator limits and the chattering (total variation of the leg forces per second) \
         within the limit of the scenario's `[tracking]` thresholds",
    )
}

/// The report's reading format ([`short`]: 4 significant digits); "n/a" for a missing
/// (NaN) number.
fn short_or_na(x: f64) -> String {
    if x.is_nan() { "n/a".into() } else { short(x) }
}

fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:.3} %", 100.0 * x)
    } else {
        "n/a".into()
    }
}

impl Claims {
    /// The report section "The paper's claims against this run": the verdicts first (a
    /// table, then the best paths of the first view), how they are judged after.
    pub(crate) fn blocks(&self, first_view: &str) -> Vec<Block> {
        let mut d = Doc::for_section(SECTION_ID);
        d.h(2, "The paper's claims against this run");
        d.p(
            "The paper's four claims (PAPER.md section 8), each judged on this run's records and \
             stored validation; how, and every case's numbers, below the figure.",
        );
        let mut t = Table::new(
            "claims",
            &["claim", "verdict", "COA vs GA (final)", "where it holds"],
        );
        for c in &self.claims {
            t.push(vec![
                c.statement.into(),
                Cell::Verdicts(vec![Mark::new(c.verdict.text(), c.verdict.tone())]),
                Cell::Verdicts(c.comparisons()),
                c.condition.clone().unwrap_or_default().into(),
            ]);
        }
        d.table(t);
        d.push(Block::Figure(FigureRef::BestPoints {
            view: first_view.to_owned(),
        }));
        d.p(format!(
            "\"holds\" when every case tested holds, \"holds only when\" names the cases where it \
             does, \"not tested\" when the run holds no data for it. \"Lower\" and \"faster\" need \
             a three-way verdict of \"better\": COA's median beyond the margin below GA's (score \
             (COA - GA) / max(|COA|, |GA|) of the medians' precisions, or of the medians without a \
             known optimum, below -rope) and a two-sided rank-sum test at the report's alpha with \
             A12 > 0.5 (the probability that a COA run ends lower); within the margin the two are \
             \"equivalent\", whatever the p-value; \"worse\" the same the other way, \"undecided\" \
             otherwise. \"Faster\" compares the best-so-far at 10 % of the view's axis. Family \
             and correction: {}.",
            self.family
        ));
        for c in &self.claims {
            d.h(
                3,
                format!("{} {}", c.statement, c.verdict.text().to_uppercase()),
            );
            let mut items: Vec<String> = c
                .cases
                .iter()
                .map(|k| {
                    format!(
                        "{}: {} ({})",
                        k.case,
                        if k.held { "holds" } else { "does not hold" },
                        k.evidence
                    )
                })
                .collect();
            items.extend(c.notes.iter().cloned());
            if items.is_empty() {
                items.push("no data in this run".into());
            }
            d.list(items);
        }
        d.into_blocks()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdict_of_counts() {
        assert_eq!(Verdict::of(0, 0), Verdict::NotTested);
        assert_eq!(Verdict::of(3, 3), Verdict::Holds);
        assert_eq!(Verdict::of(0, 3), Verdict::DoesNotHold);
        assert_eq!(Verdict::of(1, 3), Verdict::HoldsOnlyWhen);
    }

    /// A tracking verdict with the default thresholds' limits and the given numbers.
    fn verdict(numbers: &[(&str, f64)]) -> optbench_core::Verdict {
        let limits = [
            ("settling_time_limit", 1.0),
            ("position_error_limit", 1e-4),
            ("orientation_error_limit", 1e-3),
            ("force_limit", 20.0),
            ("rms_force_limit", 15.0),
            ("chattering_limit", 1000.0),
        ];
        optbench_core::Verdict {
            // The first of a name counts: `numbers` override the flags.
            metrics: numbers
                .iter()
                .chain(&[("settled", 1.0), ("diverged", 0.0)])
                .chain(&limits)
                .map(|&(n, v)| optbench_core::Measure::new(n, v))
                .collect(),
            ..Default::default()
        }
    }

    /// The boundary layer's numbers on scenario 1's straight path (README), and the
    /// paper's sgn with a 39 N peak and 5e4 N/s of chattering.
    const LAYER: [(&str, f64); 6] = [
        ("settling_time", 0.338),
        ("max_position_error", 7.2e-5),
        ("max_orientation_error", 7.9e-4),
        ("peak_force", 14.4),
        ("rms_force", 4.9),
        ("chattering", 6.1),
    ];
    const SIGN: [(&str, f64); 6] = [
        ("settling_time", 0.2),
        ("max_position_error", 2e-5),
        ("max_orientation_error", 1e-4),
        ("peak_force", 39.0),
        ("rms_force", 12.0),
        ("chattering", 5e4),
    ];

    fn scenarios<'v>(
        layer: &'v optbench_core::Verdict,
        sign: &'v optbench_core::Verdict,
    ) -> Vec<Tracked<'v>> {
        ["path@s1", "path@s2"]
            .map(|p| Tracked {
                problem: p.into(),
                best: "coa".into(),
                laws: [vec![("coa".into(), layer)], vec![("coa".into(), sign)]],
            })
            .into()
    }

    #[test]
    fn the_sgn_numbers_decide_the_tracking_and_force_verdicts() {
        let layer = verdict(&LAYER);
        let sign = verdict(&SIGN);
        let f = forces(&scenarios(&layer, &sign));
        assert_eq!(f.verdict, Verdict::HoldsOnlyWhen);
        assert_eq!(f.condition.as_deref(), Some("with the boundary layer"));
        assert_eq!(f.cases.len(), 4);
        assert_eq!(f.cases[1].case, "path@s1, with sgn");
        // 5e4 / 6.1 = 8197: the ratio is in the sgn case's numbers.
        assert!(f.cases[1].evidence.contains("8197x"), "{:?}", f.cases[1]);
        assert!(f.notes.iter().all(|n| !n.contains("not in this run")));
        assert_eq!(tracking(&scenarios(&layer, &sign)).verdict, Verdict::Holds);
        // Bring sgn's forces within the limits: now claim 4 holds with both laws.
        let tame = verdict(&[
            ("peak_force", 19.0),
            ("rms_force", 14.0),
            ("chattering", 900.0),
        ]);
        assert_eq!(forces(&scenarios(&layer, &tame)).verdict, Verdict::Holds);
        // sgn's error after settling above the 0.1 mm limit: claim 3 holds only with the
        // layer; the layer's above it too: it does not hold.
        let off = |e: f64| {
            verdict(&[
                ("settling_time", 0.2),
                ("max_position_error", e),
                ("max_orientation_error", 1e-4),
            ])
        };
        let (worse, far) = (off(1.1e-4), off(1.0));
        let t = tracking(&scenarios(&layer, &worse));
        assert_eq!(t.verdict, Verdict::HoldsOnlyWhen);
        assert_eq!(t.condition.as_deref(), Some("with the boundary layer"));
        assert_eq!(
            tracking(&scenarios(&far, &worse)).verdict,
            Verdict::DoesNotHold
        );
        // In one scenario only: the condition names it.
        let mut mixed = scenarios(&layer, &sign);
        mixed[1].laws[1][0].1 = &worse;
        let t = tracking(&mixed);
        assert_eq!(
            t.condition.as_deref(),
            Some("with the boundary layer; with sgn on path@s1")
        );
        // A run that never settled has no settling time: it does not track.
        let unsettled = verdict(&[("settled", 0.0)]);
        assert!(!tracks_precisely(&unsettled));
    }

    #[test]
    fn without_sgn_the_claims_say_so() {
        let layer = verdict(&LAYER);
        let only = vec![Tracked {
            problem: "path@s1".into(),
            best: "coa".into(),
            laws: [vec![("coa".into(), &layer)], vec![]],
        }];
        let t = tracking(&only);
        assert_eq!(t.verdict, Verdict::Holds);
        assert_eq!(t.cases.len(), 1);
        assert!(
            t.notes
                .iter()
                .any(|n| n.contains("not in this run's stored validation"))
        );
        assert_eq!(tracking(&[]).verdict, Verdict::NotTested);
    }

    #[test]
    fn ids_ignore_presets_and_parameters() {
        assert_eq!(id_of("coa@paper"), "coa");
        assert_eq!(id_of("ga?pop=10"), "ga");
        assert_eq!(id_of("cmaes"), "cmaes");
    }
}
