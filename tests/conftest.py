"""Test-session setup shared by every test file."""

import os
import sys

# MuJoCo fixes its GL backend when first imported, and test files import it before hexapose
# gets the chance to ask for EGL (hexapose/sim/__init__.py): ask here, so the experiment's
# off-screen snapshots render in-process as they do from the command line
if sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")
