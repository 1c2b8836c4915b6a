//! Tick labels with as many digits as the ticks need to be told apart.
//!
//! The ticks are the ones plotters draws: its own key points of the axis for
//! [`LABELS`] labels (the mesh is configured with that count). On a linear axis the labels
//! carry the decimals of the tick step (a step of 0.0005 gives `0.0790`, `0.0795`, ...),
//! in exponent form when the values are below 1e-3 or from 1e5 on (mantissa digits from
//! the step: `3.5e-6`). On a log axis each tick is a one-digit multiple of a power of ten
//! and is written with that digit. Should two labels still be equal, digits are added
//! until they differ.

use super::{Axis, Scale};
use plotters::coord::combinators::LogCoord;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The number of labels requested per axis (plotters' default).
pub(crate) const LABELS: usize = 11;

/// The most digits a label gets.
const MAX_DIGITS: usize = 15;

/// How the labels of one axis are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TickFormat {
    /// Fixed-point with this many decimals.
    Fixed(usize),
    /// Exponent form with this many mantissa decimals.
    Exp(usize),
    /// Per value, its own leading digits plus this many more (log axes).
    Own(usize),
}

/// The values plotters labels on `axis`.
pub(crate) fn tick_points(axis: &Axis) -> Vec<f64> {
    match axis.scale {
        Scale::Linear => RangedCoordf64::from(axis.lo..axis.hi).key_points(LABELS),
        Scale::Log => LogCoord::from((axis.lo..axis.hi).log_scale()).key_points(LABELS),
    }
}

/// The decimal exponent of `v` (`floor(log10 |v|)`).
fn exponent(v: f64) -> i32 {
    v.abs().log10().floor() as i32
}

/// Whether `v` is written in exponent form.
fn is_exp(v: f64) -> bool {
    v != 0.0 && !(1e-3..1e5).contains(&v.abs())
}

impl TickFormat {
    /// The format of the labels at `points` (in increasing order) on an axis of `scale`.
    pub(crate) fn of(points: &[f64], scale: Scale) -> TickFormat {
        let first = match scale {
            Scale::Log => TickFormat::Own(0),
            Scale::Linear => {
                let step = points
                    .windows(2)
                    .map(|w| w[1] - w[0])
                    .filter(|d| *d > 0.0)
                    .fold(f64::INFINITY, f64::min);
                let largest = points.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if !step.is_finite() {
                    TickFormat::Own(2)
                } else if is_exp(largest) {
                    let digits = exponent(largest) - exponent(step);
                    TickFormat::Exp(usize::try_from(digits).unwrap_or(0))
                } else {
                    let decimals = (-step.log10() - 1e-9).ceil();
                    TickFormat::Fixed(if decimals > 0.0 { decimals as usize } else { 0 })
                }
            }
        };
        let mut f = first;
        while !f.distinct(points) && f.digits() < MAX_DIGITS {
            f = f.more();
        }
        f
    }

    /// The format of `axis`'s labels.
    pub(crate) fn for_axis(axis: &Axis) -> TickFormat {
        TickFormat::of(&tick_points(axis), axis.scale)
    }

    fn digits(self) -> usize {
        match self {
            TickFormat::Fixed(d) | TickFormat::Exp(d) | TickFormat::Own(d) => d,
        }
    }

    fn more(self) -> TickFormat {
        match self {
            TickFormat::Fixed(d) => TickFormat::Fixed(d + 1),
            TickFormat::Exp(d) => TickFormat::Exp(d + 1),
            TickFormat::Own(d) => TickFormat::Own(d + 1),
        }
    }

    /// Whether different values among `points` get different labels (plotters may list
    /// one value twice, as a bold and a light point of a log axis).
    fn distinct(self, points: &[f64]) -> bool {
        let mut values = points.to_vec();
        values.sort_by(f64::total_cmp);
        values.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * a.abs().max(b.abs()));
        let labels: std::collections::BTreeSet<String> =
            values.iter().map(|&v| self.label(v)).collect();
        labels.len() == values.len()
    }

    /// The label of `v`.
    pub(crate) fn label(self, v: f64) -> String {
        let s = match self {
            TickFormat::Fixed(d) => format!("{v:.d$}"),
            TickFormat::Exp(_) if v == 0.0 => "0".to_owned(),
            TickFormat::Exp(d) => format!("{v:.d$e}"),
            TickFormat::Own(extra) => {
                if v == 0.0 {
                    "0".to_owned()
                } else if is_exp(v) {
                    format!("{v:.extra$e}")
                } else {
                    let d = usize::try_from(-exponent(v)).unwrap_or(0) + extra;
                    format!("{v:.d$}")
                }
            }
        };
        // No "-0.000": a tick at zero is written without a sign.
        match s.strip_prefix('-') {
            Some(rest) if rest.parse::<f64>().is_ok_and(|x| x == 0.0) => rest.to_owned(),
            _ => s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_carry_the_digits_of_the_step() {
        // The box plot: values from 0.0789 to 0.0826 were labelled 0.079, 0.08,
        // 0.08, 0.081, ...; plotters steps by 0.0005 there, so 4 decimals.
        let axis = Axis::new(0.0789, 0.0826, Scale::Linear, "");
        let pts = tick_points(&axis);
        assert!((pts[1] - pts[0] - 0.0005).abs() < 1e-12, "{pts:?}");
        let f = TickFormat::for_axis(&axis);
        assert_eq!(f, TickFormat::Fixed(4));
        assert_eq!(f.label(0.08), "0.0800");
        assert_eq!(f.label(0.0795), "0.0795");
        // Integer steps: no decimals; a tick at -0 has no sign.
        assert_eq!(
            TickFormat::of(&[0.0, 20.0, 40.0], Scale::Linear),
            TickFormat::Fixed(0)
        );
        assert_eq!(TickFormat::Fixed(2).label(-0.0001), "0.00");
        // Small values: mantissa digits from the step, 3.0e-6 and 3.5e-6.
        let f = TickFormat::of(&[3.0e-6, 3.5e-6, 4.0e-6], Scale::Linear);
        assert_eq!(f, TickFormat::Exp(1));
        assert_eq!(f.label(3.5e-6), "3.5e-6");
        // A tick at zero on such an axis (a sweep's f - f(x*)) is "0", not "0.0e0".
        assert_eq!(f.label(0.0), "0");
        assert_eq!(f.label(-0.0), "0");
        // Log ticks: their own digit.
        let f = TickFormat::of(&[0.001, 0.002, 0.01, 0.2, 1e-5], Scale::Log);
        assert_eq!(f.label(0.002), "0.002");
        assert_eq!(f.label(0.2), "0.2");
        assert_eq!(f.label(1e-5), "1e-5");
        assert_eq!(f.label(300.0), "300");
        // Ties are broken by more digits.
        assert_eq!(
            TickFormat::of(&[1.0, 1.04], Scale::Linear),
            TickFormat::Fixed(2)
        );
    }
}
