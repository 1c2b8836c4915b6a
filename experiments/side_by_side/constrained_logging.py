"""How far optbench's COCO export of bbob-constrained runs is from cocoex's own logger.

cocoex 2.8.2's bbob logger writes, at every objective evaluation, the best so far of
max(f, fopt) - fopt + sum_i max(g_i, 0) over every evaluated point, feasible or not
(logger_bbob_evaluate in logger_bbob.c). optbench's runner keeps the improvements of that
value in the record (form.penalized_trace, form schema 2) and its export
(crates/report/src/coco/export.rs) writes the .dat/.tdat rows from it.

This script takes the results directory of an optbench run on bbob-constrained whose
every evaluated point was logged (the observe_jsonl example writes OUT.evaluations.jsonl
beside OUT), evaluates the same points, in the same order, with cocoex's observer
(constraints first, then the objective: cocoex's g-evaluations column then equals the
evaluations, as optbench counts them), and compares cocoex's files with optbench's
export:

- for each run and each of cocopp's 41 targets 10**arange(2, -6.2, -0.2), the evaluation
  at which each .dat first reaches it ((run, target) pairs: the runtimes cocopp computes);
- every .dat and .tdat row in the columns cocopp reads (evaluations, g-evaluations,
  best - fopt), as the printed strings; and the .info data lines.

Measure (random search, 1000 x d, all 54 functions in 2 and 5-D, instance 1; the
optbench run takes a few seconds in a dev build, cocoex about 15 s):

    cargo run --example observe_jsonl -- /tmp/cl \\
        experiments/side_by_side/constrained_logging.toml
    mkdir -p /tmp/scratch && cd /tmp/scratch && \\
        /path/to/cocoex-venv/bin/python $OLDPWD/experiments/side_by_side/constrained_logging.py /tmp/cl

Exits 1 if anything differs. tests/coco_export.rs runs it on a smaller run.

Measured (2026-12-22, cocoex 2.8.2): see experiments/side_by_side/RESULTS.md. Before the
penalised trace (the export wrote the best feasible value), the same points gave 108
problems, 4428 (run, target) pairs: 40 differ (40 reached earlier by cocoex's logger), in
14 problems.
"""

import collections
import glob
import json
import os
import re
import sys

import cocoex
import numpy as np

TARGETS = 10 ** np.arange(2, -6.2, -0.2)


def runs_of(out):
    """optbench's finished bbob-constrained runs, each with its points in order."""
    records = []
    with open(os.path.join(out, "results.jsonl")) as fh:
        for line in fh:
            r = json.loads(line)
            if r["problem"].startswith("bbob-constrained") and r["status"] == "ok":
                records.append(r)
    points = collections.defaultdict(list)
    with open(out.rstrip("/") + ".evaluations.jsonl") as fh:
        for line in fh:
            e = json.loads(line)
            points[(e["problem"], e["optimizer"], e["rep"])].append(e["x"])
    runs = []
    for r in records:
        p = r["problem_params"]
        xs = points[(r["problem"], r["optimizer"], r["rep"])]
        assert len(xs) == r["evaluations"], (r["problem"], len(xs), r["evaluations"])
        runs.append((p["function"], p["dim"], p["instance"], r["rep"], r["optimizer"], xs))
    # optbench's export orders a function and dimension's runs by instance, then repetition.
    return sorted(runs, key=lambda run: run[:5])


def observe(runs, optimizer):
    """cocoex's files (relative path -> text) for the runs of one optimiser."""
    observer = cocoex.Observer("bbob-constrained", "result_folder: constrained_logging")
    folder = observer.result_folder
    suite = cocoex.Suite("bbob-constrained", "", "")
    for function, dim, instance, _, name, xs in runs:
        if name != optimizer:
            continue
        problem = suite.get_problem_by_function_dimension_instance(function, dim, instance)
        problem.observe_with(observer)
        for x in xs:
            x = np.array(x, dtype=float)
            problem.constraint(x)
            problem(x)
        problem.free()
    observer = None
    files = {}
    for path in glob.glob(f"{folder}/**/*", recursive=True):
        if os.path.isfile(path) and path.endswith((".dat", ".tdat", ".info")):
            with open(path) as fh:
                files[os.path.relpath(path, folder)] = fh.read()
    return files


def export_folder(out, optimizer):
    """optbench's export folder of `optimizer` on bbob-constrained (its .info files name
    the suite, and their comment line starts with the optimiser's label)."""
    found = []
    for folder in glob.glob(os.path.join(out, "coco", "*")):
        infos = glob.glob(os.path.join(folder, "*.info"))
        if not infos:
            continue
        with open(infos[0]) as fh:
            lines = fh.read().splitlines()
        comment = lines[1] if len(lines) > 1 else ""
        if lines[0].startswith("suite = 'bbob-constrained'") and (
            comment == f"% {optimizer}" or comment.startswith(f"% {optimizer} ")
        ):
            found.append(folder)
    (folder,) = found
    return folder


def blocks(text, keep):
    """The runs of a .dat/.tdat text, each its rows' kept columns."""
    out = []
    for line in text.splitlines():
        if line.startswith("%"):
            out.append([])
        else:
            fields = line.split()
            out[-1].append(tuple(fields[i] for i in keep))
    return out


def first_hits(rows):
    """The evaluation at which a run's .dat rows first reach each target."""
    logged = [(int(r[0]), float(r[2])) for r in rows]
    return [next((e for e, v in logged if v <= t), None) for t in TARGETS]


def main():
    out = sys.argv[1]
    runs = runs_of(out)
    pairs = differ = earlier = nruns = 0
    rows = rows_differ = info_lines = info_differ = 0
    problems, differing = set(), set()
    for optimizer in sorted({run[4] for run in runs}):
        theirs = observe(runs, optimizer)
        ours_dir = export_folder(out, optimizer)
        for name, text in sorted(theirs.items()):
            with open(os.path.join(ours_dir, name)) as fh:
                mine = fh.read()
            if name.endswith(".info"):
                want = [l for l in text.splitlines() if l.startswith("data_f")]
                got = [l for l in mine.splitlines() if l.startswith("data_f")]
                info_lines += len(want)
                info_differ += sum(a != b for a, b in zip(want, got)) + abs(len(want) - len(got))
                continue
            want, got = blocks(text, (0, 1, 2)), blocks(mine, (0, 1, 2))
            assert len(want) == len(got), (name, len(want), len(got))
            function, dim = map(int, re.search(r"_f(\d+)_DIM(\d+)", name).groups())
            for a, b in zip(want, got):
                rows += len(a)
                bad = sum(x != y for x, y in zip(a, b)) + abs(len(a) - len(b))
                rows_differ += bad
                if name.endswith(".dat"):
                    problems.add((function, dim))
                    nruns += 1
                    for t, u in zip(first_hits(a), first_hits(b)):
                        pairs += 1
                        if t != u:
                            differ += 1
                            differing.add((function, dim))
                            earlier += t is not None and (u is None or t < u)
    print(
        f"{len(problems)} problems, {nruns} runs, {pairs} (run, target) pairs: {differ} differ "
        f"({earlier} reached earlier by cocoex's logger), in {len(differing)} problems; "
        f"{rows_differ} of {rows} .dat/.tdat rows differ in the columns cocopp reads; "
        f"{info_differ} of {info_lines} .info data lines differ"
    )
    if differ or rows_differ or info_differ or not pairs:
        sys.exit(1)


if __name__ == "__main__":
    main()
