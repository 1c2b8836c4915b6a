//! The command line: `optbench list | run | validate | report | merge | compare | eval | track | plugin check`.
//!
//! The only module that knows about clap. [`main`] takes the registry, so a crate that
//! adds its own plugins runs the same CLI from its own `main`.
//!
//! # Exit codes
//! | code | meaning |
//! |---|---|
//! | 0 | success (also when stdout is a pipe whose reader stopped reading, as with `\| head`) |
//! | 1 | an error: bad input, a file that cannot be read or written, a full device; one line on stderr |
//! | 2 | a usage error: an unknown option or a malformed argument (clap's message) |
//! | 3 | the work was done but failed: `run` with at least one failed run (the results and the report are written), `track` with the verdict FAILED, `plugin check` with a plugin that does not conform |
//! | 4 | `compare`: NEW is significantly worse than BASE somewhere (the summary is written) |
//!
//! Results and reports are written before anything is printed; text goes through one
//! writer that never panics, so a closed or full stdout or stderr never panics and never costs
//! a file.

use crate::console;
use crate::error::{CommandLineError, Error, ExperimentError, QuickField, Result};
use crate::experiment::{Experiment, Overrides, Quick};
use crate::pipeline::{self, Finished, RunOptions};
use crate::registry::Registry;
use crate::runner::{MAX_THREADS, ThreadClamp, Threads};
use crate::shard::Shard;
use crate::track::TrackError;
use clap::{Args, Parser, Subcommand};
use optbench_report::Rendered;
use optbench_store::layout::ResultsDir;
use optbench_store::provenance::Producer;
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// optbench: reproducible benchmarks of black-box optimisers.
#[derive(Debug, Parser)]
#[command(name = "optbench", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List problems and optimisers with their parameters, defaults and presets.
    List {
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Run an experiment file, or a quick experiment from the options.
    Run(RunArgs),
    /// Evaluate a problem at one point.
    Eval {
        #[command(flatten)]
        point: ProblemPoint,
        /// Print JSON with the cost's parts and the quality measures.
        #[arg(long)]
        json: bool,
    },
    /// Merge the results directories of an experiment's shards into one, and render it.
    Merge {
        /// The shards' results directories.
        #[arg(required = true, value_parser = utf8_path())]
        dirs: Vec<PathBuf>,
        /// The merged results directory (new).
        #[arg(long, value_parser = utf8_path())]
        out: PathBuf,
        /// Render even if runs of the grid are in no input (the report says so).
        #[arg(long)]
        allow_partial: bool,
    },
    /// Recompute the stored validation of a results directory (sweeps, downstream checks,
    /// figures: what changed or is missing) and render its report.
    Validate {
        /// The directory `optbench run` wrote.
        #[arg(value_parser = utf8_path())]
        dir: PathBuf,
        /// Worker threads (default: one per core).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Re-render the report of a results directory from its files alone (no plugin code
    /// runs: any binary reports results made by any other).
    Report {
        /// The directory `optbench run` wrote (holding experiment.toml, grid.json,
        /// results.jsonl and validation.jsonl).
        #[arg(value_parser = utf8_path())]
        dir: PathBuf,
        /// Show the per-problem sections of this problem (a label as in results.jsonl),
        /// also in a suite's report; repeatable or a comma-separated list.
        #[arg(long = "problem", value_name = "ID", value_delimiter = ',')]
        problems: Vec<String>,
    },
    /// Compare two results directories run group by run group (paired signed-rank on
    /// equal seeds, else rank-sum; Holm; a margin of equivalence; failed runs counted):
    /// exit 0 when NEW is nowhere worse than BASE, 4 when it is worse somewhere.
    Compare {
        /// The baseline results directory.
        base: PathBuf,
        /// The results directory to judge against it.
        new: PathBuf,
        /// Significance level after Holm's correction.
        #[arg(long, default_value_t = 0.05, value_parser = finite_number)]
        alpha: f64,
        /// Margin of equivalence on the relative difference of the median scores: within
        /// it NEW and BASE are "equivalent", whatever the p-value.
        #[arg(long, default_value_t = 0.01, value_parser = finite_number)]
        margin: f64,
        /// Compare despite these differences, stated in the summary: budget, seeds,
        /// inputs, partial (comma-separated or repeated).
        #[arg(long, value_name = "WHAT", value_delimiter = ',')]
        allow: Vec<String>,
        /// Write compare.md and compare.json here instead of printing the Markdown.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Run a problem's downstream check (path planning: SMC tracking) at one point.
    Track {
        #[command(flatten)]
        point: ProblemPoint,
        /// Orientation reference phi_d in rad (path problems; default: the scenario's).
        #[arg(long, allow_hyphen_values = true, value_parser = finite_number)]
        phi_d: Option<f64>,
        /// Print the verdict and metrics as JSON.
        #[arg(long)]
        json: bool,
        /// Also write verdict.json, the time series as CSV and their charts here.
        #[arg(long, value_parser = utf8_path())]
        out: Option<PathBuf>,
    },
    /// External plugins (see docs/protocol.md).
    #[command(subcommand)]
    Plugin(PluginCommand),
}

#[derive(Debug, Subcommand)]
enum PluginCommand {
    /// Probe a plugin: same seed same trace (fresh and reused process), another seed
    /// another trace, points within bounds, a clean exit, time per message; prints a
    /// verdict and exits 3 when it does not conform.
    Check {
        /// `optimizer` or `problem`.
        #[arg(long, default_value = "optimizer", value_parser = ["optimizer", "problem"])]
        role: String,
        /// Evaluations per optimiser run.
        #[arg(long, default_value_t = 200)]
        evaluations: u64,
        /// The dimension of the optimiser's test problem (a sphere in [-5, 5]^DIM).
        #[arg(long, default_value_t = 5)]
        dim: usize,
        /// The first seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// A parameter for the plugin, `key=value` (value read as JSON, else as a string).
        #[arg(long = "param")]
        params: Vec<String>,
        /// The command and its arguments (after `--`).
        #[arg(required = true, last = true)]
        command: Vec<String>,
    },
}

/// A problem and a point in its space (`eval`, `track`).
#[derive(Debug, Args)]
struct ProblemPoint {
    /// The problem: `id[@preset][?key=value&...]`, e.g. `path@s1`.
    problem: String,
    /// The decision vector, comma-separated finite numbers (`--at -1.5,0.3` works).
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_parser = finite_number,
        required = true
    )]
    at: Vec<f64>,
}

