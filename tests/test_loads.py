"""The feet's loads in newtons as the controller's contact input (`Controller.step(loads=)`,
the core's `step_loaded`; docs/controller.md "Loads and hand-over by force"): a program's
mistake (the wrong shape, a flag for a load) raises, a sensor's impossible reading is held at
the foot's last load and named, and the loads become the contact signal."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hexapose
from hexapose.controller import CONTACT_LOAD_N, LIFTED_S, LOAD_REJECTION_NAMES
from hexapose.errors import ShapeError


@pytest.fixture()
def controller():
    return hexapose.Controller(hexapose.Robot.default(), correction="rolling", gait="tripod", rate=200.0)


WALK = hexapose.Command(velocity=(0.05, 0.0, 0.0))
STANDING = [4.7] * 6  # N: the paper's hexapod (28 N) on six feet


@pytest.mark.parametrize("loads", [[4.7] * 5, "444444", [True] * 6, [4.7, 4.7, "4", 4.7, 4.7, 4.7],
                                   np.ones((2, 3))])
def test_loads_that_are_not_n_legs_numbers_raise_shape_error(controller, loads):
    with pytest.raises(ShapeError, match="loads must be 6 numbers"):
        controller.step(WALK, None, None, loads)


def test_contacts_and_loads_together_are_refused(controller):
    with pytest.raises(ValueError, match="not both"):
        controller.step(WALK, None, [True] * 6, STANDING)


@pytest.mark.parametrize("bad, name, words", [(math.nan, "not_finite", "NaN"), (-5.0, "negative", "-5.000 N"),
                                              (1e4, "too_large", "above the 500.0 N bound")])
def test_an_impossible_load_is_held_at_the_foots_last_load_and_named(controller, bad, name, words):
    controller.step(WALK, None, None, [3.0, 4.0, 5.0, 6.0, 7.0, 8.0])
    loads = [3.5, 4.5, bad, 6.5, 7.5, 8.5]
    controller.step(WALK, None, None, loads)
    s = controller.state
    assert s.weighing and s.load_rejected == name and name in LOAD_REJECTION_NAMES
    assert "leg 2" in s.load_rejected_reason and words in s.load_rejected_reason
    # the others taken, the bad one held at its last accepted reading
    assert s.loads.tolist() == [3.5, 4.5, 5.0, 6.5, 7.5, 8.5]
    assert s.loads_rejected == 1
    controller.step(WALK, None, None, np.array(STANDING))
    assert controller.state.load_rejected is None and controller.state.loads_rejected == 1


def test_a_small_negative_reading_is_a_zero_load_not_a_refusal(controller):
    controller.step(WALK, None, None, [-0.5, 4.7, 4.7, 4.7, 4.7, 4.7])
    s = controller.state
    assert s.load_rejected is None and s.loads[0] == 0.0


def test_a_noisier_load_takes_a_larger_contact_load_for_its_noise_both_ways():
    # `contact_load` 3 N (a servo's estimate): -2.5 N is its noise, a 0 load
    noisy = hexapose.Controller(hexapose.Robot.default(), correction="rolling", rate=200.0,
                                limits={"contact_load": 3.0})
    assert noisy.limits["contact_load"] == 3.0
    noisy.step(WALK, None, None, [-2.5, 2.5, 4.7, 4.7, 4.7, 4.7])
    s = noisy.state
    assert s.load_rejected is None and s.loads[0] == 0.0
    plain = hexapose.Controller(hexapose.Robot.default(), correction="rolling", rate=200.0)
    plain.step(WALK, None, None, [-2.5, 2.5, 4.7, 4.7, 4.7, 4.7])
    assert plain.state.load_rejected == "negative" and "accepted from -1 N" in plain.state.load_rejected_reason
    noisy.step(WALK, None, None, [-3.5, 4.7, 4.7, 4.7, 4.7, 4.7])
    assert noisy.state.load_rejected == "negative" and "accepted from -3 N" in noisy.state.load_rejected_reason
    # it must lie below the foot load bound and above 0
    for bad in (0.0, -1.0, 600.0, math.nan):
        with pytest.raises(ValueError):
            hexapose.Controller(hexapose.Robot.default(), rate=200.0, limits={"contact_load": bad})


def test_the_loads_make_the_contact_signal_and_each_stance_foots_share(controller):
    controller.step(WALK, None, None, STANDING)
    s = controller.state
    assert s.sensing and s.weighing
    # standing on six feet: the shares carry the measured 28.2 N, about a sixth each
    assert s.load_shares.sum() == pytest.approx(28.2, rel=1e-9)
    assert np.all(s.load_shares > 3.0) and np.all(s.load_shares < 6.5)
    assert CONTACT_LOAD_N == 1.0
    assert {"max_foot_load", "handover_share", "press_share"} <= set(controller.limits)


def test_a_controller_given_no_loads_is_not_weighing(controller):
    controller.step(WALK)
    assert not controller.state.weighing and controller.state.loads.tolist() == [0.0] * 6


def test_a_robot_whose_feet_carry_nothing_for_lifted_s_is_lifted_and_one_load_puts_it_down(controller):
    # at 200 Hz: LIFTED_S of readings with no foot above 1 N; a jolt's shorter stretch is not
    rate = 200.0
    steps = round(LIFTED_S * rate)
    controller.step(WALK, None, None, STANDING)
    for _ in range(steps - 1):
        controller.step(WALK, None, None, [0.5] * 6)
        assert not controller.state.lifted
    controller.step(WALK, None, None, [0.0] * 6)
    assert controller.state.lifted
    controller.step(WALK, None, None, [0.0] * 5 + [4.7])
    assert not controller.state.lifted
