"""Playing a joint trajectory on the simulated robot, recorded at the control instants.

Shared by the experiment (a body move) and walking. The servo setpoint between control
instants k and k + 1 follows `SimSettings.servo_setpoint`:
- "interpolated" (default): angles and feed-forward velocities move linearly from command k to
  command k + 1, and every physics step gets the value at its middle (the mean of the linear
  setpoint over the step), so the setpoint is the same function of time for any timestep;
- "hold": command k is held from instant k to k + 1 (zero-order hold at the control rate).
After the motion the last command (zero velocity) is held for the hold. At every instant,
before its command acts: body pose, the IMU's reading, measured joint angles and the servo
torques of the step that ended there; every `contact_every` instants the foot contacts
(about 0.05-0.1 ms a readout, the costliest) and each foot's slip velocity. The interpolated
setpoints of 256 control intervals are made at once and checked once
(`SimRobot.command_rows`), the same numbers as `command` then `step` per physics step, which
an interval with a setpoint that is not finite falls back to (it is refused where it is).

Bounded before the first step: at most `limits.MAX_SAMPLES` samples and `limits.MAX_SIM_STEPS`
physics steps. Checked at every control instant: a state gone bad (`SimRobot.check_stable`)
stops the playback with `UnstableSimulationError` instead of recording MuJoCo's reset state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import mujoco
import numpy as np

from .. import _core
from ..limits import check_samples, check_sim_steps
from ..recording import Recording
from .imu import Imu
from .robot import CommandRows, SimRobot, UnstableSimulationError

__all__ = ["CONTACT_PERIOD_S", "Playback", "feedforward_velocity", "play", "recording_of", "slip_velocities"]

CONTACT_PERIOD_S = 0.01
"""s between foot-contact readouts."""
_PROGRESS_CHUNK = 250  # samples between progress callbacks
_INTERVALS_PER_BLOCK = 256  # control intervals whose interpolated setpoints are made at once
_OBJ_GEOM = int(mujoco.mjtObj.mjOBJ_GEOM)


@dataclass(eq=False)
class Playback:
    """What `play` measured, raw; K = motion samples + hold samples, M contact readouts.
    `recording_of` makes the run's `Recording` of it."""

    sim_times: np.ndarray
    """(K,) s, MuJoCo's clock at each sample."""
    p_WB: np.ndarray
    """(K, 3) m, body position (exact state)."""
    R_WB: np.ndarray
    """(K, 3, 3), body rotation (exact state)."""
    R_WB_imu: np.ndarray
    """(K, 3, 3), the IMU's reading."""
    q_meas: np.ndarray
    """(K, n_legs, 3) rad."""
    torques: np.ndarray
    """(K, n_legs, 3) N m."""
    contact_index: np.ndarray
    """(M,) int, the samples with a contact readout."""
    normal_force: np.ndarray
    """(M, n_legs) N."""
    tangential_force_W: np.ndarray
    """(M, n_legs, 3) N."""
    p_WA: np.ndarray
    """(M, n_legs, 3) m, contact points (NaN off the ground)."""
    in_contact: np.ndarray
    """(M, n_legs) bool."""
    contact_normal_W: np.ndarray
    """(M, n_legs, 3), the ground's normal at the contact points (NaN off the ground)."""
    slip_velocity_W: np.ndarray
    """(M, n_legs, 3) m/s, see `slip_velocities`."""
    snapshot_index: np.ndarray
    """(S,) int, samples whose qpos was kept."""
    snapshot_qpos: np.ndarray
    """(S, nq) MuJoCo qpos at those samples, for rendering."""


def feedforward_velocity(q: np.ndarray, times: np.ndarray) -> np.ndarray:
    """(N, n_legs, 3) rad/s: central differences of `q` inside, one-sided at the ends, and zero
    at the last instant (the motion stops there; the hold commands zero velocity)."""
    qd = np.gradient(q, times, axis=0) if len(times) > 1 else np.zeros_like(q)
    qd[-1] = 0.0
    return qd


