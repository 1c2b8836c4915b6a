"""Check a plugin as ``optbench plugin check`` would: ``python -m optbench_plugin.selftest``.

Usage::

    python -m optbench_plugin.selftest [MODULE] [--param KEY=VALUE]... [--dim D]
                                       [--budget N] [--fds optbench|inherited]
    python -m optbench_plugin.selftest [options] -- COMMAND ARGS...

MODULE is a module run with ``python -m`` (default ``random_search``; a name
without a dot is looked up in ``optbench_plugin.adapters``, then
``optbench_plugin.problems``); after ``--`` any command is run instead. The
plugin is started as optbench starts it: its own process group, the request
pipe on descriptor 3 and the reply pipe on 4 (``--fds inherited`` keeps the
pipes' own descriptor numbers and names them in ``OPTBENCH_PROTOCOL_IN/OUT``),
stdout and stderr to a log and the determinism variables of protocol
section 7 set.

An optimiser runs three times in one process (seed S, S again, seed T) and
once with S in a fresh process; a problem is defined and evaluated the same
way. The checks: same seed same trace (points bit for bit), another seed
other points, points with ``dim`` finite coordinates within the box and
unique ids, reused process equals fresh process, exit status 0 once the
request pipe is closed. Prints a verdict; exits 0 if every check passed.
"""

import argparse
import importlib.util
import json
import math
import os
import random
import select
import signal
import subprocess
import sys
import tempfile
import time

from .channel import IN_VAR, OUT_VAR, encode

STARTUP_DEADLINE = 60.0
MESSAGE_DEADLINE = 60.0
STOP_DEADLINE = 5.0
SEEDS = (11400714819323198485, 2654435769)
DETERMINISM_ENV = {
    "PYTHONHASHSEED": "0",
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
}


class CheckFailed(Exception):
    """A plugin broke the protocol or a check."""


def fold32(seed):
    """The protocol's ``seed32``: ``(seed ^ (seed >> 32)) & 0xffffffff``, 1 instead of 0."""
    return ((seed ^ (seed >> 32)) & 0xFFFFFFFF) or 1


