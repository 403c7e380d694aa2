//! The online controller: walking and posture control stepped at the control rate
//! (docs/controller.md).
//!
//! Frames (docs/controller.md): W world, H the heading frame (on the ground under the body, z
//! up, x along the heading), B body; X_WB = X_WH X_HB. Each step takes a `Command` (body velocity
//! in H, posture of B in H, gait, step height, cycle time) and optionally the measured
//! attitude, and returns the joint angles and the `State`. The command is shaped by jerk- and
//! acceleration-limited filters; a phase clock lifts the legs at their gait group's phase and
//! lands them where the walk planner would (the predicted heading frame at mid-next-stance
//! times the nominal foothold); stance legs keep the chosen correction; the body sways so that
//! the COG is inside the next support polygon before a leg lifts.
//!
//! At run time `step` never fails: a candidate step that is out of reach, beyond a joint limit
//! or joint speed, or below the stability margin is backed off towards the last feasible state
//! (bisection of the step's progress) and the clamp is reported in `State::clamps`. A bad
//! configuration is refused by `Controller::new`.
//!
//! Storage is fixed-size (`[_; MAX_LEGS]`): `step` does not allocate.

use crate::body::{Robot, MAX_LEGS};
use crate::error::{Error, Joint, Result};
use crate::foot::{rolling_start, rolling_step_from, Convergence, Correction, FootContact, GroundPlane, LegPlacement};
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::levelling::{at_bound, attitude_error, level_frame, pi_step, up_from_correction, Levelling, LevellingState};
use crate::math::{bisect_highest, sin_cos, sqrt};
use crate::pose::Pose;
use crate::rotation::{from_euler, EulerConvention, Mat3, Vec3};
use crate::support::SupportPolygon;
use crate::swing::{swing_point, swing_point_landing, swing_profile};

/// The posture of the body in the heading frame H.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyPosture {
    /// COG height above the ground, m
    pub height: f64,
    /// attitude of B in H, rad: R_HB = Rz(yaw) Ry(pitch) Rx(roll)
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
    /// COG offset along H's x and y, m
    pub x: f64,
    pub y: f64,
}

impl BodyPosture {
    /// the filter axes' order: x, y, height, roll, pitch, yaw
    fn to_axes(self) -> [f64; 6] {
        [self.x, self.y, self.height, self.roll, self.pitch, self.yaw]
    }

    fn from_axes(a: [f64; 6]) -> BodyPosture {
        BodyPosture { x: a[0], y: a[1], height: a[2], roll: a[3], pitch: a[4], yaw: a[5] }
    }
}

/// A planar body velocity in the heading frame H: m/s, m/s, rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    pub forward: f64,
    pub sideways: f64,
    pub turn: f64,
}

impl Twist {
    pub(crate) fn is_finite(&self) -> bool {
        self.forward.is_finite() && self.sideways.is_finite() && self.turn.is_finite()
    }
}

/// What the controller is asked to do at one step. Any field may change at any step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// body velocity in H: m/s, m/s, rad/s
    pub twist: Twist,
    /// the posture to hold (before sway)
    pub posture: BodyPosture,
    /// takes effect at the next cycle start (all feet down)
    pub gait: GaitPattern,
    /// m, how high a swinging foot's reference point rises; taken at each lift-off
    pub step_height: f64,
    /// s, one gait cycle; takes effect with the gait, at the next cycle start (within one
    /// cycle of the old one); brought into [the shortest whose swing lasts two control
    /// periods, `Limits::max_cycle_time`] (`Clamps::GAIT`)
    pub cycle_time: f64,
}

/// m: with the contact signal, the last part of a swing's descent above its foothold that
/// the foot goes slowly (`swing_point_landing`), where it may meet the ground: the 9 mm by
/// which a first step onto a 10 deg ramp meets it early, with a margin
const LANDING_BAND: f64 = 0.012;

/// What was clamped at a step: a small bitset (`Clamps::NAMES` in bit order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Clamps(pub u16);

impl Clamps {
    /// the commanded velocity was beyond a speed limit or the stride the legs allow
    pub const SPEED: Clamps = Clamps(1 << 0);
    /// the commanded posture was beyond its bounds
    pub const POSTURE: Clamps = Clamps(1 << 1);
    /// a gait, cycle time or step height was refused or brought into range
    pub const GAIT: Clamps = Clamps(1 << 2);
    /// a leg's target was out of reach (or its contact undefined, or not converged)
    pub const REACH: Clamps = Clamps(1 << 3);
    /// a joint would have left its limits
    pub const JOINT_LIMIT: Clamps = Clamps(1 << 4);
    /// a joint would have moved faster than `Limits::max_joint_speed`
    pub const JOINT_SPEED: Clamps = Clamps(1 << 5);
    /// the stability margin would have fallen below `Limits::min_margin`
    pub const MARGIN: Clamps = Clamps(1 << 6);
    /// a command field was not finite: the previous value was kept
    pub const COMMAND: Clamps = Clamps(1 << 7);
    /// no step at all was feasible: the last joint angles were held
    pub const HOLD: Clamps = Clamps(1 << 8);
    /// a foot searching for the ground below its planned touchdown reached
    /// `Limits::max_search_depth` without contact: it was taken as down there
    pub const GROUND: Clamps = Clamps(1 << 9);
    /// the levelling correction sits at its size bound (`Levelling::max_correction`) on a
    /// levelled axis: the body is levelled only as far as the bound lets it (the rest of the
    /// slope is left as tilt; the run's supervisor stops a drive that stays here)
    pub const LEVELLING: Clamps = Clamps(1 << 10);

    pub const NAMES: [&'static str; 11] =
        ["speed", "posture", "gait", "reach", "joint_limit", "joint_speed", "margin", "command", "hold", "ground", "levelling"];

    #[inline]
    pub fn contains(self, other: Clamps) -> bool {
        self.0 & other.0 == other.0
    }

    #[inline]
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    #[inline]
    fn insert(&mut self, other: Clamps) {
        self.0 |= other.0;
    }

    /// the names of the flags set, in bit order
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        (0..Self::NAMES.len()).filter(move |b| self.0 & (1 << b) != 0).map(|b| Self::NAMES[b])
    }
}

/// The controller's limits. `ControllerConfig::new` derives defaults from the robot's geometry
/// (docs/controller.md says how); every field may be changed before `Controller::new`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// m/s, m/s, rad/s: the largest commanded velocity in H
    pub max_forward: f64,
    pub max_sideways: f64,
    pub max_turn: f64,
    /// m: the farthest a stance foot may be from its nominal place (in H) at either end of its
    /// stance; the command is scaled down so that the stride of no leg exceeds it
    pub max_stride: f64,
    /// body acceleration (m/s^2, rad/s^2) and jerk (m/s^3, rad/s^3)
    pub max_linear_accel: f64,
    pub max_angular_accel: f64,
    pub max_linear_jerk: f64,
    pub max_angular_jerk: f64,
    /// posture rates (m/s, m/s, rad/s) and accelerations (m/s^2, m/s^2, rad/s^2)
    pub max_height_rate: f64,
    pub max_offset_rate: f64,
    pub max_attitude_rate: f64,
    pub max_height_accel: f64,
    pub max_offset_accel: f64,
    pub max_attitude_accel: f64,
    /// posture bounds: [min, max] COG height (m), |roll|, |pitch|, |yaw| (rad), |x|, |y| (m)
    pub height_range: [f64; 2],
    pub max_tilt: f64,
    pub max_offset: f64,
    /// m, the largest sway of the COG in H
    pub max_sway: f64,
    /// m, how far inside the minimum margin the sway aims
    pub sway_buffer: f64,
    /// m, the highest step
    pub max_step_height: f64,
    /// rad/s, every joint
    pub max_joint_speed: f64,
    /// m, the least distance of the COG's ground projection inside the support polygon
    pub min_margin: f64,
    /// m/s: with the contact signal, a foot that reaches its planned touchdown unloaded keeps
    /// descending at this speed, searching for the ground
    pub search_speed: f64,
    /// m: how far below its planned foothold a foot searches before it is taken as down
    /// there (reported as `Clamps::GROUND`)
    pub max_search_depth: f64,
    /// s: how long a foot lags its targets (the servos' response): a contact seen is taken as
    /// begun where the foot's target was this long before the last step's
    pub touchdown_lag: f64,
    /// m/s: with the contact signal, a stance foot that is unloaded is pressed down at this
    /// speed (to `max_search_depth`) until it is loaded, and with a `touchdown_lag` one that
    /// landed rises back at it to where its contact began (0: neither)
    pub press_speed: f64,
    /// s: the longest gait cycle (`DEFAULT_MAX_CYCLE_TIME`); a longer commanded one is
    /// brought to it (`Clamps::GAIT`)
    pub max_cycle_time: f64,
    /// m: the least horizontal distance of a leg's solved point (a round foot's centre, or the
    /// tip) from its coxa axis. On the axis the coxa angle is undefined; next to it a step's
    /// inverse kinematics (and the rolling contact's iteration) flips the coxa by up to pi, so a
    /// posture that put a foot there could not be left again (docs/controller.md, "The roll
    /// that jammed")
    pub min_coxa_clearance: f64,
}

/// s, `Limits::max_cycle_time` of `ControllerConfig::new`. A foot in the air lands only when
/// its swing's share of the cycle is done, also after a stop command: the cycle bounds how long
/// a stop leaves feet in the air (here 5 s on a tripod, 1.7 s on a wave). A cycle of 1e7 s
/// would leave them there until the process is killed.
pub const DEFAULT_MAX_CYCLE_TIME: f64 = 10.0;

/// The largest entry of |R^T R - I| of a measured attitude that is taken as a rotation. A
/// matrix built in f64 from a sensor's Euler angles is orthonormal to 1e-15, one from an f32
/// quaternion to 1e-7, one from a 14-bit fixed-point quaternion (normalised or not) to 1e-4;
/// what the slack admits moves an attitude by about this many rad (0.06 deg), below any
/// attitude sensor's accuracy. A matrix scaled by 0.05 % or more, a mirror or garbage is not.
pub const ATTITUDE_TOLERANCE: f64 = 1e-3;

/// rad (20 deg): how far beyond the commanded tilt plus the levelling's bound (the slope it
/// corrects) a measured attitude may be and still be taken as one the robot can be at while
/// standing on its feet: the sensor's error under the body's accelerations, a slope steeper
/// than the levelling corrects. Beyond it (upside down, on its side) the reading is held.
pub const ATTITUDE_MARGIN: f64 = 0.35;

/// Why a measured attitude was not acted on (`State::attitude_rejected`): the step ran as if
/// none had come (levelling holds its correction and integrator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeRejection {
    /// an entry is NaN or infinite
    NotFinite,
    /// not orthonormal: the largest entry of |R^T R - I| (above `ATTITUDE_TOLERANCE`)
    NotRotation { deviation: f64 },
    /// orthonormal but a reflection: det R (about -1)
    Mirror { det: f64 },
    /// a rotation whose body z axis is `tilt_rad` from up, beyond `bound_rad`: the commanded
    /// tilt (in H) + the levelling's `max_correction` + `ATTITUDE_MARGIN`
    Implausible { tilt_rad: f64, bound_rad: f64 },
}

impl AttitudeRejection {
    /// every `name()`
    pub const NAMES: [&'static str; 4] = ["not_finite", "not_rotation", "mirror", "implausible"];

    pub fn name(&self) -> &'static str {
        match self {
            AttitudeRejection::NotFinite => Self::NAMES[0],
            AttitudeRejection::NotRotation { .. } => Self::NAMES[1],
            AttitudeRejection::Mirror { .. } => Self::NAMES[2],
            AttitudeRejection::Implausible { .. } => Self::NAMES[3],
        }
    }
}

/// `R_GB` as a measured attitude: Ok when it is a rotation (`ATTITUDE_TOLERANCE`) whose body z
/// axis is within `bound_rad` of up (G's z).
pub fn check_attitude(R_GB: &Mat3, bound_rad: f64) -> core::result::Result<(), AttitudeRejection> {
    if !R_GB.iter().all(|x| x.is_finite()) {
        return Err(AttitudeRejection::NotFinite);
    }
    let gram = R_GB.tr_mul(R_GB) - Mat3::identity();
    let deviation = gram.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(deviation <= ATTITUDE_TOLERANCE) {
        return Err(AttitudeRejection::NotRotation { deviation });
    }
    let det = R_GB.determinant();
    if !(det > 0.0) {
        return Err(AttitudeRejection::Mirror { det });
    }
    // the body's z axis in G is R_GB's third column: its angle from G's z
    let tilt_rad = libm::acos(R_GB[(2, 2)].clamp(-1.0, 1.0));
    if !(tilt_rad <= bound_rad) {
        return Err(AttitudeRejection::Implausible { tilt_rad, bound_rad });
    }
    Ok(())
}

/// m, the least `Limits::min_coxa_clearance` of `ControllerConfig::new`: with 1 mm the rolling
/// contact's iteration next to the coxa axis still failed to converge at 200 Hz and the robot
/// stayed held at the edge of a roll; with 2 mm it came back (docs/controller.md, "The roll
/// that jammed")
pub const MIN_COXA_CLEARANCE: f64 = 0.002;

