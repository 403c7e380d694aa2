"""The feet's loads a lag behind the commands (docs/controller.md, "Pressing on late readings"):
a standing robot's feet are pressed and risen on their loads; the readings show a press only
after the servos followed it and the reading came back (the servos' 20 ms, a heartbeat, a
virtual robot's simulation starved of CPU). Here the robot stands on six vertical springs under
a rigid body (heave, roll, pitch), a model of its own, whose loads are those of the commands
`delay` steps old; the ground under one foot gives way. A controller that pressed on every
reading overshot past the band between pressing and rising and rocked for good (0-14 N a
foot at 40-80 ms); it must settle."""

from __future__ import annotations

import numpy as np
import pytest

import hexapose
from hexapose.controller import CONTACT_LOAD_N

STIFFNESS = 14_000.0  # N/m: one leg of the paper's hexapod against the ground (its servos' 200 N m/rad)
WEIGHT = 28.0  # N


def spring_loads(depth: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """(6,) N: each foot's vertical load with the feet pressed `depth` (m, down) below where they
    stood unloaded at rest, the rigid body at its static equilibrium on the springs that touch
    (the weight at the feet's origin, `xy` relative to it); a spring pulls never."""
    rest = WEIGHT / 6 / STIFFNESS
    A = np.c_[np.ones(6), xy]  # heave, and the roll and pitch about the origin
    touching = np.ones(6, dtype=bool)
    for _ in range(20):
        At = A[touching]
        # sum over touching feet of K (rest + depth - A u) (1, x, y) = (W, 0, 0)
        u = np.linalg.lstsq(STIFFNESS * At.T @ At,
                            STIFFNESS * At.T @ (rest + depth[touching]) - np.array([WEIGHT, 0.0, 0.0]),
                            rcond=None)[0]
        compression = rest + depth - A @ u
        if np.array_equal(compression > 0, touching):
            break
        touching = compression > 0
    return STIFFNESS * np.maximum(compression, 0.0) * touching


def stand_on_springs(rate: float, delay_s: float, drop_m: float, seconds: float = 4.0) -> np.ndarray:
    """(steps, 6) N: the loads of a robot standing with loads `delay_s` behind its commands,
    the ground under foot 1 dropping by `drop_m` at 0.5 s."""
    controller = hexapose.Controller(hexapose.Robot.default(), rate=rate)
    stand = hexapose.Command(velocity=(0.0, 0.0, 0.0))
    z_start = controller.state.contacts[:, 2].copy()
    xy = controller.state.contacts[:, :2] - controller.state.pose.position[:2]
    delay = max(1, round(delay_s * rate))
    pressed = [np.zeros(6)] * delay  # the feet's commanded depths, oldest first
    ground = np.zeros(6)
    loads = []
    for k in range(round(seconds * rate)):
        if k == round(0.5 * rate):
            ground[0] = -drop_m
        f = spring_loads(pressed[-delay] + ground, xy)
        controller.step(stand, None, None, f)
        pressed.append(z_start - controller.state.contacts[:, 2])
        loads.append(f)
    return np.array(loads)


@pytest.mark.parametrize("rate", [100.0, 200.0])
@pytest.mark.parametrize("delay_s", [0.02, 0.04, 0.08])
@pytest.mark.parametrize("drop_m", [0.002, 0.005])
def test_a_standing_robot_whose_loads_lag_by_up_to_80_ms_settles_after_the_ground_gives_way_instead_of_rocking(
        rate, delay_s, drop_m):
    loads = stand_on_springs(rate, delay_s, drop_m)
    last = loads[-round(rate):]  # the last second
    swing = last.max(axis=0) - last.min(axis=0)
    assert np.all(swing < 0.5), f"each foot's load over the last second ranges {swing.round(1)} N"
    assert last.min() > CONTACT_LOAD_N, f"a foot at {last.min():.2f} N"


def test_the_spring_model_carries_the_weight_and_gives_a_dropped_foot_less():
    # the model's own check: equilibrium at rest, and a foot whose ground dropped unloads
    xy = hexapose.Controller(hexapose.Robot.default(), rate=100.0).state.contacts[:, :2]
    xy = xy - xy.mean(axis=0)
    at_rest = spring_loads(np.zeros(6), xy)
    np.testing.assert_allclose(at_rest.sum(), WEIGHT)
    dropped = spring_loads(np.array([-0.002, 0, 0, 0, 0, 0]), xy)
    np.testing.assert_allclose(dropped.sum(), WEIGHT)
    np.testing.assert_allclose(dropped @ xy, [0.0, 0.0], atol=1e-9)  # no moment about the COG
    assert dropped[0] < at_rest[0] - 1.0
