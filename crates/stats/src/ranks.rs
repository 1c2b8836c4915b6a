//! Ranks with ties.

/// 1-based ranks of `values` in ascending order, ties sharing the mean of the ranks they
/// span ("mid-ranks"). Values are compared with [`f64::total_cmp`], so `+inf` ranks last.
///
/// ```
/// assert_eq!(optbench_stats::mid_ranks(&[3.0, 1.0, 3.0, 2.0]), [3.5, 1.0, 3.5, 2.0]);
/// ```
pub fn mid_ranks(values: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut ranks = vec![0.0; values.len()];
    let mut start = 0;
    while start < order.len() {
        let mut end = start + 1;
        while end < order.len() && values[order[end]] == values[order[start]] {
            end += 1;
        }
        // Positions start..end hold ranks start+1..=end; their mean:
        let rank = (start + 1 + end) as f64 / 2.0;
        for &i in &order[start..end] {
            ranks[i] = rank;
        }
        start = end;
    }
    ranks
}

/// The sizes of the groups of equal values (groups of one included), in ascending order
/// of the value.
///
/// ```
/// assert_eq!(optbench_stats::tie_sizes(&[2.0, 1.0, 2.0, 2.0]), [1, 3]);
/// ```
pub fn tie_sizes(values: &[f64]) -> Vec<usize> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mut sizes = Vec::new();
    let mut start = 0;
    while start < sorted.len() {
        let end = start
            + sorted[start..]
                .iter()
                .take_while(|&&v| v == sorted[start])
                .count();
        sizes.push(end - start);
        start = end;
    }
    sizes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn infinities_rank_last_and_tie() {
        let r = mid_ranks(&[f64::INFINITY, 0.5, f64::INFINITY]);
        assert_eq!(r, [2.5, 1.0, 2.5]);
        assert_eq!(tie_sizes(&[f64::INFINITY, 0.5, f64::INFINITY]), [1, 2]);
        assert!(mid_ranks(&[]).is_empty());
    }
}
