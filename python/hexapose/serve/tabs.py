"""The page's tabs: one WebSocket connection each, who drives, and each message read, checked and applied.

- Each tab gets the robot (`hello`: its URDF, from the same function as `hexapose export
  urdf`, so the page draws the robot file's geometry), who drives (`control`), then the latest
  frame of state whenever one is published, and sends commands (JSON messages, read through
  `messages`).
- One tab drives at a time (`Tabs.driver`): the first to send a driving command
  (`messages.DRIVING`) while nobody drives, or the one that sends `take_control`; the others
  watch, and their driving commands are refused saying who drives. A take-over, and a driving
  tab that closes, drop the velocity it was holding to zero.
- No client holds another back (`messages.BUDGETS`): each connection is read within a budget of
  frames a second (beyond, it is not read: the WebSocket and TCP push back on it alone), and
  each kind has its own budget; what goes out to a tab is one bounded queue (`Tab.outbox`) and
  the latest frame (a slow tab skips frames), sent by its own task.

All of it runs in the server's web thread (`server`); what a command changes goes to the
server's `PageSource`, which the loop's thread reads.
"""

from __future__ import annotations

import asyncio
import collections
import dataclasses
import json
import time
from typing import Any, Callable

from ..errors import HexaposeError
from ..robot import CORRECTIONS
from ..walk import GAITS
from .guard import TokenBucket
from .kinematics import solve_pose
from .messages import (BUDGETS, COALESCED, DRIVING, ERROR_BUDGET, FIELDS, FLOOD_CLOSE_S, READ_BUDGET,
                       SEQ_MAX, WATCH_READ_BUDGET, choice, decode, flag, integer, number)
from .routes import address
from .session import parse_posture

__all__ = ["Tab", "Tabs"]

OUTBOX = 64
"""messages waiting for one tab (replies, the server's words); beyond, the oldest is dropped"""
SOLVE_BUDGET = (240.0, 60.0)
"""solves a second over every connection (each holds the interpreter for up to 0.4 ms)"""


class Tab:
    """One tab's connection: what goes out to it, and its budgets (module doc)."""

    def __init__(self, ws: Any, number: int, peer: str) -> None:
        self.ws = ws
        self.number = number
        self.name = f"tab {number} ({peer})"
        self.wake = asyncio.Event()
        self.outbox: collections.deque[str] = collections.deque(maxlen=OUTBOX)
        self.frame_sent: str | None = None
        self.budgets = {kind: TokenBucket(*BUDGETS[kind]) for kind in FIELDS}
        self.reads = TokenBucket(*READ_BUDGET)
        self.watch_reads = TokenBucket(*WATCH_READ_BUDGET)  # while another tab drives
        self.errors = TokenBucket(*ERROR_BUDGET)
        self.unsaid = 0  # error replies held back by the budget, said with the next one
        self.pending: dict[str, Callable[[], None]] = {}  # coalesced kinds waiting for budget
        self.timer: asyncio.TimerHandle | None = None

    def post(self, msg: dict[str, Any] | str) -> None:
        self.outbox.append(msg if isinstance(msg, str) else json.dumps(msg))
        self.wake.set()

    def error(self, text: str) -> None:
        if not self.errors.take():
            self.unsaid += 1
            return
        if self.unsaid:
            text += f" ({self.unsaid} more refused messages were not answered)"
            self.unsaid = 0
        self.post({"type": "message", "level": "error", "text": text})



