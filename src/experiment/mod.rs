//! Experiment files: what to run, parsed and checked before anything runs.
//!
//! ```toml
//! name = "paper"              # names the output directory reports/<name>
//! seed = 2015                 # master seed (0 to 2^64 - 1); every run's seed derives from it
//! repetitions = 20            # runs per (problem, optimiser)
//! out = "reports/paper"       # optional, relative to this file; default reports/<name>
//!
//! [budget]
//! evaluations = 76200         # objective evaluations per run (this or evaluations_per_dim)
//! iterations = 400            # optional cap on iterations (asks) per run
//!
//! [[problems]]
//! id = "path@s2"              # id or id@preset; every other key is a parameter
//! nop = 100
//!
//! [[optimizers]]
//! id = "coa@paper"
//! motion_coeff = 9.0
//!
//! [[views]]                 # optional: comparisons at their own budgets (see below)
//! name = "fair"
//! optimizers = ["coa@paper", "ga@paper"]
//!
//! [downstream]
//! every_run = false           # run the problem's downstream check on every run
//!
//! [report]                    # report settings (crate::report::ReportSettings)
//! budget_fractions = [0.01, 0.1, 0.5, 1.0]
//! ```
//!
//! # Suites and budgets by dimension
//! A `[[suites]]` table stands for a whole benchmark suite or a slice of it, expanded at
//! parse time into the problem list after the `[[problems]]` entries (which may then be
//! left out); see [`crate::suite`] for its keys and COCO's convention of one run per
//! instance:
//! ```toml
//! repetitions = 1
//! [budget]
//! evaluations_per_dim = 1000  # each run: 1000 x the problem's dimension evaluations
//! [[suites]]
//! id = "bbob"
//! functions = "1-24"
//! dimensions = [2, 5, 10]
//! year = 2023                 # instances 1-5, 101-110
//! ```
//! `[budget]` takes exactly one of `evaluations` (the same for every run) and
//! `evaluations_per_dim` (times the problem's number of variables, as COCO's budgets
//! are given; see [`Experiment::budget_for`]).
//!
//! # Paths
//! Every path in an experiment file is taken relative to the directory of that file (an
//! absolute path as it is): `out`, and the parameters that name files (a path problem's
//! `scenario = "scenes/x.toml"`, see [`optbench_store::inputs`]). The default output directory
//! `reports/<name>` is relative to the current directory.
//!
//! # The resolved experiment
//! The runner writes `OUT/experiment.toml`: this file as parsed, with `name` set, `out`
//! dropped (the directory is where it is), and an `[inputs]` table mapping each file
//! parameter's value to its copy in `OUT/inputs/`. It reads back to the same experiment
//! (same fingerprint) from any directory. TOML integers are 64-bit signed, so a seed above
//! `i64::MAX` (9223372036854775807) is written as a decimal string (`seed = "18446744073709551615"`);
//! `seed` accepts an integer or such a string.
//!
//! # Views: several comparisons in one experiment
//!
//! Without `[[views]]` every optimiser runs on every problem at `[budget]`, and the
//! report compares them all. With `[[views]]`, each view is its own comparison: it names
//! the optimisers it runs (labels of `[[optimizers]]`), its budget (default `[budget]`)
//! and the axis its convergence is read against:
//!
//! ```toml
//! [[views]]
//! name = "fair"                # letters, digits, `_`, `-`; unique
//! title = "Equal budgets"      # optional heading in the report
//! optimizers = ["coa@paper", "ga@paper", "random@paper", "de", "cmaes"]
//! axis = "evaluations"         # or "iterations"; default "evaluations"
//!
//! [[views]]
//! name = "paper"
//! optimizers = ["coa@paper", "ga@paper"]
//! axis = "iterations"
//! budget = { evaluations = 400000, iterations = 400 }
//! ```
//!
//! A view's `budget` replaces `[budget]` for its runs and is in evaluations per run
//! (`evaluations`, optional `iterations`); `evaluations_per_dim` is refused there (an error
//! naming `views[i].budget.evaluations_per_dim`). A view without `budget` runs at
//! `[budget]`, `evaluations_per_dim` included: the per-dimension scaling applies to the
//! global budget only ([`View::budget_for`]).
//!
//! Every (view, problem, optimiser, repetition) is one run; its record carries the view's
//! name (`view`) and the budget it ran at (`budget`), so a resumed run and the
//! experiment's identity know which budget produced it. The report renders each view's
//! comparison separately (its own tables, tests, charts and validation of its best runs):
//! runs of different budgets are never compared inside one view. A run's seed does not depend on its view: the same
//! (problem, optimiser, repetition) starts from the same seed in every view, so a run at a
//! smaller budget is the prefix of the same run at a larger one.

use crate::error::{Error, ExperimentError, Result};
pub mod capability;
pub mod fingerprint;
mod quick;
pub mod suite;

pub use quick::Quick;

use crate::registry::{
    BuiltOptimizer, BuiltProblem, Registry, Spec, finite_toml, toml_table_to_json,
};
use crate::report::ReportSettings;
use fingerprint::Identity;
use optbench_store::consistency::BoxSide;
use optbench_store::grid::{BudgetRules, Grid, GridView, Member};
use optbench_store::inputs::{InputFile, Locator};
pub use optbench_store::record::Budget;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The most repetitions an experiment may ask for.
pub const MAX_REPETITIONS: u32 = 100_000;

/// The most runs (problems × optimisers × repetitions) an experiment may hold. Every
/// record stays in memory for the report; a record with its trace is of the order of a
/// kilobyte, so a million runs is about a gigabyte, what an ordinary machine holds.
pub const MAX_RUNS: usize = 1_000_000;

