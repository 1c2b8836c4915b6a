//! A problem's form beyond one number in a box: the domain of each variable, the number
//! of objectives and constraints, noise; and what an optimiser can serve of it.
//!
//! The one-objective, continuous, noise-free problem is [`Form::single`] with a
//! continuous [`Bounds`](crate::Bounds): every default says so, and the framework's path
//! for it is the scalar one ([`Problem::evaluate_batch`](crate::Problem::evaluate_batch)).
//! A problem of another form states it ([`Problem::form`](crate::Problem::form), its
//! bounds' [`Domain`]s) and evaluates all its values at once
//! ([`Problem::evaluate_full`](crate::Problem::evaluate_full)).

use std::any::Any;

/// The values one variable takes, within its bounds `[lower, upper]`.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Domain {
    /// Any real number in the bounds.
    #[default]
    Continuous,
    /// The integers in the bounds (which are integral).
    Integer,
    /// One of `labels`, coded as its index `0..labels.len()` (bounds `[0, n - 1]`); the
    /// codes have no order an optimiser may use.
    Categorical(Vec<String>),
}

impl Domain {
    /// The word for the domain in messages and records: `continuous`, `integer` or
    /// `categorical`.
    pub fn word(&self) -> &'static str {
        match self {
            Domain::Continuous => "continuous",
            Domain::Integer => "integer",
            Domain::Categorical(_) => "categorical",
        }
    }

    /// Whether `v` is a value of the domain (bounds aside): integral for the integer and
    /// categorical domains.
    pub fn admits(&self, v: f64) -> bool {
        match self {
            Domain::Continuous => true,
            Domain::Integer | Domain::Categorical(_) => v == v.round(),
        }
    }
}

/// The form of a problem's values: how many objectives (all minimised) and inequality
/// constraints (`g_i(x) <= 0` is feasible) one evaluation gives, and whether a point's
/// values are noisy.
///
/// ```
/// use optbench_core::Form;
/// assert!(Form::single().is_single());
/// let f = Form { constraints: 3, ..Form::single() };
/// assert!(!f.is_single());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Form {
    /// The number of objectives, at least 1.
    pub objectives: usize,
    /// The number of inequality constraints.
    pub constraints: usize,
    /// Whether the same point gives another value on each call; the problem then also
    /// gives the noise-free value ([`Evaluation::noise_free`]), used for scoring only.
    pub noisy: bool,
}

impl Form {
    /// One objective, no constraint, no noise.
    pub const fn single() -> Form {
        Form {
            objectives: 1,
            constraints: 0,
            noisy: false,
        }
    }

    /// Whether this is [`Form::single`].
    pub fn is_single(&self) -> bool {
        *self == Form::single()
    }
}

impl Default for Form {
    fn default() -> Self {
        Form::single()
    }
}

/// One point's values, in buffers the framework allocates once per run from the form.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The objectives, as the optimiser sees them (noisy for a noisy problem).
    pub objectives: Vec<f64>,
    /// The constraint values; `g_i <= 0` is feasible.
    pub constraints: Vec<f64>,
    /// For a noisy problem, the noise-free objectives (never shown to the optimiser);
    /// empty otherwise.
    pub noise_free: Vec<f64>,
}

impl Evaluation {
    /// Buffers for `form`, filled with NaN.
    pub fn for_form(form: &Form) -> Self {
        Evaluation {
            objectives: vec![f64::NAN; form.objectives],
            constraints: vec![f64::NAN; form.constraints],
            noise_free: if form.noisy {
                vec![f64::NAN; form.objectives]
            } else {
                Vec::new()
            },
        }
    }

    /// The sum of the positive constraint values (0 for a feasible point); NaN
    /// constraint values count as infinitely violated.
    pub fn violation(&self) -> f64 {
        violation(&self.constraints)
    }
}

/// The sum of the positive parts of constraint values `g` (0: feasible); a NaN counts as
/// `+inf`.
///
/// ```
/// assert_eq!(optbench_core::form::violation(&[-1.0, 0.5, 2.0]), 2.5);
/// assert_eq!(optbench_core::form::violation(&[]), 0.0);
/// assert_eq!(optbench_core::form::violation(&[f64::NAN]), f64::INFINITY);
/// ```
pub fn violation(g: &[f64]) -> f64 {
    g.iter()
        .map(|&v| {
            if v.is_nan() {
                f64::INFINITY
            } else {
                v.max(0.0)
            }
        })
        .sum()
}

