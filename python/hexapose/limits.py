"""Every limit hexapose puts on its inputs, each once, with why it exists.

Three kinds:
- sizes, bounded before anything is allocated or run: a trajectory's samples (memory), a
  simulation's physics steps (run time). Going over one raises `LimitError`, whose message
  names the limit, the value asked, the limit, why it exists and what would pass;
- plausible ranges of a robot file's numbers (lengths, masses, servo constants, angles): a
  number outside is a unit mistake or a typo (a length in mm written as m, a mass of 1e308 kg)
  that would otherwise come out as overflowing exports, a model MuJoCo refuses or a
  simulation whose every number is NaN. The robot file refuses it at load, naming the key
  and the range (robot_file.py; the ranges are also in the packaged robot file's comments).
- ranges of what a person, a file or a program asks of a run (watchdogs, tolerances, cycle
  times, step heights, speeds, rates, attitudes and durations): a value outside would switch a
  safety off (a watchdog of 1e308 ms never fires) or is a unit mistake. The command line, the
  commands file and the settings objects check them with `hexapose.checks`, whose messages
  name the value and the range; each range is defined here once.
"""

from __future__ import annotations

from . import _core
from .errors import LimitError

__all__ = [
    "MAX_SAMPLES",
    "MAX_SIM_STEPS",
    "LENGTH_RANGE_M",
    "POSITION_MAX_M",
    "WORLD_MAX_M",
    "MASS_RANGE_KG",
    "TOTAL_MASS_MAX_KG",
    "ANGLE_MAX_DEG",
    "SERVO_RANGES",
    "SAG_HANDOVER_RANGE_S",
    "CONTROLLER_RANGES",
    "LEVELLING_RANGES",
    "WATCHDOG_MS_RANGE",
    "LOOP_WATCHDOG_MS_RANGE",
    "HEARTBEAT_MS_RANGE",
    "START_TOLERANCE_DEG_RANGE",
    "CYCLE_TIME_MAX_S",
    "STEP_HEIGHT_RANGE_M",
    "SPEED_MAX_M_S",
    "TURN_MAX_DEG_S",
    "COMMAND_ATTITUDE_MAX_DEG",
    "COMMAND_HEIGHT_RANGE_M",
    "COMMAND_OFFSET_MAX_M",
    "RATE_RANGE_HZ",
    "DURATION_MAX_S",
    "ATTITUDE_TOLERANCE",
    "ATTITUDE_MARGIN_DEG",
    "SUPERVISOR_RANGES",
    "check_samples",
    "check_sim_steps",
]

MAX_SAMPLES: int = _core.MAX_SAMPLES
"""The most samples a trajectory (a move, a walk, a rolling path, a simulation's recording,
an experiment's recordings of all its corrections together) may have: 10^6, 1000 s at 1 kHz.
Memory: 10^6 samples of the 6-legged robot measured 1.5 GB of peak memory for `hexapose plan`
as CSV, 1.9 GB as JSON; an experiment's recording about 2 kB a sample (250 s at 1 kHz of one
correction: 0.72 GB peak). Defined and checked in the core
(crates/hexapose/src/trajectory.rs), so every caller, the Python API too, gets the check."""

MAX_SIM_STEPS = 4_000_000
"""The most MuJoCo physics steps of one simulation (settle, motion and hold of one
correction, or one walk): 2000 s of simulated time at the default 0.5 ms step. Run time: the
experiment's playback measured about 24 000 steps/s on an idle machine (the bare physics
55 000 steps/s) for the 6-legged robot, so one simulation at the limit takes about 3 minutes
(5 on a loaded 2-core machine), an experiment of four corrections 12. Checked before the first
step. (At the default 1 kHz control rate `MAX_SAMPLES` stops a recording at 1000 s first.)"""

LENGTH_RANGE_M = (0.001, 10.0)
"""m: link lengths (coxa may also be 0) and the foot radius. Below 1 mm is no walking robot's
link (and the usual sign of a length written in mm as m, the other way round above 10 m);
the IK, the MJCF and the URDF stay well inside floating point in this range."""

POSITION_MAX_M = 10.0
"""m: the largest |coordinate| of a root joint in the body frame, the robot's size scale."""

WORLD_MAX_M = 1000.0
"""m: the largest |coordinate| of the stance's body position and footholds in the world. The
stance stands near the world's origin; within 1 km a double still resolves 1e-13 m."""

