//! Two-objective fronts: the non-dominated archive of a run and COCO's hypervolume
//! indicator, as COCO's biobj logger computes them (`logger_biobj.c`, `mo_utilities.c`,
//! `mo_avl_tree.c` of numbbo/coco).
//!
//! An [`Indicator`] is given the ideal and nadir points of a problem and COCO's reference
//! hypervolume, then every evaluated objective vector in turn. It keeps the points no
//! other dominates, in the objective space normalised so that the ideal point is `(0, 0)`
//! and the nadir `(1, 1)` (the region of interest is `[0, 1]^2`), and after each point
//! its value, which is what COCO logs as the indicator and compares with its targets:
//!
//! `reference - hypervolume + distance`
//!
//! - `hypervolume`: the area of `[0, 1]^2` that the archive dominates;
//! - `distance`: while that area is zero, the smallest normalised distance of an
//!   archived point to the region of interest (the value then exceeds the reference);
//!   zero afterwards;
//! - the value is negative once the hypervolume exceeds COCO's reference (COCO's targets
//!   go beyond it, to `-1e-4` and below).
//!
//! Like COCO: normalised values are rounded to multiples of `5e-13` and compared with a
//! precision of `1e-13`; a normalised value below 0 is set to 0, and a point with one
//! normalised objective at 0 has the other set to 1 if it is below 1 (such a point adds
//! nothing); a point dominated by, or equal to, an archived one changes nothing. The
//! archive is ordered by the second objective (COCO's AVL tree; here a `BTreeMap`), so a
//! point costs `O(log n)`, and the hypervolume is updated by the contributions of the
//! point and its neighbour, amortised `O(log n)` per accepted point (a removed point was
//! accepted once). The same sequence of points gives COCO's values to the bit.
//!
//! Most points of a long run are rejected; while the archive has not changed for as many
//! points as it holds, a flat copy of it answers first: a point that its left neighbour
//! certainly dominates, by a margin no rounding bridges, is rejected after one binary
//! search, without COCO's divisions or a tree walk; every other point takes COCO's exact
//! path, so the values are the same.
//!
//! A point with a NaN objective is ignored (COCO's archive would take it when empty and
//! compare it as equal to anything afterwards).
//!
//! ```
//! use optbench_core::front::Indicator;
//!
//! // Ideal (0, 0), nadir (2, 4), COCO's reference hypervolume 0.5.
//! let mut ind = Indicator::new([0.0, 0.0], [2.0, 4.0], 0.5);
//! // (4, 2) normalises to (2, 0.5), outside the region: the reference plus the
//! // distance to it, 1.0.
//! assert_eq!(ind.add([4.0, 2.0]), 1.5);
//! // (1, 2) normalises to (0.5, 0.5), which dominates (2, 0.5) and a quarter of the
//! // region.
//! assert_eq!(ind.add([1.0, 2.0]), 0.25);
//! assert_eq!(ind.hypervolume(), 0.25);
//! // A dominated point changes nothing.
//! assert_eq!(ind.add([1.5, 3.0]), 0.25);
//! // (0.25, 0.25) dominates (0.5, 0.5): the area is 0.75^2, beyond the reference.
//! assert_eq!(ind.add([0.5, 1.0]), 0.5 - 0.5625);
//! assert_eq!(ind.len(), 1);
//! ```

use crate::Region;
use std::collections::BTreeMap;
use std::ops::Bound::{Excluded, Unbounded};

/// Two normalised values closer than this are equal (`mo_precision`).
const PRECISION: f64 = 1e-13;

/// The relative margin of [`Indicator::rejects`]: `(y - ideal) * inverse` is within
/// `TOLERANCE (1 + |u|)` of COCO's normalised value (which differs from it by at most
/// half of [`DISCRETIZATION`] and a few roundings of `1.1e-16 |u|` each), four times
/// over.
const TOLERANCE: f64 = 1e-12;

/// Up to this many archived points, [`Indicator::rejects`] counts the second objectives
/// below the new one's in one vectorised pass instead of a binary search.
const LINEAR_SEARCH: usize = 64;