/// The evaluations of a batch of points, row by row, for one [`Form`]: what an optimiser
/// that serves more than one objective or constraints receives
/// ([`Search::tell_evaluations`](crate::Search::tell_evaluations)).
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluations {
    form: Form,
    len: usize,
    objectives: Vec<f64>,
    constraints: Vec<f64>,
}

impl Evaluations {
    /// Empty evaluations for `form`.
    pub fn new(form: Form) -> Self {
        Evaluations {
            form,
            len: 0,
            objectives: Vec::new(),
            constraints: Vec::new(),
        }
    }

    /// Removes every row, keeping the memory.
    pub fn clear(&mut self) {
        self.len = 0;
        self.objectives.clear();
        self.constraints.clear();
    }

    /// Appends one point's objectives and constraint values (the lengths of the form).
    ///
    /// # Panics
    /// When the lengths differ from the form's.
    pub fn push(&mut self, objectives: &[f64], constraints: &[f64]) {
        assert_eq!(objectives.len(), self.form.objectives, "objectives");
        assert_eq!(constraints.len(), self.form.constraints, "constraints");
        self.objectives.extend_from_slice(objectives);
        self.constraints.extend_from_slice(constraints);
        self.len += 1;
    }

    /// The form of every row.
    pub fn form(&self) -> &Form {
        &self.form
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no point.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The objectives of point `i`.
    pub fn objectives(&self, i: usize) -> &[f64] {
        let m = self.form.objectives;
        &self.objectives[i * m..(i + 1) * m]
    }

    /// The constraint values of point `i`.
    pub fn constraints(&self, i: usize) -> &[f64] {
        let k = self.form.constraints;
        &self.constraints[i * k..(i + 1) * k]
    }

    /// The constraint violation of point `i` ([`violation`]).
    pub fn violation(&self, i: usize) -> f64 {
        violation(self.constraints(i))
    }
}

/// A run's noise state, made by the problem from a seed for each run
/// ([`Problem::noise`](crate::Problem::noise)) and handed to each of the run's
/// evaluations: a run owns its noise, so a noisy run reproduces at any thread count.
#[derive(Default)]
pub struct Noise(Option<Box<dyn Any + Send>>);

impl std::fmt::Debug for Noise {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Noise(..)"
        } else {
            "Noise(none)"
        })
    }
}

impl Noise {
    /// No noise (a noise-free problem's).
    pub fn none() -> Self {
        Noise(None)
    }

    /// The noise state `state` (the problem's own generator, say).
    pub fn new(state: impl Any + Send) -> Self {
        Noise(Some(Box::new(state)))
    }

    /// The state, when it is a `T`.
    pub fn get_mut<T: Any>(&mut self) -> Option<&mut T> {
        self.0.as_mut()?.downcast_mut()
    }
}

/// The region of interest of a multi-objective problem, for COCO's scoring: the
/// objectives are normalised by `(f - ideal) / (nadir - ideal)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// The ideal point (each objective's optimum).
    pub ideal: Vec<f64>,
    /// The nadir point (COCO's `largest_fvalues_of_interest`).
    pub nadir: Vec<f64>,
    /// The reference value of the indicator (COCO's best known hypervolume), if known.
    pub reference: Option<f64>,
}

/// What an optimiser can serve beyond one objective in a continuous box, stated
/// honestly: the framework refuses to pair it with a problem that needs more, before any
/// run starts, unless the experiment asks for an [`Adaptation`].
///
/// ```
/// use optbench_core::{Capabilities, Domain, Form};
/// let form = Form { constraints: 2, ..Form::single() };
/// let missing = Capabilities::default().missing(&form, &[Domain::Integer]);
/// assert_eq!(missing, ["integer variables", "constraints"]);
/// assert!(Capabilities::all().missing(&form, &[Domain::Integer]).is_empty());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    /// Asks integral values of integer variables.
    pub integer: bool,
    /// Asks valid codes of categorical variables and treats them as unordered.
    pub categorical: bool,
    /// Reads constraint values ([`Search::tell_evaluations`](crate::Search::tell_evaluations)).
    pub constraints: bool,
    /// The largest number of objectives it optimises (1: one).
    pub objectives: usize,
    /// Is meant for noisy values (re-evaluates, averages, or is robust by design).
    pub noise: bool,
}

impl Default for Capabilities {
    /// One continuous, noise-free objective without constraints.
    fn default() -> Self {
        Capabilities {
            integer: false,
            categorical: false,
            constraints: false,
            objectives: 1,
            noise: false,
        }
    }
}

