//! What is wrong with an option or argument of the command line (or the equivalent setting
//! of a library call), here so that [`crate::Error`] depends on no other module of the
//! crate.

use std::path::PathBuf;

/// An option or argument that cannot be used; each names the option and what is allowed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CommandLineError {
    /// The pool of worker threads could not be built.
    #[error("threads (the number of worker threads): {0}")]
    ThreadPool(#[source] rayon::ThreadPoolBuildError),
    /// `--threads 0`.
    #[error("--threads 0: must be from 1 to {max}")]
    NoThreads {
        /// The most threads optbench uses.
        max: usize,
    },
    /// `--reps 0`.
    #[error("--reps 0: must be >= 1")]
    NoRepetitions,
    /// A `--plugin` that is not `ID=KIND:COMMAND ARGS...`.
    #[error(
        "--plugin {given:?}: write ID=KIND:COMMAND ARGS..., KIND optimizer or problem, \
         e.g. --plugin 'js-es=optimizer:node plugins/js/one_plus_one.mjs'"
    )]
    PluginFlag {
        /// What was given.
        given: String,
    },
    /// A `--param` that is not `key=value`.
    #[error("--param {given:?}: write key=value")]
    ParamFlag {
        /// What was given.
        given: String,
    },
    /// A flag a run without an experiment file needs.
    #[error("{flag} is required without an experiment file")]
    Required {
        /// The flag (`--problem`, `--optimizer`).
        flag: &'static str,
    },
    /// An `--at` point of another length than the problem's dimension.
    #[error("--at has {given} values; `{problem}` has {dim} variables")]
    AtLength {
        /// How many values were given.
        given: usize,
        /// The problem's label.
        problem: String,
        /// Its dimension.
        dim: usize,
    },
    /// An `--allow` difference that is not known.
    #[error("--allow {given}: allowed: {allowed}")]
    Allow {
        /// What was given.
        given: String,
        /// The known differences, comma-separated.
        allowed: String,
    },
    /// An `--alpha` outside (0, 1).
    #[error("--alpha = {0}: a number in (0, 1)")]
    Alpha(f64),
    /// A `--margin` that is not a finite number >= 0.
    #[error("--margin = {0}: a finite number >= 0")]
    Margin(f64),
    /// A `--shard` that names no share of the grid.
    #[error(transparent)]
    Shard(#[from] ShardError),
    /// A `merge` that cannot be done as asked.
    #[error(transparent)]
    Merge(#[from] MergeError),
}

impl From<super::FormError> for CommandLineError {
    /// The flag the text came from: `--param` for a pair, `--plugin` for a plugin.
    fn from(e: super::FormError) -> Self {
        match e {
            super::FormError::Pair { given } => CommandLineError::ParamFlag { given },
            super::FormError::Plugin { given } => CommandLineError::PluginFlag { given },
        }
    }
}

/// The advice of every error about a Slurm array that does not make shards.
const SLURM_ARRAY: &str = "shards need an array of evenly spaced ids (--array=MIN-MAX or \
                           --array=MIN-MAX:STEP), or pass --shard K/N";

/// Why `--shard` names no share of the grid.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ShardError {
    /// `--shard K/N` outside `1 <= K <= N`.
    #[error("--shard {k}/{n}: K and N must satisfy 1 <= K <= N")]
    Range {
        /// The shard.
        k: u32,
        /// The number of shards.
        n: u32,
    },
    /// Neither `K/N` nor `slurm`.
    #[error("--shard {given:?}: use K/N (1 <= K <= N, e.g. 2/3) or `slurm`")]
    Syntax {
        /// What was given.
        given: String,
    },
    /// A Slurm variable that is not a whole number.
    #[error("--shard slurm: {name}={value:?} is not a whole number (0 to {max})", max = u32::MAX)]
    SlurmNumber {
        /// The variable.
        name: String,
        /// Its value.
        value: String,
    },
    /// A Slurm variable that is not set.
    #[error(
        "--shard slurm: {name} is not set; run it as a task of a Slurm job array \
         (sbatch --array=1-N), or pass --shard K/N"
    )]
    SlurmUnset {
        /// The variable.
        name: String,
    },
    /// `SLURM_ARRAY_TASK_STEP=0`.
    #[error("--shard slurm: SLURM_ARRAY_TASK_STEP=0 is not a step; {SLURM_ARRAY}")]
    SlurmStep,
    /// `SLURM_ARRAY_TASK_COUNT=0`.
    #[error("--shard slurm: SLURM_ARRAY_TASK_COUNT=0: an array of no task; {SLURM_ARRAY}")]
    SlurmCount,
    /// The array's minimum, maximum and step are no range of ids.
    #[error("--shard slurm: {names} is no range of ids; {SLURM_ARRAY}")]
    SlurmRange {
        /// The variables and their values.
        names: String,
    },
    /// The array's ids are a list, not a range.
    #[error(
        "--shard slurm: SLURM_ARRAY_TASK_COUNT={count}, but {names} stand for {tasks} tasks: \
         the array's ids are not a contiguous or stepped range (a list such as \
         --array=1,4,7-9); {SLURM_ARRAY}"
    )]
    SlurmList {
        /// `SLURM_ARRAY_TASK_COUNT`.
        count: u64,
        /// The range's variables and their values.
        names: String,
        /// How many tasks the range stands for.
        tasks: u64,
    },
    /// The task's id is not in the array.
    #[error(
        "--shard slurm: SLURM_ARRAY_TASK_ID={id} is not one of the array's ids ({names}); \
         {SLURM_ARRAY}"
    )]
    SlurmId {
        /// `SLURM_ARRAY_TASK_ID`.
        id: u64,
        /// The range's variables and their values.
        names: String,
    },
    /// A task beyond what a shard number holds.
    #[error("--shard slurm: task {id} of {count} is too large; {SLURM_ARRAY}")]
    SlurmTooLarge {
        /// `SLURM_ARRAY_TASK_ID`.
        id: u64,
        /// `SLURM_ARRAY_TASK_COUNT`.
        count: u64,
    },
}