/// Normalised values are rounded to multiples of this (`mo_discretization`, written as
/// COCO writes it).
const DISCRETIZATION: f64 = 5.0 * 1e-13;

/// One point of the archive, as evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontPoint {
    /// The two objective values.
    pub objectives: [f64; 2],
    /// Which evaluation gave it, counted from 1.
    pub evaluation: u64,
}

/// An archived point: as evaluated, normalised, and its share of the hypervolume.
#[derive(Debug, Clone, Copy)]
struct Node {
    point: FrontPoint,
    normalised: [f64; 2],
    within: bool,
    contribution: f64,
}

/// The non-dominated archive of a two-objective run and COCO's hypervolume indicator of
/// it (see the [module](self) documentation).
#[derive(Debug, Clone)]
pub struct Indicator {
    ideal: [f64; 2],
    /// `nadir - ideal`, and its reciprocal (for the approximate normalisation of
    /// [`Indicator::rejects`]).
    scale: [f64; 2],
    inverse: [f64; 2],
    reference: f64,
    /// Keyed by the bits of the normalised second objective (non-negative, so the bits
    /// order as the values).
    archive: BTreeMap<u64, Node>,
    hypervolume: f64,
    distance: f64,
    value: f64,
    evaluations: u64,
    /// The archive's normalised points by increasing second objective, as a flat copy
    /// for [`Indicator::rejects`]; valid while `fresh`.
    snapshot: Vec<[f64; 2]>,
    fresh: bool,
    /// Points added since the archive last changed while the snapshot was stale.
    stale_queries: usize,
    /// The snapshot's second objectives, searched.
    seconds: Vec<f64>,
}

impl Indicator {
    /// An empty archive for a problem with these ideal and nadir points (each nadir
    /// coordinate above the ideal one) and COCO's reference hypervolume (1.0 where COCO
    /// knows none).
    pub fn new(ideal: [f64; 2], nadir: [f64; 2], reference: f64) -> Self {
        let scale = [nadir[0] - ideal[0], nadir[1] - ideal[1]];
        Indicator {
            ideal,
            scale,
            inverse: [1.0 / scale[0], 1.0 / scale[1]],
            reference,
            archive: BTreeMap::new(),
            hypervolume: 0.0,
            distance: f64::MAX,
            value: f64::INFINITY,
            evaluations: 0,
            snapshot: Vec::new(),
            fresh: true,
            stale_queries: 0,
            seconds: Vec::new(),
        }
    }

    /// The indicator of a two-objective problem's region of interest
    /// ([`Problem::region`](crate::Problem::region)), relative to its reference, or to
    /// 1.0 where it has none (as COCO does); `None` unless the region has two objectives.
    ///
    /// ```
    /// use optbench_core::{Region, front::Indicator};
    /// let region = Region { ideal: vec![0.0, 0.0], nadir: vec![1.0, 1.0], reference: None };
    /// assert_eq!(Indicator::for_region(&region).unwrap().reference(), 1.0);
    /// ```
    pub fn for_region(region: &Region) -> Option<Self> {
        match (region.ideal.as_slice(), region.nadir.as_slice()) {
            (&[i0, i1], &[n0, n1]) => Some(Indicator::new(
                [i0, i1],
                [n0, n1],
                region.reference.unwrap_or(1.0),
            )),
            _ => None,
        }
    }

    /// Adds the objective vector of the next evaluation and returns the indicator after
    /// it ([`value`](Indicator::value)).
    pub fn add(&mut self, objectives: [f64; 2]) -> f64 {
        self.evaluations += 1;
        if !self.fresh {
            self.stale_queries += 1;
            if self.stale_queries >= self.archive.len() {
                // O(n) once n points have been added since the archive changed: O(1)
                // amortised per point.
                self.snapshot.clear();
                self.snapshot
                    .extend(self.archive.values().map(|n| n.normalised));
                self.seconds.clear();
                self.seconds.extend(self.snapshot.iter().map(|p| p[1]));
                self.fresh = true;
            }
        }
        if self.fresh && self.rejects(objectives) {
            return self.value;
        }
        self.add_exactly(objectives)
    }

