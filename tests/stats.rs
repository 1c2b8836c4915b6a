//! The statistics against worked examples from the literature (values cited per test).

use approx::assert_relative_eq;
use optbench_stats::{
    Magnitude, RankSumMethod, a12, ert, friedman, hitting_time, holm, nemenyi_cd, nemenyi_p,
    nemenyi_q, rank_sum,
};

/// Hollander and Wolfe (1973), *Nonparametric Statistical Methods*, p. 69 (the example of
/// R's `?wilcox.test`): permeability constants, x = at term, y = 12-26 weeks. R reports
/// `W = 35, p-value = 0.1272` for `alternative = "greater"`, so the two-sided exact p is
/// 2 * 0.1272 = 0.2544.
#[test]
fn mann_whitney_hollander_wolfe() {
    let x = [0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46];
    let y = [1.15, 0.88, 0.90, 0.74, 1.21];
    let t = rank_sum(&x, &y).unwrap();
    assert_eq!(t.method, RankSumMethod::Exact);
    assert_eq!(t.u, 35.0);
    assert!((t.p - 0.2544).abs() < 1e-4, "p = {}", t.p);
    // Swapping the samples gives U' = n_x n_y - U and the same two-sided p.
    let s = rank_sum(&y, &x).unwrap();
    assert_eq!(s.u, 15.0);
    assert_relative_eq!(s.p, t.p, max_relative = 1e-12);
}

/// Tables of critical values of U (e.g. Zar, *Biostatistical Analysis*, Table B.11): for
/// n1 = n2 = 10 at two-sided alpha = 0.05 the critical value is 23, i.e. U = 23 is
/// significant and U = 24 is not.
#[test]
fn mann_whitney_critical_value_table() {
    let y: Vec<f64> = (1..=10).map(f64::from).collect();
    // x_j just above c_j of the y values: U = sum c_j, without ties.
    let x_with = |c_last: [f64; 3]| -> Vec<f64> {
        let mut x: Vec<f64> = (1..=7).map(|i| f64::from(i) / 10.0).collect();
        x.extend(
            c_last
                .iter()
                .enumerate()
                .map(|(i, c)| c + 0.5 + i as f64 / 100.0),
        );
        x
    };
    let at23 = rank_sum(&x_with([3.0, 10.0, 10.0]), &y).unwrap();
    assert_eq!(at23.u, 23.0);
    assert!(at23.p <= 0.05, "U = 23 must be significant, p = {}", at23.p);
    let at24 = rank_sum(&x_with([4.0, 10.0, 10.0]), &y).unwrap();
    assert_eq!(at24.u, 24.0);
    assert!(
        at24.p > 0.05,
        "U = 24 must not be significant, p = {}",
        at24.p
    );
}

/// Normal approximation with ties, computed by hand:
/// x = 1, 2, 2, 3 and y = 2, 3, 4, 5, 5. Mid-ranks 1 | 3 3 3 | 5.5 5.5 | 7 | 8.5 8.5, so
/// R_x = 1 + 3 + 3 + 5.5 = 12.5 and U = 12.5 - 10 = 2.5. Ties 3, 2, 2: sum(t^3 - t) = 36.
/// var = 4 * 5 / 12 * (10 - 36 / 72) = 95 / 6; z = (2.5 - 10 + 0.5) / sqrt(95 / 6)
/// = -1.75919; p = 2 Phi(-1.75919) = 0.07855 (R: `wilcox.test` gives W = 2.5,
/// p-value = 0.07855 with its warning about ties).
#[test]
fn mann_whitney_normal_with_ties() {
    let t = rank_sum(&[1.0, 2.0, 2.0, 3.0], &[2.0, 3.0, 4.0, 5.0, 5.0]).unwrap();
    assert_eq!(t.method, RankSumMethod::Normal);
    assert_eq!(t.u, 2.5);
    let z = -7.0 / (95.0f64 / 6.0).sqrt();
    assert_relative_eq!(t.z.unwrap(), z, max_relative = 1e-12);
    assert!((z + 1.75919).abs() < 1e-5);
    // 2 Phi(z) = erfc(|z| / sqrt 2) = 0.0785458509511907 (Python's math.erfc, libm).
    assert_relative_eq!(t.p, 0.0785458509511907, max_relative = 1e-14);
    assert!((t.p - 0.07855).abs() < 1e-5, "p = {}", t.p);
    // Every value tied: no evidence at all.
    let all = rank_sum(&[1.0, 1.0], &[1.0, 1.0, 1.0]).unwrap();
    assert_eq!((all.u, all.p), (3.0, 1.0));
}

