"""Typed variables, forms and capabilities (docs/protocol.md, "Beyond one objective in
a box"): the optimiser's ``serves``, ``domains`` and ``form`` in ``start``, rows in
``tell``; a problem's ``domains`` and ``form`` in ``defined``, rows in ``values``."""

import math
import random
import unittest

from optbench_plugin import Optimizer, Problem
from optbench_plugin.packed import pack

from support import HELLO, Driver, importable, start_message

PROBLEM_HELLO = dict(HELLO, role="problem")
DOMAINS = ["integer", {"categorical": ["a", "b", "c"]}, "continuous"]


def typed_start(**extra):
    m = start_message(dim=3)
    m.update(lower=[-2.0, 0.0, -1.0], upper=[2.0, 2.0, 1.0], x0=[0.0, 1.0, 0.0])
    m.update(extra)
    return m


class Rounded(Optimizer):
    name = "rounded"
    serves = {"integer": True, "categorical": True, "constraints": True}

    def __init__(self, integral=True):
        self.integral = integral
        self.told = None

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.seen = (self.domains, self.form)
        return {}

    def ask(self, remaining):
        return [[1.0 if self.integral else 0.5, 2.0, 0.25], [-2.0, 0.0, -1.0]]

    def tell_evaluations(self, points, objectives, constraints, failed):
        self.told = (objectives, constraints, failed)


class OptimizerSide(unittest.TestCase):
    def test_hello_lists_what_it_serves_and_nothing_for_a_plain_optimizer(self):
        caps = Driver(Rounded()).request(HELLO)["capabilities"]
        self.assertEqual(
            {k: caps.get(k) for k in ("integer", "categorical", "constraints", "noise")},
            {"integer": True, "categorical": True, "constraints": True, "noise": None},
        )
        plain = Driver(Optimizer()).request(HELLO)["capabilities"]
        self.assertEqual(set(plain), {"reusable", "check"})

    def test_start_sets_domains_and_form_and_defaults_without_them(self):
        p = Rounded()
        d = Driver(p)
        form = {"objectives": 1, "constraints": 2, "noisy": False}
        self.assertEqual(d.request(typed_start(domains=DOMAINS, form=form))["type"], "started")
        self.assertEqual(p.seen, (DOMAINS, form))
        d.request(start_message(dim=3))
        self.assertEqual(p.seen, (["continuous"] * 3, {"objectives": 1, "constraints": 0, "noisy": False}))

    def test_a_categorical_domain_must_fit_its_bounds(self):
        bad = ["integer", {"categorical": ["a", "b"]}, "continuous"]  # bounds [0, 2]: 3 codes
        reply = Driver(Rounded()).request(typed_start(domains=bad))
        self.assertEqual(reply["type"], "error")
        self.assertIn("variable 1 is categorical of 2 labels", reply["message"])

    def test_a_non_integral_ask_of_a_served_integer_variable_is_an_error(self):
        d = Driver(Rounded(integral=False))
        d.request(typed_start(domains=DOMAINS))
        reply = d.request({"type": "ask", "remaining": 10})
        self.assertEqual(reply["type"], "error")
        self.assertIn("point 0 coordinate 0 = 0.5 is not integral (variable 0 is integer)",
                      reply["message"])

    def test_tell_rows_reach_tell_evaluations_plain_and_packed(self):
        form = {"objectives": 1, "constraints": 2, "noisy": False}
        for packed in (False, True):
            p = Rounded()
            d = Driver(p)
            d.request(dict(HELLO, features=["packed"] if packed else []))
            d.request(typed_start(domains=DOMAINS, form=form))
            ids = d.request({"type": "ask", "remaining": 10})["ids"]
            tell = {"type": "tell", "ids": ids, "values": [1.5, None]}
            if packed:
                tell["packed_constraints"] = pack([-1.0, 0.5, math.nan, 2.0])
            else:
                tell["constraints"] = [[-1.0, 0.5], [None, 2.0]]
            self.assertEqual(d.request(tell), {"type": "ok"})
            self.assertEqual(p.told, ([[1.5], [math.inf]], [[-1.0, 0.5], [math.inf, 2.0]],
                                      [False, False]))

    def test_rows_of_a_tell_without_an_announced_form_keep_their_own_width(self):
        p = Rounded()
        d = Driver(p)
        d.request(typed_start())
        ids = d.request({"type": "ask", "remaining": 10})["ids"]
        d.request({"type": "tell", "ids": ids, "values": [1.0, 3.0],
                   "constraints": [[0.5, -1.0], [-2.0, -3.0]]})
        self.assertEqual(p.told, ([[1.0], [3.0]], [[0.5, -1.0], [-2.0, -3.0]], [False, False]))

    def test_two_objectives_come_as_rows(self):
        p = Rounded()
        d = Driver(p)
        d.request(typed_start(form={"objectives": 2, "constraints": 0, "noisy": False}))
        ids = d.request({"type": "ask", "remaining": 10})["ids"]
        d.request({"type": "tell", "ids": ids, "values": [1.0, 3.0],
                   "objectives": [[1.0, 2.0], [3.0, None]]})
        self.assertEqual(p.told, ([[1.0, 2.0], [3.0, math.inf]], [[], []], [False, False]))