    /// Whether the archive certainly rejects `objectives` (its left neighbour, by the
    /// normalised second objective, dominates or equals it), decided without COCO's
    /// normalisation: from `(y - ideal) * inverse`, which is within
    /// `TOLERANCE (1 + |u|)` of it, on the fresh snapshot. `false` when any comparison
    /// is closer than that margin (or a value is not finite, or near 0 where COCO's
    /// normalisation moves values): the exact path then decides, so the result is
    /// always [`add_exactly`](Self::add_exactly)'s. The common case of a long run: one
    /// search of the snapshot (`O(log n)`; a vectorised count up to
    /// [`LINEAR_SEARCH`] points), no division, no allocation.
    fn rejects(&self, y: [f64; 2]) -> bool {
        let u = [
            (y[0] - self.ideal[0]) * self.inverse[0],
            (y[1] - self.ideal[1]) * self.inverse[1],
        ];
        let tol = |v: f64| TOLERANCE * (1.0 + v.abs());
        // Both normalised values certainly above PRECISION (no clamping to 0, no
        // special rule), finite (the tolerance of an infinity is not).
        if !(u[0] - tol(u[0]) > PRECISION && u[1] - tol(u[1]) > PRECISION) {
            return false;
        }
        let t1 = tol(u[1]);
        // The left neighbour: the last point whose second objective is not above the new
        // one's; both neighbours certainly on their side of it.
        // The snapshot is sorted: the count of second objectives not above the new one's,
        // by a loop the compiler vectorises while the archive is small.
        let at = if self.seconds.len() <= LINEAR_SEARCH {
            self.seconds.iter().map(|&v| usize::from(v <= u[1])).sum()
        } else {
            self.seconds.partition_point(|&v| v <= u[1])
        };
        if at == 0 || self.snapshot[at - 1][1] > u[1] - t1 {
            return false;
        }
        if self.snapshot.get(at).is_some_and(|p| p[1] <= u[1] + t1) {
            return false;
        }
        // Then the new point is not better in the second objective; COCO rejects it
        // unless it is better in the first, by PRECISION or more.
        let left = self.snapshot[at - 1];
        u[0] - tol(u[0]) > left[0] - PRECISION
    }

    /// [`add`](Self::add) without the shortcut of [`rejects`](Self::rejects): COCO's
    /// update as COCO computes it.
    fn add_exactly(&mut self, objectives: [f64; 2]) -> f64 {
        if objectives.iter().any(|v| v.is_nan()) {
            return self.value;
        }
        let normalised = self.normalise(objectives);
        let point = FrontPoint {
            objectives,
            evaluation: self.evaluations,
        };
        if self.update(normalised, point) {
            if self.hypervolume.abs() < PRECISION {
                self.distance = min(self.distance, distance(normalised));
            } else {
                self.distance = 0.0;
            }
            self.value = self.reference - self.hypervolume + self.distance;
        }
        self.value
    }

    /// COCO's indicator after the points so far: `reference - hypervolume + distance`
    /// ([module](self) documentation); `+inf` before the first point.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The area of the normalised region of interest `[0, 1]^2` that the archive
    /// dominates, as COCO sums it.
    pub fn hypervolume(&self) -> f64 {
        self.hypervolume
    }

    /// The reference hypervolume the indicator is relative to.
    pub fn reference(&self) -> f64 {
        self.reference
    }

    /// The number of points added (the evaluations).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The number of archived (non-dominated) points.
    pub fn len(&self) -> usize {
        self.archive.len()
    }

    /// Whether no point is archived.
    pub fn is_empty(&self) -> bool {
        self.archive.is_empty()
    }

