"""Metrics of a run: attitude and position errors against the plan, reductions against the
uncorrected run, and the feet's contact forces (docs/experiment.md defines every number).

Attitude is in the paper's convention, (heading, roll, pitch), from the IMU reading.
error(t) = measured(t) - plan(t), wrapped to (-180, 180] deg, over the motion (0 <= t <=
duration) and over the hold separately. "relative to the settled start" subtracts each
run's own start: (measured(t) - measured(0)) - (plan(t) - plan(0)), t = 0 being the end of
settling, because each correction settles into a slightly different start.
The final error is the signed mean over the last `FINAL_WINDOW_S` of the run (the hold).
Reduction against `none`, per axis (MATH.md section 6):
    mean_abs: 1 - mean|e_c| / mean|e_none|  over the motion   (the paper's definition)
    rms:      1 - rms(e_c)  / rms(e_none)   over the motion
    final:    1 - |final_c| / |final_none|
in percent, next to the paper's 55.46 / 5.68 / 1.8 % (heading / roll / pitch).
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

from ..robot import JOINTS, Robot
from ..scenario import Scenario
from ..sim.playback import CONTACT_PERIOD_S
from ..recording import Recording

__all__ = ["compute_metrics", "attitude_errors", "floor_referenced_reduction", "AXES", "PAPER_REDUCTION_PERCENT",
           "FINAL_WINDOW_S", "UNLOADED_N", "METRICS_SCHEMA"]

METRICS_SCHEMA = 1
AXES = ("heading", "roll", "pitch")
PAPER_REDUCTION_PERCENT = {"heading": 55.46, "roll": 5.68, "pitch": 1.8}
"""The paper's headline (section 3): heading, roll and pitch error reduced by these."""
FINAL_WINDOW_S = 0.2
"""s, final errors are averaged over the last this-much of the run."""
UNLOADED_N = 1.0
"""N, a foot carrying less than this counts as unloaded."""


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + math.pi) % (2 * math.pi) - math.pi


def attitude_errors(log: Recording, relative: bool = False) -> np.ndarray:
    """(K, 3) rad, measured - plan (heading, roll, pitch); `relative` subtracts each one's
    value at t = 0 (the end of settling) first."""
    if relative:
        return _wrap((log.euler - log.euler[0]) - (log.plan_euler - log.plan_euler[0]))
    return _wrap(log.euler - log.plan_euler)


def _final_mask(log: Recording) -> np.ndarray:
    return log.times >= log.times[-1] - FINAL_WINDOW_S + 1e-9


def _stats_deg(e: np.ndarray) -> dict[str, float]:
    if e.size == 0:
        return {"mean_abs_deg": None, "rms_deg": None, "max_abs_deg": None}
    d = np.degrees(e)
    return {"mean_abs_deg": float(np.mean(np.abs(d))), "rms_deg": float(np.sqrt(np.mean(d * d))),
            "max_abs_deg": float(np.max(np.abs(d)))}


def _attitude_block(log: Recording, relative: bool) -> dict[str, Any]:
    e = attitude_errors(log, relative)
    motion, hold = e[:log.n_motion], e[log.n_motion:]
    final = np.degrees(e[_final_mask(log)].mean(axis=0))
    return {
        "motion": {axis: _stats_deg(motion[:, j]) for j, axis in enumerate(AXES)},
        "hold": {axis: _stats_deg(hold[:, j]) for j, axis in enumerate(AXES)},
        "final_deg": {axis: float(final[j]) for j, axis in enumerate(AXES)},
    }


def _position_block(log: Recording, relative: bool) -> dict[str, Any]:
    if relative:
        e = (log.p_WB - log.p_WB[0]) - (log.plan_positions - log.plan_positions[0])
    else:
        e = log.p_WB - log.plan_positions
    norm = np.linalg.norm(e, axis=1)
    motion, hold = norm[:log.n_motion], norm[log.n_motion:]

    def stats(x: np.ndarray) -> dict[str, float | None]:
        if x.size == 0:
            return {"mean_m": None, "rms_m": None, "max_m": None}
        return {"mean_m": float(x.mean()), "rms_m": float(np.sqrt(np.mean(x * x))),
                "max_m": float(x.max())}

    final = e[_final_mask(log)].mean(axis=0)
    return {"motion": stats(motion), "hold": stats(hold),
            "motion_rms_xyz_m": [float(v) for v in np.sqrt(np.mean(e[:log.n_motion] ** 2, axis=0))],
            "final_m": float(np.linalg.norm(final)), "final_xyz_m": [float(v) for v in final]}


