"""WS /v1/stream as a plain (blocking) generator, over Debian's python3-websockets.

Debian 12 ships websockets 10.4, whose client is asyncio only; the generator drives a private
event loop so that callers need no asyncio of their own.
"""
from __future__ import annotations

import asyncio
import json
import ssl
from typing import Any, Dict, Iterator, Optional

from .compact import CompactState
from .errors import IntentError


def _websockets() -> Any:
    try:
        import websockets
    except ImportError as e:
        raise ImportError(
            "IntentClient.stream() needs the 'websockets' package: on Debian 12 "
            "`apt-get install python3-websockets` (scripts/setup.sh installs it) and run "
            "Debian's /usr/bin/python3, or `pip install websockets`") from e
    return websockets


def _cbor() -> Any:
    try:
        import cbor2
    except ImportError as e:
        raise ImportError(
            "IntentClient.stream(encoding='cbor' or 'compact') needs the 'cbor2' package: on "
            "Debian 12 `apt-get install python3-cbor2` (scripts/setup.sh installs it)") from e
    return cbor2


def stream_messages(ws_url: str, subscription: Optional[Dict[str, Any]],
                    timeout_s: float, tls: Optional[ssl.SSLContext] = None,
                    encoding: str = "json") -> Iterator[Dict[str, Any]]:
    """Yields each message of ws_url until the server closes the stream: JSON text parsed,
    CBOR decoded, compact messages applied to the agents held (CompactState).

    tls: the context a wss:// url is verified with (None: plain ws://)."""
    websockets = _websockets()
    cbor2 = _cbor() if encoding != "json" else None
    compact = CompactState() if encoding == "compact" else None
    loop = asyncio.new_event_loop()

    def run(coro: Any) -> Any:
        return loop.run_until_complete(asyncio.wait_for(coro, timeout_s))

    async def connect() -> Any:
        # Created inside the running loop: websockets 10 binds a connection to the loop current
        # at construction.
        if tls is not None:
            return await websockets.connect(ws_url, max_size=2 ** 24, ssl=tls)
        return await websockets.connect(ws_url, max_size=2 ** 24)

    ws = None
    try:
        try:
            ws = run(connect())
        except (OSError, asyncio.TimeoutError, websockets.exceptions.WebSocketException) as e:
            raise IntentError(getattr(e, "status_code", None), f"WebSocket connect failed: {e}",
                              method="GET", url=ws_url) from e
        if subscription is not None:
            run(ws.send(json.dumps(subscription)))
        while True:
            try:
                text = run(ws.recv())
            except websockets.exceptions.ConnectionClosedOK:
                return
            except (asyncio.TimeoutError, websockets.exceptions.WebSocketException) as e:
                raise IntentError(None, f"WebSocket stream failed: {e!r}", method="GET", url=ws_url) from e
            if isinstance(text, str):  # JSON: ticks of the json encoding, and every control reply
                yield json.loads(text)
            elif compact is not None:
                yield compact.apply(cbor2.loads(text))
            else:
                yield cbor2.loads(text)
    finally:
        if ws is not None:
            try:
                run(ws.close())
            except Exception:  # closing a broken connection: nothing left to report
                pass
        loop.close()
