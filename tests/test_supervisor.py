"""The real-time loop's supervisor (runtime/supervisor.py; issue 16, item 3): each rule on synthetic
measurement sequences, its settings and the robot file's [supervisor] table. The supervisor in
runs (the loop's stop path, the simulated and the virtual robot, the page):
tests/test_supervisor_runs.py."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from hexapose import Pose, Robot
from hexapose.runtime.stops import STOP_CODES, SUPERVISOR_STOPS
from hexapose.runtime.supervisor import SUPERVISOR_CODES, Commanded, Measurement, Supervisor, SupervisorSettings
from hexapose.errors import HexaposeError
from hexapose.robot_file import RobotFileError, parse_robot_toml
from hexapose.robots import DEFAULT_ROBOT, packaged_robot_path

RATE = 200.0
DT = 1.0 / RATE
LEVEL = np.eye(3)


def _R(roll_deg: float = 0.0, pitch_deg: float = 0.0, heading_deg: float = 0.0) -> np.ndarray:
    return Pose.from_euler(np.zeros(3), [heading_deg, roll_deg, pitch_deg], "paper", degrees=True).rotation


def _run(sup: Supervisor, seconds: float, cmd, meas, t0: float = 0.0):
    """Tick `sup` at RATE for `seconds` from t0 with `cmd(t)` and `meas(t)`: (the trip or None,
    the time after the last tick)."""
    n = int(round(seconds * RATE))
    for k in range(n):
        t = t0 + k * DT
        trip = sup.check(t, cmd(t), meas(t))
        if trip is not None:
            return trip, t
    return None, t0 + n * DT


def _level_cmd(**kw):
    return lambda t: Commanded(R_WB=LEVEL, **kw)


# --- fell ----------------------------------------------------------------------------------------


def test_a_tilt_beyond_the_margin_for_less_than_the_debounce_does_not_stop_and_for_longer_does():
    s = SupervisorSettings()
    sup = Supervisor(s)
    # level, then 20 deg for 0.2 s (< 0.25 s debounce), then level again: no stop
    trip, t = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=_R(20.0) if 0.5 <= t < 0.7 else LEVEL))
    assert trip is None
    # 20 deg from then on: a stop once it has held the debounce, not before
    trip, t_trip = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=_R(20.0)), t0=t)
    assert trip is not None and trip.code == "fell" and trip.code in STOP_CODES
    assert t_trip - t == pytest.approx(s.debounce_s, abs=DT + 1e-9)
    assert "fell:" in trip.reason and "20.0 deg from its commanded attitude" in trip.reason
    assert trip.details["tilt_error_deg"] == pytest.approx(20.0, abs=1e-6)


def test_a_tilt_within_the_margin_never_stops():
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 2.0, _level_cmd(), lambda t: Measurement(attitude=LEVEL))
    trip, _ = _run(sup, 10.0, _level_cmd(), lambda t: Measurement(attitude=_R(0.0, 14.0)), t0=2.0)
    assert trip is None
    assert sup.worst["tilt_error_deg"] == pytest.approx(14.0, abs=1e-6)


def test_a_commanded_tilt_is_not_a_fall_and_the_heading_does_not_matter():
    sup = Supervisor(SupervisorSettings())
    # the controller tilts the body 25 deg (roll) at 10 deg/s and the body follows, turned about
    # its heading by 90 deg (the sensor's own heading zero)
    cmd = lambda t: Commanded(R_WB=_R(min(25.0, 10.0 * t)))  # noqa: E731
    trip, _ = _run(sup, 4.0, cmd, lambda t: Measurement(attitude=_R(min(25.0, 10.0 * t), heading_deg=90.0)))
    assert trip is None and sup.worst["tilt_error_deg"] < 1e-6
    # commanded 25 deg, measured level: that is 25 deg from the command
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 1.0, lambda t: Commanded(R_WB=_R(25.0) if t > 0.1 else LEVEL),
                   lambda t: Measurement(attitude=LEVEL))
    assert trip is not None and trip.code == "fell"


def test_starting_on_a_slope_is_not_a_fall_levelled_or_open_loop():
    # the body starts 20 deg nose up (standing on a 20 deg slope): open loop the controller takes
    # its W as level (its estimate of up +z), so the command is 20 deg off gravity; where the legs
    # hold it is the start's own tilt: not a fall
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 3.0, lambda t: Commanded(R_WB=LEVEL, up_W=np.array([0.0, 0.0, 1.0])),
                   lambda t: Measurement(attitude=_R(0.0, -20.0)))
    assert trip is None and sup.start_tilt_deg == pytest.approx(20.0, abs=1e-6)
    # ... but a body that then turns away from its legs by 25 deg has fallen
    trip, _ = _run(sup, 1.0, lambda t: Commanded(R_WB=LEVEL), lambda t: Measurement(attitude=_R(25.0, -20.0)),
                   t0=3.0)
    assert trip is not None and trip.code == "fell"


def test_a_body_that_starts_beyond_any_standing_tilt_is_stopped_at_once():
    sup = Supervisor(SupervisorSettings())
    trip = sup.check(0.0, Commanded(R_WB=LEVEL), Measurement(attitude=_R(170.0)))  # upside down
    assert trip is not None and trip.code == "fell" and "started 170 deg" in trip.reason


def test_a_non_finite_attitude_is_no_measurement_for_the_supervisor():
    sup = Supervisor(SupervisorSettings())
    nan = np.full((3, 3), np.nan)
    trip, _ = _run(sup, 1.0, _level_cmd(), lambda t: Measurement(attitude=nan))
    assert trip is None and sup.up_W is None  # and it takes no reference from it


# --- dropped -------------------------------------------------------------------------------------


def test_a_body_below_its_height_by_more_than_the_margin_for_the_debounce_is_dropped():
    s = SupervisorSettings()
    cmd = lambda t: Commanded(height=0.29)  # noqa: E731
    sup = Supervisor(s)
    trip, _ = _run(sup, 5.0, cmd, lambda t: Measurement(height=0.29 - 0.04))  # 4 cm: a step, not a drop
    assert trip is None
    trip, _ = _run(sup, 1.0, cmd, lambda t: Measurement(height=0.29 - 0.06 if t < 5.2 else 0.29), t0=5.0)
    assert trip is None  # 6 cm for 0.2 s: within the debounce
    trip, t = _run(sup, 1.0, cmd, lambda t: Measurement(height=0.29 - 0.06), t0=6.0)
    assert trip is not None and trip.code == "dropped" and t - 6.0 == pytest.approx(s.debounce_s, abs=DT + 1e-9)
    assert "60 mm below its commanded 290 mm" in trip.reason


# --- unloaded ------------------------------------------------------------------------------------


def _loads(n_loaded: int) -> np.ndarray:
    return np.array([10.0] * n_loaded + [0.0] * (6 - n_loaded))


def test_fewer_feet_loaded_than_the_gait_needs_for_longer_than_a_hand_over_is_unloaded():
    s = SupervisorSettings()
    sup = Supervisor(s)
    # a tripod's hand-overs: two feet loaded for 0.1 s every 0.5 s, for 5 s: walking
    trip, _ = _run(sup, 5.0, lambda t: Commanded(needed_feet=3),
                   lambda t: Measurement(loads=_loads(2 if (t % 0.5) < 0.1 else 3)))
    assert trip is None
    # three feet in stance but NaN loads count as none
    trip, t = _run(sup, 1.0, lambda t: Commanded(needed_feet=3),
                   lambda t: Measurement(loads=np.array([10.0, 10.0, np.nan, 0.0, 0.0, 0.0])), t0=5.0)
    assert trip is not None and trip.code == "unloaded" and t - 5.0 > s.handover_s
    assert "2 of 6 feet carry load (the gait needs 3)" in trip.reason
    # none loaded: the robot lifted off its feet, said so
    trip, _ = _run(Supervisor(s), 1.0, lambda t: Commanded(needed_feet=3), lambda t: Measurement(loads=_loads(0)))
    assert trip is not None and trip.code == "unloaded"
    assert "no foot carries load (the robot is lifted, or fell onto its body; the gait needs 3)" in trip.reason


def test_the_feet_needed_follow_the_gait_stance_when_fewer_than_three():
    sup = Supervisor(SupervisorSettings())
    trip, _ = _run(sup, 2.0, lambda t: Commanded(needed_feet=2), lambda t: Measurement(loads=_loads(2)))
    assert trip is None


# --- stuck ---------------------------------------------------------------------------------------


def test_a_commanded_motion_the_body_does_not_follow_is_stuck_after_the_window():
    s = SupervisorSettings()
    sup = Supervisor(s)
    cmd = lambda t: Commanded(speed=0.05, position=np.array([0.05 * t, 0.0]))  # noqa: E731
    # the body follows at 80 % of the speed: progress
    trip, _ = _run(sup, 6.0, cmd, lambda t: Measurement(position=np.array([0.04 * t, 0.0])))
    assert trip is None
    # then it stops where it is while the command goes on
    trip, t = _run(sup, 5.0, cmd, lambda t: Measurement(position=np.array([0.24, 0.0])), t0=6.0)
    assert trip is not None and trip.code == "stuck" and "the body moved" in trip.reason
    # the window still holds some of the walk: stuck once the progress in it fell below the share
    assert 6.0 < t < 6.0 + s.stuck_s + DT


def test_no_motion_commanded_or_too_little_to_judge_is_never_stuck():
    sup = Supervisor(SupervisorSettings())
    frozen = lambda t: Measurement(position=np.zeros(2))  # noqa: E731
    trip, _ = _run(sup, 10.0, lambda t: Commanded(speed=0.0, position=np.zeros(2)), frozen)
    assert trip is None
    trip, _ = _run(sup, 10.0, lambda t: Commanded(speed=0.005, position=np.zeros(2)), frozen, t0=10.0)
    assert trip is None  # 15 mm in 3 s: below stuck_distance


def _settles_uphill_then_walks_down(t: float) -> float:
    # the wave's controller on the 15 deg ramp down (terrain table): its body moved 6 cm
    # uphill over its first 0.9 s (levelling set it over the ground along gravity) while the
    # walk down began at 0.5 s, then walked down at 0.035 m/s
    return 0.06 * min(t, 0.9) / 0.9 - 0.035 * max(0.0, t - 0.9)


def test_a_body_that_follows_its_controllers_posture_against_the_walk_is_not_stuck():
    cmd = lambda t: Commanded(speed=0.035 if t >= 0.5 else 0.0,  # noqa: E731
                              position=np.array([_settles_uphill_then_walks_down(t), 0.0]))
    # the measured body follows the controller's to 2 mm: at 3 s both are back where they
    # started, 0.09 m walked down (judged against the walk alone: 3 % of it, `stuck` at 3.0 s)
    follows = lambda t: Measurement(position=np.array([_settles_uphill_then_walks_down(t) + 0.002, 0.0]))  # noqa: E731
    trip, _ = _run(Supervisor(SupervisorSettings()), 8.0, cmd, follows)
    assert trip is None
    # the same walk with a body that stays where it settled is stuck (the controller's body
    # walked 0.1 m down in the window that ends at 3.9 s)
    settled = lambda t: Measurement(position=np.array([_settles_uphill_then_walks_down(min(t, 0.9)), 0.0]))  # noqa: E731
    trip, t = _run(Supervisor(SupervisorSettings()), 8.0, cmd, settled)
    assert trip is not None and trip.code == "stuck", trip
    assert 3.0 < t < 5.0


def test_without_a_measured_position_the_controllers_own_progress_is_judged():
    # no measured position (a real robot): the source's own body is judged against its speed
    sup = Supervisor(SupervisorSettings(), unmeasured={"position": "a real robot"})
    trip, _ = _run(sup, 5.0, lambda t: Commanded(speed=0.05, position=np.array([0.1, 0.0])),
                   lambda t: Measurement(attitude=LEVEL))
    assert trip is not None and trip.code == "stuck" and "the controller's body moved" in trip.reason


def test_a_levelling_error_that_does_not_close_is_stuck_but_not_while_at_the_bound():
    s = SupervisorSettings()
    sup = Supervisor(s)
    at_bound = lambda t: Commanded(levelling_error=math.radians(10.0), levelling_at_bound=True)  # noqa: E731
    # at the bound the error is the bound's (its own rule): 1.9 s there is neither
    trip, _ = _run(sup, 1.9, at_bound, lambda t: Measurement())
    assert trip is None
    inside = lambda t: Commanded(levelling_error=math.radians(10.0), levelling_at_bound=False)  # noqa: E731
    trip, t = _run(sup, 5.0, inside, lambda t: Measurement(), t0=1.9)
    assert trip is not None and trip.code == "stuck" and "levelling error" in trip.reason
    assert t - 1.9 == pytest.approx(s.stuck_s, abs=DT + 1e-9)


# --- levelling_bound -----------------------------------------------------------------------------


def test_levelling_at_its_bound_for_the_set_time_stops_and_a_shorter_spell_does_not():
    s = SupervisorSettings()
    sup = Supervisor(s)
    trip, t = _run(sup, 3.0, lambda t: Commanded(levelling_at_bound=t < s.levelling_bound_s - 0.1),
                   lambda t: Measurement())
    assert trip is None
    trip, t = _run(sup, 3.0, lambda t: Commanded(levelling_at_bound=True), lambda t: Measurement(), t0=3.0)
    assert trip is not None and trip.code == "levelling_bound"
    assert t - 3.0 == pytest.approx(s.levelling_bound_s, abs=DT + 1e-9)


def test_when_two_rules_trip_at_one_tick_the_first_of_the_codes_is_named():
    sup = Supervisor(SupervisorSettings(debounce_s=0.0, levelling_bound_s=0.0))
    sup.check(0.0, Commanded(R_WB=LEVEL), Measurement(attitude=LEVEL))
    trip = sup.check(DT, Commanded(R_WB=LEVEL, levelling_at_bound=True), Measurement(attitude=_R(30.0)))
    assert trip.code == "fell" == SUPERVISOR_CODES[0]


# --- what is guarded, the settings, the robot file -----------------------------------------------


def test_a_rule_whose_input_is_not_measured_is_not_checked_and_says_why():
    sup = Supervisor(SupervisorSettings(),
                     unmeasured={"height": "a real robot does not measure its height", "loads": "not read"},
                     uncommanded={"levelling": "--no-level"})
    assert sup.guarded == ("fell", "stuck")
    assert sup.not_checked == {"dropped": "a real robot does not measure its height", "unloaded": "not read",
                               "levelling_bound": "--no-level"}
    assert "not dropped (a real robot does not measure its height)" in sup.line()


def test_what_a_body_measures_told_again_after_its_start_changes_the_rules_guarded():
    # a real robot's loads are read until its servos answer the ping with a model without them
    sup = Supervisor(SupervisorSettings(), unmeasured={"height": "no height"})
    assert "unloaded" in sup.guarded
    assert sup.remeasure({"height": "no height", "loads": "id 7 holds no Present Load"})
    assert "unloaded" not in sup.guarded and sup.not_checked["unloaded"] == "id 7 holds no Present Load"
    assert not sup.remeasure({"height": "no height", "loads": "id 7 holds no Present Load"})


def test_the_supervisors_codes_are_stop_codes_of_the_loop_and_of_run():
    from hexapose.run import STOP_CODES as RUN_CODES

    assert SUPERVISOR_STOPS == SUPERVISOR_CODES and set(SUPERVISOR_CODES) <= set(STOP_CODES)
    assert "fell" in RUN_CODES  # the only rule a planned run on a real robot can check


@pytest.mark.parametrize("field, value, words", [
    ("tilt_margin", math.radians(90.0), "tilt_margin_deg must be in [1, 60] deg"),
    ("debounce_s", 1e308, "debounce_s must be in [0, 2] s"),
    ("handover_s", float("nan"), "handover_s must be in [0.01, 2] s"),
    ("levelling_bound_s", -1.0, "levelling_bound_s must be in [0, 60] s"),
    ("stuck_progress", True, "stuck_progress must be in [0.01, 1]"),
])
def test_a_setting_outside_its_range_is_refused_with_the_range(field, value, words):
    with pytest.raises(HexaposeError, match=re.escape(words)):
        SupervisorSettings(**{field: value})


BASE = packaged_robot_path(DEFAULT_ROBOT).read_text()


def test_every_robot_file_key_sets_one_setting_and_has_a_range():
    import dataclasses

    from hexapose.limits import SUPERVISOR_RANGES
    from hexapose.robot_file import SUPERVISOR_KEYS

    assert {name for name, _f, _u in SUPERVISOR_KEYS.values()} == {
        f.name for f in dataclasses.fields(SupervisorSettings)}
    assert set(SUPERVISOR_KEYS) == set(SUPERVISOR_RANGES)
    # every default inside its range (the defaults load)
    for key, value in SupervisorSettings().as_file_keys().items():
        lo, hi = SUPERVISOR_RANGES[key]
        assert lo <= value <= hi, key


def test_the_robot_files_supervisor_table_sets_the_thresholds_in_si():
    spec = parse_robot_toml(BASE + "\n[supervisor]\ntilt_margin_deg = 20.0\nhandover_s = 0.3\nstuck_s = 5\n", "my.toml")
    s = SupervisorSettings.of(Robot(spec))
    assert s.tilt_margin == math.radians(20.0) and s.handover_s == 0.3 and s.stuck_s == 5.0
    assert s.debounce_s == SupervisorSettings().debounce_s  # unset keys keep the default
    assert s.as_file_keys()["tilt_margin_deg"] == pytest.approx(20.0)


@pytest.mark.parametrize("table, words", [
    ("tilt_margin_deg = 1e308", "supervisor.tilt_margin_deg: 1e+308 deg is outside the plausible range 1 to 60 deg"),
    ("debounce_s = -0.1", "supervisor.debounce_s: -0.1 s is outside the plausible range 0 to 2 s"),
    ("stuck_s = nan", "supervisor.stuck_s"),
    ("tilt_margin = 15", "tilt_margin"),
    ("drop_margin = \"5 cm\"", "supervisor.drop_margin"),
])
def test_a_bad_supervisor_table_is_refused_at_load_naming_the_key(table, words):
    with pytest.raises(RobotFileError, match=re.escape(words)):
        parse_robot_toml(BASE + f"\n[supervisor]\n{table}\n", "my.toml")


def test_the_packaged_robot_files_commented_table_is_the_defaults():
    # the table the packaged file documents, uncommented, loads and is SupervisorSettings()
    lines = BASE.splitlines()
    start = lines.index("# [supervisor]")
    table = ["[supervisor]"]
    for line in lines[start + 1:]:
        if not line.startswith("# ") or "=" not in line:
            break
        table.append(line[2:].split("#")[0].strip())
    assert len(table) == 1 + 9, table
    spec = parse_robot_toml(BASE + "\n" + "\n".join(table) + "\n", "uncommented.toml")
    assert SupervisorSettings.of(Robot(spec)) == SupervisorSettings()
