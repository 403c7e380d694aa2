"""A simple attitude sensor (IMU) on the simulated body: truth + bias + noise.

The reading is a rotation matrix (and its quaternion); conversion to the paper's
Euler angles (heading, roll, pitch) belongs to the core's rotation module,
exposed as `hexapose.Pose.from_rotation(R).euler("paper")`, and is not done here.

Error model, per reading k:

    R_meas = R_WB Exp(e_k),   e_k = A (bias + sigma * n_k),   n_k ~ N(0, I_3)

`bias` and `sigma` are given per axis in the paper's order (heading, roll, pitch)
and A maps them onto body axes: heading about +z, roll about +x (forward),
pitch about -y (the paper's pitch, R_WB = Rz(a) Rx(b) Ry(-g), MATH.md section 3).
For small errors near level this adds them to the three Euler angles. Exp is
MuJoCo's axis-angle to quaternion conversion. The gyro (angular velocity) is
passed through without error; the scenarios have no setting for it.
Noise comes from a numpy Generator seeded from the settings, so a run is
repeatable bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

__all__ = ["ImuSettings", "ImuReading", "Imu"]

# columns: body-frame axes of the (heading, roll, pitch) errors
_PAPER_AXES_IN_B = np.array([
    [0.0, 1.0, 0.0],
    [0.0, 0.0, -1.0],
    [1.0, 0.0, 0.0],
])


@dataclass(frozen=True)
class ImuSettings:
    """Attitude error model; angles in degrees only here, at the file edge."""

    noise_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """deg, standard deviation per reading, (heading, roll, pitch), >= 0."""
    bias_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """deg, constant offset, (heading, roll, pitch)."""
    seed: int = 0
    """Seed of the noise generator."""

    def __post_init__(self) -> None:
        for name in ("noise_deg", "bias_deg"):
            v = getattr(self, name)
            if len(v) != 3 or not all(math.isfinite(x) for x in v):
                raise ValueError(f"ImuSettings.{name} must be 3 finite numbers, got {v!r}")
        if min(self.noise_deg) < 0.0:
            raise ValueError(f"ImuSettings.noise_deg must be >= 0, got {self.noise_deg!r}")


@dataclass(frozen=True, eq=False)
class ImuReading:
    """One IMU sample."""

    time: float
    """s, simulated time of the sample."""
    R_WB: np.ndarray
    """(3, 3) measured body rotation in W."""
    quat_wxyz: np.ndarray
    """(4,) the same rotation as a unit quaternion, order (w, x, y, z)."""
    angular_velocity_B: np.ndarray
    """(3,) rad/s, body frame B."""


@dataclass
class Imu:
    """Reads a `SimRobot`'s body attitude with the error model of `settings`."""

    settings: ImuSettings = field(default_factory=ImuSettings)

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.settings.seed)
        self._bias = np.radians(np.asarray(self.settings.bias_deg, dtype=np.float64))
        self._sigma = np.radians(np.asarray(self.settings.noise_deg, dtype=np.float64))
        self._exact = not (np.any(self._bias) or np.any(self._sigma))

    def reset(self) -> None:
        """Restart the noise sequence from the seed."""
        self._rng = np.random.default_rng(self.settings.seed)

    def read(self, robot) -> ImuReading:
        """Sample the IMU on `robot` (a `SimRobot`) now."""
        quat_true = robot.body_quat_wxyz()
        omega_B = robot.body_angular_velocity()
        if self._exact:
            quat = quat_true
        else:
            # a draw every reading, even on noiseless axes, keeps the sequence of
            # one axis independent of the other axes' settings
            error_paper = self._bias + self._sigma * self._rng.standard_normal(3)
            e_B = _PAPER_AXES_IN_B @ error_paper
            angle = float(np.linalg.norm(e_B))
            quat_error = np.array([1.0, 0.0, 0.0, 0.0])
            if angle > 0.0:
                mujoco.mju_axisAngle2Quat(quat_error, e_B / angle, angle)
            quat = np.empty(4)
            mujoco.mju_mulQuat(quat, quat_true, quat_error)
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, quat)
        return ImuReading(time=robot.time, R_WB=R.reshape(3, 3), quat_wxyz=quat,
                          angular_velocity_B=omega_B)
