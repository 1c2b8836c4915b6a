//! `optbench track`: one run of a problem's downstream check at a given point.

use crate::error::Result;
use crate::registry::{Registry, Spec, finite_json};
use crate::runner::{catch, measures_to_map};
use optbench_core::{Series, Verdict};
use optbench_store::io::write_atomic;
use serde_json::json;
use std::fmt::Write as _;
use std::path::Path;

/// What [`track`] found: the verdict and what the command prints.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracked {
    /// Whether the verdict passed.
    pub passed: bool,
    /// The verdict as text (or JSON), for stdout.
    pub text: String,
    /// Charts that could not be drawn (each names its chart and the reason), for stderr.
    pub warnings: Vec<String>,
}

pub use crate::error::TrackError;

/// Runs the downstream check of `problem` at `x` and gives its verdict (text, or JSON
/// with `as_json`); prints nothing. `phi_d` sets the problem's `phi_d` parameter (path
/// problems). With `out`, also writes `verdict.json`, one CSV per chart of the time
/// series, and their SVG charts into that directory.
///
/// # Errors
/// A bad specification, a non-finite `phi_d`, a point of the wrong length or a check
/// that fails or panics ([`TrackError`]), a file that cannot be written.
pub fn track(
    registry: &Registry,
    problem: &str,
    x: &[f64],
    phi_d: Option<f64>,
    as_json: bool,
    out: Option<&Path>,
) -> Result<Tracked> {
    let mut spec: Spec = problem.parse()?;
    if let Some(phi) = phi_d {
        spec.params
            .insert("phi_d".into(), finite_json("phi_d", phi)?);
    }
    let built = registry.problem(&spec)?;
    let p = built.problem.as_ref();
    let dim = p.bounds().dim();
    if x.len() != dim {
        return Err(TrackError::PointLength {
            problem: built.label.clone(),
            given: x.len(),
            dim,
        }
        .into());
    }
    let check = p.downstream().ok_or_else(|| TrackError::NoCheck {
        problem: built.label.clone(),
    })?;
    let verdict: Verdict = match catch(|| check.check(x)) {
        Ok(Ok(v)) => v,
        Ok(Err(error)) => {
            let check = check.id().to_owned();
            return Err(TrackError::Failed { check, error }.into());
        }
        Err(panic) => {
            let check = check.id().to_owned();
            return Err(TrackError::Panicked {
                check,
                panic: panic.message,
            }
            .into());
        }
    };
    let doc = json!({
        "problem": built.label,
        "check": check.id(),
        "x": x,
        "passed": verdict.passed,
        "metrics": measures_to_map(verdict.metrics.clone()),
        "failures": verdict.failures,
    });
    let warnings = match out {
        Some(dir) => write_outputs(dir, &doc, &verdict.series, &built.label)?,
        None => Vec::new(),
    };
    let mut text = String::new();
    if as_json {
        text = serde_json::to_string_pretty(&doc).unwrap_or_default();
        text.push('\n');
    } else {
        let status = if verdict.passed { "PASSED" } else { "FAILED" };
        let _ = writeln!(text, "{} of {}: {status}", check.id(), built.label);
        for m in &verdict.metrics {
            let _ = writeln!(text, "  {:<32} {:.6e}", m.name, m.value);
        }
        for f in &verdict.failures {
            let _ = writeln!(text, "  failed: {f}");
        }
    }
    Ok(Tracked {
        passed: verdict.passed,
        text,
        warnings,
    })
}

/// `verdict.json`, `<chart>.csv` (columns `t` and one per label) and `<chart>.svg`;
/// returns a warning per chart that could not be drawn.
fn write_outputs(
    dir: &Path,
    doc: &serde_json::Value,
    series: &[Series],
    label: &str,
) -> Result<Vec<String>> {
    let text = serde_json::to_string_pretty(doc).unwrap_or_default();
    write_atomic(&dir.join("verdict.json"), text.as_bytes())?;
    let mut charts: Vec<&str> = series.iter().map(|s| s.chart.as_str()).collect();
    charts.dedup();
    for chart in charts {
        let of: Vec<&Series> = series.iter().filter(|s| s.chart == chart).collect();
        let mut csv = String::from("t");
        for s in &of {
            let _ = write!(csv, ",{}", s.label);
        }
        csv.push('\n');
        let rows = of.iter().map(|s| s.points.len()).max().unwrap_or(0);
        for i in 0..rows {
            let t = of
                .iter()
                .find_map(|s| s.points.get(i))
                .map_or(f64::NAN, |p| p.0);
            let _ = write!(csv, "{t}");
            for s in &of {
                match s.points.get(i) {
                    Some(p) => {
                        let _ = write!(csv, ",{}", p.1);
                    }
                    None => csv.push(','),
                }
            }
            csv.push('\n');
        }
        write_atomic(&dir.join(format!("{chart}.csv")), csv.as_bytes())?;
    }
    let mut warnings = Vec::new();
    for (chart, svg) in crate::report::series_svgs(series, label) {
        match svg {
            Ok(svg) => write_atomic(&dir.join(format!("{chart}.svg")), svg.as_bytes())?,
            Err(e) => warnings.push(format!("warning: chart {chart} not drawn: {e}")),
        }
    }
    Ok(warnings)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;

    /// The library names the value that is wrong, never a flag of the CLI.
    #[test]
    fn errors_name_the_value_not_a_flag() {
        let registry = Registry::default();
        let e = track(&registry, "sphere?dim=2", &[0.0; 3], None, false, None).unwrap_err();
        assert!(
            matches!(
                e,
                Error::Track(TrackError::PointLength {
                    given: 3,
                    dim: 2,
                    ..
                })
            ),
            "{e:?}"
        );
        assert!(!e.to_string().contains("--"), "{e}");
        let e = track(&registry, "sphere?dim=2", &[0.0; 2], None, false, None).unwrap_err();
        assert!(
            matches!(e, Error::Track(TrackError::NoCheck { .. })),
            "{e:?}"
        );
        let e = track(&registry, "path@s1", &[0.0; 6], Some(f64::NAN), false, None).unwrap_err();
        assert!(e.to_string().starts_with("phi_d = NaN: "), "{e}");
    }
}
