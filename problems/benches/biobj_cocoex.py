"""cocoex 2.8.2's own biobj observer on the points of `benches/biobj.rs` (bbob-biobj f1
10-D instance 1, 10^5 points uniform in [-5, 5]^10), per evaluation.

    OPTBENCH_BIOBJ_POINTS=/tmp/biobj_points.bin cargo bench -p optbench-problems --bench biobj
    python problems/benches/biobj_cocoex.py /tmp/biobj_points.bin

Times the evaluations without an observer, with the observer as COCO's examples use it
(log_nondominated: all, the default: every new non-dominated point written to .adat) and
with log_nondominated: none (archive and indicator only); prints the per-evaluation costs
in CPU time of the thread (`time.thread_time`, the least of three runs: the machine may be
loaded),
the observer's share (observed - unobserved) and the final indicator value from the .info
file (to check the points are the bench's).
"""
import glob
import sys
import tempfile
import time

import cocoex
import numpy as np

cocoex.log_level("warning")


def run(xs, options):
    suite = cocoex.Suite("bbob-biobj", "instances: 1", "dimensions: 10 function_indices: 1")
    p = suite[0]
    obs = None
    if options is not None:
        obs = cocoex.Observer("bbob-biobj", options)
        p.observe_with(obs)
    t = time.thread_time()
    for x in xs:
        p(x)
    seconds = time.thread_time() - t
    p.free()
    return seconds / len(xs)


def main():
    xs = np.fromfile(sys.argv[1], dtype="<f8").reshape(-1, 10)
    with tempfile.TemporaryDirectory() as tmp:
        bare = min(run(xs, None) for _ in range(3))
        res = {}
        for mode in ("all", "none"):
            best = None
            for k in range(3):
                opts = "outer_folder: %s result_folder: %s%d log_nondominated: %s" % (tmp, mode, k, mode)
                s = run(xs, opts)
                best = s if best is None else min(best, s)
            res[mode] = best
        (path,) = glob.glob(tmp + "/none0/*_hyp.info")
        info = open(path).read().strip().split(",")[-1]
    print("points: %d; cocoex per evaluation: unobserved %.3f us" % (len(xs), bare * 1e6))
    for mode, s in res.items():
        print("  observer log_nondominated=%s: %.3f us (observer's share %.3f us)"
              % (mode, s * 1e6, (s - bare) * 1e6))
    print("final instance:evaluations|indicator in .info: %s" % info)


if __name__ == "__main__":
    main()