def _package_root():
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Child:
    """A plugin process with the protocol pipes, driven by request/reply."""

    def __init__(self, command, fds="optbench"):
        self.log = tempfile.TemporaryFile()
        req_r, self._req_w = os.pipe()
        self._rep_r, rep_w = os.pipe()
        env = dict(os.environ, **DETERMINISM_ENV)
        env["PYTHONPATH"] = os.pathsep.join(
            p for p in (_package_root(), os.environ.get("PYTHONPATH")) if p
        )
        common = dict(env=env, stdin=subprocess.DEVNULL, stdout=self.log, stderr=self.log)
        if fds == "optbench":
            env[IN_VAR], env[OUT_VAR] = "3", "4"

            def remap():
                """In the child: a new process group, the pipes on descriptors 3 and 4."""
                import fcntl

                os.setpgid(0, 0)
                high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (req_r, rep_w)]
                for target, fd in zip((3, 4), high):
                    os.dup2(fd, target)
                    os.close(fd)

            # close_fds=False keeps 3 and 4; the parent's own descriptors are
            # not inheritable (PEP 446), so nothing else passes.
            self.proc = subprocess.Popen(command, close_fds=False, preexec_fn=remap, **common)
        else:
            env[IN_VAR], env[OUT_VAR] = str(req_r), str(rep_w)
            self.proc = subprocess.Popen(
                command, pass_fds=(req_r, rep_w), start_new_session=True, **common
            )
        os.close(req_r)
        os.close(rep_w)
        self._buffer = b""
        self.status = None
        self.seconds = 0.0
        self.messages = 0

    def request(self, message, deadline=MESSAGE_DEADLINE):
        """Send ``message``; return the reply (a dict), or raise CheckFailed."""
        began = time.monotonic()
        data = encode(message)
        try:
            while data:
                data = data[os.write(self._req_w, data):]
        except BrokenPipeError:
            raise CheckFailed("%s: the plugin closed its request pipe" % message["type"]) from None
        line = self._read_line(began + deadline, message["type"])
        self.seconds += time.monotonic() - began
        self.messages += 1
        try:
            reply = json.loads(line)
        except ValueError:
            raise CheckFailed("%s: the reply is not JSON: %r" % (message["type"], line[:200])) from None
        if not isinstance(reply, dict):
            raise CheckFailed("%s: the reply is not an object: %r" % (message["type"], reply))
        return reply

    def _read_line(self, until, what):
        while b"\n" not in self._buffer:
            left = until - time.monotonic()
            if left <= 0 or not select.select([self._rep_r], [], [], left)[0]:
                raise CheckFailed("timeout(%s): no reply" % what)
            chunk = os.read(self._rep_r, 1 << 16)
            if not chunk:
                status = self.proc.poll()
                raise CheckFailed(
                    "%s: end of file on the reply pipe%s"
                    % (what, "" if status is None else " (exit status %s)" % status)
                )
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        return line

    def close(self):
        """Close the request pipe; return the exit status (raise if it overruns).

        A second call returns the status of the first.
        """
        if self._req_w is None:
            return self.status
        os.close(self._req_w)
        self._req_w = None
        try:
            status = self.proc.wait(STOP_DEADLINE)
        except subprocess.TimeoutExpired:
            self.kill()
            raise CheckFailed("the plugin did not exit within %g s of close" % STOP_DEADLINE)
        finally:
            extra = self._buffer + self._drain()
            os.close(self._rep_r)
            self._rep_r = None
        if extra:
            raise CheckFailed("unsolicited output on the reply pipe: %r" % extra[:200])
        self.status = status
        return status

    def _drain(self):
        chunks = []
        while select.select([self._rep_r], [], [], 0)[0]:
            chunk = os.read(self._rep_r, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
        return b"".join(chunks)

    def kill(self):
        """SIGTERM the process group, wait 2 s, SIGKILL, reap (as optbench does)."""
        if self.proc.poll() is not None:
            return
        for sig, wait in ((signal.SIGTERM, 2.0), (signal.SIGKILL, None)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                self.proc.wait(wait)
                break
            except subprocess.TimeoutExpired:
                continue

    def release(self):
        """Kill the process if it still runs; close the pipes and the log."""
        self.kill()
        for fd in (self._req_w, self._rep_r):
            if fd is not None:
                os.close(fd)
        self._req_w = self._rep_r = None
        self.log.close()

    def log_tail(self, lines=15):
        """The last lines of the child's stdout and stderr."""
        self.log.seek(0)
        text = self.log.read().decode("utf-8", "replace")
        return "\n".join(text.splitlines()[-lines:])


def expect(reply, kind, what):
    """Return ``reply`` if its type is ``kind``; raise CheckFailed otherwise."""
    if reply.get("type") == "error":
        raise CheckFailed("%s: plugin(%s): %s" % (what, reply.get("kind"), reply.get("message")))
    if reply.get("type") != kind:
        raise CheckFailed("%s: expected a %s reply, got %r" % (what, kind, reply.get("type")))
    return reply


def hello(child, role):
    """Send ``hello`` for ``role``; return the reply (maybe an error)."""
    return child.request(
        {"type": "hello", "protocol": [1, 1], "framework": "optbench_plugin.selftest", "role": role},
        STARTUP_DEADLINE,
    )


def check_hello(reply):
    """Check the identity fields of a ``hello`` reply."""
    expect(reply, "hello", "hello")
    if reply.get("protocol") != 1:
        raise CheckFailed("hello: plugin speaks %r, the self-test supports 1..1" % reply.get("protocol"))
    for key, kind in (("name", str), ("version", str), ("libraries", dict), ("params", dict)):
        if not isinstance(reply.get(key), kind):
            raise CheckFailed("hello: %r is %r, not a %s" % (key, reply.get(key), kind.__name__))


def box(dim):
    """The self-test's box: uneven widths and offsets catch mapping bugs."""
    lower = [-5.0 + (i % 3) for i in range(dim)]
    upper = [5.0 + 2.0 * (i % 2) for i in range(dim)]
    return lower, upper


def objective(x, k):
    """A shifted ellipsoid as ``(value, failed)``; evaluation ``k`` fails when
    k % 11 == 7 and has no finite value (``None``) when k % 13 == 5."""
    if k % 11 == 7:
        return None, True
    if k % 13 == 5:
        return None, False
    d = len(x)
    return sum(10 ** (i / max(d - 1, 1)) * (v - (0.3 * i - 1)) ** 2 for i, v in enumerate(x)), False


def check_point(p, dim, lower, upper, what):
    """Raise CheckFailed unless ``p`` has ``dim`` finite coordinates in the box."""
    if not isinstance(p, list) or len(p) != dim:
        raise CheckFailed("%s has %s coordinates, the problem has %d"
                          % (what, len(p) if isinstance(p, list) else "no", dim))
    for i, (c, lo, hi) in enumerate(zip(p, lower, upper)):
        if isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c):
            raise CheckFailed("%s coordinate %d is %r, not a finite number" % (what, i, c))
        if not lo <= c <= hi:
            raise CheckFailed("%s coordinate %d = %r is outside [%r, %r]" % (what, i, c, lo, hi))


def run_optimizer(child, defaults, seed, args):
    """One run, as optbench drives it; return its trace (config and points as hex)."""
    dim, budget = args.dim, args.budget
    lower, upper = box(dim)
    rng = random.Random(seed)
    x0 = [min(lo + (hi - lo) * rng.random(), hi) for lo, hi in zip(lower, upper)]
    params = dict(defaults, **args.params)
    started = expect(child.request({
        "type": "start", "run": "selftest/%d" % seed, "dim": dim, "lower": lower, "upper": upper,
        "x0": x0, "seed": seed, "seed32": fold32(seed),
        "budget": {"evaluations": budget, "iterations": None}, "params": params,
    }), "started", "start")
    trace = {"config": started.get("config"), "library_seed": started.get("library_seed"),
             "generations": []}
    remaining, seen, reason = budget, set(), "budget"
    while remaining > 0:
        reply = expect(child.request({"type": "ask", "remaining": remaining}), "points", "ask")
        ids, points = reply.get("ids"), reply.get("points")
        if not isinstance(ids, list) or not isinstance(points, list) or len(ids) != len(points):
            raise CheckFailed("points: %d ids for %d points" % (len(ids or []), len(points or [])))
        if not points:
            reason = "optimizer"
            break
        for i, (pid, p) in enumerate(zip(ids, points)):
            if isinstance(pid, bool) or not isinstance(pid, int) or pid in seen:
                raise CheckFailed("points: id %r is not a fresh integer in the run" % (pid,))
            seen.add(pid)
            check_point(p, dim, lower, upper, "points: point %d" % i)
        trace["generations"].append([[float(c).hex() for c in p] for p in points])
        n = min(len(points), remaining)
        k0 = budget - remaining
        remaining -= n
        if n < len(points):
            break  # a truncated generation is never told
        values, failed = [], []
        for j, (pid, p) in enumerate(zip(ids, points)):
            value, fault = objective(p, k0 + j)
            values.append(value)
            if fault:
                failed.append(pid)
        expect(child.request({"type": "tell", "ids": ids, "values": values, "failed": failed}),
               "ok", "tell")
    expect(child.request({"type": "stop", "reason": reason}), "stopped", "stop")
    trace["evaluations"] = budget - remaining
    return trace


def first_difference(a, b):
    """Describe where two traces first differ."""
    if a["config"] != b["config"]:
        return "the started config differs"
    if a["library_seed"] != b["library_seed"]:
        return "library_seed %r != %r" % (a["library_seed"], b["library_seed"])
    for g, (ga, gb) in enumerate(zip(a["generations"], b["generations"])):
        if ga != gb:
            return "generation %d differs" % g
    return "%d generations against %d" % (len(a["generations"]), len(b["generations"]))


class Report:
    """The list of checks and their outcomes."""

    def __init__(self):
        self.failures = 0

    def check(self, ok, what, detail=""):
        """Print one check's outcome."""
        print("%s %s%s" % ("ok  " if ok else "FAIL", what, (": " + detail) if detail and not ok else ""))
        self.failures += not ok


def check_optimizer(command, first_hello, child_a, args, report):
    """Drive the optimiser checks; ``child_a`` has already said hello."""
    defaults = first_hello["params"]
    reusable = bool((first_hello.get("capabilities") or {}).get("reusable"))
    s, t = SEEDS
    children = [child_a]

    def fresh():
        """A new process that has said hello."""
        child = Child(command, args.fds)
        children.append(child)
        check_hello(hello(child, "optimizer"))
        return child

    first = run_optimizer(child_a, defaults, s, args)
    print("     run 1: %d generations, %d evaluations" % (len(first["generations"]), first["evaluations"]))
    again = run_optimizer(child_a if reusable else fresh(), defaults, s, args)
    other = run_optimizer(child_a if reusable else fresh(), defaults, t, args)
    fresh_run = run_optimizer(fresh(), defaults, s, args)
    report.check(first == fresh_run, "same seed, same trace in two fresh processes",
                 first_difference(first, fresh_run))
    if reusable:
        report.check(again == fresh_run, "reused process equals fresh process",
                     first_difference(again, fresh_run))
    else:
        print("     (not reusable: every run had its own process)")
    report.check(other["generations"] != first["generations"], "another seed gives other points")
    report.check(True, "points finite, in bounds, with unique ids (checked on every reply)")
    return children


def sample_points(lower, upper, seed, count=8):
    """``count`` points drawn uniformly in the box from ``random.Random(seed)``."""
    rng = random.Random(seed)
    return [[min(lo + (hi - lo) * rng.random(), hi) for lo, hi in zip(lower, upper)]
            for _ in range(count)]


def evaluate_problem(child, params):
    """Define and evaluate sample points; return (definition, values as hex)."""
    defined = expect(child.request({"type": "define", "params": params}), "defined", "define")
    dim, lower, upper = defined.get("dim"), defined.get("lower"), defined.get("upper")
    if isinstance(dim, bool) or not isinstance(dim, int) or dim < 1:
        raise CheckFailed("defined: dim %r" % (dim,))
    for name, v in (("lower", lower), ("upper", upper)):
        check_point(v, dim, [-math.inf] * dim, [math.inf] * dim, "defined: " + name)
    points = sample_points(lower, upper, SEEDS[0])
    location = defined.get("optimum_location")
    if location is not None:
        check_point(location, dim, lower, upper, "defined: optimum_location")
        points.append(location)
    names = defined.get("quality") or []
    out = []
    for with_quality in (False, True):
        reply = expect(child.request({"type": "evaluate", "points": points, "quality": with_quality}),
                       "values", "evaluate")
        values = reply.get("values")
        if not isinstance(values, list) or len(values) != len(points):
            raise CheckFailed("values: %r for %d points" % (values, len(points)))
        for v in values:
            if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float))):
                raise CheckFailed("values: %r is not a number or null" % (v,))
        if with_quality:
            quality = reply.get("quality")
            if not isinstance(quality, list) or len(quality) != len(points) or any(
                    not isinstance(q, dict) or sorted(q) != sorted(names) for q in quality):
                raise CheckFailed("values: quality %r does not name %r per point" % (quality, names))
        out.append([None if v is None else float(v).hex() for v in values])
    if out[0] != out[1]:
        raise CheckFailed("the same points gave other values in the second evaluate")
    optimum = defined.get("optimum")
    if location is not None and optimum is not None:
        at = float.fromhex(out[0][-1]) if out[0][-1] is not None else math.nan
        if not abs(at - optimum) <= 1e-9 * (1 + abs(optimum)):
            raise CheckFailed("f(optimum_location) = %r, but optimum = %r" % (at, optimum))
    return defined, out[0]


