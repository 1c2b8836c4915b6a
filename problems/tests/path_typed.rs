//! `path-typed`: the paper's path problem with the number of control points as an integer
//! variable and the obstacles as constraints, against `path`'s independently checked
//! values (`path_cost.rs`) and hand computations.

mod path_support;

use approx::assert_abs_diff_eq;
use optbench_core::Rng;
use optbench_core::{Domain, Evaluation, Form, Noise, Problem};
use optbench_problems::path::{Circle, PathParams, PathProblem, PathTypedProblem, Rect};
use path_support::{LINE, line_scenario, measure, straight};
use rand::{Rng as _, SeedableRng};

/// The objective and the constraint values at `x`.
fn full(p: &PathTypedProblem, x: &[f64]) -> (f64, Vec<f64>) {
    let mut out = Evaluation::for_form(&p.form());
    p.evaluate_full(x, &mut Noise::none(), &mut out);
    (out.objectives[0], out.constraints)
}

/// `x = [k, fx1..fxn, fy1..fyn]` using the `2 k` coordinates `points` (`fx1..fxk`,
/// `fy1..fyk`), the unused ones set to `filler`.
fn typed_point(n: usize, points: &[f64], filler: f64) -> Vec<f64> {
    let k = points.len() / 2;
    let mut x = vec![filler; 2 * n + 1];
    x[0] = k as f64;
    x[1..=k].copy_from_slice(&points[..k]);
    x[1 + n..1 + n + k].copy_from_slice(&points[k..]);
    x
}

/// `k` control points on the straight segment from start to goal at the knots
/// `j / (k + 1)`: the spline is that segment at constant speed, whatever `k`.
fn straight_points(start: [f64; 2], goal: [f64; 2], k: usize) -> Vec<f64> {
    (0..2)
        .flat_map(|a| {
            (1..=k).map(move |j| start[a] + j as f64 / (k + 1) as f64 * (goal[a] - start[a]))
        })
        .collect()
}

/// PAPER.md section 2 (and `path_cost.rs`): in scenario 1 the straight segment has length
/// sqrt(0.028^2 + 0.074^2) = 0.0791201617794. With k = 3 (the paper's count) of n = 6,
/// the unused coordinates anywhere in the box, the value is that and `path`'s cost at the
/// same three points.
#[test]
fn with_the_papers_count_and_no_obstacle_the_value_is_paths_cost() {
    let params = PathParams {
        n: 6,
        ..PathParams::scenario("s1")
    };
    let p = PathTypedProblem::new(params).unwrap();
    let path = PathProblem::new(PathParams::scenario("s1")).unwrap();
    assert_eq!(p.form(), Form::single());
    let v = straight(&path);
    for filler in [0.0, 0.037, 0.1] {
        let x = typed_point(6, &v, filler);
        assert_abs_diff_eq!(p.evaluate(&x), 0.0791201617794, epsilon = 1e-13);
        assert_eq!(p.evaluate(&x), path.evaluate(&v));
    }
    assert_eq!(p.optimum(), Some(0.00626f64.sqrt()));
    let at = p.optimum_location().unwrap();
    assert_eq!(at[0], 6.0);
    assert_abs_diff_eq!(p.evaluate(&at), 0.0791201617794, epsilon = 1e-13);
}

/// Scenarios 2 and 3, random points with k = 3 of n = 5: the objective is `path`'s L, the
/// constraint values are `path`'s OB per obstacle, so `path`'s cost is
/// L (1 + 100 sum g) + 1000 sum g (eq. 69) and, where every g is 0 (feasible), exactly
/// the objective. Both kinds of point occur.
#[test]
fn on_random_points_the_constraints_are_paths_penalties_and_feasible_values_its_cost() {
    for s in ["s2", "s3"] {
        let p = PathTypedProblem::new(PathParams {
            n: 5,
            ..PathParams::scenario(s)
        })
        .unwrap();
        let path = PathProblem::new(PathParams::scenario(s)).unwrap();
        assert_eq!(p.form().constraints, path.obstacles().len());
        let mut rng = Rng::seed_from_u64(3);
        let (mut feasible, mut infeasible) = (0, 0);
        for _ in 0..4000 {
            let v: Vec<f64> = (0..6).map(|_| rng.random_range(0.0..0.1)).collect();
            let x = typed_point(5, &v, rng.random_range(0.0..0.1));
            let (f, g) = full(&p, &x);
            let (parts, per) = path.cost_parts(&v).unwrap();
            assert_eq!(f, parts.length);
            assert_eq!(g, per);
            let ob: f64 = g.iter().sum();
            assert_abs_diff_eq!(
                path.evaluate(&v),
                f * (1.0 + 100.0 * ob) + 1000.0 * ob,
                epsilon = 1e-9 * path.evaluate(&v)
            );
            if g.iter().all(|&g| g <= 0.0) {
                feasible += 1;
                assert_eq!(f, path.evaluate(&v));
            } else {
                infeasible += 1;
            }
        }
        assert!(
            feasible > 10 && infeasible > 10,
            "{s}: {feasible} feasible, {infeasible} not"
        );
    }
}