MASS_RANGE_KG = (0.001, 1000.0)
"""kg, each part (body, coxa, femur, tibia, foot): 1 g to 1 t. MuJoCo refuses bodies lighter
than its minimum mass and a 1e308 kg link gives NaN in every number of the simulation."""

TOTAL_MASS_MAX_KG = 1000.0
"""kg, the body plus every leg's parts."""

ANGLE_MAX_DEG = 360.0
"""deg: the largest |angle| of a mount yaw, a joint limit or a stance attitude; more than a
turn is a typo (or radians where degrees are asked for the other way round)."""

SERVO_RANGES = {
    "kp": (1e-3, 1e6),
    "damping": (0.0, 1e4),
    "armature": (0.0, 100.0),
    "max_torque": (1e-3, 1e5),
}
"""[servo] keys: (min, max), N m/rad, N m s/rad, kg m^2, N m. From a micro servo's 0.1 N m to
an industrial joint's 10^4-10^5 N m; beyond them MuJoCo's implicit integrator works with
numbers (kp dt, damping dt / armature) that lose every digit."""

SAG_HANDOVER_RANGE_S = (0.0, 0.5)
"""s, [controller.sag] handover: the time over which the sag feed-forward ramps a foot's
load at its touchdown and lift-off. 0 is the static model's instant; half a second is
already half the default 1 s gait cycle, a ramp longer than a stance would load a foot
through its swing."""


CONTROLLER_RANGES = {
    "max_joint_speed_deg_s": (1.0, 3600.0),
    "max_linear_accel": (1e-3, 100.0),
    "max_angular_accel_deg_s2": (0.1, 1e5),
    "max_linear_jerk": (1e-3, 1e4),
    "max_angular_jerk_deg_s3": (0.1, 1e7),
    "max_height_rate": (1e-4, 10.0),
    "max_offset_rate": (1e-4, 10.0),
    "max_attitude_rate_deg_s": (0.01, 3600.0),
    "max_height_accel": (1e-3, 100.0),
    "max_offset_accel": (1e-3, 100.0),
    "max_attitude_accel_deg_s2": (0.1, 1e5),
    "min_margin": (0.0, 1.0),
    "max_heading_hold_rate_deg_s": (0.0, 10.0),
    # the servos' tracking lag with the feet's loads: a hobby servo's is tens of ms; a second
    # would be a unit mistake (s for ms)
    "landing_lag_ms": (0.0, 200.0),
    # the slower vertical landing's share of the swing: the core's MAX_LANDING_SHARE (its band
    # begins at the swing's peak at most)
    "landing_share": (0.0, 0.5),
    # how long a landed foot holds its hand-over load before the others lift: a few readings;
    # past 0.2 s every hand-over would wait for it (and a robot off the ground is lifted at
    # 0.25 s)
    "handover_hold_ms": (0.0, 200.0),
    # the loads' noise: a load cell's is a fraction of a newton, a servo's current-based
    # estimate a few N; past 20 N (the paper's hexapod weighs 28 N) no foot would ever land
    "contact_load_n": (0.1, 20.0),
}
"""[controller] keys: (min, max), in the key's unit (deg/s, m/s^2, deg/s^2, m/s^3, deg/s^3,
m/s, m/s^2, m). A joint speed from 1 deg/s (a geared actuator) to 10 turns a second (no servo
turns faster); accelerations up to 10 g and jerks to match, body rates to 10 m/s and 10 turns
a second: past them a number is a unit mistake (rad for deg, mm for m), below them nothing
would move in a run's time. The margin: 0 (the COG on the support's edge) to 1 m (no walking
robot's support is wider). The heading hold's turn: 0 (off, for a sensor whose heading drifts)
to 10 deg/s (the hold is for a slow twist; past it a wrong heading would steer the walk). The core's own defaults (docs/controller.md) are inside every range."""

LEVELLING_RANGES = {
    "kp": (0.0, 10.0),
    "ki": (0.0, 100.0),
    "max_integral_deg": (0.0, 57.0),
    "max_correction_deg": (0.01, 57.0),
    "max_rate_deg_s": (0.01, 3600.0),
}
"""[controller.levelling] keys: (min, max); kp rad/rad, ki 1/s (each of roll, pitch, yaw), the
bounds in deg and deg/s. The correction's bound stops below the core's 1 rad (57.3 deg, no leg
reaches past it); a kp above 10 or a ki above 100/s makes the loop's gain at the sensor's rate
far above 1, which any sensor delay turns into an oscillation (the defaults: 0.5 and 4/s)."""

