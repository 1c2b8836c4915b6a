//! Nelder-Mead: tolerances on 5-D problems, SciPy's simplex and steps, clipping,
//! restarts, determinism.

mod common;

use common::{asks, bests20, drive, ellipsoid, median, most_reach, rastrigin, rosenbrock, sphere};
use optbench_core::{Batch, Bounds, Rng, Search};
use optbench_optimizers::nelder_mead::NelderMeadParams;
use rand::SeedableRng;

/// 5-D, optimum at (1.7, ..., 1.7), 5,000 evaluations. SciPy's test stops a simplex
/// once its vertices are within `xatol = 1e-4` of the best and their values within
/// `fatol = 1e-4`; on a quadratic the best vertex is then typically within ~1e-5 of the
/// minimum, f ~ 1e-9 (the measured medians: sphere 2.6e-9, ellipsoid 5.2e-9, Rosenbrock
/// 2.4e-9; 15th best 2.8e-9, 6.7e-9, 3.4e-9). Restarts keep trying until the budget.
/// Tolerance 1e-7 for all three, for both coefficient sets.
#[test]
fn reaches_tolerances_in_5d() {
    for p in [NelderMeadParams::default(), NelderMeadParams::classic()] {
        let nm = p.check().unwrap();
        let b = Bounds::uniform(5, -5.0, 5.0).unwrap();
        most_reach(&nm, &b, 5_000, &sphere(1.7), 1e-7, "sphere");
        most_reach(&nm, &b, 5_000, &ellipsoid(1.7), 1e-7, "ellipsoid");
        most_reach(&nm, &b, 5_000, &rosenbrock(1.7), 1e-7, "rosenbrock");
    }
}

/// The first ask is SciPy's initial simplex around a uniform `x0`: vertex `k + 1` is `x0`
/// with coordinate `k` times 1.05; the second is the adaptive reflection
/// `2 xbar - worst` (rho = 1), computed here independently.
#[test]
fn first_asks_are_scipys_simplex_and_reflection() {
    let bounds = Bounds::uniform(3, -50.0, 50.0).unwrap();
    let nm = NelderMeadParams::default().check().unwrap();
    let b = asks(&nm, &bounds, 5, 2, sphere(0.0));
    let s = &b[0];
    assert_eq!(s.len(), 4);
    let x0 = s.row(0);
    for k in 0..3 {
        for (j, (&v, &x)) in s.row(k + 1).iter().zip(x0).enumerate() {
            assert_eq!(v, if j == k { 1.05 * x } else { x });
        }
    }
    // Sorted by sum x^2, the worst vertex is the one whose enlarged coordinate is
    // largest in magnitude; reflect it through the centroid of the other three.
    let f = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
    let mut rows: Vec<&[f64]> = s.rows().collect();
    rows.sort_by(|a, b| f(a).total_cmp(&f(b)));
    let xr: Vec<f64> = (0..3)
        .map(|j| 2.0 * (rows[0][j] + rows[1][j] + rows[2][j]) / 3.0 - rows[3][j])
        .collect();
    assert_eq!(b[1].len(), 1);
    for (&got, &want) in b[1].row(0).iter().zip(&xr) {
        approx::assert_relative_eq!(got, want, max_relative = 1e-12);
    }
}

/// Near the upper bound the simplex's vertices are reflected into the box, and every
/// later point is clipped: all asks stay inside an asymmetric box whose minimum lies
/// on a corner.
#[test]
fn every_point_within_bounds() {
    let bounds = Bounds::new(vec![2.0, -3.0, 10.0], vec![7.0, -1.0, 10.001]).unwrap();
    let corner = |x: &[f64]| (x[0] - 9.0).powi(2) + (x[1] + 5.0).powi(2) + x[2];
    for p in [NelderMeadParams::default(), NelderMeadParams::classic()] {
        let o = drive(&p.check().unwrap(), &bounds, 2, 3_000, corner);
        assert_eq!(o.evals, 3_000);
    }
}

/// A converged simplex restarts from a fresh one until the budget is spent: on the 2-D
/// sphere a descent from a uniform point converges in about 100-200 evaluations, so
/// 3,000 evaluations make at least 10 restarts. On 5-D Rastrigin a descent ends in a
/// local minimum; without restarts the best would stay there, with them the median
/// best of 20,000 evaluations is less than half that of the first 400 (same seeds, so
/// the same first descent).
#[test]
fn restarts_after_convergence() {
    let bounds = Bounds::uniform(2, -5.0, 5.0).unwrap();
    let nm = NelderMeadParams::default().check().unwrap();
    let mut run = nm.run(&bounds);
    let mut rng = Rng::seed_from_u64(1);
    let f = sphere(1.7);
    let mut batch = Batch::new(2);
    let mut evals = 0;
    while evals < 3_000 {
        batch.clear();
        run.ask(&mut rng, &mut batch);
        let v: Vec<f64> = batch.rows().map(&f).collect();
        evals += v.len();
        run.tell(&batch, &v, &mut rng);
    }
    assert!(run.restarts() >= 10, "{} restarts", run.restarts());
    let b5 = Bounds::uniform(5, -5.0, 5.0).unwrap();
    let r = rastrigin(1.7);
    let once = median(bests20(&nm, &b5, 400, &r));
    let many = median(bests20(&nm, &b5, 20_000, &r));
    assert!(many < once / 2.0, "{many} vs {once}");
}

/// Same seed, same points; another seed, other points.
#[test]
fn deterministic_for_a_seed() {
    common::assert_deterministic(&NelderMeadParams::default().check().unwrap(), 60);
}

/// Each invalid value is refused with an error naming its key; the coefficients are
/// Gao and Han's `1, 1 + 2/n, 0.75 - 1/(2n), 1 - 1/n` (n = 4: 1, 1.5, 0.625, 0.75) or
/// Nelder and Mead's; unknown keys are refused.
#[test]
fn params_are_checked() {
    let base = NelderMeadParams::default;
    for (p, key) in [
        (
            NelderMeadParams {
                xatol: -1.0,
                ..base()
            },
            "xatol",
        ),
        (
            NelderMeadParams {
                fatol: f64::NAN,
                ..base()
            },
            "fatol",
        ),
        (
            NelderMeadParams {
                nonzdelt: 0.0,
                ..base()
            },
            "nonzdelt",
        ),
        (
            NelderMeadParams {
                zdelt: f64::INFINITY,
                ..base()
            },
            "zdelt",
        ),
    ] {
        assert_eq!(common::rejected_key(p.check()), key);
    }
    assert!(
        NelderMeadParams {
            xatol: 0.0,
            fatol: 0.0,
            ..base()
        }
        .check()
        .is_ok()
    );
    assert_eq!(base().coefficients(4), (1.0, 1.5, 0.625, 0.75));
    assert_eq!(
        NelderMeadParams::classic().coefficients(4),
        (1.0, 2.0, 0.5, 0.5)
    );
    let p: NelderMeadParams = serde_json::from_str(r#"{"adaptive":false}"#).unwrap();
    assert_eq!(p, NelderMeadParams::classic());
    assert!(serde_json::from_str::<NelderMeadParams>(r#"{"alpha":1}"#).is_err());
}