/// Holm (1979), Scand. J. Statist. 6: 65-70; the standard worked example (p = 0.01, 0.04,
/// 0.03, 0.005 at alpha 0.05 rejects the first and fourth hypotheses only).
#[test]
fn holm_worked_example() {
    let adj = holm(&[0.01, 0.04, 0.03, 0.005]);
    let expect = [0.03, 0.06, 0.06, 0.02];
    for (a, e) in adj.iter().zip(expect) {
        assert_relative_eq!(*a, e, max_relative = 1e-12);
    }
}

/// Vargha and Delaney (2000), J. Educ. Behav. Stat. 25(2): A = P(X > Y) + 0.5 P(X = Y);
/// a hand count: x = 1, 2, 3, y = 2, 4. Pairs (x > y): (3, 2) = 1; ties: (2, 2) = 1;
/// A = (1 + 0.5) / 6 = 0.25, a large effect (|A - 0.5| = 0.25 >= 0.21).
#[test]
fn a12_hand_count() {
    let a = a12(&[1.0, 2.0, 3.0], &[2.0, 4.0]).unwrap();
    assert_relative_eq!(a, 0.25);
    assert_eq!(Magnitude::of(a), Magnitude::Large);
    // Stochastic dominance gives 0 and 1.
    assert_eq!(a12(&[1.0, 2.0], &[3.0, 4.0]), Some(0.0));
    assert_eq!(a12(&[3.0, 4.0], &[1.0, 2.0]), Some(1.0));
}

/// Demšar (2006), "Statistical comparisons of classifiers over multiple data sets",
/// JMLR 7: 1-30, Table 6 and section 3.2.2: AUC of C4.5, C4.5+m, C4.5+cf, C4.5+m+cf on 14
/// data sets. Average ranks 3.143, 2.000, 2.893, 1.964; chi2_F = 9.28; F_F = 3.69
/// (critical F(3, 39) = 2.85 at 0.05); Nemenyi q_0.05 = 2.569, CD = 1.25 (no pair differs
/// at 0.05); at 0.10, q = 2.291, CD = 1.12, and C4.5 is worse than C4.5+m and C4.5+m+cf.
#[test]
fn friedman_nemenyi_demsar_2006() {
    let auc = [
        [0.763, 0.768, 0.771, 0.798],
        [0.599, 0.591, 0.590, 0.569],
        [0.954, 0.971, 0.968, 0.967],
        [0.628, 0.661, 0.654, 0.657],
        [0.882, 0.888, 0.886, 0.898],
        [0.936, 0.931, 0.916, 0.931],
        [0.661, 0.668, 0.609, 0.685],
        [0.583, 0.583, 0.563, 0.625],
        [0.775, 0.838, 0.866, 0.875],
        [1.000, 1.000, 1.000, 1.000],
        [0.940, 0.962, 0.965, 0.962],
        [0.619, 0.666, 0.614, 0.669],
        // Printed as 0.975 and 0.975, but ranked (2) and (3) in Table 6: the unrounded
        // values differ, so they are written here as 0.9751 and 0.9749.
        [0.972, 0.981, 0.9751, 0.9749],
        [0.957, 0.978, 0.946, 0.970],
    ];
    // Higher AUC is better; the test ranks lower first, so negate.
    let blocks: Vec<Vec<f64>> = auc.iter().map(|r| r.iter().map(|v| -v).collect()).collect();
    let f = friedman(&blocks).unwrap();
    for (r, e) in f.mean_ranks.iter().zip([3.143, 2.000, 2.893, 1.964]) {
        assert!((r - e).abs() < 5e-4, "{:?}", f.mean_ranks);
    }
    // Demšar's chi2_F = 9.28 is the statistic without a tie correction (blocks 6, 8, 10
    // and 11 hold ties); his F_F = 3.69 is computed from it: (14 - 1) 9.28 / (14 * 3 - 9.28).
    assert!(
        (f.chi2_uncorrected - 9.28).abs() < 5e-3,
        "chi2 = {}",
        f.chi2_uncorrected
    );
    let demsar_ff = 13.0 * f.chi2_uncorrected / (42.0 - f.chi2_uncorrected);
    assert!((demsar_ff - 3.69).abs() < 5e-3, "F = {demsar_ff}");
    // With the tie correction, SciPy 1.17.1 `friedmanchisquare` (the same as R's
    // `friedman.test`): chi2 = 10.228346456692925, p = 0.016721580328441323; Iman-Davenport
    // from it 4.1851301115241695, p = 0.011620659515310975 (scipy.stats.f.sf(F, 3, 39)).
    assert!(
        (f.chi2 - 10.228346456692925).abs() < 1e-10,
        "chi2 = {}",
        f.chi2
    );
    assert!(
        (f.p_chi2 - 0.016721580328441323).abs() < 1e-9,
        "p = {}",
        f.p_chi2
    );
    assert!((f.iman_davenport - 4.1851301115241695).abs() < 1e-9);
    assert!((f.p_iman_davenport - 0.011620659515310975).abs() < 1e-9);

    let cd = nemenyi_cd(4, 14, 0.05).unwrap();
    assert!((cd - 1.25).abs() < 5e-3, "CD = {cd}");
    let cd10 = nemenyi_cd(4, 14, 0.10).unwrap();
    assert!((cd10 - 1.12).abs() < 5e-3, "CD = {cd10}");
    let gap = |a: usize, b: usize| (f.mean_ranks[a] - f.mean_ranks[b]).abs();
    assert!(gap(0, 3) < cd && gap(0, 1) < cd);
    assert!(gap(0, 3) > cd10 && gap(0, 1) > cd10 && gap(2, 3) < cd10);
    // The Nemenyi p-value of the largest gap lies between 0.05 and 0.10 accordingly.
    let p = nemenyi_p(gap(0, 3), 4, 14);
    assert!(p > 0.05 && p < 0.10, "p = {p}");
}

