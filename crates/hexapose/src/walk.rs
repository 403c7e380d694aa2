//! The offline walk: the online controller (`controller/`) fed a scripted command sequence,
//! stepped at the control rate, its states collected into the walk's arrays (docs/walking.md).
//!
//! There is one implementation of walking, the controller's: its phase clock, foothold rule,
//! swing path, stance corrections, sway and stability margin. What this module adds is the
//! script and the checks:
//! - `WalkSpec` says what is asked: start standing at `start`; from each `VelocityChange` on,
//!   the body velocity it gives (in H); from `duration - ramp` on, rest; a `Posture` change
//!   sampled from its path at every instant; the gait (with its duty), the cycle time and the
//!   step height. `WalkSpec::controller_config` configures the controller to do exactly that:
//!   its acceleration and jerk limits make a change of velocity take `ramp` s (an S-curve, the
//!   acceleration rising and falling linearly: a = 2 dv / ramp, jerk = 4 dv / ramp^2 for the
//!   largest change dv), its height and attitude followers pass the sampled posture through
//!   (the offsets keep the controller's rate and acceleration limits: the sway moves the body
//!   along them, and a jump there would be a jump of every foot in its leg), and its
//!   joint-speed limit and margin are the walk's.
//! - `run` steps the controller from the start until the walk is over and the robot stands,
//!   and refuses the walk at the first instant at which the controller would have clamped
//!   anything (an offline plan must be what was asked): with the error of what failed there
//!   (`Controller::refusal`: a foot out of reach, a joint beyond its limits or its speed, the
//!   margin), or `SpeedLimit` when the velocity is more than the legs allow, as a `StepError`
//!   naming the instant.
//!
//! Frames: W world, H the heading frame (on the ground under the body, z up, x along the
//! body's heading), B body, X_WB = X_WH X_HB. The controller walks in its own world C, whose
//! origin and x axis are the start's heading frame; the walk's arrays are in W.
//!
//! The body path, the stance table and the footholds do not depend on the correction (a step
//! done in full moves the body by the command alone), so one run with `none` is the plan, and a
//! run with each other correction gives its joint angles on the same path (tested).
//!
//! Storage is the caller's: `WalkSpec::sample_capacity` sizes the slices of `WalkOut`, and
//! `run` returns how many samples it wrote. Nothing allocates.

use crate::body::{check_rolling_step, Robot, MAX_LEGS};
use crate::controller::{BodyPosture, Clamps, Command, Controller, ControllerConfig, Twist};
use crate::error::{Error, Result, StepError};
use crate::foot::Correction;
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::math::{atan2, bisect_highest};
use crate::pose::Pose;
use crate::rotation::{rot_z, to_euler, EulerConvention, Vec3};
use crate::support::support_margin;
use crate::trajectory::{PosePath, Profile, SampleTimes};

/// From `time` s on, the commanded velocity is `twist` (reached over the spec's ramp time).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityChange {
    pub time: f64,
    pub twist: Twist,
}

/// A posture change during the walk: X_HB goes from its start value to `goal` along a path of
/// `duration` s beginning at `start_time` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posture {
    /// the body in the heading frame at the end of the change
    pub goal: Pose,
    pub start_time: f64,
    pub duration: f64,
    pub profile: Profile,
    pub rotation: crate::trajectory::RotationInterp,
}

/// Everything a walk is scripted from.
#[derive(Debug, Clone, Copy)]
pub struct WalkSpec<'a> {
    /// the gait and its duty factor
    pub gait: GaitPattern,
    /// s, one gait cycle
    pub cycle_time: f64,
    /// m, how high a swinging foot's reference point rises above the ground
    pub step_height: f64,
    /// Hz, the control rate
    pub rate: f64,
    /// s, the commanded walk, ramps included; the robot then steps until it stands
    pub duration: f64,
    /// velocity changes, in time order, all at or before `duration - ramp`
    pub commands: &'a [VelocityChange],
    /// s, each velocity change (and the stop at the end) takes this long
    pub ramp: f64,
    /// the body at t = 0, standing level
    pub start: Pose,
    /// footholds at t = 0 (n_legs, W, m), on the flat ground z = 0
    pub footholds: &'a [Vec3],
    pub posture: Option<Posture>,
    /// m, the least distance of the COG's ground projection inside the support polygon
    pub min_margin: f64,
    /// rad/s, the fastest any joint may turn (infinite: no limit)
    pub max_joint_speed: f64,
}

