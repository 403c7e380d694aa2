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

A sensor like a real one (`measure_series`, over a recorded motion) adds:
- a random bias: bias + bias_sigma * b, b ~ N(0, I_3) drawn once per seed (the same for
  every run with that seed: one sensor, one session), from its own stream; with
  `bias_per_run`, anew for every run;
- an output rate: readings are made at t_j = j / rate (MuJoCo's clock) and held until the
  next one (sample and hold), each with its own noise draw;
- a latency: the reading made at t_j shows the body at t_j - latency (the latest recorded
  state at or before it; before the first, the first);
- a drift: a bias drift_deg_s x t growing with the reading's time t (a gyro's integrated bias);
- a resolution: each reading's (heading, roll, pitch) rounded to a multiple of it (the core
  converts; the sensor rounds its own Euler angles, whose order differs slightly from the
  paper's, which at these small angles changes the rounding by far less than a step).
`read` (one live reading) has the noise and fixed bias only, and refuses the rest.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

__all__ = ["ImuSettings", "ImuReading", "Imu", "ImuStream"]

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
    bias_sigma_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """deg, >= 0: standard deviation of a random bias drawn once per seed, added to
    `bias_deg`."""
    resolution_deg: float = 0.0
    """deg, >= 0: readings are rounded to multiples of it (0: not rounded)."""
    rate: float = 0.0
    """Hz, >= 0: readings per second, each held until the next (0: one at every sample)."""
    latency: float = 0.0
    """s, >= 0: a reading shows the body this long before it is made."""
    bias_per_run: bool = False
    """Draw the random bias anew for every run of a seed (the sensor re-mounted or the robot
    re-placed between runs) instead of once per seed."""
    drift_deg_s: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """deg/s, (heading, roll, pitch): a bias that grows with time, drift x t at the reading's
    instant (MuJoCo's clock; a gyro's bias integrated, as in the heading of a sensor without a
    magnetometer)."""

    @property
    def is_live(self) -> bool:
        """Whether `Imu.read` can produce it (noise and a fixed bias only)."""
        return not (any(self.bias_sigma_deg) or self.resolution_deg or self.rate or self.latency
                    or any(self.drift_deg_s))

    def __post_init__(self) -> None:
        for name in ("noise_deg", "bias_deg", "bias_sigma_deg", "drift_deg_s"):
            v = getattr(self, name)
            if len(v) != 3 or not all(math.isfinite(x) for x in v):
                raise ValueError(f"ImuSettings.{name} must be 3 finite numbers, got {v!r}")
        if min(self.noise_deg) < 0.0:
            raise ValueError(f"ImuSettings.noise_deg must be >= 0, got {self.noise_deg!r}")
        if min(self.bias_sigma_deg) < 0.0:
            raise ValueError(f"ImuSettings.bias_sigma_deg must be >= 0, got {self.bias_sigma_deg!r}")
        for name in ("resolution_deg", "rate", "latency"):
            x = getattr(self, name)
            if not (math.isfinite(x) and x >= 0.0):
                raise ValueError(f"ImuSettings.{name} must be finite and >= 0, got {x!r}")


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
        self._live = self.settings.is_live  # (asked at every reading)

    def reset(self) -> None:
        """Restart the noise sequence from the seed."""
        self._rng = np.random.default_rng(self.settings.seed)

    def read(self, robot) -> ImuReading:
        """Sample the IMU on `robot` (a `SimRobot`) now."""
        if not self._live:
            raise ValueError("ImuSettings with a random bias, rate, latency or resolution need "
                             "the recorded motion: use Imu.measure_series")
        quat_true = robot.body_quat_wxyz()
        omega_B = robot.body_angular_velocity()
        if self._exact:
            quat = quat_true
        else:
            # a draw every reading, even on noiseless axes, keeps the sequence of
            # one axis independent of the other axes' settings
            quat = _with_error(quat_true, self._bias + self._sigma * self._rng.standard_normal(3))
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, quat)
        return ImuReading(time=robot.time, R_WB=R.reshape(3, 3), quat_wxyz=quat,
                          angular_velocity_B=omega_B)

    def bias(self, run: int = 0) -> np.ndarray:
        """(3,) rad, (heading, roll, pitch): the bias of run `run` of this seed, the fixed bias
        plus the random one (the seed's, or the run's with `bias_per_run`)."""
        s = self.settings
        key = [s.seed, _BIAS_STREAM, run] if s.bias_per_run else [s.seed, _BIAS_STREAM]
        random = np.radians(np.asarray(s.bias_sigma_deg)) * np.random.default_rng(key).standard_normal(3)
        return self._bias + random

    def measure_series(self, times: np.ndarray, R_WB: np.ndarray, run: int = 0) -> np.ndarray:
        """(K, 3, 3): the sensor's readings at the K sample `times` (s, increasing, MuJoCo's
        clock) of a motion whose true body rotations are `R_WB` (K, 3, 3), with the whole
        error model of the module doc. `run` numbers the runs made with one seed: each gets
        its own noise (run 0 the sequence `read` gives), all the seed's bias."""
        s = self.settings
        times = np.asarray(times, dtype=np.float64)
        R_WB = np.asarray(R_WB, dtype=np.float64)
        K = len(times)
        if R_WB.shape != (K, 3, 3):
            raise ValueError(f"R_WB must be ({K}, 3, 3) for {K} times, got {R_WB.shape}")
        if s.rate > 0.0:
            # the sensor's own output instants; the reading at a sample is the latest one
            j = np.floor(times * s.rate + 1e-9).astype(np.int64)
            outputs, reading_of_sample = np.unique(j, return_inverse=True)
            made_at = outputs / s.rate
        else:
            made_at, reading_of_sample = times, np.arange(K)
        # the state each reading shows: the latest sample at or before made_at - latency
        shown = np.clip(np.searchsorted(times, made_at - s.latency + 1e-9, side="right") - 1, 0, K - 1)
        noise_rng = np.random.default_rng(s.seed if run == 0 else [s.seed, _NOISE_STREAM, run])
        errors = self.bias(run) + self._sigma * noise_rng.standard_normal((len(made_at), 3))
        if any(s.drift_deg_s):
            errors = errors + np.radians(np.asarray(s.drift_deg_s)) * np.asarray(made_at, dtype=np.float64)[:, None]
        R_out = np.empty((len(made_at), 3, 3))
        quat_true = np.empty(4)
        R = np.empty(9)
        for i, k in enumerate(shown.tolist()):
            if not np.any(errors[i]):
                R_out[i] = R_WB[k]  # exact: the truth itself, bit for bit
                continue
            mujoco.mju_mat2Quat(quat_true, R_WB[k].reshape(9))
            mujoco.mju_quat2Mat(R, _with_error(quat_true, errors[i]))
            R_out[i] = R.reshape(3, 3)
        if s.resolution_deg > 0.0:
            R_out = _rounded(R_out, math.radians(s.resolution_deg))
        return R_out[reading_of_sample]


