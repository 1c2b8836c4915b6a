//! bbob-largescale's permuted block-diagonal rotations: the block sizes, the block
//! rotations and the truncated uniform swap permutations, as COCO draws them
//! (`transform_vars_blockrotation_helpers.c`, `transform_vars_permutation_helpers.c`).

use super::random;

/// The largest block of a block rotation (`MAX_BLOCK_SIZE_ABSOLUTE`).
pub(super) const MAX_BLOCK: usize = 40;

/// COCO's block sizes in dimension `dim` (`coco_get_block_sizes`): blocks of
/// `min(dim, 40)`, the last one holding the rest.
///
/// ```
/// use optbench_problems::bbob::block_sizes;
/// assert_eq!(block_sizes(20), [20]);
/// assert_eq!(block_sizes(100), [40, 40, 20]);
/// ```
pub fn block_sizes(dim: usize) -> Vec<usize> {
    let size = dim.clamp(1, MAX_BLOCK);
    let count = dim.div_ceil(size);
    let mut out = vec![size; count];
    if let Some(last) = out.last_mut() {
        *last = dim - (count - 1) * size;
    }
    out
}

/// A block-diagonal rotation (`coco_compute_blockrotation`): block `k` is COCO's random
/// rotation of its size drawn from `seed + 1000000 k`.
///
/// ```
/// use optbench_problems::bbob::{BlockRotation, random};
/// let b = BlockRotation::new(50, 7);
/// let mut y = vec![0.0; 50];
/// let mut x = vec![0.0; 50];
/// x[45] = 1.0; // in the second block, of 10: its column 5
/// b.apply(&x, &mut y);
/// assert!(y[..40].iter().all(|&v| v == 0.0));
/// assert_eq!(y[42], random::rotation(10, 1_000_007).get(2, 5));
/// ```
#[derive(Debug, Clone)]
pub struct BlockRotation {
    /// Per row: the index of its first non-zero column and its number of entries.
    rows: Vec<(usize, usize)>,
    /// The non-zero entries, row by row.
    data: Vec<f64>,
}

impl BlockRotation {
    /// The block rotation of dimension `dim` with blocks [`block_sizes`]`(dim)`.
    pub fn new(dim: usize, seed: i64) -> Self {
        let mut rows = Vec::with_capacity(dim);
        let mut data = Vec::new();
        let mut first = 0;
        for (k, &size) in block_sizes(dim).iter().enumerate() {
            let block = random::rotation(size, seed + 1_000_000 * k as i64);
            for row in block.rows() {
                rows.push((first, size));
                data.extend_from_slice(row);
            }
            first += size;
        }
        BlockRotation { rows, data }
    }

    /// `out_i = sum_j B_ij x_j` over the row's block, summed from 0 in order
    /// (`transform_vars_blockrotation_apply`).
    pub fn apply(&self, x: &[f64], out: &mut [f64]) {
        let mut at = 0;
        for (o, &(first, size)) in out.iter_mut().zip(&self.rows) {
            let mut sum = 0.0;
            for (b, v) in self.data[at..at + size].iter().zip(&x[first..first + size]) {
                sum += b * v;
            }
            *o = sum;
            at += size;
        }
    }

    /// The column sums `sum_i B_ij`, summed from 0 over the rows of the block in order.
    pub(super) fn column_sums(&self) -> Vec<f64> {
        let mut out = vec![0.0; self.rows.len()];
        let mut at = 0;
        for &(first, size) in &self.rows {
            for (o, b) in out[first..first + size]
                .iter_mut()
                .zip(&self.data[at..at + size])
            {
                *o += b;
            }
            at += size;
        }
        out
    }
}

/// COCO's truncated uniform swap permutation (`coco_compute_truncated_uniform_swap_permutation`
/// with bbob-largescale's `dim` swaps within `dim / 3`): the identity up to `dim = 40`;
/// beyond, the coordinates are visited in the order of `uniform(dim, seed)`, and swap `s`
/// exchanges the visited one with another within `dim / 3` of it, drawn from
/// `uniform(1, seed + 1000 (1 + s))`.
///
/// ```
/// use optbench_problems::bbob::swap_permutation;
/// assert_eq!(swap_permutation(5, 1), [0, 1, 2, 3, 4]);
/// let mut p = swap_permutation(80, 1_000_001);
/// assert_ne!(p, (0..80).collect::<Vec<_>>());
/// p.sort_unstable();
/// assert_eq!(p, (0..80).collect::<Vec<_>>());
/// ```
pub fn swap_permutation(dim: usize, seed: i64) -> Vec<usize> {
    let mut p: Vec<usize> = (0..dim).collect();
    if dim <= MAX_BLOCK {
        return p;
    }
    let range = dim / 3;
    let order = random::argsort(&random::uniform(dim, seed));
    for (s, &first) in order.iter().enumerate() {
        let lower = first.saturating_sub(range);
        let upper = (first + range).min(dim - 1);
        // `coco_random_unif_integer(lower, upper - 1, ...)`: truncation toward 0.
        let u = random::uniform(1, seed + 1000 * (1 + s as i64))[0];
        let mut second = (u * (upper - lower) as f64) as usize + lower;
        if second >= first {
            second += 1;
        }
        p.swap(first, second);
    }
    p
}