/// One stance phase of one leg: on the ground at `p_WF` from `touchdown` to `lift_off` (s).
/// The first phase of each leg starts at 0 (already down), its last ends at infinity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StancePhase {
    pub leg: usize,
    pub touchdown: f64,
    pub lift_off: f64,
    pub p_WF: Vec3,
}

/// The slices `run` fills, each sized by `WalkSpec::sample_capacity` (times n_legs where
/// per leg); `run` returns the number of samples N written.
pub struct WalkOut<'o> {
    /// (N) body poses X_WB
    pub poses: &'o mut [Pose],
    /// (N) the heading frame: x, y (m), heading (rad)
    pub heading_frames: &'o mut [[f64; 3]],
    /// (N * n_legs), step-major: leg on the ground
    pub stance: &'o mut [bool],
    /// (N * n_legs), step-major: each foot's reference point in W (`State::contacts`)
    pub contacts: &'o mut [Vec3],
    /// (N) m: stability margin
    pub margins: &'o mut [f64],
    /// (N * n_legs), step-major, rad: the joint angles, when wanted
    pub joints: Option<&'o mut [JointAngles]>,
}

/// the walk ends at most this many cycles after its commanded duration (or its posture change)
/// with the robot standing; the controller's stop takes one cycle and a swing
const STOP_CYCLES: f64 = 3.0;

/// rad/s standing in for "no joint-speed limit" (the controller's limits are finite)
const UNLIMITED_JOINT_SPEED: f64 = 1e9;

/// a posture follower this fast passes any sampled path through (rates per s, accelerations
/// per s^2): the posture is the path's at every instant
const PASS_THROUGH_RATE: f64 = 1e6;
const PASS_THROUGH_ACCEL: f64 = 1e12;

impl<'a> WalkSpec<'a> {
    /// s: when the last thing commanded ends (the walk, or the posture change if later)
    fn commanded_end(&self) -> f64 {
        match &self.posture {
            Some(p) => self.duration.max(p.start_time + p.duration),
            None => self.duration,
        }
    }

    /// The most samples a walk can take: its commanded end and `STOP_CYCLES` cycles.
    pub fn sample_capacity(&self) -> Result<usize> {
        Ok(SampleTimes::new(self.commanded_end() + STOP_CYCLES * self.cycle_time, self.rate)?.len())
    }

    /// The refusals of a walk that cannot even be scripted.
    pub fn check(&self, robot: &Robot) -> Result<()> {
        let n = robot.n_legs();
        if self.footholds.len() != n {
            return Err(Error::LengthMismatch { what: "footholds", expected: n, got: self.footholds.len() });
        }
        if self.gait.groups().len() != n {
            return Err(Error::LengthMismatch { what: "gait legs", expected: n, got: self.gait.groups().len() });
        }
        let numbers = [self.cycle_time, self.step_height, self.rate, self.duration, self.ramp, self.min_margin];
        if !numbers.iter().all(|x| x.is_finite())
            || self.max_joint_speed.is_nan()
            || !self.start.is_finite()
            || !self.footholds.iter().flatten().all(|x| x.is_finite())
            || !self.commands.iter().all(|c| c.time.is_finite() && c.twist.is_finite())
        {
            return Err(Error::NonFinite { what: "walk" });
        }
        if self.cycle_time <= 0.0 || self.rate <= 0.0 || self.duration < 0.0 || self.step_height < 0.0 || self.ramp <= 0.0 {
            return Err(Error::InvalidWalk {
                what: "cycle time, rate and ramp must be positive, duration and step height not negative",
            });
        }
        if !(self.max_joint_speed > 0.0) {
            return Err(Error::InvalidWalk { what: "the joint speed limit must be > 0" });
        }
        if self.gait.swing_share() * self.cycle_time * self.rate < 2.0 {
            return Err(Error::InvalidWalk { what: "a swing must last at least two control periods" });
        }
        if self.commands.windows(2).any(|w| w[1].time < w[0].time)
            || self.commands.iter().any(|c| c.time < 0.0 || c.time > self.duration - self.ramp + 1e-9)
        {
            return Err(Error::InvalidWalk { what: "velocity changes must be in time order, from 0 to duration - ramp" });
        }
        if self.footholds.iter().any(|f| f.z.abs() > 1e-6) {
            return Err(Error::InvalidWalk { what: "walking plans footholds on the flat ground z = 0" });
        }
        let R = &self.start.rotation;
        if (R[(2, 2)] - 1.0).abs() > 1e-9 || !(self.start.position.z > 0.0) {
            return Err(Error::InvalidWalk {
                what: "a walk starts standing level above the ground (a posture change tilts the body)",
            });
        }
        if let Some(p) = &self.posture {
            if !p.goal.is_finite() || !p.start_time.is_finite() || !(p.duration > 0.0) || p.start_time < 0.0 {
                return Err(Error::InvalidWalk { what: "a posture change needs a finite goal, a start >= 0 and a duration > 0" });
            }
        }
        Ok(())
    }

