//! What COCO's two loggers (bbob and biobj) share in their files: C's `%e`, the
//! evaluation counts of `.tdat` rows, and the runs of one function and dimension.

use crate::suite::CocoProblem;
use optbench_store::record::RunRecord;

/// Evaluation triggers per decade (`OBSERVER_DEFAULT_NUMBER_OF_EVALUATION_TRIGGERS`).
const EVALS_PER_DECADE: f64 = 20.0;

/// C's `%.<digits>e` (with `+` when `plus`): a mantissa, `e`, a sign and at least two
/// exponent digits (`+9.475901789e+06`).
pub(crate) fn c_exp(x: f64, digits: usize, plus: bool) -> String {
    let s = format!("{x:.digits$e}");
    let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
    let (sign, digits) = match exponent.strip_prefix('-') {
        Some(d) => ('-', d),
        None => ('+', exponent),
    };
    let lead = if plus && !mantissa.starts_with('-') {
        "+"
    } else {
        ""
    };
    format!("{lead}{mantissa}e{sign}{digits:0>2}")
}

/// The evaluation counts up to `n` that trigger a `.tdat` row in dimension `dim`.
pub(crate) fn tdat_evaluations(n: u64, dim: u64) -> Vec<u64> {
    let mut out = Vec::new();
    // First trigger: floor(10^(k/20)), each value once.
    let (mut value, mut k) = (1u64, 0i32);
    while value <= n {
        out.push(value);
        let at = |k: i32| {
            (10f64.powf(f64::from(k) / EVALS_PER_DECADE))
                .floor()
                .round() as u64
        };
        while at(k) <= value {
            k += 1;
        }
        value = at(k);
    }
    // Second trigger: dim * {1, 2, 5} * 10^k.
    let mut decade = 1u64;
    'outer: loop {
        for base in [1, 2, 5] {
            let Some(v) = dim.checked_mul(base).and_then(|v| v.checked_mul(decade)) else {
                break 'outer;
            };
            if v > n {
                break 'outer;
            }
            out.push(v);
        }
        decade = match decade.checked_mul(10) {
            Some(d) => d,
            None => break,
        };
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// The runs of one function and dimension, by instance then repetition.
pub(crate) type Runs<'a> = Vec<(CocoProblem, &'a RunRecord)>;

/// The runs of `records` by function and dimension, each in the records' order (the
/// tests' stand-in for the grouping of [`export`](super::export::export)).
#[cfg(test)]
pub(crate) fn runs_by_problem(
    records: &[(CocoProblem, RunRecord)],
) -> std::collections::BTreeMap<(u64, u64), Runs<'_>> {
    let mut runs = std::collections::BTreeMap::<(u64, u64), Runs<'_>>::new();
    for (p, r) in records {
        runs.entry((p.function, p.dim)).or_default().push((*p, r));
    }
    runs
}

/// The lines of `text` that start with `prefix` (the data lines of an `.info` file).
#[cfg(test)]
pub(crate) fn lines_starting(text: &str, prefix: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.starts_with(prefix))
        .map(str::to_owned)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn c_formats_match_printf() {
        // Values printed by C's printf (glibc).
        assert_eq!(c_exp(9_475_901.789_2, 9, true), "+9.475901789e+06");
        assert_eq!(c_exp(-3.132_902_457_1, 9, true), "-3.132902457e+00");
        assert_eq!(c_exp(-54.94, 12, false), "-5.494000000000e+01");
        assert_eq!(c_exp(1e-8, 3, false), "1.000e-08");
        assert_eq!(c_exp(6.14, 1, false), "6.1e+00");
        assert_eq!(c_exp(3e21, 9, true), "+3.000000000e+21");
        assert_eq!(c_exp(0.0, 1, false), "0.0e+00");
        assert_eq!(c_exp(1.5e-100, 1, false), "1.5e-100");
    }

    /// The `.tdat` evaluations cocoex wrote for a 2-D run of 400 evaluations
    /// (tests/fixtures/coco/reference.json, f10).
    #[test]
    fn tdat_triggers_are_cocoexs() {
        let want = [
            1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 14, 15, 17, 19, 20, 22, 25, 28, 31, 35, 39, 40, 44,
            50, 56, 63, 70, 79, 89, 100, 112, 125, 141, 158, 177, 199, 200, 223, 251, 281, 316,
            354, 398, 400,
        ];
        assert_eq!(tdat_evaluations(400, 2), want);
    }
}
