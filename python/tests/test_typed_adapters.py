"""The pymoo, Optuna and cmaes adapters: the self-test, typed problems (integer and
categorical variables, constraints, two objectives), and each run equal, point for
point, to the library's own loop with the same seed (``pymoo.optimize.minimize``,
``study.optimize``, the ``cmaes`` README loop). Skipped without the library."""

import importlib.util
import math

from support import Driver, start_message
from test_adapters import Adapter, error_kind

FORM2 = {"objectives": 2, "constraints": 2, "noisy": False}


def bnh(x):
    """Binh and Korn's problem: two objectives, two constraints (g <= 0 feasible)."""
    f = [4 * x[0] ** 2 + 4 * x[1] ** 2, (x[0] - 5) ** 2 + (x[1] - 5) ** 2]
    g = [(x[0] - 5) ** 2 + x[1] ** 2 - 25, 7.7 - (x[0] - 8) ** 2 - (x[1] + 3) ** 2]
    return f, g


def drive(driver, start, evaluations, evaluate):
    """Start, then ask and tell (``evaluate(x)`` gives ``(objectives, constraints)``)
    until ``evaluations`` or ``[]``; the points asked and told."""
    reply = driver.request(start)
    assert reply["type"] == "started", reply
    points = []
    while len(points) < evaluations:
        reply = driver.request({"type": "ask", "remaining": evaluations - len(points)})
        assert reply["type"] == "points", reply
        if not reply["points"] or len(points) + len(reply["points"]) > evaluations:
            break
        rows = [evaluate(x) for x in reply["points"]]
        tell = {"type": "tell", "ids": reply["ids"], "values": [f[0] for f, _ in rows]}
        if len(rows[0][0]) > 1:
            tell["objectives"] = [f for f, _ in rows]
        if rows[0][1]:
            tell["constraints"] = [g for _, g in rows]
        assert driver.request(tell) == {"type": "ok"}
        points += reply["points"]
    driver.request({"type": "stop", "reason": "budget"})
    return points


def typed(start, domains=None, form=None, lower=None, upper=None, x0=None):
    """``start`` with the given domains, form and box."""
    out = dict(start)
    for key, value in (("domains", domains), ("form", form), ("lower", lower),
                       ("upper", upper), ("x0", x0)):
        if value is not None:
            out[key] = value
    return out


