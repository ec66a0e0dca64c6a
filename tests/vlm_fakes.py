"""Test helpers: replay recorded OpenAI-style exchanges through httpx.MockTransport."""

from __future__ import annotations

import json
import threading
from pathlib import Path

import httpx

DATA = Path(__file__).resolve().parent / "data" / "vlm"


def chat_response(content: str, prompt_tokens: int = 10, completion_tokens: int = 5) -> dict:
    return {"id": "chatcmpl-test", "object": "chat.completion", "model": "test-vlm",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": "stop"}],
            "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                      "total_tokens": prompt_tokens + completion_tokens}}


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
    def load(cls, name: str) -> tuple[str, "Replay"]:
        rec = json.loads((DATA / name).read_text(encoding="utf-8"))
        return rec["text"], cls(rec["exchanges"])

    def __call__(self, request: httpx.Request) -> httpx.Response:
        body = json.loads(request.content)
        with self.lock:
            k = len(self.requests)
            self.requests.append(body)
        assert k < len(self.exchanges), f"unexpected request #{k}: {last_user_text(body)[:80]}"
        ex = self.exchanges[k]
        assert ex["expect"].lower() in last_user_text(body).lower(), \
            f"request #{k} lacks {ex['expect']!r}: {last_user_text(body)[:200]}"
        return httpx.Response(ex["status"], json=ex["body"], headers=ex.get("headers", {}))

    def transport(self) -> httpx.MockTransport:
        return httpx.MockTransport(self)