def check_problem(command, first_hello, child_a, args, report):
    """Drive the problem checks; ``child_a`` has already said hello as a problem."""
    params = dict(first_hello["params"], **args.params)
    first = evaluate_problem(child_a, params)
    again = evaluate_problem(child_a, params)
    child_b = Child(command, args.fds)
    check_hello(hello(child_b, "problem"))
    fresh_eval = evaluate_problem(child_b, params)
    report.check(first == fresh_eval, "same definition and values in two fresh processes")
    report.check(again == fresh_eval, "reused process equals fresh process")
    report.check(True, "values finite or null, quality as announced (checked on every reply)")
    defined = first[0]
    if defined.get("optimum") is not None and defined.get("optimum_location") is not None:
        report.check(True, "f(optimum_location) = optimum (checked in every definition)")
    return [child_a, child_b]


def resolve_module(name):
    """A dotted module name for ``name`` (short names are looked up in the package)."""
    if "." not in name:
        for package in ("optbench_plugin.adapters", "optbench_plugin.problems"):
            if importlib.util.find_spec("%s.%s" % (package, name)) is not None:
                return "%s.%s" % (package, name)
    return name


def parse_args(argv):
    """Parse the command line (see the module's doc string)."""
    command = None
    if "--" in argv:
        cut = argv.index("--")
        argv, command = argv[:cut], argv[cut + 1:]
    parser = argparse.ArgumentParser(prog="python -m optbench_plugin.selftest",
                                     description="Check an optbench plugin.")
    parser.add_argument("module", nargs="?", default="random_search")
    parser.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                        help="override a parameter (VALUE is JSON, or else a string)")
    parser.add_argument("--dim", type=int, default=4)
    parser.add_argument("--budget", type=int, default=300)
    parser.add_argument("--fds", choices=("optbench", "inherited"), default="optbench")
    args = parser.parse_args(argv)
    args.params = {}
    for item in args.param:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error("--param %r is not KEY=VALUE" % item)
        try:
            args.params[key] = json.loads(value)
        except ValueError:
            args.params[key] = value
    args.command = command or [sys.executable, "-m", resolve_module(args.module)]
    return args


