"""log.mcap (hexapose.mcap_export): every run folder's recordings as MCAP with Foxglove's schemas.
Read back with the mcap reader, every message validates against the schema it was written with
and every foxglove.* one against Foxglove's official JSON schemas (the npm package pinned in
web/package-lock.json), each channel has one message per sample at the recording's wall-clock
times, the poses and link frames are the recording's and the core's, the robot description's
links are the recording's frames, what a recording lacks gives no channel, and a failed write
leaves the rest of the run folder."""

from __future__ import annotations

import dataclasses
import json
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from hexapose import HexaposeError, Pose, Robot
from hexapose.experiment import run
from hexapose.experiment.report import REFERENCE_PREFIX, RUN_FILES, write_run_folder
from hexapose.experiment.simulation import default_scenario
from hexapose.export.urdf import robot_to_urdf, urdf_joint_names
from hexapose.mcap_export import (MCAP_RATE_HZ, MCAP_FILE, WORLD_FRAME, logged_samples, write_mcap,
                                   write_run_mcap)
from hexapose.mcap_schemas import FOXGLOVE_SCHEMAS_VERSION, SCHEMAS
from hexapose.recording import START_ENV, Recording, run_start_unix_ns
from hexapose.walking import simulate_walk
from hexapose.walking.runner import make_plan

FOXGLOVE_SCHEMAS = {"foxglove.PoseInFrame", "foxglove.FrameTransform", "foxglove.FrameTransforms",
                    "foxglove.SceneUpdate", "foxglove.JointStates"}
START_S = 1_766_000_000
"""The runs' start in these tests (SOURCE_DATE_EPOCH): 2025-12-17 19:33:20 UTC."""
WEB = pathlib.Path(__file__).resolve().parents[1] / "web"


@pytest.fixture(scope="module", autouse=True)
def fixed_start():
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(START_ENV, str(START_S))
        yield


def official_schemas() -> dict[str, dict]:
    """Foxglove's JSON schemas as the npm package @foxglove/schemas (web/'s lock) exports them."""
    package = WEB / "node_modules" / "@foxglove" / "schemas" / "package.json"
    assert package.is_file(), "web/node_modules lacks @foxglove/schemas: run make build (npm ci in web/)"
    assert json.loads(package.read_text())["version"] == FOXGLOVE_SCHEMAS_VERSION
    script = ('const s = require("@foxglove/schemas/jsonschema"); const out = {};'
              'for (const [k, v] of Object.entries(s)) out[v.title || k] = v;'
              'process.stdout.write(JSON.stringify(out));')
    text = subprocess.run(["node", "-e", script], cwd=WEB, check=True, capture_output=True, text=True).stdout
    return json.loads(text)


def short_scenario():
    s = default_scenario()
    return dataclasses.replace(s, motion=dataclasses.replace(s.motion, duration=0.5, settle=0.2, hold=0.2))


@pytest.fixture(scope="module")
def experiment_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("mcap") / "experiment"
    return run(scenario=short_scenario(), out=out, corrections=["none", "rolling"], progress=False)


@pytest.fixture(scope="module")
def drive_folder(tmp_path_factory):
    """A sim-time drive's run folder: a tripod walk forward for 1 s."""
    from hexapose.cli import main

    folder = tmp_path_factory.mktemp("mcap-drive")
    script = folder / "forward.toml"
    script.write_text("[[command]]\nt = 0.0\nvelocity = [0.1, 0.0, 0.0]\n")
    assert main(["drive", "--sim-time", "--commands", str(script), "--duration", "1", "--no-status",
                 "--out", str(folder / "run")]) == 0
    return folder / "run"


@pytest.fixture(scope="module")
def walk_recording(robot):
    plan, _ = make_plan(robot, gait="tripod", velocity=(0.05, 0.0, 0.0), duration=1.5, rate=200.0)
    rec = simulate_walk(robot, plan, "rolling", settle=0.1, hold=0.1)
    return dataclasses.replace(rec, start_unix_ns=START_S * 1_000_000_000)


