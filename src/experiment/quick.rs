//! A quick experiment: the settings `optbench run --problem ... --optimizer ...` gives
//! instead of an experiment file.

use super::{BudgetFile, Experiment, ExperimentFile, PluginFile};
use crate::error::{Error, ExperimentError, QuickField, Result};
use crate::registry::{Registry, Spec};

/// The settings of a quick experiment, what `optbench run --problem ... --optimizer ...`
/// gives instead of a file (each field names the flag that sets it). Its name is `quick`;
/// its output directory `reports/quick` unless [`Experiment::with_out`] says otherwise.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Quick {
    /// `--problem`: problem specifications `id[@preset][?k=v&...]`; at least one.
    pub problems: Vec<String>,
    /// `--optimizer`: optimiser specifications `id[@preset][?k=v&...]`; at least one.
    pub optimizers: Vec<String>,
    /// `--adapt`: the adaptations every optimiser may use (`relax`, `ignore_noise`), as
    /// `adapt` in an `[[optimizers]]` table.
    pub adapt: Vec<String>,
    /// `--seed`: the master seed (default 1).
    pub seed: Option<u64>,
    /// `--reps`: runs per (problem, optimiser); required.
    pub repetitions: Option<u32>,
    /// `--evals`: evaluations per run; required.
    pub evaluations: Option<u64>,
    /// `--iterations`: an iteration limit per run.
    pub iterations: Option<u64>,
    /// `--plugin`: external plugins in the form `ID=KIND:COMMAND ARGS...`
    /// ([`crate::plugin::PluginFile::from_spec`]), usable as problems or optimisers by id.
    pub plugins: Vec<String>,
}

/// The name of a quick experiment's "file" in errors.
const ORIGIN: &str = "<quick>";

impl Experiment {
    /// The experiment the settings of `quick` describe, checked against `registry` as an
    /// experiment file would be (files relative to the current directory); errors name the
    /// file `<quick>`.
    ///
    /// # Errors
    /// [`ExperimentError::QuickRequired`] naming the field for no `problems`, no
    /// `optimizers`, no `repetitions` or no `evaluations`; a specification or a plugin
    /// (`ID=KIND:COMMAND ARGS...`) that does not parse; every error of
    /// [`Experiment::from_file`].
    pub fn quick(quick: &Quick, registry: &Registry) -> Result<Self> {
        let missing = |field| Error::experiment(ORIGIN, ExperimentError::QuickRequired { field });
        if quick.problems.is_empty() {
            return Err(missing(QuickField::Problems));
        }
        if quick.optimizers.is_empty() {
            return Err(missing(QuickField::Optimizers));
        }
        let plugin = |s: &String| -> Result<PluginFile> {
            let spec: Spec = s.parse()?;
            let head = match &spec.preset {
                Some(p) => format!("{}@{p}", spec.id),
                None => spec.id.clone(),
            };
            let params =
                toml::Table::try_from(&spec.params).map_err(|e| Error::Spec(e.to_string()))?;
            Ok(PluginFile {
                id: head,
                adapt: Vec::new(),
                params,
            })
        };
        let optimizer = |s: &String| -> Result<PluginFile> {
            Ok(PluginFile {
                adapt: quick.adapt.clone(),
                ..plugin(s)?
            })
        };
        let file = ExperimentFile {
            name: Some("quick".into()),
            description: None,
            seed: quick.seed.unwrap_or(1),
            repetitions: quick
                .repetitions
                .ok_or_else(|| missing(QuickField::Repetitions))?,
            out: None,
            budget: BudgetFile {
                evaluations: Some(
                    quick
                        .evaluations
                        .ok_or_else(|| missing(QuickField::Evaluations))?,
                ),
                evaluations_per_dim: None,
                iterations: quick.iterations,
            },
            problems: quick.problems.iter().map(plugin).collect::<Result<_>>()?,
            optimizers: quick
                .optimizers
                .iter()
                .map(optimizer)
                .collect::<Result<_>>()?,
            views: Vec::new(),
            suites: Vec::new(),
            plugins: quick
                .plugins
                .iter()
                .map(|p| crate::plugin::PluginFile::from_spec(p))
                .collect::<std::result::Result<_, _>>()
                .map_err(|e| Error::experiment(ORIGIN, ExperimentError::QuickPlugin(e)))?,
            downstream: Default::default(),
            report: Default::default(),
            inputs: Default::default(),
        };
        Experiment::from_file(file, "quick", registry).map_err(|e| e.in_file(ORIGIN))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_three() -> Quick {
        Quick {
            problems: vec!["sphere?dim=2".into()],
            optimizers: vec!["random".into()],
            repetitions: Some(3),
            evaluations: Some(40),
            ..Quick::default()
        }
    }

    #[test]
    fn a_quick_experiment_has_the_settings_it_was_given() {
        let exp = Experiment::quick(&two_by_three(), &Registry::default()).unwrap();
        assert_eq!(exp.name(), "quick");
        assert_eq!(exp.seed(), 1, "the default seed");
        assert_eq!(exp.budget().evaluations, 40);
        // 1 problem x 1 optimiser x 3 repetitions.
        assert_eq!(exp.run_count(), 3);
        assert_eq!(exp.grid().repetitions, 3);
        assert_eq!(exp.grid().problems.len(), 1);
        assert_eq!(exp.grid().problems[0].dim, Some(2));
    }

    #[test]
    fn a_missing_setting_is_named_by_its_field() {
        let registry = Registry::default();
        for (quick, field, name) in [
            (
                Quick {
                    problems: vec![],
                    ..two_by_three()
                },
                QuickField::Problems,
                "problems",
            ),
            (
                Quick {
                    optimizers: vec![],
                    ..two_by_three()
                },
                QuickField::Optimizers,
                "optimizers",
            ),
            (
                Quick {
                    repetitions: None,
                    ..two_by_three()
                },
                QuickField::Repetitions,
                "repetitions",
            ),
            (
                Quick {
                    evaluations: None,
                    ..two_by_three()
                },
                QuickField::Evaluations,
                "evaluations",
            ),
        ] {
            let e = Experiment::quick(&quick, &registry).unwrap_err();
            assert_eq!(
                e.to_string(),
                format!(
                    "<quick>: Quick::{name} is required (a quick experiment has no default for \
                     it)"
                )
            );
            assert!(
                matches!(
                    e,
                    Error::Experiment {
                        error: ExperimentError::QuickRequired { field: f },
                        ..
                    } if f == field
                ),
                "{name}"
            );
        }
        // An error of the experiment it makes names the file `<quick>`.
        let zero = Quick {
            repetitions: Some(0),
            ..two_by_three()
        };
        let e = Experiment::quick(&zero, &registry).unwrap_err().to_string();
        assert_eq!(e, "<quick>: repetitions = 0: must be from 1 to 100000");
        let bad = Quick {
            plugins: vec!["x=solver:run".into()],
            ..two_by_three()
        };
        let e = Experiment::quick(&bad, &registry).unwrap_err().to_string();
        assert!(
            e.starts_with("<quick>: plugins: \"x=solver:run\": write ID=KIND:COMMAND"),
            "{e}"
        );
    }
}