def play(sim: SimRobot, imu: Imu, q: np.ndarray, qd: np.ndarray, times: np.ndarray, n_hold: int,
         steps_per_control: int, contact_every: int, snapshot_every: int | None = None,
         on_progress: Callable[[int], None] | None = None) -> Playback:
    """Play q, qd (N, n_legs, 3) at the control instants `times` (N,) s on `sim` (already
    reset and settled), then hold q[-1] for `n_hold` control periods."""
    N, n = len(times), sim.n_legs
    K = N + n_hold
    # (the setpoints between instants are computed in float64, as `SimRobot.command` takes them)
    q, qd = np.asarray(q, dtype=np.float64), np.asarray(qd, dtype=np.float64)
    check_samples("the recording of the motion and the hold", K,
                  "shorten the motion or the hold, or lower the control rate")
    # physics steps from each control instant to the next (the last interval may be short)
    intervals = np.diff(times) / sim.timestep
    check_sim_steps("the motion and the hold", (float(intervals.sum()) + n_hold * steps_per_control) * sim.timestep,
                    sim.timestep)
    steps = np.rint(intervals).astype(int)
    contact_index = np.arange(0, K, contact_every)
    snapshot_index = np.arange(0, N, snapshot_every) if snapshot_every else np.zeros(0, dtype=int)
    M = len(contact_index)
    rec = Playback(
        sim_times=np.empty(K), p_WB=np.empty((K, 3)), R_WB=np.empty((K, 3, 3)),
        R_WB_imu=np.empty((K, 3, 3)), q_meas=np.empty((K, n, 3)), torques=np.empty((K, n, 3)),
        contact_index=contact_index, normal_force=np.empty((M, n)),
        tangential_force_W=np.empty((M, n, 3)), p_WA=np.empty((M, n, 3)),
        in_contact=np.empty((M, n), dtype=bool), contact_normal_W=np.empty((M, n, 3)),
        slip_velocity_W=np.empty((M, n, 3)),
        snapshot_index=snapshot_index, snapshot_qpos=np.empty((len(snapshot_index), sim.model.nq)),
    )
    j_contact = j_snap = done = 0
    interpolate = sim.settings.servo_setpoint == "interpolated"
    velocity6 = np.empty(6)
    rows: CommandRows | None = None
    q_rows = qd_rows = first_row = np.zeros(0)
    block_start = block_stop = 0
    t_now = sim.time  # kept apart from MuJoCo's clock, which restarts if it resets a bad state
    for k in range(K):
        # sample the state at t_k, before the command of t_k acts
        sim.check_stable("during the motion" if k < N else "during the hold", t_now)
        rec.sim_times[k] = sim.time
        rec.p_WB[k] = sim.body_position()
        rec.R_WB[k] = sim.body_rotation()
        rec.R_WB_imu[k] = imu.read(sim).R_WB
        rec.q_meas[k] = sim.joint_angles()
        rec.torques[k] = sim.joint_torques()
        if j_contact < M and contact_index[j_contact] == k:
            c = sim.foot_contacts()
            rec.normal_force[j_contact] = c.normal_force
            rec.tangential_force_W[j_contact] = c.tangential_force_W
            rec.p_WA[j_contact] = c.p_WA
            rec.in_contact[j_contact] = c.in_contact
            rec.contact_normal_W[j_contact] = c.normal_W
            rec.slip_velocity_W[j_contact] = slip_velocities(sim, c.p_WA, velocity6)
            j_contact += 1
        if j_snap < len(snapshot_index) and snapshot_index[j_snap] == k:
            rec.snapshot_qpos[j_snap] = sim.data.qpos
            j_snap += 1
        # command and advance to the next control instant
        if k < N - 1 and interpolate:
            if k >= block_stop:  # the setpoints of the next block of intervals, checked at once
                block_start, block_stop = k, min(k + _INTERVALS_PER_BLOCK, N - 1)
                q_rows, qd_rows, first_row = _interpolated_setpoints(q, qd, steps, block_start, block_stop)
                rows = sim.command_rows(q_rows, qd_rows)
            a, b = int(first_row[k - block_start]), int(first_row[k - block_start + 1])
            if rows is None:  # a setpoint not finite: this interval's steps one by one, refused where it is
                sim.step_commands(q_rows[a:b], qd_rows[a:b])
            else:
                sim.step_rows(rows, a, b)
            t_now += int(steps[k]) * sim.timestep
        elif k < K - 1:
            if k < N:
                sim.command(q[k], qd[k])
            n_steps = int(steps[k]) if k < N - 1 else steps_per_control
            sim.step(n_steps)
            t_now += n_steps * sim.timestep
        done += 1
        if on_progress is not None and done >= _PROGRESS_CHUNK:
            on_progress(done)
            done = 0
    if on_progress is not None and done:
        on_progress(done)
    # MuJoCo checks a state at the start of the next step: the last one is checked here
    if not (np.isfinite(rec.p_WB).all() and np.isfinite(rec.R_WB).all() and np.isfinite(rec.q_meas).all()):
        raise UnstableSimulationError(f"robot {sim.spec.name!r}: the simulation's state is not finite by "
                                      f"t = {t_now:.4f} s", time_s=t_now)
    return rec