/// Why `optbench merge` cannot merge its inputs into its output.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MergeError {
    /// No input directory.
    #[error("merge: give at least one results directory")]
    NoInput,
    /// The output is one of the inputs.
    #[error("out {}: is one of the inputs; merge into a new directory", .0.display())]
    OutIsInput(PathBuf),
    /// Runs of the grid that no input holds, without `--allow-partial`.
    #[error(
        "merge: {missing} of {total} runs are in no input{shards}, e.g. {examples}; add the \
         missing directories, or pass --allow-partial to render a report marked partial"
    )]
    Missing {
        /// How many runs are missing.
        missing: usize,
        /// How many runs the grid has.
        total: usize,
        /// Which shards they belong to (` (shards ...)`), or empty.
        shards: String,
        /// The first few of them.
        examples: String,
    },
    /// The output holds a file optbench did not write.
    #[error(
        "out {}: holds `{name}`, which optbench did not write; merge into a new directory",
        .out.display()
    )]
    OutForeign {
        /// The output directory.
        out: PathBuf,
        /// The file.
        name: String,
    },
    /// The output holds results whose grid cannot be read.
    #[error(
        "out {}: holds results whose grid cannot be read ({error}), so they cannot be checked \
         to be of this experiment; merge into a new directory",
        .out.display()
    )]
    OutGrid {
        /// The output directory.
        out: PathBuf,
        /// Why the grid cannot be read.
        #[source]
        error: optbench_store::Error,
    },
    /// The output holds another experiment's results.
    #[error(
        "out {}: holds the results of another experiment (fingerprint {there}; the shards' \
         is {shards}); merge into a new directory",
        .out.display()
    )]
    OutOtherExperiment {
        /// The output directory.
        out: PathBuf,
        /// The (short) fingerprint of its results.
        there: String,
        /// The (short) fingerprint of the shards.
        shards: String,
    },
}
