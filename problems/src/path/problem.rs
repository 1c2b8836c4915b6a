//! The path-planning problem: parameters, construction and the [`Problem`] interface.

use super::clearance::curve_clearance;
use super::cost::{CostParts, Penalties, Sampler, combine, knots, walk};
use super::obstacle::{Obstacle, obstacle_labels};
use super::random::RandomScenario;
use super::scenario::Scenario;
use super::shortest::{ShortestPath, shortest_path};
use super::spline::PlanarSpline;
use super::tracking::{SplineOf, clearance_among, smc_trackings};
use crate::curve::Curve;
use crate::robot::SmcTracking;
use optbench_core::{Bounds, Downstream, Error, Figure, Measure, Problem, Result, Shape};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// The largest number of control points (the spline's construction is a dense
/// `(n + 2)`-square solve per basis function, done once).
pub const MAX_N: usize = 64;

/// The largest number of samples.
pub const MAX_NOP: usize = 1_000_000;

/// A continuous curve counts as colliding when it enters an obstacle deeper than this
/// (metres): 1 pm, far below any physical meaning and far above rounding.
pub const COLLISION_TOLERANCE: f64 = 1e-12;

/// Parameters of [`PathProblem`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PathParams {
    /// The scenario: `"s1"`, `"s2"`, `"s3"` (the paper's, embedded), `"random"` (drawn
    /// from `seed`, `circles`, `rects`, `circle_radius`, `rect_size`, `min_separation`), or
    /// the path of a TOML scenario file (format in [`super::scenario`]; this crate opens the
    /// path as given: optbench resolves a relative path in an experiment file against that
    /// file's directory, and on the command line against the current directory).
    /// Default `"s1"`.
    pub scenario: String,
    /// Number of free control points, `1..=64`. Default 3 (the paper's).
    pub n: usize,
    /// Number of samples of the spline, `2..=1_000_000`. Default 100
    /// (**\[reconstruction\]**: the paper's value is illegible).
    pub nop: usize,
    /// Fixed penalty weight alpha of eq. 69, finite `>= 0`. Default 1000.
    pub alpha: f64,
    /// Length-scaled penalty weight beta of eq. 69, finite `>= 0`. Default 100.
    pub beta: f64,
    /// Radius of the tool carried by the platform (m); every obstacle grows by it.
    /// Finite `>= 0`. Default 0.
    pub tool_radius: f64,
    /// Random scenarios only: the generator's seed. Default 0.
    pub seed: u64,
    /// Random scenarios only: number of circles. Default 3. `circles + rects` is at most
    /// [`super::MAX_OBSTACLES`] (200).
    pub circles: usize,
    /// Random scenarios only: number of rectangles. Default 1.
    pub rects: usize,
    /// Random scenarios only: `[min, max]` radius of the circles (m), `0 < min <= max`.
    /// Default `[0.005, 0.02]` (the paper's circles have 0.015 and 0.02).
    pub circle_radius: [f64; 2],
    /// Random scenarios only: `[min, max]` width and height of the rectangles (m),
    /// `0 < min <= max`. Default `[0.01, 0.03]` (the paper's is 0.03 x 0.017).
    pub rect_size: [f64; 2],
    /// Random scenarios only: least distance from start to goal (m), `0 <= d <= 0.1`.
    /// Default 0.05 (the paper's are 0.079 and 0.058).
    pub min_separation: f64,
    /// The downstream tracking check's constant orientation reference `phi_d` (rad),
    /// overriding the scenario's `[tracking]` value (0.06, 0.08, 0.1 in s1, s2, s3, as the
    /// paper's simulations 1-3). Default `None`: the scenario's. It does not change the
    /// cost.
    pub phi_d: Option<f64>,
}

impl Default for PathParams {
    fn default() -> Self {
        PathParams {
            scenario: "s1".into(),
            n: 3,
            nop: 100,
            alpha: 1000.0,
            beta: 100.0,
            tool_radius: 0.0,
            seed: 0,
            circles: 3,
            rects: 1,
            circle_radius: [0.005, 0.02],
            rect_size: [0.01, 0.03],
            min_separation: 0.05,
            phi_d: None,
        }
    }
}

impl PathParams {
    /// The defaults with another scenario (`"s2"`, a file path, ...).
    pub fn scenario(scenario: &str) -> Self {
        PathParams {
            scenario: scenario.into(),
            ..Self::default()
        }
    }