impl Capabilities {
    /// Serves every form (random search: it reads no value).
    pub const fn all() -> Self {
        Capabilities {
            integer: true,
            categorical: true,
            constraints: true,
            objectives: usize::MAX,
            noise: true,
        }
    }

    /// What it serves beyond one continuous noise-free objective, in words
    /// (`integer`, `categorical`, `constraints`, `objectives <= m`, `noise`).
    ///
    /// ```
    /// use optbench_core::Capabilities;
    /// assert!(Capabilities::default().words().is_empty());
    /// assert_eq!(Capabilities::all().words().len(), 5);
    /// ```
    pub fn words(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (on, word) in [
            (self.integer, "integer"),
            (self.categorical, "categorical"),
            (self.constraints, "constraints"),
        ] {
            if on {
                out.push(word.to_owned());
            }
        }
        match self.objectives {
            0 | 1 => {}
            usize::MAX => out.push("any number of objectives".to_owned()),
            m => out.push(format!("up to {m} objectives")),
        }
        if self.noise {
            out.push("noise".to_owned());
        }
        out
    }

    /// What a problem of `form` with variable `domains` needs that this does not serve,
    /// in words (`"integer variables"`, `"categorical variables"`, `"constraints"`,
    /// `"2 objectives"`, `"noise"`); empty: it serves the problem.
    pub fn missing(&self, form: &Form, domains: &[Domain]) -> Vec<String> {
        let mut out = Vec::new();
        if !self.integer && domains.contains(&Domain::Integer) {
            out.push("integer variables".to_owned());
        }
        if !self.categorical && domains.iter().any(|d| matches!(d, Domain::Categorical(_))) {
            out.push("categorical variables".to_owned());
        }
        if !self.constraints && form.constraints > 0 {
            out.push("constraints".to_owned());
        }
        if form.objectives > self.objectives {
            out.push(format!("{} objectives", form.objectives));
        }
        if !self.noise && form.noisy {
            out.push("noise".to_owned());
        }
        out
    }
}

/// A documented way to run an optimiser on a problem it does not fully serve, asked for
/// by the experiment and recorded with every run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Adaptation {
    /// Integer and categorical variables are searched as continuous ones in their
    /// bounds; the problem rounds them itself (bbob-mixint's and bbob-biobj-mixint's
    /// problems do: f(x) = f(round(x))), so every value stays the problem's.
    Relax,
    /// The optimiser sees the noisy values as if they were exact.
    IgnoreNoise,
}

impl Adaptation {
    /// Every adaptation, in order.
    pub const ALL: [Adaptation; 2] = [Adaptation::Relax, Adaptation::IgnoreNoise];

    /// Its name in experiment files and records (`relax`, `ignore_noise`).
    pub fn name(self) -> &'static str {
        match self {
            Adaptation::Relax => "relax",
            Adaptation::IgnoreNoise => "ignore_noise",
        }
    }

    /// What it answers of [`Capabilities::missing`]'s words.
    pub fn covers(self, missing: &str) -> bool {
        match self {
            Adaptation::Relax => {
                missing == "integer variables" || missing == "categorical variables"
            }
            Adaptation::IgnoreNoise => missing == "noise",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn evaluations_keep_rows_apart() {
        let form = Form {
            objectives: 2,
            constraints: 1,
            noisy: false,
        };
        let mut e = Evaluations::new(form);
        e.push(&[1.0, 2.0], &[-1.0]);
        e.push(&[3.0, 4.0], &[0.25]);
        assert_eq!(e.len(), 2);
        assert_eq!(e.objectives(1), [3.0, 4.0]);
        assert_eq!(e.constraints(0), [-1.0]);
        assert_eq!((e.violation(0), e.violation(1)), (0.0, 0.25));
        e.clear();
        assert!(e.is_empty());
    }

    #[test]
    fn noise_gives_back_its_state_by_type() {
        let mut n = Noise::new(7u64);
        *n.get_mut::<u64>().unwrap() += 1;
        assert_eq!(n.get_mut::<u64>(), Some(&mut 8));
        assert!(n.get_mut::<u32>().is_none());
        assert!(Noise::none().get_mut::<u64>().is_none());
    }

    #[test]
    fn adaptations_cover_what_they_say() {
        let form = Form {
            noisy: true,
            constraints: 1,
            ..Form::single()
        };
        let missing =
            Capabilities::default().missing(&form, &[Domain::Categorical(vec!["a".into()])]);
        let left: Vec<_> = missing
            .iter()
            .filter(|m| !Adaptation::ALL.iter().any(|a| a.covers(m)))
            .collect();
        assert_eq!(left, ["constraints"]);
    }
}