#[derive(Debug, Args)]
struct RunArgs {
    /// The experiment file (TOML). Without it, --problem, --optimizer, --reps and --evals
    /// describe a quick experiment.
    #[arg(value_parser = utf8_path())]
    file: Option<PathBuf>,
    /// Output directory (default: the file's `out`, else reports/<name>).
    #[arg(long, value_parser = utf8_path())]
    out: Option<PathBuf>,
    /// Worker threads (default: one per core); clamped to the number of runs and to 256.
    #[arg(long)]
    threads: Option<usize>,
    /// Skip runs already in the output's results.jsonl.
    #[arg(long, conflicts_with = "fresh")]
    resume: bool,
    /// Discard an existing results.jsonl in the output directory.
    #[arg(long)]
    fresh: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Run only a share of the grid: `K/N` (1 <= K <= N), or `slurm` for the task of a
    /// Slurm job array; combine the shards with `optbench merge`.
    #[arg(long)]
    shard: Option<String>,
    /// Quick mode: a problem `id[@preset][?k=v&...]` (repeatable).
    #[arg(long = "problem", conflicts_with = "file")]
    problems: Vec<String>,
    /// Quick mode: an optimiser `id[@preset][?k=v&...]` (repeatable).
    #[arg(long = "optimizer", conflicts_with = "file")]
    optimizers: Vec<String>,
    /// Quick mode: an adaptation every optimiser may use (`relax`, `ignore_noise`;
    /// repeatable), as `adapt` in an `[[optimizers]]` table.
    #[arg(long = "adapt", conflicts_with = "file")]
    adapt: Vec<String>,
    /// Repetitions per (problem, optimiser): required in quick mode; with a file, a quick
    /// look at fewer (or more) repetitions than the file's, written by default to
    /// reports/<name>-reps<N> so the full results are never mixed with them.
    #[arg(long)]
    reps: Option<u32>,
    /// Quick mode: evaluations per run.
    #[arg(long, conflicts_with = "file")]
    evals: Option<u64>,
    /// Quick mode: an iteration limit per run.
    #[arg(long, conflicts_with = "file")]
    iterations: Option<u64>,
    /// A wall-clock limit per run in seconds: a run past it fails with the reason (checked
    /// after each generation, so one generation may overrun it).
    #[arg(long, value_parser = positive_seconds)]
    max_run_seconds: Option<f64>,
    /// Quick mode: master seed (default 1).
    #[arg(long, conflicts_with = "file")]
    seed: Option<u64>,
    /// Quick mode: an external plugin, `ID=KIND:COMMAND ARGS...` (KIND `optimizer` or
    /// `problem`; the command split at spaces), usable by `--optimizer ID` / `--problem ID`.
    #[arg(long = "plugin", conflicts_with = "file")]
    plugins: Vec<String>,
}

