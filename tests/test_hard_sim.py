"""A simulation as hard as a robot (issue 17, item 5): the hardware-like attitude sensor in
`drive` and `serve`, legs and body that collide with the terrain, friction an option."""

from __future__ import annotations

import csv
import json
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from hexapose import Robot
from hexapose.cli import main
from hexapose.runtime.bodies import SimBody, sensor_settings
from hexapose.drive.ramp import RampWalk, run_ramp
from hexapose.errors import HexaposeError
from hexapose.pose import Pose
from hexapose.sim import SimSettings
from hexapose.sim.ground import GroundSettings
from hexapose.sim.imu import Imu, ImuStream
from hexapose.sim.mjcf import LIMB_HIT_SUFFIX, robot_to_mjcf

FORWARD = """
[[command]]
t = 0.0
velocity = [0.05, 0.0, 0.0]
"""
STEP_4CM = GroundSettings(step_height=0.04, step_start=0.35)


@pytest.fixture(scope="module")
def robot():
    return Robot.default()


def _rows(path):
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) if r[k] != "" else math.nan for r in rows]) for k in rows[0]}


def _motion(n: int = 400, dt: float = 0.0005) -> tuple[np.ndarray, np.ndarray]:
    """A body rocking in roll and pitch (a few degrees at 2-3 Hz), sampled every dt."""
    t = np.arange(n) * dt
    R = np.stack([Pose.from_euler(np.zeros(3), np.radians([2.0 * math.sin(3 * k), 4.0 * math.sin(13 * k),
                                                           3.0 * math.cos(17 * k)]), "paper").rotation
                  for k in t])
    return t, R


# --- the sensor -----------------------------------------------------------------------------

def _read_live(settings, t, R) -> np.ndarray:
    """(K, 3, 3): the drive's sensor (ImuStream) fed the motion sample by sample, read at each."""
    stream = ImuStream(settings)
    live = []
    for tk, Rk in zip(t, R):
        stream.observe(tk, Rk)
        live.append(stream.reading(tk))
    return np.array(live)


def test_the_live_sensor_reads_what_the_experiments_sensor_reads_to_the_bit():
    # the drive's sensor (ImuStream, fed step by step) and the experiment's (measure_series over
    # the recorded motion) are one error model: bias, noise, 200 Hz hold, latency, resolution
    settings = sensor_settings("hardware-like", seed=3)
    t, R = _motion()
    series = Imu(settings).measure_series(t, R)
    assert np.array_equal(_read_live(settings, t, R), series)
    # and it is not the truth: the bias of the seed and the 5 ms latency show
    err = np.degrees(np.abs(np.array([Pose(np.zeros(3), a).euler("paper") - Pose(np.zeros(3), b).euler("paper")
                                      for a, b in zip(series, R)])))
    assert err.max() > 0.01


def test_a_drifting_sensors_heading_error_grows_as_drift_times_time_live_as_in_the_series():
    # a gyro-only heading (drift_deg_s): the reading's heading error is drift x t at the output's
    # instant (the held 200 Hz output, 5 ms late), the same live as over the recorded motion
    import dataclasses

    settings = dataclasses.replace(sensor_settings("hardware-like", seed=3), drift_deg_s=(0.5, 0.0, 0.0))
    t, R = _motion()
    series = Imu(settings).measure_series(t, R)
    without = Imu(sensor_settings("hardware-like", seed=3)).measure_series(t, R)
    assert np.array_equal(_read_live(settings, t, R), series)
    heading = lambda Rs: np.degrees(np.unwrap(np.arctan2(Rs[:, 1, 0], Rs[:, 0, 0])))  # noqa: E731
    grown = heading(series) - heading(without)
    made_at = np.floor(t * 200.0 + 1e-9) / 200.0
    np.testing.assert_allclose(grown, 0.5 * made_at, atol=0.02)
    assert not settings.is_live  # Imu.read (noise and a fixed bias) cannot give it


def test_the_sensor_holds_each_reading_for_its_output_period_and_lags_by_its_latency():
    s = sensor_settings("hardware-like", seed=0)
    assert (s.rate, s.latency) == (200.0, 0.005)
    t, R = _motion(n=200)
    stream = ImuStream(s)
    out = []
    for tk, Rk in zip(t, R):
        stream.observe(tk, Rk)
        out.append(stream.reading(tk))
    out = np.array(out)
    # 0.5 ms samples, 5 ms output period: readings change only at multiples of 5 ms
    changes = np.flatnonzero(np.any(np.diff(out, axis=0) != 0, axis=(1, 2))) + 1
    assert changes.size and np.allclose(np.round(t[changes] * 200) / 200, t[changes], atol=1e-9)


