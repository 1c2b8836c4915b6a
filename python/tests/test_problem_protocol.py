"""The Problem base class and function_problem speak the problem role."""

import math
import unittest

from optbench_plugin import Problem, function_problem
from optbench_plugin.problems.quadratic import Quadratic

from support import HELLO, Driver

PROBLEM_HELLO = dict(HELLO, role="problem")


def bumpy(x):
    if x[0] > 4:
        raise ValueError("cannot evaluate here")
    if x[0] < -4:
        return math.nan
    return sum(v * v for v in x)


class FunctionProblem(unittest.TestCase):
    def setUp(self):
        problem = function_problem(bumpy, 2, -5, 5, optimum=0.0, optimum_location=0.0,
                                   quality={"first": lambda x: x[0]})
        self.d = Driver(problem)

    def test_hello_says_problem_and_refuses_the_optimizer_role(self):
        self.assertEqual(self.d.request(PROBLEM_HELLO)["name"], "bumpy")
        reply = self.d.request(HELLO)
        self.assertEqual((reply["type"], reply["kind"]), ("error", "role"))

    def test_defined(self):
        reply = self.d.request({"type": "define", "params": {}})
        self.assertEqual(reply, {"type": "defined", "id": "py-bumpy", "dim": 2,
                                 "lower": [-5.0, -5.0], "upper": [5.0, 5.0], "optimum": 0.0,
                                 "optimum_location": [0.0, 0.0], "quality": ["first"]})

    def test_values_null_and_failed(self):
        self.d.request({"type": "define", "params": {}})
        reply = self.d.request({"type": "evaluate", "points": [[1, 2], [4.5, 0], [-4.5, 0]],
                                "quality": False})
        self.assertEqual(reply, {"type": "values", "values": [5.0, None, None], "failed": [1]})

    def test_quality_per_point(self):
        self.d.request({"type": "define", "params": {}})
        reply = self.d.request({"type": "evaluate", "points": [[1, 2], [4.5, 0]], "quality": True})
        self.assertEqual(reply["quality"], [{"first": 1.0}, {"first": None}])

    def test_evaluate_before_define_and_wrong_dimension(self):
        reply = self.d.request({"type": "evaluate", "points": [[1, 2]]})
        self.assertEqual((reply["type"], reply["kind"]), ("error", "internal"))
        self.d.request({"type": "define", "params": {}})
        reply = self.d.request({"type": "evaluate", "points": [[1, 2, 3]]})
        self.assertEqual((reply["type"], reply["kind"]), ("error", "internal"))

    def test_no_parameters_are_accepted(self):
        reply = self.d.request({"type": "define", "params": {"dim": 3}})
        self.assertEqual((reply["type"], reply["kind"]), ("error", "invalid_params"))


class Batch(Problem):
    name = "batch"

    def define(self, params):
        return {"id": "batch", "dim": 1, "lower": [0.0], "upper": [1.0]}

    def evaluate_batch(self, points):
        if len(points) > 2:
            raise RuntimeError("too many")
        return [None if x[0] > 0.5 else math.inf for x in points]


class BatchProblem(unittest.TestCase):
    def test_none_is_failed_and_inf_is_null(self):
        d = Driver(Batch())
        self.assertEqual(d.request({"type": "define"})["optimum"], None)
        reply = d.request({"type": "evaluate", "points": [[0.2], [0.7]]})
        self.assertEqual(reply, {"type": "values", "values": [None, None], "failed": [1]})

    def test_an_exception_in_evaluate_batch_is_a_library_error(self):
        d = Driver(Batch())
        d.request({"type": "define"})
        reply = d.request({"type": "evaluate", "points": [[0.1]] * 3})
        self.assertEqual((reply["type"], reply["kind"]), ("error", "library"))
        self.assertIn("RuntimeError: too many", reply["message"])


class QuadraticProblem(unittest.TestCase):
    def test_defaults_and_params(self):
        d = Driver(Quadratic())
        params = d.request(PROBLEM_HELLO)["params"]
        self.assertEqual(params, {"dim": 10, "center": 0.5})
        reply = d.request({"type": "define", "params": {"dim": 3, "center": -1}})
        self.assertEqual(reply["optimum_location"], [-1.0] * 3)
        self.assertEqual(reply["lower"], [-5.0] * 3)
        values = d.request({"type": "evaluate", "points": [[-1, -1, -1], [0, 0, 1]], "quality": True})
        self.assertEqual(values["values"], [0.0, 6.0])
        self.assertEqual(values["quality"][1], {"norm": math.sqrt(6.0)})

    def test_center_outside_the_box_is_invalid(self):
        reply = Driver(Quadratic()).request({"type": "define", "params": {"center": 7}})
        self.assertEqual((reply["type"], reply["kind"]), ("error", "invalid_params"))


if __name__ == "__main__":
    unittest.main()
