"""Every reply the package writes, plain and with the optional features, is valid under
docs/protocol.schema.json (checked with jsonschema where it is installed)."""

import json
import os
import unittest

from optbench_plugin.adapters.random_search import RandomSearch
from optbench_plugin.packed import pack
from optbench_plugin.problems.quadratic import Quadratic

from support import HELLO, Driver, start_message

try:
    import jsonschema
except ImportError:  # the package itself needs only the standard library
    jsonschema = None

SCHEMA = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "protocol.schema.json")


@unittest.skipIf(jsonschema is None, "jsonschema is not installed")
class Schema(unittest.TestCase):
    def setUp(self):
        with open(SCHEMA) as f:
            schema = json.load(f)
        jsonschema.Draft202012Validator.check_schema(schema)
        self.validator = jsonschema.Draft202012Validator(schema)

    def valid(self, message):
        errors = [e.message for e in self.validator.iter_errors(message)]
        self.assertEqual(errors, [], message)
        return message

    def test_optimizer_messages_both_ways(self):
        for features in ([], ["packed", "tell_ask"]):
            d = Driver(RandomSearch())
            hello = self.valid(dict(HELLO, features=features))
            self.valid(d.request(hello))
            start = self.valid(start_message(dim=2, params={"batch": 3}))
            self.valid(d.request(start))
            points = self.valid(d.request(self.valid({"type": "ask", "remaining": 9})))
            tell = {"type": "tell", "ids": points["ids"]}
            if features:
                tell.update(packed_values=pack([1.0, 2.0, 3.0]), ask={"remaining": 6})
                self.assertEqual(self.valid(d.request(self.valid(tell)))["type"], "points")
            else:
                tell["values"] = [1.0, None, 3.0]
                self.assertEqual(self.valid(d.request(self.valid(tell))), {"type": "ok"})
            self.valid(d.request(self.valid({"type": "stop", "reason": "budget"})))

    def test_problem_messages_both_ways(self):
        for features in ([], ["packed"]):
            d = Driver(Quadratic())
            self.valid(d.request(self.valid(dict(HELLO, role="problem", features=features))))
            define = self.valid({"type": "define", "params": {"dim": 2}})
            self.valid(d.request(define))
            request = {"type": "evaluate", "quality": True}
            if features:
                request["packed_points"] = pack([0.5, 1.0])
            else:
                request["points"] = [[0.5, 1.0]]
            self.valid(d.request(self.valid(request)))

    def test_typed_messages_both_ways(self):
        from test_typed import DOMAINS, Constrained, Rounded, typed_start

        d = Driver(Rounded())
        self.valid(d.request(self.valid(HELLO)))
        form = {"objectives": 2, "constraints": 1, "noisy": False}
        self.valid(d.request(self.valid(typed_start(domains=DOMAINS, form=form))))
        points = self.valid(d.request({"type": "ask", "remaining": 9}))
        tell = {"type": "tell", "ids": points["ids"], "values": [1.0, None],
                "objectives": [[1.0, 2.0], [None, 3.0]], "constraints": [[-1.0], [0.5]]}
        self.assertEqual(self.valid(d.request(self.valid(tell))), {"type": "ok"})
        bad = typed_start(domains=["integer", {"categorical": ["a"]}, "real"])
        self.assertTrue(list(self.validator.iter_errors(bad)))
        p = Driver(Constrained())
        self.valid(p.request(dict(HELLO, role="problem")))
        self.valid(p.request({"type": "define", "params": {"noisy": True}}))
        ev = {"type": "evaluate", "quality": False, "points": [[2.0, 1.0]], "noise_seed": 3}
        self.valid(p.request(self.valid(ev)))

    def test_an_error_reply_and_a_message_with_both_forms(self):
        d = Driver(RandomSearch())
        self.valid(d.request({"type": "hello", "protocol": [2, 3], "role": "optimizer"}))
        both = {"type": "points", "ids": [0], "points": [[1.0]], "packed": pack([1.0])}
        self.assertTrue(list(self.validator.iter_errors(both)))


if __name__ == "__main__":
    unittest.main()
