"""The wheel is the whole program: this checkout built into a wheel by pip through
pyproject.toml's build backend (maturin: the Rust extension, the Python package, the robot and
scenario files and the page's kept bundle; no make, no npm), installed by pip into a fresh venv,
and `hexapose serve` from that venv serves a page that loads, draws the robot and gets frames in
Chromium.

What it proves: the wheel holds everything `hexapose serve` needs (a file left out of the
package, such as the bundle git once ignored, fails here), and the installed package finds its
page in its own installed folder, not in this checkout. How it stays cheap (about 10 s beside
the browser's): cargo builds into the checkout's target/ (CARGO_TARGET_DIR), which `make build`
has just built with the same release profile, so the wheel's build only packs; the build runs
without build isolation on the maturin pinned in requirements-dev.txt (no download); the fresh
venv gets no copy of the run-time dependencies: a .pth line puts the test venv's site-packages
after its own (a path line only: the editable hexapose of the test venv is not seen), and
`pip check` in the fresh venv proves pyproject.toml's dependencies are all there. A user's
`pip install .` (build isolation, dependencies from PyPI) does the same build; docs/serve.md
says what it took by hand.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import sysconfig

import pytest
from playwright.sync_api import sync_playwright

from served import serving
from test_serve_browser import CHROMIUM, CHROMIUM_ARGS

ROOT = pathlib.Path(__file__).resolve().parents[1]
STATIC = ROOT / "python" / "hexapose" / "serve" / "static"

# chromium against a live server; and cargo in target/, which no other test may use meanwhile
pytestmark = pytest.mark.realtime


def _run(argv: list[str], **kwargs) -> subprocess.CompletedProcess:
    done = subprocess.run(argv, capture_output=True, text=True, timeout=900, **kwargs)
    assert done.returncode == 0, f"{argv}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> pathlib.Path:
    """A fresh venv with the wheel of this checkout installed by pip; its python."""
    tmp = tmp_path_factory.mktemp("wheel")
    env = dict(os.environ, CARGO_TARGET_DIR=str(ROOT / "target"),
               PATH=f"{pathlib.Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("VIRTUAL_ENV", None)
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
          "-w", str(tmp / "dist"), str(ROOT)], env=env)
    (wheel,) = (tmp / "dist").glob("hexapose-*.whl")
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / "bin" / "python"
    _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--no-index", str(wheel)])
    site = pathlib.Path(_run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"]).stdout.strip())
    (site / "zz_test_dependencies.pth").write_text(sysconfig.get_path("purelib") + "\n")
    return python


def test_the_installed_package_is_the_wheels_with_the_extension_and_the_page(installed, tmp_path):
    probe = ("import pathlib, hexapose, hexapose._core as c, hexapose.serve.server as s; "
             "print(hexapose.__file__); print(c.__file__); print(s.STATIC_DIR)")
    files = _run([str(installed), "-c", probe], cwd=tmp_path).stdout.split()
    venv = installed.parent.parent
    for f in files:  # every one in the fresh venv, none in this checkout
        assert pathlib.Path(f).is_relative_to(venv), (f, venv)
    static = pathlib.Path(files[2])
    for name in ("index.html", "style.css", "page.js", "page.css"):
        assert (static / name).read_bytes() == (STATIC / name).read_bytes(), name
    # pyproject.toml's dependencies are what the installed hexapose finds
    _run([sys.executable, "-m", "pip", "--python", str(installed), "check"])


def test_hexapose_serve_from_the_fresh_venv_serves_a_page_that_draws_and_gets_frames(installed, tmp_path):
    from PIL import Image
    import io

    import numpy as np

    hexapose = installed.with_name("hexapose")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    with serving(hexapose, tmp_path / "serve", cwd=tmp_path, env=env) as served:
        if not os.access(CHROMIUM, os.X_OK):
            pytest.fail(f"{CHROMIUM} is missing: `make test` installs Debian's chromium")
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
            try:
                page = browser.new_page(viewport={"width": 1000, "height": 700})
                errors: list[str] = []
                page.on("console", lambda msg: errors.append(msg.text) if msg.type == "error" else None)
                page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
                page.goto(served["url"])
                # frames of state arrive over the WebSocket, and the 3D view draws
                page.wait_for_function("window.hexapose && window.hexapose.frames > 3 && window.hexapose.drawn > 5",
                                       timeout=60000)
                shot = np.asarray(Image.open(io.BytesIO(page.locator("#scene").screenshot())).convert("RGB"))
                assert len(np.unique(shot.reshape(-1, 3), axis=0)) > 20, "the 3D view is blank"
                assert errors == []
            finally:
                browser.close()