    /// X_WC: the controller's world in W, the start's heading frame.
    fn controller_world(&self) -> Pose {
        let R = &self.start.rotation;
        let heading = atan2(R[(1, 0)], R[(0, 0)]);
        Pose::new(rot_z(heading), Vec3::new(self.start.position.x, self.start.position.y, 0.0))
    }

    /// The largest change of the linear velocity (either axis) and of the turn rate from one
    /// command to the next, from rest at the start and to rest at the end.
    fn largest_changes(&self) -> (f64, f64) {
        let (mut linear, mut angular) = (0.0f64, 0.0f64);
        let mut previous = Twist::default();
        for next in self.commands.iter().map(|c| c.twist).chain(core::iter::once(Twist::default())) {
            linear = linear.max((next.forward - previous.forward).abs()).max((next.sideways - previous.sideways).abs());
            angular = angular.max((next.turn - previous.turn).abs());
            previous = next;
        }
        (linear, angular)
    }

    /// The controller that walks this spec with `correction` (module doc): the robot standing
    /// at the start's height on the footholds, the spec's gait, cycle, step height and rate;
    /// velocity changes over `ramp` s; the posture passed through; the spec's joint speed and
    /// margin; the speed limits per axis above the commanded velocity (the legs' own limit,
    /// `SPEED`, still holds).
    pub fn controller_config(&self, robot: &Robot, correction: Correction) -> Result<ControllerConfig> {
        self.check(robot)?;
        let n = robot.n_legs();
        let X_WC = self.controller_world();
        let mut feet = [Vec3::zeros(); MAX_LEGS];
        for (f, p_WF) in feet.iter_mut().zip(self.footholds) {
            *f = X_WC.inverse_transform_point(p_WF);
            f.z = 0.0;
        }
        let height = self.start.position.z;
        let mut config = ControllerConfig::new(
            *robot,
            correction,
            self.gait,
            self.rate,
            self.cycle_time,
            self.step_height,
            height,
            &feet[..n],
        )?;
        let l = &mut config.limits;
        let (mut forward, mut sideways, mut turn) = (0.0f64, 0.0f64, 0.0f64);
        for c in self.commands {
            forward = forward.max(c.twist.forward.abs());
            sideways = sideways.max(c.twist.sideways.abs());
            turn = turn.max(c.twist.turn.abs());
        }
        l.max_forward = l.max_forward.max(forward);
        l.max_sideways = l.max_sideways.max(sideways);
        l.max_turn = l.max_turn.max(turn);
        let (linear, angular) = self.largest_changes();
        let r = self.ramp;
        if linear > 0.0 {
            l.max_linear_accel = 2.0 * linear / r;
            l.max_linear_jerk = 4.0 * linear / (r * r);
        }
        if angular > 0.0 {
            l.max_angular_accel = 2.0 * angular / r;
            l.max_angular_jerk = 4.0 * angular / (r * r);
        }
        // height and attitude pass through; the offsets keep the controller's rates, as the
        // sway moves the body along them
        l.max_height_rate = PASS_THROUGH_RATE;
        l.max_attitude_rate = PASS_THROUGH_RATE;
        l.max_height_accel = PASS_THROUGH_ACCEL;
        l.max_attitude_accel = PASS_THROUGH_ACCEL;
        l.max_step_height = l.max_step_height.max(self.step_height);
        l.max_joint_speed = if self.max_joint_speed.is_finite() { self.max_joint_speed } else { UNLIMITED_JOINT_SPEED };
        l.min_margin = self.min_margin;
        Ok(config)
    }

    /// The commanded velocity in force at `t`: the last change at or before it, rest from
    /// `duration - ramp` on (so that the ramp to rest ends at `duration`).
    pub fn velocity_at(&self, t: f64) -> Twist {
        if t >= self.duration - self.ramp - 1e-9 {
            return Twist::default();
        }
        self.commands.iter().take_while(|c| c.time <= t + 1e-9).last().map_or(Twist::default(), |c| c.twist)
    }
}

/// The commanded posture at `t` from the posture path (or the standing posture without one).
fn posture_at(path: &Option<(PosePath, f64)>, standing: &BodyPosture, t: f64) -> BodyPosture {
    let Some((path, start)) = path else { return *standing };
    let X_HB = path.at((t - start).max(0.0));
    let [yaw, pitch, roll] = to_euler(EulerConvention::Ypr, &X_HB.rotation);
    BodyPosture { height: X_HB.position.z, x: X_HB.position.x, y: X_HB.position.y, roll, pitch, yaw }
}

