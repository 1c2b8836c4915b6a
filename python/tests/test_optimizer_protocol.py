"""The Optimizer base class speaks the protocol (docs/protocol.md sections 2-5)."""

import json
import math
import os
import random
import threading
import unittest

from optbench_plugin import InvalidParams, Optimizer, serve
from optbench_plugin.channel import Channel, encode

from support import HELLO, Driver, start_message


class Recorder(Optimizer):
    """A small optimiser that records every call; ``batch`` points per ask."""

    name = "recorder"
    version = "1.2.3"
    params = {"batch": 2, "fail": None}

    def __init__(self):
        self.calls = []

    def start(self, dim, lower, upper, x0, seed, seed32, budget, params):
        self.calls.append(("start", seed32, params))
        if params["fail"] == "start":
            raise InvalidParams("fail=start was asked")
        self.dim, self.params = dim, params
        return {"batch": params["batch"]}

    def ask(self, remaining):
        self.calls.append(("ask", remaining))
        fail = self.params["fail"]
        if fail == "ask":
            return 1 / 0
        if fail == "nan":
            return [[math.nan] * self.dim]
        if fail == "short":
            return [[0.0] * (self.dim - 1)]
        if fail == "outside":
            return [[6.0] * self.dim]
        if fail == "string":
            return [["0.5"] * self.dim]
        return [[random.uniform(-1, 1) for _ in range(self.dim)] for _ in range(self.params["batch"])]

    def tell(self, points, values, failed):
        self.calls.append(("tell", points, values, failed))

    def stop(self, reason):
        self.calls.append(("stop", reason))


def error_kind(reply):
    assert reply["type"] == "error", reply
    assert "\n" not in reply["message"]
    return reply["kind"]


class Hello(unittest.TestCase):
    def setUp(self):
        self.d = Driver(Recorder())

    def test_identity_and_parameters(self):
        reply = self.d.request(HELLO)
        self.assertEqual(reply["type"], "hello")
        self.assertEqual(reply["protocol"], 1)
        self.assertEqual((reply["name"], reply["version"]), ("recorder", "1.2.3"))
        self.assertIn("python", reply["libraries"])
        self.assertEqual(reply["params"], {"batch": 2, "fail": None})
        self.assertEqual(reply["capabilities"], {"reusable": True, "check": True})

    def test_picks_1_from_a_wider_range(self):
        self.assertEqual(self.d.request(dict(HELLO, protocol=[0, 7]))["protocol"], 1)

    def test_version_outside_the_range_is_unsupported(self):
        reply = self.d.request(dict(HELLO, protocol=[2, 3]))
        self.assertEqual(error_kind(reply), "unsupported")
        self.assertEqual(reply["message"], "plugin speaks 1, optbench supports 2..3")

    def test_malformed_protocol_field(self):
        self.assertEqual(error_kind(self.d.request(dict(HELLO, protocol=1))), "internal")

    def test_other_role_is_refused(self):
        self.assertEqual(error_kind(self.d.request(dict(HELLO, role="problem"))), "role")

    def test_missing_role_and_unknown_fields_are_accepted(self):
        message = {k: v for k, v in HELLO.items() if k != "role"}
        message["future_field"] = {"x": 1}
        self.assertEqual(self.d.request(message)["type"], "hello")


class Run(unittest.TestCase):
    def setUp(self):
        self.plugin = Recorder()
        self.d = Driver(self.plugin)
        self.d.request(HELLO)

    def test_started_carries_config_and_seed32_as_library_seed(self):
        start = start_message()
        reply = self.d.request(start)
        self.assertEqual(reply, {"type": "started", "config": {"batch": 2},
                                 "library_seed": start["seed32"]})
        self.assertEqual(self.plugin.calls[0], ("start", start["seed32"], {"batch": 2, "fail": None}))

    def test_ids_count_from_zero_per_run(self):
        self.d.request(start_message())
        first = self.d.request({"type": "ask", "remaining": 10})
        self.assertEqual(first["ids"], [0, 1])
        self.d.request({"type": "tell", "ids": [0, 1], "values": [1.0, 2.0]})
        self.assertEqual(self.d.request({"type": "ask", "remaining": 8})["ids"], [2, 3])
        self.assertEqual(self.d.request({"type": "stop", "reason": "budget"}), {"type": "stopped"})
        self.d.request(start_message())
        self.assertEqual(self.d.request({"type": "ask", "remaining": 10})["ids"], [0, 1])

    def test_null_becomes_inf_and_failed_ids_become_flags(self):
        self.d.request(start_message(params={"batch": 3}))
        asked = self.d.request({"type": "ask", "remaining": 10})
        reply = self.d.request({"type": "tell", "ids": [0, 1, 2], "values": [1.5, None, None],
                                "failed": [2]})
        self.assertEqual(reply, {"type": "ok"})
        _, points, values, failed = self.plugin.calls[-1]
        self.assertEqual(points, asked["points"])
        self.assertEqual(values, [1.5, math.inf, math.inf])
        self.assertEqual(failed, [False, False, True])

    def test_tell_must_carry_the_ids_of_the_last_generation(self):
        self.d.request(start_message())
        self.assertEqual(error_kind(self.d.request({"type": "tell", "ids": [], "values": []})),
                         "internal")
        self.d.request({"type": "ask", "remaining": 10})
        for ids in ([1, 0], [0], [0, 1, 2]):
            reply = self.d.request({"type": "tell", "ids": ids, "values": [1.0] * len(ids)})
            self.assertEqual(error_kind(reply), "internal")
        reply = self.d.request({"type": "tell", "ids": [0, 1], "values": [1.0]})
        self.assertEqual(error_kind(reply), "internal")
        reply = self.d.request({"type": "tell", "ids": [0, 1], "values": [1.0, 2.0], "failed": [7]})
        self.assertEqual(error_kind(reply), "internal")
        self.assertEqual(self.d.request({"type": "tell", "ids": [0, 1], "values": [1.0, 2.0]}),
                         {"type": "ok"})

    def test_a_truncated_generation_is_never_told_and_a_new_ask_is_refused(self):
        self.d.request(start_message())
        self.d.request({"type": "ask", "remaining": 1})
        self.assertEqual(error_kind(self.d.request({"type": "ask", "remaining": 1})), "internal")
        self.assertEqual(self.d.request({"type": "stop", "reason": "budget"}), {"type": "stopped"})
        self.assertEqual(self.plugin.calls[-1], ("stop", "budget"))

    def test_ask_outside_a_run(self):
        self.assertEqual(error_kind(self.d.request({"type": "ask", "remaining": 1})), "internal")

    def test_remaining_reaches_the_optimizer(self):
        self.d.request(start_message())
        self.d.request({"type": "ask", "remaining": 17})
        self.assertEqual(self.plugin.calls[-1], ("ask", 17))

    def test_start_without_stop_stops_the_old_run(self):
        self.d.request(start_message())
        self.d.request(start_message())
        self.assertEqual([c[0] for c in self.plugin.calls], ["start", "stop", "start"])
        self.assertEqual(self.plugin.calls[1], ("stop", "cancelled"))

    def test_stop_outside_a_run_is_harmless(self):
        self.assertEqual(self.d.request({"type": "stop", "reason": "cancelled"}), {"type": "stopped"})
        self.assertEqual(self.plugin.calls, [])

    def test_random_is_seeded_before_start(self):
        a = self.d.run(start_message(), 20)
        b = self.d.run(start_message(), 20)
        c = self.d.run(start_message(seed=12345), 20)
        self.assertEqual(a, b)
        self.assertNotEqual(a, c)


