//! What is wrong with a `[[suites]]` table (`optbench::suite`), here so that
//! [`crate::Error`] depends on no other module of the crate.

/// What is wrong with a `[[suites]]` table: each error names the key and what is allowed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SuiteError {
    /// `id` is not one of `suite::SUITES`.
    #[error("id = {id:?}: unknown suite; allowed: {allowed}")]
    UnknownSuite {
        /// The suite asked for.
        id: String,
        /// `suite::SUITES`, comma-separated.
        allowed: String,
    },
    /// A `year` COCO defines no instances for in the suite.
    #[error("year = {year}: COCO defines {}instances {allowed}", suite.as_ref().map_or(String::new(), |s| format!("{s} ")))]
    UnknownYear {
        /// The suite, or `None` for bbob's years (`suite::bbob_year`).
        suite: Option<String>,
        /// The year asked for.
        year: u32,
        /// The years COCO defines, and their instances.
        allowed: &'static str,
    },
    /// An item of a string of ranges that is neither an integer nor a range `a-b`.
    #[error("`{item}` in \"{text}\" is not an integer (0 to {max}) or a range such as 1-5", max = u64::MAX)]
    NotAnInteger {
        /// The item.
        item: String,
        /// The whole string.
        text: String,
    },
    /// A range `a-b` with `a > b`.
    #[error("range `{item}` in \"{text}\" is descending")]
    DescendingRange {
        /// The range.
        item: String,
        /// The whole string.
        text: String,
    },
    /// More than `suite::MAX_LISTED` integers in one key.
    #[error("{written} stands for {count} integers; at most {max} are allowed")]
    TooManyIntegers {
        /// The value as written (the string, or how many integers the array lists).
        written: String,
        /// How many integers it stands for.
        count: u64,
        /// `suite::MAX_LISTED`.
        max: u64,
    },
    /// More than `suite::MAX_SUITE_PROBLEMS` problems in one suite.
    #[error(
        "functions x dimensions x instances = {count} problems; at most {max} are allowed in \
         one suite"
    )]
    TooManyProblems {
        /// functions × dimensions × instances.
        count: u64,
        /// `suite::MAX_SUITE_PROBLEMS`.
        max: u64,
    },
    /// A value listed twice in `key`.
    #[error("{key}: {value} is listed twice")]
    ListedTwice {
        /// `functions` or `dimensions`.
        key: &'static str,
        /// The value.
        value: u64,
    },
    /// A key that lists no value.
    #[error("{key}: at least one value is needed")]
    NoValue {
        /// `functions` or `dimensions`.
        key: &'static str,
    },
    /// A function number outside the suite's.
    #[error("functions: {function} is not a {suite} function; allowed {first}-{last}")]
    UnknownFunction {
        /// The suite.
        suite: String,
        /// The function number.
        function: u64,
        /// The suite's first function number.
        first: u64,
        /// The suite's last function number.
        last: u64,
    },
    /// A dimension below 2.
    #[error("dimensions: {dimension} is below 2; allowed: >= 2")]
    DimensionBelowTwo {
        /// The dimension.
        dimension: u64,
    },
    /// Instance 0 (COCO numbers instances from 1).
    #[error("instances: {instance} is not an instance; allowed: >= 1")]
    NotAnInstance {
        /// The instance number.
        instance: u64,
    },
    /// No instance at all.
    #[error("instances: at least one instance is needed")]
    NoInstance,
    /// Instances listed unequally often.
    #[error("instances: list every instance equally often (each listing is one run)")]
    UnevenInstances,
    /// Every instance listed `listed` times, but `repetitions` is another number.
    #[error(
        "every instance is listed {listed} times, which means {listed} runs of each: set \
         repetitions = {listed} (it is {repetitions}), or list each instance once"
    )]
    RepetitionsMismatch {
        /// How often every instance is listed.
        listed: u32,
        /// The experiment's `repetitions`.
        repetitions: u32,
    },
    /// Both `year` and `instances`.
    #[error("give `year` or `instances`, not both")]
    YearAndInstances,
    /// Neither `year` nor `instances`.
    #[error(
        "give `year` (a COCO year, e.g. 2023 for instances 1-5,101-110) or `instances` \
         (e.g. \"1-15\")"
    )]
    NoYearOrInstances,
    /// A function, dimension or instance too large for a TOML integer.
    #[error("{key} = {value}: too large")]
    TooLarge {
        /// `function`, `dim` or `instance`.
        key: &'static str,
        /// The value.
        value: u64,
    },
    /// An error in the value of one key (`functions`, `dimensions`, `instances`).
    #[error("{key}: {error}")]
    InKey {
        /// The key.
        key: &'static str,
        /// What is wrong with its value.
        error: Box<SuiteError>,
    },
    /// An error in the `index`th `[[suites]]` table.
    #[error("suites[{index}]: {error}")]
    InSuite {
        /// The table's index.
        index: usize,
        /// What is wrong with it.
        error: Box<SuiteError>,
    },
    /// A problem of the `index`th suite that the registry cannot build.
    #[error("suites[{index}]: {error}")]
    Problem {
        /// The suite's index.
        index: usize,
        /// The registry's error.
        error: Box<crate::Error>,
    },
    /// A problem of the `index`th suite that is listed already.
    #[error(
        "suites[{index}]: `{label}` is listed twice (as `{first}` in problems or another suite)"
    )]
    ProblemListedTwice {
        /// The suite's index.
        index: usize,
        /// The problem's label in the suite.
        label: String,
        /// Its label where it was listed first.
        first: String,
    },
}

impl SuiteError {
    /// This error, in the value of `key`.
    pub(crate) fn in_key(key: &'static str) -> impl Fn(SuiteError) -> SuiteError {
        move |error| SuiteError::InKey {
            key,
            error: Box::new(error),
        }
    }
}