/// Exit code of a command that did its work but whose outcome failed: `run` with a failed
/// run, `track` with the verdict FAILED.
pub const EXIT_FAILED: u8 = 3;

/// Exit code of an error (bad input, a file that cannot be written).
pub const EXIT_ERROR: u8 = 1;

/// Exit code of `compare` when NEW is significantly worse than BASE somewhere.
pub const EXIT_WORSE: u8 = 4;

/// Whether a command's work, once done, succeeded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Exit {
    /// Everything passed.
    Passed,
    /// Done, but a run or a verdict failed.
    Failed,
    /// `compare`: worse somewhere.
    Worse,
}

/// Parses the command line, runs it against `registry`, prints any error as one line on
/// stderr and returns the exit code (see the module docs for the table).
///
/// `optbench list` names the binary (its file name), optbench's version and the plugins
/// registered beyond the stock set ([`Registry::producer`]); `run` and `merge` store that
/// line in their session's entry of `provenance.json`, and every report of the directory
/// states it, whichever binary renders it.
///
/// # Example
/// The whole `main` of a binary with one more optimiser (here the test double
/// [`RandomSearch`](optbench_core::testing::RandomSearch), with no parameters):
/// ```no_run
/// use optbench_core::testing::RandomSearch;
///
/// #[derive(Debug, Default, serde::Serialize, serde::Deserialize)]
/// #[serde(deny_unknown_fields)]
/// struct NoParams {}
///
/// fn main() -> std::process::ExitCode {
///     let mut registry = optbench::Registry::default();
///     registry.add_optimizer("uniform", "uniform random search", vec![], |_: NoParams| {
///         Ok::<_, optbench_core::Error>(RandomSearch::new(10))
///     });
///     optbench::cli::main(registry) // list, run, eval, report, track: all with `uniform`
/// }
/// ```
/// stderr and returns the exit code (see the module docs for the table).
pub fn main(registry: Registry) -> ExitCode {
    main_with_args(registry, std::env::args_os())
}

/// [`main`] on the given arguments (the first is the program name), for tests and
/// wrappers.
pub fn main_with_args<I, T>(registry: Registry, args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // Usage errors (2) and --help/--version (0); clap prints them without panics.
            let _ = e.print();
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
        }
    };
    crate::plugin::signals::on_stopping(|note| console::note(&note.to_string()));
    let producer = registry.producer(&binary_name());
    match dispatch(cli.command, &registry, &producer) {
        Ok(Exit::Passed) => ExitCode::SUCCESS,
        Ok(Exit::Failed) => ExitCode::from(EXIT_FAILED),
        Ok(Exit::Worse) => ExitCode::from(EXIT_WORSE),
        Err(e) if console::is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            console::note(&format!("error: {e}"));
            ExitCode::from(EXIT_ERROR)
        }
    }
}

/// The file name of the running binary (`optbench` if the platform does not say).
fn binary_name() -> String {
    std::env::args_os()
        .next()
        .and_then(|a| {
            PathBuf::from(a)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
        })
        .unwrap_or_else(|| "optbench".to_owned())
}

/// A path argument, UTF-8 only: optbench records paths as text (experiment.toml,
/// provenance), so another is refused, naming the argument, before anything is created.
fn utf8_path() -> impl clap::builder::TypedValueParser<Value = PathBuf> {
    use clap::builder::TypedValueParser as _;
    clap::builder::OsStringValueParser::new().try_map(|s| {
        s.into_string().map(PathBuf::from).map_err(|s| {
            format!(
                "{} is not valid UTF-8; give a UTF-8 path",
                s.to_string_lossy()
            )
        })
    })
}