/// The file as written, before it is checked. Its fields mirror the TOML keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentFile {
    /// Name of the experiment (letters, digits, `_`, `-`, `.`); default the file stem.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text for the report.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Master seed, 0 to 2^64 - 1: a TOML integer, or a decimal string (needed above
    /// `i64::MAX`, and written so). Default 1.
    #[serde(default = "default_seed", with = "seed_serde")]
    pub seed: u64,
    /// Runs per (problem, optimiser), from 1 to [`MAX_REPETITIONS`].
    pub repetitions: u32,
    /// Output directory; default `reports/<name>`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub out: Option<PathBuf>,
    /// Per-run budget.
    pub budget: BudgetFile,
    /// Problems, each `id` (or `id@preset`) plus parameters (may be empty with suites).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub problems: Vec<PluginFile>,
    /// Suites, each expanded into problems after `problems` ([`crate::suite`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub suites: Vec<suite::SuiteFile>,
    /// Optimisers, each `id` (or `id@preset`) plus parameters.
    pub optimizers: Vec<PluginFile>,
    /// External plugins by id (`[plugins.<id>]`, see [`crate::plugin`] and
    /// `docs/protocol.md`), usable in `problems` and `optimizers` like built-in ids.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub plugins: BTreeMap<String, crate::plugin::PluginFile>,
    /// Comparisons at their own budgets (see the module docs); empty: one comparison of
    /// every optimiser at `[budget]`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub views: Vec<ViewFile>,
    /// Downstream-check options.
    #[serde(default)]
    pub downstream: DownstreamOptions,
    /// Report settings, passed to the report as they are.
    #[serde(default, skip_serializing_if = "toml::Table::is_empty")]
    pub report: toml::Table,
    /// Where the files that parameters name are (written by the runner into the output's
    /// `experiment.toml`): value as written to a path relative to this file.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub inputs: BTreeMap<String, PathBuf>,
}

/// The master seed in TOML: an integer, or a decimal string for values above `i64::MAX`.
mod seed_serde {
    use serde::{Deserialize, Deserializer, Serializer, de::Error as _};

    pub(super) fn serialize<S: Serializer>(seed: &u64, s: S) -> Result<S::Ok, S::Error> {
        match i64::try_from(*seed) {
            Ok(i) => s.serialize_i64(i),
            Err(_) => s.serialize_str(&seed.to_string()),
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Raw {
        Int(i64),
        Text(String),
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
        let allowed =
            "an integer 0 to 18446744073709551615 (as a string above 9223372036854775807)";
        match Raw::deserialize(d) {
            Ok(Raw::Int(i)) => {
                u64::try_from(i).map_err(|_| D::Error::custom(format!("{i}: {allowed}")))
            }
            Ok(Raw::Text(t)) => t
                .trim()
                .parse()
                .map_err(|_| D::Error::custom(format!("{t:?}: {allowed}"))),
            Err(_) => Err(D::Error::custom(allowed)),
        }
    }
}

fn default_seed() -> u64 {
    1
}

impl ExperimentFile {
    /// Reads and parses an experiment file without building its plugins (what `report
    /// DIR` needs: it runs no plugin code, so it reads results made by any binary).
    ///
    /// # Errors
    /// The file cannot be read, or does not parse (naming the file, line or key).
    pub fn read(path: &Path) -> Result<Self> {
        Self::parse(&read_file(path)?, path)
    }

    /// Parses experiment text; `origin` names it in errors.
    ///
    /// # Errors
    /// The text is not TOML, or a key is unknown or ill-typed (naming the line or key).
    pub fn parse(text: &str, origin: &Path) -> Result<Self> {
        let fail = |e: ExperimentError| Error::experiment(origin, e);
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            fail(ExperimentError::Toml(one_line_toml_error(text, &e)))
        })?;
        if table.is_empty() {
            return Err(fail(ExperimentError::Empty));
        }
        serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
            let key = e.path().to_string();
            let message = e.into_inner().message().to_owned();
            // serde_path_to_error's path of the file as a whole is `.`.
            let key = if key == "." { String::new() } else { key };
            fail(ExperimentError::setting(key, message))
        })
    }

    /// The `[report]` table as checked settings; their `name` defaults to `name`.
    ///
    /// # Errors
    /// An unknown, ill-typed or invalid key, named as `report.<key>`.
    pub fn report_settings(&self, name: &str) -> Result<ReportSettings> {
        let mut report: ReportSettings = serde_path_to_error::deserialize(toml::Value::Table(
            self.report.clone(),
        ))
        .map_err(|e| {
            let key = e.path().to_string();
            Error::setting(format!("report.{key}"), e.into_inner().message())
        })?;
        if report.name.is_empty() {
            report.name = name.to_owned();
        }
        report.views = self.views.iter().map(|v| v.name.clone()).collect();
        report
            .check()
            .map_err(|e| Error::experiment("<experiment>", part(e.into())))?;
        Ok(report)
    }
}

/// One `[[views]]` table.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewFile {
    /// Name (letters, digits, `_`, `-`), unique among the views.
    pub name: String,
    /// Heading in the report; default the name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub title: Option<String>,
    /// Labels of `[[optimizers]]` entries this view runs, at least one.
    pub optimizers: Vec<String>,
    /// The view's budget; default the experiment's `[budget]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<BudgetFile>,
    /// What the convergence is read against.
    #[serde(default)]
    pub axis: Axis,
}

