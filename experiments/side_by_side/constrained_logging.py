"""How far optbench's COCO export of bbob-constrained runs is from cocoex's own logger.

optbench's export (crates/report/src/coco/export.rs) writes the best *feasible* value
minus fopt, the one a record keeps; cocoex 2.8.2's bbob logger writes the best so far of
max(f, fopt) - fopt + sum_i max(g_i, 0) over every evaluated point, feasible or not.
This script observes random search (uniform points in the box, 1000 x d of them) with
cocoex's logger on every function of bbob-constrained in 2 and 5-D, instance 1, and
compares, for each of cocopp's 41 targets 10**arange(2, -6.2, -0.2), the evaluation at
which the logger's `.dat` first reaches it with the one at which the best feasible value
of the same points does.

Run from a scratch directory, where cocoex writes exdata/constrained_logging/ (about
10 s here):

    python3 -m venv /tmp/cocoex && /tmp/cocoex/bin/pip install coco-experiment==2.8.2 numpy
    S=$PWD/experiments/side_by_side/constrained_logging.py
    mkdir -p /tmp/scratch && cd /tmp/scratch && /tmp/cocoex/bin/python $S

Measured (2026-12-22): 108 problems, 4428 (problem, target) pairs: 40 differ (40 reached
earlier by cocoex's logger), in 14 problems.
"""

import glob
import re

import cocoex
import numpy as np

TARGETS = 10 ** np.arange(2, -6.2, -0.2)


def main():
    suite = cocoex.Suite("bbob-constrained", "", "dimensions:2,5 instance_indices:1")
    observer = cocoex.Observer("bbob-constrained", "result_folder: constrained_logging")
    rng = np.random.default_rng(1)
    points = {}
    for problem in suite:
        d = problem.dimension
        problem.observe_with(observer)
        f, violation = [], []
        for x in rng.uniform(problem.lower_bounds, problem.upper_bounds, (1000 * d, d)):
            # Constraints first: cocoex's g-evaluations column then equals the evaluations.
            violation.append(np.maximum(problem.constraint(x), 0).sum())
            f.append(problem(x))
        points[(problem.id_function, d)] = (np.array(f), np.array(violation))
        problem.free()
    pairs = differ = earlier = 0
    problems = set()
    for (function, d), (f, violation) in points.items():
        (path,) = glob.glob(f"{observer.result_folder}/data_f{function}/bbobexp_f{function}_DIM{d}.dat")
        text = open(path).read()
        fopt = float(re.search(r"Fopt \(([^)]*)\)", text).group(1))
        rows = [line.split() for line in text.splitlines() if not line.startswith("%")]
        logged = [(int(r[0]), float(r[2])) for r in rows]
        feasible = np.minimum.accumulate(np.where(violation == 0, f - fopt, np.inf))
        for target in TARGETS:
            theirs = next((e for e, v in logged if v <= target), None)
            ours = int(np.argmax(feasible <= target)) + 1 if (feasible <= target).any() else None
            pairs += 1
            if theirs != ours:
                differ += 1
                problems.add((function, d))
                earlier += theirs is not None and (ours is None or theirs < ours)
    print(
        f"{len(points)} problems, {pairs} (problem, target) pairs: {differ} differ "
        f"({earlier} reached earlier by cocoex's logger), in {len(problems)} problems"
    )


if __name__ == "__main__":
    main()
