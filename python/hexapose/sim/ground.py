"""The simulated ground: flat, or flat then a ramp and/or a step up (issue 11, item 6), and/or a
patch of paving stones of random heights (issue 17: a garden path).

The ground is the union of solids, each a MuJoCo geom that collides with the feet only:

    flat   the plane z = 0 (geom "ground"), always;
    ramp   a plane through (ramp_start, 0, 0) rising along +x at `slope` (geom "ground_ramp"):
           the surface is z = max(0, (x - ramp_start) tan(slope)), as a MuJoCo plane is a
           half-space and the union of the two half-spaces is the solid under that surface;
    step   a box whose top is at z = step_height for x >= step_start, over the whole width
           (geom "ground_step");
    stones square stones of side `stone_size` laid edge to edge from x = stones_start over
           `stones_length` and |y| <= `STONES_HALF_WIDTH`, each a box from z = 0 up to its own
           height, drawn uniformly in [0, stones_height] from `stones_seed` (geoms
           "ground_stone_<i>_<j>", i along x, j along y): a path whose every stone is a small
           step up or down from the next, with edges a foot can land on.

Only ground that rises away from the flat part can be made of half-spaces and boxes this way
(a ramp down would need their intersection), so the slope and the step height are >= 0. The
surface's height and normal at a point are `height_at` and `normal_at`, which the tests check
against MuJoCo's own ray casts of the generated model.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

__all__ = ["GroundSettings", "GROUND_RAMP_GEOM", "GROUND_STEP_GEOM", "GROUND_STONE_GEOM", "MAX_SLOPE",
           "MAX_STEP_HEIGHT", "MAX_STONES_HEIGHT", "STONE_SIZE_RANGE", "STONES_HALF_WIDTH"]

GROUND_RAMP_GEOM = "ground_ramp"
GROUND_STEP_GEOM = "ground_step"
GROUND_STONE_GEOM = "ground_stone"
"""the stones' geoms are named this, then _<i>_<j>"""
MAX_SLOPE = math.radians(30.0)
"""rad: beyond it the feet slide at any friction a scenario may plausibly give (tan 30 deg =
0.58) and the legs do not reach."""
MAX_STEP_HEIGHT = 0.2
"""m: a step higher than a leg is long is a wall."""
MAX_STONES_HEIGHT = 0.1
"""m: the highest a stone may be drawn; beyond, the path is a field of steps no leg reaches."""
STONE_SIZE_RANGE = (0.02, 1.0)
"""m: a stone's side; below 2 cm it is narrower than two feet, above 1 m a slab."""
STONES_HALF_WIDTH = 0.35
"""m: the path's half width, about twice the paper's hexapod's stance (feet at |y| 0.19 m)."""
MAX_STONES = 4000
"""the most stones of a path (MuJoCo geoms; a 1.2 m path of 0.1 m stones has 84)."""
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
    stones_height: float = 0.0
    """m, >= 0 and <= `MAX_STONES_HEIGHT`: the highest a stone may be (0: no stones)."""
    stones_start: float = 0.0
    """m, x where the stones begin."""
    stones_length: float = 1.2
    """m, > 0: how far along +x they go (whole stones: rounded up to one)."""
    stone_size: float = 0.1
    """m, in `STONE_SIZE_RANGE`: a stone's side."""
    stones_seed: int = 0
    """the stones' heights are drawn from this seed (numpy's default generator)."""

    def __post_init__(self) -> None:
        for field in ("slope", "ramp_start", "step_height", "step_start", "stones_height",
                      "stones_start", "stones_length", "stone_size"):
            x = getattr(self, field)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ValueError(f"GroundSettings.{field} must be a finite number, got {x!r}")
        if isinstance(self.stones_seed, bool) or not isinstance(self.stones_seed, int) or self.stones_seed < 0:
            raise ValueError(f"GroundSettings.stones_seed must be an integer >= 0, got {self.stones_seed!r}")
        if not 0.0 <= self.stones_height <= MAX_STONES_HEIGHT:
            raise ValueError(f"GroundSettings.stones_height must be in [0, {MAX_STONES_HEIGHT:g}] m (0: no "
                             f"stones), got {self.stones_height!r}")
        if not STONE_SIZE_RANGE[0] <= self.stone_size <= STONE_SIZE_RANGE[1]:
            raise ValueError(f"GroundSettings.stone_size must be in [{STONE_SIZE_RANGE[0]:g}, "
                             f"{STONE_SIZE_RANGE[1]:g}] m, got {self.stone_size!r}")
        if not self.stones_length > 0.0:
            raise ValueError(f"GroundSettings.stones_length must be > 0 m, got {self.stones_length!r}")
        n_x, n_y = self._stone_counts()
        if n_x * n_y > MAX_STONES:
            raise ValueError(f"GroundSettings: {n_x} x {n_y} stones of {self.stone_size:g} m is more than "
                             f"{MAX_STONES}: larger stones or a shorter path (stones_length)")
        if not 0.0 <= self.slope <= MAX_SLOPE:
            raise ValueError(f"GroundSettings.slope must be in [0, {MAX_SLOPE!r}] rad (0 to 30 deg, "
                             f"rising along +x), got {self.slope!r}")
        if not 0.0 <= self.step_height <= MAX_STEP_HEIGHT:
            raise ValueError(f"GroundSettings.step_height must be in [0, {MAX_STEP_HEIGHT:g}] m (a step "
                             f"up), got {self.step_height!r}")

    @property
    def is_flat(self) -> bool:
        return self.slope == 0.0 and self.step_height == 0.0 and self.stones_height == 0.0

    def _stone_counts(self) -> tuple[int, int]:
        """(along x, along y): whole stones over the length and the width."""
        # (a length of 1e308 m overflows the count as a float: a count beyond MAX_STONES is
        # refused whatever it is)
        return (max(1, math.ceil(min(self.stones_length / self.stone_size, 1e12) - 1e-9)),
                max(1, math.ceil(2.0 * STONES_HALF_WIDTH / self.stone_size - 1e-9)))

    def stone_heights(self) -> np.ndarray:
        """(along x, along y) m: each stone's height, [0, stones_height], from `stones_seed`
        (empty without stones; read-only, drawn once per settings: `height_at` and `normal_at`
        are asked for every foot of every frame the page is sent). Stone (i, j) covers x in
        stones_start + [i, i + 1) stone_size and y in -`STONES_HALF_WIDTH` + [j, j + 1)
        stone_size."""
        return self._stone_heights

    @functools.cached_property
    def _stone_heights(self) -> np.ndarray:
        # (a frozen dataclass's cached_property writes the instance's __dict__, not a field)
        if self.stones_height == 0.0:
            heights = np.zeros((0, 0))
        else:
            heights = np.random.default_rng(self.stones_seed).uniform(0.0, self.stones_height, self._stone_counts())
        heights.setflags(write=False)
        return heights

    def _stone_at(self, x: float, y: float) -> tuple[int, int] | None:
        if self.stones_height == 0.0:
            return None
        n_x, n_y = self._stone_counts()
        i = math.floor((x - self.stones_start) / self.stone_size)
        j = math.floor((y + STONES_HALF_WIDTH) / self.stone_size)
        return (i, j) if 0 <= i < n_x and 0 <= j < n_y else None

    def height_at(self, x: float, y: float = 0.0) -> float:
        """m, the ground's surface height at (x, y) in W."""
        z = 0.0
        if self.slope > 0.0:
            z = max(z, (x - self.ramp_start) * math.tan(self.slope))
        if self.step_height > 0.0 and x >= self.step_start:
            z = max(z, self.step_height)
        stone = self._stone_at(x, y)
        if stone is not None:
            z = max(z, float(self.stone_heights()[stone]))
        return z

    def normal_at(self, x: float, y: float = 0.0) -> np.ndarray:
        """(3,) the surface's unit normal at (x, y), pointing out of the ground (at an edge:
        the normal of the piece that is highest)."""
        flat = np.array([0.0, 0.0, 1.0])
        if self.step_height > 0.0 and x >= self.step_start and self.height_at(x, y) == self.step_height:
            return flat
        stone = self._stone_at(x, y)
        if stone is not None and self.height_at(x, y) == float(self.stone_heights()[stone]):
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
        half = 0.5 * self.stone_size
        for (i, j), h in np.ndenumerate(self.stone_heights()):
            if h <= 0.0:
                continue  # (a stone of height 0 is the flat ground)
            x = self.stones_start + (i + 0.5) * self.stone_size
            y = -STONES_HALF_WIDTH + (j + 0.5) * self.stone_size
            out.append({"name": f"{GROUND_STONE_GEOM}_{i}_{j}", "type": "box",
                        "size": f"{half!r} {half!r} {0.5 * float(h)!r}",
                        "pos": f"{float(x)!r} {float(y)!r} {0.5 * float(h)!r}"})
        return out
