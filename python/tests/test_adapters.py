"""The library adapters, through the self-test and in-process; skipped without the library."""

import threading
import unittest

from support import Driver, importable, selftest_main, start_message


def error_kind(reply):
    assert reply["type"] == "error", reply
    return reply["kind"]


class Adapter(unittest.TestCase):
    """Skips unless ``library`` imports."""

    library = None
    extra = None

    def setUp(self):
        if not importable(self.library):
            self.skipTest("%s not installed: pip install ./python[%s]" % (self.library, self.extra))

    def assert_conforming(self, *argv):
        status, out = selftest_main(*argv)
        self.assertEqual(status, 0, out)
        self.assertIn("reused process equals fresh process", out)
        return out


class Cma(Adapter):
    library, extra = "cma", "cma"

    def driver(self):
        from optbench_plugin.adapters.cma import Cma

        return Driver(Cma())

    def test_selftest_default(self):
        self.assert_conforming("cma")

    def test_selftest_raw_map_with_ipop(self):
        self.assert_conforming("cma", "--param", "map=raw", "--param", "restarts=ipop",
                               "--param", 'options={"maxiter": 5}', "--dim", "2")

    def test_config_is_es_opts_json_safe_and_sorted(self):
        start = start_message(dim=5)
        reply = self.driver().request(start)
        config = reply["config"]
        self.assertEqual(list(config), sorted(config))
        self.assertEqual(config["popsize"], 8)  # 4 + 3 ln 5, as an int
        self.assertEqual((config["seed"], config["bounds"], config["verbose"]), (start["seed32"], [0, 1], -9))
        self.assertEqual(config["maxfevals"], "inf")
        self.assertTrue(config["randn"].startswith("<callable "))
        self.assertEqual(reply["library_seed"], start["seed32"])

    def test_unit_map_starts_at_x0(self):
        d = self.driver()
        start = dict(start_message(dim=2, params={"sigma0": 1e-9}), x0=[-4.0, 3.0])
        d.request(start)
        points = d.request({"type": "ask", "remaining": 100})["points"]
        for p in points:
            self.assertAlmostEqual(p[0], -4.0, places=5)
            self.assertAlmostEqual(p[1], 3.0, places=5)

    def test_ipop_doubles_the_population(self):
        d = self.driver()
        d.request(start_message(dim=2, params={"restarts": "ipop", "options": {"maxiter": 2}}))
        sizes = []
        for _ in range(6):
            reply = d.request({"type": "ask", "remaining": 1000})
            sizes.append(len(reply["ids"]))
            values = [sum(p) for p in reply["points"]]  # not flat: tolflatfitness would stop it
            d.request({"type": "tell", "ids": reply["ids"], "values": values})
        self.assertEqual(sizes, [6, 6, 12, 12, 24, 24])

    def test_without_restarts_a_stopped_es_finishes(self):
        d = self.driver()
        d.request(start_message(dim=2, params={"options": {"maxiter": 1}}))
        reply = d.request({"type": "ask", "remaining": 1000})
        d.request({"type": "tell", "ids": reply["ids"], "values": [1.0] * len(reply["ids"])})
        self.assertEqual(d.request({"type": "ask", "remaining": 1000})["points"], [])

    def test_bad_params(self):
        d = self.driver()
        for params in ({"options": {"seed": 3}}, {"options": {"no_such_option": 1}},
                       {"sigma0": 0}, {"popsize": 1}, {"restarts": "bipop"}, {"map": "log"}):
            self.assertEqual(error_kind(d.request(start_message(params=params))), "invalid_params")
        flat = dict(start_message(dim=2), lower=[0.0, 1.0], upper=[1.0, 1.0], x0=[0.5, 1.0])
        self.assertEqual(error_kind(d.request(flat)), "unsupported")


