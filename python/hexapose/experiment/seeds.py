"""The experiment repeated over sensor seeds, every reduction with a confidence interval.

A real robot's attitude sensor adds noise and a bias to every reading, so one run's
reduction is one draw of a random number. `run_seeds` asks how large that randomness is
against the effect: per grid point (a robot and scenario, or a combination of sweep values)
and foot correction it computes the two reductions of `metrics.py` (the paper's,
1 - mean|e_c| / mean|e_none|, and the floor-referenced one, 1 - rms(e_c - e_point) /
rms(e_none - e_point)) once per seed, then over the seeds:

- the mean and the 95 % confidence interval of the mean, a Student t interval,
  mean +- t(0.975, n - 1) s / sqrt(n);
- the 95 % prediction interval of one run, mean +- t(0.975, n - 1) s sqrt(1 + 1 / n): where
  the reduction of a single experiment on the hardware would fall;
- `detectable`: the prediction interval excludes 0, i.e. one experiment on that hardware
  tells the correction's effect (its sign) from no effect; `mean_nonzero`: the confidence
  interval of the mean excludes 0 (enough repeated experiments would).

The physics does not depend on the seed: the servo model is deterministic and the sensor
reads the recorded motion afterwards without acting on it (the experiment is open loop;
tested). So each (grid point, correction) is simulated once, in parallel worker processes,
and every seed draws the sensor's readings over that recorded motion (`Imu.measure_series`):
the seed's bias (one sensor, one session: the same for every run of the seed) and for each
run its own noise. Simulating the physics once per seed would give identical copies.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import pathlib
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import _core
from ..errors import HexaposeError
from ..outputs import write_text
from ..report import write_json
from ..robot import Robot
from ..scenario import Scenario
from ..sim import Imu
from .figures import seeds_figure
from .metrics import AXES, compute_metrics
from .result import ExperimentResult
from .simulation import REFERENCE_CORRECTION, Simulation, point_foot_robot, simulate_all, worker_count
from .sweep import apply_sweep_value

__all__ = ["DEFAULT_SEEDS", "DEFINITIONS", "t_quantile_975", "interval_stats", "run_seeds",
           "sensor_variant_logs"]

DEFAULT_SEEDS = 20
DEFINITIONS = {"paper": "1 - mean|e_c|/mean|e_none| over the motion (the paper's)",
               "paper_from_start": "the same with each run's errors relative to its settled start "
                                   "(the sensor zeroed at t = 0: removes a constant bias)",
               "floor_referenced": "1 - rms(e_c - e_point)/rms(e_none - e_point) over the motion"}
"""The two reductions, percent, by their keys in this module's output."""
_Z975 = 1.959963984540054
_T975 = (12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
         2.262157, 2.228139)
"""t(0.975, df) for df = 1 .. 10."""


def t_quantile_975(df: int) -> float:
    """The 97.5 % quantile of Student's t with `df` >= 1 degrees of freedom: the printed table's
    values to df = 10, then the Cornish-Fisher expansion of Abramowitz and Stegun 26.7.5
    (error < 1e-5 from df = 10)."""
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    if df <= 10:
        return _T975[df - 1]
    z, v = _Z975, float(df)
    return (z + (z ** 3 + z) / (4 * v) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * v ** 2)
            + (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / (384 * v ** 3)
            + (79 * z ** 9 + 776 * z ** 7 + 1482 * z ** 5 - 1920 * z ** 3 - 945 * z) / (92160 * v ** 4))