    /// The archived points, by increasing second objective (so decreasing first).
    pub fn front(&self) -> impl Iterator<Item = FrontPoint> + '_ {
        self.archive.values().map(|n| n.point)
    }

    /// The archived points' normalised objective vectors, in the order of
    /// [`front`](Indicator::front).
    pub fn normalised_front(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        self.archive.values().map(|n| n.normalised)
    }

    /// COCO's normalisation of an objective vector (`mo_normalize`).
    fn normalise(&self, y: [f64; 2]) -> [f64; 2] {
        let mut n = [0.0; 2];
        for i in 0..2 {
            let v = (y[i] - self.ideal[i]) / self.scale[i];
            let v = (v / DISCRETIZATION + 0.5).floor() * DISCRETIZATION;
            // `+ 0.0` makes a zero positive, so that its bits order as its value.
            n[i] = if v < 0.0 { 0.0 } else { v + 0.0 };
        }
        for i in 0..2 {
            if n[i].abs() < PRECISION && n[1 - i] < 1.0 {
                n[1 - i] = 1.0;
            }
        }
        n
    }

    /// Archives `point` (normalised `y`) unless an archived point dominates or equals it,
    /// removing the points it dominates and updating the hypervolume
    /// (`logger_biobj_tree_update`). Returns whether it was archived.
    fn update(&mut self, y: [f64; 2], point: FrontPoint) -> bool {
        let key = y[1].to_bits();
        // Any change below makes the snapshot stale (a rejection changes nothing).
        let fresh = std::mem::replace(&mut self.fresh, false);
        let stale_queries = std::mem::replace(&mut self.stale_queries, 0);
        // The archived point with the largest second objective not above the new one's.
        if let Some((&k, left)) = self.archive.range(..=key).next_back() {
            match dominance(y, left.normalised) {
                Dominance::Dominates => {
                    self.hypervolume -= left.contribution;
                    self.archive.remove(&k);
                }
                Dominance::Neither => {}
                Dominance::Dominated | Dominance::Equal => {
                    self.fresh = fresh;
                    self.stale_queries = stale_queries;
                    return false;
                }
            }
        }
        let mut node = Node {
            point,
            normalised: y,
            within: within(y),
            contribution: 0.0,
        };
        // The following points (larger second objective) that the new one dominates.
        while let Some((&k, next)) = self.archive.range((Excluded(key), Unbounded)).next() {
            if dominance(y, next.normalised) != Dominance::Dominates {
                break;
            }
            self.hypervolume -= next.contribution;
            self.archive.remove(&k);
        }
        if node.within {
            if let Some(next) = self.archive.range_mut((Excluded(key), Unbounded)).next() {
                let next = next.1;
                if next.within {
                    self.hypervolume -= next.contribution;
                    next.contribution = (y[0] - next.normalised[0]) * (1.0 - next.normalised[1]);
                    self.hypervolume += next.contribution;
                }
            }
            let left = self.archive.range(..key).next_back().map(|(_, n)| n);
            node.contribution = match left {
                Some(prev) if prev.within => (prev.normalised[0] - y[0]) * (1.0 - y[1]),
                _ => (1.0 - y[0]) * (1.0 - y[1]),
            };
            self.hypervolume += node.contribution;
        }
        self.archive.insert(key, node);
        true
    }
}

/// The dominance relation of two normalised points, values within [`PRECISION`] equal
/// (`mo_get_dominance`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Dominance {
    Dominates,
    Dominated,
    Neither,
    Equal,
}

fn dominance(a: [f64; 2], b: [f64; 2]) -> Dominance {
    let (mut better, mut worse) = (false, false);
    for i in 0..2 {
        if (a[i] - b[i]).abs() < PRECISION {
            continue;
        } else if a[i] < b[i] {
            better = true;
        } else if a[i] > b[i] {
            worse = true;
        }
    }
    match (better, worse) {
        (true, false) => Dominance::Dominates,
        (false, true) => Dominance::Dominated,
        (true, true) => Dominance::Neither,
        (false, false) => Dominance::Equal,
    }
}

/// Whether a normalised point is in the region of interest `[0, 1]^2`
/// (`mo_is_within_ROI`).
fn within(y: [f64; 2]) -> bool {
    y.iter()
        .all(|&v| v.abs() < PRECISION || (v - 1.0).abs() < PRECISION || (v > 0.0 && v < 1.0))
}

