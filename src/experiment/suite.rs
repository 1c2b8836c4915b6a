//! Suites in experiment files: a whole benchmark suite, or a slice of it, in one table.
//!
//! A `[[suites]]` table stands for many `[[problems]]` tables. It is expanded when the
//! experiment is parsed, into the ordinary problem list (after the `[[problems]]`
//! entries), so the runner, the records and the report see plain problems such as
//! `bbob?dim=5&function=3&instance=2`.
//!
//! ```toml
//! repetitions = 1            # COCO's convention: one run per instance
//!
//! [[suites]]
//! id = "bbob"                # the noiseless COCO/BBOB suite (problem family `bbob`)
//! functions = "1-24"         # default: all 24
//! dimensions = [2, 5, 10]    # default: COCO's 2, 3, 5, 10, 20, 40
//! year = 2023                # COCO's instances of that year: 1-5, 101-110
//! # instances = "1-5,101-110"  (instead of `year`: the instances themselves)
//! ```
//!
//! `id` is one of [`SUITES`]: `bbob`; `bbob-boxed` (optima anywhere in the box, `+inf`
//! outside it); `bbob-largescale` (dimensions 20, 40, 80, 160, 320, 640 by default;
//! permuted block rotations); `bbob-mixint` (dimensions 5, 10, 20, 40, 80, 160 by default,
//! multiples of 5; four fifths of the variables integer, rounded by the problem);
//! `bbob-noisy` (functions 101-130, noisy values scored on their noise-free values);
//! `bbob-constrained` (functions 1-54: nine objectives with six numbers of linear
//! constraints each); `bbob-biobj` (functions 1-55: pairs of bbob functions, two
//! objectives scored by COCO's hypervolume indicator), `bbob-biobj-ext` (1-92) and
//! `bbob-biobj-mixint` (1-92, dimensions 5-160 by default, four fifths of the variables
//! integer). Each expands to problems of the family of the same name, equal to
//! cocoex 2.8.2's. `functions` are a suite's own numbers: 1-24, 101-130 in bbob-noisy,
//! 1-54 in bbob-constrained, 1-55 in bbob-biobj, 1-92 in bbob-biobj-ext and -mixint.
//!
//! `functions`, `dimensions` and `instances` each take an integer (`3`), an array of
//! integers (`[1, 2, 5]`: those, not a range) or a string of comma-separated integers and
//! inclusive ranges (`"1-5,101-110"`). Exactly one of `year` and `instances` is required.
//! The problems are listed as COCO orders its suite: dimension, then function, then
//! instance.
//!
//! # Instances in place of repetitions
//! COCO runs every problem instance once and counts the instances as the runs of a
//! function (15 per function and dimension since 2010). Here, each listed instance is a
//! problem of its own and gets `repetitions` runs, so COCO's convention is
//! `repetitions = 1` with a year's 15 instances. The 2009 set lists instances 1-5 three
//! times each: a list where every instance appears `m` times means `m` runs of each, and
//! needs `repetitions = m` (the runs of one instance are its repetitions, each with its
//! own seed). Other repetition counts with distinct instances are allowed (cocopp reads
//! several runs per instance too, and only warns that the set is not a COCO year's).
//!
//! # COCO years
//! As `suite_bbob.c` defines them (BBOB.md §1): 2009 `1-5` three times; 2010 `1-15`;
//! 2012 `1-5,21-30`; 2013 `1-5,31-40`; 2015 `1-5,41-50`; 2016 `1-5,51-60`; 2017
//! `1-5,61-70`; 2018-2020 `1-5,71-80`; 2021-2022 `1-5,91-100`; 2023 and later
//! `1-5,101-110`. 2011 and 2014 had no new set; they are errors, as in COCO. The other
//! suites' years are [`year_instances`]'s: bbob-boxed 2023 (`1-5,101-110`) and 0
//! (`1-15`); bbob-largescale and bbob-constrained 0 and 2009 on, bbob-mixint every year,
//! bbob-noisy 2009 and before (`1-15`); bbob-biobj and -ext 0 and 2016 (`1-10`), every
//! other year `1-15`; bbob-biobj-mixint every year (`1-15`).

use super::PluginFile;
use crate::registry::{BuiltProblem, Registry, Spec, toml_table_to_json};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

pub use crate::error::SuiteError;

/// The suites an experiment file can name: COCO's suites of the bbob functions, each a
/// problem family of the same name, and each one the report's COCO section serves (the
/// one list, the report's).
pub use optbench_report::coco::SUITES;

/// COCO's bbob dimensions, the default of `dimensions` (bbob and bbob-boxed).
pub const BBOB_DIMENSIONS: [u64; 6] = [2, 3, 5, 10, 20, 40];

