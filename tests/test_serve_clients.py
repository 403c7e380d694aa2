"""Several tabs on one live `hexapose serve` (the simulated robot, a process of its own; issue
16): every malformed message answered in words, one tab drives and the others watch until they
take control, a flood from other tabs never displaces nor delays the driver, record spam writes
one folder at a time."""

from __future__ import annotations

import asyncio
import json
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from hexapose.serve.messages import FLOOD_CLOSE_S, READ_BUDGET


HEXAPOSE = pathlib.Path(sys.executable).with_name("hexapose")


# who may drive, and no client starving another (issue 16) -----------------------------------


class _LiveServer:
    """`hexapose serve --no-browser --port 0` (the simulated robot) in a process of its own,
    every line it prints kept."""

    def __init__(self, out: pathlib.Path, *args: str) -> None:
        self.proc = subprocess.Popen([str(HEXAPOSE), "serve", "--no-browser", "--port", "0", "--out", str(out),
                                      *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        first = self.proc.stdout.readline()  # type: ignore[union-attr]
        m = re.search(r"at (http://127\.0\.0\.1:(\d+)/)", first)
        assert m is not None, first + self.proc.stdout.read()  # type: ignore[union-attr]
        self.url, self.port, self.out = m.group(1), int(m.group(2)), out
        self.ws_url = self.url.replace("http://", "ws://") + "ws"
        self.lines = [first]
        threading.Thread(target=lambda: self.lines.extend(self.proc.stdout), daemon=True).start()  # type: ignore[arg-type]

    def output(self) -> str:
        return "".join(self.lines)

    def rss_mb(self) -> float:
        for line in open(f"/proc/{self.proc.pid}/status"):
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
        raise AssertionError("no VmRSS")

    def stop(self) -> None:
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()


@pytest.fixture(scope="module")
def live(tmp_path_factory):
    server = _LiveServer(tmp_path_factory.mktemp("live"))
    try:
        yield server
    finally:
        server.stop()
    assert "Traceback" not in server.output(), server.output()


async def _next(ws, kinds: tuple[str, ...], timeout: float = 10.0) -> dict:
    """The next message of one of `kinds` (frames of state skipped)."""
    end = time.monotonic() + timeout
    while True:
        msg = json.loads(await asyncio.wait_for(ws.recv(), max(0.01, end - time.monotonic())))
        if msg["type"] in kinds:
            return msg


async def _next_error(ws, timeout: float = 10.0) -> dict:
    """The next error message (frames and the server's other words skipped)."""
    end = time.monotonic() + timeout
    while True:
        msg = await _next(ws, ("message",), max(0.01, end - time.monotonic()))
        if msg["level"] == "error":
            return msg


MALFORMED = [  # (the frame, words its error reply has)
    (b"\xff\xfe\x80 binary, not UTF-8", "binary frame"),
    (b'{"type": "ping"}', "binary frame"),
    ("not json", "not a JSON message"),
    ("[" * 2000 + "]" * 2000, "nested deeper"),
    ('{"type": "velocity", "axes": [NaN, 0, 0]}', "NaN is not a JSON number"),
    ('{"type": "velocity", "axes": [1e999, 0, 0]}', "out of range: -1 to 1"),
    (json.dumps({"type": "velocity", "axes": ["fast", 0, 0]}), "must be a number"),
    (json.dumps({"type": "velocity", "axes": [5, 0, 0]}), "out of range: -1 to 1"),
    (json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": "abc"}), "whole number"),
    ('{"type": "ping", "seq": ' + "9" * 3000 + "}", "out of range"),
    ('{"type": "ping", "seq": ' + "9" * 4090 + "}", "at most 4096"),
    (json.dumps({"type": "velocity", "axes": [0, 0, 0], "boost": 1}), "unknown field 'boost'"),
    (json.dumps({"type": "pose", "pose": {"x": 0, "y": 0, "height": 0.28, "angles_deg": [1e308, 0, 0]}}),
     "-180 to 180 deg"),
    (json.dumps({"type": "pose", "pose": [1, 2]}), "a pose must be a JSON object"),
    (json.dumps({"type": "configure", "level": "false"}), "true or false (a JSON boolean)"),
    (json.dumps({"type": "record", "on": 1}), "true or false"),
    (json.dumps({"type": "step_height", "m": "0.05"}), "must be a number"),
    (json.dumps({"type": "step_height", "m": 1e308}), "out of range"),
    (json.dumps({"type": "cycle_time", "s": 0}), "cycle time 0 s is out of range: 0.001 to 100 s"),
    (json.dumps({"type": "cycle_time", "s": "1"}), "must be a number"),
    (json.dumps({"type": "configure", "duty": 0.3}), "duty factor 0.3 is out of range: 0.5 to 0.95"),
    (json.dumps({"type": "gait", "gait": 3}), "unknown gait"),
    (json.dumps({"type": "solve", "pose": {"x": 0}}), "height"),
    (json.dumps({"type": "fly"}), "unknown message type"),
    (json.dumps([1, 2]), "JSON object"),
    ("x" * 5000, "at most 4096"),
]


@pytest.mark.realtime  # the live server (its loop in real time)
def test_every_malformed_message_gets_an_error_reply_and_the_connection_stays(live):
    async def talk() -> list[str]:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            assert json.loads(await ws.recv())["type"] == "hello"
            assert (await _next(ws, ("control",)))["you_drive"] is False
            replies = []
            for frame, _ in MALFORMED:
                await ws.send(frame)
                msg = await _next_error(ws)
                replies.append(msg["text"])
            await ws.send(json.dumps({"type": "ping", "seq": 9}))
            assert (await _next(ws, ("pong",)))["seq"] == 9  # the same connection, still answered
            return replies

    replies = asyncio.run(talk())
    for (frame, words), text in zip(MALFORMED, replies):
        assert words in text, (str(frame)[:60], text)
    assert "Traceback" not in live.output()


@pytest.mark.realtime  # the live server (its loop in real time)
def test_one_tab_drives_the_others_watch_until_they_take_control(live):
    async def talk() -> None:
        from websockets.asyncio.client import connect

        # close_timeout: this test stops reading a's and b's frames before it closes them (a page
        # reads every one), so their receive queues are full and the close handshake would wait
        # the library's 10 s each (20 s of this test's 23); after 0.5 s the TCP connection ends,
        # as a closed tab's does, which is what the server must see
        async with connect(live.ws_url, max_size=2 ** 22, close_timeout=0.5) as a, \
                connect(live.ws_url, max_size=2 ** 22, close_timeout=0.5) as b:
            for ws in (a, b):
                await ws.recv()
                assert (await _next(ws, ("control",)))["driver"] is None
            await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
            ca, cb = await _next(a, ("control",)), await _next(b, ("control",))
            assert ca["you_drive"] and not cb["you_drive"] and cb["driver"] == ca["you"]
            await b.send(json.dumps({"type": "velocity", "axes": [0, 1, 0], "seq": 1}))
            refusal = await _next_error(b)
            assert f"watching: {ca['you']} drives" in refusal["text"] and "take control" in refusal["text"]
            # the robot walks forward under a's command only
            end = time.monotonic() + 10
            while True:
                await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 1}))
                f = await _next(a, ("state",))
                if f["velocity"][0] > 0.05:
                    break
                assert time.monotonic() < end
            assert abs(f["velocity"][1]) < 1e-9
            await b.send(json.dumps({"type": "take_control"}))
            assert (await _next(b, ("control",)))["you_drive"] is True
            assert (await _next(a, ("control",)))["you_drive"] is False
            # a keeps holding W (its page sends it 20 times a second): refused, and the robot stops
            end = time.monotonic() + 15
            refused = 0
            while True:
                await a.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 2}))
                msg = await _next(a, ("state", "message"))
                refused += msg["type"] == "message" and msg["text"].startswith("watching")
                if msg["type"] == "state" and msg["velocity"][0] == 0.0 and not msg["walking"]:
                    break
                assert time.monotonic() < end, msg
                await asyncio.sleep(0.02)
            assert refused > 0
            await b.send(json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": 3}))
        # both closed: nobody drives, the next tab's first command drives
        async with connect(live.ws_url, max_size=2 ** 22) as c:
            await c.recv()
            assert (await _next(c, ("control",)))["driver"] is None

    asyncio.run(talk())


@pytest.mark.realtime  # the live server, its delays timed
def test_a_flood_of_every_kind_from_other_tabs_never_displaces_the_driver_nor_delays_it_and_is_cut_off(live):
    """The driving tab sends a new velocity every 50 ms for 16 s; from 3 s on, another process
    floods the server from eight other connections (tests/serve_flood.py: solve, record,
    configure, velocity, pose, malformed frames, one that never reads), each opened again when
    the server closes it (over its read budget for FLOOD_CLOSE_S: the last are let go within
    seconds of the flood's end, where they were read for a minute before). Each velocity's way to
    the controller is measured on this machine's wall clock (time.time: the tab's send, the
    server's receipt and the tick that took it, echoed in the frames), so it includes the web
    thread's delay in reading it. Load-tolerant: the bound is on the 95th percentile (100 ms,
    the issue's), the worst is printed; the median is held to the same 100 ms. The flooding
    process runs at nice 10 (a flood from the network does not use this machine's processor;
    on the two shared cores it would otherwise take one from the server)."""
    async def drive_under_flood() -> dict:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            await ws.recv()
            sent: dict[int, float] = {}
            used: dict[int, tuple[float, float]] = {}
            controls, errors = [], []

            async def read() -> None:
                async for text in ws:
                    m = json.loads(text)
                    if m["type"] == "state" and m["ack"] in sent and m["ack"] not in used:
                        used[m["ack"]] = (m["ack_received_wall"], m["ack_applied_wall"])
                    elif m["type"] == "control":
                        controls.append(m)
                    elif m["type"] == "message" and m["level"] == "error":
                        errors.append(m["text"])

            reader = asyncio.create_task(read())
            flood = rss_before = None
            t0 = time.monotonic()
            seq = 0
            while time.monotonic() - t0 < 16.0:
                seq += 1
                sent[seq] = time.time()
                await ws.send(json.dumps({"type": "velocity", "axes": [0.5 + 0.5 * (seq % 2), 0, 0], "seq": seq}))
                if flood is None and time.monotonic() - t0 > 3.0:
                    rss_before = live.rss_mb()
                    # at nice 10: an attacker on the network does not take this machine's processor
                    flood = subprocess.Popen(["nice", "-n", "10", sys.executable,
                                              str(pathlib.Path(__file__).with_name("serve_flood.py")),
                                              live.ws_url, "11"], stdout=subprocess.PIPE, text=True)
                await asyncio.sleep(0.05)
            # waited for in a thread: this tab keeps reading (and answering the server's pings)
            flood_out = (await asyncio.to_thread(flood.communicate, timeout=120))[0]  # type: ignore[union-attr]
            rss_after = live.rss_mb()
            await asyncio.sleep(0.3)
            reader.cancel()
            # still driving until the server has let every flooding connection go (what it had
            # read of them is answered first; their unread backlog goes with the close)
            end = time.monotonic() + 3 * FLOOD_CLOSE_S + 5.0
            while True:
                await ws.send(json.dumps({"type": "ping", "seq": 1}))
                if (await _next(ws, ("pong",)))["tabs"] == 1:
                    break
                assert time.monotonic() < end, "the flooding connections were never let go"
                await asyncio.sleep(0.5)
            return {"sent": sent, "used": used, "controls": controls, "errors": errors,
                    "flood": json.loads(flood_out), "rss": (rss_before, rss_after)}

    r = asyncio.run(drive_under_flood())
    sent, used = r["sent"], r["used"]
    counts = r["flood"]["counts"]
    print("flood:", json.dumps(counts), "rss MB before/after:", r["rss"])
    # the flood was real: every kind sent thousands, and was answered (refused) in words
    for kind in ("solve", "record", "configure", "velocity", "pose", "malformed", "frozen"):
        assert counts[kind]["sent"] > 500, (kind, counts)  # 11 s: some times each kind's budget
    for kind in ("record", "configure", "velocity", "pose", "malformed"):
        assert counts[kind]["errors"] > 10, (kind, counts)
    assert counts["solve"]["replies"] > 100
    # never displaced: told it drives once, and nothing else
    assert [c["you_drive"] for c in r["controls"]] == [False, True], r["controls"]
    assert r["errors"] == [], r["errors"][:5]
    # every command it sent reached the controller: the frame that echoes it, or (a frame
    # skipped: a slow web thread sends the latest) the first that echoes a later one, which is
    # when the controller had this command or a newer one (an upper bound on this one's time)
    acked = sorted(used)
    assert len(acked) > 0.5 * len(sent), (len(acked), len(sent))
    to_tick, receipt_to_tick = [], []
    for s in sent:
        i = int(np.searchsorted(acked, s))
        if i == len(acked):
            assert s > len(sent) - 4, s  # only the last few may be in flight at the end
            continue
        received, applied = used[acked[i]]
        to_tick.append((applied - sent[s]) * 1e3)
        if acked[i] == s:
            receipt_to_tick.append((applied - received) * 1e3)
    to_tick, receipt_to_tick = np.array(to_tick), np.array(receipt_to_tick)
    print(f"{len(acked)} of {len(sent)} commands echoed; send to the tick that took it: median "
          f"{np.median(to_tick):.1f} ms, 95th percentile {np.percentile(to_tick, 95):.1f} ms, worst "
          f"{to_tick.max():.1f} ms; the server's receipt to the tick: median {np.median(receipt_to_tick):.1f}, "
          f"worst {receipt_to_tick.max():.1f} ms")
    assert np.percentile(to_tick, 95) <= 100.0 and np.median(to_tick) <= 100.0
    # memory stays flat: the flood of some 100 000 messages leaves the server within 60 MB
    before, after = r["rss"]
    assert after - before < 60.0, r["rss"]
    out = live.output()
    assert "Traceback" not in out and "the drive stopped" not in out, out[-3000:]


@pytest.mark.realtime  # the live server, a flood's duration timed
def test_a_connection_over_its_read_budget_for_seconds_is_closed_and_its_backlog_dropped(live):
    """One connection sends pings as fast as it can and reads nothing (its socket buffers fill
    with thousands of unread messages): the server closes it (1008, policy violation) after
    FLOOD_CLOSE_S over its read budget and says so in one line, rather than reading the backlog
    at the budget for as long as it takes (a minute and more); a tab open beside it all along
    is not closed and is answered after it."""
    async def talk() -> tuple[float, int, int, dict]:
        from websockets.asyncio.client import connect
        from websockets.exceptions import ConnectionClosed

        ping = json.dumps({"type": "ping", "seq": 7})
        async with connect(live.ws_url, max_size=2 ** 22) as calm, \
                connect(live.ws_url, max_size=2 ** 22, close_timeout=1) as flood:
            await calm.recv()
            await flood.recv()
            t0, code, sent = time.monotonic(), 0, 0
            while time.monotonic() - t0 < 4 * FLOOD_CLOSE_S + 10.0:
                try:
                    for _ in range(200):
                        await flood.send(ping)
                        sent += 1
                except ConnectionClosed as exc:
                    code = exc.rcvd.code if exc.rcvd is not None else -1
                    break
                await asyncio.sleep(0)
            took = time.monotonic() - t0
            await calm.send(json.dumps({"type": "ping", "seq": 8}))
            return took, code, sent, await _next(calm, ("pong",), timeout=30.0)

    took, code, sent, pong = asyncio.run(talk())
    print(f"closed after {took:.1f} s and {sent} messages sent, code {code}")
    assert code in (1008, -1), code  # 1008 read, or the TCP connection ended first (the abort)
    assert took < 4 * FLOOD_CLOSE_S + 10.0
    assert sent > FLOOD_CLOSE_S * READ_BUDGET[0]  # a flood: more than the budget lets be read
    assert pong["seq"] == 8
    assert f"over its read budget for {FLOOD_CLOSE_S:g} s" in live.output(), live.output()[-2000:]


@pytest.mark.realtime  # the live server, its ticks timed
def test_record_spam_from_the_driver_writes_one_folder_at_a_time_and_the_loop_keeps_going(live):
    """Record on/off 400 times in 2 s from the driving tab: the budget (2 a second) and the one
    writer refuse the rest in words, the loop is never restarted (its watchdog untripped) and
    its ticks keep coming."""
    before = set(live.out.glob("recording-*"))

    async def spam() -> tuple[list[str], list[tuple[float, int]]]:
        from websockets.asyncio.client import connect

        async with connect(live.ws_url, max_size=2 ** 22) as ws:
            await ws.recv()
            await ws.send(json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": 1}))
            first, then = await _next(ws, ("control",)), await _next(ws, ("control",))
            assert first["driver"] is None and then["you_drive"] is True, (first, then)
            errors: list[str] = []
            ticks: list[tuple[float, int]] = []
            started: list[str] = []  # the folders "recording into", in order
            ended: list[str] = []  # each recording's last word: written, or why not

            async def read() -> None:
                async for text in ws:
                    m = json.loads(text)
                    if m["type"] == "state":
                        ticks.append((time.monotonic(), m["k"]))
                    elif m["type"] == "message" and m["level"] == "error":
                        errors.append(m["text"])
                        if m["text"].startswith(("nothing was recorded", "the recording ")):
                            ended.append(m["text"])
                    elif m["type"] == "message" and m["text"].startswith("recording into "):
                        started.append(m["text"].removeprefix("recording into "))
                    elif m["type"] == "recorded":
                        ended.append(m["folder"])

            reader = asyncio.create_task(read())
            for i in range(400):
                await ws.send(json.dumps({"type": "record", "on": i % 2 == 0}))
                await asyncio.sleep(0.005)
            await ws.send(json.dumps({"type": "record", "on": False}))
            # which of the spam's messages the budget lets through (one each 0.5 s) is the
            # timing's: each may be an "on" or an "off", and a recording of fewer than two ticks
            # is not written, so the spam alone may write no folder. Then, with the budget
            # refilled and the writer done, one recording of 1 s: the recorder still works
            await asyncio.sleep(3.0)
            await ws.send(json.dumps({"type": "record", "on": True}))
            await asyncio.sleep(1.0)
            await ws.send(json.dumps({"type": "record", "on": False}))
            # the folders written meanwhile (every recording started has had its last word:
            # written, or nothing recorded; the writer writes one at a time), the loop watched
            end = time.monotonic() + 30.0
            while len(ended) < len(started):
                assert time.monotonic() < end, ("a recording never ended", started, ended)
                await asyncio.sleep(0.1)
            await asyncio.sleep(1.0)
            reader.cancel()
            return errors, ticks

    errors, ticks = asyncio.run(spam())
    assert any("too many record messages: at most 2 a second" in e for e in errors), errors[:5]
    written = set(live.out.glob("recording-*")) - before
    # 2 s at 2 a second and a burst of 4: at most 4 starts, and the one after
    assert 1 <= len(written) <= 9, (sorted(written), errors[-5:])
    out = live.output()
    assert "the drive stopped" not in out and "Traceback" not in out, out[-3000:]
    # one loop throughout (a restart counts k from 0 again), ticking at the control rate's order
    ks = [k for _, k in ticks]
    assert ks == sorted(ks) and len(ks) > 100, (len(ks), ks[:5], ks[-5:])
    elapsed = ticks[-1][0] - ticks[0][0]
    assert ks[-1] - ks[0] > 0.5 * 200.0 * elapsed, (ks[0], ks[-1], elapsed)
