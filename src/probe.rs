//! A problem at one point (`optbench eval`): its value, and with [`Point::probe`] its box,
//! optimum, cost breakdown and quality measures there.

use crate::error::{CommandLineError, Result};
use crate::registry::{BuiltProblem, Registry};
use optbench_core::ProblemExt;
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// A built problem and a point of its space of the right length.
pub struct Point {
    built: BuiltProblem,
    x: Vec<f64>,
}

/// What [`Point::probe`] finds (the JSON of `optbench eval --json`; the keys in
/// alphabetical order). Non-finite numbers are `None` (JSON `null`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Probe {
    /// The cost's parts at the point ([`optbench_core::Problem::breakdown`]).
    pub breakdown: BTreeMap<String, Option<f64>>,
    /// The objective value, if finite.
    pub f: Option<f64>,
    /// Whether the point is inside the problem's box.
    pub inside_bounds: bool,
    /// The box's lower bounds.
    pub lower: Vec<f64>,
    /// The known optimal value.
    pub optimum: Option<f64>,
    /// Where the known optimum is.
    pub optimum_location: Option<Vec<f64>>,
    /// The problem's resolved parameters.
    pub params: Value,
    /// The problem's label.
    pub problem: String,
    /// The quality measures at the point ([`optbench_core::Problem::quality`]).
    pub quality: BTreeMap<String, Option<f64>>,
    /// The box's upper bounds.
    pub upper: Vec<f64>,
    /// The names of the variables.
    pub variables: Vec<String>,
    /// The point.
    pub x: Vec<f64>,
}

impl Point {
    /// The problem of the specification `problem` (`id[@preset][?key=value&...]`), built
    /// by `registry`, at `x`.
    ///
    /// # Errors
    /// The specification does not parse or names no problem;
    /// [`CommandLineError::AtLength`] when `x` has another length than the problem's
    /// dimension.
    pub fn new(registry: &Registry, problem: &str, x: &[f64]) -> Result<Self> {
        let built = registry.problem(&problem.parse()?)?;
        let dim = built.problem.bounds().dim();
        if x.len() != dim {
            return Err(CommandLineError::AtLength {
                given: x.len(),
                problem: built.label,
                dim,
            }
            .into());
        }
        Ok(Point {
            built,
            x: x.to_vec(),
        })
    }

    /// The objective value at the point (as a run sees it: NaN reads as +infinity).
    pub fn value(&self) -> f64 {
        self.built.problem.as_ref().evaluate_finite(&self.x)
    }

    /// The value, box, optimum, breakdown and quality measures at the point.
    pub fn probe(&self) -> Probe {
        let p = self.built.problem.as_ref();
        let at = self.x.as_slice();
        let f = self.value();
        Probe {
            breakdown: crate::runner::measures_to_map(p.breakdown(at)),
            f: f.is_finite().then_some(f),
            inside_bounds: p.bounds().contains(at),
            lower: p.bounds().lower().to_vec(),
            optimum: p.optimum(),
            optimum_location: p.optimum_location(),
            params: self.built.params.clone(),
            problem: self.built.label.clone(),
            quality: crate::runner::measures_to_map(p.quality(at)),
            upper: p.bounds().upper().to_vec(),
            variables: p.variable_names(),
            x: self.x.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sphere_at_3_4_is_25_at_distance_5_from_its_optimum() {
        let point = Point::new(&Registry::default(), "sphere?dim=2", &[3.0, 4.0]).unwrap();
        assert_eq!(point.value(), 25.0);
        let probe = point.probe();
        assert_eq!(probe.f, Some(25.0));
        assert_eq!(probe.problem, "sphere?dim=2");
        assert_eq!(probe.optimum, Some(0.0));
        assert_eq!(probe.optimum_location, Some(vec![0.0, 0.0]));
        // The sphere's box is [-5.12, 5.12]^d.
        assert_eq!(probe.lower, [-5.12, -5.12]);
        assert_eq!(probe.upper, [5.12, 5.12]);
        assert!(probe.inside_bounds);
        assert_eq!(probe.quality["distance"], Some(5.0));
        assert_eq!(probe.quality["gap"], Some(25.0));
        let outside = Point::new(&Registry::default(), "sphere?dim=2", &[6.0, 0.0]).unwrap();
        assert!(!outside.probe().inside_bounds);
    }

    #[test]
    fn a_point_of_another_length_names_both_lengths() {
        let e = Point::new(&Registry::default(), "sphere?dim=2", &[0.0; 3])
            .err()
            .unwrap();
        assert_eq!(
            e.to_string(),
            "<command line>: --at has 3 values; `sphere?dim=2` has 2 variables"
        );
    }
}
