"""MJCF (MuJoCo XML) text of a robot spec, for simulating it.

The model is generated from the `RobotSpec` only, so it cannot disagree with
the robot file, the core or the URDF export (`export/urdf.py`, whose tree,
names and mass model it repeats; `tests/test_mjcf.py` checks both against
Pinocchio). This module writes text and does not import mujoco.

Tree (lengths along each body frame's x axis, angles in rad; `<P>` is
`urdf_leg_prefix(leg.name)`):

    world: ground plane z = 0 (geom "ground"), light; with `SimSettings.ground` a ramp
           plane and a step box too (`sim/ground.py`: geoms "ground_ramp", "ground_step")
    base_link                 freejoint "base"; origin at the COG, x forward, y left,
                              z up; site "imu" at the origin, aligned with B
      <P>_coxa_link           at p_BO, yaw psi about z; hinge <P>_coxa, axis +z
        <P>_femur_link        at (L1, 0, 0); hinge <P>_femur, axis -y (positive: knee up)
          <P>_tibia_link      at (L2, 0, 0); hinge <P>_tibia, axis -y
            <P>_foot_centre   at (L3 - R, 0, 0), no joint; geom <P>_foot;
                              site <P>_foot_tip at (R, 0, 0), the tip s = L3

Foot geoms (the only geoms that collide, and only with the ground):
- sphere:   a sphere of radius R centred at the foot centre;
- cylinder: a cylinder of radius R, width 2 R (as in the URDF), axis along the
            tibia frame's y axis (the knee axis), centred at the foot centre;
- point:    a sphere of `POINT_FOOT_RADIUS` (0.01 mm) whose centre is that far back
            from the tip along the tibia. MuJoCo needs a surface to make a contact;
            at that size the contact is within 0.01 mm of the tip at any tibia
            angle, so it is a point foot to the simulation's accuracy (a 1 mm
            sphere, as this was before, rolls like the R = 1 mm foot it is).

Collision filter: feet have contype 1 / conaffinity 2, the ground contype 2 /
conaffinity 1, every other geom 0 / 0. MuJoCo makes a contact when
(contype_a & conaffinity_b) or (contype_b & conaffinity_a) is non-zero, so a foot
touches the ground and nothing else. On a ramp or a step (`SimSettings.limb_collision`
"terrain", the default) the legs and the body touch the terrain too: the ramp's and the
step's geoms have contype 2 | 4, and each leg link and the body get a collision geom
"<link>_hit" (contype 0 / conaffinity 4, invisible: the visual capsules stay as they were),
so a shin cannot pass through a step's edge; they touch neither each other nor the feet nor
the flat plane z = 0 (the flat walks and the paper's experiment are the model they were, bit
for bit). The tibia's collision capsule stops two link radii short of the foot's centre, so
in stance the foot, not the shin, takes the ground. "off": the same geoms, colliding with
nothing (the model before, for measuring how deep a leg goes into the terrain:
`SimRobot.limb_terrain_penetration`).

Mass model: explicit `<inertial>` elements equal to the URDF's (solid box body,
solid rods for coxa and femur, a rod to the foot centre for the tibia, a solid
sphere or cylinder foot), with `inertiafromgeom="false"`, so geoms carry no mass
and the two exports have the same dynamics.

Servos, one MuJoCo `position` actuator per joint, in joint order (legs in file
order x coxa, femur, tibia), named like its joint:

    force = clamp(kp (ctrl - q) - kd qdot, +-max_torque),   kd = servo.damping

With ctrl = q_d + (kd / kp) qd_d this is exactly kp (q_d - q) + kd (qd_d - qd),
the position servo with velocity feed-forward, saturated as a whole as a real
servo saturates. We chose this over a second set of `velocity` actuators, which
would saturate the two terms separately and double the actuator count;
`SimRobot.command` does the ctrl mapping. The servo's damping is therefore the
actuator's kv, not a passive joint damping; the armature is the joint's.

Contact (`SimSettings`): stiff soft-contact parameters, solref (0.002 s, 1) and
a stiff solimp, friction 1 tangential with condim 3 (normal plus two tangential
directions). No torsional or rolling friction: a rigid sphere on rigid ground
rolls freely and spins about the normal freely, and the leg's joints are what
constrain the tibia; condim 4 or 6 would add a resistance the real foot lacks.
`contact = "noslip"` (the default) adds MuJoCo's no-slip solver (`noslip_iterations`,
`noslip_tolerance`), which removes the creep of MuJoCo's soft friction: without it
a loaded foot slides sideways under a tangential load far inside the friction cone
(|f_t| / f_n near 0.05 against a coefficient of 1), where a rigid foot sticks;
`contact = "soft"` is MuJoCo's plain soft contact (docs/experiment.md compares the two).

Integration: RK4 by default. The semi-implicit integrators (`implicitfast`,
`implicit`, `Euler`) give the servos a tracking lag proportional to the step,
which moved the headline reductions by 2 to 4 points per halving of dt; RK4 gives
the same numbers to 0.5 point from 1 ms to 0.125 ms (docs/experiment.md, convergence).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from ..export.urdf import urdf_joint_names, urdf_leg_prefix
from .ground import GroundSettings
from ..robot_file import LegSpec, RobotSpec

__all__ = [
    "SimSettings",
    "INTEGRATORS",
    "CONDIMS",
    "SERVO_SETPOINTS",
    "CONTACT_MODELS",
    "POINT_FOOT_RADIUS",
    "LIMB_COLLISIONS",
    "LIMB_HIT_SUFFIX",
    "GROUND_GEOM",
    "BASE_BODY",
    "IMU_SITE",
    "robot_to_mjcf",
    "foot_geom_names",
    "foot_tip_site_names",
]

INTEGRATORS = ("RK4", "implicitfast", "implicit", "Euler")
CONDIMS = (1, 3, 4, 6)
SERVO_SETPOINTS = ("interpolated", "hold")
"""How a servo's setpoint moves between two control instants (`sim/playback.py`)."""
CONTACT_MODELS = ("noslip", "soft")
"""MuJoCo's soft contacts with its no-slip solver, or without it."""
POINT_FOOT_RADIUS = 1e-5  # m, the collision sphere of a point foot
GROUND_GEOM = "ground"
BASE_BODY = "base_link"
BASE_JOINT = "base"
IMU_SITE = "imu"

