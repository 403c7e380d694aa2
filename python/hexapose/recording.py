"""One recording of one run: what every kind of run (the experiment's body move, the walk, the
hardware run, the drive) fills, and what every metric, report, figure and export reads.

A run samples at its control instants t_k: K samples, the motion's `n_motion` first, then the
hold's. The contacts are read at their own, sparser, instants (`contact_index`, M of them), and a
few samples keep the simulator's whole state (`snapshot_index`, S of them). The plan and the
measured attitude are always there; everything else is optional (None) because a kind of run may
not have it: a hardware run has no body truth, no contact forces, no snapshots; a drive has
no hold (`n_motion` is K) and, on a real robot, no truth either.

W is the world frame (z up), B the body; attitudes are (heading, roll, pitch) in the paper's
convention. A new kind of run fills a `Recording`; the shared metrics (`hexapose.metrics`), figures
(`hexapose.figures`) and report path (`hexapose.report`) then work on it unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Recording", "NPZ_FIELDS", "save_npz", "run_start_unix_ns", "with_start", "START_ENV"]

NPZ_FIELDS = ("start_unix_ns", "times", "plan_positions", "plan_euler", "plan_stance", "p_WB", "euler", "euler_true",
              "q_cmd", "q_meas", "torques", "contact_index", "normal_force", "tangential_force_W", "p_WA",
              "in_contact", "contact_normal_W", "slip_velocity_W")
"""The arrays a run folder's log.npz keeps of each recording (those it has)."""


@dataclass(frozen=True, eq=False)
class Recording:
    """Everything measured in one run with one foot correction (module doc)."""

    kind: str
    """"experiment", "walk", "hardware" or "drive": which runner filled it."""
    correction: str
    """The foot correction the joint angles were solved with."""
    times: np.ndarray
    """(K,) s from the start of the motion (0 at the end of settling)."""
    n_motion: int
    """Samples 0 .. n_motion - 1 are the motion (the last at its end), the rest the hold."""
    plan_euler: np.ndarray
    """(K, 3) rad, planned (heading, roll, pitch), paper convention (the goal during the hold)."""
    euler: np.ndarray
    """(K, 3) rad, measured (IMU) (heading, roll, pitch), paper convention."""
    plan_positions: np.ndarray | None = None
    """(K, 3) m, W: the planned COG (the last one during the hold)."""
    plan_stance: np.ndarray | None = None
    """(K, n_legs) bool: the plan has the leg on the ground (a walk, or a drive's controller; all
    of the last row in the hold). None: every foot always on the ground (a body move)."""
    q_cmd: np.ndarray | None = None
    """(K, n_legs, 3) rad, the joint command of instant t_k (the servo setpoint there; between
    instants as `[sim] servo_setpoint` says)."""
    qd_cmd: np.ndarray | None = None
    """(K, n_legs, 3) rad/s, the feed-forward velocity of instant t_k (likewise)."""
    sim_times: np.ndarray | None = None
    """(K,) s, the simulator's clock at each sample minus its value at the end of settling, to
    check the alignment with `times`."""
    p_WB: np.ndarray | None = None
    """(K, 3) m, W: the body's COG (simulation truth)."""
    R_WB: np.ndarray | None = None
    """(K, 3, 3): the body's rotation (simulation truth)."""
    R_WB_imu: np.ndarray | None = None
    """(K, 3, 3): the IMU's reading of it (`euler` is this in the paper's convention)."""
    euler_true: np.ndarray | None = None
    """(K, 3) rad, true (heading, roll, pitch), paper convention (`R_WB`)."""
    q_meas: np.ndarray | None = None
    """(K, n_legs, 3) rad, measured joint angles."""
    torques: np.ndarray | None = None
    """(K, n_legs, 3) N m, servo torques of the physics step that ended at t_k."""
    contact_index: np.ndarray | None = None
    """(M,) int, the samples at which the contacts were read."""
    normal_force: np.ndarray | None = None
    """(M, n_legs) N, >= 0."""
    tangential_force_W: np.ndarray | None = None
    """(M, n_legs, 3) N, W: friction force on each foot."""
    p_WA: np.ndarray | None = None
    """(M, n_legs, 3) m, W: contact points (centre of pressure), NaN off the ground."""
    in_contact: np.ndarray | None = None
    """(M, n_legs) bool."""
    contact_normal_W: np.ndarray | None = None
    """(M, n_legs, 3) W: the ground's unit normal at each contact point, out of the ground (+z on
    flat ground), NaN off the ground: a foot's whole force is `normal_force` times this plus
    `tangential_force_W`."""
    slip_velocity_W: np.ndarray | None = None
    """(M, n_legs, 3) m/s, W: ground velocity of the foot's material point at the contact point
    (0 for pure rolling), NaN off the ground."""
    snapshot_index: np.ndarray | None = None
    """(S,) int, the samples whose simulator state was kept."""
    snapshot_qpos: np.ndarray | None = None
    """(S, nq) MuJoCo qpos at those samples, for rendering."""
    settle: Any = None
    """The simulator's `SettleReport` of the settling before the motion."""
    warnings: dict[str, int] | None = None
    """The simulator's warnings over the whole run."""
    mjcf: str | None = None
    """The MJCF model the simulation ran, for rendering the snapshots."""
    wall_time_s: float = 0.0
    """s of wall clock for the solve and the run (not part of the metrics)."""
    start_unix_ns: int | None = None
    """ns since the Unix epoch (UTC): the wall clock at `times` 0, so a log's times are wall-clock
    times (log.mcap's, the ROS 2 bag's) and line up with other logs: a simulated run's is the
    run's start (`run_start_unix_ns`) and its samples that plus simulated time; a hardware run's
    or a drive's is the wall clock at its loop's origin. None: not known (the logs then count
    from 1970-01-01)."""


