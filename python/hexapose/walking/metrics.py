"""Metrics of a simulated walk against its plan (docs/walking.md defines every number).

Drift is read between the start of the walk (t = 0, the end of settling) and the end of the
run (the end of the hold, the robot at rest), each path measured from its own start, the
simulated one turned by the difference of the two start headings (so a settling offset is
not counted as drift):

    d_plan = p_plan(end) - p_plan(0),   d_sim = Rz(h_plan(0) - h_sim(0)) (p_sim(end) - p_sim(0))
    e = d_sim - d_plan (ground plane),  u = the planned direction of travel at the end
    along-track error = e . u,          lateral drift = e . (u turned +90 deg, to the left)
    heading drift = (h_sim(end) - h_sim(0)) - (h_plan(end) - h_plan(0)), wrapped

and per metre walked: divided by the planned path length (none below `MIN_DISTANCE_M`).
Positions and headings here are the simulation's truth; the attitude errors vs the plan are
the IMU's reading (paper convention), as in the experiment.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..metrics import (CONTACT_DEFINITIONS, UNLOADED_N, attitude_block, contact_block, position_block,
                       settle_block, slip_steps, torque_block)
from ..metrics import contact_travel as stance_contact_travel
from ..recording import Recording
from ..robot import Robot
from ..sim import ImuSettings, SimSettings
from ..walk import WalkPlan

__all__ = ["compute_walk_metrics", "drift", "travel_direction", "stance_contact_travel", "stance_ends",
           "METRICS_SCHEMA", "MIN_DISTANCE_M", "TANGENT_CHORD_M", "STANCE_END_S", "UNLOADED_N"]

METRICS_SCHEMA = 1
MIN_DISTANCE_M = 0.01
"""m, below this planned path length no per-metre drift is given (None)."""
TANGENT_CHORD_M = 0.01
"""m, the planned direction of travel at the end is the chord from the last planned point
this far from the end point to the end point."""
STANCE_END_S = 0.03
"""s: the slip within this time after a planned touchdown or before a planned lift-off is
counted apart (`slip_at_stance_ends_m`): where the real and the planned contact differ in time."""


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _path_length(xy: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum()) if len(xy) > 1 else 0.0


def travel_direction(plan_xy: np.ndarray, plan_heading: np.ndarray) -> np.ndarray:
    """(2,) unit vector: the planned direction of travel at the end of the path (chord over
    the last `TANGENT_CHORD_M`), or the planned heading at the end if the body moved less."""
    end = plan_xy[-1]
    far = np.nonzero(np.linalg.norm(plan_xy - end, axis=1) >= TANGENT_CHORD_M)[0]
    if far.size:
        chord = end - plan_xy[far[-1]]
        return chord / np.linalg.norm(chord)
    h = float(plan_heading[-1])
    return np.array([math.cos(h), math.sin(h)])


def drift(plan_xy: np.ndarray, plan_heading: np.ndarray, sim_xy: np.ndarray,
          sim_heading: np.ndarray, distance: float | None = None) -> dict[str, float | None]:
    """Drift of a simulated ground path against the planned one (module doc).

    plan_xy, sim_xy: (K, 2) m; plan_heading, sim_heading: (K,) rad; distance: m, the
    planned path length to divide by (default: that of plan_xy)."""
    plan_xy = np.asarray(plan_xy, dtype=np.float64)
    sim_xy = np.asarray(sim_xy, dtype=np.float64)
    distance = _path_length(plan_xy) if distance is None else float(distance)
    turn = float(plan_heading[0]) - float(sim_heading[0])
    c, s = math.cos(turn), math.sin(turn)
    d_sim_raw = sim_xy[-1] - sim_xy[0]
    d_sim = np.array([c * d_sim_raw[0] - s * d_sim_raw[1], s * d_sim_raw[0] + c * d_sim_raw[1]])
    d_plan = plan_xy[-1] - plan_xy[0]
    e = d_sim - d_plan
    u = travel_direction(plan_xy, plan_heading)
    along = float(e @ u)
    lateral = float(-e[0] * u[1] + e[1] * u[0])
    heading = _wrap((float(sim_heading[-1]) - float(sim_heading[0]))
                    - (float(plan_heading[-1]) - float(plan_heading[0])))
    per_m = (lambda x: x / distance) if distance >= MIN_DISTANCE_M else (lambda x: None)
    return {
        "planned_distance_m": distance,
        "planned_displacement_m": float(np.linalg.norm(d_plan)),
        "simulated_displacement_m": float(np.linalg.norm(d_sim)),
        "end_offset_m": float(np.linalg.norm(e)),
        "heading_drift_deg": math.degrees(heading),
        "heading_drift_deg_per_m": per_m(math.degrees(heading)),
        "lateral_drift_m": lateral,
        "lateral_drift_m_per_m": per_m(lateral),
        "along_track_error_m": along,
        "along_track_error_m_per_m": per_m(along),
    }


def stance_ends(times: np.ndarray, phases: np.ndarray, n_legs: int, t_end: float) -> np.ndarray:
    """(M, n_legs) bool: the instants `times` (s) within `STANCE_END_S` after a planned
    touchdown (not the first stance, already down at t = 0) or before a planned lift-off (not
    the last stance, down at the end). phases: the plan's touchdowns, (P, 5) rows (leg,
    touchdown s, lift-off s, x, y)."""
    out = np.zeros((len(times), n_legs), dtype=bool)
    for leg, touchdown, lift_off, *_ in np.asarray(phases, dtype=np.float64):
        i = int(leg)
        if touchdown > 0.0:
            out[:, i] |= (times >= touchdown) & (times < touchdown + STANCE_END_S)
        if lift_off < t_end:
            out[:, i] |= (times <= lift_off) & (times > lift_off - STANCE_END_S)
    return out


def _correction_block(robot: Robot, plan: WalkPlan, log: Recording, distance: float) -> dict[str, Any]:
    names = robot.leg_names
    heading_true = log.euler_true[:, 0]
    d = drift(log.plan_positions[:, :2], log.plan_euler[:, 0], log.p_WB[:, :2], heading_true, distance)
    n = log.n_motion

    # attitude (IMU, paper convention) and position against the plan, over the walk
    position = position_block(log, relative=False)["motion"]
    position_rel = position_block(log, relative=True)["motion"]

    # feet: the shared contact statistics (over the walk); the part of the slip at the stance
    # ends, the walk's own
    motion = log.contact_index < n
    slip = slip_steps(log)[motion]
    ends = stance_ends(log.times[log.contact_index[motion]], plan.touchdowns, robot.n_legs,
                       float(plan.times[-1] - plan.times[0]))

    tilt = np.degrees(np.arccos(np.clip(log.R_WB[:, 2, 2], -1.0, 1.0)))
    return {
        "distance_m": {"planned": d["planned_distance_m"],
                       "simulated_path": _path_length(log.p_WB[:n, :2]),
                       "planned_displacement": d["planned_displacement_m"],
                       "simulated_displacement": d["simulated_displacement_m"]},
        "heading_drift_deg": d["heading_drift_deg"],
        "heading_drift_deg_per_m": d["heading_drift_deg_per_m"],
        "lateral_drift_m": d["lateral_drift_m"],
        "lateral_drift_m_per_m": d["lateral_drift_m_per_m"],
        "along_track_error_m": d["along_track_error_m"],
        "along_track_error_m_per_m": d["along_track_error_m_per_m"],
        "end_offset_m": d["end_offset_m"],
        "attitude": attitude_block(log, relative=False)["motion"],
        "attitude_relative_to_settled_start": attitude_block(log, relative=True)["motion"],
        "position": {"rms_m": position["rms_m"], "max_m": position["max_m"],
                     "rms_relative_to_settled_start_m": position_rel["rms_m"],
                     "max_relative_to_settled_start_m": position_rel["max_m"]},
        "contacts": contact_block(log, names),
        "stance_slip": {"slip_at_stance_ends_m": float(slip[ends].sum()),
                        "slip_mid_stance_m": float(slip[~ends].sum())},
        "min_body_height_m": float(log.p_WB[:, 2].min()),
        "max_tilt_deg": float(tilt.max()),
        "torques": torque_block(log, robot),
        **settle_block(log),
    }


def compute_walk_metrics(robot: Robot, plan: WalkPlan, logs: dict[str, Recording], sim: SimSettings,
                         imu: ImuSettings, settle: float, hold: float) -> dict[str, Any]:
    """All the numbers of a walk run, JSON-ready, keys named with their units."""
    distance = plan.distance
    margin = np.asarray(plan.stability_margin, dtype=np.float64)
    out: dict[str, Any] = {
        "schema": METRICS_SCHEMA,
        "walk": {"gait": plan.gait, "duty": plan.duty, "cycle_time_s": plan.cycle_time,
                 "step_height_m": plan.step_height, "rate_Hz": plan.rate,
                 "duration_s": float(plan.times[-1] - plan.times[0]), "settle_s": settle, "hold_s": hold,
                 "timestep_s": sim.timestep, "physics_steps_per_control": int(round(1.0 / (plan.rate * sim.timestep))),
                 "friction": list(sim.friction), "imu_noise_deg": list(imu.noise_deg),
                 "imu_bias_deg": list(imu.bias_deg), "imu_seed": imu.seed},
        "robot": {"name": robot.name, "n_legs": robot.n_legs, "legs": list(robot.leg_names),
                  "foot_shape": robot.foot_shape, "foot_radius_m": robot.foot_radius,
                  "servo": {"kp_Nm_per_rad": robot.spec.servo.kp,
                            "damping_Nms_per_rad": robot.spec.servo.damping,
                            "max_torque_Nm": robot.spec.servo.max_torque}},
        "plan": {"distance_m": distance,
                 "displacement_m": float(np.linalg.norm(plan.positions[-1, :2] - plan.positions[0, :2])),
                 "min_stability_margin_m": float(margin.min()),
                 "min_stability_margin_time_s": float(plan.times[int(np.argmin(margin))] - plan.times[0]),
                 "required_margin_m": plan.min_margin},
        "definitions": {
            "start_end": "start: t=0 (end of settling); end: the last sample of the run (end of the hold)",
            "drift_frame": "each path from its own start; the simulated one turned by h_plan(0) - h_sim(0)",
            "heading_drift": "(h_sim(end) - h_sim(0)) - (h_plan(end) - h_plan(0)), true heading, paper convention",
            "lateral_drift": "end offset (simulated - planned displacement) . left normal of the planned "
                             f"direction of travel at the end (chord over the last {TANGENT_CHORD_M} m)",
            "along_track_error": "end offset . planned direction of travel at the end",
            "per_m": f"divided by the planned path length (None below {MIN_DISTANCE_M} m)",
            "attitude": "IMU - plan, paper convention (heading, roll, pitch), over the walk (hold excluded)",
            "position": "|p_sim - p_plan| over the walk",
            **CONTACT_DEFINITIONS,
            "slip_at_stance_ends": f"the part of slip_distance within {STANCE_END_S} s after a planned "
                                   f"touchdown or before a planned lift-off; slip_mid_stance the rest",
            "torques": "peak |servo torque| per leg and per joint, and the share of samples with any "
                       "joint at its limit, over the walk and the hold (as the experiment's)",
        },
        "corrections": {c: _correction_block(robot, plan, log, distance) for c, log in logs.items()},
    }
    return out
