//! The gait's phase clock in a candidate step: the phase advanced by its share of the step
//! (stopped while a lift-off waits), a commanded gait taking effect at a cycle start,
//! touchdowns when a swing's share is done (or sensed: `touchdown`), and the lift-offs due,
//! deferred until the legs that stay down hold the COG with the minimum margin.

use crate::body::MAX_LEGS;
use crate::error::Error;
use crate::gait::GaitPattern;
use crate::pose::Pose;
use crate::rotation::Vec3;
use crate::support::SupportPolygon;

use super::backoff::Infeasible;
use super::candidate::StepTargets;
use super::heading::Heading;
use super::refusal::StepRefusal;
use super::types::{ByFace, LegMode};
use super::Controller;

/// s: with the feet's loads, how long before its lift-off's phase a stance foot that carries no
/// load (at most `CONTACT_LOAD`) lifts off: on a 10 deg ramp the feet that hand over were
/// unloaded 30-55 ms before their lift-off while the landed feet carried the body
pub(super) const EARLY_LIFT: f64 = 0.06;

/// The phase clock's part of a candidate step (`Candidate`'s fields of the same names).
pub(super) struct PhaseStep {
    pub(super) phase: f64,
    pub(super) gait: GaitPattern,
    pub(super) cycle_time: f64,
    pub(super) switched: bool,
    /// a search reached its depth bound (`Clamps::GROUND`)
    pub(super) ground_bound: bool,
    /// the legs whose stance foothold moved (pressed or risen): solved again
    pub(super) pressed: [bool; MAX_LEGS],
    pub(super) due: [f64; MAX_LEGS],
    pub(super) deferred: bool,
    pub(super) waits_for: Option<Error>,
    pub(super) waits_for_ground: bool,
    /// a step refused at this step (`refusal`)
    pub(super) refused: Option<StepRefusal>,
}

