"""The simulated ground: flat, or flat then a ramp and/or a step up (issue 11, item 6).

The ground is the union of solids, each a MuJoCo geom that collides with the feet only:

    flat   the plane z = 0 (geom "ground"), always;
    ramp   a plane through (ramp_start, 0, 0) rising along +x at `slope` (geom "ground_ramp"):
           the surface is z = max(0, (x - ramp_start) tan(slope)), as a MuJoCo plane is a
           half-space and the union of the two half-spaces is the solid under that surface;
    step   a box whose top is at z = step_height for x >= step_start, over the whole width
           (geom "ground_step").

Only ground that rises away from the flat part can be made of half-spaces and boxes this way
(a ramp down would need their intersection), so the slope and the step height are >= 0. The
surface's height and normal at a point are `height_at` and `normal_at`, which the tests check
against MuJoCo's own ray casts of the generated model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["GroundSettings", "GROUND_RAMP_GEOM", "GROUND_STEP_GEOM", "MAX_SLOPE", "MAX_STEP_HEIGHT"]

GROUND_RAMP_GEOM = "ground_ramp"
GROUND_STEP_GEOM = "ground_step"
MAX_SLOPE = math.radians(30.0)
"""rad: beyond it the feet slide at any friction a scenario may plausibly give (tan 30 deg =
0.58) and the legs do not reach."""
MAX_STEP_HEIGHT = 0.2
"""m: a step higher than a leg is long is a wall."""
# the step's box: half its length along x and half its width along y, m (the scene's extent)
_STEP_HALF_LENGTH = 50.0
_STEP_HALF_WIDTH = 50.0


@dataclass(frozen=True)
class GroundSettings:
    """Where the ground rises; the default is flat ground z = 0 everywhere."""

    slope: float = 0.0
    """rad, >= 0 and <= `MAX_SLOPE`: the ramp's slope, rising along +x (0: no ramp)."""
    ramp_start: float = 0.0
    """m, x where the ramp leaves the flat ground."""
    step_height: float = 0.0
    """m, >= 0 and <= `MAX_STEP_HEIGHT`: the height of a step up (0: no step)."""
    step_start: float = 0.0
    """m, x of the step's edge."""

    def __post_init__(self) -> None:
        for field in ("slope", "ramp_start", "step_height", "step_start"):
            x = getattr(self, field)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ValueError(f"GroundSettings.{field} must be a finite number, got {x!r}")
        if not 0.0 <= self.slope <= MAX_SLOPE:
            raise ValueError(f"GroundSettings.slope must be in [0, {MAX_SLOPE!r}] rad (0 to 30 deg, "
                             f"rising along +x), got {self.slope!r}")
        if not 0.0 <= self.step_height <= MAX_STEP_HEIGHT:
            raise ValueError(f"GroundSettings.step_height must be in [0, {MAX_STEP_HEIGHT:g}] m (a step "
                             f"up), got {self.step_height!r}")

    @property
    def is_flat(self) -> bool:
        return self.slope == 0.0 and self.step_height == 0.0

    def height_at(self, x: float, y: float = 0.0) -> float:
        """m, the ground's surface height at (x, y) in W."""
        z = 0.0
        if self.slope > 0.0:
            z = max(z, (x - self.ramp_start) * math.tan(self.slope))
        if self.step_height > 0.0 and x >= self.step_start:
            z = max(z, self.step_height)
        return z

    def normal_at(self, x: float, y: float = 0.0) -> np.ndarray:
        """(3,) the surface's unit normal at (x, y), pointing out of the ground (at an edge:
        the normal of the piece that is highest)."""
        flat = np.array([0.0, 0.0, 1.0])
        if self.step_height > 0.0 and x >= self.step_start and self.height_at(x, y) == self.step_height:
            return flat
        if self.slope > 0.0 and x > self.ramp_start:
            return self.ramp_normal()
        return flat

    def ramp_normal(self) -> np.ndarray:
        """(3,) the ramp's unit normal, (-sin slope, 0, cos slope)."""
        return np.array([-math.sin(self.slope), 0.0, math.cos(self.slope)])

    def geoms(self) -> list[dict[str, str]]:
        """The MJCF attributes of the ramp's and the step's geoms (none on flat ground), without
        the contact attributes `sim/mjcf.py` adds."""
        out = []
        if self.slope > 0.0:
            # a plane's normal is its local z: turned about y by -slope, z goes to the ramp's
            # normal (-sin, 0, cos)
            out.append({"name": GROUND_RAMP_GEOM, "type": "plane", "size": "0 0 0.05",
                        "pos": f"{float(self.ramp_start)!r} 0.0 0.0",
                        "euler": f"0.0 {-float(self.slope)!r} 0.0"})
        if self.step_height > 0.0:
            half_z = 0.5 * self.step_height
            out.append({"name": GROUND_STEP_GEOM, "type": "box",
                        "size": f"{_STEP_HALF_LENGTH!r} {_STEP_HALF_WIDTH!r} {half_z!r}",
                        "pos": f"{float(self.step_start) + _STEP_HALF_LENGTH!r} 0.0 {half_z!r}"})
        return out
