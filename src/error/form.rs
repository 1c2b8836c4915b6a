//! Texts in the short forms the plugin module reads, here so that [`crate::Error`]
//! depends on no other module of the crate.

/// A text that is not of the form it was read as. The command line names the flag it
/// came from ([`super::CommandLineError`]'s `From`).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FormError {
    /// Not `key=value` ([`crate::plugin::params_from_pairs`]).
    #[error("{given:?}: write key=value")]
    Pair {
        /// What was given.
        given: String,
    },
    /// Not `ID=KIND:COMMAND ARGS...` ([`crate::plugin::PluginFile::from_spec`]).
    #[error("{given:?}: write ID=KIND:COMMAND ARGS..., KIND optimizer or problem")]
    Plugin {
        /// What was given.
        given: String,
    },
}