/// COCO's bbob-largescale dimensions, its default of `dimensions`.
pub const LARGESCALE_DIMENSIONS: [u64; 6] = [20, 40, 80, 160, 320, 640];

/// COCO's bbob-mixint dimensions, its default of `dimensions` (any multiple of 5 works).
pub const MIXINT_DIMENSIONS: [u64; 6] = [5, 10, 20, 40, 80, 160];

/// COCO's dimensions of a suite of [`SUITES`].
fn default_dimensions(suite: &str) -> &'static [u64] {
    match suite {
        "bbob-largescale" => &LARGESCALE_DIMENSIONS,
        "bbob-mixint" | "bbob-biobj-mixint" => &MIXINT_DIMENSIONS,
        _ => &BBOB_DIMENSIONS,
    }
}

/// The function numbers of a suite of [`SUITES`]: 1-24, 101-130 in bbob-noisy, 1-54 in
/// bbob-constrained
/// ([`CONSTRAINED_FUNCTIONS`](optbench_problems::bbob::CONSTRAINED_FUNCTIONS)), and the
/// two-objective suites' ([`BiobjSuite::functions`](optbench_problems::bbob::BiobjSuite::functions)).
fn function_range(suite: &str) -> std::ops::RangeInclusive<u64> {
    use optbench_problems::bbob::BiobjSuite;
    match suite {
        "bbob-noisy" => 101..=130,
        "bbob-constrained" => 1..=u64::from(optbench_problems::bbob::CONSTRAINED_FUNCTIONS),
        "bbob-biobj" => 1..=u64::from(BiobjSuite::Biobj.functions()),
        "bbob-biobj-ext" => 1..=u64::from(BiobjSuite::Ext.functions()),
        "bbob-biobj-mixint" => 1..=u64::from(BiobjSuite::Mixint.functions()),
        _ => 1..=BBOB_FUNCTIONS,
    }
}

/// COCO's instances of a year in a suite of [`SUITES`] (`suite_*_get_instances_by_year`):
/// bbob's as [`bbob_year`]; bbob-boxed 2023 `1-5,101-110` and 0 `1-15`; bbob-largescale
/// and bbob-constrained `1-15` for 0 and from 2009 on; bbob-mixint `1-15` for every
/// year; bbob-noisy `1-15` up to 2009 (its only set); bbob-biobj and bbob-biobj-ext
/// `1-10` for 0 and 2016, `1-15` for every other year (cocoex 2.8.2 takes any);
/// bbob-biobj-mixint `1-15` for every year.
///
/// ```
/// use optbench::suite::year_instances;
/// assert_eq!(year_instances("bbob-boxed", 2023).unwrap().len(), 15);
/// assert_eq!(year_instances("bbob-mixint", 2019).unwrap(), (1..=15).collect::<Vec<_>>());
/// assert!(year_instances("bbob-boxed", 2022).unwrap_err().to_string().contains("2023"));
/// ```
///
/// # Errors
/// A year the suite defines no set for, naming the allowed ones.
pub fn year_instances(suite: &str, year: u32) -> Result<Vec<u64>, SuiteError> {
    let fifteen = || (1..=15).collect::<Vec<u64>>();
    let unknown = |allowed| SuiteError::UnknownYear {
        suite: Some(suite.to_owned()),
        year,
        allowed,
    };
    match (suite, year) {
        ("bbob-boxed", 2023) => Ok((1..=5).chain(101..=110).collect()),
        ("bbob-boxed", 0) | ("bbob-largescale", 0) | ("bbob-mixint" | "bbob-biobj-mixint", _) => {
            Ok(fifteen())
        }
        ("bbob-biobj" | "bbob-biobj-ext", 0 | 2016) => Ok((1..=10).collect()),
        ("bbob-biobj" | "bbob-biobj-ext", _) => Ok(fifteen()),
        ("bbob-largescale" | "bbob-constrained", y) if y == 0 || y >= 2009 => Ok(fifteen()),
        ("bbob-noisy", y) if y <= 2009 => Ok(fifteen()),
        ("bbob-noisy", _) => Err(unknown("up to 2009 (1-15)")),
        ("bbob-boxed", _) => Err(unknown("for 2023 (1-5,101-110) and 0 (1-15)")),
        ("bbob-largescale" | "bbob-constrained", _) => Err(unknown("for 0 and 2009 on (1-15)")),
        _ => bbob_year(year),
    }
}

/// The number of bbob functions.
pub const BBOB_FUNCTIONS: u64 = 24;

