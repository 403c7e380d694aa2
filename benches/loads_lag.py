"""The controller on feet whose loads come late (docs/controller.md, "Pressing on late readings").

The robot stands or walks on six vertical springs under a rigid body (heave, roll and pitch
about the feet's origin, the weight there): a model of its own, not MuJoCo. Each foot's load
is that of the commands `delay` s old: the servos' lag, a heartbeat on the bus, a simulation
starved of CPU. Standing, the ground under foot 1 drops at 0.5 s; printed, each foot's load's
range over the last second. Walking (flat ground, 0.05 m/s), the longest a stance foot carried
at most 1 N, the largest load, the fewest loaded feet. `tests/test_loads_lag.py` holds the
standing rows.

    python benches/loads_lag.py [--rate 100] [--delays 10,20,40,60,80] [--gaits tripod,wave]
"""

from __future__ import annotations

import argparse

import numpy as np

import hexapose
from hexapose.controller import CONTACT_LOAD_N
from hexapose.walk import GAITS

STIFFNESS = 14_000.0  # N/m: one leg of the paper's hexapod against the ground (its servos' 200 N m/rad)
WEIGHT = 28.0  # N


def spring_loads(depth: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """(6,) N: each foot's vertical load with the feet `depth` (m, down) below where they would
    touch the ground unloaded, the rigid body at its static equilibrium on the springs that
    touch (the weight at the origin of `xy`, the feet's positions relative to it); a spring
    never pulls."""
    rest = WEIGHT / 6 / STIFFNESS
    A = np.c_[np.ones(6), xy]  # heave, and the roll and pitch about the origin
    touching = np.ones(6, dtype=bool)
    for _ in range(20):
        At = A[touching]
        # sum over touching feet of K (rest + depth - A u) (1, x, y) = (W, 0, 0)
        u = np.linalg.lstsq(STIFFNESS * At.T @ At,
                            STIFFNESS * At.T @ (rest + depth[touching]) - np.array([WEIGHT, 0.0, 0.0]),
                            rcond=None)[0]
        compression = rest + depth - A @ u
        if np.array_equal(compression > 0, touching):
            break
        touching = compression > 0
    return STIFFNESS * np.maximum(compression, 0.0) * touching


def stand_on_springs(rate: float, delay_s: float, drop_m: float, seconds: float = 4.0) -> np.ndarray:
    """(steps, 6) N: the loads of a robot standing with loads `delay_s` behind its commands,
    the ground under foot 1 dropping by `drop_m` at 0.5 s."""
    controller = hexapose.Controller(hexapose.Robot.default(), rate=rate)
    stand = hexapose.Command(velocity=(0.0, 0.0, 0.0))
    z_start = controller.state.contacts[:, 2].copy()
    xy = controller.state.contacts[:, :2] - controller.state.pose.position[:2]
    delay = max(1, round(delay_s * rate))
    pressed = [np.zeros(6)] * delay  # the feet's commanded depths, oldest first
    ground = np.zeros(6)
    loads = []
    for k in range(round(seconds * rate)):
        if k == round(0.5 * rate):
            ground[0] = -drop_m
        f = spring_loads(pressed[-delay] + ground, xy)
        controller.step(stand, None, None, f)
        pressed.append(z_start - controller.state.contacts[:, 2])
        loads.append(f)
    return np.array(loads)


def walk_on_springs(rate: float, delay_s: float, gait: str, seconds: float = 8.0) -> tuple[float, float, int, float]:
    """A walk at 0.05 m/s on flat ground with loads `delay_s` behind the commands (a foot
    touches where its commanded contact is below the ground, z = 0): the longest a stance foot
    carried at most 1 N (s), the largest load (N), the fewest loaded feet, after the first
    second; and the distance walked (m)."""
    controller = hexapose.Controller(hexapose.Robot.default(), rate=rate, gait=gait)
    go = hexapose.Command(velocity=(0.05, 0.0, 0.0))
    delay = max(1, round(delay_s * rate))
    commanded = [(controller.state.contacts.copy(), controller.state.pose.position.copy())] * delay
    unloaded = np.zeros(6)
    longest, largest, fewest = 0.0, 0.0, 6
    for k in range(round(seconds * rate)):
        p_WA, p_WB = commanded[-delay]
        f = spring_loads(-p_WA[:, 2], p_WA[:, :2] - p_WB[:2])
        controller.step(go, None, None, f)
        if k >= rate:
            stance = np.asarray(controller.state.in_stance)
            unloaded = np.where(stance & (f <= CONTACT_LOAD_N), unloaded + 1, 0)
            longest = max(longest, unloaded.max() / rate)
            largest = max(largest, float(f.max()))
            fewest = min(fewest, int(np.count_nonzero(f > CONTACT_LOAD_N)))
        commanded.append((controller.state.contacts.copy(), controller.state.pose.position.copy()))
    return longest, largest, fewest, float(controller.state.pose.position[0])


def _ms_list(text: str) -> list[float]:
    try:
        values = [float(x) / 1e3 for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"delays must be comma-separated milliseconds, got {text!r}") from None
    if not values or not all(0 < v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError(f"each delay must be in (0, 1000] ms, got {text!r}")
    return values


def _gait_list(text: str) -> list[str]:
    gaits = [g for g in text.split(",") if g]
    unknown = [g for g in gaits if g not in GAITS]
    if not gaits or unknown:
        raise argparse.ArgumentTypeError(f"gaits must be comma-separated of {', '.join(GAITS)}, got {text!r}")
    return gaits


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rate", type=float, default=100.0, help="control rate, Hz (default 100)")
    parser.add_argument("--delays", type=_ms_list, default=_ms_list("10,20,40,60,80"),
                        help="the loads' delays, comma-separated ms (default 10,20,40,60,80)")
    parser.add_argument("--gaits", type=_gait_list, default=_gait_list("tripod,wave"),
                        help="the walks' gaits, comma-separated (default tripod,wave)")
    args = parser.parse_args(argv)
    if not (10.0 <= args.rate <= 2000.0):
        parser.error(f"--rate must be within 10-2000 Hz, got {args.rate:g}")
    gaits = args.gaits
    print(f"standing, the ground under foot 1 down 5 mm at 0.5 s ({args.rate:g} Hz): each foot's load's range over the last second")
    print("| delay | range per foot, N | least load, N |\n| --- | --- | --- |")
    for d in args.delays:
        last = stand_on_springs(args.rate, d, 0.005)[-round(args.rate):]
        swing = last.max(axis=0) - last.min(axis=0)
        print(f"| {d * 1e3:g} ms | {' / '.join(f'{x:.1f}' for x in swing)} | {last.min():.2f} |")
    print(f"\nwalking at 0.05 m/s on flat ground ({args.rate:g} Hz): longest stance foot at or below 1 N / largest load / fewest loaded feet")
    print("| delay | " + " | ".join(gaits) + " |\n| --- |" + " --- |" * len(gaits))
    for d in args.delays:
        cells = []
        for g in gaits:
            longest, largest, fewest, _ = walk_on_springs(args.rate, d, g)
            cells.append(f"{longest * 1e3:.0f} ms / {largest:.0f} N / {fewest}")
        print(f"| {d * 1e3:g} ms | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
