#!/usr/bin/env python3
"""clients/python's IntentClient against a real intentd (tests/server/sites/crowd.json).

usage: test_client.py INTENTD SOURCE_DIR [rest|stream]
  rest   (default) every REST call and its errors
  stream WS /v1/stream; exits 77 (CTest's skip) when the websockets package is missing
"""
import math
import os
import sys
import unittest

INTENTD, SOURCE = sys.argv[1], sys.argv[2]
PART = sys.argv[3] if len(sys.argv) > 3 else "rest"
sys.path.insert(0, os.path.join(SOURCE, "clients", "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from intent_client import IntentClient, IntentError  # noqa: E402
from intentd_process import Intentd  # noqa: E402

TOKEN = "python-client-token"
SITE = os.path.join(SOURCE, "tests", "server", "sites", "crowd.json")


class ServerTest(unittest.TestCase):
    server: Intentd

    @classmethod
    def setUpClass(cls) -> None:
        cls.server = Intentd(INTENTD, ["--site", SITE], token=TOKEN)
        cls.server.wait_for_agents()

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()

    def client(self, token=TOKEN) -> IntentClient:
        return IntentClient(self.server.url, token=token)


class RestTest(ServerTest):
    def test_health_names_the_site(self):
        h = self.client().health()
        self.assertEqual(h["status"], "ok")
        self.assertEqual(h["site"], "test-crowd")
        self.assertEqual(h["cameras"], 2)

    def test_agents_have_posteriors_summing_to_one(self):
        agents = self.client().agents()
        self.assertGreater(len(agents), 0)
        goal_ids = {10, 11, 12, 13}
        for a in agents:
            self.assertEqual({g["id"] for g in a["goals"]}, goal_ids, a["id"])
            total = math.fsum(g["p"] for g in a["goals"])
            # Each probability is rounded to 1e-6 on the wire.
            self.assertAlmostEqual(total, 1.0, delta=len(a["goals"]) * 5e-7 + 1e-12, msg=a["id"])
            self.assertEqual(len(a["position"]), 2)

    def test_agent_by_id_has_history(self):
        c = self.client()
        # A robot keeps its id; a person's may change when its track is lost.
        first = next(a["id"] for a in c.agents() if a["kind"] == "robot")
        a = c.agent(first)
        self.assertEqual(a["id"], first)
        self.assertIn("history", a)
        self.assertEqual(sorted(a["history"]["goal_ids"]), [10, 11, 12, 13])

    def test_unknown_agent_is_404_with_the_server_message(self):
        with self.assertRaises(IntentError) as cm:
            self.client().agent("nobody")
        self.assertEqual(cm.exception.status, 404)
        self.assertIn("nobody", cm.exception.error)
        self.assertIn("404", str(cm.exception))

    def test_goals_are_the_site_goals(self):
        goals = self.client().goals()
        self.assertEqual([g["id"] for g in goals], [10, 11, 12, 13])
        self.assertEqual(goals[0]["name"], "north-west")
        self.assertEqual(goals[0]["position"], [1.5, 6.5])

    def test_cameras_report_their_status(self):
        cams = {c["id"]: c for c in self.client().cameras()}
        self.assertEqual(set(cams), {"overhead", "door"})
        self.assertEqual(cams["overhead"]["status"], "live")
        self.assertEqual(cams["door"]["source"], "external")

    def test_bad_token_is_401(self):
        c = self.client(token="wrong")
        with self.assertRaises(IntentError) as cm:
            c.set_goals(self.client().goals())
        self.assertEqual(cm.exception.status, 401)
        self.assertIn("token", cm.exception.error)
        with self.assertRaises(IntentError) as cm:
            self.client(token=None).post_detections("door", 1.0, [[6.0, 4.0]])
        self.assertEqual(cm.exception.status, 401)

    def test_schema_violation_names_the_json_path(self):
        with self.assertRaises(IntentError) as cm:
            self.client().post_detections("door", 1.0, [[6.0]])
        self.assertEqual(cm.exception.status, 400)
        self.assertEqual(cm.exception.path, "/points/0")
        with self.assertRaises(IntentError) as cm:
            self.client().post_detections("no-such-camera", 1.0, [[6.0, 4.0]])
        self.assertEqual(cm.exception.path, "/camera")

    def test_detections_with_the_token_are_accepted(self):
        self.assertEqual(self.client().post_detections("door", 2.0, [[6.0, 4.0], [5.0, 3.0]]),
                         {"accepted": 2, "camera": "door"})

    def test_robots_are_listed_and_commands_name_the_status(self):
        # The crowd site's robots r1 and r2 are the simulated world's: listed, but they take no
        # commands (409); an unknown robot is a 404. Both surface as IntentError with the status.
        c = self.client()
        robots = c.robots()
        self.assertEqual(sorted(r["id"] for r in robots), ["r1", "r2"])
        self.assertTrue(all(r["source"] == "simulated" for r in robots))
        with self.assertRaises(IntentError) as cm:
            c.send_goal("no-such-robot", (5.0, 4.0))
        self.assertEqual(cm.exception.status, 404)
        self.assertIn("no-such-robot", str(cm.exception))
        with self.assertRaises(IntentError) as cm:
            c.stop("r1")
        self.assertEqual(cm.exception.status, 409)

    def test_send_goal_needs_exactly_one_target(self):
        with self.assertRaises(ValueError):
            self.client().send_goal("r1")
        with self.assertRaises(ValueError):
            self.client().send_goal("r1", (1.0, 2.0), goal=10)

    def test_unreachable_server_is_intent_error_without_status(self):
        with self.assertRaises(IntentError) as cm:
            IntentClient("http://127.0.0.1:1", timeout_s=2).health()
        self.assertIsNone(cm.exception.status)
        self.assertIn("cannot reach", str(cm.exception))

    def test_stream_without_websockets_says_what_to_install(self):
        saved = sys.modules.get("websockets")
        sys.modules["websockets"] = None  # makes `import websockets` fail
        try:
            with self.assertRaises(ImportError) as cm:
                next(self.client().stream())
        finally:
            if saved is None:
                del sys.modules["websockets"]
            else:
                sys.modules["websockets"] = saved
        self.assertIn("python3-websockets", str(cm.exception))

    def test_bad_url_is_refused(self):
        with self.assertRaises(ValueError):
            IntentClient("localhost:8080")


class StreamTest(ServerTest):
    def test_stream_of_an_unreachable_server_is_intent_error(self):
        with self.assertRaises(IntentError) as cm:
            next(IntentClient("http://127.0.0.1:1").stream(timeout_s=2))
        self.assertIn("WebSocket connect failed", str(cm.exception))

    def test_stream_yields_ticks(self):
        known = {a["id"] for a in self.client().agents()}
        stream = self.client().stream()
        ticks = []
        for message in stream:
            self.assertEqual(message["type"], "tick")
            ticks.append(message)
            if len(ticks) == 3:
                break
        stream.close()
        self.assertLess(ticks[0]["tick"], ticks[2]["tick"])
        self.assertTrue(known & {a["id"] for m in ticks for a in m["agents"]})

    def test_subscription_narrows_the_stream(self):
        first = next(a["id"] for a in self.client().agents() if a["kind"] == "robot")
        stream = self.client().stream({"agents": [first], "fields": ["position"], "rate_hz": 5})
        message = next(stream)  # sent in the connection's query: the first message is narrowed already
        stream.close()
        self.assertEqual(message["type"], "tick")
        self.assertLessEqual({a["id"] for a in message["agents"]}, {first})
        self.assertTrue(all(set(a) <= {"id", "position"} for a in message["agents"]))
        self.assertNotIn("tracks", message)

    def test_compact_stream_gives_agents_in_metres(self):
        try:
            import cbor2  # noqa: F401
        except ImportError:
            self.skipTest("python3-cbor2 is not installed")
        known = {a["id"]: a for a in self.client().agents()}
        stream = self.client().stream(encoding="compact", region=(-100, -100, 100, 100))
        ticks = [next(stream) for _ in range(3)]
        stream.close()
        self.assertTrue(all(m["type"] == "tick" for m in ticks))
        agents = ticks[-1]["agents"]
        self.assertTrue(agents)
        self.assertTrue(known.keys() & {a["id"] for a in agents})
        for a in agents:
            self.assertEqual(len(a["position"]), 2)
            self.assertAlmostEqual(sum(g["p"] for g in a["goals"]), 1.0, delta=0.05)

if __name__ == "__main__":
    if PART == "stream":
        try:
            import websockets  # noqa: F401
        except ImportError:
            print(f"SKIP: {sys.executable} has no websockets package (Debian: python3-websockets)")
            sys.exit(77)
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(StreamTest if PART == "stream" else RestTest)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
