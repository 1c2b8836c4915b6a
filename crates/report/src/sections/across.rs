//! Across problems: the Friedman test with Nemenyi's mean-rank post-hoc test and its
//! critical-difference diagram; pairwise Wilcoxon signed-rank tests with Holm's
//! correction and their CD-style diagram; Bayesian signed-rank tests with a rope and
//! their simplex plots.

use super::Doc;
use crate::charts::ChartSpec;
use crate::doc::Table;
use crate::model::{RankingModel, ViewModel};
use crate::text::short;
use optbench_stats::{PermutationMethod, SignedRankMethod};

/// The section.
pub(crate) fn section(d: &mut Doc, v: &ViewModel, alpha: f64) {
    d.h(2, "Across problems");
    let Some(r) = &v.ranking else {
        d.p(
            "The Friedman test needs at least two problems on which every optimiser has finished runs, and \
             at least two optimisers; this experiment has fewer.",
        );
        return;
    };
    design(d, r, alpha);
    friedman(d, r, alpha);
    signed_rank(d, r, alpha);
    bayes(d, r);
}

/// What the number of problems can support, said before any across-problem number.
fn design(d: &mut Doc, r: &RankingModel, alpha: f64) {
    let n = r.problems.len();
    let g = &r.design;
    let mut text = format!(
        "**Design: {n} problems.** The smallest p these tests can produce here: Friedman {} (with {} \
         optimisers), a signed-rank pair {}; the prior holds {} of the Bayesian posterior's weight (0.5 \
         / (0.5 + {n})). Both across-problem tests take the same score: {}; its margin is the rope = {} \
         (`[report] rope`).",
        short(g.friedman_p_min),
        r.optimizers.len(),
        short(g.signed_rank_p_min),
        short(g.prior_share),
        r.score,
        short(r.rope),
    );
    if !g.supports_pairwise {
        text.push_str(&format!(
            " **With {n} problems no signed-rank pair can reach alpha = {alpha}**: the pairwise verdicts \
             below are \"undecided\" by design, and Bayesian probabilities near 1 are largely the prior's."
        ));
    }
    text.push_str(
        " The problems are a sample of problems only if they were drawn as one: scenarios or instances \
         of one problem are not.",
    );
    d.p(text);
}

fn friedman(d: &mut Doc, r: &RankingModel, alpha: f64) {
    let f = &r.friedman;
    d.h(3, "Friedman test and Nemenyi's mean-rank post-hoc test");
    d.p(format!(
        "Friedman test on the median final value of each optimiser (ranked within each problem, so \
         no offset of a problem's values moves it) on the {} problems where all {} optimisers have finished runs ({}): **permutation p = \
         {}** ({}; the smallest p this design can produce is {}); asymptotically chi2_F = {} with the tie \
         correction (p = {}), Iman-Davenport F_F = {} (p = {}), both floored at that smallest p. \
         Average ranks (1 = best) below; the CD diagram joins optimisers whose average ranks differ by \
         less than the Nemenyi critical difference CD = {} at alpha = {alpha} (Demšar 2006). Nemenyi's is a \
         mean-rank post-hoc test: whether A beats B depends on the other optimisers in the pool \
         (Benavoli, Corani and Mangili, JMLR 2016); the pairwise signed-rank tests below do not.",
        f.n,
        f.k,
        super::problem_list(&r.problems),
        short(f.permutation.p),
        match f.permutation.method {
            PermutationMethod::Exact => "exact, every arrangement of the ranks counted".to_owned(),
            PermutationMethod::MonteCarlo => format!(
                "seeded Monte Carlo, {} draws, standard error {}",
                f.permutation.draws,
                short(f.permutation.se)
            ),
        },
        short(f.permutation.p_min),
        short(f.chi2),
        short(f.p_chi2),
        short(f.iman_davenport),
        if f.p_iman_davenport.is_nan() {
            "undefined: every problem ranks them alike".to_owned()
        } else {
            short(f.p_iman_davenport)
        },
        r.nemenyi_cd.map_or_else(|| "n/a".to_owned(), short),
    ));
    let mut t = Table::new("ranks", &["optimizer", "average rank"]);
    for (o, rank) in r.optimizers.iter().zip(&f.mean_ranks) {
        t.push(vec![o.as_str().into(), (*rank).into()]);
    }
    d.table(t);
    d.chart(
        "cd",
        "Critical-difference diagram of the average ranks (Nemenyi)".into(),
        ChartSpec::Cd {
            title: "Critical difference (Nemenyi)".into(),
            names: r.optimizers.clone(),
            ranks: f.mean_ranks.clone(),
            cd: r.nemenyi_cd,
            bars: r.nemenyi_groups.clone(),
        },
    );
}

fn method_name(m: Option<SignedRankMethod>) -> &'static str {
    match m {
        Some(SignedRankMethod::Exact) => "exact",
        Some(SignedRankMethod::Permutation) => "permutation",
        Some(SignedRankMethod::Normal) => "normal",
        None => "none",
    }
}