/// rad/s, the joints' speed limit of `ControllerConfig::new`: a typical hobby servo (0.16 s per
/// 60 deg is 6.5 rad/s)
pub const DEFAULT_MAX_JOINT_SPEED: f64 = 6.0;

/// Everything constant during a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerConfig {
    pub robot: Robot,
    pub correction: Correction,
    /// the gait at the start
    pub gait: GaitPattern,
    /// Hz
    pub rate: f64,
    /// s, at the start
    pub cycle_time: f64,
    /// m, at the start
    pub step_height: f64,
    /// m, the COG height standing
    pub stance_height: f64,
    /// each foot's nominal place in H (n_legs, m, on the ground z = 0)
    pub footholds: [Vec3; MAX_LEGS],
    pub limits: Limits,
    /// levelling on the measured attitude (`Levelling::default()`: off, the open loop)
    pub levelling: Levelling,
    /// the servos' sag compensated (docs/controller.md, "Sag compensation"): `State::command`
    /// is the joints plus the deflection the static load will cause; None (the default): off,
    /// the command is the joints to the bit
    pub sag: Option<crate::sag::SagModel>,
    /// each leg's joint rates per foot velocity along x, y and z at the stance, rad/m
    /// (central differences of the inverse kinematics), for the speed limits
    joint_rates: [[[f64; 3]; 3]; MAX_LEGS],
}

impl ControllerConfig {
    /// A configuration with the limits derived from the robot's geometry (docs/controller.md).
    /// `footholds`: the nominal feet in H (n_legs, m, z = 0). The joints' speed limit is
    /// `DEFAULT_MAX_JOINT_SPEED`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        robot: Robot,
        correction: Correction,
        gait: GaitPattern,
        rate: f64,
        cycle_time: f64,
        step_height: f64,
        stance_height: f64,
        footholds: &[Vec3],
    ) -> Result<ControllerConfig> {
        Self::with_joint_speed(robot, correction, gait, rate, cycle_time, step_height, stance_height, footholds, DEFAULT_MAX_JOINT_SPEED)
    }

    /// As `new`, with the joints' speed limit `max_joint_speed` (rad/s, e.g. a robot file's):
    /// the speed, acceleration and jerk limits derived from it, as `new` derives them from the
    /// default (setting `limits.max_joint_speed` afterwards changes only the step's check).
    #[allow(clippy::too_many_arguments)]
    pub fn with_joint_speed(
        robot: Robot,
        correction: Correction,
        gait: GaitPattern,
        rate: f64,
        cycle_time: f64,
        step_height: f64,
        stance_height: f64,
        footholds: &[Vec3],
        max_joint_speed: f64,
    ) -> Result<ControllerConfig> {
        let n = robot.n_legs();
        if footholds.len() != n {
            return Err(Error::LengthMismatch { what: "nominal footholds", expected: n, got: footholds.len() });
        }
        let numbers = [rate, cycle_time, step_height, stance_height, max_joint_speed];
        if !numbers.iter().all(|x| x.is_finite()) || !footholds.iter().flatten().all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "controller configuration" });
        }
        if !(rate > 0.0 && cycle_time > 0.0 && stance_height > 0.0 && max_joint_speed > 0.0) {
            return Err(Error::InvalidController { what: "rate, cycle time, stance height and joint speed must be positive" });
        }
        let mut storage = [Vec3::zeros(); MAX_LEGS];
        storage[..n].copy_from_slice(footholds);
        let stride = reach_radius(&robot, stance_height, &storage[..n]);
        let max_stride = 0.8 * stride;
        let joint_rates = joint_rates(&robot, stance_height, &storage[..n]);
        // the most of each axis alone that the stride and the joints in swing allow
        let axis = |v: Twist| {
            let share = |v: &Twist| {
                speed_share(&robot, &storage[..n], &joint_rates, max_stride, max_joint_speed, v, &gait, cycle_time)
            };
            // the coxa's radius along the stride depends on the speed: a few fixed-point passes
            let mut s = share(&v);
            for _ in 0..4 {
                if !(s > 0.0 && s.is_finite()) {
                    break;
                }
                s *= share(&Twist { forward: v.forward * s, sideways: v.sideways * s, turn: v.turn * s });
            }
            s
        };
        let max_speed = axis(Twist { forward: 1.0, sideways: 0.0, turn: 0.0 });
        let max_sideways = axis(Twist { forward: 0.0, sideways: 1.0, turn: 0.0 });
        let max_turn = axis(Twist { forward: 0.0, sideways: 0.0, turn: 1.0 });
        let limits = Limits {
            max_forward: max_speed,
            max_sideways,
            max_turn,
            max_stride,
            // full speed in half a cycle, full acceleration in a quarter cycle
            max_linear_accel: max_speed / (0.5 * cycle_time),
            max_angular_accel: max_turn / (0.5 * cycle_time),
            max_linear_jerk: max_speed / (0.125 * cycle_time * cycle_time),
            max_angular_jerk: max_turn / (0.125 * cycle_time * cycle_time),
            max_height_rate: 0.1,
            max_offset_rate: 0.2,
            max_attitude_rate: 1.0,
            max_height_accel: 1.0,
            max_offset_accel: 2.0,
            max_attitude_accel: 5.0,
            height_range: [0.5 * stance_height, 1.5 * stance_height],
            max_tilt: 0.5,
            max_offset: max_stride.max(1e-3),
            max_sway: max_stride.max(1e-3),
            sway_buffer: 0.005,
            max_step_height: 0.5 * stance_height,
            max_joint_speed,
            min_margin: 0.02,
            // 0.2 mm a step at 200 Hz: a contact seen a step late is at most that far off;
            // 1.6 times as deep as the foot was lifted (a 4 cm step down with a 3 cm swing:
            // at one step height the foot was taken as down 1 cm above the lower ground and
            // the walk stopped `unloaded`), at least 5 mm
            search_speed: 0.04,
            max_search_depth: (1.6 * step_height).max(0.005),
            // none: the stance begins where the last step put the foot (0.02 s, about the
            // simulated servos' lag, unloaded the feet beside a landing one longer on the ramp)
            touchdown_lag: 0.0,
            // 0.1 mm a step at 200 Hz (0.08 m/s made the feet juggle the load on flat ground)
            press_speed: 0.02,
            max_cycle_time: DEFAULT_MAX_CYCLE_TIME,
            min_coxa_clearance: coxa_clearance(&robot, &storage[..n], stance_height, rate, max_speed),
        };
        Ok(ControllerConfig {
            robot,
            correction,
            gait,
            rate,
            cycle_time,
            step_height,
            stance_height,
            footholds: storage,
            limits,
            levelling: Levelling::default(),
            sag: None,
            joint_rates,
        })
    }

    fn footholds(&self) -> &[Vec3] {
        &self.footholds[..self.robot.n_legs()]
    }

    /// The command that holds the starting gait and posture, standing still.
    pub fn standing_command(&self) -> Command {
        Command {
            twist: Twist::default(),
            posture: BodyPosture { height: self.stance_height, ..BodyPosture::default() },
            gait: self.gait,
            step_height: self.step_height,
            cycle_time: self.cycle_time,
        }
    }

    /// The largest share of `twist` (1: all of it) that the legs allow at the starting gait
    /// and cycle time: the stride and the swinging joints' speed, as the `SPEED` clamp takes
    /// it at run time (docs/controller.md); the per-axis limits are not part of it.
    pub fn speed_share(&self, twist: &Twist) -> f64 {
        let l = &self.limits;
        let n = self.robot.n_legs();
        let (feet, rates) = (&self.footholds[..n], &self.joint_rates);
        speed_share(&self.robot, feet, rates, l.max_stride, l.max_joint_speed, twist, &self.gait, self.cycle_time).min(1.0)
    }

    /// the shortest cycle of `gait` whose swing lasts two control periods
    fn min_cycle_time(&self, gait: &GaitPattern) -> f64 {
        2.0 / (self.rate * gait.swing_share())
    }

    /// Errors unless every swing group of `gait` leaves at least three feet down whose nominal
    /// places hold their centroid `min_margin` inside their polygon.
    fn check_gait(&self, gait: &GaitPattern) -> Result<()> {
        let n = self.robot.n_legs();
        if gait.groups().len() != n {
            return Err(Error::LengthMismatch { what: "gait legs", expected: n, got: gait.groups().len() });
        }
        for g in 0..gait.n_groups() {
            let mut points = [[0.0f64; 2]; MAX_LEGS];
            let mut m = 0;
            for i in (0..n).filter(|i| gait.groups()[*i] != g) {
                points[m] = [self.footholds[i].x, self.footholds[i].y];
                m += 1;
            }
            let polygon = SupportPolygon::new(&points[..m]);
            let (cx, cy) = polygon.hull[..polygon.len].iter().fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
            let k = polygon.len.max(1) as f64;
            if polygon.len < 3 || polygon.margin([cx / k, cy / k]) < self.limits.min_margin {
                return Err(Error::InvalidGait {
                    what: "a swing group leaves no support polygon that holds the minimum margin: no statically stable walk",
                });
            }
        }
        Ok(())
    }

    fn check(&self) -> Result<()> {
        if let Some(s) = &self.sag {
            // its fields are public: the checks of its constructor again
            crate::sag::SagModel::new(s.body_mass, s.link_masses, s.stiffness, s.gravity)?;
        }
        let l = &self.limits;
        let all = [
            l.max_forward, l.max_sideways, l.max_turn, l.max_stride, l.max_linear_accel, l.max_angular_accel,
            l.max_linear_jerk, l.max_angular_jerk, l.max_height_rate, l.max_offset_rate, l.max_attitude_rate,
            l.max_height_accel, l.max_offset_accel, l.max_attitude_accel, l.height_range[0], l.height_range[1],
            l.max_tilt, l.max_offset, l.max_sway, l.sway_buffer, l.max_step_height, l.max_joint_speed, l.min_margin,
            l.search_speed, l.max_search_depth, l.touchdown_lag, l.press_speed, l.min_coxa_clearance,
        ];
        if !all.iter().all(|x| x.is_finite()) || !l.max_cycle_time.is_finite() {
            return Err(Error::NonFinite { what: "controller limits" });
        }
        // everything but the bounds of the posture, the sway, the buffer and the margin is a rate
        // or a range that must let something move
        if all[..14].iter().any(|x| !(*x > 0.0)) || !(l.max_joint_speed > 0.0) {
            return Err(Error::InvalidController { what: "speed, stride, acceleration, jerk and rate limits must be positive" });
        }
        if !(l.min_coxa_clearance > 0.0) {
            return Err(Error::InvalidController { what: "the coxa clearance must be positive" });
        }
        if !(l.touchdown_lag >= 0.0 && l.press_speed >= 0.0) {
            return Err(Error::InvalidController { what: "the touchdown lag and the press speed must not be negative" });
        }
        if !(l.search_speed > 0.0 && l.max_search_depth > 0.0) {
            return Err(Error::InvalidController { what: "the ground search's speed and depth must be positive" });
        }
        if !(l.height_range[0] > 0.0 && l.height_range[0] <= self.stance_height && self.stance_height <= l.height_range[1]) {
            return Err(Error::InvalidController { what: "the height range must be positive and hold the stance height" });
        }
        if l.max_tilt < 0.0 || l.max_offset < 0.0 || l.max_sway < 0.0 || l.sway_buffer < 0.0 || l.max_step_height < 0.0 {
            return Err(Error::InvalidController { what: "posture, sway and step-height bounds must not be negative" });
        }
        if !(self.step_height >= 0.0 && self.step_height <= l.max_step_height) {
            return Err(Error::InvalidController { what: "the step height must be in [0, max_step_height]" });
        }
        if self.footholds().iter().any(|f| f.z.abs() > 1e-6) {
            return Err(Error::InvalidController { what: "nominal footholds must be on the ground z = 0" });
        }
        if self.cycle_time < self.min_cycle_time(&self.gait) - 1e-12 {
            return Err(Error::InvalidController { what: "a swing must last at least two control periods" });
        }
        if !(l.max_cycle_time > 0.0 && self.cycle_time <= l.max_cycle_time) {
            return Err(Error::InvalidController {
                what: "the cycle time must be at most max_cycle_time (10 s by default: longer leaves feet in the air that long after a stop)",
            });
        }
        self.levelling.check()?;
        self.check_gait(&self.gait)
    }
}

/// the share of `max_joint_speed` the swing's stride may use (the rest for the lift, the
/// posture and the sway)
const JOINT_BUDGET: f64 = 0.8;

