"""A minimal WebSocket client over a plain socket (Python's standard library has none), enough
for intentd's text messages: handshake, masked client frames, fragmented server messages, and the
control frames a long-lived connection gets (RFC 6455 5.5): a ping is answered with a pong
carrying its payload (Beast's idle keep-alive pings one every 150 s), a pong is skipped, a close
ends the read with ConnectionClosed."""
import base64
import json
import os
import socket
import struct


OP_CONTINUATION, OP_TEXT, OP_CLOSE, OP_PING, OP_PONG = 0x0, 0x1, 0x8, 0x9, 0xA


class ConnectionClosed(EOFError):
    """The server sent a close frame: code (None when it gave none) and reason."""

    def __init__(self, code, reason):
        super().__init__(f"server closed the connection: code {code} {reason!r}")
        self.code, self.reason = code, reason


class MiniWs:
    def __init__(self, host, port, target="/v1/stream", timeout=5):
        self.sock = socket.create_connection((host, int(port)), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(f"GET {target} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                          f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n".encode())
        buf = b""
        while b"\r\n\r\n" not in buf:
            buf += self.sock.recv(4096)
        status = buf.split(b"\r\n")[0]
        if b" 101 " not in status:
            raise RuntimeError(f"upgrade refused: {status!r}")
        self.buf = buf.split(b"\r\n\r\n", 1)[1]
        self.pongs = 0

    def _exact(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise EOFError("connection closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def _frame(self):
        """One frame from the server: (fin, opcode, payload)."""
        head = self._exact(2)
        length = head[1] & 0x7F
        if length == 126:
            length = struct.unpack(">H", self._exact(2))[0]
        elif length == 127:
            length = struct.unpack(">Q", self._exact(8))[0]
        return bool(head[0] & 0x80), head[0] & 0x0F, self._exact(length)

    def read(self):
        """The next text message, parsed as JSON (continuation frames joined until FIN; control
        frames, which may come between a message's fragments, handled on the way)."""
        payload = b""
        while True:
            fin, opcode, data = self._frame()
            if opcode == OP_PING:
                self._send_frame(OP_PONG, data)
            elif opcode == OP_PONG:
                self.pongs += 1
            elif opcode == OP_CLOSE:
                code = struct.unpack(">H", data[:2])[0] if len(data) >= 2 else None
                raise ConnectionClosed(code, data[2:].decode(errors="replace"))
            elif opcode in (OP_TEXT, OP_CONTINUATION):
                payload += data
                if fin:
                    return json.loads(payload)
            else:
                raise RuntimeError(f"unexpected WebSocket opcode {opcode:#x}")

    def _send_frame(self, opcode, data):
        """A masked frame from the client (RFC 6455 5.3: every client frame is masked)."""
        mask = os.urandom(4)
        if len(data) < 126:
            header = bytes([0x80 | opcode, 0x80 | len(data)])
        elif len(data) < 65536:
            header = bytes([0x80 | opcode, 0xFE]) + struct.pack(">H", len(data))
        else:
            header = bytes([0x80 | opcode, 0xFF]) + struct.pack(">Q", len(data))
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def send(self, obj):
        self._send_frame(OP_TEXT, json.dumps(obj).encode())

    def ping(self, data=b""):
        """A ping to the server (its pong is counted in self.pongs when read() passes it)."""
        self._send_frame(OP_PING, data)

    def close(self):
        self.sock.close()
