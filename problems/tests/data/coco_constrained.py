"""cocoex 2.8.2 values of the bbob-constrained suite.

Writes JSON (to the file given, or stdout with "-"): per dimension the points (uniform in
the box, beyond it, far out, and points with a coordinate of 1e31, inf and NaN), and per
problem COCO's id, its number of constraints, its initial solution, its best parameter as
`Problem._best_parameter('print')` writes it (%.16f), the objective and every constraint
value at each point, at the initial solution and at the printed best parameter, and the
counters `evaluations` and `evaluations_constraints` after all those calls (each point
evaluated once by `p(x)` and once by `p.constraint(x)`). Every float is its 16 hex digits,
but the constraint values of a point are packed (see `packed`).

    pip install coco-experiment==2.8.2 numpy
    python coco_constrained.py coco_constrained.json               # the committed file
    python coco_constrained.py - --seed 7 --instances 3,15 --dimensions 3,20   # live test

The committed file keeps its size down: instances 1 and 2 up to 5-D, instance 1 from 10-D
on, fewer random points from 20-D on.
"""
import argparse
import base64

import cocoex
import numpy as np

from coco_suites import best_parameter, bits, write_json  # beside this file


def points(d, rng, k):
    lower, upper = -5.0 * np.ones(d), 5.0 * np.ones(d)
    out = list(rng.uniform(lower, upper, size=(k, d)))
    out += list(rng.uniform(lower - 2.0, upper + 2.0, size=(1, d)))
    if k > 1:  # far out: T_asy's powers grow large
        out += list(rng.uniform(-1e3, 1e3, size=(1, d)))
    for v in (1e31, -1e31, np.inf, np.nan):
        x = rng.uniform(lower, upper)
        x[d // 2] = v
        out.append(x)
    return [list(p) for p in out]


def packed(values):
    """The constraint values as one string: base64 of their little-endian bytes, or for
    several values all equal (all inf or all NaN) that one value's 16 hex digits."""
    v = np.asarray(values, dtype="<f8")
    if len(v) > 1 and len(set(v.view(np.uint64).tolist())) == 1:
        return bits(v[0])
    return base64.b64encode(v.tobytes()).decode()


def entry(p, pts):
    """Everything about problem `p` at the points `pts` (which p counts)."""
    x0 = list(p.initial_solution)
    xopt = best_parameter(p)
    at = pts + [x0, xopt]
    f = [bits(p(np.array(x))) for x in at]
    g = [packed(p.constraint(np.array(x))) for x in at]
    return {"id": p.id, "function": p.id_function, "dimension": p.dimension,
            "instance": p.id_instance, "constraints": p.number_of_constraints,
            "initial_solution": [bits(v) for v in x0], "xopt": [bits(v) for v in xopt],
            "f": f, "g": g,
            "evaluations": p.evaluations, "evaluations_constraints": p.evaluations_constraints}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--instances", help="instead of the committed file's choice, e.g. 3,15")
    ap.add_argument("--dimensions", default="2,3,5,10,20,40")
    args = ap.parse_args()
    out = {"source": "cocoex %s Suite bbob-constrained" % cocoex.__version__,
           "seed": args.seed, "points": {}, "problems": []}
    rng = np.random.default_rng(args.seed)
    for d in [int(v) for v in args.dimensions.split(",")]:
        instances = args.instances or ("1,2" if d <= 5 else "1")
        pts = points(d, rng, 2 if d <= 10 else 1)
        out["points"][str(d)] = [[bits(v) for v in x] for x in pts]
        suite = cocoex.Suite("bbob-constrained", "instances: " + instances, "dimensions: %d" % d)
        for p in suite:
            out["problems"].append(entry(p, pts))
    write_json(out, args.out)


if __name__ == "__main__":
    main()
