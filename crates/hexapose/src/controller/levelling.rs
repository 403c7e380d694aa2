//! The levelling law's use in the controller (the law itself: `crate::levelling`): the measured
//! attitude checked (`check_attitude`), the law stepped on it, the estimated up a step places
//! the body by, the tilt bound's anchor on the contacts' plane and the ground-plane estimate.

use crate::body::MAX_LEGS;
use crate::foot::GroundPlane;
use crate::levelling::{attitude_error, level_frame, pi_step, up_from_correction};
use crate::math::sqrt;
use crate::rotation::{Mat3, Vec3};

use super::heading::sin_cos_small;
use super::types::Command;
use super::Controller;

/// The largest entry of |R^T R - I| of a measured attitude that is taken as a rotation. A
/// matrix built in f64 from a sensor's Euler angles is orthonormal to 1e-15, one from an f32
/// quaternion to 1e-7, one from a 14-bit fixed-point quaternion (normalised or not) to 1e-4;
/// what the slack admits moves an attitude by about this many rad (0.06 deg), below any
/// attitude sensor's accuracy. A matrix scaled by 0.05 % or more, a mirror or garbage is not.
pub const ATTITUDE_TOLERANCE: f64 = 1e-3;

/// rad (20 deg): how far beyond the commanded tilt plus the levelling's bound (the slope it
/// corrects) a measured attitude may be and still be taken as one the robot can be at while
/// standing on its feet: the sensor's error under the body's accelerations, a slope steeper
/// than the levelling corrects. Beyond it (upside down, on its side) the reading is held.
pub const ATTITUDE_MARGIN: f64 = 0.35;

/// Why a measured attitude was not acted on (`State::attitude_rejected`): the step ran as if
/// none had come (levelling holds its correction and integrator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeRejection {
    /// an entry is NaN or infinite
    NotFinite,
    /// not orthonormal: the largest entry of |R^T R - I| (above `ATTITUDE_TOLERANCE`)
    NotRotation { deviation: f64 },
    /// orthonormal but a reflection: det R (about -1)
    Mirror { det: f64 },
    /// a rotation whose body z axis is `tilt_rad` from up, beyond `bound_rad`: the commanded
    /// tilt (in H) + the levelling's `max_correction` + `ATTITUDE_MARGIN`
    Implausible { tilt_rad: f64, bound_rad: f64 },
}

impl AttitudeRejection {
    /// every `name()`
    pub const NAMES: [&'static str; 4] = ["not_finite", "not_rotation", "mirror", "implausible"];

    pub fn name(&self) -> &'static str {
        match self {
            AttitudeRejection::NotFinite => Self::NAMES[0],
            AttitudeRejection::NotRotation { .. } => Self::NAMES[1],
            AttitudeRejection::Mirror { .. } => Self::NAMES[2],
            AttitudeRejection::Implausible { .. } => Self::NAMES[3],
        }
    }
}

/// `R_GB` as a measured attitude: Ok when it is a rotation (`ATTITUDE_TOLERANCE`) whose body z
/// axis is within `bound_rad` of up (G's z).
pub fn check_attitude(R_GB: &Mat3, bound_rad: f64) -> core::result::Result<(), AttitudeRejection> {
    if !R_GB.iter().all(|x| x.is_finite()) {
        return Err(AttitudeRejection::NotFinite);
    }
    let gram = R_GB.tr_mul(R_GB) - Mat3::identity();
    let deviation = gram.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(deviation <= ATTITUDE_TOLERANCE) {
        return Err(AttitudeRejection::NotRotation { deviation });
    }
    let det = R_GB.determinant();
    if !(det > 0.0) {
        return Err(AttitudeRejection::Mirror { det });
    }
    // the body's z axis in G is R_GB's third column: its angle from G's z
    let tilt_rad = libm::acos(R_GB[(2, 2)].clamp(-1.0, 1.0));
    if !(tilt_rad <= bound_rad) {
        return Err(AttitudeRejection::Implausible { tilt_rad, bound_rad });
    }
    Ok(())
}

