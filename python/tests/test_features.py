"""The optional protocol features (docs/protocol.md section 1): packed vectors and
tell_ask change how numbers cross the channel, never the numbers."""

import base64
import math
import os
import struct
import unittest
from unittest import mock

from optbench_plugin.adapters.random_search import RandomSearch
from optbench_plugin.packed import pack, unpack
from optbench_plugin.problems.quadratic import Quadratic

from support import HELLO, Driver, start_message

FEATURES = ["packed", "tell_ask"]


def floats(text):
    """Decode a packed string independently of the package: base64, then "<d" each."""
    data = base64.b64decode(text)
    return [struct.unpack("<d", data[i : i + 8])[0] for i in range(0, len(data), 8)]


class Packing(unittest.TestCase):
    def test_a_known_encoding(self):
        # 1.0 = 0x3ff0000000000000 and -2.5 = 0xc004000000000000, little-endian, base64.
        self.assertEqual(pack([1.0, -2.5]), "AAAAAAAA8D8AAAAAAAAEwA==")

    def test_every_bit_round_trips(self):
        odd = [0.1, -0.0, 5e-324, 1.7976931348623157e308, math.inf]
        back = unpack(pack(odd), "x")
        self.assertEqual([struct.pack("<d", v) for v in back], [struct.pack("<d", v) for v in odd])

    def test_malformed_strings_are_named(self):
        with self.assertRaisesRegex(ValueError, "x holds 3 bytes"):
            unpack("AAAA", "x")
        with self.assertRaisesRegex(ValueError, "x is not base64"):
            unpack("not base64!", "x")
        with self.assertRaisesRegex(ValueError, "not a packed string"):
            unpack([1.0], "x")


class Negotiation(unittest.TestCase):
    def test_the_offered_features_it_knows_are_taken(self):
        reply = Driver(RandomSearch()).request(dict(HELLO, features=FEATURES + ["future"]))
        self.assertEqual(
            reply["capabilities"],
            {"reusable": True, "check": True, "packed": True, "tell_ask": True},
        )

    def test_nothing_offered_nothing_taken(self):
        self.assertEqual(
            Driver(RandomSearch()).request(HELLO)["capabilities"], {"reusable": True, "check": True}
        )

    def test_the_environment_can_turn_them_off(self):
        with mock.patch.dict(os.environ, {"OPTBENCH_PLUGIN_PLAIN": "1"}):
            reply = Driver(RandomSearch()).request(dict(HELLO, features=FEATURES))
        self.assertEqual(reply["capabilities"], {"reusable": True, "check": True})

    def test_a_problem_takes_packed_only(self):
        hello = dict(HELLO, role="problem", features=FEATURES)
        self.assertEqual(
            Driver(Quadratic()).request(hello)["capabilities"], {"reusable": True, "packed": True}
        )


def trace(features, generations=4):
    """The points of a random-search run, told f = sum(x), through the given features."""
    d = Driver(RandomSearch())
    d.request(dict(HELLO, features=features))
    assert d.request(start_message(dim=3, params={"batch": 5}))["type"] == "started"
    points, reply = [], d.request({"type": "ask", "remaining": 1000})
    for g in range(generations):
        assert reply["type"] == "points", reply
        if "packed" in reply:
            flat = floats(reply["packed"])
            gen = [flat[i : i + 3] for i in range(0, len(flat), 3)]
        else:
            gen = reply["points"]
        points += gen
        values = [sum(x) for x in gen]
        tell = {"type": "tell", "ids": reply["ids"]}
        if "packed" in features:
            tell["packed_values"] = base64.b64encode(struct.pack("<5d", *values)).decode()
        else:
            tell["values"] = values
        if "tell_ask" in features:
            tell["ask"] = {"remaining": 1000 - len(points)}
            reply = d.request(tell)
        else:
            assert d.request(tell) == {"type": "ok"}
            reply = d.request({"type": "ask", "remaining": 1000 - len(points)})
    return points


class SameNumbers(unittest.TestCase):
    def test_every_combination_gives_the_points_of_plain_json(self):
        plain = trace([])
        self.assertEqual(len(plain), 20)
        for features in (["packed"], ["tell_ask"], FEATURES):
            self.assertEqual(trace(features), plain, features)

    def test_packed_values_reach_the_optimiser_with_non_finite_as_inf(self):
        told = []

        class Spy(RandomSearch):
            def tell(self, points, values, failed):
                told.append(values)

        d = Driver(Spy())
        d.request(dict(HELLO, features=FEATURES))
        d.request(start_message(dim=2, params={"batch": 3}))
        ids = d.request({"type": "ask", "remaining": 9})["ids"]
        packed = pack([2.5, math.nan, -math.inf])
        reply = d.request({"type": "tell", "ids": ids, "packed_values": packed})
        self.assertEqual(reply, {"type": "ok"})
        self.assertEqual(told, [[2.5, math.inf, math.inf]])

    def test_tell_with_ask_is_refused_when_not_offered(self):
        d = Driver(RandomSearch())
        d.request(HELLO)
        d.request(start_message(dim=2))
        ids = d.request({"type": "ask", "remaining": 9})["ids"]
        reply = d.request({"type": "tell", "ids": ids, "values": [1.0] * len(ids), "ask": {}})
        self.assertEqual(reply["kind"], "internal")
        self.assertIn("tell_ask was not offered", reply["message"])

    def test_a_problem_evaluates_packed_points_as_plain_ones(self):
        points = [[0.5, -1.0], [2.0, 0.25], [0.0, 0.0]]
        results = []
        for features in ([], ["packed"]):
            d = Driver(Quadratic())
            d.request(dict(HELLO, role="problem", features=features))
            d.request({"type": "define", "params": {"dim": 2, "center": 0.5}})
            request = {"type": "evaluate", "quality": False}
            if features:
                request["packed_points"] = pack([c for x in points for c in x])
            else:
                request["points"] = points
            reply = d.request(request)
            results.append(floats(reply["packed"]) if features else reply["values"])
        # f = |x - c|^2 with c = 0.5, by hand.
        self.assertEqual(results[0], [0.0 + 2.25, 2.25 + 0.0625, 0.25 + 0.25])
        self.assertEqual(results[1], results[0])


if __name__ == "__main__":
    unittest.main()
