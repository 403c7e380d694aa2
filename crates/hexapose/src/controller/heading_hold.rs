//! The heading held on the measured attitude while walking with the feet's contact signal
//! (`Controller::heading_hold`): the turn that brings the body's measured heading back to the
//! one the controller holds it at.
//!
//! Why: with the contact signal the stance feet are pressed and raised in stance (an unloaded
//! foot pressed down until it carries load, docs/controller.md "Touchdown sensing"). Measured
//! in simulation (`benches/stance_slip.py`): the feet do not slide (the turn the feet's slip
//! alone makes is 0.01 of the ripple's 2 deg in 0.47 m) but W itself turns in the world, at the
//! ticks when several feet are pressed with the body on two or three loaded ones: the legs'
//! compliance lets the body twist on the rolling feet, and the feet that land next lock the
//! twist in. Nothing the controller commands turns, so nothing it computes from its own feet
//! sees it; the attitude sensor does. Without the contact signal (no press) this is off and the
//! controller is as before, to the bit.

use crate::math::atan2;
use crate::rotation::Mat3;

use super::Controller;

/// 1/s: the heading error's proportional gain into the commanded turn (with
/// `HEADING_HOLD_INTEGRAL`: a critically damped hold, 1 s; the body's elastic twist on its
/// feet, 0.02 deg, asks for a turn of 0.0007 rad/s; 4 and 4 measured worse, +0.51 deg/m
/// on flat ground against +0.19)
pub(super) const HEADING_HOLD_GAIN: f64 = 2.0;

/// 1/s^2: the integral gain. The pressed feet turn W steadily (the ripple 0.29 deg/s at
/// 0.05 m/s): a proportional hold alone lags it by that rate over its gain (0.3 deg/m at
/// 1/s, measured); the integral takes that rate up
pub(super) const HEADING_HOLD_INTEGRAL: f64 = 1.0;

/// rad: the heading (yaw of the body's x axis projected on the level plane) of a rotation
#[inline]
fn heading_of(R: &Mat3) -> f64 {
    atan2(R[(1, 0)], R[(0, 0)])
}

/// `a` wrapped into (-pi, pi]
#[inline]
fn wrapped(a: f64) -> f64 {
    let two_pi = 2.0 * core::f64::consts::PI;
    a - two_pi * libm::round(a / two_pi)
}

impl Controller {
    /// The turn (rad/s) to add to the commanded one this step: with the contact signal, a
    /// measured attitude (accepted) and a walk commanded (a twist not zero), -(`HEADING_HOLD_GAIN` e +
    /// `HEADING_HOLD_INTEGRAL` times e's integral over the walk) for the heading error e, within `Limits::max_heading_hold_rate`; 0 otherwise (and always with that bound 0) (standing still the error is
    /// kept, not acted on). The error is the measured heading less the body's heading in W at
    /// the last step (less the sensor's heading of W, taken at the first step measured with
    /// the signal): W's turn in the world, which a turn in W does not change; plus the turn
    /// this hold has added so far (`heading_held`, rad), so that it is the body's heading less
    /// the one commanded and goes to zero as the hold turns the body back.
    pub(super) fn heading_hold(&mut self, measured_attitude: Option<&Mat3>, walking_commanded: bool) -> f64 {
        if !self.sensing {
            return 0.0;
        }
        let Some(R_GB) = measured_attitude else { return 0.0 };
        let measured = heading_of(R_GB);
        let held = heading_of(&self.state.X_WB.rotation);
        let offset = *self.heading_offset.get_or_insert(wrapped(measured - held));
        // W's own turn in the sensor's frame, plus what this hold has turned the body in W to
        // take it back: the body's heading less the commanded one
        let error = wrapped(measured - offset - held) + self.heading_held;
        self.state.heading_error = error;
        let max_rate = self.config.limits.max_heading_hold_rate;
        if !walking_commanded || max_rate == 0.0 {
            return 0.0;
        }
        // (the integral bounded to what the turn may be: no wind-up past it)
        let bound = max_rate / HEADING_HOLD_INTEGRAL;
        self.heading_integral = (self.heading_integral + error * self.dt).clamp(-bound, bound);
        (-HEADING_HOLD_GAIN * error - HEADING_HOLD_INTEGRAL * self.heading_integral).clamp(-max_rate, max_rate)
    }

    /// After the step: the heading turned `turned` rad in W, on a commanded turn `total` rad/s of
    /// which `hold` was the hold's: the hold's share of what was turned (not of what was
    /// commanded: a lift-off that waits slows the body, and its turn, below the command) into
    /// `heading_held`.
    pub(super) fn heading_turned(&mut self, turned: f64, hold: f64, total: f64) {
        if hold != 0.0 && total != 0.0 {
            self.heading_held += turned * (hold / total);
        }
    }
}
