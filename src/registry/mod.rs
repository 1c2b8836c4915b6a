//! The registry: problems and optimisers by id, built from serde parameters and presets.
//!
//! Every plugin registers a parameter type `P` (serde, `Default`, `deny_unknown_fields`),
//! named presets (values of `P`), and a function from `P` to the plugin. A specification
//! such as `coa@paper` with overrides `{ motion_coeff = 2.0 }` resolves in three layers:
//! `P::default()`, then the preset, then the overrides; unknown keys, wrong types and
//! invalid values are errors that name the key and what is allowed.

mod builtin;
mod external;
mod finite;
mod rebox;
mod sections;
mod spec;

pub use finite::{finite, finite_json, finite_toml};
pub use spec::Spec;

use crate::error::{Error, Result};
use optbench_core::{Optimizer, Problem};
use optbench_store::inputs::{InputFile, Locator};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

/// What a factory turns resolved parameters into.
type Build<T> = Arc<dyn Fn(&Value) -> Result<T, BuildError> + Send + Sync>;

/// Why a factory did not build from resolved parameters.
#[derive(Debug, thiserror::Error)]
enum BuildError {
    /// A parameter that does not deserialise into the plugin's parameters (unknown,
    /// ill-typed).
    #[error("parameter `{key}`: {message}")]
    Parameter {
        /// Its path in the parameters.
        key: String,
        /// What serde said.
        message: String,
    },
    /// The plugin refused the values, in its own words (they name the parameter).
    #[error("{0}")]
    Refused(String),
    /// An external plugin refused them or could not be set up.
    #[error(transparent)]
    External(#[from] crate::plugin::SetupError),
}

/// One registered plugin (problem or optimiser) of kind `T`.
#[derive(Clone)]
struct Entry<T> {
    summary: String,
    defaults: Value,
    presets: BTreeMap<String, Value>,
    /// Parameters whose values may name a file (see [`optbench_store::inputs`]).
    file_params: Vec<String>,
    /// Parameters left out of the resolved parameters at their default value
    /// ([`optbench_optimizers::builtin::Builtin::LATE`]).
    late: Vec<String>,
    build: Build<T>,
}

/// A problem built from a specification, with its resolved parameters.
#[derive(Clone)]
pub struct BuiltProblem {
    /// The label (the specification as written, normalised).
    pub label: String,
    /// Resolved parameters.
    pub params: Value,
    /// The problem.
    pub problem: Arc<dyn Problem>,
    /// An external plugin's identity (see [`crate::plugin::Plugin::identity`]); part of
    /// the fingerprint.
    pub plugin: Option<Value>,
}

/// An optimiser built from a specification, with its resolved parameters.
#[derive(Clone)]
pub struct BuiltOptimizer {
    /// The label.
    pub label: String,
    /// Resolved parameters.
    pub params: Value,
    /// The optimiser.
    pub optimizer: Arc<dyn Optimizer>,
    /// An external plugin's identity, as for [`BuiltProblem::plugin`].
    pub plugin: Option<Value>,
    /// The adaptations the experiment asks for it (`adapt = [...]` of its
    /// `[[optimizers]]` table): what it may run on without serving it.
    pub adaptations: Vec<optbench_core::Adaptation>,
}

impl std::fmt::Debug for BuiltProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BuiltProblem")
            .field("label", &self.label)
            .field("params", &self.params)
            .finish_non_exhaustive()
    }
}

impl std::fmt::Debug for BuiltOptimizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BuiltOptimizer")
            .field("label", &self.label)
            .field("params", &self.params)
            .finish_non_exhaustive()
    }
}

/// Description of one registered plugin, for `optbench list`.
#[derive(Debug, Clone, Serialize)]
pub struct Listing {
    /// The id.
    pub id: String,
    /// One line on what it is.
    pub summary: String,
    /// Every parameter with its default value.
    pub defaults: Value,
    /// Presets: name and the parameters they set.
    pub presets: BTreeMap<String, Value>,
    /// An optimiser's: what it serves beyond one continuous noise-free objective
    /// ([`optbench_core::Capabilities::words`]; empty: nothing more).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub serves: Vec<String>,
}

