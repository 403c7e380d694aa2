"""The feet's loads a lag behind the commands (docs/controller.md, "Pressing on late readings"):
a standing robot's feet are pressed and risen on their loads; the readings show a press only
after the servos followed it and the reading came back (the servos' 20 ms, a heartbeat, a
virtual robot's simulation starved of CPU). Here the robot stands on six vertical springs under
a rigid body (heave, roll, pitch; `benches/loads_lag.py`, a model of its own) whose loads are
those of the commands `delay` old; the ground under one foot gives way. A controller that
pressed on every reading overshot past the band between pressing and rising and rocked for good
(0-14 N a foot at 40-80 ms); it must settle."""

from __future__ import annotations

import numpy as np
import pytest

import hexapose
from bench_scripts import load_bench
from hexapose.controller import CONTACT_LOAD_N


bench = load_bench("loads_lag")


@pytest.mark.parametrize("rate", [100.0, 200.0])
@pytest.mark.parametrize("delay_s", [0.02, 0.04, 0.08])
@pytest.mark.parametrize("drop_m", [0.002, 0.005])
def test_a_standing_robot_whose_loads_lag_by_up_to_80_ms_settles_after_the_ground_gives_way_instead_of_rocking(
        rate, delay_s, drop_m):
    loads = bench.stand_on_springs(rate, delay_s, drop_m)
    last = loads[-round(rate):]  # the last second
    swing = last.max(axis=0) - last.min(axis=0)
    assert np.all(swing < 0.5), f"each foot's load over the last second ranges {swing.round(1)} N"
    assert last.min() > CONTACT_LOAD_N, f"a foot at {last.min():.2f} N"


def test_the_spring_model_carries_the_weight_and_gives_a_dropped_foot_less():
    # the model's own check: equilibrium at rest, and a foot whose ground dropped unloads
    xy = hexapose.Controller(hexapose.Robot.default(), rate=100.0).state.contacts[:, :2]
    xy = xy - xy.mean(axis=0)
    at_rest = bench.spring_loads(np.zeros(6), xy)
    np.testing.assert_allclose(at_rest.sum(), bench.WEIGHT)
    dropped = bench.spring_loads(np.array([-0.002, 0, 0, 0, 0, 0]), xy)
    np.testing.assert_allclose(dropped.sum(), bench.WEIGHT)
    np.testing.assert_allclose(dropped @ xy, [0.0, 0.0], atol=1e-9)  # no moment about the COG
    assert dropped[0] < at_rest[0] - 1.0


def test_the_walking_model_carries_a_tripod_walk_on_three_loaded_feet_with_its_loads_a_step_late():
    # the walk's plant: with the loads one step late the tripod walks on and carries its weight
    longest, largest, fewest, walked = bench.walk_on_springs(100.0, 0.01, "tripod", seconds=3.0)
    assert walked > 0.05 and fewest >= 3 and largest < bench.WEIGHT
    assert longest <= 0.03