/// The largest s (infinite for v = 0) for which s v, the body velocity in H, is within what
/// the legs allow at `gait` and `cycle_time`, over the legs, v_i = v + w x p_i
/// the ground's velocity under foot i relative to the body:
/// - the stride: a foot at mid-stance is at its nominal place, so at either end of its stance
///   it is |v_i| duty T / 2 from it, which must stay within `max_stride`;
/// - the joints in swing: the foot covers |v_i| T in (1 - duty) T on a minimum-jerk path, peak
///   speed 1.875 |v_i| / (1 - duty) in the world, less v_i relative to the body. Femur and
///   tibia: their rates per horizontal foot velocity at the stance (`joint_rates`) times it;
///   the coxa: the relative speed across the radius over the radius, where the foot's stride
///   passes nearest the coxa axis (there it turns fastest). Each within `JOINT_BUDGET` of
///   `max_joint_speed`. The lift is left out: short swings spend most of the joints' speed on
///   it (a wave at T = 1 s with 3 cm steps, 85 %), and the step's back-off slows them.
#[allow(clippy::too_many_arguments)]
fn speed_share(
    robot: &Robot,
    footholds: &[Vec3],
    joint_rates: &[[[f64; 3]; 3]; MAX_LEGS],
    max_stride: f64,
    max_joint_speed: f64,
    v: &Twist,
    gait: &GaitPattern,
    cycle_time: f64,
) -> f64 {
    let half_stance = 0.5 * gait.duty() * cycle_time;
    let swing_peak = 1.875 / gait.swing_share() - 1.0;
    let budget = JOINT_BUDGET * max_joint_speed;
    let mut share = f64::INFINITY;
    let mut limit = |a: f64, b: f64| {
        // a s + b <= budget
        if a > 0.0 {
            share = share.min(((budget - b) / a).max(0.0));
        }
    };
    for (i, (leg, p)) in robot.legs().iter().zip(footholds).enumerate() {
        let (vx, vy) = (v.forward - v.turn * p.y, v.sideways + v.turn * p.x);
        let speed = sqrt(vx * vx + vy * vy);
        limit(speed * half_stance * budget / max_stride, 0.0);
        // the stride relative to the body: p -+ v_i duty T / 2; its least distance from the
        // coxa axis
        let (ex, ey) = (vx * half_stance, vy * half_stance);
        let (cx, cy) = (p.x - leg.p_BO.x, p.y - leg.p_BO.y);
        let len2 = ex * ex + ey * ey;
        let t = if len2 > 0.0 { (-(cx * ex + cy * ey) / len2).clamp(-1.0, 1.0) } else { 0.0 };
        let (rx, ry) = (cx + t * ex, cy + t * ey);
        let r2 = (rx * rx + ry * ry).max(1e-6);
        // there the coxa turns at the speed across the radius over the radius
        limit(swing_peak * (vx * ry - vy * rx).abs() / r2, 0.0);
        for rate in &joint_rates[i][1..] {
            limit(swing_peak * (rate[0] * vx + rate[1] * vy).abs(), 0.0);
        }
    }
    share
}

/// Each leg's joint rates (rad/m) per foot velocity along x, y (and z) at its nominal foothold,
/// the body standing at `height`: central differences of 1 mm of the inverse kinematics (tip
/// on the foothold, limits not checked); a leg that cannot be solved there gets none (the
/// configuration check refuses such a stance).
fn joint_rates(robot: &Robot, height: f64, footholds: &[Vec3]) -> [[[f64; 3]; 3]; MAX_LEGS] {
    let X_WB = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, height));
    let h = 1e-3;
    let mut rates = [[[0.0; 3]; 3]; MAX_LEGS];
    let steps = [Vec3::new(h, 0.0, 0.0), Vec3::new(0.0, h, 0.0), Vec3::new(0.0, 0.0, h)];
    for i in 0..robot.n_legs() {
        for (axis, d) in steps.iter().enumerate() {
            let solve = |p: Vec3| robot.legs()[i].inverse(i, &robot.legs()[i].R_BL.tr_mul(&(X_WB.inverse_transform_point(&p) - robot.legs()[i].p_BO)), robot.legs()[i].tibia_length);
            if let (Ok(a), Ok(b)) = (solve(footholds[i] + d), solve(footholds[i] - d)) {
                for j in 0..3 {
                    rates[i][j][axis] = (a[j] - b[j]) / (2.0 * h);
                }
            }
        }
    }
    rates
}

/// The radius (m) of the largest circle about each nominal foothold that every leg reaches,
/// within its joint limits, with the body standing at `height`: bisection on 8 directions.
fn reach_radius(robot: &Robot, height: f64, footholds: &[Vec3]) -> f64 {
    let X_WB = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, height));
    let reaches = |r: f64| {
        (0..robot.n_legs()).all(|i| {
            (0..8).all(|k| {
                let (s, c) = sin_cos(k as f64 * core::f64::consts::FRAC_PI_4);
                let p = footholds[i] + Vec3::new(c * r, s * r, 0.0);
                robot.solve_leg(i, &X_WB, &p, &GroundPlane::FLAT, Correction::None).is_ok()
            })
        })
    };
    if !reaches(0.0) {
        return 0.0;
    }
    bisect_highest(0.0, 0.5, 30, reaches)
}

/// The default `Limits::min_coxa_clearance` (m): the farthest a stance foot moves relative to
/// the body in one control step at the default posture rates and `max_forward` (offset rate,
/// attitude rate times the farthest foot from the COG, walking speed), so that no single step
/// carries a solved point across the coxa axis from outside it; at least `MIN_COXA_CLEARANCE`,
/// at most a tenth of the nearest nominal foothold's horizontal distance from its coxa joint
/// (at low rates a step is long: 8 Hz would ask for 10 cm). The paper's hexapod at 200 Hz,
/// tripod: 3.9 mm.
fn coxa_clearance(robot: &Robot, footholds: &[Vec3], height: f64, rate: f64, max_forward: f64) -> f64 {
    let lever = footholds.iter().map(|p| sqrt(p.x * p.x + p.y * p.y + height * height)).fold(0.0, f64::max);
    let nearest = robot.legs().iter().zip(footholds).map(|(leg, p)| (p - leg.p_BO).xy().norm()).fold(f64::INFINITY, f64::min);
    // the posture rates of `ControllerConfig::new`: offset 0.2 m/s, attitude 1 rad/s
    let step = (0.2 + 1.0 * lever + max_forward) / rate;
    step.min(0.1 * nearest).max(MIN_COXA_CLEARANCE)
}

/// A value that follows a target with its rate and the rate's change limited: time-optimal
/// in discrete time (it brakes on the discrete braking curve and lands on the target exactly).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Follower {
    value: f64,
    rate: f64,
}

impl Follower {
    fn follow(self, target: f64, rate_max: f64, accel_max: f64, dt: f64) -> Follower {
        let e = target - self.value;
        let step = accel_max * dt;
        // the largest rate from which braking at accel_max, one step at a time, stops within |e|:
        // (n + 1) n / 2 steps of accel_max dt^2 cover it with rate n accel_max dt
        let brake = 0.5 * (sqrt(step * step + 8.0 * accel_max * e.abs()) - step);
        let wanted = (brake.min(e.abs() / dt).min(rate_max)).copysign(e);
        let change = (wanted - self.rate).clamp(-step, step);
        let rate = self.rate + change;
        let value = self.value + rate * dt;
        // on the target to round-off, and able to stop there in one step: exactly there, at
        // rest (so that a zero command gives a body velocity of exactly zero)
        if (target - value).abs() <= 1e-12 && rate.abs() <= step {
            return Follower { value: target, rate: 0.0 };
        }
        Follower { value, rate }
    }

    /// The follower after only `s` of the step from `self` to `next` was done.
    fn partial(self, next: Follower, s: f64, rate_max: f64, dt: f64) -> Follower {
        let value = self.value + s * (next.value - self.value);
        Follower { value, rate: ((value - self.value) / dt).clamp(-rate_max, rate_max) }
    }
}

/// (sin a, cos a) by their series for the small angle a heading turns in one step (|a| < 0.01:
/// the next terms are below 3e-22 relative), else from the library.
#[inline]
fn sin_cos_small(a: f64) -> (f64, f64) {
    if a.abs() < 1e-2 {
        let a2 = a * a;
        (a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0))), 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0))))
    } else {
        sin_cos(a)
    }
}

/// The heading frame H in W: origin (x, y), heading angle and its (cos, sin).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Heading {
    x: f64,
    y: f64,
    angle: f64,
    cos: f64,
    sin: f64,
}

impl Heading {
    /// after moving with the planar velocity `v` (in H) for `dt`: midpoint rule
    fn moved(&self, v: &Twist, dt: f64) -> Heading {
        let turn = v.turn * dt;
        let (sh, ch) = sin_cos_small(0.5 * turn);
        let (cm, sm) = (self.cos * ch - self.sin * sh, self.sin * ch + self.cos * sh);
        let (c, s) = (cm * ch - sm * sh, sm * ch + cm * sh);
        // one Newton step back onto the unit circle against round-off
        let k = 1.5 - 0.5 * (c * c + s * s);
        Heading {
            x: self.x + (cm * v.forward - sm * v.sideways) * dt,
            y: self.y + (sm * v.forward + cm * v.sideways) * dt,
            angle: self.angle + turn,
            cos: c * k,
            sin: s * k,
        }
    }

    #[inline]
    fn point_in_world(&self, p_H: &Vec3) -> Vec3 {
        Vec3::new(self.x + self.cos * p_H.x - self.sin * p_H.y, self.y + self.sin * p_H.x + self.cos * p_H.y, p_H.z)
    }

    #[inline]
    fn rotation(&self) -> Mat3 {
        Mat3::new(self.cos, -self.sin, 0.0, self.sin, self.cos, 0.0, 0.0, 0.0, 1.0)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum LegMode {
    /// on the ground at the foothold `p_WF`; the rolling contact if the correction rolls, and
    /// how far its centre moved in the last step (the next step's first guess moves it as far);
    /// with the contact signal, how far (m) the foot was pressed down since it landed because
    /// it was unloaded, and how far it is still to rise back to where its contact began
    Stance { p_WF: Vec3, contact: Option<FootContact>, centre_step: Vec3, pressed: f64, rise: f64 },
    /// in the air from `from` (the reference point at lift-off) to the foothold `p_WF`; lifted
    /// at phase `lift` (cycles) for `share` of a cycle, `height` m high. With the contact
    /// signal: `aired`, the foot was seen unloaded since lift-off; `depth` (m), how far below
    /// the foothold it has searched for the ground since its planned touchdown; `grade`, the ground's
    /// gradient (dz/dx, dz/dy) its foothold's height is carried along from `from`
    Swing { from: Vec3, p_WF: Vec3, lift: f64, share: f64, height: f64, aired: bool, depth: f64, grade: [f64; 2] },
}

/// The controller's output at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// s since the start
    pub time: f64,
    /// the body in W
    pub X_WB: Pose,
    /// the heading frame in W: x, y (m), heading (rad)
    pub heading: [f64; 3],
    /// the body velocity in H after the filter and the clamps
    pub twist: Twist,
    /// the body in H, sway included
    pub posture: BodyPosture,
    /// m, the sway in H (part of `posture.x`, `posture.y`)
    pub sway: [f64; 2],
    /// the gait cycle fraction in [0, 1)
    pub phase: f64,
    /// the phase clock runs (false: standing, every foot down)
    pub walking: bool,
    /// the gait in use, and whether a commanded change waits for the next cycle start
    pub gait: GaitPattern,
    pub gait_pending: bool,
    /// s, the cycle in use
    pub cycle_time: f64,
    /// (n_legs) leg on the ground
    pub stance: [bool; MAX_LEGS],
    /// (n_legs, W, m) each foot's reference point: the contact point on the ground (the
    /// rolling contact, the round foot's lowest point, or the tip with `none`); in the air the
    /// point the swing path carries
    pub contacts: [Vec3; MAX_LEGS],
    /// (n_support, W, m) the support polygon, counter-clockwise
    pub support: [[f64; 2]; 2 * MAX_LEGS],
    pub n_support: usize,
    /// m, the COG's ground projection inside the support polygon (negative: outside)
    pub margin: f64,
    /// what was clamped at this step
    pub clamps: Clamps,
    /// the share of the step done: body motion, phase, posture (1 unless clamped)
    pub progress: [f64; 3],
    /// (n_legs, rad) the joint angles
    pub q: [JointAngles; MAX_LEGS],
    /// (n_legs, rad) the joint targets to send to the servos: `q`, plus with sag compensation
    /// the deflection the static load will cause (`ControllerConfig::sag`)
    pub command: [JointAngles; MAX_LEGS],
    /// the attitude measured, as given to this step (the levelling input, when it passes
    /// `check_attitude`)
    pub measured_attitude: Option<Mat3>,
    /// why this step's measured attitude was not acted on (None: none came, or it passed):
    /// not a rotation, a mirror, or beyond what the robot can be at on its feet; the step ran
    /// as without one (levelling held its correction and integrator)
    pub attitude_rejected: Option<AttitudeRejection>,
    /// how many measured attitudes were not acted on since the start
    pub attitudes_rejected: u64,
    /// the ground-plane estimate in the level frame G (z up against gravity, x the horizontal
    /// direction of W's x, origin W's): the least-squares plane through the stance contacts
    /// mapped into G by the estimated up; flat z = 0 with levelling off
    pub ground: GroundPlane,
    /// the levelling law: error, integrator, correction, limits hit, estimated up in W
    pub levelling: LevellingState,
    /// the controller has been given the feet's contact signal (`Controller::step_sensed`):
    /// touchdowns are found from it and every foot keeps its own ground height
    pub sensing: bool,
    /// (n_legs) a foot past its planned touchdown, still unloaded, searching down for the
    /// ground (the next lift-off waits for it)
    pub searching: [bool; MAX_LEGS],
    /// m, W's z of the ground under the body the body's height is held above (0 without the
    /// contact signal): the plane fitted to every foot's last contact, at the COG's
    /// projection, through the height filter
    pub ground_height: f64,
    n_legs: usize,
}

impl State {
    /// the joint angles (n_legs, rad)
    pub fn joints(&self) -> &[JointAngles] {
        &self.q[..self.n_legs]
    }

