"""Sweeps: the experiment repeated over a grid of one setting.

Keys (aliases in brackets):
- `foot_radius` [foot.radius]: m, >= 0. The robot keeps its round shape (a point robot
  becomes a sphere); 0 makes a point foot.
- `servo_kp` [servo.kp]: N m/rad, > 0, the servos' proportional gain, at the robot file's
  damping ratio: damping = damping_file * sqrt(kp / kp_file), which keeps
  zeta = damping / (2 sqrt(kp J)) constant for any joint inertia J (zeta = 1, critical, for
  the default robot's J = 0.02 kg m^2 at kp 200, damping 4).
- `friction` [sim.friction]: > 0, the tangential friction coefficient of feet and ground.
- `profile` [motion.profile]: "linear" | "min_jerk".
- the simulator's numerical settings, for convergence checks (docs/experiment.md):
  `timestep` [sim.timestep] (s, > 0, a whole number of steps per control period),
  `noslip_iterations` [sim.noslip_iterations] (integer >= 1), `noslip_tolerance`
  [sim.noslip_tolerance] (> 0), `contact` [sim.contact] ("noslip" | "soft"),
  `servo_setpoint` [sim.servo_setpoint] ("interpolated" | "hold"), `integrator`
  [sim.integrator].
Each variant is made with `dataclasses.replace` on the robot spec or the scenario, and its
copied text (robot.toml / scenario.toml in the point's folder) is the original with the
swept key rewritten and checked by parsing it back, so every point can be repeated.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import pathlib
import re
import time
from typing import Any, Callable

import numpy as np

from ..errors import HexaposeError
from ..outputs import replacing, write_text
from ..report import write_json
from ..robot import Robot
from ..robot_file import FootSpec, parse_robot_toml
from ..scenario import PROFILES, Scenario, ScenarioFileError, parse_scenario_toml
from ..sim.mjcf import CONTACT_MODELS, INTEGRATORS, SERVO_SETPOINTS
from .figures import sweep_figure
from .metrics import AXES
from .result import ExperimentResult
from .single import run_single

__all__ = ["SWEEP_KEYS", "parse_sweep", "apply_sweep_value", "damping_at_same_ratio", "run_sweep",
           "SWEEP_FILES"]

SWEEP_KEYS: dict[str, str] = {
    "foot_radius": "foot radius, m (0 = point foot)",
    "servo_kp": "servo proportional gain, N m/rad, at the robot file's damping ratio",
    "friction": "tangential friction coefficient",
    "profile": "time scaling: " + " | ".join(PROFILES),
    "timestep": "physics step, s",
    "noslip_iterations": "no-slip solver iterations",
    "noslip_tolerance": "no-slip solver tolerance",
    "contact": "contact model: " + " | ".join(CONTACT_MODELS),
    "servo_setpoint": "servo setpoint between commands: " + " | ".join(SERVO_SETPOINTS),
    "integrator": "MuJoCo integrator: " + " | ".join(INTEGRATORS),
}
_ALIASES = {"foot.radius": "foot_radius", "servo.kp": "servo_kp", "sim.friction": "friction",
            "motion.profile": "profile", "sim.timestep": "timestep",
            "sim.noslip_iterations": "noslip_iterations", "sim.noslip_tolerance": "noslip_tolerance",
            "sim.contact": "contact", "sim.servo_setpoint": "servo_setpoint",
            "sim.integrator": "integrator"}
_CHOICES = {"profile": PROFILES, "contact": CONTACT_MODELS, "servo_setpoint": SERVO_SETPOINTS,
            "integrator": INTEGRATORS}
"""Sweep keys whose values are names."""
_SIM_KEYS = ("timestep", "noslip_iterations", "noslip_tolerance", "contact", "servo_setpoint",
             "integrator")
"""Sweep keys that are `[sim]` settings of the scenario."""
SWEEP_FILES = ("sweep.csv", "sweep.png", "sweep.md", "metrics.json")


def _number(key: str, value: Any, minimum: float, strict: bool) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise HexaposeError(f"sweep {key}: value {value!r} is not a number") from None
    if not math.isfinite(x) or x < minimum or (strict and x == minimum):
        raise HexaposeError(f"sweep {key}: value {value!r} must be {'>' if strict else '>='} {minimum:g}")
    return x


def parse_sweep(sweep: tuple[str, list[Any]]) -> tuple[str, list[Any], list[str]]:
    """(key, values) -> (canonical key, parsed values, labels); HexaposeError when the key or
    a value is not accepted."""
    try:
        key, values = sweep
    except (TypeError, ValueError):
        raise HexaposeError(f"sweep must be (key, [values]), got {sweep!r}") from None
    canonical = _ALIASES.get(key, key)
    if canonical not in SWEEP_KEYS:
        raise HexaposeError(f"unknown sweep key {key!r}; sweepable: "
                            + ", ".join(f"{k} ({v})" for k, v in SWEEP_KEYS.items()))
    values = list(values) if not isinstance(values, str) else [values]
    if not values:
        raise HexaposeError(f"sweep {canonical}: no values")
    if canonical in _CHOICES:
        parsed = [str(v) for v in values]
        for v in parsed:
            if v not in _CHOICES[canonical]:
                raise HexaposeError(f"sweep {canonical}: unknown value {v!r}; expected one of "
                                    f"{', '.join(_CHOICES[canonical])}")
    elif canonical == "noslip_iterations":
        parsed = [int(_number(canonical, v, 1.0, strict=False)) for v in values]
        if any(p != float(v) for p, v in zip(parsed, values)):
            raise HexaposeError(f"sweep noslip_iterations: values must be integers, got {values!r}")
    elif canonical == "foot_radius":
        parsed = [_number(canonical, v, 0.0, strict=False) for v in values]
    else:
        parsed = [_number(canonical, v, 0.0, strict=True) for v in values]
    if len(set(parsed)) != len(parsed):
        raise HexaposeError(f"sweep {canonical}: values repeat: {values!r}")
    labels = [str(v) if not isinstance(v, float) else f"{v:g}" for v in parsed]
    return canonical, parsed, labels


def _patch_toml(text: str, table: str, key: str, value: str) -> str:
    """`text` with `key = value` in `[table]` (replacing a one-line value, or added)."""
    lines = text.splitlines()
    header = re.compile(r"^\s*\[([^\[\]]+)\]\s*(#.*)?$")
    start = end = None
    for i, line in enumerate(lines):
        m = header.match(line)
        if m and start is None and m.group(1).strip() == table:
            start = i
        elif start is not None and (m or line.lstrip().startswith("[[")):
            end = i
            break
    new = f"{key} = {value}   # set by the sweep"
    if start is None:
        return text.rstrip("\n") + f"\n\n[{table}]\n{new}\n"
    end = len(lines) if end is None else end
    assign = re.compile(rf"^\s*{re.escape(key)}\s*=")
    for i in range(start + 1, end):
        if assign.match(lines[i]):
            lines[i] = new
            return "\n".join(lines) + "\n"
    lines.insert(start + 1, new)
    return "\n".join(lines) + "\n"


def _checked(text: str, parse: Callable[[str], Any], check: Callable[[Any], bool], original: str,
             what: str) -> str:
    """The patched text if it parses back to the swept value, else the original text with a
    comment saying what was overridden. A value the file's own checks refuse (a plausible
    range, a stance out of reach) is refused here, before any simulation, as loading a file
    with it would be: the grid point is `what` (e.g. "servo_kp = 1e9")."""
    try:
        parsed = parse(text)
    except HexaposeError as exc:
        raise HexaposeError(f"sweep {what}: {exc}") from None
    if check(parsed):
        return text
    return "# NOTE: this run overrode a setting of this file (see sweep.md)\n" + original


def damping_at_same_ratio(servo: Any, kp: float) -> float:
    """N m s/rad: the damping that gives a servo of gain `kp` the damping ratio `servo` has
    (zeta = d / (2 sqrt(kp J)) at a fixed J scales d with sqrt(kp))."""
    return float(servo.damping * math.sqrt(kp / servo.kp))


def apply_sweep_value(robot: Robot, scenario: Scenario, key: str, value: Any) -> tuple[Robot, Scenario]:
    """The robot and scenario of one grid point."""
    spec = robot.spec
    if key == "foot_radius":
        if value == 0.0:
            foot = FootSpec(shape="point", radius=0.0)
        else:
            foot = FootSpec(shape=spec.foot.shape if spec.foot.shape != "point" else "sphere", radius=value)
            shortest = min(leg.tibia_length for leg in spec.legs)
            if value >= shortest:
                raise HexaposeError(f"sweep foot_radius: {value:g} m must be below the tibia length {shortest:g} m")
        text = _patch_toml(_patch_toml(spec.text, "foot", "shape", f'"{foot.shape}"'), "foot", "radius",
                           repr(float(foot.radius)))
        text = _checked(text, parse_robot_toml, lambda s: s.foot == foot, spec.text, f"{key} = {value:g}")
        return Robot(dataclasses.replace(spec, foot=foot, text=text)), scenario
    if key == "servo_kp":
        servo = dataclasses.replace(spec.servo, kp=value, damping=damping_at_same_ratio(spec.servo, value))
        text = _patch_toml(_patch_toml(spec.text, "servo", "kp", repr(float(value))), "servo", "damping",
                           repr(servo.damping))
        text = _checked(text, parse_robot_toml, lambda s: s.servo == servo, spec.text, f"{key} = {value:g}")
        return Robot(dataclasses.replace(spec, servo=servo, text=text)), scenario
    if key == "friction":
        friction = (value,) + tuple(scenario.sim.friction[1:])
        sim = dataclasses.replace(scenario.sim, friction=friction)
        text = _checked(_patch_toml(scenario.text, "sim", "friction", "[" + ", ".join(map(repr, friction)) + "]"),
                        parse_scenario_toml, lambda s: s.sim == sim, scenario.text, f"{key} = {value:g}")
        return robot, dataclasses.replace(scenario, sim=sim, text=text)
    if key in _SIM_KEYS:
        sim = dataclasses.replace(scenario.sim, **{key: value})
        literal = f'"{value}"' if isinstance(value, str) else repr(value)
        text = _patch_toml(scenario.text, "sim", key, literal)
        try:
            checked = parse_scenario_toml(text)  # e.g. a timestep that does not divide the period
        except ScenarioFileError as exc:
            raise HexaposeError(f"sweep {key}: value {value!r}: {exc}") from None
        text = _checked(text, parse_scenario_toml, lambda s: s.sim == sim, scenario.text, f"{key} = {literal}")
        return robot, dataclasses.replace(scenario, sim=checked.sim, text=text)
    if key == "profile":
        motion = dataclasses.replace(scenario.motion, profile=value)
        text = _checked(_patch_toml(scenario.text, "motion", "profile", f'"{value}"'), parse_scenario_toml,
                        lambda s: s.motion == motion, scenario.text, f"{key} = {value}")
        return robot, dataclasses.replace(scenario, motion=motion, text=text)
    raise HexaposeError(f"unknown sweep key {key!r}")


def _point_row(metrics: dict[str, Any]) -> dict[str, Any]:
    rows = {}
    for c, b in metrics["corrections"].items():
        red = b.get("reduction_vs_none", {})
        rows[c] = {
            "rms_deg": {a: b["attitude"]["motion"][a]["rms_deg"] for a in AXES},
            "mean_abs_deg": {a: b["attitude"]["motion"][a]["mean_abs_deg"] for a in AXES},
            "final_deg": dict(b["attitude"]["final_deg"]),
            "reduction_mean_abs_percent": dict(red.get("mean_abs_percent", {})),
            "reduction_rms_percent": dict(red.get("rms_percent", {})),
            "reduction_final_percent": dict(red.get("final_percent", {})),
            "reduction_floor_referenced_percent": dict(b.get("reduction_floor_referenced_percent", {})),
            "excess_over_point_foot_rms_deg": dict(b.get("attitude_excess_over_point_foot_rms_deg", {})),
            "position_rms_m": b["position"]["motion"]["rms_m"],
            "min_normal_force_any_N": b["contacts"]["min_normal_force_any_N"],
            "unloaded_share_any": b["contacts"]["unloaded_share_any"],
            "tangential_internal_mean_N": b["contacts"]["tangential_internal_mean_N"],
        }
    return rows


def run_sweep(robot: Robot, scenario: Scenario, out: pathlib.Path,
              parsed: tuple[str, list[Any], list[str]], corrections: list[str], progress):
    """Run every grid point into `out/<key>=<value>/` and write the sweep's files."""
    wall0 = time.perf_counter()
    key, values, labels = parsed
    # build every variant first, so a bad value fails before any simulation or folder
    variants = [apply_sweep_value(robot, scenario, key, v) for v in values]
    out.mkdir(parents=True, exist_ok=True)
    points, results = [], []
    for value, label, (r, s) in zip(values, labels, variants):
        folder = out / f"{key}={label}"
        try:
            result = run_single(r, s, folder, corrections, progress, label=f"{key}={label} ")
        except HexaposeError as exc:
            points.append({"value": value, "label": label, "folder": folder.name,
                           "error": f"{type(exc).__name__}: {exc}"})
            continue
        results.append(result)
        points.append({"value": value, "label": label, "folder": folder.name, "error": None,
                       "corrections": _point_row(result.metrics)})
    metrics = {"sweep": {"key": key, "description": SWEEP_KEYS[key], "values": values, "labels": labels,
                         "robot": robot.name, "scenario": scenario.name, "corrections": corrections,
                         "points": points}}
    write_json(out / "metrics.json", metrics)
    _write_csv(out / "sweep.csv", key, points, corrections)
    numeric = key not in _CHOICES
    x = [v * 1e3 if key == "foot_radius" else v for v in values] if numeric else None
    x_label = {"foot_radius": "foot radius (mm)", "servo_kp": "servo kp (N m/rad)",
               "friction": "friction coefficient", "timestep": "timestep (s)",
               "noslip_iterations": "no-slip iterations", "noslip_tolerance": "no-slip tolerance"
               }.get(key, key)
    rms = {c: np.array([[p["corrections"][c]["rms_deg"][a] if not p["error"] else np.nan for a in AXES]
                        for p in points]) for c in corrections}
    sweep_figure(out / "sweep.png", key, labels, x, x_label, rms)
    write_text(out / "sweep.md", _sweep_md(metrics))
    return ExperimentResult(out=out, metrics=metrics, points=results, wall_time_s=time.perf_counter() - wall0)