class Errors(unittest.TestCase):
    def setUp(self):
        self.d = Driver(Recorder())

    def start(self, **params):
        return self.d.request(start_message(params=params))

    def test_unknown_type(self):
        self.assertEqual(error_kind(self.d.request({"type": "evaluate"})), "unsupported")
        self.assertEqual(error_kind(self.d.request({"no": "type"})), "unsupported")

    def test_not_json_and_not_an_object(self):
        self.assertEqual(error_kind(self.d.request(b"{not json")), "internal")
        self.assertEqual(error_kind(self.d.request(b"[1, 2]")), "internal")

    def test_invalid_params_from_start(self):
        reply = self.start(fail="start")
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertEqual(reply["message"], "fail=start was asked")

    def test_unknown_parameter_names_the_allowed_ones(self):
        reply = self.start(bach=3)
        self.assertEqual(error_kind(reply), "invalid_params")
        self.assertIn("'bach'", reply["message"])
        self.assertIn("batch, fail", reply["message"])

    def test_exception_in_ask_is_a_library_error(self):
        self.start(fail="ask")
        reply = self.d.request({"type": "ask", "remaining": 5})
        self.assertEqual(error_kind(reply), "library")
        self.assertIn("ZeroDivisionError", reply["message"])

    def test_bad_points_are_internal_errors_not_bad_messages(self):
        for fail, words in (("nan", "not a finite number"), ("short", "has 2 coordinates"),
                            ("outside", "outside"), ("string", "not a finite number")):
            self.start(fail=fail)
            reply = self.d.request({"type": "ask", "remaining": 5})
            self.assertEqual(error_kind(reply), "internal", fail)
            self.assertIn(words, reply["message"])

    def test_bad_start_fields(self):
        for change in ({"dim": 0}, {"lower": [0.0]}, {"x0": [9.0, 0.0, 0.0]}, {"seed32": 0},
                       {"lower": [1.0] * 3, "upper": [0.0] * 3}, {"params": [1]}):
            message = dict(start_message(), **change)
            self.assertEqual(error_kind(self.d.request(message)), "internal", change)

    def test_config_must_be_json(self):
        class BadConfig(Recorder):
            def start(self, *args):
                return {"sigma": math.nan}

        reply = Driver(BadConfig()).request(start_message())
        self.assertEqual(error_kind(reply), "internal")


class ServeOverPipes(unittest.TestCase):
    def test_full_exchange_then_end_of_file(self):
        req_r, req_w = os.pipe()
        rep_r, rep_w = os.pipe()
        result = {}

        def body():
            result["status"] = serve(Recorder(), Channel(req_r, rep_w))

        thread = threading.Thread(target=body)
        thread.start()
        requests = [HELLO, start_message(), {"type": "ask", "remaining": 4},
                    {"type": "tell", "ids": [0, 1], "values": [0.5, None], "failed": [1]},
                    {"type": "stop", "reason": "budget"}]
        replies = []
        with os.fdopen(req_w, "wb") as out, os.fdopen(rep_r, "rb") as inp:
            for message in requests:
                out.write(encode(message))
                out.flush()
                replies.append(json.loads(inp.readline()))
        thread.join(10)
        os.close(req_r)
        os.close(rep_w)
        self.assertEqual([r["type"] for r in replies], ["hello", "started", "points", "ok", "stopped"])
        self.assertEqual(result["status"], 0)


if __name__ == "__main__":
    unittest.main()