    /// the joint targets to send to the servos (n_legs, rad): `joints` with the sag
    /// feed-forward when it is on, else `joints` to the bit
    pub fn joint_commands(&self) -> &[JointAngles] {
        &self.command[..self.n_legs]
    }

    /// The feed-forward of `sag` on `q` (into `command`), at the estimated up `up_W`.
    fn compensate_sag(&mut self, sag: &Option<crate::sag::SagModel>, robot: &Robot, up_W: &Vec3) {
        let n = self.n_legs;
        self.command = self.q;
        if let Some(sag) = sag {
            sag.add_deflections(robot, &self.X_WB, &self.q[..n], &self.contacts[..n], &self.stance[..n], up_W, &mut self.command[..n]);
        }
    }

    pub fn n_legs(&self) -> usize {
        self.n_legs
    }

    /// the support polygon's vertices (n_support)
    pub fn support_polygon(&self) -> &[[f64; 2]] {
        &self.support[..self.n_support]
    }
}

/// The half-planes n . p >= c (W) that the sway aims into: the edges of the next support
/// polygon (`lines[..n_next_lines]`), then of the present one while a foot is in the air, each
/// moved in by the margin aimed at.
#[derive(Debug, Clone, Copy)]
struct SwayRegion {
    /// (legs lifting next, legs down) bitmasks it was made for
    key: Option<(u32, u32)>,
    lines: [([f64; 2], f64); 4 * MAX_LEGS],
    n_lines: usize,
    n_next_lines: usize,
}

impl SwayRegion {
    const EMPTY: SwayRegion = SwayRegion { key: None, lines: [([0.0; 2], 0.0); 4 * MAX_LEGS], n_lines: 0, n_next_lines: 0 };

    fn new(legs: &[LegMode], lifting: &[bool; MAX_LEGS], swinging: bool, shrink: f64) -> SwayRegion {
        let mut region = SwayRegion::EMPTY;
        let add = |points: &[[f64; 2]], region: &mut SwayRegion| {
            let polygon = SupportPolygon::new(points);
            if polygon.len < 3 {
                return;
            }
            for e in 0..polygon.len {
                let (nrm, a) = (polygon.inward[e], polygon.hull[e]);
                region.lines[region.n_lines] = (nrm, nrm[0] * a[0] + nrm[1] * a[1] + shrink);
                region.n_lines += 1;
            }
        };
        let mut next_points = [[0.0f64; 2]; MAX_LEGS];
        let mut now_points = [[0.0f64; 2]; MAX_LEGS];
        let (mut n_next, mut n_now) = (0, 0);
        for (i, mode) in legs.iter().enumerate() {
            let (p, down) = match *mode {
                LegMode::Stance { p_WF, .. } => (p_WF, true),
                LegMode::Swing { p_WF, .. } => (p_WF, false),
            };
            if !lifting[i] {
                next_points[n_next] = [p.x, p.y];
                n_next += 1;
            }
            if down {
                now_points[n_now] = [p.x, p.y];
                n_now += 1;
            }
        }
        add(&next_points[..n_next], &mut region);
        region.n_next_lines = region.n_lines;
        if swinging {
            add(&now_points[..n_now], &mut region);
        }
        region
    }
}

/// A candidate next step, all of it; committed only if feasible.
#[derive(Clone, Copy)]
struct Candidate {
    heading: Heading,
    twist: [Follower; 3],
    posture: [Follower; 6],
    R_HB: Mat3,
    X_WB: Pose,
    phase: f64,
    gait: GaitPattern,
    cycle_time: f64,
    switched: bool,
    legs: [LegMode; MAX_LEGS],
    q: [JointAngles; MAX_LEGS],
    contacts: [Vec3; MAX_LEGS],
    polygon: SupportPolygonCopy,
    margin: f64,
    /// the phase at which each leg's lift-off came due, while it waits (infinite: not due)
    due: [f64; MAX_LEGS],
    deferred: bool,
    /// the margin the deferred lift-off waits for (`Controller::refusal`)
    waits_for: Option<Error>,
    /// the estimated up in W and in H the body was placed by
    up: Vec3,
    up_H: Vec3,
    /// the ground height under the body (the contact signal's per-foot heights)
    ground: Follower,
    /// a lift-off due waits for a foot searching for the ground
    waits_for_ground: bool,
    /// a search reached its depth bound (`Clamps::GROUND`)
    ground_bound: bool,
}

/// `SupportPolygon`'s vertices, kept for the state.
#[derive(Clone, Copy)]
struct SupportPolygonCopy {
    hull: [[f64; 2]; 2 * MAX_LEGS],
    len: usize,
}

/// The filtered targets of one step, before any back-off.
#[derive(Clone, Copy)]
struct StepTargets {
    twist: [Follower; 3],
    posture: [Follower; 6],
    /// the commanded twist (clamped) the filter goes to: forward, sideways, turn
    goal: [f64; 3],
    walking: bool,
    step_height: f64,
    /// the ground height under the body through its filter (with the contact signal)
    ground: Follower,
    /// this step's contact signal (n_legs: foot loaded), None: none given
    contacts: Option<[bool; MAX_LEGS]>,
    /// with levelling, the estimated up in H the body is placed by at a full step: the law's
    /// (`Controller::up_H`), or short of it when it ran ahead of the last placed one
    /// (`up_step`)
    up_H: Vec3,
}

/// The bisections of a step's back-off.
const BISECTIONS: u32 = 5;
/// a swinging foot's foothold moves towards the latest prediction at up to this many times
/// `Limits::max_forward`
const RETARGET_SPEED: f64 = 2.0;
/// m: a foot this close to its place is home (and does not step when stopping)
const HOME: f64 = 1e-3;

/// The online controller: a constant configuration and a small state, stepped by `step`.
#[derive(Debug, Clone)]
pub struct Controller {
    config: ControllerConfig,
    dt: f64,
    rolls: bool,
    corrected: bool,
    twist: [Follower; 3],
    posture: [Follower; 6],
    R_HB: Mat3,
    heading: Heading,
    /// cycles since the start (the cycle fraction is its fractional part)
    phase: f64,
    gait: GaitPattern,
    cycle_time: f64,
    /// a gait and cycle time waiting for the next cycle start
    pending: Option<(GaitPattern, f64)>,
    /// the last gait refused (not checked again while commanded)
    refused: Option<GaitPattern>,
    /// the last command as clamped (non-finite fields of the next keep these)
    last_command: Command,
    legs: [LegMode; MAX_LEGS],
    /// the sway's target region, kept while no leg lifts, lands or comes next
    sway_region: SwayRegion,
    /// the last `speed_share` and the (velocity, duty, cycle time) it was for
    speed_share: Option<((Twist, f64, f64), f64)>,
    /// the phase at which each leg's lift-off came due, while it waits for the margin
    /// (infinite: not due)
    due: [f64; MAX_LEGS],
    /// a lift-off waited at the last step: the body slows to a stop meanwhile
    waiting: bool,
    steps: u64,
    convergence: Convergence,
    /// the levelling law's integrator and correction (`State::levelling`)
    levelling: LevellingState,
    /// the estimated up in H from this step's correction, and as the last step placed the
    /// body by (the back-off moves it between the two by the posture's share)
    up_H: Vec3,
    up_H_done: Vec3,
    /// per attitude axis: the posture did not follow the last correction (a posture bound or
    /// the back-off): the integrator stands still at the next step
    level_blocked: [bool; 3],
    /// the heading (rad) the correction's roll and pitch were last expressed at
    level_heading: f64,
    /// why the last step's first candidate was infeasible, or the margin a lift-off waited
    /// for (None: done in full)
    refusal: Option<Error>,
    /// a contact signal has been given: touchdowns from it, per-foot ground heights (false:
    /// the controller is the one of a flat W plane, to the bit)
    sensing: bool,
    /// the ground height under the body, filtered as the posture's height
    ground: Follower,
    /// the slope (dz/dx, dz/dy in W) of the plane fitted to every foot's last contact
    ground_slope: [f64; 2],
    /// each leg's last lift-off point (with the contact signal), for its ground's gradient
    lifted_from: [Option<Vec3>; MAX_LEGS],
    state: State,
}

impl Controller {
    /// A controller standing at the configuration's stance (H = W at the start, every foot on
    /// its nominal place). Refuses a bad configuration.
    pub fn new(config: &ControllerConfig) -> Result<Controller> {
        config.check()?;
        let robot = &config.robot;
        let n = robot.n_legs();
        let radius = robot.foot().radius();
        let rolls = config.correction == Correction::Rolling && radius > 0.0;
        let corrected = config.correction != Correction::None && radius > 0.0;
        let X_WB = Pose::new(Mat3::identity(), Vec3::new(0.0, 0.0, config.stance_height));
        let mut legs = [LegMode::Stance { p_WF: Vec3::zeros(), contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 }; MAX_LEGS];
        let mut q = [[0.0; 3]; MAX_LEGS];
        let mut contacts = [Vec3::zeros(); MAX_LEGS];
        let mut points = [[0.0f64; 2]; MAX_LEGS];
        for i in 0..n {
            let leg = &robot.legs()[i];
            let p_WF = config.footholds[i];
            let contact = if rolls {
                let c = rolling_start(leg, i, radius, &LegPlacement::new(leg, &X_WB), &p_WF, &GroundPlane::FLAT)?;
                leg.check_limits(i, &c.q)?;
                q[i] = c.q;
                Some(c)
            } else {
                let correction = if corrected { config.correction } else { Correction::None };
                q[i] = robot.solve_leg(i, &X_WB, &p_WF, &GroundPlane::FLAT, correction)?;
                None
            };
            legs[i] = LegMode::Stance { p_WF, contact, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
            contacts[i] = if corrected && !rolls { contact_point(robot, i, &X_WB, &q[i]) } else { p_WF };
            points[i] = [contacts[i].x, contacts[i].y];
        }
        let polygon = SupportPolygon::new(&points[..n]);
        let margin = polygon.margin([0.0, 0.0]);
        if margin < config.limits.min_margin {
            return Err(Error::Unstable { time_s: 0.0, margin_m: margin, required_m: config.limits.min_margin });
        }
        let command = config.standing_command();
        let mut posture = [Follower::default(); 6];
        for (f, v) in posture.iter_mut().zip(command.posture.to_axes()) {
            f.value = v;
        }
        let state = State {
            time: 0.0,
            X_WB,
            heading: [0.0; 3],
            twist: Twist::default(),
            posture: command.posture,
            sway: [0.0; 2],
            phase: 0.0,
            walking: false,
            gait: config.gait,
            gait_pending: false,
            cycle_time: config.cycle_time,
            stance: [true; MAX_LEGS],
            contacts,
            support: copy_hull(&polygon).hull,
            n_support: polygon.len,
            margin,
            clamps: Clamps::default(),
            progress: [1.0; 3],
            q,
            command: q,
            measured_attitude: None,
            attitude_rejected: None,
            attitudes_rejected: 0,
            ground: GroundPlane::FLAT,
            levelling: LevellingState { enabled: config.levelling.enabled, ..LevellingState::START },
            sensing: false,
            searching: [false; MAX_LEGS],
            ground_height: 0.0,
            n_legs: n,
        };
        let mut state = state;
        state.compensate_sag(&config.sag, robot, &Vec3::z());
        Ok(Controller {
            config: *config,
            dt: 1.0 / config.rate,
            rolls,
            corrected,
            twist: [Follower::default(); 3],
            posture,
            R_HB: Mat3::identity(),
            heading: Heading { x: 0.0, y: 0.0, angle: 0.0, cos: 1.0, sin: 0.0 },
            phase: 0.0,
            gait: config.gait,
            cycle_time: config.cycle_time,
            pending: None,
            refused: None,
            last_command: command,
            legs,
            sway_region: SwayRegion::EMPTY,
            speed_share: None,
            due: [f64::INFINITY; MAX_LEGS],
            waiting: false,
            steps: 0,
            convergence: Convergence::default(),
            levelling: LevellingState { enabled: config.levelling.enabled, ..LevellingState::START },
            up_H: Vec3::z(),
            up_H_done: Vec3::z(),
            level_blocked: [false; 3],
            level_heading: 0.0,
            refusal: None,
            sensing: false,
            ground: Follower::default(),
            ground_slope: [0.0; 2],
            lifted_from: [None; MAX_LEGS],
            state,
        })
    }

    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The state after the last step (or at the start).
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Why the last step was not done in full, as the core error of what failed first: a leg's
    /// reach, contact or joint limit (`Unreachable`, `JointLimit`, ...), a joint's speed
    /// (`JointSpeed`), the margin (`Unstable`, also when a lift-off waited for it). None when
    /// the step was done as commanded, or was clamped for its command alone (`SPEED`,
    /// `POSTURE`, `GAIT`, `COMMAND`: `State::clamps` says which). For callers that must do
    /// exactly what was asked (the offline walk refuses such a step, in these words).
    pub fn refusal(&self) -> Option<Error> {
        self.refusal
    }

    /// One control step: the command (and, optionally, the measured attitude R_WB) in, the
    /// joint angles and the state out (`State::joints`). Never fails. Without a contact
    /// signal: `step_sensed(command, measured_attitude, None)`.
    pub fn step(&mut self, command: &Command, measured_attitude: Option<&Mat3>) -> &State {
        self.step_sensed(command, measured_attitude, None)
    }

    /// One control step with, optionally, each foot's contact signal (`contacts[i]`: foot i
    /// is loaded, as measured after the last step's targets; n_legs entries, else taken as
    /// none given). From the first step given one, touchdowns are found from it: a swinging
    /// foot that is loaded in the descending half of its swing lands there (the stance begins
    /// at its present point), one that reaches its planned touchdown unloaded keeps
    /// descending (`Limits::search_speed`, to `Limits::max_search_depth`: `Clamps::GROUND`)
    /// until it is loaded, and the next lift-off waits for it; an unloaded stance foot is
    /// pressed down (`Limits::press_speed`) until it is loaded; every foot keeps the height it
    /// landed at, a swing's foothold takes its height from the foot's last contact along the
    /// leg's own ground gradient, and the body's height is held above the plane fitted to
    /// every foot's last contact. With `None` at every step the controller is `step`'s, to
    /// the bit.
    pub fn step_sensed(&mut self, command: &Command, measured_attitude: Option<&Mat3>, contacts: Option<&[bool]>) -> &State {
        let n = self.config.robot.n_legs();
        let contacts = contacts.filter(|c| c.len() == n).map(|c| {
            let mut flags = [false; MAX_LEGS];
            flags[..n].copy_from_slice(c);
            flags
        });
        self.sensing |= contacts.is_some();
        let given_attitude = measured_attitude;
        let measured_attitude = self.accepted_attitude(measured_attitude);
        let mut clamps = Clamps::default();
        let command = self.clamp_command(command, &mut clamps);
        let dt = self.dt;
        let l = self.config.limits;

        // the commanded twist through the jerk-limited filter; while a lift-off waits for the
        // sway, towards rest
        let goal = if self.waiting {
            [0.0; 3]
        } else {
            [command.twist.forward, command.twist.sideways, command.twist.turn]
        };
        let mut twist = self.twist;
        for (j, f) in twist.iter_mut().enumerate() {
            let (a, jerk) = if j < 2 { (l.max_linear_accel, l.max_linear_jerk) } else { (l.max_angular_accel, l.max_angular_jerk) };
            *f = f.follow(goal[j], a, jerk, dt);
        }

        // walking while the body moves, a foot is in the air or not yet home
        let moving = twist.iter().any(|f| f.value != 0.0) || self.twist.iter().any(|f| f.value != 0.0);
        let walking = moving || !self.all_home();
        if !walking {
            if let Some((gait, cycle_time)) = self.pending.take() {
                // standing, every foot down: the new gait starts at a cycle start
                self.gait = gait;
                self.cycle_time = cycle_time;
                self.phase = libm::ceil(self.phase);
            }
        }

        // the posture (with the sway) through the acceleration-limited filter
        let sway = self.sway(&command.posture, walking);
        let mut goal = command.posture.to_axes();
        goal[0] += sway[0];
        goal[1] += sway[1];
        // levelling: the correction added to the commanded attitude, within the tilt bound
        let mut tilt_clamped = [false; 3];
        if self.config.levelling.enabled {
            let correction = self.level(&command, measured_attitude);
            // the tilt bound about the contacts' plane, as the correction's (zero without them)
            let anchor = self.levelling.anchor;
            for j in 0..3 {
                let wanted = goal[3 + j] + correction[j];
                goal[3 + j] = wanted.clamp(anchor[j] - l.max_tilt, anchor[j] + l.max_tilt);
                if goal[3 + j] != wanted {
                    tilt_clamped[j] = true;
                    clamps.insert(Clamps::POSTURE);
                }
            }
        }
        let mut posture = self.posture;
        for (j, f) in posture.iter_mut().enumerate() {
            let (rate, accel) = match j {
                0 | 1 => (l.max_offset_rate, l.max_offset_accel),
                2 => (l.max_height_rate, l.max_height_accel),
                _ => (l.max_attitude_rate, l.max_attitude_accel),
            };
            *f = f.follow(goal[j], rate, accel, dt);
        }

        // the ground under the body: the plane fitted to every foot's last contact, at the
        // COG's ground projection, through the height's filter
        let mut ground = self.ground;
        if self.sensing {
            if let Some((slope, z)) = self.ground_fit(&posture) {
                self.ground_slope = slope;
                ground = ground.follow(z, l.max_height_rate, l.max_height_accel, dt);
            }
        }

        let goal = [command.twist.forward, command.twist.sideways, command.twist.turn];
        let up_H = if self.config.levelling.enabled { self.up_step() } else { self.up_H };
        let targets = StepTargets { twist, posture, goal, walking, step_height: command.step_height, ground, contacts, up_H };
        if !self.back_off(&targets, &mut clamps, sway) {
            clamps.insert(Clamps::HOLD);
            self.twist = [Follower::default(); 3];
            for f in self.posture.iter_mut() {
                f.rate = 0.0;
            }
            self.state.progress = [0.0; 3];
        }
        self.steps += 1;
        self.state.time = self.steps as f64 * dt;
        self.state.clamps = clamps;
        self.state.measured_attitude = given_attitude.copied();
        if self.config.levelling.enabled {
            // the integrator stands still next step on an axis the posture did not follow
            let followed = self.state.progress[2] == 1.0 && !self.state.clamps.contains(Clamps::HOLD);
            for j in 0..3 {
                self.level_blocked[j] = tilt_clamped[j] || !followed;
            }
            self.state.levelling = self.levelling;
            if at_bound(&self.config.levelling, &self.levelling) {
                self.state.clamps.insert(Clamps::LEVELLING);
            }
            self.state.ground = self.ground_estimate();
        }
        self.state.walking = walking;
        self.state.gait_pending = self.pending.is_some();
        self.state.sensing = self.sensing;
        &self.state
    }

    /// The measured attitude if it passes `check_attitude` (the bound: the tilt in H the body
    /// was last put at, plus the levelling's `max_correction` and `ATTITUDE_MARGIN`), else None
    /// with the reason and the count in the state.
    fn accepted_attitude<'a>(&mut self, measured_attitude: Option<&'a Mat3>) -> Option<&'a Mat3> {
        self.state.attitude_rejected = None;
        let R_GB = measured_attitude?;
        let commanded_tilt = libm::acos(self.R_HB[(2, 2)].clamp(-1.0, 1.0));
        let bound = commanded_tilt + self.config.levelling.max_correction + ATTITUDE_MARGIN;
        match check_attitude(R_GB, bound) {
            Ok(()) => Some(R_GB),
            Err(why) => {
                self.state.attitude_rejected = Some(why);
                self.state.attitudes_rejected += 1;
                None
            }
        }
    }

