"""One mutant of a packaged robot file: made (fuzz/mutate_toml.py), and run through the
actions a builder takes after writing a robot file (the stages of fuzz/fuzz_robot_file.py's
docstring), each action's outcome classified: ok, refused (a HexaposeError, one clean line),
skipped (an earlier action gave it nothing to run on) or a crash class.

Mutant i of seed s is always the same file; fuzz/fuzz_robot_file.py runs mutants in worker
processes through `run_mutant`, and replays one with `verbose=True` for its tracebacks.
"""

from __future__ import annotations

import os
import pathlib
import random
import re
import tomllib
import traceback
from dataclasses import dataclass, field
from typing import Any

import mutate_toml

STAGES = ("load", "solve", "urdf", "mjcf", "sim", "plan", "calibration", "walk")
BASE_ROBOTS = ("paper-hexapod", "paper-hexapod-point", "paper-hexapod-cylinder")

# the [calibration] table documented (commented out) in paper-hexapod.toml, so that a fourth
# base robot carries one and the calibration validation is fuzzed too
_CALIBRATION = {
    "protocol": "dynamixel2", "units_per_turn": 4096.0, "centre": 2048,
    "device_limits": [0, 4095], "max_speed_deg_s": 300.0,
    "legs": {
        str(i + 1): {"ids": [3 * i + 1, 3 * i + 2, 3 * i + 3],
                     "direction": [1, 1, 1] if i < 3 else [1, -1, -1],
                     "zero_offset_deg": [0.0, 0.0, 0.0]}
        for i in range(6)
    },
}


# the mutants ---------------------------------------------------------------------------------

def base_robots() -> list[tuple[str, str, dict[str, Any]]]:
    """(label, text, parsed document) of each base robot: the packaged ones and
    paper-hexapod with a [calibration] table."""
    from hexapose.robots import packaged_robot_path

    bases = []
    for name in BASE_ROBOTS:
        text = packaged_robot_path(name).read_text(encoding="utf-8")
        bases.append((name, text, tomllib.loads(text)))
    doc = dict(bases[0][2])
    doc["calibration"] = _CALIBRATION
    text = mutate_toml.dumps(doc)
    bases.append(("paper-hexapod+calibration", text, tomllib.loads(text)))
    for _, _, doc in bases:
        mutate_toml.check_round_trip(doc)
    return bases


def make_mutant(bases: list[tuple[str, str, dict[str, Any]]], seed: int, i: int) -> tuple[bytes, str]:
    """Mutant i of `seed`: its bytes and a description (base robot and mutations)."""
    rng = random.Random(f"{seed}:{i}")
    label, text, doc = bases[i % len(bases)]
    data, applied = mutate_toml.mutate(text, doc, rng)
    return data, f"{label}: {'; '.join(applied)}"


# running one mutant --------------------------------------------------------------------------

@dataclass
class Outcome:
    """What one mutant did: per stage "ok" | "refused" | "skipped" | a crash class."""

    kind: str = "accepted"  # refused | accepted | crashed
    stages: dict[str, str] = field(default_factory=dict)
    crash: str | None = None  # the first crash class
    detail: str = ""
    refusal: str = ""  # the load's message, when refused


def normalise(text: str) -> str:
    """A message with its numbers and quoted values blanked, so that one bug is one class."""
    text = re.sub(r"'[^']*'|\"[^\"]*\"", "'…'", text)
    text = re.sub(r"[-+]?\d[\d_.]*(e[-+]?\d+)?", "N", text)
    return " ".join(text.split())[:120]


def crash_class(stage: str, exc: BaseException) -> str:
    """`stage: ExceptionType at module:function` (the innermost frame in the hexapose
    package), or for the harness's own findings (non-finite results, MuJoCo refusing the
    model) and Rust panics, `stage: what` with its numbers blanked."""
    if isinstance(exc, (_NonFinite, _MujocoRefused)):
        return f"{stage}: {normalise(str(exc).splitlines()[0].removeprefix(stage + ': '))}"
    import hexapose

    package = os.path.dirname(os.path.abspath(hexapose.__file__)) + os.sep
    where = "?"
    for frame in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(frame.filename).startswith(package):
            where = f"{os.path.relpath(frame.filename, package)}:{frame.name}"
    name = type(exc).__name__
    if name == "PanicException":  # a Rust panic caught by PyO3: the message is the class
        return f"{stage}: Rust panic at {where}: {normalise(str(exc))}"
    return f"{stage}: {name} at {where}"


