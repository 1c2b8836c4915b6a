//! Holm's step-down correction for multiple comparisons.

/// Holm-adjusted p-values (Holm 1979), in the order of `p`.
///
/// With the m p-values sorted ascending, `p_(1) <= ... <= p_(m)`, the adjusted value of
/// the i-th is `max_{j <= i} min(1, (m - j + 1) p_(j))`; rejecting every hypothesis whose
/// adjusted value is below alpha controls the family-wise error rate at alpha (as R's
/// `p.adjust(method = "holm")`).
///
/// ```
/// let adj = optbench_stats::holm(&[0.01, 0.04, 0.03, 0.005]);
/// assert_eq!(adj, [0.03, 0.06, 0.06, 0.02]);
/// ```
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut adjusted = vec![0.0; m];
    let mut running = 0.0f64;
    for (j, &i) in order.iter().enumerate() {
        running = running.max(((m - j) as f64 * p[i]).min(1.0));
        adjusted[i] = running;
    }
    adjusted
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn worked_example_and_edges() {
        // The worked example of the Holm-Bonferroni method (four hypotheses at alpha 0.05:
        // p = 0.01, 0.04, 0.03, 0.005; Holm rejects H1 and H4 only): sorted 0.005 * 4 = 0.02,
        // 0.01 * 3 = 0.03, 0.03 * 2 = 0.06, 0.04 * 1 = 0.04 -> max(0.06, 0.04) = 0.06.
        let adj = holm(&[0.01, 0.04, 0.03, 0.005]);
        for (a, e) in adj.iter().zip([0.03, 0.06, 0.06, 0.02]) {
            assert_relative_eq!(*a, e, max_relative = 1e-12);
        }
        let rejected: Vec<bool> = adj.iter().map(|&a| a < 0.05).collect();
        assert_eq!(rejected, [true, false, false, true]);
        // Capped at 1, and a single test is left unchanged.
        assert_eq!(holm(&[0.6, 0.7]), [1.0, 1.0]);
        assert_eq!(holm(&[0.2]), [0.2]);
        assert!(holm(&[]).is_empty());
    }
}
