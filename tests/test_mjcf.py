"""MJCF generation: loads and steps without warnings, joint/actuator order, and
MuJoCo's kinematics and inertia of it equal Pinocchio's of the (independently
tested) URDF export of the same robot file."""

from __future__ import annotations

import pathlib

import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pinocchio
import pytest

from hexapose.export import robot_to_urdf, urdf_joint_names, urdf_leg_prefix
from hexapose.robot_file import RobotSpec, load_robot_file, parse_robot_toml
from hexapose.robots import packaged_robot_names, packaged_robot_path
from hexapose.sim.mjcf import (GROUND_GEOM, POINT_FOOT_RADIUS, SimSettings, foot_geom_names,
                               foot_tip_site_names, robot_to_mjcf)

# The stance of the paper robot, hand-derived in tests/test_sim_robot.py
# (`paper_stance_q`), rounded: every leg at (0, -9.43, -95.66) deg. Rounding
# leaves the feet a fraction of a millimetre off their footholds, which a
# standing test tolerates.
STANCE_DEG = (0.0, -9.43, -95.66)

# the same odd robot as the URDF tests (tests/data/odd-robot.toml)
ODD_ROBOT = (pathlib.Path(__file__).parent / "data" / "odd-robot.toml").read_text()

PACKAGED = {n: load_robot_file(packaged_robot_path(n)) for n in packaged_robot_names()}
ALL_SPECS = list(PACKAGED.values()) + [
    parse_robot_toml(ODD_ROBOT, source="odd"),
    parse_robot_toml(ODD_ROBOT.replace('shape = "cylinder"', 'shape = "sphere"'), "odd-sphere"),
    parse_robot_toml(ODD_ROBOT.replace('shape = "cylinder"\nradius = 0.015', 'shape = "point"'),
                     "odd-point"),
]
ALL_IDS = [f"{s.name}-{s.foot.shape}" for s in ALL_SPECS]


def _mj(spec: RobotSpec, sim: SimSettings | None = None):
    model = mujoco.MjModel.from_xml_string(robot_to_mjcf(spec, sim))
    return model, mujoco.MjData(model)


def _leg_qpos_adr(model, spec) -> np.ndarray:
    return np.array([model.jnt_qposadr[model.joint(n).id] for n in urdf_joint_names(spec)])


def _warnings(data) -> dict[str, int]:
    return {mujoco.mjtWarning(w).name: int(data.warning[w].number)
            for w in range(int(mujoco.mjtWarning.mjNWARNING)) if data.warning[w].number}


@pytest.mark.parametrize("name", sorted(PACKAGED))
def test_packaged_robot_stands_one_second_on_held_servos_without_any_mujoco_warning(name):
    spec = PACKAGED[name]
    model, data = _mj(spec)
    q = np.tile(np.radians(STANCE_DEG), spec.n_legs)
    data.qpos[_leg_qpos_adr(model, spec)] = q
    data.ctrl[:] = q
    n_steps = int(round(1.0 / model.opt.timestep))
    for _ in range(n_steps):
        mujoco.mj_step(model, data)
    assert _warnings(data) == {}
    assert np.all(np.isfinite(data.qpos))
    # it stood: the body is still at about the stance height, level
    assert abs(data.qpos[2] - spec.stance.body_position[2]) < 0.005
    assert np.linalg.norm(data.qvel[:6]) < 1e-3


@pytest.mark.parametrize("spec", ALL_SPECS, ids=ALL_IDS)
def test_joints_and_actuators_follow_the_robot_file_order(spec):
    model, _ = _mj(spec)
    names = urdf_joint_names(spec)
    # joint 0 is the body's free joint, then legs in file order x coxa, femur, tibia
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert [model.joint(i).name for i in range(1, model.njnt)] == names
    assert list(_leg_qpos_adr(model, spec)) == list(range(7, 7 + len(names)))
    # actuator i drives joint i (the joint with the same name), gear 1
    assert model.nu == len(names)
    for i, name in enumerate(names):
        assert model.actuator(i).name == name
        assert model.actuator_trntype[i] == mujoco.mjtTrn.mjTRN_JOINT
        assert model.actuator_trnid[i, 0] == model.joint(name).id
        assert model.actuator_gear[i, 0] == 1.0


