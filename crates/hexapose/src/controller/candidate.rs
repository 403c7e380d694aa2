//! One candidate step, all of it (`Candidate`), from the filtered targets (`StepTargets`) and
//! the shares of (body motion, phase, posture) done: the body placed in W, the phase clock and
//! lift-offs (`phase`), every leg's joints (`legs`), the stability margin. It is committed
//! only if feasible (`backoff`). Its legs' states (about 1.8 kB), joints and reference points
//! are changed in a buffer the back-off holds (`CandidateLegs`) rather than returned with it:
//! the legs' states are copied once from the last step's and once more when committed
//! (returned, they were copied a third time).

use crate::body::MAX_LEGS;
use crate::error::Error;
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::pose::Pose;
use crate::rotation::{from_euler, EulerConvention, Mat3, Vec3};
use crate::support::SupportPolygon;

use super::backoff::Infeasible;
use super::heading::Heading;
use super::phase::PhaseStep;
use super::refusal::StepRefusal;
use super::shaping::Follower;
use super::sway::{copy_hull, SupportPolygonCopy};
use super::types::{Clamps, LegMode, Twist};
use super::Controller;

/// A candidate next step, all of it but its legs (`CandidateLegs`); committed only if
/// feasible.
#[derive(Clone, Copy)]
pub(super) struct Candidate {
    pub(super) heading: Heading,
    pub(super) twist: [Follower; 3],
    pub(super) posture: [Follower; 6],
    pub(super) R_HB: Mat3,
    pub(super) X_WB: Pose,
    pub(super) phase: f64,
    pub(super) gait: GaitPattern,
    pub(super) cycle_time: f64,
    pub(super) switched: bool,
    pub(super) polygon: SupportPolygonCopy,
    pub(super) margin: f64,
    /// the phase at which each leg's lift-off came due, while it waits (infinite: not due)
    pub(super) due: [f64; MAX_LEGS],
    pub(super) deferred: bool,
    /// the margin the deferred lift-off waits for (`Controller::refusal`)
    pub(super) waits_for: Option<Error>,
    /// the estimated up in W and in H the body was placed by
    pub(super) up: Vec3,
    pub(super) up_H: Vec3,
    /// the ground height under the body (the contact signal's per-foot heights)
    pub(super) ground: Follower,
    /// a lift-off due waits for a foot searching for the ground
    pub(super) waits_for_ground: bool,
    /// a search reached its depth bound (`Clamps::GROUND`)
    pub(super) ground_bound: bool,
    /// a step refused at this step (`refusal`)
    pub(super) refused: Option<StepRefusal>,
}

/// The legs of a candidate step, changed in place by `Controller::candidate`: each leg's state
/// (the last step's on entry), joint angles and reference point in W (n_legs written by each
/// feasible candidate; the rest stay zero).
#[derive(Clone, Copy)]
pub(super) struct CandidateLegs {
    pub(super) modes: [LegMode; MAX_LEGS],
    pub(super) q: [JointAngles; MAX_LEGS],
    pub(super) contacts: [Vec3; MAX_LEGS],
}

impl CandidateLegs {
    /// The legs of the last step (`modes`), before a candidate
    #[inline]
    pub(super) fn from_last(modes: &[LegMode; MAX_LEGS]) -> CandidateLegs {
        CandidateLegs { modes: *modes, q: [[0.0; 3]; MAX_LEGS], contacts: [Vec3::zeros(); MAX_LEGS] }
    }
}

/// The filtered targets of one step, before any back-off.
#[derive(Clone, Copy)]
pub(super) struct StepTargets {
    pub(super) twist: [Follower; 3],
    pub(super) posture: [Follower; 6],
    /// the commanded twist (clamped) the filter goes to: forward, sideways, turn
    pub(super) goal: [f64; 3],
    pub(super) walking: bool,
    pub(super) step_height: f64,
    /// the ground height under the body through its filter (with the contact signal)
    pub(super) ground: Follower,
    /// this step's contact signal (n_legs: foot loaded), None: none given
    pub(super) contacts: Option<[bool; MAX_LEGS]>,
    /// with levelling, the estimated up in H the body is placed by at a full step: the law's
    /// (`Controller::up_H`), or short of it when it ran ahead of the last placed one
    /// (`up_step`)
    pub(super) up_H: Vec3,
}

impl Controller {
    /// The step with `progress` = (body, phase, posture) shares done, its legs in `legs`, whose
    /// states are the last step's (`self.legs`) on entry; Err: why it is not feasible (`legs`
    /// then holds a part of the step: set its states to the last step's again before the next).
    pub(super) fn candidate(
        &self,
        targets: &StepTargets,
        progress: [f64; 3],
        retarget: bool,
        legs: &mut CandidateLegs,
    ) -> core::result::Result<Candidate, Infeasible> {
        let [b, p, s] = progress;
        let dt = self.dt;
        let l = &self.config.limits;
        let time_s = (self.steps + 1) as f64 * dt;

        // the body: planar motion with b of the filtered velocity, the posture s of its change
        let mut twist = targets.twist;
        if b < 1.0 {
            for (j, t) in twist.iter_mut().enumerate() {
                let rate_max = if j < 2 { l.max_linear_accel } else { l.max_angular_accel };
                *t = Follower { value: t.value * b, ..*t }.partial_rate(self.twist[j], rate_max, dt);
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
        let (p_WB, p_cog, up, up_H) = if self.sensing || self.config.levelling.enabled {
            // the estimated up in H, moved with the posture's share (level without levelling)
            let u = if self.config.levelling.enabled { self.up_H_toward(targets.up_H, s) } else { Vec3::z() };
            let up = heading.vector_in_world(&u);
            // the body above the ground under it (`ground` is W's z = 0 without the contact
            // signal), the COG projected onto that ground along up
            let p_WB = heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, ground.value)) + up * posture[2].value;
            (p_WB, p_WB - up * ((p_WB.z - ground.value) / up.z), up, u)
        } else {
            let p_WB = heading.point_in_world(&Vec3::new(posture[0].value, posture[1].value, posture[2].value));
            (p_WB, p_WB, Vec3::z(), Vec3::z())
        };
        let X_WB = Pose::new(heading.rotation() * R_HB, p_WB);

        // the phase clock, a gait change at a cycle start, lift-offs and touchdowns
        let PhaseStep { phase: phase1, gait, cycle_time, switched, ground_bound, pressed, due, deferred, waits_for, waits_for_ground, refused } =
            self.phase_step(targets, p, &X_WB, &heading, &p_cog, time_s, &mut legs.modes)?;

        // every leg's joint angles
        let mut points = [[0.0f64; 2]; MAX_LEGS];
        let CandidateLegs { modes, q, contacts } = legs;
        let n_points =
            self.solve_legs(targets, modes, &pressed, &X_WB, &heading, phase1, &gait, cycle_time, retarget, q, contacts, &mut points)?;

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
            refused,
        })
    }
}

impl Controller {
    /// The estimated up in H a share `s` of the way from where the last step left it
    /// (`up_H_done`) to `target`: the posture's share of the step, so the tilt moves with it.
    #[inline]
    fn up_H_toward(&self, target: Vec3, s: f64) -> Vec3 {
        if s >= 1.0 {
            target
        } else if s <= 0.0 {
            self.up_H_done
        } else {
            (self.up_H_done + (target - self.up_H_done) * s).normalize()
        }
    }
}
