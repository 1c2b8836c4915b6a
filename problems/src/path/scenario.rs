//! Scenarios: start, goal, the search box and the obstacles, read from TOML files.
//!
//! # File format
//! ```toml
//! name = "s2"                 # optional; default: the file name without extension
//! description = "..."         # optional
//! start = [0.01, 0.01]        # required, metres; inside the box, outside every obstacle
//! goal = [0.038, 0.084]       # required, likewise, and different from start
//!
//! [bounds]                    # optional; default x = y = [0, 0.1] (PAPER.md section 2)
//! x = [0.0, 0.1]              # box of every fx variable (lower < upper)
//! y = [0.0, 0.1]              # box of every fy variable
//!
//! [[obstacles.circles]]       # any number (zero or more)
//! centre = [0.06, 0.06]
//! radius = 0.02               # > 0
//!
//! [[obstacles.rectangles]]    # any number; axis-aligned
//! min = [0.0, 0.023]          # lower-left corner
//! max = [0.03, 0.040]         # upper-right corner (> min in x and in y)
//!
//! [tracking]                  # optional: the downstream SMC tracking check's settings
//! phi_d = 0.08                # (a robot::TrackingConfig; its defaults for keys left out)
//!
//! [provenance]                # optional: where each number comes from
//! start = "paper (section 8)"
//! "obstacles.circles[1].centre" = "reconstruction: ..."
//! ```
//! Every table rejects unknown keys. Errors name the file and the key, with array
//! indices counted from 0 as in the file (`obstacles.circles[1].radius` is the second
//! circle). Provenance keys must name something the file has: `name`, `description`,
//! `start`, `goal`, `bounds`, `bounds.x`, `bounds.y`, `obstacles`, `obstacles.circles`,
//! `obstacles.rectangles`, an obstacle (`obstacles.circles[0]`) or one of its fields,
//! `tracking` or a key under it (`tracking.phi_d`).
//!
//! Start and goal may lie on an obstacle's boundary (obstacles are open sets) but not
//! inside one; the check is repeated with the obstacles grown by the tool radius when a
//! problem is built.

use super::obstacle::{Circle, Obstacle, Rect};
use crate::robot::TrackingConfig;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

/// The paper's scenarios, embedded: `(name, file as shown in errors, text)`.
const BUILTIN: [(&str, &str, &str); 3] = [
    (
        "s1",
        "problems/scenarios/s1.toml",
        include_str!("../../scenarios/s1.toml"),
    ),
    (
        "s2",
        "problems/scenarios/s2.toml",
        include_str!("../../scenarios/s2.toml"),
    ),
    (
        "s3",
        "problems/scenarios/s3.toml",
        include_str!("../../scenarios/s3.toml"),
    ),
];