@pytest.mark.parametrize("spec", ALL_SPECS, ids=ALL_IDS)
def test_servos_limits_and_armature_come_from_the_robot_file(spec):
    model, _ = _mj(spec)
    servo = spec.servo
    for leg in spec.legs:
        for k, joint in enumerate(("coxa", "femur", "tibia")):
            name = f"{urdf_leg_prefix(leg.name)}_{joint}"
            j, a = model.joint(name), model.actuator(name)
            assert model.jnt_limited[j.id] == 1
            np.testing.assert_array_equal(model.jnt_range[j.id], leg.limits[k])
            assert model.dof_armature[j.dofadr[0]] == servo.armature
            assert model.dof_damping[j.dofadr[0]] == 0.0  # the servo's kv holds the damping
            # position actuator: force = kp ctrl - kp q - kv qdot
            assert model.actuator_gainprm[a.id, 0] == servo.kp
            np.testing.assert_array_equal(model.actuator_biasprm[a.id, :3],
                                          [0.0, -servo.kp, -servo.damping])
            assert model.actuator_forcelimited[a.id] == 1
            np.testing.assert_array_equal(model.actuator_forcerange[a.id],
                                          [-servo.max_torque, servo.max_torque])


def _random_base_pose(rng) -> tuple[np.ndarray, np.ndarray]:
    """(3,) m and (4,) unit quaternion (w, x, y, z): a random pose of B in W."""
    quat = rng.normal(size=4)
    return rng.uniform(-0.5, 0.5, size=3), quat / np.linalg.norm(quat)


@pytest.mark.parametrize("spec", ALL_SPECS, ids=ALL_IDS)
def test_mujoco_foot_positions_equal_pinocchio_urdf_at_random_joint_angles(spec):
    model, data = _mj(spec)
    pin_model = pinocchio.buildModelFromXML(robot_to_urdf(spec))
    pin_data = pin_model.createData()
    names = urdf_joint_names(spec)
    pin_idx = [pin_model.joints[pin_model.getJointId(n)].idx_q for n in names]
    adr = _leg_qpos_adr(model, spec)
    geoms = [model.geom(n).id for n in foot_geom_names(spec)]
    sites = [model.site(n).id for n in foot_tip_site_names(spec)]
    rng = np.random.default_rng(8896396)
    for _ in range(30):
        q = np.concatenate([rng.uniform(leg.limits[:, 0], leg.limits[:, 1]) for leg in spec.legs])
        p_WB, quat_WB = _random_base_pose(rng)
        data.qpos[:3], data.qpos[3:7], data.qpos[adr] = p_WB, quat_WB, q
        mujoco.mj_kinematics(model, data)

        q_pin = np.zeros(pin_model.nq)
        q_pin[pin_idx] = q
        pinocchio.forwardKinematics(pin_model, pin_data, q_pin)
        pinocchio.updateFramePlacements(pin_model, pin_data)
        R_WB = np.empty(9)
        mujoco.mju_quat2Mat(R_WB, quat_WB)
        R_WB = R_WB.reshape(3, 3)

        for i, leg in enumerate(spec.legs):
            prefix = urdf_leg_prefix(leg.name)
            tip = pin_data.oMf[pin_model.getFrameId(f"{prefix}_foot_tip")]
            centre = pin_data.oMf[pin_model.getFrameId(f"{prefix}_foot_centre")]
            p_W_tip = p_WB + R_WB @ tip.translation
            p_W_centre = p_WB + R_WB @ centre.translation
            R_W_tibia = R_WB @ centre.rotation
            msg = f"{spec.name} leg {leg.name}"
            np.testing.assert_allclose(data.site_xpos[sites[i]], p_W_tip, rtol=0, atol=1e-9,
                                       err_msg=msg)
            if spec.foot.shape == "point":
                # a POINT_FOOT_RADIUS sphere whose far point along the tibia is the tip
                u_W = R_W_tibia[:, 0]
                expected = p_W_tip - POINT_FOOT_RADIUS * u_W
            else:
                expected = p_W_centre
            np.testing.assert_allclose(data.geom_xpos[geoms[i]], expected, rtol=0, atol=1e-9,
                                       err_msg=msg)
            if spec.foot.shape == "cylinder":
                # the cylinder's axis (its z) lies along the knee axis, the tibia's y
                axis_W = data.geom_xmat[geoms[i]].reshape(3, 3)[:, 2]
                assert abs(axis_W @ R_W_tibia[:, 1]) == pytest.approx(1.0, abs=1e-12), msg


