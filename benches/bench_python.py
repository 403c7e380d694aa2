"""Python-level benchmarks of hexapose (docs/performance.md).

- ``Robot.solve_trajectory`` of the paper's 4 s move at 1 kHz (4001 poses x 6 legs) for each
  correction, as leg solves per second (N * 6 / seconds; target >= 1,000,000 for ``none``);
- ``Robot.solve`` of one pose, the per-call overhead of the bindings (target <= 5 us, for
  ``none``; ``paper`` and ``holonomic`` beside it; ``rolling`` runs a tracker along a path
  from the stance pose and is not a per-call figure, so it is left out);
- a control step from Python (issue 11): ``Pose.from_euler(..., convention="paper",
  degrees=True)`` then ``Robot.solve(pose, correction="holonomic")`` (target <= 2 us), and
  its parts: ``Pose.from_euler``, ``Pose(position, rotation)`` from a user's matrix (lists);
  ``RollingTracker.step`` of a pose made by ``Pose.from_euler``, at 1 kHz steps;
- one step of the online controller from Python (issue 11): ``Controller.step(Command(velocity=
  ...))``, the Command made at every step, six legs with ``rolling``, walking a tripod at
  0.05 m/s and 5 deg/s at 1 kHz in steady state (target <= 10 us); and its parts: the step with
  a Command made once, and reading ``state.margin`` and ``state.clamped``.

Times come from ``time.perf_counter``; each figure is the median over many repetitions.

    python benches/bench_python.py              # a table
    python benches/bench_python.py --markdown   # the same table as markdown
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

TARGET_LEG_SOLVES_PER_S = 1_000_000  # `none`, solve_trajectory
TARGET_SOLVE_US = 5.0  # one `Robot.solve` call
TARGET_STEP_US = 2.0  # `Pose.from_euler` + `Robot.solve` with `holonomic` (issue 11)
TARGET_CONTROLLER_STEP_US = 10.0  # `Controller.step(Command(...))`, six legs, rolling (issue 11)


def median_seconds(call, repeats: int, inner: int = 1) -> float:
    """Median wall time of one call, s: `repeats` samples of `inner` back-to-back calls."""
    call()  # warm up: first-call costs (imports, caches) are not the steady state
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            call()
        samples.append((time.perf_counter() - start) / inner)
    return statistics.median(samples)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--markdown", action="store_true", help="print the table as markdown")
    parser.add_argument("--repeats", type=int, default=31, help="samples per trajectory figure")
    args = parser.parse_args()

    try:
        import hexapose
    except ImportError as exc:  # the bindings are not built: say so, do not invent numbers
        print(f"bench_python: cannot import hexapose ({exc}); run `make build` first", file=sys.stderr)
        return 1

    robot = hexapose.Robot.default()
    goal = hexapose.Pose.from_euler([0, 0, 0.22], [5, 8, 5], convention="paper", degrees=True)
    traj = hexapose.plan(robot.stance_pose, goal, 4.0, 1000.0)
    mid = hexapose.plan(robot.stance_pose, goal, 4.0, 1.0)  # samples at 0, 1, 2, 3, 4 s
    pose = hexapose.Pose(mid.positions[2], mid.rotations[2])  # the middle of the move

    rows = []  # (what, correction, value, unit, target, meets)
    n_poses = None
    for correction in ("none", "paper", "holonomic", "rolling"):
        q = robot.solve_trajectory(traj, correction=correction)
        n_poses, n_legs, _ = q.shape
        seconds = median_seconds(lambda: robot.solve_trajectory(traj, correction=correction), args.repeats)
        rate = n_poses * n_legs / seconds
        target = TARGET_LEG_SOLVES_PER_S if correction == "none" else None
        rows.append(
            ("solve_trajectory", correction, f"{rate:,.0f}", "leg solves/s", target and f">= {target:,}",
             None if target is None else rate >= target)
        )
    for correction in ("none", "paper", "holonomic"):
        seconds = median_seconds(lambda: robot.solve(pose, correction=correction), repeats=201, inner=100)
        us = seconds * 1e6
        # the per-call target is the bindings' overhead, measured on the cheapest solve
        target = correction == "none"
        rows.append(("solve (one pose)", correction, f"{us:.2f}", "us/call", target and f"<= {TARGET_SOLVE_US}",
                     us <= TARGET_SOLVE_US if target else None))

    # a control step from Python: the pose made from the command, then solved
    P, A = [0.0, 0.0, 0.22], [5.0, 8.0, 5.0]
    from_euler = hexapose.Pose.from_euler

    def control_step():
        return robot.solve(from_euler(P, A, convention="paper", degrees=True), correction="holonomic")

    rotation = pose.rotation.tolist()
    tracker = robot.rolling_tracker()
    z0 = float(robot.stance_pose.position[2])
    state = [0]

    def tracker_step():
        # 1 kHz steps down and up by 0.05 mm and 0.0025 deg of roll each: a cycle that never jumps
        k = state[0] = (state[0] + 1) % 40
        s = k if k <= 20 else 40 - k
        return tracker.step(from_euler([0.0, 0.0, z0 - 5e-5 * s], [0.0, 0.0025 * s, 0.0], convention="paper",
                                       degrees=True))

    # the online controller, walking in steady state (three legs rolling, three swinging)
    controller = hexapose.Controller(robot, correction="rolling", gait="tripod", rate=1000.0)
    Command = hexapose.Command
    walk_velocity = (0.05, 0.0, 0.0872664626)  # 0.05 m/s, 5 deg/s
    walk = Command(velocity=walk_velocity)
    for _ in range(3000):
        controller.step(walk)
    step = controller.step

    def controller_step():
        return step(Command(velocity=walk_velocity))

    def state_read():
        s = controller.state
        return s.margin, s.clamped

    for what, correction, call, target in (
        ("Controller.step(Command(...))", "rolling", controller_step, TARGET_CONTROLLER_STEP_US),
        ("Controller.step, Command made once", "rolling", lambda: step(walk), None),
        ("Controller.state .margin .clamped", "-", state_read, None),
        ("Pose.from_euler + solve", "holonomic", control_step, TARGET_STEP_US),
        ("Pose.from_euler", "-", lambda: from_euler(P, A, convention="paper", degrees=True), None),
        ("Pose(position, rotation)", "-", lambda: hexapose.Pose(P, rotation), None),
        ("Pose.from_euler + RollingTracker.step", "rolling", tracker_step, None),
    ):
        us = median_seconds(call, repeats=201, inner=100) * 1e6
        rows.append((what, correction, f"{us:.2f}", "us/call", target and f"<= {target}",
                     None if target is None else us <= target))

    header = ("call", "correction", "median", "unit", "target", "meets")
    cells = [(a, b, c, d, e or "-", "-" if m is None else ("yes" if m else "NO")) for a, b, c, d, e, m in rows]
    title = f"hexapose Python benchmarks: paper move, {n_poses} poses at 1 kHz, 6 legs; medians"
    if args.markdown:
        print(f"{title}\n")
        print("| " + " | ".join(header) + " |")
        print("| " + " | ".join(["---"] * 2 + ["---:"] + ["---"] * 3) + " |")
        for row in cells:
            print("| " + " | ".join(row) + " |")
    else:
        widths = [max(len(str(r[j])) for r in [header, *cells]) for j in range(len(header))]
        print(title)
        for row in [header, *cells]:
            print("  ".join(str(v).rjust(w) if j == 2 else str(v).ljust(w) for j, (v, w) in enumerate(zip(row, widths))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
