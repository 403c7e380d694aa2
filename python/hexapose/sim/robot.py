"""The simulated robot: a MuJoCo model of a robot file, driven by joint angles.

`SimRobot` knows no kinematics of its own: the joint angles it is given come
from the core (`hexapose._core`), and everything it reports is read from MuJoCo.

Timing of readouts. `step` calls `mj_step`, which evaluates forces at the state
it starts from and then integrates. Hence:
- state readouts (`body_position`, `body_rotation`, `body_quat_wxyz`,
  `body_angular_velocity`, `joint_angles`, `joint_velocities`) are read from
  qpos/qvel and are exact at `time`;
- force readouts (`joint_torques`, `foot_contacts`) are forces of the last step:
  with the semi-implicit integrators, evaluated at the state it started from (one
  timestep earlier); with RK4 (the default), at its last stage, a state close to
  the step's end. Either way within one step of `time`, what a force sensor
  sampling at the physics rate sees.
The model's `framequat` and `gyro` sensors hold the same values as the state
readouts once MuJoCo's forward pass is run on the current state (tested); the
state readouts avoid paying for that pass after every step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from ..errors import HexaposeError
from ..export.urdf import urdf_joint_names
from ..limits import check_sim_steps
from ..robot_file import RobotSpec
from .mjcf import (BASE_BODY, BASE_JOINT, GROUND_GEOM, LIMB_HIT_SUFFIX, SimSettings, foot_geom_names,
                   robot_to_mjcf)
from .servo import HardwareServo

__all__ = ["SimRobot", "CommandRows", "FootContacts", "SettleReport", "SimWarningError", "UnstableSimulationError"]


class SimWarningError(RuntimeError):
    """MuJoCo raised a warning (bad qacc, contact buffer full, ...) while stepping."""


class UnstableSimulationError(HexaposeError):
    """The simulated state went non-finite or out of MuJoCo's bounds (MuJoCo then resets it
    silently, so every later number would be garbage). The message names the time and a
    likely cause. Attribute: time_s (simulated time)."""

    time_s: float


# MuJoCo's warnings that mean the state itself is bad. Every mj_step checks qpos, qvel and qacc
# (NaN, inf or beyond 1e10) and ctrl, and on a bad one resets the state to the model's defaults
# and counts the warning: so the counters are the whole test, and nothing measured after one
# is the robot's motion. The four are adjacent in mjtWarning: one slice of the counters.
_UNSTABLE_WARNINGS = sorted(int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                                              mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADCTRL))
assert _UNSTABLE_WARNINGS == list(range(_UNSTABLE_WARNINGS[0], _UNSTABLE_WARNINGS[-1] + 1))
_UNSTABLE_SLICE = slice(_UNSTABLE_WARNINGS[0], _UNSTABLE_WARNINGS[-1] + 1)
_last_mujoco_warning = [""]


def _keep_mujoco_warning(message: str) -> None:
    _last_mujoco_warning[0] = message


# MuJoCo's own handler prints each warning and appends it to MUJOCO_LOG.TXT in the working
# directory; hexapose counts them (`SimRobot.warnings`), reports them (report.md, and
# `check_stable`'s one-line error quotes the last), so keep the text here instead. A handler
# the user installed stays.
if mujoco.get_mju_user_warning() is None:
    mujoco.set_mju_user_warning(_keep_mujoco_warning)


@dataclass(frozen=True, eq=False)
class FootContacts:
    """Contact of each foot with the ground during the last physics step.

    A foot may touch at several points (a cylinder lying on the ground touches
    along a line, MuJoCo gives two points); they are summed, and the contact
    point is their centre of pressure.
    """

    normal_force: np.ndarray
    """(n_legs,) N, along the ground normal, >= 0; 0 when not in contact."""
    tangential_force_W: np.ndarray
    """(n_legs, 3) N, world frame W: friction force on the foot, orthogonal to the normal."""
    p_WA: np.ndarray
    """(n_legs, 3) m, world frame W: contact point A (centre of pressure); NaN when not in
    contact."""
    in_contact: np.ndarray
    """(n_legs,) bool: the foot had at least one contact with the ground."""
    normal_W: np.ndarray
    """(n_legs, 3) world frame W: the ground's unit normal at A, out of the ground (the
    normal-force-weighted mean of the foot's contacts'; +z on flat ground); NaN where `p_WA` is.
    The foot's whole force is `normal_force` * this + `tangential_force_W`."""