/// A scenario that cannot be read or is invalid: names the file and the key.
///
/// ```
/// use optbench_problems::path::Scenario;
/// let bad = "start = [0.01, 0.01]\ngoal = [0.05, 0.05]\n\
///            [[obstacles.circles]]\ncentre = [0.03, 0.08]\nradius = -0.01\n";
/// let e = Scenario::from_toml(bad, "x.toml").unwrap_err();
/// assert_eq!(e.to_string(), "x.toml: obstacles.circles[0].radius = -0.01: must be a finite number > 0");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The file (or the name of a generated scenario).
    pub file: String,
    /// The offending key, as a path (`obstacles.rectangles[0]`); empty for the whole file.
    pub key: String,
    /// The offending value as written, if any.
    pub value: Option<String>,
    /// What is wrong or allowed.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.key.is_empty(), &self.value) {
            (true, _) => write!(f, "{}: {}", self.file, self.message),
            (false, None) => write!(f, "{}: {}: {}", self.file, self.key, self.message),
            (false, Some(v)) => write!(f, "{}: {} = {v}: {}", self.file, self.key, self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

impl From<ScenarioError> for optbench_core::Error {
    fn from(e: ScenarioError) -> Self {
        optbench_core::Error::Plugin(Box::new(e))
    }
}

/// The file's layout, before its checks.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Option<String>,
    description: Option<String>,
    #[serde(deserialize_with = "pair")]
    start: [f64; 2],
    #[serde(deserialize_with = "pair")]
    goal: [f64; 2],
    bounds: Option<RawBounds>,
    #[serde(default)]
    obstacles: RawObstacles,
    #[serde(default)]
    provenance: BTreeMap<String, String>,
    tracking: Option<TrackingConfig>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBounds {
    #[serde(deserialize_with = "pair")]
    x: [f64; 2],
    #[serde(deserialize_with = "pair")]
    y: [f64; 2],
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObstacles {
    #[serde(default)]
    circles: Vec<RawCircle>,
    #[serde(default)]
    rectangles: Vec<RawRect>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCircle {
    #[serde(deserialize_with = "pair")]
    centre: [f64; 2],
    radius: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRect {
    #[serde(deserialize_with = "pair")]
    min: [f64; 2],
    #[serde(deserialize_with = "pair")]
    max: [f64; 2],
}

/// The most obstacles (circles and rectangles together) a scenario may hold.
///
/// Building a path problem computes the shortest collision-free path (a visibility graph
/// of the obstacles), whose cost grows about as the cube of their number: measured with
/// the release build, 100 circles take 0.4 s, 200 take 2.4 s, 400 take 14 s. At 200 a
/// problem is still built in seconds.
pub const MAX_OBSTACLES: usize = 200;

/// Reads a point or range of exactly two numbers (`[x, y]`, `[lower, upper]`); a
/// longer or shorter array is an error (serde would otherwise drop the extra values).
fn pair<'de, D: serde::Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    let v: Vec<f64> = Vec::deserialize(d)?;
    <[f64; 2]>::try_from(v.as_slice()).map_err(|_| {
        serde::de::Error::invalid_length(v.len(), &"exactly two numbers, [x, y] or [lower, upper]")
    })
}

/// The working box of the paper's figures, `[0, 0.1]` m in x and y
/// **\[reconstruction, PAPER.md section 2\]**.
pub const PAPER_BOX: [f64; 2] = [0.0, 0.1];

/// A checked scenario: start, goal, the box of the control points, the obstacles
/// (circles first, then rectangles, each in file order) and the provenance notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    name: String,
    description: String,
    file: String,
    start: [f64; 2],
    goal: [f64; 2],
    x_range: [f64; 2],
    y_range: [f64; 2],
    obstacles: Vec<Obstacle>,
    provenance: BTreeMap<String, String>,
    tracking: TrackingConfig,
}

impl Scenario {
    /// Builds and checks a scenario from its parts; `file` labels it in errors.
    ///
    /// # Errors
    /// As [`Scenario::from_toml`], for the same invariants.
    pub fn new(
        name: &str,
        file: &str,
        [start, goal]: [[f64; 2]; 2],
        [x_range, y_range]: [[f64; 2]; 2],
        circles: Vec<Circle>,
        rects: Vec<Rect>,
    ) -> Result<Self, ScenarioError> {
        let obstacles = circles
            .into_iter()
            .map(Obstacle::Circle)
            .chain(rects.into_iter().map(Obstacle::Rect))
            .collect();
        let s = Scenario {
            name: name.to_owned(),
            description: String::new(),
            file: file.to_owned(),
            start,
            goal,
            x_range,
            y_range,
            obstacles,
            provenance: BTreeMap::new(),
            tracking: TrackingConfig::default(),
        };
        s.check()?;
        Ok(s)
    }

    /// One of the paper's scenarios, `"s1"`, `"s2"` or `"s3"` (embedded in the binary);
    /// `None` for any other name.
    pub fn builtin(name: &str) -> Option<Result<Self, ScenarioError>> {
        BUILTIN
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|(_, file, text)| Self::from_toml(text, file))
    }

    /// The names of the built-in scenarios.
    pub fn builtin_names() -> [&'static str; 3] {
        BUILTIN.map(|(n, _, _)| n)
    }

    /// Reads a scenario file.
    ///
    /// # Errors
    /// The file cannot be read, or as [`Scenario::from_toml`].
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError {
            file: file.clone(),
            key: String::new(),
            value: None,
            message: format!("cannot read: {e}"),
        })?;
        Self::from_toml(&text, &file)
    }

    /// Parses and checks the TOML text of a scenario; `file` labels it in errors and
    /// gives the default name (its stem).
    ///
    /// # Errors
    /// A [`ScenarioError`] naming `file` and the key: TOML syntax, unknown keys, missing
    /// or mistyped values, non-finite numbers, a box with `lower >= upper`, a radius
    /// `<= 0`, rectangle corners out of order, start or goal outside the box or inside an
    /// obstacle, start equal to goal, a provenance key that names nothing in the file.
    pub fn from_toml(text: &str, file: &str) -> Result<Self, ScenarioError> {
        let error = |key: String, message: String| ScenarioError {
            file: file.to_owned(),
            key,
            value: None,
            message,
        };
        let de = toml::de::Deserializer::parse(text)
            .map_err(|e| error(String::new(), toml_message(text, e.span(), e.message())))?;
        let raw: RawScenario = serde_path_to_error::deserialize(de).map_err(|e| {
            let key = e.path().to_string();
            let inner = e.into_inner();
            let key = if key == "." { String::new() } else { key };
            error(key, toml_message(text, inner.span(), inner.message()))
        })?;
        let stem = Path::new(file)
            .file_stem()
            .map_or_else(|| file.to_owned(), |s| s.to_string_lossy().into_owned());
        let bounds = raw.bounds.map_or([PAPER_BOX, PAPER_BOX], |b| [b.x, b.y]);
        let mut s = Scenario::new(
            raw.name.as_deref().unwrap_or(&stem),
            file,
            [raw.start, raw.goal],
            bounds,
            raw.obstacles
                .circles
                .iter()
                .map(|c| Circle {
                    centre: c.centre,
                    radius: c.radius,
                })
                .collect(),
            raw.obstacles
                .rectangles
                .iter()
                .map(|r| Rect {
                    min: r.min,
                    max: r.max,
                })
                .collect(),
        )?;
        s.description = raw.description.unwrap_or_default();
        if let Some(tracking) = raw.tracking {
            tracking.check().map_err(|e| match e {
                optbench_core::Error::Param {
                    key,
                    value,
                    allowed,
                } => ScenarioError {
                    file: file.to_owned(),
                    key: format!("tracking.{key}"),
                    value: Some(value),
                    message: allowed,
                },
                other => error("tracking".into(), other.to_string()),
            })?;
            s.tracking = tracking;
        }
        for key in raw.provenance.keys() {
            if !s.provenance_key_exists(key) {
                return Err(error(
                    format!("provenance.\"{key}\""),
                    "names nothing in this file (allowed: start, goal, bounds, bounds.x, \
                     bounds.y, obstacles, obstacles.circles[i], obstacles.rectangles[i] \
                     and their fields)"
                        .into(),
                ));
            }
        }
        s.provenance = raw.provenance;
        Ok(s)
    }

    fn provenance_key_exists(&self, key: &str) -> bool {
        const TOP: [&str; 10] = [
            "name",
            "description",
            "start",
            "goal",
            "bounds",
            "bounds.x",
            "bounds.y",
            "obstacles",
            "obstacles.circles",
            "obstacles.rectangles",
        ];
        TOP.contains(&key)
            || key == "tracking"
            || key.starts_with("tracking.")
            || (0..self.obstacles.len()).any(|i| {
                let base = self.obstacle_key(i);
                let fields: &[&str] = match self.obstacles[i] {
                    Obstacle::Circle(_) => &["", ".centre", ".radius"],
                    Obstacle::Rect(_) => &["", ".min", ".max"],
                };
                key.strip_prefix(base.as_str())
                    .is_some_and(|rest| fields.contains(&rest))
            })
    }

    /// The key of obstacle `i` (in [`Scenario::obstacles`] order) in the file:
    /// `obstacles.circles[j]` or `obstacles.rectangles[j]`, `j` from 0.
    pub fn obstacle_key(&self, i: usize) -> String {
        let circles = self
            .obstacles
            .iter()
            .filter(|o| matches!(o, Obstacle::Circle(_)))
            .count();
        if i < circles {
            format!("obstacles.circles[{i}]")
        } else {
            format!("obstacles.rectangles[{}]", i - circles)
        }
    }

    fn error(&self, key: &str, value: Option<String>, message: &str) -> ScenarioError {
        ScenarioError {
            file: self.file.clone(),
            key: key.to_owned(),
            value,
            message: message.to_owned(),
        }
    }

    fn check(&self) -> Result<(), ScenarioError> {
        if self.obstacles.len() > MAX_OBSTACLES {
            return Err(self.error(
                "obstacles",
                Some(self.obstacles.len().to_string()),
                &format!("at most {MAX_OBSTACLES} obstacles (circles and rectangles)"),
            ));
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        for (key, p) in [("start", self.start), ("goal", self.goal)] {
            if !finite(&p) {
                return Err(self.error(key, Some(format!("{p:?}")), "must be finite"));
            }
        }
        for (key, r) in [("bounds.x", self.x_range), ("bounds.y", self.y_range)] {
            if !finite(&r) || r[0] >= r[1] {
                return Err(self.error(
                    key,
                    Some(format!("{r:?}")),
                    "must be [lower, upper], finite, lower < upper",
                ));
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            let key = self.obstacle_key(i);
            match o {
                Obstacle::Circle(c) => {
                    if !finite(&c.centre) {
                        return Err(self.error(
                            &format!("{key}.centre"),
                            Some(format!("{:?}", c.centre)),
                            "must be finite",
                        ));
                    }
                    if !(c.radius.is_finite() && c.radius > 0.0) {
                        return Err(self.error(
                            &format!("{key}.radius"),
                            Some(c.radius.to_string()),
                            "must be a finite number > 0",
                        ));
                    }
                }
                Obstacle::Rect(r) => {
                    if !finite(&r.min) || !finite(&r.max) {
                        return Err(self.error(
                            &key,
                            Some(format!("min {:?}, max {:?}", r.min, r.max)),
                            "corners must be finite",
                        ));
                    }
                    if r.min[0] >= r.max[0] || r.min[1] >= r.max[1] {
                        return Err(self.error(
                            &key,
                            Some(format!("min {:?}, max {:?}", r.min, r.max)),
                            "corners out of order: need min < max in x and in y",
                        ));
                    }
                }
            }
        }
        for (key, p) in [("start", self.start), ("goal", self.goal)] {
            let inside = |v: f64, r: [f64; 2]| r[0] <= v && v <= r[1];
            if !(inside(p[0], self.x_range) && inside(p[1], self.y_range)) {
                return Err(self.error(
                    key,
                    Some(format!("{p:?}")),
                    &format!(
                        "outside the bounds x in {:?}, y in {:?}",
                        self.x_range, self.y_range
                    ),
                ));
            }
        }
        if self.start == self.goal {
            return Err(self.error(
                "goal",
                Some(format!("{:?}", self.goal)),
                "must differ from start",
            ));
        }
        self.check_clear(0.0)
    }

    /// Checks that start and goal are not inside any obstacle grown by `tool_radius`.
    ///
    /// # Errors
    /// Names `start` or `goal` and the obstacle's key.
    pub fn check_clear(&self, tool_radius: f64) -> Result<(), ScenarioError> {
        for (key, p) in [("start", self.start), ("goal", self.goal)] {
            if let Some(i) = self
                .obstacles
                .iter()
                .position(|o| o.grown(tool_radius).contains(p))
            {
                let grown = if tool_radius > 0.0 {
                    format!(" grown by the tool radius {tool_radius}")
                } else {
                    String::new()
                };
                return Err(self.error(
                    key,
                    Some(format!("{p:?}")),
                    &format!("inside {}{grown}", self.obstacle_key(i)),
                ));
            }
        }
        Ok(())
    }

    /// The scenario's name (`s1`, a file's stem, `random-seed7`, ...).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The description from the file (may be empty).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The file it was read from, or the label of a generated scenario.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Start point.
    pub fn start(&self) -> [f64; 2] {
        self.start
    }

    /// Goal point.
    pub fn goal(&self) -> [f64; 2] {
        self.goal
    }

    /// `[lower, upper]` of every fx variable.
    pub fn x_range(&self) -> [f64; 2] {
        self.x_range
    }

    /// `[lower, upper]` of every fy variable.
    pub fn y_range(&self) -> [f64; 2] {
        self.y_range
    }

    /// The settings of the downstream tracking check: the file's `[tracking]` table (a
    /// [`TrackingConfig`], defaults for the keys it leaves out), or all defaults.
    pub fn tracking(&self) -> &TrackingConfig {
        &self.tracking
    }

    /// The obstacles as given (not grown): circles first, then rectangles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Provenance notes by key (`"start"` -> `"paper (section 8)"`).
    pub fn provenance(&self) -> &BTreeMap<String, String> {
        &self.provenance
    }
}

/// A TOML error's message with its line and column, when it has a span.
fn toml_message(text: &str, span: Option<std::ops::Range<usize>>, message: &str) -> String {
    match span {
        Some(r) => {
            let before = &text[..r.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |p| p + 1) + 1;
            format!("{} (line {line}, column {column})", message.trim_end())
        }
        None => message.trim_end().to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_parse_with_the_papers_numbers() {
        for name in Scenario::builtin_names() {
            let s = Scenario::builtin(name).unwrap().unwrap();
            assert_eq!(s.name(), name);
            assert_eq!(s.start(), [0.01, 0.01]);
            assert!(s.provenance().contains_key("bounds"));
        }
        let s3 = Scenario::builtin("s3").unwrap().unwrap();
        assert_eq!(s3.goal(), [0.039, 0.060]);
        assert_eq!(s3.obstacles().len(), 3);
        assert_eq!(s3.obstacle_key(2), "obstacles.rectangles[0]");
        assert!(Scenario::builtin("s4").is_none());
    }

    #[test]
    fn default_bounds_and_name_come_from_the_paper_box_and_the_file() {
        let s =
            Scenario::from_toml("start = [0, 0]\ngoal = [0.05, 0.05]\n", "dir/mine.toml").unwrap();
        assert_eq!(s.name(), "mine");
        assert_eq!(s.x_range(), PAPER_BOX);
        assert!(s.obstacles().is_empty());
    }
}
