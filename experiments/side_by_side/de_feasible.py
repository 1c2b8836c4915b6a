"""The feasible fraction of an optbench results directory of experiments/side_by_side/
de_constrained.toml, as optimizers/tests/reference/scipy_de_constrained.py prints SciPy's:
runs with a feasible point (records whose form.first_feasible is set) over runs, and the
median first feasible evaluation.

    python3 de_feasible.py RESULTS_DIR/results.jsonl
"""

import json
import statistics
import sys

records = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
bad = [r for r in records if r.get("status") != "ok"]
if bad:
    raise SystemExit(f"{len(bad)} failed runs, the first: {bad[0].get('problem')} {bad[0].get('message')}")
firsts = [(r.get("form") or {}).get("first_feasible") for r in records]
found = [f for f in firsts if f is not None]
for r, f in sorted(zip(records, firsts), key=lambda t: (t[0]["problem_params"]["function"], t[0]["problem_params"]["instance"])):
    p = r["problem_params"]
    print(f"f{p['function']}\ti{p['instance']}\t{r['evaluations']}\t{f if f is not None else '-'}")
print(f"runs with a feasible point: {len(found)}/{len(records)} = {len(found) / max(len(records), 1):.4f}")
if found:
    print(f"median first feasible evaluation: {statistics.median(found):g}")
