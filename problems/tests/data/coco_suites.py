"""cocoex 2.8.2 values of the suites bbob-boxed, bbob-largescale and bbob-mixint.

Writes JSON (to the file given, or stdout with "-"): per suite, the points of each dimension
(uniform in the box, beyond it, and on its edges or, for mixint, at half-integers) and per
problem COCO's id, its bounds, its best parameter as `Problem._best_parameter('print')`
writes it (%.16f, up to 40-D; in 17 significant digits, exact for |x| >= 1), f there, and
the values at every point. Every float is its 16 hex digits.

    pip install coco-experiment==2.8.2 numpy
    python coco_suites.py coco_suites.json             # the committed file (seed 0)
    python coco_suites.py - --seed 7 --instances 3,15  # what the live test asks for

cocoex has no best value for these suites (BareProblem knows only "bbob"); the tests take
f at the printed best parameter instead.
"""
import argparse
import json
import os
import sys
import tempfile

import cocoex
import numpy as np

SUITES = {
    "bbob-boxed": [2, 5, 10, 20],
    "bbob-largescale": [20, 80, 160, 640],
    "bbob-mixint": [5, 10, 20, 40, 80, 160],
}
FUNCTIONS = list(range(1, 25))


def bits(v):
    return np.float64(v).view(np.uint64).item().to_bytes(8, "big").hex()


def points(name, lower, upper, rng):
    d = len(lower)
    k = 3 if d <= 160 else 1  # fewer points in 320-D and 640-D, to keep the file small
    inside = rng.uniform(lower, upper, size=(k, d))
    beyond = rng.uniform(lower - 2.0, upper + 2.0, size=(min(k, 2), d))
    edges = []
    if name == "bbob-boxed":
        e = rng.uniform(lower, upper, size=(3, d))
        e[0, 0] = upper[0]  # on the box: evaluated
        e[1, d - 1] = lower[d - 1]
        e[2, 0] = np.nextafter(upper[0], np.inf)  # just outside: inf
        edges = list(e)
    elif name == "bbob-mixint":
        # Half-integers round up (floor(x + 0.5)); beyond the range, clamped.
        e = np.floor(rng.uniform(lower, upper + 1.0, size=(2, d))) + 0.5
        e[:, -(d // 5):] = rng.uniform(-5, 5, size=(2, d // 5))
        edges = list(e)
    return [list(p) for p in inside] + [list(p) for p in beyond] + [list(p) for p in edges]


def best_parameter(p):
    """COCO's best parameter as cocoex prints it (in a scratch directory)."""
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        try:
            p._best_parameter("print")
            with open("._bbob_problem_best_parameter.txt") as fh:
                return [float(t) for t in fh.read().split()]
        finally:
            os.chdir(here)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--instances", default="1,2")
    ap.add_argument("--suites", default=",".join(SUITES))
    ap.add_argument("--dimensions", help="instead of the suites' lists above, e.g. 40,320")
    args = ap.parse_args()
    out = {"source": "cocoex %s Suite" % cocoex.__version__, "seed": args.seed, "suites": {}}
    for name in args.suites.split(","):
        dims = [int(d) for d in args.dimensions.split(",")] if args.dimensions else SUITES[name]
        rng = np.random.default_rng(args.seed)
        suite = cocoex.Suite(name, "instances: " + args.instances,
                             "dimensions: " + ",".join(map(str, dims)))
        entry = {"points": {}, "problems": []}
        pts = {}
        for p in suite:
            d = p.dimension
            if d not in pts:
                pts[d] = points(name, p.lower_bounds, p.upper_bounds, rng)
                entry["points"][str(d)] = {
                    "lower": [bits(v) for v in p.lower_bounds], "upper": [bits(v) for v in p.upper_bounds],
                    "integer_variables": p.number_of_integer_variables,
                    "x": [[bits(v) for v in x] for x in pts[d]]}
            values = [bits(p(np.array(x))) for x in pts[d]]
            xopt = best_parameter(p)
            e = {"id": p.id, "function": p.id_function, "dimension": d, "instance": p.id_instance,
                 "f_xopt": bits(p(np.array(xopt))), "f": values}
            if d <= 40:  # the best parameter itself only where it is small
                e["xopt"] = [bits(v) for v in xopt]
            entry["problems"].append(e)
        out["suites"][name] = entry
    write_json(out, args.out)


def write_json(out, path):
    """`out` as compact JSON into the file `path`, or to stdout for "-"."""
    text = json.dumps(out, separators=(",", ":"))
    if path == "-":
        sys.stdout.write(text)
    else:
        with open(path, "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main()
