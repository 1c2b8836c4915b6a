"""optbench's NSGA-II against pymoo's, side by side (experiments/side_by_side/pymoo_nsga2/README.md):
final hypervolume gap per function and dimension compared by the two-sided Wilcoxon
rank-sum test (normal approximation with the tie correction), Holm-corrected over the
problems, and the time per evaluation of each framework.

    python compare.py RESULTS_DIR/results.jsonl pymoo.json
"""

import json
import math
import sys
from collections import defaultdict
from statistics import median


def ranksum(a, b):
    """Two-sided p of the rank-sum test (normal approximation, ties corrected) and the
    probability that a value of `a` is below one of `b` (ties count half)."""
    values = sorted([(v, 0) for v in a] + [(v, 1) for v in b])
    n = len(values)
    ranks = [0.0] * n
    i, ties = 0, 0.0
    while i < n:
        j = i
        while j + 1 < n and values[j + 1][0] == values[i][0]:
            j += 1
        for k in range(i, j + 1):
            ranks[k] = (i + j) / 2 + 1
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    n1, n2 = len(a), len(b)
    r1 = sum(r for r, (_, g) in zip(ranks, values) if g == 0)
    u1 = r1 - n1 * (n1 + 1) / 2
    mu = n1 * n2 / 2
    var = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)))
    z = 0.0 if var == 0 else (u1 - mu) / math.sqrt(var)
    p = math.erfc(abs(z) / math.sqrt(2))
    return p, 1 - u1 / (n1 * n2)


def holm(ps):
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    out, running = [0.0] * len(ps), 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - k) * ps[i]))
        out[i] = running
    return out


def main():
    ours = defaultdict(list)
    for line in open(sys.argv[1]):
        r = json.loads(line)
        if r.get("status") != "ok":
            raise SystemExit(f"a failed run: {r.get('problem')} {r.get('message')}")
        p = r["problem_params"]
        ours[(p["function"], p["dim"])].append((r["best_f"], r["seconds"], r["evaluations"]))
    theirs = defaultdict(list)
    for r in json.load(open(sys.argv[2]))["runs"]:
        theirs[(r["function"], r["dim"])].append((r["gap"], r["seconds"], r["evaluations"]))
    keys = sorted(set(ours) & set(theirs), key=lambda k: (k[1], k[0]))
    tests = [ranksum([g for g, _, _ in ours[k]], [g for g, _, _ in theirs[k]]) for k in keys]
    adjusted = holm([p for p, _ in tests])
    print("| problem | runs | optbench median gap | pymoo median gap | P(optbench < pymoo) | p (Holm) | verdict | optbench us/eval | pymoo us/eval | ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    total = [0.0, 0, 0.0, 0]
    for k, (p, a12), ph in zip(keys, tests, adjusted):
        o, t = ours[k], theirs[k]
        mo, mt = median(g for g, _, _ in o), median(g for g, _, _ in t)
        uo = sum(s for _, s, _ in o) / sum(e for _, _, e in o) * 1e6
        ut = sum(s for _, s, _ in t) / sum(e for _, _, e in t) * 1e6
        total[0] += sum(s for _, s, _ in o); total[1] += sum(e for _, _, e in o)
        total[2] += sum(s for _, s, _ in t); total[3] += sum(e for _, _, e in t)
        verdict = "equal" if ph >= 0.05 else ("optbench better" if mo < mt else "optbench WORSE")
        print(f"| f{k[0]} {k[1]}-D | {len(o)}/{len(t)} | {mo:.4e} | {mt:.4e} | {a12:.2f} | {ph:.3g} | {verdict} | {uo:.2f} | {ut:.2f} | {ut / uo:.0f}x |")
    uo, ut = total[0] / total[1] * 1e6, total[2] / total[3] * 1e6
    print(f"\nall: optbench {uo:.2f} us/eval, pymoo {ut:.2f} us/eval, ratio {ut / uo:.0f}x")


if __name__ == "__main__":
    main()
