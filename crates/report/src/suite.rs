//! COCO's suites as the report recognises their problems: which suite, function,
//! dimension and instance a problem of the analysis is, what its runs are scored by
//! (one value, the best feasible value, or the hypervolume indicator gap), the targets
//! cocopp draws its runtime ECDFs over for each kind, and cocopp's function groups.
//!
//! Used by the COCO section (`coco`: its ECDFs and export) and by the model (cells named
//! as cocopp names them, `f1 2-D`); it imports neither.

use crate::analysis::ProblemAnalysis;
use optbench_store::record::{Score, label_sets, plugin_id};

/// COCO's suites the report knows, each the problem family of the same name: the
/// application registers the COCO section for them.
pub const SUITES: [&str; 9] = [
    "bbob",
    "bbob-boxed",
    "bbob-largescale",
    "bbob-mixint",
    "bbob-noisy",
    "bbob-constrained",
    "bbob-biobj",
    "bbob-biobj-ext",
    "bbob-biobj-mixint",
];

/// How the runs of a problem are scored, as the records' `form.score` says, and so how
/// COCO logs them and cocopp reads them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// One objective (noisy problems included: the trace holds noise-free values), the
    /// bbob logger's format.
    Single,
    /// Constraints: the trace holds the best feasible value (the report's statistics); the
    /// bbob logger's format with constraint evaluations in its second column, written from
    /// COCO's logged value (`form.penalized_trace`, the `coco::export` module).
    Constrained,
    /// Two objectives: the trace holds COCO's hypervolume indicator gap; the biobj
    /// logger's format.
    Biobj,
}

impl Kind {
    /// The kind of runs scored by `score`.
    fn of(score: Option<Score>) -> Kind {
        match score {
            Some(Score::BestFeasible) => Kind::Constrained,
            Some(Score::HypervolumeGap) => Kind::Biobj,
            _ => Kind::Single,
        }
    }

    /// The targets Δf of cocopp's runtime ECDFs for this kind (`pprldmany_target_values`
    /// of its testbed, `testbedsettings.py`): `10**np.arange(2, -8.2, -0.2)` (51, bbob and
    /// bbob-noisy); `10**np.arange(2, -6.2, -0.2)` (41, bbob-constrained); and for two
    /// objectives `10**np.arange(0, -5.1, -0.1)`, 0 and `-10**np.arange(-5, -3.9, 0.2)`
    /// (58 indicator-gap targets, the last six beyond COCO's reference).
    pub(crate) fn precisions(self) -> Vec<f64> {
        match self {
            Kind::Single => (0..=50)
                .map(|k| 10f64.powf(f64::from(10 - k) / 5.0))
                .collect(),
            Kind::Constrained => (0..=40)
                .map(|k| 10f64.powf(f64::from(10 - k) / 5.0))
                .collect(),
            Kind::Biobj => (0..=50)
                .map(|k| 10f64.powf(-f64::from(k) / 10.0))
                .chain(std::iter::once(0.0))
                .chain((0..6).map(|k| -(10f64.powf(f64::from(-25 + k) / 5.0))))
                .collect(),
        }
    }

    /// The targets in words, for the report.
    pub(crate) fn describe_targets(self) -> &'static str {
        match self {
            Kind::Single => "51 targets fopt + Δf, Δf = 10^2 ... 10^-8 in steps of 10^0.2",
            Kind::Constrained => {
                "41 targets fopt + Δf on the best feasible value, Δf = 10^2 ... 10^-6 in steps of \
                 10^0.2 (cocopp's bbob-constrained targets)"
            }
            Kind::Biobj => {
                "58 hypervolume indicator gap targets: 10^0 ... 10^-5 in steps of 10^0.1, 0 (COCO's \
                 reference) and -10^-5 ... -10^-4 in steps of 10^0.2 (beyond the reference)"
            }
        }
    }
}

/// A problem of a COCO suite as its record's parameters name it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CocoProblem {
    /// The suite, one of [`SUITES`].
    pub(crate) suite: &'static str,
    /// Function number in its suite.
    pub(crate) function: u64,
    /// Dimension.
    pub(crate) dim: u64,
    /// Instance number.
    pub(crate) instance: u64,
    /// What the trace is compared with: COCO's best value (one objective), 0 for the
    /// hypervolume gap (two objectives: the gap to COCO's reference).
    pub(crate) fopt: f64,
    /// How its runs are scored.
    pub(crate) kind: Kind,
}

