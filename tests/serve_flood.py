"""A flood of every kind of message at `hexapose serve`, from connections that do not drive
(tests/test_serve_clients.py runs it in a process of its own beside a driving tab).

    python tests/serve_flood.py WS_URL SECONDS

Each connection sends one kind as fast as the server takes it: solve requests, record toggles,
configure changes, velocity and pose commands (refused: another tab drives), malformed frames
(binary not UTF-8, deeply nested JSON, non-numbers, huge numbers, unknown fields, texts over
the size limit); one connection reads nothing back at all (a tab that froze). A connection the
server closes is opened again. It prints one JSON line: per kind, the messages sent, the
replies read and the times the server closed the connection.
"""

from __future__ import annotations

import asyncio
import itertools
import json
import sys
import time

POSE = {"x": 0.0, "y": 0.0, "height": 0.28, "angles_deg": [0.0, 0.0, 5.0]}
MALFORMED = [
    b"\xff\xfe\x80 not utf-8",
    "[" * 2000 + "]" * 2000,
    json.dumps({"type": "velocity", "axes": ["fast", 0, 0]}),
    '{"type": "velocity", "axes": [1e999, 0, 0]}',
    '{"type": "ping", "seq": ' + "9" * 4000 + "}",
    json.dumps({"type": "pose", "pose": {**POSE, "angles_deg": [1e308, 0, 0]}}),
    json.dumps({"type": "configure", "level": "false"}),
    json.dumps({"type": "velocity", "axes": [0, 0, 0], "extra": {"a": [1, 2, 3]}}),
    "x" * 6000,
    "not json at all",
]
KINDS = {
    "solve": itertools.cycle([json.dumps({"type": "solve", "pose": POSE, "correction": "rolling", "seq": 1})]),
    "record": itertools.cycle([json.dumps({"type": "record", "on": True}), json.dumps({"type": "record", "on": False})]),
    "configure": itertools.cycle([json.dumps({"type": "configure", "correction": "none"}),
                                  json.dumps({"type": "configure", "correction": "rolling"})]),
    "velocity": itertools.cycle([json.dumps({"type": "velocity", "axes": [-1, 0.5, 1], "seq": 5})]),
    "pose": itertools.cycle([json.dumps({"type": "pose", "pose": {**POSE, "height": 0.2}})]),
    "malformed": itertools.cycle(MALFORMED),
    "frozen": itertools.cycle([json.dumps({"type": "solve", "pose": POSE, "correction": "none", "seq": 2})]),
}


async def flood(url: str, kind: str, seconds: float, counts: dict[str, dict[str, int]]) -> None:
    """Send `kind` as fast as the server takes it for `seconds`; when the server closes the
    connection (over its read budget for a few seconds: messages.FLOOD_CLOSE_S), open another,
    as a flood that means it would."""
    from websockets.asyncio.client import connect
    from websockets.exceptions import ConnectionClosed

    c = counts.setdefault(kind, {"sent": 0, "replies": 0, "errors": 0, "closed_by_server": 0})
    end = time.monotonic() + seconds
    messages = KINDS[kind]
    while time.monotonic() < end:
        # a short close: the server reads a flooding connection slowly, its close waits behind
        async with connect(url, max_size=2 ** 22, open_timeout=30, close_timeout=1) as ws:
            await ws.recv()  # hello

            async def read() -> None:
                try:
                    async for text in ws:
                        msg = json.loads(text)
                        if msg.get("type") != "state":
                            c["replies"] += 1
                            c["errors"] += msg.get("level") == "error"
                except ConnectionClosed:  # closed by the server: the sender sees it too
                    pass

            reader = None if kind == "frozen" else asyncio.create_task(read())
            while time.monotonic() < end:
                try:
                    await ws.send(next(messages))
                except ConnectionClosed:
                    c["closed_by_server"] += 1
                    break
                c["sent"] += 1
                await asyncio.sleep(0)  # this process's reader tasks their turn
            if reader is not None:
                reader.cancel()
                await asyncio.gather(reader, return_exceptions=True)


async def main(url: str, seconds: float) -> None:
    counts: dict[str, dict[str, int]] = {}
    # two connections of solve requests: the server's budget over every tab is met too
    kinds = ["solve", "solve", "record", "configure", "velocity", "pose", "malformed", "frozen"]
    results = await asyncio.gather(*(flood(url, k, seconds, counts) for k in kinds), return_exceptions=True)
    failed = [f"{type(r).__name__}: {r}" for r in results if isinstance(r, BaseException)]
    print(json.dumps({"counts": counts, "failed": failed}), flush=True)


if __name__ == "__main__":
    asyncio.run(main(sys.argv[1], float(sys.argv[2])))
