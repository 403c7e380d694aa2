//! A step the legs cannot take, refused (issue 17): with the contact signal, a swinging foot
//! that meets ground it cannot step onto (a step's face higher than `max_step_height` above
//! where it lifted off, or no ground within `max_search_depth` below its foothold and half
//! that below its lift-off), or a landed foot pressed that deep without taking its load, stops
//! the walk. The foot swings back to where it lifted off (the ground it had), no foot lifts
//! while the command still walks that way, no foothold is planned beyond where it was put
//! back, and the command's part towards the step is refused (`StepRefusal` in
//! `State::step_refused`) until the command walks away from it. What must never happen is what
//! a robot before a kerb too high does without it: the body walking on over a foot that has no
//! ground.

use crate::body::MAX_LEGS;
use crate::pose::Pose;
use crate::rotation::Vec3;
use crate::support::SupportPolygon;

use super::types::{ByFace, Command, LegMode};
use super::Controller;

/// m/s: a commanded velocity left this small once its part towards a refused step is taken
/// out is none (no foot lifts for it), and a command walks away from the step (lifting the
/// refusal) only with a part against it larger than this: the refused direction is the
/// foot's swing, a fraction of a degree off the walk's (0.2 deg off the ripple's walk back off
/// the 7 cm step), which would leave a creep of um/s along the step, and which a walk along
/// it crosses by a fraction of a mm/s
pub(super) const REFUSED_SPEED: f64 = 1e-3;

/// Why a step was refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepRefusalReason {
    /// the swing met ground (a step's face) it could not rise over: the swing's peak would
    /// have been `height_m` above where the foot lifted off, above `max_step_height`
    /// (`limit_m`)
    TooHigh { height_m: f64, limit_m: f64 },
    /// the foot found no ground within `max_search_depth` (`limit_m`) below its foothold
    /// (`depth_m` below where it lifted off)
    TooDeep { depth_m: f64, limit_m: f64 },
    /// the foot landed and was pressed `max_search_depth` (`pressed_m`) carrying `load_n`,
    /// short of its hand-over load `needed_n`: not ground it can stand on (a step's face it
    /// rose along and stopped against)
    NoFooting { load_n: f64, needed_n: f64, pressed_m: f64 },
}

/// A step refused: which leg met what, when, and the walking direction refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRefusal {
    /// the leg whose swing met the ground it could not step onto
    pub leg: usize,
    pub reason: StepRefusalReason,
    /// s, the controller's time of the step that refused it
    pub time_s: f64,
    /// W, m: where the foot met that ground (or where its search ended)
    pub at_W: Vec3,
    /// W: the horizontal unit direction refused (the foot's swing towards its foothold)
    pub direction_W: [f64; 2],
    /// W, m: where the foot was put back (`RETREAT` back from where it lifted off)
    pub back_to_W: Vec3,
}

impl StepRefusalReason {
    /// every `name()`
    pub const NAMES: [&'static str; 3] = ["too_high", "too_deep", "no_footing"];

    pub fn name(&self) -> &'static str {
        match self {
            StepRefusalReason::TooHigh { .. } => Self::NAMES[0],
            StepRefusalReason::TooDeep { .. } => Self::NAMES[1],
            StepRefusalReason::NoFooting { .. } => Self::NAMES[2],
        }
    }
}

/// m: a foot swung back from a refused step lands this far back from where it lifted off
/// (against the refused direction)
pub(super) const RETREAT: f64 = 0.02;

/// m: a stance foot this much or more short of where `Controller::off_edge` would keep it
/// from a refused step's edge steps there (`step_off_refused_edge`)
pub(super) const OFF_EDGE_STEP: f64 = 0.002;

impl Controller {
    /// With the feet's loads, before the hand-overs are released: the first landed foot that
    /// was pressed its whole `max_search_depth` without taking its hand-over load
    /// (`no_footing`, refused at this step's touchdowns).
    pub(super) fn find_no_footing(&mut self) {
        let l = &self.config.limits;
        self.no_footing = None;
        for i in 0..self.config.robot.n_legs() {
            if let (true, LegMode::Stance { pressed, .. }) = (self.handover[i], self.legs[i]) {
                let needed = l.contact_load.max(l.handover_share * self.shares[i]);
                if pressed >= l.max_search_depth && self.loads[i] <= needed {
                    self.no_footing = Some((i, StepRefusalReason::NoFooting { load_n: self.loads[i], needed_n: needed, pressed_m: pressed }));
                    return;
                }
            }
        }
    }

