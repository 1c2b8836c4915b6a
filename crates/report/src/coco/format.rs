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

/// The evaluation counts up to `n` that trigger a `.tdat` row in dimension `dim`, when
/// every evaluation adds 1 to the runtime the triggers watch.
pub(crate) fn tdat_evaluations(n: u64, dim: u64) -> Vec<u64> {
    tdat_evaluations_by(n, dim, |e| e)
}

/// The evaluation counts up to `n` that trigger a `.tdat` row in dimension `dim`, when the
/// triggers watch `runtime(e)` after evaluation `e` (non-decreasing, `>= e`): COCO's bbob
/// logger watches objective plus constraint evaluations (`logger_bbob_evaluate`).
///
/// COCO's two triggers (`coco_observer_evaluations_trigger` in `coco_observer.c`) are
/// `floor(10^(k/20))` and `dim * {1, 2, 5} * 10^k`, each a value that fires at the first
/// evaluation whose runtime is `>=` it and then steps to its next value, once per
/// evaluation: with a runtime of one per evaluation every value fires at its own
/// evaluation; with two (constraints evaluated with each point) a value fires at the
/// evaluation after the previous one's, or at the first whose runtime reaches it.
pub(crate) fn tdat_evaluations_by(n: u64, dim: u64, runtime: impl Fn(u64) -> u64) -> Vec<u64> {
    // The first evaluation after `after` whose runtime reaches `value` (n + 1 if none).
    let reach = |after: u64, value: u64| {
        let (mut lo, mut hi) = (after + 1, n + 1);
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if runtime(mid) >= value {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        lo
    };
    let mut out = Vec::new();
    // First trigger: floor(10^(k/20)), each value once.
    let at = |k: i32| {
        (10f64.powf(f64::from(k) / EVALS_PER_DECADE))
            .floor()
            .round() as u64
    };
    let (mut value, mut k, mut fired) = (1u64, 0i32, 0u64);
    loop {
        fired = reach(fired, value);
        if fired > n {
            break;
        }
        out.push(fired);
        while at(k) <= value {
            k += 1;
        }
        value = at(k);
    }
    // Second trigger: dim * {1, 2, 5} * 10^k.
    let (mut decade, mut fired) = (1u64, 0u64);
    'outer: loop {
        for base in [1, 2, 5] {
            let Some(v) = dim.checked_mul(base).and_then(|v| v.checked_mul(decade)) else {
                break 'outer;
            };
            fired = reach(fired, v);
            if fired > n {
                break 'outer;
            }
            out.push(fired);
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

    /// The `.tdat` evaluations cocoex 2.8.2 wrote for 2-D and 5-D runs of 2,000 and
    /// 5,000 evaluations on bbob-constrained f1, instance 1, each point's constraints
    /// evaluated before its objective (`experiments/side_by_side/constrained_logging.py`):
    /// the triggers watch twice the evaluations.
    #[test]
    fn constrained_tdat_triggers_are_cocoexs() {
        let d2 = [
            1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 28,
            32, 35, 40, 45, 50, 56, 63, 71, 79, 89, 100, 112, 126, 141, 158, 177, 199, 200, 223,
            251, 281, 315, 354, 397, 446, 500, 561, 629, 706, 792, 889, 998, 1000, 1119, 1256,
            1409, 1581, 1774, 1991, 2000,
        ];
        assert_eq!(tdat_evaluations_by(2000, 2, |e| 2 * e), d2);
        let d5 = [
            1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 28,
            32, 35, 40, 45, 50, 56, 63, 71, 79, 89, 100, 112, 125, 126, 141, 158, 177, 199, 223,
            250, 251, 281, 315, 354, 397, 446, 500, 561, 629, 706, 792, 889, 998, 1119, 1250, 1256,
            1409, 1581, 1774, 1991, 2233, 2500, 2506, 2812, 3155, 3540, 3972, 4456, 5000,
        ];
        assert_eq!(tdat_evaluations_by(5000, 5, |e| 2 * e), d5);
    }
}
