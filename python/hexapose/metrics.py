"""The metrics every kind of run shares, read from its `Recording` (docs/experiment.md
defines every number): attitude and position errors against the plan, reductions of one
correction's errors against another's, the feet's contact and slip statistics, the servos'
torques and saturation, the settling. The experiment (`experiment.metrics`), the walk
(`walking.metrics`) and the hardware run (`hardware.run`) all call these; their own metrics
(the floor reference, the drift) stay in their modules.

Attitude is in the paper's convention, (heading, roll, pitch), from the IMU reading.
error(t) = measured(t) - plan(t), wrapped to (-180, 180] deg, over the motion (0 <= t <=
duration) and over the hold separately. "relative to the settled start" subtracts each
run's own start: (measured(t) - measured(0)) - (plan(t) - plan(0)), t = 0 being the end of
settling, because each run settles into a slightly different start.
The final error is the signed mean over the last `FINAL_WINDOW_S` of the run (the hold).
Reduction of c against a base b, per axis (MATH.md section 6):
    mean_abs: 1 - mean|e_c| / mean|e_b|  over the motion   (the paper's definition)
    rms:      1 - rms(e_c)  / rms(e_b)   over the motion
    final:    1 - |final_c| / |final_b|
in percent.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .recording import Recording
from .robot import JOINTS, Robot
from .sim.playback import CONTACT_PERIOD_S

__all__ = ["AXES", "FINAL_WINDOW_S", "UNLOADED_N", "attitude_block", "attitude_errors", "contact_block",
           "final_mask", "position_block", "reduction", "settle_block", "stats_deg", "torque_block", "wrap"]

AXES = ("heading", "roll", "pitch")
FINAL_WINDOW_S = 0.2
"""s, final errors are averaged over the last this-much of the run."""
UNLOADED_N = 1.0
"""N, a foot carrying less than this counts as unloaded."""


def wrap(a: np.ndarray) -> np.ndarray:
    return (a + math.pi) % (2 * math.pi) - math.pi


def attitude_errors(log: Recording, relative: bool = False) -> np.ndarray:
    """(K, 3) rad, measured - plan (heading, roll, pitch); `relative` subtracts each one's
    value at t = 0 (the end of settling) first."""
    if relative:
        return wrap((log.euler - log.euler[0]) - (log.plan_euler - log.plan_euler[0]))
    return wrap(log.euler - log.plan_euler)


def final_mask(log: Recording) -> np.ndarray:
    return log.times >= log.times[-1] - FINAL_WINDOW_S + 1e-9


def stats_deg(e: np.ndarray) -> dict[str, float]:
    if e.size == 0:
        return {"mean_abs_deg": None, "rms_deg": None, "max_abs_deg": None}
    d = np.degrees(e)
    return {"mean_abs_deg": float(np.mean(np.abs(d))), "rms_deg": float(np.sqrt(np.mean(d * d))),
            "max_abs_deg": float(np.max(np.abs(d)))}


def attitude_block(log: Recording, relative: bool) -> dict[str, Any]:
    e = attitude_errors(log, relative)
    motion, hold = e[:log.n_motion], e[log.n_motion:]
    final = np.degrees(e[final_mask(log)].mean(axis=0))
    return {
        "motion": {axis: stats_deg(motion[:, j]) for j, axis in enumerate(AXES)},
        "hold": {axis: stats_deg(hold[:, j]) for j, axis in enumerate(AXES)},
        "final_deg": {axis: float(final[j]) for j, axis in enumerate(AXES)},
    }


def position_block(log: Recording, relative: bool) -> dict[str, Any]:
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

    final = e[final_mask(log)].mean(axis=0)
    return {"motion": stats(motion), "hold": stats(hold),
            "motion_rms_xyz_m": [float(v) for v in np.sqrt(np.mean(e[:log.n_motion] ** 2, axis=0))],
            "final_m": float(np.linalg.norm(final)), "final_xyz_m": [float(v) for v in final]}


def contact_block(log: Recording, leg_names: tuple[str, ...]) -> dict[str, Any]:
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


def torque_block(log: Recording, robot: Robot) -> dict[str, Any]:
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


def reduction(ours: dict[str, Any], none: dict[str, Any]) -> dict[str, Any]:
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


def settle_block(rec: Recording) -> dict[str, Any]:
    """A simulated run's settling, the alignment of the simulator's clock with the control
    instants, and the simulator's warnings."""
    return {
        "settle": {"duration_s": rec.settle.duration, "still_after_s": rec.settle.still_after,
                   "linear_speed_m_per_s": rec.settle.linear_speed,
                   "angular_speed_rad_per_s": rec.settle.angular_speed},
        "sim_clock_misalignment_s": float(np.max(np.abs(rec.sim_times - rec.times))),
        "mujoco_warnings": dict(rec.warnings),
    }