    /// The command with its part towards a refused step taken out (its turn and its part
    /// along or away from the step kept); a command walking away from the step (backing off,
    /// or turned away) lifts the refusal.
    pub(super) fn refuse_towards_step(&mut self, command: Command) -> Command {
        let Some(r) = self.step_refused else { return command };
        // the refused direction in H
        let [dx, dy] = r.direction_W;
        let h = &self.heading;
        let d = [h.cos * dx + h.sin * dy, -h.sin * dx + h.cos * dy];
        let v = command.twist;
        let towards = v.forward * d[0] + v.sideways * d[1];
        // away from the step by more than `REFUSED_SPEED`: a walk along the step is not, though
        // the refused direction is a little off the walk's. Why: the ripple refused backwards off the 7 cm step and then walked
        // sideways along it at 0.03 m/s, 0.1 mm/s of it away from the step, lifted the
        // refusal, and its rear foot's next foothold, no longer kept short of it, was planned
        // 5.6 cm past the edge: it searched, and was refused again
        if towards < -REFUSED_SPEED {
            self.step_refused = None;
            return command;
        }
        let towards = towards.max(0.0);
        let mut c = command;
        c.twist.forward -= towards * d[0];
        c.twist.sideways -= towards * d[1];
        if libm::hypot(c.twist.forward, c.twist.sideways) < REFUSED_SPEED {
            c.twist.forward = 0.0;
            c.twist.sideways = 0.0;
        }
        c
    }

    /// A foothold `p` kept short of a refused step: no further along the refused direction
    /// than where the refused foot was put back (walking along a kerb, the front feet's
    /// nominal places under a body that stopped before it are on it, or in its face).
    pub(super) fn short_of_refusal(&self, mut p: Vec3) -> Vec3 {
        if let Some(r) = self.step_refused {
            let [dx, dy] = r.direction_W;
            let beyond = (p.x - r.back_to_W.x) * dx + (p.y - r.back_to_W.y) * dy;
            if beyond > 0.0 {
                p.x -= beyond * dx;
                p.y -= beyond * dy;
            }
        }
        p
    }

    /// With a step down refused (`TooDeep`), the command asking for nothing else and every
    /// foot down and past its hand-over: the first stance foot (in `legs`) that stands on the
    /// edge the refused foot searched past, or within a foot's radius and `EDGE_MARGIN` of it
    /// (`off_edge`, kept on the side where the refused foot was put back), swings there
    /// (`swing_point_back`: up, along, down; by its own time, the clock stopped) if the other
    /// feet hold the COG `p_cog` with the lift-off margin and its leg reaches there under the
    /// body at `X_WB`; at phase `now`, `height` high. Why:
    /// walking backwards off the 7 cm step, the ripple's leg 1 landed on the edge's corner
    /// before any foot had found the edge (its contact at x -0.350, the edge); standing there
    /// through the refusal it carried 1.3-1.9 N, and a walk a few mm different had it pressed
    /// over the corner, 0 N with taps of 4-5 N (docs/controller.md, "A step the legs cannot
    /// take").
    pub(super) fn step_off_refused_edge(&self, legs: &mut [LegMode; MAX_LEGS], X_WB: &Pose, p_cog: &Vec3, now: f64, height: f64) {
        let Some(r) = self.step_refused else { return };
        let n = self.config.robot.n_legs();
        if !matches!(r.reason, StepRefusalReason::TooDeep { .. }) || (0..n).any(|i| self.handover[i] || !matches!(legs[i], LegMode::Stance { .. })) {
            return;
        }
        for (i, &here) in self.state.contacts[..n].iter().enumerate() {
            let off = self.off_edge_beside(here, Some(&r.back_to_W));
            if (off - here).xy().norm() < OFF_EDGE_STEP {
                continue;
            }
            let mut points = [[0.0f64; 2]; MAX_LEGS];
            let mut m = 0;
            for j in (0..n).filter(|j| *j != i) {
                points[m] = [self.state.contacts[j].x, self.state.contacts[j].y];
                m += 1;
            }
            if SupportPolygon::new(&points[..m]).margin([p_cog.x, p_cog.y]) < self.config.limits.lift_off_margin() {
                continue;
            }
            // at the top's height where the refused foot was put back, or its own if higher
            // (a foot on the corner stands lower, slid a few mm down it: put down there, the
            // swing's fast descent met the top and struck it, at up to 112 N, and tipped the
            // wave 1.9 deg over the edge with the hardware-like sensor)
            let to = Vec3::new(off.x, off.y, here.z.max(r.back_to_W.z));
            // (a place its leg cannot stand at is no step: the step would be backed off, and
            // the robot stand stalled)
            if !self.stance_reachable(i, X_WB, &to) {
                continue;
            }
            // (from a foot below its place, slid down the corner and pressed there 5 cm below
            // the top: its swing's peak a step's height above where it stood went along
            // through the top's edge; `back_swing` peaks a step's height above the place)
            legs[i] = self.back_swing(&here, &to, now, height, self.ground_slope);
            return;
        }
    }

