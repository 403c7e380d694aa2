"""Type stubs of the native module (crates/hexapose-py). Use the `hexapose` package instead:
these functions take and return float64 numpy arrays in SI units, shapes as documented."""

import numpy as np
import numpy.typing as npt

__version__: str
MAX_LEGS: int
MAX_ROLLING_STEP_M: float
MAX_ROLLING_STEP_RAD: float

_F64 = npt.NDArray[np.float64]

class Pose:
    """A checked body pose held in Rust (hexapose.Pose wraps one). The constructors return
    None for an input they do not accept: hexapose.Pose then converts it with numpy and
    raises the error that names the problem."""
    @staticmethod
    def checked(position: object, rotation: object = None) -> Pose | None: ...
    @staticmethod
    def from_euler(position: object, angles: object, convention: object, degrees: object) -> Pose | None: ...
    @staticmethod
    def from_rotvec(position: object, rotvec: object) -> Pose | None: ...
    @property
    def position(self) -> _F64: ...
    @property
    def rotation(self) -> _F64: ...

class Robot:
    def __init__(
        self,
        legs: list[tuple[str, list[float], float, list[float], str, list[list[float]]]],
        foot_shape: str,
        foot_radius: float,
        stance_footholds: _F64 | None = None,
    ) -> None: ...
    @property
    def n_legs(self) -> int: ...
    @property
    def foot_radius(self) -> float: ...
    def leg_targets(self, position: _F64, rotation: _F64, footholds: _F64) -> _F64: ...
    def solve(
        self, position: _F64, rotation: _F64, footholds: _F64, plane_points: _F64, plane_normals: _F64, correction: str
    ) -> _F64: ...
    def solve_pose(self, pose: Pose, correction: str) -> _F64: ...
    def solve_path(
        self, positions: _F64, rotations: _F64, footholds: _F64, plane_points: _F64, plane_normals: _F64, correction: str,
        times: _F64 | None = None,
    ) -> _F64: ...
    def forward(
        self, position: _F64, rotation: _F64, q: _F64, plane_points: _F64, plane_normals: _F64
    ) -> tuple[_F64, _F64, _F64, _F64]: ...
    def sag_deflections(
        self, positions: _F64, rotations: _F64, q: _F64, stance: npt.NDArray[np.bool_],
        sag: tuple[float, tuple[float, float, float, float], tuple[float, float, float], float],
        times: _F64 | None = None, handover: float = 0.0,
    ) -> _F64: ...
    def foot_forces(
        self, rotation: _F64, q: _F64, tau: _F64,
        sag: tuple[float, tuple[float, float, float, float], tuple[float, float, float], float],
        qdd: _F64 | None = None, armature: float = 0.0,
    ) -> _F64: ...

class RollingTracker:
    def __init__(
        self, robot: Robot, position: _F64, rotation: _F64, footholds: _F64, plane_points: _F64, plane_normals: _F64
    ) -> None: ...
    def step(self, position: _F64, rotation: _F64) -> _F64: ...
    def step_pose(self, pose: Pose) -> _F64: ...
    @property
    def contacts(self) -> _F64: ...
    @property
    def centres(self) -> _F64: ...
    @property
    def joint_angles(self) -> _F64: ...

def euler_to_matrix(angles: _F64, convention: str) -> _F64: ...
def matrices_to_euler(rotations: _F64, convention: str) -> _F64: ...
def matrix_to_rotvec(rotation: _F64) -> _F64: ...
def rotvec_to_matrix(rotvec: _F64) -> _F64: ...
def plan(
    start_position: _F64,
    start_rotation: _F64,
    goal_position: _F64,
    goal_rotation: _F64,
    duration: float,
    rate: float,
    profile: str,
    rotation: str,
) -> tuple[_F64, _F64, _F64]: ...

class WalkPlan:
    @property
    def duty(self) -> float: ...
    @property
    def groups(self) -> npt.NDArray[np.int64]: ...
    @property
    def times(self) -> _F64: ...
    @property
    def positions(self) -> _F64: ...
    @property
    def rotations(self) -> _F64: ...
    @property
    def heading_frames(self) -> _F64: ...
    @property
    def stance(self) -> npt.NDArray[np.bool_]: ...
    @property
    def phases(self) -> _F64: ...
    @property
    def margins(self) -> _F64: ...
    @property
    def max_joint_speed(self) -> float: ...
    def solve(self, correction: str) -> _F64: ...

