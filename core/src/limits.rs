//! Resource limits every plugin checks its parameters against, so an impossible request
//! is an error when the plugin is built, never an allocation failure (an abort) or a
//! run that does not end.
//!
//! # How the maxima are chosen
//! A generation is held as `points × dim` `f64`s (8 bytes each), and an optimiser keeps a
//! few generations (parents, children, their costs). [`MAX_POINTS_PER_ASK`] = 100,000
//! points of 1,000 variables (the largest dimensions benchmark suites use: BBOB's
//! large-scale suite stops at 640, CEC 2013 LSGO at 1,000) are 800 MB per generation,
//! within what an ordinary machine holds a few copies of; the populations of the
//! literature are in the tens to thousands. A request beyond it is better made as several
//! asks.
//!
//! # The memory of one run
//! The counts are capped one by one; their product (a population of `15 × dim` points
//! of `dim` variables, a `dim × dim` covariance) is capped by [`RunLimits`]: at most
//! [`DEFAULT_MAX_RUN_MEMORY`] (2 GiB) of optimiser state per run unless the user sets
//! [`MAX_RUN_MEMORY_ENV`] (`OPTBENCH_MAX_RUN_MEMORY=16GiB`). The framework passes the
//! limits to [`Optimizer::try_start`](crate::Optimizer::try_start), which checks what the
//! optimiser states it will allocate ([`Optimizer::state_size`](crate::Optimizer::state_size))
//! before starting, so a run that cannot have its memory fails
//! with [`Error::Memory`] (the runner records the run as failed) instead of aborting the
//! process.

use crate::{Error, Result};

/// The most points one `ask` may produce (a population, a batch, the eggs of one
/// iteration).
pub const MAX_POINTS_PER_ASK: usize = 100_000;

/// Checks that the count `value` of parameter `key` is in `min..=max`; the error names
/// the key, the value and the allowed range.
///
/// ```
/// use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
/// assert!(count("pop_size", 50, 2, MAX_POINTS_PER_ASK).is_ok());
/// let e = count("pop_size", 1_000_000_000, 2, MAX_POINTS_PER_ASK).unwrap_err();
/// assert_eq!(
///     e.to_string(),
///     "parameter `pop_size` = 1000000000: an integer from 2 to 100000"
/// );
/// ```
pub fn count(key: &str, value: usize, min: usize, max: usize) -> Result<()> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(Error::param(
            key,
            value,
            &format!("an integer from {min} to {max}"),
        ))
    }
}

/// The memory one run's optimiser state may take unless the user raises it: 2 GiB.
///
/// What counts: every buffer whose size grows with the problem (populations of
/// `points × dim` numbers, `dim × dim` matrices and their decompositions, the generation
/// the framework's batch holds), 8 bytes a number. A run beyond it fails before
/// allocating, with [`Error::Memory`], instead of aborting the process.
pub const DEFAULT_MAX_RUN_MEMORY: u64 = 2 << 30;

/// The environment variable that sets the memory limit of one run: a byte count
/// (`4294967296`) or an integer with a binary unit, `KiB`, `MiB`, `GiB` or `TiB`
/// (`8GiB`). Unset or empty means [`DEFAULT_MAX_RUN_MEMORY`]. Parallel runs each get the
/// limit: with `--threads 4` and `OPTBENCH_MAX_RUN_MEMORY=8GiB` up to 32 GiB are in use.
pub const MAX_RUN_MEMORY_ENV: &str = "OPTBENCH_MAX_RUN_MEMORY";

/// The resources one run may use, handed by the framework to
/// [`Optimizer::try_start`](crate::Optimizer::try_start).
///
/// The framework builds it once per run with [`RunLimits::from_env`]; plugins never read
/// the environment themselves, they check what they are about to allocate with
/// [`RunLimits::check_memory`].
///
/// # How a user raises the limit
/// Set [`MAX_RUN_MEMORY_ENV`]: `OPTBENCH_MAX_RUN_MEMORY=16GiB optbench run ...`.
///
/// ```
/// use optbench_core::limits::{DEFAULT_MAX_RUN_MEMORY, RunLimits, f64_bytes};
/// let limits = RunLimits::default();
/// assert_eq!(limits.max_memory(), DEFAULT_MAX_RUN_MEMORY);
/// // A population of 300,000 points of 20,000 variables: 48 GB.
/// let e = limits
///     .check_memory(|| "de: a population".into(), f64_bytes(&[300_000, 20_000]))
///     .unwrap_err();
/// assert!(e.to_string().contains("OPTBENCH_MAX_RUN_MEMORY"), "{e}");
/// assert!(limits.check_memory(|| "small".into(), 1 << 20).is_ok());
/// assert_eq!(RunLimits::parse("8GiB")?.max_memory(), 8 << 30);
/// # Ok::<(), optbench_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunLimits {
    max_memory: u64,
}

