//! Values of a variable's domain ([`Domain`]) for the optimisers that serve integer and
//! categorical variables: a uniform draw, and the nearest admissible value.

use optbench_core::{Bounds, Domain};

/// Variable `j`'s value for a uniform `u` in `[0, 1)`: `lower + u (upper - lower)` when
/// continuous; else `lower + floor(u (upper - lower + 1))`, each integer (each
/// category's code) of the bounds equally likely.
pub(crate) fn uniform(bounds: &Bounds, j: usize, u: f64) -> f64 {
    match bounds.domain(j) {
        Domain::Continuous => bounds.from_unit(j, u),
        Domain::Integer | Domain::Categorical(_) => {
            let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
            (lo + (u * (hi - lo + 1.0)).floor()).min(hi)
        }
    }
}

/// Rounds every integer coordinate of `x` (inside the bounds) to the nearest integer,
/// halves away from zero; continuous and categorical coordinates are left as they are.
pub(crate) fn round_integers(bounds: &Bounds, x: &mut [f64]) {
    for (j, v) in bounds.domains().iter().zip(x.iter_mut()) {
        if *j == Domain::Integer {
            *v = v.round();
        }
    }
}

/// For a uniform `u` in `[0, 1)`, a category of variable `j` other than `current`
/// (its code), each of the other `n - 1` equally likely.
pub(crate) fn other_category(bounds: &Bounds, j: usize, current: f64, u: f64) -> f64 {
    let n = bounds.upper()[j] + 1.0;
    let r = (u * (n - 1.0)).floor().min(n - 2.0);
    if r < current { r } else { r + 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mixed() -> Bounds {
        let labels = vec!["a".into(), "b".into(), "c".into()];
        Bounds::new(vec![-1.0, 0.0, 0.0], vec![2.0, 2.0, 1.0])
            .unwrap()
            .with_domains(vec![
                Domain::Integer,
                Domain::Categorical(labels),
                Domain::Continuous,
            ])
            .unwrap()
    }

    #[test]
    fn uniform_gives_each_integer_an_equal_share_of_u() {
        let b = mixed();
        // [-1, 2]: four integers, a quarter of [0, 1) each.
        let got: Vec<f64> = [0.0, 0.24, 0.25, 0.5, 0.75, 0.999_999]
            .map(|u| uniform(&b, 0, u))
            .to_vec();
        assert_eq!(got, [-1.0, -1.0, 0.0, 1.0, 2.0, 2.0]);
        assert_eq!(uniform(&b, 1, 0.7), 2.0);
        assert_eq!(uniform(&b, 2, 0.25), 0.25);
    }

    #[test]
    fn rounding_touches_integer_coordinates_only() {
        let b = mixed();
        let mut x = [1.5, 1.0, 0.4];
        round_integers(&b, &mut x);
        assert_eq!(x, [2.0, 1.0, 0.4]);
        let mut x = [-0.5, 2.0, 0.6];
        round_integers(&b, &mut x);
        assert_eq!(x, [-1.0, 2.0, 0.6]);
    }

    #[test]
    fn another_category_is_never_the_current_one() {
        let b = mixed();
        // Three categories: from 1, u in [0, 1/2) gives 0 and [1/2, 1) gives 2.
        assert_eq!(other_category(&b, 1, 1.0, 0.0), 0.0);
        assert_eq!(other_category(&b, 1, 1.0, 0.49), 0.0);
        assert_eq!(other_category(&b, 1, 1.0, 0.5), 2.0);
        assert_eq!(other_category(&b, 1, 0.0, 0.2), 1.0);
        assert_eq!(other_category(&b, 1, 2.0, 0.999_999), 1.0);
    }
}
