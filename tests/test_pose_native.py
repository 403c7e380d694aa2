"""The fast path of `Pose` and `Robot.solve` (issue 11 item 7): a pose held on the Rust side,
checked there, solved without array conversions. These tests pin that it changes nothing a
caller can see: the same numbers to the bit as the numpy path, every check still firing with
its message, whichever kind of input takes which path."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest

import hexapose
from hexapose import _core

ROBOT = hexapose.Robot.default()
RNG_SEED = 11


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def near_stance_poses(n: int) -> list[tuple[list[float], list[float]]]:
    """(position m, paper heading/roll/pitch deg) a few cm and degrees from the stance pose."""
    rng = np.random.default_rng(RNG_SEED)
    z = float(ROBOT.stance_pose.position[2])
    return [((rng.normal(0, 0.01, 3) + [0, 0, z - 0.03]).tolist(), rng.normal(0, 3, 3).tolist()) for _ in range(n)]


@pytest.mark.parametrize("convention", hexapose.CONVENTIONS)
@pytest.mark.parametrize("degrees", [False, True])
def test_from_euler_is_bit_identical_to_the_numpy_path(convention: str, degrees: bool) -> None:
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(200):
        position = rng.normal(0, 1, 3)
        angles = rng.uniform(-200, 200, 3) if degrees else rng.uniform(-4, 4, 3)
        # the old path: numpy converts and scales, the core makes the matrix
        a = np.radians(angles) if degrees else angles
        expected = _core.euler_to_matrix(np.array(a, dtype=np.float64), convention)
        for given_p, given_a in ((position.tolist(), angles.tolist()), (position, angles), (tuple(position), tuple(angles))):
            pose = hexapose.Pose.from_euler(given_p, given_a, convention=convention, degrees=degrees)
            assert np.array_equal(pose.rotation, expected)
            assert np.array_equal(pose.position, position)


def test_a_user_matrix_is_kept_to_the_bit_in_every_layout() -> None:
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(50):
        r = random_rotation(rng)
        p = rng.normal(0, 1, 3)
        big = np.zeros((5, 3, 3))
        big[2] = r
        for given in (r, r.tolist(), np.asfortranarray(r), big[2], r.astype(np.float32).astype(np.float64)):
            pose = hexapose.Pose(p, given)
            assert np.array_equal(pose.rotation, np.asarray(given, dtype=np.float64))
            assert pose.rotation.flags.c_contiguous and pose.rotation.dtype == np.float64
        # a float32 matrix goes through numpy's conversion, as before
        assert np.array_equal(hexapose.Pose(p, r.astype(np.float32)).rotation, r.astype(np.float32).astype(np.float64))


@pytest.mark.parametrize("correction", ["none", "paper", "holonomic"])
def test_solve_fast_path_is_bit_identical_to_the_array_path(correction: str) -> None:
    points, normals = ROBOT._flat

    def outcome(solve) -> object:
        try:
            return solve()
        except hexapose.HexaposeError as exc:  # the same error, to the message, on every path
            return type(exc), str(exc)

    solved = 0
    for position, angles in near_stance_poses(100):
        pose = hexapose.Pose.from_euler(position, angles, convention="paper", degrees=True)
        fast = outcome(lambda: ROBOT.solve(pose, correction=correction))
        arrays = outcome(lambda: ROBOT._native.solve(pose.position, pose.rotation, ROBOT.stance_footholds, points,
                                                     normals, correction))
        # footholds given: Robot.solve's general path, with the conversions
        general = outcome(lambda: ROBOT.solve(pose, footholds=ROBOT.stance_footholds, correction=correction))
        if isinstance(fast, tuple):
            assert fast == arrays == general
            continue
        solved += 1
        assert fast.shape == (ROBOT.n_legs, 3) and fast.dtype == np.float64 and fast.flags.writeable
        assert np.array_equal(fast, arrays) and np.array_equal(fast, general)
    assert solved >= 50  # most of the poses are reachable: the comparison is of angles, not of errors


def test_solve_fast_path_raises_the_core_errors() -> None:
    with pytest.raises(hexapose.UnreachableError, match=r"leg \w+: ") as info:
        ROBOT.solve(hexapose.Pose([0, 0, 0.45]), correction="holonomic")
    assert info.value.leg_name in ROBOT.leg_names
    with pytest.raises(hexapose.HexaposeError, match="unknown correction 'holonomc'"):
        ROBOT.solve(hexapose.Pose([0, 0, 0.25]), correction="holonomc")
    with pytest.raises(hexapose.HexaposeError, match="solve takes a hexapose.Pose, got ndarray"):
        ROBOT.solve(np.zeros(3), correction="none")


def test_rolling_tracker_step_is_bit_identical_to_the_array_step() -> None:
    fast = ROBOT.rolling_tracker()
    start = ROBOT.stance_pose
    arrays = _core.RollingTracker(ROBOT._native, start.position, start.rotation, ROBOT.stance_footholds, *ROBOT._flat)
    z = float(start.position[2])
    for k in range(200):
        pose = hexapose.Pose.from_euler([1e-5 * k, 0, z - 5e-5 * k], [0.01 * k, 0.005 * k, 0], "paper", degrees=True)
        assert np.array_equal(fast.step(pose), arrays.step(pose.position, pose.rotation))
    assert np.array_equal(fast.contacts, arrays.contacts)


# every check, by the path each kind of input takes: lists, tuples and float64 arrays are
# checked in Rust; anything else (float32, int arrays, strings) goes through numpy
FAST = [list, tuple, lambda v: np.array(v, dtype=np.float64)]
SLOW = [lambda v: np.array(v, dtype=np.float32), lambda v: np.array(v, dtype=object)]


@pytest.mark.parametrize("kind", FAST + SLOW, ids=["list", "tuple", "float64", "float32", "object"])
def test_every_pose_check_fires_with_its_message_on_either_path(kind) -> None:
    def nested(m: list[list[float]]) -> object:
        return kind([kind(row) for row in m]) if kind in (list, tuple) else kind(m)

    eye = np.eye(3).tolist()
    with pytest.raises(hexapose.ShapeError, match=r"^position must have shape \(3,\), got \(2,\)$"):
        hexapose.Pose(kind([0.0, 0.0]))
    with pytest.raises(hexapose.HexaposeError, match=r"^position must be finite, got \[0.0, nan, 0.0\]$"):
        hexapose.Pose(kind([0.0, np.nan, 0.0]))
    with pytest.raises(hexapose.HexaposeError, match=r"^position must be finite, got \[0.0, 0.0, inf\]$"):
        hexapose.Pose(kind([0.0, 0.0, np.inf]), nested(eye))
    with pytest.raises(hexapose.ShapeError, match=r"^rotation must have shape \(3, 3\), got \(2, 3\)$"):
        hexapose.Pose([0, 0, 0], nested(eye[:2]))
    with pytest.raises(hexapose.HexaposeError, match="^rotation must be finite$"):
        hexapose.Pose([0, 0, 0], nested([[1.0, 0.0, 0.0], [0.0, np.nan, 0.0], [0.0, 0.0, 1.0]]))
    for not_rotation in (np.diag([1.0, 1.0, 2.0]), np.diag([1.0, 1.0, -1.0]), np.eye(3) * 1.001):
        with pytest.raises(hexapose.HexaposeError, match="not a rotation matrix"):
            hexapose.Pose([0, 0, 0], nested(not_rotation.tolist()))
    # within the tolerance of R^T R = I: accepted on both paths
    hexapose.Pose([0, 0, 0], nested((np.eye(3) * (1 + 1e-8)).tolist()))

    with pytest.raises(hexapose.ShapeError, match=r"^angles must have shape \(3,\), got \(4,\)$"):
        hexapose.Pose.from_euler([0, 0, 0], kind([0.0, 0.0, 0.0, 0.0]))
    with pytest.raises(hexapose.HexaposeError, match=r"^angles must be finite, got \[nan, 0.0, 0.0\]$"):
        hexapose.Pose.from_euler([0, 0, 0], kind([np.nan, 0.0, 0.0]), degrees=True)
    with pytest.raises(hexapose.HexaposeError, match=r"^position must be finite, got \[0.0, -inf, 0.0\]$"):
        hexapose.Pose.from_euler(kind([0.0, -np.inf, 0.0]), [0, 0, 0], "paper")
    with pytest.raises(hexapose.HexaposeError, match="^unknown Euler convention 'zyx'; expected one of ypr, paper$"):
        hexapose.Pose.from_euler(kind([0.0, 0.0, 0.0]), kind([0.0, 0.0, 0.0]), convention="zyx")
    with pytest.raises(hexapose.HexaposeError, match=r"^rotvec must be finite, got \[0.0, 0.0, nan\]$"):
        hexapose.Pose.from_rotvec([0, 0, 0], kind([0.0, 0.0, np.nan]))
    with pytest.raises(hexapose.ShapeError, match=r"^position must have shape \(3,\), got \(1, 3\)$"):
        hexapose.Pose.from_rotvec(kind([kind([0.0, 0.0, 0.0])]), [0, 0, 0])


def test_inputs_numpy_converts_are_still_accepted() -> None:
    # strings, ints, bools and numpy scalars convert as numpy converts them
    assert np.array_equal(hexapose.Pose(["0.5", "1", "2e-3"]).position, [0.5, 1.0, 2e-3])
    assert np.array_equal(hexapose.Pose([True, 2, np.float32(0.5)]).position, [1.0, 2.0, 0.5])
    assert np.array_equal(hexapose.Pose(np.arange(3)).position, [0.0, 1.0, 2.0])
    a = hexapose.Pose.from_euler([0, 0, 0], [np.int64(5), 8, np.float32(5)], "paper", degrees=True)
    b = hexapose.Pose.from_euler([0, 0, 0], [5.0, 8.0, 5.0], "paper", degrees=True)
    assert np.array_equal(a.rotation, b.rotation)


def test_pose_stays_immutable_with_read_only_arrays() -> None:
    pose = hexapose.Pose.from_euler([0, 0, 0.25], [5, 8, 5], "paper", degrees=True)
    for name in ("position", "rotation", "_native", "other"):
        with pytest.raises(AttributeError, match="immutable"):
            setattr(pose, name, np.zeros(3))
        with pytest.raises(AttributeError, match="immutable"):
            delattr(pose, name)
    assert pose.position.shape == (3,) and pose.rotation.shape == (3, 3)
    assert not pose.position.flags.writeable and not pose.rotation.flags.writeable
    with pytest.raises(ValueError):
        pose.rotation[0, 0] = 2.0
    assert pose.position is pose.position and pose.rotation is pose.rotation


def test_pose_pickles_and_copies() -> None:
    pose = hexapose.Pose.from_euler([0.1, -0.2, 0.25], [5, 8, 5], "paper", degrees=True)
    for other in (pickle.loads(pickle.dumps(pose)), copy.copy(pose), copy.deepcopy(pose)):
        assert type(other) is hexapose.Pose
        assert np.array_equal(other.position, pose.position) and np.array_equal(other.rotation, pose.rotation)


def test_a_pose_does_not_follow_later_changes_of_its_inputs() -> None:
    p, r = np.array([0.1, 0.2, 0.3]), np.eye(3)
    listed = [0.1, 0.2, 0.3]
    pose, from_list = hexapose.Pose(p, r), hexapose.Pose(listed)
    p[0], r[0, 0], listed[0] = 5.0, -1.0, 5.0
    assert pose.position[0] == 0.1 and pose.rotation[0, 0] == 1.0 and from_list.position[0] == 0.1
