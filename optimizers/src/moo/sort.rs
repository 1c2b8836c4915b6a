//! Pareto dominance, constraint domination, non-dominated sorting (Deb et al. 2002's fast
//! sort) and NSGA-II's crowding distance, as pymoo 0.6.2 computes them.

use std::cmp::Ordering;

/// Pareto dominance of two objective vectors (all minimised), pymoo's
/// `Dominator.get_relation`: `Less` when `a` dominates `b` (no objective worse, one
/// better), `Greater` when `b` dominates `a`, `Equal` when neither does.
///
/// ```
/// use optbench_optimizers::moo::sort::dominance;
/// use std::cmp::Ordering::*;
/// assert_eq!(dominance(&[1.0, 2.0], &[1.0, 3.0]), Less);
/// assert_eq!(dominance(&[1.0, 3.0], &[2.0, 2.0]), Equal);
/// assert_eq!(dominance(&[1.0, 3.0], &[1.0, 3.0]), Equal);
/// ```
pub fn dominance(a: &[f64], b: &[f64]) -> Ordering {
    let mut rel = Ordering::Equal;
    for (x, y) in a.iter().zip(b) {
        if x < y {
            if rel == Ordering::Greater {
                return Ordering::Equal;
            }
            rel = Ordering::Less;
        } else if y < x {
            if rel == Ordering::Less {
                return Ordering::Equal;
            }
            rel = Ordering::Greater;
        }
    }
    rel
}

