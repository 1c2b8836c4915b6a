//! Shards: a deterministic share `K/N` of an experiment's grid of runs.
//!
//! # How shares are balanced
//! By run count, round-robin: the grid's cells (view, problem, optimiser, repetition) are
//! put in a stable order (by view name, problem label, optimiser label, then repetition:
//! the order of the experiment file does not matter; see [`stable_order`]) and cell `i` (0-based) goes to shard
//! `i mod N + 1`. Every shard gets `floor(C/N)` or `ceil(C/N)` of the `C` cells, and every
//! (problem, optimiser) group is spread over the shards as evenly, so a costly problem or
//! optimiser weighs on every shard alike rather than on one.
//!
//! `--shard slurm` reads K and N from a Slurm job array, whose task ids are
//! `MIN, MIN + STEP, ..., MAX` (`--array=MIN-MAX` or `--array=MIN-MAX:STEP`):
//! `K = (ID - MIN) / STEP + 1` and `N = COUNT`, from `SLURM_ARRAY_TASK_ID`,
//! `SLURM_ARRAY_TASK_MIN` (1 when absent), `SLURM_ARRAY_TASK_STEP` (1 when absent),
//! `SLURM_ARRAY_TASK_MAX` (`MIN + (COUNT - 1) STEP` when absent) and
//! `SLURM_ARRAY_TASK_COUNT`. Before anything runs it refuses, with the reason, an id
//! that is not one of the array's, and a `COUNT` other than `(MAX - MIN) / STEP + 1`:
//! an array such as `--array=1,4,7-9` is no arithmetic progression, so its ids cannot
//! be numbered as shards (use a contiguous or stepped range, or `--shard K/N`).

use crate::error::{Error, Result, ShardError};

/// Shard `k` of `n`, `1 <= k <= n`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    k: u32,
    n: u32,
}

impl Shard {
    /// Shard `k` of `n`.
    ///
    /// # Errors
    /// Unless `1 <= k <= n`.
    pub fn new(k: u32, n: u32) -> Result<Self> {
        if n == 0 || k == 0 || k > n {
            return Err(ShardError::Range { k, n }.into());
        }
        Ok(Shard { k, n })
    }

