//! The problem `plugin check` runs an optimiser on when it serves more than one
//! continuous objective: integer (or categorical) variables and a constraint, as far as
//! the optimiser says it serves them.

use optbench_core::{Bounds, Capabilities, Domain, Evaluation, Form, Noise, Problem};

/// `(x0 - 1)^2 + x1^2 + (x2 - 2)^2` on `[-5, 5] x [-5, 5] x [0, 4]`, with x0 integer and
/// x2 integer (or categorical of 5 labels) when served, and the constraint
/// `1 - x0 - x2 <= 0` when constraints are served.
pub(super) struct Mixed {
    bounds: Bounds,
    form: Form,
}

impl Mixed {
    /// The check problem for what `serves` says.
    ///
    /// # Errors
    /// None in practice (the bounds are integral, the labels fit `[0, 4]`).
    pub(super) fn new(serves: &Capabilities) -> optbench_core::Result<Self> {
        let int = if serves.integer {
            Domain::Integer
        } else {
            Domain::Continuous
        };
        let last = if serves.categorical {
            Domain::Categorical(["a", "b", "c", "d", "e"].map(String::from).to_vec())
        } else {
            int.clone()
        };
        let bounds = Bounds::new(vec![-5.0, -5.0, 0.0], vec![5.0, 5.0, 4.0])
            .and_then(|b| b.with_domains(vec![int, Domain::Continuous, last]))?;
        let form = Form {
            constraints: usize::from(serves.constraints),
            ..Form::single()
        };
        Ok(Mixed { bounds, form })
    }

    /// What it holds, in words (`2 integer variables, 1 constraint`).
    pub(super) fn what(&self) -> String {
        let mut words: Vec<String> = ["integer", "categorical"]
            .iter()
            .filter_map(|w| {
                let n = (0..3)
                    .filter(|&j| self.bounds.domain(j).word() == *w)
                    .count();
                (n > 0).then(|| format!("{n} {w} variable{}", if n > 1 { "s" } else { "" }))
            })
            .collect();
        if self.form.constraints > 0 {
            words.push("1 constraint".into());
        }
        words.join(", ")
    }
}

impl Problem for Mixed {
    fn id(&self) -> &str {
        "check-mixed"
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2) + x[1] * x[1] + (x[2] - 2.0).powi(2)
    }
    fn form(&self) -> Form {
        self.form
    }
    fn evaluate_full(&self, x: &[f64], _: &mut Noise, out: &mut Evaluation) {
        out.objectives[0] = self.evaluate(x);
        if let Some(g) = out.constraints.first_mut() {
            *g = 1.0 - x[0] - x[2];
        }
    }
}