@dataclass(frozen=True, eq=False)
class CommandRows:
    """Servo commands of consecutive physics steps, checked (`SimRobot.command_rows`)."""

    q_des: np.ndarray
    """(n_steps, 3 n_legs) rad, joint i of leg l at column 3 l + i."""
    qd_des: np.ndarray
    """(n_steps, 3 n_legs) rad/s."""
    ctrl: np.ndarray | None
    """(n_steps, 3 n_legs) the ideal servo's ctrl of each step; None with the hardware-like
    servo, which sets ctrl from the state at every step."""


@dataclass(frozen=True)
class SettleReport:
    """What `SimRobot.settle` measured."""

    duration: float
    """s, simulated."""
    still_after: float | None
    """s from the start of settling after which the body stayed still until the end;
    None if it was not still at the end."""
    linear_speed: float
    """m/s, residual |v| of the COG at the end."""
    angular_speed: float
    """rad/s, residual |omega| of the body at the end."""


class SimRobot:
    """A robot file in MuJoCo on the ground of `sim.ground` (flat by default), with position
    servos on every joint.

    Joint arrays are (n_legs, 3) in robot-file leg order, columns coxa, femur,
    tibia, in rad (rad/s, N m). Actuator i drives joint i.
    """

    def __init__(self, spec: RobotSpec, sim: SimSettings | None = None) -> None:
        self.spec = spec
        self.settings = SimSettings() if sim is None else sim
        self.mjcf = robot_to_mjcf(spec, self.settings)
        """The MJCF text the model was built from."""
        self.model = mujoco.MjModel.from_xml_string(self.mjcf)
        self.data = mujoco.MjData(self.model)
        self.n_legs = spec.n_legs

        m = self.model
        names = urdf_joint_names(spec)
        joint_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in names]
        self._qpos_adr = np.array([m.jnt_qposadr[j] for j in joint_ids])
        self._dof_adr = np.array([m.jnt_dofadr[j] for j in joint_ids])
        actuator_ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in names]
        if actuator_ids != list(range(len(names))):
            raise AssertionError(f"actuators {actuator_ids} are not in joint order")
        base_joint = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, BASE_JOINT)
        self._base_qpos = int(m.jnt_qposadr[base_joint])
        self._base_dof = int(m.jnt_dofadr[base_joint])
        self._base_body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, BASE_BODY)
        self.foot_geom_ids = np.array(
            [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in foot_geom_names(spec)])
        """(n_legs,) int: the foot geoms, in leg order."""
        self._leg_of_geom = {int(g): i for i, g in enumerate(self.foot_geom_ids)}
        self.ground_geom_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, GROUND_GEOM)
        """The flat ground's geom; `ground_geom_ids` holds it and the ramp's and step's."""
        self.ground_geom_ids = frozenset(
            [self.ground_geom_id] + [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, g["name"])
                                     for g in self.settings.ground.geoms()])
        # the ramp's and the step's geoms, and the legs' and body's collision geoms against them
        self.terrain_geom_ids = np.array(sorted(g for g in self.ground_geom_ids if g != self.ground_geom_id),
                                         dtype=np.int64)
        self.limb_geom_ids = np.array([g for g in range(m.ngeom)
                                       if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "")
                                       .endswith(LIMB_HIT_SUFFIX)], dtype=np.int64)
        self._elliptic = int(m.opt.cone) == int(mujoco.mjtCone.mjCONE_ELLIPTIC)
        # ctrl = q_d + (kd / kp) qd_d gives the velocity feed-forward (mjcf module doc)
        self._feedforward_gain = spec.servo.damping / spec.servo.kp
        # views of MjData's arrays (they stay valid: MjData is reset in place), read at every
        # step or control instant without a lookup or a copy
        self._warning_counts = self.data.warning.number
        self._unstable_counts = self._warning_counts[_UNSTABLE_SLICE]
        d = self.data
        self._ctrl = d.ctrl
        self._qpos_base = d.qpos[self._base_qpos:self._base_qpos + 3]
        self._quat_base = d.qpos[self._base_qpos + 3:self._base_qpos + 7]
        self._qvel_base = d.qvel[self._base_dof:self._base_dof + 3]
        self._omega_base = d.qvel[self._base_dof + 3:self._base_dof + 6]
        # the joints' qpos and qvel as slices where they are consecutive (they are, in the
        # MJCF's order): a view instead of a gather
        self._qpos_joints = _as_slice(self._qpos_adr)
        self._qvel_joints = _as_slice(self._dof_adr)
        # the model's options are fixed once it is built (from `settings`)
        self._timestep = float(m.opt.timestep)
        self._joint_shape = (self.n_legs, 3)
        # counts the calls that change the state (reset and the steps): with MuJoCo's clock,
        # which physics step the cached foot contacts are of
        self._state_serial = 0
        self._contacts: tuple[tuple[int, float], FootContacts] | None = None
        # the hardware-like servo (sim/servo.py) when the settings ask for it: it sets ctrl
        # from the state at every physics step
        self._servo = HardwareServo(self.settings, spec.servo, 3 * self.n_legs) \
            if self.settings.hardware_servo else None
        self.total_mass = float(np.sum(m.body_mass))
        """kg, the whole robot."""

    # --- state -------------------------------------------------------------

    def reset(self, q: np.ndarray, p_WB: np.ndarray, R_WB: np.ndarray) -> None:
        """Put the body at pose (R_WB, p_WB) with joints at q, at rest, servos holding q.

        q: (n_legs, 3) rad; p_WB: (3,) m, COG in W; R_WB: (3, 3) body rotation in W.
        Time and warnings restart from zero.
        """
        q = self._joint_array(q, "q")
        R_WB = np.asarray(R_WB, dtype=np.float64)
        if R_WB.shape != (3, 3) or not np.allclose(R_WB @ R_WB.T, np.eye(3), atol=1e-9) \
                or np.linalg.det(R_WB) <= 0:
            raise ValueError(f"R_WB must be a (3, 3) rotation matrix, got {R_WB!r}")
        p_WB = np.asarray(p_WB, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(p_WB)):
            raise ValueError(f"p_WB must be finite, got {p_WB!r}")
        self._state_serial += 1
        mujoco.mj_resetData(self.model, self.data)
        quat_wxyz = np.empty(4)
        mujoco.mju_mat2Quat(quat_wxyz, R_WB.reshape(9))
        self.data.qpos[self._base_qpos:self._base_qpos + 3] = p_WB
        self.data.qpos[self._base_qpos + 3:self._base_qpos + 7] = quat_wxyz
        self.data.qpos[self._qpos_adr] = q.reshape(-1)
        if self._servo is not None:
            self._servo.reset(q.reshape(-1))
        self.command(q)
        mujoco.mj_forward(self.model, self.data)

    def command(self, q_des: np.ndarray, qd_des: np.ndarray | None = None) -> None:
        """Servo targets: angles q_des (n_legs, 3) rad, velocities qd_des (n_legs, 3) rad/s
        (zero when None). Held until the next command."""
        q_des = self._joint_array(q_des, "q_des").reshape(-1)
        if self._servo is not None:
            qd = np.zeros_like(q_des) if qd_des is None else self._joint_array(qd_des, "qd_des").reshape(-1)
            self._servo.set_setpoint(q_des, qd)
            return
        if qd_des is None:
            self._ctrl[:] = q_des
        else:
            qd = self._joint_array(qd_des, "qd_des").reshape(-1)
            self._ctrl[:] = q_des + self._feedforward_gain * qd

    def step(self, n: int = 1) -> None:
        """Advance n physics steps of `settings.timestep`."""
        m, d = self.model, self.data
        servo = self._servo
        mj_step = mujoco.mj_step
        self._state_serial += 1
        if servo is None:
            for _ in range(n):
                mj_step(m, d)
            return
        for _ in range(n):
            d.ctrl[:] = servo.ctrl(d.qpos[self._qpos_joints], d.qvel[self._qvel_joints])
            mj_step(m, d)

    def step_commands(self, q_des: np.ndarray, qd_des: np.ndarray) -> None:
        """One physics step per row: `command(q_des[j], qd_des[j])` then `step(1)`, for q_des,
        qd_des (n_steps, n_legs, 3) rad, rad/s; the same numbers as that loop, to the bit
        (tested), the commands checked once (`command_rows`). Rows that are not all finite go
        through that loop, which steps up to the first bad row and refuses it as `command`
        does."""
        rows = self.command_rows(q_des, qd_des)
        if rows is None:
            for j in range(len(q_des)):
                self.command(q_des[j], qd_des[j])
                self.step(1)
            return
        self.step_rows(rows, 0, len(rows.q_des))

    def command_rows(self, q_des: np.ndarray, qd_des: np.ndarray) -> CommandRows | None:
        """The servo commands of consecutive physics steps, q_des, qd_des (n_steps, n_legs, 3)
        rad, rad/s, checked as `command` checks each and made ready for `step_rows` (the ideal
        servo's ctrl, q_des + (kd / kp) qd_des, computed for all rows at once); None when a
        shape is wrong or a value not finite (`command` says which)."""
        q_des = np.asarray(q_des, dtype=np.float64)
        qd_des = np.asarray(qd_des, dtype=np.float64)
        n_steps = len(q_des)
        shape = (n_steps, *self._joint_shape)
        if q_des.shape != shape or qd_des.shape != shape \
                or not (np.isfinite(q_des).all() and np.isfinite(qd_des).all()):
            return None
        q_flat, qd_flat = q_des.reshape(n_steps, -1), qd_des.reshape(n_steps, -1)
        ctrl = None if self._servo is not None else q_flat + self._feedforward_gain * qd_flat
        return CommandRows(q_des=q_flat, qd_des=qd_flat, ctrl=ctrl)

    def step_rows(self, rows: CommandRows, start: int, stop: int) -> None:
        """One physics step for each of the rows start to stop - 1 of `rows` (`command_rows`),
        its command acting through the step: as `command` of the row then `step(1)`."""
        m, d = self.model, self.data
        mj_step = mujoco.mj_step
        servo = self._servo
        self._state_serial += 1
        if servo is None:
            ctrl = self._ctrl
            for row in rows.ctrl[start:stop]:
                ctrl[:] = row
                mj_step(m, d)
            return
        for j in range(start, stop):
            servo.set_setpoint(rows.q_des[j], rows.qd_des[j])
            d.ctrl[:] = servo.ctrl(d.qpos[self._qpos_joints], d.qvel[self._qvel_joints])
            mj_step(m, d)

    def settle(self, seconds: float, speed_tol: float = 1e-3, angular_tol: float = 1e-2,
               check_every: int = 10) -> SettleReport:
        """Step `seconds` with the servos holding their commands; report when the body
        became still (|v| < speed_tol m/s and |omega| < angular_tol rad/s from then on,
        sampled every `check_every` steps) and the residual speeds."""
        n_steps = check_sim_steps("settling", seconds, self.timestep)
        t0 = self.time
        still_since: float | None = None
        done = 0
        while done < n_steps:
            k = min(check_every, n_steps - done)
            self.step(k)
            done += k
            self.check_stable("while settling", t0 + done * self.timestep)
            v, w = self._body_speeds()
            if v < speed_tol and w < angular_tol:
                if still_since is None:
                    still_since = self.time - t0
            else:
                still_since = None
        v, w = self._body_speeds()
        return SettleReport(duration=self.time - t0, still_after=still_since,
                            linear_speed=v, angular_speed=w)

    # --- readouts ----------------------------------------------------------

    @property
    def time(self) -> float:
        """s, simulated time."""
        return float(self.data.time)

    @property
    def timestep(self) -> float:
        """s, physics step."""
        return self._timestep

    def body_position(self) -> np.ndarray:
        """(3,) m, world frame W: the COG, p_WB."""
        return self._qpos_base.copy()

    def body_quat_wxyz(self) -> np.ndarray:
        """(4,) R_WB as a unit quaternion in MuJoCo's order (w, x, y, z)."""
        q = self._quat_base
        return q / math.sqrt(q.dot(q))  # np.linalg.norm's own sum, without its checks

    def body_rotation(self) -> np.ndarray:
        """(3, 3) R_WB: columns are the body axes in W."""
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, self.body_quat_wxyz())
        return R.reshape(3, 3)

    def body_velocity(self) -> np.ndarray:
        """(3,) m/s, world frame W: velocity of the COG."""
        return self._qvel_base.copy()

    def body_angular_velocity(self) -> np.ndarray:
        """(3,) rad/s, body frame B: angular velocity of B (MuJoCo's free joint keeps it
        in the body frame)."""
        return self._omega_base.copy()

    def joint_angles(self) -> np.ndarray:
        """(n_legs, 3) rad."""
        return self.data.qpos[self._qpos_joints].reshape(self._joint_shape).copy()

    def joint_velocities(self) -> np.ndarray:
        """(n_legs, 3) rad/s."""
        return self.data.qvel[self._qvel_joints].reshape(self._joint_shape).copy()

    def joint_torques(self) -> np.ndarray:
        """(n_legs, 3) N m: servo torques of the last step (actuator i is joint i, gear 1)."""
        return self.data.actuator_force.reshape(self.n_legs, 3).copy()

    def foot_contacts(self) -> FootContacts:
        """Per-foot ground contact forces and points of the last step. Read once per physics
        step (the body's feet, the drive's recorder and the contact signal ask after the
        same one), each call given its own arrays. The step is known by the calls that take
        one (`reset`, `step`, `step_rows`) and MuJoCo's clock: a state changed directly in
        `data` and recomputed without a step (mj_forward) is not seen."""
        key = (self._state_serial, float(self.data.time))
        if self._contacts is None or self._contacts[0] != key:
            self._contacts = (key, self._read_foot_contacts())
        c = self._contacts[1]
        return FootContacts(normal_force=c.normal_force.copy(), tangential_force_W=c.tangential_force_W.copy(),
                            p_WA=c.p_WA.copy(), in_contact=c.in_contact.copy(), normal_W=c.normal_W.copy())

    def _read_foot_contacts(self) -> FootContacts:
        m, d = self.model, self.data
        n = self.n_legs
        # per foot, summed over its contacts: the friction force, the normal force, the normal
        # force x point (for the centre of pressure), the normal force x normal (for the mean
        # normal)
        tangential = [[0.0, 0.0, 0.0] for _ in range(n)]
        normal = [0.0] * n
        moment_W = [[0.0, 0.0, 0.0] for _ in range(n)]
        normal_sum_W = [[0.0, 0.0, 0.0] for _ in range(n)]
        touching = [False] * n
        ncon = d.ncon
        if ncon:
            # the contact list read once, as Python floats: a few contacts' 3-vectors cost far
            # less in floats than in numpy's small arrays (or d.contact[c]'s objects), and the
            # sums are the ones numpy's matrix products make of them, term by term in order
            contact = d.contact
            pairs = contact.geom.tolist()
            frames = contact.frame.tolist()
            points = contact.pos.tolist()
            leg_of_geom = self._leg_of_geom
            ground = self.ground_geom_ids
            f_contact = np.zeros(6)
            contact_force = mujoco.mj_contactForce
            for c in range(ncon):
                g1, g2 = pairs[c]
                if g2 in ground and g1 in leg_of_geom:
                    leg, sign = leg_of_geom[g1], -1.0
                elif g1 in ground and g2 in leg_of_geom:
                    leg, sign = leg_of_geom[g2], 1.0
                else:
                    continue
                # contact frame rows: normal (from geom1 to geom2), then two tangents; the
                # force is the one on geom2, so flip it when the foot is geom1
                contact_force(m, d, c, f_contact)
                f0, f1, f2 = f_contact.tolist()[:3]
                r = frames[c]
                fx = sign * (r[0] * f0 + r[3] * f1 + r[6] * f2)  # frame^T f, in W
                fy = sign * (r[1] * f0 + r[4] * f1 + r[7] * f2)
                fz = sign * (r[2] * f0 + r[5] * f1 + r[8] * f2)
                nx, ny, nz = sign * r[0], sign * r[1], sign * r[2]  # the normal, out of the ground
                f_n = fx * nx + fy * ny + fz * nz
                t, mo, ns, p = tangential[leg], moment_W[leg], normal_sum_W[leg], points[c]
                t[0] += fx - f_n * nx
                t[1] += fy - f_n * ny
                t[2] += fz - f_n * nz
                normal[leg] += f_n
                mo[0] += f_n * p[0]
                mo[1] += f_n * p[1]
                mo[2] += f_n * p[2]
                ns[0] += f_n * nx
                ns[1] += f_n * ny
                ns[2] += f_n * nz
                touching[leg] = True
        nan = math.nan
        on = [touching[i] and normal[i] > 0.0 for i in range(n)]
        p_WA = np.array([[mo[0] / f, mo[1] / f, mo[2] / f] if loaded else [nan, nan, nan]
                         for mo, f, loaded in zip(moment_W, normal, on)])
        normal_W = np.full((n, 3), nan)
        if any(on):
            loaded = np.array(on)
            sums = np.array(normal_sum_W)[loaded]
            normal_W[loaded] = sums / np.linalg.norm(sums, axis=1, keepdims=True)
        return FootContacts(normal_force=np.array(normal), tangential_force_W=np.array(tangential), p_WA=p_WA,
                            in_contact=np.array(touching), normal_W=normal_W)

    def limb_terrain_penetration(self, distmax: float = 0.05) -> tuple[float, str]:
        """The deepest a leg link or the body is inside the ramp or the step now: (depth m,
        >= 0, 0 when none is inside; the geom's name), from MuJoCo's distance query between
        each limb collision geom and each terrain geom (`mjcf` module doc: the geoms exist on
        terrain whether or not they collide, so this measures the model that lets legs pass
        through as well as the one that does not)."""
        m, d = self.model, self.data
        deepest, which = 0.0, ""
        if self.settings.limb_collision == "terrain":
            # they collide: MuJoCo's own contacts have the depth (no query needed)
            limbs, terrain = set(self.limb_geom_ids.tolist()), set(self.terrain_geom_ids.tolist())
            pairs, dists = d.contact.geom, d.contact.dist
            for c in range(d.ncon):
                g1, g2 = int(pairs[c, 0]), int(pairs[c, 1])
                g = g1 if g1 in limbs and g2 in terrain else g2 if g2 in limbs and g1 in terrain else None
                if g is not None and -float(dists[c]) > deepest:
                    deepest, which = -float(dists[c]), mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or str(g)
            return deepest, which
        for g in self.limb_geom_ids.tolist():
            for t in self.terrain_geom_ids.tolist():
                dist = mujoco.mj_geomDistance(m, d, g, t, distmax, None)
                if -dist > deepest:
                    deepest, which = -dist, mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or str(g)
        return float(deepest), which

    def foot_friction_use(self) -> np.ndarray:
        """(n_legs,) the share of the friction cone each foot's contacts use in the last step:
        the largest over a foot's contacts of |f_t| / (mu f_n) (elliptic cone) or
        (|f_t1| + |f_t2|) / (mu f_n) (MuJoCo's default pyramidal cone, whose faces are those);
        1 is at the cone (the foot slides or is about to), 0 off the ground."""
        m, d = self.model, self.data
        use = np.zeros(self.n_legs)
        f = np.zeros(6)
        geom_pairs = d.contact.geom
        mus = d.contact.friction
        ground, leg_of_geom = self.ground_geom_ids, self._leg_of_geom
        for c in range(d.ncon):
            g1, g2 = int(geom_pairs[c, 0]), int(geom_pairs[c, 1])
            leg = leg_of_geom.get(g1) if g2 in ground else leg_of_geom.get(g2) if g1 in ground else None
            if leg is None:
                continue
            mujoco.mj_contactForce(m, d, c, f)
            mu = float(mus[c, 0])
            if f[0] <= 0.0 or mu <= 0.0:
                continue
            t = math.hypot(f[1], f[2]) if self._elliptic else abs(f[1]) + abs(f[2])
            use[leg] = max(use[leg], t / (mu * f[0]))
        return use

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings raised since `reset`: {name: count}, only the non-zero ones."""
        out = {}
        for w in range(int(mujoco.mjtWarning.mjNWARNING)):
            count = int(self.data.warning[w].number)
            if count:
                out[mujoco.mjtWarning(w).name] = count
        return out

    def raise_on_warnings(self) -> None:
        """Raise `SimWarningError` naming every MuJoCo warning raised since `reset`."""
        found = self.warnings()
        if found:
            listed = ", ".join(f"{k} x{v}" for k, v in found.items())
            raise SimWarningError(f"robot {self.spec.name!r} at t = {self.time:.4f} s: "
                                  f"MuJoCo warnings: {listed}")

    def check_stable(self, when: str = "", time: float | None = None) -> None:
        """Raise `UnstableSimulationError` if the state went bad since `reset`: MuJoCo found a
        bad (non-finite or huge) qpos, qvel, qacc or ctrl, and reset the state. `when` says
        what was being simulated and `time` (s) when, for the message: MuJoCo restarts its
        clock when it resets a bad state, so `time` defaults to a clock that may have
        restarted. Costs about 2 us (one look at MuJoCo's warning counters)."""
        if not self._unstable_counts.any():
            return
        bad = [mujoco.mjtWarning(w).name.removeprefix("mjWARN_") for w in _UNSTABLE_WARNINGS
               if self._warning_counts[w]]
        t = self.time if time is None else time
        what = f"MuJoCo: {_last_mujoco_warning[0].strip() or ', '.join(bad)}"
        raise UnstableSimulationError(
            f"robot {self.spec.name!r}: the simulation went unstable {when + ' ' if when else ''}by "
            f"t = {t:.4f} s ({what}); likely cause: {self._likely_instability_cause()}", time_s=t)

    def _likely_instability_cause(self) -> str:
        servo, dt = self.spec.servo, self.timestep
        # a position servo on a joint of inertia J (at least the armature) oscillates with
        # period 2 pi sqrt(J / kp); an explicit stiffness needs several steps per period
        if servo.armature > 0.0:
            period = 2.0 * np.pi * np.sqrt(servo.armature / servo.kp)
            if period < 10.0 * dt:
                return (f"servo.kp {servo.kp:g} N m/rad on joints of {servo.armature:g} kg m^2 (the armature) "
                        f"oscillates with a period of {period * 1e3:.3g} ms, too short for the "
                        f"{dt * 1e3:g} ms timestep; lower servo.kp, raise servo.armature or shorten [sim] "
                        f"timestep below {period / 10:.2g} s")
        else:
            return (f"servo.armature 0 leaves the light links alone against servo.kp {servo.kp:g} N m/rad; "
                    "give the joints an armature (e.g. 0.005 kg m^2) or shorten [sim] timestep")
        masses = self.model.body_mass[1:]
        ratio = float(masses.max() / masses.min())
        if ratio > 1e4:
            return (f"the masses span {masses.min():g} to {masses.max():g} kg (a ratio of {ratio:.3g}), "
                    "which makes the model stiff; bring them closer or shorten [sim] timestep")
        return (f"the model is too stiff for the {dt:g} s timestep (servos kp {servo.kp:g} N m/rad, damping "
                f"{servo.damping:g} N m s/rad); shorten [sim] timestep or soften the servos")

    # --- helpers -----------------------------------------------------------

    def _body_speeds(self) -> tuple[float, float]:
        return (float(np.linalg.norm(self.body_velocity())),
                float(np.linalg.norm(self.body_angular_velocity())))

    def _joint_array(self, a: np.ndarray, name: str) -> np.ndarray:
        a = np.asarray(a, dtype=np.float64)
        if a.shape != self._joint_shape:
            raise ValueError(f"{name} must have shape ({self.n_legs}, 3), got {a.shape}")
        if not np.isfinite(a).all():
            raise ValueError(f"{name} must be finite, got {a!r}")
        return a


def _as_slice(index: np.ndarray) -> slice | np.ndarray:
    """`index` as the slice it is when it counts up by one, else itself: the same elements
    (a slice reads a view, an index array copies)."""
    if len(index) and np.array_equal(index, np.arange(index[0], index[0] + len(index))):
        return slice(int(index[0]), int(index[0]) + len(index))
    return index
