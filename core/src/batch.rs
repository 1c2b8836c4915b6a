//! A batch of points, stored row by row in one buffer.

/// The points of one generation: `len()` rows of `dim()` coordinates in one contiguous
/// buffer, so that asking for a generation allocates nothing once the buffer has grown.
///
/// ```
/// use optbench_core::Batch;
/// let mut b = Batch::new(2);
/// b.push(&[1.0, 2.0]);
/// b.push_with(|j| j as f64);
/// assert_eq!(b.len(), 2);
/// assert_eq!(b.row(1), &[0.0, 1.0]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Batch {
    dim: usize,
    data: Vec<f64>,
}

impl Batch {
    /// An empty batch of points with `dim` coordinates.
    pub fn new(dim: usize) -> Self {
        Batch {
            dim,
            data: Vec::new(),
        }
    }

    /// Coordinates per point.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.data.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Whether the batch holds no point.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Removes every point, keeping the buffer.
    pub fn clear(&mut self) {
        self.data.clear();
    }

    /// Appends a point.
    ///
    /// # Panics
    /// If `x.len() != self.dim()`: a programming error in the optimiser, which the
    /// framework records as a failed run; and if memory runs out (see `reserve_point`),
    /// likewise a failed run rather than an abort.
    pub fn push(&mut self, x: &[f64]) {
        assert_eq!(
            x.len(),
            self.dim,
            "point of wrong dimension pushed to a Batch"
        );
        self.reserve_point();
        self.data.extend_from_slice(x);
    }

    /// Appends a point whose coordinate `j` is `f(j)`.
    ///
    /// # Panics
    /// As [`Batch::push`] when memory runs out.
    pub fn push_with(&mut self, mut f: impl FnMut(usize) -> f64) {
        self.reserve_point();
        self.data.extend((0..self.dim).map(&mut f));
    }

    /// Room for `points` more points, reserved exactly and fallibly: an optimiser that
    /// knows the size of its generation reserves it first, so the batch holds what its
    /// memory estimate counts (not the up to twice as much of amortised growth).
    ///
    /// # Panics
    /// When memory runs out, with a message: a failed run, never an abort.
    ///
    /// ```
    /// let mut b = optbench_core::Batch::new(3);
    /// b.reserve(10);
    /// b.push(&[1.0, 2.0, 3.0]);
    /// assert_eq!(b.len(), 1);
    /// ```
    pub fn reserve(&mut self, points: usize) {
        let values = points.saturating_mul(self.dim);
        if let Err(e) = self.data.try_reserve_exact(values) {
            panic!(
                "a batch of {} points of dimension {} does not fit in memory ({e}): ask fewer \
                 points per generation",
                self.len().saturating_add(points),
                self.dim
            );
        }
    }

    /// Room for one more point, reserved fallibly (amortised growth): a batch larger than
    /// memory is a panic with a message, which the framework records as a failed run,
    /// never an allocation abort of the whole process.
    fn reserve_point(&mut self) {
        if let Err(e) = self.data.try_reserve(self.dim) {
            panic!(
                "a batch of {} points of dimension {} does not fit in memory ({e}): ask fewer \
                 points per generation",
                self.len() + 1,
                self.dim
            );
        }
    }

    /// Point `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.dim..(i + 1) * self.dim]
    }

    /// Point `i`, mutable.
    pub fn row_mut(&mut self, i: usize) -> &mut [f64] {
        &mut self.data[i * self.dim..(i + 1) * self.dim]
    }

    /// The points in order.
    pub fn rows(&self) -> impl ExactSizeIterator<Item = &[f64]> {
        self.data.chunks_exact(self.dim.max(1))
    }

    /// Keeps the first `n` points.
    pub fn truncate(&mut self, n: usize) {
        self.data.truncate(n * self.dim);
    }
}

#[cfg(test)]
mod tests {
    use super::Batch;

    /// A point too large for any memory is a panic with a message (a failed run when an
    /// optimiser does it), not an allocation abort of the process.
    #[test]
    #[should_panic(expected = "does not fit in memory")]
    fn a_batch_larger_than_memory_panics_with_a_message() {
        let mut b = Batch::new(1 << 62);
        b.push_with(|_| 0.0);
    }

    #[test]
    fn push_keeps_rows_in_order() {
        let mut b = Batch::new(2);
        b.push(&[1.0, 2.0]);
        b.push_with(|j| 10.0 + j as f64);
        assert_eq!(b.len(), 2);
        assert_eq!(b.row(1), &[10.0, 11.0]);
    }
}
