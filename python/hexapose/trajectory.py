"""Planned body trajectories (paper eqs. 24-25, MATH.md section 5), sampled by the core.

`plan(start, goal, duration, rate)` moves the body from one pose to another. Profiles:
"linear" (the paper's, with velocity jumps at both ends) or "min_jerk" (zero velocity and
acceleration at both ends). Rotation: "paper_euler" (each paper Euler angle linear in s, as
the paper does) or "slerp" (along the geodesic).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator, Literal

import numpy as np

from . import _core
from .errors import HexaposeError
from .pose import Convention, Pose

__all__ = ["Trajectory", "plan", "PROFILES", "ROTATIONS"]

Profile = Literal["linear", "min_jerk"]
Rotation = Literal["paper_euler", "slerp"]
PROFILES: tuple[str, ...] = ("linear", "min_jerk")
ROTATIONS: tuple[str, ...] = ("paper_euler", "slerp")


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Body poses at the control instants. Arrays are read-only."""

    times: np.ndarray
    """(N,) s, from 0 to the duration."""
    positions: np.ndarray
    """(N, 3) m, body origin (COG) in the world."""
    rotations: np.ndarray
    """(N, 3, 3), R_WB."""
    profile: str
    rotation: str
    rate: float
    """Hz, the sampling rate asked for (the last interval may be shorter)."""

    def __len__(self) -> int:
        return len(self.times)

    def pose(self, k: int) -> Pose:
        """The k-th pose."""
        return Pose(self.positions[k], self.rotations[k])

    def poses(self) -> Iterator[Pose]:
        for k in range(len(self)):
            yield self.pose(k)

    def euler(self, convention: Convention = "paper", degrees: bool = False) -> np.ndarray:
        """Euler angles (N, 3) of every pose in `convention` order, rad (or deg)."""
        angles = _core.matrices_to_euler(self.rotations, convention)
        return np.degrees(angles) if degrees else angles


def plan(
    start: Pose,
    goal: Pose,
    duration: float,
    rate: float,
    profile: Profile = "linear",
    rotation: Rotation = "paper_euler",
) -> Trajectory:
    """The body's straight move from `start` to `goal` in `duration` s, sampled at `rate` Hz:
    t_k = k / rate, plus a last sample at exactly `duration`."""
    if not isinstance(start, Pose) or not isinstance(goal, Pose):
        raise HexaposeError("plan(start, goal, ...) takes two hexapose.Pose values")
    if profile not in PROFILES:
        raise HexaposeError(f"unknown profile {profile!r}; expected one of {', '.join(PROFILES)}")
    if rotation not in ROTATIONS:
        raise HexaposeError(f"unknown rotation {rotation!r}; expected one of {', '.join(ROTATIONS)}")
    duration, rate = float(duration), float(rate)
    if not (np.isfinite(duration) and duration > 0):
        raise HexaposeError(f"duration must be a positive number of seconds, got {duration}")
    if not (np.isfinite(rate) and rate > 0):
        raise HexaposeError(f"rate must be a positive number of Hz, got {rate}")
    times, positions, rotations = _core.plan(
        start.position, start.rotation, goal.position, goal.rotation, duration, rate, profile, rotation
    )
    for a in (times, positions, rotations):
        a.setflags(write=False)
    return Trajectory(times, positions, rotations, profile, rotation, rate)