class Tabs:
    """The open tabs of one `server.Server` and what they send (module doc): `connection` is
    the WebSocket's handler, `handle` one message; what they change goes to the server's loop.
    (`server` is typed Any: naming its class here would make tabs and server import each other.)"""

    def __init__(self, server: Any) -> None:
        self.server = server
        self.clients: set[Tab] = set()
        self.driver: Tab | None = None
        self.opened = 0
        self._solves = TokenBucket(*SOLVE_BUDGET)

    async def connection(self, ws: Any) -> None:
        from websockets.exceptions import ConnectionClosed

        self.opened += 1
        client = Tab(ws, self.opened, address(ws.remote_address))
        try:
            await ws.send(json.dumps(self.server._hello()))
        except ConnectionClosed:
            return
        self.clients.add(client)
        if self.server.source is not None or not self.server._kinematics_only:
            client.post(self._control_for(client))
        sender = asyncio.create_task(self._sender(client))
        # since when this connection has been at its read budget: from the first read that had
        # to wait, until the budget is half full again (the client sent less than it allows
        # for a while; a single read without a wait is only the scheduler's lateness)
        held_since: float | None = None
        try:
            async for data in ws:
                watching = self.driver is not None and self.driver is not client
                reads = client.watch_reads if watching else client.reads
                wait = reads.wait_s()
                if wait > 0:  # over its budget: this connection is not read meanwhile
                    now = time.monotonic()
                    held_since = now if held_since is None else held_since
                    if now - held_since > FLOOD_CLOSE_S:
                        await self._close_flooding(client)
                        break
                    await asyncio.sleep(wait)
                elif reads.available() >= 0.5 * reads.burst:
                    held_since = None
                reads.take()
                self._on_message(client, data)
                await asyncio.sleep(0)  # the other tabs' turn
        except ConnectionClosed:
            pass
        finally:
            self.clients.discard(client)
            sender.cancel()
            if client.timer is not None:
                client.timer.cancel()
            client.pending.clear()
            if self.driver is client:
                self.driver = None
                if self.server.source is not None:
                    self.server.source.set_velocity((0.0, 0.0, 0.0))
                self._control_changed()

    async def _close_flooding(self, client: Tab) -> None:
        """Close a connection over its read budget for FLOOD_CLOSE_S (messages.py says why),
        said in one rate-limited line. What it had sent and was not read is dropped with it:
        the close waits a moment for the client's answer, then ends the TCP connection (its
        answer is behind the unread backlog)."""
        self.server._line(f"closed {client.name}: over its read budget for {FLOOD_CLOSE_S:g} s "
                          f"(a flood: a page sends far fewer messages)")
        client.ws.close_timeout = 0.5
        await client.ws.close(1008, f"over the read budget for {FLOOD_CLOSE_S:g} s")

    async def _sender(self, client: Tab) -> None:
        from websockets.exceptions import ConnectionClosed

        try:
            while True:
                await client.wake.wait()
                client.wake.clear()
                while client.outbox:
                    await client.ws.send(client.outbox.popleft())
                text = self.server.frame_text
                if text is not None and text is not client.frame_sent:
                    client.frame_sent = text
                    await client.ws.send(text)
        except ConnectionClosed:
            return

    def _control_for(self, client: Tab) -> dict[str, Any]:
        d = self.driver
        return {"type": "control", "you": client.name, "you_drive": d is client,
                "driver": d.name if d is not None else None}

    def _control_changed(self) -> None:
        for c in self.clients:
            c.post(self._control_for(c))

    def _take_control(self, client: Tab) -> None:
        previous = self.driver
        if previous is client:
            return
        self.driver = client
        if self.server.source is not None:  # what the previous tab held stops here
            self.server.source.set_velocity((0.0, 0.0, 0.0))
        self.server._say("info", f"{client.name} drives"
                         + (f" (taken from {previous.name})" if previous else ""))
        self._control_changed()

    # the page's messages -----------------------------------------------------------------

    def _on_message(self, client: Tab, data: str | bytes) -> None:
        try:
            self.handle(client, decode(data))
        except HexaposeError as exc:
            client.error(str(exc))
        except Exception as exc:  # noqa: BLE001 - a bug, said in one line; the tab stays connected
            client.error(f"the server could not handle that message ({type(exc).__name__}: {exc})")
            self.server._line(f"error: a message from {client.name}: {type(exc).__name__}: {exc}")

    def handle(self, client: Tab | None, msg: dict[str, Any]) -> None:
        """One message (checked by `messages.decode`; `client` None: this process's own call,
        no budget nor driver). Replies go to the client's outbox."""
        kind = msg.get("type")
        if kind not in FIELDS:
            raise HexaposeError(f"unknown message type {kind!r}")
        if kind == "ping":
            seq = integer(msg.get("seq", 0), "ping's seq", 0, SEQ_MAX)
            self._budgeted(client, kind, lambda: client.post(  # type: ignore[union-attr]
                {"type": "pong", "seq": seq, "server_wall": time.time(), "tabs": len(self.clients)}))
            return
        if kind == "solve":
            posture = parse_posture(msg.get("pose"), self.server.bounds)
            correction = choice(msg.get("correction", "none"), "correction", CORRECTIONS)
            seq = integer(msg.get("seq", 0), "solve's seq", 0, SEQ_MAX)

            def solve() -> None:
                reply = {**solve_pose(self.server.robot, posture, correction), "seq": seq}
                if client is not None:
                    client.post(reply)
            self._budgeted(client, kind, solve)
            return
        source = self.server.source
        if source is None:
            raise HexaposeError("no live robot: this server runs the kinematics mode only"
                                if self.server._kinematics_only else "the robot is starting")
        if kind == "take_control":
            if client is not None:
                self._budgeted(client, kind, lambda: self._take_control(client))  # type: ignore[arg-type]
            return
        if kind not in DRIVING:
            raise HexaposeError(f"unknown message type {kind!r}")
        apply = self._driving(msg, kind)
        if client is not None:
            if self.driver is None:
                self._take_control(client)  # the first to drive
            elif self.driver is not client:
                raise HexaposeError(f"watching: {self.driver.name} drives; this {kind} was not applied "
                                    f"(take control to drive)")

            def as_driver() -> None:  # a coalesced command taken later: still the driver's?
                if self.driver is client:
                    apply()
            self._budgeted(client, kind, as_driver)
        else:
            apply()

    def _driving(self, msg: dict[str, Any], kind: str) -> Callable[[], None]:
        """A driving command's values checked (the ranges in the error), as what applies it."""
        b = self.server.bounds
        if kind == "velocity":
            axes = msg.get("axes")
            if not isinstance(axes, list) or len(axes) != 3:
                raise HexaposeError("velocity needs axes: a list of 3 numbers (forward, sideways, turn, "
                                    "-1 to 1: fractions of the speed limits)")
            a = tuple(number(v, f"velocity axis {i}", -1.0, 1.0) for i, v in enumerate(axes))
            seq = integer(msg.get("seq", 0), "velocity's seq", 0, SEQ_MAX)
            return lambda: self.server.source.set_velocity(a, seq)  # type: ignore[union-attr]
        if kind == "pose":
            posture = parse_posture(msg.get("pose"), b)
            return lambda: self.server.source.set_posture(posture)  # type: ignore[union-attr]
        if kind == "gait":
            gait = choice(msg.get("gait"), "gait", GAITS)

            def set_gait() -> None:
                self.server.source.set_gait(gait)  # type: ignore[union-attr]
                self.server.choice = dataclasses.replace(self.server.choice, gait=gait)
            return set_gait
        if kind == "step_height":
            m = number(msg.get("m"), "step height", 0.0, b.step_height_m, "m")
            return lambda: self.server.source.set_step_height(m)  # type: ignore[union-attr]
        if kind == "configure":
            correction = choice(msg.get("correction", self.server.choice.correction), "correction",
                                CORRECTIONS)
            level = flag(msg.get("level", self.server.choice.level), "configure's level")
            return lambda: self.server._configure(correction, level)
        if kind == "record":
            on = flag(msg.get("on"), "record's on")
            return lambda: self.server._record(on)
        raise HexaposeError(f"unknown message type {kind!r}")

    def _budgeted(self, client: Tab | None, kind: str, apply: Callable[[], None]) -> None:
        """`apply` now, or (coalesced kinds) when the budget allows, or refused (module doc)."""
        if client is None:
            apply()
            return
        if kind in COALESCED:
            if kind in client.pending or not self._take(client, kind):
                client.pending[kind] = apply  # the latest waits; the one it replaces is dropped
                self._schedule(client)
                return
            apply()
            return
        if not client.budgets[kind].take():
            rate, burst = BUDGETS[kind]
            raise HexaposeError(f"too many {kind} messages: at most {rate:g} a second (bursts of "
                                f"{burst:g}); this one was refused")
        apply()

    def _take(self, client: Tab, kind: str) -> bool:
        bucket = client.budgets[kind]
        if kind == "solve":  # and the server's budget over every tab
            if bucket.wait_s() > 0 or self._solves.wait_s() > 0:
                return False
            self._solves.take()
        return bucket.take()

    def _schedule(self, client: Tab) -> None:
        if client.timer is not None or not client.pending or self.server._aloop is None:
            return
        waits = [client.budgets[k].wait_s() for k in client.pending]
        if "solve" in client.pending:
            waits.append(max(client.budgets["solve"].wait_s(), self._solves.wait_s()))
        client.timer = self.server._aloop.call_later(max(min(waits), 1e-3), self._run_pending, client)

    def _run_pending(self, client: Tab) -> None:
        client.timer = None
        if client not in self.clients:
            return
        for kind in list(client.pending):
            if self._take(client, kind):
                apply = client.pending.pop(kind)
                try:
                    apply()
                except HexaposeError as exc:
                    client.error(str(exc))
                except Exception as exc:  # noqa: BLE001 - as _on_message
                    client.error(f"the server could not handle that message ({type(exc).__name__}: {exc})")
                    self.server._line(f"error: a message from {client.name}: {type(exc).__name__}: {exc}")
        self._schedule(client)

