"""A plugin started by hand says it must be started by optbench."""

import subprocess
import unittest

from support import PYTHON, python_path


def run_plugin(env_extra=None):
    env = python_path()
    env.pop("OPTBENCH_PROTOCOL_IN", None)
    env.pop("OPTBENCH_PROTOCOL_OUT", None)
    env.update(env_extra or {})
    return subprocess.run([PYTHON, "-m", "optbench_plugin.adapters.random_search"], env=env,
                          stdin=subprocess.DEVNULL, capture_output=True, timeout=60)


class WithoutOptbench(unittest.TestCase):
    def test_missing_descriptors(self):
        result = run_plugin()
        self.assertEqual(result.returncode, 2)
        self.assertIn(b"must be started by optbench", result.stderr)
        self.assertEqual(result.stdout, b"")

    def test_environment_names_a_closed_descriptor(self):
        result = run_plugin({"OPTBENCH_PROTOCOL_IN": "57", "OPTBENCH_PROTOCOL_OUT": "58"})
        self.assertEqual(result.returncode, 2)
        self.assertIn(b"OPTBENCH_PROTOCOL_IN=57 names a descriptor that is not open", result.stderr)

    def test_environment_is_not_a_number(self):
        result = run_plugin({"OPTBENCH_PROTOCOL_IN": "three"})
        self.assertIn(b"is not a descriptor number", result.stderr)


if __name__ == "__main__":
    unittest.main()
