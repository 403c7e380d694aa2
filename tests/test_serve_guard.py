"""`hexapose serve`'s guard and messages: a foreign Host or Origin refused, the token beyond
loopback, every HTTP route a clean 4xx, page values that cannot be true refused with their range
(a server in this process, kinematics only, or the command line's)."""

from __future__ import annotations

import asyncio
import http.client
import json
import pathlib
import re
import signal
import socket
import subprocess
import sys
import time

import pytest

import hexapose
from hexapose.serve.guard import Access, bind_words, is_loopback
from hexapose.serve.messages import PageBounds, decode, flag, number
from hexapose.serve.server import ServeSettings, Server
from hexapose.serve.session import parse_posture


HEXAPOSE = pathlib.Path(sys.executable).with_name("hexapose")


def _get(port: int, path: str = "/", headers: dict | None = None, method: str = "GET") -> tuple[int, str, dict]:
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    c.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
    for k, v in {"Host": f"127.0.0.1:{port}", **(headers or {})}.items():
        if v is not None:
            c.putheader(k, v)
    c.endheaders()
    r = c.getresponse()
    body = r.read().decode("utf-8", "replace")
    c.close()
    return r.status, body, dict(r.getheaders())


def test_a_foreign_host_or_origin_is_refused_403_and_said_in_one_line(robot, tmp_path):
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True), tmp_path, None, echo=said.append)
    server.start_web()
    port = server.port
    try:
        assert _get(port)[0] == 200
        for host in (f"localhost:{port}", f"[::1]:{port}"):  # loopback's equivalents are served
            assert _get(port, headers={"Host": host})[0] == 200, host
        assert _get(port, headers={"Origin": f"http://localhost:{port}"})[0] == 200
        refused = [
            ({"Host": f"evil.example:{port}"}, "Host 'evil.example"),  # DNS rebinding: its own name
            ({"Host": f"127.0.0.1:{port + 1}"}, "is not an address this server serves"),
            ({"Host": None}, "no Host header"),
            ({"Origin": f"http://127.0.0.1:{port + 1}"}, "another site's page"),
            ({"Origin": "http://evil.example"}, "another site's page"),
            ({"Origin": "null"}, "another site's page"),
        ]
        for headers, words in refused:
            n = len(said)
            status, body, _ = _get(port, "/page.js", headers)
            assert status == 403 and words in body, (headers, status, body)
            assert len(said) == n + 1 and said[-1].startswith("refused 127.0.0.1:") and words in said[-1], said[n:]

        async def ws_from(origin: str) -> int:
            from websockets.asyncio.client import connect
            from websockets.exceptions import InvalidStatus

            try:
                async with connect(server.url.replace("http", "ws") + "ws", origin=origin):
                    return 101
            except InvalidStatus as exc:
                return exc.response.status_code

        assert asyncio.run(ws_from(f"http://127.0.0.1:{port}")) == 101
        assert asyncio.run(ws_from(f"http://127.0.0.1:{port + 7}")) == 403
        assert "Origin 'http://127.0.0.1:" in said[-1]
    finally:
        server.close()


