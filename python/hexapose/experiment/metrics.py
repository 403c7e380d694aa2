"""Metrics of an experiment run (docs/experiment.md defines every number): the shared ones
(`hexapose.metrics`: attitude and position errors against the plan, reductions against the
uncorrected run `none`, the feet's contact forces, the torques) of each correction's
`Recording`, next to the paper's 55.46 / 5.68 / 1.8 % (heading / roll / pitch), and the
experiment's own floor reference.
Floor-referenced reduction, per axis, from the error time series over the motion:
    floor_referenced: 1 - rms(e_c - e_point) / rms(e_none - e_point)
with e_point the error of the point-foot reference run (the same plan on the same robot with
point feet, `runner.point_foot_reference`): the share of the round feet's own error that the
correction removes. It is not fooled by errors that cancel: a correction that leaves the
robot exactly where a point foot would be scores 100 %, even where `none`'s error happens to
fall below the point foot's.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..metrics import (AXES, CONTACT_DEFINITIONS, FINAL_WINDOW_S, UNLOADED_N, attitude_block, attitude_errors,
                       contact_block, position_block, reduction, settle_block, torque_block, wrap)
from ..recording import Recording
from ..robot import Robot
from ..scenario import Scenario

__all__ = ["compute_metrics", "attitude_errors", "floor_referenced_reduction", "AXES", "PAPER_REDUCTION_PERCENT",
           "FINAL_WINDOW_S", "UNLOADED_N", "METRICS_SCHEMA"]

METRICS_SCHEMA = 1
PAPER_REDUCTION_PERCENT = {"heading": 55.46, "roll": 5.68, "pitch": 1.8}
"""The paper's headline (section 3): heading, roll and pitch error reduced by these."""


def floor_referenced_reduction(e_c: np.ndarray, e_none: np.ndarray,
                               e_point: np.ndarray) -> float | None:
    """Percent, 1 - rms(e_c - e_point) / rms(e_none - e_point), for error series (K,) sampled
    at the same instants (any unit); None when `none` is exactly the point foot's."""
    e_c, e_none, e_point = (np.asarray(x, dtype=np.float64) for x in (e_c, e_none, e_point))
    if not e_c.shape == e_none.shape == e_point.shape or e_c.ndim != 1:
        raise ValueError(f"error series must be (K,) of one length, got {e_c.shape}, "
                         f"{e_none.shape}, {e_point.shape}")
    excess_none = math.sqrt(float(np.mean((e_none - e_point) ** 2)))
    if excess_none == 0.0:
        return None
    return 100.0 * (1.0 - math.sqrt(float(np.mean((e_c - e_point) ** 2))) / excess_none)


def _excess_over_point_deg(log: Recording, reference: Recording) -> dict[str, float]:
    """Per axis, deg: rms(e_c - e_point) over the motion."""
    d = np.degrees(wrap(attitude_errors(log) - attitude_errors(reference)))[:log.n_motion]
    return {axis: float(np.sqrt(np.mean(d[:, j] ** 2))) for j, axis in enumerate(AXES)}


def _floor_reduction(log: Recording, none: Recording,
                     reference: Recording) -> dict[str, float | None]:
    n = log.n_motion
    e_c, e_none, e_point = (attitude_errors(x)[:n] for x in (log, none, reference))
    return {axis: floor_referenced_reduction(e_c[:, j], e_none[:, j], e_point[:, j])
            for j, axis in enumerate(AXES)}