/// The problem of a COCO suite a problem of the analysis is: one with a known optimum
/// (one objective), or of two objectives scored by the hypervolume gap.
pub(crate) fn coco_problem(p: &ProblemAnalysis<'_>) -> Option<CocoProblem> {
    let id = plugin_id(&p.label);
    let suite = SUITES.into_iter().find(|s| *s == id)?;
    // A bbob problem searched in another box (`lower`, `upper`) is not COCO's problem.
    if label_sets(&p.label, "lower") || label_sets(&p.label, "upper") {
        return None;
    }
    // Every record carries the problem's resolved parameters: the report needs no plugin.
    let run = p.groups.iter().flat_map(|g| &g.runs).next()?;
    let kind = Kind::of(run.form.as_ref().map(|f| f.score));
    let fopt = match kind {
        Kind::Biobj => 0.0,
        _ => p.reference.filter(|r| r.known)?.value,
    };
    let get = |key: &str| {
        run.problem_params
            .get(key)
            .and_then(serde_json::Value::as_u64)
    };
    Some(CocoProblem {
        suite,
        function: get("function")?,
        dim: get("dim")?,
        instance: get("instance")?,
        fopt,
        kind,
    })
}

/// The name cocopp gives the cell (a function in a dimension, instances pooled) of a
/// problem of COCO's suites: `f1 2-D` on bbob, `bbob-mixint f1 5-D` on the others (a
/// report may hold several suites); `None` for any other problem.
pub(crate) fn cell_name(p: &ProblemAnalysis<'_>) -> Option<String> {
    let b = coco_problem(p)?;
    let name = format!("f{} {}-D", b.function, b.dim);
    Some(if b.suite == SUITES[0] {
        name
    } else {
        format!("{} {name}", b.suite)
    })
}

/// One of cocopp's function groups of a suite.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Group {
    /// Its short key (`separable`, `1-separable_2-moderate`).
    pub(crate) key: String,
    /// Its name in words.
    pub(crate) name: String,
}

/// cocopp's five groups of the bbob functions 1-24 (and the suites built on them), with
/// their first functions.
const BBOB_GROUPS: [(&str, &str, u64); 5] = [
    ("separable", "separable", 1),
    ("moderate", "low or moderate conditioning", 6),
    ("ill-conditioned", "high conditioning, unimodal", 10),
    (
        "multimodal",
        "multimodal with adequate global structure",
        15,
    ),
    (
        "weakly-structured",
        "multimodal with weak global structure",
        20,
    ),
];

/// COCO's names of the bbob groups in its two-objective folders (`1-separable`).
const BIOBJ_GROUPS: [&str; 5] = [
    "1-separable",
    "2-moderate",
    "3-ill-conditioned",
    "4-multi-modal",
    "5-weakly-structured",
];

/// The ten bbob functions whose pairs make bbob-biobj's functions 1-55, two per group.
const BIOBJ_SELECTED: usize = 10;

/// The first function of each group's pairs among bbob-biobj-ext's functions 56-92
/// (pairs of distinct functions within one bbob group).
const EXT_STARTS: [u64; 5] = [56, 65, 70, 79, 84];

/// The bbob groups (0-4) of the two functions of bbob-biobj(-ext) function `f`
/// (`suite_biobj_utilities.c`: the pairs i <= j of the ten selected functions, two per
/// group, in order; then the extension's pairs within one group).
fn biobj_pair(f: u64) -> Option<(usize, usize)> {
    if (1..=55).contains(&f) {
        let mut k = f - 1;
        for i in 0..BIOBJ_SELECTED {
            let row = (BIOBJ_SELECTED - i) as u64;
            if k < row {
                return Some((i / 2, (i + k as usize) / 2));
            }
            k -= row;
        }
        None
    } else if (56..=92).contains(&f) {
        let g = EXT_STARTS.iter().rposition(|&s| s <= f)?;
        Some((g, g))
    } else {
        None
    }
}

