//! Sliding mode tracking on the true plant (PAPER.md sections 5-7): the default gains
//! pass the documented verdict on scenario 1, a too small gain and the paper's sgn fail
//! it, and each criterion of the verdict can fail.
//!
//! Only the first test simulates the whole scenario 1 path (9.9 s simulated, several
//! seconds in a debug build); the others stop after 1.5 s or follow a 1 cm segment.

use approx::assert_relative_eq;
use optbench_core::Downstream;
use optbench_problems::curve::Curve;
use optbench_problems::robot::{SmcTracking, Switching, Thresholds, TrackingConfig, track};

#[path = "robot_support/curves.rs"]
mod curves;
use curves::{Cubic, GOAL, Segment};

fn no_obstacles(_: [f64; 2]) -> f64 {
    f64::INFINITY
}

/// The first 1.5 s of scenario 1 (reaching phase and steady tracking, no stop).
fn first_seconds(config: TrackingConfig) -> TrackingConfig {
    TrackingConfig {
        duration: Some(1.5),
        ..config
    }
}

/// A 1 cm segment straight up from scenario 1's start: 1 s of motion, then `hold`.
fn short_segment() -> Segment {
    Segment {
        a: [0.01, 0.01],
        b: [0.01, 0.02],
    }
}

fn metric(v: &optbench_core::Verdict, name: &str) -> f64 {
    v.metric(name).unwrap_or_else(|| panic!("no metric {name}"))
}

#[test]
fn default_gains_track_scenario_1_within_the_documented_bounds() {
    let config = TrackingConfig::default();
    let t = Thresholds::default();
    let tr = track(&Segment::scenario1(), &no_obstacles, &config).unwrap();
    let m = &tr.metrics;
    assert!(tr.verdict.passed, "{:?}", tr.verdict.failures);
    assert!(tr.verdict.failures.is_empty());
    // The path is 0.07912 m at 0.01 m/s, then the documented 2 s hold.
    assert_relative_eq!(m.path_time, 7.912, epsilon = 1e-3);
    assert_relative_eq!(m.duration, m.path_time + 2.0, epsilon = 1e-3);
    assert!(!m.diverged);
    let settling = m.settling_time.unwrap();
    assert!(
        settling > 0.0 && settling <= t.max_settling_time,
        "{settling}"
    );
    assert!(m.max_position_error <= t.max_position_error);
    assert!(m.rms_position_error < 0.2 * t.max_position_error, "{m:?}");
    assert!(m.max_orientation_error <= t.max_orientation_error);
    // The reference stops dead at the goal: a visible jolt, reported, within the bound.
    assert!(m.max_position_error_after_stop > 1e-5, "{m:?}");
    assert!(m.max_position_error_after_stop <= t.max_position_error);
    // The integral term removes the steady error of the constant 10 N / 2 N load.
    assert!(m.final_position_error < 1e-9, "{m:?}");
    let last = tr.signals.pose.last().unwrap();
    assert_relative_eq!(last[0], GOAL[0], epsilon = 1e-9);
    assert_relative_eq!(last[1], GOAL[1], epsilon = 1e-9);
    assert_relative_eq!(last[2], config.phi_d, epsilon = 1e-9);
    // Forces: at least the ~12 N that holding the load at the goal takes (statics,
    // PAPER.md section 7), under the 20 N actuator limit, and smooth.
    assert!((12.0..=t.force_limit).contains(&m.peak_force), "{m:?}");
    assert!(m.rms_force <= t.rms_force_limit);
    assert!(m.chattering < 0.1 * t.chattering_limit, "{m:?}");
    // The motion stays in the stroke range and away from the phi = 0 singularity.
    assert!(m.min_stroke >= 0.0 && m.max_stroke <= 0.2);
    assert!(m.min_det_j_rho > t.min_det_j_rho);
    assert!(m.min_clearance.is_infinite());
    assert!(tr.verdict.metrics.iter().all(|x| x.name != "min_clearance"));
    // PAPER.md section 7 reports an independent simulation of the same model with these
    // gains: within 0.072 mm after 1 s, RMS 0.005 mm, 14.4 N peak force.
    let sig = &tr.signals;
    let after_1s: Vec<f64> = (0..sig.time.len())
        .filter(|&i| sig.time[i] >= 1.0)
        .map(|i| sig.position_error(i))
        .collect();
    let max = after_1s.iter().copied().fold(0.0, f64::max);
    let rms = (after_1s.iter().map(|e| e * e).sum::<f64>() / after_1s.len() as f64).sqrt();
    assert_relative_eq!(max, 0.072e-3, max_relative = 0.02);
    assert_relative_eq!(rms, 0.005e-3, max_relative = 0.2);
    assert_relative_eq!(m.peak_force, 14.4, max_relative = 0.01);
}