impl Default for RunLimits {
    /// [`DEFAULT_MAX_RUN_MEMORY`].
    fn default() -> Self {
        RunLimits::new(DEFAULT_MAX_RUN_MEMORY)
    }
}

impl RunLimits {
    /// Limits of `max_memory` bytes for one run's optimiser state.
    pub const fn new(max_memory: u64) -> Self {
        RunLimits { max_memory }
    }

    /// No limit (`u64::MAX` bytes): for tests and callers that manage memory themselves.
    pub const fn unlimited() -> Self {
        RunLimits::new(u64::MAX)
    }

    /// The most bytes one run's optimiser state may take.
    pub fn max_memory(&self) -> u64 {
        self.max_memory
    }

    /// The limits the user set: [`MAX_RUN_MEMORY_ENV`], else the defaults. The one place
    /// optbench reads the variable.
    ///
    /// # Errors
    /// A value that is not UTF-8 or not a byte count ([`RunLimits::parse`]), naming the
    /// variable and the allowed forms.
    pub fn from_env() -> Result<Self> {
        match std::env::var_os(MAX_RUN_MEMORY_ENV) {
            None => Ok(RunLimits::default()),
            Some(v) => match v.to_str() {
                Some(s) if s.trim().is_empty() => Ok(RunLimits::default()),
                Some(s) => RunLimits::parse(s),
                None => Err(memory_syntax(&v.to_string_lossy())),
            },
        }
    }

    /// Reads a memory limit: a byte count (`4294967296`) or an integer with a binary
    /// unit `KiB`, `MiB`, `GiB` or `TiB` (case-insensitive, `8GiB`, `512 MiB`), at least 1
    /// byte.
    ///
    /// # Errors
    /// Anything else, naming [`MAX_RUN_MEMORY_ENV`] and the allowed forms.
    pub fn parse(text: &str) -> Result<Self> {
        let t = text.trim();
        let split = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
        let (digits, unit) = t.split_at(split);
        let shift = match unit.trim().to_ascii_lowercase().as_str() {
            "" | "b" => 0,
            "kib" => 10,
            "mib" => 20,
            "gib" => 30,
            "tib" => 40,
            _ => return Err(memory_syntax(text)),
        };
        let n: u64 = digits.parse().map_err(|_| memory_syntax(text))?;
        match n.checked_mul(1 << shift) {
            Some(bytes) if bytes > 0 => Ok(RunLimits::new(bytes)),
            _ => Err(memory_syntax(text)),
        }
    }

    /// Checks that `bytes` fit in the memory limit; `what` (called only on failure) says
    /// what needs them, e.g. `"cmaes: 6 matrices of 10000 x 10000"`.
    ///
    /// # Errors
    /// [`Error::Memory`] naming `what`, the bytes and the limit.
    pub fn check_memory(&self, what: impl FnOnce() -> String, bytes: u64) -> Result<()> {
        if bytes <= self.max_memory {
            Ok(())
        } else {
            Err(Error::Memory {
                what: what(),
                needed: bytes,
                limit: self.max_memory,
            })
        }
    }
}

/// The memory one run's state needs ([`crate::Optimizer::state_size`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StateSize {
    /// What needs it, in words (`"de: a population of 300000 points of dimension 20000"`).
    pub what: String,
    /// The bytes (saturated at `u64::MAX`).
    pub bytes: u64,
}

impl RunLimits {
    /// Checks a stated size against the memory limit, then that the machine can give it
    /// now: the bytes are reserved fallibly and released at once (address space only,
    /// no page is touched), so a state within the limit but beyond the machine is an
    /// error of its run, not an allocation abort of the process when `start` allocates.
    /// Nothing to check for `None`.
    ///
    /// # Errors
    /// [`Error::Memory`] naming what needs the memory, the bytes and the limit;
    /// [`Error::Allocation`] when the machine cannot allocate them.
    ///
    /// ```
    /// use optbench_core::limits::{RunLimits, StateSize};
    /// let size = |bytes| Some(StateSize { what: "a state".into(), bytes });
    /// assert!(RunLimits::unlimited().check(size(1 << 20)).is_ok());
    /// // 2^62 bytes: within the limit, beyond any machine's address space.
    /// let e = RunLimits::unlimited().check(size(1 << 62)).unwrap_err();
    /// assert!(matches!(e, optbench_core::Error::Allocation { .. }), "{e}");
    /// ```
    pub fn check(&self, size: Option<StateSize>) -> Result<()> {
        let Some(s) = size else {
            return Ok(());
        };
        self.check_memory(|| s.what.clone(), s.bytes)?;
        let bytes = usize::try_from(s.bytes).unwrap_or(usize::MAX);
        try_with_capacity::<u8>(bytes, || s.what).map(drop)
    }
}

