//! The stored validation (`validation.jsonl`): per problem what the report needs to know
//! without building it, and per (view, problem, optimiser) the sweeps, downstream checks
//! and figures of its best run, each with the source it examined and the key of the
//! settings it depends on. Computed by the application's validation stage; read here.

mod file;
mod settings;
mod stored;

pub use file::{read, sweep_lines};
pub use settings::{Kind, ValidationSettings};
pub use stored::{Check, Entry, Outcome, ProblemInfo, Source, ValidationIndex, ValidationSet};