/// The axis a view reads convergence against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// Objective evaluations (the fair axis at equal budgets).
    #[default]
    Evaluations,
    /// Iterations (generations): the papers' axis, fair only if an iteration costs the
    /// same for every optimiser.
    Iterations,
}

/// A checked view.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct View {
    /// Name; empty for the implicit view of an experiment without `[[views]]`.
    pub name: String,
    /// Heading in the report.
    pub title: String,
    /// Indices into [`Experiment::optimizers`].
    pub optimizers: Vec<usize>,
    /// Per-run budget: the view's own `budget`, or `[budget]` (then, with
    /// `evaluations_per_dim`, the largest of the grid; a run's own is
    /// [`View::budget_for`]).
    pub budget: Budget,
    /// `[budget] evaluations_per_dim` when the view runs at `[budget]` and it scales with
    /// the dimension; `None` for a view with its own `budget` (always in evaluations).
    pub evaluations_per_dim: Option<u64>,
    /// Convergence axis.
    pub axis: Axis,
}

impl View {
    /// The budget of this view's runs on `problem` (see [`View::evaluations_per_dim`]).
    pub fn budget_for(&self, problem: &BuiltProblem) -> Budget {
        scaled(self.budget, self.evaluations_per_dim, problem)
    }
}

/// `budget` with `per_dim` (when given) times the problem's number of variables as its
/// evaluations.
fn scaled(budget: Budget, per_dim: Option<u64>, problem: &BuiltProblem) -> Budget {
    let evaluations = per_dim.map_or(budget.evaluations, |e| {
        e.saturating_mul(problem.problem.bounds().dim() as u64)
    });
    Budget {
        evaluations,
        ..budget
    }
}

/// `[budget]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BudgetFile {
    /// Objective evaluations per run, at least 1 (exclusive with `evaluations_per_dim`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluations: Option<u64>,
    /// Objective evaluations per run and variable, at least 1: a run on a problem of `d`
    /// variables gets `evaluations_per_dim * d` (exclusive with `evaluations`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluations_per_dim: Option<u64>,
    /// Optional limit on iterations (asks) per run, at least 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
}

/// One `[[problems]]` or `[[optimizers]]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PluginFile {
    /// `id` or `id@preset`.
    pub id: String,
    /// `[[optimizers]]` only: the adaptations asked for (`relax`, `ignore_noise`; see
    /// [`optbench_core::Adaptation`]), so that the optimiser may run on problems that
    /// need what it does not serve.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub adapt: Vec<String>,
    /// Every other key: parameter overrides.
    #[serde(flatten)]
    pub params: toml::Table,
}

/// `[downstream]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct DownstreamOptions {
    /// Run the problem's downstream check on the best point of every run (stored in the
    /// record), not only on the best run of each (problem, optimiser). Default false.
    #[serde(default)]
    pub every_run: bool,
}

/// An experiment file's text: a regular file of at most
/// [`MAX_METADATA_FILE`](optbench_store::io::MAX_METADATA_FILE) bytes (a FIFO or a link to
/// `/dev/zero` is refused, never read).
fn read_file(path: &Path) -> Result<String> {
    optbench_store::io::read_text(path, optbench_store::io::MAX_METADATA_FILE)?.ok_or_else(|| {
        Error::io(
            path,
            std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "No such file or directory (os error 2)",
            ),
        )
    })
}

/// Settings given beside an experiment file (the command line's `--reps` and `--out`),
/// applied to the file's settings *before* validation, so that everything derived from
/// them (the fingerprint, the grid, the paths) is derived once, from the values that run.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Overrides {
    /// Runs per (problem, optimiser) instead of the file's. When it differs from the
    /// file's and `out` is not given, the output directory gains `-reps<N>`, so a quick
    /// look at fewer repetitions never lands in (or refuses) the file's own directory.
    pub repetitions: Option<u32>,
    /// The output directory instead of the file's `out` (or `reports/<name>`).
    pub out: Option<PathBuf>,
}

/// A checked experiment: every plugin built, every value in range, everything derived
/// (fingerprint, grid, output directory) computed once. It cannot be edited afterwards:
/// settings that change the records go through [`Overrides`] before the check, and the
/// only change allowed after it is the output directory ([`Experiment::with_out`]), which
/// no record depends on.
#[derive(Debug, Clone)]
pub struct Experiment {
    name: String,
    seed: u64,
    repetitions: u32,
    budget: Budget,
    evaluations_per_dim: Option<u64>,
    out: PathBuf,
    problems: Vec<BuiltProblem>,
    optimizers: Vec<BuiltOptimizer>,
    views: Vec<View>,
    downstream: DownstreamOptions,
    report: ReportSettings,
    file: ExperimentFile,
    inputs: Vec<InputFile>,
    fingerprint: String,
    grid: Grid,
}

impl Experiment {
    /// Name (used for the default output directory).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Master seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Runs per (problem, optimiser).
    pub fn repetitions(&self) -> u32 {
        self.repetitions
    }

    /// Per-run budget. With `evaluations_per_dim`, its `evaluations` is the largest
    /// per-run budget (that of the problem with the most variables); a run's own is
    /// [`Experiment::budget_for`].
    pub fn budget(&self) -> Budget {
        self.budget
    }

    /// `[budget] evaluations_per_dim`, when the budget scales with the dimension.
    pub fn evaluations_per_dim(&self) -> Option<u64> {
        self.evaluations_per_dim
    }

    /// Output directory.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// Problems, in file order (suites expanded after them).
    pub fn problems(&self) -> &[BuiltProblem] {
        &self.problems
    }

