//! Levelling on the attitude sensor (docs/controller.md, "Levelling"): a PI law, per axis,
//! that turns the error between the commanded attitude with respect to gravity and the
//! measured one into a correction of the body's attitude relative to its footholds, limited
//! in size and rate, with anti-windup (back-calculation at the bounds, clamping while the
//! posture does not follow); and the ground's slope estimated from it.
//!
//! Frames: W the controller's world, attached to the ground under the stance feet (z along
//! the ground's normal: on flat level ground it is also up); G the level frame, same origin,
//! z up against gravity, x the horizontal direction of W's x. The law needs no allocation and
//! no library beyond `libm`.

use crate::error::{Error, Result};
use crate::math::{sqrt, wrap_angle};
use crate::rotation::{from_euler, to_euler, EulerConvention, Mat3, Vec3};

/// The levelling law's settings. `Levelling::default()` is off (the paper's open-loop
/// experiment); `Levelling::on()` the same gains switched on, for driving.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levelling {
    /// the law runs (false: the measured attitude is recorded and nothing else)
    pub enabled: bool,
    /// the heading is levelled too (the measured yaw must then be in the controller's W:
    /// zero along W's x at the start)
    pub heading: bool,
    /// proportional gains, roll, pitch, yaw (rad of correction per rad of error)
    pub kp: [f64; 3],
    /// integral gains, roll, pitch, yaw, 1/s
    pub ki: [f64; 3],
    /// rad, the integrator's bound, each axis
    pub max_integral: f64,
    /// rad, the correction's bound, each axis
    pub max_correction: f64,
    /// rad/s, the correction's rate bound, each axis
    pub max_rate: f64,
}

impl Default for Levelling {
    fn default() -> Self {
        // kp < 1 keeps the loop gain below 1 at high frequency, so a sensor delay cannot make
        // it oscillate; the integral closes the error with a time constant (1 + kp) / ki =
        // 0.375 s (roll, pitch): 10 deg to 0.5 deg in about 1.5 s, the rate limit included
        Levelling {
            enabled: false,
            heading: false,
            kp: [0.5, 0.5, 0.5],
            ki: [4.0, 4.0, 2.0],
            max_integral: 0.3,
            max_correction: 0.3,
            max_rate: 0.3,
        }
    }
}

impl Levelling {
    /// the default settings, switched on (roll and pitch; the heading stays off)
    pub fn on() -> Levelling {
        Levelling { enabled: true, ..Levelling::default() }
    }

    pub(crate) fn check(&self) -> Result<()> {
        let limits = [self.max_integral, self.max_correction, self.max_rate];
        if !self.kp.iter().chain(&self.ki).chain(&limits).all(|x| x.is_finite()) {
            return Err(Error::NonFinite { what: "levelling settings" });
        }
        if self.kp.iter().chain(&self.ki).any(|k| *k < 0.0) {
            return Err(Error::InvalidController { what: "levelling gains kp and ki must not be negative" });
        }
        if !(self.max_integral >= 0.0 && self.max_correction > 0.0 && self.max_rate > 0.0) {
            return Err(Error::InvalidController {
                what: "levelling limits: max_correction and max_rate must be positive, max_integral not negative",
            });
        }
        // beyond 1 rad (57 deg) no leg reaches, and up (two such axes: 73 deg from W's z) must
        // stay above W's plane for the height along it
        if self.max_correction > MAX_CORRECTION {
            return Err(Error::InvalidController { what: "levelling max_correction must be at most 1 rad (0.3 is the default)" });
        }
        Ok(())
    }
}

/// rad, the largest `Levelling::max_correction` accepted
pub const MAX_CORRECTION: f64 = 1.0;

