"""URDF export: valid XML, joint order, and Pinocchio's kinematics of it equal MATH.md."""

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

# A robot unlike the packaged ones: names that are not in alphabetical order and
# not digits, odd mount yaws, a raised and lowered root, a zero coxa, a knee-down
# leg and asymmetric limits, so that a sign or axis slip cannot hide in symmetry.
ODD_ROBOT = (pathlib.Path(__file__).parent / "data" / "odd-robot.toml").read_text()


def _specs() -> list[RobotSpec]:
    return [load_robot_file(packaged_robot_path(n)) for n in packaged_robot_names()] + [
        parse_robot_toml(ODD_ROBOT, source="odd")
    ]


SPECS = _specs()
SPEC_IDS = [s.name for s in SPECS]


def leg_point_oracle(p_BO, psi, L1, L2, s, q):
    """Hand-derived MATH.md section 2: the point at distance s along the tibia, in B.

    p_L = (rho cos t1, rho sin t1, L2 sin t2 + s sin(t2 + t3)),
    rho = L1 + L2 cos t2 + s cos(t2 + t3); p_B = p_BO + Rz(psi) p_L.
    """
    t1, t2, t3 = q
    rho = L1 + L2 * math.cos(t2) + s * math.cos(t2 + t3)
    p_L = np.array([rho * math.cos(t1), rho * math.sin(t1),
                    L2 * math.sin(t2) + s * math.sin(t2 + t3)])
    c, si = math.cos(psi), math.sin(psi)
    Rz = np.array([[c, -si, 0.0], [si, c, 0.0], [0.0, 0.0, 1.0]])
    return np.asarray(p_BO) + Rz @ p_L


def _model(spec: RobotSpec):
    return pinocchio.buildModelFromXML(robot_to_urdf(spec))


def _q_index(model, joint_name: str) -> int:
    joint_id = model.getJointId(joint_name)
    assert joint_id < model.njoints, f"joint {joint_name} not in the model"
    return model.joints[joint_id].idx_q


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_urdf_is_wellformed_xml_with_consistent_links_and_joints(spec):
    root = ET.fromstring(robot_to_urdf(spec))
    assert root.tag == "robot" and root.get("name") == spec.name
    links = [e.get("name") for e in root.findall("link")]
    joints = root.findall("joint")
    assert len(links) == len(set(links))
    assert len({j.get("name") for j in joints}) == len(joints)
    # a tree: every link but base_link is the child of exactly one joint
    children = [j.find("child").get("link") for j in joints]
    assert sorted(children) == sorted(set(links) - {"base_link"})
    assert all(j.find("parent").get("link") in links for j in joints)
    # per leg: 3 revolute joints and 4 leg links + 2 foot frames
    assert len(links) == 1 + 5 * spec.n_legs
    assert sum(j.get("type") == "revolute" for j in joints) == 3 * spec.n_legs


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_urdf_lists_revolute_joints_in_robot_file_order(spec):
    root = ET.fromstring(robot_to_urdf(spec))
    in_document = [j.get("name") for j in root.findall("joint") if j.get("type") == "revolute"]
    expected = [f"{urdf_leg_prefix(n)}_{j}" for n in spec.leg_names
                for j in ("coxa", "femur", "tibia")]
    assert in_document == expected == urdf_joint_names(spec)


@pytest.mark.parametrize("name", packaged_robot_names())
def test_pinocchio_joint_order_of_packaged_robots_is_legs_times_coxa_femur_tibia(name):
    spec = load_robot_file(packaged_robot_path(name))
    model = _model(spec)
    assert model.nq == 3 * spec.n_legs
    assert list(model.names)[1:] == [f"leg{n}_{j}" for n in spec.leg_names
                                     for j in ("coxa", "femur", "tibia")]
    assert [_q_index(model, j) for j in urdf_joint_names(spec)] == list(range(model.nq))


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_pinocchio_foot_tip_and_centre_match_the_hand_derived_leg_formula(spec):
    model = _model(spec)
    data = model.createData()
    rng = np.random.default_rng(20200822)
    names = urdf_joint_names(spec)
    idx = [_q_index(model, j) for j in names]
    radius = spec.foot.radius
    for _ in range(50):
        q_legs = [rng.uniform(leg.limits[:, 0], leg.limits[:, 1]) for leg in spec.legs]
        q = np.zeros(model.nq)
        q[idx] = np.concatenate(q_legs)
        pinocchio.forwardKinematics(model, data, q)
        pinocchio.updateFramePlacements(model, data)
        for leg, q_leg in zip(spec.legs, q_legs):
            prefix = urdf_leg_prefix(leg.name)
            for frame, s in (("foot_tip", leg.tibia_length),
                             ("foot_centre", leg.tibia_length - radius)):
                p_BF = data.oMf[model.getFrameId(f"{prefix}_{frame}")].translation
                expected = leg_point_oracle(leg.p_BO, leg.mount_yaw, leg.coxa_length,
                                            leg.femur_length, s, q_leg)
                np.testing.assert_allclose(p_BF, expected, rtol=0, atol=1e-12,
                                           err_msg=f"{spec.name} leg {leg.name} {frame}")


