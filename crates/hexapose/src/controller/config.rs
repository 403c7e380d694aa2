//! The controller's configuration (`ControllerConfig`), everything constant during a run, and
//! its limits (`Limits`) with the defaults derived from the robot's geometry: the speeds the
//! stride and the joints allow (`speed_share`), the reach, the joints' rates at the stance and
//! the coxa clearance.

use crate::body::{Robot, MAX_LEGS};
use crate::error::{Error, Result};
use crate::foot::{Correction, GroundPlane};
use crate::gait::GaitPattern;
use crate::levelling::Levelling;
use crate::math::{bisect_highest, sin_cos, sqrt};
use crate::pose::Pose;
use crate::rotation::{Mat3, Vec3};
use crate::support::SupportPolygon;

use super::types::{BodyPosture, Command, Twist};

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
    /// s: with the feet's loads (`Controller::step_loaded`), how long a foot lags its target
    /// (the servos' tracking lag, about 20 ms for the simulated ones): a foot that lands is
    /// taken as having met the ground where its target was this long before the contact was
    /// seen, and its stance target rises back there at the joints' speed (`landing_rise_speed`)
    /// while it carries more than its hand-over load. Default 0.02 s (the simulated servos'); 0:
    /// its stance stays at the last target (the flags' `touchdown_lag` is not used with loads)
    pub landing_lag: f64,
    /// with the feet's loads (`Controller::step_loaded`), the share of a swing (not risen from a
    /// face it met) that its last `SLOW_LANDING_BAND` takes straight down, slowest at the foothold
    /// (`swing_point_vertical`: band / share per unit of the swing on average, 0.06 m/s at 0.5
    /// in the tripod's 0.5 s swing, 0.028 m/s at the foothold), its move along done before, and
    /// the search's first `SLOW_SEARCH` below it no faster; default 0.5; 0: the landing band of
    /// `swing_point_landing` (`LANDING_BAND`, its speed 0.096 m/s there), the ripple and the
    /// wave as fast as without loads. At most `MAX_LANDING_SHARE`
    pub landing_share: f64,
    /// m/s: with the contact signal, a stance foot that is unloaded is pressed down at this
    /// speed (to `max_search_depth`) until it is loaded, and with a `touchdown_lag` one that
    /// landed rises back at it to where its contact began (0: neither)
    pub press_speed: f64,
    /// N: with the feet's loads (`Controller::step_loaded`), the largest reading taken as a
    /// load (above: refused, the foot's last load held, `State::load_rejected`)
    pub max_foot_load: f64,
    /// with the feet's loads: the share of its static load (its part of the weight the feet
    /// carry, `sag::stance_forces`) a foot that has just landed must carry before the feet
    /// that hand over to it lift off; until then it is pressed down at `press_speed` (0: the
    /// contact flag's 1 N is enough)
    pub handover_share: f64,
    /// s: with the feet's loads, how long a landed foot must carry its hand-over load before
    /// the feet that hand over to it lift off. 0 (the default): one reading above it is enough.
    /// For a robot whose load readings are noisy (a servo's current-based load: a spike on a
    /// swinging foot reads as a touchdown) or that bounce: a landing's first reading can be its
    /// impact and the next nothing (the simulated feet read a few newtons, then 0, at most
    /// landings), and on that one reading the old feet lifted onto a foot that carried nothing.
    /// Given in s, counted in readings (at least one): 0.015 s is two of a 100 Hz loop
    pub handover_hold: f64,
    /// N: with the feet's loads, a foot loaded above this is in contact, and a reading down to
    /// minus this is 0 (below, a pull, refused): the loads' noise. The default, `CONTACT_LOAD`
    /// (1 N), is the simulated contacts'; a load estimated from servos' torques reads a few N
    /// in the air (docs/hardware.md, "The estimate in simulated time")
    pub contact_load: f64,
    /// with the feet's loads: a stance foot below this share of its static load is pressed
    /// down at `press_speed` (to `max_search_depth` in a stance) until it carries it again
    pub press_share: f64,
    /// s: the longest gait cycle (`DEFAULT_MAX_CYCLE_TIME`); a longer commanded one is
    /// brought to it (`Clamps::GAIT`)
    pub max_cycle_time: f64,
    /// s: with the contact signal, the shortest swing: a commanded cycle whose swing is shorter
    /// is lengthened to it, at most to `max_cycle_time` (the controller's own cycle on sensed
    /// ground, no clamp reported; `State::cycle_time` is the one in use). The slow landing
    /// (`LANDING_BAND`) descends its band in a quarter of the swing, and the lift takes the
    /// joints' speed in proportion to 1 / swing: the wave's swing at a 1 s cycle (167 ms)
    /// landed at 0.29 m/s, its foot driven 6-7 mm into the ground by the servos' lag (landings
    /// of 70-140 N, the body bounced off every other foot), and its lift ran into the joints'
    /// speed, the back-off stopping the body at each such swing (docs/controller.md, "The wave
    /// on the contact signal"). 0: the cycle commanded
    pub min_sensed_swing: f64,
    /// rad/s: with the contact signal and a measured attitude, the most turn the heading hold
    /// (`Controller::heading_hold`, docs/controller.md "The heading held") adds to a walk's
    /// command. A heading reading that is wrong turns the robot no faster than this: a
    /// gyro-only sensor's drift (no magnetometer) becomes the walk's own turn up to it. 0: no
    /// hold (the sensor's heading is not trusted), the commanded turn alone
    pub max_heading_hold_rate: f64,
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

