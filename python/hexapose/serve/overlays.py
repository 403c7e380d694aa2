"""Where the page draws its overlays: on the simulated ground, not on the controller's plane.

The controller's contacts, support polygon and COG ground projection are in its world W, whose
ground is the plane under its stance feet: on a ramp or a step that plane is not the simulated
ground, and the overlays drawn there were 54-62 mm under a 10 deg ramp, hidden by it. With the
simulated body the page is sent, instead:

- each foot's contact: the lowest point of the simulated foot (its centre less the foot's
  radius along the ground's normal under it), so a stance foot's marker is where it touches
  the ground and a swinging foot's is under the foot in the air;
- the support polygon: each vertex (one of the controller's stance contacts) at that foot's
  simulated contact, so the polygon's corners are the feet's (the controller's own are on its
  plane, whose lengths on a ramp are the ramp's);
- the COG's projection: the simulated body's COG, along gravity (vertically) onto the plane
  fitted to the stance feet's contacts (least squares, z = a x + b y + c: the ground the
  support stands on; on one plane, that plane).

On flat ground all of it is z = 0 as before. A real robot (no simulation) has no known ground:
its overlays stay on the controller's plane.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["on_ground", "feet_on_ground", "cog_on_plane"]


def feet_on_ground(body: Any, foot_radius: float) -> np.ndarray | None:
    """(n_legs, 3) each simulated foot's lowest point in W (module doc), or None without a
    simulation."""
    sim = getattr(body, "sim", None)
    if sim is None:
        return None
    ground = sim.settings.ground
    centres = np.array(sim.data.geom_xpos[sim.foot_geom_ids], dtype=float)
    if ground.is_flat:  # every normal is z (the frame's cost: 50 a second)
        centres[:, 2] -= foot_radius
        return centres
    for i, (x, y, _z) in enumerate(centres.tolist()):
        centres[i] -= foot_radius * ground.normal_at(x, y)
    return centres


def cog_on_plane(cog_xy: np.ndarray, vertices: np.ndarray) -> float:
    """The height of the plane fitted to `vertices` (k, 3) at `cog_xy` (module doc); with fewer
    than three vertices, or all on one line, their mean height."""
    if len(vertices) == 0:
        return 0.0
    pts = np.asarray(vertices, dtype=float).tolist()
    if len(pts) >= 3:
        # least squares by its normal equations about the vertices' centroid (as well
        # conditioned as the footprint is wide), in floats: six points, 50 times a second
        n = len(pts)
        cx, cy, cz = (sum(p[i] for p in pts) / n for i in range(3))
        d = [(x - cx, y - cy, z - cz) for x, y, z in pts]
        sxx, syy = sum(u * u for u, _, _ in d), sum(v * v for _, v, _ in d)
        sxy = sum(u * v for u, v, _ in d)
        sxz, syz = sum(u * w for u, _, w in d), sum(v * w for _, v, w in d)
        det = sxx * syy - sxy * sxy
        if det > 1e-12 * (sxx + syy) ** 2 and det > 0.0:
            a = (sxz * syy - syz * sxy) / det
            b = (syz * sxx - sxz * sxy) / det
            return float(cz + a * (cog_xy[0] - cx) + b * (cog_xy[1] - cy))
    return float(np.mean(vertices[:, 2]))


def on_ground(body: Any, foot_radius: float, contacts: np.ndarray, in_stance: Any, support: np.ndarray,
              cog_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[float]]:
    """The overlays as the page draws them (module doc): contacts (n_legs, 3), support (k, 3),
    cog [x, y, z], all in W. `contacts`, `support` (k, 2) and `cog_xy` are the controller's,
    already moved under the simulated body (`drift`)."""
    sim = getattr(body, "sim", None)
    support = np.asarray(support, dtype=float).reshape(-1, 2)
    if sim is None:
        vertices = np.column_stack([support, np.zeros(len(support))])
        return np.asarray(contacts, dtype=float), vertices, [float(cog_xy[0]), float(cog_xy[1]), 0.0]
    feet = feet_on_ground(body, foot_radius)
    assert feet is not None
    stance = np.flatnonzero(np.asarray(in_stance, dtype=bool))
    if len(stance) == 0:
        return feet, np.zeros((0, 3)), [float(cog_xy[0]), float(cog_xy[1]), 0.0]
    # each vertex of the controller's polygon is one of its stance contacts: drawn at that
    # foot's simulated contact (the controller's W is the plane of its feet, so on a ramp its
    # horizontal distances are the ramp's, cos(slope) longer than the simulated ones)
    near = np.asarray(contacts, dtype=float)[stance, :2]
    d2 = ((support[:, None, :] - near[None, :, :]) ** 2).sum(axis=2)
    which = stance[np.argmin(d2, axis=1)].tolist() if len(support) else []
    vertices = feet[which] if which else np.zeros((0, 3))
    # the COG: the simulated body's (its frame's origin is its COG), projected vertically
    # onto the stance contacts' plane
    p = np.asarray(body.position(), dtype=float)
    z = cog_on_plane(p[:2], feet[stance])
    return feet, vertices, [float(p[0]), float(p[1]), z]
