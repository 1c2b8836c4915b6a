"""A plugin started by hand says it must be started by optbench."""

import json
import os
import subprocess
import unittest

from optbench_plugin.channel import encode

from support import HELLO, HERE, PYTHON, python_path, start_message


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



class StdinStdoutAsChannel(unittest.TestCase):
    def test_prints_cannot_reach_a_channel_on_descriptor_1(self):
        env = dict(python_path(), OPTBENCH_PROTOCOL_IN="0", OPTBENCH_PROTOCOL_OUT="1")
        requests = [HELLO, start_message(), {"type": "ask", "remaining": 10}]
        result = subprocess.run([PYTHON, os.path.join(HERE, "plugins", "messy.py")], env=env,
                                input=b"".join(map(encode, requests)), capture_output=True,
                                timeout=60)
        self.assertEqual(result.returncode, 0, result.stderr)
        replies = [json.loads(line) for line in result.stdout.splitlines()]
        self.assertEqual([r["type"] for r in replies], ["hello", "started", "points"])
        self.assertIn(b"banner of a library that prints", result.stderr)
        self.assertIn(b"C code writing on descriptor 1", result.stderr)


if __name__ == "__main__":
    unittest.main()
