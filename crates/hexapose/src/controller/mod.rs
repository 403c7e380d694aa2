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
//!
//! One concern per file: `types` (the command, the state, the clamps), `config` (the
//! configuration and the limits derived from the robot), `shaping` (the command's filters and
//! clamps), `heading` (the heading frame's motion), `phase` (the gait's phase clock and
//! lift-offs), `footholds` (where a foot goes), `sway` (the sway and the support polygon),
//! `legs` (each leg's joints at a candidate step), `touchdown` (touchdown sensing with the
//! contact signal, and a swing that meets a step's face rising), `loads` (the feet's loads in
//! N: checked, each stance foot's share, the hand-over by force), `refusal` (a step the legs
//! cannot take, refused), `levelling` (the levelling
//! law's use in the controller), `candidate` (one
//! candidate step, all of it) and `backoff` (the back-off towards the last feasible state).
//! This file holds the `Controller` itself: its state, its start and its step.

mod backoff;
mod candidate;
mod caught;
mod config;
mod edge_bands;
mod edges;
mod faces;
mod footholds;
mod found;
mod heading;
mod heading_hold;
mod legs;
mod levelling;
mod loads;
mod phase;
mod refusal;
mod shaping;
mod sway;
mod touchdown;
mod types;

pub use config::{ControllerConfig, Limits, DEFAULT_MAX_CYCLE_TIME, DEFAULT_MAX_HEADING_HOLD_RATE, DEFAULT_MAX_JOINT_SPEED, MAX_LANDING_SHARE, MIN_COXA_CLEARANCE};
pub use levelling::{check_attitude, AttitudeRejection, ATTITUDE_MARGIN, ATTITUDE_TOLERANCE};
pub use found::LIFTED_S;
pub use loads::{check_load, LoadRejection, CONTACT_LOAD, LOST_LOAD_WAIT_S};
pub use refusal::{StepRefusal, StepRefusalReason};
pub use touchdown::{LANDING_BAND, SLOW_LANDING_BAND};
use refusal::StepRefusalReason as Reason;
pub use types::{BodyPosture, Clamps, Command, State, Twist};
pub(crate) use legs::{contact_point, coxa_clear};

