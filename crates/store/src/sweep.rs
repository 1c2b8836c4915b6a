//! The stored form of a one-variable-at-a-time validation sweep (computed by the
//! application's validation stage): settings, curves and a verdict per variable.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// How to sweep; the `[report.sweep]` table of an experiment file (unknown keys are
/// errors).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepSettings {
    /// Grid points of each curve (the full one and the zoomed one), evenly spaced over
    /// its window (x*_j is added to them unless one of them is x*_j). Default 201. From 2
    /// to [`MAX_SWEEP_POINTS`].
    pub points: usize,
    /// The window of the full curve as a fraction of each variable's bound range, centred
    /// on x*_j and clipped to the bounds (`0.2` sweeps x*_j ± 10 % of the range). Default
    /// `None`: the full bound range. In (0, 1].
    pub window: Option<f64>,
    /// The window of the zoomed curve, as `window`: a fraction of each variable's bound
    /// range centred on x*_j and clipped to the bounds. Default 0.02 (x*_j ± 1 % of the
    /// range). In (0, 1].
    pub zoom: f64,
    /// Relative tolerance of the verdict: variable j is validated when
    /// `f(x*) - min <= rel_tol * max(|f(x*)|, |min|)`, `min` the lowest value of both
    /// curves. Default 1e-9 (rounding noise of the objective, not a real improvement).
    /// Finite and >= 0.
    pub rel_tol: f64,
}

impl Default for SweepSettings {
    fn default() -> Self {
        SweepSettings {
            points: 201,
            window: None,
            zoom: 0.02,
            rel_tol: 1e-9,
        }
    }
}

/// The most grid points per curve of a sweep: a sweep evaluates about `2 points` points
/// per swept variable and keeps them for the report's chart and table, so 10,000 points of
/// the (at most `sweep_max_dim`) variables stay a fraction of a second of evaluations and
/// a chart one can still read.
pub const MAX_SWEEP_POINTS: usize = 10_000;

impl SweepSettings {
    /// Checks every invariant; the error names the key and what is allowed.
    ///
    /// ```
    /// let mut s = optbench_store::sweep::SweepSettings::default();
    /// assert_eq!((s.points, s.zoom), (201, 0.02));
    /// s.zoom = 0.0;
    /// assert!(s.check().unwrap_err().to_string().contains("`zoom` = 0"));
    /// ```
    pub fn check(&self) -> Result<()> {
        let bad = |key: &str, value: String, allowed: &str| Error::Param {
            target: "[report.sweep]".into(),
            message: format!("`{key}` = {value}: {allowed}"),
        };
        if !(2..=MAX_SWEEP_POINTS).contains(&self.points) {
            return Err(bad(
                "points",
                self.points.to_string(),
                &format!("an integer from 2 to {MAX_SWEEP_POINTS}"),
            ));
        }
        let fraction = |w: f64| w > 0.0 && w <= 1.0;
        if let Some(w) = self.window.filter(|w| !fraction(*w)) {
            return Err(bad("window", w.to_string(), "a fraction in (0, 1]"));
        }
        if !fraction(self.zoom) {
            return Err(bad("zoom", self.zoom.to_string(), "a fraction in (0, 1]"));
        }
        if !(self.rel_tol.is_finite() && self.rel_tol >= 0.0) {
            return Err(bad(
                "rel_tol",
                self.rel_tol.to_string(),
                "a finite number >= 0",
            ));
        }
        Ok(())
    }
}

/// One curve of a variable's sweep: the cost along a window of x_j.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// The window `(lo, hi)` of x_j: centred on x*_j, clipped to the bounds.
    #[serde(with = "optbench_core::serde_float::pair")]
    pub window: (f64, f64),
    /// `(x_j, f)` on the grid, ascending in x_j, x*_j included (non-finite f as `+inf`).
    #[serde(with = "optbench_core::serde_float::pairs")]
    pub points: Vec<(f64, f64)>,
    /// The lowest point of the curve `(x_j, f)`: x* on ties with it, else the first.
    #[serde(with = "optbench_core::serde_float::pair")]
    pub min: (f64, f64),
}

/// Whether x* is the lowest point of a variable's curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepVerdict {
    /// x* is the lowest point of both curves, within [`SweepSettings::rel_tol`].
    Validated,
    /// A point of a curve is lower than x* by more than the tolerance.
    Improvable {
        /// Where: x_j of the lowest point of both curves (the full curve's on ties).
        #[serde(with = "optbench_core::serde_float::number")]
        at: f64,
        /// By how much: `Δf = f(x*) - min` (> 0; `+inf` when `f(x*)` is not finite).
        #[serde(with = "optbench_core::serde_float::number")]
        by: f64,
        /// `Δf / max(|f(x*)|, |min|)` (`+inf` when `f(x*)` is not finite).
        #[serde(with = "optbench_core::serde_float::number")]
        relative: f64,
    },
}

/// How much lower than `f` = f(x*) a curve's lowest value `min` is: `Δf = f - min` and
/// `Δf / max(|f|, |min|)` (0 when Δf is; `+inf` when `f` is not finite and `min` is).
pub fn gap(f: f64, min: f64) -> (f64, f64) {
    if f == min {
        return (0.0, 0.0);
    }
    let (by, scale) = (f - min, f.abs().max(min.abs()));
    (by, if scale.is_finite() { by / scale } else { by })
}

impl SweepVerdict {
    /// The verdict on x* of value `f` against the lowest point `min` of the curves.
    pub fn of(f: f64, min: (f64, f64), rel_tol: f64) -> Self {
        let (by, relative) = gap(f, min.1);
        if relative <= rel_tol {
            SweepVerdict::Validated
        } else {
            SweepVerdict::Improvable {
                at: min.0,
                by,
                relative,
            }
        }
    }