def read_mcap(path: pathlib.Path):
    """{topic: (schema name, schema dict, [(log_time, publish_time, message dict)])}, the
    attachments by name and the metadata records by name."""
    channels: dict[str, tuple[str, dict, list]] = {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
            entry = channels.setdefault(channel.topic, (schema.name, json.loads(schema.data), []))
            entry[2].append((message.log_time, message.publish_time, json.loads(message.data)))
        attachments = {a.name: a for a in reader.iter_attachments()}
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    return channels, attachments, metadata


def stamp_ns(stamp: dict) -> int:
    return stamp["sec"] * 1_000_000_000 + stamp["nsec"]


def quat_matrix(q: dict) -> np.ndarray:
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def vec(v: dict) -> np.ndarray:
    return np.array([v["x"], v["y"], v["z"]])


@pytest.fixture(scope="module")
def experiment_file(experiment_run):
    return read_mcap(experiment_run.out / MCAP_FILE)


def test_the_experiments_run_folder_holds_log_mcap_with_every_recording(experiment_run, experiment_file):
    assert "log.mcap" in RUN_FILES
    channels, attachments, metadata = experiment_file
    names = ["none", "rolling", REFERENCE_PREFIX]
    assert metadata["hexapose"]["recordings"] == ",".join(names)
    for name in names:
        assert {f"/{name}/body/pose", f"/{name}/body/transform", f"/{name}/links", f"/{name}/links/fixed",
                f"/{name}/plan/pose", f"/{name}/attitude/measured", f"/{name}/attitude/plan",
                f"/{name}/attitude/true", f"/{name}/joints/command", f"/{name}/joints/measured",
                f"/{name}/contacts", f"/{name}/contacts/points",
                f"/{name}/robot_description"} == {t for t in channels if t.startswith(f"/{name}/")}
    assert "/robot_description" in channels
    # the robot rides along for Foxglove's URDF layer and for repeating the run
    assert attachments["robot.urdf"].data.decode() == robot_to_urdf(Robot.default().spec)
    assert attachments["robot.toml"].data.decode() == Robot.default().spec.text


def test_every_message_of_the_experiment_walk_and_drive_validates_against_foxgloves_official_schemas(
        experiment_file, walk_recording, drive_folder, robot, tmp_path):
    official = official_schemas()
    walk_file = read_mcap(write_mcap(tmp_path / "walk.mcap", {"rolling": walk_recording}, robot))
    drive_file = read_mcap(drive_folder / MCAP_FILE)
    assert "/rolling/plan/stance" in walk_file[0] and "/rolling/contacts/points" in drive_file[0]
    seen = set()
    for channels, _, _ in (experiment_file, walk_file, drive_file):
        for topic, (schema_name, schema, messages) in channels.items():
            assert schema == SCHEMAS[schema_name], topic
            validators = [jsonschema.Draft202012Validator(schema)]
            if schema_name.startswith("foxglove."):
                # the file's schema is Foxglove's own text, and each message passes it
                assert schema == official[schema_name], topic
                validators.append(jsonschema.Draft202012Validator(official[schema_name]))
            for _, _, message in messages:
                for validator in validators:
                    validator.validate(message)
            seen.add(schema_name)
    assert FOXGLOVE_SCHEMAS <= seen
    # a scene entity without the official required lists is refused: the check can fail
    (entity,) = walk_file[0]["/rolling/contacts/points"][2][0][2]["entities"]
    bare = {k: v for k, v in entity.items() if k != "models"}
    with pytest.raises(jsonschema.ValidationError, match="models"):
        jsonschema.validate({"deletions": [], "entities": [bare]}, official["foxglove.SceneUpdate"])
    # the schemas themselves are valid JSON Schema, and closed: a stray field is refused
    for schema in SCHEMAS.values():
        jsonschema.Draft202012Validator.check_schema(schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"timestamp": {"sec": 0, "nsec": 0}, "heading": 0.0, "roll": 0.0, "pitch": 0.0,
                             "yaw": 0.0}, SCHEMAS["hexapose.Attitude"])