def _write_csv(path: pathlib.Path, key: str, points: list[dict[str, Any]], corrections: list[str]) -> None:
    header = [key, "correction"] + [f"rms_{a}_deg" for a in AXES] + [f"mean_abs_{a}_deg" for a in AXES] \
        + [f"final_{a}_deg" for a in AXES] + [f"reduction_mean_abs_{a}_percent" for a in AXES] \
        + [f"reduction_rms_{a}_percent" for a in AXES] \
        + [f"reduction_floor_referenced_{a}_percent" for a in AXES] \
        + ["position_rms_m", "min_normal_force_N", "unloaded_share", "tangential_internal_mean_N", "error"]
    with replacing(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        for p in points:
            if p["error"]:
                w.writerow([p["label"], ""] + [""] * (len(header) - 3) + [p["error"]])
                continue
            for c in corrections:
                row = p["corrections"][c]
                cells = [row["rms_deg"][a] for a in AXES] + [row["mean_abs_deg"][a] for a in AXES] \
                    + [row["final_deg"][a] for a in AXES] \
                    + [row["reduction_mean_abs_percent"].get(a, "") for a in AXES] \
                    + [row["reduction_rms_percent"].get(a, "") for a in AXES] \
                    + [row["reduction_floor_referenced_percent"].get(a, "") for a in AXES] \
                    + [row["position_rms_m"], row["min_normal_force_any_N"], row["unloaded_share_any"],
                       row["tangential_internal_mean_N"], ""]
                w.writerow([p["label"], c] + ["" if v is None else (repr(v) if isinstance(v, float) else v)
                                              for v in cells])


def _sweep_md(metrics: dict[str, Any]) -> str:
    sw = metrics["sweep"]
    pct = lambda x: "-" if x is None else f"{x:.1f}"  # noqa: E731
    lines = [f"# Sweep of `{sw['key']}` ({sw['description']})", "",
             f"Robot `{sw['robot']}`, scenario `{sw['scenario']}`. Each grid point is a full run in its "
             "folder (report.md, figures, metrics.json). RMS attitude errors over the motion (deg) and the "
             "reduction against `none`, 1 - mean|e_c|/mean|e_none| (the paper's definition, %), and the "
             "floor-referenced one, 1 - rms(e_c - e_point)/rms(e_none - e_point) with e_point the same plan "
             "on point feet (%).", "",
             "![sweep](sweep.png)", "",
             f"| {sw['key']} | correction | RMS heading / roll / pitch (deg) | reduction h / r / p (%) |"
             " floor-referenced h / r / p (%) | min load (N) | unloaded (%) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for p in sw["points"]:
        if p["error"]:
            lines.append(f"| {p['label']} | failed | {p['error']} | | | | |")
            continue
        for c, row in p["corrections"].items():
            red = row["reduction_mean_abs_percent"]
            floor = row["reduction_floor_referenced_percent"]
            lines.append(f"| [{p['label']}]({p['folder']}/report.md) | `{c}` | "
                         + " / ".join(f"{row['rms_deg'][a]:.4f}" for a in AXES) + " | "
                         + (" / ".join(pct(red.get(a)) for a in AXES) if red else "-") + " | "
                         + (" / ".join(pct(floor.get(a)) for a in AXES) if floor else "-") + " | "
                         + f"{row['min_normal_force_any_N']:.2f} | {100 * row['unloaded_share_any']:.1f} |")
    return "\n".join(lines) + "\n"