/// The most integers one key (`functions`, `dimensions`, `instances`) may stand for once
/// its ranges are expanded: bbob's instances stop at 200,000, so a million leaves room
/// while a typo such as `"1-4000000000"` is refused before anything is expanded.
pub const MAX_LISTED: u64 = 1_000_000;

/// The most problems one suite may stand for (functions × dimensions × instances),
/// checked before any is built or expanded: 100,000, about 46 times COCO's full bbob
/// suite (24 functions × 6 dimensions × 15 instances = 2,160). Every problem is built
/// and held in memory (with its rotation matrices) before the first run.
pub const MAX_SUITE_PROBLEMS: u64 = 100_000;

/// One `[[suites]]` table as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuiteFile {
    /// The suite, one of [`SUITES`]: `"bbob"`.
    pub id: String,
    /// Function numbers (1-24); default all.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub functions: Option<Numbers>,
    /// Dimensions (each >= 2; bbob-mixint: multiples of 5); default COCO's (bbob: 2, 3,
    /// 5, 10, 20, 40).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dimensions: Option<Numbers>,
    /// Instance numbers (each >= 1); exclusive with `year`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub instances: Option<Numbers>,
    /// A COCO year, standing for that year's instances; exclusive with `instances`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub year: Option<u32>,
}

/// Positive integers as written: one integer, an array, or a string of ranges.
///
/// ```
/// use optbench::suite::Numbers;
/// assert_eq!(Numbers::Text("1-3,7".into()).values().unwrap(), [1, 2, 3, 7]);
/// assert_eq!(Numbers::List(vec![1, 24]).values().unwrap(), [1, 24]);
/// assert!(Numbers::Text("5-1".into()).values().is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(untagged)]
pub enum Numbers {
    /// `3`.
    One(u64),
    /// `[1, 2, 5]`.
    List(Vec<u64>),
    /// `"1-5,101-110"`: comma-separated integers and inclusive ranges `a-b`.
    Text(String),
}

impl Numbers {
    /// The integers, in the order written (ranges ascending), duplicates kept.
    ///
    /// # Errors
    /// A malformed item, a descending range, or more than [`MAX_LISTED`] integers in all
    /// (counted before a range is expanded), as a message naming the item.
    pub fn values(&self) -> Result<Vec<u64>, SuiteError> {
        let count = self.count()?;
        match self {
            Numbers::One(n) => Ok(vec![*n]),
            Numbers::List(v) => Ok(v.clone()),
            Numbers::Text(s) => {
                // `count` checked the total against MAX_LISTED (a usize on every target
                // that runs optbench).
                let mut out = Vec::with_capacity(usize::try_from(count).unwrap_or(0));
                for (a, b) in Self::ranges(s)? {
                    out.extend(a..=b);
                }
                Ok(out)
            }
        }
    }

    /// How many integers [`Numbers::values`] stands for, without expanding a range.
    ///
    /// ```
    /// use optbench::suite::Numbers;
    /// assert_eq!(Numbers::Text("1-5,101-110".into()).count().unwrap(), 15);
    /// let e = Numbers::Text("1-18446744073709551615".into()).count().unwrap_err().to_string();
    /// assert!(e.contains("at most 1000000"), "{e}");
    /// ```
    ///
    /// # Errors
    /// A malformed item, a descending range, or more than [`MAX_LISTED`] integers.
    pub fn count(&self) -> Result<u64, SuiteError> {
        let (n, what) = match self {
            Numbers::One(_) => (1, String::new()),
            Numbers::List(v) => (v.len() as u64, format!("{} listed integers", v.len())),
            Numbers::Text(s) => {
                let mut n: u64 = 0;
                for (a, b) in Self::ranges(s)? {
                    // b - a + 1 overflows only for 0-u64::MAX, which is too many anyway.
                    n = n.saturating_add((b - a).saturating_add(1));
                }
                (n, format!("\"{s}\""))
            }
        };
        if n > MAX_LISTED {
            return Err(SuiteError::TooManyIntegers {
                written: what,
                count: n,
                max: MAX_LISTED,
            });
        }
        Ok(n)
    }

    /// The items of `s` as inclusive ranges `(a, b)`, `a <= b` (an integer is `(a, a)`).
    fn ranges(s: &str) -> Result<Vec<(u64, u64)>, SuiteError> {
        let mut out = Vec::new();
        for item in s.split(',').map(str::trim) {
            let int = |t: &str| {
                t.trim()
                    .parse::<u64>()
                    .map_err(|_| SuiteError::NotAnInteger {
                        item: item.to_owned(),
                        text: s.to_owned(),
                    })
            };
            match item.split_once('-') {
                Some((a, b)) => {
                    let (a, b) = (int(a)?, int(b)?);
                    if a > b {
                        return Err(SuiteError::DescendingRange {
                            item: item.to_owned(),
                            text: s.to_owned(),
                        });
                    }
                    out.push((a, b));
                }
                None => {
                    let a = int(item)?;
                    out.push((a, a));
                }
            }
        }
        Ok(out)
    }
}