def interval_stats(values: list[float | None]) -> dict[str, Any]:
    """Mean, standard deviation, the t confidence interval of the mean and the prediction
    interval of one more value (95 %), over the non-None `values` (at least 2)."""
    x = np.array([v for v in values if v is not None], dtype=np.float64)
    n = len(x)
    if n < 2:
        return {"n": n, "mean": float(x[0]) if n else None, "sd": None, "ci95": None,
                "pi95": None, "detectable": False, "mean_nonzero": False,
                "share_positive": float(np.mean(x > 0)) if n else None}
    mean, sd = float(x.mean()), float(x.std(ddof=1))
    t = t_quantile_975(n - 1)
    ci = (mean - t * sd / math.sqrt(n), mean + t * sd / math.sqrt(n))
    pi = (mean - t * sd * math.sqrt(1 + 1 / n), mean + t * sd * math.sqrt(1 + 1 / n))
    excludes = lambda lo_hi: lo_hi[0] > 0.0 or lo_hi[1] < 0.0  # noqa: E731
    return {"n": n, "mean": mean, "sd": sd, "ci95": list(ci), "pi95": list(pi),
            "detectable": bool(excludes(pi)), "mean_nonzero": bool(excludes(ci)),
            "share_positive": float(np.mean(x > 0))}


# --- seeds --------------------------------------------------------------------------------


def sensor_variant_logs(scenario: Scenario, logs: dict[str, Any], reference: Any | None,
                        seed: int) -> tuple[dict[str, Any], Any | None]:
    """The logs as the scenario's sensor with `seed` reads them: run j (the corrections in
    order, the point-foot reference last) gets the seed's bias and its own noise."""
    imu = Imu(dataclasses.replace(scenario.sensor, seed=seed))

    def read(log, run):
        R = imu.measure_series(log.sim_times, log.R_WB, run=run)
        return dataclasses.replace(log, R_WB_imu=R, euler=_core.matrices_to_euler(R, "paper"))

    out = {c: read(log, j) for j, (c, log) in enumerate(logs.items())}
    return out, (read(reference, len(logs)) if reference is not None else None)


def _true_attitude(logs: dict[str, Any], reference: Any | None) -> tuple[dict[str, Any], Any | None]:
    """The logs read by an exact sensor (the true attitude)."""
    exact = lambda log: dataclasses.replace(log, R_WB_imu=log.R_WB, euler=log.euler_true)  # noqa: E731
    return {c: exact(log) for c, log in logs.items()}, (exact(reference) if reference is not None else None)


def _seed_row(metrics: dict[str, Any]) -> dict[str, Any]:
    """Per correction: the two reductions and the RMS error per axis, from compute_metrics."""
    row = {}
    for c, block in metrics["corrections"].items():
        red = block.get("reduction_vs_none", {}).get("mean_abs_percent", {})
        start = block.get("reduction_vs_none_relative_to_settled_start", {}).get("mean_abs_percent", {})
        floor = block.get("reduction_floor_referenced_percent", {})
        row[c] = {"paper": {a: red.get(a) for a in AXES} if red else None,
                  "paper_from_start": {a: start.get(a) for a in AXES} if start else None,
                  "floor_referenced": {a: floor.get(a) for a in AXES} if floor else None,
                  "rms_deg": {a: block["attitude"]["motion"][a]["rms_deg"] for a in AXES}}
    return row


@dataclass
class _Point:
    label: str
    values: dict[str, Any]
    robot: Robot
    scenario: Scenario
    logs: dict[str, Any] = dataclasses.field(default_factory=dict)
    reference: Any = None


def _grid_points(robot: Robot, scenario: Scenario, grid: list[tuple[str, list[Any], list[str]]]
                 ) -> list[_Point]:
    if not grid:
        return [_Point("", {}, robot, scenario)]
    points = []
    for combo in itertools.product(*[list(zip(values, labels)) for _, values, labels in grid]):
        r, s = robot, scenario
        for (key, _, _), (value, _) in zip(grid, combo):
            r, s = apply_sweep_value(r, s, key, value)
        label = ",".join(f"{key}={lab}" for (key, _, _), (_, lab) in zip(grid, combo))
        points.append(_Point(label, {key: value for (key, _, _), (value, _) in zip(grid, combo)}, r, s))
    return points