    /// The slope (dz/dx, dz/dy) of the least-squares plane through every foot's last contact
    /// (a stance foot's contact point, a swinging foot's point at lift-off), and its height
    /// under the COG's ground projection at `posture` (the posture's x, y in H). None when the
    /// points do not make a plane.
    fn ground_fit(&self, posture: &[Follower; 6]) -> Option<([f64; 2], f64)> {
        let n = self.config.robot.n_legs();
        let mut points = [Vec3::zeros(); MAX_LEGS];
        for i in 0..n {
            points[i] = match self.legs[i] {
                LegMode::Stance { .. } => self.state.contacts[i],
                LegMode::Swing { from, .. } => from,
            };
        }
        let plane = GroundPlane::fit(&points[..n]).ok()?;
        let nz = plane.normal.z;
        if !(nz > 1e-6) {
            return None;
        }
        let slope = [-plane.normal.x / nz, -plane.normal.y / nz];
        let p = self.heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, 0.0));
        let z = plane.point.z + slope[0] * (p.x - plane.point.x) + slope[1] * (p.y - plane.point.y);
        Some((slope, z))
    }

    /// The ground's gradient (dz/dx, dz/dy, W) a foot lifting off at `from` carries its
    /// height along to its next foothold: the leg's own, along the line from where it last
    /// lifted off to `from` (the ground it walks on: on a ramp its slope, on flat ground
    /// zero, whatever the other feet stand on; across the line, none); before its second
    /// lift-off, the slope of the plane fitted to every foot's last contact.
    fn grade(&self, i: usize, from: &Vec3) -> [f64; 2] {
        match self.lifted_from[i] {
            Some(before) => {
                let (dx, dy) = (from.x - before.x, from.y - before.y);
                let d2 = dx * dx + dy * dy;
                // a step shorter than 1 cm says little about the slope
                if d2 < 1e-4 {
                    return [0.0; 2];
                }
                let k = (from.z - before.z) / d2;
                [k * dx, k * dy]
            }
            None => self.ground_slope,
        }
    }

    /// The ground plane under a foot at height `z`: horizontal in W (flat z = 0 without the
    /// contact signal).
    #[inline]
    fn foot_plane(&self, z: f64) -> GroundPlane {
        if self.sensing {
            GroundPlane { point: Vec3::new(0.0, 0.0, z), normal: Vec3::z() }
        } else {
            GroundPlane::FLAT
        }
    }

    /// The command brought into the limits; what was changed is added to `clamps`.
    fn clamp_command(&mut self, command: &Command, clamps: &mut Clamps) -> Command {
        let l = self.config.limits;
        let last = self.last_command;
        let mut c = *command;
        // non-finite fields keep their last value
        let mut keep = |x: &mut f64, previous: f64| {
            if !x.is_finite() {
                *x = previous;
                clamps.insert(Clamps::COMMAND);
            }
        };
        keep(&mut c.twist.forward, last.twist.forward);
        keep(&mut c.twist.sideways, last.twist.sideways);
        keep(&mut c.twist.turn, last.twist.turn);
        let (mut axes, last_axes) = (c.posture.to_axes(), last.posture.to_axes());
        for j in 0..6 {
            keep(&mut axes[j], last_axes[j]);
        }
        keep(&mut c.step_height, last.step_height);
        keep(&mut c.cycle_time, last.cycle_time);

        // speeds: each axis, then the stride of every leg at the gait in use
        let clamp = |x: f64, lo: f64, hi: f64, flag: Clamps, clamps: &mut Clamps| {
            let y = x.clamp(lo, hi);
            if y != x {
                clamps.insert(flag);
            }
            y
        };
        let v = &mut c.twist;
        v.forward = clamp(v.forward, -l.max_forward, l.max_forward, Clamps::SPEED, clamps);
        v.sideways = clamp(v.sideways, -l.max_sideways, l.max_sideways, Clamps::SPEED, clamps);
        v.turn = clamp(v.turn, -l.max_turn, l.max_turn, Clamps::SPEED, clamps);
        // the share depends on the velocity, the gait's duty and the cycle only: kept while
        // they stay
        let key = (*v, self.gait.duty(), self.cycle_time);
        let share = match self.speed_share {
            Some((k, share)) if k == key => share,
            _ => {
                let share = speed_share(
                    &self.config.robot,
                    self.config.footholds(),
                    &self.config.joint_rates,
                    l.max_stride,
                    l.max_joint_speed,
                    v,
                    &self.gait,
                    self.cycle_time,
                );
                self.speed_share = Some((key, share));
                share
            }
        };
        if share < 1.0 - 1e-12 {
            *v = Twist { forward: v.forward * share, sideways: v.sideways * share, turn: v.turn * share };
            clamps.insert(Clamps::SPEED);
        }

        // posture bounds
        axes[0] = clamp(axes[0], -l.max_offset, l.max_offset, Clamps::POSTURE, clamps);
        axes[1] = clamp(axes[1], -l.max_offset, l.max_offset, Clamps::POSTURE, clamps);
        axes[2] = clamp(axes[2], l.height_range[0], l.height_range[1], Clamps::POSTURE, clamps);
        for a in &mut axes[3..] {
            *a = clamp(*a, -l.max_tilt, l.max_tilt, Clamps::POSTURE, clamps);
        }
        c.posture = BodyPosture::from_axes(axes);

        // a gait change: checked once, then waits for the next cycle start
        let (active, _) = self.pending.unwrap_or((self.gait, self.cycle_time));
        if c.gait != active {
            if self.refused == Some(c.gait) {
                clamps.insert(Clamps::GAIT);
                c.gait = active;
            } else if self.config.check_gait(&c.gait).is_err() {
                self.refused = Some(c.gait);
                clamps.insert(Clamps::GAIT);
                c.gait = active;
            }
        }
        c.step_height = clamp(c.step_height, 0.0, l.max_step_height, Clamps::GAIT, clamps);
        // the shortest cycle whose swing lasts two control periods (it wins over the longest,
        // which a configuration that passed its check keeps above it)
        let cycle = c.cycle_time.min(l.max_cycle_time).max(self.config.min_cycle_time(&c.gait));
        if cycle != c.cycle_time {
            clamps.insert(Clamps::GAIT);
        }
        c.cycle_time = cycle;
        if c.gait != self.gait || c.cycle_time != self.cycle_time {
            self.pending = Some((c.gait, c.cycle_time));
        } else {
            self.pending = None;
        }
        self.last_command = c;
        c
    }

    /// The levelling law's step (docs/controller.md, "Levelling"): with a measured attitude
    /// R_WB (W level: z up against gravity), the PI law on the commanded attitude less the
    /// measured one; without, the last correction held. Updates the estimated up; returns the
    /// correction (rad, roll pitch yaw) to add to the commanded attitude.
    fn level(&mut self, command: &Command, measured_attitude: Option<&Mat3>) -> [f64; 3] {
        let settings = self.config.levelling;
        let commanded = [command.posture.roll, command.posture.pitch, command.posture.yaw];
        // the correction's roll and pitch are a tilt fixed to the ground: as the heading frame
        // turns by d, seen from it they turn by -d (the integrator with them), so that turning
        // on a slope needs no error to follow the slope round (0.8 deg without, at max_turn)
        let turn = self.heading.angle - self.level_heading;
        self.level_heading = self.heading.angle;
        let lv = &mut self.levelling;
        if turn != 0.0 && (lv.correction[..2] != [0.0; 2] || lv.integral[..2] != [0.0; 2]) {
            let (s, c) = sin_cos_small(turn);
            let rotate = |v: &mut [f64; 3]| {
                let (x, y) = (v[0], v[1]);
                v[0] = c * x + s * y;
                v[1] = -s * x + c * y;
            };
            rotate(&mut lv.correction);
            rotate(&mut lv.integral);
        }
        // the anchor: the plane of the feet's last contacts relative to H (last step's fit;
        // zero without the contact signal): the bounds hold the correction about it, so that W's
        // drift from level, which the correction follows, never reads as a slope beyond reach
        self.levelling.anchor = if self.sensing { self.ground_tilt_H() } else { [0.0; 3] };
        self.levelling.measured = false;
        if let Some(R_GB) = measured_attitude {
            if R_GB.iter().all(|x| x.is_finite()) {
                let error = attitude_error(commanded, self.heading.angle + command.posture.yaw, R_GB);
                pi_step(&settings, &mut self.levelling, error, self.level_blocked, self.dt);
                self.levelling.measured = true;
            }
        }
        self.up_H = up_from_correction(commanded, self.levelling.correction);
        self.levelling.correction
    }

    /// Roll and pitch (rad, yaw 0) relative to H of the plane fitted to every foot's last
    /// contact (`ground_slope`, dz/dx and dz/dy in W): the attitude in H of a body lying on it,
    /// roll atan(dz/dy_H), pitch -atan(dz/dx_H) (Ry(pitch) takes x towards -z).
    fn ground_tilt_H(&self) -> [f64; 3] {
        let [gx, gy] = self.ground_slope;
        let (s, c) = (self.heading.sin, self.heading.cos);
        let (gx_H, gy_H) = (c * gx + s * gy, -s * gx + c * gy);
        [libm::atan(gy_H), -libm::atan(gx_H), 0.0]
    }

    /// The estimated up in H a full step places the body by: the law's (`up_H`, from this
    /// step's correction) when it is within an angle of `2 max_rate dt + max_turn dt` of the
    /// one the last step placed it by (`up_H_done`), as it is whenever the posture followed:
    /// the correction moves at most `max_rate dt` a step and turns with the heading. Else that
    /// far towards it. The law's correction moves on while the back-off holds the posture (at
    /// the edge of the reach); without this bound the up a step would place the body by then
    /// ran away from the one it stands by, until no share of the step was feasible and the
    /// body stayed held for good (docs/controller.md, "The roll that jammed").
    fn up_step(&self) -> Vec3 {
        let most = (2.0 * self.config.levelling.max_rate + self.config.limits.max_turn) * self.dt;
        let gap = self.up_H - self.up_H_done;
        let chord2 = gap.norm_squared();
        if chord2 <= most * most {
            return self.up_H;
        }
        (self.up_H_done + gap * (most / sqrt(chord2))).normalize()
    }

    /// The ground-plane estimate in the level frame G: the least-squares plane through the
    /// stance contacts (three or more), else the plane z = 0 of W seen from G.
    fn ground_estimate(&self) -> GroundPlane {
        let R_GW = level_frame(&self.levelling.up);
        let mut points = [Vec3::zeros(); MAX_LEGS];
        let mut m = 0;
        for i in 0..self.config.robot.n_legs() {
            if self.state.stance[i] {
                points[m] = R_GW * self.state.contacts[i];
                m += 1;
            }
        }
        GroundPlane::fit(&points[..m]).unwrap_or(GroundPlane { point: Vec3::zeros(), normal: R_GW * Vec3::z() })
    }

    /// true when no foot is in the air and every foot is within `HOME` of its nominal place
    fn all_home(&self) -> bool {
        self.legs[..self.config.robot.n_legs()].iter().zip(self.config.footholds()).all(|(mode, p_HF)| match mode {
            LegMode::Stance { p_WF, .. } => (self.heading.point_in_world(p_HF) - p_WF).xy().norm() < HOME,
            LegMode::Swing { .. } => false,
        })
    }

    /// The sway (in H, m) that puts the nominal COG `min_margin + sway_buffer` inside the
    /// support of the legs that will be down at the next lift-off, and inside the present
    /// support while a foot is in the air: the nearest such point, or none needed.
    fn sway(&mut self, posture: &BodyPosture, walking: bool) -> [f64; 2] {
        let n = self.config.robot.n_legs();
        let l = self.config.limits;
        let mut lifting = [false; MAX_LEGS];
        let mut swinging = false;
        if walking {
            // the legs due first, else the group of the next lift-off among the legs down
            let first = self.due[..n].iter().cloned().fold(f64::INFINITY, f64::min);
            let mut next = f64::INFINITY;
            for i in 0..n {
                match self.legs[i] {
                    LegMode::Stance { .. } => {
                        let start = self.gait.swing_start(i);
                        next = next.min(start + libm::ceil(self.phase - start));
                    }
                    LegMode::Swing { .. } => swinging = true,
                }
            }
            for i in 0..n {
                if let LegMode::Stance { .. } = self.legs[i] {
                    let start = self.gait.swing_start(i);
                    lifting[i] = if first.is_finite() {
                        self.due[i] == first
                    } else {
                        start + libm::ceil(self.phase - start) == next
                    };
                }
            }
        }
        // the region changes only when a leg lifts, lands or comes next: kept until then (the
        // footholds of the feet in the air as they were planned when it was made)
        let mut key = (0u32, 0u32);
        for i in 0..n {
            key.0 |= (lifting[i] as u32) << i;
            key.1 |= (matches!(self.legs[i], LegMode::Stance { .. }) as u32) << i;
        }
        if self.sway_region.key != Some(key) {
            self.sway_region = SwayRegion::new(&self.legs[..n], &lifting, swinging, l.min_margin + l.sway_buffer);
            self.sway_region.key = Some(key);
        }
        let region = &self.sway_region;
        let (lines, n_lines, n_next_lines) = (&region.lines, region.n_lines, region.n_next_lines);
        let p_W = self.heading.point_in_world(&Vec3::new(posture.x, posture.y, 0.0));
        let p0 = [p_W.x, p_W.y];
        // both, else the present support alone while a foot is in the air, else the next one
        let target = nearest_feasible(&lines[..n_lines], p0)
            .or_else(|| if swinging { nearest_feasible(&lines[n_next_lines..n_lines], p0) } else { None })
            .or_else(|| nearest_feasible(&lines[..n_next_lines], p0));
        let Some(t) = target else { return [0.0; 2] };
        // into H, bounded
        let (dx, dy) = (t[0] - p0[0], t[1] - p0[1]);
        let (c, s) = (self.heading.cos, self.heading.sin);
        let (sx, sy) = (c * dx + s * dy, -s * dx + c * dy);
        let norm = sqrt(sx * sx + sy * sy);
        let k = if norm > l.max_sway { l.max_sway / norm } else { 1.0 };
        [sx * k, sy * k]
    }

    /// The most of the step that is feasible, progress = (body motion, phase, posture): all of
    /// it; else the first of these schedules whose start is feasible, bisected: the posture
    /// slowed (so that an unreachable posture does not stop the walk), the body slowed (the
    /// posture in full, then held), the phase slowed (the body still; posture in full, then
    /// held), the posture slowed alone; last, everything still. With levelling, a step not
    /// feasible in full is backed off with the estimated up held where the last step placed
    /// the body by (tried first in full): the up moves with the law's correction, which can
    /// carry the body against the edge of the reach faster than the posture's filter takes it
    /// away, so that at that edge every share of a step that moves the up was infeasible and
    /// the body stayed held for good (docs/controller.md, "The roll that jammed"). The first
    /// failure's cause is reported. The step chosen is committed; false: not even holding
    /// still is feasible.
    fn back_off(&mut self, targets: &StepTargets, clamps: &mut Clamps, sway: [f64; 2]) -> bool {
        // each candidate is committed where it is made: it is large (every leg's state)
        let first = match self.candidate(targets, [1.0; 3], true) {
            Ok(c) => {
                // None, or the margin a lift-off waits for
                self.refusal = c.waits_for;
                self.commit(&c, [1.0; 3], sway, clamps);
                return true;
            }
            Err(Infeasible { clamp, error }) => {
                self.refusal = Some(error);
                clamp
            }
        };
        clamps.insert(first);
        let held;
        let targets = if self.config.levelling.enabled && targets.up_H != self.up_H_done {
            held = StepTargets { up_H: self.up_H_done, ..*targets };
            if let Ok(c) = self.candidate(&held, [1.0; 3], true) {
                self.commit(&c, [1.0; 3], sway, clamps);
                return true;
            }
            &held
        } else {
            targets
        };
        let schedules: [fn(f64) -> [f64; 3]; 6] = [
            |s| [1.0, 1.0, s],
            |s| [s, 1.0, 1.0],
            |s| [s, 1.0, 0.0],
            |s| [0.0, s, 1.0],
            |s| [0.0, s, 0.0],
            |s| [0.0, 0.0, s],
        ];
        for schedule in schedules {
            let Ok(mut best) = self.candidate(targets, schedule(0.0), true) else { continue };
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..BISECTIONS {
                let mid = 0.5 * (lo + hi);
                match self.candidate(targets, schedule(mid), true) {
                    Ok(c) => {
                        lo = mid;
                        best = c;
                    }
                    Err(_) => hi = mid,
                }
            }
            self.commit(&best, schedule(lo), sway, clamps);
            return true;
        }
        // the swinging feet's footholds move even when nothing else does: without that, the
        // state as it was
        match self.candidate(targets, [0.0; 3], false) {
            Ok(c) => {
                self.commit(&c, [0.0; 3], sway, clamps);
                true
            }
            Err(_) => false,
        }
    }

    /// The step with `progress` = (body, phase, posture) shares done; Err: why it is not
    /// feasible.
    fn candidate(&self, targets: &StepTargets, progress: [f64; 3], retarget: bool) -> core::result::Result<Candidate, Infeasible> {
        let [b, p, s] = progress;
        let dt = self.dt;
        let robot = &self.config.robot;
        let n = robot.n_legs();
        let l = &self.config.limits;
        let time_s = (self.steps + 1) as f64 * dt;

        // the body: planar motion with b of the filtered velocity, the posture s of its change
        let mut twist = targets.twist;
        if b < 1.0 {
            for j in 0..3 {
                let rate_max = if j < 2 { l.max_linear_accel } else { l.max_angular_accel };
                twist[j] = Follower { value: twist[j].value * b, ..twist[j] }.partial_rate(self.twist[j], rate_max, dt);
            }
        }
        // b of the step's midpoint velocity: b = 0 holds the body where it is
        let mid = Twist {
            forward: 0.5 * b * (self.twist[0].value + targets.twist[0].value),
            sideways: 0.5 * b * (self.twist[1].value + targets.twist[1].value),
            turn: 0.5 * b * (self.twist[2].value + targets.twist[2].value),
        };
        let heading = self.heading.moved(&mid, dt);
        let mut posture = targets.posture;
        if s < 1.0 {
            for j in 0..6 {
                let rate_max = match j {
                    0 | 1 => l.max_offset_rate,
                    2 => l.max_height_rate,
                    _ => l.max_attitude_rate,
                };
                posture[j] = self.posture[j].partial(targets.posture[j], s, rate_max, dt);
            }
        }
        let attitude_changed = (3..6).any(|j| posture[j].value != self.posture[j].value);
        let R_HB = if attitude_changed {
            from_euler(EulerConvention::Ypr, [posture[5].value, posture[4].value, posture[3].value])
        } else {
            self.R_HB
        };
        // the ground under the body (with the contact signal; else W's z = 0), moved with the
        // posture's share
        let ground = if !self.sensing {
            Follower::default()
        } else if s >= 1.0 {
            targets.ground
        } else {
            self.ground.partial(targets.ground, s, l.max_height_rate, dt)
        };
        // with levelling, the height is measured along the estimated up (so that the COG's
        // projection along gravity is at the posture's offset in H), and the COG is projected
        // onto the ground along it for the margin; without, both along W's z
        let (p_WB, p_cog, up, up_H) = if self.sensing {
            // the same, above the ground under the body
            let u = if !self.config.levelling.enabled {
                Vec3::z()
            } else if s >= 1.0 {
                targets.up_H
            } else if s <= 0.0 {
                self.up_H_done
            } else {
                (self.up_H_done + (targets.up_H - self.up_H_done) * s).normalize()
            };
            let up = Vec3::new(heading.cos * u.x - heading.sin * u.y, heading.sin * u.x + heading.cos * u.y, u.z);
            let p_WB = heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, ground.value)) + up * posture[2].value;
            (p_WB, p_WB - up * ((p_WB.z - ground.value) / up.z), up, u)
        } else if self.config.levelling.enabled {
            let u = if s >= 1.0 {
                targets.up_H
            } else if s <= 0.0 {
                self.up_H_done
            } else {
                (self.up_H_done + (targets.up_H - self.up_H_done) * s).normalize()
            };
            let up = Vec3::new(heading.cos * u.x - heading.sin * u.y, heading.sin * u.x + heading.cos * u.y, u.z);
            let p_WB = heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, 0.0)) + up * posture[2].value;
            (p_WB, p_WB - up * (p_WB.z / up.z), up, u)
        } else {
            let p_WB = heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, posture[2].value));
            (p_WB, p_WB, Vec3::z(), Vec3::z())
        };
        let X_WB = Pose::new(heading.rotation() * R_HB, p_WB);

        // the phase clock, a gait change at a cycle start, lift-offs and touchdowns
        let phase0 = self.phase;
        // the clock stops while a lift-off waits for the sway (the feet in the air have landed:
        // they land before the next group's phase), so that no later lift-off comes due
        let phase1 = if targets.walking && !self.waiting { phase0 + p * dt / self.cycle_time } else { phase0 };
        let mut gait = self.gait;
        let mut cycle_time = self.cycle_time;
        let mut switched = false;
        let mut legs = self.legs;
        let mut ground_bound = false;
        let mut pressed = [false; MAX_LEGS];
        if !self.sensing {
            // touchdowns first: a foot lands when its swing's share of the cycle is done
            for mode in legs[..n].iter_mut() {
                if let LegMode::Swing { p_WF, lift, share, .. } = *mode {
                    if phase1 >= lift + share {
                        *mode = LegMode::Stance { p_WF, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
                    }
                }
            }
        } else {
            (ground_bound, pressed) = self.touchdowns(&mut legs, &X_WB, phase0, phase1, p, targets.contacts.as_ref())?;
        }
        let cycle_start = libm::ceil(phase0);
        let (old_end, new_from) = match self.pending {
            Some((new_gait, new_cycle)) if cycle_start < phase1 => {
                gait = new_gait;
                cycle_time = new_cycle;
                switched = true;
                (cycle_start, cycle_start)
            }
            _ => (phase1, phase1),
        };
        let stopping = targets.twist.iter().all(|f| f.value == 0.0);
        // legs whose lift-off is due: their phase came in [phase0, phase1) (by the old gait
        // before a switch, by the new one from it), or came earlier and was deferred; `due`
        // holds the phase at which it came (infinite: not due)
        let mut due = self.due;
        for i in 0..n {
            let LegMode::Stance { p_WF: here, .. } = legs[i] else { continue };
            let boundary = |g: &GaitPattern, from: f64, to: f64| {
                let start = g.swing_start(i);
                let b = start + libm::ceil(from - start);
                if b < to {
                    Some(b)
                } else {
                    None
                }
            };
            let lift = boundary(&self.gait, phase0, old_end).or_else(|| {
                if switched {
                    boundary(&gait, new_from, phase1)
                } else {
                    None
                }
            });
            if let Some(b) = lift {
                due[i] = due[i].min(b);
            }
            // stopping: a foot already at its place stays down
            if due[i].is_finite() && stopping && (self.heading.point_in_world(&self.config.footholds[i]) - here).xy().norm() < HOME {
                due[i] = f64::INFINITY;
            }
        }
        // the legs due first lift together once the feet that stay down hold the COG with the
        // minimum margin (the sway brings it there); until then they wait on the ground, the
        // phase clock stopped and the body slowing
        let first = due[..n].iter().cloned().fold(f64::INFINITY, f64::min);
        let mut deferred = false;
        let mut waits_for = None;
        // and while a foot searches for the ground below its planned touchdown
        let waits_for_ground = first.is_finite()
            && legs[..n].iter().any(|m| matches!(*m, LegMode::Swing { lift, share, .. } if phase1 >= lift + share));
        if first.is_finite() && !waits_for_ground {
            let mut points = [[0.0f64; 2]; MAX_LEGS];
            let mut m = 0;
            for i in (0..n).filter(|i| due[*i] != first) {
                if let LegMode::Stance { p_WF, .. } = legs[i] {
                    points[m] = [p_WF.x, p_WF.y];
                    m += 1;
                }
            }
            // half the sway's buffer above the minimum: the final check below, on the contact
            // points themselves (a rolling contact is a little off its foothold), then passes
            let staying = SupportPolygon::new(&points[..m]).margin([p_cog.x, p_cog.y]);
            if staying < l.min_margin + 0.5 * l.sway_buffer {
                deferred = true;
                waits_for = Some(Error::Unstable { time_s, margin_m: staying, required_m: l.min_margin });
            } else {
                let share = gait.swing_share();
                for i in 0..n {
                    if due[i] != first {
                        continue;
                    }
                    // where the walk planner puts it: its nominal place under the heading
                    // frame predicted for the middle of its next stance
                    let ahead = (share + 0.5 * gait.duty()) * cycle_time;
                    let mut p_WF = self.foothold(i, &heading, &targets.twist, &targets.goal, ahead);
                    let from = self.state.contacts[i];
                    let grade = self.grade(i, &from);
                    if self.sensing {
                        p_WF.z = foothold_height(&from, &grade, &p_WF);
                    }
                    // on time: the swing from its phase; late: from now, landing on time (the
                    // clock stopped while it waited: it is late by one step at most)
                    let (lift, share) = if first >= phase0 { (first, share) } else { (phase1, first + share - phase1) };
                    legs[i] = LegMode::Swing { from, p_WF, lift, share, height: targets.step_height, aired: false, depth: 0.0, grade };
                    due[i] = f64::INFINITY;
                }
            }
        }

        // every leg's joint angles
        let still = X_WB == self.state.X_WB;
        let mut was_down = [false; MAX_LEGS];
        for i in 0..n {
            // (a foot pressed down this step is solved again)
            was_down[i] = matches!(self.legs[i], LegMode::Stance { .. }) && !pressed[i];
        }
        let radius = robot.foot().radius();
        let mut q = [[0.0; 3]; MAX_LEGS];
        let mut contacts = [Vec3::zeros(); MAX_LEGS];
        let mut points = [[0.0f64; 2]; MAX_LEGS];
        let mut n_points = 0;
        let max_change = l.max_joint_speed * dt * (1.0 + 1e-9);
        for i in 0..n {
            let leg = &robot.legs()[i];
            let placement = LegPlacement::new(leg, &X_WB);
            // the point each leg is solved for, in its root frame (the round foot's centre, or
            // the tip): kept clear of the coxa axis (`coxa_clear`); None: as it was
            let (qi, contact, solved_L) = match legs[i] {
                // a foot that stays down under a body that stays put stays as it is (the
                // iterations would move it by round-off)
                LegMode::Stance { contact: Some(c), .. } if still && was_down[i] => (c.q, c.p_WA, None),
                LegMode::Stance { .. } if still && was_down[i] => (self.state.q[i], self.state.contacts[i], None),
                LegMode::Stance { p_WF, contact, centre_step, pressed, rise } => {
                    if self.rolls {
                        let plane = self.foot_plane(p_WF.z);
                        let next = match contact {
                            None => rolling_start(leg, i, radius, &placement, &p_WF, &plane),
                            Some(previous) => rolling_step_from(
                                leg,
                                i,
                                &robot.foot(),
                                &placement,
                                &plane,
                                &previous,
                                &(previous.p_WC + centre_step),
                                &self.convergence,
                            ),
                        }
                        .map_err(cause)?;
                        let centre_step = contact.map_or(Vec3::zeros(), |previous| next.p_WC - previous.p_WC);
                        legs[i] = LegMode::Stance { p_WF, contact: Some(next), centre_step, pressed, rise };
                        (next.q, next.p_WA, Some(placement.to_leg(&next.p_WC)))
                    } else if self.corrected {
                        let qi = robot.solve_leg(i, &X_WB, &p_WF, &self.foot_plane(p_WF.z), self.config.correction).map_err(cause)?;
                        (qi, contact_point(robot, i, &X_WB, &qi), Some(leg.point_on_tibia(&qi, leg.tibia_length - radius)))
                    } else {
                        let p_L = placement.to_leg(&p_WF);
                        (leg.inverse(i, &p_L, leg.tibia_length).map_err(cause)?, p_WF, Some(p_L))
                    }
                }
                LegMode::Swing { from, p_WF: planned, lift, share, height, aired, depth, grade } => {
                    let tau = ((phase1 - lift) / share).clamp(0.0, 1.0);
                    // the foothold follows the prediction as the command changes, at a bounded
                    // speed that vanishes at touchdown (the swing point moves by no more)
                    let ahead = ((lift + share - phase1).max(0.0) + 0.5 * gait.duty()) * cycle_time;
                    let mut wanted = self.foothold(i, &heading, &targets.twist, &targets.goal, ahead);
                    if self.sensing {
                        wanted.z = foothold_height(&from, &grade, &wanted);
                    }
                    let step = wanted - planned;
                    let most = if retarget { RETARGET_SPEED * l.max_forward * (1.0 - tau) * dt } else { 0.0 };
                    let norm = step.norm();
                    let p_WF = if norm > most { planned + step * (most / norm) } else { wanted };
                    legs[i] = LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade };
                    // the swing ends where the stance begins: the foothold, or the contact
                    // point of the stateless correction at this pose
                    let to = if self.corrected && !self.rolls {
                        let qi = robot.solve_leg(i, &X_WB, &p_WF, &self.foot_plane(p_WF.z), self.config.correction).map_err(cause)?;
                        contact_point(robot, i, &X_WB, &qi)
                    } else {
                        p_WF
                    };
                    // past its touchdown, searching: straight down from there
                    let point = if depth > 0.0 {
                        to - Vec3::z() * depth
                    } else if self.sensing {
                        // where the ground is a guess: the last of the descent slowly
                        swing_point_landing(&from, &to, height, tau, LANDING_BAND)
                    } else {
                        swing_point(&from, &to, height, tau)
                    };
                    let (target, along) = if self.corrected {
                        (point + Vec3::z() * radius, leg.tibia_length - radius)
                    } else {
                        (point, leg.tibia_length)
                    };
                    let p_L = placement.to_leg(&target);
                    (leg.inverse(i, &p_L, along).map_err(cause)?, point, Some(p_L))
                }
            };
            leg.check_limits(i, &qi).map_err(cause)?;
            if let Some(p_L) = solved_L {
                coxa_clear(i, &p_L, l.min_coxa_clearance).map_err(cause)?;
            }
            let last = &self.state.q[i];
            if let Some(j) = (0..3).find(|j| (qi[*j] - last[*j]).abs() > max_change) {
                let (speed_rad_s, max_rad_s) = ((qi[j] - last[j]).abs() / dt, l.max_joint_speed);
                let error = Error::JointSpeed { leg: i, joint: Joint::ALL[j], speed_rad_s, max_rad_s };
                return Err(Infeasible { clamp: Clamps::JOINT_SPEED, error });
            }
            q[i] = qi;
            contacts[i] = contact;
            if let LegMode::Stance { .. } = legs[i] {
                points[n_points] = [contact.x, contact.y];
                n_points += 1;
            }
        }

        // static stability: at or above the minimum, or no worse than it was
        let polygon = SupportPolygon::new(&points[..n_points]);
        let margin = polygon.margin([p_cog.x, p_cog.y]);
        if margin < l.min_margin && margin < self.state.margin {
            let error = Error::Unstable { time_s, margin_m: margin, required_m: l.min_margin };
            return Err(Infeasible { clamp: Clamps::MARGIN, error });
        }
        Ok(Candidate {
            heading,
            twist,
            posture,
            R_HB,
            X_WB,
            phase: phase1,
            gait,
            cycle_time,
            switched,
            legs,
            q,
            contacts,
            polygon: copy_hull(&polygon),
            margin,
            due,
            deferred,
            waits_for,
            up,
            up_H,
            ground,
            waits_for_ground,
            ground_bound,
        })
    }

    /// The touchdowns of a step with the contact signal (`step_sensed`), in `legs` (the
    /// candidate's, phase `phase0` to `phase1`, the body at `X_WB`, `p` the phase's share of
    /// the step). `contacts` were measured after the last step's targets: a foot seen loaded
    /// now met the ground on its way to the last step's point, and its stance begins there;
    /// with a `touchdown_lag` it then rises back (at `press_speed`) to where its target was
    /// that long before, where the lagging foot met the ground. A swinging foot lands so when it is loaded past its swing's peak (and was seen unloaded
    /// since lift-off) or past its planned touchdown; past its planned touchdown and unloaded
    /// it searches on down, and at `max_search_depth` is taken as down there (the first value
    /// returned: reported). A stance foot that is unloaded is pressed down at `press_speed`
    /// (to `max_search_depth` below where it landed) until it is loaded again: a foot that
    /// landed short of the ground its neighbours found, or that they lifted off it, takes its
    /// load back. Without a signal at this step a foot lands at its planned touchdown (or
    /// where its search has brought it). The second value: the legs whose stance foothold
    /// moved (pressed or risen), which must be solved again even under a body that stays put.
    fn touchdowns(
        &self,
        legs: &mut [LegMode; MAX_LEGS],
        X_WB: &Pose,
        phase0: f64,
        phase1: f64,
        p: f64,
        contacts: Option<&[bool; MAX_LEGS]>,
    ) -> core::result::Result<(bool, [bool; MAX_LEGS]), Infeasible> {
        let robot = &self.config.robot;
        let l = &self.config.limits;
        let mut bound = false;
        let mut moved = [false; MAX_LEGS];
        let search_step = l.search_speed * self.dt * p;
        for i in 0..robot.n_legs() {
            let loaded = contacts.map(|c| c[i]);
            let (from, p_WF, lift, share, height, aired, depth, grade) = match legs[i] {
                LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade } => {
                    (from, p_WF, lift, share, height, aired, depth, grade)
                }
                LegMode::Stance { p_WF, contact, pressed, rise, .. } => {
                    let here = contact.map_or(p_WF, |c| if self.rolls { c.p_WA } else { p_WF });
                    let press_step = l.press_speed * self.dt * p;
                    if loaded == Some(false) && pressed < l.max_search_depth && press_step > 0.0 {
                        // unloaded in stance: pressed down (it has lost load it had, or has yet
                        // to take it from its neighbours)
                        let dz = press_step.min(l.max_search_depth - pressed);
                        legs[i] = LegMode::Stance {
                            p_WF: here - Vec3::z() * dz,
                            contact: None,
                            centre_step: Vec3::zeros(),
                            pressed: pressed + dz,
                            rise: 0.0,
                        };
                        moved[i] = true;
                    } else if loaded == Some(true) && rise > 0.0 && press_step > 0.0 {
                        // landed: back up to where its contact began
                        let dz = press_step.min(rise);
                        legs[i] = LegMode::Stance {
                            p_WF: here + Vec3::z() * dz,
                            contact: None,
                            centre_step: Vec3::zeros(),
                            pressed,
                            rise: rise - dz,
                        };
                        moved[i] = true;
                    }
                    continue;
                }
            };
            let Some(loaded) = loaded else {
                if phase1 >= lift + share {
                    legs[i] = LegMode::Stance { p_WF: p_WF - Vec3::z() * depth, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
                }
                continue;
            };
            let tau0 = (phase0 - lift) / share;
            let past = phase0 >= lift + share;
            if loaded && (past || (aired && tau0 >= swing_profile::PEAK)) {
                // the stance begins where the contact began: the foot lags its targets by
                // `touchdown_lag`, so where the target was that long before the last step's
                let swing_s = share * self.cycle_time;
                let searched_s = if past { depth / l.search_speed } else { 0.0 };
                let back = l.touchdown_lag;
                let to = if self.corrected && !self.rolls {
                    let plane = self.foot_plane(p_WF.z);
                    let qi = robot.solve_leg(i, X_WB, &p_WF, &plane, self.config.correction).map_err(cause)?;
                    contact_point(robot, i, X_WB, &qi)
                } else {
                    p_WF
                };
                let here = if back <= searched_s {
                    to - Vec3::z() * (depth - back * l.search_speed)
                } else {
                    let tau = if past { 1.0 } else { tau0 } - (back - searched_s) / swing_s;
                    swing_point_landing(&from, &to, height, tau.max(swing_profile::PEAK), LANDING_BAND)
                };
                // the stance begins where the last step put the foot, which then rises there
                // (the foothold whose contact is there: the stateless corrections' offset)
                let last = self.state.contacts[i];
                let rise = (here.z - last.z).max(0.0);
                let p_WF = last + (p_WF - to);
                legs[i] = LegMode::Stance { p_WF, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise };
                continue;
            }
            let aired = aired || !loaded;
            // past its planned touchdown and unloaded: down, at the search speed
            let depth = if past { (depth + search_step).min(l.max_search_depth) } else { depth };
            if depth >= l.max_search_depth {
                bound = true;
                legs[i] = LegMode::Stance { p_WF: p_WF - Vec3::z() * depth, contact: None, centre_step: Vec3::zeros(), pressed: 0.0, rise: 0.0 };
            } else {
                legs[i] = LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade };
            }
        }
        Ok((bound, moved))
    }

    /// Where leg `i`'s foot goes: its nominal place under the heading frame predicted `ahead`
    /// s after `heading`, with each axis of the body velocity going from `twist` to `goal` at
    /// its acceleration limit (jerk neglected: a foothold needs no more), the planar motion
    /// turned by half the heading change (the midpoint rule over the whole interval).
    fn foothold(&self, i: usize, heading: &Heading, twist: &[Follower; 3], goal: &[f64; 3], ahead: f64) -> Vec3 {
        let l = &self.config.limits;
        let mut moved = [0.0; 3];
        for j in 0..3 {
            let a = if j < 2 { l.max_linear_accel } else { l.max_angular_accel };
            let (v0, g) = (twist[j].value, goal[j]);
            let ramp = (g - v0).abs() / a;
            moved[j] = if ahead >= ramp {
                0.5 * (v0 + g) * ramp + g * (ahead - ramp)
            } else {
                v0 * ahead + 0.5 * a * ahead * ahead * (g - v0).signum()
            };
        }
        let (sh, ch) = sin_cos(0.5 * moved[2]);
        let (s, c) = (2.0 * sh * ch, ch * ch - sh * sh);
        let p_HF = &self.config.footholds[i];
        // in H now: the heading frame moved by R(turn / 2) (forward, sideways), turned by turn
        let p = Vec3::new(
            ch * moved[0] - sh * moved[1] + c * p_HF.x - s * p_HF.y,
            sh * moved[0] + ch * moved[1] + s * p_HF.x + c * p_HF.y,
            0.0,
        );
        heading.point_in_world(&p)
    }

    fn commit(&mut self, c: &Candidate, progress: [f64; 3], sway: [f64; 2], clamps: &mut Clamps) {
        if c.deferred {
            clamps.insert(Clamps::MARGIN);
        }
        if c.ground_bound {
            clamps.insert(Clamps::GROUND);
        }
        let n = self.config.robot.n_legs();
        self.heading = c.heading;
        self.twist = c.twist;
        self.posture = c.posture;
        self.R_HB = c.R_HB;
        self.phase = c.phase;
        if c.switched {
            self.gait = c.gait;
            self.cycle_time = c.cycle_time;
            self.pending = None;
        }
        if self.sensing {
            for i in 0..n {
                if let (LegMode::Stance { .. }, LegMode::Swing { from, .. }) = (self.legs[i], c.legs[i]) {
                    self.lifted_from[i] = Some(from);
                }
            }
        }
        self.legs = c.legs;
        self.due = c.due;
        self.waiting = c.deferred || c.waits_for_ground;
        self.ground = c.ground;
        self.levelling.up = c.up;
        self.up_H_done = c.up_H;
        let st = &mut self.state;
        st.X_WB = c.X_WB;
        st.heading = [c.heading.x, c.heading.y, c.heading.angle];
        st.twist = Twist { forward: c.twist[0].value, sideways: c.twist[1].value, turn: c.twist[2].value };
        st.posture = BodyPosture::from_axes([
            c.posture[0].value,
            c.posture[1].value,
            c.posture[2].value,
            c.posture[3].value,
            c.posture[4].value,
            c.posture[5].value,
        ]);
        st.sway = sway;
        st.phase = c.phase - libm::floor(c.phase);
        st.gait = self.gait;
        st.cycle_time = self.cycle_time;
        for i in 0..n {
            st.stance[i] = matches!(c.legs[i], LegMode::Stance { .. });
            st.searching[i] = matches!(c.legs[i], LegMode::Swing { lift, share, .. } if c.phase >= lift + share);
        }
        st.ground_height = c.ground.value;
        st.contacts = c.contacts;
        st.support = c.polygon.hull;
        st.n_support = c.polygon.len;
        st.margin = c.margin;
        st.progress = progress;
        st.q = c.q;
        // the single point the joint targets leave the controller
        st.compensate_sag(&self.config.sag, &self.config.robot, &c.up);
    }
}