# the same sizes as export/urdf.py, so the mass models agree (tested)
_LINK_RADIUS = 0.012  # m, coxa/femur/tibia rods
_BODY_MARGIN = 0.03  # m, body box past the outermost root joints
_BODY_HEIGHT = 0.05  # m
_CYLINDER_WIDTH_PER_RADIUS = 2.0
_POINT_FOOT_INERTIA_RADIUS = 0.005  # m, inertia of a point foot's mass only

# contact filter bits, see the module doc
_FOOT_CONTYPE, _FOOT_CONAFFINITY = 1, 2
_GROUND_CONTYPE, _GROUND_CONAFFINITY = 2, 1
_TERRAIN_CONTYPE = _GROUND_CONTYPE | 4  # the ramp and the step: the feet's ground, and the limbs'
_LIMB_CONTYPE, _LIMB_CONAFFINITY = 0, 4
LIMB_COLLISIONS = ("terrain", "off")
"""Whether the legs' links and the body collide with the ramp and the step (module doc)."""
LIMB_HIT_SUFFIX = "_hit"

_JOINTS = ("coxa", "femur", "tibia")
_GRAVITY = -9.81  # m/s^2 along world z
# the largest contact settings a scenario may ask for: beyond them the feet are not the rigid
# feet the corrections model (the defaults: 0.002 s, 1, 0.001 m, 1)
_MAX_FRICTION = 10.0
_MAX_CONTACT_TIME_S = 0.1
_MAX_CONTACT_DAMPING_RATIO = 10.0
_MAX_CONTACT_WIDTH_M = 0.1