def test_every_schema_field_has_a_plain_type_a_foxglove_json_schema_reader_takes():
    """Foxglove turns a JSON schema into its message definitions field by field and refuses a
    field without one plain type (a list of types, anyOf, null): the whole channel would fail."""
    plain = {"boolean", "string", "number", "integer", "object", "array"}

    def check(schema, where):
        assert schema.get("type") == "object", where
        for field, sub in schema["properties"].items():
            assert sub.get("type") in plain, f"{where}.{field}"
            if sub["type"] == "object":
                check(sub, f"{where}.{field}")
            elif sub["type"] == "array":
                assert sub["items"].get("type") in plain - {"array"}, f"{where}.{field}[]"
                if sub["items"]["type"] == "object":
                    check(sub["items"], f"{where}.{field}[]")

    for name, schema in SCHEMAS.items():
        if not name.startswith("foxglove."):  # Foxglove's own are Foxglove's to read
            check(schema, name)


def test_each_channel_has_one_message_per_logged_sample_at_the_recordings_times(experiment_run, experiment_file):
    """(every per-sample channel at most MCAP_RATE_HZ, the contacts at the contact instants)"""
    channels, _, _ = experiment_file
    recordings = {**experiment_run.logs, REFERENCE_PREFIX: experiment_run.reference}
    for topic, (_, _, messages) in channels.items():
        rec = recordings[topic.split("/")[1] if topic != "/robot_description" else "none"]
        if topic.endswith(("/links/fixed", "/robot_description")):
            expected = rec.times[:1]
        elif "/contacts" in topic:
            expected = rec.times[rec.contact_index]
        else:
            expected = rec.times[logged_samples(rec.times)]
        log_times = np.array([m[0] for m in messages])
        assert len(messages) == len(expected), topic
        assert np.all(np.diff(log_times) > 0), topic
        # wall-clock times: the run's start (SOURCE_DATE_EPOCH here) plus the recording's
        np.testing.assert_array_equal(log_times - START_S * 1_000_000_000, np.round(expected * 1e9).astype(np.int64),
                                      err_msg=topic)
        for log_time, publish_time, message in messages:
            stamps = ([t["timestamp"] for t in message["transforms"]] if "transforms" in message
                      else [e["timestamp"] for e in message["entities"]] if "entities" in message
                      else [] if "data" in message else [message["timestamp"]])
            assert publish_time == log_time and all(stamp_ns(s) == log_time for s in stamps), topic