impl<'de> Deserialize<'de> for Numbers {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Numbers;

            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(
                    "an integer, an array of integers, or a string of ranges such as \"1-5,101-110\"",
                )
            }

            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Numbers, E> {
                u64::try_from(v)
                    .map(Numbers::One)
                    .map_err(|_| E::custom(format!("{v} is negative; expected positive integers")))
            }

            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Numbers, E> {
                Ok(Numbers::One(v))
            }

            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Numbers, E> {
                Ok(Numbers::Text(v.to_owned()))
            }

            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Numbers, A::Error> {
                let mut v = Vec::new();
                while let Some(n) = seq.next_element::<u64>()? {
                    v.push(n);
                }
                Ok(Numbers::List(v))
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// COCO's instances of a year (`suite_bbob_get_instances_by_year`), duplicates kept.
///
/// ```
/// assert_eq!(optbench::suite::bbob_year(2010).unwrap(), (1..=15).collect::<Vec<_>>());
/// assert_eq!(optbench::suite::bbob_year(2009).unwrap().len(), 15); // 1-5 three times
/// assert!(optbench::suite::bbob_year(2011).is_err());
/// ```
///
/// # Errors
/// A year COCO defines no set for, naming the allowed ones.
pub fn bbob_year(year: u32) -> Result<Vec<u64>, SuiteError> {
    let new = |first: u64| (1..=5).chain(first..first + 10).collect::<Vec<u64>>();
    Ok(match year {
        2009 => (0..3).flat_map(|_| 1..=5).collect(),
        2010 => (1..=15).collect(),
        2012 => new(21),
        2013 => new(31),
        2015 => new(41),
        2016 => new(51),
        2017 => new(61),
        2018..=2020 => new(71),
        2021 | 2022 => new(91),
        y if y >= 2023 => new(101),
        _ => {
            return Err(SuiteError::UnknownYear {
                suite: None,
                year,
                allowed: "for 2009, 2010, 2012, 2013, 2015-2022 and 2023 on",
            });
        }
    })
}

/// The problem tables a suite stands for, in COCO's order (dimension, function,
/// instance), given the experiment's `repetitions`.
///
/// ```
/// use optbench::suite::{Numbers, SuiteFile, expand};
/// let s = SuiteFile {
///     id: "bbob".into(),
///     functions: Some(Numbers::List(vec![1, 24])),
///     dimensions: Some(Numbers::One(5)),
///     instances: None,
///     year: Some(2023),
/// };
/// let tables = expand(&s, 1).unwrap();
/// assert_eq!(tables.len(), 2 * 15);
/// assert_eq!(tables[0].id, "bbob");
/// assert_eq!(tables[0].params["function"].as_integer(), Some(1));
/// assert_eq!(tables[14].params["instance"].as_integer(), Some(110));
/// ```
///
/// # Errors
/// An unknown suite, a value out of range, both or neither of `year` and `instances`,
/// or repeated instances that `repetitions` does not match: a message naming the key.
pub fn expand(suite: &SuiteFile, repetitions: u32) -> Result<Vec<PluginFile>, SuiteError> {
    if !SUITES.contains(&suite.id.as_str()) {
        return Err(SuiteError::UnknownSuite {
            id: suite.id.clone(),
            allowed: SUITES.join(", "),
        });
    }
    let dimensions_default = default_dimensions(&suite.id);
    let year = |year: u32| year_instances(&suite.id, year);
    // Sizes first: the product of the three counts, before anything is expanded.
    let count = |key: &'static str, n: &Option<Numbers>, default: usize| {
        n.as_ref()
            .map_or(Ok(default as u64), Numbers::count)
            .map_err(SuiteError::in_key(key))
    };
    let listed_instances = match (&suite.instances, suite.year) {
        (Some(n), None) => n.count().map_err(SuiteError::in_key("instances"))?,
        (None, Some(y)) => year(y).map_or(0, |v| v.len() as u64),
        _ => 0, // both or neither: refused below
    };
    let range = function_range(&suite.id);
    let all: Vec<u64> = range.clone().collect();
    let problems = count("functions", &suite.functions, all.len())?
        .saturating_mul(count(
            "dimensions",
            &suite.dimensions,
            dimensions_default.len(),
        )?)
        .saturating_mul(listed_instances);
    if problems > MAX_SUITE_PROBLEMS {
        return Err(SuiteError::TooManyProblems {
            count: problems,
            max: MAX_SUITE_PROBLEMS,
        });
    }
    let read = |key: &'static str, n: &Option<Numbers>, default: &[u64]| {
        n.as_ref()
            .map_or_else(|| Ok(default.to_vec()), Numbers::values)
            .map_err(SuiteError::in_key(key))
    };
    let functions = distinct("functions", read("functions", &suite.functions, &all)?)?;
    if let Some(f) = functions.iter().find(|f| !range.contains(f)) {
        return Err(SuiteError::UnknownFunction {
            suite: suite.id.clone(),
            function: *f,
            first: *range.start(),
            last: *range.end(),
        });
    }
    let dimensions = distinct(
        "dimensions",
        read("dimensions", &suite.dimensions, dimensions_default)?,
    )?;
    if let Some(d) = dimensions.iter().find(|&&d| d < 2) {
        return Err(SuiteError::DimensionBelowTwo { dimension: *d });
    }
    let listed = match (&suite.instances, suite.year) {
        (Some(n), None) => n.values().map_err(SuiteError::in_key("instances"))?,
        (None, Some(y)) => year(y)?,
        (Some(_), Some(_)) => return Err(SuiteError::YearAndInstances),
        (None, None) => return Err(SuiteError::NoYearOrInstances),
    };
    let instances = instances_once(&listed, repetitions)?;
    let mut out = Vec::new();
    for &dim in &dimensions {
        for &function in &functions {
            for &instance in &instances {
                let mut params = toml::Table::new();
                for (key, value) in [("function", function), ("dim", dim), ("instance", instance)] {
                    let value =
                        i64::try_from(value).map_err(|_| SuiteError::TooLarge { key, value })?;
                    params.insert(key.into(), toml::Value::Integer(value));
                }
                out.push(PluginFile {
                    id: suite.id.clone(),
                    adapt: Vec::new(),
                    params,
                });
            }
        }
    }
    Ok(out)
}