@dataclass(frozen=True)
class SimSettings:
    """Physics settings of the generated model; a scenario's [sim] overrides them."""

    timestep: float = 0.0005
    """s, physics step."""
    integrator: str = "RK4"
    """One of `INTEGRATORS`; RK4 converges in dt where the semi-implicit ones lag by O(dt)
    (module doc)."""
    solref: tuple[float, float] = (0.002, 1.0)
    """Contact (time constant s, damping ratio): stiff and critically damped. The
    time constant must stay >= 2 timesteps or MuJoCo softens it silently."""
    solimp: tuple[float, float, float, float, float] = (0.95, 0.99, 0.001, 0.5, 2.0)
    """Contact impedance (dmin, dmax, width m, midpoint, power): near-rigid."""
    friction: tuple[float, float, float] = (1.0, 0.0, 0.0)
    """(tangential, torsional, rolling); the last two act only with condim 4 / 6."""
    condim: int = 3
    """Contact dimensionality of the feet: 1 frictionless, 3 tangential, 4 + torsional,
    6 + rolling."""
    servo_setpoint: str = "interpolated"
    """One of `SERVO_SETPOINTS`. "interpolated": the setpoint (angle and feed-forward
    velocity) moves linearly from each control command to the next, taken at the middle
    of every physics step, so the servo follows the planned motion without a hold lag;
    "hold": each command is held until the next (zero-order hold at the control rate, a
    servo that latches its commands: lags the plan by half a control period). Both are
    independent of `timestep` (with RK4)."""
    contact: str = "noslip"
    """One of `CONTACT_MODELS` (module doc): "noslip" (rigid feet stick inside the friction
    cone) or "soft" (MuJoCo's default, loaded feet creep)."""
    noslip_iterations: int = 50
    """Iterations of MuJoCo's no-slip solver (with contact = "noslip"), >= 1."""
    noslip_tolerance: float = 1e-8
    """Its convergence tolerance, > 0 (MuJoCo's default is 1e-6)."""
    # The hardware-like servo (`sim/servo.py`); the defaults (all 0) are the ideal servo
    # above, and any non-zero one switches the model on. A scenario's [sim] gives the two
    # angles in degrees (servo_deadband_deg, servo_backlash_deg) and the speed in rev/min
    # (servo_no_load_speed_rpm), as datasheets do.
    servo_ticks_per_turn: float = 0.0
    """Position resolution of the servo, counts per revolution, >= 0 (0: continuous). The
    setpoint is rounded to a whole count."""
    servo_deadband: float = 0.0
    """rad, >= 0: the servo ignores a new setpoint closer than this to the one it holds."""
    servo_backlash: float = 0.0
    """rad, >= 0: total play between the motor and the joint; the joint moves freely within
    +-backlash/2 of the motor side."""
    servo_stall_torque: float = 0.0
    """N m, >= 0: torque at zero speed (0: the robot file's `max_torque`)."""
    servo_no_load_speed: float = 0.0
    """rad/s, >= 0: speed at which the motor gives no torque; the torque it can give while
    moving falls linearly to 0 at it (0: no speed limit on the torque)."""
    ground: GroundSettings = GroundSettings()
    """The ground (`sim/ground.py`): flat z = 0 by default; a scenario's [ground] sets it."""
    limb_collision: str = "terrain"
    """One of `LIMB_COLLISIONS`: on a ramp or a step the legs and the body collide with it
    ("terrain") or pass through it ("off", as before issue 17); no effect on flat ground."""

    @property
    def hardware_servo(self) -> bool:
        """Whether any setting of the hardware-like servo model is on."""
        return any(x != 0.0 for x in (self.servo_ticks_per_turn, self.servo_deadband,
                                      self.servo_backlash, self.servo_stall_torque,
                                      self.servo_no_load_speed))

    def __post_init__(self) -> None:
        if not (math.isfinite(self.timestep) and self.timestep > 0.0):
            raise ValueError(f"SimSettings.timestep must be finite and > 0, got {self.timestep!r}")
        if self.integrator not in INTEGRATORS:
            raise ValueError(f"SimSettings.integrator {self.integrator!r} is not one of "
                             f"{', '.join(INTEGRATORS)}")
        if self.servo_setpoint not in SERVO_SETPOINTS:
            raise ValueError(f"SimSettings.servo_setpoint {self.servo_setpoint!r} is not one of "
                             f"{', '.join(SERVO_SETPOINTS)}")
        if self.contact not in CONTACT_MODELS:
            raise ValueError(f"SimSettings.contact {self.contact!r} is not one of "
                             f"{', '.join(CONTACT_MODELS)}")
        if isinstance(self.noslip_iterations, bool) or not isinstance(self.noslip_iterations, int) \
                or self.noslip_iterations < 1:
            raise ValueError(f"SimSettings.noslip_iterations must be an integer >= 1, got "
                             f"{self.noslip_iterations!r} (50 is converged on the default robot)")
        if not (math.isfinite(self.noslip_tolerance) and self.noslip_tolerance > 0.0):
            raise ValueError(f"SimSettings.noslip_tolerance must be finite and > 0, got "
                             f"{self.noslip_tolerance!r}")
        for field in ("servo_ticks_per_turn", "servo_deadband", "servo_backlash",
                      "servo_stall_torque", "servo_no_load_speed"):
            x = getattr(self, field)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) \
                    or x < 0.0:
                raise ValueError(f"SimSettings.{field} must be a finite number >= 0, got {x!r}")
        if self.limb_collision not in LIMB_COLLISIONS:
            raise ValueError(f"SimSettings.limb_collision {self.limb_collision!r} is not one of "
                             f"{', '.join(LIMB_COLLISIONS)}")
        if not isinstance(self.ground, GroundSettings):
            raise ValueError(f"SimSettings.ground must be a GroundSettings, got {type(self.ground).__name__}")
        if self.condim not in CONDIMS:
            raise ValueError(f"SimSettings.condim {self.condim!r} is not one of {CONDIMS}")
        for field, values, n in (("solref", self.solref, 2), ("solimp", self.solimp, 5),
                                 ("friction", self.friction, 3)):
            if len(values) != n or not all(math.isfinite(x) for x in values):
                raise ValueError(f"SimSettings.{field} must be {n} finite numbers, got {values!r}")
        if not self.solref[0] > 0.0 or not self.solref[1] > 0.0:
            raise ValueError(f"SimSettings.solref must be (time constant > 0, damping ratio > 0), "
                             f"got {self.solref!r}")
        if not 0.0 < self.solimp[0] <= self.solimp[1] < 1.0 or not self.solimp[2] > 0.0:
            raise ValueError("SimSettings.solimp must have 0 < dmin <= dmax < 1 and width > 0, "
                             f"got {self.solimp!r}")
        if min(self.friction) < 0.0 or not self.friction[0] > 0.0:
            raise ValueError(f"SimSettings.friction must be >= 0 with tangential > 0, "
                             f"got {self.friction!r}")
        # plausible ranges: beyond them MuJoCo clamps or softens the value without a word, so
        # the simulation would not be the one the scenario asks for
        if not self.solref[0] >= 2.0 * self.timestep:
            raise ValueError(f"SimSettings.solref time constant {self.solref[0]!r} s is below 2 timesteps "
                             f"({2.0 * self.timestep!r} s), where MuJoCo silently softens the contact; "
                             f"raise it or use a timestep of at most {self.solref[0] / 2:g} s")
        if not self.solref[0] <= _MAX_CONTACT_TIME_S or not self.solref[1] <= _MAX_CONTACT_DAMPING_RATIO:
            raise ValueError(f"SimSettings.solref must have a time constant of at most {_MAX_CONTACT_TIME_S:g} s "
                             f"and a damping ratio of at most {_MAX_CONTACT_DAMPING_RATIO:g} (softer, the feet "
                             f"sink into the ground), got {self.solref!r}")
        if not self.solimp[2] <= _MAX_CONTACT_WIDTH_M:
            raise ValueError(f"SimSettings.solimp width must be at most {_MAX_CONTACT_WIDTH_M:g} m, got "
                             f"{self.solimp!r}")
        if not 0.0 < self.solimp[3] < 1.0 or not self.solimp[4] >= 1.0:
            raise ValueError("SimSettings.solimp must have 0 < midpoint < 1 and power >= 1 (MuJoCo clamps "
                             f"others), got {self.solimp!r}")
        if not self.friction[0] <= _MAX_FRICTION or not max(self.friction[1:]) <= _MAX_FRICTION:
            raise ValueError(f"SimSettings.friction must be at most {_MAX_FRICTION:g} each (rubber on "
                             f"concrete is about 1), got {self.friction!r}")


