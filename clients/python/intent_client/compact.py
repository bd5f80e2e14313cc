"""The compact form of WS /v1/stream (?encoding=compact) turned back into agents in metres.

Each message is a CBOR map whose agent members are changes of integers at fixed resolutions
since the last message (docs/api.md, "Compact stream"); CompactState holds what the server
believes this client holds and gives each message as a "tick" like the JSON stream's.
"""
from __future__ import annotations

from typing import Any, Dict, List

Json = Dict[str, Any]

_MEMBERS = ("p", "v", "c", "g", "m", "t", "path", "cmd")


class CompactState:
    def __init__(self) -> None:
        self.held: Dict[str, Dict[str, List[int]]] = {}
        self.kind: Dict[str, str] = {}
        self.goals: List[int] = []
        self.scale: Dict[str, float] = {}

    def apply(self, message: Json) -> Json:
        """One compact message in, the agents the client now holds out (a "tick" message)."""
        if message.get("type") == "key":
            self.held.clear()
            self.kind.clear()
            self.goals = list(message["goals"])
            self.scale = dict(message["scale"])
        elif not self.scale:
            raise ValueError("a compact delta before any key message")
        for agent in message["agents"]:
            held = self.held.setdefault(agent["id"], {})
            if "kind" in agent:
                self.kind[agent["id"]] = agent["kind"]
            for key in _MEMBERS:
                if key not in agent:
                    continue
                changes = agent[key]
                old = held.get(key)
                if old is None or len(old) != len(changes):
                    old = [0] * len(changes)
                held[key] = [a + b for a, b in zip(old, changes)]
        for gone in message["gone"]:
            self.held.pop(gone, None)
            self.kind.pop(gone, None)
        return {"type": "tick", "tick": message["tick"], "stamp": message["stamp"],
                "inference_stamp": message["inference_stamp"],
                "agents": [self._agent(i, h) for i, h in self.held.items()]}

    def _agent(self, agent_id: str, held: Dict[str, List[int]]) -> Json:
        s = self.scale
        out: Json = {"id": agent_id}
        if agent_id in self.kind:
            out["kind"] = self.kind[agent_id]
        if "p" in held:
            out["position"] = [q * s["position_m"] for q in held["p"]]
        if "v" in held:
            out["velocity"] = [q * s["velocity_mps"] for q in held["v"]]
        if "c" in held:
            xx, xy, yy = (q * s["covariance_m2"] for q in held["c"])
            out["covariance"] = [[xx, xy], [xy, yy]]
        if "g" in held:
            out["goals"] = [{"id": g, "p": q * s["probability"]} for g, q in zip(self.goals, held["g"])]
        if "m" in held:
            out["most_likely_goal"] = held["m"][0]
        if "t" in held:
            out["expected_time_to_goal_s"] = held["t"][0] * s["time_s"]
        if "path" in held:
            q = held["path"]
            out["predicted_path"] = [[q[i] * s["path_m"], q[i + 1] * s["path_m"]] for i in range(0, len(q), 2)]
        if held.get("cmd"):
            out["command"] = [q * s["velocity_mps"] for q in held["cmd"]]
        return out
