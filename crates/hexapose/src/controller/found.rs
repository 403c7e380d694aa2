//! The ground the feet have found: the feet's last landings (W), and a foothold's height raised
//! to the ground a foot found near it (`Controller::sensed_foothold`). Walking, a middle foot
//! steps near where the front foot of its side stepped a few strides before, and a rear foot
//! near where the middle one did: the ground there is known to within the landing's own error,
//! where a foot's own gradient (the line from its last lift-off to this one) knows only the
//! ground it walked on. At a ramp's bend that gradient is the flat's, and the foot meets the
//! ramp above its foothold, above the slow landing's band, in the swing's fast descent.
//!
//! Why: on the 15 deg ramps up, with the slow landing, the feet behind the front ones met the
//! ramp early, at the swing's speed (the tripod's middle foot read 29 N at once, the body lifted
//! off the feet beside it): a stance foot carried nothing for 55 ms (the tripod), 100-120 ms (the
//! ripple). With the footholds raised to the ground found near them: 15-25 ms on every gait's
//! 15 deg ramp up (docs/controller.md, "The ground the feet found").

use crate::body::MAX_LEGS;
use crate::rotation::Vec3;

use super::Controller;

/// s: with the feet's loads, no foot carrying a load this long means the robot is off the
/// ground: lifted, or fallen onto its body. A walking robot's feet all read nothing only in a
/// landing's jolt (5-40 ms on the simulated robot's hardest, a 4 cm step's edge met)
pub const LIFTED_S: f64 = 0.25;

/// how many of the feet's last landings are kept: ten a foot on a hexapod, so that a rear
/// foot's foothold finds the landings of the front foot of its side (the feet 25 cm apart along
/// the body, four of the tripod's 6 cm strides); 24 (four a foot) found none of them
pub(super) const LANDINGS: usize = 60;

/// m: a landing this near a foothold (horizontally) says the ground's height there (2 cm
/// found too few: the feet's strides do not repeat each other's footholds to the centimetre)
pub(super) const FOUND_NEAR: f64 = 0.03;

/// m: a foothold is raised to this much below the ground found near it: ground met a little
/// above the foothold is met in the slowest part of the landing's band
pub(super) const FOUND_MARGIN: f64 = 0.003;

/// m: ground found this much or more above a foot's own plan is not taken (a step's top: its
/// face and edge are the `faces` and `edges` logic's). Up the 4 cm step the wave's middle foot,
/// its foothold below the top beside the face, was planned 2.4 cm higher (`max_graded_rise`)
/// from a landing on the top, landed on the edge's corner and carried nothing for 0.82 s; a
/// 15 deg ramp's bend raises the ripple's footholds by up to about 2 cm
pub(super) const FOUND_MOST: f64 = 0.03;

/// The feet's last `LANDINGS` landings (W), the oldest replaced first.
#[derive(Clone, Copy, Debug)]
pub(super) struct Landings {
    points: [Vec3; LANDINGS],
    count: usize,
}

impl Landings {
    /// none yet
    pub(super) const NONE: Landings = Landings { points: [Vec3::new(0.0, 0.0, 0.0); LANDINGS], count: 0 };

    /// how many are kept
    pub(super) fn len(&self) -> usize {
        self.count.min(LANDINGS)
    }

    /// A foot landed at `p` (W).
    pub(super) fn push(&mut self, p: Vec3) {
        self.points[self.count % LANDINGS] = p;
        self.count = self.count.wrapping_add(1);
    }

    /// The height of the landing nearest to `p` horizontally of those `counts`, if one is within
    /// `within` m (a landing that is not a number never is: no foothold is raised to NaN).
    pub(super) fn height_near(&self, p: &Vec3, within: f64, counts: impl Fn(&Vec3) -> bool) -> Option<f64> {
        let mut best = (within, None);
        for q in &self.points[..self.count.min(LANDINGS)] {
            let d = (q - p).xy().norm();
            if d < best.0 && q.z.is_finite() && counts(q) {
                best = (d, Some(q.z));
            }
        }
        best.1
    }
}

impl Controller {
    /// With the feet's loads, at each step once they are accepted: a robot off the ground
    /// (`LIFTED_S`) forgets the ground its feet found, the edge band it saw and where each
    /// foot last lifted off. Put down elsewhere, a foothold raised to a landing of the old
    /// ground, kept off an old edge, or carried along a gradient from an old lift-off
    /// (`grade`), would be planned for ground that is not there (raised: met late and
    /// searched for; kept off: a stride shortened or lengthened for nothing).
    pub(super) fn forget_when_lifted(&mut self) {
        let n = self.config.robot.n_legs();
        let contact = self.config.limits.contact_load;
        let unloaded = self.loads[..n].iter().all(|f| *f <= contact);
        self.unloaded_steps = if unloaded { self.unloaded_steps.saturating_add(1) } else { 0 };
        if self.lifted() {
            self.landings = Landings::NONE;
            self.edge = super::edge_bands::EdgeBands::NONE;
            self.lifted_from = [None; MAX_LEGS];
        }
    }

    /// no foot has carried a load for `LIFTED_S`
    pub(super) fn lifted(&self) -> bool {
        f64::from(self.unloaded_steps) * self.dt >= LIFTED_S * (1.0 - 1e-9)
    }

    /// how many landings the ground found holds (for tests and the state's readers)
    pub fn landings_known(&self) -> usize {
        self.landings.len()
    }

    /// how many feet's last lift-off points are known, which their next footholds' gradients
    /// are drawn from (`grade`; for tests and the state's readers)
    pub fn lift_offs_known(&self) -> usize {
        self.lifted_from[..self.config.robot.n_legs()].iter().filter(|p| p.is_some()).count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_landing_within_reach_gives_the_height_and_the_oldest_is_forgotten_first() {
        let mut found = Landings::NONE;
        assert_eq!(found.height_near(&Vec3::zeros(), 1.0, |_| true), None);
        found.push(Vec3::new(0.10, 0.0, 0.02));
        found.push(Vec3::new(0.13, 0.0, 0.05));
        // the nearer of two, horizontally (the foothold's own height says nothing)
        assert_eq!(found.height_near(&Vec3::new(0.11, 0.0, -1.0), FOUND_NEAR, |_| true), Some(0.02));
        assert_eq!(found.height_near(&Vec3::new(0.125, 0.0, 0.0), FOUND_NEAR, |_| true), Some(0.05));
        // none within reach
        assert_eq!(found.height_near(&Vec3::new(0.10, 0.05, 0.0), FOUND_NEAR, |_| true), None);
        // a landing that is not a number: never the nearest (its x, y or its height)
        found.push(Vec3::new(0.12, 0.0, f64::NAN));
        found.push(Vec3::new(f64::NAN, 0.0, 0.03));
        assert_eq!(found.height_near(&Vec3::new(0.12, 0.0, 0.0), FOUND_NEAR, |_| true), Some(0.05));
        // the nearest of those that count (one across a step's edge does not)
        assert_eq!(found.height_near(&Vec3::new(0.125, 0.0, 0.0), FOUND_NEAR, |q| q.x < 0.12), Some(0.02));
        // a full ring forgets the oldest: with LANDINGS + 1 taken the first is gone, the second kept
        for k in 0..LANDINGS - 3 {
            found.push(Vec3::new(1.0 + k as f64, 0.0, 0.0));
        }
        assert_eq!(found.height_near(&Vec3::new(0.10, 0.0, 0.0), 0.005, |_| true), None);
        assert_eq!(found.height_near(&Vec3::new(0.13, 0.0, 0.0), 0.005, |_| true), Some(0.05));
    }
}
