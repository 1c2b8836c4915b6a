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
pub use optbench_store::sweep::{
    Curve, MAX_SWEEP_POINTS, Sweep, SweepSettings, SweepVerdict, VariableSweep, gap,
};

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
    settings.check()?;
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

/// How many points of each stored curve [`reevaluated`] evaluates again (evenly spaced,
/// besides x* and the curve's lowest point).
pub const REEVALUATED_PER_CURVE: usize = 16;

/// Two values of the objective at the same point agree: equal, or within
/// `1e-9 * max(1, |a|, |b|)` (another machine's rounding; never a real difference).
///
/// ```
/// assert!(optbench::sweep::agree(1.0, 1.0 + 1e-12));
/// assert!(!optbench::sweep::agree(1e-12, 1.29));
/// ```
pub fn agree(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// What in a stored sweep `s` the problem does not confirm, if anything: its bounds and
/// the grid of each curve must be those [`sweep`] makes with `settings`, and `f(x*)`,
/// the lowest point of each curve and [`REEVALUATED_PER_CURVE`] evenly spaced points of
/// it, evaluated again, must give the stored values ([`agree`]). A sweep whose curves
/// were forged consistently with its verdict (which [`Sweep::mismatch`] cannot see) is
/// caught here, at about `2 × 18` evaluations per variable.
pub fn reevaluated(problem: &dyn Problem, s: &Sweep, settings: &SweepSettings) -> Option<String> {
    let bounds = problem.bounds();
    if s.x.len() != bounds.dim() || s.variables.len() != s.x.len() {
        return Some(format!(
            "{} variables swept around a point of {}; the problem has {}",
            s.variables.len(),
            s.x.len(),
            bounds.dim()
        ));
    }
    let f = problem.evaluate_finite(&s.x);
    if !agree(f, s.f) {
        return Some(format!(
            "f(x*) is stored as {} but the problem gives {f}",
            s.f
        ));
    }
    let mut point = s.x.clone();
    for (j, v) in s.variables.iter().enumerate() {
        let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
        if v.bounds != (lo, hi) {
            return Some(format!(
                "variable {}: bounds stored as {:?}, the problem's are {:?}",
                v.name,
                v.bounds,
                (lo, hi)
            ));
        }
        for (which, c, fraction) in [
            ("full", &v.full, settings.window),
            ("zoom", &v.zoom, Some(settings.zoom)),
        ] {
            let window = window(lo, hi, s.x[j], fraction);
            let xs = grid(window, settings.points, s.x[j]);
            let same_grid = c.window == window
                && xs.len() == c.points.len()
                && xs
                    .iter()
                    .zip(&c.points)
                    .all(|(a, p)| a.to_bits() == p.0.to_bits());
            if !same_grid {
                return Some(format!(
                    "variable {}: the {which} curve's grid is not the one of the settings",
                    v.name
                ));
            }
            let step = (c.points.len() / REEVALUATED_PER_CURVE).max(1);
            let sample = c.points.iter().step_by(step).chain(c.points.last());
            for &(xj, stored) in sample.chain(std::iter::once(&c.min)) {
                point[j] = xj;
                let fv = problem.evaluate_finite(&point);
                point[j] = s.x[j];
                if !agree(fv, stored) {
                    return Some(format!(
                        "variable {}: the {which} curve stores f = {stored} at {} = {xj}, the \
                         problem gives {fv}",
                        v.name, v.name
                    ));
                }
            }
        }
    }
    None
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
            let e = s.check().unwrap_err().to_string();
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
