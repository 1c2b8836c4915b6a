"""Round two of the protocol additions: the optional ``check`` message (values refused
before any run, with the nearest valid name), ``hello.files`` (the module files hashed
into the identity), ``started.library_seed_at``, and the packaging's stated minimum."""

import os
import re
import unittest

from optbench_plugin.adapters.random_search import RandomSearch

from support import HELLO, Driver, start_message

PYTHON_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Check(unittest.TestCase):
    def test_check_refuses_a_bad_value_and_accepts_a_good_one_without_changing_state(self):
        d = Driver(RandomSearch())
        self.assertTrue(d.request(HELLO)["capabilities"]["check"])
        bad = d.request({"type": "check", "params": {"batch": 0}})
        self.assertEqual((bad["type"], bad["kind"]), ("error", "invalid_params"))
        self.assertEqual(bad["message"], "batch must be an integer >= 1, not 0")
        self.assertEqual(d.request({"type": "check", "params": {"batch": 3}}), {"type": "checked"})
        # No run was started by the check: an ask is still outside a run.
        self.assertEqual(d.request({"type": "ask", "remaining": 1})["type"], "error")

    def test_an_unknown_name_is_refused_with_the_nearest_one(self):
        reply = Driver(RandomSearch()).request({"type": "check", "params": {"bacth": 2}})
        self.assertEqual(reply["kind"], "invalid_params")
        self.assertEqual(
            reply["message"], "unknown parameter 'bacth' (did you mean 'batch'?) (allowed: batch)"
        )


class Identity(unittest.TestCase):
    def test_hello_declares_the_package_modules_and_the_plugin_s_own(self):
        import optbench_plugin

        files = Driver(RandomSearch()).request(HELLO)["files"]
        # The package that runs: this checkout's, or the copy installed in a venv.
        package = os.path.dirname(os.path.abspath(optbench_plugin.__file__))
        expected = sorted(
            os.path.join(root, n)
            for root, _, names in os.walk(package)
            for n in names
            if n.endswith(".py")
        )
        self.assertEqual(files, expected)
        self.assertIn(os.path.join(package, "adapters", "random_search.py"), files)

    def test_started_says_where_the_library_seed_sits(self):
        d = Driver(RandomSearch())
        reply = d.request(start_message())
        self.assertEqual(reply["library_seed_at"], ["seed"])
        self.assertEqual(reply["config"]["seed"], reply["library_seed"])


class Packaging(unittest.TestCase):
    def test_pyproject_states_a_setuptools_that_builds_a_wheel_by_itself(self):
        # setuptools took bdist_wheel in from the wheel project in 70.1.0 (its changelog,
        # "Adopted the bdist_wheel command from the wheel project"); before it,
        # `pip install --no-build-isolation` without `wheel` fails.
        with open(os.path.join(PYTHON_DIR, "pyproject.toml")) as f:
            text = f.read()
        minimum = re.search(r'requires = \["setuptools>=([0-9.]+)"\]', text).group(1)
        self.assertGreaterEqual(tuple(map(int, minimum.split("."))), (70, 1))
        with open(os.path.join(PYTHON_DIR, "README.md")) as f:
            readme = f.read()
        self.assertIn("setuptools>=%s" % minimum, readme)
        self.assertIn("export PYTHONPATH=/path/to/optbench/python", readme)


if __name__ == "__main__":
    unittest.main()