/// Runs the walk with `correction` into `out`; returns the number of samples N, the first at
/// t = 0 (standing), the k-th at k / rate, the last the first instant at which the walk and its
/// posture change are over and the robot stands. Refuses it (module doc) at the first instant
/// the controller would have clamped, or at which a rolling step is longer than the rolling
/// correction's small-step bound.
pub fn run(robot: &Robot, spec: &WalkSpec<'_>, correction: Correction, mut out: WalkOut<'_>) -> core::result::Result<usize, StepError> {
    let at0 = |error: Error| StepError { step: 0, error };
    let config = spec.controller_config(robot, correction).map_err(at0)?;
    let n = robot.n_legs();
    let capacity = spec.sample_capacity().map_err(at0)?;
    let per_step = [out.poses.len(), out.heading_frames.len(), out.margins.len()];
    let per_leg = [out.stance.len(), out.contacts.len(), out.joints.as_deref().map_or(capacity * n, |q| q.len())];
    if per_step.iter().any(|len| *len < capacity) || per_leg.iter().any(|len| *len < capacity * n) {
        return Err(at0(Error::LengthMismatch { what: "walk samples", expected: capacity, got: out.poses.len() }));
    }
    let mut controller = Controller::new(&config).map_err(|error| unstable(&config, error))?;
    let X_HB0 = Pose::new(crate::rotation::Mat3::identity(), Vec3::new(0.0, 0.0, spec.start.position.z));
    let path = match &spec.posture {
        Some(p) => Some((PosePath::new(X_HB0, p.goal, p.duration, p.profile, p.rotation).map_err(at0)?, p.start_time)),
        None => None,
    };
    let X_WC = spec.controller_world();
    let heading0 = atan2(X_WC.rotation[(1, 0)], X_WC.rotation[(0, 0)]);
    let rolls = correction == Correction::Rolling && robot.foot().radius() > 0.0;
    let end = spec.commanded_end();
    let mut command = config.standing_command();
    let mut k = 0;
    loop {
        let t = k as f64 / spec.rate;
        if k > 0 {
            // the step from t_(k-1) to t_k: the velocity in force at its start, the posture
            // the path has at its end
            command.twist = spec.velocity_at((k - 1) as f64 / spec.rate);
            command.posture = posture_at(&path, &config.standing_command().posture, t);
            let clamps = controller.step(&command, None).clamps;
            if !clamps.is_empty() {
                let margin = controller.state().margin;
                return Err(StepError { step: k, error: refusal(&controller, &config, &command, clamps, margin, t) });
            }
        }
        let state = controller.state();
        let X_WB = Pose::new(X_WC.rotation * state.X_WB.rotation, X_WC.transform_point(&state.X_WB.position));
        if rolls && k > 0 {
            check_rolling_step(&out.poses[k - 1], &X_WB).map_err(|error| StepError { step: k, error })?;
        }
        out.poses[k] = X_WB;
        let h = X_WC.transform_point(&Vec3::new(state.heading[0], state.heading[1], 0.0));
        out.heading_frames[k] = [h.x, h.y, heading0 + state.heading[2]];
        out.margins[k] = state.margin;
        for i in 0..n {
            out.stance[k * n + i] = state.stance[i];
            out.contacts[k * n + i] = X_WC.transform_point(&state.contacts[i]);
        }
        if let Some(q) = out.joints.as_deref_mut() {
            q[k * n..(k + 1) * n].copy_from_slice(state.joints());
        }
        k += 1;
        if t >= end - 1e-9 && !state.walking {
            return Ok(k);
        }
        if k >= capacity {
            return Err(StepError {
                step: k - 1,
                error: Error::InvalidWalk { what: "the robot did not come to a stand within three cycles of the walk's end" },
            });
        }
    }
}

