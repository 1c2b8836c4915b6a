//! `provenance.json`: which build, machine and command made a results directory.
//!
//! The file holds one entry per session that wrote records: the first `run`, each
//! `--resume`, each shard (a merge keeps every shard's entries and adds its own).
//!
//! ```json
//! {"entries": [{"role": "run", "shard": "2/3", "optbench_version": "0.1.0",
//!   "git_commit": "e41e1c8...", "rustc": "rustc 1.95.0 (...)", "target": "x86_64-unknown-linux-gnu",
//!   "profile": "release", "os": "linux x86_64 (Debian GNU/Linux 12 (bookworm))",
//!   "cpu": "AMD EPYC ...", "logical_cores": 2, "threads": 2, "host": "node1",
//!   "started": "2026-12-15T21:40:00Z", "ended": "2026-12-15T21:41:07Z",
//!   "command": ["optbench", "run", "experiments/paper.toml", "--shard", "2/3"],
//!   "producer": "optbench, optbench 0.1.0, stock plugins", "runs": 90}]}
//! ```
//!
//! `git_commit` is the commit the binary was built from (`unknown` when it was not built
//! from a git checkout); `profile` is cargo's (`debug` or `release`).

use crate::error::{Error, Result};
use crate::io::write_atomic;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

/// The file's name in a results directory.
pub use crate::layout::PROVENANCE_FILE;

/// The binary that writes a session: its version and build (supplied by the application,
/// which knows them at compile time) and the line naming it and its plugins.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Producer {
    /// optbench's version.
    pub version: String,
    /// The git commit of the build, or `unknown`.
    pub git_commit: String,
    /// `rustc --version` of the build.
    pub rustc: String,
    /// The target triple.
    pub target: String,
    /// Cargo's profile (`debug`, `release`).
    pub profile: String,
    /// The binary and the plugins it adds to the stock set
    /// (`optbench::Registry::producer`), empty for a library caller that names none.
    pub line: String,
}

impl Provenance {
    /// The distinct producers of the sessions, in order, joined by `; ` (empty when no
    /// session names one): what the report states as the binary that made the runs.
    pub fn producers(&self) -> String {
        let mut seen: Vec<&str> = Vec::new();
        for e in &self.entries {
            if !e.producer.is_empty() && !seen.contains(&e.producer.as_str()) {
                seen.push(&e.producer);
            }
        }
        seen.join("; ")
    }
}

/// Every session that wrote into a results directory.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// In the order they ran.
    pub entries: Vec<Session>,
}

/// One session: the build, the machine, the command, the times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Session {
    /// `run` or `merge`.
    pub role: String,
    /// The shard `K/N` this session ran, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// optbench's version.
    pub optbench_version: String,
    /// The git commit of the build, or `unknown`.
    pub git_commit: String,
    /// `rustc --version` of the build.
    pub rustc: String,
    /// The target triple.
    pub target: String,
    /// Cargo's profile (`debug`, `release`).
    pub profile: String,
    /// Operating system and architecture (and the distribution, where known).
    pub os: String,
    /// The CPU model, or `unknown`.
    pub cpu: String,
    /// Logical cores of the machine.
    pub logical_cores: usize,
    /// Worker threads used.
    pub threads: usize,
    /// Host name, or `unknown`.
    pub host: String,
    /// Start, UTC, RFC 3339.
    pub started: String,
    /// End, UTC, RFC 3339.
    pub ended: String,
    /// The command line.
    pub command: Vec<String>,
    /// The binary and the plugins it adds to the stock set ([`Producer::line`]); empty
    /// when none was named (a library caller).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub producer: String,
    /// Runs executed in this session.
    pub runs: usize,
    /// A merge only: the runs of the grid no input held (`--allow-partial`), as
    /// `problem / optimizer / rep`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub missing_runs: Vec<String>,
    /// The external plugins this session started: id, kind, command as written, the
    /// program it resolved to, working directory, added environment, identity.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plugins: Vec<serde_json::Value>,
    /// Set when this entry replaced a damaged `provenance.json` ([`Provenance::rebuild`]):
    /// what was wrong with it; the sessions before this one are unknown.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebuilt: Option<String>,
}