/// The normalised distance of a (non-negative) point to the region of interest
/// (`mo_get_distance_to_ROI`).
fn distance(y: [f64; 2]) -> f64 {
    if within(y) {
        return 0.0;
    }
    let (d0, d1) = (y[0] - 1.0, y[1] - 1.0);
    if d0 > 0.0 && d1 > 0.0 {
        (d0 * d0 + d1 * d1).sqrt()
    } else if d0 > 0.0 {
        d0
    } else {
        d1
    }
}

/// `a` unless `b` is smaller (`coco_double_min`).
fn min(a: f64, b: f64) -> f64 {
    if a <= b { a } else { b }
}

/// The hypervolume of `points` (minimised) with respect to `reference`: the area of the
/// points weakly dominated by one of them and dominating the reference. Computed from
/// scratch (sorted, `O(n log n)`); dominated points and points not dominating the
/// reference add nothing. [`Indicator::hypervolume`] is this of its normalised front
/// within `[0, 1]^2`, reference `(1, 1)`.
///
/// ```
/// use optbench_core::front::hypervolume;
/// let front = [[0.0, 1.0], [0.5, 0.5], [1.0, 0.0], [0.6, 0.6], [2.0, -1.0]];
/// assert_eq!(hypervolume(&front, [1.0, 1.0]), 0.25);
/// ```
pub fn hypervolume(points: &[[f64; 2]], reference: [f64; 2]) -> f64 {
    let mut sorted: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0] < reference[0] && p[1] < reference[1])
        .collect();
    sorted.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let (mut area, mut ceiling) = (0.0, reference[1]);
    for p in sorted {
        if p[1] < ceiling {
            area += (reference[0] - p[0]) * (ceiling - p[1]);
            ceiling = p[1];
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// 40 points of `numpy.random.default_rng(3).uniform(0, 1.2, size=(40, 2))`.
    const RANDOM: [[f64; 2]; 40] = [
        [0.10277900057234923, 0.2841726079153196],
        [0.9615293582476763, 0.6985944432772413],
        [0.11295437068847902, 0.5197523282837685],
        [0.5748615577690008, 0.19168669756449427],
        [0.8814925816910574, 0.13640642390568408],
        [0.4694738285947944, 0.6200882191456364],
        [0.5167536244970133, 0.7041582857257689],
        [0.8854053447505922, 1.147520705803318],
        [0.34104139649854975, 0.77825664849579],
        [0.8354591960041865, 0.3512648988149845],
        [0.0017881002106034049, 1.1681523297196952],
        [0.3580814676202508, 0.37678320244120417],
        [1.0700532845341886, 0.7021955278690897],
        [0.5655715982181976, 0.9279324115785796],
        [0.03641520919496544, 0.8483581147867482],
        [0.4490926001741649, 0.1090232562051094],
        [0.7926000809134738, 1.1177566256896254],
        [0.2486294016972015, 0.7561082397424116],
        [0.3577957087889097, 0.8901080160831965],
        [0.8665977697705409, 0.26245850948256544],
        [0.9958642491291747, 0.7891826530478918],
        [0.8193586894324203, 0.984090900204642],
        [0.5142874851581544, 0.9104465533859027],
        [1.0541762215995045, 0.12278390630648928],
        [1.0197220049593845, 0.47271279915880215],
        [0.5756207082147299, 0.17560148370983816],
        [0.8381116139365122, 0.3503743391854212],
        [1.0453669797523069, 0.3304492523376925],
        [0.6741716624770678, 0.4795874653565433],
        [0.735491390282927, 0.23596708772654845],
        [0.2163450490117142, 0.8962324627798055],
        [0.9026681020431329, 0.6803734493434946],
        [1.105295612739516, 0.24693005787482258],
        [1.0210813495099818, 0.20278477359250346],
        [1.1572292650731355, 0.748431273727382],
        [0.7282605456120177, 1.1646705157591486],
        [0.9444392565465252, 0.9479009713062652],
        [0.06491250944515832, 0.4431435673133039],
        [0.10187372659856164, 0.23223309775861728],
        [0.25664038883057666, 1.0303703185990851],
    ];

    /// Fixed fronts and their hypervolumes from moocore 0.3.2 (`pip install moocore`):
    /// `python -c "import moocore, numpy; print(repr(moocore.hypervolume(numpy.array(P), ref=[1, 1])))"`
    /// for each front P below.
    fn moocore_cases() -> [(&'static [[f64; 2]], f64); 5] {
        [
            (&[[0.5, 0.5]], 0.25),
            (
                &[
                    [0.1, 0.9],
                    [0.2, 0.6],
                    [0.4, 0.35],
                    [0.7, 0.1],
                    [0.95, 0.02],
                ],
                0.5589999999999999,
            ),
            (
                &[[0.0, 1.0], [1.0, 0.0], [0.3, 0.3], [0.31, 0.31]],
                0.48999999999999994,
            ),
            (
                &[
                    [0.25, 0.75],
                    [0.75, 0.25],
                    [0.5, 0.5],
                    [0.9, 0.9],
                    [1.5, 0.1],
                    [0.05, 1.2],
                ],
                0.375,
            ),
            (&RANDOM, 0.7823323160594454),
        ]
    }

    #[test]
    fn hypervolume_equals_moocores() {
        for (front, want) in moocore_cases() {
            let got = hypervolume(front, [1.0, 1.0]);
            assert!((got - want).abs() <= 1e-15, "{front:?}: {got} vs {want}");
        }
    }

    /// The indicator's hypervolume of the same points, added one by one in the space
    /// whose ideal is (0, 0) and nadir (1, 1): moocore's, up to COCO's rounding to
    /// multiples of 5e-13.
    #[test]
    fn indicator_hypervolume_equals_moocores() {
        for (front, want) in moocore_cases() {
            let mut ind = Indicator::new([0.0, 0.0], [1.0, 1.0], 1.0);
            for p in front {
                ind.add(*p);
            }
            let got = ind.hypervolume();
            assert!((got - want).abs() <= 1e-12, "{front:?}: {got} vs {want}");
            assert!((ind.value() - (1.0 - want)).abs() <= 1e-12);
        }
    }

    /// Outside the region of interest the value is the reference plus the smallest
    /// distance of a point to it, by COCO's three cases; a point inside ends that.
    #[test]
    fn distance_counts_until_the_region_is_reached() {
        let mut ind = Indicator::new([0.0, 0.0], [1.0, 1.0], 0.8);
        assert_eq!(ind.value(), f64::INFINITY);
        assert_eq!(ind.add([4.0, 5.0]), 0.8 + 5.0);
        assert_eq!(ind.add([0.5, 3.0]), 0.8 + 2.0);
        assert_eq!(ind.add([2.5, 0.5]), 0.8 + 1.5);
        assert_eq!(ind.add([3.0, 3.0]), 0.8 + 1.5); // dominated
        assert_eq!(ind.add([1.3, 1.4]), 0.8 + 0.5);
        assert_eq!(ind.len(), 3);
        assert_eq!(ind.add([0.5, 0.5]), 0.8 - 0.25);
        assert_eq!(ind.add([1.0, 0.25]), 0.8 - 0.25); // on the edge: adds no area
        assert_eq!(ind.add([0.0, 0.5]), 0.8 - 0.25); // at the ideal of f1: f2 set to 1
        assert_eq!(ind.evaluations(), 8);
        assert!(ind.add([f64::NAN, 0.0]) == 0.8 - 0.25 && ind.evaluations() == 9);
    }

    /// Points on a coarse grid (many ties), in a box around the region of interest.
    fn points() -> impl Strategy<Value = Vec<[f64; 2]>> {
        let coordinate = (-2i32..=24).prop_map(|k| f64::from(k) / 16.0);
        proptest::collection::vec([coordinate.clone(), coordinate], 1..120)
    }

    proptest! {
        /// After every point: the archive is mutually non-dominated and covers every
        /// point added, and the incremental hypervolume and value equal their
        /// recomputation from scratch.
        #[test]
        fn incremental_equals_from_scratch(ps in points(), scale in 0.5f64..4.0) {
            let (ideal, nadir) = ([-1.0, 2.0], [-1.0 + scale, 2.0 + 2.0 * scale]);
            let mut ind = Indicator::new(ideal, nadir, 0.9);
            let mut distance = f64::INFINITY;
            for (k, p) in ps.iter().enumerate() {
                let y = [ideal[0] + p[0] * scale, ideal[1] + p[1] * 2.0 * scale];
                let value = ind.add(y);
                let front: Vec<[f64; 2]> = ind.normalised_front().collect();
                for (i, a) in front.iter().enumerate() {
                    for b in &front[i + 1..] {
                        prop_assert_eq!(dominance(*a, *b), Dominance::Neither);
                        prop_assert!(a[1] < b[1]);
                    }
                }
                let n = ind.normalise(y);
                prop_assert!(front.iter().any(|a| a[0] <= n[0] && a[1] <= n[1]));
                let inside: Vec<[f64; 2]> = front.iter().copied().filter(|a| within(*a)).collect();
                let hv = hypervolume(&inside, [1.0, 1.0]);
                prop_assert!((ind.hypervolume() - hv).abs() <= 1e-12, "{} vs {}", ind.hypervolume(), hv);
                distance = distance.min(distance_of(n));
                let want = if hv.abs() < PRECISION { 0.9 + distance } else { 0.9 - hv };
                prop_assert!((value - want).abs() <= 1e-12, "point {}: {} vs {}", k, value, want);
            }
        }
    }

    /// The shortcut of `add` (`rejects`) changes nothing: the values after each point
    /// and the archive equal those of COCO's exact path (`add_exactly`) to the bit, on
    /// points near the margins of the shortcut: on and next to the archived values, the
    /// discretisation's steps and 0, in a space whose scale is no power of two.
    #[test]
    fn the_shortcut_gives_the_exact_paths_values() {
        use rand::{Rng as _, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (ideal, nadir) = ([-3.7, 0.3], [11.9, 7.1]);
        let mut shortcuts = 0;
        for case in 0..40 {
            let mut fast = Indicator::new(ideal, nadir, 0.7);
            let mut exact = Indicator::new(ideal, nadir, 0.7);
            let mut made: Vec<[f64; 2]> = Vec::new();
            for k in 0..3000 {
                let mut n = [0.0; 2];
                for v in &mut n {
                    *v = match rng.random_range(0..6) {
                        0 if !made.is_empty() => {
                            let p = made[rng.random_range(0..made.len())];
                            let shift = f64::from(rng.random_range(-3i8..=3));
                            p[rng.random_range(0..2)] + shift * 1e-13 * (case % 4) as f64
                        }
                        1 => f64::from(rng.random_range(-2i32..40)) * 2.5e-13,
                        2 => rng.random_range(-0.1..1.5f64),
                        _ => rng.random_range(0.0..1.0f64).powi(3) + 0.02 * (k % 7) as f64,
                    };
                }
                let y = [
                    ideal[0] + n[0] * (nadir[0] - ideal[0]),
                    ideal[1] + n[1] * (nadir[1] - ideal[1]),
                ];
                made.push(fast.normalise(y));
                exact.evaluations += 1;
                shortcuts += usize::from(fast.fresh && fast.rejects(y));
                let (a, b) = (fast.add(y), exact.add_exactly(y));
                assert_bits(a, b, case, k);
            }
            let front = |i: &Indicator| i.front().collect::<Vec<_>>();
            assert_eq!(front(&fast), front(&exact));
            assert_eq!(fast.hypervolume().to_bits(), exact.hypervolume().to_bits());
        }
        assert!(
            shortcuts > 20_000,
            "the shortcut was taken {shortcuts} times"
        );
    }

    fn assert_bits(a: f64, b: f64, case: usize, k: usize) {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "case {case}, point {k}: {a} vs {b}"
        );
    }

    /// The distance to `[0, 1]^2`, written the plain way.
    fn distance_of(n: [f64; 2]) -> f64 {
        let d0 = (n[0] - 1.0).max(0.0);
        let d1 = (n[1] - 1.0).max(0.0);
        (d0 * d0 + d1 * d1).sqrt()
    }
}