    /// Checks every parameter; the error names the first offending one.
    ///
    /// # Errors
    /// [`Error::Param`] naming the key, its value and what is allowed.
    pub fn check(&self) -> Result<()> {
        if !(1..=MAX_N).contains(&self.n) {
            return Err(Error::param("n", self.n, "an integer in 1..=64"));
        }
        if !(2..=MAX_NOP).contains(&self.nop) {
            return Err(Error::param("nop", self.nop, "an integer in 2..=1000000"));
        }
        for (key, v) in [
            ("alpha", self.alpha),
            ("beta", self.beta),
            ("tool_radius", self.tool_radius),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::param(key, v, "a finite number >= 0"));
            }
        }
        for (key, [lo, hi]) in [
            ("circle_radius", self.circle_radius),
            ("rect_size", self.rect_size),
        ] {
            if !(lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi) {
                return Err(Error::param(
                    key,
                    format!("[{lo}, {hi}]"),
                    "[min, max] with 0 < min <= max, finite",
                ));
            }
        }
        if !(0.0..=0.1).contains(&self.min_separation) {
            return Err(Error::param(
                "min_separation",
                self.min_separation,
                "a number in [0, 0.1]",
            ));
        }
        Ok(())
    }

    /// The scenario these parameters name (built-in, random or a file).
    ///
    /// # Errors
    /// Invalid parameters, or the scenario's [`super::ScenarioError`] (file and key).
    pub fn load_scenario(&self) -> Result<Scenario> {
        self.check()?;
        let scenario = match self.scenario.as_str() {
            "random" => RandomScenario {
                seed: self.seed,
                circles: self.circles,
                rects: self.rects,
                circle_radius: self.circle_radius,
                rect_size: self.rect_size,
                min_separation: self.min_separation,
            }
            .generate(self.tool_radius)?,
            name => match Scenario::builtin(name) {
                Some(s) => s?,
                None => Scenario::from_file(Path::new(name))?,
            },
        };
        Ok(scenario)
    }
}

/// The paper's spline path-planning cost (PAPER.md section 2, eqs. 62-78) on one
/// scenario, with exact quality measures of any decision vector.
///
/// Decision vector `x = [fx1..fxn, fy1..fyn]`: the free control points of the
/// not-a-knot spline through start, the control points and goal at knots `j / (n + 1)`.
/// Cost: `L (1 + beta OB) + alpha OB` with `L` the polyline length of `nop` samples and
/// `OB` the sum of circle penalties (mean of `max(1 - d/r, 0)` over all samples) and
/// rectangle penalties (count of samples `2..nop` strictly inside), all obstacles grown by
/// the tool radius.
///
/// ```
/// use optbench_core::Problem;
/// use optbench_problems::path::{PathParams, PathProblem};
/// let p = PathProblem::new(PathParams::scenario("s1")).unwrap();
/// // Control points on the straight segment from start to goal: L = |goal - start|.
/// let (s, g) = ([0.01, 0.01], [0.038, 0.084]);
/// let k = [0.25, 0.5, 0.75];
/// let x: Vec<f64> = (0..2).flat_map(|a| k.map(|k| s[a] + k * (g[a] - s[a]))).collect();
/// assert!((p.evaluate(&x) - 0.0791201617794).abs() < 1e-12);
/// assert_eq!(p.optimum(), Some(0.028f64.hypot(0.074)));
/// ```
#[derive(Debug, Clone)]
pub struct PathProblem {
    id: String,
    params: PathParams,
    scenario: Scenario,
    /// The obstacles grown by the tool radius: what the cost and the measures use.
    grown: Vec<Obstacle>,
    labels: Vec<String>,
    bounds: Bounds,
    knots: Vec<f64>,
    sampler: Sampler,
    penalties: Penalties,
    shortest: ShortestPath,
    /// The straight segment's decision vector, when its samples are collision-free.
    straight_optimum: Option<Vec<f64>>,
    /// The downstream checks, SMC tracking of the spline: the scenario's switching law
    /// first, then the paper's `sgn` (shared, they are not `Clone`).
    tracking: Arc<[SmcTracking]>,
}

impl PathProblem {
    /// Builds the problem the parameters describe.
    ///
    /// # Errors
    /// Invalid parameters (naming the key), or an invalid scenario (naming the file and
    /// key), or start or goal inside an obstacle grown by the tool radius.
    pub fn new(params: PathParams) -> Result<Self> {
        let scenario = params.load_scenario()?;
        Self::with_scenario(scenario, params)
    }

