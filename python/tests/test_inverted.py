"""Inverted: a callback optimiser as deterministic ask/tell."""

import random
import threading
import unittest

from optbench_plugin.inverted import Inverted, Stop


def one_plus_one(seed, evaluations=60):
    """A pure-Python (1+1)-ES that calls f, as scipy.optimize.minimize does."""

    def run(f):
        rng = random.Random(seed)
        best = [rng.uniform(-1, 1) for _ in range(3)]
        fbest, sigma = f(best), 0.5
        for _ in range(evaluations - 1):
            x = [b + sigma * rng.gauss(0, 1) for b in best]
            fx = f(x)
            if fx <= fbest:
                best, fbest, sigma = x, fx, sigma * 1.5
            else:
                sigma *= 0.9
        return best

    return run


def sphere(x):
    return sum(v * v for v in x)


def drive(inverted, f=sphere, limit=1000):
    points = []
    for _ in range(limit):
        asked = inverted.ask()
        if not asked:
            break
        points += asked
        inverted.tell([f(x) for x in asked])
    return points


class Determinism(unittest.TestCase):
    def test_inverted_equals_the_direct_run(self):
        direct = []
        one_plus_one(7)(lambda x: direct.append(list(x)) or sphere(x))
        inverted = Inverted(one_plus_one(7))
        self.assertEqual(drive(inverted), direct)
        self.assertEqual(inverted.ask(), [])  # run returned: finished, and stays so

    def test_same_seed_same_points_other_seed_other_points(self):
        runs = [drive(Inverted(one_plus_one(s))) for s in (3, 3, 4)]
        self.assertEqual(runs[0], runs[1])
        self.assertNotEqual(runs[0], runs[2])

    def test_vectorized_columns_are_points(self):
        def run(f):
            values = f([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])  # dim 2, three points
            f([[v] for v in values[:2]])

        inverted = Inverted(run, vectorized=True)
        self.assertEqual(inverted.ask(), [[1.0, 4.0], [2.0, 5.0], [3.0, 6.0]])
        inverted.tell([10.0, None, 30.0])
        self.assertEqual(inverted.ask(), [[10.0, float("inf")]])


class Failures(unittest.TestCase):
    def test_exception_of_run_is_raised_by_ask(self):
        def run(f):
            f([0.0])
            raise ArithmeticError("diverged")

        inverted = Inverted(run)
        inverted.ask()
        inverted.tell([1.0])
        with self.assertRaisesRegex(ArithmeticError, "diverged"):
            inverted.ask()

    def test_ask_and_tell_must_alternate(self):
        inverted = Inverted(one_plus_one(1))
        with self.assertRaises(RuntimeError):
            inverted.tell([1.0])
        inverted.ask()
        with self.assertRaises(RuntimeError):
            inverted.ask()
        self.assertTrue(inverted.stop())


class Stopping(unittest.TestCase):
    def test_stop_ends_the_thread_every_time(self):
        before = threading.active_count()
        for seed in range(20):
            inverted = Inverted(one_plus_one(seed, evaluations=10**6))
            drive(inverted, limit=5)
            self.assertTrue(inverted.stop())
        self.assertEqual(threading.active_count(), before)

    def test_stop_before_the_first_ask(self):
        self.assertTrue(Inverted(one_plus_one(1)).stop())

    def test_stop_is_a_base_exception_that_except_exception_lets_pass(self):
        caught = []

        def run(f):
            while True:
                try:
                    f([0.0])
                except Exception as e:  # what library code usually writes
                    caught.append(e)

        inverted = Inverted(run)
        drive(inverted, limit=3)
        self.assertTrue(inverted.stop())
        self.assertEqual(caught, [])
        self.assertTrue(issubclass(Stop, BaseException) and not issubclass(Stop, Exception))

    def test_a_library_that_swallows_stop_once_still_ends(self):
        def run(f):
            for _ in range(3):
                try:
                    f([0.0])
                except BaseException:
                    pass

        inverted = Inverted(run)
        inverted.ask()
        self.assertTrue(inverted.stop())


if __name__ == "__main__":
    unittest.main()