/// `values` without duplicates (an error names the first one).
fn distinct(key: &'static str, values: Vec<u64>) -> Result<Vec<u64>, SuiteError> {
    let mut set = std::collections::HashSet::with_capacity(values.len());
    let mut seen = Vec::with_capacity(values.len());
    for v in values {
        if !set.insert(v) {
            return Err(SuiteError::ListedTwice { key, value: v });
        }
        seen.push(v);
    }
    if seen.is_empty() {
        return Err(SuiteError::NoValue { key });
    }
    Ok(seen)
}

/// The distinct instances of a listing in first-seen order, checking that every instance
/// is listed equally often (`m` times) and, when `m > 1`, that `repetitions == m`.
fn instances_once(listed: &[u64], repetitions: u32) -> Result<Vec<u64>, SuiteError> {
    if let Some(&instance) = listed.iter().find(|&&i| i == 0) {
        return Err(SuiteError::NotAnInstance { instance });
    }
    let mut counts: BTreeMap<u64, u32> = BTreeMap::new();
    let mut order = Vec::new();
    for &i in listed {
        let c = counts.entry(i).or_insert(0);
        if *c == 0 {
            order.push(i);
        }
        *c += 1;
    }
    let m = counts.values().copied().max().unwrap_or(0);
    if m == 0 {
        return Err(SuiteError::NoInstance);
    }
    if counts.values().any(|&c| c != m) {
        return Err(SuiteError::UnevenInstances);
    }
    if m > 1 && repetitions != m {
        return Err(SuiteError::RepetitionsMismatch {
            listed: m,
            repetitions,
        });
    }
    Ok(order)
}

