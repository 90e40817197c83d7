"""A running ``leo serve`` server and a raw websocket peer that speaks viser's wire format."""

import html
import threading
import time
from collections.abc import Callable, Iterator

import msgspec
import pytest
import viser
import websockets.sync.client
import zstandard
from websockets.exceptions import ConnectionClosed

from leo.web.server import LeoServer

CAMERA = {"type": "ViewerCameraMessage", "wxyz": (1.0, 0.0, 0.0, 0.0),
          "position": (0.95, -0.7, 1.25), "fov": 1.3, "near": 0.01, "far": 100.0,
          "image_height": 480, "image_width": 640, "look_at": (0.12, 0.0, 0.78),
          "up_direction": (0.0, 0.0, 1.0)}


def decode(frame: bytes) -> list[dict]:
    """The messages of one server-to-client frame (8-byte sizes, zstd msgpack, raw buffers)."""
    size, packed = int.from_bytes(frame[:8], "little"), int.from_bytes(frame[8:16], "little")
    inner = zstandard.ZstdDecompressor().decompress(frame[16:16 + packed], max_output_size=size)
    return msgspec.msgpack.decode(inner)["messages"]


class Peer:
    """A page without a browser: sends what viser's client sends, keeps what the server says."""

    def __init__(self, port: int) -> None:
        self.socket = websockets.sync.client.connect(
            f"ws://127.0.0.1:{port}", subprotocols=[f"viser-v{viser.__version__}"],
            max_size=None)
        self.messages: list[dict] = []
        self.closed: int | None = None
        self._lock = threading.Lock()
        threading.Thread(target=self._receive, daemon=True).start()
        self.send(CAMERA)

    def send(self, message: dict) -> None:
        self.send_raw(msgspec.msgpack.encode(message))

    def send_raw(self, frame: bytes | str) -> None:
        self.socket.send(frame)

    def said(self, text: str, since: int = 0) -> bool:
        """Whether any message from the server (from the ``since``-th on) carried this text (as
        is, or HTML-escaped)."""
        shown = html.escape(text)
        with self._lock:
            return any(text in repr(m) or shown in repr(m) for m in self.messages[since:])

    def wait_for(self, check: Callable[[], bool], timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while not check():
            if time.monotonic() > deadline:
                raise AssertionError(f"timed out after {timeout} s waiting for the server; "
                                     f"it last said {self.messages[-3:]}"[:3000])
            time.sleep(0.05)

    def hears(self, text: str, timeout: float = 60.0) -> None:
        """Wait until the server said this text."""
        try:
            self.wait_for(lambda: self.said(text), timeout)
        except AssertionError as error:
            raise AssertionError(f"never said {text!r}: {error}") from None

    def gui(self, kind: str, label: str) -> str:
        """The uuid of the GUI element of this kind and label, once the server created it."""
        def find() -> str | None:
            with self._lock:
                return next((m["uuid"] for m in self.messages if m.get("type") == kind
                             and m.get("props", {}).get("label") == label), None)
        self.wait_for(lambda: find() is not None)
        return find()

    def type_and_click(self, text: str, field: str = "Teacher says", button: str = "Say") -> None:
        """Type into a text field and click a button, as the page does."""
        self.send({"type": "GuiUpdateMessage", "uuid": self.gui("GuiTextMessage", field),
                   "updates": {"value": text}})
        self.click(button)

    def say(self, text: str) -> None:
        """Say something and wait until the transcript has it and Leo is done answering (the
        status line says "your turn" again): the page's pace, not faster. The transcript
        reaches the page as Leo acts, so the words alone arrive before the turn ends."""
        with self._lock:
            start = len(self.messages)
        self.type_and_click(text)
        self.hears(f"teacher  {text.partition(' ')[2] if text.startswith('@') else text}")
        self.wait_for(lambda: self.said("your turn", since=start))

    def click(self, button: str) -> None:
        self.send({"type": "GuiUpdateMessage", "uuid": self.gui("GuiButtonMessage", button),
                   "updates": {"value": True}})

    def close(self) -> None:
        self.socket.close()

    def _receive(self) -> None:
        try:
            for frame in self.socket:
                if isinstance(frame, bytes):
                    with self._lock:
                        self.messages.extend(decode(frame))
        except ConnectionClosed:
            pass
        self.closed = self.socket.close_code


@pytest.fixture
def server() -> Iterator[LeoServer]:
    server = LeoServer(port=0)
    yield server
    server.stop()


@pytest.fixture
def peer_to() -> Iterator[Callable[[int], Peer]]:
    """Opens peers to a port; closes them after the test."""
    peers: list[Peer] = []

    def open_peer(port: int) -> Peer:
        peers.append(Peer(port))
        return peers[-1]

    yield open_peer
    for peer in peers:
        peer.close()


@pytest.fixture
def connect(server: LeoServer, peer_to) -> Callable[[], Peer]:
    """Opens a peer to the test's server."""
    return lambda: peer_to(server.port)