_BIAS_STREAM = 1
_NOISE_STREAM = 2
"""Seed-sequence keys of the random bias and of the noise of runs after the first."""


def _with_error(quat_true: np.ndarray, error_paper: np.ndarray) -> np.ndarray:
    """The quaternion of R_WB Exp(A error), error (heading, roll, pitch) rad."""
    e_B = _PAPER_AXES_IN_B @ error_paper
    angle = float(np.linalg.norm(e_B))
    quat_error = np.array([1.0, 0.0, 0.0, 0.0])
    if angle > 0.0:
        mujoco.mju_axisAngle2Quat(quat_error, e_B / angle, angle)
    quat = np.empty(4)
    mujoco.mju_mulQuat(quat, quat_true, quat_error)
    return quat


def _rounded(R: np.ndarray, step: float) -> np.ndarray:
    """(M, 3, 3): each rotation with its paper Euler angles rounded to multiples of `step` rad
    (the conversions are the core's)."""
    from .. import _core

    angles = np.round(_core.matrices_to_euler(R, "paper") / step) * step
    return np.stack([_core.euler_to_matrix(a, "paper") for a in angles])


class ImuStream:
    """The sensor of `Imu.measure_series` read live: the body's true attitude is `observe`d as
    the simulation runs (at every physics step, or every control tick), and `reading(t)` gives
    the sensor's output at time t with the whole error model (random bias of the seed, noise
    per output, output rate with sample and hold, latency, resolution). Fed the samples of a
    series and read at its times it gives `measure_series`'s readings to the bit (tested), so a
    drive with the hardware-like sensor sees what the experiment's sensor sees.

    Each sensor output j (made at t_j = j / rate, or at every reading with rate 0) draws its
    noise once, in the order the outputs are first read, from the stream `measure_series` uses
    for `run`; readings within one output period return the same held reading."""

    def __init__(self, settings: ImuSettings, run: int = 0) -> None:
        s = settings
        self.settings = s
        imu = Imu(s)
        self._bias = imu.bias(run)
        self._sigma = imu._sigma
        self._noise = np.random.default_rng(s.seed if run == 0 else [s.seed, _NOISE_STREAM, run])
        self._times: list[float] = []
        self._R: list[np.ndarray] = []
        self._output: int | None = None
        self._held: np.ndarray | None = None

    def observe(self, t: float, R_WB: np.ndarray) -> None:
        """The body's true rotation at simulated time t (s, increasing)."""
        if self._times and t < self._times[-1]:
            raise ValueError(f"ImuStream.observe: time {t!r} s is before the last one {self._times[-1]!r} s")
        self._times.append(float(t))
        self._R.append(np.array(R_WB, dtype=np.float64))
        # keep what a latency can still reach (two output periods of margin)
        horizon = self.settings.latency + 2.0 / self.settings.rate if self.settings.rate > 0 else self.settings.latency
        # the samples before the latest one at or before t - horizon can no longer be shown
        cut = bisect.bisect_right(self._times, t - horizon - 1e-9) - 1
        if cut > 64:
            del self._times[:cut]
            del self._R[:cut]

    def reading(self, t: float) -> np.ndarray:
        """(3, 3) the sensor's reading of R_WB at time t (s), from what was observed up to t."""
        if not self._times:
            raise ValueError("ImuStream.reading before any observe")
        s = self.settings
        if s.rate > 0.0:
            j = int(math.floor(t * s.rate + 1e-9))
            if j == self._output and self._held is not None:
                return self._held.copy()
            made_at = j / s.rate
        else:
            j, made_at = None, t
        k = bisect.bisect_right(self._times, made_at - s.latency + 1e-9) - 1
        R_true = self._R[max(k, 0)]
        error = self._bias + self._sigma * self._noise.standard_normal(3)
        if any(s.drift_deg_s):
            error = error + np.radians(np.asarray(s.drift_deg_s)) * made_at
        if not np.any(error):
            R = R_true.copy()
        else:
            quat_true = np.empty(4)
            mujoco.mju_mat2Quat(quat_true, R_true.reshape(9))
            flat = np.empty(9)
            mujoco.mju_quat2Mat(flat, _with_error(quat_true, error))
            R = flat.reshape(3, 3)
        if s.resolution_deg > 0.0:
            R = _rounded(R[None], math.radians(s.resolution_deg))[0]
        self._output, self._held = j, R
        return R.copy()