use crate::body::MAX_LEGS;
use crate::error::{Error, Result};
use crate::foot::{rolling_start, Convergence, Correction, GroundPlane, LegPlacement};
use crate::gait::GaitPattern;
use crate::levelling::{at_bound, LevellingState};
use crate::pose::Pose;
use crate::rotation::{Mat3, Vec3};
use crate::support::SupportPolygon;
use candidate::{Candidate, CandidateLegs, StepTargets};
use heading::Heading;
use shaping::Follower;
use sway::{copy_hull, SwayRegion};
use types::LegMode;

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
    /// rad: the attitude sensor's heading of W (`heading_hold`), from the first step measured
    /// with the contact signal
    heading_offset: Option<f64>,
    /// rad: the turn `heading_hold` has added to the commands so far
    heading_held: f64,
    /// rad s: the heading error's integral while walking (`heading_hold`)
    heading_integral: f64,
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
    /// the last `speed_share` and the (velocity, duty, cycle time, share of a swing going
    /// along) it was for
    speed_share: Option<((Twist, f64, f64, f64), f64)>,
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
    /// steps in a row that did none of their walk (`State::stalled_s`)
    held_steps: u64,
    /// a contact signal has been given: touchdowns from it, per-foot ground heights (false:
    /// the controller is the one of a flat W plane, to the bit)
    sensing: bool,
    /// the ground height under the body, filtered as the posture's height
    ground: Follower,
    /// the slope (dz/dx, dz/dy in W) of the plane fitted to every foot's last contact
    ground_slope: [f64; 2],
    /// each leg's last lift-off point (with the contact signal), for its ground's gradient
    lifted_from: [Option<Vec3>; MAX_LEGS],
    /// each leg's lift-offs since the body stopped (`HOME_STEPS`)
    home_steps: [u8; MAX_LEGS],
    /// the band a step's edge the feet stepped off, or a step's face they climbed, lies in
    /// (with the contact signal), which swings' footholds are kept off (`edges`; a face's
    /// two sides' bands, `edge_bands`)
    edge: edge_bands::EdgeBands,
    /// the feet's loads have been given (`step_loaded`; false: the contact flags alone)
    weighing: bool,
    /// N: the feet's total load at the last step with every foot in stance and loaded, and
    /// the share of it they carry now, filtered (`caught`)
    carried_weight: f64,
    carried_share: f64,
    /// N: each foot's last accepted load, and each stance foot's share of the weight
    loads: [f64; MAX_LEGS],
    shares: [f64; MAX_LEGS],
    /// a foot that landed and has yet to take its hand-over load
    handover: [bool; MAX_LEGS],
    /// how many readings in a row each foot's load has been above its hand-over load
    /// (`Limits::handover_hold`)
    handover_held: [u32; MAX_LEGS],
    /// readings in a row at which each stance foot carried no more than `contact_load`
    /// (`loads::LOST_LOAD_WAIT_S`)
    lost_steps: [u32; MAX_LEGS],
    /// which feet's load readings were accepted at this step: nothing is decided on a held
    /// load (no press or rise, landing, deeper search, hand-over or early lift-off of that
    /// foot; docs/controller.md, "Pressing on late readings")
    load_fresh: [bool; MAX_LEGS],
    /// steps each stance foot has been pressed or risen on its load in a row, and steps it
    /// waits after such a pulse for a reading that can show it before it is judged again
    /// (`touchdown::PRESS_PULSE`, `load_settle_steps`)
    load_pulse: [u32; MAX_LEGS],
    load_settle: [u32; MAX_LEGS],
    /// the step refused (`refusal`): the command's part towards it is refused until the
    /// command walks away from it
    step_refused: Option<StepRefusal>,
    /// a landed foot that found no footing (`refusal::find_no_footing`), refused at this step
    no_footing: Option<(usize, Reason)>,
    /// with the contact signal, the feet's last landings (`found`)
    landings: found::Landings,
    /// with the feet's loads, steps in a row at which no foot carried a load (`found::LIFTED_S`)
    unloaded_steps: u32,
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
            weighing: false,
            loads: [0.0; MAX_LEGS],
            load_shares: [0.0; MAX_LEGS],
            handover: [false; MAX_LEGS],
            lifted: false,
            load_rejected: None,
            loads_rejected: 0,
            heading_error: 0.0,
            step_refused: None,
            stalled_s: 0.0,
            stalled_by: None,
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
            heading_offset: None,
            heading_held: 0.0,
            heading_integral: 0.0,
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
            held_steps: 0,
            sensing: false,
            ground: Follower::default(),
            ground_slope: [0.0; 2],
            lifted_from: [None; MAX_LEGS],
            home_steps: [0; MAX_LEGS],
            edge: edge_bands::EdgeBands::NONE,
            weighing: false,
            carried_weight: 0.0,
            carried_share: 1.0,
            loads: [0.0; MAX_LEGS],
            shares: [0.0; MAX_LEGS],
            handover: [false; MAX_LEGS],
            handover_held: [0; MAX_LEGS],
            lost_steps: [0; MAX_LEGS],
            load_fresh: [false; MAX_LEGS],
            load_pulse: [0; MAX_LEGS],
            load_settle: [0; MAX_LEGS],
            step_refused: None,
            no_footing: None,
            landings: found::Landings::NONE,
            unloaded_steps: 0,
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
        // a step refused: the command's part towards it refused (`refusal`)
        let mut command = self.refuse_towards_step(command);
        let dt = self.dt;
        let l = self.config.limits;
        // with the contact signal: the measured heading held (`heading_hold`: the pressed feet
        // turn the body on its compliant legs, which nothing commanded sees)
        let t = command.twist;
        // (while a walk is commanded or the body still slows down from one: W turns as long as
        // feet are pressed, but a hold alone, its turn, must not keep the robot walking)
        let slowing = self.twist[0].value != 0.0 || self.twist[1].value != 0.0;
        // (and not while a step is refused: the body stands on the ground it has, and a held
        // turn would be a command that lifts its feet)
        let asked = slowing || t.forward != 0.0 || t.sideways != 0.0 || t.turn != 0.0;
        let hold = self.heading_hold(measured_attitude, asked && self.step_refused.is_none());
        if hold != 0.0 {
            command.twist.turn = (command.twist.turn + hold).clamp(-l.max_turn, l.max_turn);
        }
        let angle_before = self.heading.angle;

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
        // with the contact signal and no levelling the body's attitude is held relative to the
        // plane of the feet's contacts: that is the ground the feet stand on, which W drifts
        // from as the feet's recorded heights do (docs/controller.md, "The body on the contacts'
        // plane"); levelling's correction follows that drift through the measured attitude
        if self.config.levelling.enabled || self.sensing {
            let correction = if self.config.levelling.enabled { self.level(&command, measured_attitude) } else { self.ground_tilt_H() };
            // the tilt bound about the contacts' plane, as the correction's (zero without them)
            let anchor = if self.config.levelling.enabled { self.levelling.anchor } else { correction };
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
        self.heading_turned(self.heading.angle - angle_before, hold, command.twist.turn);
        self.steps += 1;
        self.state.time = self.steps as f64 * dt;
        self.state.clamps = clamps;
        // walking, and none of the step's walk done (the body's motion and the phase both held
        // by the back-off, whatever the posture did): a stall while it lasts
        let [body, phase, _] = self.state.progress;
        let stalled = walking && body == 0.0 && phase == 0.0;
        self.held_steps = if stalled { self.held_steps.saturating_add(1) } else { 0 };
        self.state.stalled_s = self.held_steps as f64 * dt;
        self.state.stalled_by = if self.held_steps > 0 { self.refusal } else { None };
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
        self.state.step_refused = self.step_refused;
        &self.state
    }

    fn commit(&mut self, c: &Candidate, legs: &CandidateLegs, progress: [f64; 3], sway: [f64; 2], clamps: &mut Clamps) {
        if c.deferred {
            clamps.insert(Clamps::MARGIN);
        }
        if c.ground_bound {
            clamps.insert(Clamps::GROUND);
        }
        if let Some(r) = c.refused {
            self.step_refused = c.refused;
            self.note_refused_edge(&r);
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
                if let (LegMode::Stance { .. }, LegMode::Swing { from, .. }) = (self.legs[i], legs.modes[i]) {
                    self.lifted_from[i] = Some(from);
                }
                // landed below an edge it lifted off above, or on a step's top from a face it
                // met: the edge or the face seen (`edges`); and the ground it found (`found`)
                if let (LegMode::Swing { back: false, from: met, face, .. }, LegMode::Stance { p_WF, .. }, Some(from)) = (self.legs[i], legs.modes[i], self.lifted_from[i]) {
                    // (a swing that met a step's face rose from where it met it: `from` then)
                    self.note_landing_edge(i, &from, &p_WF, &legs.modes, if face { Some(met) } else { None });
                    self.landings.push(p_WF);
                }
                // landed: it takes its hand-over load before the next lift-off
                let landed = matches!((self.legs[i], legs.modes[i]), (LegMode::Swing { .. }, LegMode::Stance { .. }));
                self.handover[i] = self.weighing && (landed || (self.handover[i] && matches!(legs.modes[i], LegMode::Stance { .. })));
                self.count_load_pulse(i, &legs.modes[i]);
            }
        }
        self.count_home_steps(&legs.modes, c.twist.iter().all(|f| f.value == 0.0));
        self.legs = legs.modes;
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
            st.stance[i] = matches!(legs.modes[i], LegMode::Stance { .. });
            st.searching[i] = matches!(legs.modes[i], LegMode::Swing { lift, share, .. } if c.phase >= lift + share);
        }
        st.ground_height = c.ground.value;
        st.contacts = legs.contacts;
        st.support = c.polygon.hull;
        st.n_support = c.polygon.len;
        st.margin = c.margin;
        st.progress = progress;
        st.q = legs.q;
        // the single point the joint targets leave the controller
        st.compensate_sag(&self.config.sag, &self.config.robot, &c.up);
    }
}
