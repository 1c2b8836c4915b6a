//! One-variable-at-a-time validation sweeps (PAPER.md §4, the paper's Figs. 11-12).
//!
//! For a point x* and each variable j, the cost is evaluated with x_j on a grid and every
//! other variable held at x*, twice: over the full curve's window (by default the
//! variable's whole bound range) and over a zoomed window of a few % of the range centred
//! on x*_j (by default x*_j ± 1 % of the range), each clipped to the bounds and holding
//! x*_j. If x* is a (local, coordinate-wise) minimum, it is the lowest point of both
//! curves of every variable: [`SweepVerdict::Validated`]. Otherwise the verdict says by
//! how much and where the variable can be improved ([`SweepVerdict::Improvable`]). A sweep
//! cannot prove optimality (a coordinate-wise minimum need not be a minimum), but an
//! improvable variable proves that x* is not one.

use crate::error::{Error, Result};
use optbench_core::{Problem, ProblemExt};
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
    /// let mut s = optbench::sweep::SweepSettings::default();
    /// assert_eq!((s.points, s.zoom), (201, 0.02));
    /// s.zoom = 0.0;
    /// assert!(s.validate().unwrap_err().to_string().contains("`zoom` = 0"));
    /// ```
    pub fn validate(&self) -> Result<()> {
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
    fn of(f: f64, min: (f64, f64), rel_tol: f64) -> Self {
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
    /// Its name ([`Problem::variable_names`]).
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
}

/// Sweeps every variable of `problem` around `x` (about `2 points` evaluations per
/// variable).
///
/// # Errors
/// If the settings are invalid, or `x` has the wrong dimension or lies outside the bounds.
///
/// ```
/// use optbench::sweep::{sweep, SweepSettings, SweepVerdict};
/// let p = optbench_core::testing::Sphere::new(2);
/// let s = sweep(&p, &[0.0, 0.0], &SweepSettings::default()).unwrap();
/// assert!(s.validated());
/// // f = x1^2 along x1 from x* = (1, 0): 0 at x1 = 0 on the full curve, 1 lower.
/// let off = sweep(&p, &[1.0, 0.0], &SweepSettings::default()).unwrap();
/// assert_eq!(
///     off.variables[0].verdict,
///     SweepVerdict::Improvable { at: 0.0, by: 1.0, relative: 1.0 }
/// );
/// assert!(off.variables[1].verdict.validated());
/// ```
pub fn sweep(problem: &dyn Problem, x: &[f64], settings: &SweepSettings) -> Result<Sweep> {
    settings.validate()?;
    let bounds = problem.bounds();
    if x.len() != bounds.dim() || !bounds.contains(x) {
        return Err(Error::Param {
            target: format!("sweep of {}", problem.id()),
            message: format!(
                "the point {x:?} must have {} coordinates inside the bounds",
                bounds.dim()
            ),
        });
    }
    let f = problem.evaluate_finite(x);
    let names = problem.variable_names();
    let mut point = x.to_vec();
    let variables = (0..x.len())
        .map(|j| {
            let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
            let mut curve = |fraction: Option<f64>| {
                let window = window(lo, hi, x[j], fraction);
                let points: Vec<(f64, f64)> = grid(window, settings.points, x[j])
                    .into_iter()
                    .map(|v| {
                        point[j] = v;
                        let fv = if v == x[j] {
                            f
                        } else {
                            problem.evaluate_finite(&point)
                        };
                        (v, fv)
                    })
                    .collect();
                point[j] = x[j];
                let min = points
                    .iter()
                    .copied()
                    .fold((x[j], f), |m, p| if p.1 < m.1 { p } else { m });
                Curve {
                    window,
                    points,
                    min,
                }
            };
            let full = curve(settings.window);
            let zoom = curve(Some(settings.zoom));
            let mut v = VariableSweep {
                index: j,
                name: names
                    .get(j)
                    .cloned()
                    .unwrap_or_else(|| format!("x{}", j + 1)),
                at: x[j],
                bounds: (lo, hi),
                full,
                zoom,
                verdict: SweepVerdict::Validated,
            };
            v.verdict = SweepVerdict::of(f, v.min(), settings.rel_tol);
            v
        })
        .collect();
    Ok(Sweep {
        x: x.to_vec(),
        f,
        variables,
    })
}

/// `points` evenly spaced values on `[lo, hi]` with `at` among them: a grid value within
/// `1e-9 (hi - lo)` of `at` (the centre of an odd grid, up to rounding) is replaced by
/// `at`, else `at` is inserted in order.
fn grid((lo, hi): (f64, f64), points: usize, at: f64) -> Vec<f64> {
    let mut grid: Vec<f64> = (0..points)
        .map(|i| lo + (hi - lo) * i as f64 / (points - 1) as f64)
        .collect();
    match grid
        .iter_mut()
        .find(|g| (**g - at).abs() <= 1e-9 * (hi - lo))
    {
        Some(g) => *g = at,
        None => {
            let pos = grid.partition_point(|&g| g < at);
            grid.insert(pos, at);
        }
    }
    grid
}

/// The interval swept for one variable: the bounds, or a fraction of their width centred
/// on `at` and clipped to them.
fn window(lo: f64, hi: f64, at: f64, fraction: Option<f64>) -> (f64, f64) {
    match fraction {
        None => (lo, hi),
        Some(w) => {
            let half = 0.5 * w * (hi - lo);
            ((at - half).max(lo), (at + half).min(hi))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use optbench_core::Bounds;
    use optbench_core::testing::Sphere;

    /// `f(x) = 1 + (x1 - 1)^2 + (x2 - 4.95)^2` on `[-5, 5]^2`: x* = (1, 4.95), f* = 1.
    struct Shifted(Bounds);

    impl Problem for Shifted {
        fn id(&self) -> &str {
            "shifted"
        }
        fn bounds(&self) -> &Bounds {
            &self.0
        }
        fn evaluate(&self, x: &[f64]) -> f64 {
            1.0 + (x[0] - 1.0).powi(2) + (x[1] - 4.95).powi(2)
        }
    }

    fn shifted() -> Shifted {
        Shifted(Bounds::uniform(2, -5.0, 5.0).unwrap())
    }

    fn xs(c: &Curve) -> Vec<f64> {
        c.points.iter().map(|p| p.0).collect()
    }

    #[test]
    fn window_is_centred_and_clipped() {
        assert_eq!(window(0.0, 10.0, 5.0, None), (0.0, 10.0));
        assert_eq!(window(0.0, 10.0, 5.0, Some(0.2)), (4.0, 6.0));
        assert_eq!(window(0.0, 10.0, 9.5, Some(0.2)), (8.5, 10.0));
    }

    #[test]
    fn the_optimum_of_a_shifted_sphere_is_validated_on_both_curves() {
        let s = sweep(&shifted(), &[1.0, 4.95], &SweepSettings::default()).unwrap();
        assert_eq!(s.f, 1.0);
        let (v1, v2) = (&s.variables[0], &s.variables[1]);
        // Full curves: 201 points over [-5, 5] (step 0.05). x*_1 = 1 = -5 + 120 * 0.05 is
        // a grid point; x*_2 = 4.95 is within rounding of -5 + 199 * 0.05 and replaces it.
        assert_eq!(v1.full.window, (-5.0, 5.0));
        assert_eq!(xs(&v1.full).len(), 201);
        assert_eq!(xs(&v2.full).len(), 201);
        assert_eq!(xs(&v2.full)[199], 4.95);
        // Zoom 0.02 of the range 10: x* ± 0.1. Around 1: [0.9, 1.1], 201 points whose
        // centre is x*_1. Around 4.95: [4.85, 5] (clipped at the bound), step 0.00075,
        // 4.95 = 4.85 + 133.3 steps is inserted: 202 points.
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12;
        assert!(close(v1.zoom.window, (0.9, 1.1)), "{:?}", v1.zoom.window);
        assert!(close(v2.zoom.window, (4.85, 5.0)), "{:?}", v2.zoom.window);
        assert_eq!(xs(&v1.zoom).len(), 201);
        assert_eq!(xs(&v1.zoom)[100], 1.0);
        assert_eq!(xs(&v2.zoom).len(), 202);
        assert_eq!(xs(&v2.zoom)[134], 4.95);
        assert!((xs(&v2.zoom)[1] - xs(&v2.zoom)[0] - 0.00075).abs() < 1e-12);
        for v in [v1, v2] {
            assert_eq!(v.full.min, (v.at, 1.0));
            assert_eq!(v.zoom.min, (v.at, 1.0));
            assert_eq!(v.verdict, SweepVerdict::Validated);
        }
        assert!(s.validated());
    }

    #[test]
    fn off_the_optimum_the_verdict_says_by_how_much_and_where() {
        // x* = (1.3, 4.95): f(x*) = 1 + 0.3^2 = 1.09. Along x1 the full grid holds 1
        // (f = 1); the zoomed window [1.2, 1.4] does not, its lowest point is its end
        // 1.2 (f = 1.04). Δf = 0.09, relative 0.09 / 1.09.
        let s = sweep(&shifted(), &[1.3, 4.95], &SweepSettings::default()).unwrap();
        let v1 = &s.variables[0];
        assert!((v1.zoom.min.0 - 1.2).abs() < 1e-12);
        assert!((v1.zoom.min.1 - 1.04).abs() < 1e-12);
        assert_eq!(v1.full.min, (1.0, 1.0));
        let SweepVerdict::Improvable { at, by, relative } = v1.verdict else {
            panic!("{:?}", v1.verdict)
        };
        assert_eq!(at, 1.0);
        assert!((by - 0.09).abs() < 1e-12, "{by}");
        assert!((relative - 0.09 / 1.09).abs() < 1e-12, "{relative}");
        assert!(s.variables[1].verdict.validated());
        assert!(!s.validated());
        // Just off the optimum, x* = (1.005, 4.95), f(x*) = 1 + 2.5e-5, with the full curve
        // over x* ± 2.5 (window 0.5, step 0.025: x* is its centre, its neighbours 0.98 and
        // 1.03 are higher): only the zoomed curve (x* ± 0.1, step 0.001) holds 1, where
        // f = 1: Δf = 2.5e-5, relative 2.5e-5 / (1 + 2.5e-5).
        let wide = SweepSettings {
            window: Some(0.5),
            ..SweepSettings::default()
        };
        let s = sweep(&shifted(), &[1.005, 4.95], &wide).unwrap();
        let v1 = &s.variables[0];
        assert_eq!(v1.full.min, (1.005, s.f));
        assert!(
            (v1.full.window.0 + 1.495).abs() < 1e-12,
            "{:?}",
            v1.full.window
        );
        let SweepVerdict::Improvable { at, by, relative } = v1.verdict else {
            panic!("{:?}", v1.verdict)
        };
        assert!((at - 1.0).abs() < 1e-12, "{at}");
        assert!((by - 2.5e-5).abs() < 1e-15, "{by}");
        assert!(
            (relative - 2.5e-5 / (1.0 + 2.5e-5)).abs() < 1e-15,
            "{relative}"
        );
        // A tolerance above the relative Δf validates it.
        let loose = SweepSettings {
            rel_tol: 3e-5,
            ..wide
        };
        let s = sweep(&shifted(), &[1.005, 4.95], &loose).unwrap();
        assert!(s.variables[0].verdict.validated());
    }

    #[test]
    fn a_coarse_grid_holds_the_point_and_the_window_ends() {
        let p = Sphere::new(2);
        let settings = SweepSettings {
            points: 4,
            window: Some(0.5),
            zoom: 0.02,
            rel_tol: 0.0,
        };
        let s = sweep(&p, &[1.0, -1.0], &settings).unwrap();
        // Sphere bounds are [-5, 5]: width 10, window 5 centred on 1 -> [-1.5, 3.5], step
        // 5/3: -1.5, 1/6, 11/6, 3.5, plus x* = 1.
        let x = xs(&s.variables[0].full);
        assert_eq!(x.len(), 5);
        assert!((x[0] + 1.5).abs() < 1e-12 && (x[4] - 3.5).abs() < 1e-12);
        assert_eq!(x[2], 1.0);
        // f = x1^2 + 1 along x1: f(1/6) = 1/36 + 1 < f(x*) = 2.
        let v = &s.variables[0];
        assert!((v.full.min.0 - 1.0 / 6.0).abs() < 1e-12);
        assert!((v.full.min.1 - (1.0 + 1.0 / 36.0)).abs() < 1e-12);
        assert!(!v.verdict.validated());
    }

    #[test]
    fn rejects_bad_input() {
        let p = Sphere::new(2);
        assert!(sweep(&p, &[0.0], &SweepSettings::default()).is_err());
        assert!(sweep(&p, &[0.0, 9.0], &SweepSettings::default()).is_err());
        let bad = |s: SweepSettings, key: &str| {
            let e = s.validate().unwrap_err().to_string();
            assert!(
                e.contains("[report.sweep]") && e.contains(&format!("`{key}`")),
                "{e}"
            );
        };
        let d = SweepSettings::default;
        bad(SweepSettings { points: 1, ..d() }, "points");
        bad(
            SweepSettings {
                window: Some(0.0),
                ..d()
            },
            "window",
        );
        bad(SweepSettings { zoom: 1.5, ..d() }, "zoom");
        bad(
            SweepSettings {
                zoom: f64::NAN,
                ..d()
            },
            "zoom",
        );
        bad(
            SweepSettings {
                rel_tol: -1.0,
                ..d()
            },
            "rel_tol",
        );
    }
}