class Pymoo(Adapter):
    library, extra = "pymoo", "pymoo"

    def driver(self):
        from optbench_plugin.adapters.pymoo import Pymoo

        return Driver(Pymoo())

    def test_selftest_nsga2_and_cmaes(self):
        self.assert_conforming("pymoo", "--budget", "300")
        self.assert_conforming("pymoo", "--param", "algorithm=CMAES", "--budget", "300")

    def reference(self, algorithm, problem_cls, evaluations, seed):
        """pymoo's own ``minimize`` loop: every point its problem evaluated."""
        import numpy
        from pymoo.optimize import minimize

        seen = []

        class Recorded(problem_cls):
            def _evaluate(self, x, out, *args, **kwargs):
                seen.extend(numpy.array(x, dtype=float).tolist())
                super()._evaluate(x, out, *args, **kwargs)

        minimize(Recorded(), algorithm, ("n_evals", evaluations), seed=seed, verbose=False)
        return seen

    def bnh_problem(self):
        import numpy
        from pymoo.core.problem import Problem

        class Bnh(Problem):
            def __init__(self):
                super().__init__(n_var=2, n_obj=2, n_ieq_constr=2, xl=[0.0, 0.0], xu=[5.0, 3.0])

            def _evaluate(self, x, out, *args, **kwargs):
                rows = [bnh(p) for p in x]
                out["F"] = numpy.array([f for f, _ in rows])
                out["G"] = numpy.array([g for _, g in rows])

        return Bnh

    def test_nsga2_on_two_constrained_objectives_is_pymoos_minimize(self):
        from pymoo.algorithms.moo.nsga2 import NSGA2

        start = typed(start_message(dim=2, params={"pop_size": 20}, budget=200), form=FORM2,
                      lower=[0.0, 0.0], upper=[5.0, 3.0], x0=[1.0, 1.0])
        got = drive(self.driver(), start, 200, bnh)
        want = self.reference(NSGA2(pop_size=20), self.bnh_problem(), 200, start["seed32"])
        self.assertEqual(len(got), 200)
        self.assertEqual(got, want[:200])

    def test_smsemoa_and_nsga3_on_two_objectives_are_pymoos_minimize(self):
        from pymoo.algorithms.moo.nsga3 import NSGA3
        from pymoo.algorithms.moo.sms import SMSEMOA
        from pymoo.util.ref_dirs import get_reference_directions

        for name, algorithm, params in (
            ("SMSEMOA", SMSEMOA(pop_size=10), {"pop_size": 10}),
            ("NSGA3", NSGA3(get_reference_directions("das-dennis", 2, n_partitions=12)), {}),
        ):
            start = typed(start_message(dim=2, params=dict(params, algorithm=name), budget=150),
                          form=FORM2, lower=[0.0, 0.0], upper=[5.0, 3.0], x0=[1.0, 1.0])
            got = drive(self.driver(), start, 150, bnh)
            want = self.reference(algorithm, self.bnh_problem(), 150, start["seed32"])
            self.assertEqual(got, want[:len(got)], name)
            self.assertGreater(len(got), 100, name)

    def test_integer_variables_are_rounded_by_the_repair_and_equal_minimize(self):
        import numpy
        from pymoo.algorithms.soo.nonconvex.ga import GA
        from pymoo.core.problem import Problem

        from optbench_plugin.adapters.pymoo import IntegerRounding

        # min (x0 - 1)^2 + x1^2 + (x2 - 2)^2 subject to 1 - x0 - x2 <= 0, x0 and x2 integer
        def f(x):
            return [(x[0] - 1) ** 2 + x[1] ** 2 + (x[2] - 2) ** 2], [1 - x[0] - x[2]]

        class Mixed(Problem):
            def __init__(self):
                super().__init__(n_var=3, n_obj=1, n_ieq_constr=1, xl=[-5.0, -5.0, 0.0],
                                 xu=[5.0, 5.0, 4.0])

            def _evaluate(self, x, out, *args, **kwargs):
                out["F"] = numpy.array([f(p)[0] for p in x])
                out["G"] = numpy.array([f(p)[1] for p in x])

        start = typed(start_message(dim=3, params={"algorithm": "GA", "pop_size": 10}, budget=300),
                      domains=["integer", "continuous", "integer"],
                      form={"objectives": 1, "constraints": 1, "noisy": False},
                      lower=[-5.0, -5.0, 0.0], upper=[5.0, 5.0, 4.0], x0=[0.0, 0.0, 1.0])
        d = self.driver()
        config = d.request(start)["config"]
        self.assertEqual(config["integer"], {"variables": [0, 2], "by": "repair IntegerRounding"})
        got = drive(d, start, 300, f)
        self.assertEqual(len(got), 300)
        for x in got:
            self.assertEqual((x[0] % 1, x[2] % 1), (0.0, 0.0), x)
        self.assertTrue(any(x[1] % 1 for x in got))
        want = self.reference(GA(pop_size=10, repair=IntegerRounding([0, 2])), Mixed, 300,
                              start["seed32"])
        self.assertEqual(got, want[:300])

    def test_cmaes_without_a_repair_rounds_after_ask(self):
        start = typed(start_message(dim=3, params={"algorithm": "CMAES"}),
                      domains=["integer", "continuous", "integer"])
        d = self.driver()
        self.assertEqual(d.request(start)["config"]["integer"]["by"],
                         "rounded after ask, written back into the population")
        for x in drive(d, start, 200, lambda x: ([sum(v * v for v in x)], [])):
            self.assertEqual((x[0] % 1, x[2] % 1), (0.0, 0.0), x)

    def test_a_reused_process_equals_a_fresh_one_after_another_form(self):
        # pymoo's constructors share default operators (SPEA2's survival keeps the last
        # run's normalisation): the adapter copies the algorithm, as minimize() does.
        two = typed(start_message(dim=2, params={"algorithm": "SPEA2", "pop_size": 10}),
                    form=FORM2, lower=[0.0, 0.0], upper=[5.0, 3.0], x0=[1.0, 1.0])
        one = dict(two, form={"objectives": 1, "constraints": 0, "noisy": False})
        d = self.driver()
        drive(d, one, 100, lambda x: ([bnh(x)[0][0]], []))
        self.assertEqual(drive(d, two, 100, bnh), drive(self.driver(), two, 100, bnh))

    def test_config_names_pymoos_defaults(self):
        config = self.driver().request(start_message())["config"]
        self.assertEqual((config["algorithm"], config["class"]), ("NSGA2", "pymoo.algorithms.moo.nsga2.NSGA2"))
        attributes = config["attributes"]
        # NSGA2's documented defaults: pop_size 100, SBX(eta=15, prob=0.9), PM(eta=20)
        self.assertEqual(attributes["pop_size"], 100)
        self.assertEqual((attributes["mating"]["crossover"]["eta"], attributes["mating"]["crossover"]["prob"]), (15, 0.9))
        self.assertEqual(attributes["mating"]["mutation"]["eta"], 20)
        self.assertEqual(config["termination"]["n_max_evals"], 1000)
        self.assertEqual(config["seed"], start_message()["seed32"])

    def test_bad_params_and_pairings(self):
        d = self.driver()
        reply = d.request(start_message(params={"algorithm": "SMSEMO"}))
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertIn("did you mean 'SMSEMOA'?", reply["message"])
        reply = d.request(start_message(params={"options": {"n_ofsprings": 3}}))
        self.assertIn("NSGA2 takes no argument n_ofsprings (did you mean 'n_offsprings'?", reply["message"])
        self.assertEqual(error_kind(d.request(start_message(params={"options": {"seed": 1}}))), "invalid_params")
        reply = d.request(typed(start_message(params={"algorithm": "DE"}), form=FORM2))
        self.assertEqual(error_kind(reply), "unsupported")
        self.assertIn("DE optimises one objective; the problem has 2", reply["message"])