def test_beyond_loopback_a_token_is_needed_and_the_start_says_so_in_words(robot, tmp_path):
    # what a bind means: no non-loopback address is bound here, the rules are read off
    for host in ("", "0.0.0.0", "::", "192.168.1.20", "robot.lan"):
        assert not is_loopback(host) and Access.for_bind(host, 8765).token is not None, host
    for host in ("127.0.0.1", "127.0.0.2", "::1", "localhost"):
        assert is_loopback(host) and Access.for_bind(host, 8765).token is None, host
    for host in ("", "0.0.0.0", "::"):
        assert "every interface" in bind_words(host)
    lines = Server(robot, ServeSettings(host="0.0.0.0", port=8765, kinematics_only=True), tmp_path,
                   None).start_lines()
    assert "every interface" in lines[0]
    assert any(line.startswith("warning: anyone on the network who has this URL") for line in lines), lines
    a = Access.for_bind("0.0.0.0", 8765)
    assert a.refusal({"Host": "127.0.0.1:8765"}, f"token={a.token}", "127.0.0.1") is None
    assert a.refusal({"Host": "10.1.2.3:8765"}, f"token={a.token}", "10.1.2.3") is None  # the address it came on
    assert "not an address" in a.refusal({"Host": "evil.example:8765"}, f"token={a.token}", "10.1.2.3").reason
    assert a.refusal({"Host": "10.1.2.3:8765"}, "token=wrong", "10.1.2.3").reason == "a wrong token"
    with pytest.raises(hexapose.HexaposeError, match="without a token is refused"):
        Server(robot, ServeSettings(host="0.0.0.0", require_token=False), tmp_path, None)

    # the hook that treats loopback as beyond it (`--token`): the real server's answers
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True, require_token=True), tmp_path, None,
                    echo=said.append)
    server.start_web()
    token, port = server.access.token, server.port
    try:
        assert server.url.endswith(f"/?token={token}") and len(token) >= 40
        assert _get(port)[0] == 403 and "no token" in said[-1]
        assert _get(port, "/?token=" + "x" * len(token))[0] == 403 and "wrong token" in said[-1]
        status, body, headers = _get(port, f"/?token={token}")
        assert status == 200 and "page.js" in body
        cookie = headers["Set-Cookie"].split(";")[0]
        assert "HttpOnly" in headers["Set-Cookie"] and "SameSite=Strict" in headers["Set-Cookie"]
        assert _get(port, "/page.js", {"Cookie": cookie})[0] == 200  # the page's own files carry it
        assert _get(port, "/page.js")[0] == 403

        async def ws_status(query: str) -> int:
            from websockets.asyncio.client import connect
            from websockets.exceptions import InvalidStatus

            try:
                async with connect(f"ws://127.0.0.1:{port}/ws{query}") as ws:
                    assert json.loads(await ws.recv())["type"] == "hello"
                    return 101
            except InvalidStatus as exc:
                return exc.response.status_code

        assert asyncio.run(ws_status(f"?token={token}")) == 101
        assert asyncio.run(ws_status("")) == 403
        assert asyncio.run(ws_status("?token=nope")) == 403
    finally:
        server.close()


def test_no_http_route_prints_a_traceback_each_is_a_clean_4xx(robot, tmp_path):
    said: list[str] = []
    server = Server(robot, ServeSettings(port=0, kinematics_only=True), tmp_path, None, echo=said.append)
    server.start_web()
    port = server.port

    def raw(request: bytes, end: bool = False) -> str:
        """The status line answered, or "" when the connection was closed without one (`end`:
        the request is followed by the end of the stream)."""
        with socket.create_connection(("127.0.0.1", port), timeout=60) as s:
            s.sendall(request)
            if end:
                s.shutdown(socket.SHUT_WR)
            data = b""
            try:
                while b"\r\n" not in data:
                    chunk = s.recv(4096)
                    if not chunk:
                        break
                    data += chunk
            except ConnectionResetError:
                pass
        return data.split(b"\r\n", 1)[0].decode("latin-1")

    host = f"Host: 127.0.0.1:{port}\r\n".encode()
    import logging

    records: list[logging.LogRecord] = []
    catcher = logging.Handler()
    catcher.emit = records.append  # type: ignore[method-assign]
    logging.getLogger().addHandler(catcher)
    try:
        cases = {
            b"GET /" + b"a" * 8000 + b" HTTP/1.1\r\n": "404",  # an 8 KB URL (a name too long for the disk)
            b"GET /" + b"a" * 9000 + b" HTTP/1.1\r\n": "414",  # beyond websockets' request line
            b"GET /../server.py HTTP/1.1\r\n": "404",
            b"GET /%2e%2e/server.py HTTP/1.1\r\n": "404",
            b"GET /static/../../etc/passwd HTTP/1.1\r\n": "404",
            b"GET //etc/passwd HTTP/1.1\r\n": "404",
            b"GET /page.js%00.html HTTP/1.1\r\n": "404",
            b"GET /.. HTTP/1.1\r\n": "404",
            b"GET /?" + b"q=1&" * 1500 + b" HTTP/1.1\r\n": "200",
            b"POST / HTTP/1.1\r\n": "405",
            b"PUT /page.js HTTP/1.1\r\n": "405",
            b"DELETE / HTTP/1.1\r\n": "405",
            b"OPTIONS * HTTP/1.1\r\n": "405",
            b"HEAD / HTTP/1.1\r\n": "405",
            b"BREW /pot HTTP/1.1\r\n": "405",
        }
        for line, code in cases.items():
            status = raw(line + host + b"\r\n")
            assert status.split(" ")[1:2] == [code], (line[:60], status)
        # what websockets cannot read as a request is closed without an answer, and said nowhere
        for request in (b"\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03" + b"\x00" * 40, b"GARBAGE\r\n\r\n",
                        b"GET / HTTP/1.1\r\n" + host + b"Content-Length: 5\r\n\r\nhello",
                        b"GET /\xff\xfe HTTP/1.1\r\n" + host + b"\r\n", b"GET / HTTP/1.1\r\n" + b"X: y\r\n" * 200 + b"\r\n"):
            assert raw(request, end=True) in ("", "HTTP/1.1 431 Request Header Fields Too Large"), request[:30]
        time.sleep(0.2)
        assert _get(port)[0] == 200  # still serving
    finally:
        logging.getLogger().removeHandler(catcher)
        server.close()
    assert not any(r.exc_info for r in records), [r.getMessage() for r in records]
    assert not any("Traceback" in s for s in said) and not any("error:" in s for s in said), said