def test_positive_femur_angle_raises_the_knee():
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    model = _model(spec)
    data = model.createData()
    q = np.zeros(model.nq)
    q[_q_index(model, "leg1_femur")] = 0.3
    pinocchio.forwardKinematics(model, data, q)
    pinocchio.updateFramePlacements(model, data)
    knee_z = data.oMf[model.getFrameId("leg1_tibia_link")].translation[2]
    assert knee_z == pytest.approx(spec.legs[0].femur_length * math.sin(0.3), abs=1e-12)


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_pinocchio_limits_and_effort_come_from_the_robot_file(spec):
    model = _model(spec)
    for leg in spec.legs:
        for k, joint in enumerate(("coxa", "femur", "tibia")):
            i = _q_index(model, f"{urdf_leg_prefix(leg.name)}_{joint}")
            assert model.lowerPositionLimit[i] == leg.limits[k, 0]
            assert model.upperPositionLimit[i] == leg.limits[k, 1]
            assert model.effortLimit[i] == spec.servo.max_torque


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_total_mass_is_body_plus_every_legs_parts(spec):
    model = _model(spec)
    m = spec.masses
    expected = m.body + spec.n_legs * (m.coxa + m.femur + m.tibia + m.foot)
    # the fixed base's inertia is merged into the universe body (index 0)
    assert sum(inertia.mass for inertia in model.inertias) == pytest.approx(expected, rel=1e-12)


def _rpy_matrix(rpy: str) -> np.ndarray:
    r, p, y = (float(x) for x in rpy.split())
    return pinocchio.rpy.rpyToMatrix(r, p, y)


@pytest.mark.parametrize("name", packaged_robot_names())
def test_foot_geometry_follows_the_foot_shape(name):
    spec = load_robot_file(packaged_robot_path(name))
    root = ET.fromstring(robot_to_urdf(spec))
    for leg_name in spec.leg_names:
        link = root.find(f"link[@name='{urdf_leg_prefix(leg_name)}_foot_centre']")
        collision = link.find("collision")
        if spec.foot.shape == "point":
            assert collision is None
            continue
        geometry = collision.find("geometry")[0]
        assert float(geometry.get("radius")) == spec.foot.radius
        if spec.foot.shape == "sphere":
            assert geometry.tag == "sphere"
        else:
            assert geometry.tag == "cylinder"
            # the cylinder's axis (its local z) lies along the knee axis (tibia link y)
            axis = _rpy_matrix(collision.find("origin").get("rpy")) @ np.array([0.0, 0.0, 1.0])
            np.testing.assert_allclose(np.abs(axis), [0.0, 1.0, 0.0], atol=1e-15)


def test_leg_prefix_keeps_letter_names_and_prefixes_digit_names():
    assert urdf_leg_prefix("1") == "leg1"
    assert urdf_leg_prefix("FL") == "FL"
    assert urdf_leg_prefix("_x") == "leg_x"


def test_leg_names_that_give_the_same_prefix_are_refused():
    clash = ODD_ROBOT.replace('name = "FL"', 'name = "leg9"').replace("FL = ", "leg9 = ")
    spec = parse_robot_toml(clash)
    with pytest.raises(ValueError, match="'9' and 'leg9'|'leg9' and '9'"):
        robot_to_urdf(spec)


def test_export_is_deterministic():
    spec = load_robot_file(packaged_robot_path("paper-hexapod"))
    assert robot_to_urdf(spec) == robot_to_urdf(spec)


@pytest.mark.parametrize("spec", SPECS, ids=SPEC_IDS)
def test_mujoco_loads_the_urdf_with_joints_in_robot_file_order(spec):
    # MuJoCo keeps the document order, so here the order holds for any leg names
    model = mujoco.MjModel.from_xml_string(robot_to_urdf(spec))
    assert [model.joint(i).name for i in range(model.njnt)] == urdf_joint_names(spec)
