"""A meshcat viewer window that keeps the scene in this process, for static snapshots.

``meshcat.Visualizer()`` starts a ZMQ and web server in a subprocess (a third of a second
and another Python process here) and asks it for the static HTML. A snapshot needs no
server: this window hands each command to meshcat's own server logic
(``ZMQWebSocketBridge.handle_zmq``, with no sockets and no browsers connected), which keeps
the scene tree and writes the same HTML, in this process.
"""

from __future__ import annotations

from typing import Any

__all__ = ["RecordingWindow"]


class _Replies:
    """Where the bridge's answers go, instead of a ZMQ socket."""

    def __init__(self) -> None:
        self.last = b""

    def send(self, data: bytes) -> None:
        self.last = data


class RecordingWindow:
    """Stands for ``meshcat.visualizer.ViewerWindow``: ``send``, ``get_scene``, ``close``."""

    server_proc = None
    web_url = ""

    def __init__(self) -> None:
        from meshcat.servers.tree import SceneTree
        from meshcat.servers.zmqserver import ZMQWebSocketBridge

        bridge = ZMQWebSocketBridge.__new__(ZMQWebSocketBridge)  # no sockets, no server
        bridge.tree = SceneTree()
        bridge.websocket_pool = set()
        bridge.zmq_socket = self._replies = _Replies()
        self._bridge = bridge

    def send(self, command: Any) -> None:
        """Apply one meshcat command (``SetObject``, ``SetTransform``, ...) to the scene."""
        import umsgpack

        data = command.lower()
        self._bridge.handle_zmq(
            [data["type"].encode("utf-8"), data["path"].encode("utf-8"), umsgpack.packb(data)]
        )
        if self._replies.last != b"ok":
            raise RuntimeError(f"meshcat refused {data['type']}: {self._replies.last!r}")

    def get_scene(self) -> str:
        """The static HTML of the scene, as meshcat's server writes it."""
        self._bridge.handle_zmq([b"get_scene"])
        return self._replies.last.decode("utf-8")

    def close(self) -> None:
        """Nothing to stop."""