/// What the levelling law did at a step (`State::levelling`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevellingState {
    /// the law runs (`Levelling::enabled`)
    pub enabled: bool,
    /// a measured attitude came with this step; false: the last correction is held
    pub measured: bool,
    /// rad, roll, pitch, yaw: the commanded attitude with respect to gravity less the measured
    /// one, at the last measurement (yaw 0 unless the heading is levelled)
    pub error: [f64; 3],
    /// rad, the integrator, roll, pitch, yaw
    pub integral: [f64; 3],
    /// rad, roll, pitch, yaw added to the commanded attitude (relative to the footholds)
    /// before the posture filter
    pub correction: [f64; 3],
    /// the correction was held at its size or rate bound, or the posture did not follow it
    /// (a posture bound or the step's back-off): the integrator stood still (anti-windup)
    pub limited: [bool; 3],
    /// the estimated up (against gravity) in W, unit: +z on level ground
    pub up: Vec3,
    /// rad, roll, pitch, yaw (0) relative to H of the plane fitted to the feet's last contacts
    /// (with the contact signal; else 0): the ground the feet stand on, as W sees it. The
    /// correction's size bound, the integrator's and `Limits::max_tilt` hold `correction -
    /// anchor` (the body's tilt to that ground, what the legs must reach), not the
    /// correction itself, which also carries W's own drift from level
    pub anchor: [f64; 3],
}

impl LevellingState {
    pub const START: LevellingState = LevellingState {
        enabled: false,
        measured: false,
        error: [0.0; 3],
        integral: [0.0; 3],
        correction: [0.0; 3],
        limited: [false; 3],
        up: Vec3::new(0.0, 0.0, 1.0),
        anchor: [0.0; 3],
    };

    /// rad, roll, pitch, yaw: the correction less the anchor, the body's tilt relative to the
    /// plane of the contacts (the part the legs must reach; on a ramp the body is levelled on,
    /// about the ramp's slope whatever W has drifted to)
    pub fn relative(&self) -> [f64; 3] {
        [self.correction[0] - self.anchor[0], self.correction[1] - self.anchor[1], self.correction[2] - self.anchor[2]]
    }
}

/// Roll, pitch and yaw (rad) of `R` = Rz(yaw) Ry(pitch) Rx(roll).
#[inline]
pub(crate) fn roll_pitch_yaw(r: &Mat3) -> [f64; 3] {
    let [yaw, pitch, roll] = to_euler(EulerConvention::Ypr, r);
    [roll, pitch, yaw]
}

/// One step of the PI law on `error` (rad, roll pitch yaw), the state's integrator and last
/// correction updated in place; the integrator and the correction bounded by `max_integral`
/// and `max_correction` about `state.anchor` (the contacts' plane relative to H; zero without
/// the contact signal, the bounds then about zero to the bit). Anti-windup:
/// - the correction asked for, kp e + I, is held within the size and rate bounds; when a bound
///   holds it, the integrator is set back to what the bounded correction leaves after the
///   proportional part, I = c - kp e (back-calculation, tracking in one step): it never holds
///   more than the correction applied, so it leaves a bound without overshoot;
/// - when the posture did not follow the last correction (`blocked`: a posture bound or the
///   step's back-off), the integrator stands still (clamping), as what was realised is not
///   known here.
pub(crate) fn pi_step(settings: &Levelling, state: &mut LevellingState, error: [f64; 3], blocked: [bool; 3], dt: f64) {
    let axes = if settings.heading { 3 } else { 2 };
    let step = settings.max_rate * dt;
    let bound = settings.max_integral;
    let max = settings.max_correction;
    for j in 0..3 {
        let a = state.anchor[j];
        if j >= axes {
            state.error[j] = 0.0;
            state.limited[j] = false;
            continue;
        }
        let (e, kp) = (error[j], settings.kp[j]);
        let last = state.correction[j];
        let integral = if blocked[j] { state.integral[j] } else { (state.integral[j] + settings.ki[j] * e * dt).clamp(a - bound, a + bound) };
        let wanted = kp * e + integral;
        let c = wanted.clamp(a - max, a + max).clamp(last - step, last + step);
        let held = c != wanted;
        state.integral[j] = if held && !blocked[j] { (c - kp * e).clamp(a - bound, a + bound) } else { integral };
        state.correction[j] = c;
        state.error[j] = e;
        state.limited[j] = held || blocked[j];
    }
}