class Nevergrad(Adapter):
    library, extra = "nevergrad", "nevergrad"

    def driver(self):
        from optbench_plugin.adapters.nevergrad import Nevergrad

        return Driver(Nevergrad())

    def test_selftest_default_ngopt(self):
        self.assert_conforming("nevergrad")

    def test_selftest_two_points_de_with_workers(self):
        out = self.assert_conforming("nevergrad", "--param", "optimizer=TwoPointsDE",
                                     "--param", "num_workers=5", "--budget", "100")
        self.assertIn("20 generations, 100 evaluations", out)

    def test_unknown_optimizer_is_named_with_the_nearest_one(self):
        reply = self.driver().request(start_message(params={"optimizer": "CMAX"}))
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertIn("unknown nevergrad optimizer 'CMAX' (did you mean 'CMA'?", reply["message"])
        reply = self.driver().request({"type": "check", "params": {"optimizer": "NGOPT"}})
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertIn("(did you mean 'NGOpt'?", reply["message"])

    def test_every_optimiser_starts_from_x0(self):
        # Cobyla (which NGOpt picks at small budgets) draws nothing: its first point is
        # the parametrization's initial value, which must be the run's x0.
        d = self.driver()
        start = start_message(dim=2, params={"optimizer": "Cobyla"}, budget=20)
        start["x0"] = [1.25, -3.5]
        d.request(start)
        first = d.request({"type": "ask", "remaining": 20})["points"][0]
        d.request({"type": "stop", "reason": "cancelled"})  # ends Cobyla's thread
        # Within an ulp or two: nevergrad maps x0 through its bounded transform and back.
        for got, want in zip(first, [1.25, -3.5]):
            self.assertAlmostEqual(got, want, delta=4e-15)

    def test_the_library_seed_sits_where_started_says(self):
        reply = self.driver().request(start_message(params={"optimizer": "TwoPointsDE"}))
        self.assertEqual(reply["library_seed_at"], ["pycma_default_seed"])
        self.assertEqual(reply["config"]["pycma_default_seed"], reply["library_seed"])

    def test_config_and_sequential_optimizers(self):
        d = self.driver()
        config = d.request(start_message(params={"optimizer": "TwoPointsDE"}))["config"]
        self.assertEqual((config["optimizer"], config["num_workers"], config["budget"]),
                         ("TwoPointsDE", 1, 1000))
        self.assertEqual(config["factory_config"]["crossover"], "twopoints")
        reply = d.request(start_message(params={"optimizer": "Cobyla", "num_workers": 2}))
        self.assertEqual(error_kind(reply), "invalid_params")

    def test_recast_threads_end_at_stop(self):
        d = self.driver()
        before = threading.active_count()
        for _ in range(3):
            d.run(start_message(params={"optimizer": "Cobyla"}, budget=30), 10)
            self.assertEqual(threading.active_count(), before)


class Scipy(Adapter):
    library, extra = "scipy", "scipy"

    def driver(self):
        from optbench_plugin.adapters.scipy import Scipy

        return Driver(Scipy())

    def test_selftest_differential_evolution(self):
        out = self.assert_conforming("scipy", "--budget", "240")
        self.assertIn("4 generations, 240 evaluations", out)  # popsize 15 x dim 4 per generation

    def test_selftest_nelder_mead(self):
        self.assert_conforming("scipy", "--param", "method=nelder-mead")

    def test_differential_evolution_config(self):
        from optbench_plugin.adapters.scipy import SEED_KEYWORD

        start = start_message()
        config = self.driver().request(start)["config"]
        expected = {"maxiter": 10**9, "tol": 0, "atol": 0, "polish": False, "updating": "deferred",
                    "vectorized": True, "strategy": "best1bin", "popsize": 15,
                    "mutation": [0.5, 1.0], "recombination": 0.7, SEED_KEYWORD: start["seed32"]}
        self.assertEqual({k: config[k] for k in expected}, expected)
        self.assertEqual(list(config), sorted(config))

    def test_nelder_mead_starts_at_x0_and_threads_end(self):
        d = self.driver()
        before = threading.active_count()
        start = dict(start_message(dim=2, params={"method": "nelder-mead"}), x0=[1.25, -2.5])
        points = d.run(start, 50)
        self.assertEqual(points[0], [1.25, -2.5])
        self.assertEqual(threading.active_count(), before)

    def test_bad_params(self):
        d = self.driver()
        for params in ({"method": "bfgs"}, {"mutation": [1, 0.5]}, {"mutation": 2},
                       {"strategy": "best3bin"}, {"popsize": 0}, {"recombination": 1.5}):
            self.assertEqual(error_kind(d.request(start_message(params=params))), "invalid_params")


if __name__ == "__main__":
    unittest.main()