def run_seeds(robot: Robot, scenario: Scenario, out: pathlib.Path, n_seeds: int,
              corrections: list[str], grid: list[tuple[str, list[Any], list[str]]] | None = None,
              progress=None, workers: int | None = None):
    """Simulate every grid point's corrections and point-foot reference once (in `workers`
    processes, default min(2, cores)), read them with `n_seeds` sensor seeds (the scenario's
    seed, + 1, ...), and write metrics.json, report.md, seeds.csv and reductions.png into
    `out`. Returns an ExperimentResult (metrics as in metrics.json)."""
    if n_seeds < 2:
        raise HexaposeError(f"seeds: {n_seeds} seed(s) give no interval; use 2 or more (20 is the default)")
    if "none" not in corrections or len(corrections) < 2:
        raise HexaposeError("seeds: the reductions need `none` and at least one correction, got "
                            + ", ".join(corrections))
    wall0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    points = _grid_points(robot, scenario, grid or [])
    jobs, owners = [], []  # the simulations, and whose each is: (point index, run name)
    for i, p in enumerate(points):
        for c in corrections:
            jobs.append(Simulation(p.robot.spec, p.scenario, c, snapshots=False))
            owners.append((i, c))
        point_robot = point_foot_robot(p.robot)
        if point_robot is not None:
            jobs.append(Simulation(point_robot.spec, p.scenario, REFERENCE_CORRECTION, snapshots=False))
            owners.append((i, "point ref"))
    workers = min(2, worker_count(len(jobs))) if workers is None else workers
    sim_task = seed_task = None
    if progress is not None:
        sim_task = progress.add_task("simulations", total=len(jobs))
        seed_task = progress.add_task("seeds", total=n_seeds * len(points))
    advance = (lambda task: (lambda: progress.update(task, advance=1))) if progress is not None \
        else (lambda task: (lambda: None))
    logs_played = simulate_all(jobs, workers, on_done=advance(sim_task))
    for (i, name), log in zip(owners, logs_played):
        if name == "point ref":
            points[i].reference = log
        else:
            points[i].logs[name] = log
    t_sim = time.perf_counter()

    seeds = [scenario.sensor.seed + k for k in range(n_seeds)]
    results = []
    tick = advance(seed_task)
    for p in points:
        logs = {c: p.logs[c] for c in corrections}  # scenario order, whatever finished first
        per_seed = []
        for seed in seeds:
            seed_logs, seed_ref = sensor_variant_logs(p.scenario, logs, p.reference, seed)
            per_seed.append(_seed_row(compute_metrics(p.robot, p.scenario, seed_logs, seed_ref)))
            tick()
        exact = _seed_row(compute_metrics(p.robot, p.scenario, *_true_attitude(logs, p.reference)))
        stats: dict[str, Any] = {}
        for c in corrections:
            if c == "none":
                continue
            stats[c] = {}
            for d in DEFINITIONS:
                if per_seed[0][c][d] is None:
                    continue
                stats[c][d] = {a: interval_stats([row[c][d][a] for row in per_seed]) for a in AXES}
        results.append({"label": p.label, "values": p.values, "foot_radius_m": p.robot.foot_radius,
                        "servo_kp_Nm_per_rad": p.robot.spec.servo.kp,
                        "stats": stats, "exact_sensor": exact, "per_seed": per_seed})
    metrics = {
        "seeds": {"n": n_seeds, "values": seeds, "robot": robot.name, "scenario": scenario.name,
                  "corrections": corrections, "grid": [{"key": k, "values": v} for k, v, _ in grid or []],
                  "interval": "Student t over seeds, 95 %: ci95 of the mean, pi95 of one run; "
                              "detectable = pi95 excludes 0, mean_nonzero = ci95 excludes 0",
                  "definitions": DEFINITIONS,
                  "sensor": dataclasses.asdict(scenario.sensor),
                  "sim": dataclasses.asdict(scenario.sim),
                  "points": results},
    }
    write_json(out / "metrics.json", metrics)
    _write_csv(out / "seeds.csv", results, corrections)
    seeds_figure(out / "reductions.png", results, corrections)
    write_text(out / "report.md", seeds_report(metrics))
    write_text(out / "scenario.toml", scenario.text)
    write_text(out / "robot.toml", robot.spec.text)
    t_end = time.perf_counter()
    return ExperimentResult(out=out, metrics=metrics, wall_time_s=t_end - wall0,
                            timing={"simulation_s": t_sim - wall0, "seeds_s": t_end - t_sim,
                                    "total_s": t_end - wall0})