/// Constraint domination (Deb 2000; pymoo's `Dominator.get_relation` with the total
/// violations `cv_a`, `cv_b`): the smaller total violation wins (a feasible point, of
/// violation 0, beats every infeasible one; of two infeasible points the less violating
/// one wins); at equal violation, Pareto dominance of the objectives decides.
///
/// ```
/// use optbench_optimizers::moo::sort::constrained_dominance;
/// use std::cmp::Ordering::*;
/// // Feasible beats infeasible, whatever the objectives.
/// assert_eq!(constrained_dominance(&[9.0, 9.0], 0.0, &[0.0, 0.0], 0.5), Less);
/// // Two infeasible: the smaller total violation.
/// assert_eq!(constrained_dominance(&[0.0, 0.0], 2.0, &[9.0, 9.0], 1.0), Greater);
/// ```
pub fn constrained_dominance(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> Ordering {
    if cv_a < cv_b {
        Ordering::Less
    } else if cv_b < cv_a {
        Ordering::Greater
    } else {
        dominance(a, b)
    }
}

/// The non-dominated fronts of the rows `members` of `f` (`m` objectives a row), best
/// first, each in ascending order of the members' positions in `members` (as pymoo's
/// `NonDominatedSorting` lists them); the sort stops after the front that brings the
/// number of sorted points to `stop` or more (pymoo's `n_stop_if_ranked`). Two
/// objectives without NaN: a sweep in `O(n log n)` ([`fronts_of_two`]); otherwise Deb et
/// al.'s fast non-dominated sort, `O(m n^2)` comparisons. Both give the same fronts.
///
/// ```
/// use optbench_optimizers::moo::sort::fronts;
/// // (1, 4), (2, 2), (3, 3), (4, 1), (3.5, 3.5)
/// let f = [1.0, 4.0, 2.0, 2.0, 3.0, 3.0, 4.0, 1.0, 3.5, 3.5];
/// assert_eq!(fronts(&f, 2, &[0, 1, 2, 3, 4], 5), [vec![0, 1, 3], vec![2], vec![4]]);
/// assert_eq!(fronts(&f, 2, &[0, 1, 2, 3, 4], 3), [vec![0, 1, 3]]);
/// ```
pub fn fronts(f: &[f64], m: usize, members: &[usize], stop: usize) -> Vec<Vec<usize>> {
    if m == 2
        && !members
            .iter()
            .any(|&i| f[2 * i].is_nan() || f[2 * i + 1].is_nan())
    {
        return fronts_of_two(f, members, stop);
    }
    fast_fronts(f, m, members, stop)
}

/// [`fronts`] by Deb et al.'s fast non-dominated sort (any `m`, NaN compared as
/// [`dominance`] compares it): `O(m n^2)` comparisons and an `n x n` table.
///
/// ```
/// use optbench_optimizers::moo::sort::fast_fronts;
/// let f = [1.0, 4.0, 2.0, 2.0, 3.0, 3.0, 4.0, 1.0, 3.5, 3.5];
/// assert_eq!(fast_fronts(&f, 2, &[0, 1, 2, 3, 4], 5), [vec![0, 1, 3], vec![2], vec![4]]);
/// ```
pub fn fast_fronts(f: &[f64], m: usize, members: &[usize], stop: usize) -> Vec<Vec<usize>> {
    let n = members.len();
    let row = |i: usize| &f[members[i] * m..(members[i] + 1) * m];
    // dominates[i * n + j]: member i dominates member j.
    let mut dominates = vec![false; n * n];
    let mut count = vec![0usize; n];
    for i in 0..n {
        for j in i + 1..n {
            match dominance(row(i), row(j)) {
                Ordering::Less => {
                    dominates[i * n + j] = true;
                    count[j] += 1;
                }
                Ordering::Greater => {
                    dominates[j * n + i] = true;
                    count[i] += 1;
                }
                Ordering::Equal => {}
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| count[i] == 0).collect();
    let mut ranked = 0;
    while !current.is_empty() {
        ranked += current.len();
        let mut next = Vec::new();
        for &i in &current {
            for j in 0..n {
                if dominates[i * n + j] {
                    count[j] -= 1;
                    if count[j] == 0 {
                        next.push(j);
                    }
                }
            }
        }
        out.push(current.iter().map(|&i| members[i]).collect());
        if ranked >= stop {
            break;
        }
        next.sort_unstable();
        current = next;
    }
    out
}

/// [`fronts`] of two objectives (no NaN) by a sweep (Jensen 2003, "Reducing the run-time
/// complexity of multiobjective EAs: the NSGA-II and other algorithms", IEEE Trans.
/// Evol. Comput. 7(5), for two objectives): the members in lexicographic order of
/// `(f1, f2)`, each goes to the first front whose last member (the one of least `f2` so
/// far) does not dominate it, found by binary search, since a point dominated by a
/// member of front `k` is dominated by a member of every earlier front. `O(n log n)`.
///
/// ```
/// use optbench_optimizers::moo::sort::fronts_of_two;
/// // (1, 4), (2, 2), (3, 3), (4, 1), (3.5, 3.5), (2, 2)
/// let f = [1.0, 4.0, 2.0, 2.0, 3.0, 3.0, 4.0, 1.0, 3.5, 3.5, 2.0, 2.0];
/// assert_eq!(fronts_of_two(&f, &[0, 1, 2, 3, 4, 5], 6), [vec![0, 1, 3, 5], vec![2], vec![4]]);
/// ```
pub fn fronts_of_two(f: &[f64], members: &[usize], stop: usize) -> Vec<Vec<usize>> {
    let n = members.len();
    let row = |i: usize| [f[2 * members[i]], f[2 * members[i] + 1]];
    // `+ 0.0` makes -0 equal to 0 in the order, as `dominance` compares them.
    let key = |i: usize| {
        let r = row(i);
        (r[0] + 0.0, r[1] + 0.0)
    };
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&a, &b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
    let mut rank = vec![0usize; n];
    // The last member (in the sweep) of each front so far.
    let mut last: Vec<usize> = Vec::new();
    for &i in &order {
        let p = row(i);
        let k = last.partition_point(|&q| dominance(&row(q), &p) == Ordering::Less);
        if k == last.len() {
            last.push(i);
        } else {
            last[k] = i;
        }
        rank[i] = k;
    }
    let mut sizes = vec![0usize; last.len()];
    rank.iter().for_each(|&k| sizes[k] += 1);
    let mut kept = 0;
    let mut ranked = 0;
    while kept < sizes.len() {
        ranked += sizes[kept];
        kept += 1;
        if ranked >= stop {
            break;
        }
    }
    let mut out: Vec<Vec<usize>> = sizes[..kept]
        .iter()
        .map(|&s| Vec::with_capacity(s))
        .collect();
    for (i, &k) in rank.iter().enumerate() {
        if k < kept {
            out[k].push(members[i]);
        }
    }
    out
}

/// NSGA-II's crowding distance of the rows `front` of `f` (`m` objectives a row), pymoo's
/// `calc_crowding_distance`: per objective, the points sorted (stably) by it, each point's
/// distance to its two neighbours divided by the objective's range, the extreme points
/// infinite; summed over the objectives and divided by `m`. An objective of zero range
/// adds 0 (even to the extremes); a front of at most two points is infinite throughout.
///
/// ```
/// use optbench_optimizers::moo::sort::crowding_distance;
/// let f = [0.0, 4.0, 1.0, 2.0, 3.0, 1.0, 4.0, 0.0];
/// let d = crowding_distance(&f, 2, &[0, 1, 2, 3]);
/// assert_eq!(d[0], f64::INFINITY);
/// assert_eq!(d[1], ((3.0 - 0.0) / 4.0 + (4.0 - 1.0) / 4.0) / 2.0);
/// ```
pub fn crowding_distance(f: &[f64], m: usize, front: &[usize]) -> Vec<f64> {
    let k = front.len();
    if k <= 2 {
        return vec![f64::INFINITY; k];
    }
    let mut d = vec![0.0; k];
    let mut order: Vec<usize> = (0..k).collect();
    for o in 0..m {
        let v = |i: usize| f[front[i] * m + o];
        order.sort_by(|&a, &b| v(a).total_cmp(&v(b)));
        let norm = v(order[k - 1]) - v(order[0]);
        let norm = if norm == 0.0 { f64::NAN } else { norm };
        let share = |gap: f64| {
            let s = gap / norm;
            if s.is_nan() { 0.0 } else { s }
        };
        for r in 0..k {
            let here = v(order[r]);
            let last = if r == 0 {
                f64::NEG_INFINITY
            } else {
                v(order[r - 1])
            };
            let next = if r + 1 == k {
                f64::INFINITY
            } else {
                v(order[r + 1])
            };
            d[order[r]] += share(here - last) + share(next - here);
        }
    }
    d.iter_mut().for_each(|x| *x /= m as f64);
    d
}