/// `--max-run-seconds`: a finite number of seconds > 0.
fn positive_seconds(text: &str) -> std::result::Result<f64, String> {
    let s = finite_number(text)?;
    if s > 0.0 {
        Ok(s)
    } else {
        Err(format!("`{text}`: a number of seconds > 0 is required"))
    }
}

/// Reads one number of a numeric option: surrounding blanks allowed, finite only.
fn finite_number(text: &str) -> std::result::Result<f64, String> {
    let x: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    crate::registry::finite(text.trim(), x).map_err(|_| {
        format!("`{text}` is not a finite number (NaN and infinities are not allowed)")
    })
}

fn dispatch(command: Command, registry: &Registry, producer: &Producer) -> Result<Exit> {
    match command {
        Command::List { json } => list(registry, &producer.line, json).map(|()| Exit::Passed),
        Command::Run(args) => run(args, registry, producer),
        Command::Eval { point, json } => {
            eval(registry, &point.problem, &point.at, json).map(|()| Exit::Passed)
        }
        Command::Validate { dir, threads } => {
            validate(registry, &dir, threads_arg(threads, None)?).map(|()| Exit::Passed)
        }
        Command::Report { dir, problems } => {
            report(registry, &dir, &problems).map(|()| Exit::Passed)
        }
        Command::Merge {
            dirs,
            out,
            allow_partial,
        } => merge(registry, &dirs, &out, allow_partial, producer).map(|()| Exit::Passed),
        Command::Compare {
            base,
            new,
            alpha,
            margin,
            allow,
            out,
        } => crate::compare::Allow::parse(&allow).and_then(|allow| {
            let options = crate::compare::Options {
                alpha,
                margin,
                allow,
            };
            compare(&base, &new, &options, out.as_deref())
        }),
        Command::Track {
            point,
            phi_d,
            json,
            out,
        } => {
            let tracked = crate::track::track(
                registry,
                &point.problem,
                &point.at,
                phi_d,
                json,
                out.as_deref(),
            )
            .map_err(|e| match e {
                Error::Track(TrackError::PointLength {
                    problem,
                    given,
                    dim,
                }) => at_length(given, &problem, dim),
                other => other,
            })?;
            for w in &tracked.warnings {
                console::note(w);
            }
            console::print(&tracked.text)?;
            Ok(if tracked.passed {
                Exit::Passed
            } else {
                Exit::Failed
            })
        }
        Command::Plugin(PluginCommand::Check {
            role,
            evaluations,
            dim,
            seed,
            params,
            command,
        }) => plugin_check(&role, (evaluations, dim), seed, &params, command),
    }
}

fn list(registry: &Registry, producer: &str, as_json: bool) -> Result<()> {
    let (problems, optimizers) = (registry.problems(), registry.optimizers());
    if as_json {
        let v = json!({
            "producer": registry.producer_json(&binary_name()),
            "problems": problems,
            "optimizers": optimizers,
        });
        let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
        text.push('\n');
        return console::print(&text);
    }
    let mut text = format!("{producer}\n\n");
    for (title, items) in [("Problems", problems), ("Optimizers", optimizers)] {
        let _ = writeln!(text, "{title}:");
        for it in items {
            let _ = writeln!(text, "  {:<18} {}", it.id, it.summary);
            let _ = writeln!(text, "  {:<18} parameters: {}", "", it.defaults);
            if !it.serves.is_empty() {
                let _ = writeln!(text, "  {:<18} serves: {}", "", it.serves.join(", "));
            }
            for (name, p) in &it.presets {
                let _ = writeln!(text, "  {:<18} @{name}: {p}", "");
            }
        }
        text.push('\n');
    }
    console::print(&text)
}