def compute_metrics(robot: Robot, scenario: Scenario, logs: dict[str, Recording],
                    reference: Recording | None = None) -> dict[str, Any]:
    """All the numbers of a run, JSON-ready, keys named with their units. `reference`: the
    point-foot reference run (None for a robot with point feet, whose `none` is its own
    floor), for the floor-referenced reductions."""
    m = scenario.motion
    out: dict[str, Any] = {
        "schema": METRICS_SCHEMA,
        "scenario": {"name": scenario.name, "duration_s": m.duration, "profile": m.profile,
                     "rotation": m.rotation, "control_rate_Hz": m.control_rate,
                     "settle_s": m.settle, "hold_s": m.hold, "timestep_s": scenario.sim.timestep,
                     "physics_steps_per_control": scenario.physics_steps_per_control,
                     "integrator": scenario.sim.integrator,
                     "servo_setpoint": scenario.sim.servo_setpoint,
                     "contact": scenario.sim.contact,
                     "noslip_iterations": scenario.sim.noslip_iterations,
                     "noslip_tolerance": scenario.sim.noslip_tolerance,
                     "friction": list(scenario.sim.friction),
                     "imu_noise_deg": list(scenario.sensor.noise_deg),
                     "imu_bias_deg": list(scenario.sensor.bias_deg), "imu_seed": scenario.sensor.seed,
                     # the hardware-like sensor and servo (0: off; docs/experiment.md)
                     "imu_bias_sigma_deg": list(scenario.sensor.bias_sigma_deg),
                     "imu_bias_per_run": scenario.sensor.bias_per_run,
                     "imu_resolution_deg": scenario.sensor.resolution_deg,
                     "imu_rate_Hz": scenario.sensor.rate, "imu_latency_s": scenario.sensor.latency,
                     "servo_ticks_per_turn": scenario.sim.servo_ticks_per_turn,
                     "servo_deadband_rad": scenario.sim.servo_deadband,
                     "servo_backlash_rad": scenario.sim.servo_backlash,
                     "servo_stall_torque_Nm": scenario.sim.servo_stall_torque,
                     "servo_no_load_speed_rad_per_s": scenario.sim.servo_no_load_speed},
        "robot": {"name": robot.name, "n_legs": robot.n_legs, "foot_shape": robot.foot_shape,
                  "foot_radius_m": robot.foot_radius,
                  "servo": {"kp_Nm_per_rad": robot.spec.servo.kp,
                            "damping_Nms_per_rad": robot.spec.servo.damping,
                            "armature_kgm2": robot.spec.servo.armature,
                            "max_torque_Nm": robot.spec.servo.max_torque}},
        "definitions": {
            "attitude": "paper convention (heading, roll, pitch), from the IMU reading",
            "error": "measured - plan, wrapped; motion = 0..duration, hold after it",
            "relative_to_settled_start": "(measured - measured at t=0) - (plan - plan at t=0), "
                                         "t=0 = end of settling",
            "final": f"signed mean over the last {FINAL_WINDOW_S} s of the run",
            "reduction_mean_abs": "1 - mean|e_c|/mean|e_none| over the motion (the paper's)",
            "reduction_rms": "1 - rms(e_c)/rms(e_none) over the motion",
            "reduction_final": "1 - |final_c|/|final_none|",
            "reduction_floor_referenced": "1 - rms(e_c - e_point)/rms(e_none - e_point) over the "
                                          "motion, e_point the point-foot reference run's error",
            "point_foot_reference": "the same plan on the robot with point feet (correction "
                                    "`none`, which every correction equals for point feet)",
            "feed_forward": "qd = np.gradient(q, t): central differences, one-sided at the ends; "
                            "0 from the last motion instant on",
            **CONTACT_DEFINITIONS,
        },
        "paper_reduction_percent": dict(PAPER_REDUCTION_PERCENT),
        "final_window_s": FINAL_WINDOW_S,
        "corrections": {},
    }
    for c, log in logs.items():
        out["corrections"][c] = {
            "attitude": attitude_block(log, relative=False),
            "attitude_relative_to_settled_start": attitude_block(log, relative=True),
            "settled_start_deg": {ax: float(np.degrees(log.euler[0, j])) for j, ax in enumerate(AXES)},
            "position": position_block(log, relative=False),
            "position_relative_to_settled_start": position_block(log, relative=True),
            "settled_start_position_m": [float(v) for v in log.p_WB[0]],
            "contacts": contact_block(log, robot.leg_names),
            "torques": torque_block(log, robot),
            **settle_block(log),
        }
    if reference is not None:
        if not np.array_equal(reference.times, next(iter(logs.values())).times):
            raise AssertionError("the point-foot reference was sampled at other times")
        out["point_foot_reference"] = {
            "attitude": attitude_block(reference, relative=False),
            "position": position_block(reference, relative=False),
            "mujoco_warnings": dict(reference.warnings),
        }
        for c, log in logs.items():
            out["corrections"][c]["attitude_excess_over_point_foot_rms_deg"] = \
                _excess_over_point_deg(log, reference)
    if "none" in logs:
        base = out["corrections"]["none"]
        for c, block in out["corrections"].items():
            if c == "none":
                continue
            block["reduction_vs_none"] = reduction(block["attitude"], base["attitude"])
            block["reduction_vs_none_relative_to_settled_start"] = reduction(
                block["attitude_relative_to_settled_start"], base["attitude_relative_to_settled_start"])
            if reference is not None:
                block["reduction_floor_referenced_percent"] = _floor_reduction(
                    logs[c], logs["none"], reference)
    return out
