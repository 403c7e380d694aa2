"""Instructions per call of the Python API's per-step calls, counted by valgrind's callgrind:
stable numbers on a noisy machine, where the medians of bench_python.py move with the load.

The script runs itself under callgrind with `--dump-before=time_perf_counter_ns`, so every
`time.perf_counter_ns()` it calls writes the instructions counted since the last one to a
file of its own. Each call is timed as a loop of N and one of 2N repetitions (timeit's loop);
(Ir(2N) - Ir(N)) / N is one call plus one loop iteration, and the loop iteration (an empty
statement, measured the same way) is taken off.

    python benches/callgrind_python.py              # a table (N = 2000)
    python benches/callgrind_python.py --markdown   # the same as markdown
    python benches/callgrind_python.py --n 500      # fewer repetitions (faster)
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import timeit

# (label, statement); run with the names of `_namespace()`; "pass" must come first
CALLS: tuple[tuple[str, str], ...] = (
    ("loop iteration", "pass"),
    ("Pose.from_euler + Robot.solve, holonomic",
     "robot.solve(Pose.from_euler(P, A, convention='paper', degrees=True), correction='holonomic')"),
    ("Pose.from_euler (paper, degrees)", "Pose.from_euler(P, A, convention='paper', degrees=True)"),
    ("Pose(position, rotation) from a user matrix", "Pose(position, rotation)"),
    ("Robot.solve, none", "robot.solve(pose, correction='none')"),
    ("Robot.solve, holonomic", "robot.solve(pose, correction='holonomic')"),
    ("RollingTracker.step (incl. Pose.from_euler)", "tracker_step()"),
)


def _namespace() -> dict[str, object]:
    import hexapose

    robot = hexapose.Robot.default()
    pose = hexapose.Pose.from_euler([0, 0, 0.22], [5, 8, 5], convention="paper", degrees=True)
    tracker = robot.rolling_tracker()
    stance = robot.stance_pose
    z0 = float(stance.position[2])
    state = {"k": 0}

    def tracker_step() -> object:
        # 1 kHz steps down and up by 1 mm and 0.05 deg of roll, a cycle that never jumps
        k = state["k"] = (state["k"] + 1) % 40
        s = k if k <= 20 else 40 - k
        return tracker.step(hexapose.Pose.from_euler([0.0, 0.0, z0 - 5e-5 * s], [0.0, 0.0025 * s, 0.0],
                                                     convention="paper", degrees=True))

    return {
        "robot": robot, "Pose": hexapose.Pose, "pose": pose, "P": [0.0, 0.0, 0.22], "A": [5.0, 8.0, 5.0],
        "position": [0.0, 0.0, 0.22], "rotation": pose.rotation.tolist(), "tracker_step": tracker_step,
    }


def _worker(n: int) -> None:
    """Under callgrind: for each call, a marker, N calls, a marker, 2N calls, a marker."""
    namespace = _namespace()
    for _, statement in CALLS:
        timer = timeit.Timer(statement, globals=namespace)
        timer.timeit(number=10)  # warm up (first-call costs, lazy arrays)
        time.perf_counter_ns()
        timer.timeit(number=n)
        time.perf_counter_ns()
        timer.timeit(number=2 * n)
        time.perf_counter_ns()


def _instructions(path: pathlib.Path) -> int:
    match = re.search(r"^(?:summary|totals):\s*(\d+)", path.read_text(), re.MULTILINE)
    if match is None:
        raise RuntimeError(f"no instruction total in {path.name}")
    return int(match.group(1))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=2000, help="repetitions N of each call")
    parser.add_argument("--markdown", action="store_true", help="print the table as markdown")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        _worker(args.n)
        return 0
    if shutil.which("valgrind") is None:
        print("callgrind_python: valgrind is not installed", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "cg.out"
        command = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                   "--dump-before=time_perf_counter_ns", "--dump-instr=no",
                   sys.executable, os.path.abspath(__file__), "--worker", "--n", str(args.n)]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stderr[-2000:], file=sys.stderr)
            return 1
        # dumps in order: cg.out.1 (startup, up to the first marker), cg.out.2, ...; the final
        # one (after the last marker, to the exit) is cg.out itself
        dumps = sorted(pathlib.Path(tmp).glob("cg.out.*"), key=lambda p: int(p.suffix[1:]))
        counts = [_instructions(p) for p in dumps]
    # each call: dump 3k+1 ends at its first marker; 3k+2 is N calls, 3k+3 is 2N calls
    per_call = [(counts[3 * k + 2] - counts[3 * k + 1]) / args.n for k in range(len(CALLS))]
    loop = per_call[0]
    rows = [(label, round(c - loop)) for (label, _), c in zip(CALLS[1:], per_call[1:])]
    if args.markdown:
        print("| Python call | instructions per call |")
        print("| --- | ---: |")
        for label, count in rows:
            print(f"| {label} | {count:,} |")
    else:
        print(f"{'Python call (N = ' + str(args.n) + ')':48s} {'instructions':>14s}")
        for label, count in rows:
            print(f"{label:48s} {count:14,d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
