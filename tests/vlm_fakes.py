"""Test helpers: recorded OpenAI-style exchanges (httpx.MockTransport) and a real fake server on 127.0.0.1."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import httpx

DATA = Path(__file__).resolve().parent / "data" / "vlm"


def chat_response(content: str, prompt_tokens: int = 10, completion_tokens: int = 5) -> dict:
    return {
        "id": "chatcmpl-test",
        "object": "chat.completion",
        "model": "test-vlm",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
        "usage": {
            "prompt_tokens": prompt_tokens,
            "completion_tokens": completion_tokens,
            "total_tokens": prompt_tokens + completion_tokens,
        },
    }


def last_user_text(body: dict) -> str:
    msg = [m for m in body["messages"] if m["role"] == "user"][-1]
    c = msg["content"]
    return c if isinstance(c, str) else " ".join(p.get("text", "") for p in c if p.get("type") == "text")


class Replay:
    """Serves recorded exchanges in order; checks each request mentions what the recording expects."""

    def __init__(self, exchanges: list[dict]):
        self.exchanges = list(exchanges)
        self.requests: list[dict] = []
        self.lock = threading.Lock()

    @classmethod
    def load(cls, name: str) -> tuple[str, Replay]:
        rec = json.loads((DATA / name).read_text(encoding="utf-8"))
        return rec["text"], cls(rec["exchanges"])

    def __call__(self, request: httpx.Request) -> httpx.Response:
        body = json.loads(request.content)
        with self.lock:
            k = len(self.requests)
            self.requests.append(body)
        assert k < len(self.exchanges), f"unexpected request #{k}: {last_user_text(body)[:80]}"
        ex = self.exchanges[k]
        assert ex["expect"].lower() in last_user_text(body).lower(), (
            f"request #{k} lacks {ex['expect']!r}: {last_user_text(body)[:200]}"
        )
        return httpx.Response(ex["status"], json=ex["body"], headers=ex.get("headers", {}))

    def transport(self) -> httpx.MockTransport:
        return httpx.MockTransport(self)


class FakeOpenAI:
    """A real OpenAI-compatible server on 127.0.0.1 (``/v1/chat/completions``), streaming (SSE) when asked.

    ``answer(body) -> str`` gives the assistant's text. ``token_delay`` is the pause before each streamed
    chunk of ``chunk_chars`` characters; ``first_byte_delay`` a silence before anything is sent;
    ``send_usage`` whether a stream ends with a usage chunk when the client asks for one.
    """

    def __init__(
        self,
        answer,
        token_delay: float = 0.0,
        first_byte_delay: float = 0.0,
        chunk_chars: int = 4,
        send_usage: bool = True,
    ):
        from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

        self.answer, self.token_delay, self.first_byte_delay = answer, token_delay, first_byte_delay
        self.chunk_chars, self.send_usage = chunk_chars, send_usage
        self.requests: list[dict] = []
        fake = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def do_POST(self):  # noqa: N802
                body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))))
                with fake_lock:
                    fake.requests.append(body)
                text = fake.answer(body)
                time.sleep(fake.first_byte_delay)
                try:
                    if body.get("stream"):
                        self._stream(body, text)
                    else:
                        data = json.dumps(chat_response(text, 40, max(1, len(text) // 4))).encode()
                        self.send_response(200)
                        self.send_header("Content-Type", "application/json")
                        self.send_header("Content-Length", str(len(data)))
                        self.end_headers()
                        self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (deadline): fine

            def _stream(self, body, text):
                self.send_response(200)
                self.send_header("Content-Type", "text/event-stream")
                self.send_header("Transfer-Encoding", "chunked")
                self.end_headers()

                def send(event):
                    raw = f"data: {event if isinstance(event, str) else json.dumps(event)}\n\n".encode()
                    self.wfile.write(f"{len(raw):x}\r\n".encode() + raw + b"\r\n")
                    self.wfile.flush()

                pieces = [text[i : i + fake.chunk_chars] for i in range(0, len(text), fake.chunk_chars)]
                for piece in pieces:
                    time.sleep(fake.token_delay)
                    send(
                        {
                            "object": "chat.completion.chunk",
                            "model": "fake",
                            "choices": [{"index": 0, "delta": {"content": piece}, "finish_reason": None}],
                        }
                    )
                send(
                    {
                        "object": "chat.completion.chunk",
                        "model": "fake",
                        "choices": [{"index": 0, "delta": {}, "finish_reason": "stop"}],
                    }
                )
                if fake.send_usage and (body.get("stream_options") or {}).get("include_usage"):
                    send(
                        {
                            "object": "chat.completion.chunk",
                            "model": "fake",
                            "choices": [],
                            "usage": {
                                "prompt_tokens": 40,
                                "completion_tokens": len(pieces),
                                "total_tokens": 40 + len(pieces),
                            },
                        }
                    )
                send("[DONE]")
                self.wfile.write(b"0\r\n\r\n")
                self.wfile.flush()

            def log_message(self, *args):
                pass

        fake_lock = threading.Lock()
        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.server.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/v1"

    def __enter__(self) -> FakeOpenAI:
        threading.Thread(target=self.server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True).start()
        return self

    def __exit__(self, *exc) -> None:
        self.server.shutdown()
        self.server.server_close()


def closed_port_url() -> str:
    """A base URL on 127.0.0.1 where nothing listens (connections are refused)."""
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return f"http://127.0.0.1:{port}/v1"
