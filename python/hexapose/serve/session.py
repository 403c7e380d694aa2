"""The page's side of the drive loop: commands in from the page, frames out to it.

`PageSource` is a `runtime.sources.CommandSource`. The server's thread (the WebSocket) sets what the
page commands (`set_velocity`, `set_posture`, `set_gait`, `set_step_height`, `set_cycle_time`); the loop's thread
asks for the `command` in force at each tick and reports each tick (`tick`), from which a frame
of state is built at `publish_hz` and handed to `on_frame` (the server's thread-safe
broadcast). Everything the two threads share goes through one lock, held for a few field copies.

Velocity axes are fractions of the controller's speed limits (-1 to 1: forward, sideways, turn).
A page sends them while an axis is held (20 times a second); an axis not refreshed for
`hold_s` falls to zero, so a tab that closes or freezes with a key held stops the robot
(the same rule as the terminal teleop's autorepeat).
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ..controller import Command, Controller
from ..errors import HexaposeError
from ..pose import CONVENTIONS, Pose
from .messages import POSE_FIELDS, PageBounds, choice, fields_of, number
from .overlays import on_ground
from .recorder import SessionRecorder

__all__ = ["PageSource", "CLAMP_WORDS", "Posture"]

CLAMP_WORDS = {
    "speed": "speed limited: the command was faster than the legs allow",
    "posture": "posture limited: the commanded pose is beyond its bounds",
    "gait": "gait, cycle or step height brought into range",
    "reach": "out of reach: a leg cannot reach its target, the body holds at the edge",
    "joint_limit": "a joint is at its limit: the motion is held there",
    "joint_speed": "joint speed limited: the move is slowed",
    "margin": "stability margin: the body waits until the support holds it",
    "command": "a non-finite command was ignored",
    "hold": "held: no feasible step, the last joint angles are kept",
    "levelling": "levelling at its bound: the body is levelled only as far as the correction's bound",
}
"""What each clamp name (`hexapose.CLAMP_NAMES`) means, in the words the page shows."""


@dataclass(frozen=True)
class Posture:
    """The commanded body in H: offset x, y and height (m), attitude angles (deg) in `convention`
    order ("ypr": yaw, pitch, roll; "paper": heading, roll, pitch)."""

    x: float
    y: float
    height: float
    angles_deg: tuple[float, float, float]
    convention: str = "ypr"

    def pose(self) -> Pose:
        return Pose.from_euler([self.x, self.y, self.height], list(self.angles_deg), self.convention,
                               degrees=True)

    def roll_pitch_deg(self) -> tuple[float, float]:
        """The commanded roll and pitch (deg, about H's x and y: ypr's), for the plots."""
        ypr = self.pose().euler("ypr", degrees=True)
        return float(ypr[2]), float(ypr[1])


def parse_posture(msg: Any, bounds: PageBounds = PageBounds()) -> Posture:
    """A `Posture` from a page's message (its "pose" object); a bad one raises HexaposeError
    (shown on the page) with the range of the value refused (`messages.PageBounds`)."""
    msg = fields_of(msg, POSE_FIELDS, "a pose")
    missing = [k for k in ("x", "y", "height", "angles_deg") if k not in msg]
    if missing:
        raise HexaposeError(f"a pose needs x, y, height (m) and angles_deg (3 numbers): "
                            f"{', '.join(missing)} missing")
    off, deg = bounds.offset_m, bounds.angle_deg
    x = number(msg["x"], "the pose's x", -off, off, "m")
    y = number(msg["y"], "the pose's y", -off, off, "m")
    h = number(msg["height"], "the pose's height", 0.0, bounds.height_m, "m")
    angles = msg["angles_deg"]
    if not isinstance(angles, list) or len(angles) != 3:
        raise HexaposeError("a pose's angles_deg must be a list of 3 numbers (deg)")
    a = tuple(number(v, f"the pose's angle {i}", -deg, deg, "deg") for i, v in enumerate(angles))
    convention = choice(msg.get("convention", "ypr"), "convention", CONVENTIONS)
    return Posture(x, y, h, a, convention)  # type: ignore[arg-type]


def _roll_pitch_deg(R: np.ndarray) -> tuple[float, float]:
    ypr = Pose(np.zeros(3), R).euler("ypr", degrees=True)
    return float(ypr[2]), float(ypr[1])


class PageSource:
    """Commands from the page, state to the page (module doc)."""

    def __init__(self, controller: Controller, on_frame: Callable[[dict[str, Any]], None],
                 publish_hz: float = 50.0, hold_s: float = 0.5) -> None:
        self.controller = controller
        lim = controller.limits
        self.speed = (float(lim["max_forward"]), float(lim["max_sideways"]), float(lim["max_turn"]))
        self.on_frame = on_frame
        self.publish_period = 1.0 / publish_hz
        self.hold_s = hold_s
        self.quit_reason: str | None = None
        self.recorder = SessionRecorder(controller)
        self._lock = threading.Lock()
        stance = controller.robot.stance_pose
        self._axes = (0.0, 0.0, 0.0)
        self._axes_at = -math.inf  # wall time of the last velocity message
        self._axes_seq = 0  # the page's sequence number of that message (echoed: latency)
        self._axes_wall = 0.0  # and when the server had it (wall clock, s)
        self._posture = Posture(0.0, 0.0, float(stance.position[2]), (0.0, 0.0, 0.0))
        self._gait: str | None = None
        self._step_height: float | None = None
        self._cycle_time: float | None = None
        self._changed = True
        self._command: Command | None = None
        self._velocity = (0.0, 0.0, 0.0)
        self._next_publish = 0.0
        self._applied_seq = 0
        self._applied_wall = 0.0
        self._received_wall = 0.0

    # the server's thread --------------------------------------------------------------------

    def set_velocity(self, axes: Any, seq: int = 0) -> None:
        try:
            raw = tuple(float(v) for v in axes)
        except (TypeError, ValueError):
            raise HexaposeError("velocity needs three numbers (forward, sideways, turn, -1 to 1)") from None
        if len(raw) != 3 or not all(math.isfinite(v) for v in raw):
            raise HexaposeError("velocity needs three finite numbers (forward, sideways, turn, -1 to 1)")
        a = tuple(max(-1.0, min(1.0, v)) for v in raw)
        with self._lock:
            self._axes = a  # type: ignore[assignment]
            self._axes_at = time.monotonic()
            self._axes_seq = int(seq)
            self._axes_wall = time.time()

    def set_posture(self, posture: Posture) -> None:
        posture.pose()  # a bad convention or angle fails here, in the server's thread
        with self._lock:
            self._posture = posture
            self._changed = True

    def set_gait(self, gait: str) -> None:
        with self._lock:
            self._gait = gait
            self._changed = True

    def set_step_height(self, height: float) -> None:
        if not math.isfinite(height):
            raise HexaposeError("step height must be a finite number of m")
        with self._lock:
            self._step_height = float(height)
            self._changed = True

    def set_cycle_time(self, seconds: float) -> None:
        if not (math.isfinite(seconds) and seconds > 0.0):
            raise HexaposeError("cycle time must be a finite number of s above 0")
        with self._lock:
            self._cycle_time = float(seconds)
            self._changed = True

    def posture(self) -> Posture:
        with self._lock:
            return self._posture

    # the loop's thread ----------------------------------------------------------------------

    def command(self, t: float, period: float) -> Command:
        with self._lock:
            axes = self._axes if time.monotonic() - self._axes_at <= self.hold_s else (0.0, 0.0, 0.0)
            changed, self._changed = self._changed, False
            posture, gait, step_height = self._posture, self._gait, self._step_height
            cycle_time = self._cycle_time
            seq, received = self._axes_seq, self._axes_wall
        v = (axes[0] * self.speed[0], axes[1] * self.speed[1], axes[2] * self.speed[2])
        if seq != self._applied_seq:
            # a new velocity message: the next tick's frame goes out at once, not at the next
            # publishing instant (command-to-motion latency)
            self._applied_seq, self._applied_wall, self._received_wall = seq, time.time(), received
            self._next_publish = -math.inf
        if self._command is not None and not changed and v == self._velocity:
            return self._command
        self._velocity = v
        self._command = Command(velocity=v, pose=posture.pose(), gait=gait, step_height=step_height,
                                cycle_time=cycle_time)
        return self._command

    def tick(self, k: int, t: float, q: np.ndarray, state: Any, attitude: np.ndarray | None,
             body: Any) -> None:
        if self.recorder.active:  # the command this tick's step was given (`command`, this thread's)
            self.recorder.add(k, q, self._command, attitude, state, body)
        if t < self._next_publish:
            return
        self._next_publish = t + self.publish_period
        loads = body.feet()[0] if hasattr(body, "feet") else None
        self.on_frame(self.frame(k, t, q, state, attitude, body, loads))

    def frame(self, k: int, t: float, q: np.ndarray, state: Any, attitude: np.ndarray | None,
              body: Any, loads: np.ndarray | None) -> dict[str, Any]:
        """The page's view of one tick (JSON-ready): where to draw the robot (the simulation's
        true body and joints when there is one, else the controller's), the controller's
        contacts, support polygon and COG ground projection (W, on the simulated ground:
        `overlays`), margin and clamps, the commanded
        and measured roll and pitch (deg), the feet's loads (N); `drift` is how far the
        simulated body has slipped from the controller's (x, y m, heading deg)."""
        pose = state.pose
        contacts, support, cog = state.contacts, state.support, pose.position[:2]
        drift = [0.0, 0.0, 0.0]
        if hasattr(body, "position") and hasattr(body, "sim"):
            shown_p, shown_R = body.position(), body.sim.body_rotation()
            shown_q = body.sim.joint_angles()
            # the controller's overlays (contacts, support, COG) are in its W; the simulated
            # body has slipped from the controller's by a little: move them by the planar
            # offset of the two bodies (x, y, heading) so they are drawn under the simulated one
            yaw_c = math.atan2(pose.rotation[1, 0], pose.rotation[0, 0])
            yaw_s = math.atan2(shown_R[1, 0], shown_R[0, 0])
            d = yaw_s - yaw_c
            c, s_ = math.cos(d), math.sin(d)
            rot = np.array([[c, -s_], [s_, c]])
            shift = shown_p[:2] - rot @ pose.position[:2]
            contacts = contacts.copy()
            contacts[:, :2] = contacts[:, :2] @ rot.T + shift
            support = support @ rot.T + shift if len(support) else support
            cog = rot @ cog + shift
            drift = [float(shown_p[0] - pose.position[0]), float(shown_p[1] - pose.position[1]),
                     math.degrees(d)]
        else:
            shown_p, shown_R, shown_q = pose.position, pose.rotation, q
        # on the simulated ground, not the controller's plane (overlays.py)
        contacts, support, cog3 = on_ground(body, self.controller.robot.foot_radius, contacts,
                                            state.in_stance, support, cog)
        clamped = state.clamped
        posture = self.posture()
        cmd_roll, cmd_pitch = posture.roll_pitch_deg()
        meas = _roll_pitch_deg(attitude) if attitude is not None else None
        p = pose.position
        return {
            "type": "state",
            "k": k,
            "t": t,
            "joints": np.asarray(q).reshape(-1).tolist(),
            "shown": {"p": np.asarray(shown_p).tolist(), "R": np.asarray(shown_R).reshape(-1).tolist(),
                      "joints": np.asarray(shown_q).reshape(-1).tolist()},
            "body": {"p": p.tolist(), "heading_deg": math.degrees(state.heading[2])},
            "velocity": list(state.velocity),
            # the controller's posture of B in H (x, y, height m; roll, pitch, yaw rad): the page
            # says beside a pose slider what the controller held it to
            "posture": [float(v) for v in state.posture],
            "contacts": contacts.tolist(),
            "in_stance": [bool(b) for b in state.in_stance],
            "support": support.tolist(),
            "cog": cog3,
            "drift": drift,
            "margin": state.margin,
            "walking": bool(state.walking),
            "cycle_time": float(state.cycle_time),
            "clamps": list(clamped),
            "clamp_words": [CLAMP_WORDS.get(c, c) for c in clamped],
            "attitude_cmd": [cmd_roll, cmd_pitch],
            "attitude_meas": list(meas) if meas is not None else None,
            "loads": loads.tolist() if loads is not None else None,
            "levelling": _levelling_frame(state.levelling, self.controller),
            # the controller stopped the walk before a step the legs cannot take (in words), or
            # None: shown in the status until the command walks away from it
            "step_refused": state.step_refused_reason,
            "ack": self._applied_seq,
            "ack_received_wall": self._received_wall,
            "ack_applied_wall": self._applied_wall,
            "recording": self.recorder.active,
        }


def _levelling_frame(lv: Any, controller: Any) -> dict[str, Any] | None:
    """The levelling law's state for the page (None when it is off), degrees: the correction
    (body relative to its footholds' frame H), the anchor (the contacts' plane in H), the
    relative correction (the body to that ground) and the bound it is held within."""
    if not lv.enabled:
        return None
    return {"correction_deg": [math.degrees(x) for x in lv.correction[:2]],
            "anchor_deg": [math.degrees(x) for x in lv.anchor[:2]],
            "relative_deg": [math.degrees(x) for x in lv.relative[:2]],
            "max_correction_deg": math.degrees(controller.levelling["max_correction"]),
            "limited": [bool(b) for b in lv.limited[:2]]}
