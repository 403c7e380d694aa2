"""`hexapose serve` measured in headless chromium (Playwright, software WebGL): command-to-motion
latency, the page's frames per second, the server's CPU share; docs/serve.md has the figures.

    .venv/bin/python benches/serve_latency.py [--rate 1000] [--trials 10] [--screenshot serve.png]

- latency: a held W key, from the page's keydown (`performance.now()` when the page sends the
  velocity) to the first frame of state the page receives whose controller velocity is not zero
  (the joint targets have changed: the motion begins), and to the first frame whose simulated
  body has moved 0.5 mm forward (the physics has followed); `trials` presses, each after the
  robot has stopped;
- frames per second: the page's own count (requestAnimationFrame) once a second over `fps_s`,
  after a warm-up in which the view settles its resolution (`Scene.adapt`);
- CPU: the server process's user + system time (/proc) over the same window divided by the
  wall time, with a tab connected and the robot walking (1.0 = one core), and the control
  rate achieved (ticks of the frames over the wall clock).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

from playwright.sync_api import sync_playwright

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run"]


def _cpu_seconds(pid: int) -> float:
    fields = pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rate", type=float, default=1000.0, help="control rate, Hz (default 1000)")
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--fps-s", type=float, default=10.0)
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=800)
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--screenshot", type=pathlib.Path, help="write a screenshot of the page here")
    ap.add_argument("--no-view", action="store_true",
                    help="the page does not draw its 3D view (how much of the latency is the drawing)")
    ap.add_argument("--client", choices=("chromium", "python"), default="chromium",
                    help="python: no browser, a websockets client in this process (the server's "
                         "own latency and CPU, without a browser competing for the processor)")
    args = ap.parse_args(argv)
    hexapose = pathlib.Path(sys.executable).with_name("hexapose")
    out = tempfile.mkdtemp(prefix="serve-bench-")
    proc = subprocess.Popen([str(hexapose), "serve", "--no-browser", "--port", "0", "--rate", str(args.rate),
                             "--out", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = proc.stdout.readline()  # type: ignore[union-attr]
    m = re.search(r"at (http://\S+/)", line)
    if m is None:
        proc.kill()
        print(f"serve did not start: {line}", file=sys.stderr)
        return 1
    url = m.group(1)
    if args.client == "python":
        try:
            return _python_client(url, proc.pid, args)
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(20)
    try:
        with sync_playwright() as p:
            ctx = p.chromium.launch_persistent_context(
                tempfile.mkdtemp(prefix="serve-bench-profile-"), executable_path=args.chromium,
                args=CHROMIUM_ARGS, headless=True, viewport={"width": args.width, "height": args.height})
            page = ctx.new_page()
            page.goto(url)
            page.wait_for_function("window.hexapose && window.hexapose.frames > 3", timeout=30000)
            ev = page.evaluate
            if args.no_view:
                ev("window.hexapose.paused = true")

            # latency
            to_frame, to_body, parts = [], [], []
            for _ in range(args.trials):
                page.wait_for_function("window.hexapose.frame.velocity[0] === 0 && "
                                       "!window.hexapose.frame.walking", timeout=20000)
                time.sleep(0.3)
                ev("""() => { const h = window.hexapose; h.latencies = []; h.x0 = h.frame.shown.p[0];
                    h.bodyAt = null; h.watch = () => { if (h.bodyAt === null && h.frame.shown.p[0] - h.x0 > 5e-4)
                    h.bodyAt = performance.now(); requestAnimationFrame(h.watch); }; h.watch(); }""")
                page.keyboard.down("w")
                page.wait_for_function("window.hexapose.latencies.length > 0 && window.hexapose.bodyAt !== null",
                                       timeout=20000)
                to_frame.append(ev("window.hexapose.latencies[0].press_to_frame_ms"))
                parts.append(ev("window.hexapose.latencies[0]"))
                to_body.append(ev("window.hexapose.bodyAt - window.hexapose.pressedAt"))
                time.sleep(0.5)
                page.keyboard.up("w")

            # frames per second and CPU, walking
            page.keyboard.down("w")
            time.sleep(3.0)  # warm-up: the view settles its resolution
            fps = []
            cpu0, wall0, k0 = _cpu_seconds(proc.pid), time.monotonic(), ev("window.hexapose.frame.k")
            end = time.monotonic() + args.fps_s
            while time.monotonic() < end:
                time.sleep(1.0)
                fps.append(ev("window.hexapose.fps"))
            cpu1, wall1, k1 = _cpu_seconds(proc.pid), time.monotonic(), ev("window.hexapose.frame.k")
            ratio = ev("window.hexapose.pixelRatio") or 1.0
            if args.screenshot is not None:  # walking, the plots full, the view at full resolution
                ev("window.hexapose.fixedResolution = true; window.hexapose.scene.maxPixels = Infinity; "
                   "window.hexapose.scene.setScale(1)")
                time.sleep(1.0)
                args.screenshot.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(args.screenshot))
            page.keyboard.up("w")
            ctx.close()
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(20)
    load = os.getloadavg()[0]
    med = statistics.median
    print(f"control rate {args.rate:g} Hz; viewport {args.width}x{args.height}; load average {load:.1f} "
          f"on {os.cpu_count()} cores")
    print(f"| key to the first frame with the robot moving (ms) | median {med(to_frame):.0f}, max {max(to_frame):.0f} "
          f"of {len(to_frame)} |")
    for name in ("page_to_server_ms", "server_to_tick_ms", "tick_to_publish_ms", "publish_to_web_thread_ms",
                 "web_thread_to_page_ms"):
        values = [q[name] for q in parts if q.get(name) is not None]
        if values:
            print(f"| of which {name[:-3].replace('_', ' ')} (ms) | median {med(values):.1f}, max {max(values):.1f} |")
    print(f"| key to the simulated body 0.5 mm forward (ms) | median {med(to_body):.0f}, max {max(to_body):.0f} |")
    print(f"| frames per second (page, once a second over {args.fps_s:g} s) | median {med(fps):.1f}, "
          f"min {min(fps):.1f}; drawn at {ratio * 100:.0f} % resolution |")
    print(f"| server CPU, walking, one tab | {(cpu1 - cpu0) / (wall1 - wall0):.2f} of one core |")
    print(f"| control rate achieved | {(k1 - k0) / (wall1 - wall0):.0f} Hz of {args.rate:g} |")
    return 0


def _python_client(url: str, pid: int, args: argparse.Namespace) -> int:
    import asyncio
    import json

    from websockets.asyncio.client import connect

    async def run() -> tuple[list[float], float, float]:
        async with connect(url.replace("http", "ws") + "ws", max_size=2 ** 22) as ws:
            await ws.recv()  # hello

            async def frame() -> dict:
                while True:
                    msg = json.loads(await ws.recv())
                    if msg["type"] == "state":
                        return msg

            lat = []
            for i in range(args.trials):
                while True:
                    f = await frame()
                    if f["velocity"][0] == 0 and not f["walking"]:
                        break
                t0 = time.perf_counter()
                await ws.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 2 * i + 1}))
                while (await frame())["velocity"][0] == 0:
                    pass
                lat.append((time.perf_counter() - t0) * 1e3)
                await ws.send(json.dumps({"type": "velocity", "axes": [0, 0, 0], "seq": 2 * i + 2}))
            # CPU while walking, the client reading every frame (the axis sent again 20 times a second)
            k0, cpu0, wall0 = (await frame())["k"], _cpu_seconds(pid), time.monotonic()
            last = 0.0
            while time.monotonic() - wall0 < args.fps_s:
                if time.monotonic() - last > 0.05:
                    await ws.send(json.dumps({"type": "velocity", "axes": [1, 0, 0], "seq": 10 ** 6}))
                    last = time.monotonic()
                f = await frame()
            cpu = (_cpu_seconds(pid) - cpu0) / (time.monotonic() - wall0)
            rate = (f["k"] - k0) / (time.monotonic() - wall0)
            return lat, cpu, rate

    lat, cpu, rate = asyncio.run(run())
    med = statistics.median
    print(f"control rate {args.rate:g} Hz; python client; load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores")
    print(f"| velocity message to the first frame with the robot moving (ms) | median {med(lat):.1f}, "
          f"max {max(lat):.1f} of {len(lat)} |")
    print(f"| server CPU, walking, one client | {cpu:.2f} of one core |")
    print(f"| control rate achieved | {rate:.0f} Hz of {args.rate:g} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