impl Controller {
    /// The phase clock, a gait change at a cycle start, lift-offs and touchdowns of the
    /// candidate step with `p` the phase's share of it, the body at `X_WB` under `heading`,
    /// its COG's ground projection `p_cog`, at `time_s`, into `legs` (the candidate's, from the
    /// last step's); Err: a touchdown's foothold out of reach.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn phase_step(
        &self,
        targets: &StepTargets,
        p: f64,
        X_WB: &Pose,
        heading: &Heading,
        p_cog: &Vec3,
        time_s: f64,
        legs: &mut [LegMode; MAX_LEGS],
    ) -> core::result::Result<PhaseStep, Infeasible> {
        let dt = self.dt;
        let n = self.config.robot.n_legs();
        let l = &self.config.limits;
        let phase0 = self.phase;
        // the clock stops while a lift-off waits for the sway (the feet in the air have landed:
        // they land before the next group's phase), so that no later lift-off comes due
        let phase1 = if targets.walking && !self.waiting { phase0 + p * dt / self.cycle_time } else { phase0 };
        let mut gait = self.gait;
        let mut cycle_time = self.cycle_time;
        let mut switched = false;
        let mut ground_bound = false;
        let mut pressed = [false; MAX_LEGS];
        let mut refused = None;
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
            (ground_bound, pressed, refused) = self.touchdowns(legs, X_WB, phase0, phase1, p, targets.walking, targets.contacts.as_ref(), time_s)?;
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
        // a step refused (now, or before and the command still walks towards it): no foot
        // lifts, every foot stays on the ground it has
        let lifts_refused = refused.is_some() || self.lifts_refused(&targets.goal);
        // legs whose lift-off is due: their phase came in [phase0, phase1) (by the old gait
        // before a switch, by the new one from it), or came earlier and was deferred; `due`
        // holds the phase at which it came (infinite: not due)
        let mut due = self.due;
        let mut early = [false; MAX_LEGS];
        let early_ok = self.weighing
            && !switched
            && self.pending.is_none()
            && targets.walking
            && !self.waiting
            && (0..n).all(|i| matches!(legs[i], LegMode::Stance { .. }) && !self.handover[i]);
        for i in 0..n {
            let LegMode::Stance { p_WF: here, .. } = legs[i] else { continue };
            if lifts_refused {
                due[i] = f64::INFINITY;
                continue;
            }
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
            // with the feet's loads, a foot whose lift-off comes within `EARLY_LIFT` and that
            // carries nothing already (the feet that landed took its load) lifts now, landing on
            // time: it would stand unloaded until its phase
            // (only while every other foot is down and loaded: a foot still in the air must
            // land first, and a lift-off that waited would stop the clock it lands by; and only
            // on a reading taken at this step, not a held one)
            if early_ok && !due[i].is_finite() && self.loads[i] <= self.config.limits.contact_load && !self.handover[i] && self.load_fresh[i] {
                if let Some(b) = boundary(&self.gait, phase1, phase1 + EARLY_LIFT / self.cycle_time) {
                    due[i] = b;
                    early[i] = true;
                }
            }
            // stopping: a foot already home stays down
            if due[i].is_finite() && stopping && self.is_home(i, &here) {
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
        // (and, with the feet's loads, while a foot that stays down has yet to take its
        // hand-over load: `handover_pending`)
        let waits_for_ground = first.is_finite()
            && (legs[..n].iter().any(|m| matches!(*m, LegMode::Swing { lift, share, .. } if phase1 >= lift + share))
                || self.handover_pending(legs, &due, first)
                || legs[..n].iter().any(|m| matches!(*m, LegMode::Swing { raised, lift, share, .. } if raised > 0 && lift + share > first)));
        if first.is_finite() && !waits_for_ground {
            let mut points = [[0.0f64; 2]; MAX_LEGS];
            let mut m = 0;
            for i in (0..n).filter(|i| due[*i] != first) {
                if let LegMode::Stance { p_WF, .. } = legs[i] {
                    points[m] = [p_WF.x, p_WF.y];
                    m += 1;
                }
            }
            // (`Limits::lift_off_margin`: the final check below, on the contact points, then passes)
            let staying = SupportPolygon::new(&points[..m]).margin([p_cog.x, p_cog.y]);
            if staying < l.lift_off_margin() && (0..n).all(|i| due[i] != first || early[i]) {
                // an early lift-off that the others cannot hold yet: on time, then
                for i in 0..n {
                    if early[i] {
                        due[i] = f64::INFINITY;
                    }
                }
            } else if staying < l.lift_off_margin() {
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
                    // (short of a refused step, off a step's edge seen: `edges`)
                    let mut p_WF = self.off_edge(self.short_of_refusal(self.foothold(i, &heading, &targets.twist, &targets.goal, ahead)));
                    let from = self.state.contacts[i];
                    let grade = self.grade(i, &from);
                    let mut by_face = ByFace::Away;
                    if self.sensing {
                        p_WF = self.sensed_foothold(&from, &grade, p_WF);
                        by_face = self.by_face(&from, &grade, &p_WF);
                    }
                    // on time: the swing from its phase; late: from now, landing on time (the
                    // clock stopped while it waited: it is late by one step at most)
                    // (early, `EARLY_LIFT`: from now, landing on time too)
                    let (lift, share) = if first > phase1 || first < phase0 { (phase1, first + share - phase1) } else { (first, share) };
                    legs[i] = LegMode::Swing { from, p_WF, lift, share, height: targets.step_height, aired: false, depth: 0.0, grade, raised: 0, back: false, advance: [0.0; 2], over: false, face: false, by_face };
                    due[i] = f64::INFINITY;
                }
            }
        }
        if lifts_refused && refused.is_none() {
            // standing refused: a foot left on the refused edge steps off it
            self.step_off_refused_edge(legs, X_WB, p_cog, phase1, targets.step_height);
        }
        Ok(PhaseStep { phase: phase1, gait, cycle_time, switched, ground_bound, pressed, due, deferred, waits_for, waits_for_ground, refused })
    }
}
