//! What the default registry needs of each optimiser of this crate, stated beside the
//! optimiser itself: its id, a one-line summary, its presets and how its parameters build
//! it. The list of optimisers is the one macro call in `lib.rs`
//! ([`for_each`](crate::for_each)); adding an optimiser is its folder plus one line there.

use optbench_core::Optimizer;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// An optimiser's parameters, as the default registry holds them.
pub trait Builtin: Serialize + DeserializeOwned + Default + 'static {
    /// The optimiser these parameters build.
    type Optimizer: Optimizer + 'static;
    /// The registry id (`[[optimizers]] id = "..."`, `--optimizer ...`).
    const ID: &'static str;
    /// One line for `optbench list`.
    const SUMMARY: &'static str;
    /// Parameters added after the optimiser's first records were written: at their
    /// default value they are left out of a run's recorded parameters, and so of its
    /// seed and of the experiment's fingerprint, so that adding them changed no earlier
    /// record (the paper's among them); set to another value, they are recorded. None by
    /// default; `optbench list` shows them with the others.
    const LATE: &'static [&'static str] = &[];
    /// Named parameter sets, `id@name` (none by default).
    fn presets() -> Vec<(&'static str, Self)> {
        Vec::new()
    }
    /// Checks the parameters and builds the optimiser.
    ///
    /// # Errors
    /// A parameter out of its range, naming it and what is allowed.
    fn build(self) -> optbench_core::Result<Self::Optimizer>;
}

/// Receives every optimiser of this crate, by its parameters' type ([`crate::for_each`]).
pub trait Visitor {
    /// One optimiser.
    fn visit<P: Builtin>(&mut self);
}

/// Declares the optimiser modules and [`crate::for_each`] over their parameters, from one
/// list: `module::Params` per optimiser.
macro_rules! optimizers {
    ($($(#[$doc:meta])* $module:ident :: $params:ident),* $(,)?) => {
        $($(#[$doc])* pub mod $module;)*

        /// Hands the parameters' type of every optimiser of this crate to `visitor`, in
        /// the order of the list in `lib.rs`.
        pub fn for_each(visitor: &mut impl builtin::Visitor) {
            $(visitor.visit::<$module::$params>();)*
        }
    };
}
pub(crate) use optimizers;
