"""Render snapshot frames in a fresh process: `python -m hexapose.experiment._render IN OUT`.

Used by figures.py when the calling process imported MuJoCo with a GL backend that cannot
render off-screen; the caller sets MUJOCO_GL=egl in this process's environment.
IN: .npz with `mjcf` (text), `qpos` (S, nq), `lookat` (3,), `ghost_qpos` (nq,);
OUT: .npy (S, H, W, 3) uint8.
"""

from __future__ import annotations

import sys

import numpy as np


def main(argv: list[str]) -> int:
    src, dst = argv
    with np.load(src) as data:
        mjcf, qpos, lookat, ghost_qpos = str(data["mjcf"]), data["qpos"], data["lookat"], data["ghost_qpos"]
    from .figures import render_frames

    np.save(dst, render_frames(mjcf, qpos, lookat, ghost_qpos))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