impl Follower {
    /// `self` with its rate made that of the move from `previous` (bounded by `rate_max`)
    fn partial_rate(self, previous: Follower, rate_max: f64, dt: f64) -> Follower {
        Follower { value: self.value, rate: ((self.value - previous.value) / dt).clamp(-rate_max, rate_max) }
    }
}

/// The height of a foothold at `p` (W) for a foot whose last contact was `from`: `from`'s
/// height carried along the gradient `grade`.
#[inline]
fn foothold_height(from: &Vec3, grade: &[f64; 2], p: &Vec3) -> f64 {
    from.z + grade[0] * (p.x - from.x) + grade[1] * (p.y - from.y)
}

/// Why a candidate step is infeasible: its clamp flag and the core error behind it.
#[derive(Debug, Clone, Copy)]
struct Infeasible {
    clamp: Clamps,
    error: Error,
}

/// The clamp flag for a leg's error, with the error.
#[cold]
fn cause(error: Error) -> Infeasible {
    let clamp = match error {
        Error::JointLimit { .. } => Clamps::JOINT_LIMIT,
        _ => Clamps::REACH,
    };
    Infeasible { clamp, error }
}

/// Err (`Unreachable`, by how much) when leg `i`'s solved point `p_L` (its root frame) is
/// closer than `clearance` to the coxa axis.
#[inline]
pub(crate) fn coxa_clear(i: usize, p_L: &Vec3, clearance: f64) -> Result<()> {
    let rho2 = p_L.x * p_L.x + p_L.y * p_L.y;
    if rho2 >= clearance * clearance {
        return Ok(());
    }
    Err(Error::Unreachable { leg: i, excess_m: clearance - sqrt(rho2) })
}