/// A controller refused for its gait's margin (`InvalidGait`), as the walk's `Unstable` at the
/// instant the margin fails: standing (step 0), else at the first lift-off of the first swing
/// group whose remaining feet hold the COG less than the minimum margin inside. Other errors
/// at step 0 as they are.
fn unstable(config: &ControllerConfig, error: Error) -> StepError {
    let n = config.robot.n_legs();
    let required_m = config.limits.min_margin;
    let feet = &config.footholds[..n];
    let margin_without = |group: Option<usize>| {
        let mut points = [[0.0f64; 2]; MAX_LEGS];
        let mut m = 0;
        for (_, f) in feet.iter().enumerate().filter(|(i, _)| Some(config.gait.groups()[*i]) != group) {
            points[m] = [f.x, f.y];
            m += 1;
        }
        support_margin(&points[..m], [0.0, 0.0])
    };
    let standing = margin_without(None);
    if matches!(error, Error::InvalidGait { .. } | Error::Unstable { .. }) {
        if standing < required_m {
            return StepError { step: 0, error: Error::Unstable { time_s: 0.0, margin_m: standing, required_m } };
        }
        for g in 0..config.gait.n_groups() {
            let margin_m = margin_without(Some(g));
            if margin_m < required_m {
                let step = libm::round(g as f64 / config.gait.n_groups() as f64 * config.cycle_time * config.rate).max(1.0);
                let time_s = step / config.rate;
                return StepError { step: step as usize, error: Error::Unstable { time_s, margin_m, required_m } };
            }
        }
    }
    StepError { step: 0, error }
}

/// Why the controller clamped a step, as the error the walk is refused with.
fn refusal(controller: &Controller, config: &ControllerConfig, command: &Command, clamps: Clamps, margin: f64, t: f64) -> Error {
    if let Some(error) = controller.refusal() {
        return error;
    }
    if clamps.contains(Clamps::SPEED) {
        // the largest share of the velocity that passes: the legs' share of v is a bound from
        // below (a slower stride passes nearer the coxa axis), so bisect above it
        let v = command.twist;
        let passes = |s: f64| config.speed_share(&Twist { forward: v.forward * s, sideways: v.sideways * s, turn: v.turn * s }) >= 1.0 - 1e-12;
        let share = config.speed_share(&v);
        let lo = if passes(share) { share } else { 0.0 };
        return Error::SpeedLimit { share: bisect_highest(lo, 1.0, 30, passes) };
    }
    if clamps.contains(Clamps::MARGIN) {
        return Error::Unstable { time_s: t, margin_m: margin, required_m: config.limits.min_margin };
    }
    if clamps.contains(Clamps::POSTURE) {
        return Error::InvalidWalk {
            what: "the posture leaves the controller's bounds (height 0.5 to 1.5 times the stance height, \
                   roll, pitch and yaw within 0.5 rad, offsets within the stride)",
        };
    }
    if clamps.contains(Clamps::COMMAND) {
        return Error::NonFinite { what: "walk command" };
    }
    Error::InvalidWalk { what: "the controller could not take the walk's gait, cycle time or step height" }
}

/// The number of stance phases in a stance table of `n_legs` legs (N * n_legs, step-major,
/// every leg down at the start): one per leg and one per touchdown.
pub fn count_stance_phases(n_legs: usize, stance: &[bool]) -> usize {
    let n_steps = stance.len() / n_legs.max(1);
    n_legs + (1..n_steps).map(|k| (0..n_legs).filter(|i| stance[k * n_legs + i] && !stance[(k - 1) * n_legs + i]).count()).sum::<usize>()
}

/// The stance phases of a run (`stance`, `contacts` as `run` wrote them for N samples at
/// `rate`), grouped by leg, each leg's in time order, into `out` (`count_stance_phases` long at
/// least); returns how many. A touchdown is the first instant of a stance, a lift-off the first
/// instant of the swing after it; the foothold is the foot's reference point at its touchdown
/// (the foothold itself with `none` or `rolling`).
pub fn stance_phases(n_legs: usize, rate: f64, stance: &[bool], contacts: &[Vec3], out: &mut [StancePhase]) -> Result<usize> {
    let n_steps = stance.len() / n_legs.max(1);
    let needed = count_stance_phases(n_legs, stance);
    if out.len() < needed || contacts.len() < stance.len() {
        return Err(Error::LengthMismatch { what: "stance phases", expected: needed, got: out.len() });
    }
    let mut m = 0;
    for i in 0..n_legs {
        let mut open = StancePhase { leg: i, touchdown: 0.0, lift_off: f64::INFINITY, p_WF: contacts[i] };
        for k in 1..n_steps {
            let (was, is) = (stance[(k - 1) * n_legs + i], stance[k * n_legs + i]);
            let t = k as f64 / rate;
            if was && !is {
                open.lift_off = t;
                out[m] = open;
                m += 1;
            } else if !was && is {
                open = StancePhase { leg: i, touchdown: t, lift_off: f64::INFINITY, p_WF: contacts[k * n_legs + i] };
            }
        }
        if stance[(n_steps - 1) * n_legs + i] {
            out[m] = open;
            m += 1;
        }
    }
    Ok(m)
}