/// The hand computations of `path_cost.rs` on the line fixture (samples 1 mm apart on
/// y = 0, x = 0..99 mm), now as constraint values, for every number of control points k
/// (the straight spline is the same segment for each k):
/// - circle at (50 mm, 0.3 mm), r = 0.5 mm: only the sample at 50 mm is inside
///   (d = 0.3 mm), g = (1 - 0.3/0.5) / 100 = 0.004;
/// - circle at (50 mm, 0), r = 2.5 mm: samples 48..52 mm give 0.2 + 0.6 + 1 + 0.6 + 0.2,
///   g = 2.6 / 100 = 0.026;
/// - rectangle over 48.5..51.5 mm: 3 samples inside, g = 3.
///
/// The objective stays the segment's length 0.099 m: the obstacles no longer weigh on it.
#[test]
fn a_point_crossing_obstacles_has_the_hand_computed_constraint_values() {
    let circles = vec![
        Circle {
            centre: [0.05, 0.0003],
            radius: 0.0005,
        },
        Circle {
            centre: [0.05, 0.0],
            radius: 0.0025,
        },
    ];
    let rect = Rect {
        min: [0.0485, -0.001],
        max: [0.0515, 0.001],
    };
    let p =
        PathTypedProblem::with_scenario(line_scenario(circles, vec![rect]), PathParams::default())
            .unwrap();
    assert_eq!(p.form().constraints, 3);
    for k in 1..=3 {
        let x = typed_point(3, &straight_points(LINE[0], LINE[1], k), 0.02);
        let (f, g) = full(&p, &x);
        assert_abs_diff_eq!(f, 0.099, epsilon = 1e-15);
        assert_abs_diff_eq!(g[0], 0.004, epsilon = 1e-14);
        assert_abs_diff_eq!(g[1], 0.026, epsilon = 1e-14);
        assert_eq!(g[2], 3.0);
        assert_eq!(p.evaluate(&x), f);
        let b = p.breakdown(&x);
        assert_eq!(measure(&b, "k"), k as f64);
        assert_eq!(measure(&b, "length"), f);
        assert_eq!(measure(&b, "ob_rect_1"), 3.0);
    }
    // Away from every obstacle (an arc below y = -3 mm), all constraints are 0.
    let x = typed_point(3, &[0.03, 0.05, 0.07, -0.01, -0.012, -0.01], 0.0);
    let (_, g) = full(&p, &x);
    assert_eq!(g, [0.0; 3]);
}

/// k is an integer variable in [1, n]: the bounds say so, a non-integral k is not
/// admissible (optimisers that claim integers never ask one) and rounds to the nearest
/// integer (as bbob-mixint rounds, for the `relax` adaptation); out of [1, n] or a wrong
/// dimension is NaN, not a panic.
#[test]
fn the_number_of_control_points_is_an_integer_variable() {
    let p = PathTypedProblem::new(PathParams {
        n: 4,
        ..PathParams::scenario("s3")
    })
    .unwrap();
    let b = p.bounds();
    assert_eq!(b.dim(), 9);
    assert_eq!(b.domain(0), &Domain::Integer);
    assert_eq!((b.lower()[0], b.upper()[0]), (1.0, 4.0));
    assert!((1..9).all(|j| b.domain(j) == &Domain::Continuous));
    assert_eq!(&b.lower()[1..], [0.0; 8]);
    assert_eq!(&b.upper()[1..], [0.1; 8]);
    assert_eq!(
        p.variable_names(),
        ["k", "fx1", "fx2", "fx3", "fx4", "fy1", "fy2", "fy3", "fy4"]
    );
    let mut x = typed_point(4, &[0.02, 0.03, 0.05, 0.06], 0.08);
    assert_eq!(b.inadmissible(&x), None);
    let at_2 = full(&p, &x);
    for k in [1.6, 2.4, 2.0 + 1e-9] {
        x[0] = k;
        assert_eq!(b.inadmissible(&x), Some(0), "{k}");
        assert_eq!(full(&p, &x), at_2, "{k}");
    }
    x[0] = 3.0;
    assert_ne!(full(&p, &x).0, at_2.0, "k = 3 uses another point");
    for k in [0.0, 4.6, f64::NAN] {
        x[0] = k;
        let (f, g) = full(&p, &x);
        assert!(f.is_nan() && g.iter().all(|v| v.is_nan()), "{k}");
    }
    assert!(p.evaluate(&x[..8]).is_nan());
}

#[test]
fn bad_parameters_are_refused_naming_the_key() {
    for (params, key) in [
        (
            PathParams {
                n: 1,
                ..PathParams::default()
            },
            "n",
        ),
        (
            PathParams {
                n: 65,
                ..PathParams::default()
            },
            "n",
        ),
        (
            PathParams {
                alpha: 10.0,
                ..PathParams::default()
            },
            "alpha",
        ),
        (
            PathParams {
                beta: 0.0,
                ..PathParams::default()
            },
            "beta",
        ),
        (
            PathParams {
                nop: 1,
                ..PathParams::default()
            },
            "nop",
        ),
    ] {
        let e = PathTypedProblem::new(params).unwrap_err().to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
}