SUPERVISOR_RANGES = {
    "tilt_margin_deg": (1.0, 60.0),
    "debounce_s": (0.0, 2.0),
    "drop_margin": (0.001, 0.5),
    "handover_s": (0.01, 2.0),
    "stuck_s": (0.1, 60.0),
    "stuck_progress": (0.01, 1.0),
    "stuck_distance": (0.001, 1.0),
    "stuck_tilt_deg": (1.0, 60.0),
    "levelling_bound_s": (0.0, 60.0),
}
"""[supervisor] keys: (min, max), deg, s, m or a share (docs/controller.md, "Supervisor"). The
upper ends keep every rule on: a hexapod tilted 60 deg from its command, a fall noticed after
2 s, a body 0.5 m below its height, two seconds on too few feet, a minute without progress or
at the levelling bound are each past any robot's recovery, so a larger number would be a way to
switch the rule off (a supervisor is switched off by `--no-supervisor`, said out loud). The
lower ends: 1 deg and 1 mm are below a sensor's noise; a zero debounce stops on one tick; a
hand-over below 10 ms is shorter than any gait's (every step would stop the robot)."""

# s: a timestep worth suggesting (the default contact needs at most 1 ms, see SimSettings)
_LARGEST_SUGGESTED_TIMESTEP_S = 0.001


def check_samples(what: str, samples: float, suggestion: str) -> None:
    """Raise `LimitError` when `samples` (the count a trajectory of `what` would have) is
    above `MAX_SAMPLES`; `suggestion` says what would pass."""
    if not samples <= MAX_SAMPLES:
        raise LimitError(
            f"{what} would have {samples:.4g} samples, above the limit of {MAX_SAMPLES} (MAX_SAMPLES, "
            f"which bounds the memory a trajectory takes, about 2 kB a sample); {suggestion}",
            limit="MAX_SAMPLES", value=float(samples), maximum=MAX_SAMPLES)


def check_sim_steps(what: str, seconds: float, timestep: float) -> int:
    """The physics steps of `seconds` of simulation at `timestep`; raise `LimitError` naming
    `what` when they are above `MAX_SIM_STEPS`."""
    steps = seconds / timestep
    if not steps <= MAX_SIM_STEPS:
        raise LimitError(
            f"{what}: {seconds:g} s of simulation at a timestep of {timestep:g} s is {steps:.4g} physics "
            f"steps, above the limit of {MAX_SIM_STEPS} (MAX_SIM_STEPS, which bounds the run time of one "
            f"simulation to a few minutes); simulate at most {MAX_SIM_STEPS * timestep:g} s at this "
            f"timestep" + (f", or use a timestep of at least {seconds / MAX_SIM_STEPS:.3g} s"
                           if seconds / MAX_SIM_STEPS <= _LARGEST_SUGGESTED_TIMESTEP_S else ""),
            limit="MAX_SIM_STEPS", value=float(steps), maximum=MAX_SIM_STEPS)
    return int(round(steps))


# --- ranges of a run's settings and commands (hexapose.checks applies them) --------------------

WATCHDOG_MS_RANGE = (1.0, 1000.0)
"""ms, a real robot's watchdogs (`RunSettings.watchdog_s`: `run`, and `drive` and `serve` with
--servo-port): how long the servo link or the sensor may be silent, or a tick late. Beyond a
second it no longer protects: a servo left on its last target by a hung loop, a robot walking
on without its sensor, for that long (at the default joint speed limit a joint turns 6 rad in
a second). Below 1 ms it would trip on the operating system's scheduling alone. The default
200 ms."""

LOOP_WATCHDOG_MS_RANGE = (1.0, 10_000.0)
"""ms, the drive loop's own watchdog (`DriveSettings.watchdog_s`: a tick later than this stops
the drive), simulated robot included: `serve` waits 5 s by default with the simulation (a
loaded machine must not restart it at every hiccup), a real robot at most `WATCHDOG_MS_RANGE`'s
second (its `RunSettings` refuses more). Beyond 10 s the loop is hung, not late."""

