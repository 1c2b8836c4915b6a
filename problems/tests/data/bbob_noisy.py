"""cocoex 2.8.2 values of the suite bbob-noisy (f101-f130): noisy and noise-free.

Writes JSON (to the file given, or stdout with "-"):
- `draws`: the first uniform and normal noise draws after `coco_reset_seeds()` (what a
  fresh `cocoex.Suite` starts from), from cocoex's own `coco_sample_uniform_noise` and
  `coco_sample_gaussian_noise`;
- `points[d]`: 4 points uniform in [-5, 5]^d and 2 in [-7, 7]^d (beyond the box);
- per problem: COCO's id and name, its best value, and at the points, evaluated in order
  from a fresh noise state (`coco_reset_seeds()`), the noisy value `coco_evaluate_function`
  gives and the noise-free value it keeps (`last_noise_free_values`, what cocoex's logger
  records, `logger_bbob.c`);
- `sequences`: for a few problems, one fresh state and many evaluations, some at the same
  point, with NaN and infinite points among them (cocoex draws no noise for those).
Every float is its 16 hex digits.

    pip install coco-experiment==2.8.2 numpy
    python bbob_noisy.py bbob_noisy.json             # the committed file (seed 0)
    python bbob_noisy.py - --seed 7 --instances 3,15 --dimensions 3,40   # the live test's

cocoex's Python API shows neither the noise-free value nor the best value of a suite
problem, so this reads them through ctypes from the loaded C library: the problem struct's
`last_noise_free_values` (offset 96 on x86_64, `coco_internal.h`) and
`coco_problem_get_best_value`. The noisy values are checked against `cocoex.Problem`'s.
"""
import argparse
import ctypes
import glob
import os

import cocoex
import numpy as np

from coco_suites import bits, write_json  # beside this file

NOISE_FREE_OFFSET = 96  # struct coco_problem_s: 5 pointers, 3 size_t, 2 pointers, size_t, int (padded)


def library():
    path = glob.glob(os.path.join(os.path.dirname(cocoex.__file__), "interface*.so"))[0]
    lib = ctypes.CDLL(path)
    vp, dp = ctypes.c_void_p, ctypes.POINTER(ctypes.c_double)
    lib.coco_suite.restype = vp
    lib.coco_suite.argtypes = [ctypes.c_char_p] * 3
    lib.coco_suite_get_problem_by_function_dimension_instance.restype = vp
    lib.coco_suite_get_problem_by_function_dimension_instance.argtypes = [vp, ctypes.c_size_t,
                                                                          ctypes.c_size_t, ctypes.c_size_t]
    lib.coco_evaluate_function.argtypes = [vp, dp, dp]
    lib.coco_problem_get_best_value.restype = ctypes.c_double
    lib.coco_problem_get_best_value.argtypes = [vp]
    lib.coco_problem_get_id.restype = ctypes.c_char_p
    lib.coco_problem_get_id.argtypes = [vp]
    lib.coco_problem_get_name.restype = ctypes.c_char_p
    lib.coco_problem_get_name.argtypes = [vp]
    lib.coco_problem_free.argtypes = [vp]
    lib.coco_suite_free.argtypes = [vp]
    lib.coco_sample_uniform_noise.restype = ctypes.c_double
    lib.coco_sample_gaussian_noise.restype = ctypes.c_double
    return lib


class Evaluator:
    """One bbob-noisy problem in C: its noisy and noise-free values."""

    def __init__(self, lib, suite, f, d, i):
        self.lib, self.d = lib, d
        self.p = lib.coco_suite_get_problem_by_function_dimension_instance(suite, f, d, i)
        assert self.p
        self.y = (ctypes.c_double * 1)(np.nan)
        self.free = ctypes.cast(ctypes.c_void_p.from_address(self.p + NOISE_FREE_OFFSET).value,
                                ctypes.POINTER(ctypes.c_double))

    def __call__(self, x):
        xs = (ctypes.c_double * self.d)(*x)
        self.free[0] = np.nan  # not evaluated: cocoex leaves it unchanged
        self.lib.coco_evaluate_function(self.p, xs, self.y)
        return self.y[0], self.free[0]

    def close(self):
        self.lib.coco_problem_free(self.p)


def points(d, rng):
    return [list(x) for x in rng.uniform(-5, 5, size=(4, d))] + \
        [list(x) for x in rng.uniform(-7, 7, size=(2, d))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--instances", default="1,2")
    ap.add_argument("--dimensions", default="2,3,5,10,20,40")
    args = ap.parse_args()
    lib = library()
    dims = [int(d) for d in args.dimensions.split(",")]
    instances = [int(i) for i in args.instances.split(",")]
    rng = np.random.default_rng(args.seed)
    out = {"source": "cocoex %s Suite bbob-noisy" % cocoex.__version__, "seed": args.seed}

    lib.coco_reset_seeds()
    out["draws"] = {"uniform": [bits(lib.coco_sample_uniform_noise()) for _ in range(200)],
                    "gaussian": [bits(lib.coco_sample_gaussian_noise()) for _ in range(200)]}

    suite = lib.coco_suite(b"bbob-noisy", ("instances: " + args.instances).encode(),
                           ("dimensions: " + args.dimensions).encode())
    pts = {d: points(d, rng) for d in dims}
    out["points"] = {str(d): [[bits(v) for v in x] for x in pts[d]] for d in dims}
    out["problems"] = []
    checked = 0
    for d in dims:
        for f in range(101, 131):
            for i in instances:
                e = Evaluator(lib, suite, f, d, i)
                lib.coco_reset_seeds()
                values = [e(x) for x in pts[d]]
                out["problems"].append({
                    "id": lib.coco_problem_get_id(e.p).decode(),
                    "name": lib.coco_problem_get_name(e.p).decode(),
                    "function": f, "dimension": d, "instance": i,
                    "fopt": bits(lib.coco_problem_get_best_value(e.p)),
                    "noisy": [bits(v[0]) for v in values], "free": [bits(v[1]) for v in values]})
                e.close()
                if i == instances[0] and f % 7 == 0:
                    # The same values through cocoex's Python API, from a fresh Suite.
                    s = cocoex.Suite("bbob-noisy", "instances: " + args.instances,
                                     "dimensions: " + args.dimensions)
                    p = s.get_problem_by_function_dimension_instance(f, d, i)
                    api = [p(np.array(x)) for x in pts[d]]
                    assert [bits(v) for v in api] == out["problems"][-1]["noisy"], (f, d, i)
                    p.free()
                    checked += 1
    assert checked > 0

    out["sequences"] = []
    for k, f in enumerate([101, 109, 115, 124, 130]):
        d, i = dims[(k + 2) % len(dims)], instances[k % len(instances)]
        e = Evaluator(lib, suite, f, d, i)
        x = rng.uniform(-5, 5, size=d)
        xs = []
        for k in range(40):
            if k % 10 == 3:
                x = rng.uniform(-6, 6, size=d)  # move on now and then, sometimes beyond the box
            y = list(x)
            if k == 17:
                y[d - 1] = np.nan
            if k == 23:
                y[0] = -np.inf
            xs.append(y)
        lib.coco_reset_seeds()
        values = [e(x) for x in xs]
        out["sequences"].append({
            "function": f, "dimension": d, "instance": i,
            "x": [[bits(v) for v in x] for x in xs],
            "noisy": [bits(v[0]) for v in values], "free": [bits(v[1]) for v in values]})
        e.close()
    lib.coco_suite_free(suite)
    write_json(out, args.out)


if __name__ == "__main__":
    main()
