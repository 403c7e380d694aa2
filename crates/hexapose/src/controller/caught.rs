//! A leg caught on an edge, with the feet's loads (`Controller::step_loaded`): a foot that
//! searches below its foothold while the feet together carry much less than the body's
//! weight has its leg (the shin, which the foot loads do not see) resting on an edge just
//! ahead of the foothold: it rises clear of it and lands beyond it (`touchdowns`).
//!
//! Why: on the 4 cm step a front foot whose foothold falls within a centimetre of the step's
//! face meets the face's edge with its shin on the way down (the shin leans forward from the
//! foot to the knee). Measured on the wave (perfect sensor, 3 s cycle): its front foot at
//! 1.955 s, 0.9 cm above its foothold 0.6 cm short of the face, the body pushed 5 mm back and
//! the feet's total load down from 27.9 N to 7-17 N (0.26-0.63 of it for 1.3 s, filtered
//! below 0.75 from 2.045 s); the foot searched its whole depth in the air and the step was
//! refused (`too_deep`) at 3.27 s. On the walks of the terrain table that climb and walk,
//! the filtered share never went below 0.75.

use super::Controller;

/// the share of the weight below which the feet, filtered over `CARRIED_FILTER`, carry too
/// little for the body to stand on them alone: something else carries it
pub(super) const CAUGHT_SHARE: f64 = 0.75;

/// s: the first-order filter on the share the feet carry (a landing's bounce takes load off
/// every foot for 5-20 ms, which is not a leg caught)
pub(super) const CARRIED_FILTER: f64 = 0.1;

/// m: how much further along its step a caught leg's foothold goes: the foot's diameter
/// (2 cm) and a margin, beyond the edge it met short of
pub(super) const CAUGHT_ADVANCE: f64 = 0.025;

impl Controller {
    /// At each step given loads, after they are accepted: the weight (the feet's total load
    /// when every foot is in stance and loaded, filtered over `CARRIED_FILTER` from its first
    /// such reading) and the filtered share of it the feet carry.
    ///
    /// The weight filtered, not the last such reading: one reading taken in a landing's jolt
    /// (the served robot's late ticks on its 10 deg ramp read its feet after a catch-up burst
    /// of physics: 62 N on two feet, twice its 28 N) held the weight at twice the truth until
    /// every foot stood again, so that every searching swing after it was a leg caught,
    /// landed 7.5 cm beyond its place and stepped back again, and a walk let go never ended.
    pub(super) fn update_carried(&mut self) {
        let n = self.config.robot.n_legs();
        let total: f64 = self.loads[..n].iter().sum();
        if self.state.stance[..n].iter().all(|s| *s) && self.loads[..n].iter().all(|f| *f > self.config.limits.contact_load) {
            self.carried_weight = filtered_weight(self.carried_weight, total, self.dt);
        }
        if self.carried_weight > 0.0 {
            let k = (self.dt / CARRIED_FILTER).min(1.0);
            self.carried_share += (total / self.carried_weight - self.carried_share) * k;
        }
    }

    /// Whether the feet carry less than `CAUGHT_SHARE` of the weight (filtered; false before
    /// the weight is known).
    pub(super) fn leg_caught(&self) -> bool {
        self.carried_weight > 0.0 && self.carried_share < CAUGHT_SHARE
    }
}

/// The weight after a reading `total` (N) of every foot loaded, from `weight` (0: none yet, the
/// reading taken as it is), `dt` s after the last: first-order over `CARRIED_FILTER`.
fn filtered_weight(weight: f64, total: f64, dt: f64) -> f64 {
    if weight > 0.0 {
        weight + (total - weight) * (dt / CARRIED_FILTER).min(1.0)
    } else {
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weight_takes_its_first_reading_and_a_landings_jolt_moves_it_by_a_few_percent() {
        let dt = 0.005;
        // the served ramp robot: 28 N standing, one reading of 62 N in a catch-up burst
        let w = filtered_weight(0.0, 28.0, dt);
        assert_eq!(w, 28.0);
        let jolted = filtered_weight(w, 62.0, dt);
        assert!(jolted < 28.0 * 1.07, "{jolted}");
        // the share a searching swing then sees (the feet carrying their 28 N) stays above
        // CAUGHT_SHARE: no leg caught (the last reading alone made it 0.45)
        assert!(28.0 / jolted > CAUGHT_SHARE && 28.0 / 62.0 < CAUGHT_SHARE);
        // a weight that really changes (a load put on the robot) is followed within a second
        let mut w = 28.0;
        for _ in 0..200 {
            w = filtered_weight(w, 40.0, dt);
        }
        assert!((w - 40.0).abs() < 1e-3, "{w}");
    }
}