/// All problems and optimisers by id. [`Registry::default`] holds the built-in ones (the
/// stock set); an out-of-tree crate adds its own with [`Registry::add_optimizer`] /
/// [`Registry::add_problem`] in its `main`, and [`Registry::added`] names them.
///
/// # Example
/// ```
/// use optbench::registry::Spec;
///
/// let registry = optbench::Registry::default();
/// // `id[@preset][?key=value&...]`, resolved as defaults, then preset, then keys.
/// let coa = registry.optimizer(&"coa@paper?motion_coeff=2".parse::<Spec>()?)?;
/// assert_eq!(coa.params["motion_coeff"], 2.0);
/// let sphere = registry.problem(&"sphere?dim=3".parse::<Spec>()?)?;
/// assert_eq!(sphere.problem.bounds().dim(), 3);
/// // Unknown ids are errors that list the allowed ones.
/// assert!(registry.optimizer(&"nope".parse::<Spec>()?).is_err());
/// assert!(registry.added().is_empty());
/// # Ok::<(), optbench::Error>(())
/// ```
#[derive(Clone)]
pub struct Registry {
    problems: BTreeMap<String, Entry<Arc<dyn Problem>>>,
    optimizers: BTreeMap<String, Entry<Arc<dyn Optimizer>>>,
    /// The ids of [`Registry::default`]'s problems and optimisers.
    stock: (BTreeSet<String>, BTreeSet<String>),
    /// Report sections and outputs.
    report: sections::ReportExtensions,
    /// The identities of external plugins, by id.
    identities: BTreeMap<String, Value>,
}

/// Problems and optimisers registered beyond the stock set, by id.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Added {
    /// Problem ids.
    pub problems: Vec<String>,
    /// Optimizer ids.
    pub optimizers: Vec<String>,
}

impl Added {
    /// Whether nothing was added.
    pub fn is_empty(&self) -> bool {
        self.problems.is_empty() && self.optimizers.is_empty()
    }
}

impl std::fmt::Debug for Registry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Registry")
            .field("problems", &self.problems.keys().collect::<Vec<_>>())
            .field("optimizers", &self.optimizers.keys().collect::<Vec<_>>())
            .field("sections", &self.report.ids())
            .finish()
    }
}

impl Registry {
    /// A registry with nothing in it.
    pub fn empty() -> Self {
        Registry {
            problems: BTreeMap::new(),
            optimizers: BTreeMap::new(),
            stock: (BTreeSet::new(), BTreeSet::new()),
            report: sections::ReportExtensions::default(),
            identities: BTreeMap::new(),
        }
    }

    /// Marks everything registered so far as the stock set.
    fn mark_stock(&mut self) {
        self.stock = (
            self.problems.keys().cloned().collect(),
            self.optimizers.keys().cloned().collect(),
        );
    }

    /// The problems and optimisers registered beyond [`Registry::default`]'s stock set
    /// (everything, for a registry built from [`Registry::empty`]).
    pub fn added(&self) -> Added {
        let beyond = |ids: &mut dyn Iterator<Item = &String>, stock: &BTreeSet<String>| {
            ids.filter(|id| !stock.contains(*id)).cloned().collect()
        };
        Added {
            problems: beyond(&mut self.problems.keys(), &self.stock.0),
            optimizers: beyond(&mut self.optimizers.keys(), &self.stock.1),
        }
    }

    /// The [`Producer`](optbench_store::provenance::Producer) of what `binary` writes with
    /// this registry: this build, named by [`Registry::producer_line`].
    pub fn producer(&self, binary: &str) -> optbench_store::provenance::Producer {
        crate::build::producer(self.producer_line(binary))
    }

