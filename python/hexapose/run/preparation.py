"""`hexapose run`, 1: the plan, solved and checked whole before anything is opened.

`prepare` plans the scenario (`scenario.plan_for`), solves the whole joint trajectory with one
correction and checks all of it (`JointMapping.check_commands`: finite, within every servo's
limits, no joint faster than the calibration's max speed; the solver itself refuses unreachable
poses, joint limits and invalid contacts), and checks that the servo link can carry each tick
(`hardware.budget`: the command and the status traffic within 80 % of the tick). `choose_rate`
is the default control rate: the scenario's, or when the link cannot carry that, the fastest of
`budget.RATES` that it can.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from ..errors import HexaposeError
from ..hardware import budget
from ..hardware.calibration import CheckedCommands, JointMapping, default_calibration
from ..hardware.errors import CommandCheckError
from ..hardware.settings import RunSettings, link_for, run_mapping
from ..robot import Robot, sag_of
from ..scenario import Scenario, plan_for
from ..trajectory import Trajectory

if TYPE_CHECKING:
    from ..walk import WalkPlan

__all__ = ["Prepared", "prepare", "choose_rate"]


@dataclass(frozen=True, eq=False)
class Prepared:
    """A checked plan, ready to stream."""

    robot: Robot
    scenario: Scenario
    trajectory: Trajectory
    q: np.ndarray
    """(N, n_legs, 3) rad."""
    commands: CheckedCommands
    mapping: JointMapping
    calibration_is_default: bool
    calibration_is_example: bool = False
    """The robot file's [calibration] is the documented example bus (`default_calibration`):
    right for the virtual robot, not a measurement of a real one."""


def prepare(robot: Robot, scenario: Scenario, settings: RunSettings, walk: "WalkPlan | None" = None) -> Prepared:
    """Plan, solve and check the whole run; raises `HexaposeError` (one line) on any problem.
    Opens nothing. With `walk` (from `hexapose.plan_walk`, at the scenario's control rate) the
    walk is played instead of the scenario's motion; the scenario gives settle and hold."""
    mapping, is_default = run_mapping(robot, settings)
    if walk is None:
        _, _, trajectory = plan_for(robot, scenario)
        q = robot.solve_trajectory(trajectory, correction=settings.correction)
    else:
        if abs(walk.rate - scenario.motion.control_rate) > 1e-9:
            raise HexaposeError(f"the walk is planned at {walk.rate:g} Hz but the scenario runs at "
                                f"{scenario.motion.control_rate:g} Hz")
        trajectory = Trajectory(walk.times, walk.positions, walk.rotations, "walk", walk.gait, walk.rate)
        q = robot.solve_walk(walk, settings.correction)
        # the run's report covers the whole walk
        scenario = replace(scenario, motion=replace(scenario.motion, duration=float(walk.times[-1])))
    if sag_of(robot, None):
        # the robot file's [controller.sag] compensate: the targets carry the servos' sag, as
        # the experiment's and the walk's simulations add it (docs/controller.md, "Sag compensation")
        stance = np.ones(q.shape[:2], dtype=bool) if walk is None else walk.stance
        q = q + robot.sag_deflections(trajectory.positions, trajectory.rotations, q, stance, trajectory.times)
    rate = scenario.motion.control_rate
    try:
        commands = mapping.check_commands(q, rate)
        # check_commands takes every interval as 1 / rate; the plan's last one may be shorter
        if len(trajectory) > 1:
            last_dt = float(trajectory.times[-1] - trajectory.times[-2])
            if last_dt < 1.0 / rate - 1e-12 and mapping.max_speed is not None:
                speed = np.abs(q[-1] - q[-2]) / last_dt
                if np.any(speed > mapping.max_speed * (1 + 1e-12)):
                    leg, j = (int(x) for x in np.argwhere(speed > mapping.max_speed)[0])
                    raise CommandCheckError(
                        f"leg {robot.leg_names[leg]} {('coxa', 'femur', 'tibia')[j]} at "
                        f"t={trajectory.times[-1]:.4f} s (sample {len(trajectory) - 1}): "
                        f"joint speed {math.degrees(speed[leg, j]):.1f} deg/s exceeds the maximum "
                        f"{math.degrees(mapping.max_speed):.1f} deg/s", reason="speed")
    except CommandCheckError as exc:
        if getattr(exc, "reason", None) != "speed" or mapping.max_speed is None:
            raise
        # joint speeds scale as 1 / duration (the motion is a path in normalised time):
        # name the duration, or the slowdown of a walk, that brings the fastest one under
        ratio = float(np.max(np.abs(np.diff(q, axis=0)) / np.diff(trajectory.times)[:, None, None])
                      / mapping.max_speed)
        if walk is None:
            need = math.ceil(scenario.motion.duration * ratio * 1.05 * 10) / 10
            hint = (f"; the fastest joint is {ratio:.2f} x the maximum over the whole motion: "
                    f"make motion.duration {need:g} s or more")
        else:
            hint = (f"; the fastest joint is {ratio:.2f} x the maximum over the whole walk: walk "
                    f"at least {ratio * 1.05:.2f} x slower (--speed, --turn)")
        raise CommandCheckError(str(exc) + hint, **vars(exc)) from None
    problem = link_for(settings, rate, mapping).problem()
    if problem is not None:
        raise HexaposeError(problem)
    is_example = (not is_default and robot.spec.calibration is not None
                  and robot.spec.calibration == default_calibration(robot.spec))
    return Prepared(robot=robot, scenario=scenario, trajectory=trajectory, q=q,
                    commands=commands, mapping=mapping, calibration_is_default=is_default,
                    calibration_is_example=is_example)


def choose_rate(robot: Robot, scenario: Scenario, settings: RunSettings) -> tuple[float, str | None]:
    """The control rate of a run without --rate: the scenario's, or when the servo link
    cannot carry that (`budget`), the fastest of `budget.RATES` below it that it can, with a
    one-line note saying so. Raises `HexaposeError` naming the calibration problem, or when
    no rate fits (the message names a --baud that does)."""
    mapping, _ = run_mapping(robot, settings)
    rate = scenario.motion.control_rate
    link = link_for(settings, rate, mapping)
    if link.passes:
        return rate, None
    fit = budget.fitting_rate(link)
    if fit is None:
        raise HexaposeError(link.problem())
    return fit, (f"control rate {fit:g} Hz: the scenario's {rate:g} Hz is more than "
                 f"{settings.servo} at {settings.baud_rate} baud carries for "
                 f"{mapping.addresses.size} servos (--rate to choose, docs/hardware.md)")