    /// Optimisers, in file order.
    pub fn optimizers(&self) -> &[BuiltOptimizer] {
        &self.optimizers
    }

    /// The comparisons, each with its optimisers and budget (one implicit view of every
    /// optimiser at [`Experiment::budget`] when the file has no `[[views]]`).
    pub fn views(&self) -> &[View] {
        &self.views
    }

    /// Downstream options.
    pub fn downstream(&self) -> DownstreamOptions {
        self.downstream
    }

    /// Report settings (the `[report]` table), checked; `name` defaults to the
    /// experiment's.
    pub fn report(&self) -> &ReportSettings {
        &self.report
    }

    /// The file as checked (overrides applied; written to the output directory as
    /// `experiment.toml`, see [`Experiment::resolved`]).
    pub fn file(&self) -> &ExperimentFile {
        &self.file
    }

    /// The files the problems read (scenario files), with their content hashes.
    pub fn inputs(&self) -> &[InputFile] {
        &self.inputs
    }

    /// The experiment's identity (see [`crate::fingerprint`]).
    pub fn fingerprint(&self) -> &str {
        &self.fingerprint
    }

    /// The grid every record of this experiment must match (stored as `grid.json`),
    /// built once at validation.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The same experiment writing into `out`. The output directory is the one setting no
    /// record depends on (it is not in the fingerprint), so nothing else changes.
    pub fn with_out(mut self, out: impl Into<PathBuf>) -> Self {
        self.out = out.into();
        self
    }

    /// Reads, parses and checks an experiment file; the paths in it are relative to it.
    ///
    /// # Errors
    /// The file cannot be read, does not parse, or a setting is invalid (naming the file
    /// and the key).
    pub fn load(path: &Path, registry: &Registry) -> Result<Self> {
        Self::load_with(path, registry, &Overrides::default())
    }

    /// [`Experiment::load`] with `overrides` applied to the file's settings before
    /// validation.
    ///
    /// # Errors
    /// As [`Experiment::load`]; an override out of range names its setting.
    pub fn load_with(path: &Path, registry: &Registry, overrides: &Overrides) -> Result<Self> {
        Self::parse_with(&read_file(path)?, path, registry, overrides)
    }
}

/// The grid of a checked experiment (see [`Experiment::grid`]), from its identity and
/// its fingerprint.
fn build_grid(id: &Identity<'_>, fingerprint: &str) -> Grid {
    Grid {
        fingerprint: fingerprint.to_owned(),
        seed: id.seed.to_string(),
        repetitions: id.repetitions,
        evaluations: id.budget.evaluations,
        problems: id
            .problems
            .iter()
            .map(|p| {
                let bounds = p.problem.bounds();
                Member {
                    dim: Some(bounds.dim()),
                    optimum: p.problem.optimum(),
                    lower: Some(BoxSide::of(bounds.lower())),
                    upper: Some(BoxSide::of(bounds.upper())),
                    ..Member::new(p.label.clone(), p.params.clone())
                }
            })
            .collect(),
        optimizers: id
            .optimizers
            .iter()
            .map(|o| Member::new(o.label.clone(), o.params.clone()))
            .collect(),
        views: id
            .views
            .iter()
            .filter(|v| !v.name.is_empty())
            .map(|v| GridView {
                name: v.name.clone(),
                evaluations: v.budget.evaluations,
                iterations: v.budget.iterations,
                evaluations_per_dim: v.evaluations_per_dim,
                optimizers: v
                    .optimizers
                    .iter()
                    .filter_map(|&i| id.optimizers.get(i).map(|o| o.label.clone()))
                    .collect(),
            })
            .collect(),
        budget: Some(BudgetRules {
            evaluations_per_dim: id.evaluations_per_dim,
            iterations: id.budget.iterations,
        }),
    }
}

impl Experiment {
    /// Parses and checks experiment text; `origin` names it in errors, and the paths in
    /// it are relative to `origin`'s directory.
    ///
    /// # Errors
    /// As [`Experiment::load`].
    pub fn parse(text: &str, origin: &Path, registry: &Registry) -> Result<Self> {
        Self::parse_with(text, origin, registry, &Overrides::default())
    }

    /// [`Experiment::parse`] with `overrides` applied before the check.
    ///
    /// # Errors
    /// As [`Experiment::load`].
    pub fn parse_with(
        text: &str,
        origin: &Path,
        registry: &Registry,
        overrides: &Overrides,
    ) -> Result<Self> {
        let mut file = ExperimentFile::parse(text, origin)?;
        let more_or_fewer = overrides.repetitions.filter(|&n| n != file.repetitions);
        if let Some(n) = overrides.repetitions {
            file.repetitions = n;
        }
        let stem = origin
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("experiment");
        let files = Locator::beside(origin, &file.inputs);
        if let Some((value, path)) = files.missing().first() {
            return Err(Error::experiment(
                origin,
                ExperimentError::setting(
                    format!("inputs.{value:?}"),
                    format!(
                        "the copy {} is missing; restore it, or remove the key to read \
                         `{value}` itself",
                        path.display()
                    ),
                ),
            ));
        }
        let base = origin.parent().unwrap_or(Path::new(""));
        let mut exp = Self::from_file_in(file, stem, registry, &files).map_err(|e| match e {
            e @ Error::Experiment { .. } => e.in_file(origin),
            Error::Suite { error, .. } => Error::Suite {
                file: origin.to_path_buf(),
                error,
            },
            other => Error::experiment(origin, ExperimentError::Part(Box::new(other))),
        })?;
        if let Some(out) = &exp.file.out {
            exp.out = base.join(out);
        }
        match (&overrides.out, more_or_fewer) {
            (Some(out), _) => exp.out.clone_from(out),
            (None, Some(n)) => exp.out = PathBuf::from(format!("{}-reps{n}", exp.out.display())),
            (None, None) => {}
        }
        Ok(exp)
    }