@pytest.mark.parametrize("spec", ALL_SPECS, ids=ALL_IDS)
def test_mujoco_mass_model_equals_the_urdf_mass_model(spec):
    # the legs' block of the joint-space inertia matrix does not depend on the
    # base (its velocity is zero in that block), so it must equal the fixed-base
    # matrix Pinocchio computes from the URDF, less MuJoCo's armature
    model, data = _mj(spec)
    pin_model = pinocchio.buildModelFromXML(robot_to_urdf(spec))
    pin_data = pin_model.createData()
    names = urdf_joint_names(spec)
    pin_idx = [pin_model.joints[pin_model.getJointId(n)].idx_q for n in names]
    adr = _leg_qpos_adr(model, spec)
    n = len(names)
    total = spec.masses.body + spec.n_legs * (spec.masses.coxa + spec.masses.femur
                                              + spec.masses.tibia + spec.masses.foot)
    assert float(np.sum(model.body_mass)) == pytest.approx(total, rel=1e-12)
    rng = np.random.default_rng(24)
    for _ in range(10):
        q = np.concatenate([rng.uniform(leg.limits[:, 0], leg.limits[:, 1]) for leg in spec.legs])
        data.qpos[:] = 0.0
        data.qpos[3] = 1.0
        data.qpos[adr] = q
        mujoco.mj_forward(model, data)
        M = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, M)
        M_legs = M[6:, 6:] - np.diag(model.dof_armature[6:])

        q_pin = np.zeros(pin_model.nq)
        q_pin[pin_idx] = q
        M_pin = pinocchio.crba(pin_model, pin_data, q_pin)
        M_pin = np.triu(M_pin) + np.triu(M_pin, 1).T
        M_pin = M_pin[np.ix_(pin_idx, pin_idx)]
        np.testing.assert_allclose(M_legs, M_pin, rtol=0, atol=1e-12)
        # and the whole robot's first moment of mass (in B, the base at the origin);
        # Pinocchio's centre of mass leaves out the fixed base's mass (at the origin)
        com_pin = pinocchio.centerOfMass(pin_model, pin_data, q_pin)
        moment_mj = total * data.subtree_com[model.body("base_link").id]
        np.testing.assert_allclose(moment_mj, pin_data.mass[0] * com_pin, rtol=0, atol=1e-12)
        assert M_legs.shape == (n, n)


@pytest.mark.parametrize("spec", ALL_SPECS, ids=ALL_IDS)
def test_only_feet_collide_and_only_with_the_ground(spec):
    model, _ = _mj(spec)
    feet = {model.geom(n).id for n in foot_geom_names(spec)}
    ground = model.geom(GROUND_GEOM).id
    assert len(feet) == spec.n_legs
    for a in range(model.ngeom):
        for b in range(a + 1, model.ngeom):
            # MuJoCo's filter: collide when either type bit meets the other's affinity
            collides = bool(model.geom_contype[a] & model.geom_conaffinity[b]
                            or model.geom_contype[b] & model.geom_conaffinity[a])
            expected = (a == ground and b in feet) or (b == ground and a in feet)
            assert collides == expected, (model.geom(a).name, model.geom(b).name)


@pytest.mark.parametrize("name", sorted(PACKAGED))
def test_foot_geom_shape_and_size_follow_the_foot_spec(name):
    spec = PACKAGED[name]
    model, _ = _mj(spec)
    expected_type = {"sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
                     "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
                     "point": mujoco.mjtGeom.mjGEOM_SPHERE}[spec.foot.shape]
    for geom_name in foot_geom_names(spec):
        g = model.geom(geom_name)
        assert model.geom_type[g.id] == expected_type
        radius = POINT_FOOT_RADIUS if spec.foot.shape == "point" else spec.foot.radius
        assert model.geom_size[g.id, 0] == radius


def test_mjcf_states_radians_and_the_physics_options():
    spec = PACKAGED["paper-hexapod"]
    text = robot_to_mjcf(spec)
    assert 'angle="radian"' in text
    root = ET.fromstring(text)
    assert root.find("compiler").get("angle") == "radian"
    model, _ = _mj(spec)
    assert model.opt.timestep == 0.0005
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    np.testing.assert_array_equal(model.opt.gravity, [0.0, 0.0, -9.81])


def test_sim_settings_reach_the_model():
    spec = PACKAGED["paper-hexapod"]
    sim = SimSettings(timestep=0.001, solref=(0.004, 0.9), friction=(0.7, 0.0, 0.0), condim=1)
    model, _ = _mj(spec, sim)
    assert model.opt.timestep == 0.001
    for geom_name in foot_geom_names(spec) + [GROUND_GEOM]:
        g = model.geom(geom_name).id
        np.testing.assert_array_equal(model.geom_solref[g], [0.004, 0.9])
        assert model.geom_friction[g, 0] == 0.7
        assert model.geom_condim[g] == 1


@pytest.mark.parametrize("bad, match", [
    (dict(timestep=0.0), "timestep"),
    (dict(timestep=math.nan), "timestep"),
    (dict(integrator="leapfrog"), "integrator"),
    (dict(condim=2), "condim"),
    (dict(solref=(0.0, 1.0)), "solref"),
    (dict(solimp=(0.9, 0.95, 0.001)), "solimp"),
    (dict(friction=(0.0, 0.0, 0.0)), "friction"),
])
def test_sim_settings_refuse_bad_values(bad, match):
    with pytest.raises(ValueError, match=match):
        SimSettings(**bad)


def test_generation_is_deterministic():
    spec = PACKAGED["paper-hexapod"]
    assert robot_to_mjcf(spec) == robot_to_mjcf(spec)