/// rad/s, `Limits::max_heading_hold_rate` of `ControllerConfig::new`: twice what the ripple's
/// pressed feet turn W at 0.05 m/s (0.005 rad/s), 0.6 deg/s. A heading reading that is wrong (a
/// sensor that jumps, a magnetometer near iron) turns the robot no faster; and the body's twist
/// on its legs while a 4 cm step is climbed does not steer the climb (0.05 rad/s did: the
/// tripod's pitch after the step 0.58 deg against 0.33, and 0.02 rad/s its roll 0.54)
pub const DEFAULT_MAX_HEADING_HOLD_RATE: f64 = 0.01;

/// m, the least `Limits::min_coxa_clearance` of `ControllerConfig::new`: with 1 mm the rolling
/// contact's iteration next to the coxa axis still failed to converge at 200 Hz and the robot
/// stayed held at the edge of a roll; with 2 mm it came back (docs/controller.md, "The roll
/// that jammed")
pub const MIN_COXA_CLEARANCE: f64 = 0.002;

/// the largest `Limits::landing_share`: the band then begins at the swing's peak share
/// (`swing_profile::PEAK`), from which a contact is a landing; a contact before it is a face met
/// on the way and rises (with 0.7, its band from 0.3 of the swing, the tripod walked up the
/// ramps at a quarter of its speed: not traced)
pub const MAX_LANDING_SHARE: f64 = 0.5;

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
    pub(super) joint_rates: [[[f64; 3]; 3]; MAX_LEGS],
}

impl Limits {
    /// m: the margin by which the feet that stay down must hold the COG for others to lift off:
    /// `min_margin` and half the sway's buffer (the final check, on the contact points
    /// themselves, a rolling contact a little off its foothold, then passes)
    pub(super) fn lift_off_margin(&self) -> f64 {
        self.min_margin + 0.5 * self.sway_buffer
    }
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
                speed_share(&robot, &storage[..n], &joint_rates, max_stride, max_joint_speed, v, &gait, cycle_time, 1.0)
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
            // the simulated servos' lag (the default [servo]'s damping / kp, 4 / 200 s), with the
            // slow vertical landing below: over the terrain table (66 walks, session 15) the
            // 25 ms hand-over is met on 36 cells and three loaded feet on 22 (both off: 0 and 0;
            // the lag alone 14 and 0, the landing alone 26 and 20; 43 and 25 with the ground the
            // feet found, `found`), levelled 64 (66; 66 with `EDGE_GRADE`), the ripple and the
            // wave slower (docs/controller.md, "The slow landing by default")
            landing_lag: 0.02,
            // the last `SLOW_LANDING_BAND` (15 mm) of a swing straight down over half of it (with
            // the lag above)
            landing_share: 0.5,
            // 0.1 mm a step at 200 Hz (0.08 m/s made the feet juggle the load on flat ground)
            press_speed: 0.02,
            // 25 times the weight of a 2 kg robot; landings measured to 105 N
            max_foot_load: 500.0,
            handover_share: 0.5,
            handover_hold: 0.0,
            contact_load: super::loads::CONTACT_LOAD,
            press_share: 0.25,
            max_cycle_time: DEFAULT_MAX_CYCLE_TIME,
            // the tripod's swing at its 1 s cycle, for which the slow landing was measured: the
            // wave's cycle 3 s with the contact signal, the ripple's 1.5 s
            min_sensed_swing: 0.5,
            max_heading_hold_rate: DEFAULT_MAX_HEADING_HOLD_RATE,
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