    /// The experiment of a parsed file: its settings checked against `registry` and
    /// everything derived from them (files relative to the current directory);
    /// `default_name` names it when the file has no `name`.
    ///
    /// # Errors
    /// As [`Experiment::load`].
    pub fn from_file(
        file: ExperimentFile,
        default_name: &str,
        registry: &Registry,
    ) -> Result<Self> {
        Self::from_file_in(file, default_name, registry, &Locator::cwd())
    }

    /// [`Experiment::from_file`], finding the files its parameters name with `files`.
    ///
    /// # Errors
    /// As [`Experiment::load`].
    pub fn from_file_in(
        file: ExperimentFile,
        default_name: &str,
        registry: &Registry,
        files: &Locator,
    ) -> Result<Self> {
        let in_file = |e: ExperimentError| Error::experiment("<experiment>", e);
        let zero_budget = |key, or| in_file(ExperimentError::ZeroBudget { key, or });
        let name = file.name.clone().unwrap_or_else(|| default_name.to_owned());
        if name.is_empty()
            || !name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c))
        {
            return Err(Error::setting_value(
                "name",
                format!("{name:?}"),
                "use letters, digits, `_`, `-` and `.`",
            ));
        }
        if !(1..=MAX_REPETITIONS).contains(&file.repetitions) {
            return Err(Error::setting_value(
                "repetitions",
                file.repetitions,
                format!("must be from 1 to {MAX_REPETITIONS}"),
            ));
        }
        if file.out.as_ref().is_some_and(|o| o.as_os_str().is_empty()) {
            return Err(Error::setting_value(
                "out",
                "\"\"",
                "an empty path; name a directory, or leave `out` out for reports/<name>",
            ));
        }
        for (list, key) in [
            (&file.problems, "problems"),
            (&file.optimizers, "optimizers"),
        ] {
            for (i, entry) in list.iter().enumerate() {
                finite_toml(&entry.params, &format!("{key}[{i}]")).map_err(|e| in_file(part(e)))?;
            }
        }
        finite_toml(&file.report, "report").map_err(|e| in_file(part(e)))?;
        match (file.budget.evaluations, file.budget.evaluations_per_dim) {
            (Some(0), _) => return Err(zero_budget("evaluations", "")),
            (_, Some(0)) => return Err(zero_budget("evaluations_per_dim", "")),
            (Some(_), Some(_)) => return Err(in_file(ExperimentError::BudgetTwice)),
            (None, None) => return Err(in_file(ExperimentError::NoBudget)),
            _ => {}
        }
        if file.budget.iterations == Some(0) {
            return Err(zero_budget("iterations", ", or left out"));
        }
        let report = file.report_settings(&name)?;
        let mut file = file;
        let owned;
        let registry = if file.plugins.is_empty() {
            registry
        } else {
            // Working directories become absolute, so the stored experiment.toml starts
            // the plugins from anywhere.
            for plugin in file.plugins.values_mut() {
                let cwd = crate::plugin::absolute_cwd(files.base(), plugin.cwd.as_deref());
                plugin.cwd = Some(cwd);
            }
            owned = registry.with_plugins(&file.plugins, files.base())?;
            &owned
        };
        let built = if file.problems.is_empty() && !file.suites.is_empty() {
            Vec::new()
        } else {
            build_all(&file.problems, "problems", |s| {
                registry.problem_in(s, files)
            })?
        };
        let (mut problems, inputs): (Vec<_>, Vec<_>) = built.into_iter().unzip();
        let inputs: Vec<InputFile> = inputs.into_iter().flatten().collect();
        refuse_same_problem(&problems)?;
        suite::build_into(&mut problems, &file.suites, file.repetitions, registry).map_err(
            |error| Error::Suite {
                file: PathBuf::from("<experiment>"),
                error,
            },
        )?;
        let per_dim = file.budget.evaluations_per_dim;
        let evaluations = match (file.budget.evaluations, per_dim) {
            (Some(e), _) => e,
            (None, per_dim) => {
                let per_dim = per_dim.unwrap_or(1);
                let dims = problems.iter().map(|p| p.problem.bounds().dim() as u64);
                dims.map(|d| per_dim.checked_mul(d))
                    .try_fold(0, |max, e| e.map(|e| e.max(max)))
                    .ok_or_else(|| {
                        Error::setting_value(
                            "budget.evaluations_per_dim",
                            per_dim,
                            "too large for the dimensions",
                        )
                    })?
            }
        };
        let mut optimizers = build_all(&file.optimizers, "optimizers", |s| registry.optimizer(s))?;
        capability::adaptations(&file.problems, &file.optimizers, &mut optimizers)?;
        let out = file
            .out
            .clone()
            .unwrap_or_else(|| Path::new("reports").join(&name));
        let budget = Budget {
            evaluations,
            iterations: file.budget.iterations,
        };
        let views = build_views(&file.views, &optimizers, budget, per_dim)?;
        capability::refuse_incapable(&problems, &optimizers, &views)?;
        let per_problem: usize = views.iter().map(|v| v.optimizers.len()).sum();
        let runs = problems.len() * per_problem * file.repetitions as usize;
        if runs > MAX_RUNS {
            return Err(in_file(ExperimentError::TooManyRuns {
                problems: problems.len(),
                optimizers: per_problem,
                repetitions: file.repetitions,
                runs,
                max: MAX_RUNS,
            }));
        }
        let identity = Identity {
            seed: file.seed,
            repetitions: file.repetitions,
            budget,
            evaluations_per_dim: per_dim,
            downstream_every_run: file.downstream.every_run,
            problems: &problems,
            optimizers: &optimizers,
            inputs: &inputs,
            views: &views,
        };
        let fingerprint = identity.fingerprint();
        let grid = build_grid(&identity, &fingerprint);
        Ok(Experiment {
            name,
            seed: file.seed,
            repetitions: file.repetitions,
            budget,
            evaluations_per_dim: per_dim,
            out,
            problems,
            optimizers,
            views,
            downstream: file.downstream,
            report,
            file,
            inputs,
            fingerprint,
            grid,
        })
    }

    /// The budget of a run on `problem` at `[budget]`: `evaluations`, or
    /// `evaluations_per_dim` times its number of variables. A run of a view has
    /// [`View::budget_for`] (the same unless the view has its own `budget`).
    pub fn budget_for(&self, problem: &BuiltProblem) -> Budget {
        scaled(self.budget, self.evaluations_per_dim, problem)
    }

    /// The resolved experiment file for the output directory: `name` set, `out` dropped,
    /// `inputs` the mapping to the copies (see the module docs).
    pub fn resolved(&self, inputs: BTreeMap<String, PathBuf>) -> ExperimentFile {
        ExperimentFile {
            name: Some(self.name.clone()),
            out: None,
            inputs,
            ..self.file.clone()
        }
    }

    /// Writes what a results directory needs to be reported and resumed anywhere: the
    /// files the problems read (copied into `out/inputs/`), the resolved
    /// `out/experiment.toml` pointing at the copies, and `out/grid.json` (the
    /// [`optbench_store::grid::Grid`] every record is checked against).
    ///
    /// # Errors
    /// A file that cannot be read or written (naming it).
    pub fn store(&self, out: &Path) -> Result<()> {
        let mapping = optbench_store::inputs::copy_inputs(out, &self.inputs)?;
        let spec = toml::to_string(&self.resolved(mapping)).map_err(|e| {
            Error::experiment(
                out.join(optbench_store::layout::EXPERIMENT_FILE),
                ExperimentError::Write(e),
            )
        })?;
        optbench_store::io::write_atomic(
            &out.join(optbench_store::layout::EXPERIMENT_FILE),
            spec.as_bytes(),
        )?;
        Ok(self.grid.write(out)?)
    }

    /// What `provenance.json` keeps of each external plugin: id, kind, command as
    /// written, the program it resolves to, working directory, added environment and the
    /// identity its `hello` reported.
    pub fn plugin_provenance(&self) -> Vec<serde_json::Value> {
        // A label is `id`, `id@preset` or `id?key=value...`.
        let of = |label: &str, id: &str| label.split(['@', '?']).next() == Some(id);
        let identity = |id: &str| {
            let o = self.optimizers.iter().map(|o| (&o.label, &o.plugin));
            let p = self.problems.iter().map(|p| (&p.label, &p.plugin));
            o.chain(p)
                .find(|(label, plugin)| plugin.is_some() && of(label, id))
                .and_then(|(_, plugin)| plugin.clone())
        };
        self.file
            .plugins
            .iter()
            .map(|(id, p)| {
                let cwd = p.cwd.clone().unwrap_or_default();
                serde_json::json!({
                    "id": id,
                    "kind": p.kind,
                    "command": p.command,
                    "program": crate::plugin::resolve_program(&p.command[0], &cwd)
                        .map(|path| path.display().to_string()),
                    "cwd": cwd,
                    "env": p.env,
                    "identity": identity(id),
                })
            })
            .collect()
    }

    /// The number of runs the experiment holds.
    pub fn run_count(&self) -> usize {
        let per_problem: usize = self.views.iter().map(|v| v.optimizers.len()).sum();
        self.problems.len() * per_problem * self.repetitions as usize
    }
}