def test_a_body_pose_message_round_trips_the_recordings_pose(experiment_run, experiment_file):
    channels, _, _ = experiment_file
    rec = experiment_run.logs["rolling"]
    poses, transforms = channels["/rolling/body/pose"][2], channels["/rolling/body/transform"][2]
    thin = logged_samples(rec.times)
    for j in (0, len(thin) // 2, len(thin) - 1):
        k = thin[j]
        pose = poses[j][2]
        assert pose["frame_id"] == WORLD_FRAME
        np.testing.assert_allclose(vec(pose["pose"]["position"]), rec.p_WB[k], rtol=0, atol=1e-12)
        np.testing.assert_allclose(quat_matrix(pose["pose"]["orientation"]), rec.R_WB[k], rtol=0, atol=1e-12)
        tf = transforms[j][2]
        assert (tf["parent_frame_id"], tf["child_frame_id"]) == (WORLD_FRAME, "rolling/base_link")
        np.testing.assert_allclose(vec(tf["translation"]), rec.p_WB[k], rtol=0, atol=1e-12)
        np.testing.assert_allclose(quat_matrix(tf["rotation"]), rec.R_WB[k], rtol=0, atol=1e-12)
    # the body really moved, so the round trip is not of one constant pose
    assert np.degrees(np.ptp(rec.euler_true[:, 0])) > 1.0


def test_the_link_frames_put_each_foot_where_the_cores_forward_kinematics_does(experiment_run,
                                                                              experiment_file, robot):
    channels, _, _ = experiment_file
    rec = experiment_run.logs["rolling"]
    fixed = channels["/rolling/links/fixed"][2][0][2]["transforms"]
    thin = logged_samples(rec.times)
    for j in (0, len(thin) // 2, len(thin) - 1):
        k = thin[j]
        edges = {t["child_frame_id"]: t for t in channels["/rolling/links"][2][j][2]["transforms"] + fixed}
        edges["rolling/base_link"] = channels["/rolling/body/transform"][2][j][2]

        def in_world(frame):
            p, R = np.zeros(3), np.eye(3)
            while frame != WORLD_FRAME:
                t = edges[frame]
                p = vec(t["translation"]) + quat_matrix(t["rotation"]) @ p
                R = quat_matrix(t["rotation"]) @ R
                frame = t["parent_frame_id"]
            return p, R

        fk = robot.forward(Pose(rec.p_WB[k], rec.R_WB[k]), rec.q_meas[k])
        for i, leg in enumerate(robot.leg_names):
            prefix = urdf_joint_names(robot.spec)[3 * i].removesuffix("_coxa")
            tip, R_tibia = in_world(f"rolling/{prefix}_foot_tip")
            centre, _ = in_world(f"rolling/{prefix}_foot_centre")
            np.testing.assert_allclose(tip, fk.tips[i], rtol=0, atol=1e-12, err_msg=leg)
            np.testing.assert_allclose(centre, fk.centres[i], rtol=0, atol=1e-12, err_msg=leg)
            np.testing.assert_allclose(R_tibia, fk.tibia_rotations[i], rtol=0, atol=1e-12, err_msg=leg)


def test_the_link_transforms_are_thinned_to_their_rate_and_keep_the_first_and_last_sample():
    kilohertz = np.arange(1001) * 1e-3
    np.testing.assert_array_equal(logged_samples(kilohertz), np.arange(0, 1001, 10))
    np.testing.assert_array_equal(logged_samples(kilohertz[:996]), np.r_[np.arange(0, 996, 10), 995])
    slow = np.arange(20) / (0.5 * MCAP_RATE_HZ)
    np.testing.assert_array_equal(logged_samples(slow), np.arange(20))
    uneven = np.array([0.0, 0.004, 0.011, 0.015, 0.016, 0.03])
    np.testing.assert_array_equal(logged_samples(uneven), [0, 2, 5])
    assert logged_samples(np.zeros(0)).size == 0


def test_joint_states_carry_the_recordings_angles_velocities_and_torques(experiment_run, experiment_file,
                                                                        robot):
    channels, _, _ = experiment_file
    rec = experiment_run.logs["none"]
    thin = logged_samples(rec.times)
    j = int(np.searchsorted(thin, rec.n_motion // 2))
    k = thin[j]  # a logged sample mid-motion
    command = channels["/none/joints/command"][2][j][2]["joints"]
    measured = channels["/none/joints/measured"][2][j][2]["joints"]
    assert [c["name"] for c in command] == [m["name"] for m in measured] == urdf_joint_names(robot.spec)
    np.testing.assert_array_equal([c["position"] for c in command], rec.q_cmd[k].reshape(-1))
    np.testing.assert_array_equal([c["velocity"] for c in command], rec.qd_cmd[k].reshape(-1))
    np.testing.assert_array_equal([m["position"] for m in measured], rec.q_meas[k].reshape(-1))
    np.testing.assert_array_equal([m["effort"] for m in measured], rec.torques[k].reshape(-1))
    # what was not recorded is absent, never a made-up 0
    assert all("effort" not in c for c in command) and all("velocity" not in m for m in measured)
    attitude = channels["/none/attitude/measured"][2][j][2]
    np.testing.assert_array_equal([attitude["heading"], attitude["roll"], attitude["pitch"]], rec.euler[k])


def test_contact_spheres_sit_at_the_loaded_feet_and_the_forces_are_the_recordings(walk_recording, robot,
                                                                                 tmp_path):
    rec = walk_recording
    channels, _, _ = read_mcap(write_mcap(tmp_path / "walk.mcap", {"rolling": rec}, robot))
    airborne = ~np.isfinite(rec.p_WA).all(axis=2)
    m = int(np.argmax(airborne.any(axis=1)))  # an instant with a foot in the air
    assert airborne[m].any() and not airborne[m].all()
    feet = channels["/rolling/contacts"][2][m][2]["feet"]
    assert [f["name"] for f in feet] == list(robot.leg_names)
    np.testing.assert_array_equal([f["normal_force"] for f in feet], rec.normal_force[m])
    assert [f["in_contact"] for f in feet] == rec.in_contact[m].tolist()
    for foot, point, up in zip(feet, rec.p_WA[m], airborne[m]):
        if up:  # no contact point: absent, never made up
            assert "point" not in foot and "slip_velocity" not in foot
        else:
            np.testing.assert_array_equal(vec(foot["point"]), point)
    (entity,) = channels["/rolling/contacts/points"][2][m][2]["entities"]
    centres = np.array([vec(s["pose"]["position"]) for s in entity["spheres"]])
    loaded = rec.p_WA[m][rec.in_contact[m] & ~airborne[m]]
    assert len(loaded) >= 3
    np.testing.assert_array_equal(centres, loaded)
    assert entity["spheres"][0]["size"]["x"] == 2 * robot.foot_radius


def test_a_recording_without_the_optional_arrays_gives_no_channel_for_them(tmp_path, robot):
    times = np.arange(5) * 0.01
    euler = np.zeros((5, 3))
    rec = Recording(kind="hardware", correction="rolling", times=times, n_motion=3, plan_euler=euler,
                    euler=euler + 0.001)
    channels, attachments, _ = read_mcap(write_mcap(tmp_path / "bare.mcap", {"rolling": rec}, robot))
    assert set(channels) == {"/rolling/attitude/measured", "/rolling/attitude/plan", "/rolling/robot_description",
                             "/robot_description"}
    assert all(len(messages) == 5 for t, (_, _, messages) in channels.items() if not t.endswith("robot_description"))
    assert set(attachments) == {"robot.urdf", "robot.toml"}
    # without a robot: no attachments, and joint names that say so rather than guess
    rec = dataclasses.replace(rec, q_cmd=np.zeros((5, 2, 3)))
    channels, attachments, _ = read_mcap(write_mcap(tmp_path / "norobot.mcap", {"rolling": rec}))
    assert set(channels) == {"/rolling/attitude/measured", "/rolling/attitude/plan", "/rolling/joints/command"}
    joints = channels["/rolling/joints/command"][2][0][2]["joints"]
    assert [j["name"] for j in joints[:3]] == ["leg0_coxa", "leg0_femur", "leg0_tibia"]
    assert attachments == {}


@pytest.mark.parametrize("times, words", [
    (np.array([0.0, 0.02, 0.01]), "never decrease"),
    (np.array([-0.01, 0.0, 0.01]), "start at 0 s"),
    (np.array([0.0, np.nan, 0.02]), "finite"),
])
def test_times_it_cannot_log_are_refused_in_one_line(tmp_path, times, words):
    rec = Recording(kind="walk", correction="none", times=times, n_motion=3, plan_euler=np.zeros((3, 3)),
                    euler=np.zeros((3, 3)))
    with pytest.raises(HexaposeError, match=words):
        write_mcap(tmp_path / "bad.mcap", {"none": rec})


def test_a_failed_mcap_leaves_the_rest_of_the_run_folder_and_warns_in_one_line(experiment_run, tmp_path,
                                                                              capsys, monkeypatch, robot):
    def broken(path, recordings, robot=None):
        pathlib.Path(path).write_bytes(b"partial")
        raise OSError("No space left on device")

    monkeypatch.setattr("hexapose.mcap_export.write_mcap", broken)
    out = tmp_path / "folder"
    out.mkdir()
    write_run_folder(out, robot, short_scenario(), experiment_run.logs, experiment_run.metrics, 1.0,
                     experiment_run.reference)
    for name in ("report.md", "metrics.json", "timeseries.csv", "log.npz", "robot.toml", "scenario.toml"):
        assert (out / name).stat().st_size > 0, name
    assert not (out / MCAP_FILE).exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["hexapose: warning: log.mcap not written (OSError: No space left on device); "
                   "the rest of the run folder is complete"]
    assert write_run_mcap(out, experiment_run.logs, robot) is None


def test_the_hardware_run_folder_holds_log_mcap_of_what_it_measured(robot, make_virtual, tmp_path):
    from hexapose.hardware.settings import RunSettings
    from hexapose.run import run as run_hardware
    from hexapose.scenario import parse_scenario_toml

    scenario = parse_scenario_toml((pathlib.Path(__file__).parent / "data" / "short-scenario.toml").read_text(),
                                   "short.toml")
    v = make_virtual(imu_rate_hz=100.0)
    settings = RunSettings(servo="dynamixel2", servo_port=v.servo_port, imu_port=v.imu_port, baud=1_000_000,
                           default_calibration=True)
    result = run_hardware(robot, scenario, settings, tmp_path)
    assert result.code == "completed", result.reason
    assert "log.mcap" in json.loads((tmp_path / "run.json").read_text())["files"]
    channels, attachments, metadata = read_mcap(tmp_path / MCAP_FILE)
    # a hardware run measures the attitude and the joints (commanded, and the servos' present
    # positions): no body truth, no contacts
    assert {"/rolling/attitude/measured", "/rolling/attitude/plan", "/rolling/joints/command",
            "/rolling/joints/measured"} <= set(channels)
    assert not any(t.startswith(("/rolling/body", "/rolling/contacts", "/rolling/attitude/true")) for t in channels)
    assert metadata["hexapose"]["kind"] == "hardware"
    assert "robot.urdf" in attachments
    with np.load(tmp_path / "log.npz") as log:
        n = len(logged_samples(log["rolling.times"]))  # the instants with a sensor sample, at most 100 Hz
        # the wall clock at the loop's origin (SOURCE_DATE_EPOCH here): the log's time base
        assert int(log["rolling.start_unix_ns"]) == START_S * 1_000_000_000
        first = START_S * 1_000_000_000 + round(float(log["rolling.times"][0]) * 1e9)
    assert min(m[0] for _, _, messages in channels.values() for m in messages) == first
    assert n > 10
    assert all(len(messages) == n for topic, (_, _, messages) in channels.items()
               if not topic.endswith(("links/fixed", "robot_description")))


def test_a_recording_json_cannot_carry_leaves_no_file_and_the_run_folder_hook_says_so(tmp_path, capsys):
    plan = np.zeros((4, 3))
    plan[2, 1] = np.nan  # a plan is never unmeasured, and JSON has no NaN: the file cannot be written
    rec = Recording(kind="walk", correction="none", times=np.arange(4) * 0.01, n_motion=4,
                    plan_euler=plan, euler=np.zeros((4, 3)))
    with pytest.raises(HexaposeError, match="recording 'none': plan_euler has values that are not finite"):
        write_mcap(tmp_path / "nan.mcap", {"none": rec})
    assert not (tmp_path / "nan.mcap").exists()
    assert write_run_mcap(tmp_path, {"none": rec}) is None
    assert not (tmp_path / MCAP_FILE).exists()
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("hexapose: warning: log.mcap not written (HexaposeError: recording 'none': plan_euler ")


def test_what_a_sensor_did_not_measure_is_left_out_of_its_channels_and_the_file_is_written(tmp_path, robot):
    # a hardware run without an IMU (every attitude NaN) and a servo that missed two ticks
    K = 6
    times = np.arange(K) * 0.01
    q = np.full((K, robot.n_legs, 3), 0.1)
    q_meas = q + 0.01 * np.arange(K)[:, None, None]
    q_meas[[1, 4], 2, 0] = np.nan
    rec = Recording(kind="hardware", correction="rolling", times=times, n_motion=K, plan_euler=np.zeros((K, 3)),
                    euler=np.full((K, 3), np.nan), q_cmd=q, q_meas=q_meas)
    channels, _, _ = read_mcap(write_mcap(tmp_path / "noimu.mcap", {"rolling": rec}, robot))
    assert "/rolling/attitude/measured" not in channels  # nothing measured: no channel, not zeros
    plan_stamps = [log_ns for log_ns, _, _ in channels["/rolling/attitude/plan"][2]]
    assert len(plan_stamps) == K
    for topic in ("/rolling/joints/measured", "/rolling/links"):
        stamps = [log_ns for log_ns, _, _ in channels[topic][2]]
        # the two instants with a joint unmeasured are left out, the others kept at their times
        assert stamps == [plan_stamps[k] for k in (0, 2, 3, 5)], topic
    third = channels["/rolling/joints/measured"][2][2][2]["joints"]  # the instant k = 3
    assert np.allclose([j["position"] for j in third], q_meas[3].ravel())
    # one measured attitude among NaNs: exactly that instant is written, with its values
    euler = np.full((K, 3), np.nan)
    euler[3] = (0.1, 0.2, 0.3)
    rec = dataclasses.replace(rec, euler=euler)
    channels, _, _ = read_mcap(write_mcap(tmp_path / "one.mcap", {"rolling": rec}, robot))
    ((_, _, message),) = channels["/rolling/attitude/measured"][2]
    assert (message["heading"], message["roll"], message["pitch"]) == (0.1, 0.2, 0.3)


def test_the_robot_description_draws_each_recordings_robot_in_its_own_frames(experiment_file, robot):
    """Foxglove and Lichtblick draw the URDF of /robot_description as it is: its links must be
    the frames the file moves (`<name>/base_link`, ...), or the robot is not drawn."""
    channels, _, _ = experiment_file
    for name in ("none", "rolling", REFERENCE_PREFIX):
        (schema_name, _, messages) = channels[f"/{name}/robot_description"]
        assert schema_name == "std_msgs/String" and len(messages) == 1
        urdf = ET.fromstring(messages[0][2]["data"])
        links = {el.get("name") for el in urdf.iter("link")}
        frames = {t["child_frame_id"] for topic in (f"/{name}/links", f"/{name}/links/fixed")
                  for t in channels[topic][2][0][2]["transforms"]}
        frames.add(channels[f"/{name}/body/transform"][2][0][2]["child_frame_id"])
        assert links == frames and f"{name}/base_link" in links
        for joint in urdf.iter("joint"):
            assert {joint.find("parent").get("link"), joint.find("child").get("link")} <= links
    # the one a viewer loads with no manual step is the first recording's
    assert channels["/robot_description"][2] == channels["/none/robot_description"][2]


def test_log_times_are_the_runs_start_plus_its_time_and_the_start_is_kept_in_log_npz(experiment_run,
                                                                                    drive_folder, monkeypatch):
    with np.load(experiment_run.out / "log.npz") as log:
        assert int(log["rolling.start_unix_ns"]) == START_S * 1_000_000_000
        assert int(log[f"{REFERENCE_PREFIX}.start_unix_ns"]) == START_S * 1_000_000_000
    with np.load(drive_folder / "log.npz") as log:  # a sim-time drive: the start at its tick 0
        assert int(log["rolling.start_unix_ns"]) == START_S * 1_000_000_000 and log["rolling.times"][0] == 0.0
    with open(experiment_run.out / MCAP_FILE, "rb") as f:
        summary = make_reader(f).get_summary()
    assert summary.statistics.message_start_time == START_S * 1_000_000_000  # 2025-12-17, not 1970
    # without SOURCE_DATE_EPOCH a run starts now; a bad value is refused with the range
    monkeypatch.delenv(START_ENV)
    import time

    assert abs(run_start_unix_ns() - time.time_ns()) < 60e9
    monkeypatch.setenv(START_ENV, "yesterday")
    with pytest.raises(HexaposeError, match="SOURCE_DATE_EPOCH='yesterday' must be a whole number"):
        run_start_unix_ns()


def _contact_messages_as_dicts(name, rec, legs, ns, size):
    """The contact channels' messages as json.dumps writes them from dicts (the messages'
    definition: what the templates of `_contact_channels` must write to the byte)."""
    def vec(v):
        return {"x": float(v[0]), "y": float(v[1]), "z": float(v[2])} if np.isfinite(v).all() else None

    def number(v):
        return float(v) if np.isfinite(v) else None

    fields = {"in_contact": (rec.in_contact, bool), "normal_force": (rec.normal_force, number),
              "tangential_force": (rec.tangential_force_W, vec), "point": (rec.p_WA, vec),
              "slip_velocity": (rec.slip_velocity_W, vec)}
    dumps = lambda m: json.dumps(m, separators=(",", ":"), allow_nan=False)  # noqa: E731
    feet, points = [], []
    for m, n in enumerate(ns[rec.contact_index].tolist()):
        stamp = {"sec": n // 1_000_000_000, "nsec": n % 1_000_000_000}
        foot = [{"name": leg, **{k: v for k, v in ((k, f(a[m, i])) for k, (a, f) in fields.items()) if v is not None}}
                for i, leg in enumerate(legs)]
        feet.append(dumps({"timestamp": stamp, "feet": foot}))
        balls = [{"pose": {"position": vec(rec.p_WA[m, i]), "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}},
                  "size": {"x": size, "y": size, "z": size}, "color": {"r": 0.95, "g": 0.45, "b": 0.1, "a": 0.9}}
                 for i in range(len(legs)) if np.isfinite(rec.p_WA[m, i]).all() and rec.in_contact[m, i]]
        points.append(dumps({"deletions": [], "entities": [{
            "timestamp": stamp, "frame_id": WORLD_FRAME, "id": f"{name}/contacts", "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": False, "metadata": [], "arrows": [], "cubes": [], "spheres": balls, "cylinders": [],
            "lines": [], "triangles": [], "texts": [], "models": []}]}))
    return feet, points


def test_contact_messages_are_the_text_json_dumps_writes_of_them_with_nan_parts_left_out(walk_recording, robot,
                                                                                         tmp_path):
    from hexapose.mcap_export import _contact_channels, log_time_ns

    rec = walk_recording
    rng = np.random.default_rng(19)
    # odd values where the recording has none: NaN forces and partly NaN vectors (left out),
    # signed zeros, tiny and huge numbers (repr's exponent form), a foot loaded off the ground
    normal = rec.normal_force.copy()
    normal[1, 2], normal[3, 0], normal[4, 1] = np.nan, -0.0, 1e-300
    slip = rec.slip_velocity_W.copy()
    slip[2, 3, 1], slip[5, 0] = np.nan, [1e17, -1e-7, 0.1 + 0.2]
    tangential = rng.normal(size=rec.tangential_force_W.shape) * 10.0 ** rng.integers(-8, 8, size=rec.tangential_force_W.shape)
    in_contact = rec.in_contact.copy()
    airborne = ~np.isfinite(rec.p_WA).all(axis=2)
    in_contact[np.argmax(airborne.any(axis=1))] = True
    rec = dataclasses.replace(rec, normal_force=normal, slip_velocity_W=slip, tangential_force_W=tangential,
                              in_contact=in_contact)
    ns = log_time_ns(rec.times, rec.start_unix_ns)
    contacts, points = _contact_channels("rolling", rec, robot, ns)
    feet_text, points_text = _contact_messages_as_dicts("rolling", rec, list(robot.leg_names), ns,
                                                        2.0 * robot.foot_radius)
    assert contacts.messages == feet_text
    assert points.messages == points_text
    assert "normal_force" not in json.loads(contacts.messages[1])["feet"][2]  # the NaN one
