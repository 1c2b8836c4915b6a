//! External plugins in the registry: a [`Plugin`] after its `hello` becomes an entry like
//! a built-in one, its parameters the ones its `hello` listed.

use super::{BuildError, Entry, Registry, insert_new};
use crate::error::{Error, Result};
use crate::plugin::optimizer::ExternalOptimizer;
use crate::plugin::problem::ExternalProblem;
use crate::plugin::{Kind, Plugin, PluginFile};
use optbench_core::{Optimizer, Problem};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

impl Registry {
    /// Registers an external plugin under its id: its parameters are those its `hello`
    /// listed (with their defaults), unknown keys are errors naming them, and each build
    /// makes an [`ExternalOptimizer`] or an [`ExternalProblem`] with the resolved values.
    ///
    /// # Panics
    /// If the id is already registered (the caller checks, see [`Registry::with_plugins`]).
    pub fn add_plugin(&mut self, plugin: Arc<Plugin>) -> &mut Self {
        let id = plugin.id.clone();
        let summary = plugin.summary.clone().unwrap_or_else(|| {
            format!(
                "external {}: {} {} ({})",
                plugin.kind.role(),
                plugin.hello.name,
                plugin.hello.version,
                plugin.launch.command.join(" ")
            )
        });
        let defaults = Value::Object(plugin.hello.params.clone());
        self.identities.insert(id.clone(), plugin.identity());
        match plugin.kind {
            Kind::Optimizer => {
                let p = plugin.clone();
                // Values are checked by the plugin before any run, when it can.
                let entry = external_entry(summary, defaults, move |v| {
                    p.check_params(v)?;
                    Ok(Arc::new(ExternalOptimizer::new(p.clone(), v.clone()))
                        as Arc<dyn Optimizer>)
                });
                insert_new(&mut self.optimizers, "optimizer", &id, entry);
            }
            Kind::Problem => {
                let p = plugin.clone();
                let entry = external_entry(summary, defaults, move |v| {
                    ExternalProblem::new(p.clone(), v.clone())
                        .map(|e| Arc::new(e) as Arc<dyn Problem>)
                        .map_err(BuildError::from)
                });
                insert_new(&mut self.problems, "problem", &id, entry);
            }
        }
        self
    }

    /// This registry with the plugins of an experiment file added: each started once for
    /// its `hello` (in `base`, the file's folder, unless its `cwd` says otherwise).
    ///
    /// # Errors
    /// An id already registered, an invalid setting or a plugin that fails its `hello`,
    /// each naming `plugins.<id>`.
    pub fn with_plugins(
        &self,
        plugins: &BTreeMap<String, PluginFile>,
        base: &Path,
    ) -> Result<Registry> {
        let mut registry = self.clone();
        for (id, file) in plugins {
            let fail = |problem: String| Error::setting(format!("plugins.{id}"), problem);
            let taken = match file.kind {
                Kind::Optimizer => self.optimizers.contains_key(id),
                Kind::Problem => self.problems.contains_key(id),
            };
            if taken {
                return Err(fail(format!(
                    "`{id}` is already a registered {}; give the plugin another id",
                    file.kind.role()
                )));
            }
            if id.is_empty()
                || !id
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_-.".contains(c))
            {
                return Err(fail(
                    "use letters, digits, `_`, `-` and `.` in a plugin id".into(),
                ));
            }
            let plugin = Plugin::connect(id, file, base).map_err(|e| fail(e.to_string()))?;
            registry.add_plugin(Arc::new(plugin));
        }
        Ok(registry)
    }
}

/// An entry whose parameters are a JSON table (`defaults`) rather than a serde type.
fn external_entry<T>(
    summary: String,
    defaults: Value,
    build: impl Fn(&Value) -> std::result::Result<T, BuildError> + Send + Sync + 'static,
) -> Entry<T> {
    Entry {
        summary,
        defaults,
        presets: BTreeMap::new(),
        file_params: Vec::new(),
        late: Vec::new(),
        build: Arc::new(build),
    }
}