def main(argv=None):
    """Run the self-test; return 0 if the plugin passed every check, else 1."""
    args = parse_args(sys.argv[1:] if argv is None else argv)
    print("self-test of %s" % " ".join(args.command))
    report = Report()
    children = []
    try:
        child = Child(args.command, args.fds)
        children.append(child)
        reply = hello(child, "optimizer")
        if reply.get("type") == "error" and reply.get("kind") == "role":
            child.close()
            child = Child(args.command, args.fds)
            children.append(child)
            reply = hello(child, "problem")
            check_hello(reply)
            print("     %s %s (problem), libraries %s" % (reply["name"], reply["version"],
                                                         json.dumps(reply["libraries"])))
            children += check_problem(args.command, reply, child, args, report)[1:]
        else:
            check_hello(reply)
            print("     %s %s (optimizer), libraries %s" % (reply["name"], reply["version"],
                                                           json.dumps(reply["libraries"])))
            children += check_optimizer(args.command, reply, child, args, report)[1:]
        statuses = [c.close() for c in children]
        report.check(all(s == 0 for s in statuses), "clean exit (status 0 after close)",
                     "exit statuses %r" % statuses)
        messages = sum(c.messages for c in children)
        seconds = sum(c.seconds for c in children)
        print("     %d messages, %.3f ms per reply on average" % (messages, 1e3 * seconds / max(messages, 1)))
    except CheckFailed as e:
        report.check(False, "protocol", str(e))
        if children:
            print("---- log tail ----\n%s\n------------------" % children[-1].log_tail())
    finally:
        for c in children:
            c.release()
    verdict = "conforming" if report.failures == 0 else "NOT conforming (%d failed)" % report.failures
    print("verdict: %s" % verdict)
    return 0 if report.failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