/// Validates a view's `budget` table; `key` names it in errors. A view's budget is in
/// evaluations per run: `evaluations_per_dim` belongs to `[budget]` only.
fn check_view_budget(b: &BudgetFile, key: &str) -> Result<Budget> {
    if b.evaluations_per_dim.is_some() {
        return Err(Error::setting(
            format!("{key}.evaluations_per_dim"),
            "a view's budget takes `evaluations` (per run) and `iterations`; leave the \
             view's `budget` out to run it at `[budget]`, evaluations_per_dim included",
        ));
    }
    let evaluations = match b.evaluations {
        None => {
            return Err(Error::setting(
                format!("{key}.evaluations"),
                "required (objective evaluations per run, >= 1)",
            ));
        }
        Some(0) => {
            return Err(Error::setting_value(
                format!("{key}.evaluations"),
                0,
                "must be >= 1",
            ));
        }
        Some(e) => e,
    };
    if b.iterations == Some(0) {
        return Err(Error::setting_value(
            format!("{key}.iterations"),
            0,
            "must be >= 1, or left out",
        ));
    }
    Ok(Budget {
        evaluations,
        iterations: b.iterations,
    })
}

/// Validates `[[views]]`: unique names, known optimiser labels, valid budgets. No views:
/// one unnamed view of every optimiser at the experiment's budget.
fn build_views(
    list: &[ViewFile],
    optimizers: &[BuiltOptimizer],
    budget: Budget,
    per_dim: Option<u64>,
) -> Result<Vec<View>> {
    if list.is_empty() {
        return Ok(vec![View {
            name: String::new(),
            title: String::new(),
            optimizers: (0..optimizers.len()).collect(),
            budget,
            evaluations_per_dim: per_dim,
            axis: Axis::Evaluations,
        }]);
    }
    let mut views: Vec<View> = Vec::with_capacity(list.len());
    for (i, v) in list.iter().enumerate() {
        let key = format!("views[{i}]");
        if v.name.is_empty()
            || !v
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_-".contains(c))
        {
            return Err(Error::setting_value(
                format!("{key}.name"),
                format!("{:?}", v.name),
                "use letters, digits, `_` and `-`",
            ));
        }
        if views.iter().any(|w| w.name == v.name) {
            return Err(Error::setting(
                format!("{key}.name"),
                format!("`{}` is used twice", v.name),
            ));
        }
        if v.optimizers.is_empty() {
            return Err(Error::setting(
                format!("{key}.optimizers"),
                "at least one label is needed",
            ));
        }
        let mut idx = Vec::with_capacity(v.optimizers.len());
        for label in &v.optimizers {
            let Some(j) = optimizers.iter().position(|o| &o.label == label) else {
                let known: Vec<&str> = optimizers.iter().map(|o| o.label.as_str()).collect();
                return Err(Error::setting(
                    format!("{key}.optimizers"),
                    format!(
                        "`{label}` is not an [[optimizers]] label (known: {})",
                        known.join(", ")
                    ),
                ));
            };
            if idx.contains(&j) {
                return Err(Error::setting(
                    format!("{key}.optimizers"),
                    format!("`{label}` is listed twice"),
                ));
            }
            idx.push(j);
        }
        let (budget, evaluations_per_dim) = match &v.budget {
            Some(b) => (check_view_budget(b, &format!("{key}.budget"))?, None),
            None => (budget, per_dim),
        };
        views.push(View {
            name: v.name.clone(),
            title: v.title.clone().unwrap_or_else(|| v.name.clone()),
            optimizers: idx,
            budget,
            evaluations_per_dim,
            axis: v.axis,
        });
    }
    Ok(views)
}