def plan_walk(
    robot: Robot,
    gait: str,
    duty: float | None,
    cycle_time: float,
    step_height: float,
    rate: float,
    duration: float,
    commands: _F64,
    ramp: float,
    start_position: _F64,
    start_rotation: _F64,
    footholds: _F64,
    posture: tuple[_F64, _F64, float, float, str, str] | None,
    min_margin: float,
    max_joint_speed: float = ...,
    check: list[str] = ...,
) -> WalkPlan: ...

CLAMP_NAMES: list[str]
ATTITUDE_REJECTION_NAMES: list[str]
LOAD_REJECTION_NAMES: list[str]
STEP_REFUSAL_NAMES: list[str]
CONTACT_LOAD_N: float
LIFTED_S: float
ATTITUDE_TOLERANCE: float
ATTITUDE_MARGIN: float
DEFAULT_MAX_CYCLE_TIME: float

class Command:
    """One command of the online controller (hexapose.Command). None fields keep the last."""
    def __init__(
        self,
        velocity: object = None,
        pose: object = None,
        gait: str | None = None,
        step_height: float | None = None,
        cycle_time: float | None = None,
    ) -> None: ...
    @property
    def velocity(self) -> tuple[float, float, float]: ...
    @property
    def posture(self) -> tuple[float, float, float, float, float, float] | None: ...
    @property
    def gait(self) -> str | None: ...
    @property
    def step_height(self) -> float | None: ...
    @property
    def cycle_time(self) -> float | None: ...

class ControllerState:
    time: float
    margin: float
    clamp_bits: int
    phase: float
    walking: bool
    cycle_time: float
    @property
    def pose(self) -> Pose: ...
    @property
    def in_stance(self) -> npt.NDArray[np.bool_]: ...
    @property
    def contacts(self) -> _F64: ...
    @property
    def clamped(self) -> list[str]: ...
    @property
    def joints(self) -> _F64: ...
    @property
    def joint_commands(self) -> _F64: ...
    @property
    def velocity(self) -> tuple[float, float, float]: ...
    @property
    def posture(self) -> tuple[float, float, float, float, float, float]: ...
    @property
    def heading(self) -> tuple[float, float, float]: ...
    @property
    def progress(self) -> tuple[float, float, float]: ...
    @property
    def support(self) -> _F64: ...
    @property
    def measured_attitude(self) -> _F64 | None: ...
    @property
    def attitude_rejected(self) -> str | None: ...
    @property
    def attitude_rejected_reason(self) -> str | None: ...
    @property
    def attitudes_rejected(self) -> int: ...
    weighing: bool
    @property
    def loads(self) -> _F64: ...
    @property
    def load_shares(self) -> _F64: ...
    @property
    def handover(self) -> npt.NDArray[np.bool_]: ...
    @property
    def lifted(self) -> bool: ...
    @property
    def load_rejected(self) -> str | None: ...
    @property
    def load_rejected_reason(self) -> str | None: ...
    @property
    def loads_rejected(self) -> int: ...
    heading_error: float
    @property
    def step_refused(self) -> str | None: ...
    @property
    def step_refused_reason(self) -> str | None: ...
    @property
    def step_refused_at(self) -> tuple[int, float, float, float, float, float] | None: ...
    stalled_s: float
    @property
    def stalled_reason(self) -> str | None: ...
    sensing: bool
    ground_height: float
    @property
    def searching(self) -> npt.NDArray[np.bool_]: ...
    @property
    def levelling(self) -> LevellingState: ...

class LevellingState:
    enabled: bool
    measured: bool
    error: tuple[float, float, float]
    integral: tuple[float, float, float]
    correction: tuple[float, float, float]
    limited: tuple[bool, bool, bool]
    up: tuple[float, float, float]

DEFAULT_MAX_JOINT_SPEED: float

class Controller:
    def __init__(
        self,
        robot: Robot,
        correction: str,
        gait: str,
        duty: float | None,
        rate: float,
        cycle_time: float,
        step_height: float,
        stance_height: float,
        footholds: _F64,
        limits: dict[str, object] | None = None,
        level: bool = False,
        max_joint_speed: float | None = None,
        levelling: dict[str, object] | None = None,
        sag: tuple[float, tuple[float, float, float, float], tuple[float, float, float], float] | None = None,
    ) -> None: ...
    def step(self, command: Command, attitude: object = None, contacts: object = None,
             loads: object = None) -> _F64: ...
    @property
    def state(self) -> ControllerState: ...
    @property
    def limits(self) -> dict[str, float | tuple[float, float]]: ...
    def posture_ranges(self) -> dict[str, tuple[float, float]]: ...
    @property
    def levelling(self) -> dict[str, object]: ...
    rate: float
    n_legs: int
    leg_names: list[str]
