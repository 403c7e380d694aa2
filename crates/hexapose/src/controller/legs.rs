//! Every leg's joint angles at a candidate step: a stance foot rolling (`rolling`), placed by
//! a stateless correction or with its tip on its foothold, a swinging foot along its swing
//! path to its (moving) foothold; each checked against its joint limits, the coxa clearance and
//! the joints' speed limit.

use crate::body::{Robot, MAX_LEGS};
use crate::error::{Error, Joint, Result};
use crate::foot::{rolling_start, rolling_step_from, FootContact, LegPlacement};
use crate::gait::GaitPattern;
use crate::leg::JointAngles;
use crate::math::sqrt;
use crate::pose::Pose;
use crate::rotation::Vec3;
use crate::swing::swing_point;

use super::backoff::{cause, Infeasible};
use super::candidate::StepTargets;
use super::footholds::RETARGET_SPEED;
use super::heading::Heading;
use super::types::{Clamps, LegMode};
use super::Controller;

impl Controller {
    /// Every leg's joints with the body at `X_WB` under `heading`, at phase `phase1` of
    /// `gait` and `cycle_time` (`legs`: the candidate's, each stance foot's rolling contact and
    /// each swing's foothold updated; `pressed`: stance feet moved this step, solved again);
    /// `retarget`: a swing's foothold follows the prediction. Into `q` and `contacts` (n_legs:
    /// joint angles, reference points) and `points` (the stance feet's, for the support
    /// polygon); returns how many points. Err: the first leg infeasible.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn solve_legs(
        &self,
        targets: &StepTargets,
        legs: &mut [LegMode; MAX_LEGS],
        pressed: &[bool; MAX_LEGS],
        X_WB: &Pose,
        heading: &Heading,
        phase1: f64,
        gait: &GaitPattern,
        cycle_time: f64,
        retarget: bool,
        q: &mut [JointAngles; MAX_LEGS],
        contacts: &mut [Vec3; MAX_LEGS],
        points: &mut [[f64; 2]; MAX_LEGS],
    ) -> core::result::Result<usize, Infeasible> {
        let dt = self.dt;
        let robot = &self.config.robot;
        let n = robot.n_legs();
        let l = &self.config.limits;
        let still = *X_WB == self.state.X_WB;
        let mut was_down = [false; MAX_LEGS];
        for i in 0..n {
            // (a foot pressed down this step is solved again)
            was_down[i] = matches!(self.legs[i], LegMode::Stance { .. }) && !pressed[i];
        }
        let radius = robot.foot().radius();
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
                    let (qi, p_WA, p_L, next) =
                        self.solve_stance(i, &X_WB, &placement, &p_WF, contact.map(|c| (c, centre_step))).map_err(cause)?;
                    if let Some(next) = next {
                        let centre_step = contact.map_or(Vec3::zeros(), |previous| next.p_WC - previous.p_WC);
                        legs[i] = LegMode::Stance { p_WF, contact: Some(next), centre_step, pressed, rise };
                    }
                    (qi, p_WA, Some(p_L))
                }
                LegMode::Swing { from, p_WF: planned, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face } => {
                    let tau = ((phase1 - lift) / share).clamp(0.0, 1.0);
                    // the foothold follows the prediction as the command changes, at a bounded
                    // speed that vanishes at touchdown (the swing point moves by no more)
                    let ahead = ((lift + share - phase1).max(0.0) + 0.5 * gait.duty()) * cycle_time;
                    let mut wanted = self.short_of_refusal(self.foothold(i, &heading, &targets.twist, &targets.goal, ahead));
                    // (a leg caught on an edge: its foothold beyond it, `caught`)
                    wanted.x += advance[0];
                    wanted.y += advance[1];
                    // (off a step's edge its neighbours stepped off, on the side it was planned
                    // on, `edges`)
                    let mut wanted = self.off_edge_beside(wanted, Some(&planned));
                    if self.sensing {
                        wanted = self.sensed_foothold(&from, &grade, wanted);
                    }
                    let step = wanted - planned;
                    // (a swing back from a refused step goes to where it lifted off)
                    let most = if retarget && !back { RETARGET_SPEED * l.max_forward * (1.0 - tau) * dt } else { 0.0 };
                    let norm = step.norm();
                    let p_WF = if norm > most { planned + step * (most / norm) } else { wanted };
                    legs[i] = LegMode::Swing { from, p_WF, lift, share, height, aired, depth, grade, raised, back, advance, over, face, by_face };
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
                        // where the ground is a guess: the last of the descent slowly (over an
                        // edge its leg caught on, back from a face it met, back from a refused
                        // step: `sensed_swing_point`)
                        self.sensed_swing_point(&from, &to, height, tau, raised, back, over, face, by_face)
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
        Ok(n_points)
    }
}

impl Controller {
    /// Leg `i`'s stance foot on its foothold `p_WF` under the body at `X_WB` (`placement`, the
    /// leg's root there): with `rolling` its contact rolled on from `previous` by its centre's
    /// step (or started on `p_WF`), with a stateless correction that correction's foot, else
    /// the tip on `p_WF`; (joints, contact point, the point solved for in the leg's root frame,
    /// the rolling contact). Err: out of reach.
    fn solve_stance(&self, i: usize, X_WB: &Pose, placement: &LegPlacement, p_WF: &Vec3,
                    previous: Option<(FootContact, Vec3)>) -> Result<(JointAngles, Vec3, Vec3, Option<FootContact>)> {
        let robot = &self.config.robot;
        let leg = &robot.legs()[i];
        let radius = robot.foot().radius();
        if self.rolls {
            let plane = self.foot_plane(p_WF.z);
            let next = match previous {
                None => rolling_start(leg, i, radius, placement, p_WF, &plane),
                Some((previous, centre_step)) => rolling_step_from(
                    leg,
                    i,
                    &robot.foot(),
                    placement,
                    &plane,
                    &previous,
                    &(previous.p_WC + centre_step),
                    &self.convergence,
                ),
            }?;
            Ok((next.q, next.p_WA, placement.to_leg(&next.p_WC), Some(next)))
        } else if self.corrected {
            let qi = robot.solve_leg(i, X_WB, p_WF, &self.foot_plane(p_WF.z), self.config.correction)?;
            Ok((qi, contact_point(robot, i, X_WB, &qi), leg.point_on_tibia(&qi, leg.tibia_length - radius), None))
        } else {
            let p_L = placement.to_leg(p_WF);
            Ok((leg.inverse(i, &p_L, leg.tibia_length)?, *p_WF, p_L, None))
        }
    }

    /// Whether leg `i` can stand with its foot on `p_WF` under the body at `X_WB`, a stance
    /// foot placed anew (`solve_stance` with no contact to roll on from), within its joint
    /// limits and clear of its coxa axis.
    pub(super) fn stance_reachable(&self, i: usize, X_WB: &Pose, p_WF: &Vec3) -> bool {
        let leg = &self.config.robot.legs()[i];
        match self.solve_stance(i, X_WB, &LegPlacement::new(leg, X_WB), p_WF, None) {
            Ok((q, _, p_L, _)) => leg.check_limits(i, &q).is_ok() && coxa_clear(i, &p_L, self.config.limits.min_coxa_clearance).is_ok(),
            Err(_) => false,
        }
    }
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