def foot_geom_names(spec: RobotSpec) -> list[str]:
    """The foot geoms' names in leg order."""
    return [f"{urdf_leg_prefix(leg.name)}_foot" for leg in spec.legs]


def foot_tip_site_names(spec: RobotSpec) -> list[str]:
    """The foot-tip sites' names (s = L3 on each tibia) in leg order."""
    return [f"{urdf_leg_prefix(leg.name)}_foot_tip" for leg in spec.legs]


def robot_to_mjcf(spec: RobotSpec, sim: SimSettings | None = None) -> str:
    """MJCF (XML text) of the robot on the ground of `sim.ground` (flat by default),
    generated from `spec` and `sim` alone."""
    sim = SimSettings() if sim is None else sim
    names = urdf_joint_names(spec)
    if len(set(names)) != len(names):
        raise ValueError(f"robot {spec.name!r}: two legs give the same MJCF prefix; rename one")

    root = ET.Element("mujoco", model=spec.name)
    root.append(ET.Comment(
        " generated by hexapose from a robot file; regenerate it instead of editing. "
        "Units: m, kg, s, rad. "
    ))
    # MJCF defaults to degrees; every angle below is in radians. balanceinertia: a link much
    # shorter than it is thick has moments at A + B = C, which rounding can tip the wrong way
    # (MuJoCo then refuses the model); only such a body's moments are evened out
    ET.SubElement(root, "compiler", angle="radian", inertiafromgeom="false", autolimits="false",
                  balanceinertia="true")
    option = dict(timestep=_num(sim.timestep), integrator=sim.integrator,
                  gravity=_vec((0.0, 0.0, _GRAVITY)))
    if sim.contact == "noslip":
        option.update(noslip_iterations=str(sim.noslip_iterations),
                      noslip_tolerance=_num(sim.noslip_tolerance))
    ET.SubElement(root, "option", **option)
    _visual_assets(root)

    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="sun", pos="0 0 3", dir="0 0 -1", directional="true")
    ET.SubElement(world, "geom", name=GROUND_GEOM, type="plane", size="0 0 0.05",
                  material="ground", contype=str(_GROUND_CONTYPE),
                  conaffinity=str(_GROUND_CONAFFINITY), condim=str(sim.condim),
                  **_contact_attributes(sim))
    # the ramp and the step: more ground, with the same contact settings
    terrain = bool(sim.ground.geoms())
    for attributes in sim.ground.geoms():
        ET.SubElement(world, "geom", material="ground",
                      contype=str(_TERRAIN_CONTYPE if sim.limb_collision == "terrain" else _GROUND_CONTYPE),
                      conaffinity=str(_GROUND_CONAFFINITY), condim=str(sim.condim),
                      **attributes, **_contact_attributes(sim))

    base = ET.SubElement(world, "body", name=BASE_BODY,
                         pos=_vec(tuple(float(x) for x in spec.stance.body_position)))
    ET.SubElement(base, "freejoint", name=BASE_JOINT)
    size = _body_box_size(spec)
    _inertial(base, spec.masses.body, (0.0, 0.0, 0.0), _box_inertia(spec.masses.body, size))
    ET.SubElement(base, "geom", name="body", type="box", size=_vec(tuple(s / 2 for s in size)),
                  material="body", **_no_collision())
    ET.SubElement(base, "site", name=IMU_SITE, pos="0 0 0", size="0.01")
    if terrain:
        ET.SubElement(base, "geom", name="body" + LIMB_HIT_SUFFIX, type="box",
                      size=_vec(tuple(s / 2 for s in size)), **_limb_collision(sim))

    for leg in spec.legs:
        _leg(base, spec, leg, sim, terrain)

    actuators = ET.SubElement(root, "actuator")
    # the hardware-like servo's stall torque, when set, replaces the robot file's limit
    max_torque = sim.servo_stall_torque if sim is not None and sim.servo_stall_torque > 0.0 \
        else spec.servo.max_torque
    for name in names:
        ET.SubElement(actuators, "position", name=name, joint=name,
                      kp=_num(spec.servo.kp), kv=_num(spec.servo.damping),
                      forcelimited="true", forcerange=_vec((-max_torque, max_torque)))

    sensors = ET.SubElement(root, "sensor")
    # framequat is R_WB as a quaternion in MuJoCo's order (w, x, y, z);
    # gyro is the angular velocity of B in B, rad/s
    ET.SubElement(sensors, "framequat", name="imu_quat", objtype="site", objname=IMU_SITE)
    ET.SubElement(sensors, "gyro", name="imu_gyro", site=IMU_SITE)

    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _leg(base: ET.Element, spec: RobotSpec, leg: LegSpec, sim: SimSettings, terrain: bool = False) -> None:
    p = urdf_leg_prefix(leg.name)
    m = spec.masses
    radius = spec.foot.radius
    centre_s = leg.tibia_length - radius  # foot centre along the tibia, m

    # coxa, femur, tibia: a body each, nested, with its hinge first (the XML reads
    # in joint order); -y so that a positive femur/tibia angle turns x towards +z
    origins = (tuple(float(x) for x in leg.p_BO), (leg.coxa_length, 0.0, 0.0),
               (leg.femur_length, 0.0, 0.0))
    yaws = (leg.mount_yaw, 0.0, 0.0)
    axes = ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0), (0.0, -1.0, 0.0))
    rods = ((m.coxa, leg.coxa_length), (m.femur, leg.femur_length), (m.tibia, centre_s))
    parent = base
    for k, joint in enumerate(_JOINTS):
        body = ET.SubElement(parent, "body", name=f"{p}_{joint}_link", pos=_vec(origins[k]),
                             euler=_vec((0.0, 0.0, yaws[k])))
        lo, hi = (float(x) for x in leg.limits[k])
        ET.SubElement(body, "joint", name=f"{p}_{joint}", type="hinge", axis=_vec(axes[k]),
                      limited="true", range=_vec((lo, hi)),
                      armature=_num(spec.servo.armature), damping="0")
        _rod(body, f"{p}_{joint}_rod", *rods[k])
        if terrain:
            # the tibia's stops short of the foot, which is what takes the ground (module doc)
            end = rods[k][1] - (2.0 * _LINK_RADIUS if joint == "tibia" else 0.0)
            if end >= _MIN_CAPSULE_LENGTH:
                ET.SubElement(body, "geom", name=f"{p}_{joint}_link{LIMB_HIT_SUFFIX}", type="capsule",
                              size=_num(_LINK_RADIUS), fromto=_vec((0.0, 0.0, 0.0, end, 0.0, 0.0)),
                              **_limb_collision(sim))
        parent = body
    tibia = parent

    foot = ET.SubElement(tibia, "body", name=f"{p}_foot_centre", pos=_vec((centre_s, 0.0, 0.0)))
    shape = spec.foot.shape
    contact = dict(contype=str(_FOOT_CONTYPE), conaffinity=str(_FOOT_CONAFFINITY),
                   condim=str(sim.condim), material="foot", **_contact_attributes(sim))
    if shape == "sphere":
        inertia = (0.4 * m.foot * radius**2,) * 3
        ET.SubElement(foot, "geom", name=f"{p}_foot", type="sphere", size=_num(radius),
                      pos="0 0 0", **contact)
    elif shape == "cylinder":
        width = _CYLINDER_WIDTH_PER_RADIUS * radius
        transverse = m.foot * (3 * radius**2 + width**2) / 12
        inertia = (transverse, 0.5 * m.foot * radius**2, transverse)
        # MuJoCo cylinders lie along their z; zaxis turns it onto the knee axis (y)
        ET.SubElement(foot, "geom", name=f"{p}_foot", type="cylinder",
                      size=_vec((radius, width / 2)), pos="0 0 0", zaxis="0 1 0", **contact)
    else:
        inertia = (0.4 * m.foot * _POINT_FOOT_INERTIA_RADIUS**2,) * 3
        ET.SubElement(foot, "geom", name=f"{p}_foot", type="sphere",
                      size=_num(POINT_FOOT_RADIUS), pos=_vec((-POINT_FOOT_RADIUS, 0.0, 0.0)),
                      **contact)
    _inertial(foot, m.foot, (0.0, 0.0, 0.0), inertia)
    ET.SubElement(foot, "site", name=f"{p}_foot_tip", pos=_vec((radius, 0.0, 0.0)),
                  size="0.002")


