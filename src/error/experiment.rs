//! What is wrong with an experiment file (or the experiment a command line describes),
//! here so that [`crate::Error`] depends on no other module of the crate.

/// Why an experiment file cannot be used; [`crate::Error::Experiment`] names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExperimentError {
    /// The text is not TOML: the parser's message, on one line, with the line it is on.
    #[error("{0}")]
    Toml(String),
    /// The file holds no setting at all.
    #[error(
        "the file holds no setting; an experiment needs at least `repetitions`, \
         `[budget] evaluations`, one `[[problems]]` and one `[[optimizers]]` \
         (see experiments/*.toml)"
    )]
    Empty,
    /// A key that is unknown, ill-typed or invalid: the message names the key (as
    /// `table.key`, `list[i].key`) and what is allowed.
    #[error("{0}")]
    Setting(String),
    /// Something the file names cannot be built (an unknown id, a parameter, a plugin
    /// that fails to start).
    #[error(transparent)]
    Part(Box<crate::Error>),
    /// The resolved experiment cannot be written as TOML.
    #[error(transparent)]
    Write(#[from] toml::ser::Error),
}