fn run(args: RunArgs, registry: &Registry, producer: &Producer) -> Result<Exit> {
    if args.reps == Some(0) {
        return Err(CommandLineError::NoRepetitions.into());
    }
    let exp = match &args.file {
        Some(path) => {
            let overrides = Overrides {
                repetitions: args.reps,
                out: args.out.clone(),
            };
            Experiment::load_with(path, registry, &overrides)?
        }
        None => match &args.out {
            Some(out) => quick_experiment(&args, registry)?.with_out(out),
            None => quick_experiment(&args, registry)?,
        },
    };
    let shard = args.shard.as_deref().map(Shard::parse).transpose()?;
    let options = RunOptions {
        threads: threads_arg(args.threads, Some(exp.run_count()))?,
        resume: args.resume,
        fresh: args.fresh,
        progress: !args.quiet,
        shard,
        producer: producer.clone(),
        max_run_seconds: args.max_run_seconds,
        ..RunOptions::default()
    };
    // Results and the report first: nothing printed before them can cost them.
    let done = pipeline::run(registry, &exp, &options)?;
    notes(&done.notes);
    if let Some(f) = &done.finished {
        finished(exp.out(), f);
    }
    let summary = done.summary;
    console::note(&format!(
        "{} runs done ({} now, {} resumed, {} failed) -> {}",
        summary.records.len(),
        summary.executed,
        summary.skipped,
        summary.failed,
        ResultsDir::new(&summary.out).results().display()
    ));
    let by_limit = summary.failed_by_limit();
    if summary.retried > 0 {
        console::note(&format!(
            "note: {} runs that had failed by a resource limit ran again (the limit is raised)",
            summary.retried
        ));
    }
    if by_limit > 0 {
        console::note(&format!(
            "note: {by_limit} runs failed by a resource limit (the memory limit \
             OPTBENCH_MAX_RUN_MEMORY or --max-run-seconds); `--resume` with the limit raised \
             runs them again"
        ));
    }
    if let Some(note) = crate::runner::ended_early_note(&summary.records, &exp) {
        console::note(&note);
    }
    if let Some(s) = shard {
        console::note(&format!(
            "shard {s} done; combine the shards with `optbench merge DIR... --out DIR` to get \
             the report"
        ));
    }
    Ok(if summary.any_failed() {
        Exit::Failed
    } else {
        Exit::Passed
    })
}

/// `--threads`, checked and clamped ([`Threads`], also to `runs` when given), with a note
/// for each clamp.
fn threads_arg(threads: Option<usize>, runs: Option<usize>) -> Result<Option<usize>> {
    let Some(asked) = threads else {
        return Ok(None);
    };
    let asked = std::num::NonZeroUsize::new(asked)
        .ok_or(CommandLineError::NoThreads { max: MAX_THREADS })?;
    let mut threads = Threads::new(asked);
    if let Some(runs) = runs {
        threads = threads.at_most_runs(runs);
    }
    if let Some(clamp) = threads.clamp {
        console::note(&match clamp {
            ThreadClamp::ToMax { asked } => {
                format!("note: --threads {asked} clamped to {MAX_THREADS} (the most optbench uses)")
            }
            ThreadClamp::ToRuns { asked, runs } => {
                format!(
                    "note: --threads {asked} clamped to {runs} (the experiment has {runs} runs)"
                )
            }
        });
    }
    Ok(Some(threads.count))
}

/// Prints what the validation and the report of a finished set did.
fn finished(dir: &Path, f: &Finished) {
    notes(&f.notes);
    rendered(dir, &f.report);
    console::note(&format!(
        "validation: {} checks ({} now, {} stored) -> {}",
        f.validation.computed + f.validation.reused,
        f.validation.computed,
        f.validation.reused,
        ResultsDir::new(dir).validation().display()
    ));
}

/// Prints notes, one per line.
fn notes(notes: &[String]) {
    for n in notes {
        console::note(n);
    }
}

/// Says where the report is.
fn rendered(dir: &Path, report: &Rendered) {
    console::note(&format!(
        "report: {} ({} files)",
        ResultsDir::new(dir).report_md().display(),
        report.files.len()
    ));
}

/// `optbench merge DIR... --out DIR`.
fn merge(
    registry: &Registry,
    dirs: &[PathBuf],
    out: &std::path::Path,
    allow_partial: bool,
    producer: &Producer,
) -> Result<()> {
    let (merged, done) = pipeline::merge(registry, dirs, out, allow_partial, producer)?;
    finished(out, &done);
    notes(&merged.notices);
    console::note(&format!(
        "{} runs merged from {} directories -> {}",
        merged.records.len(),
        dirs.len(),
        ResultsDir::new(out).results().display()
    ));
    if !merged.missing.is_empty() {
        console::note(&format!(
            "warning: {} runs of the grid are missing (--allow-partial): the report is marked partial",
            merged.missing.len()
        ));
    }
    Ok(())
}