_MIN_CAPSULE_LENGTH = 1e-6  # m


def _rod(body: ET.Element, name: str, mass: float, length: float) -> None:
    """Inertia of a solid rod along x from the body origin, and its visual capsule."""
    r = _LINK_RADIUS
    axial = 0.5 * mass * r**2
    transverse = mass * (3 * r**2 + length**2) / 12
    _inertial(body, mass, (length / 2, 0.0, 0.0), (axial, transverse, transverse))
    # MuJoCo refuses a capsule whose ends are closer than about 1e-7 m ("fromto points too
    # close"); a link shorter than _MIN_CAPSULE_LENGTH is drawn as a ball, like a zero one
    if length >= _MIN_CAPSULE_LENGTH:
        ET.SubElement(body, "geom", name=name, type="capsule", size=_num(r),
                      fromto=_vec((0.0, 0.0, 0.0, length, 0.0, 0.0)), material="leg",
                      **_no_collision())
    else:
        # a zero-length coxa (joint axes that meet), or one too short to draw: a ball
        ET.SubElement(body, "geom", name=name, type="sphere", size=_num(r), material="leg",
                      **_no_collision())


def _body_box_size(spec: RobotSpec) -> tuple[float, float, float]:
    reach_x = max(abs(float(leg.p_BO[0])) for leg in spec.legs) + _BODY_MARGIN
    reach_y = max(abs(float(leg.p_BO[1])) for leg in spec.legs) + _BODY_MARGIN
    reach_z = max(abs(float(leg.p_BO[2])) for leg in spec.legs) + _BODY_HEIGHT / 2
    return (2 * reach_x, 2 * reach_y, 2 * reach_z)


