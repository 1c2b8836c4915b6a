//! The scale-free score two optimisers are compared by on one problem, the same for every
//! test across problems and for `compare`: differences of precision where the optimum is
//! known, relative differences throughout.

/// Precisions below this count as this (COCO's final target, 1e-8): two runs that both
/// reached it are equal, so 1e-12 against 1e-9 is not a difference of the order of 1.
pub const PRECISION_FLOOR: f64 = 1e-8;

/// The value a score compares: the precision `max(f - f_opt, PRECISION_FLOOR)` when the
/// optimum `f_opt` is known, else `f` itself. The precision does not move when the same
/// offset is added to every value and to the optimum (a bbob problem's `f_opt`), so no
/// verdict does. `+inf` stays `+inf`.
///
/// ```
/// use optbench_stats::precision;
/// assert_eq!(precision(1000.5, Some(1000.0)), 0.5);
/// assert_eq!(precision(1000.0 + 1e-12, Some(1000.0)), 1e-8);
/// assert_eq!(precision(3.0, None), 3.0);
/// ```
pub fn precision(f: f64, optimum: Option<f64>) -> f64 {
    match optimum {
        Some(o) if o.is_finite() => (f - o).max(PRECISION_FLOOR),
        _ => f,
    }
}

/// The score of `a` against `b` on one problem, from two [`precision`]s (or values):
/// `(a - b) / max(|a|, |b|)`, 0 when they are equal (both infinite included), +1 when only
/// `a` is infinite, -1 when only `b` is. Negative: a is lower (better). For precisions,
/// which are positive, it is `±(1 - 10^(-|log10 a - log10 b|))`, a bounded function of
/// the difference in decades: a margin (rope) of 0.01 is a ratio within 1.0101.
///
/// ```
/// use optbench_stats::relative_difference;
/// assert_eq!(relative_difference(1.0, 2.0), -0.5);
/// assert_eq!(relative_difference(f64::INFINITY, 2.0), 1.0);
/// ```
pub fn relative_difference(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else if a.is_infinite() || b.is_infinite() {
        if a > b { 1.0 } else { -1.0 }
    } else {
        (a - b) / a.abs().max(b.abs())
    }
}

/// A three-way verdict of `a` against `b`: a difference must be significant **and**
/// beyond the margin to count; one within the margin is equivalence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Significantly lower, by more than the margin.
    Better,
    /// Within the margin: practically equivalent (whatever the p-value).
    Equivalent,
    /// Significantly higher, by more than the margin.
    Worse,
    /// Beyond the margin but not significant: no verdict.
    Undecided,
}

impl Verdict {
    /// The verdict of a score `d` (negative: a lower) at margin `margin`, given whether
    /// the test is significant and whether it sees a tending lower.
    ///
    /// ```
    /// use optbench_stats::Verdict;
    /// assert_eq!(Verdict::of(-0.005, 0.01, true, true), Verdict::Equivalent);
    /// assert_eq!(Verdict::of(-0.5, 0.01, true, true), Verdict::Better);
    /// assert_eq!(Verdict::of(0.5, 0.01, false, false), Verdict::Undecided);
    /// ```
    pub fn of(d: f64, margin: f64, significant: bool, a_lower: bool) -> Verdict {
        if d.abs() <= margin {
            Verdict::Equivalent
        } else if significant && a_lower && d < 0.0 {
            Verdict::Better
        } else if significant && !a_lower && d > 0.0 {
            Verdict::Worse
        } else {
            Verdict::Undecided
        }
    }

    /// The verdict as reports write it.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Better => "better",
            Verdict::Equivalent => "equivalent",
            Verdict::Worse => "worse",
            Verdict::Undecided => "undecided",
        }
    }
}