/// The correction sits at its size bound `max_correction` about the anchor (the contacts'
/// plane) on an axis the law levels (roll, pitch; yaw with `heading`): reported as
/// `Clamps::LEVELLING`. Only the size bound: the rate
/// bound holds the correction for a moment whenever the slope changes, and says nothing about
/// whether the body can be levelled.
#[inline]
pub(crate) fn at_bound(settings: &Levelling, state: &LevellingState) -> bool {
    let axes = if settings.heading { 3 } else { 2 };
    state.relative()[..axes].iter().any(|c| c.abs() >= settings.max_correction)
}

/// The commanded attitude (roll, pitch; yaw `commanded_yaw` in W) less the measured one
/// `R_GB`, rad, the yaw wrapped to (-pi, pi].
#[inline]
pub(crate) fn attitude_error(commanded: [f64; 3], commanded_yaw: f64, R_GB: &Mat3) -> [f64; 3] {
    let m = roll_pitch_yaw(R_GB);
    [commanded[0] - m[0], commanded[1] - m[1], wrap_angle(commanded_yaw - m[2])]
}

/// The up direction in H estimated from the correction: were the body at the commanded
/// attitude with respect to gravity, Ry(pitch) Rx(roll) (yaw does not move up), its attitude
/// in H being R_HB = R(commanded + correction), up in H would be
/// R_HB (Ry(pitch) Rx(roll))^T e_z. Exactly +z while the correction is zero.
pub(crate) fn up_from_correction(commanded: [f64; 3], correction: [f64; 3]) -> Vec3 {
    if correction == [0.0; 3] {
        return Vec3::z();
    }
    let R_HB = from_euler(
        EulerConvention::Ypr,
        [commanded[2] + correction[2], commanded[1] + correction[1], commanded[0] + correction[0]],
    );
    let R_GB = from_euler(EulerConvention::Ypr, [0.0, commanded[1], commanded[0]]);
    let up = R_HB * R_GB.tr_mul(&Vec3::z());
    up / up.norm()
}

/// The rotation R_GW of the level frame G (z = `up`, x the horizontal direction of W's x;
/// W's y when W's x is vertical) in W.
pub(crate) fn level_frame(up: &Vec3) -> Mat3 {
    let axis = if up.x.abs() < 0.9 { Vec3::x() } else { Vec3::y() };
    let x = axis - up * up.dot(&axis);
    let x = x / sqrt(x.dot(&x));
    let y = up.cross(&x);
    // rows: G's axes in W
    Mat3::new(x.x, x.y, x.z, y.x, y.y, y.z, up.x, up.y, up.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps the law on a constant error `e` (pitch) with the anchor `anchor` (pitch) until it settles.
    fn settle(anchor: f64, e: f64) -> LevellingState {
        let settings = Levelling::on();
        let mut state = LevellingState { enabled: true, anchor: [0.0, anchor, 0.0], ..LevellingState::START };
        for _ in 0..2000 {
            pi_step(&settings, &mut state, [0.0, e, 0.0], [false; 3], 0.005);
        }
        state
    }

    #[test]
    fn the_correction_is_bounded_about_the_contacts_plane_so_a_drifted_w_is_not_a_slope_beyond_reach() {
        let max = Levelling::on().max_correction;
        // no anchor (no contact signal): held at the bound, reported
        let flat = settle(0.0, 0.1);
        assert_eq!(flat.correction[1], max);
        assert!(at_bound(&Levelling::on(), &flat));
        // the contacts' plane 0.25 rad from H (W has drifted): the same correction is 0.05 from it,
        // well inside; it goes on to anchor + max and only there is at the bound
        let state = LevellingState { correction: [0.0, max, 0.0], anchor: [0.0, 0.25, 0.0], ..flat };
        assert!(!at_bound(&Levelling::on(), &state));
        let drifted = settle(0.25, 0.1);
        assert!((drifted.correction[1] - (0.25 + max)).abs() < 1e-12, "{:?}", drifted.correction);
        assert!((drifted.relative()[1] - max).abs() < 1e-12);
        assert!(drifted.integral[1] <= 0.25 + Levelling::on().max_integral + 1e-12);
        assert!(at_bound(&Levelling::on(), &drifted));
        // and below the anchor the same: the bound is about it, both ways
        let below = settle(0.25, -0.1);
        assert!((below.correction[1] - (0.25 - max)).abs() < 1e-12, "{:?}", below.correction);
    }
}
