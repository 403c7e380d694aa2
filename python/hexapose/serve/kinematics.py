"""The page's kinematics-only mode: a body pose and a correction in, joint angles and contacts out.

No simulation and no controller: the pose sliders give the body in W (the stance's x, y plus the
offset, the height, the attitude), `Robot.solve` gives the joint angles with the chosen
correction (for `rolling`: rolled from the stance along the straight path, as `Robot.solve`
does), and the forward kinematics of those angles give each round foot's contact point on the
ground, which the page draws beside the stance foothold it started on: how far the contact
has rolled. An unreachable pose (or a joint limit) is the solve's own typed error, in words;
the page then keeps the last pose it could solve.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import HexaposeError
from ..robot import CORRECTIONS, Robot
from .session import Posture

__all__ = ["solve_pose"]


def solve_pose(robot: Robot, posture: Posture, correction: str) -> dict[str, Any]:
    """The page's `solved` message for `posture` (the body in W: stance x, y + offset) with
    `correction`; `error` holds the solve's message when it failed (then no joints)."""
    if correction not in CORRECTIONS:
        return {"type": "solved", "error": f"unknown correction {correction!r}; expected one of "
                                           f"{', '.join(CORRECTIONS)}"}
    stance = robot.stance_pose
    body = posture.pose()
    pose = type(body)(np.array([stance.position[0] + posture.x, stance.position[1] + posture.y,
                                posture.height]), body.rotation)
    try:
        q = robot.solve(pose, correction=correction)
    except HexaposeError as exc:
        return {"type": "solved", "correction": correction, "error": str(exc)}
    fk = robot.forward(pose, q)
    footholds = robot.stance_footholds
    rolled = fk.contacts - footholds
    return {
        "type": "solved",
        "correction": correction,
        "error": None,
        "joints": q.reshape(-1).tolist(),
        "shown": {"p": pose.position.tolist(), "R": pose.rotation.reshape(-1).tolist(),
                  "joints": q.reshape(-1).tolist()},
        "contacts": fk.contacts.tolist(),
        "footholds": footholds.tolist(),
        "rolled_mm": (np.linalg.norm(rolled[:, :2], axis=1) * 1e3).tolist(),
        "cog": pose.position[:2].tolist(),
    }