def _contact_block(log: Recording, leg_names: tuple[str, ...]) -> dict[str, Any]:
    # every contact metric is over the motion (0 <= t <= duration)
    sel = log.contact_index < log.n_motion
    fn = log.normal_force[sel]
    ft = log.tangential_force_W[sel]
    p = log.p_WA[sel]
    slip = log.slip_velocity_W[sel]
    t = log.times[log.contact_index[sel]]
    unloaded = fn < UNLOADED_N
    ft_abs = np.linalg.norm(ft, axis=2)                 # (M, n) N
    ft_sum = ft_abs.sum(axis=1)                          # (M,) sum over feet of |f_t|
    ft_net = np.linalg.norm(ft.sum(axis=1), axis=1)      # (M,) |sum over feet of f_t|
    steps = np.linalg.norm(np.diff(p[:, :, :2], axis=0), axis=2)  # (M-1, n) m, on the ground
    travel = np.nansum(steps, axis=0)
    dt = np.diff(t, append=t[-1] + CONTACT_PERIOD_S) if t.size else t
    slip_speed = np.linalg.norm(slip, axis=2)            # NaN off the ground
    slip_distance = np.nansum(slip_speed * dt[:, None], axis=0)
    displacement = []
    for leg in range(len(leg_names)):
        ok = np.all(np.isfinite(p[:, leg]), axis=1)
        if ok.sum() >= 2:
            first, last = p[ok, leg][0], p[ok, leg][-1]
            displacement.append(float(np.linalg.norm((last - first)[:2])))
        else:
            displacement.append(None)
    per_leg = lambda values: {name: (None if v is None else float(v))  # noqa: E731
                              for name, v in zip(leg_names, values)}
    return {
        "samples": int(sel.sum()),
        "sample_period_s": CONTACT_PERIOD_S,
        "min_normal_force_N": per_leg(fn.min(axis=0)),
        "min_normal_force_any_N": float(fn.min()),
        "mean_normal_force_N": per_leg(fn.mean(axis=0)),
        "unloaded_threshold_N": UNLOADED_N,
        "unloaded_share_any": float(np.mean(unloaded.any(axis=1))),
        "unloaded_share_per_foot": per_leg(unloaded.mean(axis=0)),
        "tangential_sum_mean_N": float(ft_sum.mean()),
        "tangential_sum_max_N": float(ft_sum.max()),
        "tangential_net_mean_N": float(ft_net.mean()),
        "tangential_internal_mean_N": float(np.mean(ft_sum - ft_net)),
        "tangential_mean_per_foot_N": per_leg(ft_abs.mean(axis=0)),
        "contact_travel_m": per_leg(travel),
        "contact_displacement_m": per_leg(displacement),
        "slip_distance_m": per_leg(slip_distance),
        "slip_speed_max_m_per_s": float(np.nanmax(slip_speed)) if np.isfinite(slip_speed).any() else None,
    }


def _torque_block(log: Recording, robot: Robot) -> dict[str, Any]:
    tau = np.abs(log.torques)
    limit = robot.spec.servo.max_torque
    peak_joint = tau.max(axis=0)  # (n, 3)
    return {
        "peak_abs_Nm": {name: float(peak_joint[i].max()) for i, name in enumerate(robot.leg_names)},
        "peak_abs_per_joint_Nm": {f"{name}.{joint}": float(peak_joint[i, j])
                                  for i, name in enumerate(robot.leg_names)
                                  for j, joint in enumerate(JOINTS)},
        "max_torque_Nm": limit,
        "saturated_share": float(np.mean((tau >= 0.999 * limit).any(axis=(1, 2)))),
    }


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
    d = np.degrees(_wrap(attitude_errors(log) - attitude_errors(reference)))[:log.n_motion]
    return {axis: float(np.sqrt(np.mean(d[:, j] ** 2))) for j, axis in enumerate(AXES)}


def _floor_reduction(log: Recording, none: Recording,
                     reference: Recording) -> dict[str, float | None]:
    n = log.n_motion
    e_c, e_none, e_point = (attitude_errors(x)[:n] for x in (log, none, reference))
    return {axis: floor_referenced_reduction(e_c[:, j], e_none[:, j], e_point[:, j])
            for j, axis in enumerate(AXES)}


def _reduction(ours: dict[str, Any], none: dict[str, Any]) -> dict[str, Any]:
    def ratio(a: float | None, b: float | None) -> float | None:
        if a is None or b is None or b == 0.0:
            return None
        return 100.0 * (1.0 - a / b)

    return {
        "mean_abs_percent": {ax: ratio(ours["motion"][ax]["mean_abs_deg"], none["motion"][ax]["mean_abs_deg"])
                             for ax in AXES},
        "rms_percent": {ax: ratio(ours["motion"][ax]["rms_deg"], none["motion"][ax]["rms_deg"])
                        for ax in AXES},
        "final_percent": {ax: ratio(abs(ours["final_deg"][ax]), abs(none["final_deg"][ax]))
                          for ax in AXES},
    }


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
            "contacts": "over the motion, sampled every contact sample_period_s",
        },
        "paper_reduction_percent": dict(PAPER_REDUCTION_PERCENT),
        "final_window_s": FINAL_WINDOW_S,
        "corrections": {},
    }
    for c, log in logs.items():
        out["corrections"][c] = {
            "attitude": _attitude_block(log, relative=False),
            "attitude_relative_to_settled_start": _attitude_block(log, relative=True),
            "settled_start_deg": {ax: float(np.degrees(log.euler[0, j])) for j, ax in enumerate(AXES)},
            "position": _position_block(log, relative=False),
            "position_relative_to_settled_start": _position_block(log, relative=True),
            "settled_start_position_m": [float(v) for v in log.p_WB[0]],
            "contacts": _contact_block(log, robot.leg_names),
            "torques": _torque_block(log, robot),
            "settle": {"duration_s": log.settle.duration, "still_after_s": log.settle.still_after,
                       "linear_speed_m_per_s": log.settle.linear_speed,
                       "angular_speed_rad_per_s": log.settle.angular_speed},
            "sim_clock_misalignment_s": float(np.max(np.abs(log.sim_times - log.times))),
            "mujoco_warnings": dict(log.warnings),
        }
    if reference is not None:
        if not np.array_equal(reference.times, next(iter(logs.values())).times):
            raise AssertionError("the point-foot reference was sampled at other times")
        out["point_foot_reference"] = {
            "attitude": _attitude_block(reference, relative=False),
            "position": _position_block(reference, relative=False),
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
            block["reduction_vs_none"] = _reduction(block["attitude"], base["attitude"])
            block["reduction_vs_none_relative_to_settled_start"] = _reduction(
                block["attitude_relative_to_settled_start"], base["attitude_relative_to_settled_start"])
            if reference is not None:
                block["reduction_floor_referenced_percent"] = _floor_reduction(
                    logs[c], logs["none"], reference)
    return out