impl Controller {
    /// The measured attitude if it passes `check_attitude` (the bound: the tilt in H the body
    /// was last put at, plus the levelling's `max_correction` and `ATTITUDE_MARGIN`), else None
    /// with the reason and the count in the state.
    pub(super) fn accepted_attitude<'a>(&mut self, measured_attitude: Option<&'a Mat3>) -> Option<&'a Mat3> {
        self.state.attitude_rejected = None;
        let R_GB = measured_attitude?;
        let commanded_tilt = libm::acos(self.R_HB[(2, 2)].clamp(-1.0, 1.0));
        let bound = commanded_tilt + self.config.levelling.max_correction + ATTITUDE_MARGIN;
        match check_attitude(R_GB, bound) {
            Ok(()) => Some(R_GB),
            Err(why) => {
                self.state.attitude_rejected = Some(why);
                self.state.attitudes_rejected += 1;
                None
            }
        }
    }

    /// The levelling law's step (docs/controller.md, "Levelling"): with a measured attitude
    /// R_WB (W level: z up against gravity), the PI law on the commanded attitude less the
    /// measured one; without, the last correction held. Updates the estimated up; returns the
    /// correction (rad, roll pitch yaw) to add to the commanded attitude.
    pub(super) fn level(&mut self, command: &Command, measured_attitude: Option<&Mat3>) -> [f64; 3] {
        let settings = self.config.levelling;
        let commanded = [command.posture.roll, command.posture.pitch, command.posture.yaw];
        // the correction's roll and pitch are a tilt fixed to the ground: as the heading frame
        // turns by d, seen from it they turn by -d (the integrator with them), so that turning
        // on a slope needs no error to follow the slope round (0.8 deg without, at max_turn)
        let turn = self.heading.angle - self.level_heading;
        self.level_heading = self.heading.angle;
        let lv = &mut self.levelling;
        if turn != 0.0 && (lv.correction[..2] != [0.0; 2] || lv.integral[..2] != [0.0; 2]) {
            let (s, c) = sin_cos_small(turn);
            let rotate = |v: &mut [f64; 3]| {
                let (x, y) = (v[0], v[1]);
                v[0] = c * x + s * y;
                v[1] = -s * x + c * y;
            };
            rotate(&mut lv.correction);
            rotate(&mut lv.integral);
        }
        // the anchor: the plane of the feet's last contacts relative to H (last step's fit;
        // zero without the contact signal): the bounds hold the correction about it, so that W's
        // drift from level, which the correction follows, never reads as a slope beyond reach
        self.levelling.anchor = if self.sensing { self.ground_tilt_H() } else { [0.0; 3] };
        self.levelling.measured = false;
        if let Some(R_GB) = measured_attitude {
            if R_GB.iter().all(|x| x.is_finite()) {
                let error = attitude_error(commanded, self.heading.angle + command.posture.yaw, R_GB);
                pi_step(&settings, &mut self.levelling, error, self.level_blocked, self.dt);
                self.levelling.measured = true;
            }
        }
        self.up_H = up_from_correction(commanded, self.levelling.correction);
        self.levelling.correction
    }

    /// Roll and pitch (rad, yaw 0) relative to H of the plane fitted to every foot's last
    /// contact (`ground_slope`, dz/dx and dz/dy in W): the attitude in H of a body lying on it,
    /// roll atan(dz/dy_H), pitch -atan(dz/dx_H) (Ry(pitch) takes x towards -z).
    pub(super) fn ground_tilt_H(&self) -> [f64; 3] {
        let [gx, gy] = self.ground_slope;
        let (s, c) = (self.heading.sin, self.heading.cos);
        let (gx_H, gy_H) = (c * gx + s * gy, -s * gx + c * gy);
        [libm::atan(gy_H), -libm::atan(gx_H), 0.0]
    }

    /// The estimated up in H a full step places the body by: the law's (`up_H`, from this
    /// step's correction) when it is within an angle of `2 max_rate dt + max_turn dt` of the
    /// one the last step placed it by (`up_H_done`), as it is whenever the posture followed:
    /// the correction moves at most `max_rate dt` a step and turns with the heading. Else that
    /// far towards it. The law's correction moves on while the back-off holds the posture (at
    /// the edge of the reach); without this bound the up a step would place the body by then
    /// ran away from the one it stands by, until no share of the step was feasible and the
    /// body stayed held for good (docs/controller.md, "The roll that jammed").
    pub(super) fn up_step(&self) -> Vec3 {
        let most = (2.0 * self.config.levelling.max_rate + self.config.limits.max_turn) * self.dt;
        let gap = self.up_H - self.up_H_done;
        let chord2 = gap.norm_squared();
        if chord2 <= most * most {
            return self.up_H;
        }
        (self.up_H_done + gap * (most / sqrt(chord2))).normalize()
    }

    /// The ground-plane estimate in the level frame G: the least-squares plane through the
    /// stance contacts (three or more), else the plane z = 0 of W seen from G.
    pub(super) fn ground_estimate(&self) -> GroundPlane {
        let R_GW = level_frame(&self.levelling.up);
        let mut points = [Vec3::zeros(); MAX_LEGS];
        let mut m = 0;
        for i in 0..self.config.robot.n_legs() {
            if self.state.stance[i] {
                points[m] = R_GW * self.state.contacts[i];
                m += 1;
            }
        }
        GroundPlane::fit(&points[..m]).unwrap_or(GroundPlane { point: Vec3::zeros(), normal: R_GW * Vec3::z() })
    }
}