class Constrained(Problem):
    """min x0^2 + x1 subject to 1 - x0 <= 0, x1 integer; noisy when asked."""

    name = "constrained"
    params = {"noisy": False}

    def define(self, params):
        self.noisy = params["noisy"]
        return {"id": "c", "dim": 2, "lower": [-3.0, 0.0], "upper": [3.0, 4.0],
                "domains": ["continuous", "integer"],
                "form": {"constraints": 1, "noisy": self.noisy}}

    def evaluate(self, x):
        f = x[0] ** 2 + x[1]
        out = {"objectives": f, "constraints": [1 - x[0]]}
        if self.noisy:
            out["objectives"] = f + self.rng.gauss(0, 1)
            out["noise_free"] = f
        return out


class ProblemSide(unittest.TestCase):
    def test_defined_carries_domains_and_form(self):
        reply = Driver(Constrained()).request({"type": "define", "params": {}})
        self.assertEqual(reply["domains"], ["continuous", "integer"])
        self.assertEqual(reply["form"], {"objectives": 1, "constraints": 1, "noisy": False})

    def test_values_carry_constraint_rows(self):
        d = Driver(Constrained())
        d.request({"type": "define", "params": {}})
        reply = d.request({"type": "evaluate", "points": [[2.0, 1.0], [0.5, 3.0]]})
        # 2^2 + 1 = 5 with g = 1 - 2 = -1; 0.5^2 + 3 = 3.25 with g = 0.5
        self.assertEqual(reply["values"], [5.0, 3.25])
        self.assertEqual(reply["constraints"], [[-1.0], [0.5]])
        self.assertNotIn("objectives", reply)

    def test_noise_comes_from_the_request_s_seed_and_noise_free_values_are_sent(self):
        d = Driver(Constrained())
        d.request({"type": "define", "params": {"noisy": True}})
        ev = {"type": "evaluate", "points": [[2.0, 1.0]], "noise_seed": 42}
        a, b = d.request(ev), d.request(ev)
        self.assertEqual(a, b)
        self.assertEqual(a["values"], [5.0 + random.Random(42).gauss(0, 1)])
        self.assertEqual(a["noise_free"], [[5.0]])
        missing = d.request({"type": "evaluate", "points": [[2.0, 1.0]]})
        self.assertEqual(missing["type"], "error")
        self.assertIn("noise_seed", missing["message"])


@unittest.skipUnless(importable("cma"), "pycma is not installed")
class CmaIntegers(unittest.TestCase):
    def test_cma_asks_integral_values_of_integer_variables_in_both_maps(self):
        from optbench_plugin.adapters.cma import Cma

        for mapping in ("unit", "raw"):
            d = Driver(Cma())
            caps = d.request(HELLO)["capabilities"]
            self.assertTrue(caps["integer"])
            m = start_message(dim=3, params={"map": mapping})
            m["domains"] = ["integer", "continuous", "integer"]
            started = d.request(m)
            self.assertEqual(started["type"], "started", started)
            self.assertEqual(started["config"]["rounded"], [0, 2])
            self.assertEqual(started["config"]["integer_variables"],
                             [0, 2] if mapping == "raw" else [])
            continuous = 0
            for _ in range(5):
                reply = d.request({"type": "ask", "remaining": 100})
                for x in reply["points"]:
                    self.assertEqual((x[0] % 1, x[2] % 1), (0.0, 0.0), x)
                    continuous += x[1] % 1 != 0
                d.request({"type": "tell", "ids": reply["ids"],
                           "values": [sum(v * v for v in x) for x in reply["points"]]})
            self.assertGreater(continuous, 0)


if __name__ == "__main__":
    unittest.main()