    /// Parses `K/N` or `slurm` (the latter from the environment, see the module docs).
    ///
    /// ```
    /// use optbench::shard::Shard;
    /// let s = Shard::parse("2/3").unwrap();
    /// assert_eq!((s.k(), s.n()), (2, 3));
    /// assert!(Shard::parse("4/3").is_err());
    /// ```
    ///
    /// # Errors
    /// Anything else, naming the allowed forms.
    pub fn parse(text: &str) -> Result<Self> {
        if text == "slurm" {
            return Self::from_slurm(|k| std::env::var(k).ok());
        }
        let bad = || {
            Error::from(ShardError::Syntax {
                given: text.to_owned(),
            })
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let k = k.trim().parse().map_err(|_| bad())?;
        let n = n.trim().parse().map_err(|_| bad())?;
        Self::new(k, n)
    }

    /// K and N from a Slurm job array's variables, read with `var` (see the module docs).
    ///
    /// ```
    /// use optbench::shard::Shard;
    /// // sbatch --array=1-5:2: tasks 1, 3 and 5 are shards 1/3, 2/3 and 3/3.
    /// let env = |id: &'static str| {
    ///     move |k: &str| match k {
    ///         "SLURM_ARRAY_TASK_ID" => Some(id.to_owned()),
    ///         "SLURM_ARRAY_TASK_MIN" => Some("1".to_owned()),
    ///         "SLURM_ARRAY_TASK_MAX" => Some("5".to_owned()),
    ///         "SLURM_ARRAY_TASK_STEP" => Some("2".to_owned()),
    ///         "SLURM_ARRAY_TASK_COUNT" => Some("3".to_owned()),
    ///         _ => None,
    ///     }
    /// };
    /// assert_eq!(Shard::from_slurm(env("3")).unwrap(), Shard::new(2, 3).unwrap());
    /// assert_eq!(Shard::from_slurm(env("5")).unwrap(), Shard::new(3, 3).unwrap());
    /// assert!(Shard::from_slurm(env("2")).is_err()); // not one of the array's ids
    /// ```
    ///
    /// # Errors
    /// A variable missing or not a number, a step of 0, an id that is not one of the
    /// array's, or a count that does not match the array's range (a list of ids such as
    /// `--array=1,4,7-9`).
    pub fn from_slurm(var: impl Fn(&str) -> Option<String>) -> Result<Self> {
        let get = |name: &str| -> Result<Option<u64>> {
            var(name)
                .map(|v| {
                    v.trim().parse::<u32>().map(u64::from).map_err(|_| {
                        Error::from(ShardError::SlurmNumber {
                            name: name.to_owned(),
                            value: v.clone(),
                        })
                    })
                })
                .transpose()
        };
        let required = |name: &str| -> Result<u64> {
            get(name)?.ok_or_else(|| {
                Error::from(ShardError::SlurmUnset {
                    name: name.to_owned(),
                })
            })
        };
        let id = required("SLURM_ARRAY_TASK_ID")?;
        let count = required("SLURM_ARRAY_TASK_COUNT")?;
        let min = get("SLURM_ARRAY_TASK_MIN")?.unwrap_or(1);
        let step = get("SLURM_ARRAY_TASK_STEP")?.unwrap_or(1);
        if step == 0 {
            return Err(ShardError::SlurmStep.into());
        }
        if count == 0 {
            return Err(ShardError::SlurmCount.into());
        }
        // u32 values: (count - 1) * step + min fits in u64.
        let max = get("SLURM_ARRAY_TASK_MAX")?.unwrap_or(min + (count - 1) * step);
        let names = format!(
            "SLURM_ARRAY_TASK_MIN={min}, SLURM_ARRAY_TASK_MAX={max}, SLURM_ARRAY_TASK_STEP={step}"
        );
        if max < min || (max - min) % step != 0 {
            return Err(ShardError::SlurmRange { names }.into());
        }
        let tasks = (max - min) / step + 1;
        if count != tasks {
            return Err(ShardError::SlurmList {
                count,
                names,
                tasks,
            }
            .into());
        }
        if id < min || id > max || (id - min) % step != 0 {
            return Err(ShardError::SlurmId { id, names }.into());
        }
        let k = (id - min) / step + 1;
        // k <= count <= u32::MAX, checked above.
        let (k, n) = (u32::try_from(k), u32::try_from(count));
        match (k, n) {
            (Ok(k), Ok(n)) => Self::new(k, n),
            _ => Err(ShardError::SlurmTooLarge { id, count }.into()),
        }
    }

    /// K, from 1.
    pub fn k(&self) -> u32 {
        self.k
    }

    /// N.
    pub fn n(&self) -> u32 {
        self.n
    }

    /// Whether the cell at `index` of the stable order (see the module docs) is this
    /// shard's.
    pub fn owns(&self, index: usize) -> bool {
        index % self.n as usize == (self.k - 1) as usize
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// The stable order of cells `(view, problem, optimizer, rep)`: views sorted by name,
/// then problems by label, then the view's optimisers by label, then rep. `views` gives
/// each view's name and optimiser labels (one unnamed view of every optimiser for an
/// experiment without `[[views]]`, whose order is then that of problem, optimiser, rep).
pub fn stable_order<'a>(
    views: &[(&'a str, Vec<&'a str>)],
    problems: impl Iterator<Item = &'a str>,
    repetitions: u32,
) -> Vec<(String, String, String, u32)> {
    let mut ps: Vec<&str> = problems.collect();
    ps.sort_unstable();
    let mut vs: Vec<(&str, Vec<&str>)> = views.to_vec();
    vs.sort_unstable_by_key(|(name, _)| *name);
    let mut cells = Vec::new();
    for (v, os) in &mut vs {
        os.sort_unstable();
        for p in &ps {
            for o in os.iter() {
                for rep in 0..repetitions {
                    cells.push(((*v).to_owned(), (*p).to_owned(), (*o).to_owned(), rep));
                }
            }
        }
    }
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_partition_the_grid_and_differ_by_at_most_one() {
        let cells = stable_order(&[("", vec!["y", "x", "z"])], ["b", "a"].into_iter(), 7);
        assert_eq!(cells[0], ("".into(), "a".into(), "x".into(), 0));
        for n in 1..=5 {
            let sizes: Vec<usize> = (1..=n)
                .map(|k| {
                    let s = Shard::new(k, n).unwrap();
                    (0..cells.len()).filter(|&i| s.owns(i)).count()
                })
                .collect();
            assert_eq!(sizes.iter().sum::<usize>(), 42);
            assert!(sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1);
        }
    }

    #[test]
    fn slurm_variables_give_k_and_n() {
        let env = |id: &'static str, count: &'static str, min: Option<&'static str>| {
            move |k: &str| match k {
                "SLURM_ARRAY_TASK_ID" => Some(id.to_owned()),
                "SLURM_ARRAY_TASK_COUNT" => Some(count.to_owned()),
                "SLURM_ARRAY_TASK_MIN" => min.map(str::to_owned),
                _ => None,
            }
        };
        assert_eq!(
            Shard::from_slurm(env("3", "3", Some("1"))).unwrap(),
            Shard::new(3, 3).unwrap()
        );
        assert_eq!(
            Shard::from_slurm(env("0", "4", Some("0"))).unwrap(),
            Shard::new(1, 4).unwrap()
        );
        assert_eq!(
            Shard::from_slurm(env("2", "2", None)).unwrap(),
            Shard::new(2, 2).unwrap()
        );
        assert!(Shard::from_slurm(env("5", "3", Some("1"))).is_err());
        let err = Shard::from_slurm(|_| None).unwrap_err().to_string();
        assert!(err.contains("SLURM_ARRAY_TASK_ID"), "{err}");
    }

    /// The variables of one task: `(name suffix, value)` pairs.
    fn array(vars: &[(&str, &str)]) -> Result<Shard> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(k, v)| (format!("SLURM_ARRAY_TASK_{k}"), (*v).to_owned()))
            .collect();
        Shard::from_slurm(move |name| vars.iter().find(|(k, _)| k == name).map(|(_, v)| v.clone()))
    }

    #[test]
    fn a_stepped_array_maps_every_task_to_its_shard() {
        // sbatch --array=1-5:2: tasks 1, 3, 5.
        let task = |id| {
            array(&[
                ("ID", id),
                ("MIN", "1"),
                ("MAX", "5"),
                ("STEP", "2"),
                ("COUNT", "3"),
            ])
        };
        assert_eq!(task("1").unwrap(), Shard::new(1, 3).unwrap());
        assert_eq!(task("3").unwrap(), Shard::new(2, 3).unwrap());
        assert_eq!(task("5").unwrap(), Shard::new(3, 3).unwrap());
        // sbatch --array=10-40:10 (COUNT 4), and a contiguous array from 0.
        let tens = |id| {
            array(&[
                ("ID", id),
                ("MIN", "10"),
                ("MAX", "40"),
                ("STEP", "10"),
                ("COUNT", "4"),
            ])
        };
        assert_eq!(tens("30").unwrap(), Shard::new(3, 4).unwrap());
        let zero = array(&[("ID", "7"), ("MIN", "0"), ("MAX", "7"), ("COUNT", "8")]);
        assert_eq!(zero.unwrap(), Shard::new(8, 8).unwrap());
    }

    #[test]
    fn an_id_off_the_grid_is_refused() {
        for id in ["2", "4", "0", "7"] {
            let e = array(&[
                ("ID", id),
                ("MIN", "1"),
                ("MAX", "5"),
                ("STEP", "2"),
                ("COUNT", "3"),
            ])
            .unwrap_err()
            .to_string();
            assert!(
                e.contains(&format!(
                    "SLURM_ARRAY_TASK_ID={id} is not one of the array's ids"
                )),
                "{e}"
            );
        }
    }

    #[test]
    fn a_count_inconsistent_with_the_range_is_refused() {
        // --array=1-5:2 claimed as 5 tasks, and a range whose MAX is off its step.
        let e = array(&[
            ("ID", "3"),
            ("MIN", "1"),
            ("MAX", "5"),
            ("STEP", "2"),
            ("COUNT", "5"),
        ])
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("SLURM_ARRAY_TASK_COUNT=5") && e.contains("3 tasks"),
            "{e}"
        );
        let e = array(&[
            ("ID", "1"),
            ("MIN", "1"),
            ("MAX", "6"),
            ("STEP", "2"),
            ("COUNT", "3"),
        ])
        .unwrap_err()
        .to_string();
        assert!(e.contains("is no range of ids"), "{e}");
        let e = array(&[("ID", "1"), ("MIN", "1"), ("STEP", "0"), ("COUNT", "3")])
            .unwrap_err()
            .to_string();
        assert!(e.contains("SLURM_ARRAY_TASK_STEP=0"), "{e}");
    }

    #[test]
    fn a_sparse_array_is_refused_with_the_alternatives() {
        // sbatch --array=1,4,7-9: ids 1, 4, 7, 8, 9; Slurm sets no step.
        for id in ["1", "4", "7", "9"] {
            let e = array(&[("ID", id), ("MIN", "1"), ("MAX", "9"), ("COUNT", "5")])
                .unwrap_err()
                .to_string();
            assert!(e.contains("not a contiguous or stepped range"), "{e}");
            assert!(
                e.contains("--array=MIN-MAX:STEP") && e.contains("--shard K/N"),
                "{e}"
            );
        }
    }
}