impl Session {
    /// The session of this process, written by `producer` and started now; [`Session::finish`]
    /// sets the end and counts.
    pub fn begin(role: &str, shard: Option<String>, threads: usize, producer: &Producer) -> Self {
        let now = utc_now();
        Session {
            role: role.to_owned(),
            shard,
            optbench_version: producer.version.clone(),
            git_commit: producer.git_commit.clone(),
            rustc: producer.rustc.clone(),
            target: producer.target.clone(),
            profile: producer.profile.clone(),
            os: os(),
            cpu: cpu_model(),
            logical_cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
            threads,
            host: host_name(),
            started: now.clone(),
            ended: now,
            command: std::env::args_os()
                .map(|a| a.to_string_lossy().into_owned())
                .collect(),
            producer: producer.line.clone(),
            runs: 0,
            missing_runs: Vec::new(),
            plugins: Vec::new(),
            rebuilt: None,
        }
    }

    /// Sets the end time and the number of runs executed.
    pub fn finish(&mut self, runs: usize) {
        self.ended = utc_now();
        self.runs = runs;
    }
}

impl Provenance {
    /// The runs a partial merge left out, if the last session was such a merge.
    pub fn missing_runs(&self) -> &[String] {
        self.entries
            .last()
            .filter(|e| e.role == "merge")
            .map_or(&[], |e| e.missing_runs.as_slice())
    }

    /// Reads `DIR/provenance.json`; a missing file is an empty provenance.
    ///
    /// # Errors
    /// The file exists but cannot be read or parsed.
    pub fn read(dir: &Path) -> Result<Self> {
        let path = dir.join(PROVENANCE_FILE);
        match crate::io::read_text(&path, crate::io::MAX_METADATA_FILE)? {
            Some(text) => serde_json::from_str(&text).map_err(|e| Error::Invalid {
                path,
                message: format!(
                    "not a provenance file: {e}; `optbench validate DIR` rebuilds it (marked \
                     as rebuilt: the sessions it listed are lost)"
                ),
            }),
            None => Ok(Provenance::default()),
        }
    }

    /// Rebuilds a damaged `DIR/provenance.json` (a regular file that does not parse): one
    /// entry of `session`, marked [`Session::rebuilt`] with what was wrong. Returns that
    /// reason, or `None` when the file reads (or is missing) and is kept as it is.
    ///
    /// # Errors
    /// The file cannot be read (not a regular file, too large) or written.
    pub fn rebuild(dir: &Path, mut session: Session) -> Result<Option<String>> {
        match Self::read(dir) {
            Ok(_) => Ok(None),
            Err(Error::Invalid { message, .. }) if message.starts_with("not a provenance") => {
                let reason = message.split(';').next().unwrap_or_default().to_owned();
                session.rebuilt = Some(reason.clone());
                Provenance {
                    entries: vec![session],
                }
                .write(dir)?;
                Ok(Some(reason))
            }
            Err(e) => Err(e),
        }
    }

    /// Writes `DIR/provenance.json` atomically.
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn write(&self, dir: &Path) -> Result<()> {
        let path = dir.join(PROVENANCE_FILE);
        let mut text = serde_json::to_string_pretty(self)
            .map_err(|e| Error::io(&path, std::io::Error::other(e)))?;
        text.push('\n');
        write_atomic(&path, text.as_bytes())
    }
}

/// Now, UTC, as `YYYY-MM-DDTHH:MM:SSZ`.
pub fn utc_now() -> String {
    let secs = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    utc(secs)
}

/// Seconds since the Unix epoch as `YYYY-MM-DDTHH:MM:SSZ` (proleptic Gregorian calendar;
/// Howard Hinnant's `civil_from_days`).
pub fn utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

fn os() -> String {
    let base = format!("{} {}", std::env::consts::OS, std::env::consts::ARCH);
    let pretty = std::fs::read_to_string("/etc/os-release")
        .ok()
        .and_then(|t| {
            t.lines()
                .find_map(|l| l.strip_prefix("PRETTY_NAME="))
                .map(|v| v.trim_matches('"').to_owned())
        });
    match pretty {
        Some(p) => format!("{base} ({p})"),
        None => base,
    }
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name") || l.starts_with("Model"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".into())
}

fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .map(|s| s.trim().to_owned())
        .or_else(|| std::env::var("HOSTNAME").ok())
        .or_else(|| std::env::var("COMPUTERNAME").ok())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values from `date -u -d @SECS +%FT%TZ` (GNU coreutils).
    #[test]
    fn utc_matches_gnu_date() {
        assert_eq!(utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc(1_700_000_000), "2023-11-14T22:13:20Z");
        assert_eq!(utc(4_102_444_799), "2099-12-31T23:59:59Z");
    }
}
