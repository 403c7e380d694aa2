"""`hexapose run --live`: the live window's child process chooses its own matplotlib backend.

The child (spawned) imports `hexapose.run.live_plot`, and with it the package `hexapose.run`;
`hexapose.figures` sets the Agg backend (no window) when imported, so nothing the child imports
may import it at the top: the run's figures are drawn by the parent at the end.
"""

from __future__ import annotations

import subprocess
import sys


def test_the_live_plots_child_imports_no_matplotlib_backend():
    code = ("import sys, hexapose.run.live_plot; "
            "print('matplotlib' in sys.modules, 'hexapose.figures' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