#[test]
fn default_gains_track_a_curved_path_at_phi_d_0_1() {
    // An S-shaped cubic from scenario 1's start (tangent (0, 0.02) -> (0, 0.02), bulging
    // 5 mm sideways), tracked as in the paper's simulation 3 (phi_d = 0.1).
    let s_curve = Cubic {
        cx: [0.01, 0.0, 0.03, -0.02],
        cy: [0.01, 0.02, 0.0, 0.0],
    };
    let config = TrackingConfig {
        hold: 0.5,
        ..TrackingConfig::paper_case(3).unwrap()
    };
    let tr = track(&s_curve, &no_obstacles, &config).unwrap();
    assert!(tr.verdict.passed, "{:?}", tr.verdict.failures);
    let last = tr.signals.pose.last().unwrap();
    assert_relative_eq!(last[2], 0.1, epsilon = 1e-5);
    assert_relative_eq!(last[0], 0.02, epsilon = 1e-5);
    assert_relative_eq!(last[1], 0.03, epsilon = 1e-5);
}

#[test]
fn a_gain_below_the_unmodelled_load_never_settles() {
    // PAPER.md section 7: K must exceed the ~33 m/s^2 the unmodelled load imposes.
    let bad = first_seconds(TrackingConfig {
        k: [20.0; 3],
        ..TrackingConfig::default()
    });
    let tr = track(&Segment::scenario1(), &no_obstacles, &bad).unwrap();
    assert!(!tr.verdict.passed);
    assert!(tr.metrics.settling_time.is_none());
    assert!(tr.metrics.final_position_error > 0.01, "{:?}", tr.metrics);
    assert!(
        tr.verdict
            .failures
            .iter()
            .any(|f| f.contains("did not settle")),
        "{:?}",
        tr.verdict.failures
    );
    assert_eq!(metric(&tr.verdict, "settled"), 0.0);
    // Undefined measures are left out rather than written as NaN.
    let names: Vec<&str> = tr.verdict.metrics.iter().map(|m| m.name.as_str()).collect();
    assert!(!names.contains(&"settling_time") && !names.contains(&"max_position_error"));
    assert!(names.contains(&"final_position_error") && names.contains(&"peak_force"));
    assert!(tr.verdict.metrics.iter().all(|m| m.value.is_finite()));
    // The same run with the default K = 50 settles well within it.
    let good = first_seconds(TrackingConfig::default());
    let tr = track(&Segment::scenario1(), &no_obstacles, &good).unwrap();
    assert!(tr.verdict.passed, "{:?}", tr.verdict.failures);
    assert_eq!(metric(&tr.verdict, "settled"), 1.0);
}

#[test]
fn sgn_chatters_far_more_than_the_boundary_layer() {
    let layer = first_seconds(TrackingConfig::default());
    let sign = first_seconds(TrackingConfig {
        switching: Switching::Sign,
        ..TrackingConfig::default()
    });
    let smooth = track(&Segment::scenario1(), &no_obstacles, &layer).unwrap();
    let rough = track(&Segment::scenario1(), &no_obstacles, &sign).unwrap();
    let (a, b) = (smooth.metrics.chattering, rough.metrics.chattering);
    // PAPER.md section 7: sgn at 1 kHz chatters by about +-M K, ~5e4 N/s.
    assert!(b > 1e4, "sgn chattering {b}");
    assert!(b > 100.0 * a, "sgn {b} vs boundary layer {a}");
    assert!(
        rough
            .verdict
            .failures
            .iter()
            .any(|f| f.contains("chattering"))
    );
    assert!(
        !smooth
            .verdict
            .failures
            .iter()
            .any(|f| f.contains("chattering"))
    );
    // A layer below the sampled-stability bound Ts K 0.73 / 2 ~ 0.018 chatters too
    // (PAPER.md section 7); one above it does not.
    for (phi, chatters) in [(0.008, true), (0.05, false)] {
        let config = first_seconds(TrackingConfig {
            switching: Switching::BoundaryLayer { phi: [phi; 3] },
            ..TrackingConfig::default()
        });
        let c = track(&Segment::scenario1(), &no_obstacles, &config)
            .unwrap()
            .metrics
            .chattering;
        assert_eq!(
            c > Thresholds::default().chattering_limit,
            chatters,
            "Phi {phi}: {c}"
        );
    }
}