def recording_of(kind: str, correction: str, played: Playback, times: np.ndarray,
                 plan_positions: np.ndarray, plan_euler: np.ndarray, q: np.ndarray, qd: np.ndarray,
                 t0: float, settle: Any, warnings: dict[str, int], wall_time_s: float,
                 R_WB_imu: np.ndarray | None = None, plan_stance: np.ndarray | None = None,
                 mjcf: str | None = None) -> Recording:
    """The run's `Recording` of `played`: `times` (K,) s from the start of the motion; the plan
    (plan_positions (N, 3) m, plan_euler (N, 3) rad, plan_stance (N, n_legs) bool) and the
    commands q (N, n_legs, 3) rad, qd rad/s of the N motion instants, held at their last row
    over the hold (zero velocity); `t0` s, the simulator's clock at the end of settling;
    `R_WB_imu` (K, 3, 3) the sensor's reading when it was measured after the play (default the
    one `play` read)."""
    N = len(q)
    n_hold = len(times) - N
    last = lambda a: np.concatenate([a, np.repeat(a[-1:], n_hold, axis=0)])  # noqa: E731
    R_imu = played.R_WB_imu if R_WB_imu is None else R_WB_imu
    return Recording(
        kind=kind, correction=correction, times=times, n_motion=N, plan_euler=last(plan_euler),
        euler=_core.matrices_to_euler(R_imu, "paper"), plan_positions=last(plan_positions),
        plan_stance=None if plan_stance is None else last(plan_stance),
        q_cmd=last(q), qd_cmd=np.concatenate([qd, np.zeros((n_hold, *qd.shape[1:]))]),
        sim_times=played.sim_times - t0, p_WB=played.p_WB, R_WB=played.R_WB, R_WB_imu=R_imu,
        euler_true=_core.matrices_to_euler(played.R_WB, "paper"), q_meas=played.q_meas,
        torques=played.torques, contact_index=played.contact_index,
        normal_force=played.normal_force, tangential_force_W=played.tangential_force_W,
        p_WA=played.p_WA, in_contact=played.in_contact, contact_normal_W=played.contact_normal_W,
        slip_velocity_W=played.slip_velocity_W,
        snapshot_index=played.snapshot_index, snapshot_qpos=played.snapshot_qpos, settle=settle,
        warnings=warnings, mjcf=mjcf, wall_time_s=wall_time_s)


def _interpolated_setpoints(q: np.ndarray, qd: np.ndarray, steps: np.ndarray, start: int,
                            stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The servo setpoints (angles and feed-forward velocities) of the physics steps of control
    intervals start to stop - 1 (interval k from instant k to k + 1, `steps[k]` steps),
    interpolated linearly between the two commands and taken at the middle of each physics
    step (the step's mean setpoint): at step j of n the fraction f = (j + 0.5) / n of the way,
    q_k + f (q_k+1 - q_k). Returns (q_rows, qd_rows, first_row): one row per physics step, and
    the row of each interval's first step, after the last the number of rows."""
    counts = np.maximum(steps[start:stop], 0)  # (a negative count steps nothing, as range does)
    first_row = np.concatenate([[0], np.cumsum(counts)])
    k = np.repeat(np.arange(start, stop), counts)
    j = np.arange(first_row[-1]) - np.repeat(first_row[:-1], counts)
    f = ((j + 0.5) / np.repeat(counts, counts))[:, None, None]
    q0, qd0 = q[k], qd[k]
    return q0 + f * (q[k + 1] - q0), qd0 + f * (qd[k + 1] - qd0), first_row


def slip_velocities(sim: SimRobot, p_WA: np.ndarray, buffer: np.ndarray) -> np.ndarray:
    """(n_legs, 3) m/s: tangential velocity of each foot's material point at its contact
    point (flat ground, normal +z), from MuJoCo's velocities; NaN off the ground. `buffer`:
    (6,) scratch."""
    out = np.full((sim.n_legs, 3), np.nan)
    m, d = sim.model, sim.data
    contacts = p_WA.tolist()
    for leg, geom in enumerate(sim.foot_geom_ids.tolist()):
        ax, ay, az = contacts[leg]
        if not (math.isfinite(ax) and math.isfinite(ay) and math.isfinite(az)):
            continue
        # [angular, linear] velocity of the geom at its centre, world orientation
        mujoco.mj_objectVelocity(m, d, _OBJ_GEOM, geom, buffer, 0)
        wx, wy, wz, vx, vy, _ = buffer.tolist()
        cx, cy, cz = d.geom_xpos[geom].tolist()
        rx, ry, rz = ax - cx, ay - cy, az - cz
        # v_A = v_C + w x (A - C), its part along the ground
        out[leg] = (vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, 0.0)
    return out
