"""The page's bundle that git keeps (python/hexapose/serve/static/page.js and page.css, so that
`pip install .` and a wheel have the page with no node on the installing machine) is what
web/src bundles to: bundled again here with web/package.json's own build command into a
temporary folder and compared byte for byte. A change to web/src or to web's packages without
`make page` fails here, in `make test`, rather than shipping the old page.

Not skipped without web/node_modules: `make test` installs it (`make web`, npm ci).
"""

from __future__ import annotations

import json
import pathlib
import shlex
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
WEB = ROOT / "web"
STATIC = ROOT / "python" / "hexapose" / "serve" / "static"
BUNDLE = ("page.js", "page.css")


def _build_command(outfile: pathlib.Path) -> list[str]:
    """web/package.json's `build` script, its --outfile replaced by `outfile`."""
    script = json.loads((WEB / "package.json").read_text())["scripts"]["build"]
    argv = shlex.split(script)
    outs = [i for i, a in enumerate(argv) if a.startswith("--outfile=")]
    assert argv[0] == "esbuild" and len(outs) == 1, f"web/package.json's build is not one esbuild --outfile: {script}"
    argv[outs[0]] = f"--outfile={outfile}"
    return [str(WEB / "node_modules" / ".bin" / "esbuild"), *argv[1:]]


def test_the_kept_page_bundle_is_what_web_src_bundles_to(tmp_path):
    esbuild = WEB / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists():
        pytest.fail("web/node_modules is missing: `make web` (npm ci in web/) installs it; "
                    "this check is not skipped without it")
    done = subprocess.run(_build_command(tmp_path / "page.js"), cwd=WEB, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    for name in BUNDLE:
        kept = STATIC / name
        assert kept.is_file(), f"{kept.relative_to(ROOT)} is missing: run `make page` and commit it"
        assert kept.read_bytes() == (tmp_path / name).read_bytes(), (
            f"{kept.relative_to(ROOT)} is not what web/src bundles to: run `make page` and commit it")


def test_the_bundle_names_no_path_of_the_machine_it_was_built_on(tmp_path):
    # what git keeps must be the same wherever it is bundled: no absolute path in it (a source
    # map link or a file name esbuild put in would differ from one checkout to the next)
    for name in BUNDLE:
        text = (STATIC / name).read_text(encoding="utf-8")
        assert str(ROOT) not in text and "sourceMappingURL" not in text, name
