//! Across problems: the Friedman test, Iman-Davenport, average ranks and the
//! critical-difference diagram.

use super::{Doc, code};
use crate::charts::ChartSpec;
use crate::doc::Table;
use crate::model::ViewModel;
use crate::text::short;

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
    let f = &r.friedman;
    d.p(format!(
        "Friedman test on the median final value of each optimiser on the {} problems where all {} \
         optimisers have finished runs ({}): chi2_F = {} with the tie correction (p = {}); Iman-Davenport F_F = {} (p = {}). \
         Average ranks (1 = best) below; the CD diagram joins optimisers whose average ranks differ by \
         less than the Nemenyi critical difference CD = {} at alpha = {alpha} (Demšar 2006), i.e. that the \
         data cannot tell apart.",
        f.n,
        f.k,
        r.problems.iter().map(|p| code(p)).collect::<Vec<_>>().join(", "),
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
        "Critical-difference diagram of the average ranks".into(),
        ChartSpec::Cd {
            title: "Critical difference (Nemenyi)".into(),
            names: r.optimizers.clone(),
            ranks: f.mean_ranks.clone(),
            cd: r.nemenyi_cd,
        },
    );
}
