"""SciPy's differential_evolution with NonlinearConstraint on cocoex's bbob-constrained
problems: the feasible fraction that DE's feasibility rules are measured against.

Run (a venv with `pip install coco-experiment==2.8.2 scipy "numpy<2.4"`):

    python optimizers/tests/reference/scipy_de_constrained.py --dim 10 \
        --functions 1-54 --instances 1-15 --evals-per-dim 1000

The budget is the number of points evaluated, as optbench counts it (each point's
objective and constraints are one evaluation): every point SciPy asks a constraint value
of counts once (SciPy evaluates the objective of feasible points only, and it is never
asked of a point whose constraints were not), and the run stops at the budget. Settings
are SciPy's defaults (best1bin, popsize 15, mutation (0.5, 1), recombination 0.7, Latin
hypercube, immediate updating) without polishing and without the convergence test
(tol = 0, atol = 0), as optbench's `de`; seed = instance.

Printed per run (tab-separated): function, instance, evaluations, first feasible
evaluation (or -), share of evaluated points that were feasible; then the summary:
  runs with a feasible point / runs  (the "feasible fraction" of runs), and
  feasible points / evaluated points (the share of evaluated points feasible).
"""

import argparse
import sys

import cocoex
import numpy as np
from scipy.optimize import NonlinearConstraint, differential_evolution


def span(text):
    """`1-54` or `1,3,5-7` to a list of integers."""
    out = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        out.extend(range(int(lo), int(hi or lo) + 1))
    return out


class Budget(Exception):
    pass


class Counted:
    """The constraint function SciPy calls once per point: counts points and feasible
    points, remembers the first feasible one, and ends the run at the budget."""

    def __init__(self, problem, budget):
        self.problem, self.budget = problem, budget
        self.points = 0
        self.feasible = 0
        self.first = None

    def __call__(self, x):
        if self.points >= self.budget:
            raise Budget()
        self.points += 1
        g = np.asarray(self.problem.constraint(x), dtype=float)
        if np.all(g <= 0.0):
            self.feasible += 1
            if self.first is None:
                self.first = self.points
        return g


def run(problem, budget, seed):
    counted = Counted(problem, budget)
    k = problem.number_of_constraints
    constraint = NonlinearConstraint(counted, -np.inf, np.zeros(k))
    bounds = list(zip(problem.lower_bounds, problem.upper_bounds))
    try:
        differential_evolution(
            problem,
            bounds,
            constraints=constraint,
            maxiter=10**9,
            tol=0.0,
            atol=0.0,
            polish=False,
            seed=seed,
        )
    except Budget:
        pass
    return counted


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dim", type=int, default=10)
    ap.add_argument("--functions", default="1-54")
    ap.add_argument("--instances", default="1-15")
    ap.add_argument("--evals-per-dim", type=int, default=1000)
    a = ap.parse_args()
    suite = cocoex.Suite(
        "bbob-constrained",
        "",
        f"dimensions:{a.dim} function_indices:{a.functions} "
        f"instance_indices:{a.instances}",
    )
    functions, instances = set(span(a.functions)), set(span(a.instances))
    budget = a.evals_per_dim * a.dim
    runs = found = points = feasible = 0
    for problem in suite:
        if problem.id_function not in functions or problem.id_instance not in instances:
            continue
        c = run(problem, budget, problem.id_instance)
        runs += 1
        found += c.first is not None
        points += c.points
        feasible += c.feasible
        print(
            f"f{problem.id_function}\ti{problem.id_instance}\t{c.points}\t"
            f"{c.first if c.first is not None else '-'}\t{c.feasible / max(c.points, 1):.4f}",
            flush=True,
        )
    print(f"runs with a feasible point: {found}/{runs} = {found / max(runs, 1):.4f}")
    print(
        f"feasible points: {feasible}/{points} = {feasible / max(points, 1):.4f}",
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
