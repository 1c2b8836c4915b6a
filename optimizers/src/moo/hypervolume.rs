//! The exact hypervolume contribution of each point of a two-objective front: what
//! SMS-EMOA removes the least of.

/// The contribution of each point of `front` (pairs of minimised objectives, mutually
/// non-dominated, duplicates allowed) to the hypervolume the front dominates within the
/// reference point `reference`: the area that point alone dominates,
/// `HV(front) - HV(front without it)`, in `out` (in the order of `front`). A point that
/// does not dominate the reference strictly in both objectives contributes 0, and so do
/// duplicated points (removing one of them loses nothing), as moocore's
/// `hv_contributions` computes them.
///
/// Sorted by the first objective, the front's second objective decreases, and a point's
/// exclusive area is the rectangle between it, the next point's first objective and the
/// previous point's second objective (the reference at the ends).
///
/// ```
/// use optbench_optimizers::moo::hypervolume::contributions;
/// let mut out = Vec::new();
/// contributions(&[[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]], [4.0, 4.0], &mut out);
/// assert_eq!(out, [1.0, 1.0, 1.0]);
/// contributions(&[[2.0, 2.0], [2.0, 2.0], [5.0, 0.0]], [4.0, 4.0], &mut out);
/// assert_eq!(out, [0.0, 0.0, 0.0]);
/// ```
pub fn contributions(front: &[[f64; 2]], reference: [f64; 2], out: &mut Vec<f64>) {
    out.clear();
    out.resize(front.len(), 0.0);
    let mut inside: Vec<usize> = (0..front.len())
        .filter(|&i| front[i][0] < reference[0] && front[i][1] < reference[1])
        .collect();
    inside.sort_by(|&a, &b| {
        front[a][0]
            .total_cmp(&front[b][0])
            .then(front[a][1].total_cmp(&front[b][1]))
    });
    for (r, &i) in inside.iter().enumerate() {
        let next = inside.get(r + 1).map_or(reference[0], |&j| front[j][0]);
        let prev = if r == 0 {
            reference[1]
        } else {
            front[inside[r - 1]][1]
        };
        out[i] = (next - front[i][0]) * (prev - front[i][1]);
    }
}