#[test]
fn an_obstacle_on_the_path_is_a_collision() {
    let config = TrackingConfig {
        hold: 0.2,
        ..TrackingConfig::default()
    };
    let seg = short_segment();
    // A 2 mm circle centred on the segment.
    let on_path = |p: [f64; 2]| (p[0] - 0.01).hypot(p[1] - 0.015) - 0.002;
    let tr = track(&seg, &on_path, &config).unwrap();
    assert!(tr.metrics.min_clearance < 0.0);
    assert!(tr.verdict.failures.iter().any(|f| f.contains("obstacle")));
    // A 5 mm circle 2 cm to the right: 15 mm from the reference, less from the executed
    // motion, which the unmodelled 10 N push swings a few mm to the right while the
    // controller reaches the surface.
    let beside = |p: [f64; 2]| (p[0] - 0.03).hypot(p[1] - 0.015) - 0.005;
    let tr = track(&seg, &beside, &config).unwrap();
    let executed = tr
        .signals
        .pose
        .iter()
        .map(|q| beside([q[0], q[1]]))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(tr.metrics.min_clearance, executed);
    assert!((0.005..0.015).contains(&executed), "{executed}");
    assert!(!tr.verdict.failures.iter().any(|f| f.contains("obstacle")));
    assert_relative_eq!(
        metric(&tr.verdict, "min_clearance"),
        tr.metrics.min_clearance
    );
}

#[test]
fn an_orientation_near_phi_0_fails_the_singularity_criterion() {
    // |det J_rho| ~ 0.17 |phi| (PAPER.md section 6): phi_d = 0.02 gives ~0.0035 < 0.005.
    let config = TrackingConfig {
        phi_d: 0.02,
        hold: 0.2,
        ..TrackingConfig::default()
    };
    let tr = track(&short_segment(), &no_obstacles, &config).unwrap();
    // The steady value, or less where the transient undershoots phi_d.
    assert!(tr.metrics.min_det_j_rho < 0.18 * 0.02, "{:?}", tr.metrics);
    let steady = tr.signals.pose.last().unwrap()[2];
    assert_relative_eq!(steady, 0.02, epsilon = 1e-4);
    assert!(tr.verdict.failures.iter().any(|f| f.contains("det J_rho")));
}

#[test]
fn strokes_outside_the_allowed_range_fail() {
    // Leg 2 (base joint at the top, (0.05, 0.05 + 0.66/sqrt 3)) is longest near the
    // bottom of the box: near (0.01, 0.005) its stroke is about 0.17 m.
    let config = TrackingConfig {
        hold: 0.2,
        thresholds: Thresholds {
            stroke_range: [0.0, 0.15],
            ..Thresholds::default()
        },
        ..TrackingConfig::default()
    };
    let tr = track(&short_segment(), &no_obstacles, &config).unwrap();
    let a2 = [0.05, 0.05 + 0.66 / 3f64.sqrt()];
    // Platform joint C_2 = P + r (cos(pi/2 + phi), sin(pi/2 + phi)) at the initial pose.
    let (r, phi) = (0.1 / 3f64.sqrt(), 0.05f64);
    let c2 = [
        0.01 + r * (std::f64::consts::FRAC_PI_2 + phi).cos(),
        0.005 + r * (std::f64::consts::FRAC_PI_2 + phi).sin(),
    ];
    let stroke0 = (c2[0] - a2[0]).hypot(c2[1] - a2[1]) - 0.2;
    assert!(tr.metrics.max_stroke >= stroke0 - 1e-12 && stroke0 > 0.15);
    assert!(tr.verdict.failures.iter().any(|f| f.contains("strokes")));
}

#[test]
fn a_singular_start_is_reported_not_a_panic() {
    // At phi = 0 the controller's J_rho is singular: the forces blow up.
    let config = TrackingConfig {
        initial_pose: [0.05, 0.05, 0.0],
        phi_d: 0.0,
        duration: Some(0.2),
        ..TrackingConfig::default()
    };
    let tr = track(&short_segment(), &no_obstacles, &config).unwrap();
    assert!(!tr.verdict.passed);
    let f = &tr.verdict.failures;
    assert!(f.iter().any(|f| f.contains("det J_rho")), "{f:?}");
    assert!(f.iter().any(|f| f.contains("peak force")), "{f:?}");
}

