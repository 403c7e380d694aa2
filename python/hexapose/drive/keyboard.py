"""Keyboard teleop: keys in, a `Command` per control step out.

Velocity keys (w/s forward/back, a/d left/right, q/e turn left/right) set their axis to its full
speed in that direction; a terminal repeats a held key (after its autorepeat delay, about 0.5 s,
then some 30 times a second), so an axis whose key has not come again for `hold_s` decays to
zero with time constant `decay_s`: holding a key walks, letting go stops. Posture keys move
their target one step a press and keep it: r/f height up/down, i/k pitch nose down/up, j/l roll
left/right, u/o yaw left/right (the arrow keys: up/down pitch, left/right roll). Space stops
(every velocity zero at once), x or Ctrl-C quits, c centres the posture.

`KeySource` reads the bytes of any file descriptor without blocking (a terminal put in cbreak
mode, a pty in tests, a pipe) and turns them into key names; `Teleop` turns key names into
commands. Neither knows the clock: `Teleop.command(t)` is given the controller's time.
"""

from __future__ import annotations

import math
import os
import select
from dataclasses import dataclass

from ..controller import Command
from ..pose import Pose

__all__ = ["KEYS", "KeySource", "Teleop", "TeleopSettings"]

KEYS = {
    "w": ("velocity", 0, +1), "s": ("velocity", 0, -1),
    "a": ("velocity", 1, +1), "d": ("velocity", 1, -1),
    "q": ("velocity", 2, +1), "e": ("velocity", 2, -1),
    "r": ("height", 0, +1), "f": ("height", 0, -1),
    "i": ("attitude", 1, +1), "k": ("attitude", 1, -1), "up": ("attitude", 1, +1), "down": ("attitude", 1, -1),
    "j": ("attitude", 0, -1), "l": ("attitude", 0, +1), "left": ("attitude", 0, -1), "right": ("attitude", 0, +1),
    "u": ("attitude", 2, +1), "o": ("attitude", 2, -1),
    " ": ("stop", 0, 0), "c": ("centre", 0, 0), "x": ("quit", 0, 0), "\x03": ("quit", 0, 0),
}
"""key name -> (what, axis, sign); attitude axes roll, pitch, yaw."""

_ARROWS = {b"A": "up", b"B": "down", b"C": "right", b"D": "left"}


class KeySource:
    """Key names from a file descriptor, read without blocking. Escape sequences of the arrow
    keys (ESC [ A..D) are one key each; other bytes are their character."""

    def __init__(self, fd: int) -> None:
        self.fd = fd
        self._pending = b""
        self.closed = False

    def keys(self) -> list[str]:
        out: list[str] = []
        while not self.closed:
            ready, _, _ = select.select([self.fd], [], [], 0)
            if not ready:
                break
            try:
                data = os.read(self.fd, 256)
            except OSError:
                data = b""
            if not data:  # end of input (a closed pipe or pty): no more keys
                self.closed = True
                break
            self._pending += data
        buf, self._pending = self._pending, b""
        i = 0
        while i < len(buf):
            if buf[i:i + 1] == b"\x1b":
                if len(buf) - i < 3:  # an escape sequence cut between reads
                    self._pending = buf[i:]
                    break
                name = _ARROWS.get(buf[i + 2:i + 3]) if buf[i + 1:i + 2] in (b"[", b"O") else None
                if name is not None:
                    out.append(name)
                i += 3
                continue
            out.append(chr(buf[i]).lower())
            i += 1
        return out


@dataclass(frozen=True)
class TeleopSettings:
    speed: tuple[float, float, float]
    """full speed of each velocity key: forward m/s, sideways m/s, turn rad/s"""
    height_step: float = 0.005
    """m a press"""
    attitude_step: float = math.radians(1.0)
    """rad a press"""
    hold_s: float = 0.6
    """s a velocity axis holds after its last key event (longer than the terminal's autorepeat
    delay, so a held key never drops out)"""
    decay_s: float = 0.15
    """s, the time constant of the decay to zero after that"""


class Teleop:
    """Key names in, commands out (module doc)."""

    def __init__(self, settings: TeleopSettings, height: float) -> None:
        self.settings = settings
        self.velocity = [0.0, 0.0, 0.0]
        self._last_key = [-math.inf] * 3
        self._target = [0.0, 0.0, 0.0]
        self.height0 = height
        self.height = height
        self.attitude = [0.0, 0.0, 0.0]
        self.quit = False
        self.keys_seen = 0
        self.unknown_keys = 0
        self._pose_changed = True
        self._command: Command | None = None
        self._command_velocity: tuple[float, float, float] | None = None

    def press(self, key: str, t: float) -> None:
        what = KEYS.get(key)
        self.keys_seen += 1
        if what is None:
            self.unknown_keys += 1
            return
        kind, axis, sign = what
        s = self.settings
        if kind == "velocity":
            self._target[axis] = sign * s.speed[axis]
            self._last_key[axis] = t
        elif kind == "stop":
            self._target = [0.0, 0.0, 0.0]
            self._last_key = [-math.inf] * 3
            self.velocity = [0.0, 0.0, 0.0]
        elif kind == "height":
            self.height += sign * s.height_step
            self._pose_changed = True
        elif kind == "attitude":
            self.attitude[axis] += sign * s.attitude_step
            self._pose_changed = True
        elif kind == "centre":
            self.height = self.height0
            self.attitude = [0.0, 0.0, 0.0]
            self._pose_changed = True
        elif kind == "quit":
            self.quit = True

    def command(self, t: float, dt: float) -> Command:
        """The command at controller time `t` (one control period `dt` after the last call)."""
        s = self.settings
        for j in range(3):
            if t - self._last_key[j] <= s.hold_s:
                self.velocity[j] = self._target[j]
            else:
                self._target[j] = 0.0
                v = self.velocity[j] * math.exp(-dt / s.decay_s)
                self.velocity[j] = v if abs(v) > 1e-4 * max(s.speed[j], 1e-9) else 0.0
        v = (self.velocity[0], self.velocity[1], self.velocity[2])
        if self._command is not None and v == self._command_velocity and not self._pose_changed:
            return self._command
        pose = None
        if self._pose_changed:
            roll, pitch, yaw = self.attitude
            pose = Pose.from_euler([0.0, 0.0, self.height], [yaw, pitch, roll], "ypr")
            self._pose_changed = False
        self._command = Command(velocity=v, pose=pose)
        self._command_velocity = v
        return self._command