def _write_csv(path: pathlib.Path, results: list[dict[str, Any]], corrections: list[str]) -> None:
    lines = ["point,seed_index,correction,definition," + ",".join(f"{a}_percent" for a in AXES)]
    for p in results:
        for k, row in enumerate(p["per_seed"]):
            for c in corrections:
                for d in DEFINITIONS:
                    if c == "none" or row[c][d] is None:
                        continue
                    cells = ["" if row[c][d][a] is None else repr(row[c][d][a]) for a in AXES]
                    lines.append(f"\"{p['label']}\",{k},{c},{d}," + ",".join(cells))
    write_text(path, "\n".join(lines) + "\n")


def _fmt(s: dict[str, Any]) -> str:
    if s["mean"] is None:
        return "-"
    if s["ci95"] is None:
        return f"{s['mean']:.1f}"
    mark = " **D**" if s["detectable"] else ""
    return (f"{s['mean']:.1f} [{s['ci95'][0]:.1f}, {s['ci95'][1]:.1f}] "
            f"({s['pi95'][0]:.0f}, {s['pi95'][1]:.0f}){mark}")


def seeds_table(metrics: dict[str, Any]) -> list[str]:
    """Markdown table lines: per grid point, correction and definition, each axis as
    mean [95 % CI of the mean] (95 % prediction interval of one run), **D** = detectable."""
    sd = metrics["seeds"]
    lines = ["| point | correction | reduction | heading (%) | roll (%) | pitch (%) |",
             "| --- | --- | --- | --- | --- | --- |"]
    for p in sd["points"]:
        for c, by_def in p["stats"].items():
            for d, by_axis in by_def.items():
                lines.append(f"| {p['label'] or 'scenario'} | `{c}` | {d.replace('_', '-')} | "
                             + " | ".join(_fmt(by_axis[a]) for a in AXES) + " |")
    return lines


def seeds_report(metrics: dict[str, Any]) -> str:
    sd = metrics["seeds"]
    sensor = sd["sensor"]
    lines = [f"# `{sd['scenario']}` on `{sd['robot']}` over {sd['n']} sensor seeds", "",
             "Every reduction, percent, as mean [95 % confidence interval of the mean] (95 % "
             "prediction interval of one run), over the seeds; Student t intervals. **D**: "
             "detectable in one experiment (the prediction interval excludes 0). Paper's "
             f"reduction: {DEFINITIONS['paper']}; paper-from-start: {DEFINITIONS['paper_from_start']}; "
             f"floor-referenced: {DEFINITIONS['floor_referenced']}. "
             "The physics is simulated once per point and correction (it does not depend on the "
             "seed); each seed draws the sensor's bias (shared by the runs of the seed) and "
             "each run's noise over it.", "",
             f"Sensor: noise {sensor['noise_deg']} deg, bias {sensor['bias_deg']} deg + random "
             f"bias sigma {sensor['bias_sigma_deg']} deg, resolution {sensor['resolution_deg']} deg, "
             f"rate {sensor['rate']} Hz, latency {sensor['latency']} s. Seeds {sd['values'][0]} "
             f"to {sd['values'][-1]}.", "",
             "![reductions](reductions.png)", ""]
    lines += seeds_table(metrics)
    lines += ["", "RMS attitude error over the motion with the exact sensor (deg, heading / roll / pitch):", "",
              "| point | correction | RMS error (deg) |", "| --- | --- | --- |"]
    for p in sd["points"]:
        for c, row in p["exact_sensor"].items():
            lines.append(f"| {p['label'] or 'scenario'} | `{c}` | "
                         + " / ".join(f"{row['rms_deg'][a]:.4f}" for a in AXES) + " |")
    return "\n".join(lines) + "\n"
