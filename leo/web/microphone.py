"""The page's microphone: a button that streams the person's voice to the server, heard there.

viser's page runs no script of ours, so the microphone is a small page of its own, served by a
standard-library HTTP server on a second local port and shown in the panel as an iframe
(``allow="microphone"``; localhost is a secure context, so getUserMedia works). A click starts
recording: the browser's getUserMedia, without its echo cancelling, noise suppression and gain
control (which the recogniser's model never heard), at the AudioContext's own rate (the server
resamples it to 16 kHz with SciPy: the browser's resampler loses more of the consonants); an
AudioWorklet collects the samples on the audio thread, and every 4096 of them are posted as
16-bit PCM as they come. A second click ends the utterance, and the
server decodes it with one :class:`leo.speech.recognizer.SpeechRecognizer` (made in the
background when the server starts, shared by the tabs one utterance at a time) over the grammar
of the tab's known tasks. Words understood go to the session as the teacher's words (the
transcript shows what was heard); a failure is Leo's hand-to-ear cue. Each tab has its own
unguessable token in the URL; the server accepts nothing else, and at most
:data:`MAX_SECONDS` of audio per utterance.
"""

from __future__ import annotations

import html
import json
import secrets
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import numpy as np

from leo.speech.audio import RATE, Audio, from_pcm16
from leo.speech.grammar import Vocabulary
from leo.speech.recognizer import Hearing, SpeechRecognizer

MAX_SECONDS = 20.0
"""The longest utterance the server takes (s of 16 kHz 16-bit audio)."""
RATES = (8000, 16000, 22050, 24000, 32000, 44100, 48000, 96000)
"""The sample rates a browser's AudioContext may record at that the server takes."""
MARGIN = 0.3
"""Room kept around the sound when digital silence is cut off (s)."""
SILENT = 2 / 32768
"""Samples at most this loud (one bit of 16) count as digital silence."""
MAX_CHUNK = 1 << 16
"""The largest piece of audio one post may carry (bytes)."""
TAP = """class Tap extends AudioWorkletProcessor {
  constructor() {
    super(); this.buffer = new Float32Array(4096); this.fill = 0;
    this.port.onmessage = () => {
      this.port.postMessage(this.buffer.slice(0, this.fill)); this.fill = 0;
      this.port.postMessage(null);
    };
  }
  process(inputs) {
    const samples = inputs[0][0] || [];
    for (let i = 0; i < samples.length; i++) {
      this.buffer[this.fill++] = samples[i];
      if (this.fill === this.buffer.length) {
        this.port.postMessage(this.buffer.slice()); this.fill = 0;
      }
    }
    return true;
  }
}
registerProcessor("leo-tap", Tap);"""
"""The audio-thread side of the page's microphone: every 4096 samples, as they were captured.
(A ScriptProcessorNode, the older way, hands a late page the same buffer twice: words repeat.)"""
PAGE = """<!doctype html><meta charset="utf-8">
<style>body{margin:0;font:14px sans-serif;color:#ddd;background:transparent}
button{font:inherit;padding:4px 12px;border-radius:4px;border:1px solid #888;cursor:pointer}
button.on{background:#c33;color:#fff}#heard{margin-left:8px}</style>
<button id="mic">Speak</button><span id="heard"></span>
<script>
const button = document.getElementById("mic"), heard = document.getElementById("heard");
const tap = URL.createObjectURL(new Blob([TAP_SOURCE], {type: "text/javascript"}));
let context = null, stream = null, node = null, posts = [], seq = 0, captured = 0;
let flushed = null;
const send = (samples) => {
  const pcm = new Int16Array(samples.length);
  for (let i = 0; i < samples.length; i++)
    pcm[i] = Math.max(-1, Math.min(1, samples[i])) * 32767;
  const query = "chunk?seq=" + seq++ + "&rate=" + context.sampleRate;
  posts.push(fetch(query, {method: "POST", body: pcm.buffer}));
  captured += samples.length;
  heard.textContent = "listening… " + (captured / context.sampleRate).toFixed(1) + " s";
};
button.onclick = async () => {
  if (context === null) {
    context = new AudioContext();  // ready before the microphone opens: no word is missed
    await context.audioWorklet.addModule(tap);
    node = new AudioWorkletNode(context, "leo-tap");
    node.port.onmessage = (event) => event.data === null ? flushed() : send(event.data);
    stream = await navigator.mediaDevices.getUserMedia({audio: {
      echoCancellation: false, noiseSuppression: false, autoGainControl: false}});
    context.createMediaStreamSource(stream).connect(node);
    node.connect(context.destination);
    button.textContent = "Stop"; button.className = "on"; heard.textContent = "listening…";
  } else {
    await new Promise((resolve) => { flushed = resolve; node.port.postMessage("flush"); });
    node.disconnect(); stream.getTracks().forEach((track) => track.stop());
    await context.close(); context = null;
    await Promise.all(posts); posts = []; seq = 0; captured = 0;
    button.textContent = "Speak"; button.className = ""; heard.textContent = "hearing…";
    const answer = await (await fetch("end", {method: "POST"})).json();
    heard.textContent = (answer.understood ? "heard: " : "not understood: ") + answer.heard;
  }
};
</script>""".replace("TAP_SOURCE", json.dumps(TAP))