def run_mutant(path: pathlib.Path, stage_slot: Any = None, done: Any = None, verbose: bool = False) -> Outcome:
    """Run the file at `path` through every stage; never raises (but may hang or abort,
    which the parent process sees: `stage_slot` holds the stage running, `done` a letter
    per stage finished, o ok, r refused, s skipped, c crashed). `verbose` prints the
    traceback of every crash before it is classified (a replay by hand)."""
    import numpy as np

    from hexapose import CORRECTIONS, HexaposeError, Pose, Robot, plan, plan_walk
    from hexapose.export.urdf import robot_to_urdf

    out = Outcome()
    state: dict[str, Any] = {}

    def stage(name: str, body: Any) -> None:
        if stage_slot is not None:
            stage_slot.value = STAGES.index(name)
        run(name, body)
        if done is not None:
            done[STAGES.index(name)] = {"ok": "o", "refused": "r", "skipped": "s"}.get(out.stages[name], "c")

    def run(name: str, body: Any) -> None:
        try:
            result = body()
        except HexaposeError as exc:
            out.stages[name] = "refused"
            if name == "load":
                out.refusal = str(exc)
            return
        except BaseException as exc:  # noqa: BLE001 - classifying is the point (and a Rust
            # panic arrives as PanicException, a BaseException)
            if isinstance(exc, (KeyboardInterrupt, SystemExit)):
                raise
            if verbose:
                traceback.print_exception(exc)
            _crashed(name, crash_class(name, exc), "".join(traceback.format_exception_only(exc)).strip())
            return
        out.stages[name] = result or "ok"

    def _crashed(name: str, cls: str, detail: str) -> None:
        out.stages[name] = cls
        if out.crash is None:
            out.crash, out.detail = cls, detail[:2000]

    def finite(name: str, a: Any) -> None:
        if not np.all(np.isfinite(np.asarray(a, dtype=np.float64))):
            raise _NonFinite(f"{name}: non-finite result")

    def load() -> None:
        state["robot"] = Robot.load(path)

    def solve() -> str:
        robot = state["robot"]
        goal = Pose.from_euler([0.0, 0.0, 0.22], [5.0, 8.0, 5.0], "paper", degrees=True)
        refused = False
        for pose_name, pose in (("stance", robot.stance_pose), ("goal", goal)):
            for c in CORRECTIONS:
                try:
                    q = robot.solve(pose, correction=c)
                except HexaposeError:
                    refused = True
                    continue
                finite(f"solve {pose_name} {c}", q)
                if pose_name == "stance" and c == "none":
                    state["q_stance"] = q
        return "refused" if refused else "ok"

    def urdf() -> None:
        import xml.etree.ElementTree as ET

        try:
            text = robot_to_urdf(state["robot"].spec)
        except ValueError as exc:  # a robot URDF cannot name: the CLI reports it in one line
            if type(exc) is ValueError:
                raise HexaposeError(str(exc)) from None
            raise
        root = ET.fromstring(text)
        # the numbers are in attributes (xyz, rpy, value, ixx, ...); names are free text, and a
        # robot may well be called "inf"
        for element in root.iter():
            for key, value in element.attrib.items():
                if key not in ("name", "link", "type", "filename") and re.search(r"\b(nan|inf)\b", value, re.IGNORECASE):
                    raise _NonFinite("urdf: a non-finite number in the URDF")

    def mjcf() -> None:
        from hexapose.sim.mjcf import robot_to_mjcf
        from hexapose.sim.robot import SimRobot

        spec = state["robot"].spec
        try:
            robot_to_mjcf(spec)
        except ValueError as exc:  # as urdf
            if type(exc) is ValueError:
                raise HexaposeError(str(exc)) from None
            raise
        try:
            state["sim"] = SimRobot(spec)
        except ValueError as exc:  # MuJoCo's compiler: "Error: mass and inertia of ..."
            raise _MujocoRefused(f"MuJoCo refused the model: {exc}") from None

    def sim() -> str:
        if "sim" not in state or "q_stance" not in state:
            return "skipped"
        robot, s = state["robot"], state["sim"]
        s.reset(state["q_stance"], robot.stance_pose.position, robot.stance_pose.rotation)
        s.step(50)
        finite("sim", s.data.qpos)
        return "ok"

    def plan_stage() -> None:
        from hexapose.scenario import load_scenario_file
        from hexapose.scenarios import DEFAULT_SCENARIO, packaged_scenario_path

        robot = state["robot"]
        scenario = load_scenario_file(packaged_scenario_path(DEFAULT_SCENARIO))
        start = scenario.start_pose(robot.spec)
        g = scenario.goal
        trajectory = plan(Pose.from_euler(start.position, start.attitude, start.convention),
                          Pose.from_euler(g.position, g.attitude, g.convention),
                          scenario.motion.duration, 100.0, profile=scenario.motion.profile,
                          rotation=scenario.motion.rotation)
        for c in ("none", "rolling"):
            q = robot.solve_trajectory(trajectory, correction=c)
            finite(f"plan {c}", q)
            state[f"q_plan_{c}"] = q

    def calibration() -> str:
        robot = state["robot"]
        if robot.spec.calibration is None:
            return "skipped"
        from hexapose.hardware.calibration import JointMapping

        mapping = JointMapping.from_spec(robot.spec)
        if "q_stance" in state:
            mapping.to_device(state["q_stance"])
        if "q_plan_rolling" in state:
            mapping.check_commands(state["q_plan_rolling"], 100.0, max_speed_rad_s=10.0)
        return "ok"

    def walk() -> None:
        robot = state["robot"]
        # the shortest walk that moves: 0.5 s ramps around 0.5 s at speed (a walk no longer than
        # its ramps is refused); checked, then solved, with the two corrections that differ most
        walk_plan = plan_walk(robot, gait="tripod", duration=1.5, ramp=0.5, rate=100.0,
                              check=["none", "rolling"])
        for c in ("none", "rolling"):
            finite(f"walk {c}", robot.solve_walk(walk_plan, c))

    stage("load", load)
    if out.stages["load"] != "ok":
        out.kind = "refused" if out.stages["load"] == "refused" else "crashed"
        return out
    for name, body in (("solve", solve), ("urdf", urdf), ("mjcf", mjcf), ("sim", sim),
                       ("plan", plan_stage), ("calibration", calibration), ("walk", walk)):
        stage(name, body)
    out.kind = "crashed" if out.crash is not None else "accepted"
    return out


class _NonFinite(ArithmeticError):
    """A result with NaN or infinity in it: neither a result nor a clean error."""


class _MujocoRefused(RuntimeError):
    """MuJoCo refused the MJCF generated from a robot file hexapose had accepted."""
