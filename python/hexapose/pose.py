"""Body poses: `Pose(position, rotation)`, with Euler angles in either convention.

Conventions (docs/conventions.md, MATH.md section 3), angles in the order their name says:
- "ypr":   (yaw, pitch, roll),     R = Rz(yaw) Ry(pitch) Rx(roll)   (the default)
- "paper": (heading, roll, pitch), R = Rz(heading) Rx(roll) Ry(-pitch), the paper's eq. 20 in
  our axes (x forward, y left, z up). Any attitude shown next to the paper's numbers uses it.
The conversions are the Rust core's; this module only checks and carries arrays.

A pose's numbers live in a `_core.Pose` (crates/hexapose-py/src/pose.rs), which the bindings'
solves read directly, so making a pose and solving it from Python costs about as much as the
solve (issue 11). Its constructors check the inputs callers pass most often (lists, tuples,
float64 arrays) in Rust and give None for anything else; this module then converts with numpy
and names the problem, so every input is checked and every error message is this module's.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from . import _core
from .errors import HexaposeError, ShapeError

__all__ = ["Pose", "Convention", "CONVENTIONS"]

Convention = Literal["ypr", "paper"]
CONVENTIONS: tuple[str, ...] = ("ypr", "paper")


def _vector3(name: str, value: object) -> np.ndarray:
    array = np.array(value, dtype=np.float64)
    if array.shape != (3,):
        raise ShapeError(f"{name} must have shape (3,), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise HexaposeError(f"{name} must be finite, got {array.tolist()}")
    return array


def _check_convention(convention: str) -> None:
    if convention not in CONVENTIONS:
        raise HexaposeError(f"unknown Euler convention {convention!r}; expected one of {', '.join(CONVENTIONS)}")


def _refuse(position: object, rotation: object) -> tuple[np.ndarray, np.ndarray]:
    """`position` and `rotation` as float64 arrays, or the error that says what is wrong with
    them (shape, finite); whether the rotation is one is `_core.Pose.checked`'s test."""
    p = _vector3("position", position)
    r = np.eye(3) if rotation is None else np.array(rotation, dtype=np.float64)
    if r.shape != (3, 3):
        raise ShapeError(f"rotation must have shape (3, 3), got {r.shape}")
    if not np.all(np.isfinite(r)):
        raise HexaposeError("rotation must be finite")
    return p, r


class Pose:
    """A rigid body pose X_WB: `position` (3,) m, the body origin (COG) in the world, and
    `rotation` (3, 3), R_WB, whose columns are the body axes in the world. Both read-only."""

    __slots__ = ("_native",)

    _native: _core.Pose

    def __init__(self, position: object, rotation: object = None) -> None:
        native = _native_checked(position, rotation)
        if native is None:  # not a plain list/tuple/float64 array, or a check failed: say which
            native = _core.Pose.checked(*_refuse(position, rotation))
            if native is None:
                # a rotation matrix, not Euler angles or a scaled matrix: R^T R = I, det R = +1
                raise HexaposeError("rotation is not a rotation matrix (R^T R != I or det R < 0)")
        _set_native(self, native)

    @property
    def position(self) -> np.ndarray:
        """(3,) m, W: the body origin (COG); read-only."""
        return self._native.position

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3), R_WB: the body axes in the world as columns; read-only."""
        return self._native.rotation

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Pose is immutable; make a new one")

    def __delattr__(self, name: str) -> None:
        raise AttributeError("Pose is immutable; make a new one")

    def __reduce__(self) -> tuple[type["Pose"], tuple[np.ndarray, np.ndarray]]:
        # pickle and copy make a new pose from the arrays (the native pose is not picklable)
        return type(self), (self.position, self.rotation)

    @classmethod
    def from_euler(
        cls,
        position: object,
        angles: object,
        convention: Convention = "ypr",
        degrees: bool = False,
    ) -> "Pose":
        """A pose from a position (3,) m and Euler angles (3,) in `convention` order,
        rad (or deg with `degrees=True`)."""
        # the core's matrix is a rotation by construction: no orthogonality test for it
        native = _native_from_euler(position, angles, convention, degrees)
        if native is not None:
            pose = _new(cls)
            _set_native(pose, native)
            return pose
        _check_convention(convention)
        a = _vector3("angles", angles)
        if degrees:
            a = np.radians(a)
        return cls(position, _core.euler_to_matrix(a, convention))

    @classmethod
    def from_rotvec(cls, position: object, rotvec: object) -> "Pose":
        """A pose from a position (3,) m and a rotation vector (3,): axis times angle, rad."""
        native = _core.Pose.from_rotvec(position, rotvec)
        if native is not None:
            pose = _new(cls)
            _set_native(pose, native)
            return pose
        return cls(position, _core.rotvec_to_matrix(_vector3("rotvec", rotvec)))

    def euler(self, convention: Convention = "ypr", degrees: bool = False) -> np.ndarray:
        """Euler angles (3,) in `convention` order, rad (or deg)."""
        _check_convention(convention)
        angles = _core.matrices_to_euler(self.rotation[None], convention)[0]
        return np.degrees(angles) if degrees else angles

    def rotvec(self) -> np.ndarray:
        """The rotation vector (3,) of R_WB: axis times angle, rad, angle in [0, pi]."""
        return _core.matrix_to_rotvec(self.rotation)

    def __repr__(self) -> str:
        p = ", ".join(f"{x:.4f}" for x in self.position)
        a = ", ".join(f"{x:.3f}" for x in self.euler("paper", degrees=True))
        return f"Pose(position=[{p}] m, paper heading/roll/pitch=[{a}] deg)"


# bound once: a pose per control step should not pay for the lookups
_native_checked = _core.Pose.checked
_native_from_euler = _core.Pose.from_euler
_new = object.__new__
# the slot's own setter, past Pose.__setattr__ (which refuses every assignment)
_set_native = Pose._native.__set__  # type: ignore[attr-defined]
