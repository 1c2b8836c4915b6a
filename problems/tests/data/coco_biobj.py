"""cocoex 2.8.2 values of the two-objective suites bbob-biobj, bbob-biobj-ext, bbob-biobj-mixint,
and the hypervolume indicator its biobj logger computes.

Writes JSON (to the file given, or stdout with "-"):
- "suites": per suite, the points of each dimension (uniform in [-5, 5] and in COCO's box
  [-100, 100]; for mixint, in the box with the continuous fifth in [-5, 5], and at
  half-integers) and per problem COCO's id, its name (the two bbob problems it is made of,
  with their instances), its bounds, its nadir (`largest_fvalues_of_interest`) and both
  objectives at every point;
- "indicator": per problem observed, the objective vectors of a sequence of points and
  every line of the logger's `.dat` file: the evaluation and the indicator value
  (reference - hypervolume + distance to the region of interest), logged at every decrease
  (`lin_target_precision: 1e-290`, `precision_f: 16`: 17 significant digits, exact).
Every float is its 16 hex digits.

    pip install coco-experiment==2.8.2 numpy
    python coco_biobj.py coco_biobj.json                  # the committed file (seed 0)
    python coco_biobj.py - --seed 7 --instances 3,14      # what the live test asks for
"""
import argparse
import glob
import json
import os
import tempfile

import cocoex
import numpy as np

cocoex.log_level("warning")  # COCO writes its INFO lines to stdout

# name: (dimensions, functions); bbob-biobj-ext's first 55 are bbob-biobj's.
SUITES = {
    "bbob-biobj": ([2, 10, 40], "1-55"),
    "bbob-biobj-ext": ([3, 20], "56-92"),
    "bbob-biobj-mixint": ([5, 80], "1-92"),
}
# (suite, function, dimension, instance, number of points): the indicator sequences.
OBSERVED = [
    ("bbob-biobj", 1, 5, 1, 2000),
    ("bbob-biobj", 20, 10, 2, 800),
    ("bbob-biobj-ext", 60, 3, 12, 800),
    ("bbob-biobj-mixint", 5, 5, 3, 800),
]


def bits(v):
    return np.float64(v).view(np.uint64).item().to_bytes(8, "big").hex()


def hexes(vs):
    return [bits(v) for v in vs]


def box(p, xs):
    """The bounds of problem p, its number of integer variables and the points xs."""
    return {"lower": hexes(p.lower_bounds), "upper": hexes(p.upper_bounds),
            "integer_variables": p.number_of_integer_variables, "x": [hexes(x) for x in xs]}


def points(name, lower, upper, rng):
    d = len(lower)
    if name == "bbob-biobj-mixint":
        inside = rng.uniform(lower, upper, size=(2, d))
        inside[:, -(d // 5):] = rng.uniform(-5, 5, size=(2, d // 5))
        half = np.floor(rng.uniform(lower, upper + 1.0, size=(1, d))) + 0.5
        half[:, -(d // 5):] = rng.uniform(-5, 5, size=(1, d // 5))
        return [list(p) for p in inside] + [list(p) for p in half]
    near = rng.uniform(-5, 5, size=(3, d))
    wide = rng.uniform(lower, upper, size=(1, d))
    return [list(p) for p in near] + [list(p) for p in wide]


def suites(args):
    out = {}
    for name in args.suites.split(","):
        dims, functions = SUITES[name]
        functions = args.functions or functions
        if args.dimensions:
            dims = [int(d) for d in args.dimensions.split(",")]
        rng = np.random.default_rng(args.seed)
        # COCO searches the bbob instances of an instance beyond 15 over the dimensions
        # the suite is given: --all-dimensions gives it all of them (and keeps `dims`).
        options = "function_indices: %s" % functions
        if not args.all_dimensions:
            options += " dimensions: " + ",".join(map(str, dims))
        suite = cocoex.Suite(name, "instances: " + args.instances, options)
        entry = {"points": {}, "problems": []}
        pts = {}
        for p in suite:
            d = p.dimension
            if d > max(dims):
                break  # the suite lists dimension by dimension: no need to build the rest
            if d not in dims:
                continue
            if d not in pts:
                pts[d] = points(name, p.lower_bounds, p.upper_bounds, rng)
                entry["points"][str(d)] = box(p, pts[d])
            values = [hexes(p(np.array(x))) for x in pts[d]]
            entry["problems"].append({
                "id": p.id, "name": p.name, "function": p.id_function, "dimension": d,
                "instance": p.id_instance, "objectives": p.number_of_objectives,
                "nadir": hexes(p.largest_fvalues_of_interest), "f": values})
        out[name] = entry
    return out


def sequence(p, n, rng):
    """A search-like sequence: a Gaussian cloud moving from a corner of [-5, 5]^d to its
    centre and shrinking, so that the archive is first outside the region of interest."""
    d = p.dimension
    lower, upper = np.array(p.lower_bounds), np.array(p.upper_bounds)
    start = np.full(d, 4.5)
    xs = []
    for k in range(n):
        t = min(1.0, 2.0 * k / n)
        centre = (1 - t) * start
        sigma = 2.0 - 1.5 * t
        x = centre + sigma * rng.standard_normal(d)
        if p.number_of_integer_variables:
            x = np.clip(x, lower, upper)
        xs.append(x)
    return xs


def indicator(args):
    out = []
    rng = np.random.default_rng(args.seed)
    for name, f, d, inst, n in OBSERVED:
        with tempfile.TemporaryDirectory() as tmp:
            obs = cocoex.Observer(name, "outer_folder: %s result_folder: r log_nondominated: none "
                                        "lin_target_precision: 1e-290 precision_f: 16" % tmp)
            suite = cocoex.Suite(name, "instances: %d" % inst,
                                 "dimensions: %d function_indices: %d" % (d, f))
            p = suite[0]
            p.observe_with(obs)
            ys = [list(p(x)) for x in sequence(p, n, rng)]
            pid = p.id
            p.free()
            del obs
            (dat,) = glob.glob(os.path.join(tmp, "r", "*", "*_hyp.dat"))
            lines = [l.split() for l in open(dat) if not l.startswith("%")]
            with open(dat) as fh:
                ref = [l for l in fh if "reference value" in l][0].split("=")[-1]
        out.append({"suite": name, "id": pid, "function": f, "dimension": d, "instance": inst,
                    "reference": bits(float(ref)),
                    "y": [hexes(y) for y in ys],
                    "dat": [[int(l[0]), bits(float(l[1]))] for l in lines]})
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=argparse.FileType("w"), help="the JSON file, or - for stdout")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--instances", default="1,15")
    ap.add_argument("--suites", default=",".join(SUITES))
    ap.add_argument("--dimensions", help="instead of the suites' lists above, e.g. 3,20")
    ap.add_argument("--functions", help="instead of the suites' functions above, e.g. 1,56")
    ap.add_argument("--all-dimensions", action="store_true",
                    help="build the suite with all of COCO's dimensions (for the instance search)")
    ap.add_argument("--no-indicator", action="store_true")
    args = ap.parse_args()
    out = {"source": "cocoex %s" % cocoex.__version__, "seed": args.seed, "suites": suites(args)}
    if not args.no_indicator:
        out["indicator"] = indicator(args)
    json.dump(out, args.out, separators=(",", ":"))


if __name__ == "__main__":
    main()