/// Builds the problems of every suite and appends them to `problems`, rejecting a label
/// already present; errors name `suites[i]` and the problem.
pub(crate) fn build_into(
    problems: &mut Vec<BuiltProblem>,
    suites: &[SuiteFile],
    repetitions: u32,
    registry: &Registry,
) -> Result<(), SuiteError> {
    // Labels and (id, parameters) already present, so that a suite of many problems is
    // checked in linear time.
    let mut labels: HashMap<String, usize> = HashMap::new();
    let mut same: HashMap<(String, String), usize> = HashMap::new();
    for (k, p) in problems.iter().enumerate() {
        labels.entry(p.label.clone()).or_insert(k);
        same.entry((p.problem.id().to_owned(), p.params.to_string()))
            .or_insert(k);
    }
    for (i, suite) in suites.iter().enumerate() {
        let tables = expand(suite, repetitions).map_err(|e| SuiteError::InSuite {
            index: i,
            error: Box::new(e),
        })?;
        let problem = |e| SuiteError::Problem {
            index: i,
            error: Box::new(e),
        };
        for table in tables {
            let spec = Spec::new(&table.id, toml_table_to_json(&table.params)).map_err(problem)?;
            let built = registry.problem(&spec).map_err(problem)?;
            // The same problem under another label (`bbob?dim=2` is function 1, instance
            // 1) counts as listed twice too.
            let key = (built.problem.id().to_owned(), built.params.to_string());
            if let Some(&k) = labels.get(&built.label).or_else(|| same.get(&key)) {
                return Err(SuiteError::ProblemListedTwice {
                    index: i,
                    label: built.label,
                    first: problems[k].label.clone(),
                });
            }
            labels.insert(built.label.clone(), problems.len());
            same.insert(key, problems.len());
            problems.push(built);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_ranges_are_refused_before_they_are_expanded() {
        let text = |t: &str| Some(Numbers::Text(t.into()));
        for range in [
            "1-18446744073709551615",
            "1-4000000000",
            "0-18446744073709551615",
        ] {
            let started = std::time::Instant::now();
            let e = expand(&suite(text(range), None), 1)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("instances: "), "{e}");
            assert!(e.contains(range) && e.contains("at most 1000000"), "{e}");
            assert!(started.elapsed().as_secs() < 1);
        }
        // Many ranges adding up beyond the limit, and functions and dimensions likewise.
        let many = (0..20).map(|k| format!("{}-{}", k * 100_000 + 1, (k + 1) * 100_000));
        let e = Numbers::Text(many.collect::<Vec<_>>().join(","))
            .count()
            .unwrap_err()
            .to_string();
        assert!(e.contains("2000000 integers"), "{e}");
        let mut s = suite(None, Some(2023));
        s.functions = text("1-99999999999");
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(e.starts_with("functions: ") && e.contains("at most"), "{e}");
        let mut s = suite(None, Some(2023));
        s.dimensions = text("2-18446744073709551615");
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(
            e.starts_with("dimensions: ") && e.contains("at most"),
            "{e}"
        );
        // An integer beyond u64 names the item and the range of integers.
        let e = Numbers::Text("1-18446744073709551616".into())
            .values()
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`1-18446744073709551616`") && e.contains("0 to"),
            "{e}"
        );
    }

    #[test]
    fn the_product_of_the_counts_is_limited_before_building() {
        // 24 functions x 1000 dimensions x 15 instances = 360,000 problems.
        let mut s = suite(None, Some(2023));
        s.functions = None;
        s.dimensions = Some(Numbers::Text("2-1001".into()));
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(
            e.contains("360000 problems") && e.contains("at most 100000"),
            "{e}"
        );
        // Within the limit, the count is what expand builds.
        s.dimensions = Some(Numbers::Text("2-3".into()));
        assert_eq!(expand(&s, 1).unwrap().len(), 24 * 2 * 15);
    }

    fn suite(instances: Option<Numbers>, year: Option<u32>) -> SuiteFile {
        SuiteFile {
            id: "bbob".into(),
            functions: Some(Numbers::Text("3-4".into())),
            dimensions: Some(Numbers::List(vec![10, 2])),
            instances,
            year,
        }
    }

    /// Every suite an experiment names has a function range, default dimensions and a
    /// year of COCO's (0, 2009 or 2023).
    #[test]
    fn every_suite_expands() {
        for suite in SUITES {
            assert!(!function_range(suite).is_empty() && !default_dimensions(suite).is_empty());
            assert!(
                [0, 2009, 2023]
                    .iter()
                    .any(|&y| year_instances(suite, y).is_ok()),
                "{suite}"
            );
        }
        // cocoex 2.8.2: Suite("bbob-biobj", "year: Y", ...) has instances 1-10 for Y = 0
        // and 2016, 1-15 for 1, 1999, 2009, 2010, 2015, 2017, 2018, 2022 and 2023.
        assert_eq!(
            year_instances("bbob-biobj", 2016).unwrap(),
            (1..=10).collect::<Vec<_>>()
        );
        assert_eq!(year_instances("bbob-biobj-ext", 0).unwrap().len(), 10);
        for y in [1, 2009, 2010, 2017, 2023] {
            assert_eq!(year_instances("bbob-biobj", y).unwrap().len(), 15, "{y}");
        }
        assert_eq!(function_range("bbob-biobj"), 1..=55);
        assert_eq!(function_range("bbob-biobj-mixint"), 1..=92);
        assert_eq!(default_dimensions("bbob-biobj-mixint"), MIXINT_DIMENSIONS);
    }

    /// The sets of BBOB.md §1 (`suite_bbob.c:52-77`).
    #[test]
    fn years_are_cocos_sets() {
        let text = |s: &str| Numbers::Text(s.into()).values().unwrap();
        assert_eq!(bbob_year(2009).unwrap(), text("1-5,1-5,1-5"));
        assert_eq!(bbob_year(2012).unwrap(), text("1-5,21-30"));
        assert_eq!(bbob_year(2016).unwrap(), text("1-5,51-60"));
        assert_eq!(bbob_year(2019).unwrap(), text("1-5,71-80"));
        assert_eq!(bbob_year(2022).unwrap(), text("1-5,91-100"));
        assert_eq!(bbob_year(2023).unwrap(), text("1-5,101-110"));
        assert_eq!(bbob_year(2026).unwrap(), text("1-5,101-110"));
        for bad in [0, 2008, 2011, 2014] {
            assert!(
                bbob_year(bad)
                    .unwrap_err()
                    .to_string()
                    .contains("2009, 2010"),
                "{bad}"
            );
        }
    }

    #[test]
    fn expansion_is_in_cocos_order() {
        let tables = expand(&suite(Some(Numbers::Text("1,101".into())), None), 1).unwrap();
        let got: Vec<(i64, i64, i64)> = tables
            .iter()
            .map(|t| {
                let g = |k: &str| t.params[k].as_integer().unwrap();
                (g("dim"), g("function"), g("instance"))
            })
            .collect();
        assert_eq!(
            got,
            [
                (10, 3, 1),
                (10, 3, 101),
                (10, 4, 1),
                (10, 4, 101),
                (2, 3, 1),
                (2, 3, 101),
                (2, 4, 1),
                (2, 4, 101)
            ]
        );
        let full = SuiteFile {
            id: "bbob".into(),
            functions: None,
            dimensions: None,
            instances: None,
            year: Some(2018),
        };
        // COCO's default suite: 24 functions x 6 dimensions x 15 instances.
        assert_eq!(expand(&full, 1).unwrap().len(), 2160);
    }

    /// COCO's defaults of the other suites (`suite_sbox_cost.c`, `suite_largescale.c`,
    /// `suite_bbob_mixint.c`, `suite_cons_bbob.c`).
    #[test]
    fn other_suites_expand_with_their_dimensions_and_years() {
        let of = |id: &str, year: u32| SuiteFile {
            id: id.into(),
            functions: Some(Numbers::One(3)),
            dimensions: None,
            instances: None,
            year: Some(year),
        };
        let dims_instances = |t: &[PluginFile]| {
            let g = |t: &PluginFile, k: &str| t.params[k].as_integer().unwrap();
            let mut dims: Vec<i64> = t.iter().map(|t| g(t, "dim")).collect();
            dims.dedup();
            let instances: Vec<i64> = t[..15].iter().map(|t| g(t, "instance")).collect();
            (dims, instances)
        };
        let fifteen: Vec<i64> = (1..=15).collect();
        let t = expand(&of("bbob-largescale", 2019), 1).unwrap();
        assert!(t.iter().all(|t| t.id == "bbob-largescale"));
        assert_eq!(
            dims_instances(&t),
            (vec![20, 40, 80, 160, 320, 640], fifteen.clone())
        );
        let t = expand(&of("bbob-mixint", 2022), 1).unwrap();
        assert_eq!(dims_instances(&t), (vec![5, 10, 20, 40, 80, 160], fifteen));
        let t = expand(&of("bbob-boxed", 2023), 1).unwrap();
        let boxed: Vec<i64> = (1..=5).chain(101..=110).collect();
        assert_eq!(dims_instances(&t), (vec![2, 3, 5, 10, 20, 40], boxed));
        let e = expand(&of("bbob-boxed", 2019), 1).unwrap_err().to_string();
        assert!(e.contains("2023") && e.contains("bbob-boxed"), "{e}");
        let e = expand(&of("bbob-largescale", 2008), 1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("2009 on"), "{e}");
        // bbob-constrained: 54 functions (`suite_cons_bbob.c`), year 2022's 1-15.
        let t = expand(&of("bbob-constrained", 2022), 1).unwrap();
        assert_eq!(
            dims_instances(&t),
            (vec![2, 3, 5, 10, 20, 40], (1..=15).collect())
        );
        let mut all = of("bbob-constrained", 0);
        all.functions = None;
        assert_eq!(expand(&all, 1).unwrap().len(), 54 * 6 * 15);
        all.functions = Some(Numbers::One(55));
        let e = expand(&all, 1).unwrap_err().to_string();
        assert!(e.contains("allowed 1-54"), "{e}");
        let e = expand(&of("bbob-constrained", 2008), 1)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bbob-constrained") && e.contains("2009 on"),
            "{e}"
        );
    }

    /// bbob-noisy's functions are 101-130 and its one instance set 1-15, of 2009
    /// (`suite_bbob_noisy.c`).
    #[test]
    fn bbob_noisy_has_its_own_function_numbers() {
        let mut s = SuiteFile {
            id: "bbob-noisy".into(),
            functions: None,
            dimensions: Some(Numbers::One(5)),
            instances: None,
            year: Some(2009),
        };
        let t = expand(&s, 1).unwrap();
        assert_eq!(t.len(), 30 * 15);
        let g = |t: &PluginFile, k: &str| t.params[k].as_integer().unwrap();
        assert_eq!((g(&t[0], "function"), g(&t[0], "instance")), (101, 1));
        assert_eq!((g(&t[449], "function"), g(&t[449], "instance")), (130, 15));
        assert!(t.iter().all(|t| t.id == "bbob-noisy"));
        s.year = Some(2010);
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .contains("up to 2009")
        );
        s.year = Some(2009);
        s.functions = Some(Numbers::One(24));
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(
            e.contains("functions: 24") && e.contains("allowed 101-130"),
            "{e}"
        );
    }

    #[test]
    fn the_2009_set_is_three_runs_per_instance() {
        let s = suite(None, Some(2009));
        assert_eq!(expand(&s, 3).unwrap().len(), 2 * 2 * 5);
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(e.contains("repetitions = 3"), "{e}");
        let uneven = suite(Some(Numbers::Text("1,1,2".into())), None);
        assert!(
            expand(&uneven, 2)
                .unwrap_err()
                .to_string()
                .contains("equally often")
        );
    }

    #[test]
    fn bad_values_name_their_key() {
        let mut s = suite(None, Some(2023));
        s.functions = Some(Numbers::List(vec![25]));
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .starts_with("functions: 25")
        );
        s.functions = Some(Numbers::Text("1,x".into()));
        assert!(expand(&s, 1).unwrap_err().to_string().contains("`x`"));
        s.functions = None;
        s.dimensions = Some(Numbers::One(1));
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .starts_with("dimensions: 1")
        );
        s.dimensions = Some(Numbers::Text("2,2".into()));
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .contains("listed twice")
        );
        s.dimensions = None;
        s.instances = Some(Numbers::One(1));
        assert!(expand(&s, 1).unwrap_err().to_string().contains("not both"));
        s.year = None;
        s.instances = Some(Numbers::One(0));
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .contains("allowed: >= 1")
        );
        s.instances = None;
        assert!(
            expand(&s, 1)
                .unwrap_err()
                .to_string()
                .contains("give `year`")
        );
        s.id = "bbob-triobj".into();
        let e = expand(&s, 1).unwrap_err().to_string();
        assert!(
            e.contains("\"bbob-triobj\"") && e.contains(&format!("allowed: {}", SUITES.join(", "))),
            "{e}"
        );
    }

    /// The errors are values a caller can match: COCO has no set for 2011, and `x` is no
    /// integer.
    #[test]
    fn errors_carry_the_key_and_the_allowed_values() {
        let mut s = suite(None, Some(2011));
        match expand(&s, 1).unwrap_err() {
            SuiteError::UnknownYear {
                suite: None,
                year: 2011,
                allowed,
            } => assert!(allowed.contains("2010, 2012"), "{allowed}"),
            e => panic!("{e:?}"),
        }
        s.year = Some(2023);
        s.functions = Some(Numbers::Text("1,x".into()));
        match expand(&s, 1).unwrap_err() {
            SuiteError::InKey { key, error } => {
                assert_eq!(key, "functions");
                assert!(
                    matches!(*error, SuiteError::NotAnInteger { ref item, ref text } if item == "x" && text == "1,x"),
                    "{error:?}"
                );
            }
            e => panic!("{e:?}"),
        }
    }

    #[test]
    fn numbers_parse_from_toml() {
        #[derive(Deserialize)]
        struct T {
            n: Numbers,
        }
        let parse = |s: &str| toml::from_str::<T>(s).map(|t| t.n);
        assert_eq!(parse("n = 3").unwrap(), Numbers::One(3));
        assert_eq!(parse("n = [1, 24]").unwrap(), Numbers::List(vec![1, 24]));
        assert_eq!(parse("n = \"1-24\"").unwrap().values().unwrap().len(), 24);
        assert!(
            parse("n = 1.5")
                .unwrap_err()
                .to_string()
                .contains("string of ranges")
        );
        assert!(
            parse("n = -1")
                .unwrap_err()
                .to_string()
                .contains("negative")
        );
    }
}