HEARTBEAT_MS_RANGE = (1.0, 500.0)
"""ms, `--heartbeat-ms` (`RunSettings.heartbeat_s`, DYNAMIXEL): every servo is asked for its
status (its position, load and velocity) at least this often, and at most every watchdog / 2
(`RunSettings` refuses more: a silent servo must be seen before the watchdog). One control
period or less asks every servo every tick (the freshest loads for --loads); the link's budget
says whether the bus carries it. The default min(50 ms, watchdog / 4)."""

START_TOLERANCE_DEG_RANGE = (1e-3, 45.0)
"""deg, `--start-tolerance-deg`: how far a joint may be from the first commanded pose when a
real robot starts (torque then brings it there at once). Beyond 45 deg the first command is
the violent jump the check exists to refuse; 1e-3 deg is below any servo's resolution (the
XL430's is 0.088 deg), i.e. "refuse unless exactly there". The default 5 deg."""

CYCLE_TIME_MAX_S: float = _core.DEFAULT_MAX_CYCLE_TIME
"""s, the longest gait cycle (the core's `DEFAULT_MAX_CYCLE_TIME`, `Limits::max_cycle_time`):
a foot in the air lands only when its swing's share of the cycle is done, even after a stop,
so the cycle bounds how long a stop leaves feet in the air (5 s on a tripod at 10 s). The
shortest is the core's, derived from the rate and the gait (a swing of two control periods);
a `Command` beyond either is brought into range and `state.clamped` says "gait"."""

STEP_HEIGHT_RANGE_M = (0.0, 0.5)
"""m, a swing's height (--step-height, a commands file's step_height). Above 0.5 m no walking
robot lifts a foot (the core bounds it further, by half the stance height)."""

SPEED_MAX_M_S = 10.0
"""m/s, the largest |forward| or |sideways| speed asked (--speed, --sideways, --max-speed, a
commands file's velocity): no walking robot walks 10 m/s; more is mm/s written as m/s. The
core clamps to what the legs allow."""

TURN_MAX_DEG_S = 3600.0
"""deg/s, the largest |turn| rate asked (--turn, --max-turn, a commands file's velocity[2]): 10
turns a second, as the attitude rates of `CONTROLLER_RANGES`."""

COMMAND_ATTITUDE_MAX_DEG = 90.0
"""deg, the largest |roll|, |pitch|, |yaw| of the body in the heading frame a commands file may
ask for: past a quarter turn the body would stand on its side. The controller then bounds
each by its `max_tilt` (28.6 deg by default) and says "posture"; an attitude of 1e308 deg is a
typo, refused at load with the line."""

COMMAND_HEIGHT_RANGE_M = (0.001, 10.0)
"""m, a commands file's COG height: `LENGTH_RANGE_M`'s scale (the controller bounds it to its
height range, half to 1.5 times the stance height)."""

COMMAND_OFFSET_MAX_M = 10.0
"""m, the largest |x|, |y| COG offset a commands file may ask for (the controller bounds it by
the stride)."""

RATE_RANGE_HZ = (1.0, 10_000.0)
"""Hz, a control rate (--rate of drive, run, serve, plan): below 1 Hz no step is a control
step; above 10 kHz no servo link carries a command a tick and the operating system's sleep
(tens of microseconds) makes every tick late."""

DURATION_MAX_S = 1e6
"""s, the longest --duration (about 11.6 days): a longer run is a typo. Under --sim-time the
drive is further bounded by `MAX_SIM_STEPS` (its physics) and `MAX_SAMPLES` (its recording)."""

ATTITUDE_TOLERANCE: float = _core.ATTITUDE_TOLERANCE
"""The largest entry of |R^T R - I| of a measured attitude that the controller takes as a
rotation (the core's `ATTITUDE_TOLERANCE`, 1e-3: a matrix from an f32 or 14-bit quaternion
passes, one scaled by 0.05 % does not). A matrix that fails, a mirror (det -1) or one with a
NaN is held, not acted on, and reported in `state.attitude_rejected`."""

ATTITUDE_MARGIN_DEG: float = _core.ATTITUDE_MARGIN * 180.0 / 3.141592653589793
"""deg, how far beyond the commanded tilt plus the levelling's bound a measured attitude may
tilt from up and still be acted on (the core's `ATTITUDE_MARGIN`, 20 deg); beyond (upside
down, on its side) it is held and reported ("implausible")."""