/// Builds every entry of a `[[problems]]` / `[[optimizers]]` list, rejecting an empty
/// list and duplicate labels.
fn build_all<T>(
    list: &[PluginFile],
    key: &'static str,
    build: impl Fn(&Spec) -> Result<T>,
) -> Result<Vec<T>> {
    let fail = |e: ExperimentError| Error::experiment("<experiment>", e);
    if list.is_empty() {
        return Err(fail(ExperimentError::NoEntry { key }));
    }
    let mut labels = Vec::new();
    let mut built = Vec::new();
    for (index, entry) in list.iter().enumerate() {
        let spec = Spec::new(&entry.id, toml_table_to_json(&entry.params)).map_err(|e| {
            fail(ExperimentError::EntryId {
                key,
                index,
                error: Box::new(e),
            })
        })?;
        let label = spec.label();
        if labels.contains(&label) {
            return Err(fail(ExperimentError::EntryTwice { key, index, label }));
        }
        let entry = build(&spec).map_err(|e| {
            fail(ExperimentError::Entry {
                key,
                index,
                error: Box::new(e),
            })
        })?;
        built.push(entry);
        labels.push(label);
    }
    Ok(built)
}

/// Refuses two `[[problems]]` that are the same problem once defaults are filled in
/// (`sphere?dim=2` and `sphere?dim=2&instance=0`), naming both: they would run twice and
/// be reported as two problems.
fn refuse_same_problem(problems: &[BuiltProblem]) -> Result<()> {
    let mut seen: std::collections::HashMap<(&str, String), &str> =
        std::collections::HashMap::new();
    for (i, p) in problems.iter().enumerate() {
        let key = (p.problem.id(), p.params.to_string());
        if let Some(first) = seen.insert(key, &p.label) {
            return Err(Error::setting(
                format!("problems[{i}]"),
                format!(
                    "`{}` is the same problem as `{first}` (equal once defaults are filled \
                     in: {}); list it once",
                    p.label, p.params
                ),
            ));
        }
    }
    Ok(())
}

/// An error of a part of the experiment (a non-finite number, a `[report]` setting), kept
/// whole: its own message names the key.
fn part(e: Error) -> ExperimentError {
    ExperimentError::Part(Box::new(e))
}

