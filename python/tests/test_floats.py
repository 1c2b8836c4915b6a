"""Floats cross the channel bit for bit (protocol section 1, Numbers)."""

import json
import math
import random
import struct
import unittest

from optbench_plugin import Optimizer
from optbench_plugin.channel import encode

from support import Driver, start_message

SPECIAL = [0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 2.225073858507201e-308,
           1e308, 1.7976931348623157e308, -1.7976931348623157e308, 0.1, 1 / 3, 1e-300,
           123456789.123456789, 2.0 ** 52 + 1, 9007199254740993.0]


def bits(x):
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def random_doubles(n, seed=1):
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        x = struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0]
        if math.isfinite(x):
            out.append(x)
    return out


class RoundTrip(unittest.TestCase):
    def assert_bits(self, sent, got):
        self.assertEqual([bits(x) for x in sent], [bits(x) for x in got])

    def test_special_values_round_trip(self):
        line = encode({"type": "t", "v": SPECIAL})
        self.assert_bits(SPECIAL, json.loads(line)["v"])

    def test_negative_zero_keeps_its_sign(self):
        self.assertEqual(encode({"v": -0.0}), b'{"v":-0.0}\n')
        self.assertEqual(math.copysign(1.0, json.loads(encode({"v": -0.0}))["v"]), -1.0)

    def test_random_doubles_round_trip(self):
        xs = random_doubles(20000)
        self.assert_bits(xs, json.loads(encode({"v": xs}))["v"])

    def test_non_finite_numbers_are_refused(self):
        for x in (math.nan, math.inf, -math.inf):
            with self.assertRaises(ValueError):
                encode({"v": x})

    def test_one_line_compact(self):
        line = encode({"type": "ok", "s": "a\nb"})
        self.assertEqual(line, b'{"type":"ok","s":"a\\nb"}\n')


class Echo(Optimizer):
    """Asks the values it is given as a point, and records what tell receives."""

    params = {}

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.queue = list(self.points)
        self.told = []
        return {}

    def ask(self, remaining):
        return [self.queue.pop(0)] if self.queue else []

    def tell(self, points, values, failed):
        self.told += values


class ThroughTheSession(unittest.TestCase):
    def test_points_and_values_keep_their_bits(self):
        xs = SPECIAL + random_doubles(200, seed=2)
        xs = [x for x in xs if abs(x) <= 1e308]
        plugin = Echo()
        plugin.points = [[x] for x in xs]
        d = Driver(plugin)
        d.request(start_message(dim=1, lower=-1e308, upper=1e308))
        for x in xs:
            reply = d.request({"type": "ask", "remaining": 10})
            self.assertEqual(bits(reply["points"][0][0]), bits(x))
            d.request({"type": "tell", "ids": reply["ids"], "values": [x]})
        self.assertEqual([bits(v) for v in plugin.told], [bits(x) for x in xs])


if __name__ == "__main__":
    unittest.main()
