"""Writes the figures of `make bench` into docs/performance.md.

Regenerates only the part of the file between the marker comments

    <!-- bench:begin -->
    <!-- bench:end -->

(appended at the end, markers and all, when the file has none), so that the hand-written
prose around it stays. The section holds: the machine (nproc, CPU model, rustc) and the date;
the criterion medians of `cargo bench -p hexapose-bench` against the targets, read from
`target/criterion/*/new/estimates.json`; the instruction counts of benches/callgrind.sh when
given; the Python benchmark's table (benches/bench_python.py --markdown) when given; and the
wall time of the whole default experiment (`hexapose experiment --no-progress`), the median
of `--experiment-runs` runs, when `--hexapose` names the command.

    python benches/write_performance.py [--python-md FILE] [--callgrind-md FILE]
        [--hexapose PATH] [--experiment-runs 3] [--doc docs/performance.md]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BEGIN, END = "<!-- bench:begin -->", "<!-- bench:end -->"

# criterion id -> (what it is, target in us or None); the order of the table
BENCHES = [
    ("solve_6legs/none", "`Robot::solve`, 6 legs, `none`", 0.45),
    ("solve_6legs/paper", "`Robot::solve`, 6 legs, `paper`", 1.0),
    ("solve_6legs/holonomic", "`Robot::solve`, 6 legs, `holonomic`", 2.0),
    ("rolling_step_6legs", "`RollingState::step`, 6 legs, 1 kHz", 3.0),
    ("pose_path_at", "`PosePath::at`", None),
    ("leg_inverse", "`Leg::inverse`", None),
    ("walk_60s_1khz/none", "a 60 s tripod walk at 1 kHz through the controller, `none` (the plan)", 100_000.0),
    ("walk_60s_1khz/rolling", "a 60 s tripod walk at 1 kHz through the controller, `rolling`", 100_000.0),
]
EXPERIMENT_TARGET_S = 10.0


def command_output(args: list[str]) -> str:
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cpu_model() -> str:
    for line in command_output(["lscpu"]).splitlines():
        if line.startswith("Model name:"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"


def criterion_median_us(criterion_dir: Path, bench_id: str) -> float | None:
    path = criterion_dir / bench_id / "new" / "estimates.json"
    if not path.is_file():
        return None
    return json.loads(path.read_text())["median"]["point_estimate"] / 1000.0  # ns -> us


def experiment_seconds(hexapose: str, runs: int) -> tuple[list[float], list[float]]:
    """Wall times of `hexapose experiment --no-progress`, each into a fresh temporary folder,
    and the machine's 1-minute load average before each (the experiment runs its simulations
    side by side, one per core: on a busy machine it cannot)."""
    times, loads = [], []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as out:
            loads.append(os.getloadavg()[0])
            start = time.perf_counter()
            subprocess.run([hexapose, "experiment", "--no-progress", "--out", out], check=True,
                           stdout=subprocess.DEVNULL)
            times.append(time.perf_counter() - start)
    return times, loads


def _duration(us: float) -> str:
    """A time given in us, in the unit that reads best."""
    if us >= 1000.0:
        return f"{us / 1000:.1f} ms"
    return f"{us:.3f} us" if us >= 0.1 else f"{us * 1000:.1f} ns"


def section(args: argparse.Namespace) -> str:
    lines = [
        BEGIN,
        "<!-- written by `make bench` (benches/write_performance.py); edits here are overwritten -->",
        "",
        "### Latest `make bench`",
        "",
        f"- {os.cpu_count()} cores (`nproc`), CPU `{cpu_model()}`, {command_output(['rustc', '-V'])}",
        f"- measured {datetime.date.today().isoformat()}; criterion medians (3 s of samples per bench)",
        "",
        "| bench | target | median | meets |",
        "| --- | ---: | ---: | --- |",
    ]
    criterion_dir = Path(args.criterion_dir)
    for bench_id, what, target in BENCHES:
        median = criterion_median_us(criterion_dir, bench_id)
        if median is None:
            lines.append(f"| {what} | {'-' if target is None else '<= ' + _duration(target)} | not run | - |")
            continue
        meets = "-" if target is None else ("yes" if median <= target else "no")
        lines.append(f"| {what} | {'-' if target is None else '<= ' + _duration(target)} | {_duration(median)} | {meets} |")
    if args.callgrind_md and Path(args.callgrind_md).is_file():
        lines += ["", "Instructions per call (benches/callgrind.sh, stable):", ""]
        lines += Path(args.callgrind_md).read_text().strip().splitlines()
    if args.python_md and Path(args.python_md).is_file():
        lines += ["", "Python level (benches/bench_python.py):", ""]
        lines += Path(args.python_md).read_text().strip().splitlines()
    if args.hexapose:
        times, loads = experiment_seconds(args.hexapose, args.experiment_runs)
        median = statistics.median(times)
        meets = "yes" if median <= EXPERIMENT_TARGET_S else "no"
        lines += [
            "",
            f"The whole default experiment (`hexapose experiment --no-progress`): median "
            f"{median:.2f} s wall of {len(times)} runs ({', '.join(f'{t:.2f}' for t in times)} s; "
            f"load average before each {', '.join(f'{x:.1f}' for x in loads)}); "
            f"target < {EXPERIMENT_TARGET_S:g} s: {meets}.",
        ]
    lines.append(END)
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--doc", default=str(ROOT / "docs" / "performance.md"))
    parser.add_argument("--criterion-dir", default=str(ROOT / "target" / "criterion"))
    parser.add_argument("--python-md", help="output of benches/bench_python.py --markdown")
    parser.add_argument("--callgrind-md", help="output of benches/callgrind.sh --markdown")
    parser.add_argument("--hexapose", help="the hexapose command, to time the default experiment")
    parser.add_argument("--experiment-runs", type=int, default=3)
    args = parser.parse_args()

    doc = Path(args.doc)
    text = doc.read_text()
    new = section(args)
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        text = head + new + tail
    else:
        text = text.rstrip("\n") + "\n\n" + new + "\n"
    doc.write_text(text)
    print(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