/// Folds toml's multi-line syntax error into one line with its line number.
fn one_line_toml_error(text: &str, e: &toml::de::Error) -> String {
    let mut message = e.message().trim().replace('\n', "; ");
    if message.contains("as i128") || message.contains("u64 value was too large") {
        // toml reads integers as i64 and reports a larger one in terms of its parser.
        let number = message.split('`').nth(1).unwrap_or("an integer");
        message = format!(
            "{number} is out of range: TOML integers are from -2^63 to 2^63 - 1 \
             (9223372036854775807)"
        );
    }
    match e.span() {
        Some(span) => {
            let start = span.start.min(text.len());
            let line = text[..start].matches('\n').count() + 1;
            // The key of that line, when it has one: `line 8: ... (key \`dim\`)`.
            let begin = text[..start].rfind('\n').map_or(0, |i| i + 1);
            match text[begin..].split_once('=') {
                Some((key, _)) if !key.contains('\n') && !key.trim().is_empty() => {
                    format!("line {line}: {message} (key `{}`)", key.trim())
                }
                _ => format!("line {line}: {message}"),
            }
        }
        None => message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seed_of(text: &str) -> std::result::Result<u64, String> {
        let base = "repetitions = 1\n[budget]\nevaluations = 1\n\
                    [[problems]]\nid = \"sphere\"\n[[optimizers]]\nid = \"random\"\n";
        toml::from_str::<ExperimentFile>(&format!("{text}\n{base}"))
            .map(|f| f.seed)
            .map_err(|e| e.to_string())
    }

    /// TOML integers are i64: seeds above i64::MAX are written as strings, and both forms
    /// read back to the same u64.
    #[test]
    fn seeds_round_trip_over_the_whole_u64_range() {
        for seed in [0, 1, i64::MAX as u64, i64::MAX as u64 + 1, u64::MAX] {
            let file = ExperimentFile {
                seed,
                ..toml::from_str(
                    "repetitions = 1\nproblems = []\noptimizers = []\n[budget]\nevaluations = 1\n",
                )
                .unwrap()
            };
            let text = toml::to_string(&file).unwrap();
            let back: ExperimentFile = toml::from_str(&text).unwrap();
            assert_eq!(back.seed, seed, "{text}");
            assert_eq!(text.contains('"'), seed > i64::MAX as u64, "{text}");
        }
        assert_eq!(seed_of("seed = 42"), Ok(42));
        assert_eq!(seed_of("seed = \"18446744073709551615\""), Ok(u64::MAX));
        for bad in ["seed = -1", "seed = \"18446744073709551616\"", "seed = 1.5"] {
            let e = seed_of(bad).unwrap_err();
            assert!(e.contains("18446744073709551615"), "{bad}: {e}");
        }
    }

    /// The setting of `text` that is refused, as (key, value, whole message).
    fn refused(text: &str) -> (String, Option<String>, String) {
        let e = Experiment::parse(text, Path::new("x.toml"), &Registry::default()).unwrap_err();
        let message = e.to_string();
        match e {
            Error::Experiment {
                error: ExperimentError::Setting { key, value, .. },
                ..
            } => (key, value, message),
            other => panic!("not a setting: {other}"),
        }
    }

    const BASE: &str = "repetitions = 1\n[budget]\nevaluations = 10\n\
                        [[problems]]\nid = \"sphere\"\n[[optimizers]]\nid = \"random\"\n";

    #[test]
    fn a_refused_setting_carries_its_key_and_value() {
        let (key, value, message) = refused(&format!("name = \"a b\"\n{BASE}"));
        assert_eq!((key.as_str(), value.as_deref()), ("name", Some("\"a b\"")));
        assert_eq!(
            message,
            "x.toml: name = \"a b\": use letters, digits, `_`, `-` and `.`"
        );

        let views = "[[views]]\nname = \"v\"\noptimizers = [\"random\"]\n\
                     [views.budget]\nevaluations = 0\n";
        let (key, value, message) = refused(&format!("{BASE}{views}"));
        assert_eq!(
            (key.as_str(), value.as_deref()),
            ("views[0].budget.evaluations", Some("0"))
        );
        assert_eq!(
            message,
            "x.toml: views[0].budget.evaluations = 0: must be >= 1"
        );

        let views = "[[views]]\nname = \"v\"\noptimizers = [\"cma\"]\n";
        let (key, value, message) = refused(&format!("{BASE}{views}"));
        assert_eq!((key.as_str(), value), ("views[0].optimizers", None));
        assert_eq!(
            message,
            "x.toml: views[0].optimizers: `cma` is not an [[optimizers]] label (known: random)"
        );
    }

    #[test]
    fn a_key_of_the_whole_file_is_empty_and_reads_top_level() {
        let (key, value, message) = refused("seed = 1\n");
        assert_eq!((key.as_str(), value), ("", None));
        assert_eq!(message, "x.toml: top level: missing field `repetitions`");
        // An unknown key is named by itself.
        let (key, _, message) = refused(&format!("colour = 1\n{BASE}"));
        assert_eq!(key, "colour");
        assert!(
            message.starts_with("x.toml: colour: unknown field `colour`"),
            "{message}"
        );
    }

    #[test]
    fn too_many_runs_is_its_own_error() {
        // 4 problems x 3 optimisers x 100000 repetitions (each within its own limit) =
        // 1200000 runs, over MAX_RUNS = 1000000.
        let problems: String = (2..=5)
            .map(|d| format!("[[problems]]\nid = \"sphere\"\ndim = {d}\n"))
            .collect();
        let optimizers: String = ["random", "ga", "coa"]
            .iter()
            .map(|o| format!("[[optimizers]]\nid = \"{o}\"\n"))
            .collect();
        let text =
            format!("repetitions = 100000\n[budget]\nevaluations = 10\n{problems}{optimizers}");
        let e = Experiment::parse(&text, Path::new("x.toml"), &Registry::default()).unwrap_err();
        let message = e.to_string();
        match e {
            Error::Experiment {
                error:
                    ExperimentError::TooManyRuns {
                        problems,
                        optimizers,
                        repetitions,
                        runs,
                        max,
                    },
                ..
            } => {
                assert_eq!(
                    (problems, optimizers, repetitions, runs, max),
                    (4, 3, 100_000, 1_200_000, 1_000_000)
                );
            }
            other => panic!("not TooManyRuns: {other}"),
        }
        assert_eq!(
            message,
            "x.toml: 4 problems x 3 optimizers (over the views) x 100000 repetitions = \
             1200000 runs: at most 1000000 are allowed (every record is held in memory for \
             the report)"
        );
    }
}