class Optuna(Adapter):
    library, extra = "optuna", "optuna"

    def driver(self):
        from optbench_plugin.adapters.optuna import Optuna

        return Driver(Optuna())

    def test_selftest_tpe_and_nsga2(self):
        self.assert_conforming("optuna", "--budget", "60")
        self.assert_conforming("optuna", "--param", "sampler=NSGAIISampler", "--budget", "120")

    def reference(self, sampler, trials, suggest, evaluate, directions=("minimize",), constrained=False):
        """Optuna's own ``study.optimize``: the points of its trials, in order."""
        import optuna

        optuna.logging.set_verbosity(optuna.logging.WARNING)
        study = optuna.create_study(directions=list(directions), sampler=sampler)
        points = []

        def objective(trial):
            x = suggest(trial)
            points.append(x)
            f, g = evaluate(x)
            if constrained:
                trial.set_user_attr("g", g)
            return f if len(f) > 1 else f[0]

        study.optimize(objective, n_trials=trials)
        return points

    def test_tpe_on_integer_categorical_and_continuous_is_studys_optimize(self):
        import optuna

        labels = ["a", "b", "c"]

        def f(x):
            return [(x[0] - 1) ** 2 + (x[1] - 2) ** 2 + x[2] ** 2], []

        def suggest(trial):
            return [float(trial.suggest_int("x0", -2, 2)),
                    float(labels.index(trial.suggest_categorical("x1", labels))),
                    trial.suggest_float("x2", -1.0, 1.0)]

        start = typed(start_message(dim=3, budget=40), domains=["integer", {"categorical": labels}, "continuous"],
                      lower=[-2.0, 0.0, -1.0], upper=[2.0, 2.0, 1.0], x0=[0.0, 1.0, 0.0])
        got = drive(self.driver(), start, 40, f)
        want = self.reference(optuna.samplers.TPESampler(seed=start["seed32"]), 40, suggest, f)
        self.assertEqual(got, want)
        self.assertEqual({x[1] for x in got}, {0.0, 1.0, 2.0})

    def test_constraints_reach_the_sampler_and_equal_studys_optimize(self):
        import optuna

        def suggest(trial):
            return [trial.suggest_float("x0", 0.0, 5.0), trial.suggest_float("x1", 0.0, 3.0)]

        for name, cls, options in (("TPESampler", optuna.samplers.TPESampler, {}),
                                   ("NSGAIISampler", optuna.samplers.NSGAIISampler, {"population_size": 10})):
            start = typed(start_message(dim=2, params={"sampler": name, "options": options}, budget=60),
                          form=FORM2, lower=[0.0, 0.0], upper=[5.0, 3.0], x0=[1.0, 1.0])
            from optbench_plugin.adapters.optuna import Optuna as Adapted

            plugin = Adapted()
            d = Driver(plugin)
            study = []
            stop = plugin.stop
            plugin.stop = lambda reason: (study.append(plugin.study), stop(reason))
            got = drive(d, start, 60, bnh)
            sampler = cls(seed=start["seed32"], constraints_func=lambda t: t.user_attrs["g"], **options)
            want = self.reference(sampler, 60, suggest, bnh, ("minimize", "minimize"), constrained=True)
            self.assertEqual(got, want, name)
            # Optuna stored each told row in the trial's system attributes.
            stored = [list(t.system_attrs["constraints"]) for t in study[0].trials]
            self.assertEqual(stored, [bnh(x)[1] for x in got], name)

    def test_bad_params_and_pairings(self):
        d = self.driver()
        reply = d.request(start_message(params={"sampler": "TPESampl"}))
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertIn("did you mean 'TPESampler'?", reply["message"])
        reply = d.request(start_message(params={"options": {"n_startup_trial": 3}}))
        self.assertIn("(did you mean 'n_startup_trials'?", reply["message"])
        reply = d.request(typed(start_message(params={"sampler": "CmaEsSampler"}), form=FORM2))
        self.assertEqual(error_kind(reply), "unsupported")
        reply = d.request(typed(start_message(params={"sampler": "RandomSampler"}),
                                form={"objectives": 1, "constraints": 1, "noisy": False}))
        self.assertEqual(error_kind(reply), "unsupported")
        self.assertIn("RandomSampler takes no constraints_func", reply["message"])
        if importlib.util.find_spec("torch") is None:  # GPSampler imports it at trial 11
            reply = d.request(start_message(params={"sampler": "GPSampler"}))
            self.assertEqual(error_kind(reply), "unsupported")
            self.assertIn("GPSampler needs torch", reply["message"])

    def test_a_failed_evaluation_is_a_failed_trial(self):
        from optbench_plugin.adapters.optuna import Optuna as Adapted

        plugin = Adapted()
        d = Driver(plugin)
        d.request(start_message(dim=2, params={"sampler": "RandomSampler", "batch": 2}))
        reply = d.request({"type": "ask", "remaining": 10})
        d.request({"type": "tell", "ids": reply["ids"], "values": [1.0, None], "failed": [reply["ids"][1]]})
        self.assertEqual([t.state.name for t in plugin.study.trials], ["COMPLETE", "FAIL"])