def test_the_hardware_like_sensor_is_the_paper_hardware_presets_and_seeds_differ():
    a, b = sensor_settings("hardware-like", 0), sensor_settings("paper-hardware", 0)
    assert a == b and a.bias_sigma_deg == (0.05, 0.05, 0.05) and a.noise_deg == (0.01, 0.01, 0.01)
    assert sensor_settings("perfect") is None
    assert not np.array_equal(Imu(sensor_settings("hardware-like", 1)).bias(),
                              Imu(sensor_settings("hardware-like", 2)).bias())
    with pytest.raises(HexaposeError, match="seed"):
        sensor_settings("hardware-like", -1)
    with pytest.raises(HexaposeError, match="not one of"):
        sensor_settings("ideal")


def _q0(robot):
    from hexapose.controller import Controller

    return Controller(robot, rate=200.0).state.joint_commands


def test_the_default_simulated_body_reads_the_truth_bit_for_bit(robot):
    body = SimBody(robot)
    body.start(_q0(robot), _NullEvents(), 0.0)
    body.advance(0.05)
    assert body.sensor is None
    assert np.array_equal(body.attitude(), body.sim.body_rotation())


def test_drive_with_the_hardware_like_sensor_levels_on_the_reading_and_logs_the_truth(tmp_path):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    runs = {}
    for name, extra in (("perfect", []), ("hw", ["--sensor", "hardware-like", "--sensor-seed", "4"])):
        out = tmp_path / name
        assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1.5", "--out", str(out),
                     *extra]) == 0
        runs[name] = (json.loads((out / "run.json").read_text()), _rows(out / "attitude.csv"),
                      (out / "report.md").read_text())
    (s_p, a_p, rep_p), (s_h, a_h, rep_h) = runs["perfect"], runs["hw"]
    assert s_p["body_summary"]["sensor"] == "perfect" and "true_roll_deg" not in a_p
    assert s_h["body_summary"]["sensor"]["seed"] == 4 and s_h["body_summary"]["sensor"]["latency"] == 0.005
    # the reading (what the controller levelled on) is not the truth; the truth is beside it
    d = np.abs(a_h["roll_deg"] - a_h["true_roll_deg"])
    assert 1e-4 < np.median(d) < 0.5
    # and the walk differs from the perfect sensor's: the controller levelled on the reading
    assert not np.array_equal(a_h["true_roll_deg"], a_p["roll_deg"])
    assert "hardware-like: seed 4" in rep_h and "perfect (the truth)" in rep_p


# --- friction ---------------------------------------------------------------------------------

def test_friction_is_an_option_range_checked_and_reported(tmp_path, capsys):
    script = tmp_path / "fwd.toml"
    script.write_text(FORWARD)
    out = tmp_path / "mu"
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1", "--out", str(out),
                 "--friction", "0.4"]) == 0
    s = json.loads((out / "run.json").read_text())["body_summary"]
    assert s["friction"] == 0.4 and 0.0 <= s["friction_at_cone_share"] <= 1.0
    assert 0.0 < s["friction_use_peak"] <= 1.0 + 1e-6
    assert "friction 0.4" in (out / "report.md").read_text()
    for bad in ("0", "-1", "11", "nan"):
        assert main(["drive", "--sim-time", "--commands", str(script), "--friction", bad,
                     "--out", str(tmp_path / "x")]) == 2
        err = capsys.readouterr().err
        assert "--friction" in err and ("0.05 .. 10" in err or "finite" in err)
        assert not (tmp_path / "x").exists()


def test_a_lower_friction_puts_the_feet_at_the_cone_more_often(robot):
    # the share at the cone is read from MuJoCo's contact forces: on a 15 deg ramp the feet
    # need tan 15 = 0.27 of their load sideways; at 0.3 they are near the cone far more than at 1
    shares = {}
    for mu in (1.0, 0.3):
        body = SimBody(robot, ground=GroundSettings(slope=math.radians(15.0), ramp_start=-20.0), friction=mu)
        assert body.sim.model.geom_friction[body.sim.ground_geom_id, 0] == mu
        body.start(_q0(robot), _NullEvents(), 0.0)
        for k in range(1, 101):
            body.advance(k * 0.005)
        shares[mu] = body.summary()["friction_use_peak"]
    assert shares[0.3] > 2.0 * shares[1.0]
    with pytest.raises(HexaposeError, match="friction"):
        SimBody(robot, friction=0.0)


class _NullEvents:
    def write(self, _event) -> None:
        pass


# --- legs and body against the terrain --------------------------------------------------------

def test_flat_ground_models_are_unchanged_by_the_limb_collision_geoms(robot):
    # the paper's experiment and the walks run on flat ground: their MJCF is the same text
    # whether the limbs collide with terrain or not, so their results are unchanged to the bit
    for base in (SimSettings(), SimSettings(integrator="implicitfast", contact="soft")):
        on = robot_to_mjcf(robot.spec, base)
        off = robot_to_mjcf(robot.spec, SimSettings(**{**base.__dict__, "limb_collision": "off"}))
        assert on == off and LIMB_HIT_SUFFIX not in on