    /// Builds the problem on a given scenario; `params.scenario` is ignored.
    ///
    /// # Errors
    /// As [`PathProblem::new`].
    pub fn with_scenario(scenario: Scenario, params: PathParams) -> Result<Self> {
        params.check()?;
        scenario.check_clear(params.tool_radius)?;
        let n = params.n;
        let grown: Vec<Obstacle> = scenario
            .obstacles()
            .iter()
            .map(|o| o.grown(params.tool_radius))
            .collect();
        let [xl, xu] = scenario.x_range();
        let [yl, yu] = scenario.y_range();
        let bounds = Bounds::new(
            [vec![xl; n], vec![yl; n]].concat(),
            [vec![xu; n], vec![yu; n]].concat(),
        )?;
        let sampler = Sampler::new(n, params.nop, scenario.start(), scenario.goal())?;
        let knots = knots(n);
        let mut tracking_config = scenario.tracking().clone();
        if let Some(phi_d) = params.phi_d {
            tracking_config.phi_d = phi_d;
        }
        let tracking = smc_trackings(
            tracking_config,
            SplineOf::new(&knots, scenario.start(), scenario.goal()),
            grown.clone(),
        )?
        .into();
        let mut p = PathProblem {
            id: format!("path-{}", scenario.name()),
            labels: obstacle_labels(&grown),
            penalties: Penalties::new(&grown),
            shortest: shortest_path(scenario.start(), scenario.goal(), &grown),
            params,
            scenario,
            grown,
            bounds,
            knots,
            sampler,
            straight_optimum: None,
            tracking,
        };
        let straight = p.straight();
        if p.parts(&straight, |_, _| {}).ob == 0.0 {
            p.straight_optimum = Some(straight);
        }
        Ok(p)
    }

    /// The control points evenly spaced on the segment from start to goal, at the knots.
    fn straight(&self) -> Vec<f64> {
        let (s, g) = (self.scenario.start(), self.scenario.goal());
        let inner = &self.knots[1..=self.params.n];
        (0..2)
            .flat_map(|a| inner.iter().map(move |k| s[a] + k * (g[a] - s[a])))
            .collect()
    }

    /// The checked parameters.
    pub fn params(&self) -> &PathParams {
        &self.params
    }

    /// The scenario (obstacles as given, not grown).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The obstacles grown by the tool radius, as the cost sees them: circles first, then
    /// rectangles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.grown
    }

    /// The knots `j / (n + 1)`, `j = 0..=n+1`.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The true shortest collision-free path among the grown obstacles (computed once).
    pub fn shortest_path(&self) -> &ShortestPath {
        &self.shortest
    }

    /// The spline of decision vector `x` (through start, the control points and goal).
    ///
    /// # Errors
    /// [`Error::Param`] if `x` does not have `2 n` finite entries.
    pub fn spline(&self, x: &[f64]) -> Result<PlanarSpline> {
        SplineOf::new(&self.knots, self.scenario.start(), self.scenario.goal()).build(x)
    }

    /// The main downstream check (SMC tracking of the spline with the scenario's
    /// switching law), for runs with other settings ([`SmcTracking::run_with`]).
    pub fn tracking(&self) -> &SmcTracking {
        &self.tracking[0]
    }

    /// Signed distance from `p` to the nearest grown obstacle: negative inside, `+inf`
    /// without obstacles.
    pub fn clearance_at(&self, p: [f64; 2]) -> f64 {
        clearance_among(&self.grown, p)
    }

    /// The cost and its parts at `x`; `per_obstacle(o, amount)` receives every penalty
    /// contribution (a circle's `1 - d/r` per sample, not yet divided by `nop`; a
    /// rectangle's 1 per sample inside). `x.len()` must be `2 n`.
    pub(super) fn parts(&self, x: &[f64], mut per_obstacle: impl FnMut(usize, f64)) -> CostParts {
        let nc = self.penalties.circles();
        let (mut circle_sum, mut inside) = (0.0, 0.0);
        let length = walk(&self.sampler, &self.penalties, x, |o, amount| {
            if o < nc {
                circle_sum += amount;
            } else {
                inside += amount;
            }
            per_obstacle(o, amount);
        });
        let ob = circle_sum / self.params.nop as f64 + inside;
        combine(length, ob, self.params.alpha, self.params.beta)
    }

    /// The cost's parts at `x`: total, `L`, `OB` and `OB` of each obstacle (in
    /// [`PathProblem::obstacles`] order); `None` if `x` has the wrong length.
    pub fn cost_parts(&self, x: &[f64]) -> Option<(CostParts, Vec<f64>)> {
        if x.len() != self.bounds.dim() {
            return None;
        }
        let mut per = vec![0.0; self.grown.len()];
        let parts = self.parts_into(x, &mut per);
        Some((parts, per))
    }

    /// The cost's parts at `x` (of length `2 n`), with the `OB` of each obstacle written
    /// to `per` (one entry per obstacle, in [`PathProblem::obstacles`] order): what
    /// [`PathProblem::cost_parts`] returns, without allocating.
    pub(super) fn parts_into(&self, x: &[f64], per: &mut [f64]) -> CostParts {
        per.fill(0.0);
        let parts = self.parts(x, |o, a| per[o] += a);
        let nc = self.penalties.circles();
        per[..nc]
            .iter_mut()
            .for_each(|v| *v /= self.params.nop as f64);
        parts
    }
}