class Cmaes(Adapter):
    library, extra = "cmaes", "cmaes"

    def driver(self):
        from optbench_plugin.adapters.cmaes import Cmaes

        return Driver(Cmaes())

    def test_selftest_cma_and_cmawm_with_ipop(self):
        self.assert_conforming("cmaes", "--budget", "300")
        self.assert_conforming("cmaes", "--param", "restarts=ipop", "--param", "method=CMAwM",
                               "--budget", "300")

    def test_ipop_doubles_the_population_and_none_finishes(self):
        # Flat values: the strategy stops once its generation count exceeds its tolfun
        # history of 10 + ceil(30 d / popsize) generations (the library's funhist_term).
        for restarts in ("ipop", "none"):
            d = self.driver()
            d.request(start_message(dim=2, params={"restarts": restarts}))
            sizes = []
            for _ in range(60):
                reply = d.request({"type": "ask", "remaining": 10**6})
                if not reply["points"]:
                    break
                sizes.append(len(reply["ids"]))
                d.request({"type": "tell", "ids": reply["ids"], "values": [1.0] * len(reply["ids"])})
            # popsize 4 + floor(3 ln 2) = 6: 10 + ceil(60 / 6) + 1 = 21 generations, then
            # popsize 12: 10 + ceil(60 / 12) + 1 = 16, then 24
            if restarts == "ipop":
                self.assertEqual(sizes[:38], [6] * 21 + [12] * 16 + [24])
            else:
                self.assertEqual(sizes, [6] * 21)

    def reference(self, make, evaluations, f):
        """The cmaes package's own loop (its README's): every point evaluated."""
        optimizer = make()
        points = []
        while len(points) + optimizer.population_size <= evaluations:
            solutions = []
            for _ in range(optimizer.population_size):
                asked = optimizer.ask()
                x_eval, x_tell = asked if isinstance(asked, tuple) else (asked, asked)
                points.append(x_eval.tolist())
                solutions.append((x_tell, f(x_eval.tolist())))
            optimizer.tell(solutions)
        return points

    def test_cma_and_cmawm_are_the_packages_own_loop(self):
        import cmaes
        import numpy

        lower, upper, x0 = [-5.0, -2.0, 0.0], [5.0, 2.0, 4.0], [1.5, -0.5, 3.0]
        bounds = numpy.array([lower, upper]).T
        cov = numpy.diag((numpy.array(upper) - numpy.array(lower)) ** 2)

        def f(x):
            return (x[0] - 1) ** 2 + 10 * x[1] ** 2 + (x[2] - 2) ** 2

        for domains in (None, ["integer", "continuous", "integer"]):
            start = typed(start_message(dim=3, budget=210), domains=domains, lower=lower,
                          upper=upper, x0=x0)
            got = drive(self.driver(), start, 210, lambda x: ([f(x)], []))
            if domains is None:
                def make():
                    return cmaes.CMA(mean=numpy.array(x0), sigma=0.25, bounds=bounds, cov=cov,
                                     seed=start["seed32"])
            else:
                def make():
                    return cmaes.CMAwM(mean=numpy.array(x0), sigma=0.25, bounds=bounds, cov=cov,
                                       steps=numpy.array([1.0, 0.0, 1.0]), seed=start["seed32"])
                for x in got:
                    self.assertEqual((x[0] % 1, x[2] % 1), (0.0, 0.0), x)
            self.assertEqual(got, self.reference(make, 210, f))
            self.assertEqual(len(got), 210)  # 30 generations of 4 + floor(3 ln 3) = 7

    def test_config_and_bad_pairings(self):
        d = self.driver()
        start = typed(start_message(dim=3), domains=["integer", "continuous", "continuous"])
        config = d.request(start)["config"]
        self.assertEqual(config["class"], "cmaes.CMAwM")
        self.assertEqual((config["steps"], config["population_size"]), ([1.0, 0.0, 0.0], 7))
        self.assertTrue(math.isclose(config["margin"], 1 / (3 * 7)))  # the library's 1 / (d lambda)
        self.assertEqual(config["cov"], [100.0, 100.0, 100.0])
        reply = d.request(dict(start, params={"method": "CMA"}))
        self.assertEqual(error_kind(reply), "unsupported")
        self.assertEqual(error_kind(d.request(start_message(params={"sigma0": 0}))), "invalid_params")


if __name__ == "__main__":
    import unittest

    unittest.main()