def test_on_a_step_every_leg_link_and_the_body_collide_with_it_and_with_nothing_else(robot):
    root = ET.fromstring(robot_to_mjcf(robot.spec, SimSettings(ground=STEP_4CM)))
    geoms = {g.get("name"): g for g in root.iter("geom")}
    hits = [n for n in geoms if n.endswith(LIMB_HIT_SUFFIX)]
    assert len(hits) == 1 + 3 * robot.spec.n_legs
    bit = lambda g, k: int(g.get(k, "1"))  # noqa: E731
    step, flat = geoms["ground_step"], geoms["ground"]
    for n in hits:
        g = geoms[n]
        assert bit(step, "contype") & bit(g, "conaffinity")                   # the step: yes
        assert not bit(flat, "contype") & bit(g, "conaffinity")               # the flat plane: no
        assert not bit(g, "contype")                                          # limbs, feet: no
    for n in hits:
        for foot in (f for f in geoms if f.endswith("_foot")):
            f = geoms[foot]
            assert not (bit(f, "contype") & bit(geoms[n], "conaffinity"))


def _step_walk(limb_collision: str) -> RampWalk:
    # the 4 cm step with the 3 cm default swing: a rear shin meets the step's edge about 2 s in
    return RampWalk(slope_deg=0.0, ledge_height=0.04, limb_collision=limb_collision, walk_s=3.0, stand_s=0.2)


def test_a_shin_no_longer_passes_through_the_steps_edge(robot, tmp_path):
    deepest = {}
    for lc in ("off", "terrain"):
        run_ramp(robot, _step_walk(lc), tmp_path / lc, report=False)
        b = json.loads((tmp_path / lc / "run.json").read_text())["body_summary"]
        assert b["limb_collision"] == lc
        deepest[lc] = (b["limb_terrain_penetration_m"], b["limb_terrain_penetration_geom"])
    # before: a tibia 3 mm into the step (the distance query of the geoms that do not collide);
    # after: MuJoCo's contact depth, a fraction of a millimetre
    assert deepest["off"][0] > 2e-3 and "tibia" in deepest["off"][1]
    assert deepest["terrain"][0] < 0.5e-3


@pytest.mark.parametrize("args, words", [
    (["--kinematics", "--sensor", "hardware-like"], "for the simulated robot"),
    (["--kinematics", "--friction", "0.5"], "for the simulated robot"),
    (["--kinematics", "--sensor-drift", "0.2"], "for the simulated robot"),
    (["--sensor-drift", "12"], "SENSOR_DRIFT_MAX_DEG_S"),
    (["--friction", "20"], "--friction"),
    (["--sensor", "ideal"], "--sensor"),
])
def test_serve_takes_the_sensor_and_friction_for_the_simulated_robot_only(args, words):
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "hexapose", "serve", "--no-browser", *args],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert words in r.stderr


def test_a_walk_down_starts_on_the_step_and_steps_backwards_off_it(robot, tmp_path):
    walk = RampWalk(slope_deg=0.0, ledge_height=0.02, ledge_start=-0.35, speed=-0.05,
                    stand_s=0.5)  # 20 s, 1 m: every foot off the step and the body down
    m = run_ramp(robot, walk, tmp_path / "down", report=False)
    # a foot found the lower ground behind the edge, and the body came down the step's height
    assert m.t_on_ramp_s is not None and m.t_on_ramp_s > walk.start_s
    assert m.climbed_m == pytest.approx(-0.02, abs=0.006)
    assert m.walked_m > 0.3


def test_the_terrain_table_rewrites_only_its_part_of_the_doc(tmp_path):
    from bench_scripts import load_bench

    tt = load_bench("terrain_table")
    doc = tmp_path / "c.md"
    doc.write_text(f"before\n{tt.BEGIN}\nold table\n{tt.END}\nafter\n")
    tt.write_doc(doc, "new table")
    assert doc.read_text() == f"before\n{tt.BEGIN}\nnew table\n{tt.END}\nafter\n"
    # every ramp and step in both directions, the stones forward, every gait and sensor: one job each
    jobs = tt.jobs_of(list(tt.GROUNDS), list(tt.GAITS), list(tt.SENSORS), 1.0, list(tt.DIRECTIONS))
    assert len(jobs) == (5 * 2 + 1) * 3 * 2 and len({tuple(sorted(j.items())) for j in jobs}) == len(jobs)
    assert {j["direction"] for j in jobs if j["ground"] == "stones-2"} == {"up"}
