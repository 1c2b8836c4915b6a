//! The path problem's downstream check: SMC tracking of the spline, configured by the
//! scenario's `[tracking]` table and the `phi_d` parameter.

use optbench_core::Problem;
use optbench_problems::path::{PathParams, PathProblem};

/// Control points evenly spaced on the segment from `s` to `g` at the knots 1/4, 1/2, 3/4.
fn straight(s: [f64; 2], g: [f64; 2]) -> Vec<f64> {
    (0..2)
        .flat_map(|a| [0.25, 0.5, 0.75].map(|k| s[a] + k * (g[a] - s[a])))
        .collect()
}

#[test]
fn the_paper_scenarios_carry_the_papers_orientation_references() {
    for (s, phi) in [("s1", 0.06), ("s2", 0.08), ("s3", 0.1)] {
        let p = PathProblem::new(PathParams::scenario(s)).unwrap();
        assert_eq!(p.tracking().config().phi_d, phi, "{s}");
        assert_eq!(p.downstream().unwrap().id(), "smc_tracking");
    }
    let p = PathProblem::new(PathParams {
        phi_d: Some(0.07),
        ..PathParams::scenario("s2")
    })
    .unwrap();
    assert_eq!(p.tracking().config().phi_d, 0.07);
}

#[test]
fn a_bad_tracking_setting_names_the_file_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("mine.toml");
    std::fs::write(
        &file,
        "start = [0.01, 0.01]\ngoal = [0.05, 0.05]\n[tracking]\nspeed = -1.0\n",
    )
    .unwrap();
    let e = PathProblem::new(PathParams::scenario(file.to_str().unwrap())).unwrap_err();
    let e = e.to_string();
    assert!(
        e.contains("mine.toml") && e.contains("tracking.speed"),
        "{e}"
    );
    std::fs::write(
        &file,
        "start = [0.01, 0.01]\ngoal = [0.05, 0.05]\n[tracking]\ngain = 1.0\n",
    )
    .unwrap();
    let e = PathProblem::new(PathParams::scenario(file.to_str().unwrap()))
        .unwrap_err()
        .to_string();
    assert!(e.contains("tracking") && e.contains("gain"), "{e}");
}

#[test]
fn tracking_the_straight_segment_of_s2_collides_with_the_small_circle() {
    // Scenario 2's straight segment crosses the circle of radius 0.015 at (0.02, 0.06)
    // (PAPER.md section 2): its distance from the centre is the cross product
    // |(0.028, 0.074) x (0.02 - 0.01, 0.06 - 0.01)| / |(0.028, 0.074)| = 0.00066 / 0.07912
    // = 0.00834 m < 0.015.
    let p = PathProblem::new(PathParams::scenario("s2")).unwrap();
    let x = straight([0.01, 0.01], [0.038, 0.084]);
    let v = p.downstream().unwrap().check(&x).unwrap();
    assert!(!v.passed);
    assert!(
        v.failures.iter().any(|f| f.contains("enters an obstacle")),
        "{:?}",
        v.failures
    );
    let min_clearance = v
        .metrics
        .iter()
        .find(|m| m.name == "min_clearance")
        .unwrap()
        .value;
    // The tracked path follows the segment to within a fraction of a millimetre, so it
    // reaches about 0.015 - 0.00834 = 0.00666 m deep into the circle.
    assert!((min_clearance + 0.00666).abs() < 3e-4, "{min_clearance}");
    // The chart series of Figs. 13-21 are there.
    for chart in [
        "position_x",
        "position_y",
        "rotation",
        "force_1",
        "force_2",
        "force_3",
    ] {
        assert!(v.series.iter().any(|s| s.chart == chart), "{chart}");
    }
}

fn metric(v: &optbench_core::Verdict, name: &str) -> f64 {
    v.metric(name).unwrap_or_else(|| panic!("no metric {name}"))
}