/// An empty vector with room for `n` values, allocated fallibly: when the machine cannot
/// give the memory, [`Error::Allocation`] naming `what` (called only then) instead of an
/// abort of the whole process. For the buffers of a run that grow with the problem.
///
/// # Errors
/// [`Error::Allocation`] with `what` and the bytes asked for.
///
/// ```
/// use optbench_core::limits::try_with_capacity;
/// let v: Vec<f64> = try_with_capacity(1000, || unreachable!())?;
/// assert!(v.capacity() >= 1000 && v.is_empty());
/// let e = try_with_capacity::<f64>(usize::MAX / 8, || "a population".into()).unwrap_err();
/// assert!(e.to_string().starts_with("a population needs"), "{e}");
/// # Ok::<(), optbench_core::Error>(())
/// ```
pub fn try_with_capacity<T>(n: usize, what: impl FnOnce() -> String) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| Error::Allocation {
        what: what(),
        bytes: (n as u64).saturating_mul(std::mem::size_of::<T>() as u64),
    })?;
    Ok(v)
}

fn memory_syntax(value: &str) -> Error {
    Error::param(
        MAX_RUN_MEMORY_ENV,
        format!("{value:?}"),
        &format!(
            "a byte count >= 1 such as 4294967296, or an integer with a unit KiB, MiB, GiB or \
             TiB such as 8GiB (at most {} bytes)",
            u64::MAX
        ),
    )
}

/// The bytes of as many `f64`s as the product of `factors` (8 bytes each), saturating at
/// `u64::MAX` instead of overflowing: `f64_bytes(&[points, dim])` is a population.
///
/// ```
/// use optbench_core::limits::f64_bytes;
/// assert_eq!(f64_bytes(&[10, 3]), 240);
/// assert_eq!(f64_bytes(&[usize::MAX, usize::MAX]), u64::MAX);
/// ```
pub fn f64_bytes(factors: &[usize]) -> u64 {
    factors
        .iter()
        .fold(8u64, |acc, &f| acc.saturating_mul(f as u64))
}

/// A byte count for messages: `2.0 GiB (2147483648 bytes)`.
///
/// ```
/// use optbench_core::limits::Bytes;
/// assert_eq!(Bytes(2 << 30).to_string(), "2.0 GiB (2147483648 bytes)");
/// assert_eq!(Bytes(100).to_string(), "100 bytes");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bytes(pub u64);

impl std::fmt::Display for Bytes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        const UNITS: [&str; 6] = ["KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
        let mut value = self.0 as f64;
        let mut unit = None;
        for u in UNITS {
            if value < 1024.0 {
                break;
            }
            value /= 1024.0;
            unit = Some(u);
        }
        match unit {
            None => write!(f, "{} bytes", self.0),
            Some(u) => write!(f, "{value:.1} {u} ({} bytes)", self.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_limits_parse_with_binary_units_only() {
        assert_eq!(RunLimits::parse("1024").unwrap().max_memory(), 1024);
        assert_eq!(
            RunLimits::parse(" 512 MiB ").unwrap().max_memory(),
            512 << 20
        );
        assert_eq!(RunLimits::parse("3tib").unwrap().max_memory(), 3 << 40);
        for bad in [
            "",
            "0",
            "lots",
            "1.5GiB",
            "-1",
            "8GB",
            "99999999999TiB",
            "GiB",
        ] {
            let e = RunLimits::parse(bad).unwrap_err().to_string();
            assert!(
                e.contains(MAX_RUN_MEMORY_ENV) && e.contains("GiB"),
                "{bad}: {e}"
            );
        }
    }

    #[test]
    fn a_state_over_the_limit_is_refused_naming_it() {
        let limits = RunLimits::new(1000);
        assert!(limits.check_memory(|| unreachable!(), 1000).is_ok());
        let e = limits
            .check_memory(|| "a thing".into(), 1001)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("a thing needs 1001 bytes"), "{e}");
        assert!(e.contains("limit of 1000 bytes"), "{e}");
        assert!(e.contains("OPTBENCH_MAX_RUN_MEMORY=16GiB"), "{e}");
    }
}