impl Problem for PathProblem {
    fn id(&self) -> &str {
        &self.id
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> f64 {
        if x.len() != self.bounds.dim() {
            return f64::NAN;
        }
        self.parts(x, |_, _| {}).cost
    }

    /// `|goal - start|` when the straight segment's samples touch no obstacle: every
    /// spline starts at start and ends at goal, so `L >= |goal - start|` and `OB >= 0`;
    /// the straight control points attain it. Otherwise unknown (`None`).
    fn optimum(&self) -> Option<f64> {
        self.straight_optimum.as_ref().map(|_| {
            let (s, g) = (self.scenario.start(), self.scenario.goal());
            (g[0] - s[0]).hypot(g[1] - s[1])
        })
    }

    fn optimum_location(&self) -> Option<Vec<f64>> {
        self.straight_optimum.clone()
    }

    fn variable_names(&self) -> Vec<String> {
        let n = self.params.n;
        (1..=n)
            .map(|j| format!("fx{j}"))
            .chain((1..=n).map(|j| format!("fy{j}")))
            .collect()
    }

    /// `cost`, `length` (L), `ob` (OB), then `ob_circle_1`, ..., `ob_rect_1`, ...
    fn breakdown(&self, x: &[f64]) -> Vec<Measure> {
        let Some((parts, per)) = self.cost_parts(x) else {
            return vec![Measure::new("cost", f64::NAN)];
        };
        let mut out = vec![
            Measure::new("cost", parts.cost),
            Measure::new("length", parts.length),
            Measure::new("ob", parts.ob),
        ];
        out.extend(
            self.labels
                .iter()
                .zip(per)
                .map(|(l, v)| Measure::new(format!("ob_{l}"), v)),
        );
        out
    }

    /// Of the continuous spline, against the grown obstacles (each measure carries its
    /// unit: `m`, or `1` for flags and ratios):
    /// - `clearance_circle_1`, ..., `clearance_rect_1`, ...: least signed distance from the
    ///   curve to each obstacle (m; negative = depth inside), by dense sampling and local
    ///   refinement;
    /// - `min_clearance`: the least of them (`+inf` without obstacles);
    /// - `continuous_collides`: 1 if the curve enters an obstacle deeper than
    ///   [`COLLISION_TOLERANCE`];
    /// - `sampled_free_but_collides`: 1 if the sampled cost says collision-free (`OB = 0`)
    ///   while the continuous curve collides;
    /// - `length_sampled`: the cost's `L`; `length_continuous`: the curve's arc length;
    /// - `shortest_path_length`: the true shortest collision-free path among the grown
    ///   obstacles (`+inf` if none);
    /// - `gap_abs = length_continuous - shortest_path_length` and
    ///   `gap_rel = gap_abs / shortest_path_length`.
    fn quality(&self, x: &[f64]) -> Vec<Measure> {
        let (Some((parts, _)), Ok(spline)) = (self.cost_parts(x), self.spline(x)) else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(self.grown.len() + 9);
        let mut min = f64::INFINITY;
        for (o, label) in self.grown.iter().zip(&self.labels) {
            let (c, _) = curve_clearance(&spline, o);
            min = min.min(c);
            out.push(Measure::with_unit(format!("clearance_{label}"), c, "m"));
        }
        let collides = min < -COLLISION_TOLERANCE;
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let continuous = spline.arc_length();
        let shortest = self.shortest.length;
        out.extend([
            Measure::with_unit("min_clearance", min, "m"),
            Measure::with_unit("continuous_collides", flag(collides), "1"),
            Measure::with_unit(
                "sampled_free_but_collides",
                flag(parts.ob == 0.0 && collides),
                "1",
            ),
            Measure::with_unit("length_sampled", parts.length, "m"),
            Measure::with_unit("length_continuous", continuous, "m"),
            Measure::with_unit("shortest_path_length", shortest, "m"),
            Measure::with_unit("gap_abs", continuous - shortest, "m"),
            Measure::with_unit("gap_rel", (continuous - shortest) / shortest, "1"),
        ]);
        out
    }

    /// `smc_tracking`: SMC tracking of the spline by the 3-RPR robot (PAPER.md sections
    /// 5-7), with the scenario's `[tracking]` settings and `phi_d` override.
    fn downstream(&self) -> Option<&dyn Downstream> {
        Some(self.tracking())
    }

    /// `smc_tracking`, then `smc_tracking_sgn`: the same settings with the paper's pure
    /// `sgn` (eq. 54) instead of the boundary layer, which chatters (left out when the
    /// scenario's `[tracking]` already switches by `sgn`).
    fn downstream_checks(&self) -> Vec<&dyn Downstream> {
        self.tracking.iter().map(|c| c as &dyn Downstream).collect()
    }

    /// The obstacles (grown, and as given when the tool radius is positive), the shortest
    /// collision-free path, the spline (1001 points), its `nop` samples, the control
    /// points, start and goal. Extent: the control box and everything drawn but the
    /// obstacles, with a 5 % margin.
    fn figure(&self, x: &[f64]) -> Option<Figure> {
        let spline = self.spline(x).ok()?;
        let n = self.params.n;
        let pt = |p: [f64; 2]| (p[0], p[1]);
        let mut shapes = Vec::new();
        let grown = self.params.tool_radius > 0.0;
        let layers: &[(&[Obstacle], &str)] = if grown {
            &[
                (&self.grown, " grown by the tool radius"),
                (self.scenario.obstacles(), ""),
            ]
        } else {
            &[(&self.grown, "")]
        };
        for (obstacles, suffix) in layers {
            for (o, label) in obstacles.iter().zip(&self.labels) {
                let label = format!("{}{suffix}", label.replace('_', " "));
                shapes.push(match o {
                    Obstacle::Circle(c) => Shape::Circle {
                        label,
                        centre: pt(c.centre),
                        radius: c.radius,
                    },
                    Obstacle::Rect(r) => Shape::Rect {
                        label,
                        min: pt(r.min),
                        max: pt(r.max),
                    },
                });
            }
        }
        let curve: Vec<(f64, f64)> = (0..=1000)
            .map(|i| pt(spline.position(i as f64 / 1000.0)))
            .collect();
        let samples: Vec<(f64, f64)> = self.sampler.points(x).into_iter().map(pt).collect();
        let controls: Vec<(f64, f64)> = (0..n).map(|j| (x[j], x[n + j])).collect();
        let shortest: Vec<(f64, f64)> = self.shortest.points.iter().map(|&p| pt(p)).collect();
        let (s, g) = (self.scenario.start(), self.scenario.goal());
        let [xl, xu] = self.scenario.x_range();
        let [yl, yu] = self.scenario.y_range();
        let (mut lo, mut hi) = ((xl, yl), (xu, yu));
        for &(px, py) in curve.iter().chain(&shortest) {
            lo = (lo.0.min(px), lo.1.min(py));
            hi = (hi.0.max(px), hi.1.max(py));
        }
        let margin = (0.05 * (hi.0 - lo.0), 0.05 * (hi.1 - lo.1));
        shapes.extend([
            Shape::Line {
                label: "shortest collision-free path".into(),
                points: shortest,
            },
            Shape::Line {
                label: "spline".into(),
                points: curve,
            },
            Shape::Points {
                label: format!("samples (nop = {})", self.params.nop),
                points: samples,
            },
            Shape::Points {
                label: "control points".into(),
                points: controls,
            },
            Shape::Points {
                label: "start".into(),
                points: vec![pt(s)],
            },
            Shape::Points {
                label: "goal".into(),
                points: vec![pt(g)],
            },
        ]);
        Some(Figure {
            title: format!("path planning, scenario {}", self.scenario.name()),
            axes: ("x [m]".into(), "y [m]".into()),
            extent: (
                (lo.0 - margin.0, hi.0 + margin.0),
                (lo.1 - margin.1, hi.1 + margin.1),
            ),
            shapes,
        })
    }
}
