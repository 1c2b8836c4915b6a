//! What the default registry needs of each problem of this crate, stated beside the
//! problem itself: its id, a one-line summary, its presets, the parameters that may name
//! a file, and how its parameters build it. The list of problems is the one macro call in
//! `lib.rs` ([`for_each`](crate::for_each)); adding a problem is its folder (or file) plus
//! one line there, as adding an optimiser is (`optbench_optimizers::builtin`).
//!
//! Several problems may share a module: the list then names the module once with each
//! problem's parameters (`bbob::{BbobParams, BoxedParams, ...}`). Problems that share a
//! parameter type get a newtype of it each (`#[serde(transparent)]`, so their parameters
//! read and record as the shared type's).
//!
//! Not listed: the classic functions ([`crate::functions`]), one family of ids that share
//! one parameter type and differ by a value ([`Function`](crate::functions::Function)), not
//! by a type; the application registers each of [`Function::ALL`](crate::functions::Function::ALL)
//! with a loop, and adding a function is a variant of `Function` with its formula.

use optbench_core::Problem;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// A problem's parameters, as the default registry holds them.
///
/// ```
/// use optbench_problems::builtin::{Builtin, Visitor};
/// use optbench_problems::path::PathParams;
///
/// /// Collects the id, file parameters and presets of every listed problem.
/// #[derive(Default)]
/// struct Ids(Vec<(&'static str, &'static [&'static str], usize)>);
/// impl Visitor for Ids {
///     fn visit<P: Builtin>(&mut self) {
///         self.0.push((P::ID, P::FILE_PARAMS, P::presets().len()));
///     }
/// }
/// let mut ids = Ids::default();
/// optbench_problems::for_each(&mut ids);
/// assert!(ids.0.contains(&("path", &["scenario"][..], 3)));
/// assert!(ids.0.contains(&("bbob", &[][..], 0)));
/// let p = PathParams::scenario("s2").build().unwrap();
/// assert_eq!(optbench_core::Problem::bounds(&p).dim(), 6);
/// ```
pub trait Builtin: Serialize + DeserializeOwned + Default + 'static {
    /// The problem these parameters build.
    type Problem: Problem + 'static;
    /// The registry id (`[[problems]] id = "..."`, `--problem ...`).
    const ID: &'static str;
    /// One line for `optbench list`.
    const SUMMARY: &'static str;
    /// The parameters whose value may name a file (a scenario file): found relative to the
    /// experiment file, fingerprinted and copied with the results. None by default.
    const FILE_PARAMS: &'static [&'static str] = &[];
    /// Named parameter sets, `id@name` (none by default).
    fn presets() -> Vec<(&'static str, Self)> {
        Vec::new()
    }
    /// Checks the parameters and builds the problem.
    ///
    /// # Errors
    /// A parameter out of its range, naming it and what is allowed.
    fn build(self) -> optbench_core::Result<Self::Problem>;
}

/// Receives every problem of this crate's list, by its parameters' type
/// ([`crate::for_each`]).
pub trait Visitor {
    /// One problem.
    fn visit<P: Builtin>(&mut self);
}

/// Declares the problem modules and [`crate::for_each`] over their parameters, from one
/// list: `module::Params` per problem, or `module::{ParamsA, ParamsB}` for a module that
/// holds several.
macro_rules! problems {
    ($($(#[$doc:meta])* $module:ident :: $params:tt),* $(,)?) => {
        $($(#[$doc])* pub mod $module;)*

        /// Hands the parameters' type of every problem of this crate's list to `visitor`,
        /// in the order of the list in `lib.rs`.
        pub fn for_each(visitor: &mut impl builtin::Visitor) {
            $($crate::builtin::problems!(@visit visitor, $module, $params);)*
        }
    };
    (@visit $visitor:ident, $module:ident, { $($params:ident),* $(,)? }) => {
        $($visitor.visit::<$module::$params>();)*
    };
    (@visit $visitor:ident, $module:ident, $params:ident) => {
        $visitor.visit::<$module::$params>();
    };
}
pub(crate) use problems;