/// The contact point of a round foot on flat ground at joint angles `q`: its lowest point.
pub(crate) fn contact_point(robot: &Robot, i: usize, X_WB: &Pose, q: &JointAngles) -> Vec3 {
    let leg = &robot.legs()[i];
    let radius = robot.foot().radius();
    LegPlacement::new(leg, X_WB).to_world(&leg.point_on_tibia(q, leg.tibia_length - radius)) - Vec3::z() * radius
}

fn copy_hull(polygon: &SupportPolygon) -> SupportPolygonCopy {
    SupportPolygonCopy { hull: polygon.hull, len: polygon.len }
}

/// The point nearest `p0` that satisfies every n . p >= c of `lines` (a convex region in the
/// plane), None if there is none or no line: `p0` itself, its projection on one line, or a
/// vertex of two.
fn nearest_feasible(lines: &[([f64; 2], f64)], p0: [f64; 2]) -> Option<[f64; 2]> {
    if lines.is_empty() {
        return None;
    }
    let feasible = |p: [f64; 2]| lines.iter().all(|(nrm, c)| nrm[0] * p[0] + nrm[1] * p[1] >= c - 1e-12);
    if feasible(p0) {
        return Some(p0);
    }
    let mut best: Option<([f64; 2], f64)> = None;
    let mut consider = |p: [f64; 2]| {
        if feasible(p) {
            let d = (p[0] - p0[0]) * (p[0] - p0[0]) + (p[1] - p0[1]) * (p[1] - p0[1]);
            if best.map_or(true, |(_, bd)| d < bd) {
                best = Some((p, d));
            }
        }
    };
    for (nrm, c) in lines {
        let gap = c - (nrm[0] * p0[0] + nrm[1] * p0[1]);
        if gap > 0.0 {
            consider([p0[0] + gap * nrm[0], p0[1] + gap * nrm[1]]);
        }
    }
    for (j, (a, ca)) in lines.iter().enumerate() {
        for (b, cb) in &lines[j + 1..] {
            let det = a[0] * b[1] - a[1] * b[0];
            if det.abs() > 1e-12 {
                consider([(ca * b[1] - cb * a[1]) / det, (a[0] * cb - b[0] * ca) / det]);
            }
        }
    }
    best.map(|(p, _)| p)
}