    /// Whether lift-offs wait: a step is refused and the command (towards it taken out) asks
    /// for no motion, so every foot stays on the ground it has.
    pub(super) fn lifts_refused(&self, goal: &[f64; 3]) -> bool {
        self.step_refused.is_some() && goal.iter().all(|g| *g == 0.0)
    }

    /// Leg `i`'s swing that met ground it cannot step onto at `point` (this step's point),
    /// at phase `now`, swinging towards `towards`: refused, and a swing back from there to
    /// where it lifted off (`lifted`, `RETREAT` back from the step), `height` above the line
    /// between them (and as far again as `point` is below `lifted`), over `RAISE_SHARE` of a
    /// swing; it cannot be refused again (`back`).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn swing_back(
        &self,
        i: usize,
        point: &Vec3,
        lifted: &Vec3,
        towards: &Vec3,
        now: f64,
        height: f64,
        grade: [f64; 2],
        reason: StepRefusalReason,
        time_s: f64,
    ) -> (LegMode, StepRefusal) {
        let along = (towards - lifted).xy();
        let norm = along.norm();
        let direction_W = if norm > 1e-9 {
            [along.x / norm, along.y / norm]
        } else {
            // a foothold straight above its lift-off: the body's heading
            [self.heading.cos, self.heading.sin]
        };
        // where it lifted off, `RETREAT` back from the step (a foot lifts off at the edge of
        // ground it walks off: on the paper hexapod walking off a 7 cm step, right on it, and
        // the foot put back there slid off), as high; and from below it (a search that found
        // nothing) as high above it as the swing was above the ground, straight up, along at
        // that height and straight down (`swing_point_back`), so that the foot is over the
        // edge before it moves back over it
        let mut to = *lifted;
        to.x -= RETREAT * direction_W[0];
        to.y -= RETREAT * direction_W[1];
        let mode = self.back_swing(point, &to, now, height, grade);
        (mode, StepRefusal { leg: i, reason, time_s, at_W: *point, direction_W, back_to_W: to })
    }

    /// A swing back from `from` to `to` (W) at phase `now`, on `swing_point_back`, over
    /// `RAISE_SHARE` of a swing by its own time: its peak `height` above the higher of the two
    /// (as much higher as `from` is below `to`), so that a foot below an edge is over it
    /// before it goes back over it; it cannot rise, be refused or retarget (`back`).
    fn back_swing(&self, from: &Vec3, to: &Vec3, now: f64, height: f64, grade: [f64; 2]) -> LegMode {
        let share = super::touchdown::RAISE_SHARE * self.gait.swing_share();
        let height = height + (to.z - from.z).max(0.0);
        LegMode::Swing { from: *from, p_WF: *to, lift: now, share, height, aired: false, depth: 0.0, grade, raised: 0, back: true, advance: [0.0; 2], over: false, face: false, by_face: ByFace::Away }
    }
}
