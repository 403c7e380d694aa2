//! The controller's inputs and outputs: the command (`Twist`, `BodyPosture`, `Command`), what
//! was clamped (`Clamps`), each leg's mode (`LegMode`) and the state after a step (`State`).

use crate::body::{Robot, MAX_LEGS};
use crate::foot::{FootContact, GroundPlane};
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::levelling::LevellingState;
use crate::pose::Pose;
use crate::rotation::{Mat3, Vec3};

use crate::error::Error;

use super::levelling::AttitudeRejection;
use super::loads::LoadRejection;
use super::refusal::StepRefusal;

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
    pub(super) fn to_axes(self) -> [f64; 6] {
        [self.x, self.y, self.height, self.roll, self.pitch, self.yaw]
    }

    pub(super) fn from_axes(a: [f64; 6]) -> BodyPosture {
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
    pub(super) fn insert(&mut self, other: Clamps) {
        self.0 |= other.0;
    }

    /// the names of the flags set, in bit order
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        (0..Self::NAMES.len()).filter(move |b| self.0 & (1 << b) != 0).map(|b| Self::NAMES[b])
    }
}

/// Where a swing's foothold lies against a step's face a foot climbed (`edges`), decided at its
/// lift-off (a path switched in the air jumps): with the feet's loads and a `landing_share`,
/// which path it lands on (`Controller::sensed_swing_point`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum ByFace {
    /// no face near: the vertical landing (`swing::swing_point_vertical`)
    Away,
    /// planned on the step's top beyond it, above the ground its gradient expects: up above the
    /// top first, then along, then down the band (`swing::swing_point_climbing`)
    Climbs,
    /// short of it, within `edges::FACE_NEAR`: the default path (`swing::swing_point_landing`),
    /// which is not along its way low down beside the face
    Short,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum LegMode {
    /// on the ground at the foothold `p_WF`; the rolling contact if the correction rolls, and
    /// how far its centre moved in the last step (the next step's first guess moves it as far);
    /// with the contact signal, how far (m) the foot was pressed down since it landed because
    /// it was unloaded, and how far it is still to rise back to where its contact began
    Stance { p_WF: Vec3, contact: Option<FootContact>, centre_step: Vec3, pressed: f64, rise: f64 },
    /// in the air from `from` (the reference point at lift-off) to the foothold `p_WF`; lifted
    /// at phase `lift` (cycles) for `share` of a cycle, `height` m high. With the contact
    /// signal: `aired`, the foot was seen unloaded since lift-off; `depth` (m), how far below
    /// the foothold it has searched for the ground since its planned touchdown; `grade`, the ground's
    /// gradient (dz/dx, dz/dy) its foothold's height is carried along from `from`; with the
    /// feet's loads, `raised`: how many times the swing met ground on its way (a step's face)
    /// and rose from there (`from` is then that point, `lift` the phase it rose at); `back`:
    /// a swing back to where it lifted off from ground it could not step onto (a refused
    /// step, `refusal`): its foothold is not moved with the command, it neither rises nor is
    /// refused again; `advance` (m, W): its foothold this far beyond the walk's (a leg caught
    /// on an edge, `caught`); `over`: it rose from where its leg was caught, straight up before
    /// it goes along (`swing_point_over`); `face`: it rose from a step's face it met before its
    /// peak, back from it as it rises (`faces::face_swing_point`); `by_face`: where its
    /// foothold lay at lift-off against a step's face a foot climbed (`Controller::by_face`):
    /// with a `landing_share` it decides the landing's path (`Controller::sensed_swing_point`)
    Swing { from: Vec3, p_WF: Vec3, lift: f64, share: f64, height: f64, aired: bool, depth: f64, grade: [f64; 2], raised: u8, back: bool, advance: [f64; 2], over: bool, face: bool, by_face: ByFace },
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
    /// the controller has been given the feet's loads (`Controller::step_loaded`): hand-overs
    /// by force and stance feet pressed towards their share
    pub weighing: bool,
    /// (n_legs, N) each foot's load as used at this step (a refused reading: the last
    /// accepted one; 0 before any, and without loads)
    pub loads: [f64; MAX_LEGS],
    /// (n_legs, N) each stance foot's share of the weight the feet carried (0 in the air and
    /// without loads)
    pub load_shares: [f64; MAX_LEGS],
    /// (n_legs) a foot that has landed and has yet to take its hand-over load (the next
    /// lift-off waits for it)
    pub handover: [bool; MAX_LEGS],
    /// with the feet's loads, no foot has carried a load for `LIFTED_S`: the robot is off the
    /// ground (lifted, or fallen onto its body), and the ground its feet found and the step's
    /// edge or face it saw are forgotten (it may be put down anywhere)
    pub lifted: bool,
    /// the first foot whose load reading this step was refused, and why (None: all passed)
    pub load_rejected: Option<(usize, LoadRejection)>,
    /// how many load readings were refused since the start
    pub loads_rejected: u64,
    /// rad: with the contact signal and a measured attitude, the measured heading less the one
    /// the controller holds the body at (offset by the first such reading), which the walk's
    /// turn takes back (`heading_hold`); 0 before
    pub heading_error: f64,
    /// with the contact signal, the step the legs could not take (a swing met ground too high
    /// to step onto, or found none within its search): the walk towards it is refused until
    /// the command walks away from it (None: none, or lifted)
    pub step_refused: Option<StepRefusal>,
    /// s: how long in a row the steps of a walk have done none of it (`walking`, and the
    /// back-off found no share of the body's motion nor of the phase feasible: `progress`'
    /// first two 0; 0: this step walked, or the robot stands). A tick or two at a joint's
    /// speed limit is nothing; longer, the controller cannot go on (a target it cannot reach
    /// at the joints' speed) and would wait for good: a drive's `stalled` stop
    pub stalled_s: f64,
    /// why, while `stalled_s` > 0: the first failure of the step held (a joint's speed, a
    /// leg's reach, ...)
    pub stalled_by: Option<Error>,
    pub(super) n_legs: usize,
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
    pub(super) fn compensate_sag(&mut self, sag: &Option<crate::sag::SagModel>, robot: &Robot, up_W: &Vec3) {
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
