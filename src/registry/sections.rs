//! Report sections and outputs registered beside problems and optimisers: a problem
//! crate (or a binary's `main`) brings the sections that belong to its problems, and
//! any output format it wants every report to have.

use super::Registry;
use crate::error::{Error, Result};
use optbench_report::{Extensions, Output, Section};
use optbench_store::record::plugin_id;
use std::collections::BTreeSet;
use std::sync::Arc;

/// A registered section and the problem ids it belongs to.
#[derive(Clone)]
struct SectionEntry {
    section: Arc<dyn Section>,
    problems: Vec<String>,
}

/// The sections and outputs of a [`Registry`].
#[derive(Clone, Default)]
pub(super) struct ReportExtensions {
    sections: Vec<SectionEntry>,
    outputs: Vec<Arc<dyn Output>>,
}

impl ReportExtensions {
    /// The section ids, in registration order.
    pub(super) fn ids(&self) -> Vec<&str> {
        self.sections.iter().map(|s| s.section.id()).collect()
    }
}

impl Registry {
    /// Registers a report section that every report of an experiment with one of
    /// `problems` (problem ids such as `"path"`) has, placed after the introduction; with
    /// no problem ids the section is in a report only when `[report] sections` names it.
    /// A later section with the same id replaces the earlier one.
    ///
    /// ```
    /// use optbench::report::tools::Doc;
    /// use optbench::report::{Section, SectionInput, SectionOutput};
    ///
    /// #[derive(Debug)]
    /// struct Note;
    /// impl Section for Note {
    ///     fn id(&self) -> &str {
    ///         "note"
    ///     }
    ///     fn render(&self, _: &SectionInput<'_>) -> SectionOutput {
    ///         let mut d = Doc::for_section(self.id());
    ///         d.h(2, "A note");
    ///         SectionOutput { blocks: d.into_blocks(), model: None }
    ///     }
    /// }
    /// let mut registry = optbench::Registry::empty();
    /// registry.add_section(Note, &["sphere"]);
    /// assert_eq!(registry.section_ids(), ["note"]);
    /// ```
    pub fn add_section(&mut self, section: impl Section + 'static, problems: &[&str]) -> &mut Self {
        let entry = SectionEntry {
            section: Arc::new(section),
            problems: problems.iter().map(|p| (*p).to_owned()).collect(),
        };
        let list = &mut self.report.sections;
        match list
            .iter_mut()
            .find(|s| s.section.id() == entry.section.id())
        {
            Some(old) => *old = entry,
            None => list.push(entry),
        }
        self
    }

    /// Registers an output format every report rendered with this registry writes,
    /// after the built-in ones.
    pub fn add_output(&mut self, output: impl Output + 'static) -> &mut Self {
        self.report.outputs.push(Arc::new(output));
        self
    }

    /// The ids of the registered sections, in registration order.
    pub fn section_ids(&self) -> Vec<&str> {
        self.report.ids()
    }

    /// The registered sections, in registration order: each id with the problem ids
    /// whose reports have it (`[]`: only when `[report] sections` names it).
    pub fn sections(&self) -> Vec<(&str, &[String])> {
        self.report
            .sections
            .iter()
            .map(|s| (s.section.id(), s.problems.as_slice()))
            .collect()
    }

    /// What a report of an experiment with the problems `problem_labels` has beyond its
    /// own sections: the sections registered for any of their ids and those `asked` names
    /// (`[report] sections`), in registration order, and every registered output.
    ///
    /// # Errors
    /// An asked id that is not registered, with the registered ones.
    pub fn report_extensions<'a>(
        &self,
        problem_labels: impl IntoIterator<Item = &'a str>,
        asked: &[String],
    ) -> Result<Extensions> {
        let ids: BTreeSet<&str> = problem_labels.into_iter().map(plugin_id).collect();
        if let Some(unknown) = asked
            .iter()
            .find(|a| !self.section_ids().contains(&a.as_str()))
        {
            return Err(Error::UnknownId {
                kind: "report section",
                id: unknown.clone(),
                allowed: self.section_ids().join(", "),
            });
        }
        let sections = self
            .report
            .sections
            .iter()
            .filter(|s| {
                asked.iter().any(|a| a == s.section.id())
                    || s.problems.iter().any(|p| ids.contains(p.as_str()))
            })
            .map(|s| Arc::clone(&s.section))
            .collect();
        Ok(Extensions {
            sections,
            outputs: self.report.outputs.clone(),
        })
    }
}