    pub(super) fn footholds(&self) -> &[Vec3] {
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
        speed_share(&self.robot, feet, rates, l.max_stride, l.max_joint_speed, twist, &self.gait, self.cycle_time, 1.0).min(1.0)
    }

    /// the shortest cycle of `gait` whose swing lasts two control periods
    pub(super) fn min_cycle_time(&self, gait: &GaitPattern) -> f64 {
        2.0 / (self.rate * gait.swing_share())
    }

    /// Errors unless every swing group of `gait` leaves at least three feet down whose nominal
    /// places hold their centroid `min_margin` inside their polygon.
    pub(super) fn check_gait(&self, gait: &GaitPattern) -> Result<()> {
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

    pub(super) fn check(&self) -> Result<()> {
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
            l.max_foot_load, l.landing_lag, l.handover_share, l.press_share, l.min_sensed_swing,
            l.max_heading_hold_rate, l.landing_share, l.handover_hold, l.contact_load,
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
        if !(l.touchdown_lag >= 0.0 && l.press_speed >= 0.0 && l.landing_lag >= 0.0 && l.handover_hold >= 0.0) {
            return Err(Error::InvalidController { what: "the touchdown and landing lags, the hand-over's hold and the press speed must not be negative" });
        }
        if !(l.max_foot_load > 0.0) || !(0.0..=1.0).contains(&l.handover_share) || !(0.0..=1.0).contains(&l.press_share) {
            return Err(Error::InvalidController { what: "the foot load bound must be positive and the hand-over and press shares in [0, 1]" });
        }
        if !(l.contact_load > 0.0 && l.contact_load < l.max_foot_load) {
            return Err(Error::InvalidController { what: "the contact load must be positive and below the foot load bound" });
        }
        if !(0.0..=MAX_LANDING_SHARE).contains(&l.landing_share) {
            return Err(Error::InvalidController { what: "the landing's share of a swing must be in [0, MAX_LANDING_SHARE = 0.5]" });
        }
        if !(l.min_sensed_swing >= 0.0) {
            return Err(Error::InvalidController { what: "the shortest swing with the contact signal must not be negative" });
        }
        if !(l.max_heading_hold_rate >= 0.0) {
            return Err(Error::InvalidController { what: "the heading hold's turn bound must not be negative (0: no hold)" });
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
/// - the joints in swing: the foot covers |v_i| T in `along` (1 - duty) T on a minimum-jerk
///   path, peak speed 1.875 |v_i| / (`along` (1 - duty)) in the world, less v_i relative to the
///   body (`along` the share of the swing its move along takes: 1, or 1 - `landing_share` for
///   the vertical landing, `swing::swing_point_vertical`, which goes along first). Femur and
///   tibia: their rates per horizontal foot velocity at the stance (`joint_rates`) times it;
///   the coxa: the relative speed across the radius over the radius, where the foot's stride
///   passes nearest the coxa axis (there it turns fastest). Each within `JOINT_BUDGET` of
///   `max_joint_speed`. The lift is left out: short swings spend most of the joints' speed on
///   it (a wave at T = 1 s with 3 cm steps, 85 %), and the step's back-off slows them.
#[allow(clippy::too_many_arguments)]
pub(super) fn speed_share(
    robot: &Robot,
    footholds: &[Vec3],
    joint_rates: &[[[f64; 3]; 3]; MAX_LEGS],
    max_stride: f64,
    max_joint_speed: f64,
    v: &Twist,
    gait: &GaitPattern,
    cycle_time: f64,
    along: f64,
) -> f64 {
    let half_stance = 0.5 * gait.duty() * cycle_time;
    let swing_peak = 1.875 / (gait.swing_share() * along) - 1.0;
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