/// `optbench validate DIR`.
fn validate(registry: &Registry, dir: &Path, threads: Option<usize>) -> Result<()> {
    let done = pipeline::validate(registry, dir, threads)?;
    finished(dir, &done);
    Ok(())
}

/// `optbench compare BASE NEW`.
fn compare(
    base: &Path,
    new: &Path,
    options: &crate::compare::Options,
    out: Option<&Path>,
) -> Result<Exit> {
    let c = crate::compare::compare(base, new, options)?;
    match out {
        Some(dir) => {
            for f in crate::compare::write(&c, dir)? {
                console::note(&format!("wrote {}", f.display()));
            }
        }
        None => console::print(&c.markdown())?,
    }
    Ok(if c.any_worse() {
        Exit::Worse
    } else {
        Exit::Passed
    })
}

fn report(registry: &Registry, dir: &Path, problems: &[String]) -> Result<()> {
    let (report, n) = pipeline::report(registry, dir, problems)?;
    notes(&n);
    rendered(dir, &report);
    Ok(())
}

/// `optbench plugin check`.
fn plugin_check(
    role: &str,
    (evaluations, dim): (u64, usize),
    seed: u64,
    params: &[String],
    command: Vec<String>,
) -> Result<Exit> {
    use crate::conformance as check;
    use crate::plugin::Kind;
    let options = check::CheckOptions {
        kind: if role == "problem" {
            Kind::Problem
        } else {
            Kind::Optimizer
        },
        command,
        evaluations: evaluations.max(1),
        dim,
        seed,
        params: crate::plugin::params_from_pairs(params).map_err(CommandLineError::from)?,
    };
    let verdict = check::check(&options, Path::new("."));
    console::print(&format!("{verdict}\n"))?;
    Ok(if verdict.passed() {
        Exit::Passed
    } else {
        Exit::Failed
    })
}

/// The quick experiment of `--problem/--optimizer/--reps/--evals`, its errors named as the
/// command line's: the file `<command line>`, a missing setting or a bad plugin by its flag.
fn quick_experiment(args: &RunArgs, registry: &Registry) -> Result<Experiment> {
    let quick = Quick {
        problems: args.problems.clone(),
        optimizers: args.optimizers.clone(),
        adapt: args.adapt.clone(),
        seed: args.seed,
        repetitions: args.reps,
        evaluations: args.evals,
        iterations: args.iterations,
        plugins: args.plugins.clone(),
    };
    Experiment::quick(&quick, registry).map_err(|e| match e {
        Error::Experiment {
            error: ExperimentError::QuickRequired { field },
            ..
        } => CommandLineError::Required {
            flag: quick_flag(field),
        }
        .into(),
        Error::Experiment {
            error: ExperimentError::QuickPlugin(e),
            ..
        } => CommandLineError::from(e).into(),
        other => other.in_file("<command line>"),
    })
}

/// The flag that sets a field of [`Quick`].
fn quick_flag(field: QuickField) -> &'static str {
    match field {
        QuickField::Problems => "--problem",
        QuickField::Optimizers => "--optimizer",
        QuickField::Repetitions => "--reps",
        QuickField::Evaluations => "--evals",
    }
}

/// The error of an `--at` point of `given` values for `problem` of `dim` variables.
fn at_length(given: usize, problem: &str, dim: usize) -> Error {
    CommandLineError::AtLength {
        given,
        problem: problem.to_owned(),
        dim,
    }
    .into()
}

/// `optbench eval PROBLEM --at X [--json]`.
fn eval(registry: &Registry, problem: &str, at: &[f64], as_json: bool) -> Result<()> {
    let point = crate::probe::Point::new(registry, problem, at)?;
    if !as_json {
        return console::print(&format!("{}\n", point.value()));
    }
    let mut text = serde_json::to_string_pretty(&point.probe()).unwrap_or_default();
    text.push('\n');
    console::print(&text)
}