    /// One line naming what produced an output: the binary, optbench's version and the
    /// plugins registered beyond the stock set, such as
    /// `custom-optimizer, optbench 0.1.0, with optimizer one_plus_one beyond the stock set`.
    ///
    /// ```
    /// let line = optbench::Registry::default().producer_line("optbench");
    /// assert_eq!(line, format!("optbench, optbench {}, stock plugins", env!("CARGO_PKG_VERSION")));
    /// ```
    pub fn producer_line(&self, binary: &str) -> String {
        let added = self.added();
        let version = env!("CARGO_PKG_VERSION");
        if added.is_empty() {
            return format!("{binary}, optbench {version}, stock plugins");
        }
        let mut parts = Vec::new();
        for (kind, ids) in [
            ("problem", &added.problems),
            ("optimizer", &added.optimizers),
        ] {
            if !ids.is_empty() {
                let plural = if ids.len() > 1 { "s" } else { "" };
                parts.push(format!("{kind}{plural} {}", ids.join(", ")));
            }
        }
        format!(
            "{binary}, optbench {version}, with {} beyond the stock set",
            parts.join(" and ")
        )
    }

    /// What `optbench list --json` says about `binary` built with this registry: its
    /// [`Registry::producer_line`], its name, optbench's version and the plugins
    /// [`Registry::added`] beyond the stock set.
    ///
    /// ```
    /// let p = optbench::Registry::default().producer_json("optbench");
    /// assert_eq!(p["binary"], "optbench");
    /// assert_eq!(p["added"]["optimizers"], serde_json::json!([]));
    /// ```
    pub fn producer_json(&self, binary: &str) -> Value {
        serde_json::json!({
            "line": self.producer_line(binary),
            "binary": binary,
            "optbench_version": env!("CARGO_PKG_VERSION"),
            "added": self.added(),
        })
    }

    /// Registers a problem under `id`.
    ///
    /// `P` is its parameter type: `Default` gives every parameter's default, and it should
    /// carry `#[serde(deny_unknown_fields, default)]`. `presets` are named values of `P`.
    /// `build` validates and constructs; its error should name the parameter.
    ///
    /// # Panics
    /// If `id` is already registered, or `P` does not serialise to a table: both are
    /// programming errors in the caller, caught by the first test that builds the registry.
    pub fn add_problem<P, T, E>(
        &mut self,
        id: &str,
        summary: &str,
        presets: Vec<(&str, P)>,
        build: impl Fn(P) -> Result<T, E> + Send + Sync + 'static,
    ) -> &mut Self
    where
        P: Serialize + DeserializeOwned + Default + 'static,
        T: Problem + 'static,
        E: std::fmt::Display,
    {
        register(
            &mut self.problems,
            "problem",
            id,
            summary,
            presets,
            &[],
            move |p| build(p).map(|t| Arc::new(t) as Arc<dyn Problem>),
        );
        self
    }

    /// Registers an optimiser under `id`; as [`Registry::add_problem`].
    ///
    /// # Panics
    /// As [`Registry::add_problem`].
    ///
    /// # Example
    /// An optimiser with one parameter and a preset, then built from a specification:
    /// ```
    /// use optbench::registry::Spec;
    /// use optbench_core::testing::RandomSearch;
    ///
    /// /// The parameters: every field has a default, unknown keys are errors.
    /// #[derive(Debug, serde::Serialize, serde::Deserialize)]
    /// #[serde(deny_unknown_fields, default)]
    /// struct Params {
    ///     /// Points per generation, >= 1. Default 10.
    ///     batch: usize,
    /// }
    /// impl Default for Params {
    ///     fn default() -> Self { Params { batch: 10 } }
    /// }
    ///
    /// let mut registry = optbench::Registry::default();
    /// registry.add_optimizer(
    ///     "uniform",                                    // the id
    ///     "uniform random search (an example)",         // for `optbench list`
    ///     vec![("big", Params { batch: 100 })],         // presets: `uniform@big`
    ///     |p: Params| match p.batch {                   // parameters -> optimiser
    ///         0 => Err(optbench_core::Error::param("batch", 0, "an integer >= 1")),
    ///         n => Ok(RandomSearch::new(n)),
    ///     },
    /// );
    /// let built = registry.optimizer(&"uniform@big".parse::<Spec>()?)?;
    /// assert_eq!(built.params["batch"], 100);
    /// assert!(registry.optimizer(&"uniform?batch=0".parse::<Spec>()?).is_err());
    /// assert_eq!(registry.added().optimizers, ["uniform"]);
    /// # Ok::<(), optbench::Error>(())
    /// ```
    pub fn add_optimizer<P, T, E>(
        &mut self,
        id: &str,
        summary: &str,
        presets: Vec<(&str, P)>,
        build: impl Fn(P) -> Result<T, E> + Send + Sync + 'static,
    ) -> &mut Self
    where
        P: Serialize + DeserializeOwned + Default + 'static,
        T: Optimizer + 'static,
        E: std::fmt::Display,
    {
        self.add_optimizer_with_late(id, summary, presets, &[], build)
    }

