//! The back-off: a candidate step that is not feasible in full is bisected towards the last
//! feasible state along a few schedules of (body motion, phase, posture) shares; why a
//! candidate is infeasible (`Infeasible`, the clamp flag and the core error).

use crate::error::Error;

use super::candidate::{CandidateLegs, StepTargets};
use super::types::Clamps;
use super::Controller;

/// The bisections of a step's back-off.
const BISECTIONS: u32 = 5;

impl Controller {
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
    pub(super) fn back_off(&mut self, targets: &StepTargets, clamps: &mut Clamps, sway: [f64; 2]) -> bool {
        // each candidate is committed where it is made: it is large; its legs (every leg's
        // state, about 1.8 kB) are changed in place in `legs`, whose states are set to the last
        // step's before each
        let mut legs = CandidateLegs::from_last(&self.legs);
        let first = match self.candidate(targets, [1.0; 3], true, &mut legs) {
            Ok(c) => {
                // None, or the margin a lift-off waits for
                self.refusal = c.waits_for;
                self.commit(&c, &legs, [1.0; 3], sway, clamps);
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
            legs.modes = self.legs;
            if let Ok(c) = self.candidate(&held, [1.0; 3], true, &mut legs) {
                self.commit(&c, &legs, [1.0; 3], sway, clamps);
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
            legs.modes = self.legs;
            let Ok(mut best) = self.candidate(targets, schedule(0.0), true, &mut legs) else { continue };
            // the bisection's trials in a second buffer; the best one's legs stay where they were
            // made (the two buffers change roles, not contents)
            let mut spare = CandidateLegs::from_last(&self.legs);
            let (mut best_legs, mut trial_legs) = (&mut legs, &mut spare);
            let (mut lo, mut hi) = (0.0, 1.0);
            for k in 0..BISECTIONS {
                let mid = 0.5 * (lo + hi);
                match self.candidate(targets, schedule(mid), true, trial_legs) {
                    Ok(c) => {
                        lo = mid;
                        best = c;
                        core::mem::swap(&mut best_legs, &mut trial_legs);
                    }
                    Err(_) => hi = mid,
                }
                if k + 1 < BISECTIONS {
                    trial_legs.modes = self.legs;
                }
            }
            self.commit(&best, best_legs, schedule(lo), sway, clamps);
            return true;
        }
        // the swinging feet's footholds move even when nothing else does: without that, the
        // state as it was
        legs.modes = self.legs;
        match self.candidate(targets, [0.0; 3], false, &mut legs) {
            Ok(c) => {
                self.commit(&c, &legs, [0.0; 3], sway, clamps);
                true
            }
            Err(_) => false,
        }
    }
}

/// Why a candidate step is infeasible: its clamp flag and the core error behind it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Infeasible {
    pub(super) clamp: Clamps,
    pub(super) error: Error,
}

/// The clamp flag for a leg's error, with the error.
#[cold]
pub(super) fn cause(error: Error) -> Infeasible {
    let clamp = match error {
        Error::JointLimit { .. } => Clamps::JOINT_LIMIT,
        _ => Clamps::REACH,
    };
    Infeasible { clamp, error }
}