START_ENV = "SOURCE_DATE_EPOCH"
"""The environment variable that, when set (s since the Unix epoch, an integer, the
reproducible-builds convention), is every run's start: a run folder then is the same bytes
each time (tests, golden checks)."""


def run_start_unix_ns(seconds_ago: float = 0.0) -> int:
    """ns since the Unix epoch: now (less `seconds_ago`: a clock's origin that far back), or
    `START_ENV`'s time when it is set. Raises
    HexaposeError on a value that is not a whole number of seconds in 0 .. 2**33."""
    import os
    import time

    text = os.environ.get(START_ENV)
    if text is None or text == "":
        return time.time_ns() - int(round(seconds_ago * 1e9))
    try:
        seconds = int(text)
    except ValueError:
        seconds = -1
    if not 0 <= seconds <= 2**33:
        from .errors import HexaposeError

        raise HexaposeError(f"{START_ENV}={text!r} must be a whole number of seconds since 1970 "
                            f"in 0 .. {2**33}")
    return seconds * 1_000_000_000


def with_start(recordings: dict[str, Recording], start_unix_ns: int) -> dict[str, Recording]:
    """`recordings` with `start_unix_ns` set on each (the run's start)."""
    import dataclasses

    return {name: dataclasses.replace(rec, start_unix_ns=int(start_unix_ns)) for name, rec in recordings.items()}


def save_npz(path, recordings: dict[str, Recording]) -> None:
    """log.npz: of each recording (keyed by its name: the correction, or a reference run), the
    `NPZ_FIELDS` arrays it has, as `<name>.<field>`; compressed."""
    arrays: dict[str, np.ndarray] = {}
    for name, rec in recordings.items():
        for field in NPZ_FIELDS:
            value = getattr(rec, field)
            if value is not None:
                arrays[f"{name}.{field}"] = np.asarray(value, dtype=np.int64) if field == "start_unix_ns" else value
    from .outputs import replacing_path

    with replacing_path(path) as tmp:  # whole or not at all; the previous file stands
        np.savez_compressed(tmp, **arrays)
