//! The critical-difference diagram of Demšar (2006, section 3.2.4), with the bars given
//! explicitly: Nemenyi's cliques ([`nemenyi_groups`]) or the groups of pairwise
//! signed-rank tests (`PairwiseSignedRank::groups`), so one chart draws both.

use super::{ChartError, ChartResult, FONT, svg};
use crate::text::short;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Groups of methods whose average ranks all lie within `cd` of each other (maximal runs
/// of consecutive methods in rank order), as index ranges into `sorted` ranks.
pub(crate) fn cliques(sorted: &[f64], cd: f64) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for i in 0..sorted.len() {
        let j = (i..sorted.len())
            .take_while(|&j| sorted[j] - sorted[i] < cd)
            .last()
            .unwrap_or(i);
        if j > i && out.last().is_none_or(|&(_, pj)| j > pj) {
            out.push((i, j));
        }
    }
    out
}

/// Nemenyi's groups of methods by index into `ranks`, each best first: [`cliques`] of the
/// ranks sorted, mapped back to the methods.
pub(crate) fn nemenyi_groups(ranks: &[f64], cd: f64) -> Vec<Vec<usize>> {
    let mut order: Vec<usize> = (0..ranks.len()).collect();
    order.sort_by(|&a, &b| ranks[a].total_cmp(&ranks[b]));
    let sorted: Vec<f64> = order.iter().map(|&i| ranks[i]).collect();
    cliques(&sorted, cd)
        .into_iter()
        .map(|(i, j)| order[i..=j].to_vec())
        .collect()
}

/// The CD diagram: the axis of average ranks with the best (rank 1) on the right, each
/// method's rank marked and labelled, the critical difference (if any) drawn above the
/// axis, and thick bars joining each group of `bars` (method indices), from its best
/// to its worst rank: methods that do not differ significantly.
pub(crate) fn cd_diagram(
    title: &str,
    names: &[String],
    ranks: &[f64],
    cd: Option<f64>,
    bars: &[Vec<usize>],
) -> ChartResult {
    let k = ranks.len();
    if k < 2 || names.len() != k {
        return Err(ChartError::NoData(
            "a CD diagram needs at least 2 methods".into(),
        ));
    }
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| ranks[a].total_cmp(&ranks[b]));
    let groups: Vec<(f64, f64)> = bars
        .iter()
        .filter_map(|g| {
            let r: Vec<f64> = g.iter().filter_map(|&m| ranks.get(m).copied()).collect();
            let lo = r.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = r.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (r.len() >= 2).then_some((lo, hi))
        })
        .collect();
    let (left, right, axis_y) = (220i32, 640i32, 70i32);
    let half = k.div_ceil(2);
    let bars_y = axis_y + 16;
    let rows_y = bars_y + 8 * groups.len() as i32 + 18;
    let height = (rows_y + 24 * half as i32 + 20) as u32;
    let pos =
        |r: f64| right - ((r - 1.0) / (k as f64 - 1.0) * f64::from(right - left)).round() as i32;
    let black = ShapeStyle::from(&BLACK).stroke_width(1);
    let font = |size: u32| TextStyle::from((FONT, size).into_font());
    svg((860, height), |r| {
        {
            r.draw(&Text::new(
                title.to_owned(),
                (430, 8),
                font(16).pos(Pos::new(HPos::Center, VPos::Top)),
            ))
            .map_err(super::err)?;
            r.draw(&PathElement::new(
                vec![(left, axis_y), (right, axis_y)],
                black,
            ))
            .map_err(super::err)?;
            for t in 1..=k {
                let x = pos(t as f64);
                r.draw(&PathElement::new(vec![(x, axis_y - 6), (x, axis_y)], black))
                    .map_err(super::err)?;
                r.draw(&Text::new(
                    t.to_string(),
                    (x, axis_y - 8),
                    font(12).pos(Pos::new(HPos::Center, VPos::Bottom)),
                ))
                .map_err(super::err)?;
            }
            if let Some(cd) = cd {
                let (x0, x1) = (pos(k as f64), pos(k as f64 - cd));
                let y = axis_y - 34;
                r.draw(&PathElement::new(
                    vec![(x0, y), (x1, y)],
                    black.stroke_width(2),
                ))
                .map_err(super::err)?;
                for x in [x0, x1] {
                    r.draw(&PathElement::new(vec![(x, y - 4), (x, y + 4)], black))
                        .map_err(super::err)?;
                }
                r.draw(&Text::new(
                    format!("CD = {}", short(cd)),
                    (x1 + 8, y),
                    font(12).pos(Pos::new(HPos::Left, VPos::Center)),
                ))
                .map_err(super::err)?;
            }
            for (g, &(lo, hi)) in groups.iter().enumerate() {
                let y = bars_y + 8 * g as i32;
                r.draw(&PathElement::new(
                    vec![(pos(lo) + 3, y), (pos(hi) - 3, y)],
                    black.stroke_width(4),
                ))
                .map_err(super::err)?;
            }
            // Better half on the right, worse half on the left, nearest the axis first.
            for (slot, &m) in order.iter().enumerate() {
                let x = pos(ranks[m]);
                let (row, on_right) = if slot < half {
                    (slot, true)
                } else {
                    (k - 1 - slot, false)
                };
                let y = rows_y + 24 * row as i32;
                let end = if on_right { right + 20 } else { left - 20 };
                r.draw(&PathElement::new(
                    vec![(x, axis_y), (x, y), (end, y)],
                    black,
                ))
                .map_err(super::err)?;
                let label = format!("{} ({})", names[m], short(ranks[m]));
                let (tx, h) = if on_right {
                    (end + 6, HPos::Left)
                } else {
                    (end - 6, HPos::Right)
                };
                r.draw(&Text::new(
                    label,
                    (tx, y),
                    font(13).pos(Pos::new(h, VPos::Center)),
                ))
                .map_err(super::err)?;
            }
            Ok(())
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cliques_of_demsar_figure_1() {
        // Demšar (2006) Fig. 1(a), at p = 0.10 (CD = 1.12): ranks sorted 1.964 (C4.5+m+cf),
        // 2.000 (C4.5+m), 2.893 (C4.5+cf), 3.143 (C4.5). Two groups are connected:
        // {C4.5+m+cf, C4.5+m, C4.5+cf} and {C4.5+cf, C4.5}.
        let sorted = [1.964, 2.000, 2.893, 3.143];
        assert_eq!(cliques(&sorted, 1.12), [(0, 2), (2, 3)]);
        // At CD = 1.25 everything is one group; with a tiny CD, none.
        assert_eq!(cliques(&sorted, 1.25), [(0, 3)]);
        assert!(cliques(&sorted, 0.01).is_empty());
        // Back to method indices, best first.
        assert_eq!(
            nemenyi_groups(&[3.143, 2.893, 2.0, 1.964], 1.12),
            [vec![3, 2, 1], vec![1, 0]]
        );
    }
}