def test_page_values_that_cannot_be_true_are_refused_with_their_range(robot):
    bounds = PageBounds.for_robot(robot)
    lim = hexapose.Controller(robot).limits
    assert bounds.offset_m == pytest.approx(10 * lim["max_offset"])
    pose = {"x": 0.0, "y": 0.0, "height": 0.28, "angles_deg": [0.0, 0.0, 0.0]}
    assert parse_posture(pose, bounds).height == 0.28
    for change, words in [
        ({"angles_deg": [1e308, 0, 0]}, "out of range: -180 to 180 deg"),
        ({"angles_deg": [0, 181, 0]}, "-180 to 180 deg"),
        ({"x": 5.0}, f"out of range: {-bounds.offset_m:g} to {bounds.offset_m:g} m"),
        ({"height": -0.1}, f"0 to {bounds.height_m:g} m"),
        ({"height": "0.28"}, "must be a number"),
        ({"height": True}, "not a boolean"),
        ({"x": None}, "not null"),
        ({"angles_deg": [0, 0]}, "3 numbers"),
        ({"angles_deg": {"a": 1}}, "3 numbers"),
        ({"convention": "zyx"}, "unknown convention"),
        ({"scale": 2}, "unknown field 'scale'"),
    ]:
        with pytest.raises(hexapose.HexaposeError, match=re.escape(words)):
            parse_posture({**pose, **change}, bounds)
    with pytest.raises(hexapose.HexaposeError, match="true or false"):
        flag("false", "configure's level")
    assert flag(False, "level") is False
    with pytest.raises(hexapose.HexaposeError, match="out of range"):
        number(10 ** 400, "seq", 0, 1)
    for text, words in [("[1]", "JSON object"), ('{"type": "velocity", "axes": [NaN, 0, 0]}', "NaN is not"),
                        (b"\xff", "binary frame"), ("[" * 2000 + "]" * 2000, "nested deeper"),
                        ("{" + "x" * 5000 + "}", "at most 4096"), ('{"type": "fly"}', "unknown message type")]:
        with pytest.raises(hexapose.HexaposeError, match=re.escape(words)):
            decode(text)

def test_the_command_line_prints_the_token_url_and_where_it_listens(tmp_path):
    proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--kinematics", "--port", "0", "--token",
                             "--out", str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        first, second, third = (proc.stdout.readline() for _ in range(3))  # type: ignore[union-attr]
        m = re.search(r"at (http://127\.0\.0\.1:(\d+)/)\?token=([\w-]+) ", first)
        assert m is not None, first
        assert "loopback (127.0.0.1: this machine only)" in second and "token is needed" in third
        port, token = int(m.group(2)), m.group(3)
        assert _get(port)[0] == 403 and _get(port, f"/?token={token}")[0] == 200
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(30)