    /// Whether the variable is validated.
    pub fn validated(&self) -> bool {
        matches!(self, SweepVerdict::Validated)
    }
}

/// The sweep of one variable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariableSweep {
    /// 0-based index of the variable.
    pub index: usize,
    /// Its name ([`Problem::variable_names`](optbench_core::Problem::variable_names)).
    pub name: String,
    /// x*_j.
    pub at: f64,
    /// The lower and upper bound of the variable.
    #[serde(with = "optbench_core::serde_float::pair")]
    pub bounds: (f64, f64),
    /// The curve over [`SweepSettings::window`] (by default the full bound range).
    pub full: Curve,
    /// The curve over [`SweepSettings::zoom`].
    pub zoom: Curve,
    /// Whether x* is the lowest point of both curves.
    pub verdict: SweepVerdict,
}

impl VariableSweep {
    /// The lowest point `(x_j, f)` of both curves (the full curve's on ties).
    pub fn min(&self) -> (f64, f64) {
        if self.zoom.min.1 < self.full.min.1 {
            self.zoom.min
        } else {
            self.full.min
        }
    }
}

/// The sweeps of every variable around one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// The point x*.
    pub x: Vec<f64>,
    /// `f(x*)` (non-finite as `+inf`).
    #[serde(with = "optbench_core::serde_float::number")]
    pub f: f64,
    /// One sweep per variable, in order.
    pub variables: Vec<VariableSweep>,
}

impl Sweep {
    /// Whether every variable is validated.
    pub fn validated(&self) -> bool {
        self.variables.iter().all(|v| v.verdict.validated())
    }

    /// Whether what this sweep concludes follows from its curves: see [`Sweep::mismatch`].
    pub fn consistent(&self, rel_tol: f64) -> bool {
        self.mismatch(rel_tol).is_none()
    }

    /// What in this sweep does not follow from its curves, if anything: the sweep of a
    /// variable per coordinate of `x`, in order, at `x_j`; each curve holds x* (the point
    /// `(x_j, f)`) and its `min` is the lowest of its `points` (x* on ties with it, else
    /// the first); each verdict is [`SweepVerdict::of`] `f` and the lowest point of both
    /// curves with `rel_tol`. Compared exactly: the stored floats round-trip, so a sweep
    /// read back as written is consistent and one edited by hand (a verdict, a minimum, a
    /// point) is not, unless the edit is itself consistent.
    ///
    /// ```
    /// use optbench_store::sweep::{Curve, Sweep, SweepVerdict, VariableSweep};
    /// let curve = Curve { window: (0.0, 1.0), points: vec![(0.0, 1.0), (0.5, 2.0)], min: (0.0, 1.0) };
    /// let v = VariableSweep {
    ///     index: 0, name: "x1".into(), at: 0.5, bounds: (0.0, 1.0),
    ///     full: curve.clone(), zoom: curve,
    ///     verdict: SweepVerdict::Improvable { at: 0.0, by: 1.0, relative: 0.5 },
    /// };
    /// let mut s = Sweep { x: vec![0.5], f: 2.0, variables: vec![v] };
    /// assert!(s.consistent(1e-9));
    /// s.variables[0].verdict = SweepVerdict::Validated;
    /// assert!(s.mismatch(1e-9).unwrap().contains("verdict"));
    /// ```
    pub fn mismatch(&self, rel_tol: f64) -> Option<String> {
        if self.variables.len() != self.x.len() {
            return Some(format!(
                "{} variables swept around a point of {}",
                self.variables.len(),
                self.x.len()
            ));
        }
        for (j, v) in self.variables.iter().enumerate() {
            let name = &v.name;
            if v.index != j || v.at.to_bits() != self.x[j].to_bits() {
                return Some(format!(
                    "variable {name}: index {} at {} is not coordinate {j} of x* ({})",
                    v.index, v.at, self.x[j]
                ));
            }
            for (which, c) in [("full", &v.full), ("zoom", &v.zoom)] {
                if !c.points.iter().any(|p| p.0 == v.at && same(p.1, self.f)) {
                    return Some(format!(
                        "variable {name}: the {which} curve does not hold x* ({}, {})",
                        v.at, self.f
                    ));
                }
                let min = c
                    .points
                    .iter()
                    .copied()
                    .fold((v.at, self.f), |m, p| if p.1 < m.1 { p } else { m });
                if !same(min.0, c.min.0) || !same(min.1, c.min.1) {
                    return Some(format!(
                        "variable {name}: the {which} curve's min ({}, {}) is not the lowest of \
                         its points ({}, {})",
                        c.min.0, c.min.1, min.0, min.1
                    ));
                }
            }
            let verdict = SweepVerdict::of(self.f, v.min(), rel_tol);
            if !same_verdict(&verdict, &v.verdict) {
                return Some(format!(
                    "variable {name}: the verdict {:?} is not the one its curves give ({verdict:?})",
                    v.verdict
                ));
            }
        }
        None
    }
}

/// Whether two stored floats are the same value (bit for bit but for the sign of zero).
fn same(a: f64, b: f64) -> bool {
    a == b || a.to_bits() == b.to_bits()
}

/// Whether two verdicts are the same, their floats compared with [`same`].
fn same_verdict(a: &SweepVerdict, b: &SweepVerdict) -> bool {
    match (a, b) {
        (SweepVerdict::Validated, SweepVerdict::Validated) => true,
        (
            SweepVerdict::Improvable { at, by, relative },
            SweepVerdict::Improvable {
                at: a2,
                by: b2,
                relative: r2,
            },
        ) => same(*at, *a2) && same(*by, *b2) && same(*relative, *r2),
        _ => false,
    }
}
