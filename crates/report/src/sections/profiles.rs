//! Performance profiles (Dolan and Moré 2002) and data profiles (Moré and Wild 2009)
//! across problems.

use super::Doc;
use crate::charts::{ChartSpec, Line};
use crate::doc::Table;
use crate::model::ViewModel;
use crate::text::short;
use optbench_stats::Profile;

/// The section.
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    let Some(p) = &v.profiles else {
        return;
    };
    d.h(2, "Performance and data profiles");
    d.p(format!(
        "Over the {} problems on which every optimiser has finished runs ({}). A run solves a problem once \
         its best value passes Moré and Wild's (2009) test f <= f_L + tau (f_0 - f_L), with tau = {} (the \
         `[report]` key `profile_tau`), f_L the best value any run found on the problem and f_0 the \
         run's first value; its cost is the evaluations until then. The cost of an optimiser on a \
         problem is the median over its runs (infinite when the median run never passes). The \
         performance profile (Dolan and Moré 2002) is the fraction of problems an optimiser solves \
         within a factor r of the cheapest; the data profile the fraction it solves within kappa \
         simplex gradients (kappa (n + 1) evaluations for n variables).",
        p.problems.len(),
        super::problem_list(&p.problems),
        short(p.tau),
    ));
    // The cost of every (problem, optimiser); a suite's thousands are in summary.json.
    if v.aggregate.is_none() {
        let mut headers = vec!["problem", "dim"];
        headers.extend(p.optimizers.iter().map(String::as_str));
        let mut t = Table::new("profile_costs", &headers);
        for ((name, dim), row) in p.problems.iter().zip(&p.dims).zip(&p.costs) {
            let mut cells = vec![name.as_str().into(), (*dim).into()];
            cells.extend(row.iter().map(|&c| c.into()));
            t.push(cells);
        }
        d.table(t);
    }
    for (name, x, values) in [
        ("performance_profile", "ratio r", &p.performance_at),
        ("data_profile", "kappa", &p.data_at),
    ] {
        let mut headers = vec![x];
        headers.extend(p.optimizers.iter().map(String::as_str));
        let mut t = Table::new(name, &headers);
        for (at, row) in values {
            let mut cells = vec![(*at).into()];
            cells.extend(row.iter().map(|&c| c.into()));
            t.push(cells);
        }
        d.table(t);
    }
    chart(
        d,
        "performance_profile",
        "Performance profile",
        "performance ratio r",
        &p.performance,
        &p.optimizers,
        1.0,
    );
    chart(
        d,
        "data_profile",
        "Data profile",
        "simplex gradients kappa",
        &p.data,
        &p.optimizers,
        0.0,
    );
}

/// A profile as step lines from `start` to a little past its last breakpoint.
fn chart(
    d: &mut Doc,
    stem: &str,
    title: &str,
    x_label: &str,
    profile: &Profile,
    names: &[String],
    start: f64,
) {
    let end = profile
        .steps
        .iter()
        .flat_map(|s| s.iter().map(|p| p.0))
        .filter(|x| x.is_finite())
        .fold(start + 1.0, f64::max)
        * 1.1;
    let data = names
        .iter()
        .zip(&profile.steps)
        .map(|(name, steps)| {
            let mut points = vec![(start, 0.0)];
            let mut last = 0.0;
            for &(x, f) in steps {
                points.push((x, last));
                points.push((x, f));
                last = f;
            }
            points.push((end, last));
            Line {
                label: name.clone(),
                points,
                marker: None,
            }
        })
        .collect();
    d.chart(
        stem,
        title.to_owned(),
        ChartSpec::Lines {
            title: title.to_owned(),
            x_label: x_label.to_owned(),
            y_label: "fraction of problems".to_owned(),
            log_y: Some(false),
            data,
        },
    );
}