fn signed_rank(d: &mut Doc, r: &RankingModel, alpha: f64) {
    let Some(s) = &r.signed_rank else {
        return;
    };
    d.h(3, "Pairwise Wilcoxon signed-rank tests");
    let mut used: Vec<&str> = s.pairs.iter().map(|p| method_name(p.method)).collect();
    used.sort_unstable();
    used.dedup();
    d.p(format!(
        "Every pair of optimisers compared by the Wilcoxon signed-rank test over the same {} problems, \
         paired by problem, on the score above (Benavoli, Corani and Mangili 2016): \
         W+ sums the ranks of the problems where the first is higher (worse), W- where it is lower, W = \
         min(W+, W-); problems where both medians are equal are dropped. The effect is the median score; \
         the verdict (of the first) is equivalent when |effect| <= rope, better or worse when beyond it \
         and p (Holm) < alpha that way, else undecided. Family and correction: {}. p is two-sided, chosen as SciPy's \
         `wilcoxon` does by default (exact without ties or zeros up to 50 problems; the exact sign-flip \
         distribution with them up to 13; else the normal approximation with the tie correction): here \
         {}. The diagram below joins optimisers (by average \
         rank) no pair of which differs at alpha = {alpha} after Holm's correction.",
        r.problems.len(),
        super::family_text(&s.family, "this view across problems"),
        used.join(", "),
    ));
    let mut t = Table::new(
        "signed_rank",
        &[
            "first", "second", "W+", "W-", "W", "n", "zeros", "p", "p (Holm)", "method", "why",
            "lower", "effect", "verdict",
        ],
    );
    for p in &s.pairs {
        t.push(vec![
            p.first.as_str().into(),
            p.second.as_str().into(),
            p.w_plus.into(),
            p.w_minus.into(),
            p.w.into(),
            p.n.into(),
            p.zeros.into(),
            p.p.into(),
            p.p_holm.into(),
            method_name(p.method).into(),
            p.why.as_str().into(),
            if p.method.is_none() {
                "tie"
            } else if p.first_lower {
                p.first.as_str()
            } else {
                p.second.as_str()
            }
            .into(),
            p.effect.into(),
            p.verdict.into(),
        ]);
    }
    d.table(t);
    d.chart(
        "cd_signed_rank",
        "Average ranks; bars join optimisers no pair of which differs (signed-rank, Holm)".into(),
        ChartSpec::Cd {
            title: "Pairwise signed-rank tests (Holm)".into(),
            names: r.optimizers.clone(),
            ranks: s.mean_ranks.clone(),
            cd: None,
            bars: s.groups.clone(),
        },
    );
}

fn bayes(d: &mut Doc, r: &RankingModel) {
    let Some(first) = r.bayes.first() else {
        if r.problems.len() > crate::analysis::BAYES_MAX_PROBLEMS {
            d.h(3, "Bayesian signed-rank tests");
            d.p(format!(
                "Not computed: {} problems; the Monte Carlo sampler's cost grows with the square of the \
                 problems, and the report computes it up to {}.",
                r.problems.len(),
                crate::analysis::BAYES_MAX_PROBLEMS
            ));
        }
        return;
    };
    d.h(3, "Bayesian signed-rank tests");
    d.p(format!(
        "The Bayesian signed-rank test (Benavoli et al. 2017, as baycomp's `SignedRankTest`, prior \
         strength 0.5) of every pair over the same problems, on the score above (0 when equal, ±1 when \
         one is infinite), so problems of different scales and offsets weigh alike; the pair is \
         practically equivalent where |score| <= rope = {} (the `[report]` key `rope`). The verdict \
         (of the first) is the outcome with posterior probability >= 0.95, else undecided. P(first better), \
         P(equivalent) and P(second better) are the shares of {} Monte Carlo samples of the posterior in \
         which that outcome is the most probable; the sampler's seed is the stable hash of the two labels, \
         so the numbers are the same on every rendering. Each simplex plot shows the first 1000 samples.",
        short(first.rope),
        first.samples,
    ));
    let mut t = Table::new(
        "bayes_signed_rank",
        &[
            "first",
            "second",
            "P(first better)",
            "P(equivalent)",
            "P(second better)",
            "rope",
            "samples",
            "seed",
            "verdict",
        ],
    );
    for b in &r.bayes {
        t.push(vec![
            b.first.as_str().into(),
            b.second.as_str().into(),
            b.p_first_better.into(),
            b.p_equivalent.into(),
            b.p_second_better.into(),
            b.rope.into(),
            b.samples.into(),
            format!("{:016x}", b.seed).into(),
            b.verdict.into(),
        ]);
    }
    d.table(t);
    for b in &r.bayes {
        d.chart(
            &format!("bayes_{}_{}", b.first, b.second),
            format!("Posterior samples: {} vs {}", b.first, b.second),
            ChartSpec::Simplex {
                title: format!("{} vs {}", b.first, b.second),
                labels: [
                    format!("{} better", b.first),
                    "equivalent".to_owned(),
                    format!("{} better", b.second),
                ],
                points: b.points.clone(),
            },
        );
    }
}