    /// [`Registry::add_optimizer`] with parameters `late` that are left out of the
    /// resolved parameters at their default value ([`Builtin::LATE`](optbench_optimizers::builtin::Builtin::LATE)).
    fn add_optimizer_with_late<P, T, E>(
        &mut self,
        id: &str,
        summary: &str,
        presets: Vec<(&str, P)>,
        late: &[&str],
        build: impl Fn(P) -> Result<T, E> + Send + Sync + 'static,
    ) -> &mut Self
    where
        P: Serialize + DeserializeOwned + Default + 'static,
        T: Optimizer + 'static,
        E: std::fmt::Display,
    {
        register(
            &mut self.optimizers,
            "optimizer",
            id,
            summary,
            presets,
            late,
            move |p| build(p).map(|t| Arc::new(t) as Arc<dyn Optimizer>),
        );
        self
    }

    /// Registers the optimiser that `P` states ([`optbench_optimizers::builtin::Builtin`]:
    /// its id, summary, presets and how it builds): the one line an optimiser needs, in
    /// this crate's default registry as in a crate of one's own.
    ///
    /// # Panics
    /// As [`Registry::add_optimizer`].
    pub fn add_builtin<P: optbench_optimizers::builtin::Builtin>(&mut self) -> &mut Self {
        self.add_optimizer_with_late(P::ID, P::SUMMARY, P::presets(), P::LATE, P::build)
    }

    /// Declares that parameter `key` of problem `id` may name a file (a scenario file):
    /// such a value is found relative to the experiment file, its content enters the
    /// experiment's fingerprint and the file is copied with the results
    /// (see [`optbench_store::inputs`]).
    ///
    /// # Panics
    /// If no problem `id` is registered (a programming error of the caller).
    pub fn file_param(&mut self, id: &str, key: &str) -> &mut Self {
        let entry = self.problems.get_mut(id);
        let Some(entry) = entry else {
            panic!("file_param: no problem `{id}` is registered");
        };
        entry.file_params.push(key.to_owned());
        self
    }

    /// Builds the problem a specification names (files relative to the current
    /// directory).
    ///
    /// Besides the problem's own parameters, a specification may set `lower` and `upper`
    /// (a number, or one per variable) to search another box than the problem's own; the
    /// known optimum is then kept only if its location lies inside the new box.
    pub fn problem(&self, spec: &Spec) -> Result<BuiltProblem> {
        self.problem_in(spec, &Locator::cwd()).map(|(p, _)| p)
    }

    /// Builds the problem a specification names, finding the files its parameters name
    /// with `files`; also returns the files it read.
    pub fn problem_in(
        &self,
        spec: &Spec,
        files: &Locator,
    ) -> Result<(BuiltProblem, Vec<InputFile>)> {
        let mut own = spec.clone();
        let lower = own.params.remove("lower");
        let upper = own.params.remove("upper");
        let (params, problem, inputs) = resolve(&self.problems, "problem", &own, files)?;
        let built = BuiltProblem {
            label: spec.label(),
            params,
            problem,
            plugin: self.identities.get(&spec.id).cloned(),
        };
        let built = rebox::rebound(built, lower.as_ref(), upper.as_ref())?;
        let inputs = inputs
            .into_iter()
            .map(|f| InputFile {
                problem: built.label.clone(),
                ..f
            })
            .collect();
        Ok((built, inputs))
    }