/// The issue's example: medians of three optimisers on three problems, one tie in the first
/// block. SciPy's `friedmanchisquare` and R's `friedman.test` both give chi2 = 5.6364
/// (6.2 / 1.1 exactly: uncorrected 31/6, correction 1 - 6 / (3 * 3 * 8) = 11/12).
/// With 2 degrees of freedom the chi-square survival function is exp(-x / 2), so R's p is
/// exp(-31/11) = 0.059714. Iman-Davenport from the corrected statistic:
/// F_F = 2 (62/11) / (6 - 62/11) = 31 on (2, 4) degrees of freedom, p = 1 / (1 + 31/2)^2
/// = 4/1089 (F(2, 4) has survival function (1 + 2 F / 4)^-2).
#[test]
fn friedman_tie_correction_matches_scipy_and_r() {
    let blocks = vec![
        vec![0.0792, 0.0792, 0.08085],
        vec![0.08055, 0.0809, 0.0845],
        vec![0.06225, 0.06355, 0.07325],
    ];
    let f = friedman(&blocks).unwrap();
    assert!((f.chi2_uncorrected - 31.0 / 6.0).abs() < 1e-12);
    assert!((f.chi2 - 62.0 / 11.0).abs() < 1e-12, "chi2 = {}", f.chi2);
    assert!((f.chi2 - 5.6364).abs() < 5e-5);
    assert!(
        (f.p_chi2 - (-31.0f64 / 11.0).exp()).abs() < 1e-12,
        "p = {}",
        f.p_chi2
    );
    assert!((f.p_chi2 - 0.059714).abs() < 5e-7);
    assert!((f.iman_davenport - 31.0).abs() < 1e-9);
    // 4/1089 = 0.0037 is below 1/36 = 0.028, the smallest p that 3 methods on 3 problems
    // can produce (every block ranked as the first: 1 of 3!^2 arrangements): reported as
    // that.
    assert_eq!(f.permutation.p_min, 1.0 / 36.0);
    assert_eq!(f.p_iman_davenport, 1.0 / 36.0);
    // Every method tied on every block: no evidence either way.
    let flat = friedman(&[vec![1.0, 1.0], vec![2.0, 2.0]]).unwrap();
    assert_eq!((flat.chi2, flat.chi2_uncorrected), (0.0, 0.0));
}

/// Demšar (2006), Table 5(a): critical values q_alpha of the two-tailed Nemenyi test for
/// k = 2..10 methods.
#[test]
fn nemenyi_critical_values_demsar_table_5a() {
    let q05 = [
        1.960, 2.343, 2.569, 2.728, 2.850, 2.949, 3.031, 3.102, 3.164,
    ];
    let q10 = [
        1.645, 2.052, 2.291, 2.459, 2.589, 2.693, 2.780, 2.855, 2.920,
    ];
    for (i, (a, b)) in q05.iter().zip(q10).enumerate() {
        let k = i + 2;
        let got05 = nemenyi_q(k, 0.05).unwrap();
        let got10 = nemenyi_q(k, 0.10).unwrap();
        assert!((got05 - a).abs() < 1.5e-3, "k = {k}: {got05} vs {a}");
        assert!((got10 - b).abs() < 1.5e-3, "k = {k}: {got10} vs {b}");
    }
}

