"""The viewer's HTTP server: the page, the vendored three.js and the scene files, on 127.0.0.1 only.

Routes (GET only)::

    /                        the viewer page (``hsm/data/viewer/index.html``)
    /static/<path>           the page's scripts, styles and the vendored three.js
    /api/scenes              JSON list of the scenes served (one, or every scene of a batch folder)
    /scene/<name>/<file>     scene.json, scene.glb, views.png or top.png of one scene

Nothing else is served: scene names come from the folder scan, file names from a fixed list,
and static paths must resolve inside the package's viewer folder.
"""

from __future__ import annotations

import json
import mimetypes
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from typing import Any
from urllib.parse import unquote, urlsplit

from ..errors import InputError

THREE_VERSION = "0.187.0"
HOST = "127.0.0.1"
SCENE_FILES = {
    "scene.json": "application/json",
    "scene.glb": "model/gltf-binary",
    "views.png": "image/png",
    "top.png": "image/png",
}


def _static_root() -> Path:
    return Path(str(resources.files("hsm") / "data" / "viewer"))


def _summary(name: str, folder: Path) -> dict[str, Any]:
    """What the scene list shows for one scene folder."""
    info: dict[str, Any] = {"name": name, "objects": None, "room_type": None, "text": "", "thumbnail": None}
    for thumb in ("views.png", "top.png"):
        if (folder / thumb).is_file():
            info["thumbnail"] = f"/scene/{name}/{thumb}"
            break
    try:
        data = json.loads((folder / "scene.json").read_text(encoding="utf-8"))
        info.update(
            objects=len(data.get("objects", [])),
            room_type=data.get("room", {}).get("room_type"),
            text=str(data.get("text", ""))[:300],
        )
    except (OSError, ValueError):
        info["error"] = "scene.json could not be read"
    return info


def find_scenes(path: str | Path) -> dict[str, Path]:
    """Scene folders to serve, by name: ``path`` itself when it holds ``scene.json``, else its
    sub-folders that do (a batch folder), sorted by name."""
    p = Path(path)
    if not p.is_dir():
        raise InputError(f"{p} is not a folder (give a scene folder or a batch folder)")
    if (p / "scene.json").is_file():
        return {p.resolve().name or "scene": p}
    found = {d.name: d for d in sorted(p.iterdir()) if d.is_dir() and (d / "scene.json").is_file()}
    if not found:
        raise InputError(f"no scene.json in {p} or in its sub-folders")
    return found


class ViewerServer:
    """Serves the viewer for ``path`` on ``127.0.0.1:port`` (``port=0``: any free port)."""

    def __init__(self, path: str | Path, port: int = 0) -> None:
        self.root = Path(path)
        self.scenes = find_scenes(self.root)
        self.mode = "scene" if (self.root / "scene.json").is_file() else "batch"
        handler = _make_handler(self)
        try:
            self.httpd = ThreadingHTTPServer((HOST, port), handler)
        except OSError as e:
            raise InputError(
                f"cannot listen on {HOST}:{port} ({e.strerror or e}); try --port 0 for a free port"
            ) from None
        self.httpd.daemon_threads = True
        self._thread: threading.Thread | None = None

    @property
    def port(self) -> int:
        return int(self.httpd.server_address[1])

    @property
    def url(self) -> str:
        return f"http://{HOST}:{self.port}/"

    def scene_list(self) -> dict[str, Any]:
        if self.mode == "batch":  # pick up scenes a running batch has finished since
            try:
                self.scenes = find_scenes(self.root)
            except InputError:
                pass
        return {
            "mode": self.mode,
            "root": str(self.root),
            "three": THREE_VERSION,
            "scenes": [_summary(n, d) for n, d in self.scenes.items()],
        }

    def serve_forever(self) -> None:
        self.httpd.serve_forever(poll_interval=0.2)

    def start(self) -> ViewerServer:
        """Serve in a background thread (tests, notebooks); :meth:`close` stops it."""
        self._thread = threading.Thread(target=self.serve_forever, name="hsm-viewer", daemon=True)
        self._thread.start()
        return self

    def close(self) -> None:
        if self._thread is not None:
            self.httpd.shutdown()
            self._thread.join()
            self._thread = None
        self.httpd.server_close()

    def __enter__(self) -> ViewerServer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _make_handler(server: ViewerServer) -> type[BaseHTTPRequestHandler]:
    static = _static_root().resolve()

    class Handler(BaseHTTPRequestHandler):
        server_version = "hsm-viewer"

        def log_message(self, format: str, *args: Any) -> None:  # quiet: no access log on stderr
            return

        def _send(self, status: HTTPStatus, body: bytes, ctype: str) -> None:
            self.send_response(status)
            self.send_header("Content-Type", ctype)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.send_header("X-Content-Type-Options", "nosniff")
            self.end_headers()
            if self.command != "HEAD":
                self.wfile.write(body)

        def _not_found(self) -> None:
            self._send(HTTPStatus.NOT_FOUND, b"not found\n", "text/plain; charset=utf-8")

        def do_HEAD(self) -> None:
            self.do_GET()

        def do_GET(self) -> None:
            path = unquote(urlsplit(self.path).path)
            if path in ("/", "/index.html"):
                return self._file(static / "index.html")
            if path == "/api/scenes":
                body = json.dumps(server.scene_list()).encode("utf-8")
                return self._send(HTTPStatus.OK, body, "application/json")
            if path.startswith("/static/"):
                target = (static / path[len("/static/") :]).resolve()
                if not target.is_relative_to(static):
                    return self._not_found()
                return self._file(target)
            parts = path.split("/")
            if len(parts) == 4 and parts[1] == "scene" and parts[2] in server.scenes and parts[3] in SCENE_FILES:
                return self._file(server.scenes[parts[2]] / parts[3], SCENE_FILES[parts[3]])
            return self._not_found()

        def _file(self, target: Path, ctype: str | None = None) -> None:
            if not target.is_file():
                return self._not_found()
            if ctype is None:
                ctype = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".md": "text/plain"}.get(
                    target.suffix, mimetypes.guess_type(target.name)[0] or "application/octet-stream"
                )
                if ctype.startswith("text/"):
                    ctype += "; charset=utf-8"
            try:
                body = target.read_bytes()
            except OSError:
                return self._not_found()
            self._send(HTTPStatus.OK, body, ctype)

    return Handler
