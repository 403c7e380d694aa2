"""The metrics every kind of run shares, read from its `Recording` (docs/experiment.md
defines every number): attitude and position errors against the plan, reductions of one
correction's errors against another's, the feet's contact and slip statistics, the servos'
torques and saturation, the settling. The experiment (`experiment.metrics`), the walk
(`walking.metrics`), the hardware run (`run.report`) and the drive (`runtime.record`) all call
these; their own metrics (the floor reference, the drift and stance-end slip) stay in their
modules. The contact statistics have one definition for every kind of run
(`CONTACT_DEFINITIONS`): over the motion, for the feet in stance (the plan's or the
controller's; every foot in a body move).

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

__all__ = ["AXES", "CONTACT_DEFINITIONS", "FINAL_WINDOW_S", "UNLOADED_N", "attitude_block", "attitude_errors",
           "contact_block", "contact_period", "contact_travel", "slip_steps", "stance_at_contacts",
           "final_mask", "joint_tracking_block", "position_block", "reduction", "settle_block", "stats_deg", "torque_block", "wrap"]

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


def contact_period(log: Recording) -> float:
    """s between the recording's contact samples (their median spacing; 0 for fewer than
    two)."""
    t = log.times[log.contact_index]
    return float(np.median(np.diff(t))) if t.size >= 2 else 0.0


def stance_at_contacts(log: Recording) -> np.ndarray:
    """(M, n_legs) bool: the feet the plan (or the controller) has on the ground at each
    contact sample; every foot, for a run without a stance plan (a body move)."""
    if log.plan_stance is not None:
        return np.asarray(log.plan_stance, dtype=bool)[log.contact_index]
    return np.ones(log.normal_force.shape, dtype=bool)


def contact_travel(p_WA: np.ndarray, stance: np.ndarray) -> np.ndarray:
    """(n_legs,) m: path length on the ground of each foot's contact point between
    consecutive contact samples at both of which the foot is in stance and touches the ground
    (p_WA finite). p_WA: (M, n_legs, 3) m; stance: (M, n_legs) bool."""
    p = np.asarray(p_WA, dtype=np.float64)
    if len(p) < 2:
        return np.zeros(p.shape[1])
    step = np.linalg.norm(np.diff(p[:, :, :2], axis=0), axis=2)     # (M-1, n), NaN off ground
    both = stance[1:] & stance[:-1] & np.isfinite(step)
    return np.where(both, step, 0.0).sum(axis=0)


def slip_steps(log: Recording) -> np.ndarray:
    """(M, n_legs) m: how far each foot slid over each contact sample, the ground speed of
    its material point at its contact point times the sample spacing, where the foot is in
    planned stance and touches the ground (0 elsewhere)."""
    speed = np.linalg.norm(log.slip_velocity_W, axis=2)           # NaN off the ground
    counted = stance_at_contacts(log) & np.isfinite(speed)
    return np.where(counted, speed, 0.0) * contact_period(log)


def contact_block(log: Recording, leg_names: tuple[str, ...]) -> dict[str, Any]:
    """The feet's contact and slip statistics (`CONTACT_DEFINITIONS`), over the motion; the
    hold's slip speed apart."""
    motion = log.contact_index < log.n_motion
    stance_all = stance_at_contacts(log)
    stance = stance_all[motion]
    fn = log.normal_force[motion]
    ft = log.tangential_force_W[motion]
    p = log.p_WA[motion]
    n = len(leg_names)
    ft_abs = np.linalg.norm(ft, axis=2)                 # (M, n) N
    ft_sum = ft_abs.sum(axis=1)                          # (M,) sum over feet of |f_t|
    ft_net = np.linalg.norm(ft.sum(axis=1), axis=1)      # (M,) |sum over feet of f_t|
    travel = contact_travel(p, stance)
    slip = slip_steps(log)
    slip_distance = slip[motion].sum(axis=0)
    speed = np.linalg.norm(log.slip_velocity_W, axis=2)
    speed_motion = np.where(stance, speed[motion], np.nan)
    hold = ~motion
    speed_hold = np.where(stance_all[hold], speed[hold], np.nan)
    unloaded = (fn < UNLOADED_N) & stance                # a planned-stance foot without load
    loaded_swing = (fn >= UNLOADED_N) & ~stance
    displacement = []
    for leg in range(n):
        # net displacement of the contact point over each stance phase, summed over them
        total, found = 0.0, False
        edges = np.diff(np.r_[0, stance[:, leg].astype(np.int8), 0])
        for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            seg = p[a:b, leg]
            seg = seg[np.all(np.isfinite(seg), axis=1)]
            if len(seg) >= 2:
                total += float(np.linalg.norm((seg[-1] - seg[0])[:2]))
                found = True
        displacement.append(total if found else None)

    def per_leg(values) -> dict[str, float | None]:
        return {name: (None if v is None or not np.isfinite(v) else float(v))
                for name, v in zip(leg_names, values)}

    def share(mask: np.ndarray, of: np.ndarray) -> list[float | None]:
        counts = of.sum(axis=0)
        return [float(m / c) if c else None for m, c in zip(mask.sum(axis=0), counts)]

    def nan_stat(f, x: np.ndarray) -> float | None:
        return float(f(x)) if np.isfinite(x).any() else None

    fn_stance = np.where(stance, fn, np.nan)
    with np.errstate(all="ignore"):
        min_fn = [np.nanmin(fn_stance[:, i]) if stance[:, i].any() else None for i in range(n)]
        mean_fn = [np.nanmean(fn_stance[:, i]) if stance[:, i].any() else None for i in range(n)]
    return {
        "samples": int(motion.sum()),
        "sample_period_s": contact_period(log),
        "min_normal_force_N": per_leg(min_fn),
        "min_normal_force_any_N": nan_stat(np.nanmin, fn_stance),
        "mean_normal_force_N": per_leg(mean_fn),
        "unloaded_threshold_N": UNLOADED_N,
        "unloaded_share_any": float(np.mean(unloaded.any(axis=1))) if len(fn) else None,
        "unloaded_share_per_foot": dict(zip(leg_names, share(unloaded, stance))),
        "swing_loaded_share_per_foot": dict(zip(leg_names, share(loaded_swing, ~stance))),
        "tangential_sum_mean_N": float(ft_sum.mean()) if len(ft) else None,
        "tangential_sum_max_N": float(ft_sum.max()) if len(ft) else None,
        "tangential_net_mean_N": float(ft_net.mean()) if len(ft) else None,
        "tangential_internal_mean_N": float(np.mean(ft_sum - ft_net)) if len(ft) else None,
        "tangential_mean_per_foot_N": per_leg(ft_abs.mean(axis=0)) if len(ft) else per_leg([None] * n),
        "contact_travel_m": per_leg(travel),
        "contact_travel_total_m": float(travel.sum()),
        "contact_displacement_m": per_leg(displacement),
        "slip_distance_m": per_leg(slip_distance),
        "slip_distance_total_m": float(slip_distance.sum()),
        "slip_speed_max_m_per_s": nan_stat(np.nanmax, speed_motion),
        "slip_hold_mean_m_per_s": nan_stat(np.nanmean, speed_hold),
    }


