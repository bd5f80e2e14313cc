"""IntentClient: one method per endpoint of intentd's API v1, standard library HTTP."""
from __future__ import annotations

import json
import ssl
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Dict, Iterator, List, Optional, Sequence

from .errors import IntentError
from .stream import stream_messages

Json = Dict[str, Any]


class IntentClient:
    """A site served by intentd at url (e.g. "http://127.0.0.1:8080").

    token: the bearer token intentd was started with (INTENT_TOKEN); needed only by the calls
    that change state (set_goals, post_detections, send_goal, stop). Every failure raises
    IntentError with the HTTP status and the server's "error" and "path".

    An https:// url (intentd --tls-cert/--tls-key) is verified against the system's CAs, or
    against ca_file (PEM) when the site has its own CA; stream() then uses wss://.
    """

    def __init__(self, url: str, token: Optional[str] = None, timeout_s: float = 10.0,
                 ca_file: Optional[str] = None) -> None:
        parts = urllib.parse.urlsplit(url)
        if parts.scheme not in ("http", "https") or not parts.netloc:
            raise ValueError(f"url must be http(s)://host:port, got {url!r}")
        self.url = url.rstrip("/")
        self.token = token
        self.timeout_s = timeout_s
        self._tls: Optional[ssl.SSLContext] = (
            ssl.create_default_context(cafile=ca_file) if parts.scheme == "https" else None)

    # --- reading -------------------------------------------------------------------------
    def health(self) -> Json:
        """GET /v1/health: status, site, tick, agents, cameras live (health.schema.json)."""
        return self._call("GET", "/v1/health")

    def site(self) -> Json:
        """GET /v1/site: the site file as loaded (site.schema.json)."""
        return self._call("GET", "/v1/site")

    def agents(self) -> List[Json]:
        """GET /v1/agents: every agent of the latest tick, each with a posterior over goals."""
        return list(self._call("GET", "/v1/agents")["agents"])

    def agent(self, agent_id: str) -> Json:
        """GET /v1/agents/{id}: one agent and its posterior history. Unknown id: IntentError 404."""
        return self._call("GET", "/v1/agents/" + urllib.parse.quote(agent_id, safe=""))

    def tracks(self) -> List[Json]:
        """GET /v1/tracks: fused person tracks."""
        return list(self._call("GET", "/v1/tracks")["tracks"])

    def goals(self) -> List[Json]:
        """GET /v1/goals: [{id, name, position, radius}]."""
        return list(self._call("GET", "/v1/goals")["goals"])

    def cameras(self) -> List[Json]:
        """GET /v1/cameras: [{id, source, status live|stale, rate_hz, last_stamp, ...}]."""
        return list(self._call("GET", "/v1/cameras")["cameras"])

    def robots(self) -> List[Json]:
        """GET /v1/robots: the site's controlled robots (servers with DDS robot support)."""
        return list(self._call("GET", "/v1/robots")["robots"])

    def openapi(self) -> Json:
        """GET /openapi.json."""
        return self._call("GET", "/openapi.json")

    # --- changing state (token) ----------------------------------------------------------
    def set_goals(self, goals: Sequence[Json]) -> List[Json]:
        """PUT /v1/goals: replace the goal set; returns the goals as accepted."""
        return list(self._call("PUT", "/v1/goals", {"goals": list(goals)})["goals"])

    def post_detections(self, camera: str, stamp: float, points: Sequence[Sequence[float]]) -> Json:
        """POST /v1/detections: ground points (m) seen by an external camera at stamp (s)."""
        return self._call("POST", "/v1/detections",
                          {"camera": camera, "stamp": stamp, "points": [list(p) for p in points]})

    def send_goal(self, robot: str, position: Optional[Sequence[float]] = None, *,
                  goal: Optional[int] = None, plan: Optional[str] = None) -> Json:
        """POST /v1/robots/{robot}/goal: drive to position [x, y] (m), or to a site goal id, or
        follow a plan ("cycle"). Exactly one of the three."""
        if sum(v is not None for v in (position, goal, plan)) != 1:
            raise ValueError("send_goal needs exactly one of position, goal, plan")
        body: Json
        if position is not None:
            if len(position) != 2:
                raise ValueError(f"position must be [x, y] in metres, got {position!r}")
            body = {"position": [float(position[0]), float(position[1])]}
        elif goal is not None:
            body = {"goal": int(goal)}
        else:
            body = {"plan": plan}
        return self._call("POST", f"/v1/robots/{urllib.parse.quote(robot, safe='')}/goal", body)

    def stop(self, robot: str) -> Json:
        """POST /v1/robots/{robot}/stop: an immediate zero velocity command."""
        return self._call("POST", f"/v1/robots/{urllib.parse.quote(robot, safe='')}/stop", {})

    # --- live feed -----------------------------------------------------------------------
    def stream(self, subscription: Optional[Json] = None, timeout_s: float = 10.0, encoding: str = "json",
               region: Optional[Sequence[float]] = None) -> Iterator[Json]:
        """WS /v1/stream: yields each message (a "tick" per inference tick, 10 Hz on the demo, and
        one per posted detection frame as soon as it is tracked).

        subscription, e.g. {"agents": ["p1"], "fields": ["position", "goals"], "rate_hz": 2,
        "region": {"min": [0, 0], "max": [10, 5]}}, narrows the feed; it is sent in the
        connection's query, so the first message is already narrowed. encoding: "json" (default),
        "cbor" (the same documents, binary) or "compact" (changes at fixed resolutions, about a
        tenth of the JSON's bytes on a large site; yielded as ticks with the agents the client
        holds). region=(x0, y0, x1, y1) is a shorthand for the subscription's region. Needs the
        websockets package (Debian: python3-websockets), and cbor2 (python3-cbor2) for cbor and
        compact; without them the first next() raises ImportError saying so.
        """
        if encoding not in ("json", "cbor", "compact"):
            raise ValueError(f"encoding must be json, cbor or compact, got {encoding!r}")
        sub = dict(subscription or {})
        if region is not None:
            x0, y0, x1, y1 = (float(v) for v in region)
            sub["region"] = {"min": [x0, y0], "max": [x1, y1]}
        query: List[str] = [] if encoding == "json" else ["encoding=" + encoding]
        for key, value in sub.items():
            if key in ("agents", "fields"):
                value = ",".join(str(v) for v in value)
            elif key == "region":
                value = ",".join(repr(float(v)) for v in [*value["min"], *value["max"]])
            query.append(f"{urllib.parse.quote(key)}={urllib.parse.quote(str(value), safe=',')}")
        ws_url = "ws" + self.url[len("http"):] + "/v1/stream" + ("?" + "&".join(query) if query else "")
        return stream_messages(ws_url, None, timeout_s, self._tls, encoding)

    # --- transport -----------------------------------------------------------------------
    def _call(self, method: str, path: str, body: Optional[Json] = None) -> Json:
        url = self.url + path
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(url, data=data, method=method)
        if data is not None:
            req.add_header("Content-Type", "application/json")
        if self.token:
            req.add_header("Authorization", "Bearer " + self.token)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout_s, context=self._tls) as r:
                text = r.read()
        except urllib.error.HTTPError as e:
            raise _from_http_error(e, method, url) from None
        except (urllib.error.URLError, OSError) as e:
            reason = getattr(e, "reason", e)
            raise IntentError(None, f"cannot reach intentd: {reason}", method=method, url=url) from None
        if not text.strip():
            return {}  # e.g. a 202 or 204 without a body
        try:
            doc = json.loads(text)
        except ValueError:
            raise IntentError(None, f"the answer is not JSON: {text[:120]!r}", method=method, url=url) from None
        if not isinstance(doc, dict):
            raise IntentError(None, f"expected a JSON object, got {type(doc).__name__}", method=method, url=url)
        return doc


def _from_http_error(e: urllib.error.HTTPError, method: str, url: str) -> IntentError:
    raw = e.read()
    try:
        doc = json.loads(raw)
    except ValueError:
        doc = None
    if isinstance(doc, dict) and "error" in doc:
        return IntentError(e.code, str(doc["error"]), doc.get("path"), method, url)
    text = raw.decode("utf-8", "replace").strip()[:200] or (e.reason or "no body")
    return IntentError(e.code, str(text), None, method, url)
