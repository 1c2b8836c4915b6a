"""The self-test drives plugins as optbench does and catches the faults it should."""

import os
import unittest

from support import HERE, PYTHON, selftest_main


def plugin(name):
    return ["--", PYTHON, os.path.join(HERE, "plugins", name + ".py")]


class SelfTest(unittest.TestCase):
    def assert_conforming(self, *argv):
        status, out = selftest_main(*argv)
        self.assertEqual(status, 0, out)
        self.assertIn("verdict: conforming", out)
        return out

    def test_random_search(self):
        out = self.assert_conforming("random_search")
        self.assertIn("reused process equals fresh process", out)

    def test_random_search_with_inherited_descriptor_numbers(self):
        self.assert_conforming("--fds", "inherited", "--budget", "40", "random_search")

    def test_random_search_batch_parameter(self):
        out = self.assert_conforming("random_search", "--param", "batch=7", "--budget", "70")
        self.assertIn("10 generations, 70 evaluations", out)

    def test_quadratic_problem(self):
        out = self.assert_conforming("quadratic", "--param", "dim=3")
        self.assertIn("(problem)", out)

    def test_prints_and_leftover_threads_do_no_harm(self):
        self.assert_conforming(*plugin("messy"))

    def test_unseeded_plugin_is_not_conforming(self):
        status, out = selftest_main(*plugin("unseeded"))
        self.assertEqual(status, 1, out)
        self.assertIn("FAIL same seed, same trace", out)
        self.assertIn("verdict: NOT conforming", out)

    def test_unknown_parameter_fails_with_the_plugin_error(self):
        status, out = selftest_main("random_search", "--param", "size=3")
        self.assertEqual(status, 1, out)
        self.assertIn("plugin(invalid_params): unknown parameter 'size'", out)


if __name__ == "__main__":
    unittest.main()
