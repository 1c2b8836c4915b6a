"""pycma through optbench's adapter against pycma's own ask/tell loop, side by side.

For the 10-D sphere, ellipsoid and Rosenbrock (optbench's built-in functions, instance 1:
shifted by a seeded point) and 15 repetitions, it runs ``optbench run`` with the pycma
adapter, then, for every run, pycma's own ask/tell loop with the effective configuration
that run's record reports (options, popsize, sigma0, x0, seed) on the same function,
written here in Python and checked bit for bit against ``optbench eval`` first. It prints
the median number of evaluations to reach f* + 1e-8 both ways and their ratio.

Usage (from the repository, with a release build and .venv/plugins from .ci/run):

    .venv/plugins/bin/python examples/plugins/pycma_side_by_side.py [target/release/optbench]

The adapter maps the box to the unit cube (its default ``map = "unit"``), so the
reference loop optimises the same function on the unit cube: ``x = lower + width * u``,
clipped to the box, exactly what the adapter hands optbench.
"""

import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import cma

REPO = Path(__file__).resolve().parents[2]
BIN = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "target/release/optbench")
PYTHON = sys.executable
FUNCTIONS = ["sphere", "ellipsoid", "rosenbrock"]
DIM, REPS, BUDGET, PRECISION = 10, 15, 20000, 1e-8


def eval_json(label, x):
    out = subprocess.run(
        [BIN, "eval", label, "--json", "--at", ",".join(repr(v) for v in x)],
        check=True, capture_output=True, text=True,
    )
    return json.loads(out.stdout)


def formula(name, dim):
    """The textbook formula as optbench computes it (left-to-right sums)."""
    if name == "sphere":
        return (lambda z: sum(v * v for v in z)), [0.0] * dim
    if name == "ellipsoid":
        w = [10.0 ** (6.0 * j / (dim - 1)) for j in range(dim)]
        return (lambda z: sum(wj * v * v for wj, v in zip(w, z))), [0.0] * dim

    def rosenbrock(z):
        s = 0.0
        for p, v in zip(z, z[1:]):
            a, b = v - p * p, 1.0 - p
            s += 100.0 * (a * a) + b * b
        return s

    return rosenbrock, [1.0] * dim


def objective(name, label):
    """f(x) of instance 1, with the shift from ``optbench eval``; checked against it."""
    info = eval_json(label, [0.0] * DIM)
    shift, fstar = info["optimum_location"], info["optimum"]
    f, origin = formula(name, DIM)

    def value(x):
        return f([o + (xi - s) for xi, s, o in zip(x, shift, origin)])

    for probe in ([0.0] * DIM, [0.5 * (k % 3) - 0.3 for k in range(DIM)], shift):
        got = eval_json(label, probe)["f"]
        assert value(probe) == got, (label, probe, value(probe), got)
    return value, fstar


def reference(value, fstar, record, lower, upper):
    """pycma's own loop with the record's configuration: evaluations to f* + 1e-8."""
    config = record["plugin"]["config"]
    opts = {"bounds": [0, 1], "seed": config["seed"], "verbose": -9, "popsize": config["popsize"]}
    es = cma.CMAEvolutionStrategy(config["x0"], config["sigma0"], opts)
    widths = [hi - lo for lo, hi in zip(lower, upper)]
    evaluations = 0
    while not es.stop() and evaluations < BUDGET:
        X = es.ask()
        F = []
        for u in X:
            x = [min(max(lo + w * v, lo), hi) for lo, w, v, hi in zip(lower, widths, u, upper)]
            F.append(value(x))
            evaluations += 1
            if F[-1] <= fstar + PRECISION:
                return evaluations
            if evaluations >= BUDGET:
                return None
        es.tell(X, F)
    return None


def through_optbench(record):
    """Evaluations at which the record's best-so-far first reached f* + 1e-8."""
    target = record["optimum"] + PRECISION
    return next((t["eval"] for t in record["trace"] if t["best"] <= target), None)


def median(xs):
    """Median with failures (None) as +inf."""
    return statistics.median(float("inf") if x is None else x for x in xs)


def main():
    out = Path(tempfile.mkdtemp(prefix="pycma-side-by-side-"))
    problems = "".join(
        '[[problems]]\nid = "%s"\ndim = %d\ninstance = 1\n' % (f, DIM) for f in FUNCTIONS
    )
    (out / "exp.toml").write_text(
        'name = "pycma"\nseed = 2026\nrepetitions = %d\nout = "out"\n[budget]\nevaluations = %d\n'
        '%s[[optimizers]]\nid = "py-cma"\n[plugins.py-cma]\nkind = "optimizer"\nreuse = true\n'
        'command = [%s, "-m", "optbench_plugin.adapters.cma"]\n'
        % (REPS, BUDGET, problems, json.dumps(PYTHON))
    )
    subprocess.run([BIN, "run", str(out / "exp.toml"), "--quiet"], check=True)
    records = [json.loads(l) for l in (out / "out/results.jsonl").read_text().splitlines()]
    print("| function (10-D, instance 1) | median evals via optbench | median evals, pycma's own loop | ratio | runs equal |")
    print("|---|---|---|---|---|")
    for name in FUNCTIONS:
        runs = [r for r in records if r["problem"].startswith(name)]
        label = runs[0]["problem"]
        value, fstar = objective(name, label)
        info = eval_json(label, [0.0] * DIM)
        lower, upper = info["lower"], info["upper"]
        ours = [through_optbench(r) for r in runs]
        theirs = [reference(value, fstar, r, lower, upper) for r in runs]
        m1, m2 = median(ours), median(theirs)
        same = sum(a == b for a, b in zip(ours, theirs))
        print("| %s | %s | %s | %.3f | %d of %d |" % (name, m1, m2, m1 / m2, same, len(runs)))


if __name__ == "__main__":
    main()
