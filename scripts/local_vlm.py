"""Start and stop the local llama.cpp server of ``scripts/local-vlm.sh`` (for the ``vlm`` tests and benchmark).

    with LocalVLM() as url:            # http://127.0.0.1:PORT/v1, model "gemma3-270m"
        ...

Point hsm at it with ``HSM_VLM_BASE_URL=<url>``, ``HSM_VLM_MODEL=gemma3-270m`` and
``HSM_VLM_JSON_SCHEMA=1`` (llama.cpp turns the step's JSON schema into constrained decoding).
``installed()`` says whether ``scripts/local-vlm.sh install`` has been run. The server's log goes to
``.vlm/server-PORT.log``.
"""

from __future__ import annotations

import signal
import socket
import subprocess
import time
from pathlib import Path

import httpx

REPO = Path(__file__).resolve().parents[1]
SCRIPT = REPO / "scripts" / "local-vlm.sh"
VENV = REPO / ".vlm" / "venv"
MODEL_FILE = REPO / ".vlm" / "models" / "gemma3-270m-q4_k_m.gguf"
MODEL = "gemma3-270m"


def installed() -> bool:
    if not (VENV / "bin" / "python").exists() or not MODEL_FILE.is_file():
        return False
    r = subprocess.run([str(VENV / "bin" / "python"), "-c", "import llama_cpp.server"], capture_output=True)
    return r.returncode == 0


def free_port() -> int:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class LocalVLM:
    """The server as a context manager; yields its base URL once ``/v1/models`` answers."""

    def __init__(self, port: int | None = None, start_timeout_s: float = 180.0):
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}/v1"
        self.log = REPO / ".vlm" / f"server-{self.port}.log"
        self.start_timeout_s = start_timeout_s
        self.proc: subprocess.Popen | None = None

    def __enter__(self) -> str:
        self.log.parent.mkdir(parents=True, exist_ok=True)
        with open(self.log, "wb") as f:
            self.proc = subprocess.Popen(
                ["bash", str(SCRIPT), "serve", str(self.port)], stdout=f, stderr=subprocess.STDOUT, cwd=REPO
            )
        t0 = time.monotonic()
        while time.monotonic() - t0 < self.start_timeout_s:
            if self.proc.poll() is not None:
                raise RuntimeError(f"the local VLM server exited ({self.proc.returncode}); see {self.log}")
            try:
                if httpx.get(self.url + "/models", timeout=2.0).status_code == 200:
                    return self.url
            except httpx.HTTPError:
                pass
            time.sleep(0.5)
        self.__exit__()
        raise RuntimeError(f"the local VLM server did not answer within {self.start_timeout_s:.0f} s; see {self.log}")

    def __exit__(self, *exc: object) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