CONTACT_DEFINITIONS = {
    "contacts": "over the motion, at the contact samples (sample_period_s apart); the hold apart",
    "stance": "a foot is in stance where the plan (a walk) or the controller (a drive) has it on "
              "the ground; in a body move every foot always is",
    "min_normal_force": "the least load on a foot in stance (N)",
    "unloaded_share": f"share of a foot's stance samples in which it carries < {UNLOADED_N:g} N "
                      "(`_any`: of the samples in which any stance foot does)",
    "swing_loaded_share": f"share of a foot's swing samples in which it carries >= {UNLOADED_N:g} N "
                          "(late lift-off, early touchdown; None: never in swing)",
    "tangential": "sum over feet of |friction force| (mean, max), |their vector sum| (net, what "
                  "moves the body) and the difference (internal: legs fighting each other)",
    "contact_travel": "path length on the ground of a foot's contact point between consecutive "
                      "samples at both of which it is in stance and touches the ground",
    "contact_displacement": "net displacement of the contact point over each stance phase, summed",
    "slip_distance": "sum over the samples in stance and on the ground of the ground speed of the "
                     "foot's material point at its contact point (MuJoCo's) times the sample spacing: "
                     "how far the foot slid (0 for rolling without slip)",
    "slip_hold_mean": "mean slip speed of the stance feet over the hold (standing still): the "
                      "contact's floor",
}
"""What `contact_block`'s numbers mean (metrics.json's `definitions`)."""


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


def joint_tracking_block(log: Recording, robot: Robot) -> dict[str, Any]:
    """The servos' tracking, measured - commanded joint angle (deg), over the motion's
    instants with a measurement (a real servo reports its position only now and then)."""
    e = np.degrees(log.q_meas - log.q_cmd)[:log.n_motion]         # (K, n, 3)
    ok = np.isfinite(e).all(axis=(1, 2))
    e = e[ok]
    if not len(e):
        return {"instants": 0, "rms_deg": None, "max_abs_deg": None, "max_abs_joint": None,
                "rms_deg_per_joint": None}
    names = [f"{leg}.{joint}" for leg in robot.leg_names for joint in JOINTS]
    flat = e.reshape(len(e), -1)
    worst = int(np.argmax(np.max(np.abs(flat), axis=0)))
    return {"instants": int(len(e)), "rms_deg": float(np.sqrt(np.mean(flat ** 2))),
            "max_abs_deg": float(np.max(np.abs(flat))), "max_abs_joint": names[worst],
            "rms_deg_per_joint": {n: float(v) for n, v in zip(names, np.sqrt(np.mean(flat ** 2, axis=0)))}}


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
