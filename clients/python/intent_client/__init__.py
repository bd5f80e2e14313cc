"""Python client of intentd's REST API v1 and WebSocket feed (see clients/python/README.md)."""
from .client import IntentClient
from .errors import IntentError

__all__ = ["IntentClient", "IntentError"]
__version__ = "1.0.0"
