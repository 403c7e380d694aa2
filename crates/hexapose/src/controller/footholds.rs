//! Where a foot goes: its nominal place under the heading frame predicted for the middle of its
//! next stance, a swing's foothold moving towards the latest prediction, the height a foothold
//! takes from the foot's last contact along its ground's gradient, and when every foot is home.

use crate::body::MAX_LEGS;
use crate::math::{sin_cos, sqrt};
use crate::rotation::Vec3;

use super::found::{FOUND_MARGIN, FOUND_MOST, FOUND_NEAR};
use super::heading::Heading;
use super::shaping::Follower;
use super::touchdown::TOO_DEEP_SHARE;
use super::types::LegMode;
use super::Controller;

/// a swinging foot's foothold moves towards the latest prediction at up to this many times
/// `Limits::max_forward`
pub(super) const RETARGET_SPEED: f64 = 2.0;

/// m: a foot this close to its place is home (and does not step when stopping)
pub(super) const HOME: f64 = 1e-3;

/// Lift-offs a foot makes after the body has stopped before it counts as home wherever it
/// stands: a walk released ends after them, whatever keeps a foot from its place (it then
/// stands a few mm from it). The wave on the 4 cm step (the served loop's late ticks, seed 5)
/// stood 5 mm short of a place that moved with each of its landings (an edge band narrowed by
/// the feet standing, `edges`) and stepped on for good, one lift-off a 3 s cycle. A foot comes
/// home in one step, or two when the first was planned before the body stopped: with 2, the
/// late-tick walks of the ripple and the wave on four grounds (288 walks) end within 4.0 and
/// 7.5 s of their release (without it up to 5.5 s, and two of the wave's never).
pub(super) const HOME_STEPS: u8 = 2;

/// dz per m along a foot's walk: the steepest fall of the line from its last lift-off to this
/// one (`Controller::grade`) that is taken as the ground's slope and carried down to its next
/// foothold; a steeper one crossed a step's edge and the ground beyond is taken as flat, at the
/// lift-off's height (the foot then meets it on time, or searches down slowly). tan 16.7 deg:
/// above the 15 deg ramps walked levelled, below the levelling's 0.3 rad bound. Carried down,
/// the line that stepped off the 4 cm step (0.8: 4 cm over 5 cm) planned the tripod's next
/// foothold 1 cm below the flat ground; the foot met it early in its fast descent, was taken as
/// meeting a step's face (`BUMP_DISTANCE`: 1.4 cm short of its foothold), rose and came down
/// again at 0.4 m/s, and its target ended 8 mm below the ground: the body tilted 0.67 deg
/// when its tripod took the load.
pub(super) const MAX_FALLING_GRADE: f64 = 0.3;