/// The group of function `f` of `suite` (its cocopp key and name), if cocopp groups the
/// suite's functions: the bbob groups for 1-24; bbob-noisy's moderate (f101-f106), severe
/// (f107-f121) and severe multimodal (f122-f130) noise; bbob-constrained's separable
/// (f1-f18), ill-conditioned (f19-f42) and multimodal (f43-f54) objectives; the
/// two-objective suites' pairs of bbob groups, as COCO names their folders
/// (`1-separable_2-moderate`).
pub(crate) fn group(suite: &str, kind: Kind, f: u64) -> Option<Group> {
    let make = |key: &str, name: &str| {
        Some(Group {
            key: key.to_owned(),
            name: name.to_owned(),
        })
    };
    if kind == Kind::Biobj {
        let (a, b) = biobj_pair(f)?;
        let key = format!("{}_{}", BIOBJ_GROUPS[a], BIOBJ_GROUPS[b]);
        let name = format!("{} and {} objectives", BBOB_GROUPS[a].0, BBOB_GROUPS[b].0);
        return make(&key, &name);
    }
    if kind == Kind::Constrained {
        return match f {
            1..=18 => make("separable", "separable objectives"),
            19..=42 => make("ill-conditioned", "ill-conditioned objectives"),
            43..=54 => make("multimodal", "multimodal objectives"),
            _ => None,
        };
    }
    match f {
        1..=24 if suite != "bbob-noisy" => {
            let g = BBOB_GROUPS.iter().rposition(|(_, _, s)| *s <= f)?;
            make(BBOB_GROUPS[g].0, BBOB_GROUPS[g].1)
        }
        101..=106 => make("moderate-noise", "moderate noise"),
        107..=121 => make("severe-noise", "severe noise"),
        122..=130 => make("severe-noise-multimodal", "severe noise, highly multimodal"),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_are_cocopps() {
        let t = Kind::Single.precisions();
        assert_eq!(t.len(), 51);
        assert_eq!((t[0], t[10], t[50]), (100.0, 1.0, 1e-8));
        assert!((t[1] - 63.095_734_448_019_32).abs() < 1e-12);
        assert!(t.windows(2).all(|w| w[1] < w[0]));
        let c = Kind::Constrained.precisions();
        assert_eq!((c.len(), c[40]), (41, 1e-6));
        // numpy: np.append(np.append(10**np.arange(0, -5.1, -0.1), [0]),
        //                  -10**np.arange(-5, -3.9, 0.2)): 58 values.
        let b = Kind::Biobj.precisions();
        assert_eq!(b.len(), 58);
        assert_eq!((b[0], b[10], b[50], b[51]), (1.0, 0.1, 1e-5, 0.0));
        assert!((b[52] + 1e-5).abs() < 1e-20 && (b[57] + 1e-4).abs() < 1e-18);
        assert!(b.windows(2).all(|w| w[1] < w[0]));
    }

    /// The function groups of cocoex 2.8.2's bbob-biobj-ext folders (an observed run of
    /// every function: `exdata/*/<folder>_hyp.info`).
    #[test]
    fn biobj_groups_are_cocos_folders() {
        let folders: [(&str, &[u64]); 15] = [
            (
                "1-separable_1-separable",
                &[1, 2, 11, 56, 57, 58, 59, 60, 61, 62, 63, 64],
            ),
            ("1-separable_2-moderate", &[3, 4, 12, 13]),
            ("1-separable_3-ill-conditioned", &[5, 6, 14, 15]),
            ("1-separable_4-multi-modal", &[7, 8, 16, 17]),
            ("1-separable_5-weakly-structured", &[9, 10, 18, 19]),
            ("2-moderate_2-moderate", &[20, 21, 28, 65, 66, 67, 68, 69]),
            ("2-moderate_3-ill-conditioned", &[22, 23, 29, 30]),
            ("2-moderate_4-multi-modal", &[24, 25, 31, 32]),
            ("2-moderate_5-weakly-structured", &[26, 27, 33, 34]),
            (
                "3-ill-conditioned_3-ill-conditioned",
                &[35, 36, 41, 70, 71, 72, 73, 74, 75, 76, 77, 78],
            ),
            ("3-ill-conditioned_4-multi-modal", &[37, 38, 42, 43]),
            ("3-ill-conditioned_5-weakly-structured", &[39, 40, 44, 45]),
            (
                "4-multi-modal_4-multi-modal",
                &[46, 47, 50, 79, 80, 81, 82, 83],
            ),
            ("4-multi-modal_5-weakly-structured", &[48, 49, 51, 52]),
            (
                "5-weakly-structured_5-weakly-structured",
                &[53, 54, 55, 84, 85, 86, 87, 88, 89, 90, 91, 92],
            ),
        ];
        let mut seen = 0;
        for (folder, functions) in folders {
            for &f in functions {
                let g = group("bbob-biobj-ext", Kind::Biobj, f).unwrap();
                assert_eq!(g.key, folder, "f{f}");
                seen += 1;
            }
        }
        assert_eq!(seen, 92);
        assert!(group("bbob-biobj", Kind::Biobj, 93).is_none());
    }

    #[test]
    fn single_objective_groups_cover_each_suite_once() {
        let keys = |suite: &str, kind: Kind, fs: std::ops::RangeInclusive<u64>| {
            fs.map(|f| group(suite, kind, f).unwrap().key)
                .collect::<Vec<_>>()
        };
        let bbob = keys("bbob", Kind::Single, 1..=24);
        assert_eq!(
            (bbob[0].as_str(), bbob[5].as_str(), bbob[23].as_str()),
            ("separable", "moderate", "weakly-structured")
        );
        let noisy = keys("bbob-noisy", Kind::Single, 101..=130);
        assert_eq!(
            (noisy[5].as_str(), noisy[6].as_str(), noisy[21].as_str()),
            ("moderate-noise", "severe-noise", "severe-noise-multimodal")
        );
        let cons = keys("bbob-constrained", Kind::Constrained, 1..=54);
        assert_eq!(
            (cons[17].as_str(), cons[18].as_str(), cons[42].as_str()),
            ("separable", "ill-conditioned", "multimodal")
        );
    }
}
