"""A stall of the machine in the one real-time loop (`runtime.loop.run_loop`): the drive holds
the gait through it (the later deadlines moved on), the planned run catches up. On a fake wall
clock (time.perf_counter and time.sleep replaced): no test here waits on the real one."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from hexapose.cli import main
from hexapose.hardware.log import EventLog
from hexapose.runtime import loop as loop_module
from hexapose.runtime.stops import StopSignals

RATE = 100.0
PERIOD = 1.0 / RATE


@pytest.fixture
def fake_clock(monkeypatch):
    """A wall clock that moves only when the loop sleeps or a stall is played (`now[0]`, s)."""
    now = [1000.0]
    monkeypatch.setattr(time, "perf_counter", lambda: now[0])
    monkeypatch.setattr(time, "sleep", lambda s: now.__setitem__(0, now[0] + max(0.0, s)))
    return now


class _StallingSource:
    """A loop's source of `n` ticks of zero targets, one period apart; at tick `stall_at` its
    step takes `stall_s` of the (fake) wall clock."""

    counted = "ticks"
    begin_event = "begin"
    uncommanded: dict[str, str] = {}

    def __init__(self, clock, n: int, stall_at: int, stall_s: float) -> None:
        self.clock, self.n_ticks, self.stall_at, self.stall_s = clock, n, stall_at, stall_s
        self.rate = RATE
        self.q0 = np.zeros((6, 3))

    def time_of(self, k):
        return k * PERIOD

    def begin_line(self):
        return ""

    def at(self, k, t, attitude):
        if k == self.stall_at:
            self.clock[0] += self.stall_s
        return loop_module.Tick(k, self.q0)

    def log(self, *args):
        pass

    def sent(self, tick):
        pass

    def after(self, k, t, tick):
        pass

    def commanded(self):
        return None

    def status_line(self, t):
        return ""

    def close(self):
        pass


class _ClockedBody:
    """Keeps the (fake) wall clock at every send."""

    name = "clocked"

    def __init__(self, clock) -> None:
        self.clock, self.sent_at = clock, []

    def start(self, q0, events, t0):
        pass

    def send(self, q, k):
        self.sent_at.append(self.clock[0])

    def advance(self, now):
        pass

    def attitude(self):
        return None

    def stop(self, code):
        return "hold"

    def summary(self):
        return {}

    def close(self):
        pass


HOLD_AFTER_S = 2 * PERIOD  # this file's loop holds after two periods (the drive's: 50 ms)


def _play(clock, tmp_path, hold: bool, stall_s: float):
    tmp_path.mkdir(parents=True, exist_ok=True)
    source, body = _StallingSource(clock, 30, 10, stall_s), _ClockedBody(clock)
    events = EventLog(tmp_path / "events.jsonl")
    with StopSignals() as signals:
        end = loop_module.run_loop(source, body, events, signals, overrun_s=None,
                                   hold_after_s=HOLD_AFTER_S if hold else None)
    events.close()
    assert end.stop.code == "completed" and end.n_sent == 30
    return np.diff(body.sent_at), end


def test_after_a_stall_the_drives_ticks_come_a_period_apart_and_a_planned_run_catches_up(fake_clock, tmp_path):
    stall = 3.5 * PERIOD
    gaps, end = _play(fake_clock, tmp_path / "hold", True, stall)
    # tick 10 is sent 3.5 periods late; from then on every tick one period after the last
    assert gaps[9] == pytest.approx(PERIOD + stall, abs=1e-9)
    np.testing.assert_allclose(gaps[10:], PERIOD, atol=1e-9)
    np.testing.assert_allclose(end.held, [stall], atol=1e-9)
    assert end.lateness[10] == pytest.approx(stall, abs=1e-9) and np.all(np.abs(end.lateness[11:]) < 1e-9)
    # the run's plan keeps its absolute deadlines: ticks 11, 12 and 13 go at once, the catch-up
    gaps, end = _play(fake_clock, tmp_path / "catch-up", False, stall)
    np.testing.assert_allclose(gaps[10:13], 0.0, atol=1e-9)
    assert gaps[13] == pytest.approx(0.5 * PERIOD, abs=1e-9) and end.held.size == 0


def test_a_tick_late_by_less_than_the_hold_moves_no_deadline(fake_clock, tmp_path):
    # jitter is not a stall: the deadlines stay on the clock's origin, the next tick catches up
    gaps, end = _play(fake_clock, tmp_path, True, 1.5 * PERIOD)
    assert end.held.size == 0
    assert gaps[10] == 0.0  # the tick after is already due: sent at once
    assert gaps[11] == pytest.approx(0.5 * PERIOD, abs=1e-9)  # and the next on its deadline


STALL_S, STALL_EVERY = 0.15, 97  # ticks at 200 Hz: about twice a second, below the 0.2 s watchdog


@pytest.mark.parametrize("hold", [True, False], ids=["held", "caught-up"])
def test_a_walk_through_150_ms_stalls_walks_on_when_held_and_falls_when_caught_up(fake_clock, tmp_path,
                                                                                 monkeypatch, hold):
    # the simulated robot walks forward at 0.1 m/s on the wall clock; the machine stalls 150 ms
    # in the controller's step twice a second. Caught up, the servos are sent the stall's
    # length of gait at once (a landing and the next lift-off): the tripod stands on two feet
    import hexapose.drive.job as job
    import hexapose.runtime.sources as sources

    step = sources.ControllerSource.at

    def stalling(self, k, t, attitude):
        if k > 0 and k % STALL_EVERY == 0:
            fake_clock[0] += STALL_S
        return step(self, k, t, attitude)

    monkeypatch.setattr(sources.ControllerSource, "at", stalling)
    if not hold:
        run_loop = job.run_loop
        monkeypatch.setattr(job, "run_loop", lambda *a, **kw: run_loop(*a, **{**kw, "hold_after_s": None}))
    script = tmp_path / "fwd.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.1, 0.0, 0.0]\n")
    out = tmp_path / "run"
    main(["drive", "--commands", str(script), "--duration", "2", "--out", str(out)])
    s = json.loads((out / "run.json").read_text())
    if hold:
        assert s["code"] == "completed", s["reason"]
        assert s["held_late"]["times"] == 4 and s["held_late"]["longest_ms"] == pytest.approx(150, abs=1e-6)
        planned = s["final"]["position_m"][0]
        assert s["body_summary"]["moved_m"][0] == pytest.approx(planned, abs=0.02)
    else:
        assert s["code"] == "unloaded", s["reason"]  # what the held walk is kept from