    /// Builds the optimiser a specification names.
    pub fn optimizer(&self, spec: &Spec) -> Result<BuiltOptimizer> {
        let (params, optimizer, _) = resolve(&self.optimizers, "optimizer", spec, &Locator::cwd())?;
        Ok(BuiltOptimizer {
            label: spec.label(),
            params,
            optimizer,
            plugin: self.identities.get(&spec.id).cloned(),
            adaptations: Vec::new(),
        })
    }

    /// The registered problems, by id.
    pub fn problems(&self) -> Vec<Listing> {
        listings(&self.problems)
    }

    /// The registered optimisers, by id.
    pub fn optimizers(&self) -> Vec<Listing> {
        let mut out = listings(&self.optimizers);
        for listing in &mut out {
            if let Some(e) = self.optimizers.get(&listing.id)
                && let Ok(o) = (e.build)(&e.defaults)
            {
                listing.serves = o.capabilities().words();
            }
        }
        out
    }
}

/// Adds the entry of a typed plugin under `id` to `entries`, the problems or the
/// optimisers (`kind`); `late` as in [`Entry::late`].
///
/// # Panics
/// As [`Registry::add_problem`].
fn register<P, T, E, F>(
    entries: &mut BTreeMap<String, Entry<T>>,
    kind: &str,
    id: &str,
    summary: &str,
    presets: Vec<(&str, P)>,
    late: &[&str],
    build: F,
) where
    P: Serialize + DeserializeOwned + Default + 'static,
    E: std::fmt::Display,
    F: Fn(P) -> Result<T, E> + Send + Sync + 'static,
{
    let mut entry = entry(summary, presets, build);
    entry.late = late.iter().map(|&k| k.to_owned()).collect();
    insert_new(entries, kind, id, entry);
}

/// Adds `entry` under `id` to `entries`, the problems or the optimisers (`kind`).
///
/// # Panics
/// If `id` is already registered: a programming error of the caller.
fn insert_new<T>(entries: &mut BTreeMap<String, Entry<T>>, kind: &str, id: &str, entry: Entry<T>) {
    let fresh = entries.insert(id.to_owned(), entry).is_none();
    assert!(fresh, "{kind} `{id}` registered twice");
}

/// The entry of a typed plugin: `P`'s defaults and presets as tables, and its build.
fn entry<P, T, E, F>(summary: &str, presets: Vec<(&str, P)>, build: F) -> Entry<T>
where
    P: Serialize + DeserializeOwned + Default + 'static,
    E: std::fmt::Display,
    F: Fn(P) -> Result<T, E> + Send + Sync + 'static,
{
    let table = |p: &P| match serde_json::to_value(p) {
        Ok(v @ Value::Object(_)) => v,
        other => panic!("parameters must serialise to a table, got {other:?}"),
    };
    Entry {
        summary: summary.to_owned(),
        defaults: table(&P::default()),
        presets: presets
            .iter()
            .map(|(name, p)| ((*name).to_owned(), table(p)))
            .collect(),
        file_params: Vec::new(),
        late: Vec::new(),
        build: Arc::new(move |v: &Value| {
            let p: P = serde_path_to_error::deserialize(v).map_err(|e| BuildError::Parameter {
                key: e.path().to_string(),
                message: e.into_inner().to_string(),
            })?;
            build(p).map_err(|e| BuildError::Refused(e.to_string()))
        }),
    }
}