/// ERT by hand (COCO's definition) with two unsuccessful runs. Target 1.0:
/// run A reaches 0.9 at evaluation 40 (success, 40), run B reaches 1.0 at 25 (success,
/// 25), run C ends at 2.0 after 100 evaluations (failure, 100), run D never improves below
/// 3.0 in 80 evaluations (failure, 80). ERT = (40 + 25 + 100 + 80) / 2 = 122.5; success
/// rate 2/4.
#[test]
fn ert_hand_computed_with_failures() {
    let a = [(1, 5.0), (12, 1.5), (40, 0.9)];
    let b = [(3, 4.0), (25, 1.0)];
    let c = [(2, 7.0), (60, 2.0)];
    let d = [(1, 3.0)];
    let runs = [
        (hitting_time(a, 1.0), 100),
        (hitting_time(b, 1.0), 100),
        (hitting_time(c, 1.0), 100),
        (hitting_time(d, 1.0), 80),
    ];
    assert_eq!(runs[0].0, Some(40));
    assert_eq!(runs[1].0, Some(25));
    let e = ert(&runs);
    assert_eq!((e.successes, e.runs, e.evaluations), (2, 4, 245));
    assert_relative_eq!(e.ert, 122.5);
    assert_relative_eq!(e.success_rate(), 0.5);
    // No success: infinite.
    assert_eq!(ert(&[(None, 10)]).ert, f64::INFINITY);
}

/// The permutation p of Friedman's statistic against a brute-force enumeration of every
/// block's k! arrangements (no symmetry used), with SciPy 1.17.1's asymptotic p beside:
/// the script (Python 3.11, SciPy 1.17.1):
///
/// ```text
/// import itertools; from fractions import Fraction
/// from scipy.stats import friedmanchisquare, rankdata
/// def exact(blocks):
///     k = len(blocks[0]); ranks = [list(rankdata(b)) for b in blocks]
///     S = lambda rs: sum(sum(r[j] for r in rs) ** 2 for j in range(k))
///     obs = S(ranks); hit = tot = 0
///     for combo in itertools.product(*[itertools.permutations(r) for r in ranks]):
///         tot += 1; hit += S(combo) >= obs - 1e-9
///     return Fraction(hit, tot)
/// ```
///
/// - the paper's fair view (k = 5, N = 3, one adjacent swap): 13/14400 = 9.03e-4, SciPy
///   chi2 = 11.466666666666669, p = 0.02179089585829388 (issue 30: 0.0218 and 9.0e-4);
/// - its paper view (k = 2, N = 3, one direction): 1/4;
/// - with ties, `[[1, 1, 2, 3], [2, 1, 3, 4], [1, 3, 2, 2]]`: 13/48, SciPy p = 0.2322191439242609.
#[test]
fn friedman_exact_p_equals_an_independent_enumeration() {
    let fair = vec![
        vec![1.0, 2.0, 3.0, 4.0, 5.0],
        vec![1.0, 2.0, 3.0, 4.0, 5.0],
        vec![1.0, 2.0, 3.0, 5.0, 4.0],
    ];
    let f = friedman(&fair).unwrap();
    assert_eq!(
        f.permutation.method,
        optbench_stats::PermutationMethod::Exact
    );
    assert_eq!(f.permutation.p, 13.0 / 14400.0);
    assert_eq!(f.permutation.p_min, 1.0 / 14400.0);
    assert!(
        (f.p_chi2 - 0.02179089585829388).abs() < 1e-12,
        "{}",
        f.p_chi2
    );
    // Iman-Davenport's F approximation gives 1.9e-5 here, below the smallest attainable
    // p 1/120^2 = 6.9e-5: never reported below it.
    assert_eq!(f.p_iman_davenport, 1.0 / 14400.0);
    let paper = vec![vec![1.0, 2.0]; 3];
    let f = friedman(&paper).unwrap();
    assert_eq!((f.permutation.p, f.permutation.p_min), (0.25, 0.25));
    let tied = vec![
        vec![1.0, 1.0, 2.0, 3.0],
        vec![2.0, 1.0, 3.0, 4.0],
        vec![1.0, 3.0, 2.0, 2.0],
    ];
    let f = friedman(&tied).unwrap();
    assert_eq!(f.permutation.p, 13.0 / 48.0);
    assert!((f.p_chi2 - 0.2322191439242609).abs() < 1e-12);
    assert!(f.p_iman_davenport >= f.permutation.p_min);
}