impl Controller {
    /// Where leg `i`'s foot goes: its nominal place under the heading frame predicted `ahead`
    /// s after `heading`, with each axis of the body velocity going from `twist` to `goal` at
    /// its acceleration limit (jerk neglected: a foothold needs no more), the planar motion
    /// turned by half the heading change (the midpoint rule over the whole interval).
    pub(super) fn foothold(&self, i: usize, heading: &Heading, twist: &[Follower; 3], goal: &[f64; 3], ahead: f64) -> Vec3 {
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

    /// The ground's gradient (dz/dx, dz/dy, W) a foot lifting off at `from` carries its
    /// height along to its next foothold: the leg's own, along the line from where it last
    /// lifted off to `from` (the ground it walks on: on a ramp its slope, on flat ground
    /// zero, whatever the other feet stand on; across the line, none; down a step's edge, none:
    /// `walked_grade`); before its second lift-off, the slope of the plane fitted to every
    /// foot's last contact.
    pub(super) fn grade(&self, i: usize, from: &Vec3) -> [f64; 2] {
        match self.lifted_from[i] {
            Some(before) => walked_grade(&before, from),
            None => self.ground_slope,
        }
    }

    /// m: the most a foothold's height is carried up along a foot's gradient
    /// (`foothold_height`): half the search's depth (`TOO_DEEP_SHARE` of `max_search_depth`),
    /// so that a search from a foothold planned that high still reaches as far below the
    /// lift-off's height as a step down the legs may take before it is refused. On ramps up
    /// to 15 deg the tripod's and the ripple's footholds rise less than this (1.3 and 2.0 cm);
    /// the wave's 10.5 cm step on 15 deg, 2.8 cm, meets the ramp 4 mm early, in its landing band.
    pub(super) fn max_graded_rise(&self) -> f64 {
        TOO_DEEP_SHARE * self.config.limits.max_search_depth
    }

    /// Foothold `p` (W) of a swing from `from` with the contact signal: its height carried
    /// from the lift-off along the leg's ground `grade` (`foothold_height`), with the feet's
    /// loads and a `landing_share` no lower than the ground a foot found within `FOUND_NEAR` of
    /// it less `FOUND_MARGIN` (`found`), and on a
    /// step's top whose face a foot climbed at least the lift-off's height plus that rise
    /// (`Controller::on_top`, `edges`).
    pub(super) fn sensed_foothold(&self, from: &Vec3, grade: &[f64; 2], mut p: Vec3) -> Vec3 {
        p.z = foothold_height(from, grade, &p, self.max_graded_rise());
        // (with the feet's loads and the slow landing, whose band the margin is for: raised to
        // the ground found on its side of a step's edge seen, `edges`, less than `FOUND_MOST`
        // above its own plan, no more than `max_graded_rise` above the lift-off: a search from
        // there still reaches as far below it)
        if self.lands_slowly() {
            let own = p.z;
            if let Some(z) = self.landings.height_near(&p, FOUND_NEAR, |q| self.beside_edge(q, &p) && q.z - own < FOUND_MOST) {
                p.z = p.z.max((z - FOUND_MARGIN).min(from.z + self.max_graded_rise()));
            }
        }
        self.on_top(from, p)
    }

    /// true when no foot is in the air and every foot is home (`is_home`)
    pub(super) fn all_home(&self) -> bool {
        self.legs[..self.config.robot.n_legs()].iter().enumerate().all(|(i, mode)| match mode {
            LegMode::Stance { p_WF, .. } => self.is_home(i, p_WF),
            LegMode::Swing { .. } => false,
        })
    }

    /// Each foot's lift-offs since the body stopped (`HOME_STEPS`), counted as a step commits
    /// the legs' `next` modes: one more for a foot that lifts off while the body is `stopped`,
    /// 0 for every foot while it moves.
    pub(super) fn count_home_steps(&mut self, next: &[LegMode; MAX_LEGS], stopped: bool) {
        for i in 0..self.config.robot.n_legs() {
            let lifted = matches!((self.legs[i], next[i]), (LegMode::Stance { .. }, LegMode::Swing { .. }));
            self.home_steps[i] = if stopped { self.home_steps[i].saturating_add(u8::from(lifted)) } else { 0 };
        }
    }

    /// Foot `i` standing at `p_WF` (W) is home: within `HOME` of its place (`place_of`), or
    /// it has made `HOME_STEPS` lift-offs since the body stopped.
    pub(super) fn is_home(&self, i: usize, p_WF: &Vec3) -> bool {
        (self.place_of(i) - p_WF).xy().norm() < HOME || self.home_steps[i] >= HOME_STEPS
    }

    /// Where a step of a standing robot would put foot `i` (W; its x, y count): its nominal
    /// place under the heading frame, short of a refused step and off a step's edge seen, as a
    /// lift-off plans it. A foot there is home: with a nominal place on an edge that a band keeps
    /// feet off, the foot landed beside it at every step and the gait, never home, stepped on
    /// for good after its command stopped (the served robot on a 2 cm step, late ticks).
    pub(super) fn place_of(&self, i: usize) -> Vec3 {
        self.off_edge(self.short_of_refusal(self.heading.point_in_world(&self.config.footholds()[i])))
    }
}

/// The gradient (dz/dx, dz/dy, W) of the ground a foot walked on from its lift-off at `before`
/// to the next at `from`, along the line between them (none across it): zero for a step shorter
/// than 1 cm, which says little about the slope, and for a line that falls more steeply than
/// `MAX_FALLING_GRADE` (it went down a step's edge: the ground beyond is the step's foot).
pub(super) fn walked_grade(before: &Vec3, from: &Vec3) -> [f64; 2] {
    let (dx, dy) = (from.x - before.x, from.y - before.y);
    let d2 = dx * dx + dy * dy;
    if d2 < 1e-4 {
        return [0.0; 2];
    }
    let rise = from.z - before.z;
    if rise < -MAX_FALLING_GRADE * sqrt(d2) {
        return [0.0; 2];
    }
    let k = rise / d2;
    [k * dx, k * dy]
}

/// The height of a foothold at `p` (W) for a foot whose last contact was `from`: `from`'s
/// height carried along the gradient `grade`, rising by at most `max_rise` m
/// (`Controller::max_graded_rise`).
///
/// Why the bound: the gradient is the line from the foot's last lift-off to this one, and a
/// foot whose last swing climbed a step's face has a line as steep as the face over a short
/// step (on the 4 cm step the ripple's middle foot: 3.4 cm up over 3.3 cm, 46 deg), carried
/// along its next 10.8 cm to a foothold 11 cm above the step's top: its search
/// (`max_search_depth`, 4.8 cm) ended 6.3 cm up in the air, where it was taken as down and the
/// body was handed to it. A rise planned too low costs nothing (the foot meets the ground
/// early and lands there); one planned too high must stay within what the search reaches.
#[inline]
pub(super) fn foothold_height(from: &Vec3, grade: &[f64; 2], p: &Vec3, max_rise: f64) -> f64 {
    from.z + (grade[0] * (p.x - from.x) + grade[1] * (p.y - from.y)).min(max_rise)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_down_a_steps_edge_is_no_gradient_but_a_ramps_slope_is_carried_either_way() {
        // the tripod's rear foot walking backwards off the 4 cm step: lifted off on its top, 1 cm
        // short of the edge, and next 4 cm beyond it on the ground below (a fall of 0.8)
        let top = Vec3::new(-0.319, 0.2, 0.04);
        let below = Vec3::new(-0.370, 0.2, 0.0);
        assert_eq!(walked_grade(&top, &below), [0.0; 2]);
        // so its next foothold, 5 cm further on, is planned at the ground's height, not 4 cm under it
        let next = Vec3::new(-0.420, 0.2, 0.0);
        assert_eq!(foothold_height(&below, &walked_grade(&top, &below), &next, 0.024), below.z);
        // down a 15 deg ramp (0.27, below the bound), sideways too: its slope, carried down
        let t15 = libm::tan(15f64.to_radians());
        let (dx, dy) = (-0.03, -0.04);
        let on = Vec3::new(top.x + dx, top.y + dy, top.z - t15 * 0.05);
        let g = walked_grade(&top, &on);
        // (dz/dx, dz/dy: the ground rises back the way it came)
        assert!((g[0] + t15 * dx / 0.05).abs() < 1e-12 && (g[1] + t15 * dy / 0.05).abs() < 1e-12);
        // and just past the bound is a step's edge; up a step as steep, the line still counts
        let steep = Vec3::new(top.x - 0.05, top.y, top.z - (MAX_FALLING_GRADE + 1e-3) * 0.05);
        assert_eq!(walked_grade(&top, &steep), [0.0; 2]);
        let up = walked_grade(&below, &top);
        assert!((up[0] - 0.04 / 0.051).abs() < 1e-12 && up[1] == 0.0);
        // a step shorter than 1 cm: none
        assert_eq!(walked_grade(&top, &Vec3::new(top.x - 0.005, top.y, 0.0)), [0.0; 2]);
    }

    #[test]
    fn a_foothold_is_carried_up_its_gradient_by_at_most_the_bound_and_down_it_unbounded() {
        let from = Vec3::new(0.394, 0.197, 0.0053);
        // the ripple's middle foot after it climbed the 4 cm step: 46 deg over its last step
        let steep = [1.03, 0.0];
        let ahead = Vec3::new(0.502, 0.197, 0.0);
        assert!((foothold_height(&from, &steep, &ahead, 0.024) - (from.z + 0.024)).abs() < 1e-15);
        // a 15 deg ramp over the ripple's 7.5 cm step: 2.0 cm, within the bound, as it was
        let ramp = [libm::tan(15f64.to_radians()), 0.0];
        let step = Vec3::new(from.x + 0.075, from.y, 0.0);
        assert_eq!(foothold_height(&from, &ramp, &step, 0.024), from.z + ramp[0] * (step.x - from.x));
        // down a ramp or a step: not bounded (planned too low, the foot meets the ground early)
        let down = [-1.03, 0.0];
        assert_eq!(foothold_height(&from, &down, &ahead, 0.024), from.z + down[0] * (ahead.x - from.x));
    }
}