class _Ears:
    """The recogniser every tab's microphone shares, made in the background at start-up (the
    dictionary and both decoders take a second or more to load)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._ready = threading.Event()
        self._recognizer: SpeechRecognizer | None = None
        threading.Thread(target=self._load, name="leo-ears", daemon=True).start()

    def _load(self) -> None:
        try:
            self._recognizer = SpeechRecognizer()
        finally:
            self._ready.set()

    def recognise(self, pcm: bytes, rate: int, tasks: Iterable[str]) -> Hearing:
        self._ready.wait()
        if self._recognizer is None:
            raise RuntimeError("the speech recogniser could not be loaded (see the log)")
        with self._lock:
            self._recognizer.use(Vocabulary.of(tasks))
            return self._recognizer.recognise(_without_digital_silence(from_pcm16(pcm, rate)))


@dataclass
class _Listener:
    """One tab's microphone: its audio so far and what to do with an utterance."""

    ears: _Ears
    on_hearing: Callable[[Hearing], None]
    tasks: Callable[[], Iterable[str]]
    pieces: dict[int, bytes] = field(default_factory=dict)
    rate: int = RATE
    lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, seq: int, rate: int, data: bytes) -> bool:
        with self.lock:
            if sum(map(len, self.pieces.values())) + len(data) > MAX_SECONDS * rate * 2:
                return False
            self.pieces[seq] = data
            self.rate = rate
            return True

    def end(self) -> Hearing:
        with self.lock:
            pcm = b"".join(self.pieces[seq] for seq in sorted(self.pieces))
            self.pieces.clear()
        return self.ears.recognise(pcm, self.rate, self.tasks())


def _without_digital_silence(audio: Audio) -> Audio:
    """The clip without the exact zeros before and after the sound (a muted or fake microphone
    gives them; seconds of them spoil PocketSphinx's cepstral mean), :data:`MARGIN` s kept."""
    sounding = np.flatnonzero(np.abs(audio.samples) > SILENT)
    if not sounding.size:
        return audio
    margin = round(MARGIN * RATE)
    start, end = max(0, sounding[0] - margin), sounding[-1] + 1 + margin
    return Audio(audio.samples[start:end])


class Microphones:
    """The microphone pages of every tab, on one local HTTP server (port 0: any free port)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 0) -> None:
        self._listeners: dict[str, _Listener] = {}
        self._ears = _Ears()
        self._http = ThreadingHTTPServer((host, port), _handler(self._listeners))
        self._http.daemon_threads = True
        self._thread = threading.Thread(target=self._http.serve_forever, name="leo-microphones",
                                        daemon=True)
        self._thread.start()

    @property
    def port(self) -> int:
        return self._http.server_address[1]

    def attach(self, on_hearing: Callable[[Hearing], None], tasks: Callable[[], Iterable[str]],
               host: str) -> tuple[str, str]:
        """A microphone for one tab: its token and the iframe HTML to show in its panel."""
        token = secrets.token_urlsafe(16)
        self._listeners[token] = _Listener(self._ears, on_hearing, tasks)
        url = f"http://{host}:{self.port}/{token}/"
        frame = (f'<iframe src="{html.escape(url)}" allow="microphone" title="microphone" '
                 'style="border:0;width:100%;height:34px"></iframe>')
        return token, frame

    def detach(self, token: str) -> None:
        self._listeners.pop(token, None)

    def stop(self) -> None:
        self._http.shutdown()
        self._http.server_close()


def _handler(listeners: dict[str, _Listener]) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        def log_message(self, format: str, *args: object) -> None:
            """Quiet: a request log line per 256 ms of audio would drown the server's."""

        def _route(self) -> tuple[_Listener | None, str, dict[str, str]]:
            path, _, query = self.path.partition("?")
            parts = path.strip("/").split("/")
            listener = listeners.get(parts[0]) if parts else None
            params = dict(item.partition("=")[::2] for item in query.split("&") if item)
            return listener, "/".join(parts[1:]), params

        def _reply(self, status: HTTPStatus, body: bytes, kind: str) -> None:
            self.send_response(status)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def do_GET(self) -> None:
            listener, action, _ = self._route()
            if listener is None or action:
                self._reply(HTTPStatus.NOT_FOUND, b"no such microphone", "text/plain")
                return
            page = PAGE
            self._reply(HTTPStatus.OK, page.encode(), "text/html; charset=utf-8")

        def do_POST(self) -> None:
            listener, action, params = self._route()
            length = int(self.headers.get("Content-Length") or 0)
            if listener is None or action not in ("chunk", "end") or length > MAX_CHUNK:
                self._reply(HTTPStatus.NOT_FOUND, b"refused", "text/plain")
                return
            data = self.rfile.read(length)
            if action == "chunk":
                seq, rate = params.get("seq", ""), params.get("rate", "")
                ok = (seq.isdigit() and rate.isdigit() and int(rate) in RATES
                      and len(data) % 2 == 0 and listener.add(int(seq), int(rate), data))
                self._reply(HTTPStatus.OK if ok else HTTPStatus.REQUEST_ENTITY_TOO_LARGE, b"",
                            "text/plain")
                return
            hearing = listener.end()
            listener.on_hearing(hearing)
            answer = {"heard": hearing.hypothesis or "(nothing)", "understood":
                      hearing.act is not None, "confidence": round(hearing.confidence, 3)}
            self._reply(HTTPStatus.OK, json.dumps(answer).encode(), "application/json")

    return Handler