def _box_inertia(mass: float, size: tuple[float, float, float]) -> tuple[float, float, float]:
    a, b, c = size
    return (mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12)


def _inertial(body: ET.Element, mass: float, com: tuple[float, float, float],
              principal: tuple[float, float, float]) -> None:
    """Principal moments (kg m^2) along the body axes, about the COM; one per body."""
    ET.SubElement(body, "inertial", pos=_vec(com), mass=_num(mass), diaginertia=_vec(principal))


def _no_collision() -> dict[str, str]:
    # group 1: visual only; contype = conaffinity = 0 never collides
    return {"contype": "0", "conaffinity": "0", "group": "1"}


def _limb_collision(sim: SimSettings) -> dict[str, str]:
    # invisible (group 3, transparent); with "off" it collides with nothing
    on = sim.limb_collision == "terrain"
    return {"contype": str(_LIMB_CONTYPE), "conaffinity": str(_LIMB_CONAFFINITY if on else 0),
            "condim": str(sim.condim), "group": "3", "rgba": "0 0 0 0", **_contact_attributes(sim)}


def _contact_attributes(sim: SimSettings) -> dict[str, str]:
    # set on both the feet and the ground, so MuJoCo's mixing of the two geoms'
    # parameters returns exactly these
    return {"solref": _vec(sim.solref), "solimp": _vec(sim.solimp),
            "friction": _vec(sim.friction)}


def _visual_assets(root: ET.Element) -> None:
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", width="256",
                  height="256", rgb1="0.82 0.84 0.86", rgb2="0.70 0.72 0.75")
    ET.SubElement(asset, "material", name="ground", texture="grid", texrepeat="8 8",
                  texuniform="true")
    ET.SubElement(asset, "material", name="body", rgba="0.55 0.57 0.60 1")
    ET.SubElement(asset, "material", name="leg", rgba="0.20 0.22 0.25 1")
    ET.SubElement(asset, "material", name="foot", rgba="0.85 0.35 0.10 1")


def _num(x: float) -> str:
    # repr is the shortest text that reads back to the same double: no rounding
    return repr(float(x))


def _vec(v: tuple[float, ...]) -> str:
    return " ".join(_num(x) for x in v)
