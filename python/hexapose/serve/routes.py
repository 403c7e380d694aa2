"""The page's HTTP side: every request's gate, and the page's static files.

`websockets` answers plain HTTP through `process_request`, before any WebSocket handshake:
`HttpRoutes` is that hook. Every request, the handshake of /ws too, passes `guard.Access`
first (Host, Origin, and beyond loopback the token: 403 and one line said otherwise); then
GET / and the page's own files (`static_dir`: index.html, style.css, page.js) are answered from
disk, /ws goes on to the handshake while fewer than the most tabs are open, and anything
else is 404 or 405. A route never prints a traceback: a failure is a 500 and one line.
"""

from __future__ import annotations

import mimetypes
import pathlib
import re
from typing import Any, Callable

from .guard import Access

__all__ = ["HttpRoutes", "address", "response"]

_STATIC_NAME = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9._-]{0,63}")


class HttpRoutes:
    """`process_request` of the page's server (module doc); `refused` counts the requests
    the guard or the tab limit turned away."""

    def __init__(self, access: Access, static_dir: pathlib.Path, max_tabs: int,
                 open_tabs: Callable[[], int], line: Callable[[str], None]) -> None:
        self.access = access
        self.static_dir = static_dir
        self.max_tabs = max_tabs
        self.open_tabs = open_tabs
        self.line = line
        self.refused = 0

    def __call__(self, connection: Any, request: Any) -> Any:
        try:
            return self._route(connection, request)
        except Exception as exc:  # noqa: BLE001 - a route must never print a traceback
            self.line(f"error: the request {str(request.path)[:80]!r} failed: {type(exc).__name__}: {exc}")
            return response(500, "the server could not answer this request\n")

    def _refuse(self, status: int, reason: str, who: str, what: str) -> Any:
        self.refused += 1
        self.line(f"refused {who} ({what[:80]}): {reason}")
        return response(status, f"refused: {reason}\n")

    def _route(self, connection: Any, request: Any) -> Any:
        who = address(connection.remote_address)
        local = connection.local_address
        local_ip = str(local[0]) if local else None
        raw = str(request.path)
        path, _, query = raw.partition("?")
        what = f"{request.method} {raw}"
        refusal = self.access.refusal(request.headers, query, local_ip)
        if refusal is not None:
            return self._refuse(refusal.status, refusal.reason, who, what)
        if request.method != "GET":
            return response(405, f"{request.method[:20]} is not answered here: GET only\n",
                            extra=(("Allow", "GET"),))
        if path == "/ws":
            tabs = self.open_tabs()
            if tabs >= self.max_tabs:
                return self._refuse(503, f"{tabs} tabs are open, the most this server "
                                         f"serves at once", who, what)
            return None  # the WebSocket handshake
        name = "index.html" if path == "/" else path[1:]
        file = self.static_dir / name
        if not _STATIC_NAME.fullmatch(name) or not file.is_file():
            return response(404, f"not found: {path[:100]}\n")
        kind = mimetypes.guess_type(file.name)[0] or "application/octet-stream"
        if kind in ("text/javascript", "application/javascript"):
            kind = "text/javascript; charset=utf-8"
        elif kind.startswith("text/"):
            kind += "; charset=utf-8"
        extra: tuple[tuple[str, str], ...] = ()
        if self.access.token is not None:  # the page's own files and WebSocket carry it from here
            extra = (("Set-Cookie", f"{self.access.cookie_name}={self.access.token}; HttpOnly; "
                                    f"SameSite=Strict; Path=/"),)
        return response(200, "", kind, file.read_bytes(), extra)


def response(status: int, text: str, kind: str = "text/plain; charset=utf-8",
             body: bytes | None = None, extra: tuple[tuple[str, str], ...] = ()) -> Any:
    """An HTTP response of `text` (or `body`), never cached, the connection closed after it."""
    import http

    from websockets.datastructures import Headers
    from websockets.http11 import Response

    data = text.encode() if body is None else body
    headers = Headers([("Content-Type", kind), ("Content-Length", str(len(data))),
                       ("Cache-Control", "no-cache"), ("Connection", "close"),
                       ("X-Content-Type-Options", "nosniff"), *extra])
    return Response(status, http.HTTPStatus(status).phrase, headers, data)


def address(addr: Any) -> str:
    """A peer's address as the server's lines say it: host:port, [v6 host]:port."""
    if not addr:
        return "?"
    host, port = str(addr[0]), addr[1]
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"