/// Resolves a specification's parameters (defaults, preset, overrides) and builds it; the
/// values of file parameters are replaced, for the build only, by the files they name.
fn resolve<T: Clone>(
    entries: &BTreeMap<String, Entry<T>>,
    kind: &'static str,
    spec: &Spec,
    files: &Locator,
) -> Result<(Value, T, Vec<InputFile>)> {
    let entry = entries.get(&spec.id).ok_or_else(|| Error::UnknownId {
        kind,
        id: spec.id.clone(),
        allowed: entries.keys().cloned().collect::<Vec<_>>().join(", "),
    })?;
    let mut params = entry.defaults.clone();
    if let Some(preset) = &spec.preset {
        let values = entry
            .presets
            .get(preset)
            .ok_or_else(|| Error::UnknownPreset {
                kind,
                id: spec.id.clone(),
                preset: preset.clone(),
                allowed: entry.presets.keys().cloned().collect::<Vec<_>>().join(", "),
            })?;
        overlay(&mut params, values);
    }
    let Value::Object(table) = &mut params else {
        unreachable!("entry() checked that parameters are a table")
    };
    for (key, value) in &spec.params {
        if !table.contains_key(key) {
            return Err(Error::Param {
                target: spec.label(),
                message: format!(
                    "unknown parameter `{key}`; allowed: {}",
                    table.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            });
        }
        table.insert(key.clone(), value.clone());
    }
    let mut located = params.clone();
    let mut inputs = Vec::new();
    for key in &entry.file_params {
        let Some(Value::String(value)) = params.get(key) else {
            continue;
        };
        if let Some(f) = files.read(&spec.label(), key, value)? {
            located[key] = Value::String(f.path.to_string_lossy().into_owned());
            inputs.push(f);
        }
    }
    let built = (entry.build)(&located).map_err(|e| Error::Param {
        target: spec.label(),
        message: e.to_string(),
    })?;
    if let Value::Object(table) = &mut params {
        for key in &entry.late {
            if table.get(key) == entry.defaults.get(key) {
                table.remove(key);
            }
        }
    }
    Ok((params, built, inputs))
}

/// Sets every key of `over` (a table) in `base` (a table).
fn overlay(base: &mut Value, over: &Value) {
    if let (Value::Object(b), Value::Object(o)) = (base, over) {
        for (k, v) in o {
            b.insert(k.clone(), v.clone());
        }
    }
}

fn listings<T>(entries: &BTreeMap<String, Entry<T>>) -> Vec<Listing> {
    entries
        .iter()
        .map(|(id, e)| Listing {
            id: id.clone(),
            summary: e.summary.clone(),
            defaults: e.defaults.clone(),
            presets: e.presets.clone(),
            serves: Vec::new(),
        })
        .collect()
}

/// Converts a TOML table of overrides to JSON values.
pub fn toml_table_to_json(table: &toml::Table) -> Map<String, Value> {
    table
        .iter()
        .map(|(k, v)| (k.clone(), toml_to_json(v)))
        .collect()
}

fn toml_to_json(v: &toml::Value) -> Value {
    match v {
        toml::Value::String(s) => Value::String(s.clone()),
        toml::Value::Integer(i) => Value::from(*i),
        toml::Value::Float(f) => Value::from(*f),
        toml::Value::Boolean(b) => Value::Bool(*b),
        toml::Value::Datetime(d) => Value::String(d.to_string()),
        toml::Value::Array(a) => Value::Array(a.iter().map(toml_to_json).collect()),
        toml::Value::Table(t) => Value::Object(toml_table_to_json(t)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[derive(Debug, Default, serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct NoParams {}

    #[test]
    fn producer_json_of_the_stock_registry() {
        let version = env!("CARGO_PKG_VERSION");
        assert_eq!(
            Registry::default().producer_json("optbench"),
            json!({
                "line": format!("optbench, optbench {version}, stock plugins"),
                "binary": "optbench",
                "optbench_version": version,
                "added": {"problems": [], "optimizers": []},
            })
        );
    }

    #[test]
    fn producer_json_names_what_is_added_beyond_the_stock_set() {
        let version = env!("CARGO_PKG_VERSION");
        let mut registry = Registry::default();
        registry.add_optimizer("uniform", "uniform random search", vec![], |_: NoParams| {
            Ok::<_, optbench_core::Error>(optbench_core::testing::RandomSearch::new(10))
        });
        assert_eq!(
            registry.producer_json("custom"),
            json!({
                "line": format!(
                    "custom, optbench {version}, with optimizer uniform beyond the stock set"
                ),
                "binary": "custom",
                "optbench_version": version,
                "added": {"problems": [], "optimizers": ["uniform"]},
            })
        );
    }
}
