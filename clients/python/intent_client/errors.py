"""The one exception the client raises."""
from __future__ import annotations

from typing import Optional


class IntentError(Exception):
    """A request intentd refused or that never reached it.

    status: the HTTP status (401, 404, ...), None when the server could not be reached or the
    WebSocket failed. error: the server's "error" message (or what went wrong locally).
    path: the server's "path", a JSON Pointer into the request body, or None.
    """

    def __init__(self, status: Optional[int], error: str, path: Optional[str] = None,
                 method: str = "", url: str = "") -> None:
        self.status = status
        self.error = error
        self.path = path
        self.method = method
        self.url = url
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f"{self.method} {self.url}: ".lstrip() if self.url else ""
        code = f"HTTP {self.status}: " if self.status is not None else ""
        at = f" (at {self.path})" if self.path else ""
        return f"{where}{code}{self.error}{at}"