#[test]
fn the_papers_sgn_law_is_tracked_beside_the_boundary_layer_and_chatters() {
    let p = PathProblem::new(PathParams::scenario("s1")).unwrap();
    let checks = p.downstream_checks();
    let ids: Vec<&str> = checks.iter().map(|c| c.id()).collect();
    assert_eq!(ids, ["smc_tracking", "smc_tracking_sgn"]);
    assert_eq!(p.downstream().unwrap().id(), "smc_tracking");
    // Scenario 1's optimum, the straight segment (9.9 s simulated with the hold).
    let x = straight([0.01, 0.01], [0.038, 0.084]);
    let timed = |i: usize| {
        let t = std::time::Instant::now();
        let v = checks[i].check(&x).unwrap();
        (v, t.elapsed().as_secs_f64())
    };
    let ((layer, t_layer), (sign, t_sign)) = (timed(0), timed(1));
    println!("boundary layer {t_layer:.3} s, sgn {t_sign:.3} s (this build)");
    let limit = metric(&layer, "chattering_limit");
    let (smooth, rough) = (metric(&layer, "chattering"), metric(&sign, "chattering"));
    // PAPER.md section 7: sgn at 1 kHz flips the force by about +-M K every sample
    // (~5e4 N/s of total variation); the layer Phi = 0.3 is far above the sampled
    // stability bound Ts K 0.73 / 2 ~ 0.02 and does not chatter.
    assert!(smooth < limit && rough > limit, "{smooth} vs {rough}");
    assert!(
        rough > 10.0 * smooth,
        "sgn {rough} vs boundary layer {smooth}"
    );
    assert!(
        sign.failures.iter().any(|f| f.contains("chattering")),
        "{:?}",
        sign.failures
    );
    assert!(layer.passed, "{:?}", layer.failures);
    // Precision: both settle within the 1 s limit. sgn's error after settling is bounded
    // by its quasi-sliding band: with zero-order hold, sgn keeps each |s_i| within one
    // sample's change, Ts (K + d) with d ~ 33 m/s^2 the acceleration of the unmodelled load
    // (PAPER.md section 7): 1e-3 (50 + 33) = 0.083 m/s. The error is s filtered by
    // D / (D + lambda)^2 (s = e' + 2 lambda e + lambda^2 int e), whose impulse response
    // e^{-lambda t} (1 - lambda t) has L1 norm 2 / (e lambda): |e_i| <= 2 / (e 20) 0.083
    // = 3.05 mm, and |e_xy| <= sqrt 2 of that.
    for v in [&layer, &sign] {
        assert_eq!(metric(v, "settled"), 1.0);
        assert!(metric(v, "settling_time") <= 1.0, "{:?}", v.metrics);
    }
    let band = 2.0 / (std::f64::consts::E * 20.0) * 1e-3 * (50.0 + 33.0);
    let e_sign = metric(&sign, "max_position_error");
    assert!(e_sign <= 2f64.sqrt() * band, "{e_sign}");
    // Sampled sgn never comes to rest: at the goal it keeps a limit cycle (the error does
    // not vanish), where the layer, linear near s = 0, lets the integral term remove the
    // constant load's error exactly. And sgn's +-M K switching on top of the ~12 N that
    // holding the load takes exceeds the 20 N actuator limit (README: 39 N).
    assert!(
        metric(&sign, "final_position_error") > 1e-6,
        "{:?}",
        sign.metrics
    );
    assert!(metric(&layer, "final_position_error") < 1e-9);
    assert!(metric(&sign, "peak_force") > metric(&sign, "force_limit"));
    assert!(metric(&layer, "peak_force") < metric(&layer, "force_limit"));
    // Units and headline metrics for the report.
    for v in [&layer, &sign] {
        assert!(
            v.metrics.iter().all(|m| !m.unit.is_empty()),
            "{:?}",
            v.metrics
        );
        assert_eq!(v.headline.len(), 7);
    }
    let unit = |name: &str| {
        let m = layer.metrics.iter().find(|m| m.name == name).unwrap();
        m.unit.clone()
    };
    assert_eq!(
        [
            "max_position_error",
            "settling_time",
            "max_orientation_error",
            "chattering",
            "settled"
        ]
        .map(unit),
        ["m", "s", "rad", "N/s", "1"]
    );
    // Both run in a time fit for one check per (problem, optimiser) best point.
    assert!(t_layer < 30.0 && t_sign < 30.0, "{t_layer} s, {t_sign} s");
}

#[test]
fn a_scenario_that_already_switches_by_sgn_offers_one_check() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("sign.toml");
    std::fs::write(
        &file,
        "start = [0.01, 0.01]\ngoal = [0.05, 0.05]\n[tracking]\nswitching = \"sign\"\n",
    )
    .unwrap();
    let p = PathProblem::new(PathParams::scenario(file.to_str().unwrap())).unwrap();
    let ids: Vec<&str> = p.downstream_checks().iter().map(|c| c.id()).collect();
    assert_eq!(ids, ["smc_tracking"]);
}

#[test]
fn quality_measures_carry_units() {
    let p = PathProblem::new(PathParams::scenario("s2")).unwrap();
    let q = p.quality(&straight([0.01, 0.01], [0.038, 0.084]));
    let unit = |name: &str| q.iter().find(|m| m.name == name).unwrap().unit.as_str();
    assert_eq!(unit("clearance_circle_1"), "m");
    assert_eq!(unit("min_clearance"), "m");
    assert_eq!(unit("continuous_collides"), "1");
    assert_eq!(unit("gap_abs"), "m");
    assert_eq!(unit("gap_rel"), "1");
    assert!(q.iter().all(|m| !m.unit.is_empty()));
}