#[test]
fn smc_tracking_is_a_downstream_check_with_the_papers_charts() {
    let config = TrackingConfig {
        hold: 0.5,
        ..TrackingConfig::default()
    };
    let check = SmcTracking::new(
        config.clone(),
        Box::new(|x: &[f64]| -> optbench_core::Result<Box<dyn Curve>> {
            Ok(Box::new(Segment {
                a: [x[0], x[1]],
                b: [x[2], x[3]],
            }))
        }),
        Box::new(no_obstacles),
    )
    .unwrap();
    assert_eq!(check.id(), "smc_tracking");
    let v = check.check(&[0.01, 0.01, 0.01, 0.02]).unwrap();
    assert_eq!(
        v,
        track(&short_segment(), &no_obstacles, &config)
            .unwrap()
            .verdict
    );
    assert!(v.passed, "{:?}", v.failures);
    let charts: Vec<(&str, &str, &str)> = v
        .series
        .iter()
        .map(|s| (s.chart.as_str(), s.label.as_str(), s.unit.as_str()))
        .collect();
    assert_eq!(
        charts,
        [
            ("position_x", "reference", "m"),
            ("position_x", "actual", "m"),
            ("position_y", "reference", "m"),
            ("position_y", "actual", "m"),
            ("rotation", "reference", "rad"),
            ("rotation", "actual", "rad"),
            ("force_1", "actual", "N"),
            ("force_2", "actual", "N"),
            ("force_3", "actual", "N"),
        ]
    );
    // 1.5 s at 1 ms = 1501 samples, strided to at most ~1000 points with both ends.
    for s in &v.series {
        assert!((700..=1001).contains(&s.points.len()), "{}", s.points.len());
        assert_eq!(s.points[0].0, 0.0);
        assert_relative_eq!(s.points.last().unwrap().0, 1.5, epsilon = 1e-9);
    }
    let y_ref = &v.series[2].points;
    assert_relative_eq!(y_ref[0].1, 0.01);
    assert_relative_eq!(y_ref.last().unwrap().1, 0.02);
    // Invalid configurations are refused when the check is built.
    let bad = TrackingConfig {
        ts: 0.0,
        ..TrackingConfig::default()
    };
    let e = SmcTracking::new(
        bad,
        Box::new(|_| Ok(Box::new(short_segment()))),
        Box::new(no_obstacles),
    )
    .unwrap_err();
    assert!(e.to_string().contains("`ts`"), "{e}");
}

#[test]
fn config_parses_with_defaults_and_rejects_unknown_or_invalid_values() {
    let c: TrackingConfig = serde_json::from_str("{}").unwrap();
    assert_eq!(c, TrackingConfig::default());
    assert_eq!(c.switching, Switching::BoundaryLayer { phi: [0.3; 3] });
    let c: TrackingConfig =
        serde_json::from_str(r#"{"switching": "sign", "thresholds": {"force_limit": 30}}"#)
            .unwrap();
    assert_eq!(c.switching, Switching::Sign);
    assert_eq!(c.thresholds.force_limit, 30.0);
    assert_eq!(c.thresholds.chattering_limit, 1000.0);
    let c: TrackingConfig =
        serde_json::from_str(r#"{"switching": {"boundary_layer": {"phi": [0.1, 0.2, 0.3]}}}"#)
            .unwrap();
    assert_eq!(
        c.switching,
        Switching::BoundaryLayer {
            phi: [0.1, 0.2, 0.3]
        }
    );
    assert!(serde_json::from_str::<TrackingConfig>(r#"{"gain": 1}"#).is_err());
    assert!(serde_json::from_str::<TrackingConfig>(r#"{"plant": {"mass": 1}}"#).is_err());

    let invalid = |c: TrackingConfig, key: &str| {
        let e = c.check().unwrap_err().to_string();
        assert!(e.contains(&format!("`{key}`")), "{key}: {e}");
    };
    let d = TrackingConfig::default;
    invalid(TrackingConfig { substeps: 0, ..d() }, "substeps");
    invalid(
        TrackingConfig {
            speed: -0.01,
            ..d()
        },
        "speed",
    );
    invalid(
        TrackingConfig {
            duration: Some(0.0),
            ..d()
        },
        "duration",
    );
    invalid(
        TrackingConfig {
            lambda: [20.0, 0.0, 20.0],
            ..d()
        },
        "lambda[1]",
    );
    invalid(
        TrackingConfig {
            k: [50.0, 50.0, f64::NAN],
            ..d()
        },
        "k[2]",
    );
    invalid(
        TrackingConfig {
            switching: Switching::BoundaryLayer { phi: [0.0; 3] },
            ..d()
        },
        "switching.boundary_layer.phi[0]",
    );
    invalid(
        TrackingConfig {
            series_points: 1,
            ..d()
        },
        "series_points",
    );
    // Too long a run for memory is refused before anything is allocated.
    let long = TrackingConfig {
        duration: Some(1e9),
        ..d()
    };
    let e = track(&short_segment(), &no_obstacles, &long)
        .unwrap_err()
        .to_string();
    assert!(e.contains("`duration`"), "{e}");
    let mut c = d();
    c.plant.platform_inertia = 0.0;
    invalid(c, "plant.platform_inertia");
    let mut c = d();
    c.thresholds.stroke_range = [0.2, 0.0];
    invalid(c, "thresholds.stroke_range");
    let mut c = d();
    c.thresholds.max_position_error = 1e-5;
    invalid(c, "thresholds.max_position_error");
    assert!(d().check().is_ok());
}
